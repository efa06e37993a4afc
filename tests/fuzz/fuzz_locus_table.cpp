// libFuzzer target: the derived locus-table reader (loci/locus_table_file.hpp) and the
// evaluator built from what it accepts (Type2Locus::from_table, at one orientation).

#include <cstddef>
#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "geometry/input_file_error.hpp"
#include "loci/locus_table_file.hpp"
#include "loci/type2_locus.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace l = pmloci::loci;
  const pmloci::fuzz::MemoryFile file(data, size);
  for (const l::ActuationCase c : {l::ActuationCase::case1, l::ActuationCase::case2}) {
    try {
      const l::LocusTableFile t = l::read_locus_table_file(file.path(), c);
      const l::Type2Locus locus = l::Type2Locus::from_table(t.table);
      (void)locus.at_orientation(Eigen::Matrix3d::Identity());
    } catch (const pmloci::geometry::InputFileError&) {
    }
  }
  return 0;
}
