#include "stiffness/vjm_chain.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include "geometry/check.hpp"
#include "stiffness/beam.hpp"

namespace pmloci::stiffness {

const char* to_string(Motion motion) {
  switch (motion) {
    case Motion::rx:
      return "rx";
    case Motion::ry:
      return "ry";
    case Motion::rz:
      return "rz";
    case Motion::tx:
      return "tx";
    case Motion::ty:
      return "ty";
    case Motion::tz:
      return "tz";
  }
  return "unknown";
}

Motion parse_motion(const std::string& name) {
  for (Motion m : {Motion::rx, Motion::ry, Motion::rz, Motion::tx, Motion::ty, Motion::tz}) {
    if (name == to_string(m)) return m;
  }
  PMLOCI_CHECK_ARG(false, "expected one of rx, ry, rz, tx, ty, tz, got \"" << name << "\"");
  return Motion::rx;
}

namespace {

bool is_rotation(Motion m) { return m == Motion::rx || m == Motion::ry || m == Motion::rz; }
int axis_of(Motion m) {
  switch (m) {
    case Motion::rx:
    case Motion::tx:
      return 0;
    case Motion::ry:
    case Motion::ty:
      return 1;
    default:
      return 2;
  }
}

/// a = a * b for rigid transforms (the last row of both is (0, 0, 0, 1)).
void multiply_rigid(Transform& a, const Transform& b) {
  a.topRightCorner<3, 1>() += a.topLeftCorner<3, 3>() * b.topRightCorner<3, 1>();
  a.topLeftCorner<3, 3>() = (a.topLeftCorner<3, 3>() * b.topLeftCorner<3, 3>()).eval();
}

/// Column (dp, dphi) of eq. (5) from T' and the rotation R of T (world axes, end origin).
Vector6 extract_twist(const Transform& dT, const Eigen::Matrix3d& R) {
  const Eigen::Matrix3d W = dT.topLeftCorner<3, 3>() * R.transpose();  // [dphi]x
  Vector6 t;
  t << dT(0, 3), dT(1, 3), dT(2, 3), W(2, 1), W(0, 2), W(1, 0);
  return t;
}

}  // namespace

Transform elementary_transform(Motion motion, double value) {
  Transform t = Transform::Identity();
  const int a = axis_of(motion);
  if (!is_rotation(motion)) {
    t(a, 3) = value;
    return t;
  }
  const double c = std::cos(value), s = std::sin(value);
  const int i = (a + 1) % 3, j = (a + 2) % 3;
  t(i, i) = c;
  t(i, j) = -s;
  t(j, i) = s;
  t(j, j) = c;
  return t;
}

Transform elementary_derivative(Motion motion) {
  Transform g = Transform::Zero();
  const int a = axis_of(motion);
  if (!is_rotation(motion)) {
    g(a, 3) = 1.0;
    return g;
  }
  const int i = (a + 1) % 3, j = (a + 2) % 3;
  g(i, j) = -1.0;  // eq. (4) with the correct orientation (the print is transposed, ERRATA)
  g(j, i) = 1.0;
  return g;
}

void Chain::clear() {
  factors_.clear();
  blocks_.clear();
  spring_count_ = 0;
  full_compliance_.resize(0, 0);
  passive_names_.clear();
}

void Chain::add_constant(const Transform& t) {
  const Eigen::Matrix3d R = t.topLeftCorner<3, 3>();
  PMLOCI_CHECK_ARG(t.allFinite() && (R.transpose() * R - Eigen::Matrix3d::Identity())
                                            .cwiseAbs()
                                            .maxCoeff() <= 1e-9 &&
                       R.determinant() > 0.0 &&
                       t.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1)),
                   "expected a rigid homogeneous transform [R p; 0 0 0 1] with R a rotation");
  Factor f;
  f.constant = t;
  f.identity = t == Transform::Identity();
  factors_.push_back(f);
}

void Chain::add_fixed(Motion motion, double value) {
  PMLOCI_CHECK_ARG(std::isfinite(value), "value must be finite, got " << value);
  Factor f;
  f.constant = elementary_transform(motion, value);
  f.identity = value == 0.0;
  factors_.push_back(f);
}

