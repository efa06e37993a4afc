#pragma once
/// \file section_integration.hpp
/// Volume of a region by integration of its z-section areas (thesis, sections 4.2.2 and 4.2.8:
/// the leg-length workspace as an intersection of spherical shells), shared by the floating-point
/// sections of loci/shell_workspace.hpp and the exact ones of geometry/exact/exact_shell_section.hpp:
/// - the heights where the section topology can change and the area has a kink (split points of
///   the integration);
/// - adaptive Gauss-Kronrod (7-15) integration over the pieces between split points.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "geometry/polynomial_roots.hpp"

namespace pmloci::geometry::detail {

/// Heights in [lo, hi] where the section of an intersection of spherical shells can change its
/// topology (its area has a kink there): the poles c_z +- r of every sphere and the heights where
/// the traces of two spheres of different shells are tangent,
///   (d^2 - s_a(z) - s_b(z))^2 - 4 s_a(z) s_b(z) = 0,  s(z) = R^2 - (z - c_z)^2,
/// d the horizontal distance of the centres (|d| = r_a +- r_b with r^2 = s), or s_a = s_b for
/// concentric traces (the circles are equal and swap their nesting there). The coefficients are
/// computed in FT (double, or an exact field type rounded once by `to_double`), the roots by
/// real_roots_in_interval() (sign changes: a pair that touches at one height only does not change
/// the area's smoothness). Shell: any type with `centre` (Eigen::Vector3d), `r_in`, `r_out`.
/// Sorted, unique.
template <class FT, class Shell, class ToDouble>
std::vector<double> section_event_heights(const std::vector<Shell>& shells, double lo, double hi,
                                          ToDouble&& to_double) {
  struct Sphere {
    std::size_t shell;
    double r;
  };
  std::vector<Sphere> spheres;
  for (std::size_t i = 0; i < shells.size(); ++i) {
    spheres.push_back({i, shells[i].r_out});
    if (shells[i].r_in > 0.0) spheres.push_back({i, shells[i].r_in});
  }
  std::vector<double> h;
  for (const Sphere& s : spheres) {
    h.push_back(shells[s.shell].centre.z() - s.r);
    h.push_back(shells[s.shell].centre.z() + s.r);
  }
  // s(z) = -z^2 + 2 c z + (R^2 - c^2)
  auto trace = [&](const Sphere& s) {
    const FT c(shells[s.shell].centre.z()), R(s.r);
    return std::array<FT, 3>{R * R - c * c, FT(2) * c, FT(-1)};
  };
  double roots[kMaxRootDegree];
  for (std::size_t a = 0; a < spheres.size(); ++a) {
    for (std::size_t b = a + 1; b < spheres.size(); ++b) {
      if (spheres[a].shell == spheres[b].shell) continue;  // concentric spheres of one shell
      const Eigen::Vector3d &A = shells[spheres[a].shell].centre, &B = shells[spheres[b].shell].centre;
      const FT dx = FT(A.x()) - FT(B.x()), dy = FT(A.y()) - FT(B.y());
      const FT d2 = dx * dx + dy * dy;
      const std::array<FT, 3> sa = trace(spheres[a]), sb = trace(spheres[b]);
      std::array<FT, 5> q;
      for (FT& x : q) x = FT(0);
      if (d2 == FT(0)) {
        for (std::size_t k = 0; k < 3; ++k) q[k] = sa[k] - sb[k];
      } else {
        std::array<FT, 3> u;
        for (std::size_t k = 0; k < 3; ++k) u[k] = -(sa[k] + sb[k]);
        u[0] += d2;
        for (std::size_t i = 0; i < 3; ++i) {
          for (std::size_t j = 0; j < 3; ++j) q[i + j] += u[i] * u[j] - FT(4) * sa[i] * sb[j];
        }
      }
      double c[5];
      for (std::size_t k = 0; k < 5; ++k) c[k] = to_double(q[k]);
      const int n = lo < hi ? real_roots_in_interval(c, 4, lo, hi, roots) : 0;
      h.insert(h.end(), roots, roots + n);
    }
  }
  std::vector<double> out;
  for (double x : h) {
    if (x >= lo && x <= hi) out.push_back(x);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

/// Result of adaptive_gauss_kronrod().
struct Quadrature {
  double value = 0.0;
  double estimate = 0.0;  ///< sum of |K15 - G7| over the accepted intervals
  double bound = 0.0;     ///< sum over intervals of half-width * sum w_k bound_k (integrand rounding)
  int evaluations = 0;
  /// false: the evaluation budget ran out; the remaining intervals were accepted as they were
  /// and `estimate` includes their |K15 - G7| (the stated result of an unconverged integration).
  bool converged = true;
};

/// Relative size of |K15 - G7| below which an interval is accepted whatever the tolerance: the
/// rounding noise of the integrand (a sum of arc areas) relative to the interval's
/// sum of half-width * w_k |f_k|. A tolerance below the noise of a large region (e.g. 1e-9 m^3
/// on a 1e8 m^3 volume) would otherwise never be met.
inline constexpr double kQuadratureNoise = 1e-13;

/// Default budget of integrand evaluations of one adaptive_gauss_kronrod() call.
inline constexpr int kQuadratureMaxEvaluations = 200000;

/// Integrates f over [breaks.front(), breaks.back()], each piece between consecutive (sorted)
/// breaks separately, by adaptive bisection with Gauss-Kronrod 7-15: an interval is accepted
/// when |K15 - G7| <= tolerance * (its length / total length), when |K15 - G7| is at the rounding
/// noise level (kQuadratureNoise relative to the interval's magnitude), or when its half-width is
/// below min_half * (total length). After `max_evaluations` evaluations the remaining intervals
/// are accepted as they are and the result says converged = false.
/// f(z, bound) returns the integrand and stores a bound on its error in `bound`.
/// @param tolerance absolute [integrand unit * length]; @param min_half relative to the total
/// length of [breaks.front(), breaks.back()] (scale-free).
template <class F>
Quadrature adaptive_gauss_kronrod(F&& f, const std::vector<double>& breaks, double tolerance,
                                  double min_half,
                                  int max_evaluations = kQuadratureMaxEvaluations) {
  // Gauss-Kronrod 7-15 nodes and weights on [-1, 1].
  static constexpr double kXk[8] = {0.991455371120813, 0.949107912342759, 0.864864423359769,
                                    0.741531185599394, 0.586087235467691, 0.405845151377397,
                                    0.207784955007898, 0.0};
  static constexpr double kWk[8] = {0.022935322010529, 0.063092092629979, 0.104790010322250,
                                    0.140653259715525, 0.169004726639267, 0.190350578064785,
                                    0.204432940075298, 0.209482141084728};
  static constexpr double kWg[4] = {0.129484966168870, 0.279705391489277, 0.381830050505119,
                                    0.417959183673469};  // at kXk[1], kXk[3], kXk[5], kXk[7]
  Quadrature q;
  if (breaks.size() < 2) return q;
  const double length = breaks.back() - breaks.front();
  std::vector<std::pair<double, double>> todo;
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    if (breaks[k + 1] > breaks[k]) todo.emplace_back(breaks[k], breaks[k + 1]);
  }
  const double smallest_half = min_half * length;
  while (!todo.empty()) {
    const auto [a, b] = todo.back();
    todo.pop_back();
    const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
    double kronrod = 0.0, gauss = 0.0, rounding = 0.0, magnitude = 0.0;
    for (int i = 0; i < 8; ++i) {
      double bp = 0.0, bm = 0.0;
      const double fp = f(mid + half * kXk[i], bp);
      const double fm = i < 7 ? f(mid - half * kXk[i], bm) : 0.0;
      q.evaluations += i < 7 ? 2 : 1;
      kronrod += kWk[i] * (fp + fm);
      magnitude += kWk[i] * (std::abs(fp) + std::abs(fm));
      rounding += kWk[i] * (bp + bm);
      if (i % 2 == 1) gauss += kWg[i / 2] * (i == 7 ? fp : fp + fm);
    }
    kronrod *= half;
    gauss *= half;
    magnitude *= half;
    const double err = std::abs(kronrod - gauss);
    const bool out_of_budget = q.evaluations >= max_evaluations;
    if (out_of_budget) q.converged = false;
    if (err <= tolerance * (b - a) / length || err <= kQuadratureNoise * magnitude ||
        half < smallest_half || out_of_budget) {
      q.value += kronrod;
      q.estimate += err;
      q.bound += half * rounding;
    } else {
      todo.emplace_back(a, mid);
      todo.emplace_back(mid, b);
    }
  }
  return q;
}

}  // namespace pmloci::geometry::detail
