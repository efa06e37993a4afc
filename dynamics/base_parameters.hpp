#pragma once
/// \file base_parameters.hpp
/// Base (identifiable) parameters of tau = Y pi (section 5.2.3): the columns of the stacked
/// regressor at many random states that are linearly independent, in a preferred order, and
/// the regrouping of every other parameter onto them, pi_base = pi_B + K pi_D.
///
/// The rank is decided numerically (column-pivoted QR of the column-scaled stack at `states`
/// random states, singular-value gap reported): an estimate, not a proof. Its ratio
/// sigma_r / sigma_{r+1} is returned so that a caller sees how clear the decision was.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "dynamics/motion.hpp"
#include "dynamics/regressor.hpp"

namespace pmloci::dynamics {

struct BaseParameters {
  ParameterLayout layout;
  int rank = 0;
  /// Indices (into the standard vector) of the base columns B, increasing.
  std::vector<int> base;
  /// Indices of the regrouped (dependent) columns D.
  std::vector<int> dependent;
  /// Y_D = Y_B K (rank x |D|): pi_base = pi_B + K pi_D.
  Eigen::MatrixXd K;
  /// Parameters whose column is zero (no effect on the torques at all).
  std::vector<int> unobservable;
  /// Singular values of the scaled stack around the rank: sigma_rank (smallest kept) and
  /// sigma_{rank+1} (largest dropped, 0 if none), relative to sigma_1.
  double kept_singular_value = 0.0, dropped_singular_value = 0.0;

  /// pi_base of a standard parameter vector.
  Eigen::VectorXd base_vector(const Eigen::VectorXd& pi) const;
  /// Y_B: the base columns of a regressor.
  Eigen::MatrixXd base_columns(const Eigen::MatrixXd& y) const;
  /// Human-readable regrouping rules, one per base parameter that collects others:
  /// "legs.V.m [kg] + 0.36 legs.V.m_cy [kg m] + ...".
  std::vector<std::string> rules() const;
};

/// Base parameters from the regressor at the given states. `known` provides the gear ratios,
/// gravity and v_s. Order of preference for the base columns: the layout order (actuators,
/// platform, members I..V), so that regrouped parameters land on the earliest independent ones.
/// A column is kept when its distance to the span of the kept ones exceeds `tolerance` (columns
/// scaled to unit norm). @throws std::invalid_argument if a state is unreachable.
BaseParameters base_parameters(const geometry::Mechanism& m, const InertialModel& known,
                               const ParameterLayout& layout,
                               const std::vector<PlatformState>& states,
                               double tolerance = 1e-7);

/// Seeded random reachable states: poses uniform in the box |x|, |y| <= 0.6 R, 0 <= z <= R
/// (R = the longest leg), Euler angles within +-max_tilt, kept when every leg has rho >= 0.05 R
/// and sin(Delta theta_i3) >= 0.15; twist components uniform up to (0.5 m/s, 1 rad/s), twist
/// rates up to (3 m/s^2, 6 rad/s^2).
std::vector<PlatformState> sample_states(const geometry::Mechanism& m, unsigned seed, int count,
                                         double max_tilt = 0.5);

}  // namespace pmloci::dynamics
