#include "loci/constraints.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "geometry/check.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "geometry/jacobians.hpp"
#include "geometry/tolerances.hpp"

namespace pmloci::loci {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

constexpr const char* kNames[] = {"leg_length",        "cone",       "interference", "z_floor",
                                  "rotation_sign",     "singular_cylinder", "det_j_sign", "none"};
constexpr const char* kEquations[] = {"3.3", "3.4", "3.7", "3.8", "3.10", "3.11", "3.19"};

int idx(ConstraintKind k) { return static_cast<int>(k); }

/// Lower bound of M_i: (3.3) and the folded limit |l5 - l1| of (2.8) (see the file comment).
double min_leg_length(const geometry::Leg& leg) {
  return std::max(leg.min_length(), std::abs(leg.l5 - leg.l1));
}

/// Standard Euler angle phi of (1.1) from the second column of Q = Rz(phi) Rx(theta) Ry(psi),
/// (-sin phi cos theta, cos phi cos theta, sin theta), valid for cos theta > 0.
double standard_phi(const Eigen::Matrix3d& Q) { return std::atan2(-Q(0, 1), Q(1, 1)); }

/// The joint points of one leg that the constraints need, computed as in
/// geometry::solve_leg_ik() (same formulas and branch, eqs. (2.6)-(2.14)) without the angles.
struct LegPoints {
  geometry::LegStatus status = geometry::LegStatus::ok;
  double margin = 0.0;  ///< leg-length margin of (3.3) [m]
  double rho = 0.0, sd = 0.0;  ///< |u_i| and sin Delta theta_i3
  Eigen::Vector3d P1, P2, P3, P5, n2, n3, s;
};

/// @param qb Q b_i [m], so that P_i5 = p + Q b_i.
void leg_points(const geometry::Leg& leg, const Eigen::Vector3d& p, const Eigen::Vector3d& qb,
                bool points, LegPoints& k) {
  k.P5 = p + qb;
  k.s = k.P5 - leg.base;
  const Eigen::Vector3d& s = k.s;
  const double m2 = s.squaredNorm(), M = std::sqrt(m2);
  k.margin = std::min(M - min_leg_length(leg), leg.max_length() - M);
  const double l1 = leg.l1, l5 = leg.l5;
  const double cos_delta = (m2 - l5 * l5 - l1 * l1) / (2.0 * l5 * l1);  // (2.9)
  if (M < leg.min_length() || cos_delta < -1.0 - geometry::kStretchTolerance) {
    k.status = geometry::LegStatus::too_short;
  } else if (M > leg.max_length() || cos_delta > 1.0 + geometry::kStretchTolerance) {
    k.status = geometry::LegStatus::too_long;
  } else {
    k.status = geometry::LegStatus::ok;
  }
  if (k.status != geometry::LegStatus::ok || !points) return;
  const double rho = std::sqrt(s.x() * s.x() + s.y() * s.y());
  if (rho < geometry::kAboveBaseTolerance) {
    k.status = geometry::LegStatus::above_base;
    return;
  }
  const double s1 = -s.x() / rho, c1 = s.y() / rho;  // (2.6)-(2.7)
  const double cd = std::clamp(cos_delta, -1.0, 1.0);
  const double sd = std::sqrt(std::max(0.0, 1.0 - cd * cd));  // (2.10)
  const double a = l1 * cd + l5, c = l1 * sd;
  // (2.14): cos and sin of theta_i2 up to the common positive factor 1 / |s|^2 ... normalised.
  const double c2 = (a * rho + c * s.z()) / m2, s2 = (-c * rho + a * s.z()) / m2;
  const double c3 = c2 * cd - s2 * sd, s3 = s2 * cd + c2 * sd;
  k.rho = rho;
  k.sd = sd;
  k.n2 = Eigen::Vector3d(-s1 * c3, c1 * c3, s3);
  k.n3 = Eigen::Vector3d(-s1 * c2, c1 * c2, s2);
  k.P1 = leg.base + l1 * k.n2;
  k.P2 = leg.base + leg.l2 * k.n3;
  k.P3 = k.P2 + l1 * k.n2;
}

/// det J = det(A) / prod(b) from solved legs, with the rows, directions w and scales b of
/// geometry/jacobians.hpp (J = -B^{-1} A, eqs. (4.1), (4.5)-(4.7), (4.30)-(4.33)) in the row
/// order of actuated_joints(). False if an actuated leg is not solved.
bool det_j_from_points(const geometry::Mechanism& m, const geometry::Pose& pose,
                       const LegPoints* legs, double& det) {
  Eigen::Matrix<double, 6, 6> A;
  double scale = 1.0;
  Eigen::Index r = 0;
  for (std::size_t slot = 0; slot < 2; ++slot) {
    for (std::size_t i = 0; i < m.legs.size(); ++i) {
      const geometry::Leg& leg = m.legs[i];
      if (leg.actuated.size() <= slot) continue;
      const LegPoints& k = legs[i];
      if (k.status != geometry::LegStatus::ok || r >= 6) return false;
      Eigen::Vector3d w = Eigen::Vector3d::Zero();
      double b = 0.0;
      switch (leg.actuated[slot]) {
        case geometry::Joint::theta1:
          w = Eigen::Vector3d(k.s.y(), -k.s.x(), 0.0);
          b = k.rho * k.rho;
          break;
        case geometry::Joint::theta2:
          w = k.n2;
          b = -leg.l5 * k.sd;
          break;
        case geometry::Joint::theta3:
          w = k.n3;
          b = leg.l1 * k.sd;
          break;
        case geometry::Joint::delta_theta3:
          w = k.s;
          b = leg.l1 * leg.l5 * k.sd;
          break;
      }
      const Eigen::Vector3d qb = k.P5 - pose.p;
      A.block<1, 3>(r, 0) = w.transpose();
      A.block<1, 3>(r, 3) = qb.cross(w).transpose();
      scale *= b;
      ++r;
    }
  }
  if (r != 6) return false;
  det = A.partialPivLu().determinant() / scale;
  return true;
}

/// True iff every actuated leg is solved (det J of the IK is defined up to Type I).
bool all_actuated_solved(const geometry::Mechanism& m, const LegPoints* legs) {
  for (std::size_t i = 0; i < m.legs.size(); ++i) {
    if (!m.legs[i].actuated.empty() && legs[i].status != geometry::LegStatus::ok) return false;
  }
  return true;
}

/// Cone margin of (3.4) [rad] of a solved leg.
double cone_margin(const geometry::Leg& leg, const Eigen::Vector3d& n3, const Eigen::Matrix3d& Q) {
  const Eigen::Vector3d j = -(Q * leg.cone_axis);
  const double c = std::clamp(j.dot(n3), -1.0, 1.0);
  return leg.cone_half_angle - std::acos(c);
}

/// (3.4) violated, decided without acos: angle > beta iff cos(angle) < cos(beta) on [0, pi].
/// Both evaluate_constraints() and satisfies_constraints() decide with this test.
/// @param axis Q j'_i (the cone axis of (3.6) is -Q j'_i); @param cosb cos(beta_i).
bool cone_violated(const Eigen::Vector3d& axis, double cosb, const Eigen::Vector3d& n3) {
  return -axis.dot(n3) < cosb;
}

}  // namespace

