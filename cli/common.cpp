#include "cli/common.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <system_error>

#include "cli/derive.hpp"
#include "cli/output_files.hpp"
#include "geometry/data_dir.hpp"
#include "geometry/mechanism_io.hpp"
#include "geometry/orientation.hpp"

namespace pmloci::cli {

namespace fs = std::filesystem;
namespace g = pmloci::geometry;

namespace {

constexpr const char* kPoseColumns[6] = {"x", "y", "z", "phi", "theta", "psi"};

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  const auto last = text.find_last_not_of(" \t\r\n");
  return text.substr(first, last - first + 1);
}

std::string in_quotes(const std::string& text) { return "\"" + text + "\""; }

std::string units_pair(const g::Units& units) {
  return length_name(units) + "," + angle_name(units);
}

/// Expected form of a pose, e.g. "x,y,z,phi,theta,psi in mm,deg".
std::string pose_form(const g::Units& units) {
  return "x,y,z,phi,theta,psi in " + units_pair(units);
}

/// Whether column `index` of a pose (0..5) is a length (x, y, z) rather than an angle.
bool is_length_column(std::size_t index) { return index < 3; }

}  // namespace

CliError usage_error(const std::string& message) { return CliError(kExitUsage, message); }

CliError runtime_failure(const std::string& message) { return CliError(kExitFailure, message); }

std::string default_data_file(const std::string& relative) {
  try {
    return (geometry::data_dir() / relative).string();
  } catch (const std::runtime_error&) {
    return "$PMLOCI_DATA_DIR/" + relative;
  }
}

std::string version_text() {
  try {
    return std::string(PMLOCI_VERSION) + " (data: " + geometry::data_dir().string() + ")";
  } catch (const std::runtime_error& e) {
    return std::string(PMLOCI_VERSION) + " (" + e.what() + ")";
  }
}

void add_model_options(CLI::App& app, CommonOptions& options) {
  app.add_option("--units", options.units,
                 "Units LEN,ANG of every input and output number: LEN is mm or m, ANG is deg or "
                 "rad (e.g. \"mm,deg\"). Default: the units of the mechanism file");
  app.add_option("--euler", options.euler,
                 "Euler-angle convention of the orientations (phi,theta,psi), in the angle unit: "
                 "standard = eq. (1.1) Q = Rz(phi) Rx(theta) Ry(psi); modified = eq. (3.17) "
                 "Q = Rz(phi) Ry(theta) Rz(psi - phi)")
      ->check(CLI::IsMember({"standard", "modified"}))
      ->capture_default_str();
  app.add_option("--actuation", options.actuation,
                 "Actuated joints of every actuated leg: a comma list of at most two of theta1, "
                 "theta2, theta3, delta_theta3 (angles, no unit), or case1 (= theta2,theta3) or "
                 "case2 (= theta1,delta_theta3). Default: as in the mechanism file");
}

void add_output_options(CLI::App& app, CommonOptions& options) {
  app.add_option("--format", options.format,
                 "Output format: json, or csv (one row per pose; the header names each column "
                 "with its unit, e.g. x[mm])")
      ->check(CLI::IsMember({"json", "csv"}))
      ->capture_default_str();
  app.add_option("--output", options.output,
                 "Output file, written atomically (numbers in the --units units); - or default: stdout");
}

