#include "geometry/exact/detail/radical_number.hpp"

#include <algorithm>

#include "geometry/check.hpp"

namespace pmloci::geometry::exact::detail {

namespace {

using Components = std::array<mpz_class, RadicalNumber::kComponents>;

int sgn(const mpz_class& x) { return mpz_sgn(x.get_mpz_t()); }

/// Product in the ring with radicals 0 .. k-1 (components with bits >= k are zero).
Components multiply(const Components& a, const Components& b, unsigned k,
                    const RadicalBasis* basis) {
  Components r{};
  const unsigned n = 1u << k;
  mpz_class t;
  for (unsigned i = 0; i < n; ++i) {
    if (sgn(a[i]) == 0) continue;
    for (unsigned j = 0; j < n; ++j) {
      if (sgn(b[j]) == 0) continue;
      t = a[i] * b[j];
      const unsigned common = i & j;
      if (common != 0) t *= basis->factor(common);
      r[i ^ j] += t;
    }
  }
  return r;
}

/// Sign of the element with components c in the ring with radicals 0 .. k-1.
int sign_in(const Components& c, unsigned k, const RadicalBasis* basis) {
  if (k == 0) return sgn(c[0]);
  const unsigned half = 1u << (k - 1);
  Components x{}, y{};
  bool y_zero = true;
  for (unsigned i = 0; i < half; ++i) {
    x[i] = c[i];
    y[i] = c[i + half];
    y_zero = y_zero && sgn(y[i]) == 0;
  }
  const int sx = sign_in(x, k - 1, basis);
  if (y_zero) return sx;
  const int sy = sign_in(y, k - 1, basis);
  if (sx == 0) return sy;
  if (sx == sy) return sx;
  // x + y sqrt(e) with sign(x) = -sign(y): compare x^2 with e y^2.
  Components t = multiply(x, x, k - 1, basis);
  const Components yy = multiply(y, y, k - 1, basis);
  const mpz_class& e = basis->radicand(static_cast<int>(k - 1));
  for (unsigned i = 0; i < half; ++i) t[i] -= e * yy[i];
  return sx * sign_in(t, k - 1, basis);
}

}  // namespace

int RadicalBasis::add(const mpz_class& e) {
  PMLOCI_CHECK_ARG(count_ < kMaxRadicals, "at most " << kMaxRadicals << " radicals");
  PMLOCI_CHECK_ARG(sgn(e) > 0, "radicand must be > 0, got " << e.get_str());
  const int i = count_++;
  const unsigned bit = 1u << i;
  for (unsigned mask = 0; mask < bit; ++mask) factor_[mask | bit] = factor_[mask] * e;
  return i;
}

RadicalNumber RadicalNumber::radical(const RadicalBasis& basis, int i, const mpz_class& c) {
  RadicalNumber r;
  r.basis_ = &basis;
  r.c_[1u << i] = c;
  return r;
}

int RadicalNumber::radical_count() const {
  for (int k = 3; k > 0; --k) {
    for (unsigned mask = 1u << (k - 1); mask < (1u << k); ++mask) {
      if (sgn(c_[mask]) != 0) return k;
    }
  }
  return 0;
}

RadicalNumber& RadicalNumber::operator+=(const RadicalNumber& o) {
  if (basis_ == nullptr) basis_ = o.basis_;
  for (unsigned i = 0; i < kComponents; ++i) {
    if (sgn(o.c_[i]) != 0) c_[i] += o.c_[i];
  }
  return *this;
}

RadicalNumber& RadicalNumber::operator-=(const RadicalNumber& o) {
  if (basis_ == nullptr) basis_ = o.basis_;
  for (unsigned i = 0; i < kComponents; ++i) {
    if (sgn(o.c_[i]) != 0) c_[i] -= o.c_[i];
  }
  return *this;
}

RadicalNumber operator-(const RadicalNumber& a) {
  RadicalNumber r = a;
  for (mpz_class& x : r.c_) x = -x;
  return r;
}

RadicalNumber operator*(const RadicalNumber& a, const RadicalNumber& b) {
  RadicalNumber r;
  r.basis_ = a.basis_ != nullptr ? a.basis_ : b.basis_;
  const int k = std::max(a.radical_count(), b.radical_count());
  if (k == 0) {
    r.c_[0] = a.c_[0] * b.c_[0];
    return r;
  }
  r.c_ = multiply(a.c_, b.c_, static_cast<unsigned>(k), r.basis_);
  return r;
}

int RadicalNumber::sign() const {
  const int k = radical_count();
  if (k == 0) return sgn(c_[0]);
  return sign_in(c_, static_cast<unsigned>(k), basis_);
}

void RadicalNumber::fold_gcd(mpz_class& g) const {
  for (const mpz_class& x : c_) {
    if (sgn(x) != 0) mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), x.get_mpz_t());
  }
}

void RadicalNumber::divide_exact(const mpz_class& g) {
  for (mpz_class& x : c_) {
    if (sgn(x) != 0) mpz_divexact(x.get_mpz_t(), x.get_mpz_t(), g.get_mpz_t());
  }
}

}  // namespace pmloci::geometry::exact::detail
