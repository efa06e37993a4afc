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
  ActuationCase actuation = ActuationCase::case1;
  std::vector<Term> terms;
};

/// Reads the table of case `c` from a `pmloci derive` output (DIR/<name>.loci.json: keys "case1",
/// "case2", each {"case", "variables", "terms": [{"exponents": [9 ints], "rational": "p/q",
/// "value": d}]}). @throws std::invalid_argument naming the file and the offending field.
LocusTable load_locus_table(const std::string& path, ActuationCase c);

class Type2Locus {
 public:
  /// Generated kernels for a mechanism of the equilateral family (Mechanism::family set).
  /// @throws std::invalid_argument if the mechanism is not of the family.
  static Type2Locus family(const geometry::Mechanism& m, ActuationCase c);
  /// Runtime evaluator of a derived table.
  static Type2Locus from_table(const LocusTable& table);

  ActuationCase actuation() const { return case_; }
  /// det_basis at a pose.
  double det_basis(const geometry::Pose& pose) const;
  /// The locus polynomial in (x, y, z) at a fixed orientation (double coefficients).
  XyzPolynomial at_orientation(const Eigen::Matrix3d& Q) const;

 private:
  ActuationCase case_ = ActuationCase::case1;
  bool family_ = false;
  double b_ = 0.0, r_ = 0.0;
  LocusTable table_;
};

/// type2_locus(m, case1) / (m, case2): the family kernels when `m` is of the family.
Type2Locus type2_locus_case1(const geometry::Mechanism& m);
Type2Locus type2_locus_case2(const geometry::Mechanism& m);

/// The conic of condition 5a (case 1) at one orientation, E1 x^2 + E2 y^2 + E3 xy + E4 x + E5 y
/// + E6 = 0 (eqs. (4.16), (A.12)), and its classification (eq. (4.18) and the degenerate cases).
struct Conic5a {
  double E[6];  ///< E1..E6 of the generated conic kernel (coprime-integer normalisation)
  /// delta = E1 E2 - E3^2 / 4 (eq. (4.18)) of the coefficients normalised so that E1 = 1 (the
  /// normalisation under which delta = 1 for the parallel platform), and unnormalised.
  double delta_normalised = 0.0, delta = 0.0;
  /// det of the 3 x 3 symmetric matrix of the conic: 0 for degenerate conics.
  double discriminant3 = 0.0;
  std::string type;  ///< ellipse, parabola, hyperbola, circle, point, line pair, parallel lines,
                     ///< empty, whole plane
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< when delta != 0 [m]
  Eigen::Vector2d semi_axes = Eigen::Vector2d::Zero();  ///< ellipse/hyperbola [m]
  Eigen::Matrix2d axes = Eigen::Matrix2d::Identity();   ///< columns: unit axis directions
};
/// @throws std::invalid_argument if the mechanism is not of the family.
Conic5a conic_5a(const geometry::Mechanism& m, const Eigen::Matrix3d& Q);

/// Condition 5a in joint space (eqs. (A.14)-(A.16)): the lines d_i of the base plane through
/// P_i0 with directions (-sin theta_i1, cos theta_i1) are concurrent iff
/// det [[c_i1], [s_i1], [-c_i1 p_i0x - s_i1 p_i0y]]_{i=1..3} = 0, the determinant returned here
/// (from the passive angles theta_i1 of the first three actuated legs). For the equilateral
/// family it is (r / 2) times the printed (A.17). Works for any geometry.
/// @throws std::invalid_argument if `ik` is unreachable or fewer than 3 legs are actuated.
double condition_5a_joint_space(const geometry::Mechanism& m,
                                const geometry::InverseKinematics& ik);

}  // namespace pmloci::loci
