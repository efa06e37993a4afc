// Dynamics benchmarks: inverse dynamics + Y at one state (target 5 us), next to the independent
// Lagrange oracle; forward dynamics; one second of DCCL at 1 kHz (target 50 ms), one core.
#include <benchmark/benchmark.h>

#include "dynamics/base_parameters.hpp"
#include "dynamics/inertial_model_io.hpp"
#include "dynamics/inverse_dynamics.hpp"
#include "dynamics/lagrange_dynamics.hpp"
#include "dynamics/regressor.hpp"
#include "dynamics/simulation.hpp"
#include "geometry/mechanism_io.hpp"

namespace {

using namespace pmloci;

struct Setup {
  geometry::Mechanism m;
  dynamics::InertialModel model;
  std::vector<dynamics::PlatformState> states;
  Setup() {
    const std::string path = std::string(PMLOCI_DATA_DIR) + "/mechanisms/prototype_dynamics.json";
    m = geometry::load_mechanism(path);
    model = *dynamics::load_inertial_model(path, m);
    model.gravity = Eigen::Vector3d(0, 0, -9.81);
    states = dynamics::sample_states(m, 1, 64);
  }
};
const Setup& setup() {
  static const Setup s;
  return s;
}

void BM_InverseDynamicsAndRegressor(benchmark::State& bs) {
  const Setup& s = setup();
  const dynamics::ParameterLayout layout;
  std::size_t i = 0;
  for (auto _ : bs) {
    const dynamics::MechanismMotion mo = dynamics::compute_motion(s.m, s.states[i++ % s.states.size()]);
    const dynamics::InverseDynamics id = dynamics::inverse_dynamics(s.m, s.model, mo);
    const dynamics::Regressor y = dynamics::regressor(s.m, mo, layout, s.model);
    benchmark::DoNotOptimize(id.tau);
    benchmark::DoNotOptimize(y.data());
  }
}
BENCHMARK(BM_InverseDynamicsAndRegressor);

void BM_InverseDynamicsVirtualWork(benchmark::State& bs) {
  const Setup& s = setup();
  std::size_t i = 0;
  for (auto _ : bs) {
    benchmark::DoNotOptimize(
        dynamics::inverse_dynamics(s.m, s.model, s.states[i++ % s.states.size()]).tau);
  }
}
BENCHMARK(BM_InverseDynamicsVirtualWork);

void BM_InverseDynamicsLagrange(benchmark::State& bs) {
  const Setup& s = setup();
  std::size_t i = 0;
  for (auto _ : bs) {
    benchmark::DoNotOptimize(
        dynamics::lagrange_inverse_dynamics(s.m, s.model, s.states[i++ % s.states.size()]));
  }
}
BENCHMARK(BM_InverseDynamicsLagrange);

void BM_ForwardDynamics(benchmark::State& bs) {
  const Setup& s = setup();
  std::size_t i = 0;
  for (auto _ : bs) {
    const dynamics::PlatformState& st = s.states[i++ % s.states.size()];
    dynamics::PlantState x;
    x.p = st.pose.p;
    x.q = Eigen::Quaterniond(st.pose.Q);
    x.twist = st.twist();
    dynamics::Vector6 tdot;
    benchmark::DoNotOptimize(dynamics::forward_dynamics(s.m, s.model, x, dynamics::Vector6::Ones(), tdot));
  }
}
BENCHMARK(BM_ForwardDynamics);

void BM_DcclOneSecondAt1kHz(benchmark::State& bs) {
  const Setup& s = setup();
  const dynamics::ParameterLayout layout;
  const dynamics::BaseParameters base =
      dynamics::base_parameters(s.m, s.model, layout, dynamics::sample_states(s.m, 3, 60));
  dynamics::FourierTrajectory tr;
  tr.q0 << 0.0, 0.0, 0.35, 0.3, 0.0, 0.0;
  tr.base_frequency = M_PI;
  tr.a.resize(6, 2);
  tr.b.resize(6, 2);
  tr.a << 0.06, 0.02, 0.04, -0.03, 0.05, 0.02, 0.3, 0.1, 0.2, -0.1, 0.25, 0.1;
  tr.b << -0.03, 0.04, 0.05, 0.02, -0.04, 0.03, 0.1, 0.2, -0.2, 0.1, 0.1, -0.15;
  // Start from the true base parameters with the adaptation running (zero gain: the same work
  // per step as any gain, without depending on its tuning).
  const Eigen::VectorXd start = base.base_vector(dynamics::parameter_vector(s.model, layout));
  const Eigen::VectorXd gamma = Eigen::VectorXd::Ones(start.size());
  dynamics::DcclOptions o;
  o.duration = 1.0;
  o.adaptation = 0.0;
  for (auto _ : bs) {
    const dynamics::DcclResult r = dynamics::simulate_dccl(s.m, s.model, base, tr, start, gamma, o);
    if (!r.completed) bs.SkipWithError("the simulation left the workspace");
    benchmark::DoNotOptimize(r.rms_error_last_period);
  }
}
BENCHMARK(BM_DcclOneSecondAt1kHz)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
