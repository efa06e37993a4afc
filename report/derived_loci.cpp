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

Json factors_json(const std::vector<std::pair<sym::Polynomial, int>>& factors) {
  Json j = Json::array();
  for (const auto& [f, m] : factors) j.push_back({{"factor", sym::to_cas_text(f)}, {"multiplicity", m}});
  return j;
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
  Json out;
  out["pmloci_version"] = PMLOCI_VERSION;
  out["command"] = command;
  out["mechanism"] = {{"path", mechanism_path}, {"name", m.name}, {"source", m.source}};
  out["mechanism_fingerprint"] = print;
  out["units"] = {{"length", "m"}, {"angle", "rad"}};
  out["euler"] = "standard (1.1) Q = Rz(phi) Rx(theta) Ry(psi); variables cphi = cos(phi), ...";
  std::vector<sym::KernelSpec> kernels;
  std::ostringstream tex, txt;
  tex << "% Type II loci of " << m.name << " (pmloci " << command << "). Lengths in m.\n";
  txt << "# Type II loci of " << m.name << " (pmloci " << command
      << "). Lengths in m; cphi = cos(phi) ...\n";
  for (auto c : {sym::ActuationCase::case1, sym::ActuationCase::case2}) {
    const int n = static_cast<int>(c);
    const sym::Polynomial d = sym::type2_determinant(legs, c);
    const std::vector<sym::Var> mains = {sym::Var::x, sym::Var::y, sym::Var::z};
    const sym::ContentSplit split = sym::split_content(d, mains);
    loci::LocusTable table = sym::make_locus_table(d, c);
    Json cj = sym::locus_table_json(table);
    (n == 1 ? result.case1 : result.case2) = std::move(table);
    cj["meaning"] = n == 1 ? "det of the line basis of (theta_i2, theta_i3); det(A1) = this * "
                             "prod_i (-sin Dtheta_i3 / rho_i)"
                           : "det(A2) of (theta_i1, Dtheta_i3) (eq. (4.38))";
    cj["content_factors"] = factors_json(split.content_factors);
    cj["primitive_irreducible"] = split.primitive_irreducible;
    cj["certificate"] = split.certificate;
    cj["degree"] = {{"x", d.degree(sym::Var::x)}, {"y", d.degree(sym::Var::y)},
                    {"z", d.degree(sym::Var::z)}, {"total", d.total_degree(mains)}};
    cj["monomials_xyz"] = d.collect(mains).size();
    out["case" + std::to_string(n)] = cj;
    kernels.push_back({"type2_case" + std::to_string(n) + "_det",
                       std::string(cj["meaning"]) + ".\nMechanism: " + m.name + ".",
                       d,
                       {sym::Var::cphi, sym::Var::sphi, sym::Var::ctheta, sym::Var::stheta,
                        sym::Var::cpsi, sym::Var::spsi},
                       n == 1 ? std::vector<sym::Var>{sym::Var::x, sym::Var::y} : mains});
    tex << "% case " << n << "\n\\[ \\det_{" << n << "} = " << sym::to_latex(d) << " \\]\n";
    txt << "det_case" << n << " := " << sym::to_cas_text(d) << ";\n";
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out["derivation_seconds"] = result.seconds;
  const std::string header = sym::emit_cpp_header(
      "pmloci " + command + " " + std::filesystem::path(mechanism_path).filename().string(),
      "Monsarrat (2001), eqs. (4.5), (4.30); mechanism fingerprint " + print,
      "pmloci_derived", kernels);
  result.files = {
      {stem + "_type2.gen.hpp", header, "C++ kernels template <class Scalar>"},
      {stem + "_type2.tex", tex.str(), "LaTeX of the loci"},
      {stem + "_type2.txt", txt.str(), "text for Maple, Mathematica, SymPy"},
      {stem + ".loci.json", out.dump(1) + "\n",
       "exact coefficient tables of both cases, factorisation, fingerprint"}};
  return result;
}

}  // namespace pmloci::report
