/// \file stiffness_command.cpp
/// `pmloci stiffness`: VJM stiffness (Pashkevich, Chablat, Wenger 2008) of the five-bar
/// manipulator at one pose (6 x 6 matrix, eigenvalues, compliance) or as an (x, y) map, and of a
/// manipulator described by a stiffness model file (--legs FILE, e.g. the Orthoglide).
///
/// Units: lengths in the length unit of --units (default: the mechanism file's); stiffness and
/// compliance always per radian: K blocks [N/len, N/rad; N, N len/rad], compliance blocks
/// [len/N, rad/N; 1/N, rad/(N len)]; twists (dp of C, dphi), wrenches (force, moment about C),
/// fixed-frame axes, force first.

#include <Eigen/Eigenvalues>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/defaults.hpp"
#include "plotting/stiffness_figure.hpp"
#include "stiffness/chain_io.hpp"
#include "stiffness/five_bar_stiffness.hpp"

namespace pmloci::cli {

namespace {

namespace g = pmloci::geometry;
namespace s = pmloci::stiffness;

struct StiffnessOptions {
  std::string mechanism;
  std::string pose;
  std::string model = default_data_file("stiffness/five_bar_prototype.json");
  std::string legs;
  std::string characteristic_length;
  std::string direction = "0,0,1";
  bool grid = false;
  std::string z, orientation, centre, half_width;  ///< empty: the defaults below
  int n = 101;
  int threads = 0;
  std::string out = "pmloci-stiffness";
  std::string figure;
  CommonOptions common;
};

/// Defaults of --grid: z = 300 mm, (0, 0, 0), centre (0, 0), half width 300 mm.
const LengthDefault kZ{300, g::LengthUnit::millimetre}, kHalfWidth{300, g::LengthUnit::millimetre};
const LengthsDefault kCentre{{0, 0}, g::LengthUnit::millimetre};
const OrientationDefault kOrientation{{0, 0, 0}, g::AngleUnit::degree};

/// Metres per length unit.
double metres_per_unit(const g::Units& units) { return in_length(1.0, units); }

Json matrix_json(const s::Matrix6& M) {
  Json rows = Json::array();
  for (int i = 0; i < 6; ++i) {
    Json row = Json::array();
    for (int j = 0; j < 6; ++j) row.push_back(M(i, j));
    rows.push_back(row);
  }
  return rows;
}

/// K [SI] -> [N/len, N/rad; N, N len/rad].
s::Matrix6 stiffness_out(const s::Matrix6& K, double m) {
  s::Matrix6 out = K;
  out.topLeftCorner<3, 3>() *= m;
  out.bottomRightCorner<3, 3>() /= m;
  return out;
}
/// C [SI] -> [len/N, rad/N; 1/N, rad/(N len)].
s::Matrix6 compliance_out(const s::Matrix6& C, double m) {
  s::Matrix6 out = C;
  out.topLeftCorner<3, 3>() /= m;
  out.bottomRightCorner<3, 3>() *= m;
  return out;
}

Json number_or_null(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

/// The stiffness block of a JSON output.
Json stiffness_json(const s::Matrix6& K, double L, const Eigen::Vector3d& u, const g::Units& units) {
  const double m = metres_per_unit(units);
  const std::string len = length_name(units);
  const s::StiffnessSummary sum = s::summarize(K, L, u);
  Json j;
  j["units"] = {{"K", "[N/" + len + ", N/rad; N, N " + len + "/rad]"},
                {"compliance", "[" + len + "/N, rad/N; 1/N, rad/(N " + len + ")]"},
                {"eigenvalues", "N/" + len}};
  j["K"] = matrix_json(stiffness_out(K, m));
  Eigen::SelfAdjointEigenSolver<s::Matrix6> eig(s::homogeneous_stiffness(K, L), Eigen::EigenvaluesOnly);
  Json ev = Json::array();
  for (int k = 0; k < 6; ++k) ev.push_back(eig.eigenvalues()[k] * m);
  j["characteristic_length"] = out_length(L, units);
  j["eigenvalues_homogeneous"] = ev;
  j["lambda_min"] = sum.lambda_min * m;
  const bool singular = !std::isfinite(sum.translational_compliance);
  j["singular"] = singular;
  j["compliance"] = singular ? Json(nullptr) : matrix_json(compliance_out(K.inverse(), m));
  j["translational_compliance_max"] = number_or_null(sum.translational_compliance / m);
  j["rotational_compliance_max"] = number_or_null(sum.rotational_compliance * m);
  j["direction"] = {u.x(), u.y(), u.z()};
  j["directional_compliance"] = number_or_null(sum.directional_compliance / m);
  return j;
}

Eigen::Vector3d parse_direction(const std::string& text) {
  const std::vector<double> v = parse_number_list(text, 3, "--direction", "ux,uy,uz (a non-zero vector)");
  const Eigen::Vector3d u(v[0], v[1], v[2]);
  if (!(u.norm() > 0.0)) throw usage_error("--direction: expected a non-zero vector ux,uy,uz, got \"" + text + "\"");
  return u.normalized();
}

s::FiveBarStiffnessModel load_model(const std::string& path) {
  try {
    return s::load_five_bar_model(path);
  } catch (const std::invalid_argument& e) {
    throw usage_error(std::string("--model: ") + e.what());
  }
}

void run_legs(const StiffnessOptions& o) {
  s::StiffnessModelFile file;
  try {
    file = s::load_stiffness_model(o.legs);
  } catch (const std::invalid_argument& e) {
    throw usage_error(std::string("--legs: ") + e.what());
  }
  g::Units units;
  units.length = file.metres ? g::LengthUnit::metre : g::LengthUnit::millimetre;
  units.angle = file.degrees ? g::AngleUnit::degree : g::AngleUnit::radian;
  if (!o.common.units.empty()) units = parse_units(o.common.units);
  const s::Matrix6 K = s::manipulator_stiffness(file.legs);
  const double m = metres_per_unit(units);
  double L = 0.1;
  if (!o.characteristic_length.empty()) {
    L = in_length(parse_number(o.characteristic_length, "--characteristic-length",
                               "a length > 0 in " + length_name(units)), units);
    if (!(L > 0.0)) throw usage_error("--characteristic-length: expected a length > 0");
  }
  Json j;
  j["command"] = "stiffness";
  j["legs_file"] = o.legs;
  j["name"] = file.name;
  j["source"] = file.source;
  j["units"] = {{"length", length_name(units)}, {"angle", angle_name(units)}, {"force", "N"}};
  j["conventions"] = "twist (dp, dphi) of the legs' common end point, wrench (force, moment about it), world axes, force first";
  j["stiffness"] = stiffness_json(K, L, parse_direction(o.direction), units);
  Json legs = Json::array();
  for (std::size_t i = 0; i < file.legs.size(); ++i) {
    const s::LegStiffness ls = s::leg_stiffness(file.legs[i]);
    legs.push_back({{"name", file.leg_names[i]}, {"springs", file.legs[i].spring_count()},
                    {"passive_joints", file.legs[i].passive_count()}, {"passive_rank", ls.passive_rank},
                    {"rank", ls.rank}, {"K", matrix_json(stiffness_out(ls.K, m))}});
  }
  j["legs"] = legs;
  if (!o.common.output.empty()) check_output_path(o.common.output, "--output");
  Context context;
  context.output = o.common.output;
  write_output(context, j.dump(2) + "\n");
}

void run_pose(const StiffnessOptions& o, const Context& context, const s::FiveBarStiffnessModel& model,
              double L, const Eigen::Vector3d& u) {
  const PoseInput pose = parse_pose(o.pose, "--pose", context.units, context.euler);
  Json j = json_header("stiffness", context);
  j["model_file"] = o.model;
  j["conventions"] = "twist (dp of C, dphi), wrench (force, moment about C), fixed-frame axes, force first";
  j["pose"] = pose_json(pose.values);
  const g::InverseKinematics ik = g::solve_ik(context.mechanism, pose.pose);
  add_reachability(j, ik);
  s::Matrix6 K;
  if (ik.reachable && s::five_bar_stiffness(context.mechanism, model, pose.pose, K)) {
    j["stiffness"] = stiffness_json(K, L, u, context.units);
  } else {
    j["stiffness"] = nullptr;
  }
  write_output(context, j.dump(2) + "\n");
}

void run_grid(StiffnessOptions o, const Context& context, const s::FiveBarStiffnessModel& model,
              double L, const Eigen::Vector3d& u) {
  const std::string len = length_name(context.units);
  o.z = text_or_default(o.z, kZ, context);
  o.orientation = text_or_default(o.orientation, kOrientation, context);
  o.centre = text_or_default(o.centre, kCentre, context);
  o.half_width = text_or_default(o.half_width, kHalfWidth, context);
  const OrientationInput orientation = parse_orientation(o.orientation, "--orientation", context);
  const double z = in_length(parse_number(o.z, "--z", "a height in " + len), context.units);
  const std::vector<double> c = parse_number_list(o.centre, 2, "--centre", "x,y in " + len);
  const double w = in_length(parse_number(o.half_width, "--half-width", "a length > 0 in " + len), context.units);
  if (!(w > 0.0)) throw usage_error("--half-width: expected a length > 0 in " + len);
  if (o.n < 2 || o.n > 1001) throw usage_error("--n: expected an integer in [2, 1001]");
  if (o.threads < 0 || o.threads > 256) throw usage_error("--threads: expected an integer in [0, 256]");
  plotting::StiffnessField field = plotting::StiffnessField::lambda_min;
  if (!o.figure.empty()) {
    if (o.figure == "lambda_min") field = plotting::StiffnessField::lambda_min;
    else if (o.figure == "translational") field = plotting::StiffnessField::translational;
    else if (o.figure == "rotational") field = plotting::StiffnessField::rotational;
    else if (o.figure == "directional") field = plotting::StiffnessField::directional;
    else throw usage_error("--figure: expected lambda_min, translational, rotational or directional, got \"" + o.figure + "\"");
  }
  const Eigen::Vector2d centre(in_length(c[0], context.units), in_length(c[1], context.units));
  const s::StiffnessMap map = s::stiffness_map(context.mechanism, model,
                                               rotation_from_angles(orientation.angles, context.euler),
                                               z, centre, w, o.n, L, u, static_cast<unsigned>(o.threads));
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) throw runtime_failure("--out: cannot create directory \"" + o.out + "\": " + ec.message());
  const double m = metres_per_unit(context.units);
  std::string csv = csv_line({"x[" + len + "]", "y[" + len + "]", "lambda_min[N/" + len + "]",
                              "translational_compliance[" + len + "/N]",
                              "rotational_compliance[rad/(N " + len + ")]",
                              "directional_compliance[" + len + "/N]"});
  auto field_text = [](double v, double scale) {
    return std::isnan(v) ? std::string("") : csv_number(v * scale);
  };
  for (std::size_t i = 0; i < map.x.size(); ++i) {
    for (std::size_t j = 0; j < map.y.size(); ++j) {
      const auto a = static_cast<Eigen::Index>(i), b = static_cast<Eigen::Index>(j);
      csv += csv_line({csv_number(out_length(map.x[i], context.units)),
                       csv_number(out_length(map.y[j], context.units)),
                       field_text(map.lambda_min(a, b), m), field_text(map.translational(a, b), 1 / m),
                       field_text(map.rotational(a, b), m), field_text(map.directional(a, b), 1 / m)});
    }
  }
  const std::string csv_path = (std::filesystem::path(o.out) / "stiffness.csv").string();
  write_file_atomically(csv_path, csv);
  Json j = json_header("stiffness", context);
  j["model_file"] = o.model;
  j["definition"] =
      "lambda_min: smallest eigenvalue of K_h = D K D, D = diag(1,1,1,1/L,1/L,1/L); compliances: "
      "largest eigenvalues of the translational and rotational 3 x 3 blocks of C = K^-1, and "
      "u^T C_tt u along --direction";
  j["characteristic_length"] = out_length(L, context.units);
  j["z"] = out_length(z, context.units);
  j["orientation"] = {{"phi", orientation.given[0]}, {"theta", orientation.given[1]}, {"psi", orientation.given[2]}};
  j["grid"] = {{"n", o.n}, {"centre", c}, {"half_width", out_length(w, context.units)}};
  j["reachable_nodes"] = map.reachable;
  j["median_lambda_min"] = map.median_lambda_min * m;
  std::string figure_png;
  if (!o.figure.empty()) {
    const plotting::StiffnessFigure f = plotting::plot_stiffness_map(
        map, field, o.out, "stiffness_" + o.figure,
        context.mechanism.name + ", z = " + o.z + " " + len + ", (phi, theta, psi) = (" + o.orientation + ") " +
            angle_name(context.units));
    j["figure"] = f.png;
    figure_png = ", " + f.png;
  }
  write_file_atomically((std::filesystem::path(o.out) / "stiffness.json").string(), j.dump(2) + "\n");
  std::cout << "pmloci stiffness: " << map.reachable << " reachable nodes, median lambda_min "
            << map.median_lambda_min * m << " N/" << len << "; wrote " << csv_path << figure_png << "\n";
}

void run(const StiffnessOptions& o) {
  if (!o.legs.empty()) {
    if (!o.mechanism.empty() || !o.pose.empty() || o.grid)
      throw usage_error("--legs: a stiffness model file is used alone (no mechanism file, --pose or --grid)");
    run_legs(o);
    return;
  }
  if (o.mechanism.empty()) throw usage_error("a mechanism file (or --legs FILE) is required");
  if (o.grid == !o.pose.empty())
    throw usage_error("--pose: expected exactly one of --pose x,y,z,phi,theta,psi and --grid");
  const Context context = make_context(o.mechanism, o.common);
  const s::FiveBarStiffnessModel model = load_model(o.model);
  const double L = characteristic_length(o.characteristic_length, context);
  const Eigen::Vector3d u = parse_direction(o.direction);
  if (o.grid) {
    run_grid(o, context, model, L, u);
  } else {
    run_pose(o, context, model, L, u);
  }
}

}  // namespace

void add_stiffness_command(CLI::App& app) {
  auto o = std::make_shared<StiffnessOptions>();
  CLI::App* sub = app.add_subcommand(
      "stiffness",
      "VJM stiffness (Pashkevich, Chablat, Wenger 2008): 6 x 6 matrix at a pose, or an (x, y) map");
  sub->footer(
      "Modes: MECH.json --pose x,y,z,phi,theta,psi (JSON: K, eigenvalues, compliance); MECH.json "
      "--grid [--z --orientation --centre --half-width --n --threads --out --figure FIELD] (CSV + "
      "JSON + optional figure); --legs FILE.json (a pmloci-stiffness/1 model, e.g. "
      "data/stiffness/orthoglide_3prpar_q0.json). Legs of the mechanism: links l_i1, l_i5 as "
      "beams, actuator springs on the actuated joints (--actuation), spherical joint passive; "
      "elastic data from --model. Units: lengths in the length unit; stiffness per radian: K "
      "[N/len, N/rad; N, N len/rad]; twist (dp of C, dphi), wrench (force, moment about C), "
      "fixed-frame axes, force first. lambda_min is the smallest eigenvalue of "
      "diag(1,1,1,1/L,1/L,1/L) K diag(...), L = --characteristic-length.");
  add_mechanism_argument(*sub, o->mechanism, false);
  sub->add_option("--pose", o->pose, "Pose x,y,z,phi,theta,psi (length and angle units)");
  sub->add_flag("--grid", o->grid, "Compute a stiffness map on an (x, y) grid instead of one pose");
  sub->add_option("--model", o->model,
                  "Elastic model of the legs (pmloci-stiffness-five-bar/1; default "
                  "data/stiffness/five_bar_prototype.json)");
  sub->add_option("--legs", o->legs, "A pmloci-stiffness/1 manipulator file, used alone");
  sub->add_option("--direction", o->direction, "Direction ux,uy,uz of the directional compliance (default 0,0,1)");
  sub->add_option("--z", o->z, "Grid height in the length unit (default " + describe(kZ) + ")");
  sub->add_option("--orientation", o->orientation,
                  "Grid orientation phi,theta,psi in the angle unit (default " + describe(kOrientation) + ")");
  sub->add_option("--centre", o->centre, "Grid centre x,y in the length unit (default " + describe(kCentre) + ")");
  sub->add_option("--half-width", o->half_width,
                  "Grid half width in the length unit (default " + describe(kHalfWidth) + ")");
  sub->add_option("--n", o->n, "Grid nodes per side, 2..1001 (default 101)");
  sub->add_option("--threads", o->threads, "Threads for the grid (0 = all cores; results do not depend on it)");
  sub->add_option("--out", o->out, "Output directory of --grid (default pmloci-stiffness)");
  sub->add_option("--figure", o->figure,
                  "With --grid: also draw FIELD = lambda_min, translational, rotational or directional");
  add_characteristic_length_option(*sub, o->characteristic_length);
  add_model_options(*sub, o->common);
  sub->add_option("--output", o->common.output, "Output file of --pose/--legs, written atomically. Default: stdout");
  sub->callback([o] { run(*o); });
}

}  // namespace pmloci::cli
