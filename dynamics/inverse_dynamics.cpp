#include "dynamics/inverse_dynamics.hpp"

#include <Eigen/LU>

#include "geometry/forward_kinematics.hpp"

namespace pmloci::dynamics {
namespace {

/// Wrench about the frame origin that body `b` needs for its motion: force m (a_c - g) at the
/// centre of mass, moment I_c alpha + omega x I_c omega + c_w x f (eqs. (5.6)-(5.10)).
Vector6 required_wrench(const RigidBodyInertia& in, const BodyMotion& b,
                        const Eigen::Vector3d& g) {
  const Eigen::Vector3d cw = b.R * in.com;
  const Eigen::Vector3d ac =
      b.acceleration + b.alpha.cross(cw) + b.omega.cross(b.omega.cross(cw));
  const Eigen::Matrix3d iw = b.R * in.inertia * b.R.transpose();
  const Eigen::Vector3d f = in.mass * (ac - g);
  Vector6 w;
  w << f, iw * b.alpha + b.omega.cross(iw * b.omega) + cw.cross(f);
  return w;
}

}  // namespace

Vector6 actuator_torques(const InertialModel& model, const Vector6& qd, const Vector6& qdd) {
  Vector6 tau;
  for (Eigen::Index a = 0; a < 6; ++a) {
    const ActuatorModel& act = model.actuators[static_cast<std::size_t>(a)];
    tau[a] = act.gear_ratio * act.gear_ratio * act.rotor_inertia * qdd[a] +
             act.coulomb * smooth_sign(qd[a], model.coulomb_velocity) + act.viscous * qd[a];
  }
  return tau;
}

InverseDynamics inverse_dynamics(const geometry::Mechanism& m, const InertialModel& model,
                                 const MechanismMotion& mo) {
  InverseDynamics out;
  out.reachable = mo.reachable;
  if (!mo.reachable) return out;
  Vector6 g = required_wrench(model.platform, mo.platform, model.gravity);
  out.sigma.resize(m.legs.size());
  for (std::size_t i = 0; i < m.legs.size(); ++i) {
    const LegMotion& lm = mo.legs[i];
    Eigen::Vector3d sigma = Eigen::Vector3d::Zero();
    for (std::size_t r = 0; r < kMembersPerLeg; ++r) {
      sigma += lm.members[r].H.transpose() *
               required_wrench(model.legs[i][r], lm.members[r], model.gravity);
    }
    out.sigma[i] = sigma;
    g += lm.rate_map.transpose() * sigma;
  }
  out.tau_mechanism = mo.J.transpose().partialPivLu().solve(g);
  out.tau_actuators = actuator_torques(model, mo.theta_dot, mo.theta_ddot);
  out.tau = out.tau_mechanism + out.tau_actuators;
  return out;
}

InverseDynamics inverse_dynamics(const geometry::Mechanism& m, const InertialModel& model,
                                 const PlatformState& state) {
  return inverse_dynamics(m, model, compute_motion(m, state));
}

namespace {

/// 6 x 6 spatial inertia about the frame origin, fixed-frame axes.
Matrix6 spatial_inertia(const RigidBodyInertia& in, const Eigen::Matrix3d& R) {
  const Eigen::Vector3d c = R * in.com;
  Eigen::Matrix3d cx;
  cx << 0.0, -c.z(), c.y(), c.z(), 0.0, -c.x(), -c.y(), c.x(), 0.0;
  const Eigen::Matrix3d ic = R * in.inertia * R.transpose();
  Matrix6 s;
  s.topLeftCorner<3, 3>() = in.mass * Eigen::Matrix3d::Identity();
  s.topRightCorner<3, 3>() = -in.mass * cx;
  s.bottomLeftCorner<3, 3>() = in.mass * cx;
  s.bottomRightCorner<3, 3>() = ic - in.mass * cx * cx;
  return s;
}

}  // namespace

TwistDynamics twist_dynamics(const geometry::Mechanism& m, const InertialModel& model,
                             const geometry::Pose& pose, const Vector6& twist) {
  TwistDynamics out;
  PlatformState st;
  st.pose = pose;
  st.velocity = twist.head<3>();
  st.angular_velocity = twist.tail<3>();
  out.motion = compute_motion(m, st);
  out.reachable = out.motion.reachable;
  if (!out.reachable) return out;
  out.J = out.motion.J;
  out.tau0 = inverse_dynamics(m, model, out.motion).tau;
  out.M = spatial_inertia(model.platform, pose.Q);
  for (std::size_t i = 0; i < m.legs.size(); ++i) {
    const LegMotion& lm = out.motion.legs[i];
    Eigen::Matrix3d ml = Eigen::Matrix3d::Zero();
    for (std::size_t r = 0; r < kMembersPerLeg; ++r) {
      const BodyMotion& b = lm.members[r];
      ml += b.H.transpose() * spatial_inertia(model.legs[i][r], b.R) * b.H;
    }
    out.M += lm.rate_map.transpose() * ml * lm.rate_map;
  }
  Vector6 rotor;
  for (Eigen::Index a = 0; a < 6; ++a) {
    const ActuatorModel& act = model.actuators[static_cast<std::size_t>(a)];
    rotor[a] = act.gear_ratio * act.gear_ratio * act.rotor_inertia;
  }
  out.M += out.J.transpose() * rotor.asDiagonal() * out.J;
  return out;
}

double kinetic_energy(const InertialModel& model, const MechanismMotion& mo) {
  auto body_energy = [](const RigidBodyInertia& in, const BodyMotion& b) {
    const Eigen::Vector3d cw = b.R * in.com;
    const Eigen::Vector3d vc = b.velocity + b.omega.cross(cw);
    const Eigen::Matrix3d iw = b.R * in.inertia * b.R.transpose();
    return 0.5 * in.mass * vc.squaredNorm() + 0.5 * b.omega.dot(iw * b.omega);
  };
  double t = body_energy(model.platform, mo.platform);
  for (std::size_t i = 0; i < mo.legs.size(); ++i) {
    for (std::size_t r = 0; r < kMembersPerLeg; ++r) {
      t += body_energy(model.legs[i][r], mo.legs[i].members[r]);
    }
  }
  for (Eigen::Index a = 0; a < 6; ++a) {
    const ActuatorModel& act = model.actuators[static_cast<std::size_t>(a)];
    t += 0.5 * act.gear_ratio * act.gear_ratio * act.rotor_inertia * mo.theta_dot[a] *
         mo.theta_dot[a];
  }
  return t;
}

double potential_energy(const InertialModel& model, const MechanismMotion& mo) {
  auto body = [&](const RigidBodyInertia& in, const BodyMotion& b) {
    return -in.mass * model.gravity.dot(b.origin + b.R * in.com);
  };
  double v = body(model.platform, mo.platform);
  for (std::size_t i = 0; i < mo.legs.size(); ++i) {
    for (std::size_t r = 0; r < kMembersPerLeg; ++r) {
      v += body(model.legs[i][r], mo.legs[i].members[r]);
    }
  }
  return v;
}

std::optional<PlatformState> platform_state_from_joints(const geometry::Mechanism& m,
                                                        const Vector6& theta,
                                                        const Vector6& theta_dot,
                                                        const Vector6& theta_ddot,
                                                        const geometry::Pose& guess) {
  const geometry::FkResult fk = geometry::solve_fk_newton(m, theta, guess);
  if (!fk.converged()) return std::nullopt;
  PlatformState st;
  st.pose = fk.pose;
  MechanismMotion mo = compute_motion(m, st);
  if (!mo.reachable) return std::nullopt;
  const Eigen::PartialPivLU<Matrix6> lu(mo.J);
  const Vector6 t = lu.solve(theta_dot);
  st.velocity = t.head<3>();
  st.angular_velocity = t.tail<3>();
  mo = compute_motion(m, st);  // theta_ddot at zero twist rate is J_dot t
  const Vector6 tdot = lu.solve(theta_ddot - mo.theta_ddot);
  st.acceleration = tdot.head<3>();
  st.angular_acceleration = tdot.tail<3>();
  return st;
}

}  // namespace pmloci::dynamics
