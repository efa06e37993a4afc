#pragma once
/// \file lagrange_dynamics.hpp
/// A second, independent inverse dynamics: Lagrange's equations
///   d/dt dT/dq_dot_k - dT/dq_k + dV/dq_k = sum_a (tau_a - tau_f,a) d theta_a / d q_k
/// from the kinetic energy T of every body and rotor and the potential energy V, in the
/// coordinates q = (p, phi) with Q(phi) = Rx(phi_1) Ry(phi_2) Rz(phi_3) Q_0 taken at phi = 0
/// (there omega = phi_dot and omega_dot = phi_ddot + (w2 w3, -w1 w3, w1 w2)). Every derivative is
/// exact, by nested forward-mode dual numbers (detail/dual.hpp) through a separate position-level
/// implementation of the leg geometry (eqs. (2.1)-(2.14)): no velocity or acceleration formula,
/// no Jacobian and no code of the virtual-work path is shared. Slower (it is the oracle).

#include "dynamics/inertial_model.hpp"
#include "dynamics/motion.hpp"
#include "geometry/mechanism.hpp"

namespace pmloci::dynamics {

/// Actuator torques [N m] (order of geometry::actuated_joints()) by Lagrange's equations.
/// @throws std::invalid_argument if a leg cannot reach the pose.
Vector6 lagrange_inverse_dynamics(const geometry::Mechanism& m, const InertialModel& model,
                                  const PlatformState& state);

/// Kinetic and potential energy [J] at a state, from the same position-level code (one dual
/// pass along the velocity).
struct Energy {
  double kinetic = 0.0;
  double potential = 0.0;
};
Energy lagrange_energy(const geometry::Mechanism& m, const InertialModel& model,
                       const PlatformState& state);

}  // namespace pmloci::dynamics
