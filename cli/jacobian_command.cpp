/// \file jacobian_command.cpp
/// `pmloci jacobian`: the Jacobians of section 2.2 and chapter 4 at one or more poses.
///
/// Units of the output (L = length unit, ANG = angle unit): theta_dot = J [p_dot; omega], so the
/// columns vx, vy, vz of J are in ANG/L and the columns wx, wy, wz in ANG/ANG. Row k of A has the
/// direction w of the k-th actuated joint's line in L^e and its moment in L^(e+1), B_k is in
/// L^(e+1), where e = 1 for theta1 (w = u_i) and delta_theta3 (w = s_i) and e = 0 for theta2 and
/// theta3 (unit vectors); the Plücker lines have the same units as the rows of A.

#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/output_files.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "geometry/jacobians.hpp"
#include "geometry/units.hpp"

namespace pmloci::cli {

namespace g = pmloci::geometry;

namespace {

struct JacobianOptions {
  std::string mechanism;
  std::string pose;
  std::string poses_file;
  std::string characteristic_length;
  CommonOptions common;
};

constexpr const char* kJColumns[6] = {"vx", "vy", "vz", "wx", "wy", "wz"};
constexpr const char* kAColumns[6] = {"dx", "dy", "dz", "mx", "my", "mz"};

/// A passive-joint Jacobian of the thesis (J_1p of eq. (4.22), J_2p of eq. (4.48)).
struct PassiveJacobian {
  std::string name;
  g::Joint joint;
  std::vector<std::string> rows;
  g::JacobianMatrix matrix;
};

/// Results at one pose, already in the output units.
struct PoseResult {
  g::InverseKinematics ik;
  std::vector<std::string> rows;
  std::vector<int> exponents;  // direction_length_exponent() of each row
  g::JacobianMatrix J, A;
  Eigen::VectorXd B;
  std::vector<g::PluckerLine> lines;
  double det_A = 0.0, det_B = 0.0, det_J = 0.0, dexterity = 0.0;
  std::vector<PassiveJacobian> passive;
};

/// J (or a passive Jacobian) from SI to ANG/L (columns vx..vz) and ANG/ANG (columns wx..wz).
g::JacobianMatrix convert_rates(const g::JacobianMatrix& m, const g::Units& units) {
  g::JacobianMatrix out = m;
  out.leftCols<3>() *= g::metres_per(units.length) / g::radians_per(units.angle);
  return out;
}

bool leg_actuates(const g::Mechanism& m, g::Joint joint) {
  for (const g::Leg& leg : m.legs) {
    for (g::Joint j : leg.actuated) {
      if (j == joint) return true;
    }
  }
  return false;
}

PoseResult compute(const Context& context, const PoseInput& input, double length) {
  const g::Mechanism& m = context.mechanism;
  const g::Units& units = context.units;
  PoseResult r;
  r.ik = g::solve_ik(m, input.pose);
  if (!r.ik.reachable) return r;
  const g::Jacobians jac = g::jacobians(m, r.ik);
  const double mpl = g::metres_per(units.length);

  r.J = convert_rates(jac.J, units);
  r.A = jac.A;
  r.B = jac.B;
  r.lines = jac.lines;
  for (std::size_t k = 0; k < jac.rows.size(); ++k) {
    const g::ActuatedJoint& a = jac.rows[k];
    const int e = direction_length_exponent(a.joint);
    const double direction_scale = std::pow(mpl, -e);
    const double moment_scale = std::pow(mpl, -(e + 1));
    const auto row = static_cast<Eigen::Index>(k);
    r.rows.push_back(joint_label(a.leg, a.joint));
    r.exponents.push_back(e);
    r.A.block<1, 3>(row, 0) *= direction_scale;
    r.A.block<1, 3>(row, 3) *= moment_scale;
    r.B[row] *= moment_scale;
    if (k < r.lines.size()) {
      r.lines[k].direction *= direction_scale;
      r.lines[k].moment *= moment_scale;
    }
  }
  r.det_A = jac.det_A * det_A_factor(jac.rows, units);
  r.det_B = jac.det_B * det_B_factor(jac.rows, units);
  r.det_J = jac.det_J * det_J_factor(units);
  r.dexterity = g::dexterity(jac.J, length);

  // Passive Jacobians of the thesis's two cases: J_1p when theta1 is passive in every leg
  // (case 1, eq. (4.22)), J_2p when theta3 is passive in every leg (case 2, eq. (4.48)).
  const struct {
    const char* name;
    g::Joint joint;
  } candidates[2] = {{"J_1p", g::Joint::theta1}, {"J_2p", g::Joint::theta3}};
  for (const auto& c : candidates) {
    if (leg_actuates(m, c.joint)) continue;
    PassiveJacobian p;
    p.name = c.name;
    p.joint = c.joint;
    for (std::size_t i = 0; i < m.legs.size(); ++i) {
      if (!m.legs[i].actuated.empty()) p.rows.push_back(joint_label(static_cast<int>(i), c.joint));
    }
    p.matrix = convert_rates(g::passive_jacobian(m, r.ik, c.joint), units);
    r.passive.push_back(p);
  }
  return r;
}

Json matrix_json(const g::JacobianMatrix& m) {
  Json rows = Json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    Json row = Json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

Json vector_json(const Eigen::Ref<const Eigen::VectorXd>& v) {
  Json out = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v[i]);
  return out;
}

Json units_json(const Context& context) {
  const std::vector<g::ActuatedJoint> rows = g::actuated_joints(context.mechanism);
  const std::string len = length_name(context.units);
  const std::string ang = angle_name(context.units);
  Json a_rows = Json::array();
  Json b = Json::array();
  for (const g::ActuatedJoint& a : rows) {
    const int e = direction_length_exponent(a.joint);
    a_rows.push_back({{"direction", unit_power(len, e)}, {"moment", unit_power(len, e + 1)}});
    b.push_back(unit_power(len, e + 1));
  }
  Json u;
  u["J"] = {{"vx,vy,vz", ang + "/" + len}, {"wx,wy,wz", ang + "/" + ang}};
  u["A_rows"] = a_rows;
  u["B"] = b;
  u["lines"] = "as the rows of A (moments about O)";
  u["passive"] = u["J"];
  u["det_A"] = det_A_unit(rows, context.units);
  u["det_B"] = det_B_unit(rows, context.units);
  u["det_J"] = det_J_unit(context.units);
  u["dexterity"] = "1";
  return u;
}

/// The JSON object of one pose's results.
Json pose_result_json(const PoseInput& pose, const PoseResult& r) {
  Json p;
  p["pose"] = pose_json(pose.values);
  add_reachability(p, r.ik);
  if (r.ik.reachable) {
    p["rows"] = r.rows;
    p["J"] = matrix_json(r.J);
    p["A"] = matrix_json(r.A);
    p["B"] = vector_json(r.B);
    p["det_A"] = r.det_A;
    p["det_B"] = r.det_B;
    p["det_J"] = r.det_J;
    p["dexterity"] = r.dexterity;
    Json lines = Json::array();
    for (std::size_t k = 0; k < r.lines.size(); ++k) {
      lines.push_back({{"joint", k < r.rows.size() ? r.rows[k] : std::string()},
                       {"direction", vector_json(r.lines[k].direction)},
                       {"moment", vector_json(r.lines[k].moment)}});
    }
    p["lines"] = lines;
    Json passive = Json::array();
    for (const PassiveJacobian& j : r.passive) {
      passive.push_back({{"name", j.name},
                         {"joint", g::to_string(j.joint)},
                         {"rows", j.rows},
                         {"matrix", matrix_json(j.matrix)}});
    }
    p["passive"] = passive;
  }
  return p;
}

/// `text` (a dump with indent 2) with every line after the first indented by `spaces`.
std::string indented(const std::string& text, int spaces) {
  const std::string pad(static_cast<std::size_t>(spaces), ' ');
  std::string out;
  out.reserve(text.size() + text.size() / 8);
  for (const char c : text) {
    out += c;
    if (c == '\n') out += pad;
  }
  return out;
}

/// The CSV header line.
std::string csv_header(const Context& context) {
  const std::vector<g::ActuatedJoint> rows = g::actuated_joints(context.mechanism);
  const std::string len = length_name(context.units);
  const std::string ang = angle_name(context.units);
  const auto bracket = [](const std::string& unit) { return "[" + unit + "]"; };
  std::vector<std::string> header = pose_csv_columns(context.units);
  for (const char* c : {"reachable", "failed_leg", "reason"}) header.emplace_back(c);
  header.push_back("det_A" + bracket(det_A_unit(rows, context.units)));
  header.push_back("det_B" + bracket(det_B_unit(rows, context.units)));
  header.push_back("det_J" + bracket(det_J_unit(context.units)));
  header.emplace_back("dexterity[1]");
  for (const g::ActuatedJoint& a : rows) {
    for (int c = 0; c < 6; ++c) {
      header.push_back("J." + joint_label(a.leg, a.joint) + "." + kJColumns[c] +
                       bracket(ang + "/" + (c < 3 ? len : ang)));
    }
  }
  for (const g::ActuatedJoint& a : rows) {
    const int e = direction_length_exponent(a.joint);
    for (int c = 0; c < 6; ++c) {
      header.push_back("A." + joint_label(a.leg, a.joint) + "." + kAColumns[c] +
                       bracket(unit_power(len, c < 3 ? e : e + 1)));
    }
  }
  for (const g::ActuatedJoint& a : rows) {
    header.push_back("B." + joint_label(a.leg, a.joint) +
                     bracket(unit_power(len, direction_length_exponent(a.joint) + 1)));
  }
  return csv_line(header);
}

/// The CSV line of one pose's results.
std::string csv_row(const PoseInput& pose, const PoseResult& r, std::size_t n_rows) {
  std::vector<std::string> row;
  for (double v : pose.values) row.push_back(csv_number(v));
  for (const std::string& field : reachability_csv(r.ik)) row.push_back(field);
  const std::size_t value_count = 4 + 13 * n_rows;
  if (!r.ik.reachable) {
    row.insert(row.end(), value_count, "");
  } else {
    for (double v : {r.det_A, r.det_B, r.det_J, r.dexterity}) row.push_back(csv_number(v));
    for (const g::JacobianMatrix* m : {&r.J, &r.A}) {
      for (Eigen::Index i = 0; i < m->rows(); ++i) {
        for (Eigen::Index j = 0; j < 6; ++j) row.push_back(csv_number((*m)(i, j)));
      }
    }
    for (Eigen::Index i = 0; i < r.B.size(); ++i) row.push_back(csv_number(r.B[i]));
  }
  return csv_line(row);
}

/// Computes and writes the results pose by pose: the memory does not depend on the number of
/// poses. A --poses file is checked completely first (a pass that stores nothing), so that bad
/// input never leaves a partial output, not even on stdout. The JSON text is that of one
/// document {header..., "poses": [...]} dumped with indent 2.
void run_jacobian(const JacobianOptions& options) {
  const Context context = make_context(options.mechanism, options.common);
  const double length = characteristic_length(options.characteristic_length, context);
  const bool csv = context.format == OutputFormat::csv;
  const std::size_t n_rows = g::actuated_joints(context.mechanism).size();
  std::vector<PoseInput> single;
  if (options.poses_file.empty()) {
    single = poses_from_options(options.pose, options.poses_file, context);
  } else {
    if (!options.pose.empty()) poses_from_options(options.pose, options.poses_file, context);
    for_each_pose_csv(options.poses_file, context.units, context.euler, [](const PoseInput&) {});
  }
  OutputFile out(context.output.empty() ? "-" : context.output, "--output");
  if (csv) {
    out.write(csv_header(context));
  } else {
    Json root = json_header("jacobian", context);
    root["characteristic_length"] = out_length(length, context.units);
    root["matrix_units"] = units_json(context);
    std::string head = root.dump(2);
    head.erase(head.size() - 2);  // "\n}"
    out.write(head + ",\n  \"poses\": [");
  }
  bool first = true;
  const auto emit = [&](const PoseInput& pose) {
    const PoseResult r = compute(context, pose, length);
    if (csv) {
      out.write(csv_row(pose, r, n_rows));
    } else {
      out.write(std::string(first ? "\n    " : ",\n    ") +
                indented(pose_result_json(pose, r).dump(2), 4));
    }
    first = false;
  };
  if (options.poses_file.empty()) {
    for (const PoseInput& p : single) emit(p);
  } else {
    for_each_pose_csv(options.poses_file, context.units, context.euler, emit);
  }
  if (!csv) out.write("\n  ]\n}\n");
  out.commit();
}

}  // namespace

void add_jacobian_command(CLI::App& app) {
  auto options = std::make_shared<JacobianOptions>();
  CLI::App* sub = app.add_subcommand(
      "jacobian", "Jacobians J, A, B, determinants, dexterity, Plücker lines at one or more poses");
  sub->footer(
      "Jacobians by virtual work (thesis, section 2.2; chapter 4) at one pose (--pose) or at "
      "every pose of a CSV file (--poses): J (theta_dot = J [p_dot; omega], rows named theta_12 "
      "= leg 1, theta2, ...; columns vx,vy,vz in ANG/LEN and wx,wy,wz in ANG/ANG), the "
      "denominator-free A and diag B (J = -B^-1 A), det_A, det_B, det_J, the dexterity index "
      "(inverse condition number of J made homogeneous by --characteristic-length), the Plücker "
      "lines of the actuated joints (direction, moment about O) and the passive Jacobians J_1p "
      "(no leg actuates theta1) and J_2p (no leg actuates theta3). The units of every block are "
      "listed under \"matrix_units\" in the JSON output. CSV: one row per pose with the "
      "determinants, dexterity, J, A and B. An unreachable pose is a result (exit code 0).");
  add_mechanism_argument(*sub, options->mechanism, true);
  add_pose_options(*sub, options->pose, options->poses_file);
  add_characteristic_length_option(*sub, options->characteristic_length);
  add_model_options(*sub, options->common);
  add_output_options(*sub, options->common);
  sub->callback([options]() { run_jacobian(*options); });
}

}  // namespace pmloci::cli
