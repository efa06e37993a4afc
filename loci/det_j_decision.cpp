#include "loci/det_j_decision.hpp"

#include <array>
#include <bitset>
#include <memory>
#include <vector>

#include "geometry/actuated_line_basis.hpp"
#include "geometry/check.hpp"
#include "loci/interval.hpp"

namespace pmloci::loci {

namespace {

/// det of a 6 x 6 interval matrix by the memoised Laplace expansion along the rows (minors of
/// the last k rows indexed by column masks; exact zeros skipped), as in geometry/exact.
Interval laplace_det6(const std::array<std::array<Interval, 6>, 6>& a) {
  std::array<Interval, 64> minor;
  std::array<bool, 64> present{};
  std::vector<unsigned> level{0u}, next;
  minor[0] = Interval(1.0);
  for (std::size_t k = 1; k <= 6; ++k) {
    const std::array<Interval, 6>& row = a[6 - k];
    next.clear();
    for (const unsigned sub : level) {
      if (minor[sub].is_point_zero()) continue;
      for (std::size_t j = 0; j < 6; ++j) {
        const unsigned bit = 1u << j;
        if ((sub & bit) != 0 || row[j].is_point_zero()) continue;
        const unsigned target = sub | bit;
        const bool odd = (std::bitset<8>(sub & (bit - 1)).count() & 1u) != 0;
        const Interval term = odd ? -(row[j] * minor[sub]) : row[j] * minor[sub];
        if (!present[target]) {
          present[target] = true;
          minor[target] = term;
          next.push_back(target);
        } else {
          minor[target] += term;
        }
      }
    }
    std::swap(level, next);
  }
  return present[63] ? minor[63] : Interval(0.0);
}

/// det of the interval basis at the interval position p and rotation R.
Interval basis_det(const std::vector<geometry::LineBasisLeg<Interval>>& legs,
                   const Eigen::Matrix<Interval, 3, 1>& p, const Eigen::Matrix<Interval, 3, 3>& R) {
  const std::vector<geometry::PluckerLineT<Interval>> lines = geometry::actuated_line_basis<Interval>(legs, p, R);
  std::array<std::array<Interval, 6>, 6> a;
  for (std::size_t i = 0; i < 6; ++i) {
    for (int j = 0; j < 3; ++j) {
      a[i][static_cast<std::size_t>(j)] = lines[i].direction[j];
      a[i][static_cast<std::size_t>(j) + 3] = lines[i].moment[j];
    }
  }
  return laplace_det6(a);
}

Eigen::Matrix<Interval, 3, 3> interval_matrix(const Eigen::Matrix3d& Q) {
  Eigen::Matrix<Interval, 3, 3> R;
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) R(a, b) = Interval(Q(a, b));
  }
  return R;
}

struct IntervalDecider {
  std::vector<geometry::LineBasisLeg<Interval>> legs;
  std::vector<double> l1, l5;
  std::vector<bool> needs_closure;  ///< actuated leg: sin Dth3 > 0 and rho > 0 required
  int sign = 1;                     ///< product of leg_det_j_sign()

  DetJDecision operator()(const geometry::Pose& pose) const {
    using Vec = Eigen::Matrix<Interval, 3, 1>;
    using Mat = Eigen::Matrix<Interval, 3, 3>;
    Vec p;
    for (int a = 0; a < 3; ++a) p[a] = Interval(pose.p[a]);
    const Mat R = interval_matrix(pose.Q);
    bool undecided = false;
    for (std::size_t i = 0; i < legs.size(); ++i) {
      if (!needs_closure[i]) continue;
      const Vec s = p + R * legs[i].platform - legs[i].base;
      const Interval rho2 = square(s[0]) + square(s[1]);
      const Interval M2 = rho2 + square(s[2]);
      const Interval d = Interval(l5[i]) - l1[i], e = Interval(l5[i]) + l1[i];
      // q1 = M^2 - (l5 - l1)^2 > 0 and q2 = (l5 + l1)^2 - M^2 > 0 iff sin Dth3 > 0.
      const Interval q1 = M2 - square(d), q2 = square(e) - M2;
      for (const Interval& q : {q1, q2, rho2}) {
        if (q.hi <= 0.0) return {DetJDecision::Status::undefined, 0};
        undecided = undecided || q.lo <= 0.0;
      }
    }
    const Interval det = basis_det(legs, p, R);
    if (undecided || (det.contains_zero() && !det.is_point_zero())) return {DetJDecision::Status::undecided, 0};
    return {DetJDecision::Status::decided, sign * det.sign()};
  }
};

}  // namespace

const char* to_string(DetJDecision::Status s) {
  switch (s) {
    case DetJDecision::Status::decided: return "decided";
    case DetJDecision::Status::undecided: return "undecided";
    case DetJDecision::Status::undefined: return "undefined";
  }
  return "undecided";
}

int leg_det_j_sign(const geometry::Leg& leg) {
  if (leg.actuated.size() != 2) return 1;  // theta1 or delta_theta3 alone: det T = 1, b_j > 0
  const geometry::Joint a = leg.actuated[0], b = leg.actuated[1];
  using geometry::Joint;
  if (a == Joint::theta1 || b == Joint::theta1) return 1;  // det T = 1, rho^2 l1 l5 sin > 0
  // Pencil legs: sigma_i (the sign of det T_i / (sin / rho)) times the signs of b_j.
  const int sigma = (a == Joint::theta2 && b == Joint::theta3) || (a == Joint::theta2 && b == Joint::delta_theta3) ||
                            (a == Joint::delta_theta3 && b == Joint::theta3)
                        ? -1
                        : 1;
  const int b_sign = (a == Joint::theta2 || b == Joint::theta2) ? -1 : 1;
  return sigma * b_sign;
}

DetJDecider interval_det_j_decider(const geometry::Mechanism& m) {
  PMLOCI_CHECK_ARG(m.actuated_count() == 6, "det J needs 6 actuated joints, the mechanism has "
                                                << m.actuated_count());
  auto d = std::make_shared<IntervalDecider>();
  d->legs = geometry::line_basis_legs<Interval>(m);
  // Rejects an actuation without polynomial basis now rather than at every call.
  (void)geometry::actuated_line_basis<double>(geometry::line_basis_legs<double>(m),
                                              Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
  for (const geometry::Leg& leg : m.legs) {
    d->l1.push_back(leg.l1);
    d->l5.push_back(leg.l5);
    d->needs_closure.push_back(!leg.actuated.empty());
    d->sign *= leg_det_j_sign(leg);
  }
  return [d](const geometry::Pose& pose) { return (*d)(pose); };
}

Interval det_basis_enclosure(const geometry::Mechanism& m, const Eigen::Vector3d& lo,
                             const Eigen::Vector3d& hi, const Eigen::Matrix3d& Q) {
  PMLOCI_CHECK_ARG(m.actuated_count() == 6, "det(basis) needs 6 actuated joints, the mechanism has "
                                                << m.actuated_count());
  Eigen::Matrix<Interval, 3, 1> p;
  for (int a = 0; a < 3; ++a) p[a] = Interval(lo[a], hi[a]);
  return basis_det(geometry::line_basis_legs<Interval>(m), p, interval_matrix(Q));
}

DetJDeciderFactory interval_det_j_factory() {
  return [](const geometry::Mechanism& m) { return interval_det_j_decider(m); };
}

}  // namespace pmloci::loci
