// Tests of loci/type2_sections.hpp: real-root isolation, the section algorithm of 4.3.5 against
// the numeric det(A) of geometry/jacobians.hpp, the case-1 conic polylines and the type map.

#include "loci/type2_sections.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <tuple>

#include <Eigen/Dense>

#include "../geometry/test_mechanisms.hpp"
#include "geometry/actuated_line_basis.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "geometry/jacobians.hpp"
#include "geometry/mechanism_io.hpp"
#include "geometry/orientation.hpp"
#include "loci/shell_workspace.hpp"
#include "loci/type2_locus.hpp"

#ifdef PMLOCI_TEST_HAVE_SYMBOLIC
#include "symbolic/locus_table.hpp"
#include "symbolic/type2_derivation.hpp"
#endif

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

struct Subject {
  std::string label;
  geometry::Mechanism mechanism;  // with the actuation of the case
  Type2Locus locus;
};

/// The locus of `m`: the family kernels, or (non-family) the exact derivation written to a
/// `pmloci derive` table file and read back with load_locus_table().
Subject subject(const std::string& label, const geometry::Mechanism& m, ActuationCase c) {
  if (m.family) return {label, with_case(m, c), Type2Locus::family(m, c)};
#ifdef PMLOCI_TEST_HAVE_SYMBOLIC
  const auto sc = c == ActuationCase::case1 ? symbolic::ActuationCase::case1
                                            : symbolic::ActuationCase::case2;
  const symbolic::Polynomial d = symbolic::type2_determinant(symbolic::mechanism_legs(m), sc);
  // One file per process: ctest runs the tests of this binary in parallel processes.
  const std::string path = ::testing::TempDir() + "/pmloci_sections_test_" +
                           std::to_string(::getpid()) + ".loci.json";
  {
    nlohmann::json j;
    j["mechanism_fingerprint"] = "written by this test";  // required by the table reader
    j[c == ActuationCase::case1 ? "case1" : "case2"] =
        symbolic::locus_table_json(symbolic::make_locus_table(d, sc));
    std::ofstream(path) << j.dump();
  }
  Type2Locus l = Type2Locus::from_table(load_locus_table(path, c));
  std::remove(path.c_str());
  return {label, with_case(m, c), l};
#else
  ADD_FAILURE() << "non-family mechanism without the symbolic module";
  return {label, with_case(m, c), Type2Locus::family(m, c)};
#endif
}

std::vector<Subject> subjects(ActuationCase c) {
  std::vector<Subject> s;
  s.push_back(subject("figure_b207_r300",
                      geometry::load_mechanism(test::mechanism_path("figure_b207_r300.json")), c));
#ifdef PMLOCI_TEST_HAVE_SYMBOLIC
  s.push_back(subject("prototype",
                      geometry::load_mechanism(test::mechanism_path("prototype_table_3_1.json")),
                      c));
  s.push_back(subject("asymmetric", test::asymmetric_mechanism(), c));
#endif
  return s;
}

// ---------------------------------------------------------------------------------------------
// Root isolation. Oracle: polynomials expanded from known roots.

std::vector<double> expand(const std::vector<double>& roots, double lead) {
  std::vector<double> a{lead};
  for (double r : roots) {
    std::vector<double> b(a.size() + 1, 0.0);
    for (std::size_t k = 0; k < a.size(); ++k) {
      b[k + 1] += a[k];
      b[k] -= r * a[k];
    }
    a = b;
  }
  return a;
}

TEST(RealRoots, KnownRootsOfRandomPolynomials) {
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const int n = 1 + trial % 6;
    std::vector<double> r;
    while (static_cast<int>(r.size()) < n) {
      const double c = u(rng);
      bool far = true;
      for (double q : r) far = far && std::abs(q - c) > 1e-3;
      if (far) r.push_back(c);
    }
    std::sort(r.begin(), r.end());
    const std::vector<double> a = expand(r, u(rng) > 0 ? 3.7 : -0.02);
    double out[kMaxRootDegree];
    const int m = real_roots_in_interval(a.data(), n, -1.5, 1.5, out);
    ASSERT_EQ(m, n) << "trial " << trial;
    for (int k = 0; k < n; ++k) {
      // Condition of the root: coefficient rounding of the expansion moves it by about
      // eps * sum |a_i| |r|^i / |p'(r)|.
      const double x = r[static_cast<std::size_t>(k)];
      double mag = 0.0, dp = 0.0;
      for (int i = 0; i <= n; ++i) {
        mag += std::abs(a[static_cast<std::size_t>(i)]) * std::pow(std::abs(x), i);
        if (i > 0) dp += i * a[static_cast<std::size_t>(i)] * std::pow(x, i - 1);
      }
      EXPECT_NEAR(out[k], x, 64 * 2.2e-16 * mag / std::abs(dp) + 1e-15) << trial;
    }
  }
}

