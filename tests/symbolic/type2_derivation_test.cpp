// Exact derivation of the Type II loci (thesis, sections 4.2.5-4.2.6, 4.3.3, appendix A).
#include "symbolic/type2_derivation.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include <Eigen/LU>

#include "geometry/actuated_line_basis.hpp"
#include "geometry/jacobians.hpp"
#include "symbolic/ginac_bridge.hpp"
#include "symbolic/locus_table.hpp"
#include "tests/geometry/test_mechanisms.hpp"

namespace pmloci::symbolic {
namespace {

using GiNaC::ex;

ex sym(Var v) { return ginac_symbol(v); }

Polynomial parallel(const Polynomial& p) {  // theta = psi = 0
  return p.substitute(Var::stheta, mpq_class(0))
      .substitute(Var::ctheta, mpq_class(1))
      .substitute(Var::spsi, mpq_class(0))
      .substitute(Var::cpsi, mpq_class(1));
}

// Oracle: GiNaC. det = content * primitive as an identity of expanded GiNaC polynomials; the
// content of case 1 is -27/8 b^3 r cos(theta) cos(psi) and the primitive part is a conic
// (degree 2 in x and y, no z), proven irreducible.
TEST(Type2Derivation, Case1FactorsIntoVerticalPlatformTimesConic) {
  const Polynomial d = type2_determinant(family_legs(), ActuationCase::case1);
  EXPECT_EQ(d.degree(Var::z), 0);
  EXPECT_EQ(d.degree(Var::sqrt3), 0);
  const ContentSplit s = split_content(d, {Var::x, Var::y, Var::z});
  EXPECT_TRUE((to_ginac(s.content) * to_ginac(s.primitive) - to_ginac(d)).expand().is_zero());
  const ex expected = ex(GiNaC::numeric(-27, 8)) * GiNaC::pow(sym(Var::b), 3) * sym(Var::r) *
                      sym(Var::ctheta) * sym(Var::cpsi);
  EXPECT_TRUE((to_ginac(s.content) - expected).expand().is_zero()) << to_cas_text(s.content);
  EXPECT_EQ(s.primitive.total_degree({Var::x, Var::y}), 2);
  EXPECT_TRUE(s.primitive_irreducible) << s.certificate;
}

// Oracle: the printed (A.13). The thesis's conic E1 x^2 + ... + E6 is a constant multiple of the
// derived conic modulo c^2 + s^2 = 1 (ERRATA: (A.11) is (A.10) divided by -3 sqrt3 / 4).
TEST(Type2Derivation, ConicMatchesA13) {
  const ex b = sym(Var::b), r = sym(Var::r), x = sym(Var::x), y = sym(Var::y);
  const ex cf = sym(Var::cphi), sf = sym(Var::sphi), ct = sym(Var::ctheta), st = sym(Var::stheta),
           cp = sym(Var::cpsi), sp = sym(Var::spsi);
  const ex E1 = 2 * r * b * cf * st * sp + 2 * r * b * sf * cp;
  const ex E2 = 2 * r * b * sf * ct;
  const ex E3 = 2 * r * b * cf * ct - 2 * r * b * cf * cp + 2 * r * b * sf * st * sp;
  const ex E4 = -r * b * b * sf * sf * st * sp * cp - 2 * r * b * b * cf * cf * st * sp * ct +
                r * b * b * cf * cp * cp * sf - 2 * b * b * cf * cp * r * sf * ct +
                r * r * b * cf * st * sp + r * b * b * cf * cf * cp * st * sp + r * r * b * sf * cp -
                r * b * b * sf * st * st * sp * sp * cf - r * r * sf * ct * b +
                r * b * b * cf * ct * ct * sf;
  const ex E5 = -r * r * b * sf * st * sp - r * b * b * cf * cf * cp * cp + r * r * b * cf * cp -
                b * b * sf * sf * cp * r * ct + 2 * r * b * b * sf * cp * cf * st * sp +
                r * b * b * sf * sf * ct * ct - r * b * b * sf * sf * st * st * sp * sp +
                r * b * b * cf * cf * cp * ct - r * r * b * cf * ct -
                2 * b * b * cf * st * sp * r * sf * ct;
  const ex E6 =
      -r * pow(b, 3) * pow(sf, 3) * cp * cp * ct - r * pow(b, 3) * sf * sf * cp * ct * cf * st * sp -
      pow(r, 3) * b * sf * ct - pow(r, 3) * b * sf * cp + r * r * b * b * sf * ct * ct * cf +
      r * r * b * b * cf * cf * st * sp * cp + r * r * b * b * cf * cf * st * sp * ct -
      r * r * b * b * sf * sf * ct * st * sp - r * r * b * b * sf * sf * cp * st * sp -
      r * pow(b, 3) * sf * cp * cp * cf * cf * ct + 2 * r * r * b * b * sf * ct * cf * cp +
      r * r * b * b * sf * cp * cp * cf - r * r * b * b * cf * st * st * sp * sp * sf -
      r * pow(b, 3) * pow(cf, 3) * st * sp * cp * ct - pow(r, 3) * b * cf * st * sp -
      r * pow(b, 3) * sf * ct * ct * cf * cf * cp - r * pow(b, 3) * pow(sf, 3) * ct * ct * cp;
  const Polynomial thesis = from_ginac(E1 * x * x + E2 * y * y + E3 * x * y + E4 * x + E5 * y + E6);
  const ContentSplit s =
      split_content(type2_determinant(family_legs(), ActuationCase::case1), {Var::x, Var::y});
  // thesis = k * primitive for one rational k: compare the y^2 coefficient, then everything.
  const auto ty = thesis.collect({Var::x, Var::y}), py = s.primitive.collect({Var::x, Var::y});
  ASSERT_EQ(ty.size(), py.size());
  // E2 = 2 r b sphi ctheta; the primitive's y^2 coefficient is a rational multiple of it.
  const Polynomial e2 = ty.back().second, p2 = py.back().second;
  const mpq_class k = e2.sorted_terms().front().second / p2.sorted_terms().front().second;
  const Monomial rb = monomial(Var::r) + monomial(Var::b);
  Polynomial scaled;
  for (const auto& [m, c] : s.primitive.terms()) scaled.add_term(m + rb, c * k);
  EXPECT_TRUE(scaled == thesis) << "k = " << k;
}

// Oracle: thesis (4.20) for case 1 and (4.43) for case 2 (parallel platform), with the sign of
// (4.43) corrected (ERRATA): 27/4 b^3 r sphi (x^2 + y^2 - R^2) and
// -27/4 z^3 b^3 (b - r cphi) (x^2 + y^2 - R^2), R^2 = b^2 + r^2 - 2 b r cphi.
TEST(Type2Derivation, ParallelPlatformFactorisations) {
  const ex b = sym(Var::b), r = sym(Var::r), x = sym(Var::x), y = sym(Var::y), z = sym(Var::z),
           cf = sym(Var::cphi), sf = sym(Var::sphi);
  const ex cyl = x * x + y * y - (b * b + r * r - 2 * b * r * cf);
  const Polynomial p1 = parallel(type2_determinant(family_legs(), ActuationCase::case1));
  const Polynomial p2 = parallel(type2_determinant(family_legs(), ActuationCase::case2));
  EXPECT_TRUE((to_ginac(p1) - GiNaC::numeric(27, 4) * pow(b, 3) * r * sf * cyl).expand().is_zero());
  EXPECT_TRUE((to_ginac(p2) + GiNaC::numeric(27, 4) * pow(z, 3) * pow(b, 3) * (b - r * cf) * cyl)
                  .expand()
                  .is_zero());
  EXPECT_FALSE((to_ginac(p2) - GiNaC::numeric(27, 4) * pow(z, 3) * pow(b, 3) * (b - r * cf) * cyl)
                   .expand()
                   .is_zero());  // the printed sign of (4.43)
}

// Oracle: the thesis's structure of S_Q (4.39)-(4.42): degree 4 in x and in y, 3 in z, total 5,
// 46 coefficients c(n,m,k); content 27/32 b^3, primitive part irreducible.
TEST(Type2Derivation, Case2StructureAndFactorisation) {
  const Polynomial d = type2_determinant(family_legs(), ActuationCase::case2);
  EXPECT_EQ(d.degree(Var::x), 4);
  EXPECT_EQ(d.degree(Var::y), 4);
  EXPECT_EQ(d.degree(Var::z), 3);
  EXPECT_EQ(d.total_degree({Var::x, Var::y, Var::z}), 5);
  EXPECT_EQ(d.collect({Var::x, Var::y, Var::z}).size(), 46u);
  const ContentSplit s = split_content(d, {Var::x, Var::y, Var::z});
  EXPECT_TRUE((to_ginac(s.content) - GiNaC::numeric(27, 32) * pow(sym(Var::b), 3)).expand().is_zero())
      << to_cas_text(s.content);
  EXPECT_TRUE(s.primitive_irreducible) << s.certificate;
}

// Oracle: det(A) of the numeric Jacobian divided by the leg factors, at 1000 random poses, for
// the exact-rational derivation of a non-symmetric mechanism and of the prototype, both cases,
// evaluated through the table file that `pmloci derive` writes; relative 1e-9 (Hadamard scale).
TEST(Type2Derivation, NumericMechanismsMatchDoubleDeterminant) {
  for (const geometry::Mechanism& m :
       {test::asymmetric_mechanism(),
        geometry::load_mechanism(test::mechanism_path("prototype_table_3_1.json"))}) {
    for (auto c : {ActuationCase::case1, ActuationCase::case2}) {
      const Polynomial d = type2_determinant(mechanism_legs(m), c);
      // Through the file format of `pmloci derive`: write the table, read it with loci.
      const std::string path = ::testing::TempDir() + "/pmloci_table_test.loci.json";
      {
        nlohmann::json j;
        j["mechanism_fingerprint"] = "written by this test";  // required by the table reader
        j[c == ActuationCase::case1 ? "case1" : "case2"] = locus_table_json(make_locus_table(d, c));
        std::ofstream(path) << j.dump();
      }
      const loci::Type2Locus locus = loci::Type2Locus::from_table(
          loci::load_locus_table(path, c == ActuationCase::case1 ? loci::ActuationCase::case1
                                                                 : loci::ActuationCase::case2));
      std::remove(path.c_str());
      geometry::Mechanism mc = m;
      geometry::set_actuation(mc, c == ActuationCase::case1
                                      ? std::vector<geometry::Joint>{geometry::Joint::theta2,
                                                                     geometry::Joint::theta3}
                                      : std::vector<geometry::Joint>{geometry::Joint::theta1,
                                                                     geometry::Joint::delta_theta3});
      const auto poses = test::random_reachable_poses(mc, 21, 1000);
      ASSERT_EQ(poses.size(), 1000u);
      for (const geometry::Pose& pose : poses) {
        // det(A) of the numeric Jacobian (geometry/jacobians.hpp) over the leg factors.
        const geometry::InverseKinematics ik = geometry::solve_ik(mc, pose);
        const geometry::Jacobians jac = geometry::jacobians(mc, ik);
        double factor = 1.0, hadamard = 1.0;
        if (c == ActuationCase::case1) {
          for (const auto& k : ik.legs) factor *= -k.sin_delta / k.rho;
        }
        for (Eigen::Index r = 0; r < 6; ++r) hadamard *= jac.A.row(r).norm();
        EXPECT_NEAR(locus.det_basis(pose), jac.det_A / factor, 1e-9 * hadamard / std::abs(factor));
      }
    }
  }
}

// Oracle: rationals. Decimals of a file become exact: 0.242487 m is 242487/1000000.
TEST(Type2Derivation, ExactDecimals) {
  EXPECT_EQ(exact_decimal(0.242487), mpq_class(242487, 1000000));
  EXPECT_EQ(exact_decimal(-140.0), mpq_class(-140));
  EXPECT_EQ(exact_decimal(1e-7), mpq_class(1, 10000000));
  EXPECT_THROW(exact_decimal(std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace pmloci::symbolic