Context make_context(const std::string& mechanism_path, const CommonOptions& options) {
  Context context;
  context.mechanism_path = mechanism_path;
  const std::string expected = "expected a mechanism JSON file (format: data/README.md)";
  std::error_code ec;
  if (mechanism_path.empty()) throw usage_error("mechanism file: empty path; " + expected);
  if (!fs::exists(mechanism_path, ec)) {
    throw usage_error(mechanism_path + ": mechanism file not found; " + expected);
  }
  if (fs::is_directory(mechanism_path, ec)) {
    throw usage_error(mechanism_path + ": is a directory; " + expected);
  }
  try {
    context.mechanism = g::load_mechanism(mechanism_path);
  } catch (const g::MechanismFileError& e) {
    throw usage_error(e.what());
  } catch (const std::invalid_argument& e) {
    throw usage_error(mechanism_path + ": " + e.what());
  }

  if (!options.actuation.empty()) {
    const std::vector<g::Joint> joints = parse_actuation(options.actuation);
    try {
      g::set_actuation(context.mechanism, joints);
    } catch (const std::invalid_argument& e) {
      throw usage_error("--actuation: " + std::string(e.what()) + "; got " +
                        in_quotes(options.actuation));
    }
  }

  context.units = options.units.empty() ? context.mechanism.file_units : parse_units(options.units);
  context.euler =
      options.euler == "modified" ? EulerConvention::modified : EulerConvention::standard;
  context.format = options.format == "csv" ? OutputFormat::csv : OutputFormat::json;
  context.output = options.output;
  if (!context.output.empty()) check_output_path(context.output, "--output");
  return context;
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> fields;
  std::string::size_type start = 0;
  while (true) {
    const auto end = text.find(separator, start);
    if (end == std::string::npos) {
      fields.push_back(trim(text.substr(start)));
      break;
    }
    fields.push_back(trim(text.substr(start, end - start)));
    start = end + 1;
  }
  return fields;
}

double parse_number(const std::string& text, const std::string& what, const std::string& expected) {
  const std::string t = trim(text);
  const auto fail = [&]() {
    return usage_error(what + ": expected " + expected + "; got " + in_quotes(text));
  };
  if (t.empty()) throw fail();
  char* end = nullptr;
  // Overflow gives +-HUGE_VAL, which the finiteness check rejects; underflow is a usable value.
  const double value = std::strtod(t.c_str(), &end);
  if (end == t.c_str() || *end != '\0' || !std::isfinite(value)) throw fail();
  return value;
}

g::Units parse_units(const std::string& text) {
  const auto fields = split(text, ',');
  const std::string expected =
      "--units: expected LEN,ANG with LEN one of mm, m and ANG one of deg, rad (e.g. \"mm,deg\"); "
      "got " +
      in_quotes(text);
  if (fields.size() != 2) throw usage_error(expected);
  g::Units units;
  try {
    units.length = g::parse_length_unit(fields[0]);
    units.angle = g::parse_angle_unit(fields[1]);
  } catch (const std::invalid_argument&) {
    throw usage_error(expected);
  }
  return units;
}

std::vector<g::Joint> parse_actuation(const std::string& text) {
  const std::string expected =
      "expected a comma list of at most two of theta1, theta2, theta3, delta_theta3, or case1 "
      "(= theta2,theta3) or case2 (= theta1,delta_theta3)";
  const std::string t = trim(text);
  if (t == "case1") return {g::Joint::theta2, g::Joint::theta3};
  if (t == "case2") return {g::Joint::theta1, g::Joint::delta_theta3};
  std::vector<g::Joint> joints;
  for (const std::string& name : split(t, ',')) {
    try {
      joints.push_back(g::parse_joint(name));
    } catch (const std::invalid_argument&) {
      throw usage_error("--actuation: unknown joint " + in_quotes(name) + "; " + expected +
                        "; got " + in_quotes(text));
    }
  }
  if (joints.empty() || joints.size() > 2) {
    throw usage_error("--actuation: " + expected + "; got " + in_quotes(text));
  }
  return joints;
}

std::vector<double> parse_number_list(const std::string& text, std::size_t count,
                                      const std::string& option, const std::string& names) {
  const std::string expected = "expected " + std::to_string(count) + " comma-separated numbers " +
                               names + "; got " + in_quotes(text);
  const auto fields = split(text, ',');
  if (fields.size() != count) throw usage_error(option + ": " + expected);
  std::vector<double> values;
  values.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    try {
      values.push_back(parse_number(fields[k], "", ""));
    } catch (const CliError&) {
      throw usage_error(option + ": field " + std::to_string(k + 1) + " (" + in_quotes(fields[k]) +
                        ") is not a finite number; " + expected);
    }
  }
  return values;
}

