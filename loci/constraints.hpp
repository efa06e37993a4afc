#pragma once
/// \file constraints.hpp
/// The constraints of the thesis's section 3.3 at one pose, each evaluated and reported
/// separately with a signed margin (> 0 satisfied, < 0 violated, NaN not evaluated):
///   leg_length        (3.3)  r_in,i <= M_i <= l_i5 + l_i1 - xi_i2, with
///                            r_in,i = max(l_i5 - l_i2 + xi_i1, |l_i5 - l_i1|) (the folded limit
///                            of (2.8), below which the IK fails; equal for Table 3.1)   [m]
///   cone              (3.4)  angle(j_i, n_i) <= beta_i, j_i = -Q j'_i (axes (3.6) as corrected
///                            in ERRATA), n_i = (P_i5 - P_i1) / l_i5 (3.5), beta_i the
///                            half-angle                                                  [rad]
///   interference      (3.7)  distance(P_i2P_i3, P_j1P_j5) >= D and
///                            distance(P_i3P_i5, P_j1P_j5) >= D, i != j (segment-segment
///                            distance of the cylinder axes; D = link_diameter)           [m]
///   z_floor           (3.8)  z > 0                                                       [m]
///   rotation_sign     (3.10) phi > 0 (standard Euler angle phi of (1.1))                 [rad]
///   singular_cylinder (3.11) x^2 + y^2 < R^2, R^2 = b^2 + r^2 - 2 b r cos phi (3.9)      [m]
///   det_j_sign        (3.19)/(4.25) det J has the sign of a reference pose (ERRATA); margin
///                            = reference_sign * det J, det J = det(A) / det(B) with the A, B of
///                            geometry/jacobians.hpp (equal to det of (2.29)); the decision is
///                            certified (det_j_decision.hpp): a pose whose sign is undecided or
///                            where det J is undefined counts as violated (never inside on the
///                            sign of a rounding error; ConstraintChecker counts the undecided)
///                                                                         [(rad/m)^3 for case 1]
/// The cone violation is decided as j_i . n_i < cos(beta_i) (no acos), the margin is
/// beta_i - acos(j_i . n_i).
/// (3.10)-(3.11) are the thesis's singularity conditions for a platform parallel to the base
/// (section 3.3.2); they are applied as printed at any orientation, as in step S6 of 3.3.3.2.
/// The cone and interference constraints of a leg that cannot reach the pose (leg_length
/// violated) are not evaluated for that leg (its joint points do not exist). A leg whose P_i5 is
/// exactly above P_i0 (theta_i1 undefined, (4.24)) is neglected as in section 3.3.2: its cone and
/// interference constraints are not evaluated either.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>

#include <Eigen/Core>

#include "geometry/mechanism.hpp"
#include "geometry/pose.hpp"
#include "loci/det_j_decision.hpp"

namespace pmloci::loci {

/// The constraints of section 3.3, in the order in which satisfies_constraints() tests them.
enum class ConstraintKind : int {
  leg_length = 0,     ///< (3.3)
  cone = 1,           ///< (3.4)
  interference = 2,   ///< (3.7)
  z_floor = 3,        ///< (3.8)
  rotation_sign = 4,  ///< (3.10)
  singular_cylinder = 5,  ///< (3.11)
  det_j_sign = 6,     ///< (3.19)/(4.25), same sign as at a reference pose
  none = 7,           ///< no constraint (e.g. a ray that reached its search limit)
};
/// Number of real constraint kinds (none excluded).
inline constexpr int kConstraintKinds = 7;

/// "leg_length", "cone", "interference", "z_floor", "rotation_sign", "singular_cylinder",
/// "det_j_sign", "none".
const char* to_string(ConstraintKind kind);
/// Parses a name of to_string() (also the equation numbers "3.3", "3.4", "3.7", "3.8", "3.10",
/// "3.11", "3.19"). @throws std::invalid_argument listing the accepted names.
ConstraintKind parse_constraint_kind(const std::string& name);

/// Which constraints are on, and their parameters.
struct ConstraintSet {
  std::array<bool, kConstraintKinds> on{true, true, true, true, false, false, false};
  /// Sign (+1 or -1) det J must have when det_j_sign is on.
  double det_j_reference_sign = 1.0;
  /// Certified decision of sign(det J) for det_j_sign (empty: interval_det_j_factory(); the CLI
  /// passes the exact stage of geometry/exact).
  DetJDeciderFactory det_j_decider;
  /// b and r of R in (3.9) [m]; 0 = from the mechanism (its equilateral family, else the mean
  /// |b_i| and the mean horizontal |p_i0|).
  double cylinder_b = 0.0, cylinder_r = 0.0;

  bool enabled(ConstraintKind k) const { return k != ConstraintKind::none && on[static_cast<int>(k)]; }
  ConstraintSet& set(ConstraintKind k, bool value) {
    on[static_cast<int>(k)] = value;
    return *this;
  }
  /// (3.3), (3.4), (3.7), (3.8): the mechanical constraints of step S3 of 3.3.3.2.
  static ConstraintSet mechanical();
  /// (3.3) alone: the region of loci::shell_volume().
  static ConstraintSet leg_length_only();
  /// (3.3), (3.4), (3.7), (3.8), (3.10), (3.11): step S6 of 3.3.3.2 (V1).
  static ConstraintSet constant_orientation();
  /// (3.3), (3.4), (3.7), (3.8) and det J sign: step S4 of 3.4.3.1 (V2), (3.18) not applied
  /// (ERRATA).
  static ConstraintSet coupled(double reference_sign);
};

/// Every constraint at one pose.
struct ConstraintReport {
  /// Signed margin of each constraint (see the file comment for units); NaN if not evaluated
  /// (off, or undefined at this pose).
  std::array<double, kConstraintKinds> margin;
  /// Where the smallest margin occurs: leg index (0-based) for leg_length and cone; i * n + j
  /// for interference (segment of leg i against P_j1P_j5 of leg j, n legs); -1 otherwise.
  std::array<int, kConstraintKinds> where;
  /// Bit k set iff constraint k is violated.
  unsigned violated_mask = 0;
  /// det J at the pose (NaN unless det_j_sign was evaluated).
  double det_j = 0.0;

