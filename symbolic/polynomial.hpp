#pragma once
/// \file polynomial.hpp
/// Sparse multivariate polynomials with exact rational coefficients (GMP) in the fixed set of
/// variables of pmloci's locus derivations, reduced modulo the trigonometric identities
/// c^2 + s^2 = 1 of the three Euler angles and sqrt3^2 = 3.
///
/// Normal form: every monomial has degree <= 1 in sphi, stheta, spsi and in sqrt3 (s^2 is
/// rewritten as 1 - c^2). This is the remainder modulo the Groebner basis
/// {s^2 + c^2 - 1 (x3), w^2 - 3} for any order with s > c, so two polynomials are equal on the
/// variety iff their normal forms are equal. The ring is the scalar type that flows through the
/// templated geometry (actuated_line_basis) for fast exact expansion; GiNaC takes over for
/// factorisation, gcd and printing (ginac_bridge.hpp).

#include <array>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <gmpxx.h>

namespace pmloci::symbolic {

/// The variables: position, (cos, sin) of the standard Euler angles (1.1), the equilateral
/// family's radii, and sqrt(3) (which the family's coordinates (A.2)-(A.3) contain).
enum class Var : int { x, y, z, cphi, sphi, ctheta, stheta, cpsi, spsi, b, r, sqrt3 };
inline constexpr int kVarCount = 12;
/// Names used in generated code, CAS text and JSON tables.
const char* var_name(Var v);

/// Exponent vector packed in 5-bit fields (degrees < 32 per variable).
using Monomial = std::uint64_t;
/// Exponent of `v` in `m`.
inline int exponent(Monomial m, Var v) {
  return static_cast<int>((m >> (5 * static_cast<int>(v))) & 31u);
}
/// The monomial v^e.
inline Monomial monomial(Var v, int e = 1) {
  return static_cast<Monomial>(e) << (5 * static_cast<int>(v));
}

class Polynomial {
 public:
  Polynomial() = default;
  Polynomial(int c);                // NOLINT(google-explicit-constructor): a constant
  Polynomial(double c);             // NOLINT: exact value of the double
  Polynomial(const mpq_class& c);   // NOLINT
  /// The variable v.
  static Polynomial variable(Var v);

  Polynomial& operator+=(const Polynomial& o);
  Polynomial& operator-=(const Polynomial& o);
  Polynomial& operator*=(const Polynomial& o);
  friend Polynomial operator+(Polynomial a, const Polynomial& b) { return a += b; }
  friend Polynomial operator-(Polynomial a, const Polynomial& b) { return a -= b; }
  friend Polynomial operator*(const Polynomial& a, const Polynomial& b);
  friend Polynomial operator-(Polynomial a);
  friend Polynomial operator/(Polynomial a, int d);
  bool operator==(const Polynomial& o) const;
  bool operator!=(const Polynomial& o) const { return !(*this == o); }

  bool is_zero() const { return terms_.empty(); }
  std::size_t size() const { return terms_.size(); }
  /// Terms sorted by monomial (ascending packed value): deterministic order.
  std::vector<std::pair<Monomial, mpq_class>> sorted_terms() const;
  const std::unordered_map<Monomial, mpq_class>& terms() const { return terms_; }
  /// Maximum exponent of v.
  int degree(Var v) const;
  /// Total degree in the listed variables.
  int total_degree(const std::vector<Var>& vars) const;

  /// Substitutes v := value (a rational) and returns the normal form.
  Polynomial substitute(Var v, const mpq_class& value) const;
  /// Substitutes v := p.
  Polynomial substitute(Var v, const Polynomial& p) const;
  /// Splits by the monomials in `vars`: map from the monomial in `vars` to its coefficient
  /// polynomial in the other variables. Sorted by monomial.
  std::vector<std::pair<Monomial, Polynomial>> collect(const std::vector<Var>& vars) const;
  /// Evaluates at a point given as values of all variables (double).
  double evaluate(const std::array<double, kVarCount>& values) const;

  /// Adds c * m (m must be in normal form).
  void add_term(Monomial m, const mpq_class& c);

 private:
  /// Adds c * m after reducing s^2 -> 1 - c^2 and sqrt3^2 -> 3 (exponents <= 2 on entry).
  void add_reduced(Monomial m, const mpq_class& c);
  std::unordered_map<Monomial, mpq_class> terms_;
};

/// Text of a monomial, e.g. "x^2*cphi*b" ("1" for the empty monomial).
std::string monomial_text(Monomial m);

}  // namespace pmloci::symbolic
