// Plain scene geometry of the loci figures (plotting/locus_scene.hpp).
#include "plotting/locus_scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/mechanism_io.hpp"
#include "geometry/orientation.hpp"
#include "tests/geometry/test_mechanisms.hpp"

namespace pmloci::plotting {
namespace {

constexpr double kDeg = M_PI / 180.0;

geometry::Mechanism family_r300() {
  return geometry::load_mechanism(test::mechanism_path("figure_b207_r300.json"));
}

// Oracle: the closed form (4.20). With a parallel platform the case-1 locus is the circle
// x^2 + y^2 = R^2, R^2 = b^2 + r^2 - 2 b r cos(phi), and so is the case-2 locus (its factor
// x^2 + y^2 - R^2, README); every sampled point must lie on it and inside the workspace.
TEST(LocusScene, ParallelPlatformCirclesOfBothCases) {
  const geometry::Mechanism m = family_r300();
  const double phi = 10 * kDeg;
  const Eigen::Matrix3d Q = geometry::rotation_from_euler({phi, 0, 0});
  const auto shells = loci::leg_shells(m, Q);
  const double b = m.family->b, r = m.family->r;
  const double R = std::sqrt(b * b + r * r - 2 * b * r * std::cos(phi));
  const std::vector<double> heights = {0.25, 0.35};
  for (const loci::Type2Locus& locus : {loci::type2_locus_case1(m), loci::type2_locus_case2(m)}) {
    const SceneLayer layer =
        locus_section_layer(locus.at_orientation(Q), shells, heights, "locus", "red");
    ASSERT_FALSE(layer.polylines.empty()) << "case " << static_cast<int>(locus.actuation());
    for (const Polyline3& line : layer.polylines) {
      // Interior points lie on the curve; the end points may be cuts at the workspace boundary,
      // on the chord of one grid cell.
      for (std::size_t k = 1; k + 1 < line.size(); ++k) {
        EXPECT_NEAR(line[k].head<2>().norm(), R, 1e-9) << "case " << static_cast<int>(locus.actuation());
        EXPECT_TRUE(loci::in_shells(shells, line[k]));
      }
      for (const Eigen::Vector3d& p : line) {
        EXPECT_TRUE(std::abs(p.z() - heights[0]) < 1e-12 || std::abs(p.z() - heights[1]) < 1e-12);
        EXPECT_NEAR(p.head<2>().norm(), R, 2e-5);  // chord of a 1/240 cell
      }
    }
  }
}

// Oracle: an independent kernel. The case-1 points, sampled from det(basis) collapsed at the
// orientation, satisfy the generated conic of condition 5a (loci::conic_5a) and the full-pose
// det_basis; the case-2 points satisfy det_basis at the full pose. Relative to the size of the
// terms at the point (the evaluation's rounding), at 30 seeded orientations.
TEST(LocusScene, PointsSatisfyTheLocusAtSeededOrientations) {
  const geometry::Mechanism m = family_r300();
  const loci::Type2Locus c1 = loci::type2_locus_case1(m), c2 = loci::type2_locus_case2(m);
  std::mt19937 rng(4711);
  std::uniform_real_distribution<double> angle(-40 * kDeg, 40 * kDeg);
  int checked = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const geometry::EulerAngles e{angle(rng), angle(rng), angle(rng)};
    const Eigen::Matrix3d Q = geometry::rotation_from_euler(e);
    const auto shells = loci::leg_shells(m, Q);
    const loci::Conic5a k = loci::conic_5a(m, Q);
    double scale = 0;
    for (double c : k.E) scale = std::max(scale, std::abs(c));
    ZeroSetOptions options;
    options.grid = 121;
    for (const loci::Type2Locus* locus : {&c1, &c2}) {
      const loci::XyzPolynomial f = locus->at_orientation(Q);
      const SceneLayer layer = locus_section_layer(f, shells, {0.3}, "l", "red", options);
      for (const Polyline3& line : layer.polylines) {
        for (std::size_t i = 1; i + 1 < line.size(); ++i) {
          const Eigen::Vector3d& p = line[i];
          double terms = 0;
          for (std::size_t t = 0; t < f.exponents.size(); ++t) {
            terms += std::abs(f.coefficients[t] * std::pow(p.x(), f.exponents[t][0]) *
                              std::pow(p.y(), f.exponents[t][1]) * std::pow(p.z(), f.exponents[t][2]));
          }
          const double full = locus->det_basis(geometry::Pose{p, Q});
          EXPECT_LE(std::abs(full), 1e-10 * terms) << "seed 4711 trial " << trial;
          if (locus == &c1) {
            const double x = p.x(), y = p.y();
            const double conic = k.E[0] * x * x + k.E[1] * y * y + k.E[2] * x * y + k.E[3] * x +
                                 k.E[4] * y + k.E[5];
            EXPECT_LE(std::abs(conic), 1e-10 * scale) << "seed 4711 trial " << trial;
          }
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 1000);
}

// Oracle: the shells themselves. Every sampled boundary point is on one leg's inner or outer
// sphere at its height and satisfies every other shell.
TEST(LocusScene, WorkspaceLayerLiesOnTheShells) {
  const geometry::Mechanism m = geometry::load_mechanism(test::mechanism_path("prototype_table_3_1.json"));
  const Eigen::Matrix3d Q = geometry::rotation_from_euler({10 * kDeg, 10 * kDeg, 10 * kDeg});
  const auto shells = loci::leg_shells(m, Q);
  const SceneLayer layer = workspace_section_layer(shells, {0.2, 0.3, 0.4}, 90);
  ASSERT_GE(layer.polylines.size(), 3u);
  for (const Polyline3& line : layer.polylines) {
    for (const Eigen::Vector3d& p : line) {
      double best = 1;
      for (const loci::LegShell& s : shells) {
        const double d = (p - s.centre).norm();
        best = std::min({best, std::abs(d - s.r_in), std::abs(d - s.r_out)});
        EXPECT_GE(d, s.r_in - 1e-9);
        EXPECT_LE(d, s.r_out + 1e-9);
      }
      EXPECT_LT(best, 1e-12);
    }
  }
}

// Oracle: (4.20). At phi = 0 with a parallel platform the case-1 locus vanishes identically.
TEST(LocusScene, VanishingLocusIsReported) {
  const geometry::Mechanism m = family_r300();
  const Eigen::Matrix3d Q = Eigen::Matrix3d::Identity();
  const SceneLayer layer = locus_section_layer(loci::type2_locus_case1(m).at_orientation(Q),
                                               loci::leg_shells(m, Q), {0.3}, "c1", "red");
  EXPECT_TRUE(layer.polylines.empty());
  EXPECT_NE(layer.note.find("vanishes identically"), std::string::npos);
}

TEST(LocusScene, SpreadHeightsAndBadArguments) {
  const std::vector<double> z = spread_heights(0.1, 0.5, 3);
  ASSERT_EQ(z.size(), 3u);
  EXPECT_DOUBLE_EQ(z[0], 0.2);
  EXPECT_DOUBLE_EQ(z[1], 0.3);
  EXPECT_DOUBLE_EQ(z[2], 0.4);
  EXPECT_THROW(spread_heights(0.5, 0.1, 3), std::invalid_argument);
  EXPECT_THROW(spread_heights(0.1, 0.5, 0), std::invalid_argument);
  const geometry::Mechanism m = family_r300();
  const auto shells = loci::leg_shells(m, Eigen::Matrix3d::Identity());
  EXPECT_THROW(workspace_section_layer(shells, {}), std::invalid_argument);
  EXPECT_THROW(workspace_section_layer(shells, {0.3}, 4), std::invalid_argument);
  ZeroSetOptions bad;
  bad.grid = 2;
  EXPECT_THROW(locus_section_layer(loci::XyzPolynomial{}, shells, {0.3}, "l", "red", bad),
               std::invalid_argument);
}

}  // namespace
}  // namespace pmloci::plotting
