// Writes loci/generated/type2_family.gen.hpp: the Type II locus kernels of the equilateral family
// (symbolic b, r) for both actuation cases. Usage: pmloci_derive_loci --out DIR
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "symbolic/emit_cpp.hpp"
#include "symbolic/ginac_bridge.hpp"
#include "symbolic/type2_derivation.hpp"

using namespace pmloci::symbolic;

int main(int argc, char** argv) {
  std::string out_dir;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--out") == 0 && i + 1 < argc) out_dir = argv[++i];
  }
  if (out_dir.empty()) {
    std::cerr << "usage: pmloci_derive_loci --out DIR\n";
    return 2;
  }
  const std::vector<Var> params = {Var::b,      Var::r,      Var::cphi, Var::sphi,
                                   Var::ctheta, Var::stheta, Var::cpsi, Var::spsi};
  const std::vector<SymbolicLeg> legs = family_legs();
  const Polynomial d1 = type2_determinant(legs, ActuationCase::case1);
  const Polynomial d2 = type2_determinant(legs, ActuationCase::case2);
  const ContentSplit s1 = split_content(d1, {Var::x, Var::y, Var::z});
  const std::vector<KernelSpec> kernels = {
      {"type2_case1_det",
       "Case 1 (theta_i2, theta_i3 actuated), equilateral family: det of the polynomial line\n"
       "basis (eqs. (4.5), (A.10)); det(A1) = this * prod_i (-sin Dtheta_i3 / rho_i).\n"
       "Factorisation: " + to_cas_text(s1.content) + " * conic(x, y).\n"
       "Units: b, r, x, y in metres; c*, s* the cos and sin of the Euler angles (1.1).",
       d1, params, {Var::x, Var::y}},
      {"type2_case1_conic",
       "Case 1: the conic factor F_Q(x, y) = E1 x^2 + E2 y^2 + E3 x y + E4 x + E5 y + E6 of\n"
       "condition 5a (eqs. (4.16), (A.12)), normalised to coprime integer coefficients.",
       s1.primitive, params, {Var::x, Var::y}},
      {"type2_case2_det",
       "Case 2 (theta_i1, Dtheta_i3 actuated, 3-RRRS), equilateral family: det(A2) = S_Q(x, y, z)\n"
       "(eqs. (4.30), (4.38)-(4.42)); 46 monomials, degree 4 in x and y, 3 in z, total 5.",
       d2, params, {Var::x, Var::y, Var::z}},
  };
  const std::string text =
      emit_cpp_header("symbolic/derive_loci.cpp",
                      "Monsarrat (2001), eqs. (4.5), (4.30), (A.10); actuated_line_basis() on exact "
                      "polynomials.  Inputs: b, r, cos/sin of (phi, theta, psi), x, y, z",
                      "pmloci::loci::generated", kernels);
  std::filesystem::create_directories(out_dir);
  const std::filesystem::path path = std::filesystem::path(out_dir) / "type2_family.gen.hpp";
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream os(tmp, std::ios::binary);
    os << text;
    if (!os) {
      std::cerr << "pmloci_derive_loci: cannot write " << tmp << "\n";
      return 1;
    }
  }
  std::filesystem::rename(tmp, path);
  return 0;
}
