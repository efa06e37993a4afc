// Tests of the generic VJM engine (stiffness paper, eqs. (1)-(13)).

#include "stiffness/vjm_chain.hpp"

#include <gtest/gtest.h>

#include <random>

#include "stiffness/beam.hpp"
#include "test_chains.hpp"

namespace {

using namespace pmloci::stiffness;
using pmloci::stiffness::testing::linear_min_energy;
using pmloci::stiffness::testing::nonlinear_min_energy;
using pmloci::stiffness::testing::pose_error;
using pmloci::stiffness::testing::random_leg;
using pmloci::stiffness::testing::expect_jacobians_match_finite_differences;

TEST(VjmChain, ElementaryDerivativeIsTheCorrectlyOrientedGenerator) {
  // d/dq R_x(q) at 0 = [[0,0,0],[0,0,-1],[0,1,0]] (the transpose of the print of eq. (4), ERRATA).
  for (Motion m : {Motion::rx, Motion::ry, Motion::rz, Motion::tx, Motion::ty, Motion::tz}) {
    const double h = 1e-6;
    const Transform fd = (elementary_transform(m, h) - elementary_transform(m, -h)) / (2 * h);
    EXPECT_LT((fd - elementary_derivative(m)).cwiseAbs().maxCoeff(), 1e-9) << to_string(m);
  }
  EXPECT_EQ(elementary_derivative(Motion::rx)(1, 2), -1.0);
}

TEST(VjmChain, JacobiansMatchCentralFiniteDifferences) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    std::mt19937 rng(seed);
    expect_jacobians_match_finite_differences(random_leg(rng, seed % 4 == 0), seed);
  }
}

TEST(VjmChain, CoupledCoordinatesSumTheirFactors) {
  // R_y(q) T_x(L) R_y(-q) with one coordinate (eq. (20)): a pure translation along -z' of the bars.
  Chain c;
  const Chain::Coordinate q = c.add_passive(Motion::ry, 0.3);
  c.add_fixed(Motion::tx, 0.5);
  c.add_joint(Motion::ry, -0.3, q, -1.0);
  const Chain::Jacobians J = c.jacobians();
  EXPECT_LT(J.J_q.col(0).tail<3>().norm(), 1e-15);
  EXPECT_NEAR(J.J_q(0, 0), -0.5 * std::sin(0.3), 1e-15);
  EXPECT_NEAR(J.J_q(2, 0), -0.5 * std::cos(0.3), 1e-15);
  expect_jacobians_match_finite_differences(c, 0);
}

TEST(VjmChain, LegStiffnessEqualsBruteForceMinimumEnergy) {
  // Oracle: energy 1/2 dt^T K_i dt = min 1/2 theta^T K_theta theta subject to the closure, found
  // by (a) the full KKT system of the linearised closure and (b) SQP on the exact closure.
  int singular_legs = 0;
  for (unsigned seed = 1; seed <= 24; ++seed) {
    std::mt19937 rng(seed);
    const bool singular = seed % 3 == 0;
    const Chain c = random_leg(rng, singular);
    const LegStiffness ls = leg_stiffness(c);
    EXPECT_EQ(ls.passive_rank, singular ? 2 : 4) << "seed " << seed;
    singular_legs += ls.passive_rank < c.passive_count() ? 1 : 0;
    EXPECT_EQ(ls.rank, 6 - ls.passive_rank);
    EXPECT_FALSE(ls.has_rigid_direction);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int trial = 0; trial < 3; ++trial) {
      Vector6 dt;
      for (int k = 0; k < 6; ++k) dt[k] = u(rng);
      dt *= 1e-5;
      const double e_model = 0.5 * dt.dot(ls.K * dt);
      const double e_linear = linear_min_energy(c, dt);
      EXPECT_NEAR(e_model, e_linear, 1e-9 * e_linear) << "seed " << seed;
      // The exact closure agrees to first order in |dt| at regular leg postures. At the singular
      // ones it does not: second-order passive motions (products of the coaxial and transverse
      // joint increments) produce part of dt for free, at every scale of dt, so there the
      // linearised stiffness (the paper's) is checked against the linearised oracle only.
      if (!singular) {
        const double e_exact = nonlinear_min_energy(c, dt);
        EXPECT_NEAR(e_model, e_exact, 2e-3 * e_exact) << "seed " << seed << " (nonlinear closure)";
      }
    }
    // The passive motions cost no energy: K J_q = 0.
    EXPECT_LT((Eigen::MatrixXd(ls.K) * Eigen::MatrixXd(c.jacobians().J_q)).norm(), 1e-9 * ls.K.norm()) << "seed " << seed;
  }
  EXPECT_EQ(singular_legs, 8);
}

