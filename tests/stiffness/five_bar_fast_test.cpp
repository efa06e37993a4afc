// Tests of the precomputed five-bar stiffness (FiveBarStiffness, five_bar_stiffness()) against
// the general VJM chains (five_bar_leg_chain() + Chain::jacobians() + leg_stiffness(const Chain&),
// eqs. (1)-(13) of the stiffness paper), and of the small-size leg_stiffness() overload against
// the general one. Oracle: the general Chain path, itself tested against finite differences and
// minimum-energy oracles in five_bar_stiffness_test.cpp and vjm_chain_test.cpp.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "geometry/mechanism_io.hpp"
#include "stiffness/chain_io.hpp"
#include "stiffness/five_bar_stiffness.hpp"
#include "test_chains.hpp"

namespace {

using namespace pmloci::stiffness;
namespace g = pmloci::geometry;

const FiveBarStiffnessModel& model() {
  static const FiveBarStiffnessModel m =
      load_five_bar_model(PMLOCI_DATA_DIR "/stiffness/five_bar_prototype.json");
  return m;
}

g::Mechanism load(const std::string& file) {
  return g::load_mechanism(std::string(PMLOCI_DATA_DIR) + "/mechanisms/" + file);
}

/// The bundled mechanisms with their file actuation and with other actuations of every leg:
/// case 2 (theta1, Dtheta3), one planar actuator, theta1 alone, all three joints, none (passive
/// legs), i.e. 3 to 6 passive coordinates.
std::vector<std::pair<std::string, g::Mechanism>> mechanisms() {
  std::vector<std::pair<std::string, g::Mechanism>> out;
  for (const char* file : {"prototype_table_3_1.json", "figure_b207_r300.json",
                           "optimum_2_coupled_table_3_2.json"}) {
    out.emplace_back(file, load(file));
  }
  const std::vector<std::pair<std::string, std::vector<g::Joint>>> actuations = {
      {"theta1+delta_theta3", {g::Joint::theta1, g::Joint::delta_theta3}},
      {"theta2", {g::Joint::theta2}},
      {"theta1", {g::Joint::theta1}},
      {"theta1+theta2+theta3", {g::Joint::theta1, g::Joint::theta2, g::Joint::theta3}},
      {"none", {}}};
  for (const auto& [name, joints] : actuations) {
    g::Mechanism m = load("prototype_table_3_1.json");
    for (g::Leg& leg : m.legs) leg.actuated = joints;
    out.emplace_back("prototype, " + name, m);
  }
  return out;
}

double relative(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const double scale = b.norm();
  return scale > 0.0 ? (a - b).norm() / scale : (a - b).norm();
}

TEST(FiveBarFast, LegJacobiansAndStiffnessEqualTheGeneralChainsAtRandomPoses) {
  for (const auto& [name, m] : mechanisms()) {
    const FiveBarStiffness fast(m, model());
    ASSERT_EQ(fast.leg_count(), m.legs.size());
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> xy(-0.3, 0.3), z(0.05, 0.5), a(-0.6, 0.6);
    int tested = 0;
    for (int trial = 0; trial < 400 && tested < 60; ++trial) {
      const g::Pose pose = g::Pose::from_euler({xy(rng), xy(rng), z(rng)}, {a(rng), a(rng), a(rng)});
      const g::InverseKinematics ik = g::solve_ik(m, pose);
      Matrix6 K_fast, K_free, K_chains;
      const bool ok = fast.stiffness(pose, K_fast);
      EXPECT_EQ(ok, ik.reachable) << name;
      EXPECT_EQ(five_bar_stiffness(m, model(), pose, K_free), ok) << name;
      EXPECT_EQ(five_bar_stiffness_by_chains(m, model(), pose, K_chains), ok) << name;
      if (!ok) continue;
      ++tested;
      // The free function runs the same leg models: bit-identical.
      EXPECT_EQ(0, std::memcmp(K_fast.data(), K_free.data(), sizeof(double) * 36)) << name;
      EXPECT_LE(relative(K_fast, K_chains), 1e-12) << name;
      for (std::size_t i = 0; i < m.legs.size(); ++i) {
        const Chain chain = five_bar_leg_chain(m.legs[i], ik.legs[i], pose, model());
        const Chain::Jacobians J = chain.jacobians();
        const FiveBarStiffness::LegJacobians F = fast.leg_jacobians(i, ik.legs[i], pose);
        ASSERT_EQ(F.J_q.cols(), chain.passive_count()) << name;
        EXPECT_LE((F.end - J.T.topRightCorner<3, 1>()).norm(), 1e-14) << name;
        EXPECT_LE((F.end - pose.p).norm(), 1e-12) << name;  // the chain ends at C
        EXPECT_LE(relative(F.J_q, J.J_q), 1e-12) << name << ", leg " << i;
        EXPECT_LE(relative(F.S, chain.compliance_product(J.J_theta)), 1e-12) << name << ", leg " << i;
        const LegStiffness a_leg = fast.leg_stiffness(i, ik.legs[i], pose);
        const LegStiffness b_leg = leg_stiffness(chain);
        EXPECT_EQ(a_leg.passive_rank, b_leg.passive_rank) << name;
        EXPECT_EQ(a_leg.rank, b_leg.rank) << name;
        EXPECT_EQ(a_leg.has_rigid_direction, b_leg.has_rigid_direction) << name;
        EXPECT_LE(relative(a_leg.K, b_leg.K), 1e-12) << name << ", leg " << i;
      }
    }
    EXPECT_GE(tested, 20) << name;
  }
}

TEST(FiveBarFast, EqualsTheGeneralChainsWithRigidLinks) {
  // A badly scaled S (links 1e9 times stiffer than the actuators): the rank decisions and K
  // still agree with the general path.
  FiveBarStiffnessModel rigid = model();
  rigid.link1.E *= 1e9;
  rigid.link1.G *= 1e9;
  rigid.link5 = rigid.link1;
  const g::Mechanism m = load("prototype_table_3_1.json");
  const FiveBarStiffness fast(m, rigid);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> xy(-0.25, 0.25), z(0.1, 0.45), a(-0.4, 0.4);
  int tested = 0;
  for (int trial = 0; trial < 200 && tested < 30; ++trial) {
    const g::Pose pose = g::Pose::from_euler({xy(rng), xy(rng), z(rng)}, {a(rng), a(rng), a(rng)});
    Matrix6 K_fast, K_chains;
    if (!fast.stiffness(pose, K_fast)) continue;
    ASSERT_TRUE(five_bar_stiffness_by_chains(m, rigid, pose, K_chains));
    EXPECT_LE(relative(K_fast, K_chains), 1e-12);
    ++tested;
  }
  EXPECT_GE(tested, 20);
}

TEST(FiveBarFast, SmallLegStiffnessEqualsTheGeneralOneOnRandomChains) {
  // Random legs of test_chains.hpp, regular (J_q 6 x 4) and singular (J_q 6 x 3 of rank 2), and
  // J_q of 0..6 random columns (rank-deficient ones included).
  std::mt19937 rng(11);
  for (int trial = 0; trial < 40; ++trial) {
    const Chain c = pmloci::stiffness::testing::random_leg(rng, trial % 2 == 1);
    const Chain::Jacobians J = c.jacobians();
    const Matrix6 S = c.compliance_product(J.J_theta);
    const LegStiffness general = leg_stiffness(J, S);
    const LegStiffness small = leg_stiffness(PassiveJacobian(J.J_q), S);
    EXPECT_EQ(small.passive_rank, general.passive_rank);
    EXPECT_EQ(small.rank, general.rank);
    EXPECT_EQ(small.has_rigid_direction, general.has_rigid_direction);
    EXPECT_LE(relative(small.K, general.K), 1e-12);
  }
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int cols = 0; cols <= 6; ++cols) {
    for (int deficient = 0; deficient < 2; ++deficient) {
      Chain::Jacobians J;
      J.J_q = JacobianBlock::Zero(6, cols);
      for (Eigen::Index k = 0; k < J.J_q.size(); ++k) J.J_q.data()[k] = u(rng);
      if (deficient == 1 && cols >= 3) J.J_q.col(cols - 1) = 0.3 * J.J_q.col(0) - 2.0 * J.J_q.col(1);
      const Matrix6 S = pmloci::stiffness::testing::random_spd(rng, 1e-7, 1e-5);
      const LegStiffness general = leg_stiffness(J, S);
      const LegStiffness small = leg_stiffness(PassiveJacobian(J.J_q), S);
      EXPECT_EQ(small.passive_rank, general.passive_rank) << cols << " columns";
      EXPECT_EQ(small.passive_rank, cols - (deficient == 1 && cols >= 3 ? 1 : 0));
      EXPECT_EQ(small.rank, general.rank);
      EXPECT_LE(relative(small.K, general.K), 1e-12) << cols << " columns";
      // K annihilates range(J_q) (eq. (11): J_q^T f = 0 for every wrench f = K dt).
      const Eigen::MatrixXd JtK = Eigen::MatrixXd(J.J_q).transpose() * small.K;
      EXPECT_LE(JtK.norm(), 1e-9 * std::max(1.0, small.K.norm()));
    }
  }
}

TEST(FiveBarFast, RejectsABadModelAtConstruction) {
  const g::Mechanism m = load("prototype_table_3_1.json");
  FiveBarStiffnessModel bad = model();
  bad.actuator_stiffness = 0.0;
  EXPECT_THROW(FiveBarStiffness(m, bad), std::invalid_argument);
  bad = model();
  bad.link5.A = 0.0;
  EXPECT_THROW(FiveBarStiffness(m, bad), std::invalid_argument);
  Matrix6 K;
  EXPECT_THROW(five_bar_stiffness(m, bad, g::Pose::from_euler({0, 0, 0.3}, {0, 0, 0}), K),
               std::invalid_argument);
  g::Mechanism four = m;
  four.legs[0].actuated = {g::Joint::theta2, g::Joint::theta3, g::Joint::delta_theta3};
  EXPECT_THROW(FiveBarStiffness(four, model()), std::invalid_argument);
}

}  // namespace
