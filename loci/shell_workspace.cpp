#include "loci/shell_workspace.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/check.hpp"
#include "geometry/detail/section_integration.hpp"

namespace pmloci::loci {

namespace {

/// A circle of a section: the trace of one sphere (outer or inner) of one leg.
struct Circle {
  Eigen::Vector2d c;
  double r;
  bool outer;
  int leg;
};

/// Relative tolerance of the membership test of arc midpoints (they lie at a finite distance
/// from every other circle, so any small value works).
constexpr double kMembershipTolerance = 1e-12;

/// Relative slack (on the sum of the radii) within which two circles count as tangent. A tangent
/// (or nearly tangent, closer than the membership tolerance) contact is a cut like an
/// intersection: otherwise the test point of an arc could fall on the contact point, where the
/// other constraint holds only up to tolerance, and an arc excluded everywhere else would be kept.
constexpr double kTangencySlack = 1e-10;

bool satisfies(const std::vector<LegShell>& shells, int skip_leg, bool skip_outer,
               const Eigen::Vector3d& p) {
  for (std::size_t j = 0; j < shells.size(); ++j) {
    const double d2 = (p - shells[j].centre).squaredNorm();
    const double scale = shells[j].r_out * shells[j].r_out;
    const bool own = static_cast<int>(j) == skip_leg;
    if (!(own && skip_outer) && d2 > shells[j].r_out * shells[j].r_out * (1 + kMembershipTolerance)) {
      return false;
    }
    if (!(own && !skip_outer) && d2 < shells[j].r_in * shells[j].r_in - kMembershipTolerance * scale) {
      return false;
    }
  }
  return true;
}

/// Green's theorem 1/2 (x dy - y dx) along the counter-clockwise arc of (c, r) from a to b.
double arc_area(const Eigen::Vector2d& c, double r, double a, double b) {
  return 0.5 * (r * r * (b - a) + r * (c.x() * (std::sin(b) - std::sin(a)) -
                                       c.y() * (std::cos(b) - std::cos(a))));
}

}  // namespace

std::vector<LegShell> leg_shells(const geometry::Mechanism& m, const Eigen::Matrix3d& Q) {
  std::vector<LegShell> shells;
  for (const geometry::Leg& leg : m.legs) {
    shells.push_back(LegShell{leg.base - Q * leg.platform,
                              std::max(leg.min_length(), std::abs(leg.l5 - leg.l1)),
                              leg.max_length()});
  }
  return shells;
}

bool in_shells(const std::vector<LegShell>& shells, const Eigen::Vector3d& p) {
  for (const LegShell& s : shells) {
    const double d = (p - s.centre).norm();
    if (d < s.r_in || d > s.r_out) return false;
  }
  return true;
}

ShellSection shell_section(const std::vector<LegShell>& shells, double z) {
  ShellSection out;
  out.z = z;
  std::vector<Circle> circles;
  for (std::size_t i = 0; i < shells.size(); ++i) {
    const double dz = z - shells[i].centre.z();
    const Eigen::Vector2d c = shells[i].centre.head<2>();
    if (std::abs(dz) >= shells[i].r_out) return out;  // empty section
    circles.push_back({c, std::sqrt(shells[i].r_out * shells[i].r_out - dz * dz), true,
                       static_cast<int>(i)});
    if (std::abs(dz) < shells[i].r_in) {
      circles.push_back({c, std::sqrt(shells[i].r_in * shells[i].r_in - dz * dz), false,
                         static_cast<int>(i)});
    }
  }
  // A circle equal (within the tangency slack) to an earlier one of the same kind, e.g. the
  // shells of two legs with the same centre and radii, bounds the section once.
  auto duplicate = [&](std::size_t a) {
    for (std::size_t b = 0; b < a; ++b) {
      const Circle &ca = circles[a], &cb = circles[b];
      const double slack = kTangencySlack * (ca.r + cb.r);
      if (ca.outer == cb.outer && (ca.c - cb.c).norm() <= slack && std::abs(ca.r - cb.r) <= slack) {
        return true;
      }
    }
    return false;
  };
  for (std::size_t a = 0; a < circles.size(); ++a) {
    if (duplicate(a)) continue;
    const Circle& ca = circles[a];
    std::vector<double> cuts;
    for (std::size_t b = 0; b < circles.size(); ++b) {
      if (b == a) continue;
      const Circle& cb = circles[b];
      const Eigen::Vector2d d = cb.c - ca.c;
      const double dist = d.norm();
      const double slack = kTangencySlack * (ca.r + cb.r);
      if (dist == 0.0 || dist > ca.r + cb.r + slack || dist < std::abs(ca.r - cb.r) - slack) {
        continue;  // concentric, disjoint or nested: no contact
      }
      // Angle of the chord's midpoint direction and half-angle of the chord seen from ca.c (0 or
      // pi at a tangency: a double cut at the contact point).
      const double base = std::atan2(d.y(), d.x());
      const double cos_h = (ca.r * ca.r + dist * dist - cb.r * cb.r) / (2 * ca.r * dist);
      const double h = std::acos(std::clamp(cos_h, -1.0, 1.0));
      cuts.push_back(base - h);
      cuts.push_back(base + h);
    }
    for (double& t : cuts) {  // to [0, 2 pi)
      t = std::remainder(t, 2 * M_PI);
      if (t < 0.0) t += 2 * M_PI;
    }
    std::sort(cuts.begin(), cuts.end());
    if (cuts.empty()) cuts = {0.0};
    const std::size_t n = cuts.size();
    for (std::size_t k = 0; k < n; ++k) {
      const double from = cuts[k], to = k + 1 < n ? cuts[k + 1] : cuts[0] + 2 * M_PI;
      if (to - from <= 0.0) continue;
      const double mid = 0.5 * (from + to);
      const Eigen::Vector3d p(ca.c.x() + ca.r * std::cos(mid), ca.c.y() + ca.r * std::sin(mid), z);
      if (!satisfies(shells, ca.leg, ca.outer, p)) continue;
      out.arcs.push_back({ca.c, ca.r, from, to, ca.outer, ca.leg});
      const double piece = arc_area(ca.c, ca.r, from, to);
      out.area += ca.outer ? piece : -piece;
    }
  }
  out.area = std::max(out.area, 0.0);
  return out;
}

ShellVolume shell_volume(const std::vector<LegShell>& shells, double tolerance, double z_floor) {
  PMLOCI_CHECK_ARG(tolerance > 0.0 && std::isfinite(tolerance),
                   "tolerance must be a finite number > 0 [m^3], got " << tolerance);
  PMLOCI_CHECK_ARG(!shells.empty(), "needs at least one shell");
  ShellVolume v;
  v.z_min = z_floor;
  v.z_max = std::numeric_limits<double>::infinity();
  for (const LegShell& s : shells) {
    v.z_min = std::max(v.z_min, s.centre.z() - s.r_out);
    v.z_max = std::min(v.z_max, s.centre.z() + s.r_out);
  }
  if (!(v.z_max > v.z_min)) return v;
  // Split points: the poles of every sphere and the heights where the traces of two spheres of
  // different legs are tangent (the section's topology changes there).
  std::vector<double> breaks = geometry::detail::section_event_heights<double>(
      shells, v.z_min, v.z_max, [](double x) { return x; });
  breaks.insert(breaks.begin(), v.z_min);  // the heights are sorted and within [z_min, z_max]
  breaks.push_back(v.z_max);
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
  const geometry::detail::Quadrature q = geometry::detail::adaptive_gauss_kronrod(
      [&](double z, double& bound) {
        bound = 0.0;
        return shell_section(shells, z).area;
      },
      breaks, tolerance, 1e-12);
  v.volume = q.value;
  v.error_estimate = q.estimate;
  v.sections = q.evaluations;
  v.converged = q.converged;
  return v;
}

}  // namespace pmloci::loci