Eigen::Matrix3d rotation_from_angles(const g::EulerAngles& angles, EulerConvention euler) {
  return euler == EulerConvention::modified ? g::rotation_from_modified_euler(angles)
                                            : g::rotation_from_euler(angles);
}

PoseInput pose_from_values(const std::array<double, 6>& values, const g::Units& units,
                           EulerConvention euler) {
  PoseInput input;
  input.values = values;
  const Eigen::Vector3d p(in_length(values[0], units), in_length(values[1], units),
                          in_length(values[2], units));
  const g::EulerAngles angles{in_angle(values[3], units), in_angle(values[4], units),
                              in_angle(values[5], units)};
  input.pose = g::Pose{p, rotation_from_angles(angles, euler)};
  return input;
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

PoseInput parse_pose(const std::string& text, const std::string& option, const g::Units& units,
                     EulerConvention euler) {
  const std::vector<double> v = parse_number_list(text, 6, option, pose_form(units));
  return pose_from_values({v[0], v[1], v[2], v[3], v[4], v[5]}, units, euler);
}

std::vector<PoseInput> read_poses_csv(const std::string& path, const g::Units& units,
                                      EulerConvention euler) {
  std::vector<PoseInput> poses;
  for_each_pose_csv(path, units, euler, [&poses](const PoseInput& p) { poses.push_back(p); });
  return poses;
}

std::size_t for_each_pose_csv(const std::string& path, const g::Units& units,
                              EulerConvention euler,
                              const std::function<void(const PoseInput&)>& visit) {
  const std::string header_form = "a header line with the columns x,y,z,phi,theta,psi";
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    throw usage_error(path + ": poses file not found; expected a CSV file with " + header_form);
  }
  if (fs::is_directory(path, ec)) {
    throw usage_error(path + ": is a directory; expected a CSV file with " + header_form);
  }
  std::ifstream in(path);
  if (!in) {
    throw usage_error(path + ": cannot open: " + std::strerror(errno) + "; expected a CSV file");
  }

  std::size_t count = 0;
  // column_of[k] = index of the CSV column holding pose value k (x, y, z, phi, theta, psi).
  std::array<std::size_t, 6> column_of{};
  std::size_t column_count = 0;
  bool have_header = false;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const std::string where = path + ":" + std::to_string(line_number);
    const auto fields = split(t, ',');
    if (!have_header) {
      std::array<bool, 6> seen{};
      for (std::size_t c = 0; c < fields.size(); ++c) {
        std::string name = fields[c];
        std::string unit;
        const auto bracket = name.find('[');
        if (bracket != std::string::npos && name.back() == ']') {
          unit = trim(name.substr(bracket + 1, name.size() - bracket - 2));
          name = trim(name.substr(0, bracket));
        }
        std::size_t k = 0;
        while (k < 6 && name != kPoseColumns[k]) ++k;
        if (k == 6) {
          throw usage_error(where + ": header column " + std::to_string(c + 1) + " " +
                            in_quotes(fields[c]) + " is not a pose column; expected " +
                            header_form + " and no other");
        }
        if (seen[k]) {
          throw usage_error(where + ": header column " + std::to_string(c + 1) + " " +
                            in_quotes(fields[c]) + " repeats column " + in_quotes(kPoseColumns[k]) +
                            "; expected " + header_form);
        }
        const std::string unit_in_use =
            is_length_column(k) ? length_name(units) : angle_name(units);
        if (!unit.empty() && unit != unit_in_use) {
          throw usage_error(where + ": header column " + in_quotes(fields[c]) + ": unit " +
                            in_quotes(unit) + " differs from the unit in use " +
                            in_quotes(unit_in_use) + "; expected " +
                            in_quotes(std::string(kPoseColumns[k]) + "[" + unit_in_use + "]") +
                            " or set --units");
        }
        seen[k] = true;
        column_of[k] = c;
      }
      for (std::size_t k = 0; k < 6; ++k) {
        if (!seen[k]) {
          throw usage_error(where + ": header: missing column " + in_quotes(kPoseColumns[k]) +
                            "; expected " + header_form);
        }
      }
      column_count = fields.size();
      have_header = true;
      continue;
    }
    if (fields.size() != column_count) {
      throw usage_error(where + ": expected " + std::to_string(column_count) +
                        " comma-separated fields (x,y,z,phi,theta,psi), got " +
                        std::to_string(fields.size()));
    }
    std::array<double, 6> values{};
    for (std::size_t k = 0; k < 6; ++k) {
      const std::string unit = is_length_column(k) ? length_name(units) : angle_name(units);
      values[k] =
          parse_number(fields[column_of[k]], where + ": column " + in_quotes(kPoseColumns[k]),
                       "a finite number in " + unit);
    }
    visit(pose_from_values(values, units, euler));
    ++count;
  }
  if (in.bad()) throw usage_error(path + ": read error: " + std::strerror(errno));
  if (!have_header) throw usage_error(path + ": no header line; expected " + header_form);
  if (count == 0) {
    throw usage_error(path + ": no poses after the header; expected one pose per line in " +
                      units_pair(units));
  }
  return count;
}

