#pragma once
/// \file plucker_line.hpp
/// Plücker coordinates of a line (thesis, section 4.2.3, eq. (4.11)): L = [d; m] with direction d
/// and moment m = a x d about the reference origin, for a point a on the line.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace pmloci::geometry {

template <class S>
struct PluckerLineT {
  Eigen::Matrix<S, 3, 1> direction;
  Eigen::Matrix<S, 3, 1> moment;

  /// Line through point a with direction d (eq. (4.11) with p_12 = d).
  static PluckerLineT through(const Eigen::Matrix<S, 3, 1>& a, const Eigen::Matrix<S, 3, 1>& d) {
    return PluckerLineT{d, a.cross(d)};
  }
  /// [d; m] as a 6-vector (a row of A in eqs. (4.5), (4.30)).
  Eigen::Matrix<S, 6, 1> coordinates() const {
    Eigen::Matrix<S, 6, 1> v;
    v << direction, moment;
    return v;
  }
  /// Klein quadric d . m (zero for every real line).
  S klein() const { return direction.dot(moment); }
  /// Reciprocal product d1 . m2 + d2 . m1 (zero iff the lines meet or are parallel).
  S reciprocal(const PluckerLineT& other) const {
    return direction.dot(other.moment) + other.direction.dot(moment);
  }
  /// The same line with moments about the point c instead of the origin: m' = m - c x d.
  PluckerLineT about(const Eigen::Matrix<S, 3, 1>& c) const {
    return PluckerLineT{direction, moment - c.cross(direction)};
  }
};

using PluckerLine = PluckerLineT<double>;

}  // namespace pmloci::geometry
