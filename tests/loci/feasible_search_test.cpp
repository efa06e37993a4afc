// Tests of loci/feasible_search.hpp and of the certified emptiness of V1
// (loci/constrained_workspace.hpp). Oracles: dense independent sampling with the full constraint
// report (evaluate_constraints, not the checker the search uses), the ray search started at a
// feasible centre found by that sampling, and the interval enclosures checked against point
// evaluations.

#include "loci/feasible_search.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/mechanism_io.hpp"
#include "geometry/orientation.hpp"
#include "loci/constrained_workspace.hpp"
#include "loci/design_sweep.hpp"
#include "loci/interval.hpp"
#include "loci/shell_workspace.hpp"

namespace {

namespace g = pmloci::geometry;
namespace l = pmloci::loci;
using l::ConstraintKind;
using l::EmptinessStatus;
constexpr double kDeg = M_PI / 180.0;

g::Mechanism load(const std::string& name) {
  return g::load_mechanism(PMLOCI_DATA_DIR "/mechanisms/" + name + ".json");
}

/// The template of the sweeps with the platform radius b [m].
l::SweepSpec spec_with_b(double b) {
  l::SweepSpec spec;
  spec.base = load("optimum_1_constant_orientation_table_3_2");
  spec.base.family->b = b;
  return spec;
}

/// Feasible points of a dense grid (spacing h [m]) over the outer-sphere box cut by the (3.11)
/// square, decided by evaluate_constraints() (the full report); a cheap necessary test (outer
/// spheres, cylinder, z > 0) written here skips the points that cannot be feasible.
std::vector<Eigen::Vector3d> sample_feasible(const g::Mechanism& m, const Eigen::Matrix3d& Q,
                                             const l::ConstraintSet& set, double h,
                                             std::size_t max_points) {
  const std::vector<l::LegShell> shells = l::leg_shells(m, Q);
  const double R = l::singular_cylinder_radius(m, set, std::atan2(-Q(0, 1), Q(1, 1)));
  Eigen::Vector3d lo(-R, -R, 0.0), hi(R, R, 1e9);
  for (const l::LegShell& s : shells) {
    lo = lo.cwiseMax((s.centre.array() - s.r_out).matrix());
    hi = hi.cwiseMin((s.centre.array() + s.r_out).matrix());
  }
  std::vector<Eigen::Vector3d> out;
  for (double x = lo.x() + 0.5 * h; x < hi.x(); x += h) {
    for (double y = lo.y() + 0.5 * h; y < hi.y(); y += h) {
      if (x * x + y * y >= R * R) continue;
      for (double z = lo.z() + 0.5 * h; z < hi.z(); z += h) {
        const Eigen::Vector3d p(x, y, z);
        bool may = true;
        for (const l::LegShell& s : shells) may = may && (p - s.centre).norm() <= s.r_out;
        if (may && l::evaluate_constraints(m, g::Pose{p, Q}, set).ok()) {
          out.push_back(p);
          if (out.size() >= max_points) return out;
        }
      }
    }
  }
  return out;
}

TEST(FeasibleSearch, SmallWorkspaceMissedByTheCentreGridIsFound) {
  // Equilateral (alpha1, alpha2, r) = (5 deg, 0 deg, 345 mm), b = 207 mm, l = 180/180/360 mm,
  // beta = 35 deg, at (phi_av, 0, 0): the 12^3 centre grid of S3 has no feasible node, yet the
  // workspace exists. Oracle: dense sampling (5 mm) finds feasible points; the ray search
  // started at the sampled point nearest to their centroid gives V1 = 0.000230 m^3 (the value
  // of an independent numpy model of chapter 3); the centre of the certified search may
  // differ, hence 3 %.
  const l::SweepSpec spec = spec_with_b(0.207);
  const g::Mechanism m = l::design_mechanism(spec, 5 * kDeg, 0.0, 0.345);
  const double phi = l::phi_average(0.207, 0.345, 5 * kDeg);
  const Eigen::Matrix3d Q = g::rotation_from_euler({phi, 0, 0});
  const l::ConstraintSet set = l::ConstraintSet::constant_orientation();
  const std::vector<Eigen::Vector3d> sampled = sample_feasible(m, Q, set, 0.005, 100000);
  ASSERT_FALSE(sampled.empty());
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : sampled) mean += p;
  mean /= static_cast<double>(sampled.size());
  l::RaySearchOptions at;
  at.centre = *std::min_element(sampled.begin(), sampled.end(), [&](const auto& a, const auto& b) {
    return (a - mean).norm() < (b - mean).norm();
  });
  const l::ConstantOrientationWorkspace oracle = l::constant_orientation_workspace(m, Q, set, at);
  EXPECT_NEAR(oracle.volume, 0.000230, 0.000005);