const char* to_string(ConstraintKind kind) {
  const int k = idx(kind);
  PMLOCI_CHECK_ARG(k >= 0 && k <= kConstraintKinds, "unknown constraint kind " << k);
  return kNames[k];
}

ConstraintKind parse_constraint_kind(const std::string& name) {
  for (int k = 0; k < kConstraintKinds; ++k) {
    if (name == kNames[k] || name == kEquations[k] || name == std::string("(") + kEquations[k] + ")") {
      return static_cast<ConstraintKind>(k);
    }
  }
  PMLOCI_CHECK_ARG(false, "unknown constraint \"" << name
                              << "\"; expected one of leg_length (3.3), cone (3.4), interference "
                                 "(3.7), z_floor (3.8), rotation_sign (3.10), singular_cylinder "
                                 "(3.11), det_j_sign (3.19)");
  return ConstraintKind::none;
}

ConstraintSet ConstraintSet::mechanical() { return ConstraintSet{}; }

ConstraintSet ConstraintSet::leg_length_only() {
  ConstraintSet s;
  s.on.fill(false);
  s.on[idx(ConstraintKind::leg_length)] = true;
  return s;
}

ConstraintSet ConstraintSet::constant_orientation() {
  ConstraintSet s;
  s.set(ConstraintKind::rotation_sign, true).set(ConstraintKind::singular_cylinder, true);
  return s;
}

