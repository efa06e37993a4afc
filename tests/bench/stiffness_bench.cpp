// Benchmarks of the VJM stiffness of the five-bar manipulator (stiffness/five_bar_stiffness.hpp).
// Run: build/tests/bench/pmloci_stiffness_bench --benchmark_repetitions=5

#include <benchmark/benchmark.h>

#include "geometry/mechanism_io.hpp"
#include "geometry/orientation.hpp"
#include "stiffness/chain_io.hpp"
#include "stiffness/five_bar_stiffness.hpp"

namespace {

namespace g = pmloci::geometry;
namespace s = pmloci::stiffness;

const g::Mechanism& prototype() {
  static const g::Mechanism m = g::load_mechanism(PMLOCI_DATA_DIR "/mechanisms/prototype_table_3_1.json");
  return m;
}
const s::FiveBarStiffnessModel& model() {
  static const s::FiveBarStiffnessModel m =
      s::load_five_bar_model(PMLOCI_DATA_DIR "/stiffness/five_bar_prototype.json");
  return m;
}
const g::Pose& bench_pose() {
  static const g::Pose pose = g::Pose::from_euler({0.02, -0.03, 0.3}, {0.1, 0.05, -0.1});
  return pose;
}

// One 6 x 6 stiffness matrix of the 3-leg manipulator (IK + 3 VJM legs + eq. (13)) by the
// general chains: five_bar_leg_chain() + leg_stiffness(const Chain&) per leg (reference path).
void BM_StiffnessMatrixChains(benchmark::State& state) {
  s::Matrix6 K;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s::five_bar_stiffness_by_chains(prototype(), model(), bench_pose(), K));
    benchmark::DoNotOptimize(K.data());
  }
}
BENCHMARK(BM_StiffnessMatrixChains);

// The same by five_bar_stiffness() (leg models built per call on the stack).
void BM_StiffnessMatrix(benchmark::State& state) {
  s::Matrix6 K;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s::five_bar_stiffness(prototype(), model(), bench_pose(), K));
    benchmark::DoNotOptimize(K.data());
  }
}
BENCHMARK(BM_StiffnessMatrix);

// The same by a FiveBarStiffness object built once (the hot path of the maps).
void BM_StiffnessMatrixPrecomputed(benchmark::State& state) {
  const s::FiveBarStiffness evaluator(prototype(), model());
  s::Matrix6 K;
  for (auto _ : state) {
    benchmark::DoNotOptimize(evaluator.stiffness(bench_pose(), K));
    benchmark::DoNotOptimize(K.data());
  }
}
BENCHMARK(BM_StiffnessMatrixPrecomputed);

// The scalar summaries of one stiffness matrix (done at every node of a map).
void BM_Summarize(benchmark::State& state) {
  s::Matrix6 K;
  s::five_bar_stiffness(prototype(), model(), bench_pose(), K);
  for (auto _ : state) {
    const s::StiffnessSummary sum =
        s::summarize(K, prototype().characteristic_length, Eigen::Vector3d::UnitZ());
    benchmark::DoNotOptimize(sum.lambda_min);
  }
}
BENCHMARK(BM_Summarize);

// A 200 x 200 stiffness map (z = 300 mm, half width 300 mm) on 2 threads.
void BM_StiffnessMap200(benchmark::State& state) {
  const Eigen::Matrix3d Q = g::rotation_from_euler({0.1, 0.05, -0.1});
  for (auto _ : state) {
    const s::StiffnessMap map =
        s::stiffness_map(prototype(), model(), Q, 0.3, {0.0, 0.0}, 0.3, 200,
                         prototype().characteristic_length, Eigen::Vector3d::UnitZ(), 2);
    benchmark::DoNotOptimize(map.median_lambda_min);
  }
}
BENCHMARK(BM_StiffnessMap200)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
