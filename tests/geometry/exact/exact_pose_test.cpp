// Exact rational poses (standard Euler angles of eq. (1.1) by their half-angle tangents) and the
// rounding of double poses to them. Oracles: brute-force best rational approximations, the
// double rotation_from_euler() of orientation.hpp, and exact orthogonality.
#include "geometry/exact/exact_pose.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/orientation.hpp"
#include "tests/geometry/exact/exact_test_helpers.hpp"

namespace pmloci::geometry::exact {
namespace {

using test::q;
using test::v3;

Rational abs_difference(const Rational& a, const Rational& b) { return a > b ? a - b : b - a; }

TEST(ExactPose, NearestRationalIsTheBestApproximation) {
  // Brute force over all denominators q <= N: the nearest p / q for each q.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> x_dist(-3.0, 3.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double x = x_dist(rng);
    const long n = 1 + trial % 60;
    const Rational exact(x);
    Rational best_error = -1;
    for (long den = 1; den <= n; ++den) {
      const long num = std::lround(x * static_cast<double>(den));
      for (long k = num - 1; k <= num + 1; ++k) {
        const Rational e = abs_difference(q(k, den), exact);
        if (best_error < 0 || e < best_error) best_error = e;
      }
    }
    const Rational r = nearest_rational(x, n);
    EXPECT_LE(Rational(r.denominator()), Rational(n));
    EXPECT_EQ(abs_difference(r, exact), best_error) << "x = " << x << ", N = " << n;
  }
}

TEST(ExactPose, NearestRationalErrorBound) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> x_dist(-10.0, 10.0);
  for (std::int64_t n : {std::int64_t{1}, std::int64_t{7}, std::int64_t{1000},
                         std::int64_t{1000000}, std::int64_t{1000000000000}}) {
    for (int trial = 0; trial < 100; ++trial) {
      const double x = x_dist(rng);
      const Rational r = nearest_rational(x, n);
      EXPECT_LE(abs_difference(r, Rational(x)), Rational(1) / Rational(2 * n)) << x << " " << n;
    }
  }
  EXPECT_EQ(nearest_rational(M_PI, 1000), q(355, 113));
  EXPECT_EQ(nearest_rational(-0.75, 1000), q(-3, 4));
  EXPECT_EQ(nearest_rational(0.1, 1000000), q(1, 10));
  EXPECT_THROW(nearest_rational(0.5, 0), std::invalid_argument);
  EXPECT_THROW(nearest_rational(std::nan(""), 10), std::invalid_argument);
}

TEST(ExactPose, RotationIsExactlyOrthogonalAndMatchesEq11) {
  test::RationalSource r(8);
  for (int trial = 0; trial < 50; ++trial) {
    const ExactPose pose{r.point(), r.next() / 10, r.next() / 10, r.next() / 10};
    const ExactMatrix3 Q = exact_rotation(pose);
    const ExactMatrix3 QtQ = Q.transpose() * Q;
    EXPECT_TRUE(QtQ == ExactMatrix3::Identity());
    const Rational det = Q(0, 0) * (Q(1, 1) * Q(2, 2) - Q(1, 2) * Q(2, 1)) -
                         Q(0, 1) * (Q(1, 0) * Q(2, 2) - Q(1, 2) * Q(2, 0)) +
                         Q(0, 2) * (Q(1, 0) * Q(2, 1) - Q(1, 1) * Q(2, 0));
    EXPECT_EQ(det, 1);
    const Eigen::Matrix3d reference = rotation_from_euler(euler_angles(pose));
    EXPECT_LT((to_pose(pose).Q - reference).norm(), 1e-14);
  }
}

TEST(ExactPose, HalfTangentOneIsAQuarterTurn) {
  // theta = 2 atan(1) = pi/2: Q = Rx(pi/2) exactly, y_p becomes the vertical.
  const ExactMatrix3 Q = exact_rotation(ExactPose{ExactVector3::Zero(), 0, 1, 0});
  EXPECT_EQ(Q * v3(0, 1, 0), v3(0, 0, 1));
  const auto [c, s] = cos_sin_from_half_tangent(q(1, 2));
  EXPECT_EQ(c, q(3, 5));
  EXPECT_EQ(s, q(4, 5));
}

TEST(ExactPose, NearestExactPoseIsWithinTheStatedBounds) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> a(-1.2, 1.2), p(-0.3, 0.3);
  for (std::int64_t n : {std::int64_t{100}, std::int64_t{100000}, std::int64_t{1000000000}}) {
    for (int trial = 0; trial < 50; ++trial) {
      const Pose pose = Pose::from_euler(Eigen::Vector3d(p(rng), p(rng), p(rng)),
                                         EulerAngles{a(rng), a(rng), a(rng)});
      const ExactPose e = nearest_exact_pose(pose, n);
      const Pose back = to_pose(e);
      const double bound = 1.0 / static_cast<double>(n);
      EXPECT_LE((back.p - pose.p).cwiseAbs().maxCoeff(), 0.5 * bound + 1e-15);
      // Each angle moves by at most 1/N: the rotation by at most 3/N.
      EXPECT_LE(rotation_distance(back.Q, pose.Q), 3.0 * bound + 1e-14);
      for (const Rational* t : {&e.tan_half_phi, &e.tan_half_theta, &e.tan_half_psi}) {
        EXPECT_LE(Rational(t->denominator()), Rational(static_cast<long>(n)));
      }
    }
  }
  EXPECT_THROW(nearest_exact_pose(Pose{}, 0), std::invalid_argument);
}

}  // namespace
}  // namespace pmloci::geometry::exact