Chain::Coordinate Chain::add_spring_coordinate(double compliance) {
  PMLOCI_CHECK_ARG(compliance >= 0.0 && std::isfinite(compliance),
                   "spring compliance must be finite and >= 0, got " << compliance);
  PMLOCI_CHECK_ARG(spring_count_ + 1 <= kMaxCoordinates,
                   "at most " << kMaxCoordinates << " spring coordinates");
  Block b;
  b.first = spring_count_;
  b.size = 1;
  b.compliance(0, 0) = compliance;
  blocks_.push_back(b);
  full_compliance_.resize(0, 0);
  return Coordinate{Kind::spring, spring_count_++};
}

Chain::Coordinate Chain::add_passive_coordinate(const std::string& name) {
  PMLOCI_CHECK_ARG(passive_count() + 1 <= kMaxCoordinates,
                   "at most " << kMaxCoordinates << " passive coordinates");
  passive_names_.push_back(name.empty() ? "q" + std::to_string(passive_count() + 1) : name);
  return Coordinate{Kind::passive, passive_count() - 1};
}

void Chain::add_joint(Motion motion, double nominal, Coordinate c, double coefficient) {
  PMLOCI_CHECK_ARG(std::isfinite(nominal) && std::isfinite(coefficient),
                   "nominal value and coefficient must be finite");
  const int count = c.kind == Kind::spring ? spring_count() : passive_count();
  PMLOCI_CHECK_ARG(c.index >= 0 && c.index < count,
                   (c.kind == Kind::spring ? "spring" : "passive")
                       << " coordinate " << c.index << " is not declared (" << count
                       << " declared)");
  Factor f;
  f.constant = elementary_transform(motion, nominal);
  f.identity = nominal == 0.0;
  f.has_coordinate = true;
  f.motion = motion;
  f.nominal = nominal;
  f.coordinate = c;
  f.coefficient = coefficient;
  factors_.push_back(f);
}

Chain::Coordinate Chain::add_actuated(Motion motion, double q0, double compliance) {
  const Coordinate c = add_spring_coordinate(compliance);
  add_joint(motion, q0, c);
  return c;
}

Chain::Coordinate Chain::add_passive(Motion motion, double q_nom, const std::string& name) {
  const Coordinate c = add_passive_coordinate(name);
  add_joint(motion, q_nom, c);
  return c;
}

void Chain::add_universal(Motion first, double q1, Motion second, double q2) {
  PMLOCI_CHECK_ARG(is_rotation(first) && is_rotation(second) && axis_of(first) != axis_of(second),
                   "a universal joint needs two revolutes about different axes");
  add_passive(first, q1);
  add_passive(second, q2);
}

Chain::Coordinate Chain::add_spring6(const Matrix6& compliance) {
  // Symmetric positive semidefinite (pivoted LDL^T: D >= 0 up to rounding); cheaper than the
  // eigenvalue test of check_compliance(), this is on the hot path of the stiffness maps.
  const double scale = compliance.cwiseAbs().maxCoeff();
  PMLOCI_CHECK_ARG(compliance.allFinite() &&
                       (compliance - compliance.transpose()).cwiseAbs().maxCoeff() <= 1e-9 * scale,
                   "spring compliance must be a symmetric matrix of finite numbers");
  const Eigen::LDLT<Matrix6> ldlt(compliance);
  PMLOCI_CHECK_ARG(ldlt.vectorD().minCoeff() >= -1e-12 * std::max(scale, 1e-300),
                   "spring compliance must be positive semidefinite (LDL^T pivot "
                       << ldlt.vectorD().minCoeff() << ")");
  PMLOCI_CHECK_ARG(spring_count_ + 6 <= kMaxCoordinates,
                   "at most " << kMaxCoordinates << " spring coordinates");
  Block b;
  b.first = spring_count_;
  b.size = 6;
  b.compliance = compliance;
  blocks_.push_back(b);
  full_compliance_.resize(0, 0);
  const Coordinate first{Kind::spring, spring_count_};
  spring_count_ += 6;
  // V_s = Tx Ty Tz Rx Ry Rz (eq. (18)), evaluated at theta = 0.
  const Motion order[6] = {Motion::tx, Motion::ty, Motion::tz, Motion::rx, Motion::ry, Motion::rz};
  for (int k = 0; k < 6; ++k) add_joint(order[k], 0.0, Coordinate{Kind::spring, first.index + k});
  return first;
}

