// Tests of loci/constrained_workspace.hpp: V1 by the spherical search of section 3.3.3.2.
// Oracles: the exact leg-length volume (loci::shell_volume, Gauss-Kronrod on circular-arc
// sections), Monte Carlo membership, a finer resolution, and the constraint report at the
// boundary points.

#include "loci/constrained_workspace.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "geometry/mechanism_io.hpp"
#include "geometry/orientation.hpp"
#include "loci/shell_workspace.hpp"

namespace {

namespace g = pmloci::geometry;
namespace l = pmloci::loci;
using l::ConstraintKind;
constexpr double kDeg = M_PI / 180.0;

g::Mechanism load(const std::string& name) {
  return g::load_mechanism(PMLOCI_DATA_DIR "/mechanisms/" + name + ".json");
}

l::ConstraintSet leg_length_and_floor() {
  return l::ConstraintSet::leg_length_only().set(ConstraintKind::z_floor, true);
}

TEST(ConstrainedWorkspace, LegLengthOnlyMatchesTheExactShellVolumeWhenStarShaped) {
  // First optimum (Table 3.2) at (28, 0, 0) deg: with (3.3) and (3.8) only, every ray leaves the
  // region once (all_crossings finds one interval per ray), so the first-exit search measures
  // the whole region. Exact oracle: shell_volume (error estimate < 1e-8 m^3). Tolerance 0.3 %:
  // the quadrature error of the 2 deg x 6 deg direction grid (the convergence test below).
  const g::Mechanism m = load("optimum_1_constant_orientation_table_3_2");
  const Eigen::Matrix3d Q = g::rotation_from_euler({28 * kDeg, 0, 0});
  const l::ShellVolume exact = l::shell_volume(l::leg_shells(m, Q), 1e-9, 0.0);
  l::RaySearchOptions o;
  const l::ConstantOrientationWorkspace first = l::constant_orientation_workspace(m, Q, leg_length_and_floor(), o);
  o.mode = l::RayMode::all_crossings;
  const l::ConstantOrientationWorkspace all = l::constant_orientation_workspace(m, Q, leg_length_and_floor(), o);
  EXPECT_EQ(all.non_star_rays, 0);
  EXPECT_NEAR(first.volume / exact.volume, 1.0, 3e-3) << first.volume << " vs " << exact.volume;
  // all_crossings bisects the spheres (tolerance 0.5 mm) instead of intersecting them exactly.
  EXPECT_NEAR(all.volume / exact.volume, 1.0, 5e-3);
  EXPECT_EQ(first.active_counts[static_cast<std::size_t>(ConstraintKind::leg_length)] +
                first.active_counts[static_cast<std::size_t>(ConstraintKind::z_floor)],
            89 * 60 + 2);
}

TEST(ConstrainedWorkspace, NonStarShapedRegionFirstExitMeasuresTheVisiblePart) {
  // Prototype (Table 3.1) at phi = 5 deg, (3.3) and (3.8): the inner spheres make the region
  // non-star-shaped from any centre. The first-exit search (the thesis's) then measures only the
  // part visible from O_c: it agrees with the Monte Carlo visible volume, not with the exact
  // volume, which all_crossings recovers.
  const g::Mechanism m = load("prototype_table_3_1");
  const Eigen::Matrix3d Q = g::rotation_from_euler({5 * kDeg, 0, 0});
  const l::ShellVolume exact = l::shell_volume(l::leg_shells(m, Q), 1e-9, 0.0);
  l::RaySearchOptions o;
  o.mode = l::RayMode::all_crossings;
  o.march_step = 0.005;
  const l::ConstantOrientationWorkspace all = l::constant_orientation_workspace(m, Q, leg_length_and_floor(), o);
  o.mode = l::RayMode::first_exit;
  const l::ConstantOrientationWorkspace first = l::constant_orientation_workspace(m, Q, leg_length_and_floor(), o);
  const l::MonteCarloVolume mc =
      l::monte_carlo_volume(m, Q, leg_length_and_floor(), 200000, 7, first.centre, 0.002);
  EXPECT_GT(all.non_star_rays, 0);
  EXPECT_NEAR(all.volume / exact.volume, 1.0, 1e-2);
  EXPECT_NEAR(mc.volume, exact.volume, 4 * mc.standard_error);
  EXPECT_LT(first.volume, 0.95 * exact.volume);
  EXPECT_NEAR(first.volume, mc.visible_volume, 4 * mc.standard_error + 0.01 * mc.visible_volume);
}

TEST(ConstrainedWorkspace, AllConstraintsConvergeAndAgreeWithMonteCarlo) {
  // First optimum with the constraints of step S6 (3.3, 3.4, 3.7, 3.8, 3.10, 3.11).
  // Convergence: the thesis's 91 x 61 directions against 181 x 121 and a 4x finer radial
  // tolerance; Monte Carlo (200000 samples, seed 11) within 4 sigma plus the resolution error.
  const g::Mechanism m = load("optimum_1_constant_orientation_table_3_2");
  const Eigen::Matrix3d Q = g::rotation_from_euler({28.0459 * kDeg, 0, 0});
  const l::ConstraintSet set = l::ConstraintSet::constant_orientation();
  const l::ConstantOrientationWorkspace coarse = l::constant_orientation_workspace(m, Q, set);
  l::RaySearchOptions fine;
  fine.n_polar = 181;
  fine.n_azimuth = 121;
  fine.tolerance = 0.125e-3;
  fine.march_step = 0.01;
  fine.centre = coarse.centre;
  const l::ConstantOrientationWorkspace f = l::constant_orientation_workspace(m, Q, set, fine);
  const double diff = std::abs(coarse.volume - f.volume) / f.volume;
  EXPECT_LT(diff, 5e-3) << coarse.volume << " vs " << f.volume;
  l::RaySearchOptions all;
  all.mode = l::RayMode::all_crossings;
  all.centre = coarse.centre;
  const l::ConstantOrientationWorkspace a = l::constant_orientation_workspace(m, Q, set, all);
  const l::MonteCarloVolume mc = l::monte_carlo_volume(m, Q, set, 200000, 11, coarse.centre, 0.003);
  EXPECT_NEAR(coarse.volume, mc.volume, 4 * mc.standard_error + 5e-3 * mc.volume);
  EXPECT_NEAR(a.volume, coarse.volume, 2e-3 * coarse.volume);
  // Visible from the centre = the whole region here (star-shaped within the MC resolution).
  EXPECT_NEAR(mc.visible_volume, mc.volume, 2 * mc.standard_error);
}

TEST(ConstrainedWorkspace, BoundaryPointsAreFeasibleInsideAndViolateTheirLabelOutside) {
  const g::Mechanism m = load("optimum_1_constant_orientation_table_3_2");
  const Eigen::Matrix3d Q = g::rotation_from_euler({28 * kDeg, 0, 0});
  const l::ConstraintSet set = l::ConstraintSet::constant_orientation();
  l::RaySearchOptions o;
  o.n_polar = 31;
  o.n_azimuth = 21;
  const l::ConstantOrientationWorkspace w = l::constant_orientation_workspace(m, Q, set, o);
  ASSERT_FALSE(w.empty);
  for (int i = 0; i < w.n_polar; ++i) {
    for (int j = 0; j < w.n_azimuth; ++j) {
      const Eigen::Vector3d b = w.boundary_point(i, j);
      const Eigen::Vector3d d = (b - w.centre).normalized();
      const ConstraintKind k = w.active[static_cast<std::size_t>(i * w.n_azimuth + j)];
      EXPECT_TRUE(l::satisfies_constraints(m, g::Pose{b - d * o.tolerance, Q}, set)) << i << "," << j;
      const l::ConstraintReport out = l::evaluate_constraints(m, g::Pose{b + d * o.tolerance, Q}, set);
      EXPECT_FALSE(out.ok()) << i << "," << j;
      // Beyond a leg-length limit the cone and collisions of that leg are undefined (not
      // evaluated), so a cone label at a corner with (3.3) shows as a leg-length violation.
      if (!out.violated(ConstraintKind::leg_length)) {
        EXPECT_TRUE(out.violated(k)) << i << "," << j << " " << l::to_string(k);
      }
    }
  }
}

TEST(ConstrainedWorkspace, ConeConstraintIsTheMostFrequentActiveLabelAtTheFirstOptimum) {
  // Thesis 3.3.3.3: "the limited angular range of the spherical joints is the constraint that
  // limits the workspace most"; and (3.11) was never violated.
  const g::Mechanism m = load("optimum_1_constant_orientation_table_3_2");
  const l::ConstantOrientationWorkspace w = l::constant_orientation_workspace(
      m, g::rotation_from_euler({28.0459 * kDeg, 0, 0}), l::ConstraintSet::constant_orientation());
  const auto& c = w.active_counts;
  const int cone = c[static_cast<std::size_t>(ConstraintKind::cone)];
  for (int k = 0; k < l::kConstraintKinds; ++k) {
    if (k != static_cast<int>(ConstraintKind::cone)) {
      EXPECT_GT(cone, c[static_cast<std::size_t>(k)]) << k;
    }
  }
  EXPECT_EQ(c[static_cast<std::size_t>(ConstraintKind::singular_cylinder)], 0);
}

TEST(ConstrainedWorkspace, EmptyWhenRotationSignIsViolated) {
  // Prototype at its phi_av = 0 (alpha1 = 0): (3.10) phi > 0 fails everywhere.
  const g::Mechanism m = load("prototype_table_3_1");
  const l::ConstantOrientationWorkspace w = l::constant_orientation_workspace(
      m, Eigen::Matrix3d::Identity(), l::ConstraintSet::constant_orientation());
  EXPECT_TRUE(w.empty);
  EXPECT_EQ(w.volume, 0.0);
}

TEST(ConstrainedWorkspace, BadOptionsNameTheField) {
  const g::Mechanism m = load("prototype_table_3_1");
  l::RaySearchOptions o;
  o.n_polar = 2;
  try {
    l::constant_orientation_workspace(m, Eigen::Matrix3d::Identity(), l::ConstraintSet::mechanical(), o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("n_polar"), std::string::npos);
  }
  o = {};
  o.tolerance = 1.0;
  EXPECT_THROW(l::constant_orientation_workspace(m, Eigen::Matrix3d::Identity(), l::ConstraintSet::mechanical(), o),
               std::invalid_argument);
}

TEST(CoordinateRanges, TableThreeTwoDeltaZOfTheFirstOptimum) {
  // Table 3.2, first optimum: Delta z = +-190 mm. Single-coordinate z range on the z axis at
  // (phi_av, 0, 0) with (3.3), (3.4), (3.7), (3.8): [0, 382] mm, half-width 191 mm (0.5 %).
  const g::Mechanism m = load("optimum_1_constant_orientation_table_3_2");
  const auto r = l::coordinate_ranges(m, {0, 0, 0.19, 28.0459 * kDeg, 0, 0}, l::ConstraintSet::mechanical(), false);
  EXPECT_NEAR(r[2].half_width(), 0.190, 0.190 * 0.03);
  EXPECT_EQ(r[2].lower_active, ConstraintKind::z_floor);
  EXPECT_TRUE(l::satisfies_constraints(m, g::Pose::from_euler({0, 0, r[2].upper - 1e-6}, {28.0459 * kDeg, 0, 0}),
                                       l::ConstraintSet::mechanical()));
  EXPECT_FALSE(l::satisfies_constraints(m, g::Pose::from_euler({0, 0, r[2].upper + 1e-6}, {28.0459 * kDeg, 0, 0}),
                                        l::ConstraintSet::mechanical()));
}

TEST(CoordinateRanges, PrototypeYawRangeThesisDeltaPsi15AndDeltaZ180) {
  // Table 3.2, prototype: Delta psi = +-15 deg (the yaw, rotation about z_p: psi of (3.17) at
  // theta = 0) and Delta z = +-180 mm. pmloci, single-coordinate ranges at x = y = 0, mid z,
  // (3.3), (3.4), (3.7), (3.8): Delta z = +-185 mm, Delta psi = +-15.6 deg. Tolerance 5 %: the
  // table rounds to 10 mm and 1 deg.
  const g::Mechanism m = load("prototype_table_3_1");
  const l::ConstraintSet set = l::ConstraintSet::mechanical();
  const auto z = l::coordinate_ranges(m, {0, 0, 0.35, 0, 0, 0}, set, true);
  EXPECT_NEAR(z[2].half_width(), 0.180, 0.05 * 0.180);
  const double mid = 0.5 * (z[2].lower + z[2].upper);
  const auto r = l::coordinate_ranges(m, {0, 0, mid, 0, 0, 0}, set, true);
  EXPECT_NEAR(r[5].half_width() / kDeg, 15.0, 0.05 * 15.0);
  EXPECT_EQ(r[5].upper_active, ConstraintKind::cone);
}

}  // namespace