  const l::ConstantOrientationWorkspace w = l::constant_orientation_workspace(m, Q, set);
  EXPECT_EQ(w.emptiness, EmptinessStatus::not_empty);
  EXPECT_FALSE(w.empty);
  EXPECT_GT(w.search_boxes, 0);  // the 12^3 grid alone found nothing
  EXPECT_NEAR(w.volume, oracle.volume, 0.03 * oracle.volume);
  EXPECT_TRUE(l::satisfies_constraints(m, g::Pose{w.centre, Q}, set));
}

TEST(FeasibleSearch, NoFalseEmptyOnTheEdgesOfTheFigureGrid) {
  // The README figure's grid (as Fig. 3.3): alpha1 = 5..85 deg (17), r = 1.5 b..3 b (21),
  // b = 207.846 mm, and the b = 207 mm; the false zeros of a grid-only centre search lie
  // on the edges. Every edge design: if dense sampling (8 mm) finds a feasible point, V1 must be
  // "not empty" and > 0; "proven empty" and "undecided" must never meet a sampled feasible
  // point. (At r = 1.5 b, alpha1 <= 30 deg the constraints nearly touch — the best sampled point
  // violates (3.3) by 2 mm with the cones satisfied — and the default budget ends undecided.)
  int found_by_search = 0, proven_empty = 0, decided = 0, designs_run = 0;
  for (const double b : {0.207846, 0.207}) {
    const l::SweepSpec spec = spec_with_b(b);
    std::vector<std::pair<double, double>> designs;
    for (int i = 0; i < 17; ++i) {
      for (int j = 0; j < 21; ++j) {
        if (i == 0 || i == 16 || j == 0 || j == 20) {
          designs.emplace_back((5.0 + 5.0 * i) * kDeg, 1.5 * b + 1.5 * b * j / 20.0);
        }
      }
    }
    for (const auto& [alpha1, r] : designs) {
      const g::Mechanism m = l::design_mechanism(spec, alpha1, 0.0, r);
      const double phi = l::phi_average(b, r, alpha1);
      if (std::isnan(phi)) continue;
      const Eigen::Matrix3d Q = g::rotation_from_euler({phi, 0, 0});
      const l::ConstraintSet set = l::ConstraintSet::constant_orientation();
      const l::ConstantOrientationWorkspace w = l::constant_orientation_workspace(m, Q, set);
      const bool sampled = !sample_feasible(m, Q, set, 0.008, 1).empty();
      SCOPED_TRACE(::testing::Message() << "b = " << b << ", alpha1 = " << alpha1 / kDeg
                                        << " deg, r = " << r << " m: " << l::to_string(w.emptiness)
                                        << ", V1 = " << w.volume << ", boxes " << w.search_boxes);
      if (sampled) {
        EXPECT_EQ(w.emptiness, EmptinessStatus::not_empty);
        EXPECT_GT(w.volume, 0.0);
      }
      ++designs_run;
      decided += w.emptiness != EmptinessStatus::undecided;
      found_by_search += w.emptiness == EmptinessStatus::not_empty && w.search_boxes > 0;
      proven_empty += w.emptiness == EmptinessStatus::proven_empty;
    }
  }
  // The grid exercises both proofs: designs the centre grid missed, and empty designs.
  EXPECT_GT(found_by_search, 0);
  EXPECT_GT(proven_empty, 0);
  EXPECT_GE(decided, 0.9 * designs_run);
}