void Chain::set_spring_compliance(const Eigen::MatrixXd& compliance) {
  PMLOCI_CHECK_ARG(compliance.rows() == spring_count() && compliance.cols() == spring_count(),
                   "expected a " << spring_count() << " x " << spring_count()
                                 << " compliance, got " << compliance.rows() << " x "
                                 << compliance.cols());
  check_compliance(compliance, "spring compliance");
  full_compliance_ = compliance;
}

Eigen::MatrixXd Chain::spring_compliance() const {
  if (full_compliance_.size() > 0) return full_compliance_;
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(spring_count(), spring_count());
  for (const Block& b : blocks_) C.block(b.first, b.first, b.size, b.size) = b.compliance.topLeftCorner(b.size, b.size);
  return C;
}

Matrix6 Chain::compliance_product(const JacobianBlock& J_theta) const {
  PMLOCI_CHECK_ARG(J_theta.cols() == spring_count(), "J_theta must have " << spring_count() << " columns");
  if (full_compliance_.size() > 0) return J_theta * full_compliance_ * J_theta.transpose();
  Matrix6 S = Matrix6::Zero();
  for (const Block& b : blocks_) {
    if (b.size == 1) {
      S.noalias() += b.compliance(0, 0) * J_theta.col(b.first) * J_theta.col(b.first).transpose();
    } else {
      const Matrix6 Jb = J_theta.middleCols<6>(b.first);
      S.noalias() += Jb * b.compliance * Jb.transpose();
    }
  }
  return S;
}

Transform Chain::forward(const Eigen::VectorXd& theta, const Eigen::VectorXd& dq) const {
  PMLOCI_CHECK_ARG(theta.size() == spring_count() && dq.size() == passive_count(),
                   "expected " << spring_count() << " spring and " << passive_count()
                               << " passive increments, got " << theta.size() << " and "
                               << dq.size());
  Transform T = Transform::Identity();
  for (const Factor& f : factors_) {
    if (!f.has_coordinate) {
      T = T * f.constant;
      continue;
    }
    const double d = f.coordinate.kind == Kind::spring ? theta[f.coordinate.index]
                                                       : dq[f.coordinate.index];
    T = T * elementary_transform(f.motion, f.nominal + f.coefficient * d);
  }
  return T;
}

Transform Chain::forward() const {
  Transform T = Transform::Identity();
  for (const Factor& f : factors_) {
    if (!f.identity) multiply_rigid(T, f.constant);
  }
  return T;
}

Chain::Jacobians Chain::jacobians() const {
  Jacobians J;
  J.T = forward();
  J.J_theta = JacobianBlock::Zero(6, spring_count());
  J.J_q = JacobianBlock::Zero(6, passive_count());
  const Eigen::Vector3d p_end = J.T.topRightCorner<3, 1>();
  Transform prefix = Transform::Identity();  // H1 including the factor's nominal value
  for (const Factor& f : factors_) {
    if (!f.identity) multiply_rigid(prefix, f.constant);
    if (!f.has_coordinate) continue;
    // extract(H1 V'(0) H2) in closed form (see the header).
    const Eigen::Vector3d axis = prefix.block<3, 1>(0, axis_of(f.motion));
    Vector6 column;
    if (is_rotation(f.motion)) {
      column << axis.cross(p_end - prefix.topRightCorner<3, 1>()), axis;
    } else {
      column << axis, Eigen::Vector3d::Zero();
    }
    column *= f.coefficient;
    if (f.coordinate.kind == Kind::spring) {
      J.J_theta.col(f.coordinate.index) += column;
    } else {
      J.J_q.col(f.coordinate.index) += column;
    }
  }
  return J;
}

