#pragma once
/// \file radical_number.hpp
/// Exact real numbers of Z[sqrt e_0, sqrt e_1, sqrt e_2] (positive integer radicands e_i, the
/// positive square roots), with exact sign. Internal to geometry/exact: the actuated lines of the
/// joints theta_i2, theta_i3 have coordinates in Q(sqrt E_i), one radical per leg (see
/// mechanism_singularity.cpp), so exact dependencies between lines of different legs live in
/// this ring.
///
/// The sign of x + y sqrt(e) (x, y in the ring with one radical fewer) is decided recursively:
/// if x and y have the same sign (or one is zero) that sign, otherwise
/// sign(x) * sign(x^2 - e y^2). No assumption is made on the radicands (they may be dependent,
/// e.g. e_1 = 4 e_0): the sign, hence the zero test, is exact in every case.

#include <gmpxx.h>

#include <array>

namespace pmloci::geometry::exact::detail {

/// The radicands e_0 .. e_{count-1} (at most 3) and the products of their subsets.
class RadicalBasis {
 public:
  static constexpr int kMaxRadicals = 3;
  /// Adds sqrt(e), e > 0, and returns its index. @throws std::invalid_argument when full or e <= 0.
  int add(const mpz_class& e);
  int count() const { return count_; }
  const mpz_class& radicand(int i) const { return factor_[1u << i]; }
  /// Product of the radicands whose bits are set in `mask`.
  const mpz_class& factor(unsigned mask) const { return factor_[mask]; }

 private:
  std::array<mpz_class, 8> factor_{1, 1, 1, 1, 1, 1, 1, 1};
  int count_ = 0;
};

/// sum over masks of c[mask] * sqrt(factor(mask)), integer coefficients.
class RadicalNumber {
 public:
  static constexpr unsigned kComponents = 8;

  RadicalNumber() = default;
  RadicalNumber(int n) : c_{} { c_[0] = n; }  // NOLINT: implicit, like an integer literal
  explicit RadicalNumber(const mpz_class& n) : c_{} { c_[0] = n; }
  /// c * sqrt(e_i) of `basis` (which must outlive the number).
  static RadicalNumber radical(const RadicalBasis& basis, int i, const mpz_class& c);

  const mpz_class& coefficient(unsigned mask) const { return c_[mask]; }
  const RadicalBasis* basis() const { return basis_; }

  RadicalNumber& operator+=(const RadicalNumber& o);
  RadicalNumber& operator-=(const RadicalNumber& o);
  friend RadicalNumber operator+(RadicalNumber a, const RadicalNumber& b) { return a += b; }
  friend RadicalNumber operator-(RadicalNumber a, const RadicalNumber& b) { return a -= b; }
  friend RadicalNumber operator-(const RadicalNumber& a);
  friend RadicalNumber operator*(const RadicalNumber& a, const RadicalNumber& b);

  /// -1, 0 or +1: the exact sign of the real number.
  int sign() const;
  /// Number of radicals that may have non-zero coefficients (0 .. 3).
  int radical_count() const;
  /// gcd of the coefficients folded into g (g = gcd(g, c_k) for all k).
  void fold_gcd(mpz_class& g) const;
  /// Divides every coefficient by g, which must divide all of them.
  void divide_exact(const mpz_class& g);

 private:
  const RadicalBasis* basis_ = nullptr;
  std::array<mpz_class, kComponents> c_{};
};

inline bool is_zero(const RadicalNumber& x) { return x.sign() == 0; }
inline int sign_of(const RadicalNumber& x) { return x.sign(); }

}  // namespace pmloci::geometry::exact::detail