TEST(RealRoots, IntervalComplexPairsDegreeDropAndMultiplicity) {
  double out[kMaxRootDegree];
  // (t^2 + 1)(t - 0.25)(t + 0.5): two real roots, only one in (0, 1).
  std::vector<double> a = expand({0.25, -0.5}, 1.0);
  std::vector<double> q(a.size() + 2, 0.0);
  for (std::size_t k = 0; k < a.size(); ++k) {
    q[k] += a[k];
    q[k + 2] += a[k];
  }
  EXPECT_EQ(real_roots_in_interval(q.data(), 4, -1, 1, out), 2);
  ASSERT_EQ(real_roots_in_interval(q.data(), 4, 0, 1, out), 1);
  EXPECT_NEAR(out[0], 0.25, 1e-15);
  // Degree drop: a quartic slot holding a quadratic (zero leading coefficients).
  const double d[5] = {-0.01, 0.0, 1.0, 0.0, 0.0};
  ASSERT_EQ(real_roots_in_interval(d, 4, -1, 1, out), 2);
  EXPECT_NEAR(out[0], -0.1, 1e-15);
  EXPECT_NEAR(out[1], 0.1, 1e-15);
  // A double root (tangency) is not a sign change; a triple root is, once.
  const std::vector<double> dbl = expand({0.3, 0.3, -0.2}, 1.0);
  ASSERT_EQ(real_roots_in_interval(dbl.data(), 3, -1, 1, out), 1);
  EXPECT_NEAR(out[0], -0.2, 1e-14);
  const std::vector<double> tri = expand({0.125, 0.125, 0.125}, 1.0);
  ASSERT_EQ(real_roots_in_interval(tri.data(), 3, -1, 1, out), 1);
  EXPECT_NEAR(out[0], 0.125, 1e-5);  // a triple root is determined to eps^(1/3)
  // Two roots 1e-6 apart (a thin sliver) are both found; the pair's condition number is about
  // 1e6, so the expansion's rounding moves them by about 1e-10.
  const std::vector<double> close = expand({0.4, 0.4 + 1e-6, -0.7, 0.9}, -2.0);
  ASSERT_EQ(real_roots_in_interval(close.data(), 4, -1, 1, out), 4);
  EXPECT_NEAR(out[1], 0.4, 1e-9);
  EXPECT_NEAR(out[2] - out[1], 1e-6, 1e-9);
  const double zero[3] = {0, 0, 0};
  EXPECT_TRUE(is_zero_polynomial(zero, 2));
  EXPECT_EQ(real_roots_in_interval(zero, 2, -1, 1, out), 0);
  EXPECT_THROW(real_roots_in_interval(d, 9, -1, 1, out), std::invalid_argument);
  EXPECT_THROW(real_roots_in_interval(d, 4, 1, -1, out), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Sections against the numeric det(A).

struct DetOracle {
  const geometry::Mechanism& m;
  /// det(A) of geometry::jacobians (NaN when unreachable or near Type I / above the base).
  double operator()(const Eigen::Vector3d& p, const Eigen::Matrix3d& Q) const {
    const geometry::InverseKinematics ik = geometry::solve_ik(m, geometry::Pose{p, Q});
    if (!ik.reachable) return std::nan("");
    for (const auto& k : ik.legs) {
      if (k.rho < 1e-3 || k.sin_delta < 1e-3) return std::nan("");
    }
    return geometry::jacobians(m, ik).det_A;
  }
};

// Oracle: at every computed point S_Q vanishes relative to the rounding magnitude of its terms
// and to |grad S_Q| (distance to the surface), and the numeric det(A) of the Jacobian
// (geometry/jacobians.hpp, built from the IK, independent of the derivation) changes sign
// between p - h e and p + h e along the line the point came from.
TEST(Type2Sections, PointsAreSignChangesOfNumericDetA) {
  const geometry::EulerAngles orientations[2] = {{10 * kDeg, 10 * kDeg, 10 * kDeg},
                                                 {10 * kDeg, 30 * kDeg, 30 * kDeg}};
  for (ActuationCase c : {ActuationCase::case2, ActuationCase::case1}) {
    for (const Subject& s : subjects(c)) {
      for (const geometry::EulerAngles& e : orientations) {
        const Eigen::Matrix3d Q = geometry::rotation_from_euler(e);
        const auto shells = leg_shells(s.mechanism, Q);
        SectionGrid grid;
        grid.box = shell_bounding_box(shells, 0.0);
        grid.nx = 32;
        grid.ny = 40;
        grid.nz = 12;
        const Type2Sections sec = type2_sections(s.locus, Q, grid, shell_membership(shells));
        ASSERT_EQ(sec.plane_begin.size(), 13u);
        EXPECT_EQ(sec.lines, 12 * (32 + 40));
        EXPECT_GT(sec.points.size(), 20u) << s.label;
        const DetOracle det{s.mechanism};
        // Roots per line, to keep the step h below half the distance to a neighbouring root.
        std::map<std::tuple<int, int, int>, std::vector<double>> line_roots;
        for (const SectionPoint& p : sec.points) {
          const int d = static_cast<int>(p.line);
          line_roots[{p.plane, d, p.index}].push_back(p.p[d]);
        }
        int checked = 0;
        for (const SectionPoint& p : sec.points) {
          const double value = sec.locus(p.p);
          EXPECT_LE(std::abs(value), 1e-10 * sec.locus.magnitude(p.p)) << s.label;
          const double g = sec.locus.gradient(p.p).norm();
          EXPECT_LE(std::abs(value), 1e-9 * g) << s.label << " (distance > 1 nm)";
          EXPECT_TRUE(in_shells(shells, p.p));
          const int d = static_cast<int>(p.line);
          double h = 1e-5;
          for (double q : line_roots[{p.plane, d, p.index}]) {
            if (q != p.p[d]) h = std::min(h, 0.25 * std::abs(q - p.p[d]));
          }
          Eigen::Vector3d step = Eigen::Vector3d::Zero();
          step[d] = h;
          const double minus = det(p.p - step, Q), plus = det(p.p + step, Q);
          if (std::isnan(minus) || std::isnan(plus)) continue;
          ++checked;
          EXPECT_LT(minus * plus, 0.0) << s.label << " at " << p.p.transpose() << " along "
                                       << to_string(p.line);
        }
        EXPECT_GE(checked, static_cast<int>(0.8 * static_cast<double>(sec.points.size())))
            << s.label;
      }
    }
  }
}

// Oracle (completeness): a brute-force scan of the numeric det(A) at 4000 points per line finds
// no sign change that the section algorithm missed, and vice versa.
TEST(Type2Sections, NoSignChangeOfNumericDetAIsMissed) {
  for (const Subject& s : subjects(ActuationCase::case2)) {
    const Eigen::Matrix3d Q = geometry::rotation_from_euler({10 * kDeg, 30 * kDeg, 30 * kDeg});
    const auto shells = leg_shells(s.mechanism, Q);
    SectionGrid grid;
    grid.box = shell_bounding_box(shells, 0.0);
    grid.nx = 9;
    grid.ny = 9;
    grid.nz = 5;
    const Type2Sections sec = type2_sections(s.locus, Q, grid, Membership{});
    const DetOracle det{s.mechanism};
    const int samples = 4000;
    for (int k = 1; k < grid.nz - 1; ++k) {
      for (int j = 1; j < grid.ny - 1; ++j) {
        std::vector<double> found;
        for (const SectionPoint& p : sec.points) {
          if (p.plane == k && p.line == LineDirection::along_x && p.index == j) found.push_back(p.p.x());
        }
        double prev = std::nan(""), prev_x = 0.0;
        for (int t = 0; t <= samples; ++t) {
          const double x = grid.box.lo.x() + (grid.box.hi.x() - grid.box.lo.x()) * t / samples;
          const double v = det(Eigen::Vector3d(x, grid.y(j), grid.z(k)), Q);
          if (!std::isnan(v) && !std::isnan(prev) && v * prev < 0) {
            const auto hit = std::find_if(found.begin(), found.end(), [&](double r) {
              return r >= prev_x - 1e-9 && r <= x + 1e-9;
            });
            EXPECT_NE(hit, found.end()) << s.label << ": sign change in [" << prev_x << ", " << x
                                        << "] missed, plane " << k << " line " << j;
          }
          // Every computed root inside a reachable stretch shows up as a sign change.
          if (!std::isnan(v) && !std::isnan(prev)) {
            for (double r : found) {
              if (r > prev_x && r < x) {
                EXPECT_LT(v * prev, 0.0) << s.label << " root " << r;
              }
            }
          }
          prev = v;
          prev_x = x;
        }
      }
    }
  }
}

// Case 1: F_Q does not depend on z (a property of every geometry, see the header), so the
// sections repeat in every plane. Oracle: the derived tables themselves and the plane-by-plane
// equality of the roots in the box.
TEST(Type2Sections, Case1ConicDoesNotDependOnZ) {
  for (const Subject& s : subjects(ActuationCase::case1)) {
    const Eigen::Matrix3d Q = geometry::rotation_from_euler({10 * kDeg, 30 * kDeg, 30 * kDeg});
    const auto shells = leg_shells(s.mechanism, Q);
    SectionGrid grid;
    grid.box = shell_bounding_box(shells, 0.0);
    grid.nx = 20;
    grid.ny = 20;
    grid.nz = 6;
    const Type2Sections sec = type2_sections(s.locus, Q, grid, Membership{});
    EXPECT_EQ(sec.locus.dz, 0) << s.label;
    EXPECT_FALSE(sec.locus.depends_on_z(0.0)) << s.label;
    const std::size_t per_plane = sec.plane_begin[1] - sec.plane_begin[0];
    EXPECT_GT(per_plane, 0u);
    for (int k = 1; k < grid.nz; ++k) {
      ASSERT_EQ(sec.plane_begin[static_cast<std::size_t>(k) + 1] - sec.plane_begin[static_cast<std::size_t>(k)], per_plane);
      for (std::size_t t = 0; t < per_plane; ++t) {
        const SectionPoint& a = sec.points[t];
        const SectionPoint& b = sec.points[sec.plane_begin[static_cast<std::size_t>(k)] + t];
        EXPECT_EQ(a.p.head<2>(), b.p.head<2>());
      }
    }
    // The case-2 surface, by contrast, depends on z.
    const Subject s2 = subject(s.label, s.mechanism, ActuationCase::case2);
    EXPECT_TRUE(make_dense_locus(s2.locus.at_orientation(Q), grid.box).depends_on_z(1e-6));
  }
}

// Oracle: the conic polylines lie on F_Q = 0 (|F| / |grad F| below 1 nm), inside the workspace
// section, end on its boundary, and every case-1 section point of the grid algorithm lies on
// one of them (within the chord error of the sampling).
TEST(Type2Sections, ConicPolylinesAgreeWithSections) {
  const struct {
    const char* file;
    geometry::EulerAngles e;
    const char* type;
  } cases[3] = {{"figure_b207_r300.json", {10 * kDeg, 30 * kDeg, 30 * kDeg}, "ellipse"},
                {"figure_b207_r400.json", {10 * kDeg, 0, 50 * kDeg}, "hyperbola"},
                {"figure_b207_r300.json", {10 * kDeg, 0, 0}, "circle"}};  // Figs. 4.3-4.5
  for (const auto& c : cases) {
    const geometry::Mechanism m = geometry::load_mechanism(test::mechanism_path(c.file));
    const Eigen::Matrix3d Q = geometry::rotation_from_euler(c.e);
    const Conic5a k = conic_5a(m, Q);
    EXPECT_EQ(k.type, c.type) << c.file;
    const auto shells = leg_shells(m, Q);
    const Box3 box = shell_bounding_box(shells, 0.0);
    const Membership inside = shell_membership(shells);
    auto F = [&](const Eigen::Vector2d& q) {
      return k.E[0] * q.x() * q.x() + k.E[1] * q.y() * q.y() + k.E[2] * q.x() * q.y() +
             k.E[3] * q.x() + k.E[4] * q.y() + k.E[5];
    };
    auto gradF = [&](const Eigen::Vector2d& q) {
      return Eigen::Vector2d(2 * k.E[0] * q.x() + k.E[2] * q.y() + k.E[3],
                             2 * k.E[1] * q.y() + k.E[2] * q.x() + k.E[4]);
    };
    SectionGrid grid;
    grid.box = box;
    grid.nx = 60;
    grid.ny = 60;
    grid.nz = 4;
    const Type2Sections sec =
        type2_sections(Type2Locus::family(m, ActuationCase::case1), Q, grid, inside);
    for (int plane = 1; plane < grid.nz; ++plane) {
      const double z = grid.z(plane);
      const auto lines = conic_section_polylines(k, z, box, inside, 2000);
      std::size_t n = 0;
      for (const ConicPolyline& l : lines) {
        for (std::size_t t = 0; t < l.points.size(); ++t) {
          const Eigen::Vector2d& q = l.points[t];
          ++n;
          EXPECT_LE(std::abs(F(q)), 1e-9 * gradF(q).norm()) << c.file;
          const bool end = t == 0 || t + 1 == l.points.size();
          if (!end) {
            EXPECT_TRUE(inside(Eigen::Vector3d(q.x(), q.y(), z)));
          }
        }
      }
      for (std::size_t t = sec.plane_begin[static_cast<std::size_t>(plane)];
           t < sec.plane_begin[static_cast<std::size_t>(plane) + 1]; ++t) {
        const Eigen::Vector2d q = sec.points[t].p.head<2>();
        double best = 1e9;
        for (const ConicPolyline& l : lines) {
          for (std::size_t u = 0; u + 1 < l.points.size(); ++u) {
            const Eigen::Vector2d a = l.points[u], b = l.points[u + 1];
            const double w = std::clamp((q - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
            best = std::min(best, (a + w * (b - a) - q).norm());
          }
        }
        EXPECT_LT(best, 2e-4) << c.file << " section point " << q.transpose() << " off the polylines";
      }
      if (sec.plane_begin[static_cast<std::size_t>(plane) + 1] > sec.plane_begin[static_cast<std::size_t>(plane)]) {
        EXPECT_GT(n, 0u) << c.file;
      }
    }
  }
}

// Oracle: conic_5a() at each node; the sign of delta against the type (4.18), and the figures'
// types at their orientations (Figs. 4.3-4.5: ellipse at (10, 30, 30), circle at (10, 0, 0)).
TEST(ConicTypeMap, MatchesConic5aAndTheFigures) {
  const geometry::Mechanism m =
      geometry::load_mechanism(test::mechanism_path("figure_b207_r300.json"));
  std::vector<double> a, b;
  for (int t = 0; t <= 12; ++t) a.push_back((-60 + 10 * t) * kDeg);  // theta
  for (int t = 0; t <= 12; ++t) b.push_back((-60 + 10 * t) * kDeg);  // psi
  const ConicTypeMap map = conic_type_map(m, {1, 2}, {10 * kDeg, 0, 0}, a, b);
  ASSERT_EQ(map.type.size(), 169u);
  std::map<std::string, int> count;
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < b.size(); ++j) {
      const std::size_t n = i * b.size() + j;
      const Conic5a k = conic_5a(m, geometry::rotation_from_euler({10 * kDeg, a[i], b[j]}));
      EXPECT_EQ(map.type[n], k.type);
      EXPECT_DOUBLE_EQ(map.delta[n], k.delta);
      ++count[map.type[n]];
      if (map.type[n] == "ellipse" || map.type[n] == "circle") {
        EXPECT_GT(map.delta[n], 0);
      }
      if (map.type[n] == "hyperbola") {
        EXPECT_LT(map.delta[n], 0);
      }
    }
  }
  EXPECT_EQ(map.type[6 * 13 + 6], "circle");    // (theta, psi) = (0, 0)
  EXPECT_EQ(map.type[9 * 13 + 9], "ellipse");   // (30, 30): Fig. 4.3
  EXPECT_GT(count["ellipse"], 0);
  EXPECT_GT(count["hyperbola"], 0);
  const std::string csv = map.csv(true);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 170);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "theta[deg],psi[deg],delta_normalised,delta,type");
  EXPECT_THROW(conic_type_map(m, {1, 1}, {}, a, b), std::invalid_argument);
  EXPECT_THROW(conic_type_map(test::asymmetric_mechanism(), {0, 1}, {}, a, b),
               std::invalid_argument);
}

