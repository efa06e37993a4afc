#pragma once
/// \file dynamics_summary.hpp
/// The data of a report's dynamics section for a mechanism with an inertial model: the base
/// parameters (count, regrouping rules), the torques along a stated test trajectory and the
/// condition number of its base regressor. Plain values, no I/O: a report writer formats them.

#include <string>
#include <vector>

#include "dynamics/base_parameters.hpp"
#include "dynamics/trajectory.hpp"

namespace pmloci::dynamics {

struct DynamicsSummary {
  /// Test trajectory: centre found by summarise_dynamics(), period 2 s, amplitudes 5 % of the
  /// longest leg and 0.08 rad, two harmonics.
  FourierTrajectory trajectory;
  std::vector<double> time;         ///< [s], 100 samples over one period
  std::vector<Vector6> torque;      ///< [N m] at each sample (actuated-joint order)
  double max_abs_torque = 0.0;      ///< [N m]
  int standard_parameters = 0;
  BaseParameters base;              ///< shared-leg layout
  std::vector<std::string> rules;   ///< base.rules()
  double condition = 0.0;           ///< scaled condition of the stacked base regressor
  bool gravity = false;             ///< true if the model has gravity
};

/// The section's data. @throws std::invalid_argument if no reachable centre is found or the
/// mechanism does not have 6 actuated joints.
DynamicsSummary summarise_dynamics(const geometry::Mechanism& m, const InertialModel& model);

}  // namespace pmloci::dynamics
