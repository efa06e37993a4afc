#pragma once
/// \file surface_mesh.hpp
/// Triangle meshes of implicit surfaces for CAD (thesis, sections 4.2.8 and 4.3.5: the Type II
/// locus surfaces and the constant-orientation workspace), built by CGAL's Mesh_3 on a labeled
/// domain (CGAL::Labeled_mesh_domain_3, restricted Delaunay refinement with facet criteria) and
/// checked and repaired with CGAL::Polygon_mesh_processing. The surface is given as plain
/// callables (the value and gradient of an implicit function, a membership predicate, a box);
/// this module knows nothing of what they describe. The API is CGAL-free.
///
/// Algorithm:
/// 0. Sharp edges (SurfaceMeshOptions::features, optional): the domain is a
///    CGAL::Mesh_domain_with_polyline_features_3 over the labeled domain, the polylines are its
///    1-dimensional features, protected by Mesh_3's protecting balls (Protect_edges_sizing_field)
///    no farther apart than edge_size. Where the protecting balls impose a non-manifold
///    configuration, Mesh_3's manifold criterion loops forever: the refinement is stopped after
///    max(2e6, 500 x vertices) consecutive calls of the label function without a new vertex, or
///    after 30 s of wall-clock time, and the surface is meshed again without features
///    (MeshRepairs::features_dropped); likewise when Mesh_3 raises a CGAL error on them.
/// 1. Labels: 0 outside the box and outside the region (or outside {F <= 0} for a region
///    boundary), 1 where S < 0 inside, 2 where S >= 0 inside. Mesh_3 refines the restricted
///    Delaunay triangulation where the label changes with facet_angle, facet_size and
///    facet_distance = tolerance; for a region boundary the manifold criterion as well.
/// 2. Work budget: before Mesh_3 starts, a lower bound of the triangle count (the area of the
///    label-changing cells of the seeding grid over the largest area of a facet whose Delaunay
///    ball has radius facet_size, 3 sqrt(3) / 4 facet_size^2) is compared with
///    options.max_triangles; during the refinement, Mesh_3 is stopped as soon as its vertices
///    exceed max_triangles / 2 + seeds. Either way MeshBudgetExceeded is thrown (nothing is
///    returned half-done).
/// 3. Initial points: the label is sampled on a regular grid over the box; every grid edge whose
///    end labels differ is bisected, the points thinned to one per facet_size / 2.
/// 4. The facets of the selected patches, oriented from the lower label to the higher, become a
///    triangle soup; every vertex off the features is projected onto the surface (Newton steps
///    along grad S, at most `tolerance` in total; where they fail, bisection of a sign change of
///    S along grad S), the vertices on the clipping boundary onto the curve S = R = 0.
/// 5. Finishing (finish_mesh(), no CGAL repair routine): exactly coincident vertices are welded
///    (what every STL importer does); degenerate (zero-area) and duplicate triangles removed;
///    then, until nothing changes (at most 20 rounds): the faces at edges with more than two
///    faces, at edges whose two faces disagree in orientation after propagation, at pinched
///    vertices (more than one fan: all but the largest fan) and at self-intersections
///    (CGAL::Polygon_mesh_processing::self_intersections) are removed, and components of fewer
///    than kMinComponentTriangles triangles dropped. What remains is a 2-manifold, consistently
///    oriented, without self-intersections, its border on the clip except where faces were
///    removed at singular points of the surface (sheets that cross or touch, pinch points):
///    there the surface is cut open (MeshQuality::border_edges_off_clip counts those border
///    edges). Each component is oriented along grad S (open) or outward (closed).
/// 6. Checks (check_mesh()): see MeshQuality; the vertex distance is a bracketed root of S on
///    the vertex's normal line (a sign change of S within +-distance, located by bisection),
///    which also holds at roots of odd multiplicity where grad S vanishes.
///
/// Units: whatever the callables use (pmloci passes metres); every length below is in them.

#include <array>
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace pmloci::mesh {

/// Value of an implicit function at a point.
using ScalarField = std::function<double(const Eigen::Vector3d&)>;
/// Its gradient.
using GradientField = std::function<Eigen::Vector3d(const Eigen::Vector3d&)>;

/// A triangle mesh as plain arrays: vertex positions and counter-clockwise triangles (0-based
/// vertex indices; the normal (v1 - v0) x (v2 - v0) is the outward / positive side).
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
};

/// Box of the meshing domain: the region is clipped to it (everything outside is outside the
/// region); give a margin around the region unless its faces should be part of the mesh.
struct MeshBounds {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
};

/// A polyline (points in order; a closed one repeats its first point at the end).
using Polyline = std::vector<Eigen::Vector3d>;

