// The leg-length workspace as an intersection of spherical shells (sections 4.2.2, 4.2.8).
#include "loci/shell_workspace.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include "geometry/inverse_kinematics.hpp"
#include "geometry/orientation.hpp"
#include "tests/geometry/test_mechanisms.hpp"

namespace pmloci::loci {
namespace {

Eigen::Vector2d arc_point(const SectionArc& a, double t) {
  return a.centre + a.radius * Eigen::Vector2d(std::cos(t), std::sin(t));
}

// Start and end in the direction of travel: counter-clockwise on outer circles, clockwise on
// inner ones, so that the region is on the left.
Eigen::Vector2d arc_start(const SectionArc& a) { return arc_point(a, a.outer ? a.from : a.to); }
Eigen::Vector2d arc_end(const SectionArc& a) { return arc_point(a, a.outer ? a.to : a.from); }

// Closed loops: every arc's end is the start of exactly one arc (its successor) and every arc is
// the successor of exactly one arc, to 1e-9 m, so the successor map is a permutation whose cycles
// are the loops.
// Returns the number of loops (-1 if the arcs do not form loops).
int expect_closed_loops(const ShellSection& s, const std::string& what) {
  const std::size_t n = s.arcs.size();
  std::vector<int> predecessors(n, 0), next(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    int successors = 0;
    for (std::size_t j = 0; j < n; ++j) {
      if ((arc_end(s.arcs[i]) - arc_start(s.arcs[j])).norm() <= 1e-9) {
        ++successors;
        ++predecessors[j];
        next[i] = static_cast<int>(j);
      }
    }
    EXPECT_EQ(successors, 1) << what << ": arc " << i << " of " << n << " (leg " << s.arcs[i].leg
                             << (s.arcs[i].outer ? " outer" : " inner") << ") ends at "
                             << arc_end(s.arcs[i]).transpose();
  }
  bool permutation = true;
  for (std::size_t j = 0; j < n; ++j) {
    EXPECT_EQ(predecessors[j], 1) << what << ": arc " << j;
    permutation = permutation && predecessors[j] == 1 && next[j] >= 0;
  }
  if (!permutation) return -1;
  int loops = 0;
  std::vector<bool> seen(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    if (seen[i]) continue;
    ++loops;
    for (std::size_t k = i; !seen[k]; k = static_cast<std::size_t>(next[k])) seen[k] = true;
  }
  return loops;
}

// Every arc point is on the boundary of the membership region: at samples along each arc, a
// point slightly inside (against the outward normal: radial on outer circles, towards the centre
// on inner ones) satisfies in_shells and a point slightly outside does not. The offset stays below
// the distance to every other sphere and below the radius, so only the arc's own constraint can
// change across it.
// Returns the number of samples checked.
int expect_on_boundary(const std::vector<LegShell>& shells, const ShellSection& s,
                       const std::string& what) {
  constexpr int kSamples = 12;
  int checked = 0;
  for (const SectionArc& a : s.arcs) {
    // A circle of radius rho moves |p - c|^2 by 2 rho eps over the offset: below 1e-6 m (a plane
    // through a pole) that is at the rounding level of the squared distances, too small to probe.
    if (a.radius < 1e-6) continue;
    for (int k = 0; k < kSamples; ++k) {
      const double t = a.from + (a.to - a.from) * (k + 0.5) / kSamples;
      const Eigen::Vector2d q = arc_point(a, t);
      const Eigen::Vector3d p(q.x(), q.y(), s.z);
      double clearance = std::numeric_limits<double>::infinity();
      for (std::size_t j = 0; j < shells.size(); ++j) {
        const double d = (p - shells[j].centre).norm();
        const bool own = static_cast<int>(j) == a.leg;
        if (!(own && a.outer)) clearance = std::min(clearance, std::abs(d - shells[j].r_out));
        if (!(own && !a.outer) && shells[j].r_in > 0.0) {
          clearance = std::min(clearance, std::abs(d - shells[j].r_in));
        }
      }
      if (clearance < 1e-9) continue;  // a sample on another sphere (a corner of the region)
      const double eps = std::min({1e-6, 0.25 * clearance, 0.25 * a.radius});
      const Eigen::Vector2d n2 = (q - a.centre).normalized() * (a.outer ? 1.0 : -1.0);
      const Eigen::Vector3d step(eps * n2.x(), eps * n2.y(), 0.0);
      EXPECT_TRUE(in_shells(shells, p - step)) << what << ": inside of leg " << a.leg
                                               << (a.outer ? " outer" : " inner") << " at " << q.transpose();
      EXPECT_FALSE(in_shells(shells, p + step)) << what << ": outside of leg " << a.leg
                                                << (a.outer ? " outer" : " inner") << " at " << q.transpose();
      ++checked;
    }
  }
  return checked;
}

// Oracle: a grid count of in_shells at cell centres. A cell whose centre lies farther than the
// cell's half-diagonal delta from every sphere is wholly inside or wholly outside (the distance to
// a centre is 1-Lipschitz), so the exact area lies in [h^2 N_in, h^2 (N_in + N_boundary)] (N_in:
// cells certainly inside, N_boundary: the others within delta of a sphere), and so does the
// centre count. Stated tolerance of the comparison: h^2 N_boundary. The grid covers the
// intersection of the bounding boxes of the outer circles, which contains the section.
struct GridArea {
  double count = 0.0, lower = 0.0, upper = 0.0, cell = 0.0;
};

GridArea grid_area(const std::vector<LegShell>& shells, double z, int n) {
  double x0 = -std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = x1;
  for (const LegShell& sh : shells) {
    const double dz = z - sh.centre.z();
    const double r = std::sqrt(std::max(0.0, sh.r_out * sh.r_out - dz * dz));
    x0 = std::max(x0, sh.centre.x() - r);
    x1 = std::min(x1, sh.centre.x() + r);
    y0 = std::max(y0, sh.centre.y() - r);
    y1 = std::min(y1, sh.centre.y() + r);
  }
  GridArea g;
  if (!(x1 > x0 && y1 > y0)) return g;
  const double hx = (x1 - x0) / n, hy = (y1 - y0) / n, delta = 0.5 * std::hypot(hx, hy);
  g.cell = std::max(hx, hy);
  long inside = 0, certain = 0, boundary = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const Eigen::Vector3d p(x0 + (i + 0.5) * hx, y0 + (j + 0.5) * hy, z);
      inside += in_shells(shells, p) ? 1 : 0;
      bool in = true, out = false;
      for (const LegShell& sh : shells) {
        const double d = (p - sh.centre).norm();
        in = in && d >= sh.r_in + delta && d <= sh.r_out - delta;
        out = out || d < sh.r_in - delta || d > sh.r_out + delta;
      }
      certain += in ? 1 : 0;
      boundary += !in && !out ? 1 : 0;
    }
  }
  g.count = static_cast<double>(inside) * hx * hy;
  g.lower = static_cast<double>(certain) * hx * hy;
  g.upper = static_cast<double>(certain + boundary) * hx * hy;
  return g;
}

