// Speed of the Type II sections (thesis, section 4.3.5: n_x = 160, n_y = 200, n_z = 100 took
// about 1 min 50 s in MATLAB on a Pentium II 450 MHz, display included) and of the flood fill.
// Single-threaded code: every benchmark runs on one core.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "geometry/mechanism_io.hpp"
#include "geometry/orientation.hpp"
#include "loci/shell_workspace.hpp"
#include "loci/singularity_free_region.hpp"
#include "loci/type2_locus.hpp"
#include "loci/type2_sections.hpp"

namespace {

using namespace pmloci;
constexpr double kDeg = M_PI / 180.0;

struct Setup {
  geometry::Mechanism m;
  Eigen::Matrix3d Q;
  std::vector<loci::LegShell> shells;
  loci::Box3 box;
};

const Setup& setup() {
  static const Setup s = [] {
    Setup t;
    t.m = geometry::load_mechanism(std::string(PMLOCI_DATA_DIR) + "/mechanisms/figure_b207_r300.json");
    t.Q = geometry::rotation_from_euler({10 * kDeg, 10 * kDeg, 10 * kDeg});  // Fig. 4.8 (a)
    t.shells = loci::leg_shells(t.m, t.Q);
    t.box = loci::shell_bounding_box(t.shells, 0.0);
    return t;
  }();
  return s;
}

// The thesis's grid, case 2, whole algorithm from the orientation: 46 coefficients (S2), the
// per-plane matrix C (S5), 36000 quartics (S6, S7), the workspace test of every root.
void BM_Sections160x200x100(benchmark::State& state) {
  const Setup& s = setup();
  const loci::Type2Locus locus = loci::Type2Locus::family(s.m, loci::ActuationCase::case2);
  loci::SectionGrid grid;
  grid.box = s.box;
  grid.nx = 160;
  grid.ny = 200;
  grid.nz = 100;
  const loci::Membership inside = state.range(0) ? loci::shell_membership(s.shells) : loci::Membership{};
  std::size_t points = 0;
  long roots = 0;
  for (auto _ : state) {
    const loci::Type2Sections sec = loci::type2_sections(locus, s.Q, grid, inside);
    points = sec.points.size();
    roots = sec.roots_in_box;
    benchmark::DoNotOptimize(points);
  }
  state.counters["points"] = static_cast<double>(points);
  state.counters["roots_in_box"] = static_cast<double>(roots);
  state.counters["lines/s"] = benchmark::Counter(36000.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Sections160x200x100)->Arg(0)->Arg(1)->ArgName("workspace")->Unit(benchmark::kMillisecond);

// Fig. 4.8 (b): (10, 30, 30) deg on the thesis's 200 x 160 x 100 grid, in the workspace.
void BM_SectionsFig48b_200x160x100(benchmark::State& state) {
  const Setup& s = setup();
  const Eigen::Matrix3d Q = geometry::rotation_from_euler({10 * kDeg, 30 * kDeg, 30 * kDeg});
  const auto shells = loci::leg_shells(s.m, Q);
  const loci::Type2Locus locus = loci::Type2Locus::family(s.m, loci::ActuationCase::case2);
  loci::SectionGrid grid;
  grid.box = loci::shell_bounding_box(shells, 0.0);
  grid.nx = 200;
  grid.ny = 160;
  grid.nz = 100;
  const loci::Membership inside = loci::shell_membership(shells);
  std::size_t points = 0;
  for (auto _ : state) {
    points = loci::type2_sections(locus, Q, grid, inside).points.size();
    benchmark::DoNotOptimize(points);
  }
  state.counters["points"] = static_cast<double>(points);
}
BENCHMARK(BM_SectionsFig48b_200x160x100)->Unit(benchmark::kMillisecond);

// Case 1 on the same grid (quadratics: the conic, independent of z).
void BM_SectionsCase1_160x200x100(benchmark::State& state) {
  const Setup& s = setup();
  const loci::Type2Locus locus = loci::Type2Locus::family(s.m, loci::ActuationCase::case1);
  loci::SectionGrid grid;
  grid.box = s.box;
  const loci::Membership inside = loci::shell_membership(s.shells);
  for (auto _ : state) {
    benchmark::DoNotOptimize(loci::type2_sections(locus, s.Q, grid, inside).points.size());
  }
}
BENCHMARK(BM_SectionsCase1_160x200x100)->Unit(benchmark::kMillisecond);

// One quartic with four real roots in the interval.
void BM_RealRootsQuartic(benchmark::State& state) {
  const double a[5] = {0.0024, -0.05, -0.35, 0.5, 1.0};  // roots near -0.9, -0.1, 0.06, 0.45
  double roots[loci::kMaxRootDegree];
  for (auto _ : state) {
    benchmark::DoNotOptimize(loci::real_roots_in_interval(a, 4, -1.0, 1.0, roots));
  }
}
BENCHMARK(BM_RealRootsQuartic);

// Flood fill of the singularity-free region around a workspace point, n^3 voxels, case 2;
// the edges' roots along x, y and z included.
void BM_FloodFill(benchmark::State& state) {
  const Setup& s = setup();
  const loci::DenseLocus d = loci::make_dense_locus(
      loci::Type2Locus::family(s.m, loci::ActuationCase::case2).at_orientation(s.Q), s.box);
  loci::VoxelGrid g;
  g.box = s.box;
  const int n = static_cast<int>(state.range(0));
  g.n = {n, n, n};
  // Seed: the first workspace point up the middle column from 30 % of the box height.
  Eigen::Vector3d seed = 0.5 * (s.box.lo + s.box.hi);
  for (int t = 0; t <= 200; ++t) {
    seed.z() = s.box.lo.z() + (s.box.hi.z() - s.box.lo.z()) * (0.3 + 0.4 * t / 200.0);
    if (loci::in_shells(s.shells, seed)) break;
  }
  const loci::Membership inside = loci::shell_membership(s.shells);
  double volume = 0.0;
  for (auto _ : state) {
    const loci::SingularityFreeRegion r = loci::singularity_free_region(d, seed, g, inside);
    volume = r.seed_valid ? r.volume : std::nan("");
    benchmark::DoNotOptimize(volume);
  }
  state.counters["volume_dm3"] = volume * 1e3;
  state.counters["voxels"] = static_cast<double>(n) * n * n;
}
BENCHMARK(BM_FloodFill)->Arg(32)->Arg(64)->Arg(128)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
