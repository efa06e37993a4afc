#pragma once
/// \file type2_locus.hpp
/// Type II (parallel) singularity loci of the two actuation cases as fast polynomial
/// evaluators: the generated kernels loci/generated/type2_family.gen.hpp for the equilateral
/// family (symbolic b, r; any design of the family without regeneration), or a coefficient table
/// derived for an arbitrary mechanism by `pmloci derive` (LocusTable).
///
/// Both evaluate det_basis, the determinant of the polynomial Plücker basis of the actuated lines
/// (geometry/actuated_line_basis.hpp). Relation to the Jacobians of geometry/jacobians.hpp:
/// case 1: det(A1) = det_basis * prod_i (-sin Dth_i3 / rho_i); case 2: det(A2) = det_basis.
/// Lengths in metres, orientation by the standard Euler angles (1.1) or a rotation matrix.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "geometry/inverse_kinematics.hpp"
#include "geometry/mechanism.hpp"
#include "geometry/pose.hpp"

namespace pmloci::loci {

enum class ActuationCase { case1 = 1, case2 = 2 };

/// (cos, sin) of the standard Euler angles (1.1) of a rotation matrix.
struct EulerCosSin {
  double cphi, sphi, ctheta, stheta, cpsi, spsi;
};
/// From a rotation matrix (through euler_from_rotation()).
EulerCosSin euler_cos_sin(const Eigen::Matrix3d& Q);

/// A polynomial in (x, y, z) with double coefficients: the locus at one orientation.
struct XyzPolynomial {
  std::vector<std::array<int, 3>> exponents;
  std::vector<double> coefficients;
  double operator()(double x, double y, double z) const;
};

/// Coefficient table of det_basis for one case: each term is a rational coefficient times a
/// monomial in (x, y, z, cphi, sphi, ctheta, stheta, cpsi, spsi); produced by `pmloci derive`.
struct LocusTable {
  struct Term {
    std::array<int, 9> exponents;  ///< x, y, z, cphi, sphi, ctheta, stheta, cpsi, spsi
    std::string rational;          ///< exact value "p/q"
    double value;                  ///< its double
  };
  /// A factor of the content of det_basis (the gcd of its (x, y, z) coefficients over the
  /// trigonometric ring with c^2 + s^2 = 1, derived by `pmloci derive`): terms in the trig
  /// variables only (exponents of x, y, z are 0), with its multiplicity. Where a factor vanishes
  /// the table vanishes for every position (e.g. (Q n)_z = 0: the platform attachment plane
  /// is vertical, n its normal in the platform frame).
  struct Factor {
    std::vector<Term> terms;
    int multiplicity = 1;
    std::string text;  ///< CAS text of the factor
  };
  /// Attachment points of an actuated leg (base p_i0 in the fixed frame, platform b_i in the
  /// platform frame) [m]: the geometry the table was derived from.
  struct Leg {
    Eigen::Vector3d base = Eigen::Vector3d::Zero();
    Eigen::Vector3d platform = Eigen::Vector3d::Zero();
  };
  ActuationCase actuation = ActuationCase::case1;
  std::vector<Term> terms;
  /// The non-constant content factors (empty: the content is a number, or the table predates
  /// them).
  std::vector<Factor> content_factors;
  /// The three actuated legs (empty for tables written before they were recorded): with them
  /// det_basis() evaluates the structured basis determinant directly.
  std::vector<Leg> legs;
};

/// Reads the table of case `c` from a `pmloci derive` output (DIR/<name>.loci.json: keys "case1",
/// "case2", each {"case", "variables", "terms": [{"exponents": [9 ints], "rational": "p/q",
/// "value": d}], optionally "content_factors": [{"factor": text, "multiplicity": n, "terms":
/// [terms as above]}] and "legs": [{"base": [3 numbers], "platform": [3 numbers]}] [m]}).
/// @throws std::invalid_argument naming the file and the offending field.
LocusTable load_locus_table(const std::string& path, ActuationCase c);

struct Conic5a;
struct LocusVanishing;
class Type2Locus;
Conic5a conic_5a(const Type2Locus& case1, const Eigen::Matrix3d& Q);
LocusVanishing locus_vanishing(const Type2Locus& locus, const Eigen::Matrix3d& Q);

class Type2Locus {
 public:
  /// Generated kernels for a mechanism of the equilateral family (Mechanism::family set).
  /// @throws std::invalid_argument if the mechanism is not of the family.
  static Type2Locus family(const geometry::Mechanism& m, ActuationCase c);
  /// Runtime evaluator of a derived table.
  static Type2Locus from_table(const LocusTable& table);

