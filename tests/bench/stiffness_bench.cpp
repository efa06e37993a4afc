// Benchmarks of the VJM stiffness of the five-bar manipulator (stiffness/five_bar_stiffness.hpp).
// Run: build/tests/bench/pmloci_stiffness_bench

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

// One 6 x 6 stiffness matrix of the 3-leg manipulator (IK + 3 VJM legs + eq. (13)).
void BM_StiffnessMatrix(benchmark::State& state) {
  const g::Pose pose = g::Pose::from_euler({0.02, -0.03, 0.3}, {0.1, 0.05, -0.1});
  s::Matrix6 K;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s::five_bar_stiffness(prototype(), model(), pose, K));
    benchmark::DoNotOptimize(K.data());
  }
}
BENCHMARK(BM_StiffnessMatrix);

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
