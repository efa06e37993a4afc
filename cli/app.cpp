/// \file app.cpp
/// Parsing and error-to-exit-code mapping shared by the pmloci executables (app.hpp).

#include "cli/app.hpp"

#include <algorithm>
#include <exception>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/common.hpp"
#include "geometry/mechanism_io.hpp"

namespace pmloci::cli {

int run_app(CLI::App& app, int argc, char** argv, const char* program) {
  try {
    std::vector<std::string> known;
    std::string expected_subcommand = "expected one of";
    for (const CLI::App* sub : app.get_subcommands({})) {
      known.push_back(sub->get_name());
      expected_subcommand += (known.size() > 1 ? ", " : " ") + known.back();
    }
    if (argc > 1 && argv[1][0] != '-' &&
        std::find(known.begin(), known.end(), std::string(argv[1])) == known.end()) {
      std::cerr << program << ": unknown subcommand \"" << argv[1] << "\"; " << expected_subcommand
                << "\nRun with --help for the expected usage.\n";
      return kExitUsage;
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
      std::cerr << program << ": " << e.what();
      if (app.get_subcommands().empty()) std::cerr << "; " << expected_subcommand;
      std::cerr << "\nRun with --help for the expected usage.\n";
      return kExitUsage;
    } catch (const CLI::ParseError& e) {
      std::cerr << program << ": " << e.what() << "\nRun with --help for the expected usage.\n";
      return kExitUsage;
    }
    return kExitSuccess;
  } catch (const CliError& e) {
    std::cerr << program << ": " << e.what() << "\n";
    return e.exit_code();
  } catch (const geometry::MechanismFileError& e) {
    std::cerr << program << ": " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::invalid_argument& e) {
    std::cerr << program << ": invalid input: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << program << ": error: " << e.what() << "\n";
    return kExitFailure;
  } catch (...) {
    std::cerr << program << ": error: unknown exception\n";
    return kExitFailure;
  }
}

}  // namespace pmloci::cli