TEST(FeasibleSearch, PrunedBoxesContainNoFeasiblePoint) {
  // Property: a box the bound declares infeasible has no feasible point; 400 random boxes of
  // random sizes (1 to 80 mm) in the search region of two mechanisms, 64 random points each,
  // decided by evaluate_constraints(). Seed printed on failure.
  const std::uint64_t seed = 346;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const l::SweepSpec spec = spec_with_b(0.207);
  const std::vector<std::pair<g::Mechanism, Eigen::Matrix3d>> cases = {
      {load("optimum_1_constant_orientation_table_3_2"), g::rotation_from_euler({28.0459 * kDeg, 0, 0})},
      {l::design_mechanism(spec, 5 * kDeg, 0.0, 0.345),
       g::rotation_from_euler({l::phi_average(0.207, 0.345, 5 * kDeg), 0, 0})},
      {load("prototype_table_3_1"), g::rotation_from_euler({10 * kDeg, 20 * kDeg, 10 * kDeg})}};
  int pruned = 0;
  for (const auto& [m, Q] : cases) {
    const l::ConstraintSet set = l::ConstraintSet::mechanical();
    const l::ConstraintBoxBound bound(m, Q, set);
    const auto region = l::leg_length_bounding_box(m, Q, set);
    for (int k = 0; k < 400; ++k) {
      const double size = 0.001 + 0.079 * u(rng);
      Eigen::Vector3d lo;
      for (int a = 0; a < 3; ++a) lo[a] = region[0][a] + u(rng) * (region[1][a] - region[0][a]);
      const Eigen::Vector3d hi = lo + Eigen::Vector3d::Constant(size);
      const ConstraintKind kind = bound.violated_everywhere(lo, hi);
      if (kind == ConstraintKind::none) continue;
      ++pruned;
      for (int s = 0; s < 64; ++s) {
        const Eigen::Vector3d p = lo + Eigen::Vector3d(u(rng), u(rng), u(rng)) * size;
        const l::ConstraintReport rep = l::evaluate_constraints(m, g::Pose{p, Q}, set);
        EXPECT_FALSE(rep.ok()) << "seed " << seed << ", box " << k << ", " << l::to_string(kind);
        EXPECT_TRUE(rep.violated(kind) || rep.violated(ConstraintKind::leg_length))
            << "seed " << seed << ", box " << k << ", " << l::to_string(kind);
      }
    }
  }
  EXPECT_GT(pruned, 100);
}

TEST(FeasibleSearch, ProvenEmptyAndUndecidedAreReported) {
  // Legs too short to meet: the outer spheres do not intersect, proven with no box. A budget of
  // one box ends "undecided", never "empty".
  g::Mechanism m = load("optimum_1_constant_orientation_table_3_2");
  for (g::Leg& leg : m.legs) leg.l5 = leg.l2 + 0.01, leg.l1 = 0.02;
  const Eigen::Matrix3d Q = g::rotation_from_euler({28 * kDeg, 0, 0});
  const l::FeasibleSearchResult r = l::find_feasible_point(m, Q, l::ConstraintSet::mechanical());
  EXPECT_EQ(r.status, EmptinessStatus::proven_empty);
  // Cones of half-angle 1 deg: a thin feasible set remains (dense sampling finds it); the cone
  // bound prunes boxes, and the search never answers "proven empty" there.
  g::Mechanism narrow = load("optimum_1_constant_orientation_table_3_2");
  for (g::Leg& leg : narrow.legs) leg.cone_half_angle = 1 * kDeg;
  const l::FeasibleSearchResult full = l::find_feasible_point(narrow, Q, l::ConstraintSet::mechanical());
  ASSERT_FALSE(sample_feasible(narrow, Q, l::ConstraintSet::mechanical(), 0.01, 1).empty());
  EXPECT_NE(full.status, EmptinessStatus::proven_empty) << full.boxes << " boxes";
  EXPECT_GT(full.pruned_by[static_cast<std::size_t>(ConstraintKind::cone)], 0);
  l::FeasibleSearchOptions tiny;
  tiny.max_boxes = 1;
  const l::FeasibleSearchResult cut = l::find_feasible_point(narrow, Q, l::ConstraintSet::mechanical(), tiny);
  EXPECT_EQ(cut.status, EmptinessStatus::undecided);
  l::RaySearchOptions o;
  o.search = tiny;
  const l::ConstantOrientationWorkspace w =
      l::constant_orientation_workspace(narrow, Q, l::ConstraintSet::mechanical(), o);
  EXPECT_EQ(w.emptiness, EmptinessStatus::undecided);
  EXPECT_EQ(w.volume, 0.0);
}

TEST(Interval, EnclosesTheRoundedOperations) {
  // Outward rounding: the exact results (long double here, more precise than double) lie inside.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  for (int k = 0; k < 1000; ++k) {
    const double a = u(rng), b = u(rng);
    const l::Interval s = l::Interval(a) + b, p = l::Interval(a) * b, q = l::Interval(a) / b;
    const long double es = static_cast<long double>(a) + b, ep = static_cast<long double>(a) * b,
                      eq = static_cast<long double>(a) / b;
    EXPECT_TRUE(s.lo <= es && es <= s.hi);
    EXPECT_TRUE(p.lo <= ep && ep <= p.hi);
    EXPECT_TRUE(q.lo <= eq && eq <= q.hi);
  }
  EXPECT_TRUE((l::Interval(0.0) * l::Interval(-1, 2)).is_point_zero());
  EXPECT_EQ(l::square(l::Interval(-1, 2)).lo, 0.0);
  EXPECT_EQ((l::Interval(1.0) / l::Interval(-1, 1)).hi, std::numeric_limits<double>::infinity());
}

}  // namespace