#ifdef PMLOCI_TEST_HAVE_SYMBOLIC
/// E1..E6 of det_basis at orientation Q fitted from the numeric double basis of
/// geometry/actuated_line_basis.hpp at six points of the plane z = 0.3 (independent of the
/// symbolic tables and of the generated kernels).
std::array<double, 6> numeric_conic(const geometry::Mechanism& m, const Eigen::Matrix3d& Q) {
  const double pts[6][2] = {{0, 0},       {0.05, 0},     {0, 0.05},
                            {0.05, 0.05}, {-0.04, 0.03}, {0.03, -0.06}};
  Eigen::Matrix<double, 6, 6> V;
  Eigen::Matrix<double, 6, 1> d;
  for (int k = 0; k < 6; ++k) {
    const double x = pts[k][0], y = pts[k][1];
    V.row(k) << x * x, y * y, x * y, x, y, 1.0;
    const auto basis = geometry::actuated_line_basis(geometry::line_basis_legs<double>(m),
                                                     Eigen::Vector3d(x, y, 0.3), Q);
    Eigen::Matrix<double, 6, 6> B;
    for (int r = 0; r < 6; ++r) {
      B.row(r) = basis[static_cast<std::size_t>(r)].coordinates().transpose();
    }
    d[k] = B.determinant();
  }
  const Eigen::Matrix<double, 6, 1> E = V.fullPivLu().solve(d);
  return {E[0], E[1], E[2], E[3], E[4], E[5]};
}

