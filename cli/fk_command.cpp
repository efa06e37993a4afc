/// \file fk_command.cpp
/// `pmloci fk`: forward kinematics by Newton's method (thesis, section 2.3.1, on SO(3)) or from
/// the three extra encoders of each leg (section 2.3.2).

#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "geometry/forward_kinematics.hpp"

namespace pmloci::cli {

namespace g = pmloci::geometry;

namespace {

struct FkOptions {
  std::string mechanism;
  std::string method;
  std::string joints;
  std::string initial;
  std::string leg_angles;
  int max_iterations = g::NewtonOptions{}.max_iterations;
  std::string tolerance;
  CommonOptions common;
};

std::string join(const std::vector<std::string>& items, const std::string& separator) {
  std::string out;
  for (std::size_t k = 0; k < items.size(); ++k) {
    if (k > 0) out += separator;
    out += items[k];
  }
  return out;
}

g::FkResult run_newton(const FkOptions& options, const Context& context) {
  if (!options.leg_angles.empty()) {
    throw usage_error(
        "--leg-angles belongs to --method encoders; --method newton takes --joints "
        "and --initial");
  }
  const std::vector<std::string> labels = actuated_labels(context.mechanism);
  if (labels.size() != 6) {
    throw usage_error(context.mechanism_path +
                      ": --method newton needs exactly 6 actuated "
                      "joints; the mechanism has " +
                      std::to_string(labels.size()) + " (see --actuation)");
  }
  const std::string ang = angle_name(context.units);
  if (options.joints.empty()) {
    throw usage_error("--method newton: --joints is required; expected 6 comma-separated numbers " +
                      join(labels, ",") + " in " + ang);
  }
  if (options.initial.empty()) {
    throw usage_error(
        "--method newton: --initial is required; expected 6 comma-separated numbers "
        "x,y,z,phi,theta,psi in " +
        length_name(context.units) + "," + ang);
  }
  const std::vector<double> values = parse_number_list(options.joints, labels.size(), "--joints",
                                                       join(labels, ",") + " in " + ang);
  Eigen::VectorXd theta(static_cast<Eigen::Index>(values.size()));
  for (std::size_t k = 0; k < values.size(); ++k) {
    theta[static_cast<Eigen::Index>(k)] = in_angle(values[k], context.units);
  }
  const PoseInput initial = parse_pose(options.initial, "--initial", context.units, context.euler);

  g::NewtonOptions newton;
  if (options.max_iterations < 1 || options.max_iterations > 100000) {
    throw usage_error("--max-iterations: expected an integer in [1, 100000]; got " +
                      std::to_string(options.max_iterations));
  }
  newton.max_iterations = options.max_iterations;
  if (!options.tolerance.empty()) {
    const double t =
        parse_number(options.tolerance, "--tolerance", "a finite number > 0 in " + ang);
    if (!(t > 0.0)) {
      throw usage_error("--tolerance: expected a finite number > 0 in " + ang + "; got \"" +
                        options.tolerance + "\"");
    }
    newton.tolerance = in_angle(t, context.units);
  }
  return g::solve_fk_newton(context.mechanism, theta, initial.pose, newton);
}

g::FkResult run_encoders(const FkOptions& options, const Context& context) {
  if (!options.joints.empty() || !options.initial.empty()) {
    throw usage_error(
        "--joints and --initial belong to --method newton; --method encoders "
        "takes --leg-angles");
  }
  const std::size_t leg_count = context.mechanism.legs.size();
  const std::string ang = angle_name(context.units);
  const std::string expected =
      "expected \"t11,t12,t13;t21,t22,t23;t31,t32,t33\": theta_i1, "
      "theta_i2, theta_i3 of legs 1, 2, ... separated by ';', " +
      (leg_count == 3 ? std::string("3 legs") : "3 to " + std::to_string(leg_count) + " legs") +
      ", in " + ang;
  if (options.leg_angles.empty()) {
    throw usage_error("--method encoders: --leg-angles is required; " + expected);
  }
  const std::vector<std::string> groups = split(options.leg_angles, ';');
  if (groups.size() < 3 || groups.size() > leg_count) {
    throw usage_error("--leg-angles: " + std::to_string(groups.size()) + " legs given; " +
                      expected + "; got \"" + options.leg_angles + "\"");
  }
  std::vector<g::LegAngles> angles;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const std::string leg = std::to_string(i + 1);
    const std::vector<double> v =
        parse_number_list(groups[i], 3, "--leg-angles (leg " + leg + ")",
                          "theta_" + leg + "1,theta_" + leg + "2,theta_" + leg + "3 in " + ang);
    angles.push_back(g::LegAngles{in_angle(v[0], context.units), in_angle(v[1], context.units),
                                  in_angle(v[2], context.units)});
  }
  return g::solve_fk_encoders(context.mechanism, angles);
}

std::string residual_unit(const std::string& method, const Context& context) {
  return method == "newton" ? angle_name(context.units) : length_name(context.units);
}

double residual_value(const std::string& method, double residual, const Context& context) {
  return method == "newton" ? out_angle(residual, context.units)
                            : out_length(residual, context.units);
}

std::string json_output(const FkOptions& options, const Context& context,
                        const g::FkResult& result) {
  Json root = json_header("fk", context);
  root["method"] = options.method;
  root["status"] = g::to_string(result.status);
  root["converged"] = result.converged();
  root["pose"] = pose_json(values_from_pose(result.pose, context.units, context.euler));
  root["iterations"] = result.iterations;
  root["residual"] = residual_value(options.method, result.residual, context);
  root["residual_unit"] = residual_unit(options.method, context);
  root["residual_meaning"] =
      options.method == "newton"
          ? "max_k |theta_k(pose) - theta_k given| over the actuated joints"
          : "RMS distance between the fitted and the measured platform points P_i5";
  return root.dump(2) + "\n";
}

std::string csv_output(const FkOptions& options, const Context& context,
                       const g::FkResult& result) {
  std::vector<std::string> header = {"method", "status"};
  for (const std::string& c : pose_csv_columns(context.units)) header.push_back(c);
  header.emplace_back("iterations");
  header.push_back("residual[" + residual_unit(options.method, context) + "]");
  std::vector<std::string> row = {options.method, g::to_string(result.status)};
  for (double v : values_from_pose(result.pose, context.units, context.euler)) {
    row.push_back(csv_number(v));
  }
  row.push_back(std::to_string(result.iterations));
  row.push_back(csv_number(residual_value(options.method, result.residual, context)));
  return csv_line(header) + csv_line(row);
}

void run_fk(const FkOptions& options) {
  const Context context = make_context(options.mechanism, options.common);
  const g::FkResult result =
      options.method == "newton" ? run_newton(options, context) : run_encoders(options, context);
  write_output(context, context.format == OutputFormat::csv
                            ? csv_output(options, context, result)
                            : json_output(options, context, result));
  if (!result.converged()) {
    std::ostringstream message;
    message << "fk: --method " << options.method << " did not converge: status "
            << g::to_string(result.status) << " after " << result.iterations
            << " iterations, residual "
            << csv_number(residual_value(options.method, result.residual, context)) << " "
            << residual_unit(options.method, context);
    throw runtime_failure(message.str());
  }
}

}  // namespace

