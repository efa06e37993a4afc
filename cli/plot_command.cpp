/// \file plot_command.cpp
/// `pmloci plot MECH.json [--figure sections|coupled] ...`: one figure (SVG, PNG, gnuplot script
/// and data).
///   sections (default): `[--orientation phi,theta,psi] [--z z1,z2,...] [--case 1|2|both]`:
///     z-sections of the leg-length workspace (exact arcs of (3.3)) with the Type II curves of
///     the chosen actuation cases, as Figs. 4.6 and 4.9 (the scene of `pmloci analyze`,
///     cli/report.hpp); DIR/workspace_sections.*.
///   coupled: `[--xy x,y] [--psi PSI] [--resolution NPHI,NZ]`: the workspace at constant
///     (x, y, psi) of section 3.4 with V2 (3.21), as Fig. 3.8 (plotting/
///     coupled_workspace_figure.hpp); DIR/coupled_workspace.*.
/// Every option is checked before anything is written.

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <tuple>
#include <vector>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/output_files.hpp"
#include "cli/report.hpp"
#include "cli/type2_figures.hpp"
#include "geometry/orientation.hpp"
#include "loci/coupled_workspace.hpp"
#include "loci/design_sweep.hpp"
#include "loci/shell_workspace.hpp"
#include "plotting/coupled_workspace_figure.hpp"
#include "plotting/scene_sections_figure.hpp"

