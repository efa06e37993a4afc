#include "loci/locus_table_file.hpp"

#include <cmath>

#include "geometry/json_reader.hpp"
#include "geometry/polynomial_roots.hpp"

namespace pmloci::loci {

namespace {

using json = nlohmann::json;
using geometry::describe_json;
using geometry::InputFileError;
using geometry::json_child;

constexpr const char* kVariables[9] = {"x",      "y",    "z",      "cphi", "sphi",
                                       "ctheta", "stheta", "cpsi", "spsi"};
/// Highest power of a cosine or sine accepted in a table.
constexpr int kMaxTrigExponent = 31;

}  // namespace

LocusTableFile read_locus_table_file(const std::string& path, ActuationCase c) {
  geometry::JsonLimits limits;
  limits.max_bytes = kMaxLocusTableBytes;
  limits.max_depth = 16;
  limits.format = "pmloci derive locus table (.loci.json)";
  limits.needed_depth = 5;
  const json doc = geometry::read_json_file(path, limits);
  const auto fail = [&](const std::string& at, const std::string& problem) {
    throw InputFileError(path, at, problem);
  };
  if (!doc.is_object()) {
    fail("", "must be a JSON object written by `pmloci derive`; got " + describe_json(doc));
  }
  LocusTableFile out;
  const auto print = doc.find("mechanism_fingerprint");
  if (print == doc.end() || !print->is_string() || print->get<std::string>().empty()) {
    fail("/mechanism_fingerprint",
         "missing or not a non-empty string; expected the fingerprint `pmloci derive` writes");
  }
  out.mechanism_fingerprint = print->get<std::string>();
  const auto mech = doc.find("mechanism");
  if (mech != doc.end() && mech->is_object()) {
    const auto name = mech->find("name");
    if (name != mech->end() && name->is_string()) out.mechanism_name = name->get<std::string>();
  }

  const std::string key = c == ActuationCase::case1 ? "case1" : "case2";
  const std::string terms_path = "/" + key + "/terms";
  const auto block = doc.find(key);
  if (block == doc.end() || !block->is_object() || !block->contains("terms") ||
      !(*block)["terms"].is_array()) {
    fail(terms_path, "missing or not an array; expected the array of terms of " + key);
  }
  const std::string term_form =
      R"({"exponents": [9 integers], "rational": "p/q", "value": finite number})";
  out.table.actuation = c;
  const json& terms = (*block)["terms"];
  for (std::size_t k = 0; k < terms.size(); ++k) {
    const json& term = terms[k];
    const std::string at = json_child(terms_path, k);
    if (!term.is_object()) fail(at, "must be " + term_form + "; got " + describe_json(term));
    for (auto it = term.begin(); it != term.end(); ++it) {
      if (it.key() != "exponents" && it.key() != "rational" && it.key() != "value") {
        fail(json_child(at, it.key()), "unknown key; expected " + term_form);
      }
    }
    LocusTable::Term x{};
    const auto e = term.find("exponents");
    if (e == term.end() || !e->is_array() || e->size() != 9) {
      fail(json_child(at, "exponents"),
           "must be an array of 9 integers (powers of x, y, z, cphi, sphi, ctheta, stheta, "
           "cpsi, spsi); got " +
               (e == term.end() ? std::string("nothing") : describe_json(*e)));
    }
    for (std::size_t v = 0; v < 9; ++v) {
      const json& n = (*e)[v];
      const int limit = v < 3 ? geometry::kMaxRootDegree : kMaxTrigExponent;
      if (!n.is_number_integer() || n.get<long long>() < 0 || n.get<long long>() > limit) {
        fail(json_child(json_child(at, "exponents"), v),
             std::string("must be an integer in [0, ") + std::to_string(limit) + "] (power of " +
                 kVariables[v] + "); got " + describe_json(n));
      }
      x.exponents[v] = static_cast<int>(n.get<long long>());
    }
    const auto r = term.find("rational");
    if (r == term.end() || !r->is_string()) {
      fail(json_child(at, "rational"), "must be a string \"p/q\" (the exact coefficient); got " +
                                           (r == term.end() ? std::string("nothing")
                                                            : describe_json(*r)));
    }
    x.rational = r->get<std::string>();
    const auto value = term.find("value");
    if (value == term.end() || !value->is_number() || !std::isfinite(value->get<double>())) {
      fail(json_child(at, "value"), "must be a finite number (the coefficient's double); got " +
                                        (value == term.end() ? std::string("nothing")
                                                             : describe_json(*value)));
    }
    x.value = value->get<double>();
    out.table.terms.push_back(x);
  }
  return out;
}

LocusTable load_locus_table(const std::string& path, ActuationCase c) {
  return read_locus_table_file(path, c).table;
}

}  // namespace pmloci::loci
