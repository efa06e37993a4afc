#pragma once
/// \file type2_derivation.hpp
/// Exact expansion of the Type II determinants of both actuation cases, from the one templated
/// source of truth geometry::actuated_line_basis() run on exact polynomials.
///
/// det_basis is the determinant of the 6 x 6 matrix whose rows are the polynomial Plücker
/// vectors of the actuated lines (moments about C, rows in the order of actuated_joints()):
/// - case 1 (theta_i2, theta_i3 actuated): rows h_i = (s_ix, s_iy, 0), k = (0, 0, 1) through
///   P_i5; det(A1) = det_basis * prod_i (-sin Dth_i3 / rho_i) (eqs. (4.5), (4.10));
/// - case 2 (theta_i1, Dtheta_i3 actuated): rows u_i, s_i; det_basis = det(A2) (eq. (4.38)).
/// Variables: x, y, z [m], the (cos, sin) of the standard Euler angles (1.1), and for the
/// equilateral family b, r [m] and sqrt3.

#include <string>

#include "geometry/mechanism.hpp"
#include "geometry/units.hpp"
#include "symbolic/polynomial.hpp"

namespace pmloci::symbolic {

enum class ActuationCase { case1 = 1, case2 = 2 };

/// The legs of a derivation: symbolic (family) or exact rational (mechanism file).
struct SymbolicLeg {
  Polynomial base[3];
  Polynomial platform[3];
};

/// The three legs of the equilateral family with symbolic b, r (eqs. (A.2), (A.3)).
std::vector<SymbolicLeg> family_legs();

/// The actuated legs of a mechanism with exact rational coordinates. A file in the
/// `equilateral` shorthand (Mechanism::family set, legs unchanged) gives the family's points
/// exactly: family_legs() at b, r = exact_length() of the file's values, with sqrt3 the
/// algebraic number (eqs. (A.2), (A.3)). Otherwise each double [m] is replaced by the rational
/// value of its shortest round-trip decimal, so the decimals written in a file in metres
/// become exact; files in mm give the decimal / 1000 up to the double's shortest
/// representation.
/// @throws std::invalid_argument unless the mechanism has exactly 3 actuated legs.
std::vector<SymbolicLeg> mechanism_legs(const geometry::Mechanism& m);

/// Rational value of the shortest decimal that round-trips to `v`.
mpq_class exact_decimal(double v);
/// A length v [m] read from a file in `unit`: the shortest decimal x in that unit whose
/// conversion x * metres_per(unit) is v, as the exact rational x * metres_per(unit) (so 207 mm
/// is 207/1000 m although 207 * 0.001 is not 0.207 in double).
mpq_class exact_length(double v, geometry::LengthUnit unit);

/// det_basis of the given case for the given legs (see the file comment). Source: thesis,
/// eqs. (4.5), (4.30), (4.38); (A.10) is its case-1 form.
Polynomial type2_determinant(const std::vector<SymbolicLeg>& legs, ActuationCase c);

}  // namespace pmloci::symbolic
