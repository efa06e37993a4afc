#include "geometry/exact/type2_predicate.hpp"

#include <CGAL/Gmpq.h>
#include <CGAL/Gmpz.h>
#include <CGAL/Interval_nt.h>

#include <Eigen/Core>
#include <array>
#include <vector>

#include "geometry/actuated_line_basis.hpp"
#include "geometry/check.hpp"
#include "geometry/exact/detail/dependent_subsets.hpp"
#include "geometry/exact/detail/leg_factors.hpp"
#include "geometry/exact/detail/rational_conversions.hpp"

namespace pmloci::geometry::exact {

namespace {

using Interval = CGAL::Interval_nt<false>;
using Q = CGAL::Gmpq;
using Z = CGAL::Gmpz;

/// Sign of an interval that excludes 0, or 2 (undecided: the exact stage decides, even for the
/// point interval [0, 0]).
int interval_sign(const Interval& x) {
  if (x.inf() > 0) return 1;
  if (x.sup() < 0) return -1;
  return 2;
}

bool is_point_zero(const Interval& x) { return x.inf() == 0 && x.sup() == 0; }

/// The quantities of a leg that decide its factor: q1 = M^2 - (l5 - l1)^2 and
/// q2 = (l5 + l1)^2 - M^2 (>= 0 iff the leg closes, > 0 iff sin Dth_i3 > 0), rho^2.
template <class S>
std::array<S, 3> leg_quantities(const LineBasisLeg<S>& leg, const S& l1, const S& l5,
                                const Eigen::Matrix<S, 3, 1>& p, const Eigen::Matrix<S, 3, 3>& R) {
  const Eigen::Matrix<S, 3, 1> s = p + R * leg.platform - leg.base;
  const S rho2 = s[0] * s[0] + s[1] * s[1];
  const S M2 = rho2 + s[2] * s[2];
  const S d = l5 - l1, e = l5 + l1;
  return {M2 - d * d, e * e - M2, rho2};
}

/// Combines the determinant sign with the legs' quantity signs; nullopt if a leg cannot close.
std::optional<int> det_A_sign(int det_sign, const std::vector<std::array<int, 3>>& leg_signs,
                              const std::vector<int>& order_signs) {
  int sign = det_sign;
  for (std::size_t i = 0; i < leg_signs.size(); ++i) {
    const std::array<int, 3>& q = leg_signs[i];
    if (q[0] < 0 || q[1] < 0 || q[2] == 0) return std::nullopt;
    if (order_signs[i] != 0) sign *= (q[0] == 0 || q[1] == 0) ? 0 : order_signs[i];
  }
  return sign;
}

}  // namespace

std::string to_string(DecidedBy d) { return d == DecidedBy::filter ? "filter" : "exact"; }

struct Type2Predicate::Impl {
  std::vector<LineBasisLeg<Interval>> legs_interval;
  /// Filled eagerly by Type2Predicate, on demand (exact stage only) by the free functions.
  mutable std::vector<LineBasisLeg<Q>> legs_exact;
  std::vector<double> l1, l5;
  std::vector<int> order_sign;
  std::vector<std::vector<Joint>> actuated;

  /// @param with_exact_legs convert the legs to rationals now (else ensure_exact() does).
  static std::shared_ptr<Impl> make(const Mechanism& m, bool with_exact_legs) {
    PMLOCI_CHECK_ARG(m.actuated_count() == 6,
                     "the mechanism must have 6 actuated joints, got " << m.actuated_count());
    // Rejects an actuation without polynomial basis now rather than at every call.
    (void)actuated_line_basis<double>(line_basis_legs<double>(m), Eigen::Vector3d::Zero(),
                                      Eigen::Matrix3d::Identity());
    auto impl = std::make_shared<Impl>();
    impl->legs_interval = line_basis_legs<Interval>(m);
    if (with_exact_legs) impl->legs_exact = line_basis_legs<Q>(m);
    for (const Leg& leg : m.legs) {
      impl->l1.push_back(leg.l1);
      impl->l5.push_back(leg.l5);
      impl->order_sign.push_back(detail::pencil_order_sign(leg));
      impl->actuated.push_back(leg.actuated);
    }
    return impl;
  }

  void ensure_exact(const Mechanism* m) const {
    if (legs_exact.empty() && m != nullptr) legs_exact = line_basis_legs<Q>(*m);
  }

  std::optional<int> filtered_det(const Pose& pose) const {
    CGAL::Protect_FPU_rounding<true> guard;
    const Eigen::Matrix<Interval, 3, 1> p = pose.p.cast<Interval>();
    const Eigen::Matrix<Interval, 3, 3> R = pose.Q.cast<Interval>();
    const int s = interval_sign(det(actuated_line_basis<Interval>(legs_interval, p, R)));
    if (s == 2) return std::nullopt;
    return s;
  }

  static Interval det(const std::vector<PluckerLineT<Interval>>& lines) {
    std::array<std::array<Interval, 6>, 6> a;
    for (std::size_t i = 0; i < 6; ++i) {
      for (int j = 0; j < 3; ++j) {
        a[i][static_cast<std::size_t>(j)] = lines[i].direction[j];
        a[i][static_cast<std::size_t>(j) + 3] = lines[i].moment[j];
      }
    }
    return detail::laplace_determinant(a, is_point_zero);
  }

