#pragma once
/// \file trajectory.hpp
/// Platform trajectories for the dynamics: finite Fourier series in the generalised coordinates
/// q = (x, y, z, phi, theta, psi) of section 1.3 (standard Euler angles (1.1)), the exciting
/// trajectories of identification (section 5.3.2; Swevers' form), with exact derivatives; and
/// tabulated trajectories read from CSV.
///   q_k(t) = q0_k + sum_{l=1..L} [a_kl / (l w_f) sin(l w_f t) - b_kl / (l w_f) cos(l w_f t)].
/// Angular velocity and acceleration from the Euler rates by (5.25)-(5.26):
/// omega = R t, omega_dot = R t_dot + R_dot t.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "dynamics/motion.hpp"

namespace pmloci::dynamics {

struct FourierTrajectory {
  Vector6 q0 = Vector6::Zero();  ///< centre [m, rad]
  double base_frequency = 2 * 3.141592653589793 / 10;  ///< w_f [rad/s] (period 10 s)
  Eigen::Matrix<double, 6, Eigen::Dynamic> a, b;     ///< 6 x L coefficients [m/s, rad/s]

  int harmonics() const { return static_cast<int>(a.cols()); }
  double period() const { return 2 * 3.141592653589793 / base_frequency; }
  /// q, q_dot, q_ddot at time t [s].
  void coordinates(double t, Vector6& q, Vector6& qd, Vector6& qdd) const;
  /// The platform state at time t [s].
  PlatformState state(double t) const;
  /// Packs (a, b) into one vector [a(:); b(:)] (column-major), and back.
  Eigen::VectorXd coefficients() const;
  void set_coefficients(const Eigen::VectorXd& c);
};

/// Reads a Fourier trajectory from JSON text (SI): {"q0": [x, y, z, phi, theta, psi] (m, rad),
/// "base_frequency": w_f (rad/s, > 0), "a": 6 arrays of L numbers, "b": 6 arrays of L numbers
/// (m/s or rad/s)}. @throws geometry::MechanismFileError naming `origin`, the JSON path and the
/// expected form.
FourierTrajectory parse_fourier_trajectory(const std::string& text, const std::string& origin);
/// Same from a file. @throws geometry::MechanismFileError.
FourierTrajectory load_fourier_trajectory(const std::string& path);

/// One sample of a tabulated trajectory.
struct TrajectorySample {
  double t = 0.0;  ///< [s]
  PlatformState state;
};
/// Columns of a trajectory CSV file, in this order (SI: s, m, rad and their rates).
inline constexpr const char* kTrajectoryCsvHeader =
    "t,x,y,z,phi,theta,psi,xd,yd,zd,phid,thetad,psid,xdd,ydd,zdd,phidd,thetadd,psidd";
/// Reads a trajectory CSV: the header kTrajectoryCsvHeader, then one sample per line (times
/// strictly increasing); '#' lines are comments. @throws geometry::MechanismFileError naming the
/// file and "line N" / the column.
std::vector<TrajectorySample> load_trajectory_csv(const std::string& path);

/// Platform state from the generalised coordinates and their derivatives (eq. (5.25)-(5.26)).
PlatformState state_from_coordinates(const Vector6& q, const Vector6& qd, const Vector6& qdd);

}  // namespace pmloci::dynamics
