// Tests of loci/constraints.hpp: the constraints of the thesis's section 3.3 at one pose.
// For each constraint a pose is constructed that violates exactly that constraint and no other;
// margins are checked against independent computations (the geometry module's IK, closed forms).

#include "loci/constraints.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/inverse_kinematics.hpp"
#include "geometry/jacobians.hpp"
#include "geometry/mechanism_io.hpp"
#include "geometry/orientation.hpp"
#include "loci/constrained_workspace.hpp"

namespace {

namespace g = pmloci::geometry;
namespace l = pmloci::loci;
using l::ConstraintKind;
constexpr double kDeg = M_PI / 180.0;

g::Mechanism load(const std::string& name) {
  return g::load_mechanism(PMLOCI_DATA_DIR "/mechanisms/" + name + ".json");
}
g::Pose pose(double x, double y, double z, double phi, double theta = 0.0, double psi = 0.0) {
  return g::Pose::from_euler({x, y, z}, {phi, theta, psi});
}

/// Asserts that exactly `kind` is violated among the enabled constraints, and that the fast test
/// agrees and names the same constraint.
void expect_only(const g::Mechanism& m, const g::Pose& p, const l::ConstraintSet& set,
                 ConstraintKind kind) {
  const l::ConstraintReport rep = l::evaluate_constraints(m, p, set);
  EXPECT_EQ(rep.violated_count(), 1) << "mask " << rep.violated_mask;
  EXPECT_TRUE(rep.violated(kind)) << l::to_string(kind);
  EXPECT_LT(rep.margin[static_cast<std::size_t>(kind)], 0.0 + 1e-300);
  ConstraintKind first = ConstraintKind::none;
  EXPECT_FALSE(l::satisfies_constraints(m, p, set, &first));
  EXPECT_EQ(first, kind);
}

l::ConstraintSet all_with_singularities() {
  l::ConstraintSet s = l::ConstraintSet::constant_orientation();
  s.set(ConstraintKind::det_j_sign, true);
  return s;
}

TEST(Constraints, ReferencePoseOfTheFirstOptimumSatisfiesEverything) {
  // Table 3.2, first optimum, at its mean orientation (28 deg, 0, 0) and the centre of V1.
  const g::Mechanism m = load("optimum_1_constant_orientation_table_3_2");
  const g::Pose p = pose(0.0, 0.0, 0.19, 28 * kDeg);
  l::ConstraintSet set = all_with_singularities();
  set.det_j_reference_sign = l::det_j_sign(m, p);
  ASSERT_NE(set.det_j_reference_sign, 0.0);
  const l::ConstraintReport rep = l::evaluate_constraints(m, p, set);
  EXPECT_TRUE(rep.ok());
  for (int k = 0; k < l::kConstraintKinds; ++k) EXPECT_FALSE(std::isnan(rep.margin[static_cast<std::size_t>(k)])) << k;
  EXPECT_TRUE(l::satisfies_constraints(m, p, set));
}

TEST(Constraints, MarginsMatchTheIkOfTheGeometryModule) {
  // Oracle: geometry::solve_leg_ik's M_i, n_i (3.5) and joint points; (3.2)-(3.4), (3.7) by hand.
  const g::Mechanism m = load("optimum_1_constant_orientation_table_3_2");
  const g::Pose p = pose(0.03, -0.02, 0.21, 31 * kDeg, 4 * kDeg, -3 * kDeg);
  const l::ConstraintReport rep = l::evaluate_constraints(m, p, l::ConstraintSet::mechanical());
  double leg = 1e9, cone = 1e9, inter = 1e9;
  std::vector<g::LegKinematics> k;
  for (const g::Leg& leg_i : m.legs) k.push_back(g::solve_leg_ik(leg_i, p));
  for (std::size_t i = 0; i < 3; ++i) {
    ASSERT_EQ(k[i].status, g::LegStatus::ok);
    leg = std::min({leg, k[i].M - (m.legs[i].l5 - m.legs[i].l2), m.legs[i].l5 + m.legs[i].l1 - k[i].M});
    const Eigen::Vector3d n = (k[i].P5 - k[i].P1) / m.legs[i].l5;  // (3.5) as a difference of points
    cone = std::min(cone, m.legs[i].cone_half_angle - std::acos((-(p.Q * m.legs[i].cone_axis)).dot(n)));
  }
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      if (i == j) continue;
      // Brute-force segment distance by dense sampling (upper bound, converges from above).
      double best = 1e9;
      for (int a = 0; a <= 400; ++a) {
        for (int b = 0; b <= 400; ++b) {
          const double s = a / 400.0, t = b / 400.0;
          const Eigen::Vector3d q = k[j].P1 + t * (k[j].P5 - k[j].P1);
          best = std::min({best, (k[i].P2 + s * (k[i].P3 - k[i].P2) - q).norm(),
                           (k[i].P3 + s * (k[i].P5 - k[i].P3) - q).norm()});
        }
      }
      inter = std::min(inter, best - m.link_diameter);
    }
  }
  EXPECT_NEAR(rep.margin[0], leg, 1e-12);
  EXPECT_NEAR(rep.margin[1], cone, 1e-9);
  EXPECT_LE(rep.margin[2], inter + 1e-12);
  EXPECT_NEAR(rep.margin[2], inter, 2e-3);  // sampling step of 1/400 of ~0.4 m links
  EXPECT_DOUBLE_EQ(rep.margin[3], 0.21);
}

