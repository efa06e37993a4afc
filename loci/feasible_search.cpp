#include "loci/feasible_search.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

#include "geometry/check.hpp"
#include "geometry/tolerances.hpp"
#include "loci/constrained_workspace.hpp"
#include "loci/interval.hpp"

namespace pmloci::loci {

namespace {

using I3 = std::array<Interval, 3>;

I3 mul(const Eigen::Matrix3d& Q, const Eigen::Vector3d& v) {
  I3 r;
  for (int a = 0; a < 3; ++a) {
    r[a] = Interval(Q(a, 0)) * v.x() + Interval(Q(a, 1)) * v.y() + Interval(Q(a, 2)) * v.z();
  }
  return r;
}
I3 add(const I3& a, const I3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
I3 sub(const I3& a, const I3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
I3 scale(const Interval& s, const I3& a) { return {s * a[0], s * a[1], s * a[2]}; }
I3 point(const Eigen::Vector3d& v) { return {Interval(v.x()), Interval(v.y()), Interval(v.z())}; }
Interval dot(const I3& a, const I3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Interval norm2(const I3& a) { return square(a[0]) + square(a[1]) + square(a[2]); }
Eigen::Vector3d mid(const I3& a) {
  return Eigen::Vector3d(0.5 * (a[0].lo + a[0].hi), 0.5 * (a[1].lo + a[1].hi), 0.5 * (a[2].lo + a[2].hi));
}

/// Enclosures of the joint points of one leg over a box (the formulas of the IK, eqs.
/// (2.6)-(2.14), as in constraints.cpp), valid at every point of the box where the leg is solved.
struct LegEnclosure {
  Interval M2;
  bool points = false;  ///< false if the box meets the line above P_i0 or no point is reachable
  I3 P1, P2, P3, P5, n3;
};

LegEnclosure enclose_leg(const geometry::Leg& leg, const I3& p, const I3& qb, bool points) {
  LegEnclosure e;
  e.P5 = add(p, qb);
  const I3 s = sub(e.P5, point(leg.base));
  const Interval rho2 = square(s[0]) + square(s[1]);
  e.M2 = rho2 + square(s[2]);
  if (!points || rho2.lo <= geometry::kAboveBaseTolerance * geometry::kAboveBaseTolerance) return e;
  const double l1 = leg.l1, l5 = leg.l5;
  const Interval cd_raw = (e.M2 - Interval(l5) * l5 - Interval(l1) * l1) / (Interval(2.0 * l5) * l1);
  if (cd_raw.lo > 1.0 || cd_raw.hi < -1.0) return e;
  const Interval rho = sqrt(rho2), cd = clamp(cd_raw, -1.0, 1.0);
  const Interval sd = sqrt(clamp(Interval(1.0) - square(cd), 0.0, 1.0));
  const Interval a = Interval(l1) * cd + l5, c = Interval(l1) * sd;
  const Interval c2 = (a * rho + c * s[2]) / e.M2, s2 = (-(c * rho) + a * s[2]) / e.M2;
  const Interval c3 = c2 * cd - s2 * sd, s3 = s2 * cd + c2 * sd;
  const Interval ux = s[0] / rho, uy = s[1] / rho;  // (-sin theta_1, cos theta_1) of (2.6)-(2.7)
  e.n3 = {ux * c2, uy * c2, s2};
  const I3 n2 = {ux * c3, uy * c3, s3};
  const I3 base = point(leg.base);
  e.P1 = add(base, scale(Interval(l1), n2));
  e.P2 = add(base, scale(Interval(leg.l2), e.n3));
  e.P3 = add(e.P2, scale(Interval(l1), n2));
  e.points = true;
  return e;
}

double min_leg_length(const geometry::Leg& leg) {
  return std::max(leg.min_length(), std::abs(leg.l5 - leg.l1));
}

double standard_phi(const Eigen::Matrix3d& Q) { return std::atan2(-Q(0, 1), Q(1, 1)); }

}  // namespace

const char* to_string(EmptinessStatus s) {
  switch (s) {
    case EmptinessStatus::not_empty: return "not_empty";
    case EmptinessStatus::proven_empty: return "proven_empty";
    case EmptinessStatus::undecided: return "undecided";
  }
  return "undecided";
}

ConstraintBoxBound::ConstraintBoxBound(const geometry::Mechanism& m, const Eigen::Matrix3d& Q,
                                       const ConstraintSet& set)
    : m_(&m), Q_(Q), set_(set) {
  PMLOCI_CHECK_ARG(m.legs.size() <= ConstraintChecker::kMaxLegs,
                   "at most " << ConstraintChecker::kMaxLegs << " legs, got " << m.legs.size());
  if (set.enabled(ConstraintKind::singular_cylinder)) {
    cylinder_radius_ = singular_cylinder_radius(m, set, standard_phi(Q));
  }
}

ConstraintKind ConstraintBoxBound::violated_everywhere(const Eigen::Vector3d& lo,
                                                       const Eigen::Vector3d& hi) const {
  const ConstraintSet& set = set_;
  // (3.8) z > 0 and (3.11) x^2 + y^2 < R^2 (strict).
  if (set.enabled(ConstraintKind::z_floor) && hi.z() <= 0.0) return ConstraintKind::z_floor;
  if (set.enabled(ConstraintKind::rotation_sign) && !(standard_phi(Q_) > 0.0)) {
    return ConstraintKind::rotation_sign;
  }
  const I3 p = {Interval(lo.x(), hi.x()), Interval(lo.y(), hi.y()), Interval(lo.z(), hi.z())};
  if (set.enabled(ConstraintKind::singular_cylinder) &&
      (square(p[0]) + square(p[1])).lo >= square(Interval(cylinder_radius_)).hi) {
    return ConstraintKind::singular_cylinder;
  }
  const geometry::Mechanism& m = *m_;
  const bool cone = set.enabled(ConstraintKind::cone);
  const bool interference = set.enabled(ConstraintKind::interference);
  const bool lengths = set.enabled(ConstraintKind::leg_length);
  std::array<LegEnclosure, ConstraintChecker::kMaxLegs> legs;
  std::array<bool, ConstraintChecker::kMaxLegs> usable{};
  for (std::size_t i = 0; i < m.legs.size(); ++i) {
    const geometry::Leg& leg = m.legs[i];
    legs[i] = enclose_leg(leg, p, mul(Q_, leg.platform), cone || interference);
    const Interval& M2 = legs[i].M2;
    if (lengths && (M2.lo > square(Interval(leg.max_length())).hi ||
                    M2.hi < square(Interval(min_leg_length(leg))).lo)) {
      return ConstraintKind::leg_length;
    }
    // A cone or interference bound holds where the leg is solved; the other points of the box
    // must violate (3.3), so the bound is used only when (3.3) is on or the leg closes everywhere.
    const bool closes = M2.lo > square(Interval(min_leg_length(leg))).hi &&
                        M2.hi < square(Interval(leg.max_length())).lo;
    usable[i] = legs[i].points && (lengths || closes);
    if (cone && usable[i]) {
      const I3 axis = mul(Q_, leg.cone_axis);
      // (3.4) violated iff -j'_i^Q . n_i < cos beta_i (constraints.cpp).
      if ((-dot(axis, legs[i].n3)).hi < std::cos(leg.cone_half_angle)) return ConstraintKind::cone;
    }
  }
  if (interference) {
    const double D2 = m.link_diameter * m.link_diameter;
    auto close = [&](const I3& a0, const I3& a1, const I3& b0, const I3& b1) {
      // Any fixed points a(s), b(t) of the segments bound their distance from above.
      const auto st = segment_closest_parameters(mid(a0), mid(a1), mid(b0), mid(b1));
      const I3 a = add(a0, scale(Interval(st.first), sub(a1, a0)));
      const I3 b = add(b0, scale(Interval(st.second), sub(b1, b0)));
      return norm2(sub(a, b)).hi < D2 * (1.0 - 4 * std::numeric_limits<double>::epsilon());
    };
    for (std::size_t i = 0; i < m.legs.size(); ++i) {
      for (std::size_t j = 0; j < m.legs.size(); ++j) {
        if (i == j || !usable[i] || !usable[j]) continue;
        const LegEnclosure &a = legs[i], &b = legs[j];
        if (close(a.P2, a.P3, b.P1, b.P5) || close(a.P3, a.P5, b.P1, b.P5)) {
          return ConstraintKind::interference;
        }
      }
    }
  }
  return ConstraintKind::none;
}

FeasibleSearchResult find_feasible_point(const geometry::Mechanism& m, const Eigen::Matrix3d& Q,
                                         const ConstraintSet& set, const FeasibleSearchOptions& o) {
  PMLOCI_CHECK_ARG(o.max_boxes >= 1, "max_boxes must be >= 1, got " << o.max_boxes);
  PMLOCI_CHECK_ARG(o.min_width > 0.0, "min_width must be > 0 [m], got " << o.min_width);
  FeasibleSearchResult r;
  const ConstraintChecker checker(m, Q, set);
  const ConstraintBoxBound bound(m, Q, set);
  auto box = leg_length_bounding_box(m, Q, set);
  if (set.enabled(ConstraintKind::singular_cylinder)) {
    const double R = singular_cylinder_radius(m, set, standard_phi(Q));
    for (int a = 0; a < 2; ++a) {
      box[0][a] = std::max(box[0][a], -R);
      box[1][a] = std::min(box[1][a], R);
    }
  }
  box[0].array() -= kSearchBoxPadding;
  box[1].array() += kSearchBoxPadding;
  if ((box[0].array() > box[1].array()).any()) {
    // The outer spheres (or the cylinder, or z > 0) leave no box at all.
    r.status = EmptinessStatus::proven_empty;
    return r;
  }
  std::deque<std::array<Eigen::Vector3d, 2>> queue{box};
  while (!queue.empty()) {
    if (r.boxes >= o.max_boxes) {
      r.unresolved += static_cast<std::int64_t>(queue.size());
      break;
    }
    const std::array<Eigen::Vector3d, 2> b = queue.front();
    queue.pop_front();
    ++r.boxes;
    const ConstraintKind k = bound.violated_everywhere(b[0], b[1]);
    if (k != ConstraintKind::none) {
      ++r.pruned;
      ++r.pruned_by[static_cast<std::size_t>(k)];
      continue;
    }
    const Eigen::Vector3d c = 0.5 * (b[0] + b[1]);
    if (checker(c)) {
      r.status = EmptinessStatus::not_empty;
      r.point = c;
      r.region = b;
      for (const auto& q : queue) {
        r.region[0] = r.region[0].cwiseMin(q[0]);
        r.region[1] = r.region[1].cwiseMax(q[1]);
      }
      r.unresolved = static_cast<std::int64_t>(queue.size());
      return r;
    }
    int axis = 0;
    (b[1] - b[0]).maxCoeff(&axis);
    if (b[1][axis] - b[0][axis] < o.min_width) {
      ++r.unresolved;
      continue;
    }
    std::array<Eigen::Vector3d, 2> left = b, right = b;
    left[1][axis] = right[0][axis] = c[axis];
    queue.push_back(left);
    queue.push_back(right);
  }
  r.status = r.unresolved == 0 ? EmptinessStatus::proven_empty : EmptinessStatus::undecided;
  return r;
}

}  // namespace pmloci::loci
