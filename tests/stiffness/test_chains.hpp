#pragma once
// Random VJM chains and brute-force oracles shared by the stiffness tests.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/QR>
#include <random>

#include "stiffness/vjm_chain.hpp"

namespace pmloci::stiffness::testing {

/// Random symmetric positive definite 6 x 6 compliance with eigenvalues in [lo, hi].
inline Matrix6 random_spd(std::mt19937& rng, double lo, double hi) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), e(lo, hi);
  Matrix6 A;
  for (int i = 0; i < 36; ++i) A.data()[i] = u(rng);
  Eigen::HouseholderQR<Matrix6> qr(A);
  const Matrix6 Q = qr.householderQ();
  Vector6 d;
  for (int i = 0; i < 6; ++i) d[i] = e(rng);
  return Q * d.asDiagonal() * Q.transpose();
}

inline Transform random_transform(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Quaterniond q = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
  Transform T = Transform::Identity();
  T.topLeftCorner<3, 3>() = q.toRotationMatrix();
  T.topRightCorner<3, 1>() = scale * Eigen::Vector3d(u(rng), u(rng), u(rng));
  return T;
}

/// A random leg: actuated prismatic, 6-dof foot spring, universal joint, link, 6-dof spring,
/// second universal joint, tool transform (the topology of eq. (1)) at random nominal values.
/// With `singular`, the passive joints are R_x(q1) R_z(0) T_x(L) V_s R_x(q3): R_x(q1) and R_x(q3)
/// turn about the same line (the link axis), so J_q (6 x 3) has rank 2: a singular leg posture
/// whose redundant passive motion compensates the link spring's torsion.
inline Chain random_leg(std::mt19937& rng, bool singular) {
  std::uniform_real_distribution<double> a(-1.2, 1.2);
  Chain c;
  c.add_constant(random_transform(rng, 0.3));
  c.add_actuated(Motion::tx, 0.1 * a(rng), 2e-6);
  c.add_spring6(random_spd(rng, 1e-7, 1e-5));
  if (singular) {
    // R_x(q1) T_x(L) V_s R_x(q2): two revolutes about the same line (the link axis).
    c.add_passive(Motion::rx, a(rng));
    c.add_passive(Motion::rz, 0.0);
    c.add_fixed(Motion::tx, 0.4);
    c.add_spring6(random_spd(rng, 1e-7, 1e-5));
    c.add_passive(Motion::rx, a(rng));
  } else {
    c.add_universal(Motion::rz, a(rng), Motion::ry, a(rng));
    c.add_fixed(Motion::tx, 0.4);
    c.add_spring6(random_spd(rng, 1e-7, 1e-5));
    c.add_universal(Motion::ry, a(rng), Motion::rz, a(rng));
  }
  c.add_constant(random_transform(rng, 0.1));
  return c;
}

/// Pose error (dp, dphi) of T relative to T0, world axes: dp = p - p0, dphi = log(R R0^T).
inline Vector6 pose_error(const Transform& T, const Transform& T0) {
  Vector6 e;
  e.head<3>() = T.topRightCorner<3, 1>() - T0.topRightCorner<3, 1>();
  const Eigen::AngleAxisd aa(Eigen::Matrix3d(T.topLeftCorner<3, 3>() *
                                             T0.topLeftCorner<3, 3>().transpose()));
  e.tail<3>() = aa.angle() * aa.axis();
  return e;
}

/// T0 displaced by the twist dt (world axes, about the end origin).
inline Transform displaced(const Transform& T0, const Vector6& dt) {
  Transform T = T0;
  T.topRightCorner<3, 1>() += dt.head<3>();
  const double angle = dt.tail<3>().norm();
  if (angle > 0.0) {
    T.topLeftCorner<3, 3>() =
        Eigen::AngleAxisd(angle, dt.tail<3>() / angle).toRotationMatrix() * T0.topLeftCorner<3, 3>();
  }
  return T;
}

