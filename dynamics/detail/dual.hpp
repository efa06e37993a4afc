#pragma once
/// \file dual.hpp
/// Forward-mode dual numbers a + b eps (eps^2 = 0), nestable (Dual<Dual<double>> carries two
/// independent infinitesimals and their product): exact first and mixed second derivatives of
/// any expression built from + - * / sqrt sin cos, without finite differences. Used by the
/// Lagrange oracle (lagrange_dynamics.cpp). Internal to pmloci::dynamics.

#include <cmath>

namespace pmloci::dynamics::detail {

template <class T>
struct Dual {
  T a{};  ///< value
  T b{};  ///< derivative along eps
  Dual() = default;
  Dual(const T& value, const T& derivative) : a(value), b(derivative) {}
  explicit Dual(double value) : a(value), b(0.0) {}
};

template <class T>
Dual<T> operator+(const Dual<T>& x, const Dual<T>& y) { return {x.a + y.a, x.b + y.b}; }
template <class T>
Dual<T> operator-(const Dual<T>& x, const Dual<T>& y) { return {x.a - y.a, x.b - y.b}; }
template <class T>
Dual<T> operator-(const Dual<T>& x) { return {-x.a, -x.b}; }
template <class T>
Dual<T> operator*(const Dual<T>& x, const Dual<T>& y) { return {x.a * y.a, x.a * y.b + x.b * y.a}; }
template <class T>
Dual<T> operator/(const Dual<T>& x, const Dual<T>& y) {
  const T q = x.a / y.a;
  return {q, (x.b - q * y.b) / y.a};
}
template <class T>
Dual<T> operator*(double s, const Dual<T>& x) { return {s * x.a, s * x.b}; }
template <class T>
Dual<T> operator*(const Dual<T>& x, double s) { return {s * x.a, s * x.b}; }
template <class T>
Dual<T> operator/(const Dual<T>& x, double s) { return {x.a / s, x.b / s}; }
template <class T>
Dual<T> operator+(const Dual<T>& x, double s) { return {x.a + s, x.b}; }
template <class T>
Dual<T> operator+(double s, const Dual<T>& x) { return {x.a + s, x.b}; }
template <class T>
Dual<T> operator-(const Dual<T>& x, double s) { return {x.a - s, x.b}; }
template <class T>
Dual<T> operator-(double s, const Dual<T>& x) { return {s - x.a, -x.b}; }
template <class T>
Dual<T>& operator+=(Dual<T>& x, const Dual<T>& y) { return x = x + y; }

template <class T>
Dual<T> sqrt(const Dual<T>& x) {
  using std::sqrt;
  const T r = sqrt(x.a);
  return {r, x.b / (2.0 * r)};
}
template <class T>
Dual<T> sin(const Dual<T>& x) {
  using std::cos;
  using std::sin;
  return {sin(x.a), cos(x.a) * x.b};
}
template <class T>
Dual<T> cos(const Dual<T>& x) {
  using std::cos;
  using std::sin;
  return {cos(x.a), -(sin(x.a) * x.b)};
}

}  // namespace pmloci::dynamics::detail
