#pragma once
/// \file derive.hpp
/// The exact derivation of `pmloci derive` (report/derived_loci.hpp), written into a directory.

#include <string>
#include <utility>
#include <vector>

#include "report/derived_loci.hpp"

namespace pmloci::cli {

using report::mechanism_fingerprint;
using report::type2_locus_for;

/// What derive_loci_files() computed and wrote.
struct DerivedLoci {
  loci::LocusTable case1, case2;  ///< the coefficient tables (lengths in m)
  std::vector<std::pair<std::string, std::string>> files;  ///< file names in DIR, descriptions
  std::string fingerprint;        ///< of the mechanism's canonical text
  double seconds = 0.0;           ///< derivation time [s]
  std::vector<std::string> summary;  ///< one line per case (report::DerivedLoci::summary)
};

/// report::derive_loci(), its files written atomically into DIR (which must exist).
/// @throws std::invalid_argument if the mechanism has no symbolic legs; CliError (exit 1) if a
/// file cannot be written.
DerivedLoci derive_loci_files(const geometry::Mechanism& m, const std::string& mechanism_path,
                              const std::string& dir, const std::string& command);

}  // namespace pmloci::cli
