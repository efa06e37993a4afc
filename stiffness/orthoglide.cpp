#include "stiffness/orthoglide.hpp"

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Dense>

#include "geometry/check.hpp"

namespace pmloci::stiffness {

namespace {

Eigen::Matrix3d base_rotation(OrthoglideLeg leg) {
  Eigen::Matrix3d R;
  switch (leg) {
    case OrthoglideLeg::x:
      R.setIdentity();
      break;
    case OrthoglideLeg::y:  // eq. (15): local x -> world y
      R << 0, 0, 1, 1, 0, 0, 0, 1, 0;
      break;
    case OrthoglideLeg::z:  // eq. (16): local x -> world z
      R << 0, 1, 0, 0, 0, 1, 1, 0, 0;
      break;
  }
  return R;
}

void check_parameters(const OrthoglideParameters& p) {
  PMLOCI_CHECK_ARG(p.L > 0.0 && p.r >= 0.0 && p.d > 0.0,
                   "expected L > 0, r >= 0, d > 0 [m], got " << p.L << ", " << p.r << ", " << p.d);
  PMLOCI_CHECK_ARG(p.actuator_compliance >= 0.0, "actuator compliance must be >= 0 [m/N]");
}

}  // namespace

Transform orthoglide_base(const OrthoglideParameters& p, OrthoglideLeg leg) {
  Transform T = Transform::Identity();
  const Eigen::Matrix3d R = base_rotation(leg);
  T.topLeftCorner<3, 3>() = R;
  T.topRightCorner<3, 1>() = R.col(0) * (-p.L - p.r);
  return T;
}

Transform orthoglide_tool(const OrthoglideParameters& p, OrthoglideLeg leg) {
  Transform T = Transform::Identity();
  T.topLeftCorner<3, 3>() = base_rotation(leg).transpose();
  T(0, 3) = p.r;
  return T;
}

OrthoglideLegPosture orthoglide_leg_posture(const OrthoglideParameters& p, OrthoglideLeg leg,
                                            const Eigen::Vector3d& position) {
  check_parameters(p);
  const Eigen::Vector3d local = base_rotation(leg).transpose() * position;
  // local = (-L + q0 + L c1 c2, L s1 c2, -L s2) (eqs. (15)-(19) with q3 = -q2, q4 = -q1).
  const double s2 = -local.z() / p.L;
  PMLOCI_CHECK_ARG(std::abs(s2) < 1.0, "position out of reach of leg " << static_cast<int>(leg));
  const double c2 = std::sqrt(1.0 - s2 * s2);
  const double s1 = local.y() / (p.L * c2);
  PMLOCI_CHECK_ARG(std::abs(s1) < 1.0, "position out of reach of leg " << static_cast<int>(leg));
  const double c1 = std::sqrt(1.0 - s1 * s1);
  OrthoglideLegPosture out;
  out.q1 = std::atan2(s1, c1);
  out.q2 = std::atan2(s2, c2);
  out.q0 = local.x() + p.L - p.L * c1 * c2;
  return out;
}

Chain orthoglide_puu_leg(const OrthoglideParameters& p, OrthoglideLeg leg,
                         const Eigen::Vector3d& position) {
  const OrthoglideLegPosture k = orthoglide_leg_posture(p, leg, position);
  Chain c;
  c.add_constant(orthoglide_base(p, leg));
  c.add_actuated(Motion::tx, k.q0, p.actuator_compliance);  // V_a (17)
  c.add_spring6(p.foot_compliance);                          // T_foot = I, V_s(theta_1..6)
  c.add_universal(Motion::rz, k.q1, Motion::ry, k.q2);       // V_u1 (19)
  c.add_fixed(Motion::tx, p.L);                              // T_leg (17)
  c.add_spring6(p.puu_leg_compliance);                       // V_s(theta_7..12)
  c.add_universal(Motion::ry, -k.q2, Motion::rz, -k.q1);     // V_u2 (19)
  c.add_constant(orthoglide_tool(p, leg));
  return c;
}

Matrix6 parallelogram_stiffness_analytic(const Matrix6& bar, double d, double q) {
  const int kept[4] = {0, 1, 3, 5}, freed[2] = {2, 4};
  for (int a : kept) {
    for (int b : freed) {
      PMLOCI_CHECK_ARG(bar(a, b) == 0.0 && bar(b, a) == 0.0,
                       "the bar compliance must not couple (x, y, phi_x, phi_z) with (z, phi_y)");
    }
  }
  Eigen::Matrix4d sub;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) sub(i, j) = bar(kept[i], kept[j]);
  }
  const Eigen::Matrix4d Kb = sub.inverse();
  const double K11 = Kb(0, 0), K22 = Kb(1, 1), K26 = Kb(1, 3), K44 = Kb(2, 2), K66 = Kb(3, 3);
  const double C = std::cos(q), S = std::sin(q), d2 = d * d;
  Matrix6 K = Matrix6::Zero();  // section 4.2, K_Plg
  K(0, 0) = K11;
  K(1, 1) = K22;
  K(1, 5) = K(5, 1) = K26;
  K(3, 3) = K44 + d2 * C * C * K22 / 4.0;
  K(3, 5) = K(5, 3) = d2 * std::sin(2.0 * q) * K22 / 8.0;
  K(4, 4) = d2 * C * C * K11 / 4.0;
  K(5, 5) = K66 + d2 * S * S * K22 / 4.0;
  return 2.0 * K;
}

