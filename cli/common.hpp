#pragma once
/// \file common.hpp
/// Pieces shared by the subcommands of the `pmloci` tool: the error type and its exit codes,
/// parsing of numbers, poses, units and actuation names, the mechanism loading with its options,
/// unit conversion of results, joint labels and atomic output writing.
///
/// Exit codes (STYLE.md section 8): 0 success, 1 runtime failure, 2 bad usage or bad input.

#include <CLI/CLI.hpp>
#include <array>
#include <cstddef>
#include <functional>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/inverse_kinematics.hpp"
#include "geometry/mechanism.hpp"
#include "geometry/pose.hpp"
#include "geometry/units.hpp"
#include "loci/locus_table_file.hpp"

namespace pmloci::cli {

using Json = nlohmann::ordered_json;

/// Exit code of a successful run.
inline constexpr int kExitSuccess = 0;
/// Exit code of a runtime failure (computation did not succeed, output could not be written).
inline constexpr int kExitFailure = 1;
/// Exit code of bad usage or bad input (options, files, numbers).
inline constexpr int kExitUsage = 2;

/// An error reported to the user: the message goes to stderr prefixed by "pmloci: " and the
/// process exits with exit_code().
class CliError : public std::runtime_error {
 public:
  CliError(int exit_code, const std::string& message)
      : std::runtime_error(message), exit_code_(exit_code) {}
  int exit_code() const { return exit_code_; }

