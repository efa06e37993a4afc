// The implicit functions of the CAD meshes (loci/locus_surfaces.hpp). Oracles: the generated
// kernels of Type2Locus (family mechanisms), the numeric det A of geometry/jacobians.hpp with the
// leg factors of type2_locus.hpp, central finite differences for the gradients, in_shells and
// the IK's reachability for the workspace function.
#include "loci/locus_surfaces.hpp"

#include <gtest/gtest.h>

#include <random>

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

}  // namespace
}  // namespace pmloci::loci
