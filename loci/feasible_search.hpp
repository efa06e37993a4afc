#pragma once
/// \file feasible_search.hpp
/// Certified search for a point of the constrained workspace at constant orientation (the
/// constraints of section 3.3): branch and prune over axis-aligned boxes. Each box is bounded by
/// interval evaluation (loci/interval.hpp, outward rounding) of the constraints
///   (3.3) leg length: the enclosure of M_i^2 lies above (l5 + l1 - xi2)^2 or below r_in^2;
///   (3.4) cones: the enclosure of the IK (eqs. (2.6)-(2.14)) over the box gives -j_i . n_i below
///         cos beta_i everywhere;
///   (3.7) interference: an upper bound of the segment distance (the distance of two fixed points
///         of the segments, chosen at the box centre) stays below D everywhere;
///   (3.8) z <= 0 on the whole box; (3.10) constant at constant orientation;
///   (3.11) x^2 + y^2 >= R^2 on the whole box.
/// A box in which one constraint is violated at every point is pruned (proven infeasible);
/// otherwise its centre is tested with ConstraintChecker, and a feasible centre ends the search
/// ("not empty", with that point); otherwise the box is bisected along its longest edge
/// (breadth first: the boxes are examined in decreasing size). The search ends "proven empty"
/// when every box is pruned, and "undecided" when the budget of boxes is spent or a box narrower
/// than min_width cannot be pruned (e.g. a workspace of measure zero, or det J sign, which has no
/// box bound here). Inputs are taken as the exact values of their doubles (mechanism, Q); the
/// search region is leg_length_bounding_box() (the outer spheres of (3.3), z >= 0), cut by the
/// square |x|, |y| <= R of (3.11), and widened by kSearchBoxPadding.

#include <array>
#include <cstdint>
#include <optional>

#include <Eigen/Core>

#include "geometry/mechanism.hpp"
#include "loci/constraints.hpp"

namespace pmloci::loci {

/// How the emptiness of a workspace was established.
enum class EmptinessStatus {
  not_empty,     ///< a feasible point was found (a proof of non-emptiness)
  proven_empty,  ///< every box of the search region proven infeasible by interval bounds
  undecided,     ///< the budget ended (or a box could not be pruned) before either proof
};
/// "not_empty", "proven_empty", "undecided".
const char* to_string(EmptinessStatus s);

/// Budget of the branch and prune.
struct FeasibleSearchOptions {
  std::int64_t max_boxes = 20000;   ///< boxes examined at most (>= 1); ~0.1 s
  double min_width = 1e-4;          ///< boxes whose longest edge is below this are not split [m]
};

/// Widening of the search region on every side [m]: covers the rounding of its double bounds.
inline constexpr double kSearchBoxPadding = 1e-9;

/// Outcome of find_feasible_point().
struct FeasibleSearchResult {
  EmptinessStatus status = EmptinessStatus::undecided;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< a feasible point if not_empty [m]
  /// Bounding box of the boxes not proven infeasible when the point was found [m].
  std::array<Eigen::Vector3d, 2> region{};
  std::int64_t boxes = 0;       ///< boxes examined
  std::int64_t pruned = 0;      ///< boxes proven infeasible
  std::int64_t unresolved = 0;  ///< boxes left (budget) or not split (min_width)
  /// Pruned boxes per constraint (index: ConstraintKind).
  std::array<std::int64_t, kConstraintKinds> pruned_by{};
};

/// Interval bounds of the constraints of `set` over boxes at orientation Q.
class ConstraintBoxBound {
 public:
  /// @throws std::invalid_argument if the mechanism has more than 6 legs.
  ConstraintBoxBound(const geometry::Mechanism& m, const Eigen::Matrix3d& Q, const ConstraintSet& set);
  /// A constraint violated at every point of the box [lo, hi] [m] (proven by the enclosures of
  /// the file comment), or ConstraintKind::none if no constraint is proven violated everywhere.
  ConstraintKind violated_everywhere(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) const;

 private:
  const geometry::Mechanism* m_;
  Eigen::Matrix3d Q_;
  ConstraintSet set_;
  double cylinder_radius_ = 0.0;
};

/// Finds a feasible point of the constraints `set` at Q or proves there is none (see the file
/// comment). @throws std::invalid_argument on bad options.
FeasibleSearchResult find_feasible_point(const geometry::Mechanism& m, const Eigen::Matrix3d& Q,
                                         const ConstraintSet& set,
                                         const FeasibleSearchOptions& options = {});

}  // namespace pmloci::loci
