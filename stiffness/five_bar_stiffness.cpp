#include "stiffness/five_bar_stiffness.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <thread>

#include <Eigen/Dense>

#include "geometry/check.hpp"

namespace pmloci::stiffness {

namespace g = pmloci::geometry;

FiveBarStiffnessModel default_five_bar_model(const g::Mechanism& m) {
  PMLOCI_CHECK_ARG(m.link_diameter > 0.0,
                   "the mechanism's link_diameter must be > 0 [m], got " << m.link_diameter);
  FiveBarStiffnessModel model;
  model.actuator_stiffness = 2e4;
  model.link1 = model.link5 = tube_section(210e9, 81e9, m.link_diameter, 0.0);
  return model;
}

namespace {

/// Row of a planar joint on the chain's coordinates (theta_i3, Delta) (file comment).
Eigen::RowVector2d planar_row(g::Joint j) {
  switch (j) {
    case g::Joint::theta2:
      return {1.0, 1.0};
    case g::Joint::theta3:
      return {1.0, 0.0};
    default:  // delta_theta3
      return {0.0, -1.0};
  }
}

}  // namespace

Chain five_bar_leg_chain(const g::Leg& leg, const g::LegKinematics& k, const g::Pose& pose,
                         const FiveBarStiffnessModel& model) {
  Chain c;
  five_bar_leg_chain(leg, k, pose, model, c);
  return c;
}

void five_bar_leg_chain(const g::Leg& leg, const g::LegKinematics& k, const g::Pose& pose,
                        const FiveBarStiffnessModel& model, Chain& c) {
  c.clear();
  PMLOCI_CHECK_ARG(k.status == g::LegStatus::ok,
                   "the leg's inverse kinematics failed (" << g::to_string(k.status) << ")");
  const double c_act = actuator_compliance(model.actuator_stiffness);
  bool theta1_actuated = false;
  std::array<g::Joint, 2> planar_joints{};
  std::size_t planar_count = 0;
  for (g::Joint j : leg.actuated) {
    if (j == g::Joint::theta1) {
      theta1_actuated = true;
    } else {
      PMLOCI_CHECK_ARG(planar_count < 2, "a leg has at most 2 actuated joints");
      planar_joints[planar_count++] = j;
    }
  }
  // Planar coordinates x = (d theta_i3, d Delta) = sum_k coefficient_k * coordinate_k.
  struct Term {
    Chain::Coordinate coordinate;
    Eigen::Vector2d coefficients;
  };
  std::array<Term, 2> terms;
  std::size_t term_count = 0;
  Transform base = Transform::Identity();
  base.topRightCorner<3, 1>() = k.P0;
  c.add_constant(base);
  if (theta1_actuated) {
    c.add_actuated(Motion::rz, k.theta1, c_act);
  } else {
    c.add_passive(Motion::rz, k.theta1, "theta1");
  }
  // Spring coordinates a = A x of the planar actuators: x = A^{-1} a (or A^+ a + null * p).
  Eigen::Matrix<double, Eigen::Dynamic, 2, 0, 2, 2> A(static_cast<Eigen::Index>(planar_count), 2);
  for (std::size_t r = 0; r < planar_count; ++r) A.row(static_cast<Eigen::Index>(r)) = planar_row(planar_joints[r]);
  Eigen::Matrix2d basis = Eigen::Matrix2d::Identity();  // columns: x per unit coordinate
  int passive_planar = 2;
  if (planar_count == 2) {
    basis = A.inverse();
    passive_planar = 0;
  } else if (planar_count == 1) {
    const Eigen::Vector2d a = A.row(0).transpose();
    basis.col(0) = a / a.squaredNorm();
    basis.col(1) = Eigen::Vector2d(-a.y(), a.x()) / a.norm();
    passive_planar = 1;
  }
  const int springs_planar = static_cast<int>(planar_count);
  for (int s = 0; s < springs_planar; ++s) {
    terms[term_count++] = {c.add_spring_coordinate(c_act), basis.col(s)};
  }
  for (int p = 0; p < passive_planar; ++p) {
    terms[term_count++] = {c.add_passive_coordinate(p == 0 && springs_planar == 0 ? "theta3" : "delta"),
                           basis.col(springs_planar + p)};
  }
  auto planar_joint = [&](int which, double nominal) {
    c.add_fixed(Motion::rx, nominal);
    for (std::size_t t_index = 0; t_index < term_count; ++t_index) {
      const Term& t = terms[t_index];
      if (t.coefficients[which] != 0.0) c.add_joint(Motion::rx, 0.0, t.coordinate, t.coefficients[which]);
    }
  };
  planar_joint(0, k.theta3);
  c.add_fixed(Motion::rz, M_PI / 2);
  c.add_fixed(Motion::tx, leg.l1);
  c.add_spring6(beam_compliance(model.link1, leg.l1));
  c.add_fixed(Motion::rz, -M_PI / 2);
  planar_joint(1, k.theta2 - k.theta3);
  c.add_fixed(Motion::rz, M_PI / 2);
  c.add_fixed(Motion::tx, leg.l5);
  c.add_spring6(beam_compliance(model.link5, leg.l5));
  // Spherical joint at P_i5: align with the platform frame, then three orthogonal revolutes.
  const Eigen::Matrix3d R_link = elementary_transform(Motion::rz, k.theta1).topLeftCorner<3, 3>() *
                                 elementary_transform(Motion::rx, k.theta2).topLeftCorner<3, 3>() *
                                 elementary_transform(Motion::rz, M_PI / 2).topLeftCorner<3, 3>();
  Transform align = Transform::Identity();
  align.topLeftCorner<3, 3>() = R_link.transpose() * pose.Q;
  c.add_constant(align);
  c.add_passive(Motion::rx, 0.0, "sphere_x");
  c.add_passive(Motion::ry, 0.0, "sphere_y");
  c.add_passive(Motion::rz, 0.0, "sphere_z");
  c.add_fixed(Motion::tx, -leg.platform.x());
  c.add_fixed(Motion::ty, -leg.platform.y());
  c.add_fixed(Motion::tz, -leg.platform.z());
}

bool five_bar_stiffness_by_chains(const g::Mechanism& m, const FiveBarStiffnessModel& model,
                                  const g::Pose& pose, Matrix6& K) {
  K.setZero();
  thread_local Chain chain;  // storage reused across calls (no allocation on the hot path)
  for (const g::Leg& leg : m.legs) {
    const g::LegKinematics k = g::solve_leg_ik(leg, pose);
    if (k.status != g::LegStatus::ok) return false;
    five_bar_leg_chain(leg, k, pose, model, chain);
    K += leg_stiffness(chain).K;  // eq. (13)
  }
  return true;
}

FiveBarStiffness::LegModel FiveBarStiffness::leg_model(const g::Leg& leg,
                                                       const FiveBarStiffnessModel& model) {
  LegModel out;
  out.l1 = leg.l1;
  out.l5 = leg.l5;
  out.platform = leg.platform;
  out.actuator_compliance = actuator_compliance(model.actuator_stiffness);
  out.link1 = beam_compliance(model.link1, leg.l1);
  out.link5 = beam_compliance(model.link5, leg.l5);
  std::array<g::Joint, 2> planar_joints{};
  int planar_count = 0;
  for (g::Joint j : leg.actuated) {
    if (j == g::Joint::theta1) {
      out.theta1_spring = true;
    } else {
      PMLOCI_CHECK_ARG(planar_count < 2, "a leg has at most 2 actuated joints");
      planar_joints[static_cast<std::size_t>(planar_count++)] = j;
    }
  }
  // The planar basis of five_bar_leg_chain(): spring coordinates a = A x, x = A^{-1} a, or
  // x = A^+ a + null * p with one actuator, or the identity (two passive coordinates).
  Eigen::Matrix<double, Eigen::Dynamic, 2, 0, 2, 2> A(planar_count, 2);
  for (int r = 0; r < planar_count; ++r) A.row(r) = planar_row(planar_joints[static_cast<std::size_t>(r)]);
  if (planar_count == 2) {
    out.planar_basis = A.inverse();
  } else if (planar_count == 1) {
    const Eigen::Vector2d a = A.row(0).transpose();
    out.planar_basis.col(0) = a / a.squaredNorm();
    out.planar_basis.col(1) = Eigen::Vector2d(-a.y(), a.x()) / a.norm();
  }
  out.planar_springs = planar_count;
  out.passive_count = (out.theta1_spring ? 0 : 1) + (2 - planar_count) + 3;
  return out;
}

FiveBarStiffness::FiveBarStiffness(const g::Mechanism& m, const FiveBarStiffnessModel& model)
    : legs_(m.legs) {
  models_.reserve(m.legs.size());
  for (const g::Leg& leg : m.legs) models_.push_back(leg_model(leg, model));
}

namespace {

/// Jacobian column (dp, dphi) of a rotation about the unit axis `a` through `o` (Chain::jacobians()).
inline Vector6 rotation_column(const Eigen::Vector3d& a, const Eigen::Vector3d& o,
                               const Eigen::Vector3d& end) {
  Vector6 c;
  c << a.cross(end - o), a;
  return c;
}

/// S += J_b C J_b^T for a 6-dof spring V_s (eq. (18)) of compliance C in the frame (R, o): its
/// columns are (R e_k, 0) and (R e_k x (end - o), R e_k) (Chain::compliance_product()).
inline void add_spring6(const Eigen::Matrix3d& R, const Eigen::Vector3d& o,
                        const Eigen::Vector3d& end, const Matrix6& C, Matrix6& S) {
  const Eigen::Vector3d r = end - o;
  Matrix6 Jb;
  Jb.topLeftCorner<3, 3>() = R;
  Jb.bottomLeftCorner<3, 3>().setZero();
  for (int k = 0; k < 3; ++k) Jb.block<3, 1>(0, 3 + k) = R.col(k).cross(r);
  Jb.bottomRightCorner<3, 3>() = R;
  S.noalias() += Jb * C * Jb.transpose();
}

}  // namespace

FiveBarStiffness::LegJacobians FiveBarStiffness::leg_jacobians(const LegModel& lm,
                                                               const g::LegKinematics& k,
                                                               const g::Pose& pose) {
  // Frames of the chain in closed form (class comment), from the IK's unit vectors:
  // a = R_z(theta1) x = u / rho (eq. (2.25)), R_z(theta1) R_x(theta3) y = n_i2 (eq. (4.3)),
  // R_z(theta1) R_x(theta2) y = n_i3 (eq. (4.4)), and R_z(theta1) R_x(theta) z = a x (that y).
  const Eigen::Vector3d a = k.u / k.rho;
  // R_z(theta1) R_x(theta) R_z(90 deg) = [R_z(theta1) R_x(theta) y, -a, R_z(theta1) R_x(theta) z].
  Eigen::Matrix3d R1, R5;
  R1 << k.n2, -a, a.cross(k.n2);
  R5 << k.n3, -a, a.cross(k.n3);
  const Eigen::Vector3d& P0 = k.P0;
  const Eigen::Vector3d P1 = P0 + lm.l1 * k.n2;
  const Eigen::Vector3d P5 = P1 + lm.l5 * k.n3;
  LegJacobians J;
  J.end = P5 - pose.Q * lm.platform;
  const Eigen::Vector3d& end = J.end;

  // Planar joints: x = (d theta3, d Delta) acts through R_x at P0 and at P1 (file comment).
  const Vector6 planar0 = rotation_column(a, P0, end), planar1 = rotation_column(a, P1, end);
  auto planar_column = [&](int coordinate) -> Vector6 {
    const Eigen::Vector2d x = lm.planar_basis.col(coordinate);
    Vector6 c = Vector6::Zero();
    if (x[0] != 0.0) c += x[0] * planar0;
    if (x[1] != 0.0) c += x[1] * planar1;
    return c;
  };

  // S of eq. (10), spring blocks in the order of five_bar_leg_chain().
  Matrix6& S = J.S;
  S.setZero();
  const double ca = lm.actuator_compliance;
  const Vector6 theta1 = rotation_column(Eigen::Vector3d::UnitZ(), P0, end);
  if (lm.theta1_spring) S.noalias() += ca * theta1 * theta1.transpose();
  for (int s = 0; s < lm.planar_springs; ++s) {
    const Vector6 c = planar_column(s);
    S.noalias() += ca * c * c.transpose();
  }
  add_spring6(R1, P1, end, lm.link1, S);
  add_spring6(R5, P5, end, lm.link5, S);

  // J_q in the order of five_bar_leg_chain(): theta1, planar, spherical joint.
  J.J_q.resize(6, lm.passive_count);
  int col = 0;
  if (!lm.theta1_spring) J.J_q.col(col++) = theta1;
  for (int p = lm.planar_springs; p < 2; ++p) J.J_q.col(col++) = planar_column(p);
  for (int axis = 0; axis < 3; ++axis) J.J_q.col(col++) = rotation_column(pose.Q.col(axis), P5, end);
  return J;
}

FiveBarStiffness::LegJacobians FiveBarStiffness::leg_jacobians(std::size_t i,
                                                               const g::LegKinematics& k,
                                                               const g::Pose& pose) const {
  return leg_jacobians(models_.at(i), k, pose);
}

LegStiffness FiveBarStiffness::leg_stiffness(std::size_t i, const g::LegKinematics& k,
                                             const g::Pose& pose) const {
  const LegJacobians J = leg_jacobians(models_.at(i), k, pose);
  return stiffness::leg_stiffness(J.J_q, J.S);
}

bool FiveBarStiffness::stiffness(const g::Pose& pose, Matrix6& K) const {
  K.setZero();
  for (std::size_t i = 0; i < models_.size(); ++i) {
    const g::LegKinematics k = g::solve_leg_ik(legs_[i], pose);
    if (k.status != g::LegStatus::ok) return false;
    const LegJacobians J = leg_jacobians(models_[i], k, pose);
    K += stiffness::leg_stiffness(J.J_q, J.S).K;  // eq. (13)
  }
  return true;
}

bool five_bar_stiffness(const g::Mechanism& m, const FiveBarStiffnessModel& model,
                        const g::Pose& pose, Matrix6& K) {
  K.setZero();
  for (const g::Leg& leg : m.legs) {
    const FiveBarStiffness::LegModel lm = FiveBarStiffness::leg_model(leg, model);
    const g::LegKinematics k = g::solve_leg_ik(leg, pose);
    if (k.status != g::LegStatus::ok) return false;
    const FiveBarStiffness::LegJacobians J = FiveBarStiffness::leg_jacobians(lm, k, pose);
    K += leg_stiffness(J.J_q, J.S).K;  // eq. (13)
  }
  return true;
}

Matrix6 homogeneous_stiffness(const Matrix6& K, double L) {
  PMLOCI_CHECK_ARG(L > 0.0 && std::isfinite(L), "characteristic length must be > 0 [m], got " << L);
  Vector6 d;
  d << 1, 1, 1, 1 / L, 1 / L, 1 / L;
  return d.asDiagonal() * K * d.asDiagonal();
}

StiffnessSummary summarize(const Matrix6& K, double L, const Eigen::Vector3d& u) {
  StiffnessSummary s;
  const Matrix6 Kh = homogeneous_stiffness(K, L);
  Eigen::SelfAdjointEigenSolver<Matrix6> eig(Kh, Eigen::EigenvaluesOnly);
  s.lambda_min = eig.eigenvalues()[0];
  const double inf = std::numeric_limits<double>::infinity();
  if (!(s.lambda_min > 1e-13 * eig.eigenvalues()[5])) {
    s.translational_compliance = s.rotational_compliance = s.directional_compliance = inf;
    return s;
  }
  const Matrix6 C = K.ldlt().solve(Matrix6::Identity());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> et(C.topLeftCorner<3, 3>(), Eigen::EigenvaluesOnly),
      er(C.bottomRightCorner<3, 3>(), Eigen::EigenvaluesOnly);
  s.translational_compliance = et.eigenvalues()[2];
  s.rotational_compliance = er.eigenvalues()[2];
  const double norm = u.norm();
  s.directional_compliance =
      norm > 0.0 ? (u / norm).dot(C.topLeftCorner<3, 3>() * (u / norm)) : std::nan("");
  return s;
}

StiffnessMap stiffness_map(const g::Mechanism& m, const FiveBarStiffnessModel& model,
                           const Eigen::Matrix3d& Q, double z, const Eigen::Vector2d& centre,
                           double half_width, int n, double L, const Eigen::Vector3d& u,
                           unsigned threads) {
  PMLOCI_CHECK_ARG(n >= 2 && n <= 4096, "n must be in [2, 4096], got " << n);
  PMLOCI_CHECK_ARG(half_width > 0.0 && std::isfinite(half_width),
                   "half_width must be a finite number > 0 [m], got " << half_width);
  PMLOCI_CHECK_ARG(std::isfinite(z) && centre.allFinite(), "z and centre must be finite");
  PMLOCI_CHECK_ARG(L > 0.0 && std::isfinite(L), "characteristic length must be > 0 [m]");
  StiffnessMap map;
  for (int k = 0; k < n; ++k) {
    const double t = -half_width + 2 * half_width * k / (n - 1);
    map.x.push_back(centre.x() + t);
    map.y.push_back(centre.y() + t);
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  map.lambda_min = map.translational = map.rotational = map.directional =
      Eigen::MatrixXd::Constant(n, n, nan);
  const FiveBarStiffness evaluator(m, model);
  auto rows = [&](int first, int step) {
    Matrix6 K;
    for (int i = first; i < n; i += step) {
      for (int j = 0; j < n; ++j) {
        const g::Pose pose{Eigen::Vector3d(map.x[static_cast<std::size_t>(i)],
                                           map.y[static_cast<std::size_t>(j)], z),
                           Q};
        if (!evaluator.stiffness(pose, K)) continue;
        const StiffnessSummary s = summarize(K, L, u);
        map.lambda_min(i, j) = s.lambda_min;
        map.translational(i, j) = s.translational_compliance;
        map.rotational(i, j) = s.rotational_compliance;
        map.directional(i, j) = s.directional_compliance;
      }
    }
  };
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const int workers =
      static_cast<int>(std::min<unsigned>(threads == 0 ? hw : threads, static_cast<unsigned>(n)));
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(rows, w, workers);
  rows(0, workers);
  for (std::thread& t : pool) t.join();
  std::vector<double> values;
  for (Eigen::Index k = 0; k < map.lambda_min.size(); ++k) {
    const double v = map.lambda_min.data()[k];
    if (!std::isnan(v)) values.push_back(v);
  }
  map.reachable = static_cast<int>(values.size());
  if (!values.empty()) {
    std::nth_element(values.begin(), values.begin() + static_cast<long>(values.size() / 2),
                     values.end());
    map.median_lambda_min = values[values.size() / 2];
  }
  return map;
}

}  // namespace pmloci::stiffness
