// Base parameters of tau = Y pi and their identification (sections 5.2.3, 5.3.2).
#include "dynamics/base_parameters.hpp"

#include <gtest/gtest.h>

#include <iostream>

#include "dynamics/identification.hpp"
#include "dynamics/inverse_dynamics.hpp"
#include "tests/dynamics/test_dynamics.hpp"

namespace pmloci::test {
namespace {

TEST(BaseParameters, NoiseFreeIdentificationRecoversThem) {
  // Oracle: the base vector of the true parameters; rank = number of base parameters at fresh
  // states (the stack of new states has the same rank).
  const geometry::Mechanism m = geometry::load_mechanism(dynamics_prototype_path());
  for (const bool gravity : {false, true}) {
    dynamics::InertialModel model = prototype_inertial_model(m);
    model.gravity = gravity ? Eigen::Vector3d(0, 0, -9.81) : Eigen::Vector3d::Zero();
    for (const bool shared : {true, false}) {
      dynamics::ParameterLayout layout;
      layout.shared_legs = shared;
      const dynamics::BaseParameters base =
          dynamics::base_parameters(m, model, layout, dynamics::sample_states(m, 3, 80));
      EXPECT_LT(base.dropped_singular_value, 1e-9);
      EXPECT_GT(base.kept_singular_value, 1e-4);
      const dynamics::Observation obs =
          dynamics::observe(m, model, base, dynamics::sample_states(m, 4, 60));
      const dynamics::Estimate est = dynamics::identify(obs, false);
      EXPECT_EQ(est.rank, base.rank);
      const Eigen::VectorXd truth = base.base_vector(dynamics::parameter_vector(model, layout));
      EXPECT_LE(relative_error(est.value, truth), 1e-9)
          << "gravity " << gravity << " shared " << shared;
      std::cout << "prototype, gravity " << gravity << ", shared legs " << shared << ": "
                << layout.size() << " standard parameters, rank " << base.rank << " (kept residual "
                << base.kept_singular_value << ", dropped " << base.dropped_singular_value
                << "), condition " << est.condition << "\n";
    }
  }
}

TEST(BaseParameters, PointMassAtTheSphericalJointRegroupsWithThePlatform) {
  // Oracle (analytic): a point mass mu on member V at P_i5 (member frame (0, l5, 0)) moves with
  // the platform point b_i, so adding it to V and removing it from the platform at b_i leaves
  // every torque unchanged: Y (delta pi) = 0 at every state.
  const geometry::Mechanism m = asymmetric_mechanism();
  const dynamics::InertialModel model = random_inertial_model(m, 21, true, true);
  dynamics::ParameterLayout layout;
  layout.shared_legs = false;
  const int leg = 1;
  dynamics::RigidBodyInertia point_v, point_pf;
  point_v.mass = point_pf.mass = 0.7;
  point_v.com = Eigen::Vector3d(0.0, m.legs[leg].l5, 0.0);
  point_pf.com = m.legs[leg].platform;
  Eigen::VectorXd delta = Eigen::VectorXd::Zero(layout.size());
  delta.segment<10>(layout.leg_offset(leg) + 40) = dynamics::standard_parameters(point_v);
  delta.segment<10>(layout.platform_offset()) = -dynamics::standard_parameters(point_pf);
  for (const dynamics::PlatformState& st : random_states(m, 22, 50)) {
    const dynamics::MechanismMotion mo = dynamics::compute_motion(m, st);
    const dynamics::Regressor y = dynamics::regressor(m, mo, layout, model);
    EXPECT_LE((y * delta).norm(), 1e-12 * (y.cwiseAbs() * delta.cwiseAbs()).norm());
  }
}

TEST(BaseParameters, ThesisParametersNotIdentifiableAlone) {
  // The 37 parameters of (5.21), (5.29), (5.41): which columns of [Psi^M Psi^PF Psi^L] depend on
  // the others (numerical rank of the stack, gap reported).
  const geometry::Mechanism m = geometry::load_mechanism(dynamics_prototype_path());
  const dynamics::InertialModel model = prototype_inertial_model(m);
  const std::vector<dynamics::PlatformState> states = dynamics::sample_states(m, 5, 80);
  Eigen::MatrixXd w(6 * states.size(), 37);
  for (std::size_t s = 0; s < states.size(); ++s) {
    const dynamics::MechanismMotion mo = dynamics::compute_motion(m, states[s]);
    w.middleRows<6>(6 * static_cast<Eigen::Index>(s)) = dynamics::thesis_regressor(m, mo, model).full();
  }
  const Eigen::VectorXd norms = w.colwise().norm();
  Eigen::MatrixXd q(w.rows(), 0);
  std::vector<int> dependent;
  for (int j = 0; j < 37; ++j) {
    Eigen::VectorXd v = w.col(j) / norms[j];
    for (int pass = 0; pass < 2; ++pass) v -= q * (q.transpose() * v);
    if (v.norm() > 1e-7) {
      q.conservativeResize(Eigen::NoChange, q.cols() + 1);
      q.col(q.cols() - 1) = v.normalized();
    } else {
      dependent.push_back(j);
    }
  }
  std::cout << "thesis Theta: rank " << q.cols() << " of 37; dependent columns:";
  for (int j : dependent) std::cout << " " << j;
  std::cout << "\n";
  // Member I (the turret) rotates about the vertical axis only: its I_xx, I_yy never appear
  // alone (columns 22, 23: I^I_xx, I^I_yy), and m_I multiplies a fixed point's acceleration.
  EXPECT_LT(q.cols(), 37);
}

}  // namespace
}  // namespace pmloci::test
