// libFuzzer target: the three stiffness file formats (stiffness/chain_io.hpp): leg/manipulator
// files, five-bar models, Orthoglide parameters. StiffnessFileError (bad input, named) and
// std::invalid_argument (a library argument check, exit 2 in the tool) are expected answers.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "stiffness/chain_io.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace st = pmloci::stiffness;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    st::parse_stiffness_model(text, "fuzz.json");
  } catch (const std::invalid_argument&) {
  }
  const pmloci::fuzz::MemoryFile file(data, size);
  try {
    st::load_five_bar_model(file.path());
  } catch (const std::invalid_argument&) {
  }
  try {
    st::load_orthoglide_parameters(file.path());
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
