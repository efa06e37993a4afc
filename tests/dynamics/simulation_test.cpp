// Plant (forward dynamics, RK4) and the DCCL closed loop (section 5.3.1).
#include "dynamics/simulation.hpp"

#include <gtest/gtest.h>

#include <iostream>

#include "dynamics/inverse_dynamics.hpp"
#include "tests/dynamics/test_dynamics.hpp"

namespace pmloci::test {
namespace {

dynamics::PlantState start_state(const geometry::Mechanism& m) {
  dynamics::PlantState x;
  x.p = Eigen::Vector3d(0.02, -0.01, 0.35);
  x.q = Eigen::Quaterniond(geometry::rotation_from_euler({0.1, 0.05, -0.05}));
  x.twist << 0.05, -0.04, 0.03, 0.2, -0.1, 0.15;
  EXPECT_TRUE(dynamics::compute_motion(m, x.platform()).reachable);
  return x;
}

TEST(Simulation, ForwardDynamicsInvertsTheInverseDynamics) {
  // Oracle: inverse dynamics (virtual work) of the computed twist rate gives back tau.
  const geometry::Mechanism m = asymmetric_mechanism();
  const dynamics::InertialModel model = random_inertial_model(m, 31, true, true);
  for (const dynamics::PlatformState& st : random_states(m, 32, 50)) {
    dynamics::PlantState x;
    x.p = st.pose.p;
    x.q = Eigen::Quaterniond(st.pose.Q);
    x.twist = st.twist();
    const dynamics::Vector6 tau = dynamics::Vector6::Random();
    dynamics::Vector6 tdot;
    ASSERT_TRUE(dynamics::forward_dynamics(m, model, x, tau, tdot));
    EXPECT_LE(relative_error(dynamics::inverse_dynamics(m, model, x.platform(tdot)).tau, tau), 1e-10);
  }
}

TEST(Simulation, FreeMotionConservesEnergyAndTorquePowerBalances) {
  // Oracle: d/dt (T + V) = sum tau theta_dot. Free motion (tau = 0, no friction, gravity on)
  // conserves T + V; under a known torque history the energy change equals the work
  // integral of tau . theta_dot (trapezoidal rule).
  const geometry::Mechanism m = geometry::load_mechanism(dynamics_prototype_path());
  dynamics::InertialModel model = prototype_inertial_model(m);
  model.gravity = Eigen::Vector3d(0, 0, -9.81);
  for (auto& a : model.actuators) a.coulomb = a.viscous = 0.0;
  dynamics::PlantState x = start_state(m);
  // Hold the platform up against gravity with the static torques, so it stays in the workspace.
  const dynamics::Vector6 hold = dynamics::inverse_dynamics(m, model, x.platform()).tau;
  const double e0 = dynamics::plant_energy(m, model, x);
  const double h = 1e-3;
  double work = 0.0;
  for (int k = 0; k < 300; ++k) {
    // Zero-order hold: tau is constant over the step; trapezoidal rule on tau . theta_dot.
    const dynamics::Vector6 tau = hold + 0.2 * std::sin(0.01 * k) * dynamics::Vector6::Ones();
    const double p0 = tau.dot(dynamics::compute_motion(m, x.platform()).theta_dot);
    ASSERT_TRUE(dynamics::rk4_step(m, model, x, tau, h));
    const double p1 = tau.dot(dynamics::compute_motion(m, x.platform()).theta_dot);
    work += 0.5 * h * (p0 + p1);
  }
  const double e1 = dynamics::plant_energy(m, model, x);
  EXPECT_NEAR(e1 - e0, work, 1e-6 * (1.0 + std::abs(work))) << "work " << work;
  // Free motion without gravity: T constant.
  model.gravity.setZero();
  x = start_state(m);
  const double t0 = dynamics::plant_energy(m, model, x);
  for (int k = 0; k < 300; ++k) ASSERT_TRUE(dynamics::rk4_step(m, model, x, dynamics::Vector6::Zero(), h));
  EXPECT_NEAR(dynamics::plant_energy(m, model, x), t0, 1e-9 * t0);
}

}  // namespace
}  // namespace pmloci::test

