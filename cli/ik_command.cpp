/// \file ik_command.cpp
/// `pmloci ik`: inverse kinematics of every leg at one or more poses (thesis, section 2.1).

#include <memory>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "geometry/inverse_kinematics.hpp"

namespace pmloci::cli {

namespace g = pmloci::geometry;

namespace {

struct IkOptions {
  std::string mechanism;
  std::string pose;
  std::string poses_file;
  CommonOptions common;
};

/// Leg joint angles, in output order, with their JSON and CSV names.
struct LegAngleField {
  const char* name;
  g::Joint joint;
};
constexpr LegAngleField kLegAngles[4] = {{"theta1", g::Joint::theta1},
                                         {"theta2", g::Joint::theta2},
                                         {"theta3", g::Joint::theta3},
                                         {"delta_theta3", g::Joint::delta_theta3}};

Json leg_json(const g::LegKinematics& k, int leg, const g::Units& units) {
  Json j;
  j["leg"] = leg + 1;
  j["status"] = g::to_string(k.status);
  const bool ok = k.status == g::LegStatus::ok;
  for (const LegAngleField& f : kLegAngles) {
    if (ok) {
      j[f.name] = out_angle(g::joint_value(k, f.joint), units);
    } else {
      j[f.name] = nullptr;
    }
  }
  j["M"] = out_length(k.M, units);
  j["rho"] = out_length(k.rho, units);
  return j;
}

std::string json_output(const Context& context, const std::vector<PoseInput>& poses,
                        const std::vector<g::InverseKinematics>& results) {
  Json root = json_header("ik", context);
  Json list = Json::array();
  for (std::size_t n = 0; n < poses.size(); ++n) {
    const g::InverseKinematics& ik = results[n];
    Json p;
    p["pose"] = pose_json(poses[n].values);
    add_reachability(p, ik);
    Json legs = Json::array();
    for (std::size_t i = 0; i < ik.legs.size(); ++i) {
      legs.push_back(leg_json(ik.legs[i], static_cast<int>(i), context.units));
    }
    p["legs"] = legs;
    if (ik.reachable) {
      Json actuated = Json::array();
      for (Eigen::Index k = 0; k < ik.actuated.size(); ++k) {
        actuated.push_back(out_angle(ik.actuated[k], context.units));
      }
      p["actuated"] = actuated;
    } else {
      p["actuated"] = nullptr;
    }
    list.push_back(p);
  }
  root["poses"] = list;
  return root.dump(2) + "\n";
}

std::string csv_output(const Context& context, const std::vector<PoseInput>& poses,
                       const std::vector<g::InverseKinematics>& results) {
  const std::string len = "[" + length_name(context.units) + "]";
  const std::string ang = "[" + angle_name(context.units) + "]";
  const std::vector<std::string> labels = actuated_labels(context.mechanism);
  const std::size_t leg_count = context.mechanism.legs.size();

  std::vector<std::string> header = pose_csv_columns(context.units);
  for (const char* c : {"reachable", "failed_leg", "reason"}) header.emplace_back(c);
  for (const std::string& label : labels) header.push_back(label + ang);
  for (std::size_t i = 0; i < leg_count; ++i) {
    const std::string prefix = "leg" + std::to_string(i + 1) + ".";
    header.push_back(prefix + "status");
    for (const LegAngleField& f : kLegAngles) header.push_back(prefix + f.name + ang);
    header.push_back(prefix + "M" + len);
    header.push_back(prefix + "rho" + len);
  }
  std::string text = csv_line(header);

  for (std::size_t n = 0; n < poses.size(); ++n) {
    const g::InverseKinematics& ik = results[n];
    std::vector<std::string> row;
    for (double v : poses[n].values) row.push_back(csv_number(v));
    for (const std::string& field : reachability_csv(ik)) row.push_back(field);
    for (std::size_t k = 0; k < labels.size(); ++k) {
      const bool valid = ik.reachable && static_cast<Eigen::Index>(k) < ik.actuated.size();
      row.push_back(
          valid ? csv_number(out_angle(ik.actuated[static_cast<Eigen::Index>(k)], context.units))
                : "");
    }
    for (std::size_t i = 0; i < leg_count; ++i) {
      if (i >= ik.legs.size()) {
        row.insert(row.end(), 7, "");
        continue;
      }
      const g::LegKinematics& k = ik.legs[i];
      const bool ok = k.status == g::LegStatus::ok;
      row.emplace_back(g::to_string(k.status));
      for (const LegAngleField& f : kLegAngles) {
        row.push_back(ok ? csv_number(out_angle(g::joint_value(k, f.joint), context.units)) : "");
      }
      row.push_back(csv_number(out_length(k.M, context.units)));
      row.push_back(csv_number(out_length(k.rho, context.units)));
    }
    text += csv_line(row);
  }
  return text;
}

void run_ik(const IkOptions& options) {
  const Context context = make_context(options.mechanism, options.common);
  const std::vector<PoseInput> poses =
      poses_from_options(options.pose, options.poses_file, context);
  std::vector<g::InverseKinematics> results;
  results.reserve(poses.size());
  for (const PoseInput& p : poses) results.push_back(g::solve_ik(context.mechanism, p.pose));
  write_output(context, context.format == OutputFormat::csv ? csv_output(context, poses, results)
                                                            : json_output(context, poses, results));
}

}  // namespace

void add_ik_command(CLI::App& app) {
  auto options = std::make_shared<IkOptions>();
  CLI::App* sub = app.add_subcommand("ik", "Inverse kinematics of every leg at one or more poses");
  sub->footer(
      "Inverse kinematics (thesis, section 2.1) at one pose (--pose) or at every pose of a CSV "
      "file (--poses). For each pose: reachable or not, the failing leg (numbered from 1) and its "
      "reason (too_short, too_long, above_base), per leg theta1, theta2, theta3, delta_theta3 "
      "(angle unit) and M, rho (length unit), and the actuated joint values in the order of the "
      "rows of J (theta_12 = leg 1, theta2; dtheta_13 = leg 1, delta_theta3). An unreachable pose "
      "is a result (exit code 0).");
  add_mechanism_argument(*sub, options->mechanism, true);
  add_pose_options(*sub, options->pose, options->poses_file);
  add_model_options(*sub, options->common);
  add_output_options(*sub, options->common);
  sub->callback([options]() { run_ik(*options); });
}

}  // namespace pmloci::cli
