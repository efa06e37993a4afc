#pragma once
/// \file design_sweep.hpp
/// Design optimisation of the thesis's sections 3.3.3 and 3.4.3.2: the mean rotation angle
/// phi_av of (3.12)-(3.15) (corrected, ERRATA: 2 b u cos alpha1 in (3.12)) and the volumes
/// V1(alpha1, alpha2, r) (constant-orientation workspace at (phi_av, 0, 0), steps S1-S9 of 3.3.3.2)
/// and V2(alpha1, alpha2, r) (workspace at (x, y, psi) = (0, 0, phi_av), steps S1-S7 of 3.4.3.2)
/// over grids of the design parameters of the equilateral family (mechanism.hpp).
///
/// Sweeps are evaluated on index ranges of the flattened grid,
/// index = (i_alpha2 * n_alpha1 + i_alpha1) * n_r + i_r,
/// so that any sub-range [first, last) can be computed anywhere (threads, processes, machines)
/// and merged with merge_sweeps(); every grid point is computed independently by the same code,
/// so the merged result is bit-identical to a single run, for any thread count.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "geometry/mechanism.hpp"
#include "loci/constrained_workspace.hpp"
#include "loci/constraints.hpp"
#include "loci/coupled_workspace.hpp"
#include "loci/parallel.hpp"

namespace pmloci::loci {

/// phi_av [rad] of (3.14)-(3.15): the smaller positive root phi of
/// r^2 cos^2 phi + 2 b r (cos^2 alpha1 - 1) cos phi + b^2 (1 - cos^2 alpha1) - r^2 cos^2 alpha1 = 0,
/// i.e. the largest root cos phi in [-1, 1]. Equivalent to (3.12) (corrected) with (3.13).
/// @param b platform radius [m] > 0; @param r base radius [m] > 0; @param alpha1 [rad].
/// @return NaN if no root lies in [-1, 1].
double phi_average(double b, double r, double alpha1);

/// Which volume a sweep computes.
enum class SweepVolume { v1, v2 };
/// "v1", "v2".
const char* to_string(SweepVolume v);

/// A design grid and how to evaluate it.
struct SweepSpec {
  /// Template: legs (l1, l2, l5, beta, xi, actuation of legs[0]), D, characteristic length;
  /// b is its equilateral family's b, else |b_1|.
  geometry::Mechanism base;
  std::vector<double> alpha1, alpha2, r;  ///< grid axes [rad], [rad], [m]; each non-empty
  SweepVolume volume = SweepVolume::v1;
  /// V1: the constraints of step S6 of 3.3.3.2 by default.
  ConstraintSet constraints = ConstraintSet::constant_orientation();
  RaySearchOptions ray;     ///< V1 resolution (thesis: 91 x 61)
  CoupledOptions coupled;   ///< V2 resolution (thesis: 61, 60, 150)
};

/// One grid point.
struct SweepEntry {
  std::size_t index = 0;
  double alpha1 = 0.0, alpha2 = 0.0, r = 0.0;  ///< [rad], [rad], [m]
  double phi_av = 0.0;   ///< (3.14) [rad]; NaN if undefined
  double volume = 0.0;   ///< V1 [m^3] or V2 [m rad^2]; 0 if empty or phi_av undefined
  /// How emptiness was established: V1 as ConstantOrientationWorkspace::emptiness; V2 not_empty,
  /// or undecided when the z grid of S1 has no feasible node (not a proof); undecided if phi_av
  /// is undefined (nothing computed).
  EmptinessStatus emptiness = EmptinessStatus::undecided;
  std::int64_t search_boxes = 0;  ///< V1: boxes of the certified search (0: the S3 grid sufficed)
  /// V2: the certified decision of sign(det J) at the reference pose (decided: the condition is
  /// applied unless the sign is 0).
  DetJDecision::Status det_j_reference = DetJDecision::Status::undecided;
  bool computed = false; ///< false if the sweep was cancelled before this point
  /// Boundary points per active constraint (index: ConstraintKind).
  std::array<int, kConstraintKinds + 1> active_counts{};
};

/// The entries of the index range [first, last).
struct SweepResult {
  std::size_t first = 0, last = 0, total = 0;  ///< range and grid size
  std::vector<SweepEntry> entries;             ///< entries[k] has index first + k
  bool cancelled = false;
  std::size_t completed = 0;
};

/// Number of grid points n_alpha1 * n_alpha2 * n_r.
std::size_t sweep_size(const SweepSpec& spec);

/// The mechanism of design (alpha1, alpha2, r): equilateral_legs() of the template.
geometry::Mechanism design_mechanism(const SweepSpec& spec, double alpha1, double alpha2, double r);

/// Evaluates one grid point (index in [0, sweep_size)).
SweepEntry evaluate_design(const SweepSpec& spec, std::size_t index);

/// Evaluates the index range [first, last) on options.threads threads (parallel_for()),
/// with progress and cancellation. @throws std::invalid_argument on a bad spec or range.
SweepResult evaluate_sweep(const SweepSpec& spec, std::size_t first, std::size_t last,
                           const ParallelOptions& options = {});

/// Concatenates results of disjoint contiguous ranges of the same grid (any order) into one.
/// @throws std::invalid_argument if the ranges overlap, leave a gap, or have different totals.
SweepResult merge_sweeps(std::vector<SweepResult> parts);

/// Index into result.entries of the largest computed volume (first one on ties); -1 if none.
long best_entry(const SweepResult& result);

}  // namespace pmloci::loci
