/// \file workspace_command.cpp
/// `pmloci workspace MECH.json [--orientation phi,theta,psi] [--constraints LIST]
/// [--resolution NP,NA] [--out DIR]`: the constant-orientation workspace V1 with the constraints
/// of section 3.3 by the spherical search of 3.3.3.2 (loci/constrained_workspace.hpp);
/// `pmloci workspace MECH.json --coupled [--xy x,y] [--psi PSI] [--resolution NPHI,NZ]`: the
/// workspace at constant (x, y, psi) of section 3.4 and V2 (loci/coupled_workspace.hpp).
/// Writes DIR/workspace.json (volume, active-constraint statistics, settings) and
/// DIR/workspace_boundary.csv (boundary points), or DIR/coupled.json and DIR/coupled_surface.csv.
/// `pmloci workspace MECH.json --shells [--orientation phi,theta,psi] [--z z1,z2,...]`: the
/// leg-length workspace alone (intersection of the shells of sections 4.2.2, 4.2.8) with exact
/// z-sections (geometry/exact/exact_shell_section.hpp) and its volume above z = 0 ((3.8)),
/// written to DIR/shell_sections.json.

#include <array>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/certified_det_j.hpp"
#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/output_files.hpp"
#include "cli/type2_figures.hpp"
#include "geometry/exact/exact_shell_section.hpp"
#include "geometry/orientation.hpp"
#include "loci/constrained_workspace.hpp"
#include "loci/coupled_workspace.hpp"
#include "loci/design_sweep.hpp"
#include "loci/shell_workspace.hpp"

