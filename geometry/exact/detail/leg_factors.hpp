#pragma once
/// \file leg_factors.hpp
/// Signs of the leg factors det T_i relating det(A) of jacobians.hpp to det of the polynomial
/// basis (see type2_predicate.hpp). Internal to geometry/exact.

#include "geometry/mechanism.hpp"

namespace pmloci::geometry::exact::detail {

/// Sign of det T_i when sin Delta theta_i3 > 0 for a leg whose two actuated lines span the
/// pencil in Delta_i ({theta2, theta3}: -sin / rho; {theta2, dtheta3}: -l5 sin / rho;
/// {theta3, dtheta3}: +l1 sin / rho; the opposite for the other order), and 0 for the legs
/// whose factor is 1 (theta1 involved, or a single actuated joint).
inline int pencil_order_sign(const Leg& leg) {
  if (leg.actuated.size() != 2) return 0;
  const Joint a = leg.actuated[0], b = leg.actuated[1];
  if (a == Joint::theta1 || b == Joint::theta1) return 0;
  if (a == Joint::theta2 && b == Joint::theta3) return -1;
  if (a == Joint::theta3 && b == Joint::theta2) return 1;
  if (a == Joint::theta2 && b == Joint::delta_theta3) return -1;
  if (a == Joint::delta_theta3 && b == Joint::theta2) return 1;
  if (a == Joint::theta3 && b == Joint::delta_theta3) return 1;
  return -1;  // {delta_theta3, theta3}
}

}  // namespace pmloci::geometry::exact::detail