namespace pmloci::cli {

namespace {

struct PlotOptions {
  std::string mechanism;
  std::string figure = "sections";
  // sections
  std::string orientation;   ///< empty: 10,30,30 deg
  std::string heights;       ///< empty: 200,300,400 mm
  std::string cases;         ///< not given: both, if the mechanism has them
  bool cases_given = false;  ///< --case on the command line (even with an empty value)
  // coupled
  std::string xy;          ///< empty: 0,0
  std::string psi;         ///< empty: phi_av of (3.14)
  std::string resolution;  ///< empty: the thesis's 61,150
  std::string out = "pmloci-figures";
  CommonOptions common;
};

std::string number_text(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

void run_sections(const PlotOptions& o, const Context& context) {
  const geometry::Units& u = context.units;
  // Defaults: (10, 30, 30) deg in the standard Euler angles (1.1), z = 200, 300, 400 mm.
  const double rad = M_PI / 180.0;
  const Eigen::Matrix3d Q =
      o.orientation.empty()
          ? geometry::rotation_from_euler({10 * rad, 30 * rad, 30 * rad})
          : rotation_from_angles(parse_orientation(o.orientation, "--orientation", context).angles,
                                 context.euler);
  std::vector<double> z;
  if (o.heights.empty()) z = {0.200, 0.300, 0.400};
  for (const std::string& t :
       o.heights.empty() ? std::vector<std::string>{} : split(o.heights, ',')) {
    z.push_back(
        in_length(parse_number(t, "--z", "comma-separated heights in " + length_name(u)), u));
  }
  if (z.empty() || z.size() > 6) throw usage_error("--z: expected 1 to 6 heights");
  if (o.cases_given && o.cases != "1" && o.cases != "2" && o.cases != "both") {
    throw usage_error("--case: expected 1, 2 or both, got \"" + o.cases + "\"");
  }
  const bool want1 = !o.cases_given || o.cases == "1" || o.cases == "both";
  const bool want2 = !o.cases_given || o.cases == "2" || o.cases == "both";
  // The loci: the family kernels need no files; a derived mechanism's equations are written
  // next to the figure (into a checked directory, after every option has been parsed).
  std::error_code ec;
  Type2Loci loci;
  if (context.mechanism.family) {
    loci = load_or_derive_loci(context.mechanism, context.mechanism_path, o.out, "plot", false);
  } else {
    // Derive into a scratch directory first, so that a mechanism without loci given an explicit
    // --case leaves no output.
    std::string pattern = (std::filesystem::temp_directory_path() / "pmloci-plot-XXXXXX").string();
    std::vector<char> buffer(pattern.begin(), pattern.end());
    buffer.push_back('\0');
    if (::mkdtemp(buffer.data()) == nullptr) {
      throw runtime_failure("cannot create a scratch directory in " +
                            std::filesystem::temp_directory_path().string());
    }
    const std::filesystem::path scratch = buffer.data();
    // Removed on SIGINT/SIGTERM too (output_files.hpp).
    const CleanupGuard scratch_guard(scratch.string(), CleanupGuard::Kind::directory);
    try {
      loci = load_or_derive_loci(context.mechanism, context.mechanism_path, scratch.string(),
                                 "plot", false);
    } catch (...) {
      std::filesystem::remove_all(scratch, ec);
      throw;
    }
    if (loci.case1 || loci.case2) {
      std::filesystem::create_directories(o.out, ec);
      for (auto& [name, description] : loci.files) {
        std::filesystem::copy_file(scratch / name, std::filesystem::path(o.out) / name,
                                   std::filesystem::copy_options::overwrite_existing, ec);
        if (ec) {
          std::filesystem::remove_all(scratch, ec);
          throw runtime_failure("--out: cannot write " + name + " into \"" + o.out + "\"");
        }
      }
    }
    std::filesystem::remove_all(scratch, ec);
  }
  if (o.cases_given) {
    for (const auto& [wanted, have, name] : {std::tuple{want1, loci.case1.has_value(), "1"},
                                             std::tuple{want2, loci.case2.has_value(), "2"}}) {
      if (wanted && !have) {
        throw usage_error(std::string("--case: the Type II locus of case ") + name +
                          " is not available for this mechanism (" + loci.note +
                          "); expected a mechanism with 3 actuated legs, or omit --case");
      }
    }
  }
  const std::vector<loci::LegShell> shells = loci::leg_shells(context.mechanism, Q);
  const plotting::LocusScene scene = type2_sections_scene(loci, shells, Q, z, want1, want2);
  const geometry::EulerAngles e = geometry::euler_from_rotation(Q).angles;
  const double deg = 180.0 / M_PI;
  const std::string title = context.mechanism.name + "   (phi, theta, psi) = (" +
                            number_text(e.phi * deg) + ", " + number_text(e.theta * deg) + ", " +
                            number_text(e.psi * deg) + ") deg";
  const plotting::SceneSectionsFigure f =
      plotting::plot_scene_sections(scene, z, o.out, "workspace_sections", title);
  std::cout << "pmloci plot: wrote " << f.svg << ", " << f.png << " (script " << f.script
            << ", data " << f.data << "); " << f.curves_per_layer[0] << " boundary arcs";
  for (std::size_t k = 1; k < scene.layers.size(); ++k) {
    std::cout << "; " << scene.layers[k].label << ": " << f.curves_per_layer[k] << " curves";
    if (!scene.layers[k].note.empty()) std::cout << " (" << scene.layers[k].note << ")";
  }
  if (!o.cases_given && !loci.case1 && !loci.case2) std::cout << "; " << loci.note;
  std::cout << "\n";
  for (const auto& [name, description] : loci.files) {
    std::cout << "equations: " << (std::filesystem::path(o.out) / name).string() << " ("
              << description << ")\n";
  }
}

void run_coupled(const PlotOptions& o, const Context& context) {
  const geometry::Units& u = context.units;
  const std::string len = length_name(u), ang = angle_name(u);
  const std::vector<double> xy =
      parse_number_list(o.xy.empty() ? "0,0" : o.xy, 2, "--xy", "x,y in " + len);
  const double x = in_length(xy[0], u), y = in_length(xy[1], u);
  const double psi = o.psi.empty()
                         ? default_phi_av(context.mechanism)
                         : in_angle(parse_number(o.psi, "--psi", "an angle in " + ang), u);
  loci::CoupledOptions co;
  if (!o.resolution.empty()) {
    const std::vector<double> r = parse_number_list(o.resolution, 2, "--resolution", "n_phi,n_z");
    for (std::size_t k = 0; k < 2; ++k) {
      if (r[k] != std::floor(r[k]) || r[k] < (k == 0 ? 3 : 2) || r[k] > 10000) {
        throw usage_error(
            "--resolution: expected n_phi,n_z, integers in [3, 10000] and "
            "[2, 10000], got \"" +
            o.resolution + "\"");
      }
    }
    co.n_phi = static_cast<int>(r[0]);
    co.n_z = static_cast<int>(r[1]);
  }
  // det J sign (3.19) needs the 6 x 6 Jacobian; without 6 actuated joints it is not applied.
  co.det_j_sign = context.mechanism.actuated_count() == 6;
  const loci::CoupledWorkspace w = loci::coupled_workspace(context.mechanism, x, y, psi, co);
  if (w.empty || w.sections.size() < 2) {
    std::cout << "pmloci plot: the workspace at (x, y, psi) = (" << xy[0] << " " << len << ", "
              << xy[1] << " " << len << ", " << out_angle(psi, u) << " " << ang
              << ") is empty (no feasible z at theta = 0); no figure written\n";
    return;
  }
  plotting::CoupledFigureOptions fo;
  fo.angle_unit = u.angle;
  const plotting::CoupledWorkspaceFigure f =
      plotting::plot_coupled_workspace(w, o.out, "coupled_workspace", context.mechanism.name, fo);
  std::cout << "pmloci plot: wrote " << f.svg << ", " << f.png << " (script " << f.script
            << ", data " << f.data << "); V2 = " << number_text(w.volume * out_length(1.0, u) * out_angle(1.0, u) * out_angle(1.0, u))
            << " " << len << "*" << ang << "^2 (3.21), "
            << f.surface_rows << " z-sections from " << number_text(out_length(w.z_min, u))
            << " to " << number_text(out_length(w.z_max, u)) << " " << len << ", max theta "
            << number_text(out_angle(w.max_theta, u)) << " " << ang
            << (co.det_j_sign ? "" : "; det J sign not applied (not 6 actuated joints)") << "\n";
}

void run(const PlotOptions& o) {
  if (o.figure != "sections" && o.figure != "coupled") {
    throw usage_error("--figure: expected sections or coupled, got \"" + o.figure + "\"");
  }
  if (o.out.empty()) throw usage_error("--out: empty path; expected a directory");
  const bool coupled = o.figure == "coupled";
  for (const auto& [given, name, applies] :
       {std::tuple{!o.orientation.empty(), "--orientation", !coupled},
        std::tuple{!o.heights.empty(), "--z", !coupled},
        std::tuple{o.cases_given, "--case", !coupled}, std::tuple{!o.xy.empty(), "--xy", coupled},
        std::tuple{!o.psi.empty(), "--psi", coupled},
        std::tuple{!o.resolution.empty(), "--resolution", coupled}}) {
    if (given && !applies) {
      throw usage_error(std::string(name) + ": not used with --figure " + o.figure +
                        (coupled ? " (--orientation, --z and --case are for --figure sections)"
                                 : " (--xy, --psi and --resolution are for --figure coupled)"));
    }
  }
  std::error_code ec;
  if (std::filesystem::exists(o.out, ec) && !std::filesystem::is_directory(o.out, ec)) {
    throw usage_error("--out: \"" + o.out +
                      "\" exists and is not a directory; expected a "
                      "directory (created if missing)");
  }
  const Context context = make_context(o.mechanism, o.common);
  if (coupled) {
    run_coupled(o, context);
  } else {
    run_sections(o, context);
  }
}

}  // namespace

void add_plot_command(CLI::App& app) {
  auto o = std::make_shared<PlotOptions>();
  CLI::App* sub = app.add_subcommand(
      "plot",
      "One figure: z-sections of the leg-length workspace with the Type II loci of both "
      "actuation cases (Figs. 4.6, 4.9), or the workspace at constant (x, y, psi) with V2 "
      "(Fig. 3.8); SVG, PNG, and the gnuplot script and data to re-render them");
  sub->add_option("mechanism", o->mechanism, "Mechanism file (JSON)")->required();
  sub->add_option("--figure", o->figure,
                  "sections (default): workspace z-sections with the Type II curves, "
                  "DIR/workspace_sections.*; coupled: the workspace at constant (x, y, psi) of "
                  "section 3.4, DIR/coupled_workspace.*");
  sub->add_option("--orientation", o->orientation,
                  "sections: phi,theta,psi in the angle unit (default 10,30,30 in deg)");
  sub->add_option("--z", o->heights,
                  "sections: heights of the panels in the length unit (default 200,300,400 in "
                  "mm; 1 to 6)");
  CLI::Option* case_option =
      sub->add_option("--case", o->cases,
                      "sections: Type II locus of actuation case 1 (theta_i2, theta_i3), 2 "
                      "(theta_i1, dtheta_i3) or both (default: both when the mechanism has them)");
  sub->add_option("--xy", o->xy, "coupled: x,y in the length unit (default 0,0)");
  sub->add_option("--psi", o->psi,
                  "coupled: psi in the angle unit (default phi_av of (3.14), as pmloci workspace "
                  "--coupled)");
  sub->add_option("--resolution", o->resolution,
                  "coupled: n_phi,n_z (default the thesis's 61,150)");
  sub->add_option("--out", o->out, "Output directory (default pmloci-figures)");
  add_model_options(*sub, o->common);
  sub->callback([o, case_option] {
    o->cases_given = case_option->count() > 0;
    run(*o);
  });
}

}  // namespace pmloci::cli