  int exact_det(const Pose& pose) const {
    const ExactVector3 p = to_exact(pose.p);
    const ExactMatrix3 R = to_exact(pose.Q);
    const std::vector<ExactLine> lines = actuated_line_basis<Q>(legs_exact, p, R);
    std::array<std::array<Z, 6>, 6> a;
    for (std::size_t i = 0; i < 6; ++i) {
      a[i] = detail::primitive_integer_line(detail::to_line6(lines[i]));  // positive row scaling
    }
    return detail::sign_of(
        detail::laplace_determinant(a, [](const Z& x) { return detail::is_zero(x); }));
  }

  Type2Decision is_type2_singular(const Pose& pose, const Mechanism* m) const {
    if (const std::optional<int> s = filtered_det(pose)) {
      return Type2Decision{*s == 0, *s, DecidedBy::filter};
    }
    ensure_exact(m);
    const int s = exact_det(pose);
    return Type2Decision{s == 0, s, DecidedBy::exact};
  }

  /// @param leg_signs the signs of each leg's (q1, q2, rho^2) (see leg_quantities()), if not null.
  std::optional<Type2Decision> sign_det_A(const Pose& pose, const Mechanism* m,
                                          std::vector<std::array<int, 3>>* leg_signs = nullptr) const {
    const std::size_t n = legs_interval.size();
    std::vector<std::array<int, 3>> local(n);
    std::vector<std::array<int, 3>>& signs = leg_signs != nullptr ? *leg_signs : local;
    signs.assign(n, {});
    bool decided = true;
    {
      CGAL::Protect_FPU_rounding<true> guard;
      const Eigen::Matrix<Interval, 3, 1> p = pose.p.cast<Interval>();
      const Eigen::Matrix<Interval, 3, 3> R = pose.Q.cast<Interval>();
      for (std::size_t i = 0; i < n && decided; ++i) {
        const std::array<Interval, 3> q =
            leg_quantities<Interval>(legs_interval[i], Interval(l1[i]), Interval(l5[i]), p, R);
        for (std::size_t k = 0; k < 3; ++k) {
          signs[i][k] = interval_sign(q[k]);
          decided = decided && signs[i][k] != 2;
        }
      }
    }
    if (decided) {
      if (!det_A_sign(1, signs, order_sign)) return std::nullopt;
      if (const std::optional<int> det = filtered_det(pose)) {
        const int s = *det_A_sign(*det, signs, order_sign);
        return Type2Decision{s == 0, s, DecidedBy::filter};
      }
    }
    // Exact stage.
    ensure_exact(m);
    const ExactVector3 p = to_exact(pose.p);
    const ExactMatrix3 R = to_exact(pose.Q);
    for (std::size_t i = 0; i < n; ++i) {
      const std::array<Q, 3> q = leg_quantities<Q>(legs_exact[i], Q(l1[i]), Q(l5[i]), p, R);
      for (std::size_t k = 0; k < 3; ++k) signs[i][k] = detail::sign_of(q[k]);
    }
    if (!det_A_sign(1, signs, order_sign)) return std::nullopt;
    const int s = *det_A_sign(exact_det(pose), signs, order_sign);
    return Type2Decision{s == 0, s, DecidedBy::exact};
  }
};

Type2Predicate::Type2Predicate(const Mechanism& m) : impl_(Impl::make(m, true)) {}

std::optional<int> Type2Predicate::filtered_sign_det_basis(const Pose& pose) const {
  return impl_->filtered_det(pose);
}

int Type2Predicate::exact_sign_det_basis(const Pose& pose) const { return impl_->exact_det(pose); }

Type2Decision Type2Predicate::is_type2_singular(const Pose& pose) const {
  return impl_->is_type2_singular(pose, nullptr);
}

std::optional<Type2Decision> Type2Predicate::sign_det_A(const Pose& pose) const {
  return impl_->sign_det_A(pose, nullptr);
}

std::optional<Type2Decision> Type2Predicate::sign_det_J(const Pose& pose) const {
  std::vector<std::array<int, 3>> leg_signs;
  std::optional<Type2Decision> d = impl_->sign_det_A(pose, nullptr, &leg_signs);
  if (!d) return std::nullopt;
  for (std::size_t i = 0; i < leg_signs.size(); ++i) {
    for (const Joint j : impl_->actuated[i]) {
      if (j == Joint::theta1) continue;
      if (leg_signs[i][0] == 0 || leg_signs[i][1] == 0) return std::nullopt;  // sin Dth3 = 0
      if (j == Joint::theta2) d->sign = -d->sign;
    }
  }
  d->singular = d->sign == 0;
  return d;
}

Type2Decision is_type2_singular(const Mechanism& m, const Pose& pose) {
  return Type2Predicate::Impl::make(m, false)->is_type2_singular(pose, &m);
}

std::optional<Type2Decision> sign_det_A(const Mechanism& m, const Pose& pose) {
  return Type2Predicate::Impl::make(m, false)->sign_det_A(pose, &m);
}

}  // namespace pmloci::geometry::exact
