#pragma once
/// \file exact_line.hpp
/// Exact Plücker lines over the rationals (CGAL::Gmpq), with the homogeneous points and planes
/// that witness their incidences. Source: thesis, section 4.2.3, eq. (4.11): a line is
/// L = [d; m] with direction d and moment m = a x d about the origin O of the fixed frame R, for
/// any point a of the line.
///
/// Conventions used throughout geometry/exact:
/// - Reciprocal product (Klein form) of two 6-vectors: Omega(L1, L2) = d1 . m2 + d2 . m1. A
///   6-vector is a line iff it is non-zero and d . m = 0 (the Klein quadric); two lines meet (or
///   are parallel, i.e. meet at infinity) iff Omega(L1, L2) = 0.
/// - Lines at infinity (d = 0, m != 0) are valid lines; they appear as witnesses (e.g. the line
///   shared by two parallel planes).
/// - Points are homogeneous, X = (x, w): the finite point x / w when w != 0, the point at infinity
///   in direction x when w = 0. Planes are (n, n0): the points with n . x + n0 w = 0; the plane
///   at infinity is n = 0.
/// - Every value is exact: lines, points and planes are defined up to a non-zero rational factor,
///   and the predicates below are exact.

#include <CGAL/Gmpq.h>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross(), used by plucker_line.hpp
#include <vector>

#include "geometry/mechanism.hpp"
#include "geometry/plucker_line.hpp"

namespace pmloci::geometry::exact {

/// Exact rational number (GMP).
using Rational = CGAL::Gmpq;
/// Exact 3-vector.
using ExactVector3 = Eigen::Matrix<Rational, 3, 1>;
/// Exact 3 x 3 matrix (e.g. a rational rotation).
using ExactMatrix3 = Eigen::Matrix<Rational, 3, 3>;
/// Exact Plücker line [direction; moment about O] (eq. (4.11)).
using ExactLine = PluckerLineT<Rational>;

/// A homogeneous point (x, w); see the file comment.
struct ExactPoint {
  ExactVector3 xyz = ExactVector3::Zero();
  Rational w = 1;

  /// The finite point x.
  static ExactPoint finite(const ExactVector3& x) { return ExactPoint{x, Rational(1)}; }
  /// The point at infinity in direction d.
  static ExactPoint at_infinity(const ExactVector3& d) { return ExactPoint{d, Rational(0)}; }
  bool is_finite() const { return w != 0; }
  /// Cartesian coordinates x / w. @throws std::invalid_argument for a point at infinity.
  ExactVector3 cartesian() const;
};

/// A plane (n, n0): the points X = (x, w) with n . x + n0 w = 0; see the file comment.
struct ExactPlane {
  ExactVector3 normal = ExactVector3::Zero();
  Rational offset = 0;
};

/// A linear complex of lines, given by its screw (s, s0): the lines L with
/// Omega(L, [s; s0]) = L.d . s0 + L.m . s = 0. Its pitch is s . s0 / s . s and its axis has
/// direction s and moment s0 - pitch s (Ball's screw theory). When the lines are the actuated
/// lines of a manipulator, (omega, v) = (s, s0) is the twist the platform can perform with the
/// actuators locked (angular velocity omega, velocity v of the point at O): it is reciprocal to
/// every line, d . v + m . omega = 0 (thesis, section 4.2.4.5, "mouvement de vissage").
struct ExactScrew {
  ExactVector3 s = ExactVector3::Zero();
  ExactVector3 s0 = ExactVector3::Zero();

