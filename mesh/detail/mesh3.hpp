#pragma once
/// \file mesh3.hpp
/// Internal: the CGAL Mesh_3 stage of the mesher (mesh/surface_mesh.hpp, steps 0-1 and the
/// refinement part of step 2), in its own translation unit (mesh/mesh3.cpp) so that no unit of
/// pmloci::mesh instantiates both Mesh_3 and Polygon_mesh_processing (each alone compiles in
/// well under 3 GB). CGAL-free interface.

#include <array>
#include <cstddef>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "mesh/surface_mesh.hpp"

namespace pmloci::mesh::detail {

/// Label of a point (0 outside; patches between different labels are surfaces).
using Labeling = std::function<int(const Eigen::Vector3d&)>;

/// An initial surface point of Mesh_3 on the patch between labels a < b.
struct Seed {
  Eigen::Vector3d p;
  int a = 0, b = 0;
};

/// What Mesh_3 refines.
struct Mesh3Input {
  Labeling label;                      ///< already 0 outside the box
  std::function<bool(int, int)> keep;  ///< patches (a < b) that are output
  bool closed = false;                 ///< a region boundary (manifold criterion) or a zero set
  bool normal_to_high = true;          ///< triangle normals towards the higher label
  MeshBounds box;
  double tolerance = 0, facet_angle_deg = 25, facet_size = 0, edge_size = 0;
  std::vector<Polyline> features;
  std::vector<Seed> seeds;
  /// Refinement stops (over_budget) once the triangulation has more vertices; 0: unlimited.
  std::size_t max_vertices = 0;
  std::function<void(std::size_t)> progress;
};

/// The selected facets as a triangle soup (each triangle's normal towards the target label).
struct Mesh3Output {
  std::vector<Eigen::Vector3d> points;
  std::vector<bool> on_feature;  ///< vertex of dimension <= 1 (on a protected polyline)
  std::vector<std::array<int, 3>> triangles;
  std::size_t facets = 0;           ///< selected facets of the Mesh_3 complex
  bool failed_on_features = false;  ///< stalled or CGAL error with features protected
  bool over_budget = false;         ///< stopped at max_vertices
  std::size_t vertices = 0;         ///< vertices of the triangulation at the end
};

/// Runs CGAL::refine_mesh_3 on the labeled domain (mesh/surface_mesh.hpp, steps 0-1).
/// CGAL errors with features are caught (failed_on_features; the dump-bug.* files Mesh_3 writes
/// into the working directory are removed again unless they existed before).
Mesh3Output run_mesh3(const Mesh3Input& in);

}  // namespace pmloci::mesh::detail
