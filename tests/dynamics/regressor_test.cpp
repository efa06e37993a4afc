// tau = Y pi (section 5.2.3) against the unlinearised virtual-work torques and Lagrange.
#include "dynamics/regressor.hpp"

#include <gtest/gtest.h>

#include "dynamics/inverse_dynamics.hpp"
#include "dynamics/lagrange_dynamics.hpp"
#include "tests/dynamics/test_dynamics.hpp"

namespace pmloci::test {
namespace {

TEST(Regressor, LinearFormEqualsTheTorques) {
  // Oracle: the unlinearised inverse dynamics (centre-of-mass form); <= 1e-12 relative.
  const geometry::Mechanism m = asymmetric_mechanism();
  for (const bool shared : {false}) {
    const dynamics::InertialModel model = random_inertial_model(m, 5, true, true);
    dynamics::ParameterLayout layout;
    layout.shared_legs = shared;
    const Eigen::VectorXd pi = dynamics::parameter_vector(model, layout);
    for (const dynamics::PlatformState& st : random_states(m, 6, 100)) {
      const dynamics::MechanismMotion mo = dynamics::compute_motion(m, st);
      const dynamics::Regressor y = dynamics::regressor(m, mo, layout, model);
      const dynamics::InverseDynamics id = dynamics::inverse_dynamics(m, model, mo);
      EXPECT_LE(relative_error(y * pi, id.tau), 1e-12);
    }
  }
}

TEST(Regressor, SharedLegsOnThePrototype) {
  const geometry::Mechanism m = geometry::load_mechanism(dynamics_prototype_path());
  dynamics::InertialModel model = prototype_inertial_model(m);
  model.gravity = Eigen::Vector3d(0, 0, -9.81);
  const dynamics::ParameterLayout layout;  // shared legs
  const Eigen::VectorXd pi = dynamics::parameter_vector(model, layout);
  EXPECT_EQ(pi.size(), 78);
  EXPECT_EQ(layout.names().size(), 78u);
  for (const dynamics::PlatformState& st : random_states(m, 11, 100)) {
    const dynamics::MechanismMotion mo = dynamics::compute_motion(m, st);
    EXPECT_LE(relative_error(dynamics::regressor(m, mo, layout, model) * pi,
                             dynamics::inverse_dynamics(m, model, mo).tau),
              1e-12);
  }
}

TEST(Regressor, ThesisBlocksAsCorrectedAndThePrintedFormulas) {
  // Oracle: Lagrange's equations. The corrected blocks (5.20), (5.28), (5.40) reproduce the
  // torques; each printed formula alone does not: the sum over j = 2, 3 only, b_ijr of the frame
  // origin, and W of (5.27)/(5.33) from the fixed-frame angular velocity.
  const geometry::Mechanism m = geometry::load_mechanism(dynamics_prototype_path());
  dynamics::InertialModel model = prototype_inertial_model(m);
  const Eigen::Matrix<double, 37, 1> th = dynamics::thesis_parameters(model);
  double corrected = 0.0, no_theta1 = 0.0, origin_twist = 0.0, fixed_w = 0.0;
  for (const dynamics::PlatformState& st : random_states(m, 12, 100)) {
    const dynamics::MechanismMotion mo = dynamics::compute_motion(m, st);
    const dynamics::Vector6 tau = dynamics::lagrange_inverse_dynamics(m, model, st);
    auto err = [&](const dynamics::ThesisVariant& v) {
      return relative_error(dynamics::thesis_regressor(m, mo, model, v).full() * th, tau);
    };
    corrected = std::max(corrected, err({}));
    no_theta1 = std::max(no_theta1, err({false, true, true}));
    origin_twist = std::max(origin_twist, err({true, false, true}));
    fixed_w = std::max(fixed_w, err({true, true, false}));
  }
  EXPECT_LE(corrected, 1e-9);
  EXPECT_GT(no_theta1, 1e-2);
  EXPECT_GT(origin_twist, 1e-3);
  EXPECT_GT(fixed_w, 1e-3);
  std::cout << "max relative error vs Lagrange: corrected " << corrected
            << ", j = 2, 3 only " << no_theta1 << ", origin twist " << origin_twist
            << ", fixed-frame W " << fixed_w << "\n";
}

}  // namespace
}  // namespace pmloci::test
