// Virtual-work inverse dynamics (eq. (5.13) as corrected) against the independent Lagrange
// equations (dual-number derivatives of the energy), the power balance and finite differences.

#include "dynamics/inverse_dynamics.hpp"

#include <gtest/gtest.h>

#include "dynamics/lagrange_dynamics.hpp"
#include "geometry/jacobians.hpp"
#include "tests/dynamics/test_dynamics.hpp"

namespace pmloci::test {
namespace {

using dynamics::InertialModel;
using dynamics::PlatformState;
using geometry::Joint;

/// Oracle: Lagrange's equations (lagrange_dynamics.hpp) at every state; <= 1e-9 relative.
void expect_agreement(const geometry::Mechanism& m, const InertialModel& model, unsigned seed,
                      int count, const std::string& what) {
  const std::vector<PlatformState> states = random_states(m, seed, count);
  ASSERT_EQ(static_cast<int>(states.size()), count) << what;
  double worst = 0.0;
  for (const PlatformState& st : states) {
    const dynamics::InverseDynamics vw = dynamics::inverse_dynamics(m, model, st);
    ASSERT_TRUE(vw.reachable);
    const dynamics::Vector6 lg = dynamics::lagrange_inverse_dynamics(m, model, st);
    worst = std::max(worst, relative_error(vw.tau, lg));
  }
  EXPECT_LE(worst, 1e-9) << what << ", seed " << seed;
}

TEST(InverseDynamics, VirtualWorkEqualsLagrangeOnEveryBundledMechanism) {
  unsigned seed = 100;
  for (const std::string& file : bundled_mechanisms()) {
    const geometry::Mechanism m = geometry::load_mechanism(mechanism_path(file));
    for (const bool gravity : {false, true}) {
      for (const bool friction : {false, true}) {
        InertialModel model = prototype_inertial_model(m);
        model.gravity = gravity ? Eigen::Vector3d(0, 0, -9.81) : Eigen::Vector3d::Zero();
        if (!friction) {
          for (auto& a : model.actuators) a.coulomb = a.viscous = 0.0;
        }
        expect_agreement(m, model, ++seed, 100,
                         file + (gravity ? " gravity" : " no gravity") +
                             (friction ? " friction" : " no friction"));
      }
    }
  }
}

TEST(InverseDynamics, VirtualWorkEqualsLagrangeForAnyGeometryInertiaAndActuation) {
  // Full inertia tensors, centres of mass off every axis, every leg different, case 1, case 2
  // and mixed actuations (the virtual-work formulation needs only the square J of the actuated
  // joints).
  const std::vector<std::vector<Joint>> actuations = {{Joint::theta2, Joint::theta3},
                                                      {Joint::theta1, Joint::delta_theta3},
                                                      {Joint::theta1, Joint::theta2},
                                                      {Joint::theta1, Joint::theta3},
                                                      {Joint::theta2, Joint::delta_theta3}};
  unsigned seed = 300;
  for (const auto& act : actuations) {
    const geometry::Mechanism m = asymmetric_mechanism(act);
    for (const bool gravity : {false, true}) {
      const InertialModel model = random_inertial_model(m, ++seed, gravity, gravity);
      expect_agreement(m, model, ++seed, 100,
                       geometry::to_string(act[0]) + "," + geometry::to_string(act[1]));
    }
  }
}

TEST(InverseDynamics, MixedActuationPerLeg) {
  geometry::Mechanism m = asymmetric_mechanism();
  m.legs[0].actuated = {Joint::theta1, Joint::delta_theta3};
  m.legs[2].actuated = {Joint::theta3, Joint::theta1};
  const InertialModel model = random_inertial_model(m, 41, true, true);
  expect_agreement(m, model, 42, 100, "mixed per leg");
}

TEST(InverseDynamics, PowerBalanceAndMassMatrix) {
  // Oracles: (a) tau . theta_dot = dE/dt + friction power with dE/dt = t^T M t_dot +
  // 1/2 t^T M_dot t + dV/dt, by central differences of the energy along the motion; (b) the
  // kinetic energy of the Lagrange code equals 1/2 t^T M_t t; (c) M_t = d tau / d t_dot.
  const geometry::Mechanism m = asymmetric_mechanism();
  const InertialModel model = random_inertial_model(m, 7, true, true);
  const std::vector<PlatformState> states = random_states(m, 8, 30);
  ASSERT_EQ(states.size(), 30u);
  for (const PlatformState& st : states) {
    const dynamics::TwistDynamics td =
        dynamics::twist_dynamics(m, model, st.pose, st.twist());
    ASSERT_TRUE(td.reachable);
    const dynamics::Vector6 t = st.twist();
    const dynamics::Energy e = dynamics::lagrange_energy(m, model, st);
    EXPECT_NEAR(0.5 * t.dot(td.M * t), e.kinetic, 1e-11 * (1.0 + e.kinetic));
    const dynamics::MechanismMotion mo = dynamics::compute_motion(m, st);
    EXPECT_NEAR(dynamics::kinetic_energy(model, mo), e.kinetic, 1e-11 * (1.0 + e.kinetic));
    EXPECT_NEAR(dynamics::potential_energy(model, mo), e.potential, 1e-11 * (1.0 + std::abs(e.potential)));

    const dynamics::InverseDynamics id = dynamics::inverse_dynamics(m, model, st);
    EXPECT_LE(relative_error(td.J.transpose() * (id.tau - td.tau0), td.M * st.twist_rate()), 1e-10);

    // Energy along the exact trajectory through st: p(h) = p + h v + h^2/2 a,
    // Q(h) = exp(h w + h^2/2 alpha) Q (second-order accurate), twist(h) = t + h t_dot.
    auto energy_at = [&](double h) {
      PlatformState s = st;
      s.pose.p = st.pose.p + h * st.velocity + 0.5 * h * h * st.acceleration;
      s.pose.Q = geometry::rotation_exp(h * st.angular_velocity +
                                        0.5 * h * h * st.angular_acceleration) *
                 st.pose.Q;
      s.velocity = st.velocity + h * st.acceleration;
      s.angular_velocity = st.angular_velocity + h * st.angular_acceleration;
      const dynamics::Energy en = dynamics::lagrange_energy(m, model, s);
      return en.kinetic + en.potential;
    };
    const double h = 1e-5;
    const double de_dt = (energy_at(h) - energy_at(-h)) / (2 * h);
    double friction_power = 0.0;
    for (Eigen::Index a = 0; a < 6; ++a) {
      const auto& act = model.actuators[static_cast<std::size_t>(a)];
      const double qd = mo.theta_dot[a];
      friction_power += (act.coulomb * dynamics::smooth_sign(qd, model.coulomb_velocity) +
                         act.viscous * qd) * qd;
    }
    const double power = id.tau.dot(mo.theta_dot);
    EXPECT_NEAR(power, de_dt + friction_power, 1e-6 * (1.0 + std::abs(power)));
  }
}

TEST(InverseDynamics, JointTrajectoryGivesThePlatformState) {
  // Oracle: the platform state through IK and the kinematics gives back the joint state.
  // Well-conditioned states only (dexterity >= 0.05): t = J^{-1} theta_dot amplifies rounding
  // by the condition number of J.
  const geometry::Mechanism m = geometry::load_mechanism(dynamics_prototype_path());
  int tested = 0;
  for (const PlatformState& st : random_states(m, 9, 60)) {
    const dynamics::MechanismMotion mo = dynamics::compute_motion(m, st);
    if (geometry::dexterity(mo.J, m.characteristic_length) < 0.05) continue;
    ++tested;
    geometry::Pose guess = st.pose;
    guess.p += Eigen::Vector3d(0.002, -0.001, 0.001);
    const auto back = dynamics::platform_state_from_joints(m, mo.theta, mo.theta_dot,
                                                           mo.theta_ddot, guess);
    ASSERT_TRUE(back.has_value());
    EXPECT_LE((back->pose.p - st.pose.p).norm(), 1e-9);
    EXPECT_LE(relative_error(back->twist(), st.twist()), 1e-8);
    EXPECT_LE(relative_error(back->twist_rate(), st.twist_rate()), 1e-7);
  }
  EXPECT_GE(tested, 10);
}

TEST(InverseDynamics, SymmetricLegsGiveSymmetricTorques) {
  // Oracle: the 120-degree symmetry of the equilateral family (first optimum of Table 3.2,
  // exact symmetric vectors; Table 3.1's vectors are rounded to 1e-3 mm): rotating the state by
  // 120 degrees about z permutes the legs (1 -> 2 -> 3), so the torques are permuted.
  const geometry::Mechanism m =
      geometry::load_mechanism(mechanism_path("optimum_1_constant_orientation_table_3_2.json"));
  InertialModel model = prototype_inertial_model(m);
  model.gravity = Eigen::Vector3d(0, 0, -9.81);
  const Eigen::Matrix3d rz = Eigen::AngleAxisd(2 * M_PI / 3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  int compared = 0;
  for (const PlatformState& st : random_states(m, 10, 20)) {
    PlatformState r = st;
    r.pose.p = rz * st.pose.p;
    r.pose.Q = rz * st.pose.Q * rz.transpose();
    r.velocity = rz * st.velocity;
    r.angular_velocity = rz * st.angular_velocity;
    r.acceleration = rz * st.acceleration;
    r.angular_acceleration = rz * st.angular_acceleration;
    const dynamics::InverseDynamics a = dynamics::inverse_dynamics(m, model, st);
    const dynamics::InverseDynamics b = dynamics::inverse_dynamics(m, model, r);
    if (!a.reachable || !b.reachable) continue;
    ++compared;
    // Legs sit at -60, +60, 180 deg: rotating by +120 deg maps leg 1 -> 2, 2 -> 3, 3 -> 1.
    for (int slot = 0; slot < 2; ++slot) {
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(b.tau[3 * slot + (i + 1) % 3], a.tau[3 * slot + i], 1e-9 * (1 + a.tau.norm()));
      }
    }
  }
  EXPECT_GE(compared, 10);
}

}  // namespace
}  // namespace pmloci::test
