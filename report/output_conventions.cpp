#include "report/output_conventions.hpp"

#include <cmath>

namespace pmloci::report {

namespace g = pmloci::geometry;

namespace {

constexpr const char* kPoseColumns[6] = {"x", "y", "z", "phi", "theta", "psi"};

}  // namespace

Eigen::Matrix3d rotation_from_angles(const g::EulerAngles& angles, EulerConvention euler) {
  return euler == EulerConvention::modified ? g::rotation_from_modified_euler(angles)
                                            : g::rotation_from_euler(angles);
}

std::array<double, 6> values_from_pose(const g::Pose& pose, const g::Units& units,
                                       EulerConvention euler) {
  const g::EulerAngles e = euler == EulerConvention::modified
                               ? g::modified_euler_from_rotation(pose.Q).angles
                               : g::euler_from_rotation(pose.Q).angles;
  return {out_length(pose.p.x(), units), out_length(pose.p.y(), units),
          out_length(pose.p.z(), units), out_angle(e.phi, units),
          out_angle(e.theta, units),     out_angle(e.psi, units)};
}

double out_length(double metres, const g::Units& units) {
  return metres / g::metres_per(units.length);
}

double out_angle(double radians, const g::Units& units) {
  return radians / g::radians_per(units.angle);
}

double in_length(double value, const g::Units& units) {
  return value * g::metres_per(units.length);
}

double in_angle(double value, const g::Units& units) { return value * g::radians_per(units.angle); }

std::string length_name(const g::Units& units) { return g::to_string(units.length); }

std::string angle_name(const g::Units& units) { return g::to_string(units.angle); }

std::string unit_power(const std::string& unit, int power) {
  if (power == 0) return "1";
  if (power == 1) return unit;
  return unit + "^" + std::to_string(power);
}

std::string joint_label(int leg, g::Joint joint) {
  const std::string i = std::to_string(leg + 1);
  switch (joint) {
    case g::Joint::theta1:
      return "theta_" + i + "1";
    case g::Joint::theta2:
      return "theta_" + i + "2";
    case g::Joint::theta3:
      return "theta_" + i + "3";
    case g::Joint::delta_theta3:
      return "dtheta_" + i + "3";
  }
  return "?";
}

std::vector<std::string> actuated_labels(const g::Mechanism& m) {
  std::vector<std::string> labels;
  for (const g::ActuatedJoint& a : g::actuated_joints(m)) {
    labels.push_back(joint_label(a.leg, a.joint));
  }
  return labels;
}

std::string euler_description(EulerConvention euler) {
  return euler == EulerConvention::modified ? "modified (3.17) Q = Rz(phi) Ry(theta) Rz(psi - phi)"
                                            : "standard (1.1) Q = Rz(phi) Rx(theta) Ry(psi)";
}

std::string euler_name(EulerConvention euler) {
  return euler == EulerConvention::modified ? "modified" : "standard";
}

Json pose_json(const std::array<double, 6>& values) {
  Json j;
  for (std::size_t k = 0; k < 6; ++k) j[kPoseColumns[k]] = values[k];
  return j;
}

std::string ik_reason(const g::InverseKinematics& ik) {
  if (ik.reachable || ik.failed_leg < 0 ||
      static_cast<std::size_t>(ik.failed_leg) >= ik.legs.size()) {
    return g::to_string(g::LegStatus::ok);
  }
  return g::to_string(ik.legs[static_cast<std::size_t>(ik.failed_leg)].status);
}

void add_reachability(Json& j, const g::InverseKinematics& ik) {
  j["reachable"] = ik.reachable;
  if (ik.reachable || ik.failed_leg < 0) {
    j["failed_leg"] = nullptr;
  } else {
    j["failed_leg"] = ik.failed_leg + 1;
  }
  j["reason"] = ik_reason(ik);
}

int direction_length_exponent(g::Joint joint) {
  return joint == g::Joint::theta1 || joint == g::Joint::delta_theta3 ? 1 : 0;
}

namespace {

int sum_of_exponents(const std::vector<g::ActuatedJoint>& rows) {
  int sum = 0;
  for (const g::ActuatedJoint& a : rows) sum += direction_length_exponent(a.joint);
  return sum;
}

}  // namespace

double det_A_factor(const std::vector<g::ActuatedJoint>& rows, const g::Units& units) {
  const double mpl = g::metres_per(units.length);
  return std::pow(mpl, -(sum_of_exponents(rows) + 3));
}

double det_B_factor(const std::vector<g::ActuatedJoint>& rows, const g::Units& units) {
  const double mpl = g::metres_per(units.length);
  return std::pow(mpl, -(sum_of_exponents(rows) + static_cast<int>(rows.size())));
}

double det_J_factor(const g::Units& units) {
  return std::pow(g::metres_per(units.length) / g::radians_per(units.angle), 3);
}

std::string det_A_unit(const std::vector<g::ActuatedJoint>& rows, const g::Units& units) {
  return unit_power(length_name(units), sum_of_exponents(rows) + 3);
}

std::string det_B_unit(const std::vector<g::ActuatedJoint>& rows, const g::Units& units) {
  return unit_power(length_name(units), sum_of_exponents(rows) + static_cast<int>(rows.size()));
}

std::string det_J_unit(const g::Units& units) {
  return "(" + angle_name(units) + "/" + length_name(units) + ")^3";
}

Json json_header(const std::string& command, const std::string& mechanism_path,
                 const g::Mechanism& mechanism, const g::Units& units, EulerConvention euler) {
  Json j;
  j["pmloci_version"] = PMLOCI_VERSION;
  j["command"] = command;
  j["mechanism"] = {
      {"path", mechanism_path}, {"name", mechanism.name}, {"source", mechanism.source}};
  j["units"] = {{"length", length_name(units)}, {"angle", angle_name(units)}};
  j["euler"] = euler_description(euler);
  j["actuated_joints"] = actuated_labels(mechanism);
  return j;
}

}  // namespace pmloci::report
