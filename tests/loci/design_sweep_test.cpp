// Tests of loci/design_sweep.hpp and loci/parallel.hpp: phi_av of (3.12)-(3.15), the design
// sweeps V1(alpha1, alpha2, r) and V2(alpha1, alpha2, r), their optimum locations against the
// thesis (Table 3.2, sections 3.3.3.3 and 3.4.4), determinism for any thread count, range
// splitting and merging, progress and cancellation.

#include "loci/design_sweep.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstring>

#include "geometry/mechanism_io.hpp"
#include "geometry/orientation.hpp"
#include "loci/shell_workspace.hpp"

namespace {

namespace g = pmloci::geometry;
namespace l = pmloci::loci;
constexpr double kDeg = M_PI / 180.0;
constexpr double kB = 0.207846;  // |b_i| of Table 3.1 (ERRATA: not 207 mm)

l::SweepSpec base_spec() {
  l::SweepSpec s;
  s.base = g::load_mechanism(PMLOCI_DATA_DIR "/mechanisms/optimum_1_constant_orientation_table_3_2.json");
  return s;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_identical(const l::SweepResult& a, const l::SweepResult& b) {
  ASSERT_EQ(a.entries.size(), b.entries.size());
  for (std::size_t k = 0; k < a.entries.size(); ++k) {
    EXPECT_EQ(a.entries[k].index, b.entries[k].index);
    EXPECT_TRUE(same_bits(a.entries[k].volume, b.entries[k].volume)) << k;
    EXPECT_TRUE(same_bits(a.entries[k].phi_av, b.entries[k].phi_av)) << k;
    EXPECT_EQ(a.entries[k].active_counts, b.entries[k].active_counts) << k;
  }
}

TEST(PhiAverage, SatisfiesTheCorrectedLawOfCosines312And313) {
  // Oracle: u from (3.13), then (3.12) with 2 b u cos(alpha1) (ERRATA) must hold.
  for (double a1 : {5.0, 20.0, 45.0, 58.0, 80.0}) {
    for (double r : {0.25, 0.35, 0.504, 0.6}) {
      const double phi = l::phi_average(kB, r, a1 * kDeg);
      ASSERT_FALSE(std::isnan(phi));
      const double u = std::sqrt(r * r + kB * kB - 2 * kB * r * std::cos(phi));
      EXPECT_NEAR(r * r, kB * kB + u * u + 2 * kB * u * std::cos(a1 * kDeg), 1e-12) << a1 << " " << r;
      EXPECT_GT(phi, 0.0);
    }
  }
  EXPECT_EQ(l::phi_average(kB, 0.28, 0.0), 0.0);  // prototype, alpha1 = 0
}

TEST(PhiAverage, TableThreeTwoValues) {
  // Section 3.3.3.3: phi_av = 28 deg for (alpha1, r) = (45 deg, 504 mm): 28.05 deg (0.2 %).
  EXPECT_NEAR(l::phi_average(kB, 0.504, 45 * kDeg) / kDeg, 28.0, 0.1);
  // Fig. 3.8 caption: psi = 1.5 deg for (8 deg, 260 mm); (3.14) gives 1.64 deg with b = 207 mm
  // (ERRATA) and 1.61 deg with b = 207.846 mm.
  EXPECT_NEAR(l::phi_average(0.207, 0.260, 8 * kDeg) / kDeg, 1.64, 0.005);
  EXPECT_NEAR(l::phi_average(kB, 0.260, 8 * kDeg) / kDeg, 1.612, 0.005);
}

TEST(DesignSweep, V1OptimumAtAlpha1_45IsAtR_2_4b) {
  // Section 3.3.3.3 / Table 3.2: at alpha1 = 45 deg, alpha2 = 0, V1 is largest at r = 504 mm
  // = 2.4 b. Grid r = 1.9 b ... 2.9 b in steps of 0.1 b at the thesis's 91 x 61 resolution.
  l::SweepSpec s = base_spec();
  s.alpha1 = {45 * kDeg};
  s.alpha2 = {0.0};
  for (int k = 0; k <= 10; ++k) s.r.push_back(kB * (1.9 + 0.1 * k));
  const l::SweepResult res = l::evaluate_sweep(s, 0, l::sweep_size(s));
  const long best = l::best_entry(res);
  ASSERT_GE(best, 0);
  EXPECT_NEAR(res.entries[static_cast<std::size_t>(best)].r / kB, 2.4, 0.051);
  // The cone (3.4) is the most frequent active constraint at the optimum (3.3.3.3).
  const auto& c = res.entries[static_cast<std::size_t>(best)].active_counts;
  EXPECT_EQ(std::max_element(c.begin(), c.end()) - c.begin(), static_cast<long>(l::ConstraintKind::cone));
}

TEST(DesignSweep, V1RidgeEveryAlpha1ReachesAtLeast97PercentOfTheMaximum) {
  // Section 3.3.3.3 and Fig. 3.3: for any alpha1 in ]0, 80] deg some r gives at least 97 % of the
  // largest V1 (alpha2 = 0). pmloci: >= 99.5 % on r = 1.9 b ... 2.7 b (0.1 b steps), with the
  // best r falling from about 2.6 b at 5 deg to 2.0 b at 80 deg.
  l::SweepSpec s = base_spec();
  s.alpha1 = {5 * kDeg, 30 * kDeg, 60 * kDeg, 80 * kDeg};
  s.alpha2 = {0.0};
  for (int k = 0; k <= 8; ++k) s.r.push_back(kB * (1.9 + 0.1 * k));
  const l::SweepResult res = l::evaluate_sweep(s, 0, l::sweep_size(s));
  const double best = res.entries[static_cast<std::size_t>(l::best_entry(res))].volume;
  double previous_r = 1e9;
  for (std::size_t i = 0; i < s.alpha1.size(); ++i) {
    double top = 0.0, r_top = 0.0;
    for (std::size_t k = 0; k < s.r.size(); ++k) {
      const l::SweepEntry& e = res.entries[i * s.r.size() + k];
      if (e.volume > top) {
        top = e.volume;
        r_top = e.r;
      }
    }
    EXPECT_GE(top, 0.97 * best) << "alpha1 = " << s.alpha1[i] / kDeg;
    EXPECT_LE(r_top, previous_r + 1e-12) << "alpha1 = " << s.alpha1[i] / kDeg;
    previous_r = r_top;
  }
}

TEST(DesignSweep, V1IsLargestAtAlpha2_0AndBoundedByTheBoxAndTheShell) {
  // Section 3.3.3.3: alpha2 = 0 holds the maxima. Upper bounds of any V1: the box of Table 3.2's
  // ranges 8 Dx Dy Dz = 8 * 0.18 * 0.18 * 0.19 = 0.0492 m^3 and the leg-length-only volume
  // (exact, shell_volume with z > 0). Table 3.2's printed V1 = 0.055 m^3 exceeds the box: it
  // cannot be right as printed (ERRATA); pmloci's V1 = 0.0325 m^3 satisfies both bounds.
  l::SweepSpec s = base_spec();
  s.alpha1 = {45 * kDeg};
  s.alpha2 = {0.0, 10 * kDeg, 20 * kDeg};
  s.r = {0.504};
  const l::SweepResult res = l::evaluate_sweep(s, 0, l::sweep_size(s));
  EXPECT_GT(res.entries[0].volume, res.entries[1].volume);
  EXPECT_GT(res.entries[1].volume, res.entries[2].volume);
  const double box = 8 * 0.180 * 0.180 * 0.190;
  const g::Mechanism m = l::design_mechanism(s, 45 * kDeg, 0.0, 0.504);
  const double shell = l::shell_volume(l::leg_shells(m, g::rotation_from_euler({res.entries[0].phi_av, 0, 0})), 1e-9, 0.0).volume;
  EXPECT_LT(res.entries[0].volume, box);
  EXPECT_LT(res.entries[0].volume, shell);
  EXPECT_GT(0.055, box);          // the printed V1 of the first optimum is above its own box
  EXPECT_GT(0.017, 8 * 0.06 * 0.06 * 0.18);  // prototype: 0.017 > 0.0052
  EXPECT_GT(0.007, 8 * 0.048 * 0.048 * 0.18);  // second optimum: 0.007 > 0.0033
}

TEST(DesignSweep, V2OptimumIsAtR_260AndAlpha2_50) {
  // Section 3.4.4: V2 is largest for alpha2 = 50 deg and r = 260 mm (1.26 b), V2 = 0.190 m rad^2.
  // pmloci: r = 260 mm and alpha2 = 50 deg reproduce on 20 mm / 5 deg grids; V2 = 0.185 (3 %).
  // alpha1 is nearly indifferent (V2 varies by < 0.3 % over 0..20 deg), so its optimum at 8 deg
  // is not resolved and not tested.
  l::SweepSpec s = base_spec();
  s.volume = l::SweepVolume::v2;
  s.coupled.det_j_sign = false;  // never active here (coupled_workspace_test)
  s.alpha1 = {8 * kDeg};
  s.alpha2 = {50 * kDeg};
  s.r = {0.22, 0.24, 0.26, 0.28, 0.30};
  l::SweepResult res = l::evaluate_sweep(s, 0, l::sweep_size(s));
  EXPECT_NEAR(res.entries[static_cast<std::size_t>(l::best_entry(res))].r, 0.26, 1e-12);
  EXPECT_NEAR(res.entries[2].volume, 0.190, 0.05 * 0.190);
  s.r = {0.26};
  s.alpha2 = {40 * kDeg, 45 * kDeg, 50 * kDeg, 55 * kDeg, 60 * kDeg};
  res = l::evaluate_sweep(s, 0, l::sweep_size(s));
  EXPECT_NEAR(res.entries[static_cast<std::size_t>(l::best_entry(res))].alpha2, 50 * kDeg, 1e-12);
}

l::SweepSpec small_spec() {
  l::SweepSpec s = base_spec();
  s.alpha1 = {30 * kDeg, 45 * kDeg, 60 * kDeg};
  s.alpha2 = {0.0, 10 * kDeg};
  s.r = {0.42, 0.50};
  s.ray.n_polar = 31;
  s.ray.n_azimuth = 21;
  return s;
}

TEST(DesignSweep, BitIdenticalForOneTwoAndFourThreads) {
  const l::SweepSpec s = small_spec();
  l::ParallelOptions o;
  o.threads = 1;
  const l::SweepResult one = l::evaluate_sweep(s, 0, l::sweep_size(s), o);
  o.threads = 2;
  const l::SweepResult two = l::evaluate_sweep(s, 0, l::sweep_size(s), o);
  o.threads = 4;
  const l::SweepResult four = l::evaluate_sweep(s, 0, l::sweep_size(s), o);
  expect_identical(one, two);
  expect_identical(one, four);
  EXPECT_FALSE(one.cancelled);
  EXPECT_EQ(one.completed, l::sweep_size(s));
}

TEST(DesignSweep, SubRangesMergeIntoTheFullResult) {
  // A distributed driver computes [first, last) ranges anywhere and merges them.
  const l::SweepSpec s = small_spec();
  const std::size_t n = l::sweep_size(s);
  const l::SweepResult full = l::evaluate_sweep(s, 0, n);
  std::vector<l::SweepResult> parts = {l::evaluate_sweep(s, 7, n), l::evaluate_sweep(s, 0, 3),
                                       l::evaluate_sweep(s, 3, 7)};
  const l::SweepResult merged = l::merge_sweeps(parts);
  expect_identical(full, merged);
  EXPECT_EQ(merged.first, 0u);
  EXPECT_EQ(merged.last, n);
  // Flattened index: (i_alpha2 * n_alpha1 + i_alpha1) * n_r + i_r.
  EXPECT_DOUBLE_EQ(full.entries[7].alpha2, 10 * kDeg);
  EXPECT_DOUBLE_EQ(full.entries[7].alpha1, 30 * kDeg);
  EXPECT_DOUBLE_EQ(full.entries[7].r, 0.50);
  EXPECT_THROW(l::merge_sweeps({l::evaluate_sweep(s, 0, 3), l::evaluate_sweep(s, 4, 6)}), std::invalid_argument);
  EXPECT_THROW(l::merge_sweeps({l::evaluate_sweep(s, 0, 3), l::evaluate_sweep(s, 2, 6)}), std::invalid_argument);
  EXPECT_THROW(l::evaluate_sweep(s, 5, n + 1), std::invalid_argument);
}

TEST(DesignSweep, ProgressIsReportedAndCancellationStopsEarly) {
  const l::SweepSpec s = small_spec();
  const std::size_t n = l::sweep_size(s);
  std::atomic<bool> cancel{false};
  std::vector<std::size_t> seen;
  l::ParallelOptions o;
  o.threads = 2;
  o.cancel = &cancel;
  o.progress = [&](std::size_t done, std::size_t total) {
    seen.push_back(done);
    EXPECT_EQ(total, n);
    if (done == 3) cancel.store(true);
  };
  const l::SweepResult r = l::evaluate_sweep(s, 0, n, o);
  EXPECT_TRUE(r.cancelled);
  EXPECT_GE(r.completed, 3u);
  EXPECT_LE(r.completed, 4u);  // at most one more index was already running on the other thread
  EXPECT_EQ(seen.size(), r.completed);
  for (std::size_t k = 0; k < seen.size(); ++k) EXPECT_EQ(seen[k], k + 1);
  std::size_t computed = 0;
  for (const l::SweepEntry& e : r.entries) computed += e.computed;
  EXPECT_EQ(computed, r.completed);
  // Progress without cancellation reaches the total.
  cancel.store(false);
  seen.clear();
  o.progress = [&](std::size_t done, std::size_t) { seen.push_back(done); };
  const l::SweepResult full = l::evaluate_sweep(s, 0, n, o);
  EXPECT_FALSE(full.cancelled);
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.back(), n);
}

TEST(ParallelFor, ExceptionsPropagateAndEmptyRangesAreFine) {
  EXPECT_EQ(l::parallel_for(5, 5, [](std::size_t) {}, {}).completed, 0u);
  l::ParallelOptions o;
  o.threads = 3;
  EXPECT_THROW(l::parallel_for(0, 100, [](std::size_t i) { if (i == 17) throw std::runtime_error("x"); }, o),
               std::runtime_error);
  EXPECT_THROW(l::parallel_for(3, 2, [](std::size_t) {}, o), std::invalid_argument);
}

}  // namespace
