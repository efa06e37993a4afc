#pragma once
/// \file vjm_chain.hpp
/// Virtual joint method (VJM) of Pashkevich, Chablat and Wenger (2008), "Analyse de la rigidité
/// des machines outils 3 axes d'architecture parallèle hyperstatique" (the stiffness paper):
/// a leg is a serial product of elementary homogeneous transforms (eq. (1)), some of which depend
/// on virtual-spring coordinates theta (compliant actuators, 6-dof link springs V_s of eq. (18))
/// or on passive-joint coordinates q.
///
/// Conventions (used by every function of pmloci::stiffness):
/// - Internal units: metres, radians, newtons.
/// - The chain's base frame is the "world" frame of the chain; T = forward() maps the end frame
///   to it. A small end displacement is the twist dt = (dp, dphi): dp the displacement of the end
///   frame's ORIGIN and dphi = vect(dR R^T) the small rotation, both in WORLD axes (eq. (2),
///   translation first, then rotation).
/// - The dual wrench f = (force, moment about the end frame's origin), world axes, force first;
///   f^T dt is the work. Stiffness K: f = K dt (eq. (12)); compliance C = K^{-1}.
/// - A 6-dof spring V_s(theta_1..6) = Tx Ty Tz Rx Ry Rz (eq. (18)) at theta = 0 has its compliance
///   given in its own frame (the frame of the chain at the spring), same (dp, dphi) ordering.
/// - The rotation derivative of eq. (4) is used with its correct orientation
///   dRx/dtheta|0 = [[0,0,0],[0,0,-1],[0,1,0]] (the paper prints its transpose, see ERRATA), so the
///   rotational part of a column is read from T' R^T as (T'R^T)_{32}, (T'R^T)_{13}, (T'R^T)_{21}.

#include <string>
#include <vector>

#include <Eigen/Core>

namespace pmloci::stiffness {

using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Transform = Eigen::Matrix4d;

/// Largest number of spring or passive coordinates of one chain (fixed-size hot path).
inline constexpr int kMaxCoordinates = 48;
using JacobianBlock = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxCoordinates>;

/// Relative tolerance on the pivots of the rank-revealing QR of J_q that decides its rank (the
/// passive mobility of a leg): |R_kk| <= kPassiveRankTolerance * max(1, |R_00|) counts as zero. Postures
/// closer to a leg singularity than this are treated as singular.
inline constexpr double kPassiveRankTolerance = 1e-10;
/// Relative tolerance on the eigenvalues of the projected compliance N^T S N (leg_stiffness()):
/// below it a direction is rigid (zero compliance, unbounded stiffness).
inline constexpr double kRigidDirectionTolerance = 1e-13;

/// Elementary motion of one joint factor: rotation about or translation along x, y or z of the
/// current frame (the operators R_x, ..., T_z of section 4.1).
enum class Motion { rx, ry, rz, tx, ty, tz };
/// "rx", ..., "tz".
const char* to_string(Motion motion);
/// Parses "rx", ..., "tz". @throws std::invalid_argument naming the accepted names.
Motion parse_motion(const std::string& name);
/// Homogeneous transform of `motion` by `value` [rad or m].
Transform elementary_transform(Motion motion, double value);
/// Its derivative at value 0 (eq. (4), correct orientation), 4 x 4.
Transform elementary_derivative(Motion motion);

/// A leg for the VJM: elementary transforms, virtual springs and passive joints (eq. (1)).
///
/// Coordinates: every spring coordinate (index into theta) and every passive coordinate (index
/// into q) is declared once; joint factors refer to one coordinate with a coefficient, so one
/// coordinate may drive several factors (e.g. R_y(q) ... R_y(-q) of the parallelogram (20), or a
/// relative joint driven by two coaxial actuators). At the nominal posture theta = 0 and q = q_nom.
class Chain {
 public:
  /// Which vector a coordinate belongs to.
  enum class Kind { spring, passive };
  struct Coordinate {
    Kind kind = Kind::spring;
    int index = 0;
  };

  Chain() {
    factors_.reserve(32);
    blocks_.reserve(8);
    passive_names_.reserve(8);
  }
  /// Removes every element and coordinate, keeping the storage (for reuse in loops).
  void clear();

