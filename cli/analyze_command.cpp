/// \file analyze_command.cpp
/// `pmloci analyze`: inverse kinematics, det A, det J and the dexterity index over a fixed list
/// of poses of the workspace; writes DIR/analysis.json and prints a table.
///
/// The pose list (documented in --help): positions z in {200, 300, 400} mm above the base,
/// (x, y) in {(0, 0), (50, 0), (0, 50), (-50, -50)} mm, each at the orientations (standard Euler
/// angles (1.1)) (phi, theta, psi) = (15, 0, 0) deg and (10, 10, 10) deg; 24 poses. For the
/// prototype of Table 3.1 (leg lengths M_i between 180 and 540 mm) 21 of them are reachable; the
/// three others, at z = 200 mm with the tilted orientation, have leg 1 too short.
/// `--orientation` replaces the two orientations by one.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <iterator>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "geometry/jacobians.hpp"
#include "geometry/orientation.hpp"
#include "loci/shell_workspace.hpp"

namespace pmloci::cli {

namespace g = pmloci::geometry;
namespace fs = std::filesystem;

namespace {

struct AnalyzeOptions {
  std::string mechanism = PMLOCI_DATA_DIR "/mechanisms/prototype_table_3_1.json";
  std::string out = "pmloci-out";
  std::string orientation;
  std::string characteristic_length;
  CommonOptions common;
};

/// Heights z [m] of the pose list.
constexpr double kHeights[3] = {0.200, 0.300, 0.400};
/// Horizontal positions (x, y) [m] of the pose list.
constexpr double kPlanar[4][2] = {{0.0, 0.0}, {0.050, 0.0}, {0.0, 0.050}, {-0.050, -0.050}};
/// Orientations of the pose list: standard Euler angles (1.1) [deg].
constexpr double kOrientationsDeg[2][3] = {{15.0, 0.0, 0.0}, {10.0, 10.0, 10.0}};

struct AnalysisRow {
  std::array<double, 6> values{};
  g::InverseKinematics ik;
  double det_A = std::nan("");
  double det_J = std::nan("");
  double dexterity = std::nan("");
};

/// A pose of the list with its six numbers in the output units and convention.
struct ListedPose {
  g::Pose pose;
  std::array<double, 6> values{};
};

std::vector<ListedPose> pose_list(const AnalyzeOptions& options, const Context& context) {
  // Each orientation as a rotation and, when the output convention is its own, its nominal angles
  // (so that 15 deg is printed as 15, not as the round trip through the rotation matrix).
  struct Orientation {
    Eigen::Matrix3d Q;
    bool nominal = false;
    std::array<double, 3> angles{};
  };
  std::vector<Orientation> orientations;
  if (!options.orientation.empty()) {
    const OrientationInput o = parse_orientation(options.orientation, "--orientation", context);
    orientations.push_back({rotation_from_angles(o.angles, context.euler), true, o.given});
  } else {
    const double deg = M_PI / 180.0;
    for (const auto& o : kOrientationsDeg) {
      const g::EulerAngles e{o[0] * deg, o[1] * deg, o[2] * deg};
      orientations.push_back({g::rotation_from_euler(e),
                              context.euler == EulerConvention::standard,
                              {out_angle(e.phi, context.units), out_angle(e.theta, context.units),
                               out_angle(e.psi, context.units)}});
    }
  }
  std::vector<ListedPose> poses;
  for (double z : kHeights) {
    for (const auto& xy : kPlanar) {
      for (const Orientation& o : orientations) {
        ListedPose p;
        p.pose = g::Pose{Eigen::Vector3d(xy[0], xy[1], z), o.Q};
        p.values = values_from_pose(p.pose, context.units, context.euler);
        if (o.nominal) std::copy(o.angles.begin(), o.angles.end(), p.values.begin() + 3);
        poses.push_back(p);
      }
    }
  }
  return poses;
}

Json orientations_json(const std::vector<ListedPose>& poses, std::size_t count) {
  Json list = Json::array();
  for (std::size_t k = 0; k < count && k < poses.size(); ++k) {
    const std::array<double, 6>& v = poses[k].values;
    list.push_back({{"phi", v[3]}, {"theta", v[4]}, {"psi", v[5]}});
  }
  return list;
}

std::string format_number(double value, const char* format) {
  if (std::isnan(value)) return "-";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

std::string table(const Context& context, const std::vector<AnalysisRow>& rows,
                  const std::string& file) {
  const std::vector<g::ActuatedJoint> joints = g::actuated_joints(context.mechanism);
  const std::string len = length_name(context.units);
  const std::string ang = angle_name(context.units);
  std::string text;
  text += "pmloci analyze: " + context.mechanism.name + " (" + context.mechanism_path + ")\n";
  text +=
      "units: " + len + ", " + ang + "; Euler angles: " + euler_description(context.euler) + "\n";
  char line[512];
  std::snprintf(line, sizeof line, "%10s %10s %10s %10s %10s %10s  %-15s %18s %18s %10s\n",
                ("x[" + len + "]").c_str(), ("y[" + len + "]").c_str(), ("z[" + len + "]").c_str(),
                ("phi[" + ang + "]").c_str(), ("theta[" + ang + "]").c_str(),
                ("psi[" + ang + "]").c_str(), "reach",
                ("det_A[" + det_A_unit(joints, context.units) + "]").c_str(),
                ("det_J[" + det_J_unit(context.units) + "]").c_str(), "dexterity");
  text += line;
  int reachable = 0;
  for (const AnalysisRow& r : rows) {
    std::string reach = "yes";
    if (r.ik.reachable) {
      ++reachable;
    } else {
      reach = "leg " + std::to_string(r.ik.failed_leg + 1) + " " + ik_reason(r.ik);
    }
    std::snprintf(line, sizeof line,
                  "%10.4g %10.4g %10.4g %10.4g %10.4g %10.4g  %-15s %18s %18s %10s\n", r.values[0],
                  r.values[1], r.values[2], r.values[3], r.values[4], r.values[5], reach.c_str(),
                  format_number(r.det_A, "%.6g").c_str(), format_number(r.det_J, "%.6g").c_str(),
                  format_number(r.dexterity, "%.4f").c_str());
    text += line;
  }
  text += std::to_string(rows.size()) + " poses, " + std::to_string(reachable) +
          " reachable; written to " + file + "\n";
  return text;
}

void run_analyze(const AnalyzeOptions& options) {
  const Context context = make_context(options.mechanism, options.common);
  const double length = characteristic_length(options.characteristic_length, context);
  std::error_code ec;
  if (options.out.empty()) throw usage_error("--out: empty path; expected a directory");
  if (fs::exists(options.out, ec) && !fs::is_directory(options.out, ec)) {
    throw usage_error("--out: \"" + options.out +
                      "\" exists and is not a directory; expected a "
                      "directory (created if missing)");
  }
  const std::vector<ListedPose> poses = pose_list(options, context);
  const std::vector<g::ActuatedJoint> joints = g::actuated_joints(context.mechanism);

  std::vector<AnalysisRow> rows;
  for (const ListedPose& pose : poses) {
    AnalysisRow r;
    r.values = pose.values;
    r.ik = g::solve_ik(context.mechanism, pose.pose);
    if (r.ik.reachable) {
      const g::Jacobians jac = g::jacobians(context.mechanism, r.ik);
      r.det_A = jac.det_A * det_A_factor(joints, context.units);
      r.det_J = jac.det_J * det_J_factor(context.units);
      r.dexterity = g::dexterity(jac.J, length);
    }
    rows.push_back(r);
  }

  Json root = json_header("analyze", context);
  Json inputs;
  inputs["mechanism_path"] = context.mechanism_path;
  inputs["mechanism_name"] = context.mechanism.name;
  inputs["mechanism_source"] = context.mechanism.source;
  inputs["units"] = root["units"];
  inputs["euler"] = root["euler"];
  inputs["actuated_joints"] = root["actuated_joints"];
  inputs["characteristic_length"] = out_length(length, context.units);
  inputs["pmloci_version"] = PMLOCI_VERSION;
  inputs["pose_list"] =
      "z in {200, 300, 400} mm, (x, y) in {(0, 0), (50, 0), (0, 50), (-50, -50)} mm, at each "
      "orientation listed";
  // The orientations vary fastest in the list: the first poses carry each orientation once.
  inputs["orientations"] =
      orientations_json(poses, options.orientation.empty() ? std::size(kOrientationsDeg) : 1);
  root["inputs"] = inputs;
  root["det_units"] = {{"det_A", det_A_unit(joints, context.units)},
                       {"det_J", det_J_unit(context.units)},
                       {"dexterity", "1"}};
  Json list = Json::array();
  int reachable = 0;
  for (const AnalysisRow& r : rows) {
    Json p;
    p["pose"] = pose_json(r.values);
    add_reachability(p, r.ik);
    if (r.ik.reachable) ++reachable;
    p["det_A"] = r.ik.reachable ? Json(r.det_A) : Json(nullptr);
    p["det_J"] = r.ik.reachable ? Json(r.det_J) : Json(nullptr);
    p["dexterity"] = r.ik.reachable ? Json(r.dexterity) : Json(nullptr);
    list.push_back(p);
  }
  root["poses"] = list;
  root["summary"] = {{"poses", rows.size()}, {"reachable", reachable}};
  // Leg-length workspace (intersection of the spherical shells of (3.3), z > 0 of (3.8)) at each
  // orientation of the list.
  Json workspaces = Json::array();
  std::string workspace_text;
  const double volume_unit = std::pow(out_length(1.0, context.units), 3);
  const std::size_t orientation_count =
      options.orientation.empty() ? std::size(kOrientationsDeg) : 1;
  for (std::size_t k = 0; k < orientation_count && k < poses.size(); ++k) {
    const pmloci::loci::ShellVolume v = pmloci::loci::shell_volume(
        pmloci::loci::leg_shells(context.mechanism, poses[k].pose.Q), 1e-9, 0.0);
    const std::array<double, 6>& a = poses[k].values;
    workspaces.push_back({{"orientation", {{"phi", a[3]}, {"theta", a[4]}, {"psi", a[5]}}},
                          {"volume", v.volume * volume_unit},
                          {"error_estimate", v.error_estimate * volume_unit},
                          {"z_range", {out_length(v.z_min, context.units),
                                       out_length(v.z_max, context.units)}}});
    char line[256];
    std::snprintf(line, sizeof line,
                  "leg-length workspace at (%g, %g, %g) %s: volume %.6g %s^3 (+- %.1e), z > 0\n",
                  a[3], a[4], a[5], angle_name(context.units).c_str(), v.volume * volume_unit,
                  length_name(context.units).c_str(), v.error_estimate * volume_unit);
    workspace_text += line;
  }
  root["leg_length_workspace"] = {
      {"definition", "intersection of the shells r_in <= |p - (p_i0 - Q b_i)| <= r_out of (3.3) "
                     "over all legs, z > 0 (3.8); volume by adaptive Gauss-Kronrod over z-sections "
                     "bounded by exact circular arcs"},
      {"volume_unit", length_name(context.units) + "^3"},
      {"orientations", workspaces}};

  fs::create_directories(options.out, ec);
  if (ec) {
    throw runtime_failure("--out: cannot create directory \"" + options.out +
                          "\": " + ec.message());
  }
  const std::string file = (fs::path(options.out) / "analysis.json").string();
  write_file_atomically(file, root.dump(2) + "\n");
  std::cout << table(context, rows, file) << workspace_text;
  std::cout.flush();
  if (!std::cout) throw runtime_failure("stdout: write failed");
}

}  // namespace

void add_analyze_command(CLI::App& app) {
  auto options = std::make_shared<AnalyzeOptions>();
  CLI::App* sub = app.add_subcommand(
      "analyze", "IK, det A, det J and dexterity over a fixed list of workspace poses");
  sub->footer(
      "Analyses a fixed list of 24 poses of the workspace: z in {200, 300, 400} mm, (x, y) in "
      "{(0,0), (50,0), (0,50), (-50,-50)} mm, orientations (standard Euler angles (1.1)) "
      "(15,0,0) and (10,10,10) deg. For each pose: reachable or not (IK), det_A, det_J and the "
      "dexterity index. Writes DIR/analysis.json (inputs, units, per-pose results) and prints a "
      "table. Without a mechanism file it uses the prototype of Table 3.1.");
  sub->add_option("MECH.json", options->mechanism,
                  "Mechanism description file (JSON, format in data/README.md; lengths and "
                  "angles in the units the file declares)")
      ->capture_default_str();
  sub->add_option("--out", options->out,
                  "Output directory (created if missing); receives analysis.json, numbers in the "
                  "--units units")
      ->capture_default_str();
  sub->add_option("--orientation", options->orientation,
                  "One orientation phi,theta,psi in the angle unit (--euler convention) that "
                  "replaces the two default orientations");
  add_characteristic_length_option(*sub, options->characteristic_length);
  add_model_options(*sub, options->common);
  sub->callback([options]() { run_analyze(*options); });
}

}  // namespace pmloci::cli
