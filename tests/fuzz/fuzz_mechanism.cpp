// libFuzzer target: the mechanism loader (geometry/mechanism_io.hpp). A MechanismFileError is the
// expected answer to bad input; any other exception, a crash or a sanitizer report is a finding.

#include <cstddef>
#include <cstdint>
#include <string>

#include "geometry/mechanism_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const pmloci::geometry::Mechanism m = pmloci::geometry::parse_mechanism(text, "fuzz.json");
    // A loaded mechanism writes and reads back.
    pmloci::geometry::parse_mechanism(pmloci::geometry::mechanism_to_json(m, m.file_units),
                                      "round-trip.json");
  } catch (const pmloci::geometry::MechanismFileError&) {
  }
  return 0;
}
