/// \file main.cpp
/// Entry point of the `pmloci` command-line tool: registers the subcommands and maps every error
/// to its exit code (0 success, 1 runtime failure, 2 bad usage or bad input; STYLE.md section 8).

#include <CLI/CLI.hpp>
#include <algorithm>
#include <exception>
#include <iostream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "geometry/mechanism_io.hpp"

int main(int argc, char** argv) {
  namespace cli = pmloci::cli;
  try {
    CLI::App app{
        "pmloci " PMLOCI_VERSION
        ": kinematics and singularity analysis of parallel manipulators with five-bar legs "
        "(Monsarrat 2001). Units: every number is in the --units of the subcommand (default: "
        "the mechanism file's units); legs are numbered from 1 in joint names (theta_12 = leg 1, "
        "theta2).",
        "pmloci"};
    app.set_version_flag("--version", PMLOCI_VERSION);
    app.require_subcommand(1);
    cli::add_ik_command(app);
    cli::add_jacobian_command(app);
    cli::add_fk_command(app);
    cli::add_analyze_command(app);
    cli::add_derive_command(app);
    cli::add_classify_command(app);
    cli::add_plot_command(app);
    cli::add_dexterity_command(app);
    std::vector<std::string> known;
    std::string expected_subcommand = "expected one of";
    for (const CLI::App* sub : app.get_subcommands({})) {
      known.push_back(sub->get_name());
      expected_subcommand += (known.size() > 1 ? ", " : " ") + known.back();
    }
    if (argc > 1 && argv[1][0] != '-' &&
        std::find(known.begin(), known.end(), std::string(argv[1])) == known.end()) {
      std::cerr << "pmloci: unknown subcommand \"" << argv[1] << "\"; " << expected_subcommand
                << "\nRun with --help for the expected usage.\n";
      return cli::kExitUsage;
    }
    try {
      app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
      return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
      return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
      return app.exit(e);
    } catch (const CLI::RequiredError& e) {
      std::cerr << "pmloci: " << e.what();
      if (app.get_subcommands().empty()) std::cerr << "; " << expected_subcommand;
      std::cerr << "\nRun with --help for the expected usage.\n";
      return cli::kExitUsage;
    } catch (const CLI::ParseError& e) {
      std::cerr << "pmloci: " << e.what() << "\nRun with --help for the expected usage.\n";
      return cli::kExitUsage;
    }
    return cli::kExitSuccess;
  } catch (const cli::CliError& e) {
    std::cerr << "pmloci: " << e.what() << "\n";
    return e.exit_code();
  } catch (const pmloci::geometry::MechanismFileError& e) {
    std::cerr << "pmloci: " << e.what() << "\n";
    return cli::kExitUsage;
  } catch (const std::invalid_argument& e) {
    std::cerr << "pmloci: invalid input: " << e.what() << "\n";
    return cli::kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "pmloci: error: " << e.what() << "\n";
    return cli::kExitFailure;
  } catch (...) {
    std::cerr << "pmloci: error: unknown exception\n";
    return cli::kExitFailure;
  }
}
