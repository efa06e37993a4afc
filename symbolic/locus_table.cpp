#include "symbolic/locus_table.hpp"

#include <cmath>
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

namespace {
nlohmann::json terms_json(const std::vector<loci::LocusTable::Term>& terms) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& term : terms) {
    j.push_back({{"exponents", term.exponents}, {"rational", term.rational}, {"value", term.value}});
  }
  return j;
}
}  // namespace

nlohmann::json locus_table_json(const loci::LocusTable& t) {
  nlohmann::json j;
  j["case"] = static_cast<int>(t.actuation);
  j["variables"] = {"x", "y", "z", "cphi", "sphi", "ctheta", "stheta", "cpsi", "spsi"};
  j["terms"] = terms_json(t.terms);
  j["content_factors"] = nlohmann::json::array();
  for (const auto& f : t.content_factors) {
    j["content_factors"].push_back(
        {{"factor", f.text}, {"multiplicity", f.multiplicity}, {"terms", terms_json(f.terms)}});
  }
  j["legs"] = nlohmann::json::array();
  for (const auto& leg : t.legs) {
    j["legs"].push_back({{"base", {leg.base.x(), leg.base.y(), leg.base.z()}},
                         {"platform", {leg.platform.x(), leg.platform.y(), leg.platform.z()}}});
  }
  return j;
}

DerivedCase derive_case(const geometry::Mechanism& m, ActuationCase c) {
  const std::vector<SymbolicLeg> legs = mechanism_legs(m);
  DerivedCase d;
  d.det = type2_determinant(legs, c);
  d.split = split_content(d.det, {Var::x, Var::y, Var::z});
  d.table = make_locus_table(d.det, c);
  for (std::size_t k = 1; k < d.split.content_factors.size(); ++k) {  // [0]: the constant
    const auto& [f, multiplicity] = d.split.content_factors[k];
    loci::LocusTable::Factor factor;
    factor.terms = make_locus_table(f, c).terms;
    factor.multiplicity = multiplicity;
    factor.text = to_cas_text(f);
    d.table.content_factors.push_back(factor);
  }
  std::array<double, kVarCount> sqrt3{};
  sqrt3[static_cast<std::size_t>(Var::sqrt3)] = std::sqrt(3.0);
  for (const SymbolicLeg& leg : legs) {
    loci::LocusTable::Leg l;
    for (int k = 0; k < 3; ++k) {
      l.base[k] = leg.base[k].evaluate(sqrt3);
      l.platform[k] = leg.platform[k].evaluate(sqrt3);
    }
    d.table.legs.push_back(l);
  }
  return d;
}

}  // namespace pmloci::symbolic