  ActuationCase actuation() const { return case_; }
  /// det_basis at a pose: the determinant of the structured 6 x 6 line basis evaluated
  /// directly from Q and p (no Euler angles, no trigonometric functions; the legs of the family
  /// member or of the table), or the table's polynomial for a table without legs.
  double det_basis(const geometry::Pose& pose) const;
  /// det_basis from the coefficient polynomial (the generated kernels or the table terms) at
  /// the Euler (cos, sin) of pose.Q: the reference det_basis() is checked against.
  double det_basis_polynomial(const geometry::Pose& pose) const;
  /// The attachment points the locus is evaluated with (family: from b, r; table: its legs).
  const std::vector<LocusTable::Leg>& legs() const { return legs_; }
  /// The locus polynomial in (x, y, z) at a fixed orientation (double coefficients).
  XyzPolynomial at_orientation(const Eigen::Matrix3d& Q) const;

 private:
  friend Conic5a conic_5a(const Type2Locus& case1, const Eigen::Matrix3d& Q);

  friend LocusVanishing locus_vanishing(const Type2Locus& locus, const Eigen::Matrix3d& Q);

  ActuationCase case_ = ActuationCase::case1;
  bool family_ = false;
  double b_ = 0.0, r_ = 0.0;
  LocusTable table_;
  std::vector<LocusTable::Leg> legs_;
};

/// Determinant of the 6 x 6 actuated-line basis of geometry/actuated_line_basis.hpp (rows in
/// the order of actuated_joints(); case 1: h_i = (s_ix, s_iy, 0), k = (0, 0, 1) through P_i5;
/// case 2: u_i = (s_iy, -s_ix, 0), s_i; moments about C), s_i = p + Q b_i - p_i0, evaluated in
/// closed form from its structure, branch-free: case 1 = -[(Q b_2 - Q b_1) x (Q b_3 - Q b_1)]_z
/// * det[s_ix, s_iy, (Q b_i x s_i)_z] (the platform-plane factor times the conic); case 2 by
/// the generalised Laplace expansion along the three u rows (10 terms). Source: eqs. (4.5),
/// (4.12), (4.30).
/// @param legs exactly 3 legs [m]; @param p [m]; @param Q rotation.
double line_basis_determinant(const std::vector<LocusTable::Leg>& legs, ActuationCase c,
                              const Eigen::Vector3d& p, const Eigen::Matrix3d& Q);

/// Absolute uncertainty of each (cos, sin) of the Euler angles of a rotation given in double,
/// with which the content factors and coefficients are enclosed by locus_vanishing(): the
/// entries of a double rotation matrix carry ~1e-16, the angle extraction and libm's cos, sin a
/// few ulp each.
inline constexpr double kOrientationUncertainty = 1e-15;

/// Whether the locus polynomial vanishes identically (every position Type II singular) at an
/// orientation, decided from the derived factors with certified enclosures (midpoint-radius
/// arithmetic with every rounding error bounded, inputs widened by kOrientationUncertainty).
struct LocusVanishing {
  /// True iff some content factor or every coefficient of det_basis at Q has an enclosure that
  /// contains 0: the locus vanishes identically to within the precision of the orientation.
  /// False is a proof: some coefficient is non-zero at every orientation within the
  /// uncertainty.
  bool identically_zero = false;
  /// Index into the content factors of the first one whose enclosure contains 0 (-1: none).
  int vanishing_factor = -1;
  /// Text of that factor, or "every coefficient" when only the coefficients vanish.
  std::string reason;
};
/// See LocusVanishing. Content factors: for the family kernels the generated content kernel
/// (case 1: -(27/8) b^3 r cos theta cos psi); for a table its content_factors.
LocusVanishing locus_vanishing(const Type2Locus& locus, const Eigen::Matrix3d& Q);
/// locus_vanishing(locus, Q).identically_zero.
bool is_identically_singular(const Type2Locus& locus, const Eigen::Matrix3d& Q);

/// type2_locus(m, case1) / (m, case2): the family kernels when `m` is of the family.
Type2Locus type2_locus_case1(const geometry::Mechanism& m);
Type2Locus type2_locus_case2(const geometry::Mechanism& m);

/// The conic of condition 5a (case 1) at one orientation, E1 x^2 + E2 y^2 + E3 xy + E4 x + E5 y
/// + E6 = 0 (eqs. (4.16), (A.12)), and its classification (eq. (4.18) and the degenerate cases).
struct Conic5a {
  /// E1..E6 as classified (lengths in m, so E1..E3 : E4, E5 : E6 scale as m^-2 : m^-1 : 1):
  /// conic_5a(m, Q) gives those of the generated conic kernel (coprime-integer normalisation,
  /// content factor divided out); a derived table gives those of the collapsed det_basis, which
  /// carry the content factor (for every geometry tried, a constant times cos theta cos psi).
  /// A common factor changes neither the type nor delta_normalised, centre, semi_axes or axes.
  double E[6];
  /// delta = E1 E2 - E3^2 / 4 (eq. (4.18)) of the coefficients normalised so that E1 = 1 (the
  /// normalisation under which delta = 1 for the parallel platform; NaN if E1 = 0), and
  /// unnormalised (scales as the square of the E_i).
  double delta_normalised = 0.0, delta = 0.0;
  /// det of the 3 x 3 symmetric matrix of the conic: 0 for degenerate conics.
  double discriminant3 = 0.0;
  std::string type;  ///< ellipse, parabola, hyperbola, circle, point, line pair, parallel lines,
                     ///< empty, whole plane
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< when delta != 0 [m]
  Eigen::Vector2d semi_axes = Eigen::Vector2d::Zero();  ///< ellipse/hyperbola [m]
  /// Columns: unit axis directions, in ascending order of the eigenvalues of
  /// [[E1, E3/2], [E3/2, E2]] (semi_axes in the same order; a negative common factor of the E_i
  /// reverses the order).
  Eigen::Matrix2d axes = Eigen::Matrix2d::Identity();
};

/// Relative tolerance of the conic classification: a combination of degree n in the E_i (delta:
/// n = 2, discriminant3: n = 3, E1 - E2 and E3 of the circle test: n = 1) counts as zero below
/// this times (max |E_i|)^n.
inline constexpr double kConicRelativeTolerance = 1e-12;

/// The E1..E6 of (4.16) read off a case-1 locus polynomial at one orientation
/// (Type2Locus::at_orientation of the family kernels or of a derived table); duplicate
/// monomials are summed. @throws std::invalid_argument unless f is of degree <= 2 in (x, y) and
/// free of z, naming the offending monomial.
std::array<double, 6> conic_coefficients(const XyzPolynomial& f);

/// Classification of the conic E1 x^2 + E2 y^2 + E3 xy + E4 x + E5 y + E6 = 0 of (4.16) for any
/// mechanism: delta of (4.18) (sign: elliptic > 0, parabolic = 0, hyperbolic < 0, relative to
/// kConicRelativeTolerance), discriminant3 for the degenerate cases, and for delta != 0 the
/// centre (solution of the 2 x 2 linear system of the gradient), the principal axes
/// (eigenvectors of [[E1, E3/2], [E3/2, E2]]) and the semi-axes sqrt(|f / lambda_i|), f the
/// value at the centre. All E_i = 0: "whole plane". Lengths in metres when the E_i are SI.
/// @param E E1..E6 in the order of (4.16).
Conic5a classify_conic(const std::array<double, 6>& E);

/// The 5a conic of a family mechanism at orientation Q: classify_conic() of the generated conic
/// kernel (4.16)/(A.12) (content factor cos theta cos psi divided out, so it is defined at
/// Q_zz = 0 too). @throws std::invalid_argument if the mechanism is not of the family.
Conic5a conic_5a(const geometry::Mechanism& m, const Eigen::Matrix3d& Q);

/// Relative size below which the coefficients of the conic collapsed from a derived table count
/// as rounding noise: every |E_i| <= this times sum_k |term_k| of the table terms that add up to
/// E_i at the orientation (they cancel: every position is Type II singular there).
inline constexpr double kConicVanishingRelative = 1e-9;

/// The 5a conic of any case-1 locus at orientation Q: for the family kernels, conic_5a(m, Q)
/// of that member; for a derived table (any mechanism), classify_conic() of the coefficients of
/// the collapsed polynomial at_orientation(Q), or "whole plane" (E_i and delta 0,
/// delta_normalised NaN) where they vanish to rounding (kConicVanishingRelative).
/// \note A table is classified with its content factor. Where its terms carry that factor
/// explicitly (checked for the asymmetric test mechanism at psi = 90 deg), the rounded
/// cos(pi/2) ~ 6e-17 scales them alike and the conic factor is still classified, as by the family
/// kernels; terms that cancel to rounding give "whole plane".
/// @throws std::invalid_argument for a case-2 locus, or a table that is not quadratic in (x, y)
/// and free of z.
Conic5a conic_5a(const Type2Locus& case1, const Eigen::Matrix3d& Q);

/// Condition 5a in joint space (eqs. (A.14)-(A.16)): the lines d_i of the base plane through
/// P_i0 with directions (-sin theta_i1, cos theta_i1) are concurrent iff
/// det [[c_i1], [s_i1], [-c_i1 p_i0x - s_i1 p_i0y]]_{i=1..3} = 0, the determinant returned here
/// (from the passive angles theta_i1 of the first three actuated legs). For the equilateral
/// family it is (r / 2) times the printed (A.17). Works for any geometry.
/// @throws std::invalid_argument if `ik` is unreachable or fewer than 3 legs are actuated.
double condition_5a_joint_space(const geometry::Mechanism& m,
                                const geometry::InverseKinematics& ik);

}  // namespace pmloci::loci
