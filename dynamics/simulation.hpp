#pragma once
/// \file simulation.hpp
/// Forward dynamics of the plant and the adaptive controller with desired compensation (DCCL)
/// of Sadegh and Horowitz (thesis, section 5.3.1, Fig. 5.2, eqs. (5.42)-(5.49)) in closed loop.
///
/// Plant: twist space, J^T (tau - tau0(x, t)) = M_t(x) t_dot (inverse_dynamics.hpp), state
/// (p, unit quaternion of Q, t), integrated by the classical 4th-order Runge-Kutta method with
/// the quaternion renormalised after each step (q_dot = 1/2 (0, omega) q, omega in the fixed
/// frame). Controller: sampled at the control period with zero-order hold on the torques;
/// e = theta - theta_d (5.42), e_v = e_dot + lambda_p e ((5.43)-(5.45) integrated with
/// theta_v(0) = theta_d_dot(0) - lambda_p e(0)),
/// w = Y_d theta_hat - K_v e_v - K_p e - sigma_n |e|^2 e_v (5.46)-(5.48), and the adaptation
/// law theta_hat_dot = -Gamma Y_d^T e_v (5.49) integrated by explicit Euler at the control
/// period; Y_d = the base columns of the regressor at the desired state (base_parameters.hpp).
/// Signs: the thesis's w is the torque applied to the joints, tau = w.

#include <functional>
#include <vector>

#include <Eigen/Core>

#include "dynamics/base_parameters.hpp"
#include "dynamics/inertial_model.hpp"
#include "dynamics/trajectory.hpp"
#include "geometry/mechanism.hpp"

namespace pmloci::dynamics {

/// State of the plant.
struct PlantState {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  Vector6 twist = Vector6::Zero();
  PlatformState platform(const Vector6& twist_rate = Vector6::Zero()) const;
};

/// Twist rate of the plant under torques tau. @return false when a leg cannot reach.
bool forward_dynamics(const geometry::Mechanism& m, const InertialModel& model,
                      const PlantState& x, const Vector6& tau, Vector6& twist_rate);

/// One RK4 step of length h [s] under constant torques tau. @return false when unreachable.
bool rk4_step(const geometry::Mechanism& m, const InertialModel& model, PlantState& x,
              const Vector6& tau, double h);

/// Total energy T + V of the plant [J].
double plant_energy(const geometry::Mechanism& m, const InertialModel& model, const PlantState& x);

/// Options of the DCCL controller (5.46)-(5.49); the defaults are pmloci's choices.
struct DcclOptions {
  double sigma_p = 200.0;     ///< K_p = sigma_p 1 [N m/rad]
  double sigma_v = 20.0;      ///< K_v = sigma_v 1 [N m s/rad]
  double sigma_n = 100.0;     ///< f = sigma_n |e|^2 e_v [N m s/rad^3]
  double lambda_p = 20.0;     ///< lambda_p [1/s]
  double adaptation = 1.0;    ///< Gamma = adaptation * diag(gamma_scale) (dimensionless scale)
  bool adapt = true;          ///< false: fixed estimates (non-adaptive or perfect model)
  double control_period = 1e-3;  ///< [s] (1 kHz)
  double duration = 10.0;        ///< [s]
  int record_every = 10;         ///< record one sample every this many control periods
};

/// One recorded sample.
struct DcclSample {
  double t = 0.0;             ///< [s]
  Vector6 error = Vector6::Zero();  ///< e = theta - theta_d [rad]
  Vector6 torque = Vector6::Zero(); ///< w [N m]
  Eigen::VectorXd estimate;         ///< theta_hat (base parameters, units of layout names)
};

struct DcclResult {
  bool completed = false;  ///< false if the plant left the workspace
  std::vector<DcclSample> samples;
  /// RMS of |e| [rad] over the first and the last period of the trajectory.
  double rms_error_first_period = 0.0, rms_error_last_period = 0.0;
  double max_abs_error = 0.0;        ///< [rad]
  double max_abs_estimate = 0.0;     ///< max |theta_hat_k| over time
};

/// Closed-loop simulation: the plant `plant` tracks `desired` under DCCL with the base
/// parameters `base` and initial estimates `initial` (base vector). `gamma` (size of the base
/// vector) is the diagonal of Gamma before `adaptation`. `progress(fraction)` is called every
/// 1 % (may be empty).
DcclResult simulate_dccl(const geometry::Mechanism& m, const InertialModel& plant,
                         const BaseParameters& base, const FourierTrajectory& desired,
                         const Eigen::VectorXd& initial, const Eigen::VectorXd& gamma,
                         const DcclOptions& options,
                         const std::function<void(double)>& progress = {});

}  // namespace pmloci::dynamics
