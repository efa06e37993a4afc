#pragma once
/// \file excitation.hpp
/// Exciting trajectories for identification (section 5.3.2): the Fourier coefficients that
/// minimise the condition number of the stacked base regressor (columns scaled to unit norm)
/// over one period, every sample satisfying a caller's feasibility test (the workspace
/// constraints of chapter 3 and a distance from both Type II loci live in pmloci::loci, which
/// this module does not depend on: the caller passes them in, see cli/dynamics_command.cpp).
/// Method: deterministic (seeded) random-perturbation descent with step adaptation; a local
/// optimum, not a global one.

#include <functional>

#include "dynamics/base_parameters.hpp"
#include "dynamics/trajectory.hpp"

namespace pmloci::dynamics {

struct ExcitationOptions {
  int samples = 60;        ///< samples per period
  int iterations = 300;    ///< perturbation trials
  double initial_step = 0.3;  ///< relative size of the first perturbations
  unsigned seed = 1;
};

struct ExcitationResult {
  FourierTrajectory trajectory;
  double initial_condition = 0.0, condition = 0.0;  ///< scaled condition numbers
  int accepted = 0;  ///< improving trials
};

/// Stacked base regressor of `tr` at `samples` equidistant times of one period; empty (0 rows)
/// when a sample is not reachable or fails `feasible`.
Eigen::MatrixXd stacked_base_regressor(const geometry::Mechanism& m, const InertialModel& known,
                                       const BaseParameters& base, const FourierTrajectory& tr,
                                       int samples,
                                       const std::function<bool(const PlatformState&)>& feasible);

/// Optimises the coefficients of `start` (which must be feasible).
/// @throws std::invalid_argument if `start` is not feasible.
ExcitationResult optimise_excitation(const geometry::Mechanism& m, const InertialModel& known,
                                     const BaseParameters& base, const FourierTrajectory& start,
                                     const std::function<bool(const PlatformState&)>& feasible,
                                     const ExcitationOptions& options = {});

}  // namespace pmloci::dynamics