void expect_area_matches_grid(const std::vector<LegShell>& shells, const ShellSection& s, int n,
                              const std::string& what) {
  const GridArea g = grid_area(shells, s.z, n);
  EXPECT_GE(s.area, g.lower - 1e-12) << what << " (grid count " << g.count << ")";
  EXPECT_LE(s.area, g.upper + 1e-12) << what << " (grid count " << g.count << ")";
  EXPECT_NEAR(s.area, g.count, g.upper - g.lower + 1e-12) << what;
}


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

// Oracle: closed form. Two legs with the same shell (and one more shell cutting them) bound the
// section once: the area is that of one leg's annulus cut by the third.
TEST(ShellWorkspace, IdenticalShellsOfTwoLegsCountOnce) {
  const LegShell same{Eigen::Vector3d(0.1, -0.2, 0.05), 0.18, 0.54};
  const std::vector<LegShell> one = {same}, two = {same, same};
  for (double z : {0.05, 0.2, 0.3}) {
    const ShellSection s1 = shell_section(one, z), s2 = shell_section(two, z);
    EXPECT_NEAR(s2.area, s1.area, 1e-14) << z;
    EXPECT_EQ(s2.arcs.size(), s1.arcs.size()) << z;
  }
  const LegShell cut{Eigen::Vector3d(0.5, -0.2, 0.05), 0.0, 0.5};
  const std::vector<LegShell> pair = {same, cut}, triple = {same, cut, same};
  for (double z : {0.05, 0.25}) {
    EXPECT_NEAR(shell_section(triple, z).area, shell_section(pair, z).area, 1e-14) << z;
  }
}

