#pragma once
/// \file constrained_workspace.hpp
/// Constant-orientation workspace with the constraints of section 3.3 (V1) by the spherical
/// (ray) search of section 3.3.3.2, steps S3-S7 (Conti et al.'s Spherical Search and Workspace
/// Boundary algorithms):
///   S3  a box grid over the bounding box of the leg-length region (and z > 0) is tested; the
///       centroid of the feasible nodes (or, if infeasible, the feasible node nearest to it) is
///       the centre O_c. If no node is feasible, the certified branch and prune of
///       feasible_search.hpp either finds a feasible point — then the same rule on a grid over
///       the boxes it could not prune (the found point among the candidates) gives O_c — or proves
///       the workspace empty, or ends undecided at its budget (`emptiness` says which);
///   S4  rays from O_c over a (polar, azimuth) grid: polar phi_c = 0..180 deg with n_polar nodes,
///       azimuth theta_c = 0..360 deg with n_azimuth nodes (the last repeats the first); the
///       thesis's resolution is n_polar = 91, n_azimuth = 61 (section 3.3.3.3);
///   S6  along each ray the boundary radius rho is found: the constraints with a closed-form
///       boundary along a ray (3.3 spheres, 3.8 plane, 3.11 cylinder; 3.10 is constant at
///       constant orientation) are intersected exactly; the others (3.4, 3.7, det J sign) are
///       marched with step `march_step` (plus samples at 27, 9, 3 and 1 tolerances before a
///       leg-length limit, where the link directions turn like the square root of the distance to
///       the limit and a cone violation can hide in the last millimetres) and bisected to
///       `tolerance`;
///   S7  V1 = sum over directions of w rho^3 / 3 (the cone volume integral over the sphere of
///       directions, trapezoidal weights in polar and azimuth angle, sin(phi_c) Jacobian) in
///       place of the thesis's pyramids (same limit, second order).
/// Star-shapedness: the thesis's search keeps, along each ray, only the first exit, so it
/// measures the part of the region visible from O_c. The region is not star-shaped in general
/// (a ray may cross an inner sphere of (3.3), a cone limit or a collision and re-enter);
/// RayMode::all_crossings marches the whole ray up to the exit of the convex part (outer
/// spheres, z > 0, cylinder) and integrates every inside interval (gaps narrower than
/// march_step can be missed). monte_carlo_volume() is the independent check of both.

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "geometry/mechanism.hpp"
#include "loci/constraints.hpp"
#include "loci/feasible_search.hpp"

namespace pmloci::loci {

/// Which crossings of a ray count.
enum class RayMode {
  first_exit,     ///< the thesis (Conti et al.): rho = first boundary crossing from O_c
  all_crossings,  ///< every inside interval of the ray (non-star-shaped regions)
};

/// Resolution and tolerances of the ray search.
struct RaySearchOptions {
  int n_polar = 91;             ///< nodes of phi_c over [0, 180] deg (>= 3); thesis: 91
  int n_azimuth = 61;           ///< nodes of theta_c over [0, 360] deg, last = first (>= 4); thesis: 61
  double march_step = 0.02;     ///< radial step of the march for the non-closed-form constraints [m]
  double tolerance = 0.5e-3;    ///< width of the final bisection bracket [m]; rho has error <= tolerance/2
  RayMode mode = RayMode::first_exit;
  std::optional<Eigen::Vector3d> centre;  ///< O_c [m]; empty = step S3
  int centre_grid = 12;         ///< nodes per axis of the S3 box grid (>= 2)
  /// Budget of the certified search run when no node of the S3 grid is feasible.
  FeasibleSearchOptions search;
};

/// The workspace found by the ray search.
struct ConstantOrientationWorkspace {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< O_c [m]
  bool empty = true;   ///< true if no feasible centre was found (volume 0)
  /// How emptiness was established: not_empty (a feasible centre), proven_empty (rotation sign
  /// (3.10) violated, or every box of the certified search pruned), undecided (budget spent, or
  /// the given centre is infeasible).
  EmptinessStatus emptiness = EmptinessStatus::undecided;
  /// Boxes examined by the certified search (0 if the S3 grid found a feasible node).
  std::int64_t search_boxes = 0;
  int n_polar = 0, n_azimuth = 0;
  std::vector<double> polar, azimuth;  ///< ray angles [rad]
  /// First-exit radius of ray (i, j) at radius[i * n_azimuth + j] [m] (W_rho of S4).
  std::vector<double> radius;
  /// Constraint active at that boundary point (violated just outside it).
  std::vector<ConstraintKind> active;
  /// all_crossings: number of inside intervals of each ray (1 if the ray is star-shaped).
  std::vector<int> intervals;
  /// V1 [m^3] (S7).
  double volume = 0.0;
  /// Boundary points of the first exits counted per active constraint (distinct rays only).
  std::array<int, kConstraintKinds + 1> active_counts{};
  /// Rays with more than one inside interval (all_crossings only).
  int non_star_rays = 0;
  /// Number of constraint evaluations (cost measure).
  std::int64_t evaluations = 0;

