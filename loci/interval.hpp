#pragma once
/// \file interval.hpp
/// A closed real interval [lo, hi] with outward rounding, for certified bounds in loci/ (which
/// does not depend on CGAL). Every operation is computed in round-to-nearest and each bound is
/// then moved one ulp outwards (as std::nextafter), which encloses the exact result because a
/// correctly rounded operation errs by at most half an ulp. Exact zeros stay exact (0 * x = 0,
/// 0 + x = x), so structural zeros of a matrix remain point zeros.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include <Eigen/Core>

namespace pmloci::loci {

struct Interval {
  double lo = 0.0, hi = 0.0;

  Interval() = default;
  Interval(double v) : lo(v), hi(v) {}  // NOLINT: implicit, a double is a point interval
  Interval(double l, double h) : lo(l), hi(h) {}

  bool contains_zero() const { return lo <= 0.0 && hi >= 0.0; }
  bool is_point_zero() const { return lo == 0.0 && hi == 0.0; }
  /// +1 or -1 if the interval excludes 0, else 0 (undecided or zero).
  int sign() const { return lo > 0.0 ? 1 : (hi < 0.0 ? -1 : 0); }
};

namespace detail {
/// The next double above x (x itself if +inf or NaN): std::nextafter(x, +inf) without the call.
inline double round_up(double x) {
  if (!(x < std::numeric_limits<double>::infinity())) return x;
  if (x == 0.0) return std::numeric_limits<double>::denorm_min();
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  bits = x > 0.0 ? bits + 1 : bits - 1;
  std::memcpy(&x, &bits, sizeof bits);
  return x;
}
/// The next double below x.
inline double round_down(double x) { return -round_up(-x); }
}  // namespace detail

inline Interval operator+(const Interval& a, const Interval& b) {
  if (a.is_point_zero()) return b;
  if (b.is_point_zero()) return a;
  return {detail::round_down(a.lo + b.lo), detail::round_up(a.hi + b.hi)};
}
inline Interval operator-(const Interval& a) { return {-a.hi, -a.lo}; }
inline Interval operator-(const Interval& a, const Interval& b) { return a + (-b); }
inline Interval operator*(const Interval& a, const Interval& b) {
  if (a.is_point_zero() || b.is_point_zero()) return Interval(0.0);
  const double p[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
  return {detail::round_down(*std::min_element(p, p + 4)), detail::round_up(*std::max_element(p, p + 4))};
}
/// a / b; the whole real line if b contains 0.
inline Interval operator/(const Interval& a, const Interval& b) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (b.contains_zero()) return {-inf, inf};
  if (a.is_point_zero()) return Interval(0.0);
  const double p[4] = {a.lo / b.lo, a.lo / b.hi, a.hi / b.lo, a.hi / b.hi};
  return {detail::round_down(*std::min_element(p, p + 4)), detail::round_up(*std::max_element(p, p + 4))};
}
inline Interval& operator+=(Interval& a, const Interval& b) { return a = a + b; }
inline Interval& operator-=(Interval& a, const Interval& b) { return a = a - b; }
inline Interval& operator*=(Interval& a, const Interval& b) { return a = a * b; }

/// {x^2 : x in a} (tighter than a * a when a contains 0).
inline Interval square(const Interval& a) {
  if (a.is_point_zero()) return Interval(0.0);
  const double l = std::abs(a.lo), h = std::abs(a.hi);
  const double mx = std::max(l, h);
  const double mn = a.contains_zero() ? 0.0 : std::min(l, h);
  return {mn == 0.0 ? 0.0 : detail::round_down(mn * mn), detail::round_up(mx * mx)};
}
/// sqrt over the non-negative part of a (a must not lie entirely below 0).
inline Interval sqrt(const Interval& a) {
  const double l = std::max(0.0, a.lo);
  return {l == 0.0 ? 0.0 : std::max(0.0, detail::round_down(std::sqrt(l))),
          detail::round_up(std::sqrt(std::max(0.0, a.hi)))};
}
/// a intersected with [l, h] (a must meet it).
inline Interval clamp(const Interval& a, double l, double h) {
  return {std::max(a.lo, l), std::min(a.hi, h)};
}

}  // namespace pmloci::loci

namespace Eigen {
/// Lets Eigen matrices (actuated_line_basis.hpp) hold intervals.
template <>
struct NumTraits<pmloci::loci::Interval> : GenericNumTraits<pmloci::loci::Interval> {
  using Real = pmloci::loci::Interval;
  using NonInteger = pmloci::loci::Interval;
  using Nested = pmloci::loci::Interval;
  using Literal = pmloci::loci::Interval;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 2,
    AddCost = 4,
    MulCost = 8
  };
};
}  // namespace Eigen
