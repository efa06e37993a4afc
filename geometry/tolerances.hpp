#pragma once
/// \file tolerances.hpp
/// Every floating-point tolerance of pmloci::geometry, named and documented. Internal units are
/// metres and radians (see units.hpp). Decisions that must be exact are not taken with these.

namespace pmloci::geometry {

/// Horizontal distance [m] between P_i5 and the vertical axis through P_i0 below which
/// theta_i1 is treated as undefined (eq. (2.5)/(4.24): P_i5 exactly above P_i0). 1 nm.
inline constexpr double kAboveBaseTolerance = 1e-9;

/// Relative tolerance on |cos(Delta theta_i3)| - 1 within which a leg is treated as exactly
/// stretched or folded (eq. (2.9)); values beyond it are unreachable.
inline constexpr double kStretchTolerance = 1e-12;

/// Norm below which a unit vector or a quaternion cannot be normalised.
inline constexpr double kNormalisationTolerance = 1e-12;

/// |cos(theta)| below which the standard Euler angles (1.1) are at their gimbal lock
/// (theta = +-pi/2), and |sin(theta)| below which the modified Euler angles (3.17) are at
/// theirs (theta = 0 or pi). Inside this band the free angle is fixed by convention.
inline constexpr double kEulerSingularTolerance = 1e-12;

/// Inverse condition number of the (dimensionally homogeneous) Jacobian below which Newton's
/// forward kinematics stops with status `singular` instead of taking a step.
inline constexpr double kFkSingularInverseCondition = 1e-10;

/// Distance [m] below which two attachment points of a mechanism file are coincident.
inline constexpr double kCoincidentPointTolerance = 1e-9;

/// Tolerance on | |v| - 1 | for a cone axis given in a file (it is normalised after the check).
inline constexpr double kUnitVectorTolerance = 1e-3;

}  // namespace pmloci::geometry
