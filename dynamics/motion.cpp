#include "dynamics/motion.hpp"

#include "geometry/check.hpp"

namespace pmloci::dynamics {

Vector6 PlatformState::twist() const {
  Vector6 t;
  t << velocity, angular_velocity;
  return t;
}

Vector6 PlatformState::twist_rate() const {
  Vector6 t;
  t << acceleration, angular_acceleration;
  return t;
}

double joint_component(const Eigen::Vector3d& leg_joints, geometry::Joint joint) {
  switch (joint) {
    case geometry::Joint::theta1:
      return leg_joints[0];
    case geometry::Joint::theta2:
      return leg_joints[1];
    case geometry::Joint::theta3:
      return leg_joints[2];
    case geometry::Joint::delta_theta3:
      return leg_joints[2] - leg_joints[1];
  }
  return 0.0;
}

namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

/// Leg joint rates and accelerations from the motion of P_i5 (eqs. (2.4), (2.12) differentiated
/// in the polar form s_i = rho e1 + z k, e1 = Rz(theta_i1) j).
void leg_rates(const geometry::Leg& leg, const PlatformState& st, LegMotion& lm) {
  const geometry::LegKinematics& k = lm.ik;
  const Eigen::Vector3d& w = st.angular_velocity;
  const Eigen::Vector3d sd = st.velocity + w.cross(k.qb);
  const Eigen::Vector3d sdd =
      st.acceleration + st.angular_acceleration.cross(k.qb) + w.cross(w.cross(k.qb));
  const double c1 = std::cos(k.theta1), s1 = std::sin(k.theta1);
  const double c2 = k.n3.y() * c1 - k.n3.x() * s1, s2 = k.n3.z();  // cos, sin theta_i2
  const double c3 = k.n2.y() * c1 - k.n2.x() * s1, s3 = k.n2.z();  // cos, sin theta_i3
  const Eigen::Vector3d e1(-s1, c1, 0.0), e1p(-c1, -s1, 0.0);
  const double rho = k.rho, l1 = leg.l1, l5 = leg.l5;
  const double det = l1 * l5 * k.sin_delta;  // det of d(rho, z)/d(theta2, theta3)
  Eigen::Matrix2d inv;
  inv << l1 * c3, l1 * s3, -l5 * c2, -l5 * s2;
  inv /= det;

  const double q1d = sd.dot(e1p) / rho, rhod = sd.dot(e1);
  const Eigen::Vector2d q23d = inv * Eigen::Vector2d(rhod, sd.z());
  const double q1dd = (sdd.dot(e1p) - 2.0 * rhod * q1d) / rho;
  const double rhodd = sdd.dot(e1) + rho * q1d * q1d;
  const Eigen::Vector2d rhs(rhodd + l5 * c2 * q23d[0] * q23d[0] + l1 * c3 * q23d[1] * q23d[1],
                            sdd.z() + l5 * s2 * q23d[0] * q23d[0] + l1 * s3 * q23d[1] * q23d[1]);
  const Eigen::Vector2d q23dd = inv * rhs;
  lm.q << k.theta1, k.theta2, k.theta3;
  lm.qd << q1d, q23d;
  lm.qdd << q1dd, q23dd;

  // rate_map = L S with s_dot = S t, S = [1, -[Q b_i]x].
  Eigen::Matrix<double, 3, 3> L;
  L.row(0) = e1p.transpose() / rho;
  L.row(1) = inv(0, 0) * e1.transpose() + inv(0, 1) * Eigen::RowVector3d::UnitZ();
  L.row(2) = inv(1, 0) * e1.transpose() + inv(1, 1) * Eigen::RowVector3d::UnitZ();
  lm.rate_map.leftCols<3>() = L;
  lm.rate_map.rightCols<3>() = -L * skew(k.qb);
}

void member_motion(const LegMotion& lm, std::array<BodyMotion, kMembersPerLeg>& b) {
  const geometry::LegKinematics& k = lm.ik;
  const double c1 = std::cos(lm.q[0]), s1 = std::sin(lm.q[0]);
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ(), xp(c1, s1, 0.0), e1(-s1, c1, 0.0);
  const Eigen::Vector3d& n2 = k.n2;  // along III and IV (theta_i3)
  const Eigen::Vector3d& n3 = k.n3;  // along II and V (theta_i2)
  const double q1d = lm.qd[0], q1dd = lm.qdd[0];

  auto rotating = [&](BodyMotion& body, const Eigen::Vector3d& n, double qd, double qdd) {
    body.R.col(0) = xp;
    body.R.col(1) = n;
    body.R.col(2) = xp.cross(n);
    body.omega = q1d * z + qd * xp;
    body.alpha = q1dd * z + qdd * xp + qd * q1d * e1;  // d x'/dt = theta1_dot z x x' = theta1_dot e1
  };
  BodyMotion& I = b[0];
  I.R.col(0) = xp;
  I.R.col(1) = e1;
  I.R.col(2) = z;
  I.omega = q1d * z;
  I.alpha = q1dd * z;
  rotating(b[1], n3, lm.qd[1], lm.qdd[1]);  // II
  rotating(b[2], n2, lm.qd[2], lm.qdd[2]);  // III
  rotating(b[3], n2, lm.qd[2], lm.qdd[2]);  // IV
  rotating(b[4], n3, lm.qd[1], lm.qdd[1]);  // V
  for (int r = 0; r < 3; ++r) {
    b[static_cast<std::size_t>(r)].origin = k.P0;
    b[static_cast<std::size_t>(r)].velocity.setZero();
    b[static_cast<std::size_t>(r)].acceleration.setZero();
  }
  // IV: origin P_i2 on member II; V: origin P_i1 on member III.
  auto carried = [](BodyMotion& body, const BodyMotion& carrier, const Eigen::Vector3d& origin,
                    const Eigen::Vector3d& r) {
    body.origin = origin;
    body.velocity = carrier.omega.cross(r);
    body.acceleration = carrier.alpha.cross(r) + carrier.omega.cross(carrier.omega.cross(r));
  };
  const Eigen::Vector3d r2 = k.P2 - k.P0, r1 = k.P1 - k.P0;
  carried(b[3], b[1], k.P2, r2);
  carried(b[4], b[2], k.P1, r1);

  // H: twist of the origin per unit (theta1, theta2, theta3) rate.
  for (int r = 0; r < kMembersPerLeg; ++r) {
    BodyMotion& body = b[static_cast<std::size_t>(r)];
    body.H.setZero();
    body.H.block<3, 1>(0, 0) = z.cross(body.origin - k.P0);
    body.H.block<3, 1>(3, 0) = z;
  }
  b[1].H.block<3, 1>(3, 1) = xp;
  b[2].H.block<3, 1>(3, 2) = xp;
  b[3].H.block<3, 1>(0, 1) = xp.cross(r2);
  b[3].H.block<3, 1>(3, 2) = xp;
  b[4].H.block<3, 1>(3, 1) = xp;
  b[4].H.block<3, 1>(0, 2) = xp.cross(r1);
}

}  // namespace

