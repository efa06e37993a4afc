#include "loci/type2_locus.hpp"

#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "geometry/check.hpp"
#include "geometry/orientation.hpp"
#include "loci/generated/type2_family.gen.hpp"

namespace pmloci::loci {

namespace gen = generated;

EulerCosSin euler_cos_sin(const Eigen::Matrix3d& Q) {
  const geometry::EulerAngles e = geometry::euler_from_rotation(Q).angles;
  return {std::cos(e.phi),   std::sin(e.phi), std::cos(e.theta),
          std::sin(e.theta), std::cos(e.psi), std::sin(e.psi)};
}

double XyzPolynomial::operator()(double x, double y, double z) const {
  double sum = 0.0;
  for (std::size_t k = 0; k < coefficients.size(); ++k) {
    sum += coefficients[k] * std::pow(x, exponents[k][0]) * std::pow(y, exponents[k][1]) *
           std::pow(z, exponents[k][2]);
  }
  return sum;
}

Type2Locus Type2Locus::family(const geometry::Mechanism& m, ActuationCase c) {
  PMLOCI_CHECK_ARG(m.family.has_value(),
                   "mechanism \"" << m.name << "\" is not of the equilateral family; derive its "
                                  "loci with `pmloci derive` and use from_table()");
  Type2Locus l;
  l.case_ = c;
  l.family_ = true;
  l.b_ = m.family->b;
  l.r_ = m.family->r;
  return l;
}

Type2Locus Type2Locus::from_table(const LocusTable& table) {
  Type2Locus l;
  l.case_ = table.actuation;
  l.table_ = table;
  return l;
}

double Type2Locus::det_basis(const geometry::Pose& pose) const {
  const EulerCosSin t = euler_cos_sin(pose.Q);
  const double x = pose.p.x(), y = pose.p.y(), z = pose.p.z();
  if (family_) {
    return case_ == ActuationCase::case1
               ? gen::type2_case1_det(b_, r_, t.cphi, t.sphi, t.ctheta, t.stheta, t.cpsi, t.spsi,
                                      x, y)
               : gen::type2_case2_det(b_, r_, t.cphi, t.sphi, t.ctheta, t.stheta, t.cpsi, t.spsi,
                                      x, y, z);
  }
  return at_orientation(pose.Q)(x, y, z);
}

XyzPolynomial Type2Locus::at_orientation(const Eigen::Matrix3d& Q) const {
  const EulerCosSin t = euler_cos_sin(Q);
  XyzPolynomial out;
  if (family_) {
    if (case_ == ActuationCase::case1) {
      double c[gen::type2_case1_det_size];
      gen::type2_case1_det_coefficients(b_, r_, t.cphi, t.sphi, t.ctheta, t.stheta, t.cpsi,
                                        t.spsi, c);
      for (int k = 0; k < gen::type2_case1_det_size; ++k) {
        out.exponents.push_back({gen::type2_case1_det_monomials[k][0],
                                 gen::type2_case1_det_monomials[k][1], 0});
        out.coefficients.push_back(c[k]);
      }
    } else {
      double c[gen::type2_case2_det_size];
      gen::type2_case2_det_coefficients(b_, r_, t.cphi, t.sphi, t.ctheta, t.stheta, t.cpsi,
                                        t.spsi, c);
      for (int k = 0; k < gen::type2_case2_det_size; ++k) {
        out.exponents.push_back({gen::type2_case2_det_monomials[k][0],
                                 gen::type2_case2_det_monomials[k][1],
                                 gen::type2_case2_det_monomials[k][2]});
        out.coefficients.push_back(c[k]);
      }
    }
    return out;
  }
  const double trig[6] = {t.cphi, t.sphi, t.ctheta, t.stheta, t.cpsi, t.spsi};
  for (const LocusTable::Term& term : table_.terms) {
    double v = term.value;
    for (int k = 0; k < 6; ++k) v *= std::pow(trig[k], term.exponents[static_cast<std::size_t>(3 + k)]);
    const std::array<int, 3> e{term.exponents[0], term.exponents[1], term.exponents[2]};
    std::size_t i = 0;
    while (i < out.exponents.size() && out.exponents[i] != e) ++i;
    if (i == out.exponents.size()) {
      out.exponents.push_back(e);
      out.coefficients.push_back(0.0);
    }
    out.coefficients[i] += v;
  }
  return out;
}

Type2Locus type2_locus_case1(const geometry::Mechanism& m) {
  return Type2Locus::family(m, ActuationCase::case1);
}
Type2Locus type2_locus_case2(const geometry::Mechanism& m) {
  return Type2Locus::family(m, ActuationCase::case2);
}

namespace {

/// Slot of the monomial x^ex y^ey in (E1, ..., E6) = (x^2, y^2, xy, x, y, 1); -1 if the monomial
/// is not of a conic.
int conic_slot(int ex, int ey) {
  if (ex < 0 || ey < 0 || ex + ey > 2) return -1;
  return ex == 2 ? 0 : ey == 2 ? 1 : (ex == 1 && ey == 1) ? 2 : ex == 1 ? 3 : ey == 1 ? 4 : 5;
}

}  // namespace

std::array<double, 6> conic_coefficients(const XyzPolynomial& f) {
  std::array<double, 6> E{0, 0, 0, 0, 0, 0};
  for (std::size_t k = 0; k < f.exponents.size(); ++k) {
    const auto& e = f.exponents[k];
    const int slot = e[2] == 0 ? conic_slot(e[0], e[1]) : -1;
    PMLOCI_CHECK_ARG(slot >= 0,
                     "conic_coefficients(): expected a polynomial of degree <= 2 in (x, y) "
                     "without z (the case-1 locus), got the monomial x^"
                         << e[0] << " y^" << e[1] << " z^" << e[2]);
    E[static_cast<std::size_t>(slot)] += f.coefficients[k];
  }
  return E;
}

Conic5a classify_conic(const std::array<double, 6>& E) {
  Conic5a k;
  for (std::size_t i = 0; i < 6; ++i) k.E[i] = E[i];
  const double E1 = E[0], E2 = E[1], E3 = E[2], E4 = E[3], E5 = E[4], E6 = E[5];
  k.delta = E1 * E2 - E3 * E3 / 4.0;
  k.delta_normalised = E1 != 0.0 ? k.delta / (E1 * E1) : std::nan("");
  Eigen::Matrix3d M;
  M << E1, E3 / 2, E4 / 2, E3 / 2, E2, E5 / 2, E4 / 2, E5 / 2, E6;
  k.discriminant3 = M.determinant();
  const double scale = M.cwiseAbs().maxCoeff();
  if (scale == 0.0) {
    k.type = "whole plane";
    return k;
  }
  // Decisions relative to the size of the coefficients (their scale^2 and scale^3).
  const double tol = kConicRelativeTolerance;
  const bool degenerate = std::abs(k.discriminant3) <= tol * scale * scale * scale;
  const Eigen::Matrix2d A = M.topLeftCorner<2, 2>();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(A);
  k.axes = eig.eigenvectors();
  if (std::abs(k.delta) <= tol * scale * scale) {
    k.type = degenerate ? "parallel lines" : "parabola";
    return k;
  }
  k.centre = A.ldlt().solve(-M.topRightCorner<2, 1>());
  // In axes through the centre: lambda_1 u^2 + lambda_2 v^2 + f = 0.
  const double f = E4 / 2 * k.centre.x() + E5 / 2 * k.centre.y() + E6;
  for (int i = 0; i < 2; ++i) k.semi_axes[i] = std::sqrt(std::abs(f / eig.eigenvalues()[i]));
  if (k.delta < 0) {
    k.type = degenerate ? "line pair" : "hyperbola";
  } else if (degenerate) {
    k.type = "point";
  } else if (-f / eig.eigenvalues()[0] < 0) {
    k.type = "empty";
  } else {
    const bool round = std::abs(E1 - E2) <= tol * scale && std::abs(E3) <= tol * scale;
    k.type = round ? "circle" : "ellipse";
  }
  return k;
}

Conic5a conic_5a(const geometry::Mechanism& m, const Eigen::Matrix3d& Q) {
  PMLOCI_CHECK_ARG(m.family.has_value(), "mechanism \"" << m.name
                                                         << "\" is not of the equilateral family");
  return conic_5a(Type2Locus::family(m, ActuationCase::case1), Q);
}

Conic5a conic_5a(const Type2Locus& case1, const Eigen::Matrix3d& Q) {
  PMLOCI_CHECK_ARG(case1.actuation() == ActuationCase::case1,
                   "conic_5a(): needs the case-1 locus (the 5a conic), got case 2");
  const EulerCosSin t = euler_cos_sin(Q);
  std::array<double, 6> E{0, 0, 0, 0, 0, 0};
  if (case1.family_) {
    double c[gen::type2_case1_conic_size];
    gen::type2_case1_conic_coefficients(case1.b_, case1.r_, t.cphi, t.sphi, t.ctheta, t.stheta,
                                        t.cpsi, t.spsi, c);
    // Map the generated monomials to E1 x^2 + E2 y^2 + E3 xy + E4 x + E5 y + E6.
    for (int i = 0; i < gen::type2_case1_conic_size; ++i) {
      const int slot = conic_slot(gen::type2_case1_conic_monomials[i][0],
                                  gen::type2_case1_conic_monomials[i][1]);
      E[static_cast<std::size_t>(slot)] = c[i];
    }
    return classify_conic(E);
  }
  // A derived table: collapse it as at_orientation() does, with the magnitudes sum |term| of
  // every slot for the rounding test.
  const double trig[6] = {t.cphi, t.sphi, t.ctheta, t.stheta, t.cpsi, t.spsi};
  std::array<double, 6> magnitude{0, 0, 0, 0, 0, 0};
  for (const LocusTable::Term& term : case1.table_.terms) {
    const int slot = term.exponents[2] == 0 ? conic_slot(term.exponents[0], term.exponents[1]) : -1;
    PMLOCI_CHECK_ARG(slot >= 0, "conic_5a(): expected a case-1 table of degree <= 2 in (x, y) "
                                "without z, got the monomial x^"
                                    << term.exponents[0] << " y^" << term.exponents[1] << " z^"
                                    << term.exponents[2]);
    double v = term.value;
    for (std::size_t k = 0; k < 6; ++k) v *= std::pow(trig[k], term.exponents[3 + k]);
    E[static_cast<std::size_t>(slot)] += v;
    magnitude[static_cast<std::size_t>(slot)] += std::abs(v);
  }
  bool vanishing = true;
  for (std::size_t i = 0; i < 6; ++i) {
    vanishing = vanishing && std::abs(E[i]) <= kConicVanishingRelative * magnitude[i];
  }
  if (vanishing) return classify_conic({0, 0, 0, 0, 0, 0});
  return classify_conic(E);
}

// load_locus_table() is defined in locus_table_file.cpp (the strict reading layer).

double condition_5a_joint_space(const geometry::Mechanism& m,
                                const geometry::InverseKinematics& ik) {
  PMLOCI_CHECK_ARG(ik.reachable && ik.legs.size() == m.legs.size(),
                   "needs a reachable IK of this mechanism");
  Eigen::Matrix3d M;
  int col = 0;
  for (std::size_t i = 0; i < m.legs.size() && col < 3; ++i) {
    if (m.legs[i].actuated.empty()) continue;
    const double c = std::cos(ik.legs[i].theta1), s = std::sin(ik.legs[i].theta1);
    M.col(col++) << c, s, -c * m.legs[i].base.x() - s * m.legs[i].base.y();  // (A.15)
  }
  PMLOCI_CHECK_ARG(col == 3, "needs 3 actuated legs, the mechanism has " << col);
  return M.determinant();  // (A.16)
}

}  // namespace pmloci::loci
