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
  cli::add_all_commands(app);
  return cli::run_app(app, argc, argv, "pmloci");
}