TEST(VjmChain, RedundantSpringsCompensatedByPassiveJointsDoNotMatter) {
  // A leg whose link-spring torsion is compensated by a passive revolute about the link: changing
  // that spring's torsional compliance leaves K_i unchanged (section 2.2: no manual elimination).
  auto leg = [](double torsion) {
    Chain c;
    c.add_actuated(Motion::tx, 0.1, 1e-6);
    c.add_universal(Motion::rz, 0.2, Motion::ry, -0.1);
    c.add_fixed(Motion::tx, 0.5);
    Matrix6 C = beam_compliance(tube_section(70e9, 26e9, 0.03, 0.02), 0.5);
    C(3, 3) = torsion;
    c.add_spring6(C);
    c.add_passive(Motion::rx, 0.0);
    c.add_universal(Motion::ry, 0.1, Motion::rz, -0.2);
    return c;
  };
  const Matrix6 K1 = leg_stiffness(leg(1e-6)).K, K2 = leg_stiffness(leg(1e-2)).K;
  EXPECT_LT((K1 - K2).norm(), 1e-9 * K1.norm());
  EXPECT_EQ(leg_stiffness(leg(1e-6)).passive_rank, 5);
}

TEST(VjmChain, RigidDirectionsAreReported) {
  // Only an actuator spring along x and nothing else: y, z and rotations are rigid.
  Chain c;
  c.add_actuated(Motion::tx, 0.0, 1e-6);
  const LegStiffness ls = leg_stiffness(c);
  EXPECT_TRUE(ls.has_rigid_direction);
  EXPECT_EQ(ls.rank, 1);
  EXPECT_NEAR(ls.K(0, 0), 1e6, 1e-3);
}

TEST(VjmChain, ReferencePointAndFrameChanges) {
  // Oracle: appending a constant transform to the chain equals moving K's reference point.
  std::mt19937 rng(7);
  Chain c = random_leg(rng, false);
  const Matrix6 K = leg_stiffness(c).K;
  const Eigen::Vector3d from = c.forward().topRightCorner<3, 1>();
  Chain d = c;
  d.add_fixed(Motion::ty, 0.2);
  const Eigen::Vector3d to = d.forward().topRightCorner<3, 1>();
  EXPECT_LT((leg_stiffness(d).K - move_reference_point(K, from, to)).norm(), 1e-9 * K.norm());
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  EXPECT_LT((rotate_to_local(rotate_to_local(K, R), R.transpose()) - K).norm(), 1e-9 * K.norm());
}

TEST(VjmChain, ManipulatorStiffnessSumsLegsEndingAtOnePoint) {
  std::mt19937 rng(11);
  const Chain a = random_leg(rng, false), b = random_leg(rng, false);
  EXPECT_THROW(manipulator_stiffness({a, b}), std::invalid_argument);
  // Re-route b to end where a ends.
  Chain b2 = b;
  Transform fix = b.forward().inverse() * a.forward();
  b2.add_constant(fix);
  const Matrix6 K = manipulator_stiffness({a, b2});
  EXPECT_LT((K - leg_stiffness(a).K - leg_stiffness(b2).K).norm(), 1e-12 * K.norm());
}

TEST(VjmChain, BadArgumentsThrow) {
  Chain c;
  EXPECT_THROW(c.add_spring_coordinate(-1.0), std::invalid_argument);
  EXPECT_THROW(c.add_joint(Motion::rx, 0.0, Chain::Coordinate{Chain::Kind::passive, 0}),
               std::invalid_argument);
  Transform bad = Transform::Identity();
  bad(0, 0) = 2.0;
  EXPECT_THROW(c.add_constant(bad), std::invalid_argument);
  Matrix6 C = Matrix6::Identity();
  C(0, 1) = 0.5;  // not symmetric
  EXPECT_THROW(c.add_spring6(C), std::invalid_argument);
  EXPECT_THROW(c.add_universal(Motion::rx, 0.0, Motion::rx, 0.0), std::invalid_argument);
  EXPECT_THROW(parse_motion("rw"), std::invalid_argument);
  c.add_spring6(Matrix6::Identity());
  EXPECT_THROW(c.set_spring_compliance(Eigen::MatrixXd::Identity(5, 5)), std::invalid_argument);
  EXPECT_THROW(c.forward(Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(0)), std::invalid_argument);
}

}  // namespace
