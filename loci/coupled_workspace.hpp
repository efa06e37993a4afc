#pragma once
/// \file coupled_workspace.hpp
/// The workspace at constant (x, y, psi) with coupled translation and rotation of the thesis's
/// section 3.4 (V2): the set of (z, phi, theta) reachable at fixed x, y and yaw psi with the
/// modified Euler angles (3.17), Q = Rz(phi) Ry(theta) Rz(psi - phi), drawn in cylindrical
/// coordinates (polar angle phi, polar radius theta, height z). Algorithm of 3.4.3.1:
///   Phase I   S1 a z grid (n_z + 1 nodes on [0, z_f], z_f = max(l_i1 + l_i5) (3.20)) is tested at
///             theta = 0; z_c = the mean height of the feasible nodes, snapped to the grid;
///             S3-S7 from z_c upwards in steps z_f / n_z: in each plane, n_phi radial lines from
///             the section centre (X_c, Y_c) in the (X, Y) = (theta cos phi, theta sin phi) plane
///             are marched with step theta_max / n_theta and bisected to `tolerance` until a
///             constraint is violated; the centroid of the section polygon is the next centre;
///             stops when the centre itself is infeasible (the section degenerates to a point).
///   Phase II  S8-S13 the same downwards from z_c - z_f / n_z until z < 0 or degeneration.
///   Phase III S14-S15 the boundary matrices W_phi, W_theta (N_z x n_phi) and X, Y, Z.
/// Constraints (section 3.4.2): (3.3), (3.4), (3.7), (3.8) and det J with the sign it has at the
/// reference pose (x, y, z_c, theta = 0, psi) (ERRATA: "same sign as at a reference pose");
/// (3.18) psi - phi > 0 is not applied (ERRATA).
/// V2 [m rad^2] by (3.21): sum over consecutive planes and sectors of
/// 1/2 (z_f / n_z) theta_j theta_{j+1} sin(2 pi / n_phi), theta_j the mean of the two planes'
/// radii on line j, the radii measured from each section's centre; a degenerate end plane counts
/// as radius 0. volume_polygon integrates the exact polygon areas (shoelace) over z by the
/// trapezoidal rule, an independent check.

#include <array>
#include <cmath>
#include <vector>

#include "geometry/mechanism.hpp"
#include "loci/constraints.hpp"

namespace pmloci::loci {

/// Resolution of the coupled-workspace algorithm (thesis, section 3.4.4: n_phi = 61,
/// n_theta = 60, n_z = 150).
struct CoupledOptions {
  int n_phi = 61;                 ///< radial lines per plane (>= 3)
  int n_z = 150;                  ///< plane spacing z_f / n_z (>= 2)
  int n_theta = 60;               ///< march step theta_max / n_theta (>= 1)
  double theta_max = M_PI / 2;    ///< largest radius searched [rad], in (0, pi)
  double tolerance = 1e-4;        ///< bisection bracket width [rad]
  double z_f = 0.0;               ///< [m]; 0 = max(l_i1 + l_i5) (3.20)
  /// Apply det J sign (3.19)/(4.25) (the thesis does); the other constraints are always on.
  /// Decided by constraints.det_j_decider (certified; empty = the interval filter).
  bool det_j_sign = true;
  /// Extra constraints (e.g. (3.10) and (3.11), off in the thesis's S4).
  ConstraintSet constraints = ConstraintSet::mechanical();
};

/// One constant-z section: the boundary points on the n_phi radial lines.
struct CoupledSection {
  double z = 0.0;                          ///< [m]
  double centre_x = 0.0, centre_y = 0.0;   ///< section centre (X_c, Y_c) [rad]
  std::vector<double> radius;              ///< distance from the centre along line j [rad]
  std::vector<double> phi, theta;          ///< W_phi, W_theta: modified Euler angles [rad]
  std::vector<ConstraintKind> active;      ///< constraint violated just outside each point
  double area = 0.0;                       ///< polygon area [rad^2]
};

/// The coupled workspace at (x, y, psi).
struct CoupledWorkspace {
  double x = 0.0, y = 0.0, psi = 0.0;  ///< [m], [rad]
  double z_f = 0.0, dz = 0.0;           ///< (3.20) and the plane spacing z_f / n_z [m]
  double z_c = 0.0;                     ///< S1 centre height [m]
  bool empty = true;                    ///< no feasible z at theta = 0
  double reference_det_sign = 0.0;      ///< sign of det J at (x, y, z_c, theta = 0, psi)
  /// The certified decision of sign(det J) at the reference pose (det_j_decision.hpp).
  DetJDecision::Status reference_status = DetJDecision::Status::undecided;
  /// True if det J = 0 at the reference pose, proven (e.g. psi = 0 with a parallel platform: the
  /// singularity (3.10)), or its sign is undecided or undefined there; the det J sign constraint
  /// is then not applied (reference_status says which).
  bool reference_singular = false;
  /// Poses at which the sign of det J was undecided (counted as outside).
  long long undecided_det_j = 0;
  /// Sections in increasing z (z_min = sections.front().z, z_max = sections.back().z) [m].
  std::vector<CoupledSection> sections;
  bool top_degenerate = false, bottom_degenerate = false;  ///< end planes reduced to a point
  double volume = 0.0;          ///< V2 by (3.21) [m rad^2]
  double volume_polygon = 0.0;  ///< trapezoidal integral of the polygon areas [m rad^2]
  double max_theta = 0.0;       ///< largest tilt theta on the boundary [rad]
  double z_min = 0.0, z_max = 0.0;  ///< extent [m], including degenerate end planes
  std::array<int, kConstraintKinds + 1> active_counts{};
  long long evaluations = 0;
};

/// V2 and its surface at (x, y, psi) [m, m, rad] (section 3.4.3.1, eq. (3.21)).
/// @throws std::invalid_argument on bad options, or if det J sign is on and the mechanism does
/// not have 6 actuated joints.
CoupledWorkspace coupled_workspace(const geometry::Mechanism& m, double x, double y, double psi,
                                   const CoupledOptions& options = {});

}  // namespace pmloci::loci
