#pragma once
/// \file mesh_export.hpp
/// The CAD meshes of `pmloci export`, shared with `pmloci analyze`: a Type II locus surface
/// (sections 4.2.8, 4.3.5; loci/locus_surfaces.hpp) or the leg-length workspace boundary ((3.3))
/// at a fixed orientation, clipped to the workspace and/or a box, meshed by the CGAL mesher of
/// geometry/exact/surface_mesh.hpp. The workspace mesh is the boundary of the intersection of the
/// shells cut by the floor z >= z_floor (default 0: the constraint z > 0 of (3.8)), with its sharp
/// edges (circles where two spheres, a sphere and the floor or a box face meet,
/// loci::shell_workspace_edges) protected; the loci are clipped to the shells (no floor).
/// Everything in metres.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "geometry/exact/surface_mesh.hpp"
#include "geometry/mechanism.hpp"
#include "loci/locus_surfaces.hpp"

namespace pmloci::cli {

/// What to mesh and how to clip it.
struct CadMeshRequest {
  std::string what = "workspace";     ///< "locus1", "locus2" or "workspace"
  Eigen::Matrix3d Q = Eigen::Matrix3d::Identity();  ///< the orientation
  std::optional<loci::AxisBox> box;   ///< a user box [m]
  std::string clip = "workspace";     ///< "workspace", "box" (loci only) or "both"
  /// The workspace mesh's floor [m] (what = workspace): it is cut by z >= z_floor; -infinity for
  /// none (the whole shell intersection, its mirror image below the base included).
  double z_floor = 0.0;
  /// Protect the workspace's sharp edges (what = workspace): Mesh_3 polyline features sampled
  /// with a chord error of kFeatureChordFraction x tolerance.
  bool protect_edges = true;
  geometry::exact::SurfaceMeshOptions options;  ///< options.features is filled in by mesh_for_cad
};

/// Chord error of the sampled sharp edges, relative to the mesh tolerance: the feature vertices
/// lie within this fraction of the tolerance of the true edges.
inline constexpr double kFeatureChordFraction = 1e-4;

/// The mesh of `request` (empty when the region is empty or the surface misses it).
/// @throws CliError (runtime failure) for locus1 when the platform plane is vertical
/// (cos theta cos psi = 0: det(A1) vanishes identically, there is no surface).
geometry::exact::SurfaceMeshResult mesh_for_cad(const geometry::Mechanism& m,
                                                const CadMeshRequest& request);

/// The comment lines of a mesh file: unit and tolerance first (the 80-byte header of a binary
/// STL keeps only the beginning), then what, mechanism, orientation text and clip.
std::vector<std::string> cad_mesh_comments(const std::string& what, const std::string& unit,
                                           double tolerance_in_unit,
                                           const std::string& mechanism_name,
                                           const std::string& orientation_text,
                                           const std::string& clip_text);

}  // namespace pmloci::cli