// Oracle: the prototype's Table 3.1 vectors are those of the family member r = 280 mm,
// b = 120 sqrt(3) mm (to their printed 3 decimals, |b_i| = 207.846 mm): classify_conic() of its
// derived table (symbolic derivation, pmloci derive format) agrees with conic_5a() of that member
// (the generated conic kernel) in type, delta_normalised, centre, semi-axes and axes; the E_i are
// proportional (the content factor).
TEST(ClassifyConic, DerivedPrototypeTableAgreesWithTheFamilyMember) {
  const geometry::Mechanism proto =
      geometry::load_mechanism(test::mechanism_path("prototype_table_3_1.json"));
  ASSERT_FALSE(proto.family.has_value());
  const Subject s = subject("prototype", proto, ActuationCase::case1);
  geometry::Mechanism member = proto;
  member.family = geometry::EquilateralFamily{0.28, 0.12 * std::sqrt(3.0), 0.0, 45 * kDeg};
  int compared = 0;
  for (const geometry::EulerAngles e :
       {geometry::EulerAngles{10 * kDeg, 30 * kDeg, 30 * kDeg},
        geometry::EulerAngles{10 * kDeg, 0, 50 * kDeg}, geometry::EulerAngles{10 * kDeg, 0, 0},
        geometry::EulerAngles{-20 * kDeg, 15 * kDeg, -25 * kDeg},
        geometry::EulerAngles{30 * kDeg, -40 * kDeg, 10 * kDeg},
        geometry::EulerAngles{5 * kDeg, 45 * kDeg, -60 * kDeg}}) {
    const Eigen::Matrix3d Q = geometry::rotation_from_euler(e);
    const Conic5a fam = conic_5a(member, Q);
    const Conic5a table = classify_conic(conic_coefficients(s.locus.at_orientation(Q)));
    const Conic5a via = conic_5a(s.locus, Q);
    SCOPED_TRACE(fam.type + " at phi " + std::to_string(e.phi) + " theta " +
                 std::to_string(e.theta) + " psi " + std::to_string(e.psi));
    EXPECT_EQ(via.type, table.type);
    EXPECT_EQ(via.delta_normalised, table.delta_normalised);
    // The family member's circle (parallel platform) is an ellipse of the table: its 3-decimal
    // vectors are equilateral only to ~1e-6, beyond the 1e-12 circle test.
    EXPECT_EQ(table.type, fam.type == "circle" ? "ellipse" : fam.type);
    // Tolerances 5e-5: the table's vectors have 3 decimals in mm (|b_i| 207.846 for 207.8461).
    EXPECT_NEAR(table.delta_normalised, fam.delta_normalised,
                5e-5 * std::max(1.0, std::abs(fam.delta_normalised)));
    EXPECT_NEAR((table.centre - fam.centre).norm(), 0.0, 5e-5 * std::max(0.1, fam.centre.norm()));
    // Axes in ascending order of the eigenvalues of [[E1, E3/2], [E3/2, E2]]: a negative common
    // factor reverses it, so pair each family axis with the table's parallel one.
    for (int c = 0; c < 2; ++c) {
      const int t = fam.type == "circle" ? c
                    : std::abs(table.axes.col(0).dot(fam.axes.col(c))) >
                              std::abs(table.axes.col(1).dot(fam.axes.col(c)))
                        ? 0
                        : 1;
      if (fam.type != "circle") {
        EXPECT_NEAR(std::abs(table.axes.col(t).dot(fam.axes.col(c))), 1.0, 5e-5);
        EXPECT_NEAR(table.semi_axes[t], fam.semi_axes[c], 5e-5 * std::max(0.1, fam.semi_axes[c]));
      } else {
        EXPECT_NEAR(table.semi_axes[c], fam.semi_axes[c], 5e-5 * fam.semi_axes[c]);
      }
    }
    // Proportional coefficients: E_table = lambda E_family.
    int big = 0;
    for (int i = 1; i < 6; ++i) {
      if (std::abs(fam.E[i]) > std::abs(fam.E[big])) big = i;
    }
    const double lambda = table.E[big] / fam.E[big];
    double scale = 0.0;
    for (int i = 0; i < 6; ++i) scale = std::max(scale, std::abs(table.E[i]));
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(table.E[i], lambda * fam.E[i], 5e-5 * scale) << i;
    ++compared;
  }
  EXPECT_EQ(compared, 6);
}

