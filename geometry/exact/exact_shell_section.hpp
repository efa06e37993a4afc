#pragma once
/// \file exact_shell_section.hpp
/// Exact z-sections of an intersection of spherical shells (thesis, sections 4.2.2 and 4.2.8:
/// the constant-orientation workspace bounded by the leg-length limits alone is the intersection
/// of the shells r_in,i <= |p - c_i| <= r_out,i, c_i = p_i0 - Q b_i) and their volume. The
/// topology is decided exactly with CGAL's circular kernel; only the area and volume are
/// computed in floating point, with explicit bounds. The API is CGAL-free.
///
/// Exactness. Every input double is taken as the rational it represents. The plane z cuts the
/// sphere (c, R) in the circle of centre (c_x, c_y) and RATIONAL squared radius
/// s = R^2 - (z - c_z)^2, built as a CGAL::Exact_circular_kernel_2 Circle_2 (Gmpq). Pairs of
/// circles are intersected by CGAL::intersection (Circular_arc_point_2 with coordinates
/// a + b sqrt(g) and multiplicity 1 or 2); the cut points of a circle are sorted exactly by the
/// key (half, x): the upper half y > c_y (with the rightmost point y = c_y, x > c_x) by
/// decreasing x, then the lower half by increasing x — the counter-clockwise order from angle 0.
/// Each open arc between consecutive cut points gets an interior witness point with
/// coordinates in Q(sqrt g) (the leftmost or rightmost point of the circle when the arc contains
/// it, else the point above or below a rational abscissa strictly between the end abscissae);
/// the witness lies on no other circle, so every other constraint is strictly satisfied or
/// strictly violated there, and the exact sign of A + B sqrt(g) decides which.
///
/// Rules for the degenerate cases (the region is the CLOSED set of points satisfying every
/// inequality; reported are the arcs of positive length of the boundary of its closure of the
/// interior, i.e. what bounds area):
/// - s_out < 0 for some sphere: the section is empty. s_out = 0 (the plane through a pole of an
///   outer sphere): the section is at most one point; area 0, no arcs (`point_section`).
/// - s_in <= 0: the inner sphere does not constrain the plane (a pole circle of radius 0 bounds
///   nothing); s_in > 0: an inner circle, the region is outside it.
/// - Identical circles (same rational centre and squared radius) of different legs or sides are
///   one circle, counted once (`coincident_circles` counts the extra copies); the arc is reported
///   under the smallest leg and `also_legs` lists the others. If one circle is both an outer and
///   an inner limit, the region lies on the circle: zero area, no arcs (`on_one_circle`).
/// - Tangencies (multiplicity 2) cut the circle like a crossing; an arc is kept iff its witness
///   satisfies every other constraint strictly. Consecutive kept arcs of one circle (across a
///   tangency point that does not limit it) are merged; a circle kept everywhere is one full
///   arc. Externally tangent disks give an isolated point: area 0, no arc. Three or more circles
///   through one point give one cut point (counted in `multiple_points`).
///
/// Arc convention (as loci::SectionArc): angles `from` in [0, 2 pi), `to` in (from, from + 2 pi]
/// [rad] about the circle's centre, counter-clockwise from `from` to `to`; outer arcs are
/// travelled counter-clockwise (start = angle `from`), inner arcs clockwise (start = angle
/// `to`), so the region is on the left.
///
/// Area (Green's theorem, 1/2 (x dy - y dx) per arc, in coordinates relative to the first
/// circle's centre): an outer arc adds 1/2 [s dtheta + c_x (Q_y - P_y) - c_y (Q_x - P_x)] with P,
/// Q its counter-clockwise ends, an inner arc subtracts it. `area` is this sum in double (ends
/// rounded from the exact points, dtheta from atan2). Bound: the same sum is evaluated in
/// interval arithmetic (CGAL::Interval_nt, directed rounding) from CGAL's to_interval
/// enclosures of the exact ends, of s and of the centres; each end's angle is enclosed by atan2
/// at the corners of its coordinate box (a box far from the centre, so the extreme angles are at
/// corners), widened by 8 eps |theta| (>= 4 ulp; assumption: libm's atan2 errs by less than
/// 4 ulp) and clamped to the exact half [0, pi] or [pi, 2 pi]; pi is enclosed by
/// [M_PI, nextafter(M_PI, 4)]. The
/// enclosure [area_lower, area_upper] (clamped at 0) contains the exact area and
/// `area_bound` = max(area - area_lower, area_upper - area) bounds |area - exact area|.
///
/// Units: whatever the input uses (pmloci passes metres); areas in its square, volumes in its cube.

#include <vector>

#include <Eigen/Core>

