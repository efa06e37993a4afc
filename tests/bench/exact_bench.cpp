// Cost of the exact line geometry and of the certified Type II predicate (geometry/exact).
// Targets: classifying six exact lines <= 1 ms; the filtered predicate <= 1 us per pose with
// >= 99.9 % of random workspace poses decided by the interval filter (counter filter_fraction);
// the exact fallback's cost is measured on its own.
#include <benchmark/benchmark.h>

#include <Eigen/LU>
#include <random>
#include <string>
#include <vector>

#include "geometry/actuated_line_basis.hpp"
#include "geometry/exact/exact_line.hpp"
#include "geometry/exact/exact_pose.hpp"
#include "geometry/exact/exact_shell_section.hpp"
#include "geometry/exact/line_variety.hpp"
#include "geometry/exact/mechanism_singularity.hpp"
#include "geometry/exact/type2_predicate.hpp"
#include "geometry/mechanism_io.hpp"
#include "geometry/orientation.hpp"
#include "loci/shell_workspace.hpp"
#include "tests/geometry/test_mechanisms.hpp"

namespace {

using namespace pmloci::geometry;
using namespace pmloci::geometry::exact;

const Mechanism& prototype() {
  static const Mechanism m =
      load_mechanism(pmloci::test::mechanism_path("prototype_table_3_1.json"));
  return m;
}

/// 1024 seeded random reachable poses of the prototype (tilts up to 30 deg).
const std::vector<Pose>& workspace_poses() {
  static const std::vector<Pose> poses = pmloci::test::random_reachable_poses(prototype(), 3, 1024);
  return poses;
}

/// Six-line sets: the exact basis at a regular pose (rank 6), at theta = pi/2 (rank 5, 3b-1)
/// and six lines through one point (rank 3: every 4-subset is a minimal dependent set).
std::vector<ExactLine> line_set(int kind) {
  switch (kind) {
    case 0:
      return exact_actuated_line_basis(prototype(),
                                       nearest_exact_pose(workspace_poses()[0], 1000000));
    case 1:
      return exact_actuated_line_basis(
          prototype(),
          ExactPose{ExactVector3(Rational(-3, 100), Rational(13, 1000), Rational(1, 4)),
                    Rational(1, 10), 1, 0});
    default: {
      std::vector<ExactLine> lines;
      const ExactVector3 c(Rational(1, 3), Rational(-2), Rational(5, 7));
      const int d[6][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 2, 3}, {-3, 1, 2}, {2, -5, 1}};
      for (const auto& v : d) {
        lines.push_back(
            ExactLine::through(c, ExactVector3(Rational(v[0]), Rational(v[1]), Rational(v[2]))));
      }
      return lines;
    }
  }
}

void BM_ClassifySixLines(benchmark::State& state) {
  const std::vector<ExactLine> lines = line_set(static_cast<int>(state.range(0)));
  int rank = 0;
  for (auto _ : state) {
    const LineClassification c = classify_lines(lines);
    rank = c.rank;
    benchmark::DoNotOptimize(rank);
  }
  state.counters["rank"] = rank;
}
BENCHMARK(BM_ClassifySixLines)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->ArgNames({"set"})
    ->Unit(benchmark::kMicrosecond);

// The certified predicate with the legs prepared once (Type2Predicate).
void BM_IsType2SingularFiltered(benchmark::State& state) {
  const Type2Predicate predicate(prototype());
  const std::vector<Pose>& poses = workspace_poses();
  std::size_t i = 0;
  double by_filter = 0.0, calls = 0.0;
  for (auto _ : state) {
    const Type2Decision d = predicate.is_type2_singular(poses[i++ & 1023]);
    by_filter += d.decided_by == DecidedBy::filter;
    calls += 1.0;
    benchmark::DoNotOptimize(d);
  }
  state.counters["filter_fraction"] = by_filter / calls;
}
BENCHMARK(BM_IsType2SingularFiltered)->Unit(benchmark::kNanosecond);

// The free function, which converts the mechanism's legs at every call.
void BM_IsType2SingularFreeFunction(benchmark::State& state) {
  const std::vector<Pose>& poses = workspace_poses();
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(is_type2_singular(prototype(), poses[i++ & 1023]));
}
BENCHMARK(BM_IsType2SingularFreeFunction)->Unit(benchmark::kNanosecond);