std::vector<PoseInput> poses_from_options(const std::string& pose_text,
                                          const std::string& poses_file, const Context& context) {
  if (!pose_text.empty() && !poses_file.empty()) {
    throw usage_error("--pose and --poses are exclusive; give one of them");
  }
  if (!pose_text.empty()) return {parse_pose(pose_text, "--pose", context.units, context.euler)};
  if (!poses_file.empty()) return read_poses_csv(poses_file, context.units, context.euler);
  throw usage_error("a pose is required: --pose " + pose_form(context.units) +
                    " or --poses FILE.csv");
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

Json json_header(const std::string& command, const Context& context) {
  Json j;
  j["pmloci_version"] = PMLOCI_VERSION;
  j["command"] = command;
  j["mechanism"] = {{"path", context.mechanism_path},
                    {"name", context.mechanism.name},
                    {"source", context.mechanism.source}};
  j["units"] = {{"length", length_name(context.units)}, {"angle", angle_name(context.units)}};
  j["euler"] = euler_description(context.euler);
  j["actuated_joints"] = actuated_labels(context.mechanism);
  return j;
}

Json pose_json(const std::array<double, 6>& values) {
  Json j;
  for (std::size_t k = 0; k < 6; ++k) j[kPoseColumns[k]] = values[k];
  return j;
}

std::vector<std::string> pose_csv_columns(const g::Units& units) {
  std::vector<std::string> columns;
  for (std::size_t k = 0; k < 6; ++k) {
    columns.push_back(std::string(kPoseColumns[k]) + "[" +
                      (is_length_column(k) ? length_name(units) : angle_name(units)) + "]");
  }
  return columns;
}

std::string csv_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  // Shortest text that reads back as the same double.
  char buffer[64];
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, r.ptr);
}

std::string csv_line(const std::vector<std::string>& fields) {
  std::string line;
  for (std::size_t k = 0; k < fields.size(); ++k) {
    if (k > 0) line += ',';
    line += fields[k];
  }
  line += '\n';
  return line;
}

void check_output_path(const std::string& path, const std::string& option) {
  if (path == "-") return;
  const fs::path target(path);
  std::error_code ec;
  if (!target.has_filename()) {
    throw usage_error(option + ": " + in_quotes(path) + " names a directory; expected a file path");
  }
  if (fs::is_directory(target, ec)) {
    throw usage_error(option + ": " + in_quotes(path) + " is a directory; expected a file path");
  }
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec)) {
    throw usage_error(option + ": directory " + in_quotes(dir.string()) + " of " + in_quotes(path) +
                      " does not exist; expected a file in an existing directory");
  }
}

