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
///    1-dimensional features (their shared end points its corners), and Mesh_3's protection
///    (Protect_edges_sizing_field, the first step of make_mesh_3) covers them with protecting
///    balls (weighted points) no farther apart than edge_size before anything else is inserted;
///    the restricted Delaunay facets then have edges along the features, and the corner and
///    curve vertices lie on the polylines. Where the protecting balls impose a non-manifold
///    configuration, Mesh_3's manifold criterion loops forever (re-evaluating facets it cannot
///    refine, inserting nothing): the refinement is stopped after max(2e6, 500 x vertices)
///    consecutive calls of the label function without a new vertex (deterministic), or after
///    30 s of wall-clock time (it can also loop without calling the label function: the only
///    non-deterministic decision, taken only in that case), and the
///    surface is meshed again without features (MeshRepairs::features_dropped); likewise when
///    Mesh_3 raises a CGAL error on them ("already inserted on surface"; the dump-bug.* files it
///    writes into the working directory first are removed again).
/// 1. Labels: 0 outside the box and outside the region (or outside {F <= 0} for a region boundary), 1 where S < 0
///    inside, 2 where S >= 0 inside. Mesh_3 refines the restricted Delaunay triangulation of the
///    surfaces where the label changes with facet_angle, facet_size and facet_distance =
///    tolerance (the distance between a facet's circumcentre and the centre of its surface
///    Delaunay ball); cells are not refined; no perturbation or exudation; for a region boundary
///    the manifold criterion of Mesh_3 (parameters::manifold()) as well.
/// 2. Initial points: the label is sampled on a regular grid over the box; every grid edge whose
///    end labels differ is bisected down to tolerance / 1000, and the points are thinned greedily
///    (first come, first kept) to one per facet_size / 2 — so every surface component larger
///    than a grid cell is seeded. Eight far points on the corners of a box 5 times larger
///    complete the triangulation. Nothing random: the same input gives the same mesh.
/// 3. The facets of the selected surface patches, oriented from the lower label to the higher
///    (the locus: normals towards S > 0; a region boundary: outward), become a polygon soup;
///    every vertex off the features is projected onto the surface by Newton steps along grad S
///    (the feature vertices stay on their polylines; step length
///    |S| / |grad S|, at most `tolerance` in total), the vertices on the clipping boundary onto
///    the curve where it meets the surface; PMP::repair_polygon_soup,
///    PMP::orient_polygon_soup and PMP::polygon_soup_to_polygon_mesh build the mesh;
///    PMP::remove_degenerate_faces and PMP::duplicate_non_manifold_vertices repair it,
///    PMP::experimental::remove_almost_degenerate_faces removes the needles and caps that the
///    curve projection leaves along the border of a clipped surface (what remains of folded or
///    < 5 deg border faces is cut off: the border recedes by one triangle there) and, on a
///    closed surface with features, the few needles and caps Mesh_3 leaves next to the
///    protecting balls (feature vertices and the edges between them fixed), and
///    PMP::is_outward_oriented decides the orientation of closed meshes.
///
/// Units: whatever the callables use (pmloci passes metres); every length below is in them.

#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace pmloci::geometry::exact {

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
};

/// What the checks of the finished mesh found (CGAL::Polygon_mesh_processing and measures).
struct MeshQuality {
  std::size_t vertices = 0, triangles = 0;
  bool valid = false;             ///< CGAL::is_valid_polygon_mesh
  bool closed = false;            ///< CGAL::is_closed (no border edges)
  std::size_t border_edges = 0;   ///< edges with one incident face
  std::size_t components = 0;     ///< PMP::connected_components
  std::size_t non_manifold_vertices = 0;  ///< PMP::is_non_manifold_vertex, in the final mesh
  std::size_t degenerate_faces = 0;       ///< PMP::is_degenerate_triangle_face, final mesh
  /// Closed meshes: PMP::is_outward_oriented. Open meshes: every face's normal has a positive
  /// dot product with grad S at its centroid.
  bool oriented = false;
  std::size_t misoriented_faces = 0;  ///< open meshes: faces whose normal . grad S <= 0
  double min_angle_deg = 0.0;         ///< smallest angle of any triangle
  double min_interior_angle_deg = 0.0;  ///< smallest angle of the triangles off the border
  double max_aspect_ratio = 0.0;      ///< longest edge * perimeter / (4 sqrt 3 area); 1 = equilateral
  /// max over vertices of |S| / |grad S| (first-order distance to the surface).
  double max_vertex_distance = 0.0;
  /// max over triangle centroids of |S| / |grad S|.
  double max_centroid_distance = 0.0;
  double area = 0.0;    ///< PMP::area
  double volume = 0.0;  ///< PMP::volume (closed meshes, else 0)
};

/// Repairs done while building the mesh.
struct MeshRepairs {
  std::size_t soup_repairs = 0;         ///< points merged + polygons removed by repair_polygon_soup
  bool soup_orientable = true;          ///< orient_polygon_soup needed no point duplication
  std::size_t degenerate_removed = 0;   ///< faces removed by remove_degenerate_faces
  std::size_t non_manifold_split = 0;   ///< duplicate_non_manifold_vertices
  bool reversed = false;                ///< orientations reversed to point outward / along grad S
  std::size_t unprojected_vertices = 0; ///< Newton did not converge (vertex kept as is)
  std::size_t curve_projected = 0;      ///< vertices projected onto S = R = 0
  /// faces removed by PMP::experimental::remove_almost_degenerate_faces (border cleanup of
  /// clipped surfaces, and next to the features of closed ones: needles and caps collapsed or
  /// flipped; vertices are not moved)
  std::size_t almost_degenerate_removed = 0;
  /// border faces cut off because folded (normal . grad S <= 0) or with an angle below 5 deg
  std::size_t border_faces_removed = 0;
  /// vertices on the protected features (Mesh_3 corners and curve vertices): kept where Mesh_3
  /// put them, on the polylines, not projected
  std::size_t feature_vertices = 0;
  /// Mesh_3 stalled or failed with the features protected (its manifold criterion does not
  /// terminate where the protecting balls impose a non-manifold configuration; it may raise a
  /// CGAL error): the mesh was made again without the features (sharp edges unprotected, as if
  /// none had been given)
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

/// Checks any triangle mesh against an implicit function (used on meshes read back from files).
/// @param expect_closed selects the orientation test (outward for closed meshes, along grad S
/// for open ones).
MeshQuality check_mesh(const TriangleMesh& mesh, const ScalarField& S, const GradientField& grad_S,
                       bool expect_closed);

}  // namespace pmloci::geometry::exact