ConstraintSet ConstraintSet::coupled(double reference_sign) {
  ConstraintSet s;
  s.set(ConstraintKind::det_j_sign, true);
  s.det_j_reference_sign = reference_sign;
  return s;
}

int ConstraintReport::violated_count() const {
  int n = 0;
  for (int k = 0; k < kConstraintKinds; ++k) n += (violated_mask >> k) & 1u;
  return n;
}

double singular_cylinder_radius(const geometry::Mechanism& m, const ConstraintSet& set,
                                double phi) {
  double b = set.cylinder_b, r = set.cylinder_r;
  if (b <= 0.0 || r <= 0.0) {
    if (m.family) {
      b = m.family->b;
      r = m.family->r;
    } else {
      double sb = 0.0, sr = 0.0;
      for (const geometry::Leg& leg : m.legs) {
        sb += leg.platform.norm();
        sr += leg.base.head<2>().norm();
      }
      b = sb / static_cast<double>(m.legs.size());
      r = sr / static_cast<double>(m.legs.size());
    }
  }
  return std::sqrt(std::max(0.0, b * b + r * r - 2.0 * b * r * std::cos(phi)));
}

DetJDecision decide_det_j(const geometry::Mechanism& m, const geometry::Pose& pose,
                          const DetJDeciderFactory& factory) {
  return (factory ? factory(m) : interval_det_j_decider(m))(pose);
}

double det_j_sign(const geometry::Mechanism& m, const geometry::Pose& pose,
                  const DetJDeciderFactory& decider) {
  PMLOCI_CHECK_ARG(m.actuated_count() == 6, "needs 6 actuated joints, the mechanism has " << m.actuated_count());
  const DetJDecision d = decide_det_j(m, pose, decider);
  return d.decided() ? static_cast<double>(d.sign) : 0.0;
}

std::pair<double, double> segment_closest_parameters(const Eigen::Vector3d& a0,
                                                     const Eigen::Vector3d& a1,
                                                     const Eigen::Vector3d& b0,
                                                     const Eigen::Vector3d& b1) {
  // Closest points of two segments (Ericson, Real-Time Collision Detection, 5.1.9).
  const Eigen::Vector3d d1 = a1 - a0, d2 = b1 - b0, r = a0 - b0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0.0, t = 0.0;
  if (a <= 0.0 && e <= 0.0) return {s, t};
  if (a <= 0.0) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= 0.0) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2);
      const double denom = a * e - b * b;
      s = denom > 0.0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return {s, t};
}

double segment_distance(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                        const Eigen::Vector3d& b0, const Eigen::Vector3d& b1) {
  const auto [s, t] = segment_closest_parameters(a0, a1, b0, b1);
  return (a0 + s * (a1 - a0) - (b0 + t * (b1 - b0))).norm();
}

