#pragma once
/// \file shell_workspace.hpp
/// Constant-orientation workspace bounded by the leg-length limits alone (thesis, sections
/// 4.2.2 and 4.2.8, Gosselin's method): at orientation Q, leg i reaches p iff
/// r_in,i <= |p - c_i| <= r_out,i with c_i = p_i0 - Q b_i, r_in = max(l5 - l2 + xi1, |l5 - l1|)
/// ((3.3) and the folded limit of (2.8)) and r_out = l5 + l1 - xi2 ((3.3)). The region is the
/// intersection of these spherical shells; every leg counts, passive legs included.
///
/// z-sections are intersections of annuli, computed as exact circular arcs (floating point):
/// each circle is split at its intersections with the others (tangency points included, as
/// double cuts) and an arc belongs to the boundary iff its midpoint satisfies every other
/// constraint. The area follows from Green's theorem on the arcs (closed form per arc), and the
/// volume from adaptive Gauss-Kronrod (7-15) integration of the area over z, split at the poles
/// of every sphere and at the heights where the traces of two spheres are tangent (where the
/// area has a kink; geometry/detail/section_integration.hpp). The exact counterpart, with the
/// topology decided in rational arithmetic and a rounding bound on every area, is
/// geometry/exact/exact_shell_section.hpp.

#include <vector>

#include <Eigen/Core>

#include "geometry/mechanism.hpp"

namespace pmloci::loci {

/// The shell of one leg [m].
struct LegShell {
  Eigen::Vector3d centre;
  double r_in = 0.0;
  double r_out = 0.0;
};

/// The shells of every leg at orientation Q (see the file comment).
std::vector<LegShell> leg_shells(const geometry::Mechanism& m, const Eigen::Matrix3d& Q);

/// A boundary arc of a z-section: circle (centre, radius) from angle `from` to `to` [rad],
/// counter-clockwise when `outer` (an outer sphere) and clockwise otherwise.
struct SectionArc {
  Eigen::Vector2d centre;
  double radius = 0.0;
  double from = 0.0, to = 0.0;
  bool outer = true;
  int leg = 0;
};

/// A z-section of the shell workspace: its boundary arcs and its area [m^2].
struct ShellSection {
  double z = 0.0;
  std::vector<SectionArc> arcs;
  double area = 0.0;
};

/// The section at height z [m]. Source: the intersection of the annuli cut by the plane.
ShellSection shell_section(const std::vector<LegShell>& shells, double z);

/// Volume of the shell workspace [m^3] with the integrator's error estimate.
struct ShellVolume {
  double volume = 0.0;
  double error_estimate = 0.0;  ///< sum of |G7 - K15| over the accepted intervals [m^3]
  int sections = 0;             ///< number of section areas evaluated
  double z_min = 0.0, z_max = 0.0;
  /// false: the evaluation budget (geometry/detail/section_integration.hpp) ran out before the
  /// tolerance was met; volume and error_estimate are then the stated, unconverged result.
  bool converged = true;
};

/// Integrates the section area over z. @param tolerance absolute target on the error estimate
/// [m^3], > 0; intervals whose estimate is at the rounding noise of the area (relative 1e-13)
/// are accepted whatever the tolerance, so that the work is bounded for regions of any size. @param z_floor lower bound on z (e.g. 0 for the constraint z > 0 of (3.8)); use
/// -infinity for none.
ShellVolume shell_volume(const std::vector<LegShell>& shells, double tolerance, double z_floor);

/// True iff p satisfies every shell (the oracle of the IK, up to floating point).
bool in_shells(const std::vector<LegShell>& shells, const Eigen::Vector3d& p);

}  // namespace pmloci::loci