void add_fk_command(CLI::App& app) {
  auto options = std::make_shared<FkOptions>();
  CLI::App* sub =
      app.add_subcommand("fk", "Forward kinematics: Newton's method or the extra-encoder solution");
  sub->footer(
      "Forward kinematics. --method newton (thesis, section 2.3.1, with the rotation updated on "
      "SO(3)): the 6 actuated joint values --joints from the starting pose --initial. --method "
      "encoders (section 2.3.2): the measured theta_i1, theta_i2, theta_i3 of 3 or more legs "
      "--leg-angles. Prints the status, the pose (x,y,z in the length unit, Euler angles in the "
      "angle unit), the iterations and the residual. Exit code 1 if it did not converge (the "
      "result is still printed, the status goes to stderr).");
  add_mechanism_argument(*sub, options->mechanism, true);
  sub->add_option("--method", options->method,
                  "newton (joint values and a starting pose) or encoders (three angles per leg)")
      ->required()
      ->check(CLI::IsMember({"newton", "encoders"}));
  sub->add_option("--joints", options->joints,
                  "newton: the actuated joint values j1,...,j6 in the angle unit, in the order of "
                  "the rows of J (see `pmloci ik`: actuated_joints, e.g. "
                  "theta_12,theta_22,theta_32,theta_13,theta_23,theta_33 for case1)");
  sub->add_option("--initial", options->initial,
                  "newton: starting pose x,y,z,phi,theta,psi (length unit, angle unit, --euler "
                  "convention)");
  sub->add_option("--leg-angles", options->leg_angles,
                  "encoders: \"t11,t12,t13;t21,t22,t23;t31,t32,t33\", theta_i1, theta_i2, "
                  "theta_i3 of legs 1, 2, 3, ... in the angle unit (legs in file order)");
  sub->add_option("--max-iterations", options->max_iterations,
                  "newton: maximum number of Newton steps (a count, no unit)")
      ->capture_default_str();
  sub->add_option("--tolerance", options->tolerance,
                  "newton: convergence when every actuated joint is within this value of its "
                  "target, in the angle unit. Default: " +
                      csv_number(g::NewtonOptions{}.tolerance) + " rad");
  add_model_options(*sub, options->common);
  add_output_options(*sub, options->common);
  sub->callback([options]() { run_fk(*options); });
}

}  // namespace pmloci::cli
