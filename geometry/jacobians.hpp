#pragma once
/// \file jacobians.hpp
/// Jacobians by virtual work (thesis, section 2.2) for any choice of actuated joints, their
/// denominator-free A/B decompositions (sections 4.2.1, 4.3.1), the passive-joint Jacobians and
/// the Plücker lines of the actuated joints.
///
/// Convention: theta_dot = J [p_dot; omega] (eq. (2.15)), p_dot the velocity of C and
/// omega = vect(Q_dot Q^T), both in the fixed frame. Each row is J_ij = [v_ij^T, (Q b_i x v_ij)^T]
/// (eq. (2.29)). With the IK branch of inverse_kinematics.hpp, finite differences give
///   v_i1  = -u_i / |u_i|^2                       (eq. (2.23); the print has the wrong sign),
///   v_i2  =  n_i2 / (l_i5 sin Dth_i3)            (eq. (2.24)),
///   v_i3  = -n_i3 / (l_i1 sin Dth_i3)            (eq. (2.25)),
///   v_iD3 = -s_i / (l_i1 l_i5 sin Dth_i3)        (eq. (2.31)).
/// Each is written v = -w / b with a direction w free of denominators and a scalar b:
///   theta1: w = u_i,  b = +|u_i|^2 (eq. (4.32) corrected, see ERRATA);
///   theta2: w = n_i2, b = -l_i5 sin Dth_i3 (eq. (4.7));  theta3: w = n_i3, b = l_i1 sin Dth_i3;
///   delta_theta3: w = s_i, b = l_i1 l_i5 sin Dth_i3 (eq. (4.33)).
/// Then A x_dot + B theta_dot = 0 with rows of A = [w^T, (Q b_i x w)^T], B = diag(b), and
/// J = -B^{-1} A (eqs. (4.1), (4.28)). For case 1 (theta2, theta3) this is (4.5)-(4.7); for
/// case 2 (theta1, Dtheta3) (4.30)-(4.33).

#include <vector>

#include <Eigen/Core>

#include "geometry/inverse_kinematics.hpp"
#include "geometry/mechanism.hpp"
#include "geometry/plucker_line.hpp"

namespace pmloci::geometry {

using JacobianMatrix = Eigen::Matrix<double, Eigen::Dynamic, 6>;
using Row6 = Eigen::Matrix<double, 1, 6>;

/// Direction w of the line of joint `joint` (see the file comment), fixed frame.
Eigen::Vector3d joint_line_direction(const LegKinematics& k, Joint joint);
/// Scalar b of joint `joint` (see the file comment): zero exactly at the leg's singularities
/// (Type I: sin Dth_i3 = 0; theta1: rho_i = 0).
double joint_line_scale(const Leg& leg, const LegKinematics& k, Joint joint);
/// Row J_ij = [v^T, (Q b_i x v)^T] of eq. (2.29) for any joint (actuated or passive).
/// \note Infinite or NaN where joint_line_scale() is zero.
Row6 joint_rate_row(const Leg& leg, const LegKinematics& k, Joint joint);

/// Everything section 2.2 and chapter 4 derive from the Jacobian at one pose.
struct Jacobians {
  /// The actuated joints, in row order (actuated_joints()).
  std::vector<ActuatedJoint> rows;
  /// n x 6 Jacobian, theta_dot = J [p_dot; omega] (eq. (2.29)); n = number of actuated joints.
  JacobianMatrix J;
  /// n x 6 denominator-free A (eqs. (4.5), (4.30)); row k is the Plücker line of the k-th
  /// actuated joint with moments about C (eq. (4.12)).
  JacobianMatrix A;
  /// Diagonal of B (eqs. (4.6), (4.31)).
  Eigen::VectorXd B;
  /// The actuated joints' lines through P_i5 with directions w, moments about O (eq. (4.11)).
  std::vector<PluckerLine> lines;
  /// det(A), det(B), det(J) = det(-B^{-1} A); NaN unless n == 6.
  double det_A = 0.0, det_B = 0.0, det_J = 0.0;
};

/// Jacobians at a solved pose. @throws std::invalid_argument if `ik` is not reachable or does
/// not belong to `m`. \note At a Type I singularity (some b = 0) J has infinite entries.
Jacobians jacobians(const Mechanism& m, const InverseKinematics& ik);

/// Passive-joint Jacobian: one row J_ij (eq. (2.29)) of joint `joint` for every leg that carries
/// actuators, in leg order. With theta1 in case 1 this is J_1p (eq. (4.22)); with theta3 in
/// case 2 it is J_2p (eq. (4.48)).
JacobianMatrix passive_jacobian(const Mechanism& m, const InverseKinematics& ik, Joint joint);

/// Dexterity index: inverse condition number sigma_min / sigma_max of J made dimensionally
/// homogeneous, J_h = [J_p, J_omega / L], i.e. rotations expressed as displacements of a point
/// at distance L (the mechanism's characteristic_length, default mean |b_i|). In [0, 1]; 0 at
/// singularities. Source: thesis, section 3.5 (Fig. 3.9) uses the inverse condition number.
/// @param L characteristic length [m], > 0.
double dexterity(const JacobianMatrix& J, double L);

}  // namespace pmloci::geometry

namespace pmloci::geometry {

/// Allocation-free evaluation for a mechanism with exactly 6 actuated joints: the IK of every
/// actuated leg, the 6 x 6 J (eq. (2.29)) and det(J). The hot path of sampling and sweeps.
/// @param[out] J 6 x 6 Jacobian, rows in the order of actuated_joints().
/// @param[out] det_J its determinant.
/// @return false (J, det_J unspecified) if an actuated leg cannot reach the pose.
/// @throws std::invalid_argument if the mechanism does not have 6 actuated joints.
bool jacobian6(const Mechanism& m, const Pose& pose, Eigen::Matrix<double, 6, 6>& J,
               double& det_J);

}  // namespace pmloci::geometry