// The interval filter alone and the exact stage alone.
void BM_FilterOnly(benchmark::State& state) {
  const Type2Predicate predicate(prototype());
  const std::vector<Pose>& poses = workspace_poses();
  std::size_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(predicate.filtered_sign_det_basis(poses[i++ & 1023]));
}
BENCHMARK(BM_FilterOnly)->Unit(benchmark::kNanosecond);

void BM_ExactFallback(benchmark::State& state) {
  const Type2Predicate predicate(prototype());
  const std::vector<Pose>& poses = workspace_poses();
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(predicate.exact_sign_det_basis(poses[i++ & 1023]));
}
BENCHMARK(BM_ExactFallback)->Unit(benchmark::kMicrosecond);

void BM_SignDetA(benchmark::State& state) {
  const Type2Predicate predicate(prototype());
  const std::vector<Pose>& poses = workspace_poses();
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(predicate.sign_det_A(poses[i++ & 1023]));
}
BENCHMARK(BM_SignDetA)->Unit(benchmark::kNanosecond);

// Baseline: the plain (uncertified) double determinant of the same basis by partial-pivoting LU.
void BM_PlainDoubleDeterminant(benchmark::State& state) {
  const std::vector<LineBasisLeg<double>> legs = line_basis_legs<double>(prototype());
  const std::vector<Pose>& poses = workspace_poses();
  std::size_t i = 0;
  for (auto _ : state) {
    const Pose& pose = poses[i++ & 1023];
    const std::vector<PluckerLine> lines = actuated_line_basis<double>(legs, pose.p, pose.Q);
    Eigen::Matrix<double, 6, 6> b;
    for (int r = 0; r < 6; ++r)
      b.row(r) = lines[static_cast<std::size_t>(r)].coordinates().transpose();
    benchmark::DoNotOptimize(b.partialPivLu().determinant());
  }
}
BENCHMARK(BM_PlainDoubleDeterminant)->Unit(benchmark::kNanosecond);

// The full exact analysis of the mechanism (named lines in Z[sqrt e_i], dependent subsets,
// sub-cases) at a regular and at a singular (3b-1) exact pose.
void BM_AnalyzeExactPose(benchmark::State& state) {
  const ExactPose pose =
      state.range(0) == 0
          ? nearest_exact_pose(workspace_poses()[0], 1000000)
          : ExactPose{ExactVector3(Rational(-3, 100), Rational(13, 1000), Rational(1, 4)),
                      Rational(1, 10), 1, 0};
  for (auto _ : state) benchmark::DoNotOptimize(analyze_exact_pose(prototype(), pose).rank);
}
BENCHMARK(BM_AnalyzeExactPose)
    ->Arg(0)
    ->Arg(1)
    ->ArgNames({"singular"})
    ->Unit(benchmark::kMicrosecond);

// One z-section of the leg-length workspace of the prototype at (10, 30, 30) deg, z = 225 mm:
// arg 0 the exact section (geometry/exact/exact_shell_section.hpp, CGAL circular kernel), arg 1
// the double one (loci::shell_section); counter area_bound (exact only).
void BM_ShellSection(benchmark::State& state) {
  const double deg = M_PI / 180;
  const std::vector<pmloci::loci::LegShell> shells = pmloci::loci::leg_shells(
      prototype(), rotation_from_euler(EulerAngles{10 * deg, 30 * deg, 30 * deg}));
  std::vector<ShellSphere> exact;
  for (const pmloci::loci::LegShell& s : shells) exact.push_back({s.centre, s.r_in, s.r_out});
  double area = 0.0, bound = 0.0;
  for (auto _ : state) {
    if (state.range(0) == 0) {
      const ExactShellSection s = exact_shell_section(exact, 0.225);
      area = s.area;
      bound = s.area_bound;
    } else {
      area = pmloci::loci::shell_section(shells, 0.225).area;
    }
    benchmark::DoNotOptimize(area);
  }
  state.counters["area_m2"] = area;
  state.counters["area_bound"] = bound;
}
BENCHMARK(BM_ShellSection)->Arg(0)->Arg(1)->ArgNames({"double"})->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
