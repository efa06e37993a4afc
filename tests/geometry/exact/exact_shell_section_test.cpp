// Exact z-sections of the leg-length workspace (intersection of spherical shells, thesis 4.2.2,
// 4.2.8) and their volume. Oracles: closed forms (annulus, lens of two disks, tangencies, pole
// circles, a pencil of three circles through two points), the double implementation
// loci::shell_section (same arcs and areas on the bundled mechanisms), a rigorous grid bracket
// of the area, the closed-form volumes of one shell and of two balls, loci::shell_volume.
#include "geometry/exact/exact_shell_section.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/mechanism_io.hpp"
#include "geometry/orientation.hpp"
#include "loci/shell_workspace.hpp"
#include "tests/geometry/test_mechanisms.hpp"

namespace pmloci::geometry::exact {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

ShellSphere ball(double x, double y, double z, double r_out, double r_in = 0.0) {
  return ShellSphere{Eigen::Vector3d(x, y, z), r_in, r_out};
}

std::vector<ShellSphere> to_exact(const std::vector<loci::LegShell>& shells) {
  std::vector<ShellSphere> s;
  for (const loci::LegShell& l : shells) s.push_back({l.centre, l.r_in, l.r_out});
  return s;
}

// The closed form is evaluated in double: allow its own rounding (a few ulp) on top of the bound.
void expect_area(const ExactShellSection& s, double closed_form, const std::string& what) {
  const double slack = 16 * DBL_EPSILON * std::abs(closed_form) + 1e-300;
  EXPECT_LE(std::abs(s.area - closed_form), s.area_bound + slack) << what << ": area " << s.area;
  EXPECT_LE(s.area_lower, closed_form + slack) << what;
  EXPECT_GE(s.area_upper, closed_form - slack) << what;
  EXPECT_LE(s.area_bound, 1e-14 * std::max(1.0, std::abs(closed_form))) << what;
}

// Lens of two disks of radii r1, r2 at distance d (closed form).
double lens_area(double r1, double r2, double d) {
  const double a1 = std::acos((d * d + r1 * r1 - r2 * r2) / (2 * d * r1));
  const double a2 = std::acos((d * d + r2 * r2 - r1 * r1) / (2 * d * r2));
  const double k = 0.5 * std::sqrt((-d + r1 + r2) * (d + r1 - r2) * (d - r1 + r2) * (d + r1 + r2));
  return r1 * r1 * a1 + r2 * r2 * a2 - k;
}

// Oracle: closed form. One shell: the section is an annulus pi (s_out - s_in), two full circles.
TEST(ExactShellSection, AnnulusOfOneShell) {
  const std::vector<ShellSphere> one = {ball(0.1, -0.2, 0.05, 0.54, 0.18)};
  for (double z : {0.05, 0.2, 0.3, -0.4}) {
    const double dz = z - 0.05;
    const double so = 0.54 * 0.54 - dz * dz, si = std::max(0.0, 0.18 * 0.18 - dz * dz);
    const ExactShellSection s = exact_shell_section(one, z);
    expect_area(s, M_PI * (so - si), "z " + std::to_string(z));
    ASSERT_EQ(s.arcs.size(), si > 0 ? 2u : 1u);
    for (const ExactSectionArc& a : s.arcs) {
      EXPECT_TRUE(a.full_circle);
      EXPECT_DOUBLE_EQ(a.to - a.from, 2 * M_PI);
    }
    EXPECT_EQ(s.loops, si > 0 ? 2 : 1);
    EXPECT_EQ(s.cut_points, 0);
  }
}

// Oracle: the lens area 2 r^2 acos(d / 2r) - (d / 2) sqrt(4 r^2 - d^2) of two equal disks.
TEST(ExactShellSection, LensOfTwoEqualDisks) {
  const double r = 0.5, d = 0.6;
  const std::vector<ShellSphere> two = {ball(0, 0, 0, r), ball(d, 0, 0, r)};
  const ExactShellSection s = exact_shell_section(two, 0.0);
  expect_area(s, 2 * r * r * std::acos(d / (2 * r)) - 0.5 * d * std::sqrt(4 * r * r - d * d), "lens");
  ASSERT_EQ(s.arcs.size(), 2u);
  EXPECT_EQ(s.vertices, 2);
  EXPECT_EQ(s.loops, 1);
  EXPECT_EQ(s.cut_points, 2);
  // Ends: (0.3, +-0.4); leg 0's arc runs counter-clockwise from (0.3, -0.4) to (0.3, 0.4).
  for (const ExactSectionArc& a : s.arcs) {
    const double sy = a.leg == 0 ? -1.0 : 1.0;
    EXPECT_NEAR((a.start - Eigen::Vector2d(0.3, sy * 0.4)).norm(), 0.0, 1e-15);
    EXPECT_NEAR((a.end - Eigen::Vector2d(0.3, -sy * 0.4)).norm(), 0.0, 1e-15);
  }
  // An annulus cut by a disk: the lens minus a hole of radius 0.125 inside it.
  const std::vector<ShellSphere> holed = {ball(0, 0, 0, r), ball(d, 0, 0, r), ball(0.3, 0, 0, 2.0, 0.125)};
  expect_area(exact_shell_section(holed, 0.0), lens_area(r, r, d) - M_PI / 64, "lens with hole");
}

// Exact tangencies (closed forms). External: an isolated point, area 0, no arc. Internal: the
// small disk. A hole touching the outer circle: two full circles meeting at a pinch point.
// A tangency off the axis: centres (0, 0) and (0.375, 0.5), d = 0.625 = 0.75 - 0.125.
TEST(ExactShellSection, TangenciesAreDecidedExactly) {
  const ExactShellSection e = exact_shell_section({ball(0, 0, 0, 0.5), ball(0.75, 0, 0, 0.25)}, 0.0);
  EXPECT_TRUE(e.empty);
  EXPECT_TRUE(e.arcs.empty());
  EXPECT_EQ(e.area, 0.0);
  EXPECT_EQ(e.tangent_points, 1);
  const ExactShellSection i = exact_shell_section({ball(0, 0, 0, 0.5), ball(-0.25, 0, 0, 0.25)}, 0.0);
  expect_area(i, M_PI / 16, "internal");
  ASSERT_EQ(i.arcs.size(), 1u);
  EXPECT_EQ(i.arcs[0].leg, 1);
  EXPECT_TRUE(i.arcs[0].full_circle);
  EXPECT_EQ(i.tangent_points, 1);
  const ExactShellSection h = exact_shell_section({ball(0, 0, 0, 0.5), ball(-0.25, 0, 0, 2.0, 0.25)}, 0.0);
  expect_area(h, M_PI * (0.25 - 0.0625), "hole");
  ASSERT_EQ(h.arcs.size(), 2u);
  EXPECT_EQ(h.pinch_vertices, 1);
  EXPECT_EQ(h.loops, 1);  // one connected boundary through the pinch point
  const ExactShellSection off = exact_shell_section({ball(0, 0, 0, 0.75), ball(0.375, 0.5, 0, 0.125)}, 0.0);
  expect_area(off, M_PI * 0.125 * 0.125, "off-axis internal");
  EXPECT_EQ(off.tangent_points, 1);
  ASSERT_EQ(off.arcs.size(), 1u);
  // Off-axis external tangency of a hole: the disk of radius 0.5 and a hole of radius 0.125
  // centred at distance 0.625 = 0.5 + 0.125, touching it from outside at (0.3, 0.4).
  const ExactShellSection ext = exact_shell_section({ball(0, 0, 0, 0.5), ball(0.375, 0.5, 0, 3.0, 0.125)}, 0.0);
  expect_area(ext, M_PI * 0.25, "hole touching from outside");
  EXPECT_EQ(ext.tangent_points, 1);
  ASSERT_EQ(ext.arcs.size(), 1u);
  EXPECT_TRUE(ext.arcs[0].full_circle);
  EXPECT_EQ(ext.arcs[0].leg, 0);
}

// Three circles of a pencil through (0, +-0.5): centres (-0.375, 0), (0.375, 0) with r = 0.625
// and (0, 0) with r = 0.5. The lens of the first two lies in the third: area = lens (closed
// form); with the third as a hole, the lens lies in the hole: area 0.
TEST(ExactShellSection, ThreeCirclesThroughCommonPoints) {
  const double r = 0.625, d = 0.75;
  const std::vector<ShellSphere> pencil = {ball(-0.375, 0, 0, r), ball(0.375, 0, 0, r), ball(0, 0, 0, 0.5)};
  const ExactShellSection s = exact_shell_section(pencil, 0.0);
  expect_area(s, lens_area(r, r, d), "pencil");
  EXPECT_EQ(s.cut_points, 2);
  EXPECT_EQ(s.multiple_points, 2);
  ASSERT_EQ(s.arcs.size(), 2u);
  for (const ExactSectionArc& a : s.arcs) EXPECT_NE(a.leg, 2);
  const std::vector<ShellSphere> holed = {ball(-0.375, 0, 0, r), ball(0.375, 0, 0, r), ball(0, 0, 0, 3.0, 0.5)};
  const ExactShellSection h = exact_shell_section(holed, 0.0);
  EXPECT_TRUE(h.empty);
  EXPECT_EQ(h.area, 0.0);
  EXPECT_EQ(h.multiple_points, 2);
  // One common point only: three disks through the origin whose tangent half-planes share no
  // direction, so the intersection is the origin.
  const ExactShellSection o = exact_shell_section(
      {ball(0.5, 0, 0, 0.5), ball(0, 0.5, 0, 0.5), ball(-0.375, -0.5, 0, 0.625)}, 0.0);
  EXPECT_TRUE(o.empty);
  EXPECT_EQ(o.multiple_points, 1);
}

// Identical circles of two legs are one circle (counted once): area pi s, not 2 pi s. An outer
// circle identical to an inner one leaves only the circle: area 0.
TEST(ExactShellSection, IdenticalCirclesOfTwoLegsCountOnce) {
  const std::vector<ShellSphere> twins = {ball(0.1, 0.2, 0.0, 0.5), ball(0.1, 0.2, 0.0, 0.5)};
  const ExactShellSection s = exact_shell_section(twins, 0.25);
  expect_area(s, M_PI * (0.25 - 0.0625), "twins");
  ASSERT_EQ(s.arcs.size(), 1u);
  EXPECT_EQ(s.coincident_circles, 1);
  EXPECT_EQ(s.arcs[0].leg, 0);
  EXPECT_EQ(s.arcs[0].also_legs, std::vector<int>{1});
  // The same circle reached from two spheres of different centres' heights: z = 0.25 cuts
  // (0, 0, 0; 0.5) and (0, 0, 0.5; 0.5) in the same circle.
  const ExactShellSection mirror = exact_shell_section({ball(0, 0, 0, 0.5), ball(0, 0, 0.5, 0.5)}, 0.25);
  expect_area(mirror, M_PI * 0.1875, "mirror");
  EXPECT_EQ(mirror.coincident_circles, 1);
  const ExactShellSection thin = exact_shell_section({ball(0, 0, 0, 0.5), ball(0, 0, 0, 2.0, 0.5)}, 0.0);
  EXPECT_TRUE(thin.on_one_circle);
  EXPECT_TRUE(thin.empty);
  EXPECT_EQ(thin.area, 0.0);
  // The double implementation agrees (it merges circles equal within its tangency slack; before
  // it did, it counted the twins twice, 2 pi r^2).
  const std::vector<loci::LegShell> twins_d = {{Eigen::Vector3d(0.1, 0.2, 0.0), 0.0, 0.5},
                                               {Eigen::Vector3d(0.1, 0.2, 0.0), 0.0, 0.5}};
  EXPECT_NEAR(loci::shell_section(twins_d, 0.25).area, M_PI * 0.1875, 1e-12);
}

// Pole circles (radius 0). Through an outer pole the section is one point; through an inner
// pole the inner sphere bounds nothing (the annulus becomes a disk).
TEST(ExactShellSection, PoleCirclesOfRadiusZero) {
  const std::vector<ShellSphere> one = {ball(0.0, 0.0, 0.125, 0.5, 0.25)};
  const ExactShellSection top = exact_shell_section(one, 0.625);
  EXPECT_TRUE(top.point_section);
  EXPECT_TRUE(top.empty);
  EXPECT_EQ(top.area, 0.0);
  const ExactShellSection inner_pole = exact_shell_section(one, 0.375);
  expect_area(inner_pole, M_PI * (0.25 - 0.0625), "inner pole");
  ASSERT_EQ(inner_pole.arcs.size(), 1u);
  EXPECT_TRUE(inner_pole.arcs[0].outer);
  EXPECT_TRUE(exact_shell_section(one, 0.75).empty);  // above the shell
  // A second shell through the pole point: still a point section.
  EXPECT_TRUE(exact_shell_section({one[0], ball(0.1, 0.0, 0.5, 0.3)}, 0.625).point_section);
}

TEST(ExactShellSection, BadInputIsRejected) {
  EXPECT_THROW(exact_shell_section({}, 0.0), std::invalid_argument);
  EXPECT_THROW(exact_shell_section({ball(0, 0, 0, 0.5, 0.6)}, 0.0), std::invalid_argument);
  EXPECT_THROW(exact_shell_section({ball(0, 0, 0, 0.0)}, 0.0), std::invalid_argument);
  EXPECT_THROW(exact_shell_section({ball(0, 0, 0, 0.5, -0.1)}, 0.0), std::invalid_argument);
  EXPECT_THROW(exact_shell_section({ball(0, 0, 0, 0.5)}, std::nan("")), std::invalid_argument);
  EXPECT_THROW(exact_shell_section({ball(kInf, 0, 0, 0.5)}, 0.0), std::invalid_argument);
  EXPECT_THROW(exact_shell_volume({ball(0, 0, 0, 0.5)}, 0.0, -kInf), std::invalid_argument);
  try {
    exact_shell_section({ball(0, 0, 0, 0.5, 0.6)}, 0.0);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("r_in"), std::string::npos) << e.what();
  }
}

