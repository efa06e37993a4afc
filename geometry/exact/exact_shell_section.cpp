#include "geometry/exact/exact_shell_section.hpp"

#include <CGAL/Circular_kernel_intersections.h>
#include <CGAL/Exact_circular_kernel_2.h>
#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <iterator>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <utility>

#include "geometry/check.hpp"
#include "geometry/detail/section_integration.hpp"

namespace pmloci::geometry::exact {

namespace {

using CK = CGAL::Exact_circular_kernel_2;
using FT = CK::FT;
using Root = CK::Root_of_2;
using ArcPoint = CK::Circular_arc_point_2;
using Interval = CGAL::Interval_nt<true>;  // protected: every operation rounds outwards

/// [pi] as an interval: M_PI is the double just below pi.
const Interval kPi(M_PI, std::nextafter(M_PI, 4.0));

/// A constraint circle of the section: |p - c|^2 <= s (outer) or >= s (inner), s > 0.
struct Circle {
  FT cx, cy, s;
  bool outer = true;
  int leg = 0;
  std::vector<int> also;
  CK::Circle_2 circle;
};

/// A cut point on one circle: its half (0: angles [0, pi), 1: [pi, 2 pi)), multiplicity (max over
/// the pairs that give it) and the circles through it.
struct Cut {
  ArcPoint p;
  int half = 0;
  unsigned multiplicity = 1;
};

/// A witness point (x0 + x1 sqrt g, y0 + y1 sqrt g), g >= 0.
struct Witness {
  FT x0, x1, y0, y1, g;
};

int sign_of(const FT& a) { return static_cast<int>(CGAL::sign(a)); }

/// Exact sign of a + b sqrt(g), g >= 0.
int sign_with_root(const FT& a, const FT& b, const FT& g) {
  const int sa = sign_of(a);
  const int sb = sign_of(g) == 0 ? 0 : sign_of(b);
  if (sb == 0) return sa;
  if (sa == 0 || sa == sb) return sb;
  return sa * sign_of(a * a - b * b * g);
}

/// True iff the witness satisfies the circle's constraint strictly; throws if it lies on the
/// circle (impossible for a witness of an open arc between consecutive cuts).
bool strictly_satisfies(const Witness& w, const Circle& c) {
  const FT p = w.x0 - c.cx, q = w.y0 - c.cy;
  const FT a = p * p + q * q + (w.x1 * w.x1 + w.y1 * w.y1) * w.g - c.s;
  const FT b = 2 * (p * w.x1 + q * w.y1);
  const int sign = sign_with_root(a, b, w.g);
  if (sign == 0) throw std::logic_error("exact_shell_section(): a witness lies on another circle");
  return c.outer ? sign < 0 : sign > 0;
}

int half_of(const ArcPoint& p, const Circle& c) {
  const CGAL::Sign sy = CGAL::sign(Root(p.y() - c.cy));
  if (sy == CGAL::POSITIVE) return 0;
  if (sy == CGAL::NEGATIVE) return 1;
  return CGAL::sign(Root(p.x() - c.cx)) == CGAL::POSITIVE ? 0 : 1;
}

/// Counter-clockwise order from angle 0: upper half by decreasing x, then lower by increasing x.
bool precedes(const Cut& a, const Cut& b) {
  if (a.half != b.half) return a.half < b.half;
  return a.half == 0 ? a.p.x() > b.p.x() : a.p.x() < b.p.x();
}

bool same_point(const ArcPoint& a, const ArcPoint& b) { return a.x() == b.x() && a.y() == b.y(); }

/// A rational strictly between the distinct algebraic numbers lo < hi (a double when one fits
/// between their enclosures, else by exact bisection).
FT rational_between(const Root& lo, const Root& hi) {
  const std::pair<double, double> il = CGAL::to_interval(lo), ih = CGAL::to_interval(hi);
  if (il.second < ih.first) {
    const double m = il.second + 0.5 * (ih.first - il.second);
    if (il.second < m && m < ih.first) return FT(m);
    return (FT(il.second) + FT(ih.first)) / 2;
  }
  FT a(il.first), b(ih.second);  // a <= lo < hi <= b
  for (;;) {
    const FT m = (a + b) / 2;
    if (Root(m) <= lo) {
      a = m;
    } else if (Root(m) >= hi) {
      b = m;
    } else {
      return m;
    }
  }
}

/// The leftmost (sign = -1) or rightmost (+1) point of the circle.
Witness extreme_point(const Circle& c, int sign) { return {c.cx, FT(sign), c.cy, FT(0), c.s}; }

/// The point of the circle above (upper) or below the rational abscissa x.
Witness point_at(const Circle& c, const FT& x, bool upper) {
  const FT dx = x - c.cx;
  return {x, FT(0), c.cy, FT(upper ? 1 : -1), c.s - dx * dx};
}

/// A witness strictly inside the counter-clockwise open arc from cut P to cut Q (wrap: the arc
/// passes angle 0; P == Q for a single cut).
Witness arc_witness(const Circle& c, const Cut& P, const Cut& Q, bool wrap) {
  const Root left(c.cx, FT(-1), c.s), right(c.cx, FT(1), c.s);
  if (!wrap) {
    if (P.half == 0 && Q.half == 1 && !(Q.p.x() == left)) return extreme_point(c, -1);
    if (P.half == 0) return point_at(c, rational_between(Q.p.x(), P.p.x()), true);
    return point_at(c, rational_between(P.p.x(), Q.p.x()), false);
  }
  const bool q_is_right = Q.half == 0 && Q.p.x() == right;
  if (!q_is_right) return extreme_point(c, 1);
  if (P.half == 0) return extreme_point(c, -1);
  return point_at(c, rational_between(P.p.x(), Q.p.x()), false);
}

/// Angle of an exact point of the circle: rounded value and enclosure, in the half's range.
struct Angle {
  double value = 0.0;
  Interval enclosure{0.0};
};

Angle angle_of(const ArcPoint& p, const Circle& c, int half) {
  const std::pair<double, double> ux = CGAL::to_interval(p.x() - c.cx),
                                  uy = CGAL::to_interval(p.y() - c.cy);
  const double raw = std::atan2(0.5 * (uy.first + uy.second), 0.5 * (ux.first + ux.second));
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double x : {ux.first, ux.second}) {
    for (double y : {uy.first, uy.second}) {
      double t = std::atan2(y, x);
      if (t - raw > M_PI) t -= 2 * M_PI;
      if (raw - t > M_PI) t += 2 * M_PI;
      lo = std::min(lo, t);
      hi = std::max(hi, t);
    }
  }
  // Widening for libm (< 4 ulp) and the 2 pi shifts above (one rounding each).
  lo -= 8 * DBL_EPSILON * std::abs(lo) + DBL_MIN;
  hi += 8 * DBL_EPSILON * std::abs(hi) + DBL_MIN;
  Angle a;
  a.value = raw;
  Interval e(lo, hi);
  if (half == 1 && raw < M_PI / 2) {  // a lower-half angle returned in (-pi, 0]
    a.value += 2 * M_PI;
    e += Interval(2.0) * kPi;
  }
  const Interval range = half == 0 ? Interval(0.0, kPi.sup()) : Interval(kPi.inf(), (Interval(2.0) * kPi).sup());
  const double elo = std::max(e.inf(), range.inf()), ehi = std::min(e.sup(), range.sup());
  a.enclosure = elo <= ehi ? Interval(elo, ehi) : range;
  a.value = std::clamp(a.value, half == 0 ? 0.0 : M_PI, half == 0 ? M_PI : 2 * M_PI);
  return a;
}

double nearest(const Root& r) {
  const std::pair<double, double> i = CGAL::to_interval(r);
  return i.first == i.second ? i.first : 0.5 * (i.first + i.second);
}

Interval enclose(const Root& r) { return Interval(CGAL::to_interval(r)); }
Interval enclose(const FT& q) { return Interval(CGAL::to_interval(q)); }

void check_shells(const std::vector<ShellSphere>& shells) {
  PMLOCI_CHECK_ARG(!shells.empty(), "needs at least one shell");
  for (std::size_t i = 0; i < shells.size(); ++i) {
    const ShellSphere& s = shells[i];
    PMLOCI_CHECK_ARG(s.centre.allFinite() && std::isfinite(s.r_in) && std::isfinite(s.r_out),
                     "shell " << i << ": centre and radii must be finite");
    PMLOCI_CHECK_ARG(s.r_out > 0.0, "shell " << i << ": r_out must be > 0, got " << s.r_out);
    PMLOCI_CHECK_ARG(s.r_in >= 0.0 && s.r_in <= s.r_out,
                     "shell " << i << ": r_in must be in [0, r_out = " << s.r_out << "], got "
                              << s.r_in);
  }
}

/// Vertex bookkeeping of the boundary graph (exact points, incidence degree, union-find of arcs).
struct Vertex {
  ArcPoint p;
  int degree = 0;
  int arc = 0;
};

int find_root(std::vector<int>& parent, int i) {
  while (parent[static_cast<std::size_t>(i)] != i) {
    parent[static_cast<std::size_t>(i)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
    i = parent[static_cast<std::size_t>(i)];
  }
  return i;
}

}  // namespace

ExactShellSection exact_shell_section(const std::vector<ShellSphere>& shells, double z) {
  check_shells(shells);
  PMLOCI_CHECK_ARG(std::isfinite(z), "z must be finite, got " << z);
  ExactShellSection out;
  out.z = z;
  const FT Z(z);
  // 1. The circles of the plane, identical ones merged.
  std::vector<Circle> circles;
  for (std::size_t i = 0; i < shells.size(); ++i) {
    const ShellSphere& sh = shells[i];
    const FT dz = Z - FT(sh.centre.z());
    const FT so = FT(sh.r_out) * FT(sh.r_out) - dz * dz;
    const FT si = FT(sh.r_in) * FT(sh.r_in) - dz * dz;
    if (sign_of(so) < 0) return out;  // empty
    if (sign_of(so) == 0) {
      out.point_section = true;
      continue;
    }
    for (int side = 0; side < 2; ++side) {
      const FT& s = side == 0 ? so : si;
      if (side == 1 && sign_of(si) <= 0) continue;
      Circle c;
      c.cx = FT(sh.centre.x());
      c.cy = FT(sh.centre.y());
      c.s = s;
      c.outer = side == 0;
      c.leg = static_cast<int>(i);
      bool merged = false;
      for (Circle& o : circles) {
        if (o.cx == c.cx && o.cy == c.cy && o.s == c.s) {
          ++out.coincident_circles;
          if (o.outer != c.outer) out.on_one_circle = true;
          if (o.leg != c.leg && std::find(o.also.begin(), o.also.end(), c.leg) == o.also.end()) {
            o.also.push_back(c.leg);
          }
          merged = true;
          break;
        }
      }
      if (!merged) {
        c.circle = CK::Circle_2(CK::Point_2(c.cx, c.cy), c.s);
        circles.push_back(std::move(c));
      }
    }
  }
  out.circles = static_cast<int>(circles.size());
  if (out.point_section || out.on_one_circle) return out;  // no interior: area 0, no arcs

  // 2. Cut points (CGAL::intersection of every pair, multiplicities), global distinct points.
  const std::size_t n = circles.size();
  std::vector<std::vector<Cut>> cuts(n);
  struct GlobalPoint {
    ArcPoint p;
    std::vector<std::size_t> on;
    bool tangent = false;
  };
  std::vector<GlobalPoint> points;
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n; ++b) {
      using Result = CGAL::CK2_Intersection_traits<CK, CK::Circle_2, CK::Circle_2>::type;
      std::vector<Result> res;
      CGAL::intersection(circles[a].circle, circles[b].circle, std::back_inserter(res));
      for (const Result& r : res) {
        const auto* pm = boost::get<std::pair<ArcPoint, unsigned>>(&r);
        if (pm == nullptr) {
          throw std::logic_error("exact_shell_section(): identical circles were not merged");
        }
        for (std::size_t k : {a, b}) {
          cuts[k].push_back(Cut{pm->first, half_of(pm->first, circles[k]), pm->second});
        }
        auto g = std::find_if(points.begin(), points.end(),
                              [&](const GlobalPoint& q) { return same_point(q.p, pm->first); });
        if (g == points.end()) {
          points.push_back(GlobalPoint{pm->first, {}, false});
          g = points.end() - 1;
        }
        for (std::size_t k : {a, b}) {
          if (std::find(g->on.begin(), g->on.end(), k) == g->on.end()) g->on.push_back(k);
        }
        g->tangent = g->tangent || pm->second == 2;
      }
    }
  }
  out.cut_points = static_cast<int>(points.size());
  for (const GlobalPoint& g : points) {
    out.tangent_points += g.tangent ? 1 : 0;
    out.multiple_points += g.on.size() >= 3 ? 1 : 0;
  }

  // 3. Arcs: sort and merge the cuts of each circle, classify each open arc by its witness,
  // merge runs of kept arcs, and accumulate the area (double and interval) and the vertices.
  const FT ox = circles.front().cx, oy = circles.front().cy;  // local origin of Green's theorem
  double area = 0.0;
  Interval enclosure(0.0);
  std::vector<Vertex> vertices;
  std::vector<int> parent;
  auto add_incidence = [&](const ArcPoint& p, int degree, int arc) {
    for (Vertex& v : vertices) {
      if (same_point(v.p, p)) {
        v.degree += degree;
        const int ra = find_root(parent, arc), rv = find_root(parent, v.arc);
        parent[static_cast<std::size_t>(ra)] = rv;
        return;
      }
    }
    vertices.push_back(Vertex{p, degree, arc});
  };
  for (std::size_t k = 0; k < n; ++k) {
    const Circle& c = circles[k];
    std::vector<Cut>& cs = cuts[k];
    std::sort(cs.begin(), cs.end(), precedes);
    std::vector<Cut> u;
    for (const Cut& x : cs) {
      if (!u.empty() && u.back().half == x.half && u.back().p.x() == x.p.x()) {
        u.back().multiplicity = std::max(u.back().multiplicity, x.multiplicity);
      } else {
        u.push_back(x);
      }
    }
    const std::size_t m = u.size();
    auto others_hold = [&](const Witness& w) {
      for (std::size_t j = 0; j < n; ++j) {
        if (j != k && !strictly_satisfies(w, circles[j])) return false;
      }
      return true;
    };
    ExactSectionArc arc;
    arc.leg = c.leg;
    arc.outer = c.outer;
    arc.also_legs = c.also;
    std::sort(arc.also_legs.begin(), arc.also_legs.end());
    arc.centre = Eigen::Vector2d(CGAL::to_double(c.cx), CGAL::to_double(c.cy));
    arc.radius = std::sqrt(CGAL::to_double(c.s));
    const double s_d = CGAL::to_double(c.s);
    const Interval s_i = enclose(c.s);
    const double sign = c.outer ? 1.0 : -1.0;
    std::vector<bool> kept(std::max<std::size_t>(m, 1));
    if (m == 0) {
      kept[0] = others_hold(extreme_point(c, 1));
    } else {
      for (std::size_t a = 0; a < m; ++a) {
        kept[a] = others_hold(arc_witness(c, u[a], u[(a + 1) % m], a + 1 == m));
      }
    }
    const bool all = std::all_of(kept.begin(), kept.end(), [](bool b) { return b; });
    if (all) {  // the whole circle
      const int index = static_cast<int>(out.arcs.size());
      parent.push_back(index);
      arc.full_circle = true;
      arc.from = 0.0;
      arc.to = 2 * M_PI;
      arc.start = arc.end = arc.centre + Eigen::Vector2d(arc.radius, 0.0);
      for (const Cut& x : u) add_incidence(x.p, 2, index);
      area += sign * M_PI * s_d;
      enclosure += Interval(sign) * (s_i * kPi);
      out.arcs.push_back(arc);
      continue;
    }
    const double cxl = CGAL::to_double(FT(c.cx - ox)), cyl = CGAL::to_double(FT(c.cy - oy));
    const Interval cxl_i = enclose(FT(c.cx - ox)), cyl_i = enclose(FT(c.cy - oy));
    for (std::size_t a = 0; a < m; ++a) {
      if (!kept[a] || kept[(a + m - 1) % m]) continue;  // start of a run of kept arcs
      std::size_t b = a;
      bool wrap = false;
      const int index = static_cast<int>(out.arcs.size());
      parent.push_back(index);
      add_incidence(u[a].p, 1, index);
      for (;;) {
        wrap = wrap || b + 1 == m;
        const std::size_t next = (b + 1) % m;
        if (!kept[next]) break;
        add_incidence(u[next].p, 2, index);  // a touching point inside the merged arc
        b = next;
      }
      const Cut& P = u[a];
      const Cut& Q = u[(b + 1) % m];
      add_incidence(Q.p, 1, index);
      const Angle tp = angle_of(P.p, c, P.half), tq = angle_of(Q.p, c, Q.half);
      double dtheta = tq.value - tp.value;
      Interval dtheta_i = tq.enclosure - tp.enclosure;
      if (wrap) {
        dtheta += 2 * M_PI;
        dtheta_i += Interval(2.0) * kPi;
      }
      arc.full_circle = false;
      arc.from = tp.value >= 2 * M_PI ? tp.value - 2 * M_PI : tp.value;
      arc.to = arc.from + dtheta;
      const Eigen::Vector2d pd(nearest(P.p.x()), nearest(P.p.y())),
          qd(nearest(Q.p.x()), nearest(Q.p.y()));
      arc.start = c.outer ? pd : qd;
      arc.end = c.outer ? qd : pd;
      area += sign * 0.5 * (s_d * dtheta + cxl * (qd.y() - pd.y()) - cyl * (qd.x() - pd.x()));
      const Interval dy = enclose(Q.p.y()) - enclose(P.p.y()),
                     dx = enclose(Q.p.x()) - enclose(P.p.x());
      enclosure += Interval(0.5 * sign) * (s_i * dtheta_i + cxl_i * dy - cyl_i * dx);
      out.arcs.push_back(arc);
    }
  }
  // 4. Topology of the boundary graph.
  out.vertices = static_cast<int>(vertices.size());
  for (const Vertex& v : vertices) out.pinch_vertices += v.degree > 2 ? 1 : 0;
  for (std::size_t i = 0; i < parent.size(); ++i) {
    out.loops += find_root(parent, static_cast<int>(i)) == static_cast<int>(i) ? 1 : 0;
  }
  out.empty = out.arcs.empty();
  if (out.empty) return out;
  out.area = std::max(area, 0.0);
  out.area_lower = std::max(enclosure.inf(), 0.0);
  out.area_upper = std::max(enclosure.sup(), 0.0);
  out.area_bound = std::max({out.area - out.area_lower, out.area_upper - out.area, 0.0});
  return out;
}

