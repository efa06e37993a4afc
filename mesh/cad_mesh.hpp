#pragma once
/// \file cad_mesh.hpp
/// The CAD meshes of `pmloci export` and `pmloci analyze` (one implementation for both): a Type
/// II locus surface (sections 4.2.8, 4.3.5; loci/locus_surfaces.hpp) or the leg-length workspace
/// boundary ((3.3)) at a fixed orientation, clipped to ONE region for all of them by default:
/// the workspace solid, i.e. the intersection of the shells cut by the floor z >= z_floor
/// (default 0, the constraint z > 0 of (3.8)), optionally intersected with a box, or the box
/// alone (--clip box, loci only). The workspace's sharp edges (loci::shell_workspace_edges) are
/// protected. Every mesh is finished and checked (mesh/surface_mesh.hpp) and checked again as
/// the bytes of the file an importer reads (verify_mesh_file()); a mesh that fails a check is
/// never returned as good (CadMeshDefective). Identically singular orientations are decided
/// before meshing (identically_singular()). Everything in metres unless stated.

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "geometry/mechanism.hpp"
#include "loci/locus_surfaces.hpp"
#include "loci/type2_locus.hpp"
#include "mesh/mesh_io.hpp"
#include "mesh/surface_mesh.hpp"

namespace pmloci::mesh {

/// The default orientation (phi, theta, psi) [deg], standard Euler angles (1.1), of the meshes
/// of `export` and of the figures and meshes of `analyze`: (10, 30, 30), the orientation of
/// Figs. 4.3-4.9.
std::array<double, 3> default_orientation_deg();

/// The default mesh tolerance [m] of a workspace whose bounding box (shell_workspace_bounds)
/// is `workspace_box`: kDefaultRelativeTolerance x its diagonal (scale-invariant: the same mesh
/// for a mechanism in mm or in m, or scaled by 1000). 1.51 mm for the prototype of Table 3.1 at
/// (10, 30, 30) deg.
double default_tolerance(const loci::AxisBox& workspace_box);
/// The relative default tolerance of default_tolerance().
inline constexpr double kDefaultRelativeTolerance = 1e-3;
/// The default work budget [triangles] (SurfaceMeshOptions::max_triangles) of export/analyze:
/// about 1.3 GB and 20 s of one core at most (measured: 4.3 kB per triangle; 500 000 vertices
/// took 38 s and 984 MB).
inline constexpr std::size_t kDefaultMaxTriangles = 300000;

/// What to mesh and how to clip it.
struct CadMeshRequest {
  std::string what = "workspace";     ///< "locus1", "locus2" or "workspace"
  Eigen::Matrix3d Q = Eigen::Matrix3d::Identity();  ///< the orientation
  std::optional<loci::AxisBox> box;   ///< a user box [m]
  std::string clip = "workspace";     ///< "workspace", "box" (loci only) or "both"
  /// The floor of the workspace solid [m]: z >= z_floor; -infinity for none (the whole shell
  /// intersection, its mirror image below the base included). Applies to every surface clipped
  /// to the workspace (clip workspace or both).
  double z_floor = 0.0;
  /// Protect the workspace's sharp edges (what = workspace): Mesh_3 polyline features sampled
  /// with a chord error of kFeatureChordFraction x tolerance.
  bool protect_edges = true;
  /// options.tolerance 0 means default_tolerance(); options.features is filled in here.
  SurfaceMeshOptions options;
};

/// Chord error of the sampled sharp edges, relative to the mesh tolerance.
inline constexpr double kFeatureChordFraction = 1e-4;

/// The region every surface of a request is clipped to, with the meshing box.
struct CadRegion {
  loci::ImplicitFunction function;  ///< < 0 inside
  MeshBounds bounds;
  bool empty = false;
};
/// The clipping region of `request` (file comment).
CadRegion cad_region(const geometry::Mechanism& m, const CadMeshRequest& request);

/// Whether det_basis of a case vanishes identically in p at the orientation Q (thesis 4.2.2:
/// e.g. case 1 with a vertical platform plane, or at (0, 0, 0) where platform and base are
/// parallel).
enum class IdenticalSingularity {
  not_identically_zero,  ///< |det| above kNumericallyZero of its Hadamard bound somewhere
  identically_zero,      ///< proven: exact zeros on a tensor grid (see identically_singular())
  /// |det| below kNumericallyZero of its Hadamard bound at every grid point but not exactly
  /// zero: zero up to the precision of the mechanism's data (a file with 6 significant digits
  /// gives 7e-8 at (0, 0, 0) for case 1 of the prototype); not decided, not meshed
  undecided,
};
/// Threshold of IdenticalSingularity::undecided: |det_basis| / prod_rows |row| (Hadamard's bound,
/// so the ratio is in [0, 1]; 0.007 to 0.03 at generic orientations of the bundled mechanisms).
inline constexpr double kNumericallyZero = 1e-6;
/// Decides on a tensor grid of 7 x 7 x 7 points spread over the mechanism's size: if the ratio
/// |det_basis| / Hadamard bound exceeds kNumericallyZero at a point, not identically zero.
/// Otherwise every grid point is evaluated exactly (geometry/exact/type2_predicate.hpp: interval
/// filter, then GMP rationals, at the double Q as given): the rows of the basis are affine in p,
/// so det_basis is a polynomial of degree <= 6 in each of x, y, z, and it is zero iff it vanishes
/// on a tensor grid of 7 distinct values per coordinate (induction on the variables: a
/// univariate polynomial of degree <= 6 with 7 roots is zero) -> identically_zero; a non-zero
/// exact value -> undecided.
/// \note The derived factorisation of the symbolic module can decide the same from the content
/// factors; this is the one call every mesher uses.
IdenticalSingularity identically_singular(const geometry::Mechanism& m, loci::ActuationCase c,
                                          const Eigen::Matrix3d& Q);

/// A request that is a geometric outcome, not a mesh (exit 1 in the CLI).
class CadMeshFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
/// A mesh failed one of its checks (mesh_checks()); the message names the first failed check.
class CadMeshDefective : public CadMeshFailure {
 public:
  using CadMeshFailure::CadMeshFailure;
};

/// A finished CAD mesh.
struct CadMesh {
  SurfaceMeshResult result;
  double tolerance = 0.0;          ///< [m]
  std::vector<MeshCheck> checks;   ///< of the mesh (before writing)
  bool empty() const { return result.mesh.triangles.empty(); }
};

/// The mesh of `request` (empty when the region is empty or the surface misses it).
/// @throws CadMeshFailure when det_basis vanishes identically (locus1/locus2: the whole space is
/// Type II singular, there is no surface) or a check fails (CadMeshDefective);
/// MeshBudgetExceeded over options.max_triangles; std::invalid_argument on bad options.
CadMesh mesh_for_cad(const geometry::Mechanism& m, const CadMeshRequest& request);

/// The implicit function S of what a request meshes (det_basis or the workspace function) [m].
loci::ImplicitFunction cad_surface_function(const geometry::Mechanism& m,
                                            const CadMeshRequest& request);

/// Reads the bytes of a written mesh file back (the file's units, scaled by 1 / scale to metres),
/// welds coincident vertices and checks it as check_mesh() does. @return the checks; the first
/// failed one names what an importer would find wrong. @throws std::invalid_argument if the bytes
/// are not a file of `format`.
std::vector<MeshCheck> verify_mesh_file(const std::string& bytes, MeshFormat format, double scale,
                                        const geometry::Mechanism& m,
                                        const CadMeshRequest& request, double tolerance);

/// Description of a mesh for its file and sidecar.
struct CadMeshInfo {
  std::string what;                  ///< locus1, locus2, workspace
  std::string mechanism_name;
  std::string mechanism_file;        ///< as given
  std::string mechanism_sha256;      ///< of the mechanism file's bytes (may be empty)
  std::string unit = "mm";           ///< length unit of the file
  double scale = 1000.0;             ///< file units per metre
  std::array<double, 3> angles{};    ///< the orientation as given
  std::string angle_unit = "deg";
  std::string convention = "standard";  ///< Euler convention: standard (1.1) or modified (3.17)
  std::string clip_text;             ///< e.g. "workspace, z >= 0 mm"
  double tolerance = 0.0;            ///< [m]
};

/// "Type II locus, case 1 (theta_i2, theta_i3 actuated)" etc.
std::string what_description(const std::string& what);

/// Comment lines of a mesh file. The first is the summary that fits the 80-byte header of a
/// binary STL (what, case, units, tolerance, orientation); then the full description: mechanism,
/// orientation and convention, frame (base frame, origin at its centre, z up), "a locus is a set
/// of positions of the platform centre C at the fixed orientation", clip, tolerance.
std::vector<std::string> cad_mesh_comments(const CadMeshInfo& info);

/// A file name that says what the file holds, e.g.
/// "locus2_case2_prototype_table_3_1_10_30_30deg_tol1.51mm.stl" (stem of the mechanism file).
std::string cad_mesh_file_name(const CadMeshInfo& info, MeshFormat format);

/// The JSON sidecar of a written mesh file (pmloci-mesh-sidecar/1): mechanism (name, file,
/// sha256), file (name, format, sha256 of its bytes), what and case, orientation with unit and
/// convention, units, frame, what a locus is, tolerance, clip, counts and every check with its
/// number and result, the repairs done.
std::string cad_mesh_sidecar(const CadMeshInfo& info, const std::string& file_name,
                             MeshFormat format, const std::string& file_bytes,
                             const CadMesh& mesh);

/// SHA-256 of bytes, lower-case hex (FIPS 180-4).
std::string sha256_hex(const std::string& bytes);

}  // namespace pmloci::mesh