// Near-identical circles: two outer spheres whose centres differ by 2^-44 m (~6e-14). Exactly,
// the circles cross at two points and the region is their lens, one arc of each circle; the
// double implementation merges circles equal within its tangency slack (1e-10 of the radii) and
// reports one circle. Before that merge it treated them as crossing at +-90 deg and accepted both
// halves of both circles within its 1e-12 membership tolerance (about 2 pi r^2).
TEST(ExactShellSection, NearIdenticalCirclesMakeALens) {
  const double eps = std::ldexp(1.0, -44);
  const std::vector<ShellSphere> s = {ball(0.0, 0.0, 0.0, 0.5), ball(eps, 0.0, 0.0, 0.5)};
  const ExactShellSection e = exact_shell_section(s, 0.0);
  // Equal radii: 2 r^2 acos(d / 2r) - (d / 2) sqrt(4 r^2 - d^2) (the general lens formula
  // cancels to pi r^2 in double here).
  expect_area(e, 0.5 * std::acos(eps) - 0.5 * eps * std::sqrt(1 - eps * eps), "near-identical");
  ASSERT_EQ(e.arcs.size(), 2u);
  EXPECT_NE(e.arcs[0].leg, e.arcs[1].leg);
  const std::vector<loci::LegShell> d = {{s[0].centre, 0.0, 0.5}, {s[1].centre, 0.0, 0.5}};
  const loci::ShellSection ds = loci::shell_section(d, 0.0);
  EXPECT_NEAR(ds.area, e.area, 1e-12);
  for (const loci::SectionArc& a : ds.arcs) EXPECT_EQ(a.leg, 0);
}

