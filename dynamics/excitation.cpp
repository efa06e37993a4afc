#include "dynamics/excitation.hpp"

#include <cmath>
#include <random>

#include "dynamics/identification.hpp"
#include "geometry/check.hpp"

namespace pmloci::dynamics {

Eigen::MatrixXd stacked_base_regressor(const geometry::Mechanism& m, const InertialModel& known,
                                       const BaseParameters& base, const FourierTrajectory& tr,
                                       int samples,
                                       const std::function<bool(const PlatformState&)>& feasible) {
  Eigen::MatrixXd w(6 * samples, static_cast<Eigen::Index>(base.base.size()));
  for (int k = 0; k < samples; ++k) {
    const PlatformState st = tr.state(tr.period() * k / samples);
    const MechanismMotion mo = compute_motion(m, st);
    if (!mo.reachable || (feasible && !feasible(st))) return Eigen::MatrixXd();
    w.middleRows<6>(6 * k) = base.base_columns(regressor(m, mo, base.layout, known));
  }
  return w;
}

ExcitationResult optimise_excitation(const geometry::Mechanism& m, const InertialModel& known,
                                     const BaseParameters& base, const FourierTrajectory& start,
                                     const std::function<bool(const PlatformState&)>& feasible,
                                     const ExcitationOptions& o) {
  auto cost = [&](const FourierTrajectory& tr) {
    const Eigen::MatrixXd w = stacked_base_regressor(m, known, base, tr, o.samples, feasible);
    return w.rows() == 0 ? INFINITY : scaled_condition(w);
  };
  ExcitationResult out;
  out.trajectory = start;
  out.initial_condition = out.condition = cost(start);
  PMLOCI_CHECK_ARG(std::isfinite(out.initial_condition),
                   "the starting trajectory leaves the feasible set or does not excite every base parameter");
  std::mt19937 rng(o.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::VectorXd c = start.coefficients();
  const double scale = std::max(c.cwiseAbs().maxCoeff(), 1e-3);
  double step = o.initial_step;
  for (int it = 0; it < o.iterations; ++it) {
    Eigen::VectorXd trial = c;
    for (Eigen::Index k = 0; k < trial.size(); ++k) trial[k] += step * scale * normal(rng);
    FourierTrajectory tr = out.trajectory;
    tr.set_coefficients(trial);
    const double j = cost(tr);
    if (j < out.condition) {
      out.condition = j;
      out.trajectory = tr;
      c = trial;
      ++out.accepted;
      step *= 1.2;
    } else {
      step = std::max(step * 0.97, 1e-3);
    }
  }
  return out;
}

}  // namespace pmloci::dynamics
