#pragma once
/// \file forward_kinematics.hpp
/// Forward kinematics: (a) Newton's method from an initial pose (thesis, section 2.3.1, done on
/// the rotation group, see below), (b) the three-extra-encoder solution (section 2.3.2).

#include <vector>

#include <Eigen/Core>

#include "geometry/mechanism.hpp"
#include "geometry/pose.hpp"

namespace pmloci::geometry {

enum class FkStatus {
  converged,
  max_iterations,  ///< not converged within max_iterations
  singular,        ///< the Jacobian became (numerically) singular at an iterate
  unreachable,     ///< an iterate left the workspace and step halving did not bring it back
  diverged,        ///< the residual grew without bound / non-finite values
};
const char* to_string(FkStatus status);

struct NewtonOptions {
  /// Maximum number of Newton steps (N_0 of section 2.3.1).
  int max_iterations = 30;
  /// Convergence when max_k |theta_k - theta_target_k| <= tolerance [rad].
  double tolerance = 1e-13;
  /// Maximum number of step halvings when an iterate is unreachable.
  int max_halvings = 20;
};

struct FkResult {
  FkStatus status = FkStatus::max_iterations;
  Pose pose;
  int iterations = 0;
  /// max_k |theta_k(pose) - theta_target_k| [rad] at the returned pose (infinity if unreachable).
  double residual = 0.0;
  bool converged() const { return status == FkStatus::converged; }
};

/// Newton's method for the actuated joint values `theta` [rad] (order of actuated_joints()),
/// starting from `initial`. Each step solves J(q_k) [dp; w] = theta - theta(q_k) and updates
/// p += dp, Q = exp([w]x) Q: J maps to the angular velocity, so the rotation is updated on SO(3),
/// not by adding to Euler angles (correction of step S4 of section 2.3.1, see ERRATA).
/// Joint differences are wrapped to (-pi, pi]. Never loops forever: stops on convergence,
/// max_iterations, a singular Jacobian (inverse condition < kFkSingularInverseCondition) or an
/// unreachable iterate. @throws std::invalid_argument if theta has the wrong size or the
/// mechanism does not have exactly 6 actuated joints.
FkResult solve_fk_newton(const Mechanism& m, const Eigen::VectorXd& theta, const Pose& initial,
                         const NewtonOptions& options = {});

/// Measured angles of one leg for the encoder solution.
struct LegAngles {
  double theta1 = 0.0, theta2 = 0.0, theta3 = 0.0;
};

/// Encoder FK (section 2.3.2): from (theta_i1, theta_i2, theta_i3) of each listed leg, the points
/// P_i5 = p_i0 + s_i (eq. (2.32)), then the pose by a least-squares rigid fit of the platform
/// points b_i onto the P_i5 (Kabsch/Umeyama without scale, proper rotation enforced).
/// `angles[k]` belongs to leg `legs[k]`; an empty `legs` means 0, 1, ..., angles.size() - 1.
/// The fit residual (RMS distance [m]) is returned in FkResult::residual.
/// @throws std::invalid_argument for fewer than 3 legs, bad indices or collinear b_i.
FkResult solve_fk_encoders(const Mechanism& m, const std::vector<LegAngles>& angles,
                           const std::vector<int>& legs = {});

}  // namespace pmloci::geometry
