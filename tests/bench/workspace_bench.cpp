// Benchmarks of the constrained workspaces (items of loci/constrained_workspace.hpp,
// loci/coupled_workspace.hpp, loci/design_sweep.hpp). Run: build/tests/bench/pmloci_workspace_bench

#include <benchmark/benchmark.h>

#include <cmath>

#include "geometry/mechanism_io.hpp"
#include "geometry/orientation.hpp"
#include "loci/constrained_workspace.hpp"
#include "loci/coupled_workspace.hpp"
#include "loci/design_sweep.hpp"

namespace {

namespace g = pmloci::geometry;
namespace l = pmloci::loci;
constexpr double kDeg = M_PI / 180.0;

g::Mechanism load(const std::string& name) {
  return g::load_mechanism(PMLOCI_DATA_DIR "/mechanisms/" + name + ".json");
}

void BM_ConstraintsOnePose(benchmark::State& state) {
  const g::Mechanism m = load("optimum_1_constant_orientation_table_3_2");
  const g::Pose p = g::Pose::from_euler({0.01, 0.02, 0.19}, {28 * kDeg, 0, 0});
  const l::ConstraintSet set = l::ConstraintSet::constant_orientation();
  for (auto _ : state) benchmark::DoNotOptimize(l::satisfies_constraints(m, p, set));
}
BENCHMARK(BM_ConstraintsOnePose);

/// The same test with the orientation's work done once (l::ConstraintChecker), as in the ray
/// search.
void BM_ConstraintCheckerOnePose(benchmark::State& state) {
  const g::Mechanism m = load("optimum_1_constant_orientation_table_3_2");
  const g::Pose p = g::Pose::from_euler({0.01, 0.02, 0.19}, {28 * kDeg, 0, 0});
  const l::ConstraintChecker check(m, p.Q, l::ConstraintSet::constant_orientation());
  for (auto _ : state) benchmark::DoNotOptimize(check(p.p));
}
BENCHMARK(BM_ConstraintCheckerOnePose);

/// V1 of the first optimum at the thesis's 91 x 61 directions; march 20 mm, tolerance 0.5 mm.
void BM_V1(benchmark::State& state) {
  const g::Mechanism m = load("optimum_1_constant_orientation_table_3_2");
  const Eigen::Matrix3d Q = g::rotation_from_euler({28.0459 * kDeg, 0, 0});
  const l::ConstraintSet set = state.range(0) == 0 ? l::ConstraintSet::leg_length_only().set(l::ConstraintKind::z_floor, true)
                                                   : l::ConstraintSet::constant_orientation();
  double v = 0;
  long long evals = 0;
  for (auto _ : state) {
    const l::ConstantOrientationWorkspace w = l::constant_orientation_workspace(m, Q, set);
    v = w.volume;
    evals = w.evaluations;
  }
  state.counters["V1_m3"] = v;
  state.counters["evaluations"] = static_cast<double>(evals);
  state.SetLabel(state.range(0) == 0 ? "(3.3)+(3.8) closed form" : "thesis S6 constraints");
}
BENCHMARK(BM_V1)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

/// V2 of the second optimum at n_phi = 61, n_z = 150; with (1) and without (0) the det J sign.
void BM_V2(benchmark::State& state) {
  const g::Mechanism m = load("optimum_2_coupled_table_3_2");
  l::CoupledOptions o;
  o.det_j_sign = state.range(0) == 1;
  const double psi = l::phi_average(m.family->b, m.family->r, m.family->alpha1);
  double v = 0;
  for (auto _ : state) v = l::coupled_workspace(m, 0, 0, psi, o).volume;
  state.counters["V2_m_rad2"] = v;
}
BENCHMARK(BM_V2)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

/// The (alpha1, r) sweep of Fig. 3.3: 40 x 40 designs at the thesis's V1 resolution, alpha2 = 0,
/// on state.range(0) threads.
void BM_SweepV1_40x40(benchmark::State& state) {
  l::SweepSpec s;
  s.base = load("optimum_1_constant_orientation_table_3_2");
  for (int k = 0; k < 40; ++k) s.alpha1.push_back((2 + 2 * k) * kDeg);
  s.alpha2 = {0.0};
  for (int k = 0; k < 40; ++k) s.r.push_back(0.3 + 0.01 * k);
  l::ParallelOptions o;
  o.threads = static_cast<unsigned>(state.range(0));
  double best = 0;
  for (auto _ : state) {
    const l::SweepResult r = l::evaluate_sweep(s, 0, l::sweep_size(s), o);
    best = r.entries[static_cast<std::size_t>(l::best_entry(r))].volume;
  }
  state.counters["best_V1_m3"] = best;
}
BENCHMARK(BM_SweepV1_40x40)->Arg(1)->Arg(2)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

/// The README figure's sweep (357 designs, alpha1 = 5..85 deg, r = 1.5 b..3 b) on 2 threads,
/// with the certified search of empty centre grids (1) and with its budget cut to one box (0),
/// which is the grid-only search of S3: the cost of certifying "empty". Counters: designs found
/// by the search, proven empty, undecided.
void BM_SweepV1_Figure357(benchmark::State& state) {
  l::SweepSpec s;
  s.base = load("optimum_1_constant_orientation_table_3_2");
  const double b = s.base.family->b;
  for (int k = 0; k < 17; ++k) s.alpha1.push_back((5 + 5 * k) * kDeg);
  s.alpha2 = {0.0};
  for (int k = 0; k < 21; ++k) s.r.push_back(1.5 * b + 1.5 * b * k / 20);
  if (state.range(0) == 0) s.ray.search.max_boxes = 1;
  l::ParallelOptions o;
  o.threads = 2;
  int found = 0, empty = 0, undecided = 0;
  for (auto _ : state) {
    const l::SweepResult r = l::evaluate_sweep(s, 0, l::sweep_size(s), o);
    found = empty = undecided = 0;
    for (const l::SweepEntry& e : r.entries) {
      found += e.emptiness == l::EmptinessStatus::not_empty && e.search_boxes > 0;
      empty += e.emptiness == l::EmptinessStatus::proven_empty;
      undecided += e.emptiness == l::EmptinessStatus::undecided;
    }
  }
  state.counters["found_by_search"] = found;
  state.counters["proven_empty"] = empty;
  state.counters["undecided"] = undecided;
}
BENCHMARK(BM_SweepV1_Figure357)->Arg(0)->Arg(1)->Iterations(3)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
