// Newton forward kinematics on SO(3) (thesis, section 2.3.1, corrected) and its failure modes.
#include "geometry/forward_kinematics.hpp"

#include <gtest/gtest.h>

#include "geometry/jacobians.hpp"
#include "geometry/orientation.hpp"
#include "tests/geometry/test_mechanisms.hpp"

namespace pmloci::geometry {
namespace {

using test::asymmetric_mechanism;
using test::random_reachable_poses;

/// The pose moved by `dist` [m] in a random direction and rotated by `angle` [rad] about a random
/// axis.
Pose perturbed(const Pose& pose, std::mt19937& rng, double dist, double angle) {
  std::normal_distribution<double> g;
  const Eigen::Vector3d dp = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized() * dist;
  const Eigen::Vector3d axis = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
  return Pose{pose.p + dp, rotation_exp(angle * axis) * pose.Q};
}

// Oracle: IK. Newton's method recovers the pose whose IK gave the joint values, starting 5 mm /
// 5 deg away, in <= 8 iterations, for every bundled mechanism and both actuation cases.
TEST(ForwardKinematics, NewtonConvergesFromFiveMillimetresAndFiveDegrees) {
  std::vector<Mechanism> ms;
  for (const auto& f : test::bundled_mechanisms()) ms.push_back(load_mechanism(test::mechanism_path(f)));
  ms.push_back(asymmetric_mechanism());
  for (Mechanism& m : ms) {
    for (const auto& actuation : {std::vector<Joint>{Joint::theta2, Joint::theta3},
                                  std::vector<Joint>{Joint::theta1, Joint::delta_theta3}}) {
      set_actuation(m, actuation);
      const unsigned seed = 555;
      SCOPED_TRACE(m.name + " " + to_string(actuation[0]) + ", seed " + std::to_string(seed));
      std::mt19937 rng(seed);
      int tested = 0, worst_iterations = 0;
      for (const Pose& pose : random_reachable_poses(m, seed, 400)) {
        const InverseKinematics ik = solve_ik(m, pose);
        // Newton finds the assembly mode of the singularity-free region it starts in. Poses close
        // to the Type II locus (dexterity < 0.05) and starts on the other side of it (det A of
        // the other sign) are skipped: there another solution is the right answer.
        const Jacobians jac = jacobians(m, ik);
        if (dexterity(jac.J, m.characteristic_length) < 0.05) continue;
        const Pose start = perturbed(pose, rng, 0.005, 5.0 * M_PI / 180.0);
        const InverseKinematics ik_start = solve_ik(m, start);
        if (!ik_start.reachable || jacobians(m, ik_start).det_A * jac.det_A <= 0.0) continue;
        const FkResult fk = solve_fk_newton(m, ik.actuated, start);
        ++tested;
        ASSERT_TRUE(fk.converged()) << to_string(fk.status) << " after " << fk.iterations;
        EXPECT_LE(fk.iterations, 8);
        worst_iterations = std::max(worst_iterations, fk.iterations);
        EXPECT_LT((fk.pose.p - pose.p).norm(), 1e-11);
        EXPECT_LT(rotation_distance(fk.pose.Q, pose.Q), 1e-10);
        EXPECT_LE(fk.residual, 1e-13);
      }
      EXPECT_GT(tested, 100);
      RecordProperty("worst_iterations_" + m.name + to_string(actuation[0]), worst_iterations);
    }
  }
}

// Newton stops cleanly, with a status, at a singular pose: case 1 with phi = theta = psi = 0 is
// singular at every position (thesis, section 4.2.6.2).
TEST(ForwardKinematics, NewtonReportsSingularStart) {
  const Mechanism m = load_mechanism(test::mechanism_path("prototype_table_3_1.json"));
  const Pose singular{Eigen::Vector3d(0.0, 0.0, 0.3), Eigen::Matrix3d::Identity()};
  const Pose target = Pose::from_euler(Eigen::Vector3d(0.01, 0.0, 0.3), {0.2, 0.0, 0.0});
  const InverseKinematics ik = solve_ik(m, target);
  ASSERT_TRUE(ik.reachable);
  const FkResult fk = solve_fk_newton(m, ik.actuated, singular);
  EXPECT_EQ(fk.status, FkStatus::singular);
  EXPECT_EQ(fk.iterations, 0);
}

// Newton never loops forever: unreachable start, impossible joint values and far starts all end
// within max_iterations with a non-converged status (or converge to a pose whose IK matches).
TEST(ForwardKinematics, NewtonFailsCleanly) {
  const Mechanism m = asymmetric_mechanism();
  const auto poses = random_reachable_poses(m, 9, 50);
  const InverseKinematics ik = solve_ik(m, poses[0]);
  // Unreachable start.
  FkResult fk = solve_fk_newton(m, ik.actuated, Pose{Eigen::Vector3d(0, 0, 5.0), Eigen::Matrix3d::Identity()});
  EXPECT_EQ(fk.status, FkStatus::unreachable);
  // Joint values that no pose realises: every Delta theta_i3 = 0 (stretched legs, Type I) with
  // theta2 inconsistent.
  Mechanism case2 = m;
  set_actuation(case2, {Joint::theta1, Joint::delta_theta3});
  Eigen::VectorXd impossible(6);
  impossible << 3.0, -3.0, 3.0, 1e-9, 1e-9, 1e-9;
  fk = solve_fk_newton(case2, impossible, poses[1]);
  EXPECT_FALSE(fk.converged());
  EXPECT_LE(fk.iterations, NewtonOptions{}.max_iterations);
  // Far starts: either an honest failure or a pose whose IK reproduces the joints.
  std::mt19937 rng(10);
  for (std::size_t i = 1; i < poses.size(); ++i) {
    const InverseKinematics target = solve_ik(m, poses[i]);
    const FkResult far = solve_fk_newton(m, target.actuated, poses[(i + 7) % poses.size()]);
    EXPECT_LE(far.iterations, NewtonOptions{}.max_iterations);
    if (far.converged()) {
      const InverseKinematics back = solve_ik(m, far.pose);
      ASSERT_TRUE(back.reachable);
      for (Eigen::Index r = 0; r < 6; ++r)
        EXPECT_NEAR(wrap_angle(back.actuated[r] - target.actuated[r]), 0.0, 1e-12);
    }
  }
  // Bad arguments.
  EXPECT_THROW(solve_fk_newton(m, Eigen::VectorXd::Zero(5), poses[0]), std::invalid_argument);
  Eigen::VectorXd nan = ik.actuated;
  nan[2] = std::nan("");
  EXPECT_THROW(solve_fk_newton(m, nan, poses[0]), std::invalid_argument);
}

// The encoder FK checks its arguments.
TEST(ForwardKinematics, EncoderArguments) {
  const Mechanism m = asymmetric_mechanism();
  EXPECT_THROW(solve_fk_encoders(m, {{0, 0, 1}, {0, 0, 1}}), std::invalid_argument);
  EXPECT_THROW(solve_fk_encoders(m, {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}}, {0, 1, 5}),
               std::invalid_argument);
}

}  // namespace
}  // namespace pmloci::geometry
