#pragma once
/// \file locus_distance.hpp
/// Distance from a position to the Type II locus {det(basis) = 0} at the pose's orientation Q
/// (thesis, section 4.2.8: the locus at constant orientation; the line basis of
/// actuated_line_basis.hpp), as a certified enclosure [lower, upper]:
///   upper: the certified sign of det(basis) (a DetJDecider: the interval filter of
///          det_j_decision.hpp, or the exact stage passed in) changes between two points of the
///          ray from p along -sign(S) grad S (S = det(basis), gradient by central differences, a
///          direction only), so by continuity a locus point lies on the ray between them:
///          distance <= upper (bisected to `tolerance`);
///   lower: the interval enclosure of det(basis) over the cube [p - lower, p + lower]^3 excludes
///          0, so no locus point lies in that cube: distance >= lower (bisected on the cube's
///          half-width).
/// The nearest locus point reported is the bracketed point on the ray (an upper-bound witness,
/// not proven nearest). If the sign at p is 0 (p on the locus, decided), [0, 0]; if it is
/// undecided, lower = 0 and upper from the first decided sign change.

#include <optional>

#include <Eigen/Core>

#include "geometry/mechanism.hpp"
#include "geometry/pose.hpp"
#include "loci/det_j_decision.hpp"

namespace pmloci::loci {

/// Options of locus_distance().
struct LocusDistanceOptions {
  double max_distance = 1.0;  ///< search radius of the ray [m]
  double tolerance = 1e-9;    ///< width of the brackets of both bounds [m]
  DetJDeciderFactory decider;  ///< certified sign; empty: interval_det_j_factory()
};

/// Certified distance enclosure to the Type II locus at constant orientation.
struct LocusDistance {
  double lower = 0.0;  ///< proven: no locus point in the cube of half-width `lower` [m]
  /// proven: a locus point within `upper` (+inf if no sign change within max_distance) [m]
  double upper = 0.0;
  std::optional<Eigen::Vector3d> nearest;  ///< the bracketed locus point on the ray [m]
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();  ///< unit direction of the ray
  int sign_at_pose = 0;                   ///< certified sign of det J at p (0 if undecided)
  DetJDecision::Status status_at_pose = DetJDecision::Status::undecided;
};

/// The enclosure at pose (p [m], Q). Source: the locus det(basis) = 0 (eq. (4.10)).
/// @throws std::invalid_argument unless the mechanism has 6 actuated joints with a polynomial
/// line basis, or on bad options.
LocusDistance locus_distance(const geometry::Mechanism& m, const geometry::Pose& pose,
                             const LocusDistanceOptions& options = {});

}  // namespace pmloci::loci
