#pragma once
/// \file app.hpp
/// The error handling shared by the `pmloci` executables (the tool and its MPI sweep driver):
/// parses the command line of an app whose subcommands are registered, runs the chosen one and
/// maps every error to its exit code (0 success, 1 runtime failure, 2 bad usage or bad input;
/// STYLE.md section 8), printing the message on stderr prefixed by "<program>: ".

#include <CLI/CLI.hpp>

namespace pmloci::cli {

/// Parses argv with `app` (subcommands already registered), runs the selected subcommand and
/// returns the exit code. Never throws.
int run_app(CLI::App& app, int argc, char** argv, const char* program);

}  // namespace pmloci::cli
