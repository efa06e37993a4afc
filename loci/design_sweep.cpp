#include "loci/design_sweep.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/check.hpp"
#include "geometry/orientation.hpp"

namespace pmloci::loci {

double phi_average(double b, double r, double alpha1) {
  PMLOCI_CHECK_ARG(b > 0.0 && r > 0.0 && std::isfinite(b) && std::isfinite(r),
                   "b and r must be finite lengths > 0 [m], got " << b << " and " << r);
  const double c2 = std::cos(alpha1) * std::cos(alpha1);
  const double A = r * r, B = 2 * b * r * (c2 - 1), C = b * b * (1 - c2) - r * r * c2;  // (3.15)
  const double disc = B * B - 4 * A * C;
  if (disc < 0.0) return std::numeric_limits<double>::quiet_NaN();
  const double x = (-B + std::sqrt(disc)) / (2 * A);  // the larger cos phi: the smaller phi
  if (x > 1.0 || x < -1.0) return std::numeric_limits<double>::quiet_NaN();
  return std::acos(x);
}

const char* to_string(SweepVolume v) { return v == SweepVolume::v1 ? "v1" : "v2"; }

std::size_t sweep_size(const SweepSpec& spec) {
  return spec.alpha1.size() * spec.alpha2.size() * spec.r.size();
}

geometry::Mechanism design_mechanism(const SweepSpec& spec, double alpha1, double alpha2, double r) {
  PMLOCI_CHECK_ARG(!spec.base.legs.empty(), "the template mechanism has no legs");
  geometry::Mechanism m = spec.base;
  const double b = spec.base.family ? spec.base.family->b : spec.base.legs[0].platform.norm();
  const geometry::EquilateralFamily family{r, b, alpha1, alpha2};
  m.legs = geometry::equilateral_legs(family, spec.base.legs[0]);
  m.family = family;
  return m;
}

SweepEntry evaluate_design(const SweepSpec& spec, std::size_t index) {
  const std::size_t n1 = spec.alpha1.size(), nr = spec.r.size();
  PMLOCI_CHECK_ARG(index < sweep_size(spec), "index " << index << " outside [0, " << sweep_size(spec) << ")");
  SweepEntry e;
  e.index = index;
  e.r = spec.r[index % nr];
  e.alpha1 = spec.alpha1[(index / nr) % n1];
  e.alpha2 = spec.alpha2[index / (nr * n1)];
  const geometry::Mechanism m = design_mechanism(spec, e.alpha1, e.alpha2, e.r);
  e.phi_av = phi_average(m.family->b, e.r, e.alpha1);
  e.computed = true;
  if (std::isnan(e.phi_av)) return e;
  if (spec.volume == SweepVolume::v1) {
    const ConstantOrientationWorkspace w = constant_orientation_workspace(
        m, geometry::rotation_from_euler({e.phi_av, 0.0, 0.0}), spec.constraints, spec.ray);
    e.volume = w.volume;
    e.active_counts = w.active_counts;
    e.emptiness = w.emptiness;
    e.search_boxes = w.search_boxes;
  } else {
    const CoupledWorkspace w = coupled_workspace(m, 0.0, 0.0, e.phi_av, spec.coupled);
    e.volume = w.volume;
    e.active_counts = w.active_counts;
    e.emptiness = w.empty ? EmptinessStatus::undecided : EmptinessStatus::not_empty;
    e.det_j_reference = w.reference_status;
  }
  return e;
}

SweepResult evaluate_sweep(const SweepSpec& spec, std::size_t first, std::size_t last,
                           const ParallelOptions& options) {
  const std::size_t total = sweep_size(spec);
  PMLOCI_CHECK_ARG(total > 0, "alpha1, alpha2 and r must each have at least one value");
  PMLOCI_CHECK_ARG(first <= last && last <= total,
                   "range [" << first << ", " << last << ") outside [0, " << total << "]");
  for (double a : spec.alpha1) PMLOCI_CHECK_ARG(std::isfinite(a), "alpha1 values must be finite");
  for (double a : spec.alpha2) PMLOCI_CHECK_ARG(std::isfinite(a), "alpha2 values must be finite");
  for (double v : spec.r) PMLOCI_CHECK_ARG(v > 0.0 && std::isfinite(v), "r values must be > 0 [m], got " << v);
  SweepResult out;
  out.first = first;
  out.last = last;
  out.total = total;
  out.entries.resize(last - first);
  for (std::size_t k = first; k < last; ++k) out.entries[k - first].index = k;
  const ParallelOutcome po = parallel_for(
      first, last, [&](std::size_t i) { out.entries[i - first] = evaluate_design(spec, i); }, options);
  out.cancelled = po.cancelled;
  out.completed = po.completed;
  return out;
}

SweepResult merge_sweeps(std::vector<SweepResult> parts) {
  PMLOCI_CHECK_ARG(!parts.empty(), "nothing to merge");
  std::sort(parts.begin(), parts.end(),
            [](const SweepResult& a, const SweepResult& b) { return a.first < b.first; });
  SweepResult out;
  out.first = parts.front().first;
  out.total = parts.front().total;
  out.last = out.first;
  for (const SweepResult& p : parts) {
    PMLOCI_CHECK_ARG(p.total == out.total, "parts of different grids (" << p.total << " and "
                                                                       << out.total << " points)");
    PMLOCI_CHECK_ARG(p.first == out.last, "ranges must be contiguous and disjoint: expected a part "
                                              "starting at " << out.last << ", got " << p.first);
    PMLOCI_CHECK_ARG(p.entries.size() == p.last - p.first, "part [" << p.first << ", " << p.last
                                                                  << ") has " << p.entries.size() << " entries");
    out.entries.insert(out.entries.end(), p.entries.begin(), p.entries.end());
    out.last = p.last;
    out.cancelled = out.cancelled || p.cancelled;
    out.completed += p.completed;
  }
  return out;
}

long best_entry(const SweepResult& result) {
  long best = -1;
  for (std::size_t k = 0; k < result.entries.size(); ++k) {
    const SweepEntry& e = result.entries[k];
    if (!e.computed) continue;
    if (best < 0 || e.volume > result.entries[static_cast<std::size_t>(best)].volume) best = static_cast<long>(k);
  }
  return best;
}

}  // namespace pmloci::loci