std::vector<double> section_event_heights(const std::vector<ShellSphere>& shells, double z_lo,
                                          double z_hi) {
  check_shells(shells);
  PMLOCI_CHECK_ARG(std::isfinite(z_lo) && std::isfinite(z_hi) && z_lo <= z_hi,
                   "expected finite z_lo <= z_hi, got [" << z_lo << ", " << z_hi << "]");
  // Exact coefficients, rounded once.
  return detail::section_event_heights<FT>(shells, z_lo, z_hi,
                                           [](const FT& x) { return CGAL::to_double(x); });
}

ExactShellVolume exact_shell_volume(const std::vector<ShellSphere>& shells, double tolerance,
                                    double z_floor) {
  check_shells(shells);
  PMLOCI_CHECK_ARG(tolerance > 0.0 && std::isfinite(tolerance),
                   "tolerance must be a finite number > 0 [length^3], got " << tolerance);
  PMLOCI_CHECK_ARG(!std::isnan(z_floor), "z_floor must not be NaN");
  ExactShellVolume v;
  v.z_min = z_floor;
  v.z_max = std::numeric_limits<double>::infinity();
  for (const ShellSphere& s : shells) {
    v.z_min = std::max(v.z_min, s.centre.z() - s.r_out);
    v.z_max = std::min(v.z_max, s.centre.z() + s.r_out);
  }
  if (!(v.z_max > v.z_min)) return v;
  std::vector<double> breaks = section_event_heights(shells, v.z_min, v.z_max);
  breaks.push_back(v.z_min);
  breaks.push_back(v.z_max);
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
  v.pieces = static_cast<int>(breaks.size()) - 1;
  const detail::Quadrature q = detail::adaptive_gauss_kronrod(
      [&](double z, double& bound) {
        const ExactShellSection section = exact_shell_section(shells, z);
        bound = section.area_bound;
        return section.area;
      },
      breaks, tolerance, 1e-12);
  v.volume = q.value;
  v.quadrature_estimate = q.estimate;
  v.rounding_bound = q.bound;
  v.sections = q.evaluations;
  v.error_bound = v.quadrature_estimate + v.rounding_bound;
  v.converged = q.converged;
  return v;
}

}  // namespace pmloci::geometry::exact