namespace pmloci::test {
namespace {

/// The stated tracking trajectory of the DCCL test: prototype, centre (0, 0, 350 mm) at
/// (phi, theta, psi) = (17.2 deg, 0, 0) (away from the phi = 0 singularity of the parallel
/// platform), period 2 s, two harmonics, amplitudes about 20 mm and 0.1 rad.
dynamics::FourierTrajectory tracking_trajectory() {
  dynamics::FourierTrajectory tr;
  tr.q0 << 0.0, 0.0, 0.35, 0.3, 0.0, 0.0;
  tr.base_frequency = M_PI;  // period 2 s
  tr.a.resize(6, 2);
  tr.b.resize(6, 2);
  tr.a << 0.06, 0.02, 0.04, -0.03, 0.05, 0.02, 0.3, 0.1, 0.2, -0.1, 0.25, 0.1;
  tr.b << -0.03, 0.04, 0.05, 0.02, -0.04, 0.03, 0.1, 0.2, -0.2, 0.1, 0.1, -0.15;
  return tr;
}

TEST(Dccl, AdaptiveTrackingBeatsTheNonAdaptiveAndTendsToThePerfectModel) {
  const geometry::Mechanism m = geometry::load_mechanism(dynamics_prototype_path());
  dynamics::InertialModel plant = prototype_inertial_model(m);
  plant.gravity = Eigen::Vector3d(0, 0, -9.81);  // unbalanced: gravity must be learnt too
  const dynamics::ParameterLayout layout;
  const dynamics::BaseParameters base =
      dynamics::base_parameters(m, plant, layout, dynamics::sample_states(m, 3, 60));
  const Eigen::VectorXd truth = base.base_vector(dynamics::parameter_vector(plant, layout));
  const dynamics::FourierTrajectory tr = tracking_trajectory();
  // Gamma: 1 / (mean squared column of the desired base regressor over one period): needs only
  // the desired trajectory.
  Eigen::VectorXd gamma = Eigen::VectorXd::Zero(truth.size());
  for (int k = 0; k < 200; ++k) {
    const dynamics::MechanismMotion md = dynamics::compute_motion(m, tr.state(0.01 * k));
    ASSERT_TRUE(md.reachable);
    gamma += base.base_columns(dynamics::regressor(m, md, layout, plant)).colwise().squaredNorm().transpose() / 200.0;
  }
  gamma = gamma.cwiseMax(1e-12).cwiseInverse();
  dynamics::DcclOptions o;
  o.duration = 20.0;
  o.adaptation = 2.0;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(truth.size());
  o.adapt = false;
  const dynamics::DcclResult fixed = dynamics::simulate_dccl(m, plant, base, tr, zero, gamma, o);
  const dynamics::DcclResult perfect = dynamics::simulate_dccl(m, plant, base, tr, truth, gamma, o);
  o.adapt = true;
  const dynamics::DcclResult adaptive = dynamics::simulate_dccl(m, plant, base, tr, zero, gamma, o);
  ASSERT_TRUE(fixed.completed && perfect.completed && adaptive.completed);
  std::cout << "DCCL RMS |e| [rad], first / last period: non-adaptive "
            << fixed.rms_error_first_period << " / " << fixed.rms_error_last_period
            << ", adaptive " << adaptive.rms_error_first_period << " / "
            << adaptive.rms_error_last_period << ", perfect model "
            << perfect.rms_error_first_period << " / " << perfect.rms_error_last_period
            << "; max |estimate| " << adaptive.max_abs_estimate << " (max |true| "
            << truth.cwiseAbs().maxCoeff() << ")\n";
  EXPECT_LT(adaptive.rms_error_last_period, 0.5 * fixed.rms_error_last_period);
  EXPECT_LT(adaptive.rms_error_last_period, 0.5 * adaptive.rms_error_first_period);
  EXPECT_LT(perfect.rms_error_last_period, adaptive.rms_error_last_period);
  EXPECT_LT(adaptive.max_abs_estimate, 100.0 * truth.cwiseAbs().maxCoeff());
}

}  // namespace
}  // namespace pmloci::test
