// Exact Type II analysis of the mechanism at rational poses (thesis, sections 4.2.4 and 4.3.3.2).
// Oracles: the thesis's geometric conditions (eq. (4.14) theta = pi/2 for 3b-1, eq. (4.20) the
// cylinder x^2 + y^2 = b^2 + r^2 - 2 b r cos(phi) and phi = 0 for the parallel platform, eq.
// (4.43) for case 2), legs designed from their geometry (base, knee and platform points with
// integer coordinates, in units of 1/64 m) so that a given sub-case holds by construction, and
// the double-precision model of jacobians.hpp for the lines themselves.
#include "geometry/exact/mechanism_singularity.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "geometry/exact/exact_pose.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "geometry/jacobians.hpp"
#include "geometry/mechanism_io.hpp"
#include "tests/geometry/exact/exact_test_helpers.hpp"
#include "tests/geometry/test_mechanisms.hpp"

namespace pmloci::geometry::exact {
namespace {

using test::q;
using test::v3;

constexpr double kUnit = 1.0 / 64.0;  // [m], the unit of the designed legs

/// A horizontal unit direction (x, y) / n with x^2 + y^2 = n^2.
struct Direction {
  int x, y, n;
};

/// A leg designed in its plane: base P0 = (x0, y0, 0), in-plane unit c (horizontal) and e_z,
/// link l1 = a = (au, av) and link l5 = b = (bu, bv) in (c, e_z) coordinates (integers with
/// integer lengths), knee P1 = P0 + a, platform point P5 = P1 + b. The IK branch of
/// inverse_kinematics.hpp needs b x a >= 0 and au + bu > 0. Actuation {theta2, theta3}.
Leg designed_leg(int x0, int y0, Direction c, int au, int av, int bu, int bv) {
  const int l1 = static_cast<int>(std::lround(std::sqrt(au * au + av * av)));
  const int l5 = static_cast<int>(std::lround(std::sqrt(bu * bu + bv * bv)));
  EXPECT_EQ(l1 * l1, au * au + av * av);
  EXPECT_EQ(l5 * l5, bu * bu + bv * bv);
  EXPECT_GE(bu * av - bv * au, 0) << "knee on the other IK branch";
  EXPECT_EQ((au + bu) % c.n, 0) << "P5 must have integer coordinates";
  const int k = (au + bu) / c.n;
  Leg leg;
  leg.base = kUnit * Eigen::Vector3d(x0, y0, 0);
  leg.platform = kUnit * Eigen::Vector3d(x0 + k * c.x, y0 + k * c.y, av + bv);
  leg.l1 = kUnit * l1;
  leg.l2 = kUnit * l1;
  leg.l5 = kUnit * l5;
  leg.actuated = {Joint::theta2, Joint::theta3};
  return leg;
}

// Leg shapes used by the designs: H has a horizontal distal link at height 20 (P5 = P0 + 55 c
// + 20 e_z); T is tilted (P5 = P0 + 32 c + 20 e_z, no horizontal link); U reaches height 31.
Leg leg_h(int x0, int y0, Direction c) { return designed_leg(x0, y0, c, 15, 20, 40, 0); }
Leg leg_t(int x0, int y0, Direction c) { return designed_leg(x0, y0, c, 20, 15, 12, 5); }
Leg leg_u(int x0, int y0, Direction c) { return designed_leg(x0, y0, c, 7, 24, 24, 7); }

const Direction kX{1, 0, 1}, kMinusX{-1, 0, 1}, kY{0, 1, 1};
const Direction kC2{-3, 4, 5}, kC3{-3, -4, 5};

Mechanism designed(std::vector<Leg> legs) {
  Mechanism m;
  m.name = "designed";
  m.legs = std::move(legs);
  return m;
}

/// Pose p = 0, Q = I: the platform points b_i are the designed P5.
const ExactPose kIdentity{};

std::string describe(const ExactPoseAnalysis& a) {
  std::string s = "rank " + std::to_string(a.rank) + ", " + to_string(a.span.variety) + ":";
  for (const LabelledLineSet& set : a.sub_cases) {
    s += " " + set.label + "{";
    for (int i : set.lines) s += " " + a.lines[static_cast<std::size_t>(i)].name;
    s += " }";
  }
  return s;
}

/// True iff `a` has a labelled set `label` made of exactly the named lines.
bool has_set(const ExactPoseAnalysis& a, const std::string& label,
             const std::set<std::string>& names) {
  for (const LabelledLineSet& set : a.sub_cases) {
    if (set.label != label) continue;
    std::set<std::string> got;
    for (int i : set.lines) got.insert(a.lines[static_cast<std::size_t>(i)].name);
    if (got == names) return true;
  }
  return false;
}

Mechanism prototype() { return load_mechanism(test::mechanism_path("prototype_table_3_1.json")); }

/// Dyadic analogue of the equilateral family (section 3.2.2): p_i0 on the circle of radius
/// r = 5/16 m at rational azimuths, b_i = p_i0 / 2 (b = 5/32 m), so that (4.20) holds exactly.
Mechanism dyadic_parallel_family(std::vector<Joint> actuation = {Joint::theta2, Joint::theta3}) {
  Mechanism m;
  m.name = "dyadic family";
  const int points[3][2] = {{3, 4}, {-5, 0}, {3, -4}};
  for (const auto& p : points) {
    Leg leg;
    leg.base = Eigen::Vector3d(p[0] / 16.0, p[1] / 16.0, 0.0);
    leg.platform = 0.5 * leg.base;
    leg.l1 = 0.25;
    leg.l2 = 0.25;
    leg.l5 = 0.5;
    leg.actuated = actuation;
    m.legs.push_back(leg);
  }
  return m;
}

/// A point of the circle x^2 + y^2 = |(x0, y0)|^2 rotated by the rational rotation of the
/// half-angle tangent u.
std::pair<Rational, Rational> rotate(const Rational& x0, const Rational& y0, const Rational& u) {
  const auto [c, s] = cos_sin_from_half_tangent(u);
  return {c * x0 - s * y0, s * x0 + c * y0};
}

/// Direction of a double Plücker line, normalised, sign fixed by the largest component.
Eigen::Vector3d unit_direction(const Eigen::Vector3d& d) {
  Eigen::Index k;
  d.cwiseAbs().maxCoeff(&k);
  return (d[k] < 0 ? -1.0 : 1.0) * d.normalized();
}

TEST(MechanismSingularity, ActuatedLinesAreTheLinesOfTheDoubleModel) {
  // The exact d_i2, d_i3 (and d_i1, d_iD3) against jacobians(): same direction and the same
  // line (moment), at the exact pose and its double rounding.
  std::vector<Mechanism> mechanisms{prototype(), test::asymmetric_mechanism()};
  mechanisms.push_back(test::asymmetric_mechanism({Joint::theta1, Joint::delta_theta3}));
  mechanisms.push_back(test::asymmetric_mechanism({Joint::theta3, Joint::theta2}));
  for (const Mechanism& m : mechanisms) {
    for (const Pose& pose : test::random_reachable_poses(m, 7, 20)) {
      const ExactPose e = nearest_exact_pose(pose, 1000000);
      const ExactPoseAnalysis a = analyze_exact_pose(m, e);
      const InverseKinematics ik = solve_ik(m, to_pose(e));
      ASSERT_TRUE(a.reachable && ik.reachable) << m.name;
      const Jacobians j = jacobians(m, ik);
      ASSERT_EQ(a.approximate_lines.size(), j.lines.size());
      for (std::size_t k = 0; k < j.lines.size(); ++k) {
        const PluckerLine& x = a.approximate_lines[k];
        const PluckerLine& y = j.lines[k];
        EXPECT_LT((unit_direction(x.direction) - unit_direction(y.direction)).norm(), 1e-9)
            << m.name << " " << a.lines[k].name;
        // Same line: m / |d| agrees up to the orientation.
        const double sx = x.direction.dot(y.direction) < 0 ? -1.0 : 1.0;
        EXPECT_LT((sx * x.moment / x.direction.norm() - y.moment / y.direction.norm()).norm(), 1e-9)
            << m.name << " " << a.lines[k].name;
      }
      EXPECT_EQ(a.rank, 6);
      EXPECT_FALSE(a.is_singular);
      EXPECT_TRUE(a.sub_cases.empty()) << describe(a);
      EXPECT_EQ(a.det_A_sign, (j.det_A > 0) - (j.det_A < 0)) << m.name;
    }
  }
}

TEST(MechanismSingularity, LineNamesFollowTheThesis) {
  const ExactPoseAnalysis a1 =
      analyze_exact_pose(prototype(), ExactPose{v3(q(1, 50), q(1, 30), q(3, 10)), q(1, 10), 0, 0});
  std::vector<std::string> names;
  for (const ActuatedLineName& n : a1.lines) names.push_back(n.name);
  EXPECT_EQ(names, (std::vector<std::string>{"d_12", "d_22", "d_32", "d_13", "d_23", "d_33"}));
  EXPECT_EQ(a1.actuation, ActuationCase::case1);
  Mechanism m2 = prototype();
  set_actuation(m2, {Joint::theta1, Joint::delta_theta3});
  const ExactPoseAnalysis a2 = analyze_exact_pose(m2, ExactPose{v3(q(1, 50), q(1, 30), q(3, 10))});
  names.clear();
  for (const ActuatedLineName& n : a2.lines) names.push_back(n.name);
  EXPECT_EQ(names, (std::vector<std::string>{"d_11", "d_21", "d_31", "d_1D3", "d_2D3", "d_3D3"}));
  EXPECT_EQ(a2.actuation, ActuationCase::case2);
}

TEST(MechanismSingularity, ThetaHalfPiAlignsTwoPlatformPointsVertically3b1) {
  // Thesis eq. (4.14): theta = pi/2 (tan(pi/4) = 1) puts b_2 - b_1 (along y_p, Table 3.1) on
  // the vertical: the pencils of legs 1 and 2 share the line P_15 P_25 = Delta_1 cap Delta_2.
  const Mechanism m = prototype();
  int reachable = 0;
  for (const Rational& t_phi : {q(1, 10), q(-1, 7)}) {
    for (const Rational& t_psi : {q(0), q(1, 5), q(1, 3)}) {
      const ExactPose pose{v3(q(-3, 100), q(13, 1000), q(1, 4)), t_phi, 1, t_psi};
      const ExactPoseAnalysis a = analyze_exact_pose(m, pose);
      if (!a.reachable) continue;
      ++reachable;
      EXPECT_TRUE(a.is_singular);
      EXPECT_EQ(a.rank, 5);
      EXPECT_TRUE(has_set(a, "3b-1", {"d_12", "d_13", "d_22", "d_23"})) << describe(a);
      // The six lines span a general complex (the thesis's exception to the complex cases).
      EXPECT_EQ(a.span.variety, LineVariety::general_complex) << describe(a);
      ASSERT_TRUE(a.span.witness.pitch);
      EXPECT_NE(*a.span.witness.pitch, 0);
      EXPECT_FALSE(a.common_leg_plane_line);
      EXPECT_EQ(a.det_basis_sign, 0);
    }
  }
  EXPECT_GE(reachable, 3);
}

TEST(MechanismSingularity, VerticalPlatformPlaneGivesAGeneralComplex) {
  // psi = -pi/2, theta = 0: cos(theta) cos(psi) = 0, the platform plane is vertical and the
  // horizontal projections of P_15, P_25, P_35 are collinear (first factor of det(basis), see
  // mechanism_singularity.hpp). No lower sub-case: the six lines are a minimal dependent set
  // spanning a general complex. Independent check: det(A) of the double model changes sign.
  const Mechanism m = prototype();
  const ExactPose pose{v3(q(1, 50), q(13, 1000), q(3, 10)), q(1, 7), 0, -1};
  const ExactPoseAnalysis a = analyze_exact_pose(m, pose);
  ASSERT_TRUE(a.reachable);
  EXPECT_EQ(a.rank, 5);
  EXPECT_EQ(a.span.variety, LineVariety::general_complex);
  EXPECT_THAT(a.minimal_dependent_subsets,
              ::testing::ElementsAre(std::vector<int>{0, 1, 2, 3, 4, 5}));
  ASSERT_EQ(a.sub_cases.size(), 1u) << describe(a);
  EXPECT_EQ(a.sub_cases[0].label, "5a");
  EXPECT_TRUE(a.sub_cases[0].minimal);
  const EulerAngles e = euler_angles(pose);
  double det_below = 0.0, det_above = 0.0;
  for (double dpsi : {-1e-3, 1e-3}) {
    const Pose near = Pose::from_euler(to_pose(pose).p, EulerAngles{e.phi, e.theta, e.psi + dpsi});
    const InverseKinematics ik = solve_ik(m, near);
    ASSERT_TRUE(ik.reachable);
    (dpsi < 0 ? det_below : det_above) = jacobians(m, ik).det_A;
  }
  EXPECT_LT(det_below * det_above, 0.0);
}

TEST(MechanismSingularity, ParallelPlatformCylinderIsASingularComplexAlongDDelta) {
  // Thesis eq. (4.20): theta = psi = 0, x^2 + y^2 = b^2 + r^2 - 2 b r cos(phi). With b = 5/32,
  // r = 5/16 and cos(phi) = 3/5 (t = 1/2): R^2 = 65/1024, which holds (8, 1)/32. The thesis
  // names this locus 5a; the three leg planes share the vertical line d_Delta, which every
  // actuated line meets, so the complex is singular (5b) with singular line d_Delta.
  const Mechanism m = dyadic_parallel_family();
  int reachable = 0;
  for (const Rational& u : {q(0), q(1, 3), q(-2, 5), q(3)}) {
    const auto [x, y] = rotate(q(8, 32), q(1, 32), u);
    for (const Rational& z : {q(3, 10), q(2, 5)}) {
      ExactPose pose{v3(x, y, z), q(1, 2), 0, 0};
      const ExactPoseAnalysis a = analyze_exact_pose(m, pose);
      if (!a.reachable) continue;
      ++reachable;
      EXPECT_EQ(a.rank, 5);
      EXPECT_EQ(a.span.variety, LineVariety::singular_complex) << describe(a);
      ASSERT_TRUE(a.common_leg_plane_line);
      ASSERT_TRUE(a.span.witness.singular_line);
      EXPECT_TRUE(same_line(*a.span.witness.singular_line, *a.common_leg_plane_line));
      EXPECT_EQ(a.common_leg_plane_line->direction[0], 0);  // vertical
      EXPECT_EQ(a.common_leg_plane_line->direction[1], 0);
      EXPECT_TRUE(has_sub_case(a, "5b")) << describe(a);
      // Off the cylinder the pose is regular.
      pose.position[0] += q(1, 1000);
      EXPECT_EQ(analyze_exact_pose(m, pose).rank, 6);
    }
  }
  EXPECT_GE(reachable, 4);
}

TEST(MechanismSingularity, ParallelPlatformAtPhiZeroIsSingularEverywhere) {
  // Thesis section 4.2.6.2, item 1: (phi, theta, psi) = 0 is singular at every position.
  const Mechanism m = dyadic_parallel_family();
  test::RationalSource r(41);
  int reachable = 0;
  for (int i = 0; i < 20; ++i) {
    const ExactPose pose{v3(r.next() / 400, r.next() / 400, q(3, 10) + r.next() / 400)};
    const ExactPoseAnalysis a = analyze_exact_pose(m, pose);
    if (!a.reachable) continue;
    ++reachable;
    EXPECT_EQ(a.rank, 5);
    EXPECT_EQ(a.span.variety, LineVariety::singular_complex);
    EXPECT_TRUE(a.common_leg_plane_line);
  }
  EXPECT_GE(reachable, 10);
}

TEST(MechanismSingularity, CoincidentLegPlanesGive3dAndASingularComplex) {
  // Thesis 3d and 4.2.4.6 (iii): P_15 and P_25 in the vertical plane x = 0.14 m of P_10, P_20
  // (Table 3.1), so Delta_1 = Delta_2; Delta_3 meets it along a vertical line that every line
  // meets (5b).
  const Mechanism m = prototype();
  const Rational px = Rational(m.legs[0].base[0]) - Rational(m.legs[0].platform[0]);
  const ExactPoseAnalysis a = analyze_exact_pose(m, ExactPose{v3(px, q(1, 100), q(3, 10))});
  ASSERT_TRUE(a.reachable);
  EXPECT_TRUE(has_set(a, "3d", {"d_12", "d_13", "d_22", "d_23"})) << describe(a);
  EXPECT_EQ(a.rank, 5);
  EXPECT_EQ(a.span.variety, LineVariety::singular_complex);
  ASSERT_TRUE(a.common_leg_plane_line);
  EXPECT_TRUE(same_line(*a.span.witness.singular_line, *a.common_leg_plane_line));
}

TEST(MechanismSingularity, StretchedLegIs1x1) {
  // Leg 1 stretched (b parallel to a: sin Delta theta_13 = 0, Type I): d_12 = d_13. det(basis)
  // does not vanish there, the rank of the actuated lines does.
  const Mechanism m =
      designed({designed_leg(-60, 0, kX, 15, 20, 30, 40), leg_t(0, -60, kY), leg_h(40, 48, kC3)});
  const ExactPoseAnalysis a = analyze_exact_pose(m, kIdentity);
  ASSERT_TRUE(a.reachable);
  EXPECT_TRUE(a.type1[0]);
  EXPECT_TRUE(has_set(a, "1-1", {"d_12", "d_13"})) << describe(a);
  EXPECT_TRUE(a.is_singular);
  EXPECT_NE(a.det_basis_sign, 0);
  EXPECT_EQ(a.det_A_sign, 0);
}

TEST(MechanismSingularity, CollinearDistalLinksAre1x2) {
  // Legs 1 and 2 in the plane y = 0 with their horizontal distal links on one line (z = 20).
  const Mechanism m = designed({leg_h(-60, 0, kX), leg_h(60, 0, kMinusX), leg_t(0, -60, kY)});
  const ExactPoseAnalysis a = analyze_exact_pose(m, kIdentity);
  ASSERT_TRUE(a.reachable);
  EXPECT_TRUE(has_set(a, "1-2", {"d_13", "d_23"})) << describe(a);
}

TEST(MechanismSingularity, ADistalLineThroughAnotherPlatformPointIs2x1) {
  // Delta_1 = Delta_2 (y = 0); leg 2's horizontal distal line passes through P_15 = (-28, 0, 20).
  const Mechanism m = designed({leg_t(-60, 0, kX), leg_h(60, 0, kMinusX), leg_t(0, -60, kY)});
  const ExactPoseAnalysis a = analyze_exact_pose(m, kIdentity);
  ASSERT_TRUE(a.reachable);
  EXPECT_TRUE(has_set(a, "2-1", {"d_12", "d_13", "d_23"})) << describe(a);
}

TEST(MechanismSingularity, ThreeConcurrentLinesInThePlatformPlaneAre2x2) {
  // Three horizontal distal links at height 20 (the platform plane z = 20) through (0, 0, 20).
  const Mechanism m = designed({leg_h(-60, 0, kX), leg_h(36, -48, kC2), leg_h(36, 48, kC3)});
  const ExactPoseAnalysis a = analyze_exact_pose(m, kIdentity);
  ASSERT_TRUE(a.reachable);
  EXPECT_TRUE(has_set(a, "2-2", {"d_13", "d_23", "d_33"})) << describe(a);
  EXPECT_EQ(a.span.variety, LineVariety::singular_complex);  // the legs share the z axis
}

TEST(MechanismSingularity, TwoLinesMeetingInLegPlaneOneAre3b2) {
  // d_23, d_33 horizontal at z = 20 meeting at I = (0, 0, 20) in Delta_1 (y = 0), and P_15 =
  // (-28, 0, 20) in their plane z = 20: Pi_1 and the pencil at I share the line P_15 I.
  const Mechanism m = designed({leg_t(-60, 0, kX), leg_h(36, -48, kC2), leg_h(36, 48, kC3)});
  const ExactPoseAnalysis a = analyze_exact_pose(m, kIdentity);
  ASSERT_TRUE(a.reachable);
  EXPECT_TRUE(has_set(a, "3b-2", {"d_12", "d_13", "d_23", "d_33"})) << describe(a);
}

TEST(MechanismSingularity, TwoLinesThroughAPlatformPointAre3c2) {
  // d_23 and d_33 pass through P_15 = (-28, 0, 20).
  const Mechanism m = designed({leg_t(-60, 0, kX), leg_h(8, -48, kC2), leg_h(8, 48, kC3)});
  const ExactPoseAnalysis a = analyze_exact_pose(m, kIdentity);
  ASSERT_TRUE(a.reachable);
  EXPECT_TRUE(has_set(a, "3c-2", {"d_12", "d_13", "d_23", "d_33"})) << describe(a);
}

TEST(MechanismSingularity, ALineMeetingBothDirectricesIs4b2) {
  // Delta_1 (y = 0) and Delta_2 (x = 0) meet along the z axis d'; d'' = P_15 P_25 at z = 20;
  // d_33 is horizontal at z = 20 through (0, 0, 20), so it meets both.
  const Mechanism m = designed({leg_t(-60, 0, kX), leg_t(0, -60, kY), leg_h(36, -48, kC2)});
  const ExactPoseAnalysis a = analyze_exact_pose(m, kIdentity);
  ASSERT_TRUE(a.reachable);
  EXPECT_TRUE(has_set(a, "4b-2", {"d_12", "d_13", "d_22", "d_23", "d_33"})) << describe(a);
}

TEST(MechanismSingularity, A3b1ConfigurationPlusALineMeetingTheCommonLineIs4c) {
  // P_15 = (0, 0, 20) and P_25 = (0, 0, 31) on the z axis (3b-1); Delta_3 contains the z axis,
  // so every line of leg 3 meets the common line: parabolic congruences.
  const Mechanism m =
      designed({leg_h(-55, 0, kX), leg_u(0, -31, kY), designed_leg(66, -88, kC2, 60, 25, 40, 0)});
  const ExactPoseAnalysis a = analyze_exact_pose(m, kIdentity);
  ASSERT_TRUE(a.reachable);
  EXPECT_TRUE(has_set(a, "3b-1", {"d_12", "d_13", "d_22", "d_23"})) << describe(a);
  EXPECT_TRUE(has_set(a, "4c", {"d_12", "d_13", "d_22", "d_23", "d_33"})) << describe(a);
  EXPECT_TRUE(has_set(a, "4c", {"d_12", "d_13", "d_22", "d_23", "d_32"})) << describe(a);
}

TEST(MechanismSingularity, CoincidentPlanesWithTheThirdPlatformPointInThemAre4d2) {
  // Delta_1 = Delta_2 = {y = 0} and P_35 = (0, 0, 20) in it.
  const Mechanism m = designed({leg_t(-60, 0, kX), leg_u(60, 0, kMinusX), leg_h(0, -55, kY)});
  const ExactPoseAnalysis a = analyze_exact_pose(m, kIdentity);
  ASSERT_TRUE(a.reachable);
  EXPECT_TRUE(has_set(a, "3d", {"d_12", "d_13", "d_22", "d_23"})) << describe(a);
  EXPECT_TRUE(has_set(a, "4d-2", {"d_12", "d_13", "d_22", "d_32", "d_33"}) ||
              has_set(a, "4d-2", {"d_12", "d_13", "d_23", "d_32", "d_33"}))
      << describe(a);
}

TEST(MechanismSingularity, ImpossibleSubCasesNeverOccur) {
  // Thesis 4.2.4.3-4.2.4.4: no regulus (3a), no bundle of two full pencils (3c-1), no 4b-1 and
  // no 4d-1, and 3b-1 only with distinct leg planes. Sample: the cylinder (4.20) at several
  // orientations and heights, phi = 0, theta = pi/2 and psi = pi/2, all exact.
  std::vector<std::pair<Mechanism, ExactPose>> sample;
  const Mechanism family = dyadic_parallel_family();
  // (t_phi, point on the cylinder of radius R(phi)): R^2 = (125 - 100 cos phi) / 1024.
  const std::vector<std::tuple<Rational, Rational, Rational>> cylinders{
      {q(1, 2), q(8, 32), q(1, 32)},                // cos = 3/5, R^2 = 65/1024
      {q(1, 3), q(6, 32), q(3, 32)},                // cos = 4/5, R^2 = 45/1024
      {q(1, 4), q(25, 17 * 32), q(100, 17 * 32)}};  // cos = 15/17
  for (const auto& [t, x0, y0] : cylinders) {
    for (int k = 0; k < 12; ++k) {
      const auto [x, y] = rotate(x0, y0, q(k - 6, 5));
      for (int h = 0; h < 4; ++h)
        sample.push_back({family, ExactPose{v3(x, y, q(28 + 4 * h, 100)), t, 0, 0}});
    }
  }
  test::RationalSource r(43);
  for (int i = 0; i < 60; ++i) {
    sample.push_back(
        {family, ExactPose{v3(r.next() / 400, r.next() / 400, q(3, 10) + r.next() / 400)}});
  }
  const Mechanism proto = prototype();
  for (int i = 0; i < 60; ++i) {
    const ExactVector3 p = v3(r.next() / 1000, r.next() / 1000, q(1, 4) + r.next() / 2000);
    sample.push_back({proto, ExactPose{p, r.next() / 100, 1, r.next() / 100}});
    sample.push_back({proto, ExactPose{p, r.next() / 100, 0, -1}});
  }
  int singular = 0;
  for (const auto& [m, pose] : sample) {
    const ExactPoseAnalysis a = analyze_exact_pose(m, pose);
    if (!a.reachable) continue;
    ASSERT_TRUE(a.is_singular) << describe(a);
    ++singular;
    for (const char* impossible : {"3a", "3c-1", "4b-1", "4d-1"}) {
      EXPECT_FALSE(has_sub_case(a, impossible)) << describe(a);
    }
    for (const LabelledLineSet& s : a.sub_cases) {
      if (s.label != "3b-1") continue;
      // The two pencils of a 3b-1 set lie in distinct leg planes: classify the polynomial basis
      // lines of its two legs.
      std::set<int> legs;
      for (int i : s.lines) legs.insert(a.lines[static_cast<std::size_t>(i)].leg);
      ASSERT_EQ(legs.size(), 2u);
      const std::vector<ExactLine> basis = exact_actuated_line_basis(m, pose);
      std::vector<ExactLine> pencils;
      for (std::size_t k = 0; k < basis.size(); ++k) {
        if (legs.count(a.lines[k].leg) != 0) pencils.push_back(basis[k]);
      }
      const LineClassification c = classify_lines(pencils);
      EXPECT_EQ(c.variety, LineVariety::two_pencils);
      ASSERT_EQ(c.witness.pencils.size(), 2u);
      EXPECT_FALSE(same_plane(c.witness.pencils[0].plane, c.witness.pencils[1].plane));
    }
  }
  EXPECT_GE(singular, 200);
}

TEST(MechanismSingularity, DetBasisFactorsIntoPlatformAndLegPlaneTerms) {
  // The factorisation stated in mechanism_singularity.hpp, computed independently here:
  // det(basis) = -det[1, q_y, -q_x] det[s_x, s_y, q_x s_y - q_y s_x], q = Q b_i, s = s_i.
  for (const Mechanism& m : {prototype(), test::asymmetric_mechanism()}) {
    for (const Pose& pose : test::random_reachable_poses(m, 9, 30)) {
      const ExactPose e = nearest_exact_pose(pose, 1000);
      const ExactMatrix3 Q = exact_rotation(e);
      Eigen::Matrix<Rational, 3, 3> K, H;
      for (int i = 0; i < 3; ++i) {
        const ExactVector3 qb = Q * to_exact(m.legs[static_cast<std::size_t>(i)].platform);
        const ExactVector3 s = e.position + qb - to_exact(m.legs[static_cast<std::size_t>(i)].base);
        K.row(i) << Rational(1), qb[1], -qb[0];
        H.row(i) << s[0], s[1], qb[0] * s[1] - qb[1] * s[0];
      }
      auto det3 = [](const Eigen::Matrix<Rational, 3, 3>& a) {
        return a(0, 0) * (a(1, 1) * a(2, 2) - a(1, 2) * a(2, 1)) -
               a(0, 1) * (a(1, 0) * a(2, 2) - a(1, 2) * a(2, 0)) +
               a(0, 2) * (a(1, 0) * a(2, 1) - a(1, 1) * a(2, 0));
      };
      const Rational product = -det3(K) * det3(H);
      const int expected = product > 0 ? 1 : (product < 0 ? -1 : 0);
      EXPECT_EQ(analyze_exact_pose(m, e).det_basis_sign, expected);
    }
  }
}

TEST(MechanismSingularity, Case2ParallelPlatformSingularities) {
  // Thesis eq. (4.43), case 2 (theta_i1, Delta theta_i3): with b = 3/5 r and cos(phi) = 3/5
  // (t = 1/2), b - r cos(phi) = 0 and the three d_i1 form a flat pencil (rank 2); on the
  // cylinder x^2 + y^2 = b^2 + r^2 - 2 b r cos(phi) (cos = 4/5, t = 1/3: R^2 = 250 / 64^2,
  // the point (15, 5) / 64 rotated by the rational rotation of half-angle tangent -1, since
  // (15, 5) / 64 itself puts P_15 above P_10) too; at z = 0 all six lines lie in the base plane
  // (3d).
  Mechanism m;
  const int points[3][2] = {{15, 20}, {-25, 0}, {15, -20}};  // r = 25/64, b = 15/64
  for (const auto& p : points) {
    Leg leg;
    leg.base = kUnit * Eigen::Vector3d(p[0], p[1], 0);
    leg.platform = kUnit * Eigen::Vector3d(3 * p[0] / 5, 3 * p[1] / 5, 0);  // b_i = 3/5 p_i0
    leg.l1 = 0.5;
    leg.l2 = 0.5;
    leg.l5 = 0.625;
    leg.actuated = {Joint::theta1, Joint::delta_theta3};
    m.legs.push_back(leg);
  }
  const ExactPoseAnalysis pencil =
      analyze_exact_pose(m, ExactPose{v3(q(1, 100), q(-2, 100), q(3, 10)), q(1, 2), 0, 0});
  ASSERT_TRUE(pencil.reachable);
  EXPECT_EQ(pencil.actuation, ActuationCase::case2);
  EXPECT_TRUE(has_set(pencil, "2", {"d_11", "d_21", "d_31"})) << describe(pencil);
  const auto [cx, cy] = rotate(q(15, 64), q(5, 64), q(-1));
  const ExactPoseAnalysis cylinder =
      analyze_exact_pose(m, ExactPose{v3(cx, cy, q(3, 10)), q(1, 3), 0, 0});
  ASSERT_TRUE(cylinder.reachable);
  EXPECT_TRUE(has_set(cylinder, "2", {"d_11", "d_21", "d_31"})) << describe(cylinder);
  const ExactPoseAnalysis base_plane =
      analyze_exact_pose(m, ExactPose{v3(q(1, 100), q(-2, 100), q(0)), q(1, 5), 0, 0});
  ASSERT_TRUE(base_plane.reachable);
  EXPECT_EQ(base_plane.rank, 3);
  EXPECT_EQ(base_plane.span.variety, LineVariety::planar_field);
  EXPECT_TRUE(has_sub_case(base_plane, "3d")) << describe(base_plane);
  const ExactPoseAnalysis regular =
      analyze_exact_pose(m, ExactPose{v3(q(1, 100), q(-2, 100), q(3, 10)), q(1, 5), 0, 0});
  EXPECT_EQ(regular.rank, 6);
}

TEST(MechanismSingularity, UnreachablePosesAreResultsNotErrors) {
  const ExactPoseAnalysis a = analyze_exact_pose(prototype(), ExactPose{v3(0, 0, 2)});
  EXPECT_FALSE(a.reachable);
  EXPECT_GE(a.failed_leg, 0);
  EXPECT_EQ(a.failure, LegStatus::too_long);
}

TEST(MechanismSingularity, RejectsActuationsWithoutPolynomialBasis) {
  Mechanism m = prototype();
  set_actuation(m, {Joint::theta1, Joint::theta2});
  EXPECT_THROW(analyze_exact_pose(m, ExactPose{v3(0, 0, q(3, 10))}), std::invalid_argument);
  Mechanism five = prototype();
  five.legs[2].actuated = {Joint::theta2};
  EXPECT_THROW(analyze_exact_pose(five, ExactPose{v3(0, 0, q(3, 10))}), std::invalid_argument);
}

}  // namespace
}  // namespace pmloci::geometry::exact