// A rigorous grid bracket (as in tests/loci/shell_workspace_test.cpp): cells whose centre is
// farther than the half-diagonal from every sphere are wholly in or out, so the exact area lies
// in [h^2 N_in, h^2 (N_in + N_boundary)].
void expect_in_grid_bracket(const std::vector<ShellSphere>& shells, const ExactShellSection& s,
                            int n, const std::string& what) {
  double x0 = -kInf, x1 = kInf, y0 = -kInf, y1 = kInf;
  for (const ShellSphere& sh : shells) {
    const double dz = s.z - sh.centre.z();
    const double r = std::sqrt(std::max(0.0, sh.r_out * sh.r_out - dz * dz));
    x0 = std::max(x0, sh.centre.x() - r);
    x1 = std::min(x1, sh.centre.x() + r);
    y0 = std::max(y0, sh.centre.y() - r);
    y1 = std::min(y1, sh.centre.y() + r);
  }
  if (!(x1 > x0 && y1 > y0)) {
    EXPECT_EQ(s.area, 0.0) << what;
    return;
  }
  const double hx = (x1 - x0) / n, hy = (y1 - y0) / n, delta = 0.5 * std::hypot(hx, hy);
  long certain = 0, boundary = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const Eigen::Vector3d p(x0 + (i + 0.5) * hx, y0 + (j + 0.5) * hy, s.z);
      bool in = true, out = false;
      for (const ShellSphere& sh : shells) {
        const double dd = (p - sh.centre).norm();
        in = in && dd >= sh.r_in + delta && dd <= sh.r_out - delta;
        out = out || dd < sh.r_in - delta || dd > sh.r_out + delta;
      }
      certain += in ? 1 : 0;
      boundary += !in && !out ? 1 : 0;
    }
  }
  EXPECT_GE(s.area_upper, static_cast<double>(certain) * hx * hy - 1e-15) << what;
  EXPECT_LE(s.area_lower, static_cast<double>(certain + boundary) * hx * hy + 1e-15) << what;
}

