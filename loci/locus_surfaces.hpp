#pragma once
/// \file locus_surfaces.hpp
/// Implicit functions (value and gradient, metres) of the surfaces that the CAD meshes of
/// `pmloci export` represent at a fixed orientation Q (thesis, sections 4.2.8 and 4.3.5):
/// - the Type II locus of either actuation case, S(p) = det_basis(p, Q), the determinant of the
///   polynomial Plücker basis of the actuated lines (geometry/actuated_line_basis.hpp); its zero
///   set is the locus (case 1: the vertical cylinder over the conic of condition 5a, (4.16)-(4.17),
///   since S does not depend on z; case 2: the quintic S'_Q(x, y, z) = 0 of (4.38)-(4.42));
/// - the leg-length workspace of (3.3), the intersection of the spherical shells of
///   shell_workspace.hpp, W(p) = max_i max(r_in,i - |p - c_i|, |p - c_i| - r_out,i) (< 0 inside);
/// - an axis-aligned box B(p) = max_k max(min_k - p_k, p_k - max_k) (< 0 inside), the floor
///   z_floor - z (< 0 above the floor, the constraint z > 0 of (3.8) for z_floor = 0), and the
///   intersection of regions as the max of their functions;
/// - the sharp edges of the workspace (shells, optionally cut by the floor and a box): the
///   curves where two of its boundary surfaces meet, as polylines for the feature protection of
///   the mesher (mesh/surface_mesh.hpp).
///
/// The basis rows are affine in p (each direction h_i, u_i, s_i or k is affine in
/// s_i = p + Q b_i - p_i0 and each moment is Q b_i x direction), so the basis matrix is
/// M(p) = M0 + x Mx + y My + z Mz exactly and dS/dx = sum over rows r of det(M with row r
/// replaced by row r of Mx) (multilinearity of det), which stays exact where S = 0 (unlike
/// Jacobi's formula det(M) tr(M^-1 dM)).

#include <functional>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "geometry/mechanism.hpp"
#include "loci/shell_workspace.hpp"
#include "loci/type2_locus.hpp"

namespace pmloci::loci {

/// A real function of the position with its gradient. Units: p in metres; the value's unit
/// depends on the function (det_basis: a power of metres; distances: metres).
struct ImplicitFunction {
  std::function<double(const Eigen::Vector3d&)> value;
  std::function<Eigen::Vector3d(const Eigen::Vector3d&)> gradient;
};

/// An axis-aligned box [m], fixed frame.
struct AxisBox {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
};

/// det_basis of one actuation case at a fixed orientation, as an affine matrix pencil in p.
class Type2Surface {
 public:
  /// @param m any mechanism with 3 legs; its actuation is replaced by the case's joints
  /// (case 1: theta2, theta3 in every leg; case 2: theta1, delta_theta3), as in
  /// type2_locus_case1/2 and `pmloci derive`.
  /// @param Q rotation of the platform (fixed orientation).
  /// @throws std::invalid_argument unless the mechanism has exactly 3 legs.
  Type2Surface(const geometry::Mechanism& m, ActuationCase c, const Eigen::Matrix3d& Q);

  /// S(p) = det_basis(p, Q) [m^k]. Source: eqs. (4.5), (4.10) (case 1), (4.30), (4.38) (case 2).
  double value(const Eigen::Vector3d& p) const;
  /// grad S(p), by multilinearity of det in the rows (see the file comment).
  Eigen::Vector3d gradient(const Eigen::Vector3d& p) const;
  /// The 6 x 6 basis matrix M(p), rows = Plücker coordinates [direction; moment about C].
  Eigen::Matrix<double, 6, 6> basis_matrix(const Eigen::Vector3d& p) const;
  /// True if S does not depend on z (case 1: a vertical cylinder over a plane curve): Mz = 0.
  bool is_vertical_cylinder() const;
  ActuationCase actuation() const { return case_; }
  /// As an ImplicitFunction (the object is copied into the callables).
  ImplicitFunction function() const;