TEST(Constraints, SegmentDistanceClosedForms) {
  const Eigen::Vector3d o(0, 0, 0);
  // Skew perpendicular segments one above the other: distance 1 (closed form).
  EXPECT_NEAR(l::segment_distance({-1, 0, 0}, {1, 0, 0}, {0, -1, 1}, {0, 1, 1}), 1.0, 1e-15);
  // Parallel overlapping segments at distance 2.
  EXPECT_NEAR(l::segment_distance({0, 0, 0}, {2, 0, 0}, {1, 2, 0}, {3, 2, 0}), 2.0, 1e-15);
  // Collinear disjoint: gap 1 between end points.
  EXPECT_NEAR(l::segment_distance({0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}), 1.0, 1e-15);
  // Point against segment, and point against point.
  EXPECT_NEAR(l::segment_distance(o, o, {1, -1, 1}, {1, 1, 1}), std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(l::segment_distance(o, o, {3, 4, 0}, {3, 4, 0}), 5.0, 1e-15);
  // Random segments: never above the distance of any sampled pair (seeded).
  std::mt19937_64 rng(20261214);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d a0(u(rng), u(rng), u(rng)), a1(u(rng), u(rng), u(rng)),
        b0(u(rng), u(rng), u(rng)), b1(u(rng), u(rng), u(rng));
    const double d = l::segment_distance(a0, a1, b0, b1);
    double best = 1e9;
    for (int i = 0; i <= 100; ++i) {
      for (int j = 0; j <= 100; ++j) {
        best = std::min(best, (a0 + (a1 - a0) * (i / 100.0) - b0 - (b1 - b0) * (j / 100.0)).norm());
      }
    }
    EXPECT_LE(d, best + 1e-12) << "seed 20261214 trial " << trial;
    EXPECT_GT(d, best - 0.03) << "seed 20261214 trial " << trial;
  }
}

TEST(Constraints, OnlyLegLength33) {
  // First optimum at (28, 0, 0): x = 0.19 m is beyond the leg-length limit of the x range
  // (+175 mm) while the cones and the other legs are fine.
  const g::Mechanism m = load("optimum_1_constant_orientation_table_3_2");
  const g::Pose p = pose(0.19, 0.0, 0.19, 28 * kDeg);
  l::ConstraintSet set = all_with_singularities();
  set.det_j_reference_sign = l::det_j_sign(m, pose(0, 0, 0.19, 28 * kDeg));
  expect_only(m, p, set, ConstraintKind::leg_length);
  EXPECT_EQ(l::evaluate_constraints(m, p, set).where[0] >= 0, true);
}