  /// The screw's 6 coordinates [s; s0] read as a Plücker vector (a line iff s . s0 = 0).
  ExactLine as_line() const { return ExactLine{s, s0}; }
};

/// Exact copy of a double vector (each double is an exact binary rational).
ExactVector3 to_exact(const Eigen::Vector3d& v);
/// Exact copy of a double matrix.
ExactMatrix3 to_exact(const Eigen::Matrix3d& m);
/// Nearest-double approximation of an exact line (to within one unit in the last place).
PluckerLine to_double(const ExactLine& line);
/// Nearest-double approximation of a rational.
double to_double(const Rational& q);

/// Line through two distinct points (finite or at infinity): L = X ^ Y,
/// d = w_x y - w_y x, m = x x y. @throws std::invalid_argument if the points coincide.
ExactLine line_through_points(const ExactPoint& a, const ExactPoint& b);
/// Line through the finite points a != b. @throws std::invalid_argument if a == b.
ExactLine line_through_points(const ExactVector3& a, const ExactVector3& b);
/// Line through the finite point a with direction d != 0 (eq. (4.11)).
/// @throws std::invalid_argument if d = 0.
ExactLine line_through(const ExactVector3& a, const ExactVector3& d);

/// Omega(a, b) = a.d . b.m + b.d . a.m (see the file comment).
Rational reciprocal_product(const ExactLine& a, const ExactLine& b);
/// True iff `l` is a line: non-zero with l.d . l.m = 0.
bool is_line(const ExactLine& l);
/// True iff the two 6-vectors are non-zero multiples of each other (the same line).
bool same_line(const ExactLine& a, const ExactLine& b);
/// True iff the two homogeneous points are the same point.
bool same_point(const ExactPoint& a, const ExactPoint& b);
/// True iff the two planes are the same plane.
bool same_plane(const ExactPlane& a, const ExactPlane& b);
/// True iff the lines meet (intersect or are parallel): Omega(a, b) = 0.
bool lines_meet(const ExactLine& a, const ExactLine& b);
/// True iff point `x` lies on line `l`.
bool contains(const ExactLine& l, const ExactPoint& x);
/// True iff plane `p` contains line `l`.
bool contains(const ExactPlane& p, const ExactLine& l);
/// True iff plane `p` contains point `x`.
bool contains(const ExactPlane& p, const ExactPoint& x);

/// Common point of two distinct lines that meet. @throws std::invalid_argument otherwise.
ExactPoint meet(const ExactLine& a, const ExactLine& b);
/// Common plane of two distinct lines that meet. @throws std::invalid_argument otherwise.
ExactPlane join(const ExactLine& a, const ExactLine& b);
/// Plane through line `l` and point `x` not on it. @throws std::invalid_argument if x is on l.
ExactPlane plane_through(const ExactLine& l, const ExactPoint& x);
/// Common line of two distinct planes. @throws std::invalid_argument if they coincide.
ExactLine meet(const ExactPlane& a, const ExactPlane& b);
/// Common point of a line and a plane not containing it.
/// @throws std::invalid_argument if the plane contains the line.
ExactPoint meet(const ExactLine& l, const ExactPlane& p);

/// The same line scaled by a positive rational so that its coordinates are coprime integers
/// (a canonical, readable representative; the orientation is kept).
ExactLine normalized(const ExactLine& l);
/// The same point scaled to coprime integer coordinates, with w >= 0 (and the first non-zero
/// coordinate positive when w = 0).
ExactPoint normalized(const ExactPoint& x);
/// The same plane scaled to coprime integer coordinates, first non-zero coordinate positive.
ExactPlane normalized(const ExactPlane& p);

/// The polynomial Plücker basis of the actuated lines (actuated_line_basis.hpp) evaluated
/// exactly: the mechanism's double coordinates are converted exactly, p and Q are used as given
/// (Q need not be orthogonal), and the moments are taken about O (eq. (4.11); the basis of
/// actuated_line_basis() has moments about C: m_O = m_C + p x d). Rows in the order of
/// actuated_joints().
/// @param p position of C [m], fixed frame; @param Q rotation R_p -> R.
/// @throws std::invalid_argument for an actuation without polynomial basis.
std::vector<ExactLine> exact_actuated_line_basis(const Mechanism& m, const ExactVector3& p,
                                                 const ExactMatrix3& Q);

}  // namespace pmloci::geometry::exact