 private:
  ActuationCase case_;
  Eigen::Matrix<double, 6, 6> M0_, Mk_[3];
};

/// W of the shell workspace (file comment) [m]: < 0 strictly inside every shell, 0 on the
/// boundary, > 0 outside; |grad W| = 1 away from the shell centres and the edges where two
/// spheres are both active (there the gradient of the first active term is returned).
/// Source: (3.3) and (4.26)-(4.27): r_in,i <= M_i = |p - c_i| <= r_out,i.
/// @throws std::invalid_argument if `shells` is empty.
ImplicitFunction shell_workspace_function(const std::vector<LegShell>& shells);

/// A box that contains the shell workspace: the intersection of the bounding boxes of the outer
/// spheres [m]. \note It may be empty (min > max in some axis) when the workspace is empty.
AxisBox shell_workspace_bounds(const std::vector<LegShell>& shells);

/// B of an axis box [m] (file comment). @throws std::invalid_argument unless min < max.
ImplicitFunction box_function(const AxisBox& box);

/// The intersection of regions {f_k <= 0}: max_k f_k, gradient of the first maximal term.
/// @throws std::invalid_argument if `functions` is empty.
ImplicitFunction intersection_function(const std::vector<ImplicitFunction>& functions);

/// The intersection of two boxes (min > max in some axis if they do not overlap).
AxisBox intersect_boxes(const AxisBox& a, const AxisBox& b);

/// The half-space above a horizontal floor: value z_floor - z [m] (< 0 above), gradient
/// (0, 0, -1). Source: the constraint z > 0 of (3.8) for z_floor = 0.
/// @throws std::invalid_argument unless z_floor is finite.
ImplicitFunction z_floor_function(double z_floor);

/// One smooth surface of the boundary of the clipped shell workspace.
struct WorkspaceSurface {
  enum class Kind {
    outer_sphere,  ///< |p - c_i| = r_out,i (leg `index`)
    inner_sphere,  ///< |p - c_i| = r_in,i (leg `index`)
    floor,         ///< z = z_floor (`index` 0)
    box_face       ///< a face of the box: `index` = 2 k + (0: p_k = min_k, 1: p_k = max_k)
  };
  Kind kind = Kind::outer_sphere;
  int index = 0;
  friend bool operator==(const WorkspaceSurface& a, const WorkspaceSurface& b) {
    return a.kind == b.kind && a.index == b.index;
  }
};

/// A sharp edge of the clipped shell workspace: a maximal arc of the curve where two boundary
/// surfaces meet (a circle for sphere-sphere and sphere-plane pairs, a segment for two planes)
/// along which every other constraint holds, sampled as a polyline [m].
struct WorkspaceEdge {
  WorkspaceSurface first, second;  ///< the two surfaces (first before second in the order of
                                   ///< shell_workspace_edges)
  /// The points, in order along the curve. A closed edge (a whole circle, no corner on it)
  /// repeats its first point at the end; an open edge starts and ends at corners, bit-identical
  /// to the ends of the other edges through the same corner.
  std::vector<Eigen::Vector3d> points;
  bool closed = false;
  /// The supporting curve: circle centre, unit normal and radius (radius 0: a straight line
  /// through `centre` along `normal`).
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double radius = 0.0;
};

/// The sharp edges of the region {r_in,i <= |p - c_i| <= r_out,i for every leg} ∩ {z >= z_floor}
/// ∩ box (the leg-length workspace of (3.3) at a fixed orientation, cut by the floor of (3.8)
/// and a box).
///
/// Algorithm: the boundary surfaces are the 2 n spheres, the floor (if z_floor is finite) and
/// the 6 box faces (if a box is given). For every pair of them, their intersection curve in closed
/// form (two spheres: the radical plane gives the circle's centre c_1 + a u, a = (d^2 + r_1^2 -
/// r_2^2) / (2 d), and radius sqrt(r_1^2 - a^2); a sphere and a plane: the foot of the centre and
/// sqrt(r^2 - h^2); two planes: their line); the points where a third surface crosses it are the
/// corners, in closed form (on a circle, a cos t + b sin t + c = 0; on a line, a quadratic or
/// linear equation). Each corner is computed once, from the first pair of its three surfaces (in
/// the order above) that meets in a curve, and reused by every curve through it, so the edges
/// meet exactly. The curve is split at its corners and an arc is an edge iff its midpoint
/// satisfies every other constraint; arcs are sampled uniformly with a sagitta at most
/// max_chord_error (segments: their two ends). Unbounded pieces of lines are never edges (the
/// outer spheres bound the region).
/// \note Degenerate contacts (tangent surfaces, four surfaces through one point) are not
/// resolved: a tangency point is not a corner, and arcs shorter than 1e-12 of the sphere radii
/// are dropped.
/// @param shells the shells of leg_shells() [m]. @param z_floor the floor [m]; -infinity for
/// none. @param box an optional clipping box [m]. @param max_chord_error bound of the distance
/// between the polyline and the true curve [m], > 0.
/// @return the edges, in a deterministic order; empty when the region is empty or smooth.
/// @throws std::invalid_argument on an empty shell list, a NaN or +infinite floor, a box
/// without min < max, or max_chord_error <= 0.
std::vector<WorkspaceEdge> shell_workspace_edges(const std::vector<LegShell>& shells,
                                                 double z_floor,
                                                 const std::optional<AxisBox>& box,
                                                 double max_chord_error);

/// The points of every edge (the polylines of the mesher's feature protection) [m].
std::vector<std::vector<Eigen::Vector3d>> edge_polylines(const std::vector<WorkspaceEdge>& edges);

}  // namespace pmloci::loci