// Oracle: loci::shell_section (double) on every bundled mechanism and the asymmetric fixture at
// 12 orientations and 14 heights: the same arcs (leg, side, angles to 1e-12 rad) and the same
// area to 1e-12 relative; the exact area's bound is below 2e-14 m^2; and a grid bracket.
TEST(ExactShellSection, AgreesWithTheDoubleSectionsOnTheBundledMechanisms) {
  std::vector<std::pair<std::string, Mechanism>> mechanisms;
  for (const std::string& f : test::bundled_mechanisms()) {
    mechanisms.emplace_back(f, load_mechanism(test::mechanism_path(f)));
  }
  mechanisms.emplace_back("asymmetric", test::asymmetric_mechanism());
  std::mt19937 rng(20261214);
  std::uniform_real_distribution<double> angle(-40 * M_PI / 180, 40 * M_PI / 180);
  int compared = 0, arcs = 0, bracketed = 0;
  for (const auto& [name, m] : mechanisms) {
    std::vector<EulerAngles> orientations = {EulerAngles{0, 0, 0},
                                             EulerAngles{10 * M_PI / 180, 30 * M_PI / 180, 30 * M_PI / 180}};
    for (int k = 0; k < 10; ++k) orientations.push_back({angle(rng), angle(rng), angle(rng)});
    for (const EulerAngles& e : orientations) {
      const std::vector<loci::LegShell> shells = loci::leg_shells(m, rotation_from_euler(e));
      const std::vector<ShellSphere> exact = to_exact(shells);
      double z0 = -kInf, z1 = kInf;
      for (const loci::LegShell& sh : shells) {
        z0 = std::max(z0, sh.centre.z() - sh.r_out);
        z1 = std::min(z1, sh.centre.z() + sh.r_out);
      }
      for (int k = 1; k <= 14; ++k) {
        const double z = z0 + (z1 - z0) * k / 15.0;
        std::ostringstream what;
        what << name << " (" << e.phi << ", " << e.theta << ", " << e.psi << ") rad, z " << z;
        const loci::ShellSection d = loci::shell_section(shells, z);
        const ExactShellSection x = exact_shell_section(exact, z);
        ++compared;
        EXPECT_NEAR(x.area, d.area, 1e-12 * std::max(d.area, 1e-3)) << what.str();
        EXPECT_LE(x.area_bound, 2e-14) << what.str();
        ASSERT_EQ(x.arcs.size(), d.arcs.size()) << what.str();
        for (const ExactSectionArc& a : x.arcs) {
          ++arcs;
          int matches = 0;
          for (const loci::SectionArc& b : d.arcs) {
            if (b.leg != a.leg || b.outer != a.outer) continue;
            if (std::abs(b.from - a.from) <= 1e-12 && std::abs(b.to - a.to) <= 1e-12 &&
                std::abs(b.radius - a.radius) <= 1e-15) {
              ++matches;
            }
          }
          EXPECT_EQ(matches, 1) << what.str() << ": leg " << a.leg << (a.outer ? " outer " : " inner ")
                                << a.from << " .. " << a.to;
        }
        if (k % 5 == 0) {
          expect_in_grid_bracket(exact, x, 200, what.str());
          ++bracketed;
        }
      }
    }
  }
  EXPECT_EQ(compared, 6 * 12 * 14);
  EXPECT_GT(arcs, compared);
  EXPECT_GT(bracketed, 0);
}

