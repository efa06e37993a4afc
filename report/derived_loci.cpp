#include "report/derived_loci.hpp"

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <sstream>

#include "geometry/mechanism_io.hpp"
#include "report/output_conventions.hpp"
#include "symbolic/emit_cpp.hpp"
#include "symbolic/ginac_bridge.hpp"
#include "symbolic/locus_table.hpp"
#include "symbolic/type2_derivation.hpp"

namespace pmloci::report {

namespace {

namespace sym = symbolic;

/// FNV-1a 64 of the canonical mechanism text: stable across platforms and runs.
std::string fingerprint(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  std::ostringstream os;
  os << std::hex << h;
  return os.str();
}

std::string file_stem(const std::string& path) {
  return std::filesystem::path(path).stem().string();
}

/// The content as the product of its factors, (constant)*(f1)*(f2)^2, in a CAS syntax.
std::string content_text(const sym::ContentSplit& split, sym::CasDialect dialect) {
  std::string text = sym::to_cas_text(split.content_factors.front().first, dialect);
  for (std::size_t k = 1; k < split.content_factors.size(); ++k) {
    const auto& [f, mult] = split.content_factors[k];
    text += "*(" + sym::to_cas_text(f, dialect) + ")";
    if (mult > 1) text += (dialect == sym::CasDialect::sympy ? "**" : "^") + std::to_string(mult);
  }
  return text;
}

/// Case n in factored form, det = content * primitive with the content as its factors, in
/// LaTeX and in the three CAS syntaxes.
void write_factored(int n, const sym::ContentSplit& split, std::ostream& tex, std::ostream& maple,
                    std::ostream& mathematica, std::ostream& sympy) {
  const auto content = [&](sym::CasDialect dialect) { return content_text(split, dialect); };
  const std::string N = std::to_string(n);
  maple << "content_case" << N << " := " << content(sym::CasDialect::maple) << ";\n"
        << "primitive_case" << N << " := " << sym::to_cas_text(split.primitive) << ";\n"
        << "det_case" << N << " := content_case" << N << "*primitive_case" << N << ";\n";
  mathematica << "contentCase" << N << " = " << content(sym::CasDialect::mathematica) << ";\n"
              << "primitiveCase" << N << " = "
              << sym::to_cas_text(split.primitive, sym::CasDialect::mathematica) << ";\n"
              << "detCase" << N << " = contentCase" << N << "*primitiveCase" << N << ";\n";
  sympy << "content_case" << N << " = " << content(sym::CasDialect::sympy) << "\n"
        << "primitive_case" << N << " = " << sym::to_cas_text(split.primitive, sym::CasDialect::sympy)
        << "\n"
        << "det_case" << N << " = content_case" << N << "*primitive_case" << N << "\n";
  tex << "% case " << N << ": det_" << N << " = C_" << N << " P_" << N << "\n\\[ C_" << N << " = "
      << sym::to_latex(split.content_factors.front().first);
  for (std::size_t k = 1; k < split.content_factors.size(); ++k) {
    const auto& [f, mult] = split.content_factors[k];
    tex << " \\left(" << sym::to_latex(f) << "\\right)" << (mult > 1 ? "^{" + std::to_string(mult) + "}" : "");
  }
  tex << " \\]\n\\[ P_" << N << "(x, y, z) = " << sym::to_latex(split.primitive) << " \\]\n";
}

/// One line per case: content factors, primitive part, irreducibility.
std::string case_summary(int n, const sym::DerivedCase& d) {
  std::ostringstream os;
  os << "case " << n << ": det_basis = " << content_text(d.split, sym::CasDialect::maple);
  const std::vector<sym::Var> mains = {sym::Var::x, sym::Var::y, sym::Var::z};
  os << " * P(x, y, z), P of degree " << d.split.primitive.total_degree(mains) << " with "
     << d.split.primitive.collect(mains).size() << " monomials in (x, y, z), "
     << (d.split.primitive_irreducible ? "proven irreducible" : "irreducibility not proven");
  return os.str();
}

}  // namespace

std::string mechanism_fingerprint(const geometry::Mechanism& m) {
  return fingerprint(geometry::mechanism_to_json(m, geometry::Units{}));
}

DerivedLoci derive_loci(const geometry::Mechanism& m, const std::string& mechanism_path,
                        const std::string& command) {
  DerivedLoci result;
  result.fingerprint = mechanism_fingerprint(m);
  const std::string& print = result.fingerprint;
  const std::string stem = file_stem(mechanism_path);
  const auto start = std::chrono::steady_clock::now();
  const std::vector<sym::SymbolicLeg> legs = sym::mechanism_legs(m);
  std::string coordinates;  // the exact coordinates [m] the tables are derived from
  for (std::size_t i = 0; i < legs.size(); ++i) {
    for (const auto& [label, point] : {std::pair<std::string, const sym::Polynomial*>{"p_", legs[i].base},
                                      {"b_", legs[i].platform}}) {
      coordinates += (coordinates.empty() ? "" : ", ") + label + std::to_string(i + 1) + " = (";
      for (int k = 0; k < 3; ++k) coordinates += (k ? ", " : "") + sym::to_cas_text(point[k]);
      coordinates += ")";
    }
  }
  coordinates += " m";
  Json out;
  out["pmloci_version"] = PMLOCI_VERSION;
  out["command"] = command;
  out["mechanism"] = {{"path", mechanism_path}, {"name", m.name}, {"source", m.source}};
  out["mechanism_fingerprint"] = print;
  out["units"] = {{"length", "m"}, {"angle", "rad"}};
  out["euler"] = "standard (1.1) Q = Rz(phi) Rx(theta) Ry(psi); variables cphi = cos(phi), ...";
  std::vector<sym::KernelSpec> kernels;
  std::ostringstream tex, maple, mathematica, sympy;
  const std::string about = "Type II loci of " + m.name + " (pmloci " + command +
                            "). Lengths in m; cphi = cos(phi), sphi = sin(phi), ... of the "
                            "standard Euler angles (1.1). det_caseN = content_caseN * "
                            "primitive_caseN modulo cphi^2 + sphi^2 = 1 (and theta, psi).";
  tex << "% " << about << "\n";
  maple << "# " << about << "\n# Maple: read \"" << stem << "_type2.txt\";\n";
  mathematica << "(* " << about << " Mathematica: Get[\"" << stem << "_type2.m\"] *)\n";
  sympy << "# " << about << "\n# SymPy: exec(open(\"" << stem << "_type2.py\").read())\n"
        << "from sympy import Rational, symbols\n"
        << "x, y, z, cphi, sphi, ctheta, stheta, cpsi, spsi = symbols("
           "\"x y z cphi sphi ctheta stheta cpsi spsi\")\n";
  for (auto c : {sym::ActuationCase::case1, sym::ActuationCase::case2}) {
    const int n = static_cast<int>(c);
    sym::DerivedCase derived = sym::derive_case(m, c);
    const sym::Polynomial& d = derived.det;
    const sym::ContentSplit& split = derived.split;
    const std::vector<sym::Var> mains = {sym::Var::x, sym::Var::y, sym::Var::z};
    Json cj = sym::locus_table_json(derived.table);
    cj["meaning"] = n == 1 ? "det of the line basis of (theta_i2, theta_i3); det(A1) = this * "
                             "prod_i (-sin Dtheta_i3 / rho_i)"
                           : "det(A2) of (theta_i1, Dtheta_i3) (eq. (4.38))";
    cj["content"] = sym::to_cas_text(split.content);
    cj["content_constant"] = sym::to_cas_text(split.content_factors.front().first);
    cj["primitive_irreducible"] = split.primitive_irreducible;
    cj["certificate"] = split.certificate + "; the coefficients are those of " + m.name +
                        " (fingerprint " + print + "): " + coordinates;
    cj["degree"] = {{"x", d.degree(sym::Var::x)}, {"y", d.degree(sym::Var::y)},
                    {"z", d.degree(sym::Var::z)}, {"total", d.total_degree(mains)}};
    cj["monomials_xyz"] = d.collect(mains).size();
    out["case" + std::to_string(n)] = cj;
    result.summary.push_back(case_summary(n, derived));
    kernels.push_back({"type2_case" + std::to_string(n) + "_det",
                       std::string(cj["meaning"]) + ".\nMechanism: " + m.name + ".",
                       d,
                       {sym::Var::cphi, sym::Var::sphi, sym::Var::ctheta, sym::Var::stheta,
                        sym::Var::cpsi, sym::Var::spsi},
                       n == 1 ? std::vector<sym::Var>{sym::Var::x, sym::Var::y} : mains});
    write_factored(n, split, tex, maple, mathematica, sympy);
    (n == 1 ? result.case1 : result.case2) = std::move(derived.table);
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out["derivation_seconds"] = result.seconds;
  const std::string header = sym::emit_cpp_header(
      "pmloci " + command + " " + std::filesystem::path(mechanism_path).filename().string(),
      "Monsarrat (2001), eqs. (4.5), (4.30); mechanism fingerprint " + print,
      "pmloci_derived", kernels);
  const std::vector<std::pair<std::string, std::pair<std::string, std::string>>> outputs = {
      {stem + "_type2.gen.hpp", {header, "C++ kernels template <class Scalar>"}},
      {stem + "_type2.tex", {tex.str(), "LaTeX of the loci"}},
      {stem + "_type2.txt", {maple.str(), "Maple (read \"FILE\")"}},
      {stem + "_type2.m", {mathematica.str(), "Mathematica (Get[\"FILE\"])"}},
      {stem + "_type2.py", {sympy.str(), "SymPy (exec)"}},
      {stem + ".loci.json", {out.dump(1) + "\n", "exact coefficient tables of both cases, "
                                                  "factorisation, fingerprint"}}};
  for (const auto& [name, content] : outputs) result.files.push_back({name, content.first, content.second});
  return result;
}

loci::Type2Locus type2_locus_for(const geometry::Mechanism& m, loci::ActuationCase c) {
  if (m.family.has_value()) return loci::Type2Locus::family(m, c);
  return loci::Type2Locus::from_table(
      sym::derive_case(m, c == loci::ActuationCase::case1 ? sym::ActuationCase::case1
                                                          : sym::ActuationCase::case2)
          .table);
}

}  // namespace pmloci::report