  bool ok() const { return violated_mask == 0; }
  bool violated(ConstraintKind k) const {
    return (violated_mask >> static_cast<int>(k)) & 1u;
  }
  /// Number of violated constraints.
  int violated_count() const;
};

/// Evaluates every enabled constraint at `pose` (full report). Source: eqs. (3.2)-(3.11),
/// (3.19). det_j_sign needs 6 actuated joints. @throws std::invalid_argument if det_j_sign is on
/// and the mechanism does not have 6 actuated joints.
ConstraintReport evaluate_constraints(const geometry::Mechanism& m, const geometry::Pose& pose,
                                      const ConstraintSet& set);

/// Fast membership test: true iff no enabled constraint is violated. Stops at the first violated
/// constraint, tested in the order z_floor, rotation_sign, singular_cylinder, leg_length, cone,
/// interference, det_j_sign; its kind is stored in *first (ConstraintKind::none if satisfied).
/// Decides exactly as evaluate_constraints(...).ok().
bool satisfies_constraints(const geometry::Mechanism& m, const geometry::Pose& pose,
                           const ConstraintSet& set, ConstraintKind* first = nullptr);

/// satisfies_constraints() prepared for one orientation Q: what does not depend on the position
/// (Q b_i, the cone axes Q j'_i of (3.6), cos beta_i, phi of (3.10), R of (3.9)) is computed once,
/// so a search at constant orientation (the ray search of 3.3.3.2, Monte Carlo) pays only for the
/// IK of the legs. Decides exactly as satisfies_constraints() (which is built on it), bit for bit.
/// Keeps a reference to the mechanism: it must outlive the checker.
class ConstraintChecker {
 public:
  /// @throws std::invalid_argument if the mechanism has more than 6 legs, or det_j_sign is on and
  /// it does not have 6 actuated joints.
  ConstraintChecker(const geometry::Mechanism& m, const Eigen::Matrix3d& Q, const ConstraintSet& set);
  /// True iff the pose (p [m], Q) satisfies every enabled constraint; the first violated one (in the
  /// order of satisfies_constraints()) in *first (ConstraintKind::none if satisfied).
  bool operator()(const Eigen::Vector3d& p, ConstraintKind* first = nullptr) const;
  /// Poses at which det_j_sign was undecided (counted as violated) so far.
  std::int64_t undecided_det_j() const { return undecided_det_j_; }

  static constexpr std::size_t kMaxLegs = 6;

 private:
  struct LegData {
    Eigen::Vector3d qb;           ///< Q b_i [m]
    Eigen::Vector3d cone_axis;    ///< Q j'_i (the cone axis of (3.6) is its opposite)
    double cos_beta = 1.0;        ///< cos of the cone half-angle
    std::array<double, 3> half{};  ///< half lengths of P2P3, P3P5, P1P5 [m]
  };
  const geometry::Mechanism* m_;
  Eigen::Matrix3d Q_;
  ConstraintSet set_;
  std::array<LegData, kMaxLegs> legs_;
  std::size_t n_ = 0;
  bool need_points_ = false;
  bool rotation_fails_ = false;   ///< (3.10) violated (it depends on Q only)
  double cylinder_radius_ = 0.0;  ///< R of (3.9) at phi, if singular_cylinder is on [m]
  DetJDecider det_j_;             ///< if det_j_sign is on
  mutable std::int64_t undecided_det_j_ = 0;
};

/// R of (3.9) [m] for the set's b, r at rotation angle phi [rad].
double singular_cylinder_radius(const geometry::Mechanism& m, const ConstraintSet& set, double phi);

/// Certified sign of det J at `pose` (eq. (2.29)): +1 or -1 when decided, 0 if singular,
/// undecided or undefined (unreachable, Type I). @param decider empty: interval_det_j_factory().
double det_j_sign(const geometry::Mechanism& m, const geometry::Pose& pose,
                  const DetJDeciderFactory& decider = {});
/// The decision of `factory` (empty: interval_det_j_factory()) for mechanism m at `pose`.
DetJDecision decide_det_j(const geometry::Mechanism& m, const geometry::Pose& pose,
                          const DetJDeciderFactory& factory = {});

/// Minimum distance [m] between the segments [a0, a1] and [b0, b1] (closest points of two
/// segments, clamped parameters; degenerate segments allowed). The distance of (3.7).
double segment_distance(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                        const Eigen::Vector3d& b0, const Eigen::Vector3d& b1);
/// Parameters (s, t) in [0, 1]^2 of the closest points a0 + s (a1 - a0), b0 + t (b1 - b0) of the
/// two segments (Ericson, Real-Time Collision Detection, 5.1.9); segment_distance() is their
/// distance.
std::pair<double, double> segment_closest_parameters(const Eigen::Vector3d& a0,
                                                     const Eigen::Vector3d& a1,
                                                     const Eigen::Vector3d& b0,
                                                     const Eigen::Vector3d& b1);

}  // namespace pmloci::loci
