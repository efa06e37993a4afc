#include "loci/type2_locus.hpp"

#include <cmath>
#include <fstream>
#include <stdexcept>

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
  // The legs of the kernels: azimuths -60, +60, 180 deg (symbolic/type2_derivation.cpp,
  // family_legs(), eqs. (A.2), (A.3)).
  const double h = std::sqrt(3.0) / 2;
  const Eigen::Vector3d dirs[3] = {{0.5, -h, 0.0}, {0.5, h, 0.0}, {-1.0, 0.0, 0.0}};
  for (const Eigen::Vector3d& d : dirs) l.legs_.push_back({l.r_ * d, l.b_ * d});
  return l;
}

Type2Locus Type2Locus::from_table(const LocusTable& table) {
  Type2Locus l;
  l.case_ = table.actuation;
  l.table_ = table;
  if (table.legs.size() == 3) l.legs_ = table.legs;
  return l;
}

namespace {
/// det of rows a, b, c restricted to the columns i, j, k.
double det3(const double* a, const double* b, const double* c, int i, int j, int k) {
  return a[i] * (b[j] * c[k] - b[k] * c[j]) - a[j] * (b[i] * c[k] - b[k] * c[i]) +
         a[k] * (b[i] * c[j] - b[j] * c[i]);
}
}  // namespace

double line_basis_determinant(const std::vector<LocusTable::Leg>& legs, ActuationCase c,
                              const Eigen::Vector3d& p, const Eigen::Matrix3d& Q) {
  PMLOCI_CHECK_ARG(legs.size() == 3, "line_basis_determinant(): needs 3 legs, got " << legs.size());
  double q[3][3], s[3][3];  // Q b_i and s_i = p + Q b_i - p_i0
  for (std::size_t i = 0; i < 3; ++i) {
    const Eigen::Vector3d qb = Q * legs[i].platform;
    const Eigen::Vector3d si = p + qb - legs[i].base;
    for (int k = 0; k < 3; ++k) q[i][k] = qb[k], s[i][k] = si[k];
  }
  if (c == ActuationCase::case1) {
    // Rows h_i = (s_x, s_y, 0 | -q_z s_y, q_z s_x, q_x s_y - q_y s_x), k_i = (0, 0, 1 | q_y,
    // -q_x, 0). Subtracting k_1 from k_2, k_3 and expanding along the d_z column (sign -1),
    // then along the two rows k_j - k_1 (non-zero only in m_x, m_y; sign +1):
    // det = -[(q_2 - q_1) x (q_3 - q_1)]_z * det[s_x, s_y, q_x s_y - q_y s_x]_i. The first factor
    // is (Q n)_z times a constant: the platform-plane content factor.
    const double plane = (q[1][0] - q[0][0]) * (q[2][1] - q[0][1]) -
                         (q[1][1] - q[0][1]) * (q[2][0] - q[0][0]);
    double h[3][3];
    for (int i = 0; i < 3; ++i) {
      h[i][0] = s[i][0], h[i][1] = s[i][1], h[i][2] = q[i][0] * s[i][1] - q[i][1] * s[i][0];
    }
    return -plane * det3(h[0], h[1], h[2], 0, 1, 2);
  }
  // Case 2: rows u_i = (s_y, -s_x, 0 | q_z s_x, q_z s_y, -q_x s_x - q_y s_y) and
  // s_i = (s | q x s). Generalised Laplace expansion along the three u rows (their column 2 is
  // 0): det = sum over the 10 column triples J of {0, 1, 3, 4, 5} of (-1)^(3 + sum J)
  // det U[., J] det S[., J^c], with the 2 x 2 minors of rows 2, 3 shared.
  double U[3][6], S[3][6];
  for (int i = 0; i < 3; ++i) {
    const double* qi = q[i];
    const double* si = s[i];
    U[i][0] = si[1], U[i][1] = -si[0], U[i][2] = 0.0;
    U[i][3] = qi[2] * si[0], U[i][4] = qi[2] * si[1], U[i][5] = -qi[0] * si[0] - qi[1] * si[1];
    S[i][0] = si[0], S[i][1] = si[1], S[i][2] = si[2];
    S[i][3] = qi[1] * si[2] - qi[2] * si[1], S[i][4] = qi[2] * si[0] - qi[0] * si[2];
    S[i][5] = qi[0] * si[1] - qi[1] * si[0];
  }
  double m[6][6], n[6][6];
  for (int x = 0; x < 6; ++x) {
    for (int y = x + 1; y < 6; ++y) {
      m[x][y] = U[1][x] * U[2][y] - U[1][y] * U[2][x];
      n[x][y] = S[1][x] * S[2][y] - S[1][y] * S[2][x];
    }
  }
  static constexpr int kJ[10][3] = {{0, 1, 3}, {0, 1, 4}, {0, 1, 5}, {0, 3, 4}, {0, 3, 5},
                                    {0, 4, 5}, {1, 3, 4}, {1, 3, 5}, {1, 4, 5}, {3, 4, 5}};
  static constexpr int kK[10][3] = {{2, 4, 5}, {2, 3, 5}, {2, 3, 4}, {1, 2, 5}, {1, 2, 4},
                                    {1, 2, 3}, {0, 2, 5}, {0, 2, 4}, {0, 2, 3}, {0, 1, 2}};
  double det = 0.0;
  for (int t = 0; t < 10; ++t) {
    const int* J = kJ[t];
    const int* K = kK[t];
    const double u = U[0][J[0]] * m[J[1]][J[2]] - U[0][J[1]] * m[J[0]][J[2]] +
                     U[0][J[2]] * m[J[0]][J[1]];
    const double v = S[0][K[0]] * n[K[1]][K[2]] - S[0][K[1]] * n[K[0]][K[2]] +
                     S[0][K[2]] * n[K[0]][K[1]];
    det += ((3 + J[0] + J[1] + J[2]) % 2 != 0 ? -u : u) * v;
  }
  return det;
}

