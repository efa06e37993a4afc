#pragma once
/// \file rational_conversions.hpp
/// Conversions between the public exact types (exact_line.hpp, Eigen + CGAL::Gmpq) and the
/// array types of line_algebra.hpp, integer scaling, and rounding to double. Internal to
/// geometry/exact.

#include <CGAL/Gmpq.h>
#include <CGAL/Gmpz.h>

#include <vector>

#include "geometry/exact/detail/line_algebra.hpp"
#include "geometry/exact/exact_line.hpp"

namespace pmloci::geometry::exact::detail {

/// Nearest double to q (round to nearest, ties to even).
double nearest_double(const CGAL::Gmpq& q);

/// Scales the rationals by one positive rational so that they become coprime integers
/// (all zero: unchanged).
void make_coprime_integers(std::vector<CGAL::Gmpq>& v);

/// The integer vector c * v (c > 0 rational) with coprime entries.
Line6<CGAL::Gmpz> primitive_integer_line(const Line6<CGAL::Gmpq>& v);

/// True iff n >= 0 is the square of an integer; then *root is set to it.
bool is_square(const CGAL::Gmpz& n, CGAL::Gmpz* root);

inline Line6<CGAL::Gmpq> to_line6(const ExactLine& l) {
  return {l.direction[0], l.direction[1], l.direction[2], l.moment[0], l.moment[1], l.moment[2]};
}
inline ExactLine to_exact_line(const Line6<CGAL::Gmpq>& l) {
  return ExactLine{ExactVector3(l[0], l[1], l[2]), ExactVector3(l[3], l[4], l[5])};
}
inline Point4<CGAL::Gmpq> to_point4(const ExactPoint& p) {
  return {{p.xyz[0], p.xyz[1], p.xyz[2]}, p.w};
}
inline ExactPoint to_exact_point(const Point4<CGAL::Gmpq>& p) {
  return ExactPoint{ExactVector3(p.x[0], p.x[1], p.x[2]), p.w};
}
inline Plane4<CGAL::Gmpq> to_plane4(const ExactPlane& p) {
  return {{p.normal[0], p.normal[1], p.normal[2]}, p.offset};
}
inline ExactPlane to_exact_plane(const Plane4<CGAL::Gmpq>& p) {
  return ExactPlane{ExactVector3(p.n[0], p.n[1], p.n[2]), p.n0};
}

template <class T, std::size_t N>
std::array<CGAL::Gmpq, N> to_rational(const std::array<T, N>& a) {
  std::array<CGAL::Gmpq, N> r;
  for (std::size_t i = 0; i < N; ++i) r[i] = CGAL::Gmpq(a[i]);
  return r;
}
inline Point4<CGAL::Gmpq> to_rational(const Point4<CGAL::Gmpz>& p) {
  return {to_rational(p.x), CGAL::Gmpq(p.w)};
}
inline Plane4<CGAL::Gmpq> to_rational(const Plane4<CGAL::Gmpz>& p) {
  return {to_rational(p.n), CGAL::Gmpq(p.n0)};
}

}  // namespace pmloci::geometry::exact::detail
