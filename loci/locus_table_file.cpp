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
  const auto read_terms = [&](const json& terms, const std::string& terms_at) {
  std::vector<LocusTable::Term> read;
  for (std::size_t k = 0; k < terms.size(); ++k) {
    const json& term = terms[k];
    const std::string at = json_child(terms_at, k);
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
    read.push_back(x);
  }
  return read;
  };
  out.table.terms = read_terms((*block)["terms"], terms_path);
  // Optional (written by `pmloci derive` since the content over the trig ring): the content
  // factors with their exact terms, and the legs the table was derived from [m].
  if (const auto f = block->find("content_factors"); f != block->end()) {
    const std::string at = "/" + key + "/content_factors";
    if (!f->is_array()) fail(at, "must be an array of factors; got " + describe_json(*f));
    for (std::size_t k = 0; k < f->size(); ++k) {
      const json& factor = (*f)[k];
      const std::string fat = json_child(at, k);
      if (!factor.is_object() || !factor.contains("terms") || !factor["terms"].is_array() ||
          !factor.contains("multiplicity") || !factor["multiplicity"].is_number_integer() ||
          !factor.contains("factor") || !factor["factor"].is_string()) {
        fail(fat, R"(must be {"factor": text, "multiplicity": integer, "terms": [terms]}; got )" +
                      describe_json(factor));
      }
      LocusTable::Factor x;
      x.terms = read_terms(factor["terms"], json_child(fat, "terms"));
      x.multiplicity = factor["multiplicity"].get<int>();
      x.text = factor["factor"].get<std::string>();
      out.table.content_factors.push_back(x);
    }
  }
  if (const auto legs = block->find("legs"); legs != block->end()) {
    const std::string at = "/" + key + "/legs";
    if (!legs->is_array() || (!legs->empty() && legs->size() != 3)) {
      fail(at, "must be an array of 3 legs (or empty); got " + describe_json(*legs));
    }
    for (std::size_t k = 0; k < legs->size(); ++k) {
      const json& leg = (*legs)[k];
      LocusTable::Leg x;
      for (const char* name : {"base", "platform"}) {
        const auto v = leg.is_object() ? leg.find(name) : leg.end();
        if (!leg.is_object() || v == leg.end() || !v->is_array() || v->size() != 3 ||
            !(*v)[0].is_number() || !(*v)[1].is_number() || !(*v)[2].is_number()) {
          fail(json_child(json_child(at, k), name), "must be an array of 3 numbers [m]");
        }
        const Eigen::Vector3d point((*v)[0].get<double>(), (*v)[1].get<double>(),
                                    (*v)[2].get<double>());
        (std::string(name) == "base" ? x.base : x.platform) = point;
      }
      out.table.legs.push_back(x);
    }
  }
  return out;
}

LocusTable load_locus_table(const std::string& path, ActuationCase c) {
  return read_locus_table_file(path, c).table;
}

}  // namespace pmloci::loci
