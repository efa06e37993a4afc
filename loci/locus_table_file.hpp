#pragma once
/// \file locus_table_file.hpp
/// Reading a `pmloci derive` output (DIR/<name>.loci.json) through the strict JSON layer
/// (geometry/json_reader.hpp): every error names the file, the JSON path and the value as
/// written; the file's mechanism fingerprint is returned for the caller to compare with the
/// mechanism it cuts the locus with.

#include <string>

#include "geometry/input_file_error.hpp"
#include "loci/type2_locus.hpp"

namespace pmloci::loci {

/// Largest locus-table file accepted [bytes].
inline constexpr std::size_t kMaxLocusTableBytes = std::size_t{64} << 20;

/// One case of a derived table file with the identity of the mechanism it was derived for.
struct LocusTableFile {
  LocusTable table;
  std::string mechanism_fingerprint;  ///< "mechanism_fingerprint" of the file (FNV-1a 64, hex)
  std::string mechanism_name;         ///< "/mechanism/name" of the file ("" if absent)
};

/// Reads case `c` of the table file `path` (keys "mechanism_fingerprint", "case1", "case2", each
/// {"terms": [{"exponents": [9 integers], "rational": "p/q", "value": number}]}). Exponents of
/// x, y, z are in [0, geometry::kMaxRootDegree], those of the cosines and sines in [0, 31].
/// @throws geometry::InputFileError naming the file, the JSON path and the value as written.
LocusTableFile read_locus_table_file(const std::string& path, ActuationCase c);

}  // namespace pmloci::loci
