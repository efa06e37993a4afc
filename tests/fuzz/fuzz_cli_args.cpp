// libFuzzer target: the command-line parser of `pmloci` (every subcommand's options and their
// validators, cli::run_app's error mapping) and the shared option parsers (numbers, lists,
// units, actuation). The input is split at NUL bytes into argv. The subcommands' actions are
// replaced by no-ops: the fuzzer tests parsing, not the computations or the files they write.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <iostream>
#include <streambuf>
#include <cstdlib>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/app.hpp"
#include "cli/commands.hpp"
#include "cli/common.hpp"

namespace {

void disable_actions(CLI::App& app) {
  for (CLI::App* sub : app.get_subcommands({})) {
    sub->callback(std::function<void()>());
    disable_actions(*sub);
  }
}

int run_parser(std::vector<std::string> args) {
  namespace cli = pmloci::cli;
  CLI::App app{"pmloci", "pmloci"};
  app.set_version_flag("--version", "fuzz");
  app.require_subcommand(1);
  cli::add_all_commands(app);
  disable_actions(app);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  return cli::run_app(app, static_cast<int>(args.size()), argv.data(), "pmloci");
}

void shared_parsers(const std::string& text) {
  namespace cli = pmloci::cli;
  const auto expect_usage = [](auto&& f) {
    try {
      f();
    } catch (const cli::CliError& e) {
      if (e.exit_code() != cli::kExitUsage) std::abort();
    }
  };
  expect_usage([&] { cli::parse_number(text, "--x", "a number"); });
  expect_usage([&] { cli::parse_units(text); });
  expect_usage([&] { cli::parse_actuation(text); });
  expect_usage([&] { cli::parse_number_list(text, 6, "--pose", "x,y,z,phi,theta,psi"); });
  expect_usage([&] {
    cli::parse_pose(text, "--pose", pmloci::geometry::Units{}, cli::EulerConvention::modified);
  });
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // Help and error texts are not part of the finding: silence the C++ streams (the sanitizers
  // and libFuzzer write to file descriptor 2 directly and stay audible).
  struct Discard : std::streambuf {
    int overflow(int c) override { return c; }
  };
  static Discard sink;
  std::cout.rdbuf(&sink);
  std::cerr.rdbuf(&sink);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args = {"pmloci"};
  std::string current;
  for (std::size_t k = 0; k < size; ++k) {
    if (data[k] == 0) {
      args.push_back(current);
      current.clear();
    } else {
      current += static_cast<char>(data[k]);
    }
  }
  args.push_back(current);
  if (args.size() > 64) return 0;
  const int code = run_parser(args);
  if (code < 0 || code > 2) std::abort();
  shared_parsers(current);
  return 0;
}