  /// Boundary point of ray (i, j) [m].
  Eigen::Vector3d boundary_point(int i, int j) const;
};

/// V1 at orientation Q with the constraints `set` (section 3.3.3.2, steps S3-S7).
/// @throws std::invalid_argument on bad options (naming the field).
ConstantOrientationWorkspace constant_orientation_workspace(const geometry::Mechanism& m,
                                                            const Eigen::Matrix3d& Q,
                                                            const ConstraintSet& set,
                                                            const RaySearchOptions& options = {});

/// Bounding box [m] of the intersection of the outer spheres of (3.3) at Q, cut by z >= 0 when
/// z_floor is on; empty (lo > hi in some axis) if they do not intersect.
std::array<Eigen::Vector3d, 2> leg_length_bounding_box(const geometry::Mechanism& m,
                                                       const Eigen::Matrix3d& Q,
                                                       const ConstraintSet& set);

/// Monte Carlo estimate of the constrained workspace volume.
struct MonteCarloVolume {
  double volume = 0.0;          ///< [m^3]
  double standard_error = 0.0;  ///< one sigma [m^3]
  /// Volume of the points whose segment to `centre` stays inside (sampled every `visibility_step`):
  /// what a first-exit ray search from that centre can measure [m^3].
  double visible_volume = 0.0;
  std::int64_t samples = 0, inside = 0;
};

/// Uniform samples in leg_length_bounding_box(), membership by satisfies_constraints().
/// @param samples > 0; @param seed of std::mt19937_64; @param centre the ray centre for
/// visible_volume; @param visibility_step [m] > 0.
MonteCarloVolume monte_carlo_volume(const geometry::Mechanism& m, const Eigen::Matrix3d& Q,
                                    const ConstraintSet& set, std::int64_t samples,
                                    std::uint64_t seed, const Eigen::Vector3d& centre,
                                    double visibility_step);

/// Feasible interval of one generalised coordinate with the others fixed (Table 3.2's Delta q).
struct CoordinateRange {
  double lower = 0.0, upper = 0.0;  ///< [m] or [rad], absolute values of the coordinate
  ConstraintKind lower_active = ConstraintKind::none, upper_active = ConstraintKind::none;
  /// Half-width (upper - lower) / 2.
  double half_width() const { return 0.5 * (upper - lower); }
};

/// The six single-coordinate ranges around q0 = (x, y, z, phi, theta, psi) [m, rad]
/// (standard Euler angles (1.1), or modified (3.17) if `modified`): each coordinate is marched
/// from q0 with `length_step` [m] or `angle_step` [rad] up to +-1 m or +-pi and bisected to 1e-6
/// of the step. q0 must be feasible (else every range is [q0, q0] with active none).
std::array<CoordinateRange, 6> coordinate_ranges(const geometry::Mechanism& m,
                                                 const std::array<double, 6>& q0,
                                                 const ConstraintSet& set, bool modified,
                                                 double length_step = 0.01,
                                                 double angle_step = 0.02);

}  // namespace pmloci::loci