// Oracle: for a non-family mechanism (tests/geometry/test_mechanisms.hpp, asymmetric), the map of
// its derived case-1 table against classify_conic() of E1..E6 fitted from the numeric basis
// determinant (numeric_conic()), node by node; the sign of delta against the type (4.18).
TEST(ConicTypeMap, NonFamilyMechanismThroughItsDerivedTable) {
  const Subject s = subject("asymmetric", test::asymmetric_mechanism(), ActuationCase::case1);
  std::vector<double> a, b;
  for (int t = 0; t <= 8; ++t) a.push_back((-60 + 15 * t) * kDeg);  // theta
  for (int t = 0; t <= 8; ++t) b.push_back((-60 + 15 * t) * kDeg);  // psi
  const geometry::EulerAngles fixed{15 * kDeg, 0, 0};
  const ConicTypeMap map = conic_type_map(s.locus, {1, 2}, fixed, a, b);
  ASSERT_EQ(map.type.size(), 81u);
  std::map<std::string, int> count;
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < b.size(); ++j) {
      const std::size_t n = i * b.size() + j;
      const Eigen::Matrix3d Q = geometry::rotation_from_euler({fixed.phi, a[i], b[j]});
      const Conic5a numeric = classify_conic(numeric_conic(s.mechanism, Q));
      EXPECT_EQ(map.type[n], numeric.type) << "theta " << a[i] << " psi " << b[j];
      EXPECT_NEAR(map.delta_normalised[n], numeric.delta_normalised,
                  1e-6 * std::max(1.0, std::abs(numeric.delta_normalised)));
      EXPECT_EQ(map.delta[n], conic_5a(s.locus, Q).delta);
      if (map.type[n] == "ellipse" || map.type[n] == "circle") {
        EXPECT_GT(map.delta[n], 0);
      }
      if (map.type[n] == "hyperbola") {
        EXPECT_LT(map.delta[n], 0);
      }
      ++count[map.type[n]];
    }
  }
  for (const auto& [type, k] : count) std::cout << "asymmetric map: " << type << " " << k << "\n";
  EXPECT_EQ(map.csv(true).substr(0, map.csv(true).find('\n')),
            "theta[deg],psi[deg],delta_normalised,delta,type");
  // The mechanism overload needs the family; the Type2Locus overload needs case 1.
  EXPECT_THROW(conic_type_map(s.mechanism, {1, 2}, fixed, a, b), std::invalid_argument);
  const Subject s2 = subject("asymmetric", test::asymmetric_mechanism(), ActuationCase::case2);
  EXPECT_THROW(conic_type_map(s2.locus, {1, 2}, fixed, a, b), std::invalid_argument);
  // Platform plane vertical (psi = 90 deg): the table keeps the content factor cos psi explicit in
  // its terms, so the rounded cos(pi/2) ~ 6e-17 scales them alike and the conic factor is still
  // classified, continuous with psi = 90 deg - 1e-6 rad.
  const Conic5a vertical =
      conic_5a(s.locus, geometry::rotation_from_euler({fixed.phi, 20 * kDeg, M_PI / 2}));
  const Conic5a near =
      conic_5a(s.locus, geometry::rotation_from_euler({fixed.phi, 20 * kDeg, M_PI / 2 - 1e-6}));
  EXPECT_EQ(vertical.type, near.type);
  EXPECT_NEAR(vertical.delta_normalised, near.delta_normalised,
              1e-4 * std::max(1.0, std::abs(near.delta_normalised)));
}
#endif

