#include "dynamics/simulation.hpp"

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include "dynamics/inverse_dynamics.hpp"
#include "geometry/check.hpp"

namespace pmloci::dynamics {

PlatformState PlantState::platform(const Vector6& twist_rate) const {
  PlatformState st;
  st.pose.p = p;
  st.pose.Q = q.normalized().toRotationMatrix();
  st.velocity = twist.head<3>();
  st.angular_velocity = twist.tail<3>();
  st.acceleration = twist_rate.head<3>();
  st.angular_acceleration = twist_rate.tail<3>();
  return st;
}

bool forward_dynamics(const geometry::Mechanism& m, const InertialModel& model,
                      const PlantState& x, const Vector6& tau, Vector6& twist_rate) {
  const PlatformState st = x.platform();
  const TwistDynamics td = twist_dynamics(m, model, st.pose, x.twist);
  if (!td.reachable) return false;
  twist_rate = td.M.ldlt().solve(td.J.transpose() * (tau - td.tau0));
  return twist_rate.allFinite();
}

namespace {

using Vector13 = Eigen::Matrix<double, 13, 1>;

Vector13 pack(const PlantState& x) {
  Vector13 y;
  y << x.p, x.q.w(), x.q.x(), x.q.y(), x.q.z(), x.twist;
  return y;
}

PlantState unpack(const Vector13& y) {
  PlantState x;
  x.p = y.head<3>();
  x.q = Eigen::Quaterniond(y[3], y[4], y[5], y[6]);
  x.twist = y.tail<6>();
  return x;
}

bool derivative(const geometry::Mechanism& m, const InertialModel& model, const Vector13& y,
                const Vector6& tau, Vector13& dy) {
  PlantState x = unpack(y);
  x.q.normalize();
  Vector6 tdot;
  if (!forward_dynamics(m, model, x, tau, tdot)) return false;
  const Eigen::Vector3d w = x.twist.tail<3>();
  const Eigen::Quaterniond qd = Eigen::Quaterniond(0.0, w.x(), w.y(), w.z()) * Eigen::Quaterniond(y[3], y[4], y[5], y[6]);
  dy << x.twist.head<3>(), 0.5 * qd.w(), 0.5 * qd.x(), 0.5 * qd.y(), 0.5 * qd.z(), tdot;
  return true;
}

}  // namespace

bool rk4_step(const geometry::Mechanism& m, const InertialModel& model, PlantState& x,
              const Vector6& tau, double h) {
  const Vector13 y = pack(x);
  Vector13 k1, k2, k3, k4;
  if (!derivative(m, model, y, tau, k1) || !derivative(m, model, y + 0.5 * h * k1, tau, k2) ||
      !derivative(m, model, y + 0.5 * h * k2, tau, k3) ||
      !derivative(m, model, y + h * k3, tau, k4)) {
    return false;
  }
  x = unpack(y + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4));
  x.q.normalize();
  return true;
}

double plant_energy(const geometry::Mechanism& m, const InertialModel& model, const PlantState& x) {
  const MechanismMotion mo = compute_motion(m, x.platform());
  PMLOCI_CHECK_ARG(mo.reachable, "the plant state is not reachable");
  return kinetic_energy(model, mo) + potential_energy(model, mo);
}

DcclResult simulate_dccl(const geometry::Mechanism& m, const InertialModel& plant,
                         const BaseParameters& base, const FourierTrajectory& desired,
                         const Eigen::VectorXd& initial, const Eigen::VectorXd& gamma,
                         const DcclOptions& o, const std::function<void(double)>& progress) {
  const auto nb = static_cast<Eigen::Index>(base.base.size());
  PMLOCI_CHECK_ARG(initial.size() == nb && gamma.size() == nb,
                   "initial estimates and gamma need " << nb << " entries (the base parameters)");
  PMLOCI_CHECK_ARG(o.control_period > 0.0 && o.duration > 0.0 && o.record_every > 0,
                   "control period, duration and record interval must be > 0");
  DcclResult out;
  const PlatformState s0 = desired.state(0.0);
  PlantState x;
  x.p = s0.pose.p;
  x.q = Eigen::Quaterniond(s0.pose.Q);
  x.twist = s0.twist();
  Eigen::VectorXd estimate = initial;
  const long steps = std::lround(o.duration / o.control_period);
  const double period = desired.period();
  double sum_first = 0.0, sum_last = 0.0;
  long n_first = 0, n_last = 0;
  for (long k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * o.control_period;
    const MechanismMotion md = compute_motion(m, desired.state(t));
    const MechanismMotion mx = compute_motion(m, x.platform());
    if (!md.reachable || !mx.reachable) return out;
    const Eigen::MatrixXd yd = base.base_columns(regressor(m, md, base.layout, plant));
    const Vector6 e = mx.theta - md.theta;
    const Vector6 ev = (mx.theta_dot - md.theta_dot) + o.lambda_p * e;
    const Vector6 w = yd * estimate - o.sigma_v * ev - o.sigma_p * e - o.sigma_n * e.squaredNorm() * ev;
    const double ne = e.norm();
    out.max_abs_error = std::max(out.max_abs_error, e.cwiseAbs().maxCoeff());
    if (t < period) {
      sum_first += ne * ne;
      ++n_first;
    }
    if (t >= o.duration - period) {
      sum_last += ne * ne;
      ++n_last;
    }
    if (k % o.record_every == 0) out.samples.push_back({t, e, w, estimate});
    out.max_abs_estimate = std::max(out.max_abs_estimate, estimate.cwiseAbs().maxCoeff());
    if (k == steps) break;
    if (o.adapt) {
      estimate -= o.control_period * o.adaptation * gamma.cwiseProduct(yd.transpose() * ev);
    }
    if (!rk4_step(m, plant, x, w, o.control_period)) return out;
    if (progress && steps >= 100 && k % (steps / 100) == 0) progress(static_cast<double>(k) / static_cast<double>(steps));
  }
  out.rms_error_first_period = std::sqrt(sum_first / static_cast<double>(std::max(1L, n_first)));
  out.rms_error_last_period = std::sqrt(sum_last / static_cast<double>(std::max(1L, n_last)));
  out.completed = true;
  return out;
}

}  // namespace pmloci::dynamics
