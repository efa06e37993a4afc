#pragma once
/// \file motion.hpp
/// Kinematics of every body of the manipulator for a platform state (p, Q, p_dot, omega,
/// p_ddot, omega_dot): the leg joint angles, rates and accelerations of every leg (theta_i1,
/// theta_i2, theta_i3), the rotation, origin velocity/acceleration and angular
/// velocity/acceleration of the five members I..V (labelling in inertial_model.hpp), the map
/// from the platform twist to the leg joint rates and the 6 x 6 Jacobian J of eq. (2.29).
/// Source: thesis, sections 2.1-2.2 (IK, eqs. (2.1)-(2.14), Jacobian) and 5.2.1.1 (Q_ir,
/// omega_ir, r_ir). All vectors in the fixed frame R [m, rad, s].

#include <array>
#include <vector>

#include <Eigen/Core>

#include "dynamics/inertial_model.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "geometry/mechanism.hpp"
#include "geometry/pose.hpp"

namespace pmloci::dynamics {

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

/// State of the platform: pose, twist (p_dot of C, omega = vect(Q_dot Q^T)) and its derivative,
/// fixed frame.
struct PlatformState {
  geometry::Pose pose;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();              ///< p_dot [m/s]
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();      ///< omega [rad/s]
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();          ///< p_ddot [m/s^2]
  Eigen::Vector3d angular_acceleration = Eigen::Vector3d::Zero();  ///< omega_dot [rad/s^2]

  /// Twist t = [p_dot; omega].
  Vector6 twist() const;
  /// Its derivative [p_ddot; omega_dot].
  Vector6 twist_rate() const;
};

/// Motion of one rigid body, fixed frame.
struct BodyMotion {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  ///< body frame -> fixed frame
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< frame origin [m]
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      ///< of the origin [m/s]
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  ///< of the origin [m/s^2]
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();         ///< [rad/s]
  Eigen::Vector3d alpha = Eigen::Vector3d::Zero();         ///< omega_dot [rad/s^2]
  /// Twist [v_origin; omega] per unit rate of the leg joints (theta_i1, theta_i2, theta_i3)
  /// (for the platform: unused).
  Eigen::Matrix<double, 6, 3> H = Eigen::Matrix<double, 6, 3>::Zero();
};

/// Motion of one leg.
struct LegMotion {
  geometry::LegKinematics ik;
  Eigen::Vector3d q = Eigen::Vector3d::Zero();    ///< (theta_i1, theta_i2, theta_i3) [rad]
  Eigen::Vector3d qd = Eigen::Vector3d::Zero();   ///< their rates [rad/s]
  Eigen::Vector3d qdd = Eigen::Vector3d::Zero();  ///< their accelerations [rad/s^2]
  /// Leg joint rates per platform twist: qd = rate_map t (rows: the J_ij of eq. (2.29), j=1..3).
  Eigen::Matrix<double, 3, 6> rate_map = Eigen::Matrix<double, 3, 6>::Zero();
  std::array<BodyMotion, kMembersPerLeg> members;
};

/// Motion of the whole mechanism at one platform state.
struct MechanismMotion {
  bool reachable = false;
  int failed_leg = -1;
  std::vector<LegMotion> legs;
  BodyMotion platform;
  /// J (eq. (2.29)), rows in the order of geometry::actuated_joints(); needs 6 actuated joints.
  Matrix6 J = Matrix6::Zero();
  Vector6 theta = Vector6::Zero();      ///< actuated joint values [rad]
  Vector6 theta_dot = Vector6::Zero();  ///< actuated joint rates [rad/s]
  Vector6 theta_ddot = Vector6::Zero(); ///< actuated joint accelerations [rad/s^2]
};

/// Kinematics of every body. Unreachable poses are results (reachable = false).
/// @throws std::invalid_argument if the mechanism does not have 6 actuated joints.
MechanismMotion compute_motion(const geometry::Mechanism& m, const PlatformState& state);

/// Value, rate or acceleration of joint `joint` from the three leg joints (theta1, theta2,
/// theta3); Delta theta_i3 = theta_i3 - theta_i2.
double joint_component(const Eigen::Vector3d& leg_joints, geometry::Joint joint);

}  // namespace pmloci::dynamics