// Oracle: the factorisation det(A1) = const * Q_zz * F_Q (README): at theta = 90 deg or
// psi = 90 deg Q_zz = 0 and the whole space is singular, which the sections report.
TEST(Type2Sections, VerticalPlatformIsFlagged) {
  const geometry::Mechanism m =
      geometry::load_mechanism(test::mechanism_path("figure_b207_r300.json"));
  SectionGrid g;
  g.box.lo = Eigen::Vector3d(-0.2, -0.2, 0.1);
  g.box.hi = Eigen::Vector3d(0.2, 0.2, 0.4);
  g.nx = g.ny = 8;
  g.nz = 2;
  const Type2Locus l1 = Type2Locus::family(m, ActuationCase::case1);
  EXPECT_TRUE(type2_sections(l1, geometry::rotation_from_euler({0.1, 0.2, M_PI / 2}), g, {})
                  .platform_vertical);
  EXPECT_TRUE(type2_sections(l1, geometry::rotation_from_euler({0.1, M_PI / 2, 0}), g, {})
                  .platform_vertical);
  EXPECT_FALSE(type2_sections(l1, geometry::rotation_from_euler({0.1, 0.2, 0.3}), g, {})
                   .platform_vertical);
  EXPECT_FALSE(type2_sections(Type2Locus::family(m, ActuationCase::case2),
                              geometry::rotation_from_euler({0.1, 0.2, M_PI / 2}), g, {})
                   .platform_vertical);
}