/// Mesh criteria.
struct SurfaceMeshOptions {
  /// facet_distance of Mesh_3 and the bound of the vertex projection, > 0.
  double tolerance = 0.0;
  /// Lower bound of the facets' smallest angle [deg], in (0, 30] (Mesh_3 terminates for <= 30).
  double facet_angle_deg = 25.0;
  /// Upper bound of the facets' Delaunay-ball radius; 0 means the bounding-box diagonal / 25.
  double facet_size = 0.0;
  /// Nodes per axis of the seeding grid, >= 4.
  int seed_grid = 40;
  /// Sharp edges to protect (1-dimensional features of Mesh_3): curves on the surface, each
  /// with >= 2 points, no two consecutive points equal, inside the box; polylines meet only at
  /// their end points (the corners), which must then be bit-identical. Their points should lie
  /// on the true curve: the mesh's feature vertices are placed on the polylines and stay there.
  std::vector<Polyline> features;
  /// Upper bound of the mesh edges along the features (Mesh_3's edge_size: the distance between
  /// consecutive protecting balls); 0 means automatic: min(facet_size, sqrt(8 rho tolerance))
  /// with rho the smallest radius of curvature of the polylines (circumradius of consecutive
  /// point triples), so that an edge's sagitta on its curve is at most the tolerance.
  double edge_size = 0.0;
  /// Work budget: the largest number of triangles the mesher may produce; 0 means unlimited.
  /// See the file comment (step 2).
  std::size_t max_triangles = 0;
  /// Called about every second of refinement with the current number of Mesh_3 vertices
  /// (progress display); may be empty.
  std::function<void(std::size_t vertices)> progress;
};

/// The mesher refused or stopped a job over the work budget (options.max_triangles).
class MeshBudgetExceeded : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What the checks of the finished mesh found. Every count is after welding exactly coincident
/// vertices, as an importer sees the mesh.
struct MeshQuality {
  std::size_t vertices = 0, triangles = 0;
  bool valid = false;             ///< a polygon mesh (CGAL::is_valid_polygon_mesh after welding)
  bool closed = false;            ///< no border edges
  std::size_t border_edges = 0;   ///< edges with one incident face
  /// open meshes: border edges with an end off the clipping boundary (|R| / |grad R| above the
  /// tolerance), i.e. where the surface was cut open at a singular point (file comment, step 5)
  std::size_t border_edges_off_clip = 0;
  std::size_t components = 0;     ///< connected components (through edges)
  std::size_t small_components = 0;       ///< components of < kMinComponentTriangles triangles
  std::size_t non_manifold_edges = 0;     ///< edges with more than two faces
  std::size_t non_manifold_vertices = 0;  ///< pinched vertices (more than one fan of faces)
  std::size_t degenerate_faces = 0;       ///< zero-area triangles (collinear or repeated vertices)
  std::size_t duplicate_faces = 0;        ///< triangles on the same three vertices as another
  std::size_t inconsistent_edges = 0;     ///< edges whose two faces traverse it the same way
  std::size_t self_intersections = 0;     ///< pairs of intersecting faces (PMP::self_intersections)
  /// Closed meshes: outward (positive signed volume of every component). Open meshes: every
  /// face's normal has a non-negative dot product with grad S at its centroid (0 where grad S
  /// vanishes, at a multiple root).
  bool oriented = false;
  std::size_t misoriented_faces = 0;  ///< open meshes: faces whose normal . grad S < 0
  double min_angle_deg = 0.0;         ///< smallest angle of any triangle
  double min_interior_angle_deg = 0.0;  ///< smallest angle of the triangles off the border
  double max_aspect_ratio = 0.0;      ///< longest edge * perimeter / (4 sqrt 3 area); 1 = equilateral
  /// max over vertices of the bracketed distance: the smallest d in {tolerance 2^-k} (down to
  /// 2^-20) such that S changes sign (or vanishes) on the vertex's normal line within +-d,
  /// refined by bisection to the root; a proof that a root of S lies within that distance.
  double max_vertex_distance = 0.0;
  double rms_vertex_distance = 0.0;   ///< root mean square of the same distances
  /// vertices without a sign change of S within +-tolerance on their normal line
  std::size_t unbracketed_vertices = 0;
  /// max over triangle centroids of |S| / |grad S| (first-order estimate, not a bound).
  double max_centroid_distance = 0.0;
  double area = 0.0;    ///< sum of triangle areas
  double volume = 0.0;  ///< enclosed volume (closed meshes, else 0)
};

/// Components with fewer triangles are stray pieces (a closed surface needs at least 4; the
/// pieces left between removed faces have 1 to 7) and are dropped.
inline constexpr std::size_t kMinComponentTriangles = 8;

/// One named check of a finished mesh with its number and whether it passed.
struct MeshCheck {
  std::string name;   ///< e.g. "non_manifold_edges"
  double value = 0;   ///< the measured number (counts, distances in the mesh's length unit)
  bool passed = false;
};

