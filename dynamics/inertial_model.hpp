#pragma once
/// \file inertial_model.hpp
/// The inertial model of a five-bar-leg manipulator (thesis, sections 5.2.1.1-5.2.1.2): the five
/// members of every leg, the platform, the actuators (rotor inertia, gear ratio) and the friction
/// of the actuated joints. SI units throughout (m, kg, s, rad, N, N m).
///
/// Member labelling (Fig. 5.1 is not in the text; this is pmloci's reading of sections 1.3, 2.1
/// and 5.2.1.1, with the leg points of inverse_kinematics.hpp). Every member frame has its x axis
/// along the joint axis x' = Rz(theta_i1) i and its y axis along the member; Rx(theta) j is the
/// member direction (0, cos theta, sin theta) in the leg frame R' (eq. (2.3)):
///   I   turret: rotates about the vertical axis z' through P_i0 (theta_i1); it carries the
///       actuators of theta_i2, theta_i3 and the springs. Frame Rz(theta_i1), origin P_i0.
///   II  proximal member P_i0 P_i2 (length l_i2), driven by theta_i2. Frame Rz(theta_i1)
///       Rx(theta_i2), origin P_i0.
///   III proximal member P_i0 P_i1 (length l_i1), driven by theta_i3. Frame Rz(theta_i1)
///       Rx(theta_i3), origin P_i0.
///   IV  parallel bar P_i2 P_i3 (length l_i1), stays parallel to III. Frame Rz(theta_i1)
///       Rx(theta_i3), origin P_i2.
///   V   distal member P_i1 P_i5 through P_i3 (length l_i5), parallel to II, carries the
///       spherical joint at P_i5. Frame Rz(theta_i1) Rx(theta_i2), origin P_i1.
/// The platform frame is R_p with origin C (section 1.3).

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "geometry/mechanism.hpp"

namespace pmloci::dynamics {

/// The five members of a leg, in the order I..V of the file comment.
enum class Member { turret = 0, proximal_2 = 1, proximal_3 = 2, parallel_bar = 3, distal = 4 };
inline constexpr int kMembersPerLeg = 5;
/// "I", "II", "III", "IV", "V".
const char* member_label(int member);

/// Inertia of one rigid body.
struct RigidBodyInertia {
  double mass = 0.0;  ///< [kg], >= 0
  /// Centre of mass in the body frame, from the frame origin [m].
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  /// Inertia tensor about the centre of mass, body-frame axes [kg m^2]; symmetric, positive
  /// semi-definite, principal moments obeying the triangle inequality.
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

/// Actuator of one actuated joint (eq. (5.11)): tau_R = f_s sgn_s(qd) + f_v qd + N^2 I_r qdd with
/// the smooth sign law sgn_s(qd) = tanh(qd / v_s) (v_s: InertialModel::coulomb_velocity).
struct ActuatorModel {
  double rotor_inertia = 0.0;  ///< I_ij, rotor moment of inertia about its axis [kg m^2]
  double gear_ratio = 1.0;     ///< N_ij, rotor speed / joint speed [-]
  double coulomb = 0.0;        ///< f^s_ij, Coulomb (dry) friction [N m]
  double viscous = 0.0;        ///< f^v_ij, viscous friction [N m s/rad]
};

/// The inertial model of a mechanism.
struct InertialModel {
  /// Members I..V of every leg (leg order of the mechanism).
  std::vector<std::array<RigidBodyInertia, kMembersPerLeg>> legs;
  /// The platform, frame R_p, origin C. The thesis puts the centre of mass at C (com = 0).
  RigidBodyInertia platform;
  /// One actuator per actuated joint, in the order of geometry::actuated_joints().
  std::vector<ActuatorModel> actuators;
  /// Gravity acceleration, fixed frame [m/s^2]. Zero for the thesis's statically balanced
  /// mechanism (section 5.2.1.2: gravity and the balancing springs cancel; springs massless).
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();
  /// v_s of the smooth Coulomb sign law tanh(qd / v_s) [rad/s], > 0.
  double coulomb_velocity = 1e-2;
};

/// Smooth sign law of the Coulomb friction: tanh(qd / v_s).
double smooth_sign(double qd, double v_s);

/// Checks one body: finite, mass >= 0, inertia symmetric, positive semi-definite, principal
/// moments obeying the triangle inequality. @throws std::invalid_argument "<name>: ...".
void validate_body(const RigidBodyInertia& body, const std::string& name);

/// Checks an inertial model against a mechanism (sizes, non-negative masses, symmetric PSD
/// inertias obeying the triangle inequality, gear ratios > 0, friction >= 0, v_s > 0).
/// @throws std::invalid_argument naming the leg/member/actuator and the value.
void validate(const InertialModel& model, const geometry::Mechanism& m);

/// Standard inertial parameters of a body about its frame origin, body frame:
/// [m, m c_x, m c_y, m c_z, I_xx, I_xy, I_xz, I_yy, I_yz, I_zz] with I = I_C + m(|c|^2 1 - c c^T)
/// (parallel-axis theorem). The dynamics are linear in this 10-vector.
Eigen::Matrix<double, 10, 1> standard_parameters(const RigidBodyInertia& body);

}  // namespace pmloci::dynamics