// Degenerate configurations on purpose: centres on a grid of step 1/8 and radii multiples of 1/8
// in the plane z = 0 give many exact tangencies, coincident circles and multiple points
// (seeded, 300 cases). Properties: the area lies in the rigorous grid bracket; at every point,
// as many arcs end as start (ends rounded from the same exact points are equal doubles), so the
// arcs form closed loops; the answer does not depend on the order of the shells or on a dyadic
// translation (exact), up to the area bounds.
TEST(ExactShellSection, DegenerateGridConfigurationsAreConsistent) {
  std::mt19937 rng(4242);
  std::uniform_int_distribution<int> coord(-2, 2), radius(1, 6), legs(3, 6), has_inner(0, 2);
  int tangent = 0, multiple = 0, coincident = 0, nonempty = 0, pinched = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<ShellSphere> shells;
    const int n = legs(rng);
    for (int i = 0; i < n; ++i) {
      const double ro = radius(rng) / 8.0 + 0.25;
      const double ri = has_inner(rng) == 0 ? std::min(ro, radius(rng) / 8.0) : 0.0;
      shells.push_back(ball(coord(rng) / 8.0, coord(rng) / 8.0, 0.0, ro, ri));
    }
    const std::string what = "trial " + std::to_string(trial);
    const ExactShellSection s = exact_shell_section(shells, 0.0);
    tangent += s.tangent_points > 0;
    multiple += s.multiple_points > 0;
    coincident += s.coincident_circles > 0;
    nonempty += !s.empty;
    pinched += s.pinch_vertices > 0;
    EXPECT_LE(s.area_bound, 4e-14) << what;
    expect_in_grid_bracket(shells, s, 160, what);
    for (const ExactSectionArc& a : s.arcs) {
      if (a.full_circle) continue;
      int ends = 0, starts = 0;
      for (const ExactSectionArc& b : s.arcs) {
        if (b.full_circle) continue;
        ends += b.end == a.end ? 1 : 0;
        starts += b.start == a.end ? 1 : 0;
      }
      EXPECT_EQ(ends, starts) << what;
      EXPECT_GE(starts, 1) << what;
    }
    std::vector<ShellSphere> reversed(shells.rbegin(), shells.rend()), moved = shells;
    for (ShellSphere& m : moved) m.centre += Eigen::Vector3d(0.375, -0.625, 0.0);
    for (const std::vector<ShellSphere>* other : {&reversed, &moved}) {
      const ExactShellSection t = exact_shell_section(*other, 0.0);
      EXPECT_NEAR(t.area, s.area, s.area_bound + t.area_bound) << what;
      EXPECT_EQ(t.arcs.size(), s.arcs.size()) << what;
      EXPECT_EQ(t.cut_points, s.cut_points) << what;
      EXPECT_EQ(t.tangent_points, s.tangent_points) << what;
      EXPECT_EQ(t.loops, s.loops) << what;
    }
  }
  // The generator does produce the degenerate cases.
  EXPECT_GT(tangent, 10);
  EXPECT_GT(multiple, 3);
  EXPECT_GT(coincident, 10);
  EXPECT_GT(nonempty, 100);
  std::printf("degenerate grid cases: %d with tangencies, %d with multiple points, %d with "
              "coincident circles, %d with pinch points, %d non-empty of 300\n",
              tangent, multiple, coincident, pinched, nonempty);
}

