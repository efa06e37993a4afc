#include "geometry/exact/exact_pose.hpp"

#include <cmath>
#include <utility>

#include "geometry/check.hpp"
#include "geometry/exact/detail/rational_conversions.hpp"

namespace pmloci::geometry::exact {

namespace {

/// Best rational approximation with denominator <= bound of the exact rational a / b, a >= 0,
/// b > 0 (continued fraction; the last step takes the better of the convergent and the largest
/// admissible semiconvergent).
Rational best_approximation(const CGAL::Gmpz& num, const CGAL::Gmpz& den, const CGAL::Gmpz& bound) {
  CGAL::Gmpz p0(0), q0(1), p1(1), q1(0);  // convergents h_{k-2}/k_{k-2}, h_{k-1}/k_{k-1}
  CGAL::Gmpz n = num, d = den;
  while (d != 0) {
    const CGAL::Gmpz a = n / d;  // floor for n, d >= 0
    const CGAL::Gmpz q2 = a * q1 + q0;
    if (q2 > bound) {
      // Semiconvergents (p0 + t p1) / (q0 + t q1), t <= a: the largest admissible one.
      const CGAL::Gmpz t = (bound - q0) / q1;
      const Rational semi(p0 + t * p1, q0 + t * q1);
      const Rational conv(p1, q1);
      const Rational x(num, den);
      const Rational e_semi = semi > x ? semi - x : x - semi;
      const Rational e_conv = conv > x ? conv - x : x - conv;
      return e_semi < e_conv ? semi : conv;
    }
    const CGAL::Gmpz p2 = a * p1 + p0;
    p0 = p1;
    q0 = q1;
    p1 = p2;
    q1 = q2;
    const CGAL::Gmpz r = n - a * d;
    n = d;
    d = r;
  }
  return Rational(p1, q1);  // exact
}

}  // namespace

std::pair<Rational, Rational> cos_sin_from_half_tangent(const Rational& t) {
  const Rational t2 = t * t;
  const Rational den = Rational(1) + t2;
  return {(Rational(1) - t2) / den, Rational(2) * t / den};
}

ExactMatrix3 exact_rotation(const ExactPose& pose) {
  const auto [cphi, sphi] = cos_sin_from_half_tangent(pose.tan_half_phi);
  const auto [ctheta, stheta] = cos_sin_from_half_tangent(pose.tan_half_theta);
  const auto [cpsi, spsi] = cos_sin_from_half_tangent(pose.tan_half_psi);
  return rotation_from_euler_cs<Rational>(cphi, sphi, ctheta, stheta, cpsi, spsi);
}

Pose to_pose(const ExactPose& pose) {
  Pose r;
  const ExactMatrix3 Q = exact_rotation(pose);
  for (int i = 0; i < 3; ++i) {
    r.p[i] = to_double(pose.position[i]);
    for (int j = 0; j < 3; ++j) r.Q(i, j) = to_double(Q(i, j));
  }
  return r;
}

EulerAngles euler_angles(const ExactPose& pose) {
  return EulerAngles{2.0 * std::atan(to_double(pose.tan_half_phi)),
                     2.0 * std::atan(to_double(pose.tan_half_theta)),
                     2.0 * std::atan(to_double(pose.tan_half_psi))};
}

Rational nearest_rational(double x, std::int64_t denominator_bound) {
  PMLOCI_CHECK_ARG(std::isfinite(x), "x must be finite, got " << x);
  PMLOCI_CHECK_ARG(denominator_bound >= 1,
                   "the denominator bound must be >= 1, got " << denominator_bound);
  const Rational exact(x);  // the exact binary value
  const bool negative = exact < 0;
  const Rational magnitude = negative ? -exact : exact;
  const Rational r = best_approximation(magnitude.numerator(), magnitude.denominator(),
                                        CGAL::Gmpz(static_cast<long>(denominator_bound)));
  return negative ? -r : r;
}

ExactPose nearest_exact_pose(const Pose& pose, std::int64_t denominator_bound) {
  PMLOCI_CHECK_ARG(denominator_bound >= 1,
                   "the denominator bound must be >= 1, got " << denominator_bound);
  const EulerAngles e = euler_from_rotation(pose.Q).angles;
  ExactPose r;
  for (int i = 0; i < 3; ++i) r.position[i] = nearest_rational(pose.p[i], denominator_bound);
  r.tan_half_phi = nearest_rational(std::tan(0.5 * e.phi), denominator_bound);
  r.tan_half_theta = nearest_rational(std::tan(0.5 * e.theta), denominator_bound);
  r.tan_half_psi = nearest_rational(std::tan(0.5 * e.psi), denominator_bound);
  return r;
}

std::vector<ExactLine> exact_actuated_line_basis(const Mechanism& m, const ExactPose& pose) {
  return exact_actuated_line_basis(m, pose.position, exact_rotation(pose));
}

}  // namespace pmloci::geometry::exact
