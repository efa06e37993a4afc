#pragma once
// Inertial models and seeded random states shared by the dynamics tests.

#include <random>
#include <string>
#include <vector>

#include "dynamics/inertial_model.hpp"
#include "dynamics/inertial_model_io.hpp"
#include "dynamics/motion.hpp"
#include "geometry/mechanism_io.hpp"
#include "tests/geometry/test_mechanisms.hpp"

namespace pmloci::test {

/// The bundled prototype with its (invented) dynamics block.
inline std::string dynamics_prototype_path() { return mechanism_path("prototype_dynamics.json"); }

inline dynamics::InertialModel prototype_inertial_model(const geometry::Mechanism& m) {
  const geometry::Mechanism proto = geometry::load_mechanism(dynamics_prototype_path());
  dynamics::InertialModel model = *dynamics::load_inertial_model(dynamics_prototype_path(), proto);
  model.legs.resize(m.legs.size(), model.legs.front());
  model.actuators.assign(static_cast<std::size_t>(m.actuated_count()), model.actuators.front());
  return model;
}

/// A random rigid body: mass in [0.1, 2] kg, centre of mass within 0.2 m, a full (rotated)
/// inertia tensor with principal moments obeying the triangle inequality.
inline dynamics::RigidBodyInertia random_body(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  dynamics::RigidBodyInertia b;
  b.mass = 1.05 + 0.95 * u(rng);
  b.com = 0.2 * Eigen::Vector3d(u(rng), u(rng), u(rng));
  const Eigen::Vector3d d = (0.01 + 0.005 * Eigen::Vector3d(u(rng), u(rng), u(rng)).array()).matrix();
  const Eigen::Matrix3d r =
      Eigen::Quaterniond(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized())
          .toRotationMatrix();
  b.inertia = r * d.asDiagonal() * r.transpose();
  b.inertia = 0.5 * (b.inertia + b.inertia.transpose()).eval();
  return b;
}

/// A random inertial model: every leg and member different, random actuators.
inline dynamics::InertialModel random_inertial_model(const geometry::Mechanism& m, unsigned seed,
                                                     bool gravity, bool friction) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  dynamics::InertialModel model;
  model.legs.resize(m.legs.size());
  for (auto& leg : model.legs) {
    for (auto& body : leg) body = random_body(rng);
  }
  model.platform = random_body(rng);
  for (int a = 0; a < m.actuated_count(); ++a) {
    dynamics::ActuatorModel act;
    act.rotor_inertia = 1e-5 * (1.0 + u(rng));
    act.gear_ratio = 20.0 + 80.0 * u(rng);
    act.coulomb = friction ? 0.1 + u(rng) : 0.0;
    act.viscous = friction ? 0.01 + 0.1 * u(rng) : 0.0;
    model.actuators.push_back(act);
  }
  model.gravity = gravity ? Eigen::Vector3d(0.3, -0.2, -9.81) : Eigen::Vector3d::Zero();
  model.coulomb_velocity = 0.05;
  return model;
}

/// Seeded random platform states at reachable poses (margins of PoseSamplerOptions), twist
/// components up to 0.5 m/s and 1 rad/s, twist rates up to 3 m/s^2 and 6 rad/s^2.
inline std::vector<dynamics::PlatformState> random_states(const geometry::Mechanism& m,
                                                          unsigned seed, int count) {
  PoseSamplerOptions o;
  o.min_sin_delta = 0.15;
  o.min_rho = 0.05;
  const std::vector<geometry::Pose> poses = random_reachable_poses(m, seed, count, o);
  std::mt19937 rng(seed + 17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto vec = [&](double s) { return Eigen::Vector3d(s * u(rng), s * u(rng), s * u(rng)); };
  std::vector<dynamics::PlatformState> states;
  for (const geometry::Pose& pose : poses) {
    dynamics::PlatformState st;
    st.pose = pose;
    st.velocity = vec(0.5);
    st.angular_velocity = vec(1.0);
    st.acceleration = vec(3.0);
    st.angular_acceleration = vec(6.0);
    states.push_back(st);
  }
  return states;
}

/// Relative distance |a - b| / max(|a|, |b|, floor).
inline double relative_error(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                             double floor = 1e-300) {
  return (a - b).norm() / std::max({a.norm(), b.norm(), floor});
}

}  // namespace pmloci::test
