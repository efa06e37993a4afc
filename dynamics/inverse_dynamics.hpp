#pragma once
/// \file inverse_dynamics.hpp
/// Inverse dynamics by virtual work (thesis, sections 5.2.1-5.2.2, eq. (5.13) as corrected):
///   J^T (tau - tau_R) = [F_req; M_req]_platform + sum_i rate_map_i^T sigma_i,
///   sigma_ij = sum_{r=I..V} [f_ir; n_ir]^T b_ijr   (j = 1, 2, 3),
/// with the wrench each body needs for its motion, f = m (a_c - g), n = I_c omega_dot +
/// omega x (I_c omega) (eqs. (5.1)-(5.10) with the opposite sign), b_ijr the twist of the centre
/// of mass of member r per unit rate of joint j, rate_map_i the rows J_ij (2.29) of all three joints
/// of leg i and tau_R the actuator term (5.11) (rotor inertia N^2 I theta_ddot, Coulomb friction
/// with the smooth sign law, viscous friction). Works for any 6 actuated joints (any actuation:
/// the equation only needs the square J of those joints).
///
/// Corrections to the printed (5.13)-(5.17) (proved in tests/dynamics/ against Lagrange's
/// equations and the power balance): the sum over j must include j = 1 (theta_i1 moves every
/// member even when it is passive); b_ijr must be the twist of the centre of mass r^c_ir, not of
/// the frame origin r_ir, when the force F_ir acts at the centre of mass; (5.14) lists tau_23
/// twice (the second is tau_32).

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "dynamics/inertial_model.hpp"
#include "dynamics/motion.hpp"
#include "geometry/mechanism.hpp"

namespace pmloci::dynamics {

/// Actuator torques at one state.
struct InverseDynamics {
  bool reachable = false;
  /// tau [N m], rows in the order of geometry::actuated_joints(); tau = mechanism + actuators.
  Vector6 tau = Vector6::Zero();
  /// -J^{-T} (...) of (5.13): what the legs and the platform need [N m].
  Vector6 tau_mechanism = Vector6::Zero();
  /// tau_R of (5.11)-(5.12) [N m].
  Vector6 tau_actuators = Vector6::Zero();
  /// Generalised leg-joint forces sigma_i (j = 1, 2, 3) of every leg [N m].
  std::vector<Eigen::Vector3d> sigma;
};

/// Inverse dynamics at a platform state. Unreachable poses give reachable = false.
/// Source: eq. (5.13) as corrected (file comment), (5.11).
InverseDynamics inverse_dynamics(const geometry::Mechanism& m, const InertialModel& model,
                                 const PlatformState& state);
/// Same from a computed motion (avoids recomputing the kinematics).
InverseDynamics inverse_dynamics(const geometry::Mechanism& m, const InertialModel& model,
                                 const MechanismMotion& motion);

/// Actuator torque tau_R (5.11) for joint rates/accelerations of the actuated joints.
Vector6 actuator_torques(const InertialModel& model, const Vector6& theta_dot,
                         const Vector6& theta_ddot);

/// Twist-space dynamics at (pose, twist): J^T (tau - tau0) = M_t t_dot, with M_t the 6 x 6
/// mass matrix of the whole mechanism (rotors included) and tau0 the torques at t_dot = 0.
struct TwistDynamics {
  bool reachable = false;
  Matrix6 M = Matrix6::Zero();     ///< M_t [kg, kg m, kg m^2 blocks]
  Matrix6 J = Matrix6::Zero();     ///< J (2.29)
  Vector6 tau0 = Vector6::Zero();  ///< torques at zero twist rate [N m]
  MechanismMotion motion;          ///< kinematics at (pose, twist, zero twist rate)
};
TwistDynamics twist_dynamics(const geometry::Mechanism& m, const InertialModel& model,
                             const geometry::Pose& pose, const Vector6& twist);

/// Kinetic energy of every body and rotor [J] (sum of 1/2 m |v_c|^2 + 1/2 omega^T I omega and
/// 1/2 N^2 I_r theta_dot^2), from the motion.
double kinetic_energy(const InertialModel& model, const MechanismMotion& motion);
/// Potential energy -sum m g . r_c [J].
double potential_energy(const InertialModel& model, const MechanismMotion& motion);

/// Platform state from a joint-space state: FK by Newton from `guess` (geometry), then
/// t = J^{-1} theta_dot and t_dot = J^{-1} (theta_ddot - J_dot t).
/// @return nullopt if the FK does not converge.
std::optional<PlatformState> platform_state_from_joints(const geometry::Mechanism& m,
                                                        const Vector6& theta,
                                                        const Vector6& theta_dot,
                                                        const Vector6& theta_ddot,
                                                        const geometry::Pose& guess);

}  // namespace pmloci::dynamics