Chain parallelogram_bar_chain(const Matrix6& bar, double L, double d, double q, bool upper) {
  const double h = upper ? -d / 2.0 : d / 2.0;
  Chain c;
  c.add_fixed(Motion::tz, h);
  c.add_passive(Motion::ry, q, "dq1");
  c.add_fixed(Motion::tx, L);
  c.add_spring6(bar);
  c.add_passive(Motion::ry, -q, "dq2");
  c.add_fixed(Motion::tz, -h);
  return c;
}

Matrix6 parallelogram_stiffness_two_bar(const Matrix6& bar, double L, double d, double q) {
  const Matrix6 K = leg_stiffness(parallelogram_bar_chain(bar, L, d, q, true)).K +
                    leg_stiffness(parallelogram_bar_chain(bar, L, d, q, false)).K;
  return rotate_to_local(K, elementary_transform(Motion::ry, q).topLeftCorner<3, 3>());
}

Chain orthoglide_prpar_leg(const OrthoglideParameters& p, OrthoglideLeg leg,
                           const Eigen::Vector3d& position, ParallelogramModel model) {
  const OrthoglideLegPosture k = orthoglide_leg_posture(p, leg, position);
  const Matrix6 K_plg = model == ParallelogramModel::analytic
                            ? parallelogram_stiffness_analytic(p.bar_compliance, p.d, k.q2)
                            : parallelogram_stiffness_two_bar(p.bar_compliance, p.L, p.d, k.q2);
  Chain c;
  c.add_constant(orthoglide_base(p, leg));
  c.add_actuated(Motion::tx, k.q0, p.actuator_compliance);
  c.add_spring6(p.foot_compliance);
  c.add_passive(Motion::rz, k.q1, "q1");
  const Chain::Coordinate q2 = c.add_passive(Motion::ry, k.q2, "q2");  // (20)
  c.add_fixed(Motion::tx, p.L);
  c.add_spring6(compliance_pseudo_inverse(K_plg));  // bar frame (ERRATA)
  c.add_joint(Motion::ry, -k.q2, q2, -1.0);  // R_y(-q2): q3 = -q2 eliminated
  c.add_passive(Motion::rz, -k.q1, "q4");
  c.add_constant(orthoglide_tool(p, leg));
  return c;
}

std::vector<Chain> orthoglide_puu(const OrthoglideParameters& p, const Eigen::Vector3d& position) {
  return {orthoglide_puu_leg(p, OrthoglideLeg::x, position),
          orthoglide_puu_leg(p, OrthoglideLeg::y, position),
          orthoglide_puu_leg(p, OrthoglideLeg::z, position)};
}

std::vector<Chain> orthoglide_prpar(const OrthoglideParameters& p, const Eigen::Vector3d& position,
                                    ParallelogramModel model) {
  return {orthoglide_prpar_leg(p, OrthoglideLeg::x, position, model),
          orthoglide_prpar_leg(p, OrthoglideLeg::y, position, model),
          orthoglide_prpar_leg(p, OrthoglideLeg::z, position, model)};
}

CompliancePair compliance_pair(const Matrix6& K) {
  CompliancePair out;
  Eigen::SelfAdjointEigenSolver<Matrix6> eig(K);
  if (eig.eigenvalues()[0] <= 1e-12 * eig.eigenvalues()[5]) {
    out.translational = out.rotational = std::nan("");
    return out;
  }
  const Matrix6 C = K.inverse();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> et(C.topLeftCorner<3, 3>()),
      er(C.bottomRightCorner<3, 3>());
  out.translational = et.eigenvalues()[2];
  out.rotational = er.eigenvalues()[2];
  return out;
}

}  // namespace pmloci::stiffness