ConstraintReport evaluate_constraints(const geometry::Mechanism& m, const geometry::Pose& pose,
                                      const ConstraintSet& set) {
  ConstraintReport rep;
  rep.margin.fill(kNaN);
  rep.where.fill(-1);
  rep.det_j = kNaN;
  const std::size_t n = m.legs.size();
  auto record = [&](ConstraintKind k, double margin, int where) {
    double& slot = rep.margin[static_cast<std::size_t>(idx(k))];
    if (std::isnan(slot) || margin < slot) {
      slot = margin;
      rep.where[static_cast<std::size_t>(idx(k))] = where;
    }
  };
  // Leg lengths and IK: the joint points exist only for legs that reach.
  std::vector<LegPoints> legs(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d qb = pose.Q * m.legs[i].platform;
    leg_points(m.legs[i], pose.p, qb, true, legs[i]);
    const bool reach = legs[i].status == geometry::LegStatus::ok ||
                       legs[i].status == geometry::LegStatus::above_base;
    if (set.enabled(ConstraintKind::leg_length)) {
      record(ConstraintKind::leg_length,
             reach ? legs[i].margin : std::min(legs[i].margin, -std::numeric_limits<double>::min()),
             static_cast<int>(i));
    }
  }
  auto solved = [&](std::size_t i) { return legs[i].status == geometry::LegStatus::ok; };
  bool cone_violation = false;
  if (set.enabled(ConstraintKind::cone)) {
    for (std::size_t i = 0; i < n; ++i) {
      if (!solved(i)) continue;
      record(ConstraintKind::cone, cone_margin(m.legs[i], legs[i].n3, pose.Q), static_cast<int>(i));
      cone_violation = cone_violation || cone_violated(pose.Q * m.legs[i].cone_axis,
                                                       std::cos(m.legs[i].cone_half_angle), legs[i].n3);
    }
  }
  if (set.enabled(ConstraintKind::interference)) {
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < n; ++j) {
        if (i == j || !solved(i) || !solved(j)) continue;
        const LegPoints &a = legs[i], &b = legs[j];
        const double d = std::min(segment_distance(a.P2, a.P3, b.P1, b.P5),
                                  segment_distance(a.P3, a.P5, b.P1, b.P5));
        record(ConstraintKind::interference, d - m.link_diameter, static_cast<int>(i * n + j));
      }
    }
  }
  if (set.enabled(ConstraintKind::z_floor)) record(ConstraintKind::z_floor, pose.p.z(), -1);
  const double phi = standard_phi(pose.Q);
  if (set.enabled(ConstraintKind::rotation_sign)) record(ConstraintKind::rotation_sign, phi, -1);
  if (set.enabled(ConstraintKind::singular_cylinder)) {
    record(ConstraintKind::singular_cylinder,
           singular_cylinder_radius(m, set, phi) - pose.p.head<2>().norm(), -1);
  }
  if (set.enabled(ConstraintKind::det_j_sign)) {
    PMLOCI_CHECK_ARG(m.actuated_count() == 6, "det_j_sign needs 6 actuated joints, the mechanism has "
                                                  << m.actuated_count());
    double det = 0.0;
    if (det_j_from_points(m, pose, legs.data(), det)) {
      // The margin is the double det J; the decision is certified: undecided, undefined (Type I)
      // or of the other sign counts as violated.
      rep.det_j = det;
      const DetJDecision d = decide_det_j(m, pose, set.det_j_decider);
      const bool inside = d.decided() && d.sign == set.det_j_reference_sign;
      record(ConstraintKind::det_j_sign,
             inside ? std::max(set.det_j_reference_sign * det, std::numeric_limits<double>::min())
                    : std::min(std::isfinite(det) ? set.det_j_reference_sign * det : 0.0,
                               -std::numeric_limits<double>::min()),
             -1);
    }
  }
  for (int k = 0; k < kConstraintKinds; ++k) {
    const double v = rep.margin[static_cast<std::size_t>(k)];
    // (3.8), (3.10), (3.11) and the det J sign are strict inequalities; the others are not.
    const bool strict = k == idx(ConstraintKind::z_floor) || k == idx(ConstraintKind::rotation_sign) ||
                        k == idx(ConstraintKind::singular_cylinder) || k == idx(ConstraintKind::det_j_sign);
    if (k == idx(ConstraintKind::cone)) continue;
    if (!std::isnan(v) && (strict ? !(v > 0.0) : v < 0.0)) rep.violated_mask |= 1u << k;
  }
  if (cone_violation) rep.violated_mask |= 1u << idx(ConstraintKind::cone);
  return rep;
}

ConstraintChecker::ConstraintChecker(const geometry::Mechanism& m, const Eigen::Matrix3d& Q,
                                     const ConstraintSet& set)
    : m_(&m), Q_(Q), set_(set), n_(m.legs.size()) {
  PMLOCI_CHECK_ARG(n_ <= kMaxLegs, "at most " << kMaxLegs << " legs, got " << n_);
  PMLOCI_CHECK_ARG(!set.enabled(ConstraintKind::det_j_sign) || m.actuated_count() == 6,
                   "det_j_sign needs 6 actuated joints, the mechanism has " << m.actuated_count());
  need_points_ = set.enabled(ConstraintKind::cone) || set.enabled(ConstraintKind::interference) ||
                 set.enabled(ConstraintKind::det_j_sign);
  const bool need_phi =
      set.enabled(ConstraintKind::rotation_sign) || set.enabled(ConstraintKind::singular_cylinder);
  const double phi = need_phi ? standard_phi(Q) : 0.0;
  rotation_fails_ = set.enabled(ConstraintKind::rotation_sign) && !(phi > 0.0);
  if (set.enabled(ConstraintKind::singular_cylinder)) cylinder_radius_ = singular_cylinder_radius(m, set, phi);
  if (set.enabled(ConstraintKind::det_j_sign)) {
    det_j_ = set.det_j_decider ? set.det_j_decider(m) : interval_det_j_decider(m);
  }
  for (std::size_t i = 0; i < n_; ++i) {
    const geometry::Leg& leg = m.legs[i];
    LegData& d = legs_[i];
    d.qb = Q * leg.platform;
    d.cone_axis = Q * leg.cone_axis;
    d.cos_beta = std::cos(leg.cone_half_angle);
    // |P2P3| = l1 (the parallel bar), |P3P5| = l5 - l2, |P1P5| = l5 (inverse_kinematics.hpp).
    d.half = {0.5 * leg.l1, 0.5 * (leg.l5 - leg.l2), 0.5 * leg.l5};
  }
}