TEST(Constraints, OnlyCone34) {
  // phi = 60 deg at the centre: the cone (3.4) limits phi at ~56 deg; (3.10), (3.11) hold.
  const g::Mechanism m = load("optimum_1_constant_orientation_table_3_2");
  l::ConstraintSet set = l::ConstraintSet::constant_orientation();
  expect_only(m, pose(0.0, 0.0, 0.19, 60 * kDeg), set, ConstraintKind::cone);
}

TEST(Constraints, OnlyInterference37) {
  // Wide cones (beta = 179 deg) so that the legs can be brought into collision; the pose is just
  // outside a boundary point of the ray search labelled (3.7). The segment distance below D is
  // confirmed with the geometry module's IK points.
  g::Mechanism m = load("prototype_table_3_1");
  for (g::Leg& leg : m.legs) leg.cone_half_angle = 179 * kDeg;
  const Eigen::Matrix3d Q = g::rotation_from_euler({28 * kDeg, 0, 0});
  const l::ConstraintSet set = l::ConstraintSet::mechanical();
  const l::ConstantOrientationWorkspace w = l::constant_orientation_workspace(m, Q, set);
  bool found = false;
  for (int i = 1; i + 1 < w.n_polar && !found; ++i) {
    for (int j = 0; j + 1 < w.n_azimuth && !found; ++j) {
      if (w.active[static_cast<std::size_t>(i * w.n_azimuth + j)] != ConstraintKind::interference) continue;
      const Eigen::Vector3d b = w.boundary_point(i, j);
      const Eigen::Vector3d p = w.centre + (b - w.centre) * (1 + 2e-3 / (b - w.centre).norm());
      const l::ConstraintReport rep = l::evaluate_constraints(m, g::Pose{p, Q}, set);
      if (rep.violated_count() != 1) continue;
      found = true;
      expect_only(m, g::Pose{p, Q}, set, ConstraintKind::interference);
      const int code = rep.where[2];
      const std::size_t li = static_cast<std::size_t>(code / 3), lj = static_cast<std::size_t>(code % 3);
      const g::LegKinematics a = g::solve_leg_ik(m.legs[li], g::Pose{p, Q});
      const g::LegKinematics c = g::solve_leg_ik(m.legs[lj], g::Pose{p, Q});
      const double d = std::min(l::segment_distance(a.P2, a.P3, c.P1, c.P5),
                                l::segment_distance(a.P3, a.P5, c.P1, c.P5));
      EXPECT_LT(d, m.link_diameter);
      EXPECT_NEAR(d - m.link_diameter, rep.margin[2], 1e-12);
    }
  }
  EXPECT_TRUE(found) << "no ray of the search ends on (3.7)";
}

TEST(Constraints, OnlyZFloor38) {
  const g::Mechanism m = load("optimum_1_constant_orientation_table_3_2");
  const g::Pose p = pose(0.0, 0.0, -0.002, 28 * kDeg);
  expect_only(m, p, l::ConstraintSet::constant_orientation(), ConstraintKind::z_floor);
  EXPECT_DOUBLE_EQ(l::evaluate_constraints(m, p, l::ConstraintSet::mechanical()).margin[3], -0.002);
}

TEST(Constraints, OnlyRotationSign310) {
  // Prototype (Table 3.1) at phi = -2 deg: its yaw range at the centre is about +-15 deg.
  const g::Mechanism m = load("prototype_table_3_1");
  const g::Pose p = pose(0.0, 0.0, 0.35, -2 * kDeg);
  expect_only(m, p, l::ConstraintSet::constant_orientation(), ConstraintKind::rotation_sign);
  EXPECT_NEAR(l::evaluate_constraints(m, p, l::ConstraintSet::constant_orientation()).margin[4],
              -2 * kDeg, 1e-15);
}

