// Inverse kinematics (thesis, section 2.1) and the encoder forward kinematics (section 2.3.2).
#include "geometry/inverse_kinematics.hpp"

#include <gtest/gtest.h>

#include "geometry/forward_kinematics.hpp"
#include "geometry/orientation.hpp"
#include "tests/geometry/test_mechanisms.hpp"

namespace pmloci::geometry {
namespace {

using test::asymmetric_mechanism;
using test::random_reachable_poses;

std::vector<Mechanism> all_test_mechanisms() {
  std::vector<Mechanism> ms;
  for (const auto& f : test::bundled_mechanisms()) ms.push_back(load_mechanism(test::mechanism_path(f)));
  ms.push_back(asymmetric_mechanism());
  return ms;
}

// Oracle: the closure equation (2.4)/(2.32) rebuilt from the IK angles gives back s_i, and the
// angles satisfy the branch rules (2.5) and Delta theta_i3 in [0, pi].
TEST(InverseKinematics, AnglesRebuildTheLegVectorAndFollowTheBranchRules) {
  for (const Mechanism& m : all_test_mechanisms()) {
    const unsigned seed = 20011;
    SCOPED_TRACE(m.name + ", seed " + std::to_string(seed));
    const auto poses = random_reachable_poses(m, seed, 300);
    ASSERT_EQ(poses.size(), 300u);
    for (const Pose& pose : poses) {
      const InverseKinematics ik = solve_ik(m, pose);
      ASSERT_TRUE(ik.reachable);
      for (std::size_t i = 0; i < m.legs.size(); ++i) {
        const LegKinematics& k = ik.legs[i];
        const Leg& leg = m.legs[i];
        EXPECT_LT((leg_vector_from_angles(leg, k.theta1, k.theta2, k.theta3) - k.s).norm(), 1e-13);
        EXPECT_GT(leg.l1 * std::cos(k.theta3) + leg.l5 * std::cos(k.theta2), 0.0);  // (2.5)
        EXPECT_NEAR(leg.l1 * std::cos(k.theta3) + leg.l5 * std::cos(k.theta2), k.rho, 1e-13);
        EXPECT_GE(k.delta_theta3, 0.0);
        EXPECT_LE(k.delta_theta3, M_PI);
        EXPECT_NEAR(k.theta3 - k.theta2, k.delta_theta3, 1e-15);
        // Leg points: link lengths are preserved and P_i3 lies on the distal link.
        EXPECT_NEAR((k.P1 - k.P0).norm(), leg.l1, 1e-13);
        EXPECT_NEAR((k.P2 - k.P0).norm(), leg.l2, 1e-13);
        EXPECT_NEAR((k.P5 - k.P1).norm(), leg.l5, 1e-13);
        EXPECT_NEAR((k.P3 - k.P1).norm(), leg.l2, 1e-13);
        EXPECT_NEAR((k.P5 - k.P3).norm(), leg.l5 - leg.l2, 1e-13);
        // n_i = (P_i5 - P_i1) / l_i5 (3.5) is n_i3.
        EXPECT_LT(((k.P5 - k.P1) / leg.l5 - k.n3).norm(), 1e-13);
      }
    }
  }
}

// Oracle: IK followed by the three-encoder FK of section 2.3.2 is the identity
// (1e-9 mm = 1e-12 m, 1e-10 rad), at >= 1000 random reachable poses of every mechanism.
TEST(InverseKinematics, EncoderForwardKinematicsInvertsIt) {
  for (const Mechanism& m : all_test_mechanisms()) {
    const unsigned seed = 4242;
    SCOPED_TRACE(m.name + ", seed " + std::to_string(seed));
    test::PoseSamplerOptions o;
    o.min_rho = 1e-4;
    o.min_sin_delta = 1e-4;
    const auto poses = random_reachable_poses(m, seed, 1000, o);
    ASSERT_EQ(poses.size(), 1000u);
    double worst_p = 0.0, worst_q = 0.0;
    for (const Pose& pose : poses) {
      const InverseKinematics ik = solve_ik(m, pose);
      std::vector<LegAngles> angles;
      for (const auto& k : ik.legs) angles.push_back({k.theta1, k.theta2, k.theta3});
      const FkResult fk = solve_fk_encoders(m, angles);
      ASSERT_TRUE(fk.converged());
      worst_p = std::max(worst_p, (fk.pose.p - pose.p).norm());
      worst_q = std::max(worst_q, rotation_distance(fk.pose.Q, pose.Q));
      EXPECT_LT(fk.residual, 1e-12);
    }
    EXPECT_LT(worst_p, 1e-12) << "worst position error [m]";
    EXPECT_LT(worst_q, 1e-10) << "worst rotation error [rad]";
  }
}

// Oracle: eq. (3.3) by hand. Leg lengths outside [l5 - l2 + xi1, l5 + l1 - xi2] are reported as
// results naming the leg and the condition.
TEST(InverseKinematics, UnreachablePosesNameTheLegAndTheCondition) {
  Mechanism m = load_mechanism(test::mechanism_path("prototype_table_3_1.json"));
  // Far above: every leg is too long; the first one is reported.
  InverseKinematics ik = solve_ik(m, Pose{Eigen::Vector3d(0, 0, 2.0), Eigen::Matrix3d::Identity()});
  EXPECT_FALSE(ik.reachable);
  EXPECT_EQ(ik.failed_leg, 0);
  for (const auto& k : ik.legs) EXPECT_EQ(k.status, LegStatus::too_long);
  // Put P_35 at distance 0.17 m < l5 - l2 = 0.18 m from P_30, the other legs reachable.
  const Leg& leg3 = m.legs[2];
  const Eigen::Vector3d p = leg3.base - leg3.platform + Eigen::Vector3d(0, 0, 0.17);
  ik = solve_ik(m, Pose{p, Eigen::Matrix3d::Identity()});
  EXPECT_FALSE(ik.reachable);
  EXPECT_EQ(ik.failed_leg, 2);
  EXPECT_EQ(ik.legs[2].status, LegStatus::too_short);
  // With a stroke margin xi_32 = 0.05 m, a leg of length 0.50 m is too long for (3.3) though the
  // five-bar itself (l5 + l1 = 0.54 m) could reach it.
  m.legs[2].xi2 = 0.05;
  const Eigen::Vector3d q = leg3.base - leg3.platform + Eigen::Vector3d(0.3, 0, 0.4);
  EXPECT_EQ(solve_leg_ik(m.legs[2], Pose{q, Eigen::Matrix3d::Identity()}).status,
            LegStatus::too_long);
  m.legs[2].xi2 = 0.0;
  EXPECT_EQ(solve_leg_ik(m.legs[2], Pose{q, Eigen::Matrix3d::Identity()}).status, LegStatus::ok);
}

// Oracle: (2.5), (4.24): on the vertical line through p_i0 - Q b_i, P_i5 is exactly above P_i0
// and theta_i1 is undefined; the IK says so instead of returning an arbitrary angle.
TEST(InverseKinematics, PassiveSingularLinesAtBasePointMinusQb) {
  const Mechanism m = asymmetric_mechanism();
  const Eigen::Matrix3d Q = rotation_from_euler({0.2, -0.1, 0.15});
  for (std::size_t i = 0; i < m.legs.size(); ++i) {
    const Eigen::Vector3d axis_point = m.legs[i].base - Q * m.legs[i].platform;
    for (double t : {0.25, 0.3, 0.4}) {
      const LegKinematics k = solve_leg_ik(m.legs[i], Pose{axis_point + t * Eigen::Vector3d::UnitZ(), Q});
      EXPECT_EQ(k.status, LegStatus::above_base) << "leg " << i << " t " << t;
      EXPECT_LT(k.rho, 1e-15);
    }
    // 1 micrometre off the line the IK is defined again.
    const LegKinematics k =
        solve_leg_ik(m.legs[i], Pose{axis_point + Eigen::Vector3d(1e-6, 0, 0.3), Q});
    EXPECT_EQ(k.status, LegStatus::ok);
  }
}

// Oracle: a configuration solved by hand from (2.4): the prototype's leg 3 with theta2 = 0,
// theta3 = pi/2 (link l1 vertical, distal link horizontal).
TEST(InverseKinematics, HandCheckedConfiguration) {
  const Mechanism m = load_mechanism(test::mechanism_path("prototype_table_3_1.json"));
  const Leg& leg = m.legs[2];
  // s_3 = (0, 0.36, 0.18): theta1 = 0; with l1 = 0.18, l5 = 0.36 the choice theta2 = 0,
  // theta3 = pi/2 gives l1 (0, 0, 1) + l5 (0, 1, 0) = s_3, and Delta = pi/2.
  const Eigen::Vector3d p = leg.base - leg.platform + Eigen::Vector3d(0, 0.36, 0.18);
  const LegKinematics k = solve_leg_ik(leg, Pose{p, Eigen::Matrix3d::Identity()});
  ASSERT_EQ(k.status, LegStatus::ok);
  EXPECT_NEAR(k.theta1, 0.0, 1e-15);
  EXPECT_NEAR(k.theta2, 0.0, 1e-15);
  EXPECT_NEAR(k.theta3, M_PI / 2, 1e-15);
  EXPECT_NEAR(k.delta_theta3, M_PI / 2, 1e-15);
}

}  // namespace
}  // namespace pmloci::geometry
