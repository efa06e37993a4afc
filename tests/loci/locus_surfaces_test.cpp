// The implicit functions of the CAD meshes (loci/locus_surfaces.hpp). Oracles: the generated
// kernels of Type2Locus (family mechanisms), the numeric det A of geometry/jacobians.hpp with the
// leg factors of type2_locus.hpp, central finite differences for the gradients, in_shells and
// the IK's reachability for the workspace function; for the sharp edges of the workspace: the
// closed-form distances to the spheres and planes, the z-sections of shell_workspace.hpp (exact
// circular arcs, an independent implementation: their arc ends are where the edges cross the
// section plane, and the section at the floor is bounded by the floor edges), and closed-form
// lengths of the edges of a ball cut by two planes.
#include "loci/locus_surfaces.hpp"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <tuple>

#include "geometry/inverse_kinematics.hpp"
#include "geometry/jacobians.hpp"
#include "geometry/orientation.hpp"
#include "tests/geometry/test_mechanisms.hpp"

namespace pmloci::loci {
namespace {

std::vector<geometry::Joint> joints(ActuationCase c) {
  return c == ActuationCase::case1
             ? std::vector<geometry::Joint>{geometry::Joint::theta2, geometry::Joint::theta3}
             : std::vector<geometry::Joint>{geometry::Joint::theta1, geometry::Joint::delta_theta3};
}

double hadamard(const Eigen::Matrix<double, 6, 6>& M) {
  double h = 1.0;
  for (int r = 0; r < 6; ++r) h *= M.row(r).norm();
  return h;
}

// Oracle: Type2Locus::det_basis (the generated family kernels) at 300 random reachable poses of
// the family mechanisms, both cases, relative to Hadamard's bound 1e-10.
TEST(Type2Surface, EqualsTheGeneratedKernels) {
  for (const std::string file : {"figure_b207_r300.json", "figure_b207_r400.json",
                                 "optimum_1_constant_orientation_table_3_2.json"}) {
    for (ActuationCase c : {ActuationCase::case1, ActuationCase::case2}) {
      geometry::Mechanism m = geometry::load_mechanism(test::mechanism_path(file));
      geometry::set_actuation(m, joints(c));
      const Type2Locus locus = Type2Locus::family(m, c);
      SCOPED_TRACE(file + " case " + std::to_string(static_cast<int>(c)) + ", seed 77");
      const auto poses = test::random_reachable_poses(m, 77, 300);
      ASSERT_EQ(poses.size(), 300u);
      double worst = 0.0;
      for (const geometry::Pose& pose : poses) {
        const Type2Surface s(m, c, pose.Q);
        worst = std::max(worst, std::abs(s.value(pose.p) - locus.det_basis(pose)) /
                                    hadamard(s.basis_matrix(pose.p)));
      }
      EXPECT_LT(worst, 1e-10);
    }
  }
}

// Oracle: det A of geometry::jacobians = det_basis * prod of the leg factors (type2_locus.hpp);
// for any geometry (the prototype of Table 3.1 and an asymmetric mechanism, neither of the
// family): the values agree relatively and the signs agree wherever |det A| is not tiny.
TEST(Type2Surface, SignAndValueAgreeWithNumericDetA) {
  std::vector<geometry::Mechanism> mechanisms = {
      geometry::load_mechanism(test::mechanism_path("prototype_table_3_1.json")),
      test::asymmetric_mechanism()};
  for (geometry::Mechanism m : mechanisms) {
    for (ActuationCase c : {ActuationCase::case1, ActuationCase::case2}) {
      geometry::set_actuation(m, joints(c));
      SCOPED_TRACE(m.name + " case " + std::to_string(static_cast<int>(c)) + ", seed 91");
      const auto poses = test::random_reachable_poses(m, 91, 300);
      ASSERT_EQ(poses.size(), 300u);
      int positive = 0, negative = 0;
      for (const geometry::Pose& pose : poses) {
        const geometry::InverseKinematics ik = geometry::solve_ik(m, pose);
        const geometry::Jacobians jac = geometry::jacobians(m, ik);
        double factor = 1.0;
        if (c == ActuationCase::case1) {
          for (const auto& k : ik.legs) factor *= -k.sin_delta / k.rho;
        }
        const Type2Surface s(m, c, pose.Q);
        const double value = s.value(pose.p);
        const double scale = hadamard(s.basis_matrix(pose.p));
        EXPECT_NEAR(value, jac.det_A / factor, 1e-10 * scale);
        if (std::abs(value) > 1e-8 * scale) {
          EXPECT_EQ(value > 0, jac.det_A / factor > 0);
          (value > 0 ? positive : negative)++;
        }
      }
      // Both sides of the locus are sampled (the sign test is not vacuous).
      EXPECT_GT(positive + negative, 250);
    }
  }
}

// Oracle: central finite differences (step 1e-6 m; S is a polynomial of degree <= 5, the
// truncation error is O(h^2 |S'''|)).
TEST(Type2Surface, GradientMatchesFiniteDifferences) {
  geometry::Mechanism m = geometry::load_mechanism(test::mechanism_path("prototype_table_3_1.json"));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.3, 0.3), a(-0.5, 0.5);
  for (ActuationCase c : {ActuationCase::case1, ActuationCase::case2}) {
    for (int k = 0; k < 50; ++k) {
      const Eigen::Matrix3d Q = geometry::rotation_from_euler({a(rng), a(rng), a(rng)});
      const Type2Surface s(m, c, Q);
      const Eigen::Vector3d p(u(rng), u(rng), 0.3 + u(rng));
      const Eigen::Vector3d g = s.gradient(p);
      const double h = 1e-6;
      for (int i = 0; i < 3; ++i) {
        const Eigen::Vector3d e = h * Eigen::Vector3d::Unit(i);
        const double fd = (s.value(p + e) - s.value(p - e)) / (2 * h);
        EXPECT_NEAR(g[i], fd, 1e-6 * (g.norm() + hadamard(s.basis_matrix(p)))) << "seed 5, " << k;
      }
    }
  }
}

// Oracle: case 1's det does not involve z (h_i, k and Q b_i x h_i do not contain s_iz): the
// surface is the vertical cylinder over the conic 5a (4.16)-(4.17); case 2's does (4.39).
TEST(Type2Surface, Case1IsAVerticalCylinderOverTheConic) {
  geometry::Mechanism m = geometry::load_mechanism(test::mechanism_path("figure_b207_r300.json"));
  const double deg = M_PI / 180.0;
  const Eigen::Matrix3d Q = geometry::rotation_from_euler({10 * deg, 30 * deg, 30 * deg});
  const Type2Surface s1(m, ActuationCase::case1, Q), s2(m, ActuationCase::case2, Q);
  EXPECT_TRUE(s1.is_vertical_cylinder());
  EXPECT_FALSE(s2.is_vertical_cylinder());
  EXPECT_EQ(s1.gradient(Eigen::Vector3d(0.05, -0.02, 0.3))[2], 0.0);
  // The zero set is the conic: S vanishes (relatively) where the conic of conic_5a does, and
  // their signs agree up to one global sign at random points.
  const Conic5a k = conic_5a(m, Q);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  int same = 0, total = 0;
  for (int i = 0; i < 500; ++i) {
    const double x = u(rng), y = u(rng);
    const double conic = k.E[0] * x * x + k.E[1] * y * y + k.E[2] * x * y + k.E[3] * x +
                         k.E[4] * y + k.E[5];
    const double v = s1.value({x, y, 0.2});
    if (std::abs(conic) < 1e-9) continue;
    ++total;
    if ((conic > 0) == (v > 0)) ++same;
  }
  EXPECT_GT(total, 400);
  EXPECT_TRUE(same == total || same == 0) << same << " of " << total << " (seed 11)";
}

TEST(Type2Surface, RejectsMechanismsWithoutSixActuatedJoints) {
  geometry::Mechanism m = geometry::load_mechanism(test::mechanism_path("prototype_table_3_1.json"));
  m.legs[0].actuated.clear();
  EXPECT_THROW(Type2Surface(m, ActuationCase::case1, Eigen::Matrix3d::Identity()),
               std::invalid_argument);
}

// Oracle: in_shells and the IK (solve_ik(...).reachable) at random points; |grad W| = 1 and
// W is the distance to the active sphere.
TEST(ShellWorkspaceFunction, SignAgreesWithInShellsAndIk) {
  const geometry::Mechanism m =
      geometry::load_mechanism(test::mechanism_path("prototype_table_3_1.json"));
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-0.6, 0.6), a(-0.5, 0.5);
  int inside = 0, outside = 0;
  for (int k = 0; k < 20; ++k) {
    const geometry::EulerAngles e{a(rng), a(rng), a(rng)};
    const Eigen::Matrix3d Q = geometry::rotation_from_euler(e);
    const auto shells = leg_shells(m, Q);
    const ImplicitFunction w = shell_workspace_function(shells);
    const AxisBox b = shell_workspace_bounds(shells);
    for (int i = 0; i < 200; ++i) {
      const Eigen::Vector3d p(u(rng), u(rng), u(rng));
      const double v = w.value(p);
      if (std::abs(v) < 1e-9) continue;
      EXPECT_EQ(v < 0, in_shells(shells, p)) << "seed 21";
      const geometry::InverseKinematics ik = geometry::solve_ik(m, geometry::Pose{p, Q});
      EXPECT_EQ(v < 0, ik.reachable) << "seed 21";
      EXPECT_NEAR(w.gradient(p).norm(), 1.0, 1e-12);
      if (v < 0) {
        for (int j = 0; j < 3; ++j) {
          EXPECT_GE(p[j], b.min[j]);
          EXPECT_LE(p[j], b.max[j]);
        }
      }
      (v < 0 ? inside : outside)++;
      // Moving by -W along the gradient lands on a sphere of the boundary.
      const Eigen::Vector3d q = p - v * w.gradient(p);
      double nearest = 1e9;
      for (const LegShell& s : shells) {
        const double d = (q - s.centre).norm();
        nearest = std::min({nearest, std::abs(d - s.r_in), std::abs(d - s.r_out)});
      }
      EXPECT_LT(nearest, 1e-12);
    }
  }
  EXPECT_GT(inside, 500);
  EXPECT_GT(outside, 500);
}

