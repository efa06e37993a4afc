#pragma once
/// \file line_algebra.hpp
/// Division-free line geometry for any exact ring T (CGAL::Gmpz, CGAL::Gmpq, RadicalNumber):
/// Plücker lines, homogeneous points and planes as std::arrays, with the incidence formulas of
/// exact_line.hpp. Every construction is polynomial, so it is exact in any ring; every test is a
/// zero test through detail::is_zero(). Internal to geometry/exact.

#include <CGAL/Gmpq.h>
#include <CGAL/Gmpz.h>

#include <array>
#include <cstddef>

namespace pmloci::geometry::exact::detail {

inline bool is_zero(const CGAL::Gmpz& x) { return mpz_sgn(x.mpz()) == 0; }
inline bool is_zero(const CGAL::Gmpq& x) { return mpq_sgn(x.mpq()) == 0; }
inline int sign_of(const CGAL::Gmpz& x) { return mpz_sgn(x.mpz()); }
inline int sign_of(const CGAL::Gmpq& x) { return mpq_sgn(x.mpq()); }

template <class T>
using Vec3 = std::array<T, 3>;

/// Plücker line [d; m] (eq. (4.11)), coordinates 0-2 direction, 3-5 moment about O.
template <class T>
using Line6 = std::array<T, 6>;

/// Homogeneous point (x, w).
template <class T>
struct Point4 {
  Vec3<T> x;
  T w;
};

/// Plane (n, n0): n . x + n0 w = 0.
template <class T>
struct Plane4 {
  Vec3<T> n;
  T n0;
};

template <class T>
Vec3<T> direction(const Line6<T>& l) {
  return {l[0], l[1], l[2]};
}
template <class T>
Vec3<T> moment(const Line6<T>& l) {
  return {l[3], l[4], l[5]};
}
template <class T>
Line6<T> make_line(const Vec3<T>& d, const Vec3<T>& m) {
  return {d[0], d[1], d[2], m[0], m[1], m[2]};
}

template <class T>
T dot(const Vec3<T>& a, const Vec3<T>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
template <class T>
Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
template <class T>
Vec3<T> operator+(const Vec3<T>& a, const Vec3<T>& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
template <class T>
Vec3<T> operator-(const Vec3<T>& a, const Vec3<T>& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
template <class T>
Vec3<T> scaled(const T& s, const Vec3<T>& a) {
  return {s * a[0], s * a[1], s * a[2]};
}
template <class T, std::size_t N>
bool all_zero(const std::array<T, N>& a) {
  for (const T& x : a) {
    if (!is_zero(x)) return false;
  }
  return true;
}
template <class T>
bool is_zero_point(const Point4<T>& p) {
  return all_zero(p.x) && is_zero(p.w);
}
template <class T>
bool is_zero_plane(const Plane4<T>& p) {
  return all_zero(p.n) && is_zero(p.n0);
}

/// Omega(a, b) = a.d . b.m + b.d . a.m.
template <class T>
T omega(const Line6<T>& a, const Line6<T>& b) {
  return a[0] * b[3] + a[1] * b[4] + a[2] * b[5] + b[0] * a[3] + b[1] * a[4] + b[2] * a[5];
}

/// a and b proportional (all 2 x 2 minors zero).
template <class T, std::size_t N>
bool proportional(const std::array<T, N>& a, const std::array<T, N>& b) {
  for (std::size_t i = 0; i < N; ++i) {
    for (std::size_t j = i + 1; j < N; ++j) {
      if (!is_zero(a[i] * b[j] - a[j] * b[i])) return false;
    }
  }
  return true;
}

/// Line through two homogeneous points: d = w_a b - w_b a, m = a x b.
template <class T>
Line6<T> join_points(const Point4<T>& a, const Point4<T>& b) {
  return make_line(scaled(a.w, b.x) - scaled(b.w, a.x), cross(a.x, b.x));
}

/// Plane through line l and point x: n = d x x + w m, n0 = -m . x (zero if x is on l).
template <class T>
Plane4<T> plane_through_point(const Line6<T>& l, const Point4<T>& x) {
  const Vec3<T> d = direction(l), m = moment(l);
  return Plane4<T>{cross(d, x.x) + scaled(x.w, m), -dot(m, x.x)};
}

/// Point where line l meets plane p: (n x m - n0 d, n . d) (zero if p contains l).
template <class T>
Point4<T> meet_line_plane(const Line6<T>& l, const Plane4<T>& p) {
  const Vec3<T> d = direction(l), m = moment(l);
  return Point4<T>{cross(p.n, m) - scaled(p.n0, d), dot(p.n, d)};
}

/// Line common to two planes: d = n_a x n_b, m = n0_a n_b - n0_b n_a (zero if they coincide).
template <class T>
Line6<T> meet_planes(const Plane4<T>& a, const Plane4<T>& b) {
  return make_line(cross(a.n, b.n), scaled(a.n0, b.n) - scaled(b.n0, a.n));
}

/// x on l: x x d = w m and m . x = 0.
template <class T>
bool on_line(const Line6<T>& l, const Point4<T>& x) {
  const Vec3<T> d = direction(l), m = moment(l);
  return all_zero(cross(x.x, d) - scaled(x.w, m)) && is_zero(dot(m, x.x));
}

/// p contains l: n . d = 0 and n x m = n0 d.
template <class T>
bool plane_contains_line(const Plane4<T>& p, const Line6<T>& l) {
  const Vec3<T> d = direction(l), m = moment(l);
  return is_zero(dot(p.n, d)) && all_zero(cross(p.n, m) - scaled(p.n0, d));
}

/// p contains x: n . x + n0 w = 0.
template <class T>
bool plane_contains_point(const Plane4<T>& p, const Point4<T>& x) {
  return is_zero(dot(p.n, x.x) + p.n0 * x.w);
}

/// Four planes through line l: through O and through each coordinate direction at infinity. At
/// most one of them contains a given other line (the common plane), and at most one is zero.
template <class T>
std::array<Plane4<T>, 4> planes_through(const Line6<T>& l) {
  const Vec3<T> zero{T(0), T(0), T(0)};
  std::array<Plane4<T>, 4> planes;
  planes[0] = plane_through_point(l, Point4<T>{zero, T(1)});
  for (int i = 0; i < 3; ++i) {
    Vec3<T> e = zero;
    e[static_cast<std::size_t>(i)] = T(1);
    planes[static_cast<std::size_t>(i) + 1] = plane_through_point(l, Point4<T>{e, T(0)});
  }
  return planes;
}

/// Common point of two distinct lines that meet; the zero point if they do not meet or coincide.
/// Intersects a with the planes through b until one does not contain a.
template <class T>
Point4<T> meet_lines(const Line6<T>& a, const Line6<T>& b) {
  for (const Plane4<T>& p : planes_through(b)) {
    if (is_zero_plane(p)) continue;
    const Point4<T> x = meet_line_plane(a, p);
    if (!is_zero_point(x)) return x;
  }
  return Point4<T>{{T(0), T(0), T(0)}, T(0)};
}

/// Common plane of two distinct lines that meet; the zero plane if they do not meet or coincide.
/// Joins a with the points where b meets the coordinate planes and the plane at infinity.
template <class T>
Plane4<T> join_lines(const Line6<T>& a, const Line6<T>& b) {
  for (int i = 0; i < 4; ++i) {
    Plane4<T> q{{T(0), T(0), T(0)}, T(0)};
    if (i < 3) {
      q.n[static_cast<std::size_t>(i)] = T(1);
    } else {
      q.n0 = T(1);  // plane at infinity
    }
    const Point4<T> x = meet_line_plane(b, q);
    if (is_zero_point(x) || on_line(a, x)) continue;
    return plane_through_point(a, x);
  }
  return Plane4<T>{{T(0), T(0), T(0)}, T(0)};
}

}  // namespace pmloci::geometry::exact::detail