namespace pmloci::geometry::exact {

/// One spherical shell r_in <= |p - centre| <= r_out (0 <= r_in <= r_out, r_out > 0). Every
/// double is an exact rational.
struct ShellSphere {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double r_in = 0.0;
  double r_out = 0.0;
};

/// A boundary arc of positive length of an exact z-section.
struct ExactSectionArc {
  int leg = 0;                 ///< index of the shell (the smallest one sharing this circle)
  bool outer = true;           ///< true: an outer sphere (region inside), false: an inner one
  std::vector<int> also_legs;  ///< other shells with the identical circle (same side)
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< rounded from the exact centre
  double radius = 0.0;         ///< sqrt of the exact squared radius, rounded
  double from = 0.0, to = 0.0; ///< counter-clockwise angles [rad], see the file comment
  bool full_circle = false;    ///< the whole circle (to - from = 2 pi)
  /// Ends in the direction of travel (region on the left), rounded from the exact points
  /// (for a full circle: the point at angle `from`, twice).
  Eigen::Vector2d start = Eigen::Vector2d::Zero(), end = Eigen::Vector2d::Zero();
};

/// An exact z-section of the intersection of shells.
struct ExactShellSection {
  double z = 0.0;
  std::vector<ExactSectionArc> arcs;
  double area = 0.0;        ///< Green's theorem in double
  double area_bound = 0.0;  ///< |area - exact area| <= area_bound (see the file comment)
  double area_lower = 0.0, area_upper = 0.0;  ///< enclosure of the exact area
  // Topology (all decided exactly).
  int circles = 0;             ///< distinct constraint circles in the plane
  int coincident_circles = 0;  ///< extra copies of identical circles (merged)
  int cut_points = 0;          ///< distinct intersection points of distinct circles
  int tangent_points = 0;      ///< of these, points of tangency (multiplicity 2) of some pair
  int multiple_points = 0;     ///< points on three or more distinct circles
  int vertices = 0;            ///< distinct boundary points where kept arcs end or touch
  int pinch_vertices = 0;      ///< vertices shared by more than two arc ends (degree > 2)
  int loops = 0;               ///< connected components of the boundary (= closed loops when
                               ///< pinch_vertices == 0)
  bool empty = true;           ///< the region has no interior (area exactly 0)
  bool point_section = false;  ///< the plane passes through the pole of an outer sphere
  bool on_one_circle = false;  ///< one circle is both an outer and an inner limit
};

/// The exact z-section of the intersection of the shells at height z.
/// Source: thesis 4.2.2/4.2.8 (intersection of the shells cut by a plane); rules in the file
/// comment. @param shells at least one shell, finite, 0 <= r_in <= r_out, r_out > 0 [length].
/// @param z the plane's height, finite [length]. @return the arcs, topology and area.
/// @throws std::invalid_argument on a non-finite value, r_out <= 0, r_in < 0 or r_in > r_out.
ExactShellSection exact_shell_section(const std::vector<ShellSphere>& shells, double z);

/// Heights in [z_lo, z_hi] where the topology of the section can change: the poles
/// c_z +- r of every sphere and the real roots of the tangency conditions of every pair of
/// circles of different shells, |c_i - c_j|_xy^2 = (r_i(z) +- r_j(z))^2, i.e. the quartic
/// (d^2 - s_i(z) - s_j(z))^2 - 4 s_i(z) s_j(z) = 0 (concentric pairs: s_i(z) = s_j(z)) of
/// geometry/detail/section_integration.hpp, with exact coefficients rounded once, roots by
/// geometry::real_roots_in_interval (sign changes: a pair of circles that touch at one height
/// only, a root of even multiplicity, does not change the area's smoothness). Sorted, unique.
/// @param shells as exact_shell_section [length]. @param z_lo, z_hi the range [length].
std::vector<double> section_event_heights(const std::vector<ShellSphere>& shells, double z_lo,
                                          double z_hi);

/// Volume of the intersection of the shells [length^3] with its error budget.
struct ExactShellVolume {
  double volume = 0.0;
  double quadrature_estimate = 0.0;  ///< sum of |K15 - G7| over the accepted intervals
  double rounding_bound = 0.0;       ///< sum over intervals of half-width * sum w_k area_bound_k
  double error_bound = 0.0;          ///< quadrature_estimate + rounding_bound
  int sections = 0;                  ///< exact sections evaluated
  int pieces = 0;                    ///< intervals between event heights
  double z_min = 0.0, z_max = 0.0;   ///< integration range
  bool converged = true;             ///< false: the evaluation budget ran out (see ShellVolume)
};

/// Integrates the exact section area over z: [z_min, z_max] (the common range of the outer
/// spheres, above z_floor) is split at every section_event_heights() value, so the area is smooth
/// on each piece, and each piece is integrated by adaptive Gauss-Kronrod (7-15) bisection with
/// the error budget proportional to length. Note that |K15 - G7| is an estimate (conservative for
/// smooth integrands), not a proof; the rounding part bounds the effect of the section areas'
/// rounding (the few-ulp rounding of the quadrature sums themselves is not included).
/// @param shells as exact_shell_section. @param tolerance target of quadrature_estimate, finite
/// > 0 [length^3]. @param z_floor lower limit of z (-infinity for none) [length].
/// @throws std::invalid_argument on bad shells, tolerance or a NaN z_floor.
ExactShellVolume exact_shell_volume(const std::vector<ShellSphere>& shells, double tolerance,
                                    double z_floor);

}  // namespace pmloci::geometry::exact