TEST(BoxFunction, IsTheChebyshevDistanceToTheBoxFaces) {
  const AxisBox box{{-1, -2, 0}, {1, 2, 3}};
  const ImplicitFunction f = box_function(box);
  EXPECT_DOUBLE_EQ(f.value({0, 0, 1.5}), -1.0);
  EXPECT_DOUBLE_EQ(f.value({2, 0, 1.5}), 1.0);
  EXPECT_EQ(f.gradient({2, 0, 1.5}), Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(f.gradient({0, 0, -0.5}), Eigen::Vector3d(0, 0, -1));
  EXPECT_THROW(box_function(AxisBox{{0, 0, 0}, {1, 0, 1}}), std::invalid_argument);
  const ImplicitFunction both =
      intersection_function({f, box_function(AxisBox{{0, 0, 0}, {5, 5, 5}})});
  EXPECT_DOUBLE_EQ(both.value({-0.5, 1, 1}), 0.5);
  EXPECT_EQ(both.gradient({-0.5, 1, 1}), Eigen::Vector3d(-1, 0, 0));
  const AxisBox i = intersect_boxes(box, AxisBox{{0, 0, 0}, {5, 5, 5}});
  EXPECT_EQ(i.min, Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(i.max, Eigen::Vector3d(1, 2, 3));
}

// ---- Sharp edges of the workspace -------------------------------------------------------------

/// Signed constraint value of one boundary surface (<= 0 on the region's side), closed form.
double constraint(const std::vector<LegShell>& shells, double z_floor,
                  const std::optional<AxisBox>& box, const WorkspaceSurface& s,
                  const Eigen::Vector3d& p) {
  using Kind = WorkspaceSurface::Kind;
  switch (s.kind) {
    case Kind::outer_sphere:
      return (p - shells[static_cast<std::size_t>(s.index)].centre).norm() -
             shells[static_cast<std::size_t>(s.index)].r_out;
    case Kind::inner_sphere:
      return shells[static_cast<std::size_t>(s.index)].r_in -
             (p - shells[static_cast<std::size_t>(s.index)].centre).norm();
    case Kind::floor:
      return z_floor - p.z();
    case Kind::box_face: {
      const int k = s.index / 2;
      return s.index % 2 == 0 ? box->min[k] - p[k] : p[k] - box->max[k];
    }
  }
  return 0.0;
}

/// Every surface of the clipped workspace (the order does not matter here).
std::vector<WorkspaceSurface> all_surfaces(const std::vector<LegShell>& shells, double z_floor,
                                           const std::optional<AxisBox>& box) {
  using Kind = WorkspaceSurface::Kind;
  std::vector<WorkspaceSurface> out;
  for (std::size_t i = 0; i < shells.size(); ++i) {
    out.push_back({Kind::outer_sphere, static_cast<int>(i)});
    out.push_back({Kind::inner_sphere, static_cast<int>(i)});
  }
  if (std::isfinite(z_floor)) out.push_back({Kind::floor, 0});
  if (box) {
    for (int f = 0; f < 6; ++f) out.push_back({Kind::box_face, f});
  }
  return out;
}

/// Oracles common to every edge set: each point on both surfaces (|constraint| < 1e-12 m, closed
/// form) and inside the region (every other constraint <= 1e-12 m); each segment's midpoint
/// within max_chord_error of the supporting circle; every open edge's ends are corners shared
/// bit-identically by exactly three edge ends, on exactly three surfaces.
void check_edges(const std::vector<WorkspaceEdge>& edges, const std::vector<LegShell>& shells,
                 double z_floor, const std::optional<AxisBox>& box, double chord) {
  const std::vector<WorkspaceSurface> surfaces = all_surfaces(shells, z_floor, box);
  std::map<std::tuple<double, double, double>, std::vector<WorkspaceSurface>> ends;
  for (const WorkspaceEdge& e : edges) {
    ASSERT_GE(e.points.size(), 2u);
    EXPECT_EQ(e.closed, e.points.front() == e.points.back());
    for (const Eigen::Vector3d& p : e.points) {
      EXPECT_LT(std::abs(constraint(shells, z_floor, box, e.first, p)), 1e-12);
      EXPECT_LT(std::abs(constraint(shells, z_floor, box, e.second, p)), 1e-12);
      for (const WorkspaceSurface& s : surfaces) {
        if (s == e.first || s == e.second) continue;
        EXPECT_LE(constraint(shells, z_floor, box, s, p), 1e-12);
      }
    }
    for (std::size_t k = 0; k + 1 < e.points.size(); ++k) {
      const Eigen::Vector3d q = 0.5 * (e.points[k] + e.points[k + 1]) - e.centre;
      if (e.radius > 0.0) {
        const double along = q.dot(e.normal);
        const double across = (q - along * e.normal).norm();
        EXPECT_LE(std::hypot(across - e.radius, along), chord * (1 + 1e-9));
      } else {
        EXPECT_LT((q - q.dot(e.normal) * e.normal).norm(), 1e-12);  // on the line
      }
    }
    if (!e.closed) {
      for (const Eigen::Vector3d& p : {e.points.front(), e.points.back()}) {
        auto& list = ends[{p.x(), p.y(), p.z()}];
        list.push_back(e.first);
        list.push_back(e.second);
      }
    }
  }
  for (const auto& [key, list] : ends) {
    EXPECT_EQ(list.size(), 6u) << "corner (" << std::get<0>(key) << ", " << std::get<1>(key)
                               << ", " << std::get<2>(key) << ") is the end of "
                               << list.size() / 2 << " edges";
    std::vector<WorkspaceSurface> distinct;
    for (const WorkspaceSurface& s : list) {
      if (std::find(distinct.begin(), distinct.end(), s) == distinct.end()) distinct.push_back(s);
    }
    EXPECT_EQ(distinct.size(), 3u);
  }
}

double polyline_length(const std::vector<Eigen::Vector3d>& points) {
  double l = 0.0;
  for (std::size_t k = 0; k + 1 < points.size(); ++k) l += (points[k + 1] - points[k]).norm();
  return l;
}

// Oracle: shell_section (independent exact circular arcs). At a height z between the floor and
// the top, every end of a section arc (where two section circles meet on the boundary) is where
// an edge crosses the plane z, and conversely. The edges are sampled to 1e-7 m; the crossing
// of a polyline segment with the plane is within a few chord errors of the true point.
TEST(ShellWorkspaceEdges, CrossSectionsMeetTheEdgesAtTheArcEnds) {
  const geometry::Mechanism m =
      geometry::load_mechanism(test::mechanism_path("prototype_table_3_1.json"));
  const double deg = M_PI / 180.0, chord = 1e-7;
  for (const geometry::EulerAngles e :
       {geometry::EulerAngles{10 * deg, 30 * deg, 30 * deg}, geometry::EulerAngles{0, 0, 0},
        geometry::EulerAngles{-20 * deg, 15 * deg, -25 * deg}}) {
    const auto shells = leg_shells(m, geometry::rotation_from_euler(e));
    const std::vector<WorkspaceEdge> edges =
        shell_workspace_edges(shells, 0.0, std::nullopt, chord);
    ASSERT_FALSE(edges.empty());
    check_edges(edges, shells, 0.0, std::nullopt, chord);
    int compared = 0;
    for (double z : {0.0123, 0.1034, 0.2345, 0.3456, 0.4567}) {
      std::vector<Eigen::Vector2d> arc_ends, crossings;
      for (const SectionArc& a : shell_section(shells, z).arcs) {
        if (a.to - a.from > 2 * M_PI - 1e-12) continue;  // a whole circle: no end
        for (double t : {a.from, a.to}) {
          const Eigen::Vector2d p = a.centre + a.radius * Eigen::Vector2d(std::cos(t), std::sin(t));
          bool seen = false;
          for (const Eigen::Vector2d& q : arc_ends) seen |= (p - q).norm() < 1e-9;
          if (!seen) arc_ends.push_back(p);
        }
      }
      for (const WorkspaceEdge& edge : edges) {
        for (std::size_t k = 0; k + 1 < edge.points.size(); ++k) {
          const Eigen::Vector3d& a = edge.points[k];
          const Eigen::Vector3d& b = edge.points[k + 1];
          if ((a.z() - z) * (b.z() - z) > 0.0 || a.z() == b.z()) continue;
          const double s = (z - a.z()) / (b.z() - a.z());
          crossings.push_back((a + s * (b - a)).head<2>());
        }
      }
      EXPECT_EQ(crossings.size(), arc_ends.size()) << "z = " << z;
      for (const Eigen::Vector2d& p : arc_ends) {
        double nearest = 1e9;
        for (const Eigen::Vector2d& q : crossings) nearest = std::min(nearest, (p - q).norm());
        EXPECT_LT(nearest, 1e-5) << "z = " << z;
        ++compared;
      }
    }
    EXPECT_GT(compared, 10);
  }
}

// Oracle: the section at the floor (shell_section, z = 0) is bounded by the floor edges: the
// lengths agree (the inscribed polylines are shorter by at most ~ L (2 chord / r) relative).
TEST(ShellWorkspaceEdges, FloorEdgesBoundTheFloorSection) {
  const geometry::Mechanism m =
      geometry::load_mechanism(test::mechanism_path("prototype_table_3_1.json"));
  const double deg = M_PI / 180.0, chord = 1e-7;
  const auto shells =
      leg_shells(m, geometry::rotation_from_euler({10 * deg, 30 * deg, 30 * deg}));
  const std::vector<WorkspaceEdge> edges = shell_workspace_edges(shells, 0.0, std::nullopt, chord);
  double floor_length = 0.0, section_length = 0.0;
  int floor_edges = 0;
  for (const WorkspaceEdge& e : edges) {
    if (e.second.kind != WorkspaceSurface::Kind::floor) continue;
    ++floor_edges;
    for (const Eigen::Vector3d& p : e.points) EXPECT_LT(std::abs(p.z()), 1e-15);
    floor_length += polyline_length(e.points);
  }
  for (const SectionArc& a : shell_section(shells, 0.0).arcs) {
    section_length += a.radius * (a.to - a.from);
  }
  EXPECT_GT(floor_edges, 2);
  EXPECT_GT(section_length, 0.5);
  EXPECT_LE(floor_length, section_length);
  EXPECT_NEAR(floor_length, section_length, 1e-6 * section_length);
  // Without the floor, no edge lies on it and the shells' edges cross z = 0 instead.
  const std::vector<WorkspaceEdge> full = shell_workspace_edges(
      shells, -std::numeric_limits<double>::infinity(), std::nullopt, chord);
  check_edges(full, shells, -std::numeric_limits<double>::infinity(), std::nullopt, chord);
  for (const WorkspaceEdge& e : full) {
    EXPECT_NE(e.first.kind, WorkspaceSurface::Kind::floor);
    EXPECT_NE(e.second.kind, WorkspaceSurface::Kind::floor);
  }
}

// Oracle (closed form): one shell (centre 0, radii 0.1 and 0.5) cut by the box x <= 0.3,
// z >= 0.2. Edges: the arc of the circle z = 0.2 (radius r1 = sqrt(0.21)) where x <= 0.3, of
// angle 2 pi - 2 acos(0.3 / r1); the arc of the circle x = 0.3 (radius r2 = 0.4) where z >= 0.2,
// of angle 2 acos(0.2 / 0.4); the segment x = 0.3, z = 0.2 between the two corners
// (0.3, +-sqrt(0.12), 0.2), of length 2 sqrt(0.12). The inner sphere lies below z = 0.2.
TEST(ShellWorkspaceEdges, BallCutByTwoPlanesHasTheClosedFormEdges) {
  const std::vector<LegShell> shells = {LegShell{Eigen::Vector3d::Zero(), 0.1, 0.5}};
  const AxisBox box{{-1, -1, 0.2}, {0.3, 1, 1}};
  const double chord = 1e-9;
  const std::vector<WorkspaceEdge> edges = shell_workspace_edges(
      shells, -std::numeric_limits<double>::infinity(), box, chord);
  check_edges(edges, shells, -std::numeric_limits<double>::infinity(), box, chord);
  ASSERT_EQ(edges.size(), 3u);
  const double r1 = std::sqrt(0.21), r2 = 0.4;
  double bottom = 0, side = 0, line = 0;
  for (const WorkspaceEdge& e : edges) {
    EXPECT_FALSE(e.closed);
    const double l = polyline_length(e.points);
    if (e.first.kind == WorkspaceSurface::Kind::outer_sphere && e.second.index == 4) bottom = l;
    if (e.first.kind == WorkspaceSurface::Kind::outer_sphere && e.second.index == 1) side = l;
    if (e.first.kind == WorkspaceSurface::Kind::box_face) line = l;
  }
  EXPECT_NEAR(bottom, r1 * (2 * M_PI - 2 * std::acos(0.3 / r1)), 1e-7);
  EXPECT_NEAR(side, r2 * 2 * std::acos(0.2 / r2), 1e-7);
  EXPECT_NEAR(line, 2 * std::sqrt(0.12), 1e-14);
  // Without the box: a smooth ball shell, no edge; with only the floor z >= 0.2: one closed circle.
  EXPECT_TRUE(shell_workspace_edges(shells, -std::numeric_limits<double>::infinity(),
                                    std::nullopt, chord)
                  .empty());
  const std::vector<WorkspaceEdge> circle = shell_workspace_edges(shells, 0.2, std::nullopt, chord);
  ASSERT_EQ(circle.size(), 1u);
  EXPECT_TRUE(circle[0].closed);
  EXPECT_NEAR(polyline_length(circle[0].points), 2 * M_PI * r1, 1e-7);
  EXPECT_NEAR(circle[0].radius, r1, 1e-15);
  // The floor equal to the box's bottom face: the same edges, not twice.
  EXPECT_EQ(shell_workspace_edges(shells, 0.2, box, chord).size(), 3u);
}

TEST(ShellWorkspaceEdges, BadArgumentsThrowNamingTheParameter) {
  const std::vector<LegShell> shells = {LegShell{Eigen::Vector3d::Zero(), 0.1, 0.5}};
  auto message = [&](auto call) {
    try {
      call();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_NE(message([&] { shell_workspace_edges({}, 0.0, std::nullopt, 1e-6); }).find("no shells"),
            std::string::npos);
  EXPECT_NE(message([&] { shell_workspace_edges(shells, 0.0, std::nullopt, 0.0); })
                .find("max_chord_error"),
            std::string::npos);
  EXPECT_NE(message([&] { shell_workspace_edges(shells, std::nan(""), std::nullopt, 1e-6); })
                .find("z_floor"),
            std::string::npos);
  EXPECT_NE(message([&] {
              shell_workspace_edges(shells, 0.0, AxisBox{{0, 0, 0}, {1, 0, 1}}, 1e-6);
            }).find("box"),
            std::string::npos);
  EXPECT_NE(message([&] { z_floor_function(std::numeric_limits<double>::infinity()); })
                .find("z_floor"),
            std::string::npos);
  const ImplicitFunction f = z_floor_function(0.25);
  EXPECT_EQ(f.value({1, 2, 0.5}), -0.25);
  EXPECT_EQ(f.gradient({1, 2, 0.5}), Eigen::Vector3d(0, 0, -1));
}

}  // namespace
}  // namespace pmloci::loci
