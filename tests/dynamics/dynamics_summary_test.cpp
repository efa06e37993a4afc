// The report section's data (dynamics_summary.hpp).
#include "dynamics/dynamics_summary.hpp"

#include <gtest/gtest.h>

#include "dynamics/inverse_dynamics.hpp"
#include "tests/dynamics/test_dynamics.hpp"

namespace pmloci::test {
namespace {

TEST(DynamicsSummary, PrototypeSection) {
  // Oracles: the torques are the inverse dynamics at the stated trajectory's samples; the base
  // parameters are those of base_parameters() (43 with gravity on the prototype).
  const geometry::Mechanism m = geometry::load_mechanism(dynamics_prototype_path());
  dynamics::InertialModel model = prototype_inertial_model(m);
  model.gravity = Eigen::Vector3d(0, 0, -9.81);
  const dynamics::DynamicsSummary s = dynamics::summarise_dynamics(m, model);
  ASSERT_EQ(s.time.size(), 100u);
  for (std::size_t k = 0; k < s.time.size(); k += 17) {
    const dynamics::Vector6 tau = dynamics::inverse_dynamics(m, model, s.trajectory.state(s.time[k])).tau;
    EXPECT_LE(relative_error(s.torque[k], tau), 1e-14);
  }
  EXPECT_EQ(s.standard_parameters, 78);
  EXPECT_EQ(s.base.rank, 43);
  EXPECT_TRUE(s.gravity);
  EXPECT_TRUE(std::isfinite(s.condition));
  EXPECT_GT(s.max_abs_torque, 0.0);
  EXPECT_FALSE(s.rules.empty());
}

}  // namespace
}  // namespace pmloci::test
