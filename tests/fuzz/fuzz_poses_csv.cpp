// libFuzzer target: the poses CSV reader of the tool (cli/common.hpp, for_each_pose_csv). A
// CliError with exit code 2 is the expected answer to bad input.

#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "cli/common.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace cli = pmloci::cli;
  const pmloci::fuzz::MemoryFile file(data, size);
  for (const auto& units : {pmloci::geometry::Units{}, cli::parse_units("mm,deg")}) {
    try {
      cli::for_each_pose_csv(file.path(), units, cli::EulerConvention::standard,
                             [](const cli::PoseInput& p) {
                               if (!p.pose.p.allFinite()) std::abort();
                             });
    } catch (const cli::CliError& e) {
      if (e.exit_code() != cli::kExitUsage) std::abort();
    }
  }
  return 0;
}
