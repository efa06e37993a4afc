#pragma once
/// \file locus_table.hpp
/// Derived loci of one mechanism as coefficient tables (loci::LocusTable), their JSON form, and
/// the text outputs of `pmloci derive` (C++ header, LaTeX, CAS text).

#include <string>

#include <nlohmann/json.hpp>

#include "geometry/mechanism.hpp"
#include "loci/type2_locus.hpp"
#include "symbolic/polynomial.hpp"
#include "symbolic/type2_derivation.hpp"

namespace pmloci::symbolic {

/// The table of a polynomial in x, y, z and the six Euler (cos, sin) variables.
/// @throws std::invalid_argument if it contains b, r or sqrt3.
loci::LocusTable make_locus_table(const Polynomial& p, ActuationCase c);

/// JSON of a table: {"case": 1, "variables": [...], "terms": [{"exponents": [...],
/// "rational": "p/q", "value": d}, ...]} (terms sorted by monomial).
nlohmann::json locus_table_json(const loci::LocusTable& t);
/// (Read back with loci::load_locus_table().)

}  // namespace pmloci::symbolic
