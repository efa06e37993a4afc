#include "symbolic/locus_table.hpp"

#include <stdexcept>

#include "geometry/check.hpp"

namespace pmloci::symbolic {

namespace {
constexpr Var kTableVars[9] = {Var::x,    Var::y,      Var::z,      Var::cphi, Var::sphi,
                               Var::ctheta, Var::stheta, Var::cpsi, Var::spsi};
}

loci::LocusTable make_locus_table(const Polynomial& p, ActuationCase c) {
  PMLOCI_CHECK_ARG(p.degree(Var::b) == 0 && p.degree(Var::r) == 0 && p.degree(Var::sqrt3) == 0,
                   "a locus table holds numeric mechanisms only (no b, r, sqrt3)");
  loci::LocusTable t;
  t.actuation = c == ActuationCase::case1 ? loci::ActuationCase::case1 : loci::ActuationCase::case2;
  for (const auto& [m, q] : p.sorted_terms()) {
    loci::LocusTable::Term term;
    for (int k = 0; k < 9; ++k) term.exponents[static_cast<std::size_t>(k)] = exponent(m, kTableVars[k]);
    term.rational = q.get_str();
    term.value = q.get_d();
    t.terms.push_back(term);
  }
  return t;
}

nlohmann::json locus_table_json(const loci::LocusTable& t) {
  nlohmann::json j;
  j["case"] = static_cast<int>(t.actuation);
  j["variables"] = {"x", "y", "z", "cphi", "sphi", "ctheta", "stheta", "cpsi", "spsi"};
  j["terms"] = nlohmann::json::array();
  for (const auto& term : t.terms) {
    j["terms"].push_back({{"exponents", term.exponents}, {"rational", term.rational},
                          {"value", term.value}});
  }
  return j;
}

}  // namespace pmloci::symbolic
