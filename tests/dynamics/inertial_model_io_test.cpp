// The dynamics block of a mechanism file: values, defaults, strict validation.

#include "dynamics/inertial_model_io.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "tests/dynamics/test_dynamics.hpp"

namespace pmloci::test {
namespace {

std::string prototype_text() {
  std::ifstream in(dynamics_prototype_path());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(InertialModelIo, ReadsThePrototypeBlock) {
  // Oracle: the numbers written in data/mechanisms/prototype_dynamics.json.
  const geometry::Mechanism m = geometry::load_mechanism(dynamics_prototype_path());
  const auto model = dynamics::load_inertial_model(dynamics_prototype_path(), m);
  ASSERT_TRUE(model.has_value());
  ASSERT_EQ(model->legs.size(), 3u);
  EXPECT_DOUBLE_EQ(model->legs[2][4].mass, 0.50);
  EXPECT_DOUBLE_EQ(model->legs[1][4].com.y(), 0.170);
  EXPECT_DOUBLE_EQ(model->legs[0][1].inertia(0, 0), 8.2e-4);
  EXPECT_DOUBLE_EQ(model->platform.inertia(2, 2), 0.110);
  ASSERT_EQ(model->actuators.size(), 6u);
  EXPECT_DOUBLE_EQ(model->actuators[5].gear_ratio, 50.0);
  EXPECT_DOUBLE_EQ(model->coulomb_velocity, 0.01);
  EXPECT_TRUE(model->gravity.isZero());
}

TEST(InertialModelIo, AFileWithoutTheBlockHasNoModel) {
  const geometry::Mechanism m = geometry::load_mechanism(mechanism_path("prototype_table_3_1.json"));
  EXPECT_FALSE(dynamics::load_inertial_model(mechanism_path("prototype_table_3_1.json"), m));
}

TEST(InertialModelIo, ErrorsNameTheJsonPathAndTheExpectedForm) {
  const std::string text = prototype_text();
  const geometry::Mechanism m = geometry::parse_mechanism(text, "proto.json");
  struct Case {
    std::string from, to, path, expected;
  };
  const std::vector<Case> cases = {
      {"\"units\": \"SI\"", "\"units\": \"mm\"", "/dynamics/units", "\"SI\""},
      {"\"mass\": 0.50", "\"mass\": -0.5", "/dynamics/legs/V/mass", "a number >= 0"},
      {"\"gear_ratio\": 50", "\"gear_ratio\": 0", "/dynamics/actuators/gear_ratio", "a number > 0"},
      {"[5.4e-3, 4.0e-5, 5.4e-3, 0, 0, 0]", "[5.4e-3, 4.0e-5, 1.4e-2, 0, 0, 0]",
       "/dynamics/legs/V/inertia", "triangle inequality"},
      {"[0.060, 0.060, 0.110, 0, 0, 0]", "[0.060, 0.060, 0.110, 0.2, 0, 0]",
       "/dynamics/platform/inertia", "positive semi-definite"},
      {"\"com\": [0, 0, 0]", "\"com\": [0, 0]", "/dynamics/platform/com", "an array of 3 numbers"},
      {"\"coulomb_velocity\": 0.01,", "", "/dynamics/coulomb_velocity", "missing required key"},
      {"\"coulomb_velocity\": 0.01,", "\"coulomb_velocity\": 0.01, \"balanced\": true,",
       "/dynamics/balanced", "unknown key"},
      {"\"IV\":  {", "\"VI\":  {", "/dynamics/legs/VI", "unknown key"},
      {"\"actuators\": {\"rotor_inertia\": 1.0e-5, \"gear_ratio\": 50, \"coulomb\": 0.30, \"viscous\": 0.050}",
       "\"actuators\": [{\"rotor_inertia\": 1.0e-5, \"gear_ratio\": 50, \"coulomb\": 0.30, \"viscous\": 0.050}]",
       "/dynamics/actuators", "an array of 6"},
  };
  for (const Case& c : cases) {
    try {
      dynamics::parse_inertial_model(replaced(text, c.from, c.to), m, "proto.json");
      ADD_FAILURE() << "accepted: " << c.to;
    } catch (const geometry::MechanismFileError& e) {
      EXPECT_EQ(e.file(), "proto.json");
      EXPECT_EQ(e.json_path(), c.path) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos) << e.what();
    }
  }
}

TEST(InertialModelIo, ParallelAxisParameters) {
  // Oracle: a point mass m at c has I_O = m (|c|^2 1 - c c^T) about the origin.
  dynamics::RigidBodyInertia b;
  b.mass = 2.0;
  b.com = Eigen::Vector3d(0.1, 0.2, -0.3);
  const auto p = dynamics::standard_parameters(b);
  EXPECT_DOUBLE_EQ(p[0], 2.0);
  EXPECT_DOUBLE_EQ(p[2], 0.4);
  EXPECT_NEAR(p[4], 2.0 * (0.04 + 0.09), 1e-15);  // I_xx
  EXPECT_NEAR(p[5], -2.0 * 0.1 * 0.2, 1e-15);      // I_xy
  EXPECT_NEAR(p[8], 2.0 * 0.2 * 0.3, 1e-15);       // I_yz
}

}  // namespace
}  // namespace pmloci::test
