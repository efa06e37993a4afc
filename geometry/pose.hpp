#pragma once
/// \file pose.hpp
/// Pose of the platform: position p of C in the fixed frame R [m] and rotation Q (R_p -> R).

#include <Eigen/Core>

#include "geometry/orientation.hpp"

namespace pmloci::geometry {

struct Pose {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Matrix3d Q = Eigen::Matrix3d::Identity();

  /// Pose from position [m] and standard Euler angles (1.1) [rad].
  static Pose from_euler(const Eigen::Vector3d& p, const EulerAngles& e) {
    return Pose{p, rotation_from_euler(e)};
  }
  /// Pose from the generalised coordinates q = [x, y, z, phi, theta, psi] of section 1.3
  /// ([m], standard Euler angles (1.1) [rad]).
  static Pose from_coordinates(const Eigen::Matrix<double, 6, 1>& q) {
    return from_euler(q.head<3>(), EulerAngles{q[3], q[4], q[5]});
  }
  /// q = [x, y, z, phi, theta, psi] (standard Euler angles (1.1)).
  Eigen::Matrix<double, 6, 1> coordinates() const {
    Eigen::Matrix<double, 6, 1> q;
    const EulerAngles e = euler_from_rotation(Q).angles;
    q << p, e.phi, e.theta, e.psi;
    return q;
  }
};

}  // namespace pmloci::geometry
