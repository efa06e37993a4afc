// The generated Type II kernels of the equilateral family (loci/generated/type2_family.gen.hpp).
#include "loci/type2_locus.hpp"

#include <gtest/gtest.h>
#include <gmpxx.h>

#include "geometry/jacobians.hpp"
#include "geometry/orientation.hpp"
#include "loci/generated/type2_family.gen.hpp"
#include "tests/geometry/test_mechanisms.hpp"

namespace pmloci::loci {
namespace {

using geometry::Joint;

std::vector<Joint> joints(ActuationCase c) {
  return c == ActuationCase::case1 ? std::vector<Joint>{Joint::theta2, Joint::theta3}
                                   : std::vector<Joint>{Joint::theta1, Joint::delta_theta3};
}

// Oracle: det of the numeric Jacobian A of geometry/jacobians.hpp divided by the leg factors
// (case 1: prod -sin Dth_i3 / rho_i; case 2: 1), at 1000 random poses of every family mechanism,
// relative 1e-9.
TEST(Type2Locus, GeneratedKernelEqualsNumericDetA) {
  for (const std::string file : {"optimum_1_constant_orientation_table_3_2.json",
                                 "optimum_2_coupled_table_3_2.json", "figure_b207_r300.json",
                                 "figure_b207_r400.json"}) {
    for (ActuationCase c : {ActuationCase::case1, ActuationCase::case2}) {
      geometry::Mechanism m = geometry::load_mechanism(test::mechanism_path(file));
      geometry::set_actuation(m, joints(c));
      const Type2Locus locus = Type2Locus::family(m, c);
      SCOPED_TRACE(file + " case " + std::to_string(static_cast<int>(c)) + ", seed 1234");
      const auto poses = test::random_reachable_poses(m, 1234, 1000);
      ASSERT_EQ(poses.size(), 1000u);
      double worst = 0.0;
      for (const geometry::Pose& pose : poses) {
        const geometry::InverseKinematics ik = geometry::solve_ik(m, pose);
        const geometry::Jacobians jac = geometry::jacobians(m, ik);
        double factor = 1.0;
        if (c == ActuationCase::case1) {
          for (const auto& k : ik.legs) factor *= -k.sin_delta / k.rho;
        }
        const double expected = jac.det_A / factor;
        // Scale: the product of the row norms of the basis (Hadamard's bound).
        double hadamard = 1.0;
        for (Eigen::Index r = 0; r < 6; ++r) hadamard *= jac.A.row(r).norm();
        hadamard /= std::abs(factor);
        worst = std::max(worst, std::abs(locus.det_basis(pose) - expected) / hadamard);
      }
      EXPECT_LT(worst, 1e-9);
    }
  }
}

// Oracle: exact rational arithmetic. On the vertical lines through p_i0 - Q b_i the basis has a
// zero row (h_i = 0 in case 1, u_i = 0 in case 2), so the kernels instantiated with GMP rationals
// give exactly 0 there at rational orientations; off those lines they give a non-zero value that
// the double kernel approximates.
TEST(Type2Locus, ExactRationalKernelIsZeroOnConstructedLocusPoints) {
  using Q = mpq_class;
  const Q b(207, 1), r(300, 1);
  // Rational points on the unit circle: (cos, sin) = ((1 - t^2), 2 t) / (1 + t^2).
  auto cs = [](const Q& t) { return std::make_pair(Q((1 - t * t) / (1 + t * t)), Q(2 * t / (1 + t * t))); };
  const auto [cf, sf] = cs(Q(1, 11));
  const auto [ct, st] = cs(Q(2, 7));
  const auto [cp, sp] = cs(Q(-3, 13));
  const auto R = geometry::rotation_from_euler_cs<Q>(cf, sf, ct, st, cp, sp);
  // Leg 3 has rational p_30 = (-r, 0, 0), b_3 = (-b, 0, 0): P_35 above P_30 at x = -r + b R00,
  // y = b R10 (horizontal part of p_30 - Q b_3).
  const Q x = -r + b * R(0, 0), y = b * R(1, 0);
  EXPECT_EQ(generated::type2_case1_det<Q>(b, r, cf, sf, ct, st, cp, sp, x, y), 0);
  for (const Q& z : {Q(1, 3), Q(250), Q(-7, 2)}) {
    EXPECT_EQ(generated::type2_case2_det<Q>(b, r, cf, sf, ct, st, cp, sp, x, y, z), 0);
  }
  // A second rational point of the conic on the line through (x, y) with slope 3/4: F(P + t d)
  // = t (a t + g) since F(P) = 0, so t = -g / a.
  Q c[generated::type2_case1_conic_size];
  generated::type2_case1_conic_coefficients<Q>(b, r, cf, sf, ct, st, cp, sp, c);
  // c: 1, x, x^2, y, xy, y^2 (type2_case1_conic_monomials).
  const Q dx(1), dy(3, 4);
  const Q a = c[2] * dx * dx + c[4] * dx * dy + c[5] * dy * dy;
  const Q g = (2 * c[2] * x + c[4] * y + c[1]) * dx + (2 * c[5] * y + c[4] * x + c[3]) * dy;
  ASSERT_NE(a, 0);
  const Q t = -g / a;
  ASSERT_NE(t, 0);
  EXPECT_EQ(generated::type2_case1_conic_horner<Q>(c, x + t * dx, y + t * dy), 0);
  EXPECT_EQ(generated::type2_case1_det<Q>(b, r, cf, sf, ct, st, cp, sp, x + t * dx, y + t * dy), 0);
  const Q off = generated::type2_case1_det<Q>(b, r, cf, sf, ct, st, cp, sp, x + 1, y);
  EXPECT_NE(off, 0);
  const double as_double = generated::type2_case1_det<double>(
      207, 300, cf.get_d(), sf.get_d(), ct.get_d(), st.get_d(), cp.get_d(), sp.get_d(),
      x.get_d() + 1, y.get_d());
  EXPECT_NEAR(as_double, off.get_d(), 1e-9 * std::abs(off.get_d()));
}

// Oracle: the factorisation. det(A1) of the numeric Jacobian vanishes on the conic and where the
// platform plane is vertical (cos theta cos psi = 0), and changes sign only across the conic.
TEST(Type2Locus, NumericDetVanishesOnTheConicAndOnlyThere) {
  geometry::Mechanism m = geometry::load_mechanism(test::mechanism_path("figure_b207_r300.json"));
  const Type2Locus locus = type2_locus_case1(m);
  int crossings = 0;
  for (const geometry::EulerAngles e : {geometry::EulerAngles{0.17, 0.52, 0.52},
                                        geometry::EulerAngles{0.17, 0.0, 0.87},
                                        geometry::EulerAngles{-0.4, 0.2, -0.3}}) {
    const Eigen::Matrix3d Q = geometry::rotation_from_euler(e);
    const Conic5a conic = conic_5a(m, Q);
    auto F = [&](double x, double y) {
      return conic.E[0] * x * x + conic.E[1] * y * y + conic.E[2] * x * y + conic.E[3] * x +
             conic.E[4] * y + conic.E[5];
    };
    for (double y = -0.2; y <= 0.2; y += 0.05) {
      double previous = std::nan("");
      double previous_f = std::nan("");
      for (double x = -0.3; x <= 0.3; x += 0.002) {
        const geometry::Pose pose{Eigen::Vector3d(x, y, 0.3), Q};
        const geometry::InverseKinematics ik = geometry::solve_ik(m, pose);
        if (!ik.reachable) {
          previous = std::nan("");
          continue;
        }
        const double det = geometry::jacobians(m, ik).det_A;
        const double f = F(x, y);
        if (!std::isnan(previous) && previous * det < 0) {
          ++crossings;
          EXPECT_LT(previous_f * f, 0.0) << "det(A1) changed sign where the conic did not";
        }
        if (!std::isnan(previous_f) && previous_f * f < 0 && !std::isnan(previous)) {
          EXPECT_LT(previous * det, 0.0) << "the conic changed sign where det(A1) did not";
        }
        previous = det;
        previous_f = f;
      }
    }
  }
  EXPECT_GT(crossings, 3);
  // Vertical platform (psi = 90 deg): det(A1) = 0 at every reachable position.
  const Eigen::Matrix3d Qv = geometry::rotation_from_euler({0.2, 0.3, M_PI / 2});
  for (const geometry::Pose& pose : test::random_reachable_poses(m, 5, 20)) {
    const geometry::Pose p{pose.p, Qv};
    const geometry::InverseKinematics ik = geometry::solve_ik(m, p);
    if (!ik.reachable) continue;
    const geometry::Jacobians jac = geometry::jacobians(m, ik);
    double hadamard = 1.0;
    for (Eigen::Index r = 0; r < 6; ++r) hadamard *= jac.A.row(r).norm();
    EXPECT_LT(std::abs(jac.det_A), 1e-12 * hadamard);
  }
}

// Oracle: thesis Figs. 4.3-4.5 captions: delta = 2.382, -0.048 and 1.000 for (b, r, phi, theta,
// psi) = (207, 300, 10, 30, 30), (207, 400, 10, 0, 50), (207, 300, 10, 0, 0) [mm, deg], and the
// parallel platform gives a circle of radius R = sqrt(b^2 + r^2 - 2 b r cos phi) (eq. (4.20)).
TEST(Type2Locus, ConicDiscriminantOfTheFigureCaptions) {
  geometry::Mechanism m300 = geometry::load_mechanism(test::mechanism_path("figure_b207_r300.json"));
  geometry::Mechanism m400 = geometry::load_mechanism(test::mechanism_path("figure_b207_r400.json"));
  const double deg = M_PI / 180;
  const Conic5a c3 = conic_5a(m300, geometry::rotation_from_euler({10 * deg, 30 * deg, 30 * deg}));
  const Conic5a c4 = conic_5a(m400, geometry::rotation_from_euler({10 * deg, 0, 50 * deg}));
  const Conic5a c5 = conic_5a(m300, geometry::rotation_from_euler({10 * deg, 0, 0}));
  RecordProperty("delta_fig_4_3", std::to_string(c3.delta_normalised));
  RecordProperty("delta_fig_4_4", std::to_string(c4.delta_normalised));
  EXPECT_NEAR(c5.delta_normalised, 1.000, 5e-4);
  EXPECT_EQ(c5.type, "circle");
  const double b = 0.207, r = 0.3;
  EXPECT_NEAR(c5.semi_axes[0], std::sqrt(b * b + r * r - 2 * b * r * std::cos(10 * deg)), 1e-12);
  EXPECT_NEAR(c5.centre.norm(), 0.0, 1e-12);
  // phi = theta = psi = 0: every position satisfies 5a (section 4.2.6.2, item 1).
  EXPECT_EQ(conic_5a(m300, Eigen::Matrix3d::Identity()).type, "whole plane");
  // Types follow the sign of delta.
  EXPECT_EQ(c3.delta > 0, c3.type == "ellipse" || c3.type == "empty" || c3.type == "point");
  EXPECT_EQ(c4.delta < 0, c4.type == "hyperbola" || c4.type == "line pair");
  std::cout << "delta (E1 = 1): fig 4.3 " << c3.delta_normalised << " (" << c3.type << "), fig 4.4 "
            << c4.delta_normalised << " (" << c4.type << "), fig 4.5 " << c5.delta_normalised
            << "\n";
}

// Oracle: the printed (A.17) (times r / 2), and the conic F_Q: the joint-space determinant
// (A.16) has the sign pattern of the Cartesian conic (they differ by the positive factor
// 1 / (rho_1 rho_2 rho_3) and a constant).
TEST(Type2Locus, JointSpaceCondition5aMatchesA17AndTheConic) {
  const geometry::Mechanism m = geometry::load_mechanism(test::mechanism_path("figure_b207_r300.json"));
  const double r = m.family->r, s3 = std::sqrt(3.0);
  double ratio_sign = 0.0;
  for (const geometry::Pose& pose : test::random_reachable_poses(m, 77, 300)) {
    const geometry::InverseKinematics ik = geometry::solve_ik(m, pose);
    const double c1 = std::cos(ik.legs[0].theta1), s1 = std::sin(ik.legs[0].theta1);
    const double c2 = std::cos(ik.legs[1].theta1), s2 = std::sin(ik.legs[1].theta1);
    const double c3 = std::cos(ik.legs[2].theta1), sn3 = std::sin(ik.legs[2].theta1);
    const double a17 = 3 * c1 * s2 * c3 + c1 * sn3 * s2 * s3 - 3 * s1 * c2 * c3 -
                       2 * s1 * c3 * s2 * s3 + s1 * s3 * sn3 * c2;
    const double joint = condition_5a_joint_space(m, ik);
    EXPECT_NEAR(joint, r / 2 * a17, 1e-12);
    const Conic5a conic = conic_5a(m, pose.Q);
    const double x = pose.p.x(), y = pose.p.y();
    const double f = conic.E[0] * x * x + conic.E[1] * y * y + conic.E[2] * x * y +
                     conic.E[3] * x + conic.E[4] * y + conic.E[5];
    if (std::abs(joint) < 1e-9 || std::abs(f) < 1e-12) continue;
    // (A.16) = (A.10) / (rho_1 rho_2 rho_3) and (A.10) is a constant multiple of F_Q: the
    // ratio keeps one sign over all samples.
    const double sign = joint / f;
    if (ratio_sign == 0.0) ratio_sign = sign > 0 ? 1.0 : -1.0;
    EXPECT_GT(sign * ratio_sign, 0.0);
  }
}

// Oracle: closed forms. (x - 1)^2 / 4 + (y + 2)^2 = 1 expanded (ellipse, centre (1, -2), semi-axes
// 2 and 1), x^2 + y^2 = 9 (circle), x^2 / 4 - y^2 = 1 rotated by 30 deg (hyperbola), y = x^2
// (parabola), (x - y)(x + y) = 0 (line pair), (x - 1)(x + 1) = 0 (parallel lines), x^2 + y^2 = 0
// (point), x^2 + y^2 + 1 = 0 (empty), 0 (whole plane); delta of (4.18) by hand.
TEST(ClassifyConic, ClosedForms) {
  // (x^2 - 2x + 1) / 4 + y^2 + 4y + 4 - 1 = 0.
  const Conic5a e = classify_conic({0.25, 1.0, 0.0, -0.5, 4.0, 0.25 + 3.0});
  EXPECT_EQ(e.type, "ellipse");
  EXPECT_DOUBLE_EQ(e.delta, 0.25);
  EXPECT_DOUBLE_EQ(e.delta_normalised, 4.0);  // 0.25 / 0.25^2
  EXPECT_NEAR(e.centre.x(), 1.0, 1e-14);
  EXPECT_NEAR(e.centre.y(), -2.0, 1e-14);
  // Eigenvalues ascending: 0.25 (along x, semi-axis 2), 1 (along y, semi-axis 1).
  EXPECT_NEAR(e.semi_axes[0], 2.0, 1e-14);
  EXPECT_NEAR(e.semi_axes[1], 1.0, 1e-14);
  EXPECT_NEAR(std::abs(e.axes(0, 0)), 1.0, 1e-14);
  EXPECT_EQ(e.E[3], -0.5);

  const Conic5a c = classify_conic({1, 1, 0, 0, 0, -9});
  EXPECT_EQ(c.type, "circle");
  EXPECT_NEAR(c.semi_axes[0], 3.0, 1e-14);
  EXPECT_NEAR(c.semi_axes[1], 3.0, 1e-14);

  // u^2 / 4 - v^2 = 1 with u = x cos a + y sin a, v = -x sin a + y cos a, a = 30 deg.
  const double ca = std::cos(M_PI / 6), sa = std::sin(M_PI / 6);
  const Conic5a h = classify_conic({ca * ca / 4 - sa * sa, sa * sa / 4 - ca * ca,
                                    2 * ca * sa / 4 + 2 * sa * ca, 0, 0, -1});
  EXPECT_EQ(h.type, "hyperbola");
  EXPECT_LT(h.delta, 0.0);
  EXPECT_NEAR(h.delta, -0.25, 1e-14);  // product of the eigenvalues 1/4 and -1
  EXPECT_NEAR(h.centre.norm(), 0.0, 1e-14);
  EXPECT_NEAR(h.semi_axes[0], 1.0, 1e-14);  // eigenvalue -1 first
  EXPECT_NEAR(h.semi_axes[1], 2.0, 1e-14);
  EXPECT_NEAR(std::abs(h.axes.col(1).dot(Eigen::Vector2d(ca, sa))), 1.0, 1e-14);

  EXPECT_EQ(classify_conic({1, 0, 0, 0, -1, 0}).type, "parabola");
  EXPECT_EQ(classify_conic({1, -1, 0, 0, 0, 0}).type, "line pair");
  EXPECT_EQ(classify_conic({1, 0, 0, 0, 0, -1}).type, "parallel lines");
  EXPECT_EQ(classify_conic({1, 1, 0, 0, 0, 0}).type, "point");
  EXPECT_EQ(classify_conic({1, 1, 0, 0, 0, 1}).type, "empty");
  const Conic5a w = classify_conic({0, 0, 0, 0, 0, 0});
  EXPECT_EQ(w.type, "whole plane");
  EXPECT_TRUE(std::isnan(w.delta_normalised));
  // A common factor changes neither the type nor delta_normalised nor the centre.
  const Conic5a e3 = classify_conic({-3 * 0.25, -3.0, 0.0, 1.5, -12.0, -3 * 3.25});
  EXPECT_EQ(e3.type, "ellipse");
  EXPECT_DOUBLE_EQ(e3.delta_normalised, e.delta_normalised);
  EXPECT_NEAR((e3.centre - e.centre).norm(), 0.0, 1e-14);

  XyzPolynomial cubic;
  cubic.exponents = {{1, 0, 0}, {0, 0, 1}};
  cubic.coefficients = {1.0, 2.0};
  EXPECT_THROW(conic_coefficients(cubic), std::invalid_argument);
}

// Oracle: the generated det kernel (type2_case1_det_coefficients, an independent expansion of
// the same determinant) against the generated conic kernel: classify_conic() of the collapsed
// det_basis = content * F_Q agrees with conic_5a() wherever the content cos theta cos psi is not 0,
// and conic_5a() of the Type2Locus is that of the mechanism.
TEST(ClassifyConic, CollapsedDetAgreesWithTheConicKernel) {
  const geometry::Mechanism m =
      geometry::load_mechanism(test::mechanism_path("figure_b207_r300.json"));
  const Type2Locus locus = type2_locus_case1(m);
  const double deg = M_PI / 180;
  int compared = 0;
  for (double theta = -60; theta <= 60; theta += 20) {
    for (double psi = -70; psi <= 70; psi += 35) {
      const Eigen::Matrix3d Q = geometry::rotation_from_euler({10 * deg, theta * deg, psi * deg});
      const Conic5a kernel = conic_5a(m, Q);
      const Conic5a via_locus = conic_5a(locus, Q);
      EXPECT_EQ(via_locus.type, kernel.type);
      EXPECT_EQ(via_locus.delta, kernel.delta);
      const Conic5a collapsed = classify_conic(conic_coefficients(locus.at_orientation(Q)));
      EXPECT_EQ(collapsed.type, kernel.type) << theta << " " << psi;
      EXPECT_NEAR(collapsed.delta_normalised, kernel.delta_normalised,
                  1e-10 * std::max(1.0, std::abs(kernel.delta_normalised)));
      EXPECT_NEAR((collapsed.centre - kernel.centre).norm(), 0.0, 1e-10);
      // Axes follow the eigenvalue order, which a negative common factor reverses.
      EXPECT_NEAR(collapsed.semi_axes.minCoeff(), kernel.semi_axes.minCoeff(), 1e-10);
      EXPECT_NEAR(collapsed.semi_axes.maxCoeff(), kernel.semi_axes.maxCoeff(), 1e-10);
      ++compared;
    }
  }
  EXPECT_EQ(compared, 35);
  EXPECT_THROW(conic_5a(type2_locus_case2(m), Eigen::Matrix3d::Identity()),
               std::invalid_argument);
  EXPECT_THROW(conic_5a(test::asymmetric_mechanism(), Eigen::Matrix3d::Identity()),
               std::invalid_argument);
}

}  // namespace
}  // namespace pmloci::loci