#ifdef PMLOCI_TEST_HAVE_SYMBOLIC
// Oracle: the geometry of the attachment plane. The asymmetric test mechanism's platform points
// are off z_p = 0, so its plane is vertical where (Q n)_z = 0 (n its normal), not at
// theta = 90 deg: the derived content factor decides, not Q_zz.
TEST(Type2Sections, VerticalPlatformOfATiltedAttachmentPlane) {
  const geometry::Mechanism m = test::asymmetric_mechanism();
  const Type2Locus l1 = Type2Locus::from_table(
      symbolic::derive_case(m, symbolic::ActuationCase::case1).table);
  Eigen::Vector3d n = (m.legs[1].platform - m.legs[0].platform)
                          .cross(m.legs[2].platform - m.legs[0].platform);
  const double psi = 0.4;
  const double theta = std::atan2(std::sin(psi) * n.x() - std::cos(psi) * n.z(), n.y());
  SectionGrid g;
  g.box.lo = Eigen::Vector3d(-0.2, -0.2, 0.1);
  g.box.hi = Eigen::Vector3d(0.2, 0.2, 0.4);
  g.nx = g.ny = 8;
  g.nz = 2;
  EXPECT_TRUE(type2_sections(l1, geometry::rotation_from_euler({0.1, theta, psi}), g, {})
                  .platform_vertical);
  EXPECT_FALSE(type2_sections(l1, geometry::rotation_from_euler({0.1, M_PI / 2, 0}), g, {})
                   .platform_vertical);
  EXPECT_FALSE(type2_sections(l1, geometry::rotation_from_euler({0.1, 0.2, M_PI / 2}), g, {})
                   .platform_vertical);
}
#endif

TEST(Type2Sections, BadInput) {
  const geometry::Mechanism m =
      geometry::load_mechanism(test::mechanism_path("figure_b207_r300.json"));
  const Type2Locus l = Type2Locus::family(m, ActuationCase::case2);
  SectionGrid g;
  g.box.lo = Eigen::Vector3d(-0.1, -0.1, 0.1);
  g.box.hi = Eigen::Vector3d(0.1, 0.1, 0.3);
  g.nx = 1;
  EXPECT_THROW(type2_sections(l, Eigen::Matrix3d::Identity(), g, {}), std::invalid_argument);
  g.nx = 4;
  g.box.hi.z() = 0.0;
  EXPECT_THROW(type2_sections(l, Eigen::Matrix3d::Identity(), g, {}), std::invalid_argument);
}

}  // namespace
}  // namespace pmloci::loci