/// The checks a delivered mesh must pass (every count 0 unless stated, distance <= tolerance):
/// valid, non_manifold_edges, non_manifold_vertices, degenerate_faces, duplicate_faces,
/// inconsistent_edges, self_intersections, small_components, oriented, unbracketed_vertices,
/// max_vertex_distance, and for a closed surface: closed.
std::vector<MeshCheck> mesh_checks(const MeshQuality& q, double tolerance, bool expect_closed);

/// Repairs done while building the mesh.
struct MeshRepairs {
  std::size_t welded_points = 0;        ///< soup points merged with an identical one
  std::size_t degenerate_removed = 0;   ///< zero-area faces removed
  std::size_t duplicate_removed = 0;    ///< duplicate faces removed
  /// faces removed at non-manifold edges, pinched vertices and inconsistently oriented edges
  /// (singular points of the surface, file comment step 5)
  std::size_t singular_faces_removed = 0;
  std::size_t self_intersecting_removed = 0;  ///< faces removed at self-intersections
  std::size_t small_components_removed = 0;   ///< triangles of dropped stray components
  /// faces removed at vertices whose distance could not be bracketed (then finished again)
  std::size_t unbracketed_faces_removed = 0;
  bool reversed = false;                ///< orientations reversed to point outward / along grad S
  std::size_t unprojected_vertices = 0; ///< neither Newton nor bisection converged (kept as is)
  std::size_t bisected_vertices = 0;    ///< projected by bisection (Newton failed)
  std::size_t curve_projected = 0;      ///< vertices projected onto S = R = 0
  /// vertices on the protected features (Mesh_3 corners and curve vertices): kept where Mesh_3
  /// put them, on the polylines, not projected
  std::size_t feature_vertices = 0;
  /// Mesh_3 stalled or failed with the features protected: the mesh was made again without
  bool features_dropped = false;
};

/// A finished mesh with its checks.
struct SurfaceMeshResult {
  TriangleMesh mesh;
  MeshQuality quality;
  MeshRepairs repairs;
  std::size_t mesh3_facets = 0;  ///< facets of the selected patches in the Mesh_3 complex
};

/// The zero set of S inside a region: {S = 0} ∩ {R <= 0}, an open surface in general, oriented
/// with normals towards S > 0. Vertices on the clipping boundary R = 0 are projected onto the
/// curve S = R = 0 (Gauss-Newton), the others onto S = 0. options.features, if given, are
/// protected as well (e.g. curves S = R = 0 sampled on the border; vertices on them are kept).
/// @param R, grad_R the clipping region {R <= 0}, R distance-like (|grad R| about 1);
/// @param bounds a box containing the region. @throws std::invalid_argument on bad options or
/// an empty box. An empty result (no vertex) is a result: the surface misses the region.
SurfaceMeshResult mesh_zero_set(const ScalarField& S, const GradientField& grad_S,
                                const ScalarField& R, const GradientField& grad_R,
                                const MeshBounds& bounds, const SurfaceMeshOptions& options);

/// The boundary of the region {F <= 0}, closed, normals outward. F should be distance-like
/// near its zero set (|grad F| about 1) for the projection. Its sharp edges (where F is a max of
/// smooth terms) are protected when options.features gives them: the mesh then has edges
/// along them (vertices on the polylines); without features, vertices still lie on the boundary
/// but facets near edges cut them within the facet_distance criterion only approximately.
/// @throws std::invalid_argument on bad options (features included) or an empty box.
SurfaceMeshResult mesh_region_boundary(const ScalarField& F, const GradientField& grad_F,
                                       const MeshBounds& bounds,
                                       const SurfaceMeshOptions& options);

/// Checks any triangle mesh against an implicit function S (used on meshes read back from files
/// as well): welds exactly coincident vertices first, then measures everything of MeshQuality.
/// @param R, grad_R the clipping region of an open mesh (border edges off it are counted); may be
/// empty. @param tolerance the stated tolerance: bound of the bracketing search, and of "on the
/// clip". @param expect_closed selects the orientation test.
MeshQuality check_mesh(const TriangleMesh& mesh, const ScalarField& S, const GradientField& grad_S,
                       const ScalarField& R, const GradientField& grad_R, double tolerance,
                       bool expect_closed);

/// Makes a triangle soup a valid mesh as described in the file comment (step 5): welding,
/// removal of degenerate, duplicate, singular and self-intersecting faces and stray components,
/// orientation of every component along grad S (open) or outward (closed).
TriangleMesh finish_mesh(const TriangleMesh& soup, const GradientField& grad_S, bool closed,
                         MeshRepairs& repairs);

/// Pairs of intersecting faces of a mesh whose triangles share vertices only through indices
/// (CGAL::Polygon_mesh_processing::self_intersections on a CGAL::Surface_mesh); faces that only
/// share an edge or a vertex do not count. The mesh must be a polygon mesh (finish_mesh()'s
/// output); @throws std::invalid_argument otherwise.
std::vector<std::pair<int, int>> self_intersecting_pairs(const TriangleMesh& mesh);

}  // namespace pmloci::mesh
