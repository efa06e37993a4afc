#pragma once
/// \file type2_predicate.hpp
/// Certified Type II decisions at a double pose. Source: thesis, section 4.2.2, eq. (4.10)
/// (det A = 0), with the polynomial line basis of actuated_line_basis.hpp.
///
/// The double pose is taken as exact input: p and Q as given (Q is not re-orthonormalised), so
/// the predicates decide for the lines of exactly that double pose (every double is an exact
/// binary rational).
///
/// Algorithm (a filtered predicate, as CGAL's): the 6 x 6 basis matrix is built by
/// actuated_line_basis<CGAL::Interval_nt<false>> under CGAL::Protect_FPU_rounding<true> and its
/// determinant enclosed by a memoised Laplace expansion (192 interval products at most, exact
/// zeros skipped); if the enclosure excludes 0 its sign is certain (decided_by = filter).
/// Otherwise the basis is rebuilt with CGAL::Gmpq from the exact values of the doubles and the
/// determinant evaluated exactly (decided_by = exact).
///
/// Relation to det(A) of jacobians.hpp: A = T B with B the basis matrix and T block-diagonal per
/// leg (actuated_line_basis.hpp), det A = det B * prod_i det T_i. With the IK branch of
/// inverse_kinematics.hpp (sin Delta theta_i3 >= 0, rho_i > 0):
///   {theta2, theta3}: det T_i = -sin(Dth_i3) / rho_i     (thesis case 1)
///   {theta2, dtheta3}: -l5 sin(Dth_i3) / rho_i,   {theta3, dtheta3}: +l1 sin(Dth_i3) / rho_i
///   (the opposite sign when the leg lists the joints in the other order);
///   {theta1, dtheta3} (case 2), theta1 or dtheta3 alone: det T_i = 1.
/// So for case 1, where every leg factor is -sin(Dth_i3) / rho_i < 0 inside the workspace
/// (away from Type I, sin Dth_i3 = 0), sign(det A) = sign(det B) * (-1)^3 = -sign(det B); for
/// case 2, sign(det A) = sign(det B). sign_det_A() applies these factors with their exact signs
/// (sin Dth_i3 > 0 iff (l5 - l1)^2 < M_i^2 < (l5 + l1)^2).

#include <memory>
#include <optional>
#include <string>

#include "geometry/mechanism.hpp"
#include "geometry/pose.hpp"

namespace pmloci::geometry::exact {

/// Which stage decided a certified predicate.
enum class DecidedBy {
  filter,  ///< the interval enclosure excluded 0
  exact,   ///< exact rational evaluation
};
/// "filter" or "exact".
std::string to_string(DecidedBy d);

/// A certified decision: the exact sign of a determinant and whether it is zero.
struct Type2Decision {
  bool singular = false;  ///< sign == 0
  int sign = 0;           ///< -1, 0 or +1
  DecidedBy decided_by = DecidedBy::filter;
};

/// The certified predicates of a mechanism, with its legs converted once to the interval and
/// exact number types (the free functions below build one per call).
class Type2Predicate {
 public:
  /// @throws std::invalid_argument unless m has 6 actuated joints in legs whose actuation has a
  /// polynomial line basis (actuated_line_basis.hpp).
  explicit Type2Predicate(const Mechanism& m);

  /// Exact sign of det(basis) at the double pose (p, Q as given): Type II singular iff 0.
  /// \note The Type I boundary (sin Delta theta_i3 = 0, where the two lines of a leg coincide,
  /// thesis sub-case 1-1) does not make det(basis) vanish; sign_det_A() includes it.
  Type2Decision is_type2_singular(const Pose& pose) const;
  /// Exact sign of det(A) of jacobians.hpp at the double pose: sign(det basis) times the signs
  /// of the leg factors det T_i (see the file comment). std::nullopt if a leg cannot close
  /// (M_i outside [|l5 - l1|, l5 + l1]; the stroke limits of eq. (3.3) are not applied) or P_i5 is
  /// above P_i0 (rho_i = 0), where A is not defined.
  std::optional<Type2Decision> sign_det_A(const Pose& pose) const;

  /// Exact sign of det J = det(A) / det(B) (eq. (2.29)) at the double pose: sign_det_A() times
  /// (-1) per actuated theta2 (b = -l5 sin Delta theta_i3; the other b_j are > 0). std::nullopt
  /// where det J is not defined: as sign_det_A(), and where sin Delta theta_i3 = 0 for a leg
  /// with theta2, theta3 or delta_theta3 actuated (Type I, det B = 0).
  std::optional<Type2Decision> sign_det_J(const Pose& pose) const;

  /// The interval filter alone: the sign of det(basis) if the enclosure excludes 0.
  std::optional<int> filtered_sign_det_basis(const Pose& pose) const;
  /// The exact stage alone: the sign of det(basis) by exact rational evaluation.
  int exact_sign_det_basis(const Pose& pose) const;

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
  friend Type2Decision is_type2_singular(const Mechanism& m, const Pose& pose);
  friend std::optional<Type2Decision> sign_det_A(const Mechanism& m, const Pose& pose);
};

/// Type2Predicate(m).is_type2_singular(pose), converting the legs to rationals only if the
/// exact stage is needed. @throws std::invalid_argument as Type2Predicate().
Type2Decision is_type2_singular(const Mechanism& m, const Pose& pose);
/// Type2Predicate(m).sign_det_A(pose), converting the legs to rationals only if needed.
/// @throws std::invalid_argument as Type2Predicate().
std::optional<Type2Decision> sign_det_A(const Mechanism& m, const Pose& pose);

}  // namespace pmloci::geometry::exact
