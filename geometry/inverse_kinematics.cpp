#include "geometry/inverse_kinematics.hpp"

#include <cmath>

#include "geometry/check.hpp"
#include "geometry/tolerances.hpp"

namespace pmloci::geometry {

const char* to_string(LegStatus status) {
  switch (status) {
    case LegStatus::ok:
      return "ok";
    case LegStatus::too_short:
      return "too_short";
    case LegStatus::too_long:
      return "too_long";
    case LegStatus::above_base:
      return "above_base";
  }
  return "unknown";
}

LegKinematics solve_leg_ik(const Leg& leg, const Pose& pose) {
  LegKinematics k;
  k.qb = pose.Q * leg.platform;
  k.P0 = leg.base;
  k.P5 = pose.p + k.qb;
  k.s = k.P5 - leg.base;  // (2.1)
  k.M = k.s.norm();
  k.rho = std::hypot(k.s.x(), k.s.y());
  k.u = Eigen::Vector3d(k.s.y(), -k.s.x(), 0.0);
  k.P1 = k.P2 = k.P3 = k.P0;

  // Leg length limits: the stroke of (3.3) and the folded/stretched limits of (2.8).
  const double l1 = leg.l1, l5 = leg.l5;
  const double cos_delta = (k.M * k.M - l5 * l5 - l1 * l1) / (2.0 * l5 * l1);  // (2.9)
  if (k.M < leg.min_length() || cos_delta < -1.0 - kStretchTolerance) {
    k.status = LegStatus::too_short;
    return k;
  }
  if (k.M > leg.max_length() || cos_delta > 1.0 + kStretchTolerance) {
    k.status = LegStatus::too_long;
    return k;
  }
  if (k.rho < kAboveBaseTolerance) {  // (2.5), (4.24): theta_i1 undefined
    k.status = LegStatus::above_base;
    return k;
  }

  // theta_i1 from (2.6)-(2.7): sin = -s_x / rho, cos = s_y / rho (branch (2.5)).
  const double s1 = -k.s.x() / k.rho, c1 = k.s.y() / k.rho;
  k.theta1 = std::atan2(s1, c1);

  // Delta theta_i3 in [0, pi] (2.9)-(2.10).
  k.cos_delta = std::fmax(-1.0, std::fmin(1.0, cos_delta));
  k.sin_delta = std::sqrt(std::fmax(0.0, 1.0 - k.cos_delta * k.cos_delta));
  k.delta_theta3 = std::atan2(k.sin_delta, k.cos_delta);

  // theta_i2 from (2.14) with s'_i = Q_i1^T s_i = (0, rho, s_z) (2.11); the positive factor
  // 1 / |s_i|^2 does not change atan2.
  const double a = l1 * k.cos_delta + l5, c = l1 * k.sin_delta;
  const double sy = k.rho, sz = k.s.z();
  const double m2 = k.M * k.M;
  const double c2 = (a * sy + c * sz) / m2, s2 = (-c * sy + a * sz) / m2;
  k.theta2 = std::atan2(s2, c2);
  k.theta3 = k.theta2 + k.delta_theta3;
  // cos, sin of theta_i3 = theta_i2 + Delta theta_i3 by the addition formulas.
  const double c3 = c2 * k.cos_delta - s2 * k.sin_delta, s3 = s2 * k.cos_delta + c2 * k.sin_delta;
  k.n2 = Eigen::Vector3d(-s1 * c3, c1 * c3, s3);  // Q_i1 Q_i3 j (4.3)
  k.n3 = Eigen::Vector3d(-s1 * c2, c1 * c2, s2);  // Q_i1 Q_i2 j (4.4), n_i of (3.5)
  k.P1 = k.P0 + l1 * k.n2;
  k.P2 = k.P0 + leg.l2 * k.n3;
  k.P3 = k.P2 + l1 * k.n2;
  return k;
}

InverseKinematics solve_ik(const Mechanism& m, const Pose& pose) {
  InverseKinematics ik;
  ik.legs.reserve(m.legs.size());
  ik.reachable = true;
  for (std::size_t i = 0; i < m.legs.size(); ++i) {
    ik.legs.push_back(solve_leg_ik(m.legs[i], pose));
    if (ik.legs.back().status != LegStatus::ok && ik.reachable) {
      ik.reachable = false;
      ik.failed_leg = static_cast<int>(i);
    }
  }
  if (ik.reachable) {
    const std::vector<ActuatedJoint> rows = actuated_joints(m);
    ik.actuated.resize(static_cast<Eigen::Index>(rows.size()));
    for (std::size_t r = 0; r < rows.size(); ++r) {
      ik.actuated[static_cast<Eigen::Index>(r)] = joint_value(ik.legs[rows[r].leg], rows[r].joint);
    }
  }
  return ik;
}

double joint_value(const LegKinematics& k, Joint joint) {
  switch (joint) {
    case Joint::theta1:
      return k.theta1;
    case Joint::theta2:
      return k.theta2;
    case Joint::theta3:
      return k.theta3;
    case Joint::delta_theta3:
      return k.delta_theta3;
  }
  return 0.0;
}

Eigen::Vector3d leg_vector_from_angles(const Leg& leg, double theta1, double theta2,
                                       double theta3) {
  // (2.4) = (2.32): s_i = Q_i1 (l1 (0, c3, s3) + l5 (0, c2, s2)).
  const double y = leg.l1 * std::cos(theta3) + leg.l5 * std::cos(theta2);
  const double z = leg.l1 * std::sin(theta3) + leg.l5 * std::sin(theta2);
  return Eigen::Vector3d(-std::sin(theta1) * y, std::cos(theta1) * y, z);
}

}  // namespace pmloci::geometry