// The regression section of tests/loci: figure geometry (207, 300) mm at (10, 30, 30) deg,
// z = 225 mm: one loop, area 0.317291 m^2 there (grid-bracketed), the same here.
TEST(ExactShellSection, FigureGeometryAt225mm) {
  const Mechanism m = load_mechanism(test::mechanism_path("figure_b207_r300.json"));
  const double deg = M_PI / 180;
  const std::vector<ShellSphere> s =
      to_exact(loci::leg_shells(m, rotation_from_euler(EulerAngles{10 * deg, 30 * deg, 30 * deg})));
  const ExactShellSection x = exact_shell_section(s, 0.225);
  EXPECT_EQ(x.loops, 1);
  EXPECT_EQ(x.pinch_vertices, 0);
  EXPECT_EQ(x.vertices, static_cast<int>(x.arcs.size()));
  EXPECT_NEAR(x.area, 0.317291, 5e-7);
  expect_in_grid_bracket(s, x, 1000, "figure z 225 mm");
  // Loops close exactly: every end is the start of exactly one arc (ends rounded from the same
  // exact points: equal doubles).
  for (const ExactSectionArc& a : x.arcs) {
    int next = 0;
    for (const ExactSectionArc& b : x.arcs) next += a.end == b.start ? 1 : 0;
    EXPECT_EQ(next, 1);
  }
}