double Type2Locus::det_basis(const geometry::Pose& pose) const {
  if (legs_.size() == 3) return line_basis_determinant(legs_, case_, pose.p, pose.Q);
  return det_basis_polynomial(pose);
}

double Type2Locus::det_basis_polynomial(const geometry::Pose& pose) const {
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

namespace {

/// Midpoint-radius enclosure [mid - rad, mid + rad] with every rounding error of round-to-nearest
/// double arithmetic bounded (u = 2^-53 per operation, the radius itself inflated by 8u and the
/// smallest subnormal): the scalar the generated kernels and the table terms are enclosed in.
struct Enclosure {
  double mid = 0.0, rad = 0.0;
  Enclosure() = default;
  Enclosure(int v) : mid(v) {}  // NOLINT(google-explicit-constructor): exact integer constants
  Enclosure(double m, double r) : mid(m), rad(r) {}
};
constexpr double kUnitRoundoff = 0x1p-53;
double inflate(double r) { return r * (1.0 + 8.0 * kUnitRoundoff) + 0x1p-1074; }
Enclosure operator+(const Enclosure& a, const Enclosure& b) {
  const double m = a.mid + b.mid;
  return {m, inflate(a.rad + b.rad + kUnitRoundoff * std::abs(m))};
}
Enclosure operator-(const Enclosure& a) { return {-a.mid, a.rad}; }
Enclosure operator-(const Enclosure& a, const Enclosure& b) { return a + (-b); }
Enclosure operator*(const Enclosure& a, const Enclosure& b) {
  const double m = a.mid * b.mid;
  return {m, inflate(std::abs(a.mid) * b.rad + a.rad * std::abs(b.mid) + a.rad * b.rad +
                     kUnitRoundoff * std::abs(m))};
}
/// Division by an exact non-zero constant (the kernels' rational constants Scalar(p) / Scalar(q)).
Enclosure operator/(const Enclosure& a, const Enclosure& b) {
  if (b.rad != 0.0 || b.mid == 0.0) throw std::logic_error("Enclosure: division by an interval");
  const double m = a.mid / b.mid;
  return {m, inflate(a.rad / std::abs(b.mid) + kUnitRoundoff * std::abs(m))};
}
bool contains_zero(const Enclosure& e) { return std::abs(e.mid) <= e.rad; }

/// The enclosure of a table term's trig monomial times its coefficient.
Enclosure term_enclosure(const LocusTable::Term& term, const Enclosure trig[6]) {
  Enclosure v(term.value, kUnitRoundoff * std::abs(term.value));  // the rational, rounded
  for (std::size_t k = 0; k < 6; ++k) {
    for (int e = term.exponents[3 + k]; e > 0; --e) v = v * trig[k];
  }
  return v;
}

}  // namespace

LocusVanishing locus_vanishing(const Type2Locus& locus, const Eigen::Matrix3d& Q) {
  const EulerCosSin t = euler_cos_sin(Q);
  const double values[6] = {t.cphi, t.sphi, t.ctheta, t.stheta, t.cpsi, t.spsi};
  Enclosure trig[6];
  for (int k = 0; k < 6; ++k) trig[k] = Enclosure(values[k], kOrientationUncertainty);
  LocusVanishing out;
  std::vector<Enclosure> coefficients;
  if (locus.family_) {
    const Enclosure b(locus.b_, 0.0), r(locus.r_, 0.0);
    if (locus.case_ == ActuationCase::case1) {
      if (contains_zero(gen::type2_case1_content(b, r, trig[0], trig[1], trig[2], trig[3],
                                                 trig[4], trig[5]))) {
        out.vanishing_factor = 0;
        out.reason = gen::type2_case1_content_text;
      }
      coefficients.resize(gen::type2_case1_det_size);
      gen::type2_case1_det_coefficients(b, r, trig[0], trig[1], trig[2], trig[3], trig[4],
                                        trig[5], coefficients.data());
    } else {
      coefficients.resize(gen::type2_case2_det_size);
      gen::type2_case2_det_coefficients(b, r, trig[0], trig[1], trig[2], trig[3], trig[4],
                                        trig[5], coefficients.data());
    }
  } else {
    const auto& factors = locus.table_.content_factors;
    for (std::size_t k = 0; k < factors.size() && out.vanishing_factor < 0; ++k) {
      Enclosure v(0);
      for (const LocusTable::Term& term : factors[k].terms) v = v + term_enclosure(term, trig);
      if (contains_zero(v)) {
        out.vanishing_factor = static_cast<int>(k);
        out.reason = factors[k].text;
      }
    }
    std::vector<std::array<int, 3>> monomials;
    for (const LocusTable::Term& term : locus.table_.terms) {
      const std::array<int, 3> e{term.exponents[0], term.exponents[1], term.exponents[2]};
      std::size_t i = 0;
      while (i < monomials.size() && monomials[i] != e) ++i;
      if (i == monomials.size()) {
        monomials.push_back(e);
        coefficients.emplace_back(0);
      }
      coefficients[i] = coefficients[i] + term_enclosure(term, trig);
    }
  }
  bool all_zero = true;
  for (const Enclosure& e : coefficients) all_zero = all_zero && contains_zero(e);
  if (out.vanishing_factor >= 0) {
    out.identically_zero = true;
  } else if (all_zero) {
    out.identically_zero = true;
    out.reason = "every coefficient of det_basis";
  }
  return out;
}

bool is_identically_singular(const Type2Locus& locus, const Eigen::Matrix3d& Q) {
  return locus_vanishing(locus, Q).identically_zero;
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