TEST(Constraints, OnlySingularCylinder311) {
  // The cylinder (3.9) with (b, r) = (207.846, 300) mm has R = 152 mm at phi = 28 deg; the first
  // optimum reaches x = 0.16 m at z = 0.19 m. R is checked against (3.9).
  const g::Mechanism m = load("optimum_1_constant_orientation_table_3_2");
  l::ConstraintSet set = l::ConstraintSet::constant_orientation();
  set.cylinder_b = 0.207846;
  set.cylinder_r = 0.300;
  const double R = std::sqrt(0.207846 * 0.207846 + 0.09 - 2 * 0.207846 * 0.3 * std::cos(28 * kDeg));
  EXPECT_NEAR(l::singular_cylinder_radius(m, set, 28 * kDeg), R, 1e-15);
  const g::Pose p = pose(0.16, 0.0, 0.19, 28 * kDeg);
  expect_only(m, p, set, ConstraintKind::singular_cylinder);
  EXPECT_NEAR(l::evaluate_constraints(m, p, set).margin[5], R - 0.16, 1e-12);
}

TEST(Constraints, OnlyDetJSign319) {
  // det J changes sign across the singular cylinder (3.9) of the parallel platform (thesis
  // 3.3.2, 4.2.6.2); the cones are widened so the crossing is reachable. With the reference sign
  // of the centre, a pose just outside R violates the det J condition and, with (3.11) off,
  // nothing else. The sign change is located at R to 1e-6 m (closed form (3.9)).
  g::Mechanism m = load("prototype_table_3_1");
  for (g::Leg& leg : m.legs) leg.cone_half_angle = 89 * kDeg;
  const double phi = 20 * kDeg, z = 0.35;
  l::ConstraintSet set = l::ConstraintSet::mechanical();
  set.set(ConstraintKind::det_j_sign, true);
  set.det_j_reference_sign = l::det_j_sign(m, pose(0, 0, z, phi));
  const double R = l::singular_cylinder_radius(m, set, phi);
  // Bisection on the sign along +y.
  double lo = 0.0, hi = R + 0.02;
  ASSERT_NE(l::det_j_sign(m, pose(0, hi, z, phi)), set.det_j_reference_sign);
  while (hi - lo > 1e-9) {
    const double mid = 0.5 * (lo + hi);
    (l::det_j_sign(m, pose(0, mid, z, phi)) == set.det_j_reference_sign ? lo : hi) = mid;
  }
  EXPECT_NEAR(lo, R, 1e-6);
  expect_only(m, pose(0, R + 0.005, z, phi), set, ConstraintKind::det_j_sign);
}

TEST(Constraints, DetJEqualsTheGeometryModulesJacobian) {
  // Oracle: geometry::jacobian6 (J of eq. (2.29), LU determinant) at seeded random poses; the
  // constraint computes det J = det(A) / prod(b) from its own leg points. Both actuation cases.
  for (const char* actuation : {"case1", "case2"}) {
    g::Mechanism m = load("optimum_2_coupled_table_3_2");
    if (std::string(actuation) == "case2") g::set_actuation(m, {g::Joint::theta1, g::Joint::delta_theta3});
    l::ConstraintSet set = l::ConstraintSet::leg_length_only().set(ConstraintKind::det_j_sign, true);
    std::mt19937_64 rng(4242);
    std::uniform_real_distribution<double> u(-1, 1);
    int compared = 0;
    for (int k = 0; k < 300; ++k) {
      const g::Pose p = pose(0.08 * u(rng), 0.08 * u(rng), 0.35 + 0.1 * u(rng), 25 * kDeg * u(rng),
                             25 * kDeg * u(rng), 25 * kDeg * u(rng));
      Eigen::Matrix<double, 6, 6> J;
      double det = 0.0;
      if (!g::jacobian6(m, p, J, det)) continue;
      const l::ConstraintReport rep = l::evaluate_constraints(m, p, set);
      EXPECT_NEAR(rep.det_j, det, 1e-9 * std::abs(det)) << actuation << " seed 4242 sample " << k;
      EXPECT_EQ(l::det_j_sign(m, p), det > 0 ? 1.0 : -1.0);
      ++compared;
    }
    EXPECT_GT(compared, 100) << actuation;
  }
}

