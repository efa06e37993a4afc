#pragma once
/// \file output_conventions.hpp
/// The conventions of every pmloci output (the tool's and the report's): units of lengths,
/// angles and determinants, the Euler-angle conventions of poses, joint labels and the JSON
/// fields of a pose and its reachability. Lengths are metres and angles radians inside pmloci;
/// outputs are in the units the user chose (default: the mechanism file's).

#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "geometry/inverse_kinematics.hpp"
#include "geometry/mechanism.hpp"
#include "geometry/orientation.hpp"
#include "geometry/pose.hpp"
#include "geometry/units.hpp"

namespace pmloci::report {

using Json = nlohmann::ordered_json;

/// Euler-angle convention of poses in inputs and outputs.
enum class EulerConvention {
  standard,  ///< eq. (1.1): Q = Rz(phi) Rx(theta) Ry(psi)
  modified,  ///< eq. (3.17): Q = Rz(phi) Ry(theta) Rz(psi - phi)
};

/// Rotation of three Euler angles [rad] in `euler` (eq. (1.1) or (3.17)).
Eigen::Matrix3d rotation_from_angles(const geometry::EulerAngles& angles, EulerConvention euler);

/// The six numbers x, y, z [length unit], phi, theta, psi [angle unit] of `pose` in `euler`.
std::array<double, 6> values_from_pose(const geometry::Pose& pose, const geometry::Units& units,
                                       EulerConvention euler);

/// Length [m] -> length unit of `units`.
double out_length(double metres, const geometry::Units& units);
/// Angle [rad] -> angle unit of `units`.
double out_angle(double radians, const geometry::Units& units);
/// Length in the length unit of `units` -> [m].
double in_length(double value, const geometry::Units& units);
/// Angle in the angle unit of `units` -> [rad].
double in_angle(double value, const geometry::Units& units);

/// "mm", "m", "deg" or "rad" of `units`.
std::string length_name(const geometry::Units& units);
std::string angle_name(const geometry::Units& units);
/// Unit name raised to a power: "1" for 0, "mm" for 1, "mm^3" otherwise.
std::string unit_power(const std::string& unit, int power);

/// Joint label of the thesis, leg 1-based: "theta_12" (leg 1, theta2), "dtheta_13" (leg 1,
/// delta_theta3). @param leg leg index, 0-based.
std::string joint_label(int leg, geometry::Joint joint);
/// Labels of the actuated joints of `m` in the order of actuated_joints().
std::vector<std::string> actuated_labels(const geometry::Mechanism& m);

/// Description of the Euler convention written into every JSON output.
std::string euler_description(EulerConvention euler);
/// Name of the convention: "standard" or "modified".
std::string euler_name(EulerConvention euler);

/// {"pmloci_version", "command", "mechanism": {path, name, source}, "units", "euler",
/// "actuated_joints"}: the fields at the top of every JSON output of subcommand `command`.
Json json_header(const std::string& command, const std::string& mechanism_path,
                 const geometry::Mechanism& mechanism, const geometry::Units& units,
                 EulerConvention euler);

/// The pose as a JSON object {x, y, z, phi, theta, psi}.
Json pose_json(const std::array<double, 6>& values);

/// Status text of the failing leg of an IK solution ("ok" if reachable).
std::string ik_reason(const geometry::InverseKinematics& ik);

/// Sets "reachable", "failed_leg" (1-based leg number, null if reachable) and "reason" (the
/// failing leg's LegStatus: "ok", "too_short", "too_long", "above_base") in `j`.
void add_reachability(Json& j, const geometry::InverseKinematics& ik);

/// Exponent of the length unit in the direction w of the line of `joint` (jacobians.hpp): 1 for
/// theta1 (w = u_i) and delta_theta3 (w = s_i), 0 for theta2 and theta3 (unit vectors). Row k of
/// A then has the length dimension e in its direction and e + 1 in its moment, and B_k has e + 1.
int direction_length_exponent(geometry::Joint joint);

/// Factors that convert the determinants of jacobians() (SI units) into `units`.
double det_A_factor(const std::vector<geometry::ActuatedJoint>& rows, const geometry::Units& units);
double det_B_factor(const std::vector<geometry::ActuatedJoint>& rows, const geometry::Units& units);
double det_J_factor(const geometry::Units& units);
/// Unit names of the determinants, e.g. "mm^3", "mm^6", "(deg/mm)^3".
std::string det_A_unit(const std::vector<geometry::ActuatedJoint>& rows,
                       const geometry::Units& units);
std::string det_B_unit(const std::vector<geometry::ActuatedJoint>& rows,
                       const geometry::Units& units);
std::string det_J_unit(const geometry::Units& units);

}  // namespace pmloci::report
