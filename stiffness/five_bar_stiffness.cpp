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

bool five_bar_stiffness(const g::Mechanism& m, const FiveBarStiffnessModel& model,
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
  actuator_compliance(model.actuator_stiffness);
  StiffnessMap map;
  for (int k = 0; k < n; ++k) {
    const double t = -half_width + 2 * half_width * k / (n - 1);
    map.x.push_back(centre.x() + t);
    map.y.push_back(centre.y() + t);
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  map.lambda_min = map.translational = map.rotational = map.directional =
      Eigen::MatrixXd::Constant(n, n, nan);
  auto rows = [&](int first, int step) {
    Matrix6 K;
    for (int i = first; i < n; i += step) {
      for (int j = 0; j < n; ++j) {
        const g::Pose pose{Eigen::Vector3d(map.x[static_cast<std::size_t>(i)],
                                           map.y[static_cast<std::size_t>(j)], z),
                           Q};
        if (!five_bar_stiffness(m, model, pose, K)) continue;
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
