#include "geometry/polynomial_roots.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/check.hpp"

namespace pmloci::geometry {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

/// Safeguarded Newton iterations of one bracketed root (bisection alone needs <= 1100 steps to
/// reach the smallest double, Newton converges in a handful).
constexpr int kMaxRootIterations = 200;

inline void horner_with_derivative(const double* a, int n, double t, double& v, double& d) {
  v = a[n];
  d = 0.0;
  for (int k = n - 1; k >= 0; --k) {
    d = d * t + v;
    v = v * t + a[k];
  }
}

/// The root of a monotone p in (lo, hi) with sign(p(lo)) = sign(flo) != sign(p(hi)).
double bracketed_root(const double* a, int n, double lo, double hi, double flo, double xtol) {
  double x = 0.5 * (lo + hi);
  for (int it = 0; it < kMaxRootIterations; ++it) {
    double f = 0.0, d = 0.0;
    horner_with_derivative(a, n, x, f, d);
    if (f == 0.0) return x;
    if ((f < 0.0) == (flo < 0.0)) {
      lo = x;
    } else {
      hi = x;
    }
    double next = x - f / d;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // also catches d == 0 (inf, nan)
    if (std::abs(next - x) <= xtol || hi - lo <= xtol) return next;
    x = next;
  }
  return x;
}

int roots_recursive(const double* a, int n, double lo, double hi, double xtol, double* out) {
  while (n > 0 && a[n] == 0.0) --n;  // degree drop
  if (n <= 0) return 0;
  if (n == 1) {
    const double r = -a[0] / a[1];
    if (r > lo && r < hi) {
      out[0] = r;
      return 1;
    }
    return 0;
  }
  double d[kMaxRootDegree];
  for (int k = 1; k <= n; ++k) d[k - 1] = k * a[k];
  double x[kMaxRootDegree + 2], f[kMaxRootDegree + 2];
  x[0] = lo;
  const int m = roots_recursive(d, n - 1, lo, hi, xtol, x + 1);
  x[m + 1] = hi;
  for (int i = 0; i <= m + 1; ++i) f[i] = horner(a, n, x[i]);
  // p is monotone between consecutive breakpoints: a sign change brackets one root; an exact
  // zero at a critical point is the root if the signs around it differ.
  int count = 0, last = -1, pending = -1;
  for (int i = 0; i <= m + 1; ++i) {
    if (f[i] == 0.0) {
      if (i > 0 && i < m + 1 && pending < 0) pending = i;
      continue;
    }
    if (last >= 0 && (f[i] < 0.0) != (f[last] < 0.0)) {
      out[count++] = pending >= 0 ? x[pending] : bracketed_root(a, n, x[last], x[i], f[last], xtol);
    }
    last = i;
    pending = -1;
  }
  return count;
}

}  // namespace

int real_roots_in_interval(const double* a, int n, double lo, double hi, double* roots) {
  PMLOCI_CHECK_ARG(n >= 0 && n <= kMaxRootDegree,
                   "degree must be in [0, " << kMaxRootDegree << "], got " << n);
  PMLOCI_CHECK_ARG(lo < hi, "expected lo < hi, got [" << lo << ", " << hi << "]");
  const double xtol = 4.0 * kEps * std::max(std::abs(lo), std::abs(hi));
  return roots_recursive(a, n, lo, hi, xtol, roots);
}

bool is_zero_polynomial(const double* a, int n) {
  for (int k = 0; k <= n; ++k) {
    if (a[k] != 0.0) return false;
  }
  return true;
}

}  // namespace pmloci::geometry