/// Brute-force minimum of the spring energy 1/2 theta^T K_theta theta over (theta, dq) subject to
/// the linearised closure J_theta theta + J_q dq = dt, by a complete orthogonal decomposition of
/// the full (n + p + 6) KKT system (no projection, no Schur complement). The springs are scaled
/// by theta = L u with C = L L^T (Cholesky of the compliance), so the energy is 1/2 |u|^2 and the
/// KKT matrix stays well conditioned whatever the spread of the spring stiffnesses.
inline double linear_min_energy(const Chain& c, const Vector6& dt) {
  const Chain::Jacobians J = c.jacobians();
  const int n = c.spring_count(), p = c.passive_count();
  const Eigen::MatrixXd L = c.spring_compliance().llt().matrixL();
  const Eigen::MatrixXd Ju = Eigen::MatrixXd(J.J_theta) * L;
  Eigen::MatrixXd KKT = Eigen::MatrixXd::Zero(n + p + 6, n + p + 6);
  KKT.topLeftCorner(n, n).setIdentity();
  KKT.block(0, n + p, n, 6) = Ju.transpose();
  KKT.block(n, n + p, p, 6) = J.J_q.transpose();
  KKT.block(n + p, 0, 6, n) = Ju;
  KKT.block(n + p, n, 6, p) = J.J_q;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n + p + 6);
  rhs.tail<6>() = dt;
  const Eigen::VectorXd x = KKT.completeOrthogonalDecomposition().solve(rhs);
  EXPECT_LT((KKT * x - rhs).norm(), 1e-9 * dt.norm());
  return 0.5 * x.head(n).squaredNorm();
}

/// The same minimum with the exact nonlinear closure forward(theta, dq) = displaced(T0, dt), by
/// Gauss-Newton SQP iterations (exact residual, Jacobian of the residual by central differences of
/// forward(), scaled springs as above); the fixed point satisfies the first-order optimality
/// conditions exactly.
inline double nonlinear_min_energy(const Chain& c, const Vector6& dt, int iterations = 30) {
  const int n = c.spring_count(), p = c.passive_count();
  const Eigen::MatrixXd L = c.spring_compliance().llt().matrixL();
  const Transform target = displaced(c.forward(), dt);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n + p);  // (u, dq)
  auto residual = [&](const Eigen::VectorXd& v) {
    return pose_error(c.forward(L * v.head(n), v.tail(p)), target);
  };
  const double h = 1e-7 * std::max(1.0, L.cwiseAbs().maxCoeff()) / std::max(1e-300, L.cwiseAbs().maxCoeff());
  for (int it = 0; it < iterations; ++it) {
    const Vector6 e = residual(x);
    Eigen::MatrixXd Je(6, n + p);
    for (int k = 0; k < n + p; ++k) {
      const double step = k < n ? h : 1e-7;
      Eigen::VectorXd xp = x, xm = x;
      xp[k] += step;
      xm[k] -= step;
      Je.col(k) = (residual(xp) - residual(xm)) / (2 * step);
    }
    Eigen::MatrixXd KKT = Eigen::MatrixXd::Zero(n + p + 6, n + p + 6);
    KKT.topLeftCorner(n, n).setIdentity();
    KKT.topRightCorner(n + p, 6) = Je.transpose();
    KKT.bottomLeftCorner(6, n + p) = Je;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n + p + 6);
    rhs.head(n) = -x.head(n);
    rhs.tail<6>() = -e;
    x += KKT.completeOrthogonalDecomposition().solve(rhs).head(n + p);
  }
  return 0.5 * x.head(n).squaredNorm();
}

// Oracle: central finite differences of forward() (pose_error in world axes about the end).
inline void expect_jacobians_match_finite_differences(const Chain& c, unsigned seed) {
  const Chain::Jacobians J = c.jacobians();
  const Transform T0 = c.forward();
  EXPECT_LT((J.T - T0).cwiseAbs().maxCoeff(), 1e-14) << "seed " << seed;
  // The closed form of jacobians() against the literal 4 x 4 products of eqs. (3)-(5).
  const Chain::Jacobians L = c.jacobians_by_derivative();
  EXPECT_LT((J.J_theta - L.J_theta).cwiseAbs().maxCoeff(), 1e-13) << "seed " << seed;
  EXPECT_LT((J.J_q - L.J_q).cwiseAbs().maxCoeff(), 1e-13) << "seed " << seed;
  const double h = 1e-6;
  for (int k = 0; k < c.spring_count() + c.passive_count(); ++k) {
    Eigen::VectorXd tp = Eigen::VectorXd::Zero(c.spring_count()), qp = Eigen::VectorXd::Zero(c.passive_count());
    Eigen::VectorXd tm = tp, qm = qp;
    const bool spring = k < c.spring_count();
    const int i = spring ? k : k - c.spring_count();
    (spring ? tp : qp)[i] = h;
    (spring ? tm : qm)[i] = -h;
    const Vector6 fd = (pose_error(c.forward(tp, qp), T0) - pose_error(c.forward(tm, qm), T0)) / (2 * h);
    const Vector6 col = spring ? Vector6(J.J_theta.col(i)) : Vector6(J.J_q.col(i));
    EXPECT_LT((fd - col).norm(), 1e-7 * std::max(1.0, col.norm()))
        << "seed " << seed << ", " << (spring ? "spring " : "passive ") << i << "\nfd  "
        << fd.transpose() << "\ncol " << col.transpose();
  }
}

}  // namespace pmloci::stiffness::testing