// Oracle: convergence. Split at the heights where two traces are tangent (kinks of the area),
// the error estimate is honest: the prototype at phi = 28 deg, z > 0, at tolerance 1e-10 is
// within the tolerance of the converged value (split at the poles only it was 9.8e-10 m^3 off
// with an estimate of 3e-12).
TEST(ShellWorkspace, VolumeErrorEstimateHoldsAcrossTangencyHeights) {
  const geometry::Mechanism m = geometry::load_mechanism(test::mechanism_path("prototype_table_3_1.json"));
  const std::vector<LegShell> shells = leg_shells(m, geometry::rotation_from_euler({28 * M_PI / 180, 0, 0}));
  const ShellVolume coarse = shell_volume(shells, 1e-10, 0.0), fine = shell_volume(shells, 1e-13, 0.0);
  EXPECT_LT(std::abs(coarse.volume - fine.volume), 1e-10);
  EXPECT_LT(coarse.error_estimate, 1e-10);
  EXPECT_NEAR(fine.volume, 0.150618661012713, 1e-12);  // the exact sections' volume (exact_shell_section_test)
}

// Oracle: scale invariance, V(1000 x shells) = 1e9 V(shells). The prototype in metres x 1000
// (a file with "length": "m" and the mm numbers: a 1e8 m^3 region) with the absolute tolerance
// 1e-9 m^3 that the tool passes never finished: rounding noise of the section areas is far above
// 1e-9 m^3 there. Now the intervals at the noise level are accepted and the work is bounded.
TEST(ShellWorkspace, VolumeOfAHugeRegionFinishesWithTheScaledValue) {
  const geometry::Mechanism m = geometry::load_mechanism(test::mechanism_path("prototype_table_3_1.json"));
  const std::vector<LegShell> shells = leg_shells(m, geometry::rotation_from_euler({28 * M_PI / 180, 0, 0}));
  std::vector<LegShell> big = shells;
  for (LegShell& s : big) {
    s.centre *= 1000.0;
    s.r_in *= 1000.0;
    s.r_out *= 1000.0;
  }
  const ShellVolume v = shell_volume(shells, 1e-12, 0.0);
  const ShellVolume huge = shell_volume(big, 1e-9, 0.0);
  EXPECT_TRUE(huge.converged);
  EXPECT_LT(huge.sections, 100000) << "evaluations";
  EXPECT_NEAR(huge.volume / 1e9, v.volume, 1e-11 * v.volume);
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


// Regression: figure geometry (b, r) = (207, 300) mm at (phi, theta, psi) = (10, 30, 30) deg
// (standard Euler angles (1.1)), z = 225 mm. The inner sphere of leg 1 cuts through the outer
// sphere of leg 3 near (95, -293) and (162, -243) mm, so the section is one loop whose boundary
// runs from (162, -243) mm along the outer circle of leg 3 through (300, 30) mm. Oracles: the loop
// property, the boundary property and the grid bracket of the area (see the helpers above).
TEST(ShellWorkspace, FigureGeometrySectionAt225mmKeepsEveryArc) {
  const geometry::Mechanism m = geometry::load_mechanism(test::mechanism_path("figure_b207_r300.json"));
  const double deg = M_PI / 180;
  const std::vector<LegShell> shells =
      leg_shells(m, geometry::rotation_from_euler(geometry::EulerAngles{10 * deg, 30 * deg, 30 * deg}));
  const ShellSection s = shell_section(shells, 0.225);
  ASSERT_FALSE(s.arcs.empty());
  EXPECT_EQ(expect_closed_loops(s, "z 225 mm"), 1);
  EXPECT_GT(expect_on_boundary(shells, s, "z 225 mm"), 0);
  expect_area_matches_grid(shells, s, 2000, "z 225 mm");
  // The arc through (300, 30) mm: outer circle of leg 3, starting at the cut with the inner
  // circle of leg 1 near (162, -243) mm.
  const Eigen::Vector2d through(0.300, 0.030), near_start(0.162, -0.243);
  int found = 0;
  for (const SectionArc& a : s.arcs) {
    if (a.leg != 2 || !a.outer) continue;
    const Eigen::Vector2d v = through - a.centre;
    EXPECT_NEAR(v.norm(), a.radius, 0.005);  // (300, 30) mm is within 5 mm of that circle
    double t = std::atan2(v.y(), v.x());
    while (t < a.from) t += 2 * M_PI;
    if (t <= a.to) {
      ++found;
      EXPECT_LT((arc_start(a) - near_start).norm(), 0.001) << arc_start(a).transpose();
    }
  }
  EXPECT_EQ(found, 1);
}

// Tangent circles (exact in floating point). Oracle: closed forms. External tangency at the
// point the uncut circle used to be tested at: the section is one point (area 0, no arc).
// Internal tangency there: the section is the small disc.
TEST(ShellWorkspace, TangentCirclesAreCutAtTheContactPoint) {
  const std::vector<LegShell> external = {{Eigen::Vector3d(0, 0, 0), 0.0, 0.5},
                                          {Eigen::Vector3d(0.75, 0, 0), 0.0, 0.25}};
  const ShellSection e = shell_section(external, 0.0);
  EXPECT_TRUE(e.arcs.empty()) << e.arcs.size() << " arcs";
  EXPECT_NEAR(e.area, 0.0, 1e-15);
  const std::vector<LegShell> internal = {{Eigen::Vector3d(0, 0, 0), 0.0, 0.5},
                                          {Eigen::Vector3d(-0.25, 0, 0), 0.0, 0.25}};
  const ShellSection i = shell_section(internal, 0.0);
  EXPECT_NEAR(i.area, M_PI * 0.25 * 0.25, 1e-15);
  ASSERT_EQ(i.arcs.size(), 1u);
  EXPECT_EQ(i.arcs[0].leg, 1);
  EXPECT_NEAR(i.arcs[0].to - i.arcs[0].from, 2 * M_PI, 1e-15);
  EXPECT_EQ(expect_closed_loops(i, "internal tangency"), 1);
  // A hole tangent to the outer boundary: a disc minus a touching disc, bounded by both full
  // circles (two loops through the contact point, so the end-to-start matching is ambiguous).
  const std::vector<LegShell> hole = {{Eigen::Vector3d(0, 0, 0), 0.0, 0.5},
                                      {Eigen::Vector3d(-0.25, 0, 0), 0.25, 2.0}};
  const ShellSection h = shell_section(hole, 0.0);
  EXPECT_NEAR(h.area, M_PI * (0.25 - 0.0625), 1e-15);
  ASSERT_EQ(h.arcs.size(), 2u);
  for (const SectionArc& a : h.arcs) {
    EXPECT_NEAR(a.to - a.from, 2 * M_PI, 1e-15);
    EXPECT_LT((arc_start(a) - Eigen::Vector2d(-0.5, 0)).norm(), 1e-15);
  }
}

// Property test over orientations and heights for every bundled mechanism and the asymmetric
// fixture: closed loops, arcs on the boundary of in_shells, Green area in the grid bracket.
// Heights: evenly spaced in the z range of the section and at the poles of the inner spheres.
TEST(ShellWorkspace, SectionsAreClosedBoundariesWithTheGridArea) {
  std::vector<std::pair<std::string, geometry::Mechanism>> mechanisms;
  for (const std::string& f : test::bundled_mechanisms()) {
    mechanisms.emplace_back(f, geometry::load_mechanism(test::mechanism_path(f)));
  }
  mechanisms.emplace_back("asymmetric", test::asymmetric_mechanism());
  std::mt19937 rng(20261214);
  std::uniform_real_distribution<double> angle(-40 * M_PI / 180, 40 * M_PI / 180);
  int sections = 0, nonempty = 0, samples = 0;
  for (const auto& [name, m] : mechanisms) {
    std::vector<geometry::EulerAngles> orientations = {
        geometry::EulerAngles{0, 0, 0},
        geometry::EulerAngles{10 * M_PI / 180, 30 * M_PI / 180, 30 * M_PI / 180}};
    for (int k = 0; k < 10; ++k) orientations.push_back({angle(rng), angle(rng), angle(rng)});
    for (const geometry::EulerAngles& e : orientations) {
      const std::vector<LegShell> shells = leg_shells(m, geometry::rotation_from_euler(e));
      double z0 = -std::numeric_limits<double>::infinity(), z1 = -z0;
      std::vector<double> heights;
      for (const LegShell& sh : shells) {
        z0 = std::max(z0, sh.centre.z() - sh.r_out);
        z1 = std::min(z1, sh.centre.z() + sh.r_out);
        heights.push_back(sh.centre.z() + sh.r_in);
        heights.push_back(sh.centre.z() - sh.r_in);
      }
      for (int k = 1; k <= 12; ++k) heights.push_back(z0 + (z1 - z0) * k / 13.0);
      for (double z : heights) {
        std::ostringstream what;
        what << name << " at (" << e.phi << ", " << e.theta << ", " << e.psi << ") rad, z " << z;
        const ShellSection s = shell_section(shells, z);
        ++sections;
        nonempty += s.arcs.empty() ? 0 : 1;
        EXPECT_GT(expect_closed_loops(s, what.str()), s.arcs.empty() ? -1 : 0) << what.str();
        samples += expect_on_boundary(shells, s, what.str());
        expect_area_matches_grid(shells, s, 300, what.str());
      }
    }
  }
  EXPECT_GT(nonempty, sections / 2);
  EXPECT_GT(samples, 10 * nonempty);
}

}  // namespace
}  // namespace pmloci::loci
