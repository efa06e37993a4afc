#pragma once
/// \file polynomial_roots.hpp
/// Real roots of univariate polynomials in double precision, used by the Type II sections of the
/// thesis's section 4.3.5 (the four roots of S_Q along a grid line), the singularity-free regions
/// and the event heights of the workspace sections.

namespace pmloci::geometry {

/// a[0] + a[1] t + ... + a[n] t^n by Horner's rule.
inline double horner(const double* a, int n, double t) {
  double v = a[n];
  for (int k = n - 1; k >= 0; --k) v = v * t + a[k];
  return v;
}

/// Largest degree accepted by real_roots_in_interval().
inline constexpr int kMaxRootDegree = 8;

/// Real roots of a univariate polynomial a[0] + a[1] t + ... + a[n] t^n in the open interval
/// (lo, hi), sorted, by the derivative cascade: the real roots of p' split [lo, hi] into
/// intervals where p is monotone, and a sign change of p on such an interval brackets exactly one
/// root, found by Newton's method safeguarded by bisection to full double precision.
/// Only roots where p changes sign are returned (odd multiplicity, once each); a root of even
/// multiplicity (a tangency) is not. Leading zero coefficients lower the degree (degree drop).
/// @param a coefficients, ascending powers; @param n degree bound, 0 <= n <= kMaxRootDegree.
/// @param[out] roots at least n entries. @return the number of roots written.
/// \note An identically zero polynomial has no roots here (check it with is_zero_polynomial()).
int real_roots_in_interval(const double* a, int n, double lo, double hi, double* roots);

/// True iff every coefficient a[0..n] is 0.
bool is_zero_polynomial(const double* a, int n);

}  // namespace pmloci::geometry
