/// \file app.cpp
/// Parsing and error-to-exit-code mapping shared by the pmloci executables (app.hpp).

#include "cli/app.hpp"

#include <algorithm>
#include <cctype>
#include <exception>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/output_files.hpp"
#include "geometry/mechanism_io.hpp"

namespace pmloci::cli {

namespace {

/// An option given with an explicit empty value (--tolerance "", --psi=) is a usage error
/// naming the option, never "not given".
const CLI::Validator kNonEmpty(
    [](std::string& value) {
      return value.find_first_not_of(" \t\r\n") == std::string::npos
                 ? std::string("empty value; give a value or leave the option out")
                 : std::string();
    },
    "", "non-empty");

/// An integer option takes a decimal integer: CLI11 would also read 0x10 (16), 0b11 or 0o17.
const CLI::Validator kDecimalInteger(
    [](std::string& value) {
      const auto first = value.find_first_not_of(" \t");
      const auto last = value.find_last_not_of(" \t");
      std::size_t k = first == std::string::npos ? value.size() : first;
      if (k < value.size() && (value[k] == '+' || value[k] == '-')) ++k;
      bool digits = k <= last && last != std::string::npos;
      for (; digits && k <= last; ++k) digits = std::isdigit(static_cast<unsigned char>(value[k])) != 0;
      return digits ? std::string()
                    : "expected a decimal integer; got \"" + value + "\"";
    },
    "", "decimal integer");

/// Adds kNonEmpty to every option taking a value and kDecimalInteger to every integer option, in
/// `app` and its subcommands.
void check_option_values(CLI::App& app) {
  for (CLI::Option* option : app.get_options()) {
    if (option->get_type_size() == 0 || option->get_items_expected_max() <= 0) continue;
    option->check(kNonEmpty);
    const std::string type = option->get_type_name();
    if (type == "INT" || type == "UINT") option->check(kDecimalInteger);
  }
  for (CLI::App* sub : app.get_subcommands({})) check_option_values(*sub);
}

/// A library message without the leading "function(): " names of PMLOCI_CHECK_ARG.
std::string without_function_names(std::string message) {
  for (;;) {
    const auto paren = message.find("(): ");
    if (paren == std::string::npos || paren == 0) return message;
    bool identifier = true;
    for (std::size_t k = 0; k < paren; ++k) {
      const char c = message[k];
      identifier = identifier && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == ':');
    }
    if (!identifier) return message;
    message = message.substr(paren + 4);
  }
}

}  // namespace

int run_app(CLI::App& app, int argc, char** argv, const char* program) {
  install_signal_cleanup();
  check_option_values(app);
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
    std::cerr << program << ": invalid input: " << without_function_names(e.what()) << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << program << ": error: " << without_function_names(e.what()) << "\n";
    return kExitFailure;
  } catch (...) {
    std::cerr << program << ": error: unknown exception\n";
    return kExitFailure;
  }
}

void add_all_commands(CLI::App& app) {
  add_ik_command(app);
  add_jacobian_command(app);
  add_fk_command(app);
  add_analyze_command(app);
  add_derive_command(app);
  add_classify_command(app);
  add_plot_command(app);
  add_dexterity_command(app);
  add_stiffness_command(app);
  add_workspace_command(app);
  add_sweep_command(app);
  add_export_command(app);
  add_sections_command(app);
  add_dynamics_commands(app);
}

}  // namespace pmloci::cli