bool ConstraintChecker::operator()(const Eigen::Vector3d& p, ConstraintKind* first) const {
  auto fail = [&](ConstraintKind k) {
    if (first != nullptr) *first = k;
    return false;
  };
  if (first != nullptr) *first = ConstraintKind::none;
  const ConstraintSet& set = set_;
  if (set.enabled(ConstraintKind::z_floor) && !(p.z() > 0.0)) return fail(ConstraintKind::z_floor);
  if (rotation_fails_) return fail(ConstraintKind::rotation_sign);
  if (set.enabled(ConstraintKind::singular_cylinder) && !(cylinder_radius_ - p.head<2>().norm() > 0.0)) {
    return fail(ConstraintKind::singular_cylinder);
  }
  const geometry::Mechanism& m = *m_;
  std::array<LegPoints, kMaxLegs> legs;
  if (set.enabled(ConstraintKind::leg_length) || need_points_) {
    for (std::size_t i = 0; i < n_; ++i) {
      LegPoints& k = legs[i];
      leg_points(m.legs[i], p, legs_[i].qb, need_points_, k);
      if (set.enabled(ConstraintKind::leg_length) &&
          (k.margin < 0.0 || k.status == geometry::LegStatus::too_short ||
           k.status == geometry::LegStatus::too_long)) {
        return fail(ConstraintKind::leg_length);
      }
      if (k.status == geometry::LegStatus::ok && set.enabled(ConstraintKind::cone) &&
          cone_violated(legs_[i].cone_axis, legs_[i].cos_beta, k.n3)) {
        return fail(ConstraintKind::cone);
      }
    }
  }
  if (set.enabled(ConstraintKind::interference)) {
    const double D = m.link_diameter;
    // Bounding spheres of the segments P2P3, P3P5 (leg i) and P1P5 (leg j): cheap exact reject.
    std::array<std::array<Eigen::Vector3d, 3>, kMaxLegs> mid;
    for (std::size_t i = 0; i < n_; ++i) {
      const LegPoints& k = legs[i];
      if (k.status != geometry::LegStatus::ok) continue;
      mid[i] = {0.5 * (k.P2 + k.P3), 0.5 * (k.P3 + k.P5), 0.5 * (k.P1 + k.P5)};
    }
    auto near = [&](std::size_t i, std::size_t si, std::size_t j) {
      const double reach = legs_[i].half[si] + legs_[j].half[2] + D;
      return (mid[i][si] - mid[j][2]).squaredNorm() <= reach * reach;
    };
    for (std::size_t i = 0; i < n_; ++i) {
      for (std::size_t j = 0; j < n_; ++j) {
        if (i == j || legs[i].status != geometry::LegStatus::ok ||
            legs[j].status != geometry::LegStatus::ok) {
          continue;
        }
        const LegPoints &a = legs[i], &b = legs[j];
        if (near(i, 0, j) && segment_distance(a.P2, a.P3, b.P1, b.P5) - D < 0.0) {
          return fail(ConstraintKind::interference);
        }
        if (near(i, 1, j) && segment_distance(a.P3, a.P5, b.P1, b.P5) - D < 0.0) {
          return fail(ConstraintKind::interference);
        }
      }
    }
  }
  if (set.enabled(ConstraintKind::det_j_sign)) {
    if (all_actuated_solved(m, legs.data())) {
      const DetJDecision d = det_j_(geometry::Pose{p, Q_});
      if (d.status == DetJDecision::Status::undecided) ++undecided_det_j_;
      if (!(d.decided() && d.sign == set.det_j_reference_sign)) return fail(ConstraintKind::det_j_sign);
    }
  }
  return true;
}

bool satisfies_constraints(const geometry::Mechanism& m, const geometry::Pose& pose,
                           const ConstraintSet& set, ConstraintKind* first) {
  return ConstraintChecker(m, pose.Q, set)(pose.p, first);
}

}  // namespace pmloci::loci
