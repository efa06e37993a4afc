#include "symbolic/emit_cpp.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include <ginac/version.h>

#include "symbolic/ginac_bridge.hpp"

namespace pmloci::symbolic {

namespace {

/// Integer constant built from int literals only (every scalar type has a constructor from int):
/// up to 9 digits directly, longer ones exactly from 9-digit limbs.
std::string cpp_integer(const mpz_class& z) {
  const std::string digits = mpz_class(abs(z)).get_str();
  const std::size_t head = digits.size() % 9 == 0 ? 9 : digits.size() % 9;
  std::string out = "Scalar(" + digits.substr(0, head) + ")";
  for (std::size_t i = head; i < digits.size(); i += 9) {
    out = "(" + out + " * Scalar(1000000000) + Scalar(" + std::to_string(std::stol(digits.substr(i, 9))) +
          "))";
  }
  return z < 0 ? "(-" + out + ")" : out;
}

/// Nested Horner of the main polynomial given its coefficient names: at each level
/// p = ((q_n * v + q_{n-1}) * v + ...) * v + q_0, the q_k being Horner forms in the next variables.
std::string horner(const std::map<std::vector<int>, std::string>& coeffs,
                   const std::vector<std::string>& mains, std::size_t level,
                   const std::vector<int>& prefix) {
  if (level == mains.size()) {
    auto it = coeffs.find(prefix);
    return it == coeffs.end() ? "" : it->second;
  }
  int max_e = -1;
  for (const auto& [e, name] : coeffs) {
    bool match = true;
    for (std::size_t i = 0; i < prefix.size(); ++i) match = match && e[i] == prefix[i];
    if (match) max_e = std::max(max_e, e[level]);
  }
  std::string acc;
  for (int k = max_e; k >= 0; --k) {
    std::vector<int> next = prefix;
    next.push_back(k);
    const std::string inner = horner(coeffs, mains, level + 1, next);
    if (k == max_e) {
      acc = inner;
    } else {
      acc = "(" + acc + ") * " + mains[level] + (inner.empty() ? "" : " + " + inner);
    }
  }
  return acc;
}

}  // namespace

std::string cpp_rational(const mpq_class& q) {
  if (q.get_den() == 1) return cpp_integer(q.get_num());
  return "(" + cpp_integer(q.get_num()) + " / " + cpp_integer(q.get_den()) + ")";
}

std::string emit_cpp_kernel(const KernelSpec& spec) {
  std::ostringstream os;
  const auto groups = spec.polynomial.collect(spec.mains);
  // Parameter monomials and their product tree.
  std::set<Monomial> needed;
  for (const auto& [mm, coeff] : groups) {
    for (const auto& [pm, c] : coeff.terms()) {
      for (Monomial m = pm; m != 0;) {
        needed.insert(m);
        int v = 0;
        while (exponent(m, static_cast<Var>(v)) == 0) ++v;
        m -= monomial(static_cast<Var>(v));
      }
    }
  }
  std::map<Monomial, std::string> temp;
  std::string params_decl, params_call;
  for (std::size_t i = 0; i < spec.params.size(); ++i) {
    params_decl += std::string(i ? ", " : "") + "const Scalar& " + var_name(spec.params[i]);
    params_call += std::string(i ? ", " : "") + var_name(spec.params[i]);
  }
  std::string mains_decl;
  for (Var v : spec.mains) mains_decl += std::string(", const Scalar& ") + var_name(v);

  std::ostringstream body;
  int t = 0;
  for (Monomial m : needed) {
    int v = 0;
    while (exponent(m, static_cast<Var>(v)) == 0) ++v;
    const Monomial parent = m - monomial(static_cast<Var>(v));
    const std::string name = "t" + std::to_string(t++);
    temp[m] = name;
    body << "  const Scalar " << name << " = "
         << (parent == 0 ? std::string(var_name(static_cast<Var>(v)))
                         : temp.at(parent) + " * " + var_name(static_cast<Var>(v)))
         << ";  // " << monomial_text(m) << "\n";
  }
  std::ostringstream coeff_body;
  std::map<std::vector<int>, std::string> coeff_names;
  std::ostringstream table;
  int k = 0;
  for (const auto& [mm, coeff] : groups) {
    std::string expr;
    for (const auto& [pm, c] : coeff.sorted_terms()) {
      const mpq_class a = abs(c);
      std::string term = pm == 0 ? cpp_rational(a)
                                 : (a == 1 ? temp.at(pm) : cpp_rational(a) + " * " + temp.at(pm));
      if (expr.empty()) {
        expr = c < 0 ? "-" + term : term;
      } else {
        expr += (c < 0 ? " - " : " + ") + term;
      }
    }
    coeff_body << "  c[" << k << "] = " << expr << ";  // " << monomial_text(mm) << "\n";
    std::vector<int> e;
    table << (k ? ", " : "") << "{";
    for (std::size_t i = 0; i < spec.mains.size(); ++i) {
      e.push_back(exponent(mm, spec.mains[i]));
      table << (i ? ", " : "") << e.back();
    }
    table << "}";
    coeff_names[e] = "c[" + std::to_string(k) + "]";
    ++k;
  }
  if (spec.mains.empty()) {
    // A polynomial in the parameters only (e.g. a content factor): its text and one function.
    os << "/// CAS text of " << spec.name << "().\n";
    os << "inline constexpr const char " << spec.name << "_text[] = \"" << to_cas_text(spec.polynomial)
       << "\";\n\n";
    for (const std::string& line : {spec.doc}) {
      std::istringstream lines(line);
      for (std::string l; std::getline(lines, l);) os << "/// " << l << "\n";
    }
    std::string unused_decl;  // parameters a content factor may not contain
    for (std::size_t i = 0; i < spec.params.size(); ++i) {
      unused_decl += std::string(i ? ", " : "") + "[[maybe_unused]] const Scalar& " + var_name(spec.params[i]);
    }
    os << "template <class Scalar>\nScalar " << spec.name << "(" << unused_decl << ") {\n"
       << body.str() << "  Scalar c[1];\n" << coeff_body.str() << "  return c[0];\n}\n";
    return os.str();
  }
  std::vector<std::string> main_names;
  for (Var v : spec.mains) main_names.push_back(var_name(v));
  const std::string evaluation = horner(coeff_names, main_names, 0, {});

  os << "/// Exponents (";
  for (std::size_t i = 0; i < spec.mains.size(); ++i) os << (i ? ", " : "") << var_name(spec.mains[i]);
  os << ") of the coefficients of " << spec.name << "_coefficients().\n";
  os << "inline constexpr int " << spec.name << "_monomials[" << k << "][" << spec.mains.size()
     << "] = {" << table.str() << "};\n";
  os << "inline constexpr int " << spec.name << "_size = " << k << ";\n\n";
  for (const std::string& line : {spec.doc}) {
    std::istringstream lines(line);
    for (std::string l; std::getline(lines, l);) os << "/// " << l << "\n";
  }
  os << "/// Coefficients c[k] of the monomials " << spec.name << "_monomials[k].\n";
  os << "template <class Scalar>\nvoid " << spec.name << "_coefficients(" << params_decl
     << ", Scalar* c) {\n"
     << body.str() << coeff_body.str() << "}\n\n";
  std::string mains_list;
  for (std::size_t i = 0; i < spec.mains.size(); ++i) mains_list += std::string(i ? ", " : "") + var_name(spec.mains[i]);
  os << "/// The polynomial from its coefficients (nested Horner in " << mains_list
     << "): the fast path at a fixed orientation.\n";
  os << "template <class Scalar>\nScalar " << spec.name << "_horner(const Scalar* c" << mains_decl
     << ") {\n  return " << (evaluation.empty() ? "Scalar(0)" : evaluation) << ";\n}\n\n";
  os << "/// Value of the polynomial at the given parameters and point.\n";
  std::string mains_call;
  for (Var v : spec.mains) mains_call += std::string(", ") + var_name(v);
  os << "template <class Scalar>\nScalar " << spec.name << "(" << params_decl << mains_decl
     << ") {\n  Scalar c[" << k << "];\n  " << spec.name << "_coefficients(" << params_call
     << ", c);\n  return " << spec.name << "_horner(c" << mains_call << ");\n}\n";
  return os.str();
}

std::string emit_cpp_header(const std::string& generator, const std::string& derivation,
                            const std::string& name_space, const std::vector<KernelSpec>& kernels) {
  std::ostringstream os;
  os << "// GENERATED by " << generator
     << " - DO NOT EDIT.  Regenerate: cmake --build build --target pmloci_regen\n"
     << "// Derivation: " << derivation << ".  GiNaC " << GINACLIB_MAJOR_VERSION << "."
     << GINACLIB_MINOR_VERSION << "." << GINACLIB_MICRO_VERSION << ".\n"
     << "#pragma once\n\nnamespace " << name_space << " {\n\n";
  for (const KernelSpec& k : kernels) os << emit_cpp_kernel(k) << "\n";
  os << "}  // namespace " << name_space << "\n";
  return os.str();
}

}  // namespace pmloci::symbolic
