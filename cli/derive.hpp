#pragma once
/// \file derive.hpp
/// The exact derivation of `pmloci derive`, shared with `pmloci analyze`: both actuation cases of
/// the Type II loci for a mechanism's geometry (symbolic/type2_derivation.hpp, eqs. (4.5), (4.30)),
/// with their coefficient tables, factorisation and the files written into a directory.

#include <string>
#include <utility>
#include <vector>

#include "geometry/mechanism.hpp"
#include "loci/type2_locus.hpp"

namespace pmloci::cli {

/// What derive_loci_files() computed and wrote.
struct DerivedLoci {
  loci::LocusTable case1, case2;  ///< the coefficient tables (lengths in m)
  std::vector<std::pair<std::string, std::string>> files;  ///< file names in DIR, descriptions
  std::string fingerprint;        ///< of the mechanism's canonical text
  double seconds = 0.0;           ///< derivation time
  /// One line per case: the content factors over the trigonometric ring, the primitive part's
  /// degree and size and whether it is proven irreducible.
  std::vector<std::string> summary;
};

/// The Type II locus of case `c` with its derived content factors: the family kernels for a
/// mechanism of the equilateral family, otherwise the table derived exactly (in memory, no
/// files) as `pmloci derive` does. @throws std::invalid_argument unless 3 legs are actuated.
loci::Type2Locus type2_locus_for(const geometry::Mechanism& m, loci::ActuationCase c);

/// FNV-1a 64 of the mechanism's canonical JSON text (stable across platforms and runs).
std::string mechanism_fingerprint(const geometry::Mechanism& m);

/// Derives both cases and writes DIR/<stem>.loci.json (tables, content factors, irreducibility
/// certificate, degrees, fingerprint), <stem>_type2.gen.hpp (C++ kernels), <stem>_type2.tex and
/// <stem>_type2.txt, with <stem> the stem of `mechanism_path`; DIR must exist. `command` is
/// recorded in the files. @throws std::invalid_argument if the mechanism has no symbolic legs.
DerivedLoci derive_loci_files(const geometry::Mechanism& m, const std::string& mechanism_path,
                              const std::string& dir, const std::string& command);

}  // namespace pmloci::cli