namespace pmloci::cli {

namespace {

struct WorkspaceOptions {
  std::string mechanism;
  std::string orientation;  ///< empty: (phi_av, 0, 0) for an equilateral family, else (0, 0, 0)
  std::string constraints = "thesis";
  std::string resolution;   ///< empty: the thesis's
  std::string mode = "first-exit";
  std::string march_step;   ///< empty: 20 mm
  std::string tolerance;    ///< empty: 0.5 mm (V1), 1e-4 rad (V2)
  bool coupled = false;
  std::string xy = "0,0";
  std::string psi;          ///< empty: phi_av
  bool no_det_j = false;
  bool shells = false;
  std::string heights;  ///< --z with --shells
  bool z_given = false;  ///< --z was given (else 5 evenly spaced heights)
  std::string out = "pmloci-workspace";
  CommonOptions common;
};

/// Parses --constraints: a comma list of constraint names or equation numbers and the presets
/// thesis (3.3, 3.4, 3.7, 3.8, 3.10, 3.11) and mechanical (3.3, 3.4, 3.7, 3.8), e.g.
/// "thesis,det_j_sign".
loci::ConstraintSet parse_constraints(const std::string& text) {
  if (text == "thesis") return loci::ConstraintSet::constant_orientation();
  if (text == "mechanical") return loci::ConstraintSet::mechanical();
  loci::ConstraintSet set;
  set.on.fill(false);
  const std::vector<std::string> names = split(text, ',');
  if (names.empty() || (names.size() == 1 && names[0].empty())) {
    throw usage_error("--constraints: expected thesis, mechanical or a comma list of leg_length, "
                      "cone, interference, z_floor, rotation_sign, singular_cylinder, det_j_sign");
  }
  for (const std::string& n : names) {
    if (n == "thesis" || n == "mechanical") {
      const loci::ConstraintSet preset =
          n == "thesis" ? loci::ConstraintSet::constant_orientation() : loci::ConstraintSet::mechanical();
      for (int k = 0; k < loci::kConstraintKinds; ++k) {
        if (preset.on[static_cast<std::size_t>(k)]) set.on[static_cast<std::size_t>(k)] = true;
      }
      continue;
    }
    try {
      set.set(loci::parse_constraint_kind(n), true);
    } catch (const std::invalid_argument&) {
      throw usage_error("--constraints: unknown constraint \"" + n +
                        "\"; expected thesis, mechanical or a comma list of leg_length (3.3), cone "
                        "(3.4), interference (3.7), z_floor (3.8), rotation_sign (3.10), "
                        "singular_cylinder (3.11), det_j_sign (3.19)");
    }
  }
  return set;
}

/// Two integers "a,b" within [lo_a, hi] and [lo_b, hi].
std::array<int, 2> parse_two_ints(const std::string& text, const std::string& option,
                                  const std::string& names, int lo_a, int lo_b, int hi) {
  const std::vector<double> v = parse_number_list(text, 2, option, names);
  for (std::size_t k = 0; k < 2; ++k) {
    const int lo = k == 0 ? lo_a : lo_b;
    if (v[k] != std::floor(v[k]) || v[k] < lo || v[k] > hi) {
      throw usage_error(option + ": expected " + names + ", integers in [" + std::to_string(lo) + ", " +
                        std::to_string(hi) + "], got \"" + text + "\"");
    }
  }
  return {static_cast<int>(v[0]), static_cast<int>(v[1])};
}

Json counts_json(const std::array<int, loci::kConstraintKinds + 1>& counts) {
  Json j = Json::object();
  for (int k = 0; k <= loci::kConstraintKinds; ++k) {
    j[loci::to_string(static_cast<loci::ConstraintKind>(k))] = counts[static_cast<std::size_t>(k)];
  }
  return j;
}

void run_constant_orientation(const WorkspaceOptions& o, const Context& context) {
  const geometry::Units& u = context.units;
  const std::string len = length_name(u), ang = angle_name(u);
  geometry::EulerAngles e{default_phi_av(context.mechanism), 0.0, 0.0};
  if (!o.orientation.empty()) e = parse_orientation(o.orientation, "--orientation", context).angles;
  const Eigen::Matrix3d Q = rotation_from_angles(e, context.euler);
  loci::ConstraintSet set = parse_constraints(o.constraints);
  set.det_j_decider = exact_det_j_factory();
  loci::RaySearchOptions ro;
  if (!o.resolution.empty()) {
    const auto r = parse_two_ints(o.resolution, "--resolution", "n_polar,n_azimuth", 3, 4, 10000);
    ro.n_polar = r[0];
    ro.n_azimuth = r[1];
  }
  if (o.mode == "all-crossings") {
    ro.mode = loci::RayMode::all_crossings;
  } else if (o.mode != "first-exit") {
    throw usage_error("--mode: expected first-exit or all-crossings, got \"" + o.mode + "\"");
  }
  if (!o.march_step.empty()) {
    ro.march_step = in_length(parse_number(o.march_step, "--march-step", "a length > 0 in " + len), u);
    if (!(ro.march_step > 0.0)) throw usage_error("--march-step: expected a length > 0 in " + len);
  }
  if (!o.tolerance.empty()) {
    ro.tolerance = in_length(parse_number(o.tolerance, "--tolerance", "a length > 0 in " + len), u);
    if (!(ro.tolerance > 0.0) || ro.tolerance > ro.march_step) {
      throw usage_error("--tolerance: expected a length in (0, march step] in " + len);
    }
  }
  if (set.enabled(loci::ConstraintKind::det_j_sign)) {
    if (context.mechanism.actuated_count() != 6) {
      throw usage_error("--constraints: det_j_sign needs 6 actuated joints, the mechanism has " +
                        std::to_string(context.mechanism.actuated_count()));
    }
    // Reference sign: det J at the centre found without the det J condition.
    loci::ConstraintSet without = set;
    without.set(loci::ConstraintKind::det_j_sign, false);
    loci::RaySearchOptions probe = ro;
    probe.n_polar = 3;
    probe.n_azimuth = 4;
    const loci::ConstantOrientationWorkspace c =
        loci::constant_orientation_workspace(context.mechanism, Q, without, probe);
    if (!c.empty) {
      ro.centre = c.centre;
      set.det_j_reference_sign =
          loci::det_j_sign(context.mechanism, geometry::Pose{c.centre, Q}, set.det_j_decider);
      // det J = 0 (proven) or undefined at the reference: its sign cannot be used (as V2).
      if (set.det_j_reference_sign == 0.0) set.set(loci::ConstraintKind::det_j_sign, false);
    }
  }
  const loci::ConstantOrientationWorkspace w = loci::constant_orientation_workspace(context.mechanism, Q, set, ro);
  OutputDirectory out_dir(o.out, "--out");
  std::string csv = csv_line({"i", "j", "polar[" + ang + "]", "azimuth[" + ang + "]", "x[" + len + "]",
                              "y[" + len + "]", "z[" + len + "]", "radius[" + len + "]", "active",
                              "intervals"});
  if (!w.empty) {
    for (int i = 0; i < w.n_polar; ++i) {
      for (int j = 0; j < w.n_azimuth; ++j) {
        const std::size_t at = static_cast<std::size_t>(i * w.n_azimuth + j);
        const Eigen::Vector3d p = w.boundary_point(i, j);
        csv += csv_line({std::to_string(i), std::to_string(j), csv_number(out_angle(w.polar[static_cast<std::size_t>(i)], u)),
                         csv_number(out_angle(w.azimuth[static_cast<std::size_t>(j)], u)),
                         csv_number(out_length(p.x(), u)), csv_number(out_length(p.y(), u)),
                         csv_number(out_length(p.z(), u)), csv_number(out_length(w.radius[at], u)),
                         loci::to_string(w.active[at]), std::to_string(w.intervals[at])});
      }
    }
  }
  const std::string csv_path = (std::filesystem::path(o.out) / "workspace_boundary.csv").string();
  write_file_atomically(csv_path, csv);
  Json j = json_header("workspace", context);
  j["workspace"] = "constant orientation (thesis 3.3.3.2, spherical search)";
  j["orientation"] = {{"phi", out_angle(e.phi, u)}, {"theta", out_angle(e.theta, u)}, {"psi", out_angle(e.psi, u)}};
  Json on = Json::array();
  for (int k = 0; k < loci::kConstraintKinds; ++k) {
    if (set.on[static_cast<std::size_t>(k)]) on.push_back(loci::to_string(static_cast<loci::ConstraintKind>(k)));
  }
  j["constraints"] = on;
  j["link_diameter"] = out_length(context.mechanism.link_diameter, u);
  j["resolution"] = {{"n_polar", ro.n_polar}, {"n_azimuth", ro.n_azimuth},
                     {"march_step", out_length(ro.march_step, u)}, {"tolerance", out_length(ro.tolerance, u)},
                     {"mode", o.mode}};
  j["empty"] = w.empty;
  j["emptiness"] = loci::to_string(w.emptiness);
  j["search_boxes"] = w.search_boxes;
  j["centre"] = {out_length(w.centre.x(), u), out_length(w.centre.y(), u), out_length(w.centre.z(), u)};
  const double f = out_length(1.0, u);
  j["volume"] = w.volume * f * f * f;
  j["volume_unit"] = unit_power(len, 3);
  j["volume_m3"] = w.volume;
  j["active_constraints"] = counts_json(w.active_counts);
  j["non_star_rays"] = w.non_star_rays;
  j["evaluations"] = w.evaluations;
  j["boundary_csv"] = csv_path;
  const std::string json_path = (std::filesystem::path(o.out) / "workspace.json").string();
  write_file_atomically(json_path, j.dump(2) + "\n");
  std::cout << "pmloci workspace: V1 = " << w.volume * f * f * f << " " << unit_power(len, 3) << " ("
            << loci::to_string(w.emptiness);
  if (w.search_boxes > 0) std::cout << ", certified search over " << w.search_boxes << " boxes";
  std::cout << ")";
  for (int k = 0; k <= loci::kConstraintKinds; ++k) {
    const int c = w.active_counts[static_cast<std::size_t>(k)];
    if (c > 0) std::cout << ", " << loci::to_string(static_cast<loci::ConstraintKind>(k)) << " " << c;
  }
  std::cout << "; wrote " << json_path << ", " << csv_path << "\n";
  out_dir.commit();
}

void run_coupled(const WorkspaceOptions& o, const Context& context) {
  const geometry::Units& u = context.units;
  const std::string len = length_name(u), ang = angle_name(u);
  const std::vector<double> xy = parse_number_list(o.xy, 2, "--xy", "x,y in " + len);
  const double x = in_length(xy[0], u), y = in_length(xy[1], u);
  const double psi = o.psi.empty() ? default_phi_av(context.mechanism)
                                   : in_angle(parse_number(o.psi, "--psi", "an angle in " + ang), u);
  loci::CoupledOptions co;
  if (!o.resolution.empty()) {
    const auto r = parse_two_ints(o.resolution, "--resolution", "n_phi,n_z", 3, 2, 10000);
    co.n_phi = r[0];
    co.n_z = r[1];
  }
  if (!o.tolerance.empty()) {
    co.tolerance = in_angle(parse_number(o.tolerance, "--tolerance", "an angle > 0 in " + ang), u);
    if (!(co.tolerance > 0.0) || co.tolerance > co.theta_max / co.n_theta) {
      throw usage_error("--tolerance: expected an angle in (0, 1.5 deg] in " + ang);
    }
  }
  co.det_j_sign = !o.no_det_j;
  if (co.det_j_sign && context.mechanism.actuated_count() != 6) {
    throw usage_error("the det J condition needs 6 actuated joints (the mechanism has " +
                      std::to_string(context.mechanism.actuated_count()) + "); use --no-det-j");
  }
  if (o.constraints != "thesis" && o.constraints != "mechanical") {
    co.constraints = parse_constraints(o.constraints);
    co.constraints.set(loci::ConstraintKind::det_j_sign, false);
  }
  co.constraints.det_j_decider = exact_det_j_factory();
  const loci::CoupledWorkspace w = loci::coupled_workspace(context.mechanism, x, y, psi, co);
  OutputDirectory out_dir(o.out, "--out");
  std::string csv = csv_line({"plane", "line", "z[" + len + "]", "phi[" + ang + "]", "theta[" + ang + "]",
                              "X[" + ang + "]", "Y[" + ang + "]", "active"});
  for (std::size_t i = 0; i < w.sections.size(); ++i) {
    const loci::CoupledSection& s = w.sections[i];
    for (std::size_t j = 0; j < s.radius.size(); ++j) {
      csv += csv_line({std::to_string(i), std::to_string(j), csv_number(out_length(s.z, u)),
                       csv_number(out_angle(s.phi[j], u)), csv_number(out_angle(s.theta[j], u)),
                       csv_number(out_angle(s.theta[j] * std::cos(s.phi[j]), u)),
                       csv_number(out_angle(s.theta[j] * std::sin(s.phi[j]), u)), loci::to_string(s.active[j])});
    }
  }
  const std::string csv_path = (std::filesystem::path(o.out) / "coupled_surface.csv").string();
  write_file_atomically(csv_path, csv);
  Json j = json_header("workspace", context);
  j["workspace"] = "constant (x, y, psi), modified Euler angles (3.17) (thesis 3.4.3.1)";
  j["x"] = xy[0];
  j["y"] = xy[1];
  j["psi"] = out_angle(psi, u);
  j["resolution"] = {{"n_phi", co.n_phi}, {"n_z", co.n_z}, {"n_theta", co.n_theta}};
  j["det_j_sign"] = co.det_j_sign;
  j["reference_det_sign"] = w.reference_det_sign;
  j["reference_singular"] = w.reference_singular;
  j["reference_det_j_decision"] = loci::to_string(w.reference_status);
  j["empty"] = w.empty;
  const double fl = out_length(1.0, u), fa = out_angle(1.0, u);
  j["volume"] = w.volume * fl * fa * fa;
  j["volume_unit"] = len + "*" + ang + "^2";
  j["volume_m_rad2"] = w.volume;
  j["volume_polygon_m_rad2"] = w.volume_polygon;
  j["z_c"] = out_length(w.z_c, u);
  j["z_min"] = out_length(w.z_min, u);
  j["z_max"] = out_length(w.z_max, u);
  j["max_theta"] = out_angle(w.max_theta, u);
  j["planes"] = w.sections.size();
  j["active_constraints"] = counts_json(w.active_counts);
  j["surface_csv"] = csv_path;
  const std::string json_path = (std::filesystem::path(o.out) / "coupled.json").string();
  write_file_atomically(json_path, j.dump(2) + "\n");
  std::cout << "pmloci workspace --coupled: V2 = " << w.volume * fl * fa * fa << " " << len << "*" << ang
            << "^2, z in [" << out_length(w.z_min, u) << ", " << out_length(w.z_max, u) << "] " << len
            << ", max theta " << out_angle(w.max_theta, u) << " " << ang << "; wrote "
            << json_path << ", " << csv_path << "\n";
  out_dir.commit();
}

/// Volume tolerance of --shells [m^3] (target of the Gauss-Kronrod error estimate).
constexpr double kShellVolumeTolerance = 1e-9;

Json point_json(const Eigen::Vector2d& p, const geometry::Units& u) {
  return Json::array({out_length(p.x(), u), out_length(p.y(), u)});
}

void run_shells(const WorkspaceOptions& o, const Context& context) {
  const geometry::Units& u = context.units;
  const std::string len = length_name(u);
  if (!o.resolution.empty() || !o.march_step.empty() || !o.tolerance.empty() ||
      o.mode != "first-exit" || o.constraints != "thesis") {
    throw usage_error("--shells: --constraints, --resolution, --mode, --march-step and --tolerance "
                      "do not apply (the shells are the leg-length limits (3.3) alone)");
  }
  geometry::EulerAngles e{default_phi_av(context.mechanism), 0.0, 0.0};
  if (!o.orientation.empty()) e = parse_orientation(o.orientation, "--orientation", context).angles;
  const Eigen::Matrix3d Q = rotation_from_angles(e, context.euler);
  std::vector<geometry::exact::ShellSphere> shells;
  for (const loci::LegShell& s : loci::leg_shells(context.mechanism, Q)) {
    shells.push_back({s.centre, s.r_in, s.r_out});
  }
  std::vector<double> z;
  if (o.z_given) {
    const std::string expected = "comma-separated finite heights in " + len + ", e.g. 200,250";
    for (const std::string& t : split(o.heights, ',')) {
      if (t.empty()) throw usage_error("--z: empty height in \"" + o.heights + "\"; expected " + expected);
      z.push_back(in_length(parse_number(t, "--z", expected), u));
    }
    if (z.empty() || z.size() > 1000) throw usage_error("--z: expected 1 to 1000 heights (" + expected + ")");
  }
  const geometry::exact::ExactShellVolume v =
      geometry::exact::exact_shell_volume(shells, kShellVolumeTolerance, 0.0);
  if (!o.z_given && v.z_max > v.z_min) {  // default: 5 heights evenly inside the z range
    for (int k = 1; k <= 5; ++k) z.push_back(v.z_min + (v.z_max - v.z_min) * k / 6.0);
  }
  OutputDirectory out_dir(o.out, "--out");
  const double f = out_length(1.0, u);
  Json sections = Json::array();
  for (double zk : z) {
    const geometry::exact::ExactShellSection s = geometry::exact::exact_shell_section(shells, zk);
    Json arcs = Json::array();
    for (const geometry::exact::ExactSectionArc& a : s.arcs) {
      Json also = Json::array();
      for (int l : a.also_legs) also.push_back(l + 1);
      arcs.push_back({{"leg", a.leg + 1}, {"also_legs", also}, {"sphere", a.outer ? "outer" : "inner"},
                      {"centre", point_json(a.centre, u)}, {"radius", out_length(a.radius, u)},
                      {"from", out_angle(a.from, u)}, {"to", out_angle(a.to, u)},
                      {"full_circle", a.full_circle}, {"start", point_json(a.start, u)},
                      {"end", point_json(a.end, u)}});
    }
    sections.push_back({{"z", out_length(zk, u)},
                        {"area", s.area * f * f},
                        {"area_bound", s.area_bound * f * f},
                        {"area_enclosure", {s.area_lower * f * f, s.area_upper * f * f}},
                        {"empty", s.empty},
                        {"topology",
                         {{"circles", s.circles}, {"coincident_circles", s.coincident_circles},
                          {"cut_points", s.cut_points}, {"tangent_points", s.tangent_points},
                          {"multiple_points", s.multiple_points}, {"vertices", s.vertices},
                          {"pinch_vertices", s.pinch_vertices}, {"loops", s.loops},
                          {"point_section", s.point_section}, {"on_one_circle", s.on_one_circle}}},
                        {"arcs", arcs}});
  }
  Json j = json_header("workspace", context);
  j["workspace"] = "leg-length shells (thesis 4.2.2, 4.2.8), exact z-sections (CGAL circular kernel)";
  j["orientation"] = {{"phi", out_angle(e.phi, u)}, {"theta", out_angle(e.theta, u)}, {"psi", out_angle(e.psi, u)}};
  j["arc_convention"] =
      "angles from < to counter-clockwise about the centre; outer arcs travelled from -> to, inner "
      "to -> from (region on the left); start/end in the direction of travel; legs from 1";
  Json sh = Json::array();
  for (std::size_t i = 0; i < shells.size(); ++i) {
    const Eigen::Vector3d& c = shells[i].centre;
    sh.push_back({{"leg", i + 1}, {"centre", {out_length(c.x(), u), out_length(c.y(), u), out_length(c.z(), u)}},
                  {"r_in", out_length(shells[i].r_in, u)}, {"r_out", out_length(shells[i].r_out, u)}});
  }
  j["shells"] = sh;
  j["area_unit"] = unit_power(len, 2);
  j["sections"] = sections;
  j["volume"] = {{"value", v.volume * f * f * f},
                 {"unit", unit_power(len, 3)},
                 {"value_m3", v.volume},
                 {"error_bound", v.error_bound * f * f * f},
                 {"quadrature_estimate", v.quadrature_estimate * f * f * f},
                 {"rounding_bound", v.rounding_bound * f * f * f},
                 {"tolerance", kShellVolumeTolerance * f * f * f},
                 {"z_floor", 0.0},
                 {"z_min", out_length(v.z_min, u)},
                 {"z_max", out_length(v.z_max, u)},
                 {"pieces", v.pieces},
                 {"sections", v.sections},
                 {"converged", v.converged}};
  const std::string json_path = (std::filesystem::path(o.out) / "shell_sections.json").string();
  write_file_atomically(json_path, j.dump(2) + "\n");
  std::cout << "pmloci workspace --shells: volume " << v.volume * f * f * f << " " << unit_power(len, 3)
            << " (error bound " << v.error_bound * f * f * f << " " << unit_power(len, 3) << ", z in ["
            << out_length(v.z_min, u) << ", " << out_length(v.z_max, u) << "] " << len << "), "
            << z.size() << " exact sections; wrote " << json_path << "\n";
  out_dir.commit();
}

void run(const WorkspaceOptions& o) {
  const Context context = make_context(o.mechanism, o.common);
  if (o.z_given && !o.shells) throw usage_error("--z needs --shells");
  if (o.shells) {
    if (o.coupled) throw usage_error("--shells and --coupled exclude each other");
    if (o.no_det_j || !o.psi.empty() || o.xy != "0,0") {
      throw usage_error("--xy, --psi and --no-det-j need --coupled");
    }
    run_shells(o, context);
    return;
  }
  if (o.coupled) {
    if (!o.orientation.empty()) throw usage_error("--orientation: not used with --coupled (give --psi)");
    run_coupled(o, context);
  } else {
    if (o.no_det_j || !o.psi.empty() || o.xy != "0,0") {
      throw usage_error("--xy, --psi and --no-det-j need --coupled");
    }
    run_constant_orientation(o, context);
  }
}

}  // namespace

void add_workspace_command(CLI::App& app) {
  auto o = std::make_shared<WorkspaceOptions>();
  CLI::App* sub = app.add_subcommand(
      "workspace",
      "Constant-orientation workspace V1 with the constraints of section 3.3 (spherical search, "
      "3.3.3.2), or with --coupled the workspace at constant (x, y, psi) and V2 (3.4.3.1)");
  sub->add_option("mechanism", o->mechanism, "Mechanism file (JSON)")->required();
  sub->add_option("--orientation", o->orientation,
                  "phi,theta,psi in the angle unit (default: phi_av of (3.14), 0, 0)");
  sub->add_option("--constraints", o->constraints,
                  "Comma list of thesis (3.3, 3.4, 3.7, 3.8, 3.10, 3.11; default), mechanical (3.3, "
                  "3.4, 3.7, 3.8), leg_length, cone, interference, z_floor, rotation_sign, "
                  "singular_cylinder, det_j_sign (or the equation numbers 3.3 ... 3.19)");
  sub->add_option("--resolution", o->resolution,
                  "n_polar,n_azimuth (default 91,61), or with --coupled n_phi,n_z (default 61,150)");
  sub->add_option("--mode", o->mode, "first-exit (the thesis, default) or all-crossings");
  sub->add_option("--march-step", o->march_step, "Radial march step, length unit (default 20 mm)");
  sub->add_option("--tolerance", o->tolerance,
                  "Bisection tolerance: length unit (default 0.5 mm), or angle unit with --coupled");
  sub->add_flag("--coupled", o->coupled, "Workspace at constant (x, y, psi) (section 3.4)");
  sub->add_option("--xy", o->xy, "x,y in the length unit with --coupled (default 0,0)");
  sub->add_option("--psi", o->psi, "psi in the angle unit with --coupled (default: phi_av of (3.14))");
  sub->add_flag("--no-det-j", o->no_det_j, "With --coupled: do not apply the det J sign condition");
  sub->add_flag("--shells", o->shells,
                "Leg-length workspace alone (the shells of 4.2.2, 4.2.8): exact z-sections and "
                "the volume above z = 0 with error bound, DIR/shell_sections.json");
  sub->add_option("--z", o->heights,
                  "With --shells: comma-separated heights in the length unit (default: 5 evenly "
                  "spaced in the volume's z range)");
  sub->add_option("--out", o->out, "Output directory (default pmloci-workspace)");
  add_model_options(*sub, o->common);
  sub->callback([o, sub] {
    o->z_given = sub->count("--z") > 0;
    run(*o);
  });
}

}  // namespace pmloci::cli
