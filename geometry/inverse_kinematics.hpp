#pragma once
/// \file inverse_kinematics.hpp
/// Inverse kinematics of the five-bar legs. Source: thesis, section 2.1, eqs. (2.1)-(2.14).
///
/// Branch rules: theta_i1 is chosen so that l_i1 cos theta_i3 + l_i5 cos theta_i2 > 0
/// (eq. (2.5)), i.e. the leg plane faces P_i5; Delta theta_i3 in [0, pi] (eq. (2.10), the
/// parallelogram allows only sin Delta theta_i3 >= 0). theta_i1 is in (-pi, pi], theta_i2 in
/// (-pi, pi], theta_i3 = theta_i2 + Delta theta_i3.
///
/// Leg points (fixed frame R): P_i1 = P_i0 + l1 Q_i1 (0, cos th3, sin th3) (end of the link l1),
/// P_i2 = P_i0 + l2 Q_i1 (0, cos th2, sin th2), P_i3 = P_i2 + (P_i1 - P_i0) (parallelogram
/// corner on the distal link), P_i5 = p + Q b_i.

#include <array>
#include <vector>

#include <Eigen/Core>

#include "geometry/mechanism.hpp"
#include "geometry/pose.hpp"

namespace pmloci::geometry {

/// Why a leg cannot reach (a geometric outcome, not an error).
enum class LegStatus {
  ok,
  too_short,   ///< M_i < l5 - l2 + xi1 (eq. (3.3)) or below the folded length |l5 - l1| (2.8)
  too_long,    ///< M_i > l5 + l1 - xi2 (eq. (3.3))
  above_base,  ///< P_i5 exactly above P_i0: s_ix = s_iy = 0, theta_i1 undefined (2.5), (4.24)
};
/// "ok", "too_short", "too_long", "above_base".
const char* to_string(LegStatus status);

/// Inverse kinematics of one leg with the intermediate quantities later modules use.
struct LegKinematics {
  LegStatus status = LegStatus::ok;
  /// s_i = p + Q b_i - p_i0, fixed frame [m] (eq. (2.1)).
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  /// Q b_i: platform attachment from C, fixed frame [m].
  Eigen::Vector3d qb = Eigen::Vector3d::Zero();
  /// M_i = |s_i| [m] (eq. (2.8)).
  double M = 0.0;
  /// rho_i = sqrt(s_ix^2 + s_iy^2) = |u_i| = l1 cos th3 + l5 cos th2 [m] (eqs. (2.5), (2.23)).
  double rho = 0.0;
  /// Joint angles [rad]; meaningful only when status == ok.
  double theta1 = 0.0, theta2 = 0.0, theta3 = 0.0, delta_theta3 = 0.0;
  /// sin and cos of Delta theta_i3 (eqs. (2.9), (2.10)).
  double cos_delta = 0.0, sin_delta = 0.0;
  /// u_i = (s_iy, -s_ix, 0): normal of the leg plane Delta_i, along +i' (eq. (2.25)).
  Eigen::Vector3d u = Eigen::Vector3d::Zero();
  /// n_i2 = Q_i1 Q_i3 j (unit, along link l1) and n_i3 = Q_i1 Q_i2 j (unit, along links l2, l5)
  /// (eqs. (4.3), (4.4)); n_i3 is also n_i of eq. (3.5).
  Eigen::Vector3d n2 = Eigen::Vector3d::Zero(), n3 = Eigen::Vector3d::Zero();
  /// Leg points P_i0, P_i1, P_i2, P_i3, P_i5 in the fixed frame [m] (see the file comment).
  Eigen::Vector3d P0, P1, P2, P3, P5;
};

/// Inverse kinematics of the whole mechanism, every leg (passive legs included).
struct InverseKinematics {
  std::vector<LegKinematics> legs;
  /// True when every leg has status ok.
  bool reachable = false;
  /// Index of the first leg that failed, or -1.
  int failed_leg = -1;
  /// The actuated joint values [rad] in the order of actuated_joints(); valid if reachable.
  Eigen::VectorXd actuated;
};

/// IK of leg `leg` at `pose`. Source: eqs. (2.1), (2.6)-(2.7), (2.9)-(2.10), (2.14).
LegKinematics solve_leg_ik(const Leg& leg, const Pose& pose);

/// IK of every leg at `pose`. Unreachable poses are results (status per leg), not errors.
InverseKinematics solve_ik(const Mechanism& m, const Pose& pose);

/// Value [rad] of joint `joint` in a solved leg.
double joint_value(const LegKinematics& k, Joint joint);

/// s_i of a leg from its three joint angles [rad] (eq. (2.4) = (2.32)).
Eigen::Vector3d leg_vector_from_angles(const Leg& leg, double theta1, double theta2,
                                       double theta3);

}  // namespace pmloci::geometry
