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
/// - an axis-aligned box B(p) = max_k max(min_k - p_k, p_k - max_k) (< 0 inside), and the
///   intersection of regions as the max of their functions.
///
/// The basis rows are affine in p (each direction h_i, u_i, s_i or k is affine in
/// s_i = p + Q b_i - p_i0 and each moment is Q b_i x direction), so the basis matrix is
/// M(p) = M0 + x Mx + y My + z Mz exactly and dS/dx = sum over rows r of det(M with row r
/// replaced by row r of Mx) (multilinearity of det), which stays exact where S = 0 (unlike
/// Jacobi's formula det(M) tr(M^-1 dM)).

#include <functional>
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

}  // namespace pmloci::loci
