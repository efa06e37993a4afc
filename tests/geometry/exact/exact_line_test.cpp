// Exact Plücker lines, points and planes (thesis, section 4.2.3, eq. (4.11)). Oracles: lines,
// points and planes with known coordinates (coordinate axes and planes, parallel lines whose
// common point is at infinity) and the double polynomial basis of actuated_line_basis.hpp.
#include "geometry/exact/exact_line.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "geometry/actuated_line_basis.hpp"
#include "geometry/exact/exact_pose.hpp"
#include "geometry/mechanism_io.hpp"
#include "tests/geometry/exact/exact_test_helpers.hpp"
#include "tests/geometry/test_mechanisms.hpp"

namespace pmloci::geometry::exact {
namespace {

using test::q;
using test::v3;

TEST(ExactLine, TwoPointsGiveDirectionAndMomentOfEq411) {
  const ExactVector3 a = v3(1, q(1, 2), -2), b = v3(3, 0, q(5, 3));
  const ExactLine l = line_through_points(a, b);
  EXPECT_EQ(l.direction, b - a);
  EXPECT_EQ(l.moment, a.cross(b - a));  // p_1 x p_12
  EXPECT_TRUE(is_line(l));
  EXPECT_TRUE(contains(l, ExactPoint::finite(a)));
  EXPECT_TRUE(contains(l, ExactPoint::finite(b)));
  EXPECT_TRUE(contains(l, ExactPoint::finite(a + q(7, 2) * (b - a))));
  EXPECT_FALSE(contains(l, ExactPoint::finite(a + v3(0, 0, 1))));
  EXPECT_TRUE(contains(l, ExactPoint::at_infinity(b - a)));  // its point at infinity
  EXPECT_TRUE(same_line(l, line_through(b, q(-3) * (b - a))));
  EXPECT_THROW(line_through_points(a, a), std::invalid_argument);
  EXPECT_THROW(line_through(a, ExactVector3::Zero()), std::invalid_argument);
}

TEST(ExactLine, IntersectingLinesMeetAtAPointAndSpanAPlane) {
  const ExactVector3 c = v3(2, -1, q(1, 3));
  const ExactLine a = line_through(c, v3(1, 1, 0)), b = line_through(c, v3(0, 2, 5));
  EXPECT_TRUE(lines_meet(a, b));
  EXPECT_EQ(reciprocal_product(a, b), 0);
  EXPECT_TRUE(same_point(meet(a, b), ExactPoint::finite(c)));
  const ExactPlane p = join(a, b);
  EXPECT_TRUE(contains(p, a));
  EXPECT_TRUE(contains(p, b));
  EXPECT_TRUE(contains(p, ExactPoint::finite(c)));
  const ExactLine skew = line_through(v3(0, 0, 9), v3(1, 0, 0));
  EXPECT_FALSE(lines_meet(a, skew));
  EXPECT_THROW(meet(a, skew), std::invalid_argument);
  EXPECT_THROW(join(a, a), std::invalid_argument);
}

TEST(ExactLine, ParallelLinesMeetAtInfinity) {
  const ExactLine a = line_through(v3(0, 0, 0), v3(1, 2, 3));
  const ExactLine b = line_through(v3(1, 0, 0), v3(-2, -4, -6));
  ASSERT_TRUE(lines_meet(a, b));
  const ExactPoint x = meet(a, b);
  EXPECT_FALSE(x.is_finite());
  EXPECT_TRUE(same_point(x, ExactPoint::at_infinity(v3(1, 2, 3))));
  EXPECT_THROW(x.cartesian(), std::invalid_argument);
  const ExactPlane p = join(a, b);
  EXPECT_TRUE(contains(p, a) && contains(p, b));
}

TEST(ExactLine, PlanesMeetInALineAtInfinityWhenParallel) {
  const ExactPlane x1{v3(1, 0, 0), -1}, y2{v3(0, 1, 0), -2}, x3{v3(2, 0, 0), -6};
  const ExactLine vertical = meet(x1, y2);  // x = 1, y = 2
  EXPECT_TRUE(same_line(vertical, line_through(v3(1, 2, 0), v3(0, 0, 1))));
  const ExactLine at_infinity = meet(x1, x3);
  EXPECT_TRUE(is_line(at_infinity));
  EXPECT_EQ(at_infinity.direction, ExactVector3::Zero());
  EXPECT_TRUE(contains(x1, at_infinity) && contains(x3, at_infinity));
  // A line at infinity meets the finite lines parallel to its planes.
  EXPECT_TRUE(lines_meet(at_infinity, line_through(v3(5, 5, 5), v3(0, 1, 1))));
  EXPECT_FALSE(lines_meet(at_infinity, line_through(v3(5, 5, 5), v3(1, 0, 0))));
  EXPECT_THROW(meet(x1, ExactPlane{v3(-3, 0, 0), 3}), std::invalid_argument);
}

TEST(ExactLine, LineMeetsPlane) {
  const ExactLine l = line_through(v3(0, 0, 0), v3(1, 1, 1));
  const ExactPlane z2{v3(0, 0, 1), -2};
  EXPECT_TRUE(same_point(meet(l, z2), ExactPoint::finite(v3(2, 2, 2))));
  const ExactPlane through = plane_through(l, ExactPoint::finite(v3(1, 0, 0)));
  EXPECT_TRUE(contains(through, l));
  EXPECT_TRUE(contains(through, ExactPoint::finite(v3(1, 0, 0))));
  EXPECT_TRUE(same_plane(through, ExactPlane{v3(0, 1, -1), 0}));  // y = z
  EXPECT_THROW(meet(l, through), std::invalid_argument);
  EXPECT_THROW(plane_through(l, ExactPoint::finite(v3(3, 3, 3))), std::invalid_argument);
}

TEST(ExactLine, NormalizedKeepsTheLineAndItsOrientation) {
  const ExactLine l{v3(q(-2, 3), q(4, 9), 0), v3(q(4, 9), q(2, 3), q(-1, 3))};
  ASSERT_TRUE(is_line(l));
  const ExactLine n = normalized(l);
  EXPECT_TRUE(same_line(n, l));
  EXPECT_GT(n.direction.dot(l.direction), 0);
  EXPECT_EQ(n.direction, v3(-6, 4, 0));
  EXPECT_EQ(n.moment, v3(4, 6, -3));
  const ExactPoint p = normalized(ExactPoint{v3(q(1, 2), q(-1, 4), 1), q(-1, 2)});
  EXPECT_EQ(p.w, 2);
  EXPECT_EQ(p.xyz, v3(-2, 1, -4));
}

TEST(ExactLine, RationalsRoundToTheNearestDouble) {
  EXPECT_EQ(to_double(q(1, 3)), 1.0 / 3.0);
  EXPECT_EQ(to_double(q(-2, 7)), -2.0 / 7.0);
  EXPECT_EQ(to_double(Rational(0.1)), 0.1);  // exact binary value round-trips
  const ExactLine l = line_through(v3(q(1, 3), 0, 0), v3(0, 1, 0));
  EXPECT_EQ(to_double(l).moment[2], 1.0 / 3.0);
}

TEST(ExactLine, ExactBasisIsTheDoubleBasisWithMomentsAboutO) {
  // The rational basis from the exact doubles, rounded back, equals the double basis of
  // actuated_line_basis() (moments about C) moved to O, m_O = m_C + p x d.
  for (const Mechanism& m : {load_mechanism(test::mechanism_path("prototype_table_3_1.json")),
                             test::asymmetric_mechanism({Joint::theta1, Joint::delta_theta3})}) {
    for (const Pose& pose : test::random_reachable_poses(m, 5, 20)) {
      const std::vector<ExactLine> exact =
          exact_actuated_line_basis(m, to_exact(pose.p), to_exact(pose.Q));
      const std::vector<PluckerLine> basis =
          actuated_line_basis<double>(line_basis_legs<double>(m), pose.p, pose.Q);
      ASSERT_EQ(exact.size(), basis.size());
      for (std::size_t k = 0; k < exact.size(); ++k) {
        const PluckerLine e = to_double(exact[k]), d = basis[k].about(-pose.p);
        EXPECT_LT((e.direction - d.direction).norm(), 1e-15);
        EXPECT_LT((e.moment - d.moment).norm(), 1e-15);
        EXPECT_TRUE(is_line(exact[k]));
      }
    }
  }
}

}  // namespace
}  // namespace pmloci::geometry::exact
