#include "geometry/jacobians.hpp"

#include <array>
#include <cmath>
#include <limits>

#include <Eigen/LU>
#include <Eigen/SVD>

#include "geometry/check.hpp"

namespace pmloci::geometry {

Eigen::Vector3d joint_line_direction(const LegKinematics& k, Joint joint) {
  switch (joint) {
    case Joint::theta1:
      return k.u;
    case Joint::theta2:
      return k.n2;
    case Joint::theta3:
      return k.n3;
    case Joint::delta_theta3:
      return k.s;
  }
  return Eigen::Vector3d::Zero();
}

double joint_line_scale(const Leg& leg, const LegKinematics& k, Joint joint) {
  switch (joint) {
    case Joint::theta1:
      return k.rho * k.rho;  // +|u_i|^2 (4.32, corrected)
    case Joint::theta2:
      return -leg.l5 * k.sin_delta;  // (4.7)
    case Joint::theta3:
      return leg.l1 * k.sin_delta;  // (4.7)
    case Joint::delta_theta3:
      return leg.l1 * leg.l5 * k.sin_delta;  // (4.33)
  }
  return 0.0;
}

Row6 joint_rate_row(const Leg& leg, const LegKinematics& k, Joint joint) {
  const Eigen::Vector3d v = -joint_line_direction(k, joint) / joint_line_scale(leg, k, joint);
  Row6 row;
  row << v.transpose(), k.qb.cross(v).transpose();  // (2.29)
  return row;
}

Jacobians jacobians(const Mechanism& m, const InverseKinematics& ik) {
  PMLOCI_CHECK_ARG(ik.legs.size() == m.legs.size(),
                   "the IK has " << ik.legs.size() << " legs, the mechanism " << m.legs.size());
  PMLOCI_CHECK_ARG(ik.reachable, "the pose is not reachable (leg " << ik.failed_leg << ")");
  Jacobians out;
  out.rows = actuated_joints(m);
  const auto n = static_cast<Eigen::Index>(out.rows.size());
  out.A.resize(n, 6);
  out.J.resize(n, 6);
  out.B.resize(n);
  out.lines.reserve(out.rows.size());
  for (Eigen::Index r = 0; r < n; ++r) {
    const ActuatedJoint& aj = out.rows[static_cast<std::size_t>(r)];
    const Leg& leg = m.legs[static_cast<std::size_t>(aj.leg)];
    const LegKinematics& k = ik.legs[static_cast<std::size_t>(aj.leg)];
    const Eigen::Vector3d w = joint_line_direction(k, aj.joint);
    const double b = joint_line_scale(leg, k, aj.joint);
    out.A.row(r) << w.transpose(), k.qb.cross(w).transpose();  // (4.5), (4.30)
    out.B[r] = b;
    out.J.row(r) = -out.A.row(r) / b;  // J = -B^{-1} A
    out.lines.push_back(PluckerLine::through(k.P5, w));
  }
  if (n == 6) {
    const Eigen::Matrix<double, 6, 6> a = out.A;
    out.det_A = a.partialPivLu().determinant();
    out.det_B = out.B.prod();
    // det(-B^{-1} A) = det(A) / det(B) for a 6 x 6 (the sign (-1)^6 is +1).
    out.det_J = out.det_A / out.det_B;
  } else {
    out.det_A = out.det_B = out.det_J = std::numeric_limits<double>::quiet_NaN();
  }
  return out;
}

JacobianMatrix passive_jacobian(const Mechanism& m, const InverseKinematics& ik, Joint joint) {
  PMLOCI_CHECK_ARG(ik.legs.size() == m.legs.size(),
                   "the IK has " << ik.legs.size() << " legs, the mechanism " << m.legs.size());
  PMLOCI_CHECK_ARG(ik.reachable, "the pose is not reachable (leg " << ik.failed_leg << ")");
  JacobianMatrix jp(0, 6);
  for (std::size_t i = 0; i < m.legs.size(); ++i) {
    if (m.legs[i].actuated.empty()) continue;
    jp.conservativeResize(jp.rows() + 1, 6);
    jp.row(jp.rows() - 1) = joint_rate_row(m.legs[i], ik.legs[i], joint);
  }
  return jp;
}

double dexterity(const JacobianMatrix& J, double L) {
  PMLOCI_CHECK_ARG(L > 0.0 && std::isfinite(L),
                   "the characteristic length must be a finite number > 0 [m], got " << L);
  if (!J.allFinite()) return 0.0;  // Type I singularity: infinite rows
  JacobianMatrix jh = J;
  jh.rightCols<3>() /= L;
  const Eigen::JacobiSVD<JacobianMatrix> svd(jh);
  const Eigen::VectorXd& sigma = svd.singularValues();
  if (sigma.size() == 0 || sigma[0] == 0.0) return 0.0;
  return sigma[sigma.size() - 1] / sigma[0];
}

}  // namespace pmloci::geometry

namespace pmloci::geometry {

bool jacobian6(const Mechanism& m, const Pose& pose, Eigen::Matrix<double, 6, 6>& J,
               double& det_J) {
  Eigen::Index r = 0;
  // Slot 0 of every leg, then slot 1: the row order of actuated_joints().
  std::array<LegKinematics, 6> k;
  for (std::size_t i = 0; i < m.legs.size() && i < k.size(); ++i) {
    if (m.legs[i].actuated.empty()) continue;
    k[i] = solve_leg_ik(m.legs[i], pose);
    if (k[i].status != LegStatus::ok) return false;
  }
  for (std::size_t slot = 0; slot < 2; ++slot) {
    for (std::size_t i = 0; i < m.legs.size(); ++i) {
      const Leg& leg = m.legs[i];
      if (leg.actuated.size() <= slot) continue;
      PMLOCI_CHECK_ARG(r < 6, "the mechanism has more than 6 actuated joints");
      J.row(r++) = joint_rate_row(leg, k[i], leg.actuated[slot]);
    }
  }
  PMLOCI_CHECK_ARG(r == 6, "the mechanism has " << r << " actuated joints, 6 are needed");
  det_J = J.partialPivLu().determinant();
  return true;
}

}  // namespace pmloci::geometry