MechanismMotion compute_motion(const geometry::Mechanism& m, const PlatformState& st) {
  PMLOCI_CHECK_ARG(m.actuated_count() == 6,
                   "the dynamics needs 6 actuated joints, the mechanism has " << m.actuated_count());
  MechanismMotion out;
  out.legs.resize(m.legs.size());
  out.reachable = true;
  for (std::size_t i = 0; i < m.legs.size(); ++i) {
    LegMotion& lm = out.legs[i];
    lm.ik = geometry::solve_leg_ik(m.legs[i], st.pose);
    if (lm.ik.status != geometry::LegStatus::ok || !(lm.ik.sin_delta > 0.0)) {
      out.reachable = false;
      out.failed_leg = static_cast<int>(i);
      return out;
    }
    leg_rates(m.legs[i], st, lm);
    member_motion(lm, lm.members);
  }
  BodyMotion& pf = out.platform;
  pf.R = st.pose.Q;
  pf.origin = st.pose.p;
  pf.velocity = st.velocity;
  pf.acceleration = st.acceleration;
  pf.omega = st.angular_velocity;
  pf.alpha = st.angular_acceleration;

  Eigen::Index row = 0;
  for (std::size_t slot = 0; slot < 2; ++slot) {
    for (std::size_t i = 0; i < m.legs.size(); ++i) {
      const geometry::Leg& leg = m.legs[i];
      if (leg.actuated.size() <= slot) continue;
      const LegMotion& lm = out.legs[i];
      const geometry::Joint j = leg.actuated[slot];
      if (j == geometry::Joint::delta_theta3) {
        out.J.row(row) = lm.rate_map.row(2) - lm.rate_map.row(1);
      } else {
        out.J.row(row) = lm.rate_map.row(static_cast<Eigen::Index>(j));
      }
      out.theta[row] = joint_component(lm.q, j);
      out.theta_dot[row] = joint_component(lm.qd, j);
      out.theta_ddot[row] = joint_component(lm.qdd, j);
      ++row;
    }
  }
  return out;
}

}  // namespace pmloci::dynamics
