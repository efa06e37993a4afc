#pragma once
/// \file derived_loci.hpp
/// The exact derivation of `pmloci derive`, shared with the report: both actuation cases of the
/// Type II loci for a mechanism's geometry (symbolic/type2_derivation.hpp, eqs. (4.5), (4.30)),
/// with their coefficient tables, factorisation and the text of the equation files.

#include <string>
#include <vector>

#include "geometry/mechanism.hpp"
#include "loci/type2_locus.hpp"

namespace pmloci::report {

/// One output file of the derivation: its name, its whole content and what it holds.
struct DerivedFile {
  std::string name, content, description;
};

/// What derive_loci() computed.
struct DerivedLoci {
  loci::LocusTable case1, case2;  ///< the coefficient tables (lengths in m)
  /// <stem>.loci.json (tables, content factors, irreducibility certificate, degrees,
  /// fingerprint), <stem>_type2.gen.hpp (C++ kernels), <stem>_type2.tex (LaTeX),
  /// <stem>_type2.txt (Maple), <stem>_type2.m (Mathematica), <stem>_type2.py (SymPy), each case
  /// as its content factors times the primitive part.
  std::vector<DerivedFile> files;
  std::string fingerprint;        ///< of the mechanism's canonical text
  double seconds = 0.0;           ///< derivation time [s]
  /// One line per case: the content factors over the trigonometric ring, the primitive part's
  /// degree and size and whether it is proven irreducible.
  std::vector<std::string> summary;
};

/// FNV-1a 64 of the mechanism's canonical JSON text (stable across platforms and runs).
std::string mechanism_fingerprint(const geometry::Mechanism& m);

/// Derives both cases exactly from the mechanism's rationals (eqs. (4.5), (4.30)); the files are
/// named by the stem of `mechanism_path`, and `command` is recorded in them.
/// @throws std::invalid_argument if the mechanism has no symbolic legs.
DerivedLoci derive_loci(const geometry::Mechanism& m, const std::string& mechanism_path,
                        const std::string& command);

/// The Type II locus of case `c` with its derived content factors: the family kernels for a
/// mechanism of the equilateral family, otherwise the table derived exactly (in memory, no
/// files) as `pmloci derive` does. @throws std::invalid_argument unless 3 legs are actuated.
loci::Type2Locus type2_locus_for(const geometry::Mechanism& m, loci::ActuationCase c);

}  // namespace pmloci::report