void write_file_atomically(const std::string& path, const std::string& text) {
  OutputFile file(path, "output file");
  file.write(text);
  file.commit();
}

void write_output(const Context& context, const std::string& text) {
  write_file_atomically(context.output.empty() ? "-" : context.output, text);
}

void check_locus_table_mechanism(const loci::LocusTableFile& table, const std::string& table_path,
                                 const std::string& option, const Context& context) {
  const std::string print = mechanism_fingerprint(g::load_mechanism(context.mechanism_path));
  if (table.mechanism_fingerprint == print) return;
  throw usage_error(option + ": " + table_path + " was derived for mechanism " +
                    in_quotes(table.mechanism_name) + " (fingerprint " +
                    table.mechanism_fingerprint + "), not for " + context.mechanism_path + " (" +
                    in_quotes(context.mechanism.name) + ", fingerprint " + print +
                    "); expected the table of this mechanism: pmloci derive " +
                    context.mechanism_path + " --out DIR");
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

std::vector<std::string> reachability_csv(const g::InverseKinematics& ik) {
  const bool failed = !ik.reachable && ik.failed_leg >= 0;
  return {ik.reachable ? "true" : "false", failed ? std::to_string(ik.failed_leg + 1) : "",
          ik_reason(ik)};
}

void add_pose_options(CLI::App& app, std::string& pose, std::string& poses_file) {
  auto* single = app.add_option(
      "--pose", pose,
      "One pose x,y,z,phi,theta,psi: position of the platform centre C in the length unit, "
      "Euler angles (see --euler) in the angle unit, e.g. \"0,0,300,15,0,0\" in mm,deg");
  auto* many = app.add_option(
      "--poses", poses_file,
      "CSV file of poses: a header line naming the columns x,y,z,phi,theta,psi (optionally with "
      "units, e.g. x[mm]), one pose per line in the length and angle units, '#' comment lines");
  single->excludes(many);
}

void add_mechanism_argument(CLI::App& app, std::string& path, bool required) {
  auto* option = app.add_option("MECH.json", path,
                                "Mechanism description file (JSON, format in data/README.md; "
                                "lengths and angles in the units the file declares)");
  if (required) option->required();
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

double characteristic_length(const std::string& option_text, const Context& context) {
  const std::string expected = "a finite number > 0 in " + length_name(context.units);
  if (option_text.empty()) {
    if (!(context.mechanism.characteristic_length > 0.0)) {
      throw usage_error(context.mechanism_path +
                        ": the mechanism has no positive characteristic length; expected "
                        "--characteristic-length L with L " +
                        expected);
    }
    return context.mechanism.characteristic_length;
  }
  const double value = parse_number(option_text, "--characteristic-length", expected);
  if (!(value > 0.0)) {
    throw usage_error("--characteristic-length: expected " + expected + "; got " +
                      in_quotes(option_text));
  }
  return in_length(value, context.units);
}

void add_characteristic_length_option(CLI::App& app, std::string& text) {
  app.add_option("--characteristic-length", text,
                 "Characteristic length L in the length unit, > 0, that makes J dimensionally "
                 "homogeneous for the dexterity index (rotations as displacements of a point at "
                 "distance L). Default: the mechanism's characteristic_length");
}

}  // namespace pmloci::cli

namespace pmloci::cli {

OrientationInput parse_orientation(const std::string& text, const std::string& option,
                                   const Context& context) {
  const std::vector<double> v =
      parse_number_list(text, 3, option,
                        "phi,theta,psi in " + angle_name(context.units) + " (" +
                            euler_name(context.euler) + " Euler angles)");
  OrientationInput o;
  o.given = {v[0], v[1], v[2]};
  o.angles = {in_angle(v[0], context.units), in_angle(v[1], context.units),
              in_angle(v[2], context.units)};
  return o;
}

}  // namespace pmloci::cli
