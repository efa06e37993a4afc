// Jacobians by virtual work (thesis, section 2.2), A/B decompositions (sections 4.2.1, 4.3.1),
// passive-joint Jacobians, Plücker lines, dexterity and the polynomial line basis.
#include "geometry/jacobians.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include "geometry/actuated_line_basis.hpp"
#include "geometry/orientation.hpp"
#include "tests/geometry/test_mechanisms.hpp"

namespace pmloci::geometry {
namespace {

using test::asymmetric_mechanism;
using test::random_reachable_poses;

/// Pose moved by the twist eps * e_k: translation for k < 3, rotation exp(eps e_{k-3}) Q in the
/// fixed frame for k >= 3 (the omega of eq. (2.15)).
Pose moved(const Pose& pose, int k, double eps) {
  Pose out = pose;
  if (k < 3) {
    out.p[k] += eps;
  } else {
    out.Q = rotation_exp(eps * Eigen::Vector3d::Unit(k - 3)) * pose.Q;
  }
  return out;
}

/// Central finite differences of the actuated joint values: the independent oracle of J.
JacobianMatrix finite_difference_jacobian(const Mechanism& m, const Pose& pose, double eps) {
  const auto n = static_cast<Eigen::Index>(m.actuated_count());
  JacobianMatrix J(n, 6);
  for (int k = 0; k < 6; ++k) {
    const InverseKinematics plus = solve_ik(m, moved(pose, k, eps));
    const InverseKinematics minus = solve_ik(m, moved(pose, k, -eps));
    EXPECT_TRUE(plus.reachable && minus.reachable);
    for (Eigen::Index r = 0; r < n; ++r) {
      J(r, k) = wrap_angle(plus.actuated[r] - minus.actuated[r]) / (2 * eps);
    }
  }
  return J;
}

/// Every actuation of one leg by two of the four joints (section 2.2 allows any).
std::vector<std::vector<Joint>> all_joint_pairs() {
  const Joint j[4] = {Joint::theta1, Joint::theta2, Joint::theta3, Joint::delta_theta3};
  std::vector<std::vector<Joint>> pairs;
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b)
      if (a != b) pairs.push_back({j[a], j[b]});
  return pairs;
}

std::string names(const std::vector<Joint>& joints) {
  std::string s;
  for (Joint j : joints) s += to_string(j) + " ";
  return s;
}

// Oracle: central finite differences of the IK, for every ordered pair of actuated joints, on
// the prototype and on the non-symmetric mechanism; relative error <= 1e-6.
TEST(Jacobians, EqualFiniteDifferencesOfTheIkForEveryActuation) {
  for (const auto& pair : all_joint_pairs()) {
    for (int which = 0; which < 2; ++which) {
      Mechanism m = which == 0 ? load_mechanism(test::mechanism_path("prototype_table_3_1.json"))
                               : asymmetric_mechanism();
      set_actuation(m, pair);
      const unsigned seed = 777;
      SCOPED_TRACE(m.name + ", actuation " + names(pair) + ", seed " + std::to_string(seed));
      for (const Pose& pose : random_reachable_poses(m, seed, 40)) {
        const Jacobians jac = jacobians(m, solve_ik(m, pose));
        const JacobianMatrix fd = finite_difference_jacobian(m, pose, 1e-6);
        for (Eigen::Index r = 0; r < 6; ++r) {
          const double scale = jac.J.row(r).norm();
          EXPECT_LT((jac.J.row(r) - fd.row(r)).norm(), 1e-6 * scale) << "row " << r;
        }
      }
    }
  }
}

// Oracle: a leg actuated by a single joint each (6 legs, mixed joints) and a passive 4th leg.
TEST(Jacobians, MixedActuationAndPassiveLegs) {
  Mechanism m = asymmetric_mechanism();
  m.legs[0].actuated = {Joint::theta1, Joint::theta3};
  m.legs[1].actuated = {Joint::delta_theta3};
  m.legs[2].actuated = {Joint::theta2, Joint::delta_theta3};
  Leg extra = m.legs[1];
  extra.base += Eigen::Vector3d(-0.05, 0.04, 0.0);
  extra.platform += Eigen::Vector3d(-0.03, 0.02, 0.0);
  extra.actuated = {Joint::theta1};
  m.legs.push_back(extra);
  Leg passive = m.legs[2];
  passive.base = Eigen::Vector3d(0.0, -0.3, 0.0);
  passive.platform = Eigen::Vector3d(0.0, -0.2, 0.0);
  passive.actuated = {};
  m.legs.push_back(passive);
  ASSERT_EQ(m.actuated_count(), 6);
  const auto poses = random_reachable_poses(m, 99, 40);
  ASSERT_EQ(poses.size(), 40u);
  for (const Pose& pose : poses) {
    const Jacobians jac = jacobians(m, solve_ik(m, pose));
    const JacobianMatrix fd = finite_difference_jacobian(m, pose, 1e-6);
    EXPECT_LT((jac.J - fd).norm(), 1e-6 * jac.J.norm());
  }
}

// Oracle: the printed vectors (2.23)-(2.25), (2.31) assembled into rows (2.29) (v_i1 with the
// sign corrected in ERRATA), against J = -B^{-1} A built from (4.5)-(4.7) and (4.30)-(4.33).
TEST(Jacobians, MinusBInverseAEqualsTheVirtualWorkRows) {
  for (const auto& actuation : {std::vector<Joint>{Joint::theta2, Joint::theta3},
                                std::vector<Joint>{Joint::theta1, Joint::delta_theta3}}) {
    Mechanism m = asymmetric_mechanism(actuation);
    for (const Pose& pose : random_reachable_poses(m, 31, 100)) {
      const InverseKinematics ik = solve_ik(m, pose);
      const Jacobians jac = jacobians(m, ik);
      for (Eigen::Index r = 0; r < 6; ++r) {
        const ActuatedJoint aj = jac.rows[static_cast<std::size_t>(r)];
        const LegKinematics& k = ik.legs[static_cast<std::size_t>(aj.leg)];
        const Leg& leg = m.legs[static_cast<std::size_t>(aj.leg)];
        const double c1 = std::cos(k.theta1), s1 = std::sin(k.theta1);
        const double c2 = std::cos(k.theta2), s2 = std::sin(k.theta2);
        const double c3 = std::cos(k.theta3), s3 = std::sin(k.theta3);
        const double sd = std::sin(k.theta3 - k.theta2);
        Eigen::Vector3d v = Eigen::Vector3d::Zero();
        switch (aj.joint) {
          case Joint::theta1:  // (2.23), sign corrected
            v = -Eigen::Vector3d(c1, s1, 0) / (leg.l1 * c3 + leg.l5 * c2);
            break;
          case Joint::theta2:  // (2.24)
            v = Eigen::Vector3d(-s1 * c3, c1 * c3, s3) / (leg.l5 * sd);
            break;
          case Joint::theta3:  // (2.25)
            v = -Eigen::Vector3d(-s1 * c2, c1 * c2, s2) / (leg.l1 * sd);
            break;
          case Joint::delta_theta3:  // (2.31)
            v = -k.s / (leg.l1 * leg.l5 * sd);
            break;
        }
        Row6 row;
        row << v.transpose(), (pose.Q * leg.platform).cross(v).transpose();  // (2.29)
        EXPECT_LT((row - jac.J.row(r)).norm(), 1e-12 * row.norm());
      }
      const Eigen::Matrix<double, 6, 6> J = jac.J;
      EXPECT_NEAR(J.determinant(), jac.det_J, 1e-10 * std::abs(jac.det_J));
      // det(B1) < 0 always for case 1 (ERRATA on (3.19)): three factors -l5 sin, three l1 sin.
      if (actuation[0] == Joint::theta2) {
        EXPECT_LT(jac.det_B, 0.0);
      }
    }
  }
}

// Oracle: Plücker identities (4.11)-(4.12): each line satisfies the Klein quadric, passes
// through P_i5, and its moment about C is the corresponding row of A.
TEST(Jacobians, ActuatedLinesArePluckerLinesThroughTheSphericalJoints) {
  Mechanism m = asymmetric_mechanism();
  for (const auto& pair : all_joint_pairs()) {
    set_actuation(m, pair);
    for (const Pose& pose : random_reachable_poses(m, 5, 30)) {
      const InverseKinematics ik = solve_ik(m, pose);
      const Jacobians jac = jacobians(m, ik);
      for (std::size_t r = 0; r < 6; ++r) {
        const PluckerLine& line = jac.lines[r];
        const double scale = line.direction.norm() * line.moment.norm() + 1e-300;
        EXPECT_LT(std::abs(line.klein()), 1e-14 * scale);
        const Eigen::Vector3d& P5 = ik.legs[static_cast<std::size_t>(jac.rows[r].leg)].P5;
        EXPECT_LT((line.moment - P5.cross(line.direction)).norm(), 1e-15 + 1e-14 * scale);
        const PluckerLine about_c = line.about(pose.p);
        Eigen::Matrix<double, 1, 6> row;
        row << about_c.direction.transpose(), about_c.moment.transpose();
        EXPECT_LT((row - jac.A.row(static_cast<Eigen::Index>(r))).norm(), 1e-14);
      }
    }
  }
}

// Oracle: the finite differences of theta_i1 and theta_i3 (the passive joints of case 1 and
// case 2) give J_1p (4.22) and J_2p (4.48); the rows of J_1p blow up like 1/rho_i near the
// vertical line through p_i0 - Q b_i (4.24).
TEST(Jacobians, PassiveJointJacobians) {
  Mechanism m = asymmetric_mechanism();
  for (const Pose& pose : random_reachable_poses(m, 8, 30)) {
    const InverseKinematics ik = solve_ik(m, pose);
    for (Joint passive : {Joint::theta1, Joint::theta3}) {
      const JacobianMatrix jp = passive_jacobian(m, ik, passive);
      ASSERT_EQ(jp.rows(), 3);
      Mechanism probe = m;
      set_actuation(probe, {passive});
      // probe has 3 actuated joints: its "J" is the passive Jacobian by finite differences.
      for (int k = 0; k < 6; ++k) {
        const double eps = 1e-6;
        const InverseKinematics a = solve_ik(probe, moved(pose, k, eps));
        const InverseKinematics b = solve_ik(probe, moved(pose, k, -eps));
        for (Eigen::Index i = 0; i < 3; ++i) {
          const double fd = wrap_angle(a.actuated[i] - b.actuated[i]) / (2 * eps);
          EXPECT_NEAR(jp(i, k), fd, 1e-6 * jp.row(i).norm());
        }
      }
    }
  }
  const Eigen::Matrix3d Q = rotation_from_euler({0.3, 0.1, -0.2});
  const Leg& leg = m.legs[1];
  const Eigen::Vector3d axis_point = leg.base - Q * leg.platform + Eigen::Vector3d(0, 0, 0.3);
  double previous = 0.0;
  for (double d : {1e-2, 1e-3, 1e-4}) {
    const InverseKinematics ik = solve_ik(m, Pose{axis_point + Eigen::Vector3d(d, 0, 0), Q});
    if (!ik.reachable) continue;
    const double norm = passive_jacobian(m, ik, Joint::theta1).row(1).head<3>().norm();
    EXPECT_NEAR(norm * d, 1.0, 1e-9);  // |v_i1| = 1 / rho_i
    EXPECT_GT(norm, previous);
    previous = norm;
  }
}

// Oracle: thesis section 4.2.6.2 (case 1) and Ebert-Uphoff & Gosselin as quoted in 4.3.3.2
// (case 2): with the platform parallel to the base (theta = psi = 0) of the equilateral family,
// det(A) vanishes on the cylinder x^2 + y^2 = b^2 + r^2 - 2 b r cos(phi) and changes sign across
// it; for case 1 every position is singular when phi = 0.
TEST(Jacobians, ParallelPlatformCylinderOfBothCases) {
  for (const auto& actuation : {std::vector<Joint>{Joint::theta2, Joint::theta3},
                                std::vector<Joint>{Joint::theta1, Joint::delta_theta3}}) {
    Mechanism m = load_mechanism(test::mechanism_path("figure_b207_r300.json"));
    set_actuation(m, actuation);
    const double b = m.family->b, r = m.family->r;
    for (double phi_deg : {10.0, 20.0, 35.0}) {
      const double phi = phi_deg * M_PI / 180.0;
      const double R = std::sqrt(b * b + r * r - 2 * b * r * std::cos(phi));
      const Eigen::Matrix3d Q = rotation_from_euler({phi, 0.0, 0.0});
      int checked = 0;
      for (double angle = 0.1; angle < 2 * M_PI; angle += 0.7) {
        for (double z : {0.25, 0.35}) {
          const Eigen::Vector3d dir(std::cos(angle), std::sin(angle), 0.0);
          auto det_at = [&](double radius) {
            const InverseKinematics ik =
                solve_ik(m, Pose{radius * dir + Eigen::Vector3d(0, 0, z), Q});
            return ik.reachable ? jacobians(m, ik).det_A : std::nan("");
          };
          const double on = det_at(R), in = det_at(R * 0.95), out = det_at(R * 1.05);
          if (std::isnan(on) || std::isnan(in) || std::isnan(out)) continue;
          ++checked;
          EXPECT_LT(std::abs(on), 1e-9 * (std::abs(in) + std::abs(out)));
          EXPECT_LT(in * out, 0.0) << "phi " << phi_deg << " angle " << angle << " z " << z;
        }
      }
      EXPECT_GT(checked, 4);
    }
    if (actuation[0] == Joint::theta2) {
      for (const Pose& pose : random_reachable_poses(m, 3, 20)) {
        const Pose flat{pose.p, Eigen::Matrix3d::Identity()};
        const InverseKinematics ik = solve_ik(m, flat);
        if (!ik.reachable) continue;
        const Jacobians jac = jacobians(m, ik);
        const Eigen::Matrix<double, 6, 6> A = jac.A;
        const Eigen::JacobiSVD<Eigen::Matrix<double, 6, 6>> svd(A);
        EXPECT_LT(svd.singularValues()[5], 1e-12 * svd.singularValues()[0]);
      }
    }
  }
}

// Oracle: the dexterity index is the inverse condition number of the homogeneous Jacobian:
// in (0, 1], invariant under scaling J, 0 at a singular pose.
TEST(Jacobians, DexterityIndex) {
  Mechanism m = load_mechanism(test::mechanism_path("prototype_table_3_1.json"));
  for (const Pose& pose : random_reachable_poses(m, 12, 50)) {
    const Jacobians jac = jacobians(m, solve_ik(m, pose));
    const double d = dexterity(jac.J, m.characteristic_length);
    EXPECT_GE(d, 0.0);
    EXPECT_LE(d, 1.0);
    EXPECT_NEAR(dexterity(3.0 * jac.J, m.characteristic_length), d, 1e-12);
    JacobianMatrix jh = jac.J;
    jh.rightCols<3>() /= m.characteristic_length;
    const Eigen::JacobiSVD<JacobianMatrix> svd(jh);
    EXPECT_NEAR(d, svd.singularValues()[5] / svd.singularValues()[0], 1e-14);
  }
  // phi = theta = psi = 0 is singular everywhere for case 1 (section 4.2.6.2).
  const InverseKinematics ik = solve_ik(m, Pose{Eigen::Vector3d(0.0, 0.0, 0.3), Eigen::Matrix3d::Identity()});
  ASSERT_TRUE(ik.reachable);
  EXPECT_LT(dexterity(jacobians(m, ik).J, m.characteristic_length), 1e-12);
  EXPECT_THROW(dexterity(jacobians(m, ik).J, 0.0), std::invalid_argument);
}

// Oracle: the IK-based rows of A. Each leg's rows of A lie in the span of its polynomial basis
// lines, and det(A) = det(basis) * prod det(T_i), with det T_i = -sin(Dth_i3) / rho_i in case 1
// and 1 in case 2 (actuated_line_basis.hpp).
TEST(ActuatedLineBasis, SpansTheActuatedLinesAndFactorsDetA) {
  for (const auto& actuation : {std::vector<Joint>{Joint::theta2, Joint::theta3},
                                std::vector<Joint>{Joint::theta3, Joint::delta_theta3},
                                std::vector<Joint>{Joint::theta1, Joint::delta_theta3}}) {
    const Mechanism m = asymmetric_mechanism(actuation);
    for (const Pose& pose : random_reachable_poses(m, 17, 100)) {
      const InverseKinematics ik = solve_ik(m, pose);
      const Jacobians jac = jacobians(m, ik);
      const auto basis = actuated_line_basis(line_basis_legs<double>(m), pose.p, pose.Q);
      ASSERT_EQ(basis.size(), 6u);
      Eigen::Matrix<double, 6, 6> Bm;
      for (int r = 0; r < 6; ++r) Bm.row(r) = basis[static_cast<std::size_t>(r)].coordinates().transpose();
      double factor = 1.0;
      for (std::size_t i = 0; i < 3; ++i) {
        Eigen::Matrix<double, 4, 6> stack;
        stack << Bm.row(static_cast<Eigen::Index>(i)), Bm.row(static_cast<Eigen::Index>(i + 3)),
            jac.A.row(static_cast<Eigen::Index>(i)), jac.A.row(static_cast<Eigen::Index>(i + 3));
        const Eigen::JacobiSVD<Eigen::Matrix<double, 4, 6>> svd(stack);
        EXPECT_LT(svd.singularValues()[2], 1e-12 * svd.singularValues()[0]);  // rank 2
        // T_i from the least-squares fit of the A rows on the basis rows.
        Eigen::Matrix<double, 6, 2> base2;
        base2 << Bm.row(static_cast<Eigen::Index>(i)).transpose(),
            Bm.row(static_cast<Eigen::Index>(i + 3)).transpose();
        Eigen::Matrix<double, 6, 2> rows2;
        rows2 << jac.A.row(static_cast<Eigen::Index>(i)).transpose(),
            jac.A.row(static_cast<Eigen::Index>(i + 3)).transpose();
        const Eigen::Matrix2d T = base2.colPivHouseholderQr().solve(rows2).transpose();
        factor *= T.determinant();
        if (actuation[0] == Joint::theta2) {
          EXPECT_NEAR(T.determinant(), -ik.legs[i].sin_delta / ik.legs[i].rho,
                      1e-10 / ik.legs[i].rho);
        }
        if (actuation[0] == Joint::theta1) {
          EXPECT_NEAR(T.determinant(), 1.0, 1e-12);
        }
      }
      EXPECT_NEAR(jac.det_A, Bm.determinant() * factor, 1e-9 * std::abs(jac.det_A) + 1e-300);
    }
  }
  Mechanism bad = asymmetric_mechanism({Joint::theta1, Joint::theta2});
  const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
  EXPECT_THROW(actuated_line_basis(line_basis_legs<double>(bad), Eigen::Vector3d(0, 0, 0.3),
                                   identity),
               std::invalid_argument);
}

// Oracle: jacobian6 (the allocation-free path) equals jacobians().
TEST(Jacobians, FastPathMatches) {
  const Mechanism m = load_mechanism(test::mechanism_path("optimum_1_constant_orientation_table_3_2.json"));
  for (const Pose& pose : random_reachable_poses(m, 2, 50)) {
    Eigen::Matrix<double, 6, 6> J;
    double det = 0.0;
    ASSERT_TRUE(jacobian6(m, pose, J, det));
    const Jacobians jac = jacobians(m, solve_ik(m, pose));
    EXPECT_LT((J - jac.J).norm(), 1e-15 * jac.J.norm());
    EXPECT_NEAR(det, jac.det_J, 1e-12 * std::abs(det));
  }
  Eigen::Matrix<double, 6, 6> J;
  double det = 0.0;
  EXPECT_FALSE(jacobian6(m, Pose{Eigen::Vector3d(0, 0, 3.0), Eigen::Matrix3d::Identity()}, J, det));
}

}  // namespace
}  // namespace pmloci::geometry
