#pragma once
/// \file identification.hpp
/// Least-squares identification of the base parameters (section 5.3.2): tau_stack = W pi_base
/// with W the base columns of the regressor stacked over the samples of a trajectory; ordinary
/// and weighted least squares (weights 1/sigma_a^2 per actuator, estimated from the ordinary
/// residuals when not given), the estimates' standard deviations from the covariance
/// sigma^2 (W^T S W)^{-1}, rank and condition number of the (column-scaled) W.

#include <vector>

#include <Eigen/Core>

#include "dynamics/base_parameters.hpp"

namespace pmloci::dynamics {

/// The stacked base regressor and torques of a set of states.
struct Observation {
  Eigen::MatrixXd W;    ///< (6 N) x n_base
  Eigen::VectorXd tau;  ///< (6 N) torques [N m]
};
/// W and the exact torques of `model` at `states` (tau from the virtual-work inverse dynamics).
/// @throws std::invalid_argument if a state is unreachable.
Observation observe(const geometry::Mechanism& m, const InertialModel& model,
                    const BaseParameters& base, const std::vector<PlatformState>& states);

struct Estimate {
  Eigen::VectorXd value;   ///< base parameters (units of the layout names)
  Eigen::VectorXd stddev;  ///< their standard deviations
  Vector6 noise_sigma = Vector6::Zero();  ///< per-actuator residual standard deviation [N m]
  int rank = 0;
  double condition = 0.0;  ///< of W with unit-norm columns
  double residual_rms = 0.0;  ///< [N m]
};

/// Ordinary (weighted = false) or weighted least squares (weights from the per-actuator residual
/// variance of a first ordinary fit). Source: section 5.3.2; Gautier's weighted LS.
Estimate identify(const Observation& obs, bool weighted);

/// Condition number of W with unit-norm columns (the criterion of the exciting trajectory).
double scaled_condition(const Eigen::MatrixXd& W);

}  // namespace pmloci::dynamics
