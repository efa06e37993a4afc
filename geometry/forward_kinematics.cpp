#include "geometry/forward_kinematics.hpp"

#include <cmath>
#include <limits>

#include <Eigen/LU>
#include <Eigen/SVD>

#include "geometry/check.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "geometry/jacobians.hpp"
#include "geometry/orientation.hpp"
#include "geometry/tolerances.hpp"

namespace pmloci::geometry {

const char* to_string(FkStatus status) {
  switch (status) {
    case FkStatus::converged:
      return "converged";
    case FkStatus::max_iterations:
      return "max_iterations";
    case FkStatus::singular:
      return "singular";
    case FkStatus::unreachable:
      return "unreachable";
    case FkStatus::diverged:
      return "diverged";
  }
  return "unknown";
}

namespace {

/// Wrapped joint residual theta - theta(pose); false if the pose is unreachable.
bool joint_residual(const Mechanism& m, const Pose& pose, const Eigen::VectorXd& theta,
                    InverseKinematics& ik, Eigen::VectorXd& r) {
  ik = solve_ik(m, pose);
  if (!ik.reachable) return false;
  r = theta - ik.actuated;
  for (Eigen::Index i = 0; i < r.size(); ++i) r[i] = wrap_angle(r[i]);
  return r.allFinite();
}

}  // namespace

FkResult solve_fk_newton(const Mechanism& m, const Eigen::VectorXd& theta, const Pose& initial,
                         const NewtonOptions& options) {
  PMLOCI_CHECK_ARG(m.actuated_count() == 6,
                   "Newton FK needs exactly 6 actuated joints, the mechanism has "
                       << m.actuated_count());
  PMLOCI_CHECK_ARG(theta.size() == 6, "theta must have 6 entries, got " << theta.size());
  PMLOCI_CHECK_ARG(theta.allFinite(), "theta must be finite");
  PMLOCI_CHECK_ARG(options.max_iterations >= 0 && options.max_halvings >= 0,
                   "iteration limits must be >= 0");

  FkResult out;
  out.pose = initial;
  out.residual = std::numeric_limits<double>::infinity();
  InverseKinematics ik;
  Eigen::VectorXd r;
  if (!joint_residual(m, out.pose, theta, ik, r)) {
    out.status = FkStatus::unreachable;
    return out;
  }
  const double L = m.characteristic_length;
  for (int k = 0;; ++k) {
    out.iterations = k;
    out.residual = r.cwiseAbs().maxCoeff();
    if (out.residual <= options.tolerance) {
      out.status = FkStatus::converged;
      return out;
    }
    if (k == options.max_iterations) {
      out.status = FkStatus::max_iterations;
      return out;
    }
    const Jacobians jac = jacobians(m, ik);
    if (!jac.J.allFinite() || dexterity(jac.J, L) < kFkSingularInverseCondition) {
      out.status = FkStatus::singular;
      return out;
    }
    // J [dp; w] = r, then p += dp, Q = exp([w]x) Q (omega is in the fixed frame).
    const Eigen::Matrix<double, 6, 6> J = jac.J;
    const Eigen::Matrix<double, 6, 1> step = J.partialPivLu().solve(r);
    // Damped step: accept the first t = 1, 1/2, ... giving a reachable pose with a smaller
    // residual norm; the merit function |r|^2 decreases along the Newton direction.
    const double norm0 = r.norm();
    bool accepted = false, any_reachable = false;
    double t = 1.0;
    for (int h = 0; h <= options.max_halvings; ++h, t *= 0.5) {
      Pose trial{out.pose.p + t * step.head<3>(), rotation_exp(t * step.tail<3>()) * out.pose.Q};
      InverseKinematics ik_trial;
      Eigen::VectorXd r_trial;
      if (!joint_residual(m, trial, theta, ik_trial, r_trial)) continue;
      any_reachable = true;
      if (r_trial.norm() < norm0) {
        out.pose = trial;
        ik = std::move(ik_trial);
        r = std::move(r_trial);
        accepted = true;
        break;
      }
    }
    if (!accepted) {
      out.status = any_reachable ? FkStatus::diverged : FkStatus::unreachable;
      return out;
    }
  }
}

FkResult solve_fk_encoders(const Mechanism& m, const std::vector<LegAngles>& angles,
                           const std::vector<int>& legs) {
  std::vector<int> index = legs;
  if (index.empty()) {
    for (std::size_t i = 0; i < angles.size(); ++i) index.push_back(static_cast<int>(i));
  }
  PMLOCI_CHECK_ARG(index.size() == angles.size(),
                   "got " << angles.size() << " leg angle triples for " << index.size()
                          << " leg indices");
  PMLOCI_CHECK_ARG(index.size() >= 3, "needs the angles of at least 3 legs, got " << index.size());
  const auto n = static_cast<Eigen::Index>(index.size());
  Eigen::Matrix3Xd b(3, n), P(3, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const int i = index[static_cast<std::size_t>(k)];
    PMLOCI_CHECK_ARG(i >= 0 && i < static_cast<int>(m.legs.size()),
                     "leg index " << i << " out of range [0, " << m.legs.size() << ")");
    const LegAngles& a = angles[static_cast<std::size_t>(k)];
    PMLOCI_CHECK_ARG(std::isfinite(a.theta1) && std::isfinite(a.theta2) && std::isfinite(a.theta3),
                     "the angles of leg " << i << " must be finite");
    const Leg& leg = m.legs[static_cast<std::size_t>(i)];
    b.col(k) = leg.platform;
    P.col(k) = leg.base + leg_vector_from_angles(leg, a.theta1, a.theta2, a.theta3);  // (2.32)
  }
  // Rigid fit P ~ Q b + p (Kabsch): H = sum (b_k - b_bar)(P_k - P_bar)^T = U S V^T,
  // Q = V diag(1, 1, det(V U^T)) U^T, p = P_bar - Q b_bar.
  const Eigen::Vector3d b_bar = b.rowwise().mean(), P_bar = P.rowwise().mean();
  const Eigen::Matrix3Xd bc = b.colwise() - b_bar, Pc = P.colwise() - P_bar;
  const Eigen::Matrix3d H = bc * Pc.transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d sigma_b = Eigen::JacobiSVD<Eigen::Matrix3Xd>(bc).singularValues();
  PMLOCI_CHECK_ARG(sigma_b[1] > kCoincidentPointTolerance,
                   "the platform points b_i of the listed legs are collinear");
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  FkResult out;
  out.pose.Q = svd.matrixV() * D * svd.matrixU().transpose();
  out.pose.p = P_bar - out.pose.Q * b_bar;
  out.residual =
      std::sqrt(((out.pose.Q * b).colwise() + out.pose.p - P).colwise().squaredNorm().mean());
  out.status = FkStatus::converged;
  out.iterations = 0;
  return out;
}

}  // namespace pmloci::geometry
