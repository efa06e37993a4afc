#pragma once
/// \file det_j_decision.hpp
/// Certified decisions of the sign of det J (eq. (2.29)) for the workspaces and regions of
/// loci/, which must never decide on the sign of a rounding error.
///
/// sign(det J) = sign(det of the actuated-line basis) * prod over legs of sign(det T_i) *
/// prod over actuated joints of sign(b_j) (J = -B^{-1} A, det A = det(basis) prod_i det T_i,
/// actuated_line_basis.hpp and geometry/exact/type2_predicate.hpp), with b_j = -l5 sin Dth3
/// (theta2), l1 sin Dth3 (theta3), l1 l5 sin Dth3 (delta_theta3), rho^2 (theta1) and det T_i =
/// sigma_i sin Dth3 / rho for two of theta2, theta3, delta_theta3 (sigma_i = -1 for {theta2,
/// theta3}, see geometry/exact/detail/leg_factors.hpp), 1 otherwise. So with sin Dth3 > 0 and
/// rho > 0 each leg contributes a fixed sign: +1 for {theta2, theta3} (thesis case 1) and every
/// leg with theta1 (case 2), -1 for {theta3, theta2}, ... (leg_det_j_sign()). det J is not
/// defined where a leg cannot close, where sin Dth3 = 0 (Type I) or rho = 0 (above the base).
///
/// loci/ does not depend on CGAL: interval_det_j_decider() encloses det(basis) and the leg
/// quantities with loci::Interval (outward rounding) and answers `undecided` when an enclosure
/// contains 0. An exact stage (geometry/exact/type2_predicate.hpp: Type2Predicate::sign_det_J)
/// is passed in as a DetJDeciderFactory by callers that link geometry_exact (the CLI).

#include <functional>

#include "geometry/mechanism.hpp"
#include "geometry/pose.hpp"
#include "loci/interval.hpp"

namespace pmloci::loci {

/// A decision of sign(det J) at one pose.
struct DetJDecision {
  enum class Status {
    decided,    ///< `sign` is certain (-1, 0 or +1; 0 = exactly singular, Type II)
    undecided,  ///< the enclosure contains 0 and no exact stage was available
    undefined,  ///< det J is not defined: a leg cannot close, sin Dth3 = 0 or rho = 0 (proven)
  };
  Status status = Status::undecided;
  int sign = 0;
  bool decided() const { return status == Status::decided; }
};

/// "decided", "undecided", "undefined".
const char* to_string(DetJDecision::Status s);

/// A certified decision of sign(det J) at a pose of one mechanism.
using DetJDecider = std::function<DetJDecision(const geometry::Pose&)>;
/// Makes the decider of a mechanism (sweeps build one per design).
using DetJDeciderFactory = std::function<DetJDecider(const geometry::Mechanism&)>;

/// The interval filter (see the file comment): decided when every enclosure excludes 0 (or
/// det(basis) is a point zero), else undecided. Takes the mechanism and the pose as the exact
/// values of their doubles. @throws std::invalid_argument unless the mechanism has 6 actuated
/// joints with a polynomial line basis.
DetJDecider interval_det_j_decider(const geometry::Mechanism& m);

/// The factory of interval_det_j_decider().
DetJDeciderFactory interval_det_j_factory();

/// Enclosure of det(actuated-line basis) over every position of the box [lo, hi] [m] at the
/// rotation Q (the exact values of its doubles). @throws std::invalid_argument as
/// interval_det_j_decider().
Interval det_basis_enclosure(const geometry::Mechanism& m, const Eigen::Vector3d& lo,
                             const Eigen::Vector3d& hi, const Eigen::Matrix3d& Q);

/// Sign (+1 or -1) that leg `leg` contributes to sign(det J) / sign(det basis) where
/// sin Dth3 > 0 and rho > 0 (see the file comment); +1 for a passive leg.
int leg_det_j_sign(const geometry::Leg& leg);

}  // namespace pmloci::loci
