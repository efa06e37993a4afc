#include "dynamics/dynamics_summary.hpp"

#include <cmath>

#include "dynamics/identification.hpp"
#include "dynamics/excitation.hpp"
#include "dynamics/inverse_dynamics.hpp"
#include "geometry/check.hpp"

namespace pmloci::dynamics {

DynamicsSummary summarise_dynamics(const geometry::Mechanism& m, const InertialModel& model) {
  PMLOCI_CHECK_ARG(m.actuated_count() == 6, "the dynamics needs 6 actuated joints");
  double reach = 0.0;
  for (const auto& leg : m.legs) reach = std::max(reach, leg.max_length());
  DynamicsSummary s;
  s.gravity = !model.gravity.isZero(0.0);
  FourierTrajectory& tr = s.trajectory;
  tr.base_frequency = M_PI;
  tr.a.resize(6, 2);
  tr.b.resize(6, 2);
  const double amp[6] = {0.05 * reach, 0.05 * reach, 0.05 * reach, 0.08, 0.08, 0.08};
  for (int k = 0; k < 6; ++k) {
    tr.a(k, 0) = amp[k] * M_PI * std::cos(1.1 * k);
    tr.b(k, 0) = amp[k] * M_PI * std::sin(1.7 * k);
    tr.a(k, 1) = 0.5 * amp[k] * 2 * M_PI * std::sin(0.9 * k + 0.4);
    tr.b(k, 1) = 0.5 * amp[k] * 2 * M_PI * std::cos(0.6 * k + 0.2);
  }
  // Centre: on the vertical through the mean base point, phi = 0.3 rad (away from the singular
  // parallel platform at phi = 0), the lowest height whose whole period stays reachable.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& leg : m.legs) mean += leg.base / static_cast<double>(m.legs.size());
  bool found = false;
  for (int h = 1; h <= 40 && !found; ++h) {
    tr.q0 << mean.x(), mean.y(), mean.z() + reach * h / 40.0, 0.3, 0.0, 0.0;
    found = true;
    for (int k = 0; k < 100 && found; ++k) {
      const MechanismMotion mo = compute_motion(m, tr.state(0.02 * k));
      found = mo.reachable;
      for (const LegMotion& lm : mo.legs) found = found && lm.ik.sin_delta > 0.15;
    }
  }
  PMLOCI_CHECK_ARG(found, "no reachable centre for the test trajectory on the vertical through the base centre");
  s.base = base_parameters(m, model, ParameterLayout{static_cast<int>(m.legs.size()), true},
                           sample_states(m, 1, 80));
  s.standard_parameters = s.base.layout.size();
  s.rules = s.base.rules();
  for (int k = 0; k < 100; ++k) {
    const double t = 0.02 * k;
    s.time.push_back(t);
    s.torque.push_back(inverse_dynamics(m, model, tr.state(t)).tau);
    s.max_abs_torque = std::max(s.max_abs_torque, s.torque.back().cwiseAbs().maxCoeff());
  }
  s.condition = scaled_condition(stacked_base_regressor(m, model, s.base, tr, 100, {}));
  return s;
}

}  // namespace pmloci::dynamics
