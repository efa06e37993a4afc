#pragma once
/// \file locus_table.hpp
/// Derived loci of one mechanism as coefficient tables (loci::LocusTable), their JSON form, and
/// the text outputs of `pmloci derive` (C++ header, LaTeX, CAS text).

#include <string>

#include <nlohmann/json.hpp>

#include "geometry/mechanism.hpp"
#include "loci/type2_locus.hpp"
#include "symbolic/ginac_bridge.hpp"
#include "symbolic/polynomial.hpp"
#include "symbolic/type2_derivation.hpp"

namespace pmloci::symbolic {

/// The table of a polynomial in x, y, z and the six Euler (cos, sin) variables.
/// @throws std::invalid_argument if it contains b, r or sqrt3.
loci::LocusTable make_locus_table(const Polynomial& p, ActuationCase c);

/// JSON of a table: {"case": 1, "variables": [...], "terms": [{"exponents": [...],
/// "rational": "p/q", "value": d}, ...], "content_factors": [{"factor": text, "multiplicity":
/// n, "terms": [...]}], "legs": [{"base": [x, y, z], "platform": [x, y, z]}] [m]} (terms sorted
/// by monomial).
nlohmann::json locus_table_json(const loci::LocusTable& t);

/// One actuation case derived for a mechanism: det_basis (eqs. (4.5), (4.30)), its split into
/// content and primitive part over the trigonometric ring (split_content over x, y, z), and the
/// table with the non-constant content factors and the legs it was derived from.
struct DerivedCase {
  Polynomial det;
  ContentSplit split;
  loci::LocusTable table;
};
/// @throws std::invalid_argument unless the mechanism has 3 actuated legs, or if det_basis keeps
/// sqrt3 (it cancels for the equilateral shorthand).
DerivedCase derive_case(const geometry::Mechanism& m, ActuationCase c);
/// (Read back with loci::load_locus_table().)

}  // namespace pmloci::symbolic
