/// \file plot_command.cpp
/// `pmloci plot MECH.json [--orientation phi,theta,psi] [--z z1,z2,...] [--out DIR]`: the figure
/// of plotting/section_figure.hpp (workspace z-sections with the Type II conic, as Fig. 4.6).

#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "plotting/section_figure.hpp"

namespace pmloci::cli {

namespace {

struct PlotOptions {
  std::string mechanism;
  std::string orientation = "10,30,30";
  std::string heights = "200,300,400";
  std::string out = "pmloci-figures";
  CommonOptions common;
};

void run(const PlotOptions& o) {
  const Context context = make_context(o.mechanism, o.common);
  const geometry::EulerAngles e = parse_orientation(o.orientation, "--orientation", context).angles;
  std::vector<double> z;
  for (const std::string& t : split(o.heights, ',')) {
    z.push_back(in_length(
        parse_number(t, "--z", "comma-separated heights in " + length_name(context.units)),
        context.units));
  }
  if (z.empty() || z.size() > 6) throw usage_error("--z: expected 1 to 6 heights");
  const plotting::SectionFigure f = plotting::plot_workspace_sections(
      context.mechanism, rotation_from_angles(e, context.euler), z, o.out, "workspace_sections",
      context.mechanism.name);
  std::cout << "pmloci plot: wrote " << f.svg << ", " << f.png << " (script " << f.script
            << ", data " << f.data << "); " << f.boundary_curves << " boundary arcs, "
            << f.locus_curves << " Type II curve pieces\n";
}

}  // namespace

void add_plot_command(CLI::App& app) {
  auto o = std::make_shared<PlotOptions>();
  CLI::App* sub = app.add_subcommand(
      "plot",
      "Figure of z-sections of the leg-length workspace with the Type II conic of case 1 "
      "(Fig. 4.6): SVG, PNG, and the gnuplot script and data to re-render them");
  sub->add_option("mechanism", o->mechanism, "Mechanism file (JSON)")->required();
  sub->add_option("--orientation", o->orientation,
                  "phi,theta,psi in the angle unit (default 10,30,30 in deg)");
  sub->add_option("--z", o->heights,
                  "Heights of the panels in the length unit (default 200,300,400 in mm)");
  sub->add_option("--out", o->out, "Output directory (default pmloci-figures)");
  add_model_options(*sub, o->common);
  sub->callback([o] { run(*o); });
}

}  // namespace pmloci::cli