  /// Appends a constant homogeneous transform (T_base, T_foot, T_leg, T_tool of eq. (1)).
  /// @throws std::invalid_argument if `t` is not a rigid transform (max |R^T R - I| > 1e-9).
  void add_constant(const Transform& t);
  /// Appends the constant elementary transform `motion`(value).
  void add_fixed(Motion motion, double value);

  /// Declares a 1-dof spring coordinate with compliance `compliance` (>= 0; rad/(N m) for a
  /// rotation, m/N for a translation) and returns it. It acts through add_joint().
  Coordinate add_spring_coordinate(double compliance);
  /// Declares a passive coordinate and returns it.
  Coordinate add_passive_coordinate(const std::string& name = "");
  /// Appends the joint factor `motion`(nominal + coefficient * c), eq. (1) with
  /// V(q_nom + dq) = V(q_nom) V(dq) (section 2.3). @param nominal [rad or m].
  void add_joint(Motion motion, double nominal, Coordinate c, double coefficient = 1.0);

  /// Actuated joint V_a(q_0 + theta_0) with a 1-dof actuator spring (eq. (6), K_act = 1/compliance).
  /// @return the spring coordinate.
  Coordinate add_actuated(Motion motion, double q0, double compliance);
  /// Passive joint about/along `motion` at its nominal value. @return the passive coordinate.
  Coordinate add_passive(Motion motion, double q_nom, const std::string& name = "");
  /// Universal joint V_u = first(q1) second(q2) (eq. (19)): two passive revolutes.
  void add_universal(Motion first, double q1, Motion second, double q2);
  /// 6-dof virtual spring V_s (eq. (18)) with the 6 x 6 compliance `compliance` (symmetric
  /// positive semidefinite, its own frame, [m/N, 1/N, rad/(N m)] blocks).
  /// @throws std::invalid_argument if it is not symmetric PSD. @return its first coordinate.
  Coordinate add_spring6(const Matrix6& compliance);

  /// Replaces the block-diagonal compliance of the springs by a full symmetric PSD matrix
  /// (spring_count() square), e.g. to couple actuators. @throws std::invalid_argument.
  void set_spring_compliance(const Eigen::MatrixXd& compliance);

  int spring_count() const { return spring_count_; }
  int passive_count() const { return static_cast<int>(passive_names_.size()); }
  /// The compliance K_theta^{-1} of all springs (eq. (7)), spring_count() square.
  Eigen::MatrixXd spring_compliance() const;
  const std::vector<std::string>& passive_names() const { return passive_names_; }

  /// Forward transform T(theta, q_nom + dq) of eq. (1). @param theta spring deflections
  /// (spring_count()), @param dq passive increments (passive_count()). [m, rad]
  Transform forward(const Eigen::VectorXd& theta, const Eigen::VectorXd& dq) const;
  /// T at the nominal posture (theta = 0, dq = 0).
  Transform forward() const;

  struct Jacobians {
    JacobianBlock J_theta;  ///< 6 x spring_count(), eq. (2)
    JacobianBlock J_q;      ///< 6 x passive_count(), eq. (2)
    Transform T;            ///< forward() at the nominal posture
  };
  /// J_theta and J_q at the nominal posture by the derivative technique of eqs. (3)-(5):
  /// column j = sum over the factors of coordinate j of coefficient * extract(H1 V' H2), with
  /// extract(T') = (T'_{14}, T'_{24}, T'_{34}, (T'R^T)_{32}, (T'R^T)_{13}, (T'R^T)_{21}).
  /// Evaluated in closed form: with H1 = [R_1 p_1] (the factor's nominal value included) and
  /// T = H1 H2 = [R p], a rotation about axis a gives dphi = R_1 a, dp = dphi x (p - p_1), a
  /// translation dp = R_1 a, dphi = 0 (the same numbers as the 4 x 4 products, without forming
  /// H2; jacobians_by_derivative() forms them literally).
  Jacobians jacobians() const;
  /// The same Jacobians by the literal 4 x 4 products H1 V' H2 of eqs. (3)-(5) (reference).
  Jacobians jacobians_by_derivative() const;
  /// S = J_theta K_theta^{-1} J_theta^T of eq. (10), block by block, 6 x 6.
  Matrix6 compliance_product(const JacobianBlock& J_theta) const;