Chain::Jacobians Chain::jacobians_by_derivative() const {
  const std::size_t n = factors_.size();
  // Suffix products H2: suffix[k] = product of the factors after k (eq. (3)).
  std::vector<Transform, Eigen::aligned_allocator<Transform>> suffix(n + 1);
  suffix[n] = Transform::Identity();
  for (std::size_t k = n; k-- > 0;) suffix[k] = factors_[k].constant * suffix[k + 1];
  Jacobians J;
  J.T = suffix[0];
  J.J_theta = JacobianBlock::Zero(6, spring_count());
  J.J_q = JacobianBlock::Zero(6, passive_count());
  const Eigen::Matrix3d R = J.T.topLeftCorner<3, 3>();
  Transform prefix = Transform::Identity();
  for (std::size_t k = 0; k < n; ++k) {
    const Factor& f = factors_[k];
    prefix = prefix * f.constant;
    if (!f.has_coordinate) continue;
    // V(q_nom + c d) = V(q_nom) V(c d): T' = H1 V(q_nom) V'(0) H2 (section 2.3).
    const Transform dT = prefix * elementary_derivative(f.motion) * suffix[k + 1];
    const Vector6 column = f.coefficient * extract_twist(dT, R);
    if (f.coordinate.kind == Kind::spring) {
      J.J_theta.col(f.coordinate.index) += column;
    } else {
      J.J_q.col(f.coordinate.index) += column;
    }
  }
  return J;
}

namespace {

/// K = N (N^T S N)^+ N^T on the orthonormal basis N (6 x m) of the complement of range(J_q)
/// (leg_stiffness()). Square holds m x m (fixed-size when m is known).
template <class Square, class Basis>
void complement_stiffness(const Basis& N, const Matrix6& S, LegStiffness& out) {
  const int m = static_cast<int>(N.cols());
  const Square P = N.transpose() * S * N;  // compliance on the complement of range(J_q)
  const Eigen::LLT<Square> llt(P);
  if (llt.info() == Eigen::Success) {
    const auto d = llt.matrixLLT().diagonal();
    if (d.minCoeff() > std::sqrt(kRigidDirectionTolerance) * d.maxCoeff()) {
      out.rank = m;
      out.K.noalias() = N * llt.solve(N.transpose());
      out.K = 0.5 * (out.K + out.K.transpose()).eval();
      return;
    }
  }
  // Directions without compliance: pseudo-inverse on the compliant ones.
  const Eigen::SelfAdjointEigenSolver<Square> eig(P);
  const auto& ev = eig.eigenvalues();
  const double top = ev.cwiseAbs().maxCoeff();
  Square Pinv = Square::Zero(m, m);
  int rank = 0;
  for (int k = 0; k < m; ++k) {
    if (ev[k] > kRigidDirectionTolerance * top && ev[k] > 0.0) {
      Pinv += eig.eigenvectors().col(k) * (1.0 / ev[k]) * eig.eigenvectors().col(k).transpose();
      ++rank;
    }
  }
  out.rank = rank;
  out.has_rigid_direction = rank < m;
  out.K = N * Pinv * N.transpose();
  out.K = 0.5 * (out.K + out.K.transpose()).eval();
}

/// Rank of J_q from its column-pivoted QR J_q P = Q R (the first step of a complete orthogonal
/// decomposition): the number of pivots |R_kk| > kPassiveRankTolerance * max(1, |R_00|).
template <class QR>
int passive_rank(const QR& qr, Eigen::Index cols) {
  const auto R = qr.matrixR();
  const Eigen::Index k_max = std::min<Eigen::Index>(6, cols);
  const double threshold = kPassiveRankTolerance * std::max(1.0, std::abs(R(0, 0)));
  int r = 0;
  for (Eigen::Index k = 0; k < k_max; ++k) r += std::abs(R(k, k)) > threshold ? 1 : 0;
  return r;
}

using DynamicBasis = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6>;
using DynamicSquare = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;

/// leg_stiffness() on the small storage: the last 6 - r columns of Q (an orthonormal basis of
/// the complement of range(J_q)) by applying the Householder reflectors to them only.
template <class Passive>
LegStiffness small_leg_stiffness(const Passive& Jq, const Matrix6& S) {
  LegStiffness out;
  if (Jq.cols() == 0) {
    const Matrix6 N = Matrix6::Identity();
    complement_stiffness<Matrix6>(N, S, out);
    return out;
  }
  const Eigen::ColPivHouseholderQR<Passive> qr(Jq);
  out.passive_rank = passive_rank(qr, Jq.cols());
  const int m = 6 - out.passive_rank;
  if (m == 2) {
    Eigen::Matrix<double, 6, 2> N = Matrix6::Identity().rightCols<2>();
    N.applyOnTheLeft(qr.householderQ());
    complement_stiffness<Eigen::Matrix2d>(N, S, out);
  } else if (m > 0) {
    DynamicBasis N = Matrix6::Identity().rightCols(m);
    N.applyOnTheLeft(qr.householderQ());
    complement_stiffness<DynamicSquare>(N, S, out);
  }
  return out;
}

}  // namespace

