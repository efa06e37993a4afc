#include "dynamics/base_parameters.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include <Eigen/QR>
#include <Eigen/SVD>

#include "geometry/check.hpp"

namespace pmloci::dynamics {

Eigen::VectorXd BaseParameters::base_vector(const Eigen::VectorXd& pi) const {
  Eigen::VectorXd out(static_cast<Eigen::Index>(base.size()));
  Eigen::VectorXd pd(static_cast<Eigen::Index>(dependent.size()));
  for (std::size_t k = 0; k < base.size(); ++k) out[static_cast<Eigen::Index>(k)] = pi[base[k]];
  for (std::size_t k = 0; k < dependent.size(); ++k) {
    pd[static_cast<Eigen::Index>(k)] = pi[dependent[k]];
  }
  if (!dependent.empty()) out += K * pd;
  return out;
}

Eigen::MatrixXd BaseParameters::base_columns(const Eigen::MatrixXd& y) const {
  Eigen::MatrixXd out(y.rows(), static_cast<Eigen::Index>(base.size()));
  for (std::size_t k = 0; k < base.size(); ++k) out.col(static_cast<Eigen::Index>(k)) = y.col(base[k]);
  return out;
}

std::vector<std::string> BaseParameters::rules() const {
  const std::vector<std::string> names = layout.names();
  std::vector<std::string> out;
  for (std::size_t b = 0; b < base.size(); ++b) {
    std::ostringstream s;
    s.precision(6);
    s << names[static_cast<std::size_t>(base[b])];
    bool any = false;
    for (std::size_t d = 0; d < dependent.size(); ++d) {
      const double k = K(static_cast<Eigen::Index>(b), static_cast<Eigen::Index>(d));
      if (std::abs(k) < 1e-9) continue;
      s << (k < 0 ? " - " : " + ") << std::abs(k) << " " << names[static_cast<std::size_t>(dependent[d])];
      any = true;
    }
    if (any) out.push_back(s.str());
  }
  return out;
}

BaseParameters base_parameters(const geometry::Mechanism& m, const InertialModel& known,
                               const ParameterLayout& layout,
                               const std::vector<PlatformState>& states, double tolerance) {
  PMLOCI_CHECK_ARG(!states.empty(), "no states");
  const int n = layout.size();
  Eigen::MatrixXd w(6 * static_cast<Eigen::Index>(states.size()), n);
  for (std::size_t s = 0; s < states.size(); ++s) {
    const MechanismMotion mo = compute_motion(m, states[s]);
    PMLOCI_CHECK_ARG(mo.reachable, "state " << s << " is not reachable");
    w.middleRows<6>(6 * static_cast<Eigen::Index>(s)) = regressor(m, mo, layout, known);
  }
  BaseParameters out;
  out.layout = layout;
  const Eigen::VectorXd norms = w.colwise().norm();
  const double scale = norms.maxCoeff();
  Eigen::MatrixXd q(w.rows(), 0);  // orthonormal basis of the kept (scaled) columns
  std::vector<int> kept;
  double min_kept = 1.0, max_dropped = 0.0;
  for (int j = 0; j < n; ++j) {
    if (norms[j] <= 1e-12 * scale) {
      out.unobservable.push_back(j);
      continue;
    }
    Eigen::VectorXd v = w.col(j) / norms[j];
    for (int pass = 0; pass < 2; ++pass) v -= q * (q.transpose() * v);  // re-orthogonalised
    const double r = v.norm();
    if (r > tolerance) {
      q.conservativeResize(Eigen::NoChange, q.cols() + 1);
      q.col(q.cols() - 1) = v / r;
      kept.push_back(j);
      min_kept = std::min(min_kept, r);
    } else {
      out.dependent.push_back(j);
      max_dropped = std::max(max_dropped, r);
    }
  }
  for (int j : out.unobservable) out.dependent.push_back(j);
  std::sort(out.dependent.begin(), out.dependent.end());
  out.base = kept;
  out.rank = static_cast<int>(kept.size());
  out.kept_singular_value = min_kept;
  out.dropped_singular_value = max_dropped;
  const Eigen::MatrixXd yb = out.base_columns(w);
  Eigen::MatrixXd yd(w.rows(), static_cast<Eigen::Index>(out.dependent.size()));
  for (std::size_t k = 0; k < out.dependent.size(); ++k) {
    yd.col(static_cast<Eigen::Index>(k)) = w.col(out.dependent[k]);
  }
  out.K = yb.colPivHouseholderQr().solve(yd);
  return out;
}

std::vector<PlatformState> sample_states(const geometry::Mechanism& m, unsigned seed, int count,
                                         double max_tilt) {
  std::mt19937 rng(seed);
  double reach = 0.0;
  for (const auto& leg : m.legs) reach = std::max(reach, leg.max_length());
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<PlatformState> out;
  for (long attempt = 0; attempt < 100000L * count && static_cast<int>(out.size()) < count;
       ++attempt) {
    const Eigen::Vector3d p(0.6 * reach * u(rng), 0.6 * reach * u(rng), reach * 0.5 * (1 + u(rng)));
    const geometry::EulerAngles e{max_tilt * u(rng), max_tilt * u(rng), max_tilt * u(rng)};
    PlatformState st;
    st.pose = geometry::Pose::from_euler(p, e);
    bool ok = true;
    for (const geometry::Leg& leg : m.legs) {
      const geometry::LegKinematics k = geometry::solve_leg_ik(leg, st.pose);
      ok = ok && k.status == geometry::LegStatus::ok && k.rho >= 0.05 * reach && k.sin_delta >= 0.15;
    }
    if (!ok) continue;
    st.velocity = 0.5 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    st.angular_velocity = Eigen::Vector3d(u(rng), u(rng), u(rng));
    st.acceleration = 3.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    st.angular_acceleration = 6.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    out.push_back(st);
  }
  return out;
}

}  // namespace pmloci::dynamics
