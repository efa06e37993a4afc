#pragma once
// Exact construction helpers shared by the geometry/exact tests: rationals, seeded random
// rational points, lines of a given linear complex, permutations and rescalings of line sets.

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "geometry/exact/exact_line.hpp"

namespace pmloci::test {

using geometry::exact::ExactLine;
using geometry::exact::ExactPoint;
using geometry::exact::ExactVector3;
using geometry::exact::Rational;

inline Rational q(long n, long d = 1) { return Rational(n, static_cast<unsigned long>(d)); }

inline ExactVector3 v3(const Rational& x, const Rational& y, const Rational& z) {
  return ExactVector3(x, y, z);
}

/// Seeded source of small random rationals n / d, |n| <= 40, 1 <= d <= 12.
class RationalSource {
 public:
  explicit RationalSource(unsigned seed) : rng_(seed) {}
  Rational next() {
    std::uniform_int_distribution<long> num(-40, 40), den(1, 12);
    return q(num(rng_), den(rng_));
  }
  ExactVector3 point() { return v3(next(), next(), next()); }
  /// A non-zero vector.
  ExactVector3 direction() {
    for (;;) {
      const ExactVector3 d = point();
      if (d != ExactVector3::Zero()) return d;
    }
  }
  Rational nonzero() {
    for (;;) {
      const Rational x = next();
      if (x != 0) return x;
    }
  }
  std::mt19937& rng() { return rng_; }

 private:
  std::mt19937 rng_;
};

/// The line through point a reciprocal to the complexes c1 and c2 (direction
/// (c1.m + c1.d x a) x (c2.m + c2.d x a)): Omega(L, c) = d . (c.m + c.d x a).
inline ExactLine line_in_two_complexes(const ExactVector3& a, const ExactLine& c1,
                                       const ExactLine& c2) {
  const ExactVector3 n1 = c1.moment + c1.direction.cross(a);
  const ExactVector3 n2 = c2.moment + c2.direction.cross(a);
  return ExactLine::through(a, n1.cross(n2));
}

/// A line through a reciprocal to the complex c, with direction (c.m + c.d x a) x r.
inline ExactLine line_in_complex(const ExactVector3& a, const ExactLine& c, const ExactVector3& r) {
  return ExactLine::through(a, (c.moment + c.direction.cross(a)).cross(r));
}

/// The lines scaled by the given non-zero factors.
inline std::vector<ExactLine> rescaled(const std::vector<ExactLine>& lines,
                                       const std::vector<Rational>& factors) {
  std::vector<ExactLine> out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const Rational& f = factors[i % factors.size()];
    out.push_back(ExactLine{f * lines[i].direction, f * lines[i].moment});
  }
  return out;
}

/// A seeded random permutation of 0 .. n-1.
inline std::vector<int> permutation(std::size_t n, unsigned seed) {
  std::vector<int> p(n);
  std::iota(p.begin(), p.end(), 0);
  std::mt19937 rng(seed);
  std::shuffle(p.begin(), p.end(), rng);
  return p;
}

/// out[i] = lines[p[i]].
inline std::vector<ExactLine> permuted(const std::vector<ExactLine>& lines,
                                       const std::vector<int>& p) {
  std::vector<ExactLine> out;
  for (int i : p) out.push_back(lines[static_cast<std::size_t>(i)]);
  return out;
}

}  // namespace pmloci::test