// Event heights: two balls of radius 0.625 with centres 0.75 apart; their circles are
// externally tangent where sqrt(0.390625 - z^2) = 0.375, i.e. z = +-0.5 (exact doubles), where
// the section is a single point (area 0, one tangency).
TEST(ExactShellSection, TangencyHeightsAreEvents) {
  const std::vector<ShellSphere> two = {ball(0, 0, 0, 0.625), ball(0.75, 0, 0, 0.625)};
  const std::vector<double> h = section_event_heights(two, -1.0, 1.0);
  for (double z : {-0.625, -0.5, 0.5, 0.625}) {
    EXPECT_TRUE(std::any_of(h.begin(), h.end(), [&](double x) { return std::abs(x - z) < 1e-9; }))
        << "missing event " << z;
  }
  const ExactShellSection t = exact_shell_section(two, 0.5);
  EXPECT_TRUE(t.empty);
  EXPECT_EQ(t.tangent_points, 1);
  // Just below: a lens of area ~1e-24 m^2, below the rounding of the Green sum (which gives 0)
  // but decided exactly: two arcs, an enclosure [0, ~1e-15] of rounding width.
  const ExactShellSection below = exact_shell_section(two, std::nextafter(0.5, 0.0));
  EXPECT_FALSE(below.empty);
  EXPECT_EQ(below.arcs.size(), 2u);
  EXPECT_GT(below.area_upper, 0.0);
  EXPECT_LE(below.area_upper, 1e-14);
  EXPECT_TRUE(exact_shell_section(two, std::nextafter(0.5, 1.0)).empty);
}

