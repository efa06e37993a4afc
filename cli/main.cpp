/// \file main.cpp
/// Entry point of the `pmloci` command-line tool: registers the subcommands; cli::run_app maps
/// every error to its exit code (0 success, 1 runtime failure, 2 bad usage or bad input;
/// STYLE.md section 8).

#include <CLI/CLI.hpp>

#include "cli/app.hpp"
#include "cli/commands.hpp"
#include "cli/common.hpp"

int main(int argc, char** argv) {
  namespace cli = pmloci::cli;
  CLI::App app{
      "pmloci " PMLOCI_VERSION
      ": kinematics and singularity analysis of parallel manipulators with five-bar legs "
      "(Monsarrat 2001). Units: every number is in the --units of the subcommand (default: "
      "the mechanism file's units); legs are numbered from 1 in joint names (theta_12 = leg 1, "
      "theta2).",
      "pmloci"};
  app.set_version_flag("--version", cli::version_text());
  app.require_subcommand(1);
  cli::add_ik_command(app);
  cli::add_jacobian_command(app);
  cli::add_fk_command(app);
  cli::add_analyze_command(app);
  cli::add_derive_command(app);
  cli::add_classify_command(app);
  cli::add_plot_command(app);
  cli::add_dexterity_command(app);
  cli::add_stiffness_command(app);
  cli::add_workspace_command(app);
  cli::add_sweep_command(app);
  cli::add_export_command(app);
  cli::add_sections_command(app);
  return cli::run_app(app, argc, argv, "pmloci");
}
