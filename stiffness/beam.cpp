#include "stiffness/beam.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>

#include "geometry/check.hpp"

namespace pmloci::stiffness {

BeamSection tube_section(double E, double G, double outer, double inner) {
  PMLOCI_CHECK_ARG(E > 0.0 && G > 0.0 && std::isfinite(E) && std::isfinite(G),
                   "E and G must be finite and > 0 [Pa], got " << E << ", " << G);
  PMLOCI_CHECK_ARG(inner >= 0.0 && outer > inner && std::isfinite(outer),
                   "expected 0 <= inner < outer diameter [m], got " << inner << ", " << outer);
  BeamSection s;
  s.E = E;
  s.G = G;
  s.A = M_PI / 4.0 * (outer * outer - inner * inner);
  s.Iy = s.Iz = M_PI / 64.0 * (std::pow(outer, 4) - std::pow(inner, 4));
  s.J = 2.0 * s.Iy;
  return s;
}

Matrix6 beam_compliance(const BeamSection& s, double L) {
  PMLOCI_CHECK_ARG(L > 0.0 && std::isfinite(L), "length L must be finite and > 0 [m], got " << L);
  PMLOCI_CHECK_ARG(s.E > 0.0 && s.G > 0.0 && s.A > 0.0 && s.Iy > 0.0 && s.Iz > 0.0 && s.J > 0.0,
                   "E, G, A, Iy, Iz, J must all be > 0 (SI units), got E = "
                       << s.E << ", G = " << s.G << ", A = " << s.A << ", Iy = " << s.Iy
                       << ", Iz = " << s.Iz << ", J = " << s.J);
  Matrix6 C = Matrix6::Zero();  // eq. (14)
  C(0, 0) = L / (s.E * s.A);
  C(1, 1) = L * L * L / (3.0 * s.E * s.Iz);
  C(2, 2) = L * L * L / (3.0 * s.E * s.Iy);
  C(3, 3) = L / (s.G * s.J);
  C(4, 4) = L / (s.E * s.Iy);
  C(5, 5) = L / (s.E * s.Iz);
  C(1, 5) = C(5, 1) = L * L / (2.0 * s.E * s.Iz);
  C(2, 4) = C(4, 2) = -L * L / (2.0 * s.E * s.Iy);
  return C;
}

Matrix6 twist_transfer(const Eigen::Matrix3d& R, const Eigen::Vector3d& r) {
  Eigen::Matrix3d rx;
  rx << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  Matrix6 X = Matrix6::Zero();
  X.topLeftCorner<3, 3>() = R.transpose();
  X.topRightCorner<3, 3>() = -R.transpose() * rx;
  X.bottomRightCorner<3, 3>() = R.transpose();
  return X;
}

Matrix6 series_compliance(const Matrix6& C_a, const Transform& T_ab, const Matrix6& C_b) {
  const Matrix6 X = twist_transfer(T_ab.topLeftCorner<3, 3>(), T_ab.topRightCorner<3, 1>());
  return X * C_a * X.transpose() + C_b;
}

void check_compliance(const Eigen::MatrixXd& C, const std::string& what) {
  PMLOCI_CHECK_ARG(C.rows() == C.cols() && C.allFinite(),
                   what << " must be a square matrix of finite numbers");
  const double scale = std::max(C.cwiseAbs().maxCoeff(), 1e-300);
  PMLOCI_CHECK_ARG((C - C.transpose()).cwiseAbs().maxCoeff() <= 1e-9 * scale,
                   what << " must be symmetric (max |C - C^T| = "
                        << (C - C.transpose()).cwiseAbs().maxCoeff() << ")");
  if (C.size() == 0) return;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (C + C.transpose()));
  const double lo = eig.eigenvalues().minCoeff(), hi = eig.eigenvalues().maxCoeff();
  PMLOCI_CHECK_ARG(lo >= -1e-12 * std::max(hi, 0.0),
                   what << " must be positive semidefinite (smallest eigenvalue " << lo << ")");
}

Matrix6 compliance_pseudo_inverse(const Matrix6& K) {
  Eigen::SelfAdjointEigenSolver<Matrix6> eig(0.5 * (K + K.transpose()));
  const double top = eig.eigenvalues().cwiseAbs().maxCoeff();
  Matrix6 C = Matrix6::Zero();
  for (int k = 0; k < 6; ++k) {
    const double v = eig.eigenvalues()[k];
    if (v > 1e-12 * top) {
      C += eig.eigenvectors().col(k) * (1.0 / v) * eig.eigenvectors().col(k).transpose();
    }
  }
  return 0.5 * (C + C.transpose());
}

double actuator_compliance(double k_act) {
  PMLOCI_CHECK_ARG(k_act > 0.0, "actuator stiffness must be > 0 (or inf), got " << k_act);
  return 1.0 / k_act;
}

}  // namespace pmloci::stiffness