TEST(Constraints, NamesRoundTripAndBadNamesAreRejected) {
  for (int k = 0; k < l::kConstraintKinds; ++k) {
    const auto kind = static_cast<ConstraintKind>(k);
    EXPECT_EQ(l::parse_constraint_kind(l::to_string(kind)), kind);
  }
  EXPECT_EQ(l::parse_constraint_kind("3.4"), ConstraintKind::cone);
  EXPECT_EQ(l::parse_constraint_kind("(3.11)"), ConstraintKind::singular_cylinder);
  EXPECT_THROW(l::parse_constraint_kind("cones"), std::invalid_argument);
}

TEST(Constraints, FastTestDecidesAsTheReportAtRandomPoses) {
  // Property: satisfies_constraints() == evaluate_constraints().ok() (seeded random poses).
  const g::Mechanism m = load("optimum_2_coupled_table_3_2");
  l::ConstraintSet set = all_with_singularities();
  set.det_j_reference_sign = -1.0;
  std::mt19937_64 rng(346);
  std::uniform_real_distribution<double> u(-1, 1);
  int inside = 0;
  for (int k = 0; k < 3000; ++k) {
    const g::Pose p = pose(0.06 * u(rng), 0.06 * u(rng), 0.35 + 0.15 * u(rng), 10 * kDeg * u(rng),
                           10 * kDeg * u(rng), 10 * kDeg * u(rng));
    const bool fast = l::satisfies_constraints(m, p, set);
    EXPECT_EQ(fast, l::evaluate_constraints(m, p, set).ok()) << "seed 346 sample " << k;
    inside += fast;
  }
  EXPECT_GT(inside, 100);
  EXPECT_LT(inside, 2900);
}

TEST(Constraints, CheckerPreparedForAnOrientationDecidesAsTheReport) {
  // Property: ConstraintChecker(m, Q, set)(p) == evaluate_constraints(m, (p, Q), set).ok(), and
  // the first violated constraint it names is violated in the report (seeded random positions,
  // several orientations, each constraint set including the orientation-only (3.10)).
  const g::Mechanism m = load("optimum_1_constant_orientation_table_3_2");
  std::mt19937_64 rng(2718);
  std::uniform_real_distribution<double> u(-1, 1);
  const std::vector<l::ConstraintSet> sets = {l::ConstraintSet::mechanical(),
                                              l::ConstraintSet::constant_orientation(),
                                              l::ConstraintSet::coupled(-1.0),
                                              all_with_singularities()};
  int inside = 0, outside = 0;
  for (int q = 0; q < 6; ++q) {
    const Eigen::Matrix3d Q =
        g::rotation_from_euler({35 * kDeg * u(rng), 12 * kDeg * u(rng), 12 * kDeg * u(rng)});
    for (const l::ConstraintSet& set : sets) {
      const l::ConstraintChecker check(m, Q, set);
      for (int k = 0; k < 400; ++k) {
        const g::Pose p{Eigen::Vector3d(0.15 * u(rng), 0.15 * u(rng), 0.2 + 0.2 * u(rng)), Q};
        ConstraintKind first = ConstraintKind::none;
        const bool ok = check(p.p, &first);
        const l::ConstraintReport rep = l::evaluate_constraints(m, p, set);
        ASSERT_EQ(ok, rep.ok()) << "orientation " << q << " sample " << k;
        if (ok) {
          EXPECT_EQ(first, ConstraintKind::none);
          ++inside;
        } else {
          EXPECT_TRUE(rep.violated(first)) << l::to_string(first);
          ++outside;
        }
      }
    }
  }
  EXPECT_GT(inside, 500);
  EXPECT_GT(outside, 500);
}

}  // namespace
