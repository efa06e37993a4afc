#pragma once
/// \file orientation.hpp
/// Orientation conventions of the platform and the conversions between them.
///
/// - Standard Euler angles (phi, theta, psi) of eq. (1.1): Q = Rz(phi) Rx(theta) Ry(psi), i.e.
///   a rotation phi about the fixed z axis, then theta about the moving x_p axis, then psi about
///   the moving y_p axis. Range returned by the inverse map: theta in [-pi/2, pi/2],
///   phi, psi in (-pi, pi]. Gimbal lock at cos(theta) = 0: only phi + psi (theta = +pi/2) or
///   phi - psi (theta = -pi/2) is defined; the inverse map then returns psi = 0.
/// - Modified Euler angles (phi, theta, psi) of eq. (3.17) (Bonev and Ryu): Q = Rz(phi) Ry(theta)
///   Rz(psi - phi). phi is the azimuth of the tilt axis, theta the tilt, psi the torsion.
///   Range returned: theta in [0, pi], phi, psi in (-pi, pi]. Singular at sin(theta) = 0:
///   at theta = 0, Q = Rz(psi) and phi is free (returned 0); at theta = pi, only 2 phi - psi is
///   defined (returned phi = 0).
/// - Rotation matrices (Eigen::Matrix3d, proper orthogonal) and unit quaternions
///   (Eigen::Quaterniond, the sign of w made >= 0 by the inverse maps).
///
/// Angles are in radians. Angular velocity omega = vect(dQ/dt Q^T) is expressed in the fixed
/// frame R, as in eq. (2.15).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace pmloci::geometry {

/// Three Euler angles [rad]; which convention is stated by the function that takes them.
struct EulerAngles {
  double phi = 0.0;
  double theta = 0.0;
  double psi = 0.0;
};

/// Result of an inverse map to Euler angles.
struct EulerDecomposition {
  EulerAngles angles;
  /// True when the rotation is at the convention's singularity, so one angle was fixed by
  /// convention (see the file comment); the rotation rebuilt from `angles` then equals the input
  /// to within the band's width (|cos theta| or |sin theta| < kEulerSingularTolerance).
  bool singular = false;
};

/// Elementary rotation about x built from (cos, sin) of the angle, for any scalar type.
template <class S>
Eigen::Matrix<S, 3, 3> rotation_x(const S& c, const S& s) {
  Eigen::Matrix<S, 3, 3> r;
  r << S(1), S(0), S(0), S(0), c, -s, S(0), s, c;
  return r;
}
/// Elementary rotation about y built from (cos, sin) of the angle, for any scalar type.
template <class S>
Eigen::Matrix<S, 3, 3> rotation_y(const S& c, const S& s) {
  Eigen::Matrix<S, 3, 3> r;
  r << c, S(0), s, S(0), S(1), S(0), -s, S(0), c;
  return r;
}
/// Elementary rotation about z built from (cos, sin) of the angle, for any scalar type.
template <class S>
Eigen::Matrix<S, 3, 3> rotation_z(const S& c, const S& s) {
  Eigen::Matrix<S, 3, 3> r;
  r << c, -s, S(0), s, c, S(0), S(0), S(0), S(1);
  return r;
}

/// Q of the standard Euler angles from the (cos, sin) pairs of (phi, theta, psi), for any scalar
/// type (double, GiNaC::ex, exact rationals, intervals). Source: thesis, eq. (1.1).
template <class S>
Eigen::Matrix<S, 3, 3> rotation_from_euler_cs(const S& cphi, const S& sphi, const S& ctheta,
                                              const S& stheta, const S& cpsi, const S& spsi) {
  return rotation_z(cphi, sphi) * rotation_x(ctheta, stheta) * rotation_y(cpsi, spsi);
}

/// Q = Rz(phi) Rx(theta) Ry(psi). Source: thesis, eq. (1.1). @param e angles [rad].
Eigen::Matrix3d rotation_from_euler(const EulerAngles& e);

/// Standard Euler angles of a rotation matrix (inverse of eq. (1.1)); see the file comment for
/// the ranges and the gimbal-lock convention. @throws std::invalid_argument if `q` is not a
/// rotation (non-finite entries, max |Q^T Q - I| > 1e-9 or det Q <= 0).
EulerDecomposition euler_from_rotation(const Eigen::Matrix3d& q);

/// Q = Rz(phi) Ry(theta) Rz(psi - phi). Source: thesis, eq. (3.17) (Bonev and Ryu).
Eigen::Matrix3d rotation_from_modified_euler(const EulerAngles& e);

/// Modified Euler angles of a rotation matrix (inverse of eq. (3.17)); see the file comment.
/// @throws std::invalid_argument if `q` is not a rotation.
EulerDecomposition modified_euler_from_rotation(const Eigen::Matrix3d& q);

/// Unit quaternion of a rotation matrix, with w >= 0. @throws std::invalid_argument if `q` is not
/// a rotation.
Eigen::Quaterniond quaternion_from_rotation(const Eigen::Matrix3d& q);

/// Rotation matrix of a quaternion, normalised first.
/// @throws std::invalid_argument if |q| < kNormalisationTolerance or a component is not finite.
Eigen::Matrix3d rotation_from_quaternion(const Eigen::Quaterniond& q);

/// Standard -> modified Euler angles (through the rotation matrix).
EulerDecomposition modified_euler_from_euler(const EulerAngles& e);
/// Modified -> standard Euler angles (through the rotation matrix).
EulerDecomposition euler_from_modified_euler(const EulerAngles& e);

/// Matrix R with omega = R [dphi, dtheta, dpsi]^T for the standard Euler angles, omega in the
/// fixed frame. Source: thesis, eq. (5.26):
/// R = [[0, cos phi, -cos theta sin phi], [0, sin phi, cos theta cos phi], [1, 0, sin theta]].
/// det R = cos theta: singular at the gimbal lock.
Eigen::Matrix3d euler_rate_matrix(const EulerAngles& e);

/// Matrix R with omega = R [dphi, dtheta, dpsi]^T for the modified Euler angles (3.17), omega in
/// the fixed frame; singular where sin(theta) = 0.
Eigen::Matrix3d modified_euler_rate_matrix(const EulerAngles& e);

/// Euler-angle rates [rad/s] from omega [rad/s] (inverse of eq. (5.26)).
/// @throws std::invalid_argument at the gimbal lock (|cos theta| < kEulerSingularTolerance),
/// where the rates are not defined by omega.
Eigen::Vector3d euler_rates_from_angular_velocity(const EulerAngles& e,
                                                  const Eigen::Vector3d& omega);

/// Rotation by the rotation vector w [rad] (axis * angle): exp([w]x), Rodrigues' formula.
Eigen::Matrix3d rotation_exp(const Eigen::Vector3d& w);

/// Rotation vector w [rad], |w| in [0, pi], with exp([w]x) = q: log of SO(3), correct also near
/// angle pi. @throws std::invalid_argument if `q` is not a rotation.
Eigen::Vector3d rotation_log(const Eigen::Matrix3d& q);

/// Geodesic angle [rad] between two rotations, |log(a^T b)|.
/// @throws std::invalid_argument if `a` or `b` is not a rotation.
double rotation_distance(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b);

/// Wraps an angle [rad] to (-pi, pi].
double wrap_angle(double a);

}  // namespace pmloci::geometry
