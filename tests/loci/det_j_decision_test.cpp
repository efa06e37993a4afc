// Tests of loci/det_j_decision.hpp (the CGAL-free certified sign of det J) and
// loci/locus_distance.hpp (certified distance to the Type II locus). Oracles: det J of
// geometry/jacobians.hpp at random poses far from its zeros; for the distance, a dense scan of
// the double det(basis) along 4000 random directions (first sign change) and a grid inside the
// proven-free cube.

#include "loci/det_j_decision.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <random>

#include "geometry/actuated_line_basis.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "geometry/jacobians.hpp"
#include "geometry/mechanism_io.hpp"
#include "geometry/orientation.hpp"
#include "loci/locus_distance.hpp"
#include "tests/geometry/test_mechanisms.hpp"

namespace {

namespace g = pmloci::geometry;
namespace l = pmloci::loci;
using g::Joint;
constexpr double kDeg = M_PI / 180.0;

double det_basis(const g::Mechanism& m, const Eigen::Vector3d& p, const Eigen::Matrix3d& Q) {
  const auto lines = g::actuated_line_basis<double>(g::line_basis_legs<double>(m), p, Q);
  Eigen::Matrix<double, 6, 6> A;
  for (int i = 0; i < 6; ++i) {
    A.block<1, 3>(i, 0) = lines[static_cast<std::size_t>(i)].direction.transpose();
    A.block<1, 3>(i, 3) = lines[static_cast<std::size_t>(i)].moment.transpose();
  }
  return A.partialPivLu().determinant();
}

TEST(DetJDecision, IntervalFilterAgreesWithTheDoubleDetJ) {
  // 200 random reachable poses (seed 91) of six actuations; every decided sign equals the sign
  // of det J of jacobians.hpp, and at least 99 % are decided.
  for (const std::vector<Joint>& actuation :
       std::vector<std::vector<Joint>>{{Joint::theta2, Joint::theta3}, {Joint::theta3, Joint::theta2},
                                       {Joint::theta1, Joint::delta_theta3}, {Joint::delta_theta3, Joint::theta1},
                                       {Joint::theta2, Joint::delta_theta3}, {Joint::delta_theta3, Joint::theta3}}) {
    const g::Mechanism m = pmloci::test::asymmetric_mechanism(actuation);
    const l::DetJDecider decide = l::interval_det_j_decider(m);
    int decided = 0;
    const auto poses = pmloci::test::random_reachable_poses(m, 91, 200);
    for (const g::Pose& pose : poses) {
      const g::Jacobians j = g::jacobians(m, g::solve_ik(m, pose));
      const l::DetJDecision d = decide(pose);
      ASSERT_NE(d.status, l::DetJDecision::Status::undefined);
      if (!d.decided()) continue;
      ++decided;
      EXPECT_EQ(d.sign, (j.det_J > 0) - (j.det_J < 0)) << g::to_string(actuation[0]) << " seed 91";
    }
    EXPECT_GE(decided, 198);
  }
  // A pose no leg reaches: undefined (proven), not a sign.
  const g::Mechanism p = g::load_mechanism(PMLOCI_DATA_DIR "/mechanisms/prototype_table_3_1.json");
  EXPECT_EQ(l::interval_det_j_decider(p)(g::Pose{Eigen::Vector3d(0, 0, 5), Eigen::Matrix3d::Identity()}).status,
            l::DetJDecision::Status::undefined);
}

TEST(LocusDistance, EnclosesTheDistanceFoundByADenseScan) {
  // Prototype at (10, 10, 10) deg, three positions; the scan's first sign change along 4000
  // random directions (step 0.5 mm, bisected) gives a locus point at distance best >= d*.
  const g::Mechanism m = g::load_mechanism(PMLOCI_DATA_DIR "/mechanisms/prototype_table_3_1.json");
  const Eigen::Matrix3d Q = g::rotation_from_euler({10 * kDeg, 10 * kDeg, 10 * kDeg});
  std::mt19937_64 rng(12);
  std::normal_distribution<double> n(0.0, 1.0);
  for (const Eigen::Vector3d p : {Eigen::Vector3d(0.0799, 0.021, 0.252), Eigen::Vector3d(0.0, 0.0, 0.25),
                                  Eigen::Vector3d(-0.05, 0.03, 0.2)}) {
    const l::LocusDistance d = l::locus_distance(m, g::Pose{p, Q});
    const double s0 = det_basis(m, p, Q);
    double best = 1.0;
    for (int k = 0; k < 4000; ++k) {
      const Eigen::Vector3d u = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
      double lo = 0.0;
      for (double t = 5e-4; t < best; t += 5e-4) {
        if (det_basis(m, p + t * u, Q) * s0 <= 0) {
          double hi = t;
          while (hi - lo > 1e-7) {
            const double mid = 0.5 * (lo + hi);
            (det_basis(m, p + mid * u, Q) * s0 > 0 ? lo : hi) = mid;
          }
          best = std::min(best, hi);
          break;
        }
        lo = t;
      }
    }
    SCOPED_TRACE(::testing::Message() << "p = " << p.transpose() << ": [" << d.lower << ", " << d.upper
                                      << "], scan " << best);
    ASSERT_TRUE(d.nearest);
    // The scan's minimum is a locus point, so d* <= best; lower <= d*; the gradient ray is close
    // to the normal, so its bracket is no farther than the best random direction (1.5 x).
    EXPECT_LE(d.lower, best + 1e-6);
    EXPECT_LE(d.upper, 1.5 * best + 1e-6);
    EXPECT_GT(d.lower, 0.0);
    // No sign change of the double det(basis) on a 11^3 grid of the proven-free cube.
    for (int i = 0; i <= 10; ++i) {
      for (int j = 0; j <= 10; ++j) {
        for (int k = 0; k <= 10; ++k) {
          const Eigen::Vector3d q = p + d.lower * (Eigen::Vector3d(i, j, k) / 5.0 - Eigen::Vector3d::Ones());
          EXPECT_GT(det_basis(m, q, Q) * s0, 0.0);
        }
      }
    }
    // The witness lies on the locus (|S| tiny against S at p) within `upper` of p.
    EXPECT_LT(std::abs(det_basis(m, *d.nearest, Q)), 1e-4 * std::abs(s0));
    EXPECT_LE((*d.nearest - p).norm(), d.upper + 1e-12);
  }
}

}  // namespace