 private:
  struct Factor {
    Transform constant = Transform::Identity();  ///< constant part (nominal value included)
    bool identity = true;                         ///< constant == I (skipped in products)
    bool has_coordinate = false;
    Motion motion = Motion::rx;
    double nominal = 0.0;
    Coordinate coordinate;
    double coefficient = 1.0;
  };
  struct Block {
    int first = 0;
    int size = 1;                           // 1 or 6
    Matrix6 compliance = Matrix6::Zero();  // top-left size x size block used
  };
  std::vector<Factor> factors_;
  std::vector<Block> blocks_;        // block-diagonal spring compliance (eq. (7))
  int spring_count_ = 0;
  Eigen::MatrixXd full_compliance_;  // empty unless set_spring_compliance()
  std::vector<std::string> passive_names_;
};

/// Result of leg_stiffness().
struct LegStiffness {
  Matrix6 K = Matrix6::Zero();  ///< f = K dt (eq. (12)), world axes, about the end origin
  int passive_rank = 0;         ///< rank of J_q (< passive_count(): singular leg posture)
  int rank = 0;                 ///< rank of K = 6 - passive_rank unless rigid directions exist
  bool has_rigid_direction = false;  ///< N^T S N singular: some direction has no compliance
};

/// Stiffness of one leg from eq. (11): the solution of
/// [[S, J_q], [J_q^T, 0]] [f; dq] = [dt; 0], S = J_theta K_theta^{-1} J_theta^T (eq. (10)).
/// Computed so that it stays valid when J_q is rank deficient (singular leg postures, passive
/// joints that compensate redundant springs): with N an orthonormal basis of the complement of
/// range(J_q) (from a column-pivoted QR of J_q, rank by kPassiveRankTolerance), every solution has
/// f = N g with (N^T S N) g = N^T dt, hence K = N (N^T S N)^+ N^T. The pseudo-inverse acts only
/// where N^T S N is singular (directions with zero compliance, has_rigid_direction), whose
/// stiffness is unbounded and left out of K.
/// @param S the 6 x 6 compliance J_theta K_theta^{-1} J_theta^T of eq. (10).
/// N^T S N is inverted by Cholesky when it is well conditioned
/// (relative pivot above kRigidDirectionTolerance), else by its eigen-decomposition.
LegStiffness leg_stiffness(const Chain::Jacobians& jacobians, const Matrix6& S);
/// Convenience overload: jacobians() and compliance_product() of `chain`.
LegStiffness leg_stiffness(const Chain& chain);

/// J_q of a leg with at most 6 passive coordinates (fixed-size storage, no heap allocation).
using PassiveJacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6>;
/// leg_stiffness() of eq. (11) for a leg with at most 6 passive coordinates: the same algorithm
/// (column-pivoted QR of J_q, rank by kPassiveRankTolerance, K = N (N^T S N)^+ N^T with the same
/// Cholesky / eigen-decomposition switch), on storage sized for the small case: a 6 x 4 J_q (the
/// five-bar legs) and a 2 x 2 N^T S N run fully fixed-size. Equal to the general overload up to
/// rounding. @param J_q 6 x passive_count(), @param S the 6 x 6 compliance of eq. (10).
LegStiffness leg_stiffness(const PassiveJacobian& J_q, const Matrix6& S);

/// Moves the reference point of a stiffness (world axes): K is for twists/wrenches about point
/// `from`, the result for twists/wrenches about `to`. With dp_from = dp_to + dphi x (from - to),
/// dt_from = X dt_to, X = [[I, -[from - to]x], [0, I]], and K' = X^T K X. [m]
Matrix6 move_reference_point(const Matrix6& K, const Eigen::Vector3d& from,
                             const Eigen::Vector3d& to);
/// Re-expresses a stiffness given in axes of a frame rotated by R (world = R * local):
/// K_local = diag(R^T, R^T) K_world diag(R, R).
Matrix6 rotate_to_local(const Matrix6& K_world, const Eigen::Matrix3d& R);

/// Manipulator stiffness K_m = sum_i K_i (eq. (13)); every leg must end at the same point (the
/// platform reference point), within 1e-9 m. @throws std::invalid_argument otherwise.
Matrix6 manipulator_stiffness(const std::vector<Chain>& legs);

}  // namespace pmloci::stiffness