// Oracle: 4/3 pi (Ro^3 - Ri^3) for one shell, the lens of two balls, and loci::shell_volume.
TEST(ExactShellVolume, ClosedFormsAndTheDoubleIntegrator) {
  const std::vector<ShellSphere> one = {ball(0.1, -0.2, 0.05, 0.54, 0.18)};
  const ExactShellVolume v = exact_shell_volume(one, 1e-12, -kInf);
  const double exact = 4.0 / 3.0 * M_PI * (std::pow(0.54, 3) - std::pow(0.18, 3));
  EXPECT_NEAR(v.volume, exact, v.error_bound + 1e-14);
  EXPECT_LT(v.error_bound, 1e-12);
  EXPECT_GT(v.pieces, 2);
  // The lens of two balls (closed form of tests/loci).
  const double R = 0.5, r = 0.35, d = 0.6;
  const std::vector<ShellSphere> two = {ball(0, 0, 0, R), ball(0.36, 0.0, 0.48, r)};
  const double lens = M_PI * std::pow(R + r - d, 2) *
                      (d * d + 2 * d * r - 3 * r * r + 2 * d * R + 6 * r * R - 3 * R * R) / (12 * d);
  const ExactShellVolume l = exact_shell_volume(two, 1e-12, -kInf);
  EXPECT_NEAR(l.volume, lens, std::max(l.error_bound, 1e-12 * lens));
  // The prototype at two orientations (z >= 0) against the double integrator converged to
  // tolerance 1e-13 (reference): the exact integration at 1e-10 is within its error budget of it.
  // (The double integrator at 1e-10, split at the poles only, is 1e-9 m^3 off at 28 deg with an
  // estimate of 3e-12: the tangency heights matter.)
  const Mechanism m = load_mechanism(test::mechanism_path("prototype_table_3_1.json"));
  for (const EulerAngles e : {EulerAngles{28 * M_PI / 180, 0, 0}, EulerAngles{0.2, 0.15, -0.1}}) {
    const std::vector<loci::LegShell> shells = loci::leg_shells(m, rotation_from_euler(e));
    const loci::ShellVolume reference = loci::shell_volume(shells, 1e-13, 0.0);
    const ExactShellVolume xv = exact_shell_volume(to_exact(shells), 1e-10, 0.0);
    EXPECT_NEAR(xv.volume, reference.volume, xv.error_bound + reference.error_estimate);
    EXPECT_LT(xv.rounding_bound, 1e-14);
    const ExactShellVolume fine = exact_shell_volume(to_exact(shells), 1e-13, 0.0);
    EXPECT_NEAR(fine.volume, reference.volume, fine.error_bound + reference.error_estimate);
  }
}

// Convergence with the tolerance on the figure geometry at (10, 30, 30) deg: the volume at each
// tolerance is within its error budget of the finest one, and the budget shrinks with it.
TEST(ExactShellVolume, ConvergesWithTheTolerance) {
  const Mechanism m = load_mechanism(test::mechanism_path("figure_b207_r300.json"));
  const double deg = M_PI / 180;
  const std::vector<ShellSphere> s =
      to_exact(loci::leg_shells(m, rotation_from_euler(EulerAngles{10 * deg, 30 * deg, 30 * deg})));
  const ExactShellVolume fine = exact_shell_volume(s, 1e-12, 0.0);
  double previous = kInf;
  for (double tol : {1e-5, 1e-7, 1e-9}) {
    const ExactShellVolume v = exact_shell_volume(s, tol, 0.0);
    EXPECT_LE(v.quadrature_estimate, tol * (1 + 1e-9)) << tol;
    EXPECT_NEAR(v.volume, fine.volume, v.error_bound + fine.error_bound) << tol;
    EXPECT_LE(std::abs(v.volume - fine.volume), previous) << tol;
    previous = std::abs(v.volume - fine.volume) + 1e-15;
    EXPECT_LE(v.sections, fine.sections);
  }
  // The README's workspace volume of this configuration (123.6 dm^3, z >= 0).
  EXPECT_NEAR(fine.volume, 0.1236, 0.00005);
}

}  // namespace
}  // namespace pmloci::geometry::exact
