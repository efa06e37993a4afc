#include "dynamics/identification.hpp"

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <Eigen/SVD>

#include "dynamics/inverse_dynamics.hpp"
#include "geometry/check.hpp"

namespace pmloci::dynamics {

Observation observe(const geometry::Mechanism& m, const InertialModel& model,
                    const BaseParameters& base, const std::vector<PlatformState>& states) {
  Observation obs;
  const auto n = static_cast<Eigen::Index>(states.size());
  obs.W.resize(6 * n, static_cast<Eigen::Index>(base.base.size()));
  obs.tau.resize(6 * n);
  for (Eigen::Index s = 0; s < n; ++s) {
    const MechanismMotion mo = compute_motion(m, states[static_cast<std::size_t>(s)]);
    PMLOCI_CHECK_ARG(mo.reachable, "state " << s << " is not reachable");
    obs.W.middleRows<6>(6 * s) = base.base_columns(regressor(m, mo, base.layout, model));
    obs.tau.segment<6>(6 * s) = inverse_dynamics(m, model, mo).tau;
  }
  return obs;
}

double scaled_condition(const Eigen::MatrixXd& W) {
  const Eigen::VectorXd norms = W.colwise().norm();
  const Eigen::MatrixXd scaled = W * norms.cwiseMax(1e-300).cwiseInverse().asDiagonal();
  const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(scaled).singularValues();
  return s[s.size() - 1] > 0.0 ? s[0] / s[s.size() - 1] : INFINITY;
}

Estimate identify(const Observation& obs, bool weighted) {
  const Eigen::Index rows = obs.W.rows(), n = obs.W.cols();
  PMLOCI_CHECK_ARG(rows >= n && rows % 6 == 0, "need at least " << n << " rows in multiples of 6");
  Estimate est;
  Eigen::VectorXd w = Eigen::VectorXd::Ones(rows);
  auto solve = [&](const Eigen::VectorXd& weights) {
    const Eigen::VectorXd sq = weights.cwiseSqrt();
    const Eigen::MatrixXd a = sq.asDiagonal() * obs.W;
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
    est.rank = static_cast<int>(qr.rank());
    return Eigen::VectorXd(qr.solve(sq.asDiagonal() * obs.tau));
  };
  est.value = solve(w);
  Eigen::VectorXd r = obs.tau - obs.W * est.value;
  const Eigen::Index samples = rows / 6;
  for (Eigen::Index a = 0; a < 6; ++a) {
    double ss = 0.0;
    for (Eigen::Index s = 0; s < samples; ++s) ss += r[6 * s + a] * r[6 * s + a];
    est.noise_sigma[a] = std::sqrt(ss / std::max<double>(1.0, static_cast<double>(samples) - static_cast<double>(n) / 6.0));
  }
  if (weighted) {
    for (Eigen::Index s = 0; s < samples; ++s) {
      for (Eigen::Index a = 0; a < 6; ++a) {
        w[6 * s + a] = 1.0 / std::max(est.noise_sigma[a] * est.noise_sigma[a], 1e-300);
      }
    }
    est.value = solve(w);
    r = obs.tau - obs.W * est.value;
  }
  // Covariance: sigma^2 (W^T S W)^{-1}, sigma^2 = weighted residual / (rows - n).
  const double dof = static_cast<double>(rows - n);
  const double s2 = dof > 0.0 ? r.cwiseProduct(w).dot(r) / dof : 0.0;
  const Eigen::MatrixXd info = obs.W.transpose() * w.asDiagonal() * obs.W;
  const Eigen::MatrixXd cov = s2 * info.ldlt().solve(Eigen::MatrixXd::Identity(n, n));
  est.stddev = cov.diagonal().cwiseMax(0.0).cwiseSqrt();
  est.residual_rms = std::sqrt(r.squaredNorm() / static_cast<double>(rows));
  est.condition = scaled_condition(obs.W);
  return est;
}

}  // namespace pmloci::dynamics
