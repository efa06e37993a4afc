// The leg-length workspace as an intersection of spherical shells (sections 4.2.2, 4.2.8).
#include "loci/shell_workspace.hpp"

#include <gtest/gtest.h>

#include <random>

#include "geometry/inverse_kinematics.hpp"
#include "geometry/orientation.hpp"
#include "tests/geometry/test_mechanisms.hpp"

namespace pmloci::loci {
namespace {

// Oracle: closed forms. One shell: section = annulus, volume = 4/3 pi (Ro^3 - Ri^3).
TEST(ShellWorkspace, SingleShellIsExact) {
  const std::vector<LegShell> one = {{Eigen::Vector3d(0.1, -0.2, 0.05), 0.18, 0.54}};
  for (double z : {0.05, 0.2, 0.3, -0.4}) {
    const double dz = z - 0.05;
    const double ro2 = 0.54 * 0.54 - dz * dz, ri2 = std::max(0.0, 0.18 * 0.18 - dz * dz);
    EXPECT_NEAR(shell_section(one, z).area, M_PI * (ro2 - ri2), 1e-14);
  }
  const ShellVolume v = shell_volume(one, 1e-12, -std::numeric_limits<double>::infinity());
  const double exact = 4.0 / 3.0 * M_PI * (std::pow(0.54, 3) - std::pow(0.18, 3));
  EXPECT_NEAR(v.volume, exact, 1e-10);
  EXPECT_LT(v.error_estimate, 1e-10);
}

// Oracle: the volume of the lens of two balls, pi (R + r - d)^2 (d^2 + 2 d r - 3 r^2 + 2 d R +
// 6 r R - 3 R^2) / (12 d).
TEST(ShellWorkspace, LensOfTwoBalls) {
  const double R = 0.5, r = 0.35, d = 0.6;
  const std::vector<LegShell> two = {{Eigen::Vector3d(0, 0, 0), 0.0, R},
                                     {Eigen::Vector3d(0.36, 0.0, 0.48), 0.0, r}};  // |d| = 0.6
  const double exact = M_PI * std::pow(R + r - d, 2) *
                       (d * d + 2 * d * r - 3 * r * r + 2 * d * R + 6 * r * R - 3 * R * R) /
                       (12 * d);
  const ShellVolume v = shell_volume(two, 1e-12, -std::numeric_limits<double>::infinity());
  EXPECT_NEAR(v.volume, exact, 1e-9 * exact);
}

// Oracle: the IK. The section area of the prototype equals the reachable fraction of a fine grid
// (within the grid's resolution), and arc midpoints are on the boundary of reachability.
TEST(ShellWorkspace, PrototypeSectionsAgreeWithTheIk) {
  const geometry::Mechanism m = geometry::load_mechanism(test::mechanism_path("prototype_table_3_1.json"));
  for (const geometry::EulerAngles e : {geometry::EulerAngles{28 * M_PI / 180, 0, 0},
                                        geometry::EulerAngles{0.2, 0.15, -0.1}}) {
    const Eigen::Matrix3d Q = geometry::rotation_from_euler(e);
    const std::vector<LegShell> shells = leg_shells(m, Q);
    for (double z : {0.2, 0.35}) {
      const ShellSection s = shell_section(shells, z);
      ASSERT_GT(s.area, 0.0);
      const int n = 400;
      const double half = 0.6;
      int inside = 0;
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          const Eigen::Vector3d p(-half + (i + 0.5) * 2 * half / n, -half + (j + 0.5) * 2 * half / n, z);
          const geometry::InverseKinematics ik = geometry::solve_ik(m, geometry::Pose{p, Q});
          bool reach = true;
          for (const auto& k : ik.legs) {
            reach = reach && (k.status == geometry::LegStatus::ok || k.status == geometry::LegStatus::above_base);
          }
          inside += reach ? 1 : 0;
          EXPECT_EQ(reach, in_shells(shells, p));
        }
      }
      const double cell = std::pow(2 * half / n, 2);
      EXPECT_NEAR(s.area, inside * cell, 0.01 * s.area) << "z " << z;
      for (const SectionArc& a : s.arcs) {
        const double t = 0.5 * (a.from + a.to);
        const Eigen::Vector2d q = a.centre + a.radius * Eigen::Vector2d(std::cos(t), std::sin(t));
        const Eigen::Vector2d n2 = (q - a.centre).normalized() * (a.outer ? 1.0 : -1.0);
        EXPECT_TRUE(in_shells(shells, Eigen::Vector3d(q.x() - 1e-6 * n2.x(), q.y() - 1e-6 * n2.y(), z)));
        EXPECT_FALSE(in_shells(shells, Eigen::Vector3d(q.x() + 1e-6 * n2.x(), q.y() + 1e-6 * n2.y(), z)));
      }
    }
    // Two tolerances give volumes within the coarser one's estimate.
    const ShellVolume coarse = shell_volume(shells, 1e-6, 0.0), fine = shell_volume(shells, 1e-10, 0.0);
    EXPECT_NEAR(coarse.volume, fine.volume, std::max(coarse.error_estimate, 1e-9));
    EXPECT_GT(fine.volume, 0.0);
  }
}

}  // namespace
}  // namespace pmloci::loci
