// Tests of loci/singularity_free_region.hpp: the sign convention against the numeric det(J),
// side volumes against Monte Carlo and the shell volume, the flood fill against dense sampling
// of the locus along the grid edges, slivers, convergence.

#include "loci/singularity_free_region.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "../geometry/test_mechanisms.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "geometry/jacobians.hpp"
#include "geometry/mechanism_io.hpp"
#include "geometry/orientation.hpp"
#include "loci/shell_workspace.hpp"
#include "loci/type2_locus.hpp"
#include "loci/type2_sections.hpp"

namespace pmloci::loci {
namespace {

constexpr double kDeg = M_PI / 180.0;

geometry::Mechanism with_case(geometry::Mechanism m, ActuationCase c) {
  geometry::set_actuation(m, c == ActuationCase::case1
                                 ? std::vector<geometry::Joint>{geometry::Joint::theta2,
                                                                geometry::Joint::theta3}
                                 : std::vector<geometry::Joint>{geometry::Joint::theta1,
                                                                geometry::Joint::delta_theta3});
  return m;
}

geometry::Mechanism figure_mechanism() {
  return geometry::load_mechanism(test::mechanism_path("figure_b207_r300.json"));
}

/// A point of the workspace on the z axis side: the first in_shells node of a column scan.
Eigen::Vector3d interior_point(const std::vector<LegShell>& shells, const Box3& box) {
  const Eigen::Vector3d mid = 0.5 * (box.lo + box.hi);
  for (int t = 0; t <= 200; ++t) {
    const Eigen::Vector3d p(mid.x(), mid.y(), box.lo.z() + (box.hi.z() - box.lo.z()) * (0.3 + 0.4 * t / 200.0));
    if (in_shells(shells, p)) return p;
  }
  ADD_FAILURE() << "no interior point on the middle column";
  return mid;
}

// Oracle: det(J) of geometry::jacobians (J = -B^{-1} A from the IK) has the sign of det_basis at
// 400 random reachable poses, both cases (the derivation in the header comment).
TEST(SingularityFreeRegion, SignOfDetJIsSignOfLocusPolynomial) {
  for (ActuationCase c : {ActuationCase::case1, ActuationCase::case2}) {
    const geometry::Mechanism m = with_case(figure_mechanism(), c);
    const Type2Locus l = Type2Locus::family(m, c);
    const auto poses = test::random_reachable_poses(m, 77, 400);
    ASSERT_EQ(poses.size(), 400u);
    for (const geometry::Pose& pose : poses) {
      const double dj = geometry::jacobians(m, geometry::solve_ik(m, pose)).det_J;
      EXPECT_EQ(dj > 0, l.det_basis(pose) > 0);
      const DenseLocus d = make_dense_locus(l.at_orientation(pose.Q), Box3{});
      EXPECT_EQ(locus_side(d, pose.p), dj > 0 ? 1 : -1);
    }
  }
}

// Oracle: the two sides add up to the workspace (voxels), which agrees with the Gauss-Kronrod
// shell volume within the voxel discretisation, and the det > 0 side agrees with a Monte Carlo
// estimate (200000 uniform points of the box, independent of the voxel grid) within 4 sigma plus
// the discretisation.
TEST(SingularityFreeRegion, SideVolumesMatchMonteCarloAndShellVolume) {
  for (ActuationCase c : {ActuationCase::case1, ActuationCase::case2}) {
    const geometry::Mechanism m = figure_mechanism();
    const Eigen::Matrix3d Q = geometry::rotation_from_euler({10 * kDeg, 30 * kDeg, 30 * kDeg});
    const auto shells = leg_shells(m, Q);
    VoxelGrid g;
    g.box = shell_bounding_box(shells, 0.0);
    g.n = {60, 60, 60};
    const DenseLocus d = make_dense_locus(Type2Locus::family(m, c).at_orientation(Q), g.box);
    const Membership inside = shell_membership(shells);
    const SideVolumes v = side_volumes(d, g, inside);
    EXPECT_NEAR(v.positive + v.negative, v.workspace, 1e-12);
    const double exact = shell_volume(shells, 1e-9, 0.0).volume;
    EXPECT_NEAR(v.workspace, exact, 0.02 * exact);
    std::mt19937 rng(99);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const int n = 200000;
    int hits = 0;
    const Membership positive = positive_side(d, inside);
    for (int t = 0; t < n; ++t) {
      const Eigen::Vector3d p = g.box.lo + (g.box.hi - g.box.lo).cwiseProduct(
                                               Eigen::Vector3d(u(rng), u(rng), u(rng)));
      hits += positive(p);
    }
    const double frac = static_cast<double>(hits) / n;
    const double mc = frac * g.box.volume();
    const double sigma = std::sqrt(frac * (1 - frac) / n) * g.box.volume();
    EXPECT_NEAR(v.positive, mc, 4 * sigma + 0.02 * exact) << "case " << static_cast<int>(c);
    EXPECT_GT(v.positive, 0.0);
    EXPECT_GT(v.negative, 0.0);  // the locus cuts this workspace in both cases
  }
}

// Oracle: dense sampling of the locus polynomial along the grid edges. (1) No edge between two
// region voxels crosses the locus (64 samples per edge have the region's sign), (2) the numeric
// det(J) has the region's sign at the voxel centres, (3) the region is maximal: every face
// neighbour of the region's sign in the workspace left out is separated by a sign change found
// by 4000-point sampling of its edge, (4) volumes: region <= workspace voxels <= shell volume plus
// discretisation, and the two resolutions converge.
TEST(SingularityFreeRegion, FloodFillNeverCrossesTheLocusAndIsMaximal) {
  for (ActuationCase c : {ActuationCase::case2, ActuationCase::case1}) {
    const geometry::Mechanism m = with_case(figure_mechanism(), c);
    const Eigen::Matrix3d Q = geometry::rotation_from_euler({10 * kDeg, 10 * kDeg, 10 * kDeg});
    const auto shells = leg_shells(m, Q);
    VoxelGrid g;
    g.box = shell_bounding_box(shells, 0.0);
    g.n = {24, 24, 24};
    const DenseLocus d = make_dense_locus(Type2Locus::family(m, c).at_orientation(Q), g.box);
    const Membership inside = shell_membership(shells);
    const Eigen::Vector3d seed = interior_point(shells, g.box);
    const RegionConvergence rc = singularity_free_region_convergence(d, seed, g, inside);
    const SingularityFreeRegion& R = rc.coarse;
    ASSERT_TRUE(R.seed_valid) << R.reason;
    ASSERT_TRUE(rc.fine.seed_valid) << rc.fine.reason;
    EXPECT_GT(R.voxels, 10u);
    std::size_t left_out = 0, region_slivers = 0;
    int det_checked = 0;
    for (int i = 0; i < g.n[0]; ++i) {
      for (int j = 0; j < g.n[1]; ++j) {
        for (int k = 0; k < g.n[2]; ++k) {
          if (!R.contains(i, j, k)) continue;
          const Eigen::Vector3d p = g.centre(i, j, k);
          ASSERT_TRUE(inside(p));
          ASSERT_EQ(locus_side(d, p), R.sign);
          if ((i + j + k) % 7 == 0) {
            const geometry::InverseKinematics ik = geometry::solve_ik(m, geometry::Pose{p, Q});
            if (ik.reachable) {
              ++det_checked;
              EXPECT_EQ(geometry::jacobians(m, ik).det_J > 0 ? 1 : -1, R.sign);
            }
          }
          const int ijk[3] = {i, j, k};
          for (int a = 0; a < 3; ++a) {
            int nb[3] = {i, j, k};
            nb[a] = ijk[a] + 1;
            if (nb[a] >= g.n[static_cast<std::size_t>(a)]) continue;
            const Eigen::Vector3d q = g.centre(nb[0], nb[1], nb[2]);
            if (R.contains(nb[0], nb[1], nb[2])) continue;  // checked below for region pairs
            if (!inside(q) || locus_side(d, q) != R.sign) continue;
            // Left out although of the same sign: the edge must carry a sign change.
            ++left_out;
            bool change = false;
            double prev = d(p);
            for (int t = 1; t <= 4000 && !change; ++t) {
              const double v = d(p + (q - p) * (t / 4000.0));
              change = v * prev <= 0;
              prev = v;
            }
            EXPECT_TRUE(change) << "edge " << p.transpose() << " -> " << q.transpose();
          }
          for (int a = 0; a < 3; ++a) {
            int nb[3] = {i, j, k};
            nb[a] = ijk[a] + 1;
            if (!R.contains(nb[0], nb[1], nb[2])) continue;
            // Two region voxels: a locus point on their edge is allowed only as a blocked edge
            // (a sliver; the two are connected through other edges), counted in sliver_edges.
            const Eigen::Vector3d q = g.centre(nb[0], nb[1], nb[2]);
            bool change = false;
            for (int t = 1; t <= 4000 && !change; ++t) {
              change = locus_side(d, p + (q - p) * (t / 4000.0)) != R.sign;
            }
            region_slivers += change;
          }
        }
      }
    }
    EXPECT_GT(det_checked, 0);
    // Every blocked same-sign edge carries a sign change found by sampling, and conversely.
    EXPECT_EQ(left_out + region_slivers, R.sliver_edges);
    EXPECT_LE(R.volume, R.workspace_volume);
    const double exact = shell_volume(shells, 1e-9, 0.0).volume;
    EXPECT_LE(rc.fine.volume, rc.fine.workspace_volume);
    EXPECT_NEAR(rc.fine.workspace_volume, exact, 0.03 * exact);
    EXPECT_LT(std::abs(rc.difference), 0.15 * rc.fine.volume);
    EXPECT_LT(rc.fine.volume, rc.fine.workspace_volume);  // the locus cuts this workspace
    RecordProperty("coarse_volume_m3", std::to_string(rc.coarse.volume));
    RecordProperty("fine_volume_m3", std::to_string(rc.fine.volume));
  }
}

// Finding, oracle the numeric det(J) of geometry::jacobians: inside the 5a conic of Figs. 4.3
// (ellipse) and 4.5 (circle), at its centre, det J < 0 in pmloci's conventions (row order (4.2),
// IK branch of inverse_kinematics.hpp), while the thesis's (4.25) calls the inside det(J1) > 0.
// The region inside, flood-filled from the centre, is (all but 1 % of) the det < 0 side.
TEST(SingularityFreeRegion, InsideTheConicDetJIsNegative) {
  const geometry::EulerAngles figures[2] = {{10 * kDeg, 30 * kDeg, 30 * kDeg}, {10 * kDeg, 0, 0}};
  for (const geometry::EulerAngles& e : figures) {
    const geometry::Mechanism m = figure_mechanism();
    const Eigen::Matrix3d Q = geometry::rotation_from_euler(e);
    const Conic5a k = conic_5a(m, Q);
    ASSERT_TRUE(k.type == "ellipse" || k.type == "circle") << k.type;
    const auto shells = leg_shells(m, Q);
    VoxelGrid g;
    g.box = shell_bounding_box(shells, 0.0);
    g.n = {40, 40, 40};
    Eigen::Vector3d c(k.centre.x(), k.centre.y(), 0.0);
    bool found = false;
    for (int t = 0; t <= 400 && !found; ++t) {
      c.z() = g.box.lo.z() + (g.box.hi.z() - g.box.lo.z()) * t / 400.0;
      found = in_shells(shells, c) && geometry::solve_ik(m, geometry::Pose{c, Q}).reachable;
    }
    ASSERT_TRUE(found);
    c.z() += 0.05;  // well inside
    const geometry::InverseKinematics ik = geometry::solve_ik(m, geometry::Pose{c, Q});
    ASSERT_TRUE(ik.reachable);
    EXPECT_LT(geometry::jacobians(m, ik).det_J, 0.0);
    const DenseLocus d =
        make_dense_locus(Type2Locus::family(m, ActuationCase::case1).at_orientation(Q), g.box);
    const SingularityFreeRegion R = singularity_free_region(d, c, g, shell_membership(shells));
    ASSERT_TRUE(R.seed_valid) << R.reason;
    EXPECT_EQ(R.sign, -1);
    // The connected region is the det < 0 side but for a few voxels cut off near the boundary.
    const double negative = side_volumes(d, g, shell_membership(shells)).negative;
    EXPECT_LE(R.volume, negative);
    EXPECT_GT(R.volume, 0.99 * negative);
  }
}

// Oracle: the locus of the parallel platform (case 1, theta = psi = 0) is the cylinder
// x^2 + y^2 = R^2, R^2 = b^2 + r^2 - 2 b r cos(phi) ((4.20)); in the workspace cut by the plugged
// predicate |(x, y)| < R / 2 it is missed, so the region is the whole (voxel) workspace; and with
// the leg-length workspace alone the region inside the cylinder is that of x^2 + y^2 < R^2.
TEST(SingularityFreeRegion, RegionIsTheWorkspaceWhenTheLocusMissesIt) {
  const geometry::Mechanism m = figure_mechanism();
  const double phi = 10 * kDeg;
  const Eigen::Matrix3d Q = geometry::rotation_from_euler({phi, 0, 0});
  const auto shells = leg_shells(m, Q);
  const double b = m.family->b, r = m.family->r;
  const double R = std::sqrt(b * b + r * r - 2 * b * r * std::cos(phi));
  VoxelGrid g;
  g.box = shell_bounding_box(shells, 0.0);
  g.n = {40, 40, 40};
  const DenseLocus d =
      make_dense_locus(Type2Locus::family(m, ActuationCase::case1).at_orientation(Q), g.box);
  const Membership cylinder = [&](const Eigen::Vector3d& p) {
    return in_shells(shells, p) && p.head<2>().norm() < R / 2;
  };
  Eigen::Vector3d seed = interior_point(shells, g.box);
  seed.head<2>().setZero();
  ASSERT_TRUE(cylinder(seed));
  const SingularityFreeRegion a = singularity_free_region(d, seed, g, cylinder);
  ASSERT_TRUE(a.seed_valid) << a.reason;
  EXPECT_EQ(a.voxels, a.workspace_voxels);
  EXPECT_EQ(a.volume, a.workspace_volume);
  EXPECT_EQ(a.sliver_edges, 0u);
  const SingularityFreeRegion full = singularity_free_region(d, seed, g, shell_membership(shells));
  ASSERT_TRUE(full.seed_valid);
  std::size_t inner = 0;
  for (int i = 0; i < g.n[0]; ++i) {
    for (int j = 0; j < g.n[1]; ++j) {
      for (int k = 0; k < g.n[2]; ++k) {
        const Eigen::Vector3d p = g.centre(i, j, k);
        if (in_shells(shells, p) && p.head<2>().norm() < R) ++inner;
      }
    }
  }
  EXPECT_EQ(full.voxels, inner);  // the workspace inside the cylinder is connected here
}

// Oracle: a synthetic locus (x - 0.42)(x - 0.4201), a slab 0.1 mm thick between the voxel
// centres 0.35 and 0.45 of a unit box with 10 voxels per axis: both centres are positive, the
// sign comparison alone would cross it, the roots of the x-lines stop the fill at x < 0.42.
TEST(SingularityFreeRegion, ThinSliverBetweenNodesIsNotCrossed) {
  DenseLocus d;
  d.dx = 2;
  d.c = {0.42 * 0.4201, -(0.42 + 0.4201), 1.0};
  VoxelGrid g;
  g.box.lo = Eigen::Vector3d::Zero();
  g.box.hi = Eigen::Vector3d::Ones();
  g.n = {10, 10, 10};
  EXPECT_EQ(locus_side(d, g.centre(3, 0, 0)), 1);
  EXPECT_EQ(locus_side(d, g.centre(4, 0, 0)), 1);
  const SingularityFreeRegion R = singularity_free_region(d, Eigen::Vector3d(0.1, 0.5, 0.5), g, {});
  ASSERT_TRUE(R.seed_valid);
  EXPECT_EQ(R.voxels, 400u);
  EXPECT_EQ(R.sliver_edges, 100u);
  EXPECT_DOUBLE_EQ(R.volume, 0.4);
  EXPECT_EQ(R.workspace_voxels, 1000u);
  const SingularityFreeRegion other =
      singularity_free_region(d, Eigen::Vector3d(0.9, 0.5, 0.5), g, {});
  EXPECT_EQ(other.voxels, 600u);
}

TEST(SingularityFreeRegion, SeedsWithoutRegionAndBadInput) {
  DenseLocus d;
  d.dx = 1;
  d.c = {-0.5, 1.0};  // x = 0.5
  VoxelGrid g;
  g.box.hi = Eigen::Vector3d::Ones();
  g.n = {8, 8, 8};
  const Membership ball = [](const Eigen::Vector3d& p) { return (p - Eigen::Vector3d(0.5, 0.5, 0.5)).norm() < 0.4; };
  EXPECT_EQ(singularity_free_region(d, Eigen::Vector3d(0.5, 0.5, 0.5), g, ball).reason,
            "the seed is on the Type II locus");
  const SingularityFreeRegion out = singularity_free_region(d, Eigen::Vector3d(0.01, 0.01, 0.01), g, ball);
  EXPECT_FALSE(out.seed_valid);
  EXPECT_EQ(out.reason, "the seed is outside the workspace");
  // Seed at x = 0.49 with its voxel centre at 0.4375: same side, valid; x = 0.501, centre 0.5625.
  EXPECT_TRUE(singularity_free_region(d, Eigen::Vector3d(0.49, 0.5, 0.5), g, ball).seed_valid);
  EXPECT_TRUE(singularity_free_region(d, Eigen::Vector3d(0.501, 0.5, 0.5), g, ball).seed_valid);
  // Locus x = 0.4, 4 voxels per axis: the seed x = 0.45 lies in the voxel of centre 0.375,
  // across the locus; the fill starts from the neighbour of centre 0.625 (2 x 4 x 4 voxels).
  DenseLocus d4;
  d4.dx = 1;
  d4.c = {-0.4, 1.0};
  VoxelGrid g4;
  g4.box.hi = Eigen::Vector3d::Ones();
  g4.n = {4, 4, 4};
  const SingularityFreeRegion next = singularity_free_region(d4, Eigen::Vector3d(0.45, 0.5, 0.5), g4, {});
  ASSERT_TRUE(next.seed_valid) << next.reason;
  EXPECT_EQ(next.voxels, 32u);
  EXPECT_EQ(next.sign, 1);
  EXPECT_THROW(singularity_free_region(d, Eigen::Vector3d(2, 0, 0), g, ball), std::invalid_argument);
  g.n = {1, 8, 8};
  EXPECT_THROW(singularity_free_region(d, Eigen::Vector3d(0.5, 0.5, 0.5), g, ball),
               std::invalid_argument);
  EXPECT_THROW(side_volumes(d, g, ball), std::invalid_argument);
}

}  // namespace
}  // namespace pmloci::loci
