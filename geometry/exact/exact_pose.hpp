#pragma once
/// \file exact_pose.hpp
/// Exact rational poses of the platform. The orientation is given by the half-angle tangents
/// t = tan(a / 2) of the standard Euler angles (phi, theta, psi) of eq. (1.1),
/// Q = Rz(phi) Rx(theta) Ry(psi): with t rational, cos a = (1 - t^2) / (1 + t^2) and
/// sin a = 2 t / (1 + t^2) are rational, so Q is an exactly orthogonal rational matrix.
/// Every angle in (-pi, pi) has a tangent; a = pi itself (t = infinity) is not representable
/// (use the exact-matrix overloads, e.g. Q = Rz(pi) = diag(-1, -1, 1), where needed).

#include <cstdint>
#include <utility>
#include <vector>

#include "geometry/exact/exact_line.hpp"
#include "geometry/mechanism.hpp"
#include "geometry/orientation.hpp"
#include "geometry/pose.hpp"

namespace pmloci::geometry::exact {

/// A rational pose: position p of C [m], fixed frame, and the half-angle tangents of the
/// standard Euler angles (1.1).
struct ExactPose {
  ExactVector3 position = ExactVector3::Zero();
  Rational tan_half_phi = 0;
  Rational tan_half_theta = 0;
  Rational tan_half_psi = 0;
};

/// (cos a, sin a) = ((1 - t^2) / (1 + t^2), 2 t / (1 + t^2)) of a = 2 atan(t).
std::pair<Rational, Rational> cos_sin_from_half_tangent(const Rational& t);

/// The exact rotation Q = Rz(phi) Rx(theta) Ry(psi) of the pose (eq. (1.1), built with
/// rotation_from_euler_cs()). Exactly orthogonal with determinant 1.
ExactMatrix3 exact_rotation(const ExactPose& pose);

/// The double pose nearest to `pose`: p and Q rounded entry by entry to the nearest double, so
/// Q is orthogonal to within one unit in the last place.
Pose to_pose(const ExactPose& pose);

/// The Euler angles (1.1) of the pose [rad], a = 2 atan(t), rounded to double.
EulerAngles euler_angles(const ExactPose& pose);

/// The rational p / q with 1 <= q <= `denominator_bound` nearest to x (best rational
/// approximation, from the continued fraction of the exact binary value of x, with the last
/// semiconvergent). Error bound: |x - p/q| <= 1 / (2 N) for N = denominator_bound, since
/// round(x N) / N is a candidate; usually far smaller (about 1 / q^2).
/// @throws std::invalid_argument if x is not finite or denominator_bound < 1.
Rational nearest_rational(double x, std::int64_t denominator_bound);

/// The exact pose nearest to `pose` with denominators at most N = `denominator_bound`: each
/// coordinate of p [m] and each half-angle tangent tan(a / 2) of the standard Euler angles of Q
/// (euler_from_rotation(), whose gimbal-lock convention applies) is replaced by
/// nearest_rational(). Errors: |dp_k| <= 1 / (2 N) [m] per coordinate and, since
/// da = 2 dt / (1 + t^2), |da| <= 1 / N [rad] per angle.
/// @throws std::invalid_argument if Q is not a rotation or denominator_bound < 1.
ExactPose nearest_exact_pose(const Pose& pose, std::int64_t denominator_bound);

/// exact_actuated_line_basis() at an exact pose (moments about O, rows in the order of
/// actuated_joints()). @throws std::invalid_argument for an actuation without polynomial basis.
std::vector<ExactLine> exact_actuated_line_basis(const Mechanism& m, const ExactPose& pose);

}  // namespace pmloci::geometry::exact