LegStiffness leg_stiffness(const Chain::Jacobians& jacobians, const Matrix6& S) {
  const JacobianBlock& Jq = jacobians.J_q;
  LegStiffness out;
  // Orthonormal basis N of the complement of range(J_q): the first r columns of Q span
  // range(J_q), the last 6 - r its orthogonal complement.
  Matrix6 U = Matrix6::Identity();
  if (Jq.cols() > 0) {
    const Eigen::ColPivHouseholderQR<JacobianBlock> qr(Jq);
    out.passive_rank = passive_rank(qr, Jq.cols());
    U = qr.householderQ();
  }
  const int m = 6 - out.passive_rank;
  if (m == 0) return out;
  const DynamicBasis N = U.rightCols(m);
  complement_stiffness<DynamicSquare>(N, S, out);
  return out;
}

LegStiffness leg_stiffness(const PassiveJacobian& J_q, const Matrix6& S) {
  if (J_q.cols() == 4) return small_leg_stiffness(Eigen::Matrix<double, 6, 4>(J_q), S);
  return small_leg_stiffness(J_q, S);
}

LegStiffness leg_stiffness(const Chain& chain) {
  const Chain::Jacobians J = chain.jacobians();
  return leg_stiffness(J, chain.compliance_product(J.J_theta));
}

Matrix6 move_reference_point(const Matrix6& K, const Eigen::Vector3d& from,
                             const Eigen::Vector3d& to) {
  const Eigen::Vector3d r = from - to;
  Matrix6 X = Matrix6::Identity();
  Eigen::Matrix3d rx;
  rx << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  X.topRightCorner<3, 3>() = -rx;
  return X.transpose() * K * X;
}

Matrix6 rotate_to_local(const Matrix6& K_world, const Eigen::Matrix3d& R) {
  Matrix6 B = Matrix6::Zero();
  B.topLeftCorner<3, 3>() = R;
  B.bottomRightCorner<3, 3>() = R;
  return B.transpose() * K_world * B;
}

Matrix6 manipulator_stiffness(const std::vector<Chain>& legs) {
  PMLOCI_CHECK_ARG(!legs.empty(), "needs at least one leg");
  Matrix6 K = Matrix6::Zero();
  const Eigen::Vector3d end = legs.front().forward().topRightCorner<3, 1>();
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const Eigen::Vector3d e = legs[i].forward().topRightCorner<3, 1>();
    PMLOCI_CHECK_ARG((e - end).norm() <= 1e-9,
                     "leg " << i + 1 << " ends at (" << e.transpose() << ") m, leg 1 at ("
                            << end.transpose()
                            << ") m: every leg must end at the platform reference point");
    K += leg_stiffness(legs[i]).K;  // eq. (13)
  }
  return K;
}

}  // namespace pmloci::stiffness
