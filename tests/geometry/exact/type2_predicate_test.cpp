// Certified Type II predicate (thesis eq. (4.10), det A = 0) at double poses. Oracles: an exact
// determinant computed here independently (rational Gaussian elimination of the basis built
// from the exact values of the doubles), det(A) of the double model of jacobians.hpp with the
// leg factors of actuated_line_basis.hpp, and exact singular poses that are representable as
// doubles (theta = pi/2 with Q = Rx(pi/2), phi = 0 of the parallel family).
#include "geometry/exact/type2_predicate.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <vector>

#include "geometry/actuated_line_basis.hpp"
#include "geometry/exact/exact_line.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "geometry/jacobians.hpp"
#include "geometry/mechanism_io.hpp"
#include "geometry/orientation.hpp"
#include "tests/geometry/test_mechanisms.hpp"

namespace pmloci::geometry::exact {
namespace {

Mechanism prototype() { return load_mechanism(test::mechanism_path("prototype_table_3_1.json")); }

int sign(double x) { return (x > 0) - (x < 0); }

Eigen::Matrix<double, 6, 6> basis_matrix(const Mechanism& m, const Pose& pose) {
  const std::vector<PluckerLine> lines =
      actuated_line_basis<double>(line_basis_legs<double>(m), pose.p, pose.Q);
  Eigen::Matrix<double, 6, 6> b;
  for (int r = 0; r < 6; ++r)
    b.row(r) = lines[static_cast<std::size_t>(r)].coordinates().transpose();
  return b;
}

/// The plain double determinant of the basis matrix (Eigen's partial-pivoting LU).
int lu_sign(const Mechanism& m, const Pose& pose) {
  return sign(basis_matrix(m, pose).partialPivLu().determinant());
}

/// Independent exact oracle: the basis with CGAL::Gmpq from the exact doubles, determinant by
/// Gaussian elimination over the rationals.
int oracle_sign(const Mechanism& m, const Pose& pose) {
  const std::vector<ExactLine> lines = actuated_line_basis<Rational>(
      line_basis_legs<Rational>(m), to_exact(pose.p), to_exact(pose.Q));
  std::vector<std::vector<Rational>> a(6, std::vector<Rational>(6));
  for (std::size_t i = 0; i < 6; ++i) {
    for (int j = 0; j < 3; ++j) {
      a[i][static_cast<std::size_t>(j)] = lines[i].direction[j];
      a[i][static_cast<std::size_t>(j) + 3] = lines[i].moment[j];
    }
  }
  int s = 1;
  for (std::size_t c = 0; c < 6; ++c) {
    std::size_t p = c;
    while (p < 6 && a[p][c] == 0) ++p;
    if (p == 6) return 0;
    if (p != c) {
      std::swap(a[p], a[c]);
      s = -s;
    }
    if (a[c][c] < 0) s = -s;
    for (std::size_t i = c + 1; i < 6; ++i) {
      const Rational f = a[i][c] / a[c][c];
      for (std::size_t j = c; j < 6; ++j) a[i][j] -= f * a[c][j];
    }
  }
  return s;
}

TEST(Type2Predicate, FilterExactAndDoubleAgreeAwayFromTheLoci) {
  // 10^4 seeded random reachable poses of two mechanisms (margins from Type I and rho = 0).
  int poses = 0, by_filter = 0;
  for (const Mechanism& m : {prototype(), test::asymmetric_mechanism()}) {
    const Type2Predicate predicate(m);
    for (const Pose& pose : test::random_reachable_poses(m, 2024, 5000)) {
      const Type2Decision d = predicate.is_type2_singular(pose);
      ++poses;
      by_filter += d.decided_by == DecidedBy::filter;
      ASSERT_EQ(d.sign, lu_sign(m, pose)) << m.name << " pose " << poses;
      ASSERT_EQ(d.sign, predicate.exact_sign_det_basis(pose)) << m.name << " pose " << poses;
      ASSERT_FALSE(d.singular);
    }
  }
  EXPECT_EQ(poses, 10000);
  EXPECT_GE(by_filter, 9990);  // the filter decides at least 99.9 % of these poses
  // The exact stage itself against the independent oracle, on a subset.
  const Mechanism m = prototype();
  const Type2Predicate predicate(m);
  for (const Pose& pose : test::random_reachable_poses(m, 2025, 200)) {
    EXPECT_EQ(predicate.exact_sign_det_basis(pose), oracle_sign(m, pose));
  }
}

TEST(Type2Predicate, CertifiedSignIsExactWhereTheDoubleDeterminantIsWrong) {
  // Along 20 rays from the base centre at z = 0.3 m and a fixed orientation, bisect on the ray
  // parameter for a sign change of the double determinant (the 5a/5b locus crosses each ray),
  // then scan 400 consecutive doubles around it. Collect the poses where Eigen's LU determinant
  // of the same basis matrix has the wrong sign.
  const Mechanism m = prototype();
  const Type2Predicate predicate(m);
  int wrong = 0, exact_stage = 0, scanned = 0;
  for (int ray = 0; ray < 20; ++ray) {
    const double angle = 0.3 * ray;
    const Eigen::Matrix3d Q = rotation_from_euler(EulerAngles{0.17 + 0.01 * ray, 0.05, -0.03});
    const auto pose_at = [&](double t) {
      return Pose{Eigen::Vector3d(t * std::cos(angle), t * std::sin(angle), 0.3), Q};
    };
    double a = 0.0, b = 0.4;
    int sa = lu_sign(m, pose_at(a));
    ASSERT_NE(sa * lu_sign(m, pose_at(b)), 1) << "no sign change on ray " << ray;
    for (;;) {
      const double mid = 0.5 * (a + b);
      if (mid == a || mid == b) break;
      const int sm = lu_sign(m, pose_at(mid));
      if (sm == sa) {
        a = mid;
      } else {
        b = mid;
      }
    }
    EXPECT_LT(b - a, 1e-12);  // within 1e-12 m of the locus (here: adjacent doubles)
    double t = a;
    for (int k = 0; k < 200; ++k) t = std::nextafter(t, -1.0);
    for (int k = 0; k < 400; ++k, t = std::nextafter(t, 1.0)) {
      const Pose pose = pose_at(t);
      const int exact = oracle_sign(m, pose);
      const Type2Decision d = predicate.is_type2_singular(pose);
      ++scanned;
      ASSERT_EQ(d.sign, exact) << "ray " << ray << " t " << t;
      exact_stage += d.decided_by == DecidedBy::exact;
      if (lu_sign(m, pose) != exact) {
        ++wrong;
        EXPECT_EQ(d.decided_by, DecidedBy::exact);  // the filter cannot have decided there
      }
    }
  }
  EXPECT_GE(wrong, 5) << "poses where the double determinant has the wrong sign, of " << scanned;
  EXPECT_GT(exact_stage, 0);
}

TEST(Type2Predicate, SignOfDetAFollowsTheLegFactors) {
  // det A (jacobians.hpp) = det(basis) * prod det T_i: for case 1, -sin(Dth_i3) / rho_i per leg,
  // so sign(det A) = -sign(det basis); for case 2, det T_i = 1.
  struct Case {
    Mechanism m;
    int relation;  // sign(det A) / sign(det basis) away from Type I
  };
  std::vector<Case> cases{{prototype(), -1},
                          {test::asymmetric_mechanism(), -1},
                          {test::asymmetric_mechanism({Joint::theta3, Joint::theta2}), 1},
                          {test::asymmetric_mechanism({Joint::theta1, Joint::delta_theta3}), 1},
                          {test::asymmetric_mechanism({Joint::theta2, Joint::delta_theta3}), -1},
                          {test::asymmetric_mechanism({Joint::theta3, Joint::delta_theta3}), 1}};
  for (const Case& c : cases) {
    const Type2Predicate predicate(c.m);
    const std::vector<Pose> poses = test::random_reachable_poses(c.m, 77, 200);
    ASSERT_EQ(poses.size(), 200u);
    for (const Pose& pose : poses) {
      const InverseKinematics ik = solve_ik(c.m, pose);
      ASSERT_TRUE(ik.reachable);
      const Jacobians j = jacobians(c.m, ik);
      const std::optional<Type2Decision> d = predicate.sign_det_A(pose);
      ASSERT_TRUE(d);
      EXPECT_EQ(d->sign, sign(j.det_A)) << c.m.name;
      EXPECT_EQ(d->sign, c.relation * predicate.is_type2_singular(pose).sign) << c.m.name;
      // The magnitude relation for case 1: det A = det(basis) prod(-sin Dth_i3 / rho_i).
      if (c.relation == -1 && c.m.legs[0].actuated[1] == Joint::theta3) {
        double factor = 1.0;
        for (const LegKinematics& k : ik.legs) factor *= -k.sin_delta / k.rho;
        const double det_basis = basis_matrix(c.m, pose).determinant();
        EXPECT_NEAR(j.det_A, det_basis * factor, 1e-9 * std::abs(j.det_A));
      }
    }
  }
}

TEST(Type2Predicate, SignOfDetJIsTheDoubleDetJAwayFromTheLoci) {
  // Oracle: det J of jacobians.hpp (J = -B^{-1} A, eq. (2.29)) at 200 random reachable poses of
  // six actuations (seed 78), far from its zero set, against sign_det_A() times the signs of the
  // b_j (theta2: -l5 sin Dth3 < 0); the leg orders {theta3, theta2} and {delta_theta3, theta3}
  // flip the relation to det(basis).
  for (const std::vector<Joint>& actuation :
       std::vector<std::vector<Joint>>{{Joint::theta2, Joint::theta3}, {Joint::theta3, Joint::theta2},
                                       {Joint::theta1, Joint::delta_theta3}, {Joint::delta_theta3, Joint::theta1},
                                       {Joint::theta2, Joint::delta_theta3}, {Joint::delta_theta3, Joint::theta3}}) {
    const Mechanism m = test::asymmetric_mechanism(actuation);
    const Type2Predicate predicate(m);
    for (const Pose& pose : test::random_reachable_poses(m, 78, 200)) {
      const Jacobians j = jacobians(m, solve_ik(m, pose));
      const std::optional<Type2Decision> d = predicate.sign_det_J(pose);
      ASSERT_TRUE(d);
      EXPECT_EQ(d->sign, sign(j.det_J)) << to_string(actuation[0]) << "," << to_string(actuation[1]) << " seed 78";
    }
  }
  // Undefined at the Type I boundary (stretched leg) and where a leg cannot close.
  const Mechanism m = prototype();
  const Pose far{Eigen::Vector3d(0, 0, 5.0), Eigen::Matrix3d::Identity()};
  EXPECT_FALSE(Type2Predicate(m).sign_det_J(far));
}

TEST(Type2Predicate, TypeIBoundaryZeroesDetAButNotTheBasis) {
  // Leg 1 stretched (M_1 = l1 + l5 = 75/64 m, exactly: s_1 = (45, 0, 60) / 64): det A = 0,
  // decided exactly; det(basis) does not vanish.
  const double u = 1.0 / 64.0;
  Mechanism m;
  const double legs[3][6] = {
      {-60, 0, -15, 0, 60, 25}, {0, -60, 0, -28, 20, 25}, {40, 48, 7, 4, 20, 25}};
  const double l5[3] = {50, 13, 40};
  for (int i = 0; i < 3; ++i) {
    Leg leg;
    leg.base = u * Eigen::Vector3d(legs[i][0], legs[i][1], 0);
    leg.platform = u * Eigen::Vector3d(legs[i][2], legs[i][3], legs[i][4]);
    leg.l1 = u * legs[i][5];
    leg.l2 = leg.l1;
    leg.l5 = u * l5[i];
    leg.actuated = {Joint::theta2, Joint::theta3};
    m.legs.push_back(leg);
  }
  const Pose pose;  // p = 0, Q = I: P_i5 = b_i
  const std::optional<Type2Decision> a = sign_det_A(m, pose);
  ASSERT_TRUE(a);
  EXPECT_TRUE(a->singular);
  EXPECT_EQ(a->sign, 0);
  EXPECT_EQ(a->decided_by, DecidedBy::exact);
  const Type2Decision b = is_type2_singular(m, pose);
  EXPECT_FALSE(b.singular);
  EXPECT_NE(b.sign, 0);
}

TEST(Type2Predicate, ExactlySingularDoublePosesAreDecidedExactly) {
  // theta = pi/2 with Q = Rx(pi/2) exactly (entries 0, +-1): 3b-1 for Table 3.1 (b_2 - b_1
  // along y_p becomes vertical), eq. (4.14).
  const Mechanism m = prototype();
  Pose pose;
  pose.p = Eigen::Vector3d(-0.03125, 0.015625, 0.25);
  pose.Q << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  const Type2Decision d = is_type2_singular(m, pose);
  EXPECT_TRUE(d.singular);
  EXPECT_EQ(d.decided_by, DecidedBy::exact);
  EXPECT_EQ(oracle_sign(m, pose), 0);
  // The double nearest to pi/2 is not pi/2: those lines are not exactly dependent.
  const Pose rounded = Pose::from_euler(pose.p, EulerAngles{0.0, M_PI / 2, 0.0});
  EXPECT_NE(rounded.Q, pose.Q);
  const Type2Decision r = is_type2_singular(m, rounded);
  EXPECT_FALSE(r.singular);
  EXPECT_EQ(r.sign, oracle_sign(m, rounded));
}

TEST(Type2Predicate, UnreachablePosesHaveNoDetA) {
  const Mechanism m = prototype();
  const Pose far = Pose::from_euler(Eigen::Vector3d(0, 0, 2.0), EulerAngles{});
  EXPECT_FALSE(sign_det_A(m, far));
  EXPECT_EQ(is_type2_singular(m, far).sign, oracle_sign(m, far));  // det(basis) still defined
}

TEST(Type2Predicate, RejectsMechanismsWithoutSixPolynomialLines) {
  Mechanism m = prototype();
  set_actuation(m, {Joint::theta1, Joint::theta2});
  EXPECT_THROW(Type2Predicate{m}, std::invalid_argument);
  Mechanism five = prototype();
  five.legs[2].actuated = {Joint::theta2};
  EXPECT_THROW(Type2Predicate{five}, std::invalid_argument);
  EXPECT_EQ(to_string(DecidedBy::filter), "filter");
  EXPECT_EQ(to_string(DecidedBy::exact), "exact");
}

}  // namespace
}  // namespace pmloci::geometry::exact
