#pragma once
/// \file skew.hpp
/// The cross-product matrix [v]x (v x w = [v]x w). Internal to pmloci::dynamics.

#include <Eigen/Core>

namespace pmloci::dynamics::detail {

inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

}  // namespace pmloci::dynamics::detail