 private:
  int exit_code_;
};

/// Bad usage or bad input (exit code 2).
CliError usage_error(const std::string& message);
/// Runtime failure (exit code 1).
CliError runtime_failure(const std::string& message);

/// `relative` inside the run-time data directory (geometry::data_dir(): $PMLOCI_DATA_DIR, the
/// installed share/pmloci, or the build tree's data/); "$PMLOCI_DATA_DIR/<relative>" when there is
/// none, so that loading the default names what is missing.
std::string default_data_file(const std::string& relative);
/// "<version> (data: <data directory>)" for --version.
std::string version_text();

/// Euler-angle convention of poses on the command line and in outputs.
enum class EulerConvention {
  standard,  ///< eq. (1.1): Q = Rz(phi) Rx(theta) Ry(psi)
  modified,  ///< eq. (3.17): Q = Rz(phi) Ry(theta) Rz(psi - phi)
};

/// Output format of the results.
enum class OutputFormat { json, csv };

/// The options shared by the subcommands, as typed on the command line.
struct CommonOptions {
  std::string units;  ///< --units LEN,ANG; empty: the mechanism file's units
  std::string euler = "standard";
  std::string actuation;  ///< --actuation; empty: the mechanism file's actuation
  std::string format = "json";
  std::string output;  ///< --output FILE; empty or "-": stdout
};

/// Adds --units, --euler and --actuation to `app`.
void add_model_options(CLI::App& app, CommonOptions& options);
/// Adds --format and --output to `app`.
void add_output_options(CLI::App& app, CommonOptions& options);

/// Everything a subcommand needs after its options have been checked.
struct Context {
  std::string mechanism_path;
  geometry::Mechanism mechanism;
  geometry::Units units;
  EulerConvention euler = EulerConvention::standard;
  OutputFormat format = OutputFormat::json;
  std::string output;  ///< empty: stdout
};

/// Loads the mechanism (applying --actuation) and resolves units, convention and output.
/// @throws CliError (exit 2) naming the file or option on bad input.
Context make_context(const std::string& mechanism_path, const CommonOptions& options);

/// Parses one number; `what` names the option or field for the message, `expected` the
/// expected form. @throws CliError (exit 2) if `text` is not a finite number.
double parse_number(const std::string& text, const std::string& what, const std::string& expected);

/// Splits `text` at `separator`, trimming blanks around each field.
std::vector<std::string> split(const std::string& text, char separator);

/// Parses "LEN,ANG" (e.g. "mm,deg"). @throws CliError (exit 2) naming --units.
geometry::Units parse_units(const std::string& text);

/// Parses --actuation: a comma list of joint names, or the aliases case1 (theta2,theta3) and
/// case2 (theta1,delta_theta3). @throws CliError (exit 2) naming --actuation.
std::vector<geometry::Joint> parse_actuation(const std::string& text);

/// Parses a comma list of exactly `count` finite numbers given to option `option`; `names`
/// describes the expected list (e.g. "x,y,z,phi,theta,psi in mm,deg").
/// @throws CliError (exit 2) with the expected form and the text given.
std::vector<double> parse_number_list(const std::string& text, std::size_t count,
                                      const std::string& option, const std::string& names);

/// A pose as the user gave it (x, y, z in the length unit, three Euler angles in the angle unit
/// of the chosen convention) and the pose it denotes (metres, rotation matrix).
struct PoseInput {
  std::array<double, 6> values{};
  geometry::Pose pose;
};

/// Rotation of three Euler angles [rad] in `euler`.
Eigen::Matrix3d rotation_from_angles(const geometry::EulerAngles& angles, EulerConvention euler);

/// An --orientation option: the three numbers as given (angle unit) and the angles [rad].
struct OrientationInput {
  std::array<double, 3> given{};
  geometry::EulerAngles angles;
};
/// Parses "phi,theta,psi" in the context's angle unit and Euler convention.
/// @throws CliError (exit 2) naming `option` and the expected form.
OrientationInput parse_orientation(const std::string& text, const std::string& option,
                                   const Context& context);

/// Pose from six numbers x, y, z [length unit], phi, theta, psi [angle unit, convention `euler`].
PoseInput pose_from_values(const std::array<double, 6>& values, const geometry::Units& units,
                           EulerConvention euler);

/// The six numbers x, y, z [length unit], phi, theta, psi [angle unit] of `pose` in `euler`.
std::array<double, 6> values_from_pose(const geometry::Pose& pose, const geometry::Units& units,
                                       EulerConvention euler);

/// Parses --pose "x,y,z,phi,theta,psi". @throws CliError (exit 2) naming --pose.
PoseInput parse_pose(const std::string& text, const std::string& option,
                     const geometry::Units& units, EulerConvention euler);

/// Reads a poses CSV file: a header line naming the columns x, y, z, phi, theta, psi (in any
/// order, each optionally followed by its unit in brackets, e.g. "x[mm]", which must then match
/// `units`), then one pose per line; '#' lines and blank lines are ignored.
/// @throws CliError (exit 2) naming the file, line and column.
std::vector<PoseInput> read_poses_csv(const std::string& path, const geometry::Units& units,
                                      EulerConvention euler);

/// Reads a poses CSV file as read_poses_csv() does, calling `visit` for each pose in file order
/// instead of storing them (memory independent of the number of poses); returns their number.
/// @throws CliError (exit 2) naming the file, line and column (after the poses before it were
/// visited).
std::size_t for_each_pose_csv(const std::string& path, const geometry::Units& units,
                              EulerConvention euler,
                              const std::function<void(const PoseInput&)>& visit);

/// The poses of --pose or --poses (exactly one of them must be given).
/// @throws CliError (exit 2).
std::vector<PoseInput> poses_from_options(const std::string& pose_text,
                                          const std::string& poses_file, const Context& context);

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

/// {"units": {"length": ..., "angle": ...}, "euler": ...} fields plus the mechanism block,
/// written at the top of every JSON output of subcommand `command`.
Json json_header(const std::string& command, const Context& context);

/// The pose as a JSON object {x, y, z, phi, theta, psi}.
Json pose_json(const std::array<double, 6>& values);

/// The six pose column headers with units: "x[mm]", ..., "psi[deg]".
std::vector<std::string> pose_csv_columns(const geometry::Units& units);

/// A number for CSV output, the shortest text that reads back exactly; "nan", "inf", "-inf" for
/// non-finite values.
std::string csv_number(double value);
/// Joins fields into one CSV line (with the trailing newline); fields never contain commas.
std::string csv_line(const std::vector<std::string>& fields);

/// Writes `text` to `path` atomically through an OutputFile (output_files.hpp): a temporary
/// "<path>.tmp-<pid>-XXXXXX" beside the file, then a rename; "-" is stdout; a symbolic link is
/// written through to its target; a FIFO or device in place. On failure or on SIGINT/SIGTERM
/// nothing is left behind. @throws CliError (exit 1) naming the destination and errno.
void write_file_atomically(const std::string& path, const std::string& text);

/// Checks that the directory of --output FILE exists ("-" is stdout). @throws CliError (exit 2).
void check_output_path(const std::string& path, const std::string& option);

/// Writes the result `text` to the context's output file (atomically) or to stdout.
/// @throws CliError (exit 1).
void write_output(const Context& context, const std::string& text);

/// Checks that the derived locus table `table` (read from `table_path`, given to `option`) was
/// derived for the mechanism file of `context`: its mechanism fingerprint must equal that of the
/// file as loaded (before --actuation). @throws CliError (exit 2) naming both files, both
/// mechanisms and both fingerprints.
void check_locus_table_mechanism(const loci::LocusTableFile& table, const std::string& table_path,
                                 const std::string& option, const Context& context);

/// Status text of the failing leg of an IK solution ("ok" if reachable).
std::string ik_reason(const geometry::InverseKinematics& ik);

/// Sets "reachable", "failed_leg" (1-based leg number, null if reachable) and "reason" (the
/// failing leg's LegStatus: "ok", "too_short", "too_long", "above_base") in `j`.
void add_reachability(Json& j, const geometry::InverseKinematics& ik);

/// The CSV fields reachable, failed_leg, reason (see add_reachability()).
std::vector<std::string> reachability_csv(const geometry::InverseKinematics& ik);

/// Adds --pose and --poses to `app`.
void add_pose_options(CLI::App& app, std::string& pose, std::string& poses_file);

/// Adds the positional mechanism file argument to `app`.
void add_mechanism_argument(CLI::App& app, std::string& path, bool required);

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

/// The characteristic length [m]: --characteristic-length `option_text` (in the length unit) if
/// given (not empty), else the mechanism's. @throws CliError (exit 2) unless finite and > 0.
double characteristic_length(const std::string& option_text, const Context& context);

/// Adds --characteristic-length to `app`.
void add_characteristic_length_option(CLI::App& app, std::string& text);

}  // namespace pmloci::cli
