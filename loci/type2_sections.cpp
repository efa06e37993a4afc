#include "loci/type2_sections.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "geometry/check.hpp"
#include "geometry/polynomial_roots.hpp"

namespace pmloci::loci {

namespace {

using geometry::horner;

/// Bisection steps that locate a workspace boundary on the conic's parameter (2^-40 of a
/// sampling step).
constexpr int kBoundaryBisections = 40;

inline int pow_index(const DenseLocus& L, int i, int j, int k) {
  return (i * (L.dy + 1) + j) * (L.dz + 1) + k;
}

}  // namespace

Membership shell_membership(const std::vector<LegShell>& shells) {
  return [shells](const Eigen::Vector3d& p) { return in_shells(shells, p); };
}

Box3 shell_bounding_box(const std::vector<LegShell>& shells, double z_floor) {
  PMLOCI_CHECK_ARG(!shells.empty(), "needs at least one leg shell");
  Box3 b;
  b.lo = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
  b.hi = -b.lo;
  for (const LegShell& s : shells) {
    b.lo = b.lo.cwiseMax(s.centre - Eigen::Vector3d::Constant(s.r_out));
    b.hi = b.hi.cwiseMin(s.centre + Eigen::Vector3d::Constant(s.r_out));
  }
  b.lo.z() = std::max(b.lo.z(), z_floor);
  return b;
}

double DenseLocus::operator()(const Eigen::Vector3d& p) const {
  double vx = 0.0;
  for (int i = dx; i >= 0; --i) {
    double vy = 0.0;
    for (int j = dy; j >= 0; --j) {
      double vz = 0.0;
      for (int k = dz; k >= 0; --k) vz = vz * p.z() + c[static_cast<std::size_t>(pow_index(*this, i, j, k))];
      vy = vy * p.y() + vz;
    }
    vx = vx * p.x() + vy;
  }
  return vx;
}

Eigen::Vector3d DenseLocus::gradient(const Eigen::Vector3d& p) const {
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  for (int i = 0; i <= dx; ++i) {
    for (int j = 0; j <= dy; ++j) {
      for (int k = 0; k <= dz; ++k) {
        const double v = coefficient(i, j, k);
        if (v == 0.0) continue;
        if (i > 0) g.x() += v * i * std::pow(p.x(), i - 1) * std::pow(p.y(), j) * std::pow(p.z(), k);
        if (j > 0) g.y() += v * j * std::pow(p.x(), i) * std::pow(p.y(), j - 1) * std::pow(p.z(), k);
        if (k > 0) g.z() += v * k * std::pow(p.x(), i) * std::pow(p.y(), j) * std::pow(p.z(), k - 1);
      }
    }
  }
  return g;
}

double DenseLocus::magnitude(const Eigen::Vector3d& p) const {
  double s = 0.0;
  for (int i = 0; i <= dx; ++i) {
    for (int j = 0; j <= dy; ++j) {
      for (int k = 0; k <= dz; ++k) {
        s += std::abs(coefficient(i, j, k) * std::pow(p.x(), i) * std::pow(p.y(), j) *
                      std::pow(p.z(), k));
      }
    }
  }
  return s;
}

bool DenseLocus::depends_on_z(double relative) const {
  double largest = 0.0, with_z = 0.0;
  for (int i = 0; i <= dx; ++i) {
    for (int j = 0; j <= dy; ++j) {
      for (int k = 0; k <= dz; ++k) {
        largest = std::max(largest, std::abs(coefficient(i, j, k)));
        if (k > 0) with_z = std::max(with_z, std::abs(coefficient(i, j, k)));
      }
    }
  }
  return with_z > relative * largest;
}

DenseLocus make_dense_locus(const XyzPolynomial& p, const Box3& box) {
  DenseLocus L;
  for (const auto& e : p.exponents) {
    PMLOCI_CHECK_ARG(e[0] >= 0 && e[1] >= 0 && e[2] >= 0 && e[0] <= kMaxRootDegree &&
                         e[1] <= kMaxRootDegree && e[2] <= kMaxRootDegree,
                     "exponents must be in [0, " << kMaxRootDegree << "], got (" << e[0] << ", "
                                                 << e[1] << ", " << e[2] << ")");
    L.dx = std::max(L.dx, e[0]);
    L.dy = std::max(L.dy, e[1]);
    L.dz = std::max(L.dz, e[2]);
  }
  L.c.assign(static_cast<std::size_t>((L.dx + 1) * (L.dy + 1) * (L.dz + 1)), 0.0);
  for (std::size_t t = 0; t < p.exponents.size(); ++t) {
    const auto& e = p.exponents[t];
    L.c[static_cast<std::size_t>(pow_index(L, e[0], e[1], e[2]))] += p.coefficients[t];
  }
  const Eigen::Vector3d m = box.lo.cwiseAbs().cwiseMax(box.hi.cwiseAbs());
  L.scale = L.magnitude(m);
  return L;
}

const char* to_string(LineDirection d) {
  switch (d) {
    case LineDirection::along_x:
      return "x";
    case LineDirection::along_y:
      return "y";
    case LineDirection::along_z:
      return "z";
  }
  return "?";
}

namespace {
double grid_value(double lo, double hi, int n, int i) {
  return i == n - 1 ? hi : lo + (hi - lo) * i / (n - 1);
}
}  // namespace

double SectionGrid::x(int i) const { return grid_value(box.lo.x(), box.hi.x(), nx, i); }
double SectionGrid::y(int j) const { return grid_value(box.lo.y(), box.hi.y(), ny, j); }
double SectionGrid::z(int k) const { return grid_value(box.lo.z(), box.hi.z(), nz, k); }

Type2Sections type2_sections(const Type2Locus& locus, const Eigen::Matrix3d& Q,
                             const SectionGrid& grid, const Membership& inside) {
  Type2Sections s = type2_sections(make_dense_locus(locus.at_orientation(Q), grid.box),
                                   locus.actuation(), grid, inside);
  s.platform_vertical = locus_vanishing(locus, Q).vanishing_factor >= 0;
  return s;
}

Type2Sections type2_sections(const DenseLocus& L, ActuationCase actuation,
                             const SectionGrid& grid, const Membership& inside) {
  PMLOCI_CHECK_ARG(grid.nx >= 2 && grid.ny >= 2 && grid.nz >= 2,
                   "n_x, n_y, n_z must be >= 2, got " << grid.nx << ", " << grid.ny << ", "
                                                      << grid.nz);
  PMLOCI_CHECK_ARG((grid.box.lo.array() < grid.box.hi.array()).all() &&
                       grid.box.lo.allFinite() && grid.box.hi.allFinite(),
                   "the box must be finite with lo < hi in x, y and z");
  Type2Sections s;
  s.actuation = actuation;
  s.grid = grid;
  s.locus = L;
  s.points.reserve(static_cast<std::size_t>(2 * (grid.nx + grid.ny) * grid.nz));
  s.plane_begin.reserve(static_cast<std::size_t>(grid.nz + 1));
  const int dx = L.dx, dy = L.dy, dz = L.dz;
  std::vector<double> xs(static_cast<std::size_t>(grid.nx)), ys(static_cast<std::size_t>(grid.ny));
  for (int i = 0; i < grid.nx; ++i) xs[static_cast<std::size_t>(i)] = grid.x(i);
  for (int j = 0; j < grid.ny; ++j) ys[static_cast<std::size_t>(j)] = grid.y(j);
  double B[kMaxRootDegree + 1][kMaxRootDegree + 1];  // B[i][j]: coefficient of x^i y^j (S5)
  double a[kMaxRootDegree + 1], roots[kMaxRootDegree];
  const double* c = L.c.data();
  for (int k = 0; k < grid.nz; ++k) {
    s.plane_begin.push_back(s.points.size());
    const double z = grid.z(k);
    for (int i = 0; i <= dx; ++i) {
      for (int j = 0; j <= dy; ++j) B[i][j] = horner(c + pow_index(L, i, j, 0), dz, z);
    }
    // S6: lines x = x_i, roots in y.
    for (int i = 0; i < grid.nx; ++i) {
      const double x = xs[static_cast<std::size_t>(i)];
      for (int j = 0; j <= dy; ++j) {
        double v = B[dx][j];
        for (int e = dx - 1; e >= 0; --e) v = v * x + B[e][j];
        a[j] = v;
      }
      ++s.lines;
      if (is_zero_polynomial(a, dy)) {
        ++s.zero_lines;
        continue;
      }
      const int n = geometry::real_roots_in_interval(a, dy, grid.box.lo.y(), grid.box.hi.y(), roots);
      for (int r = 0; r < n; ++r) {
        ++s.roots_in_box;
        const Eigen::Vector3d p(x, roots[r], z);
        if (!inside || inside(p)) s.points.push_back({p, LineDirection::along_y, k, i});
      }
    }
    // S7: lines y = y_j, roots in x.
    for (int j = 0; j < grid.ny; ++j) {
      const double y = ys[static_cast<std::size_t>(j)];
      for (int i = 0; i <= dx; ++i) a[i] = horner(B[i], dy, y);
      ++s.lines;
      if (is_zero_polynomial(a, dx)) {
        ++s.zero_lines;
        continue;
      }
      const int n = geometry::real_roots_in_interval(a, dx, grid.box.lo.x(), grid.box.hi.x(), roots);
      for (int r = 0; r < n; ++r) {
        ++s.roots_in_box;
        const Eigen::Vector3d p(roots[r], y, z);
        if (!inside || inside(p)) s.points.push_back({p, LineDirection::along_x, k, j});
      }
    }
  }
  s.plane_begin.push_back(s.points.size());
  return s;
}

namespace {

/// Samples a curve param(t), t in [t0, t1], cuts it to the box and the workspace.
template <class Param>
void cut_curve(const Param& param, double t0, double t1, int samples, bool closed, double z,
               const Box3& box, const Membership& inside, std::vector<ConicPolyline>& out) {
  auto good = [&](double t) {
    const Eigen::Vector2d q = param(t);
    if (!q.allFinite()) return false;
    if (q.x() < box.lo.x() || q.x() > box.hi.x() || q.y() < box.lo.y() || q.y() > box.hi.y()) {
      return false;
    }
    return !inside || inside(Eigen::Vector3d(q.x(), q.y(), z));
  };
  auto boundary = [&](double tin, double tout) {  // good at tin, not at tout
    for (int it = 0; it < kBoundaryBisections; ++it) {
      const double mid = 0.5 * (tin + tout);
      (good(mid) ? tin : tout) = mid;
    }
    return param(tin);
  };
  const int n = samples;
  std::vector<double> t(static_cast<std::size_t>(n));
  std::vector<char> g(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    t[static_cast<std::size_t>(i)] = t0 + (t1 - t0) * i / (n - 1);
    g[static_cast<std::size_t>(i)] = good(t[static_cast<std::size_t>(i)]) ? 1 : 0;
  }
  std::vector<ConicPolyline> pieces;
  ConicPolyline current;
  bool open = false;
  for (int i = 0; i < n; ++i) {
    const std::size_t u = static_cast<std::size_t>(i);
    if (g[u]) {
      if (!open) {
        current.points.clear();
        if (i > 0) current.points.push_back(boundary(t[u], t[u - 1]));
        open = true;
      }
      current.points.push_back(param(t[u]));
    } else if (open) {
      current.points.push_back(boundary(t[u - 1], t[u]));
      pieces.push_back(current);
      open = false;
    }
  }
  if (open) pieces.push_back(current);
  // A closed curve: the piece through t1 continues the piece from t0 (t0 and t1 coincide).
  if (closed && pieces.size() >= 2 && g.front() && g.back()) {
    ConicPolyline merged = pieces.back();
    merged.points.insert(merged.points.end(), pieces.front().points.begin() + 1,
                         pieces.front().points.end());
    pieces.front() = merged;
    pieces.pop_back();
  }
  for (auto& p : pieces) {
    if (p.points.size() >= 2) out.push_back(std::move(p));
  }
}

}  // namespace

std::vector<ConicPolyline> conic_section_polylines(const Conic5a& k, double z, const Box3& box,
                                                   const Membership& inside, int samples) {
  PMLOCI_CHECK_ARG(samples >= 16, "samples must be >= 16, got " << samples);
  std::vector<ConicPolyline> out;
  const double E1 = k.E[0], E2 = k.E[1], E3 = k.E[2], E4 = k.E[3], E5 = k.E[4], E6 = k.E[5];
  Eigen::Matrix2d A;
  A << E1, E3 / 2, E3 / 2, E2;
  const Eigen::Vector2d g(E4, E5);
  const Eigen::Vector2d e0 = k.axes.col(0), e1 = k.axes.col(1);
  const double l0 = e0.dot(A * e0), l1 = e1.dot(A * e1);
  const Eigen::Vector2d c = k.centre;
  // Half extent that takes any curve through the box centre region out of the box.
  const Eigen::Vector2d blo = box.lo.head<2>(), bhi = box.hi.head<2>();
  const double reach = (bhi - blo).norm() + (c - 0.5 * (blo + bhi)).norm();
  const std::string& type = k.type;
  if (type == "ellipse" || type == "circle") {
    const double a = k.semi_axes[0], b = k.semi_axes[1];
    cut_curve([&](double t) -> Eigen::Vector2d { return c + a * std::cos(t) * e0 + b * std::sin(t) * e1; },
              0.0, 2.0 * M_PI, samples, true, z, box, inside, out);
  } else if (type == "hyperbola") {
    // lambda_0 u^2 + lambda_1 v^2 + f = 0 about the centre; transverse axis where -f/lambda > 0.
    const double f = E4 / 2 * c.x() + E5 / 2 * c.y() + E6;
    const bool first = -f / l0 > 0;
    const Eigen::Vector2d et = first ? e0 : e1, ec = first ? e1 : e0;
    const double a = first ? k.semi_axes[0] : k.semi_axes[1];
    const double b = first ? k.semi_axes[1] : k.semi_axes[0];
    for (double sgn : {1.0, -1.0}) {
      cut_curve([&](double v) -> Eigen::Vector2d {
                  return c + sgn * a * std::sqrt(1.0 + v * v / (b * b)) * et + v * ec;
                },
                -reach, reach, samples, false, z, box, inside, out);
    }
  } else if (type == "line pair") {
    const double l_big = std::abs(l0) > std::abs(l1) ? l0 : l1;
    const double l_small = std::abs(l0) > std::abs(l1) ? l1 : l0;
    const Eigen::Vector2d eu = std::abs(l0) > std::abs(l1) ? e1 : e0;  // along the small one
    const Eigen::Vector2d ev = std::abs(l0) > std::abs(l1) ? e0 : e1;
    const double slope = std::sqrt(std::max(0.0, -l_small / l_big));
    for (double sgn : {1.0, -1.0}) {
      cut_curve([&](double u) -> Eigen::Vector2d { return c + u * eu + sgn * slope * u * ev; },
                -reach, reach, samples, false, z, box, inside, out);
    }
  } else if (type == "parabola" || type == "parallel lines") {
    // Axis e_u along the (near-)zero eigenvalue: lambda v^2 + D u + G v + E6 = 0.
    const bool zero0 = std::abs(l0) < std::abs(l1);
    const Eigen::Vector2d eu = zero0 ? e0 : e1, ev = zero0 ? e1 : e0;
    const double lambda = zero0 ? l1 : l0;
    const double D = g.dot(eu), G = g.dot(ev);
    double vmin = std::numeric_limits<double>::infinity(), vmax = -vmin;
    double umin = vmin, umax = -vmin;
    for (double x : {blo.x(), bhi.x()}) {
      for (double y : {blo.y(), bhi.y()}) {
        const Eigen::Vector2d q(x, y);
        vmin = std::min(vmin, q.dot(ev));
        vmax = std::max(vmax, q.dot(ev));
        umin = std::min(umin, q.dot(eu));
        umax = std::max(umax, q.dot(eu));
      }
    }
    if (type == "parabola") {
      cut_curve([&](double v) -> Eigen::Vector2d {
                  return -(lambda * v * v + G * v + E6) / D * eu + v * ev;
                },
                vmin, vmax, samples, false, z, box, inside, out);
    } else {
      const double disc = G * G - 4 * lambda * E6;
      if (disc >= 0 && lambda != 0.0) {
        for (double sgn : {1.0, -1.0}) {
          const double v = (-G + sgn * std::sqrt(disc)) / (2 * lambda);
          cut_curve([&](double u) -> Eigen::Vector2d { return u * eu + v * ev; }, umin, umax,
                    samples, false, z, box, inside, out);
        }
      }
    }
  }
  return out;
}

ConicTypeMap conic_type_map(const Type2Locus& case1, std::array<int, 2> varied,
                            const geometry::EulerAngles& fixed, const std::vector<double>& a,
                            const std::vector<double>& b) {
  PMLOCI_CHECK_ARG(case1.actuation() == ActuationCase::case1,
                   "conic_type_map(): needs the case-1 locus (the 5a conic), got case 2");
  PMLOCI_CHECK_ARG(varied[0] >= 0 && varied[0] <= 2 && varied[1] >= 0 && varied[1] <= 2 &&
                       varied[0] != varied[1],
                   "varied must be two distinct angle indices in {0, 1, 2} (phi, theta, psi), got {"
                       << varied[0] << ", " << varied[1] << "}");
  PMLOCI_CHECK_ARG(!a.empty() && !b.empty(), "needs at least one value of each varied angle");
  ConicTypeMap map;
  map.varied = varied;
  map.fixed = fixed;
  map.a = a;
  map.b = b;
  for (double va : a) {
    for (double vb : b) {
      double e[3] = {fixed.phi, fixed.theta, fixed.psi};
      e[varied[0]] = va;
      e[varied[1]] = vb;
      const Conic5a k = conic_5a(case1, geometry::rotation_from_euler({e[0], e[1], e[2]}));
      map.delta_normalised.push_back(k.delta_normalised);
      map.delta.push_back(k.delta);
      map.type.push_back(k.type);
    }
  }
  return map;
}

ConicTypeMap conic_type_map(const geometry::Mechanism& m, std::array<int, 2> varied,
                            const geometry::EulerAngles& fixed, const std::vector<double>& a,
                            const std::vector<double>& b) {
  PMLOCI_CHECK_ARG(m.family.has_value(),
                   "conic_type_map(): mechanism \"" << m.name
                                                    << "\" is not of the equilateral family; "
                                                       "derive its case-1 table and pass "
                                                       "Type2Locus::from_table()");
  return conic_type_map(Type2Locus::family(m, ActuationCase::case1), varied, fixed, a, b);
}

std::string ConicTypeMap::csv(bool degrees) const {
  const char* names[3] = {"phi", "theta", "psi"};
  const double f = degrees ? 180.0 / M_PI : 1.0;
  const std::string unit = degrees ? "[deg]" : "[rad]";
  std::ostringstream s;
  s.precision(17);
  s << names[varied[0]] << unit << "," << names[varied[1]] << unit
    << ",delta_normalised,delta,type\n";
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < b.size(); ++j) {
      const std::size_t n = i * b.size() + j;
      // Angles to 12 significant digits: the degree <-> radian round trip prints as given.
      s << std::setprecision(12) << a[i] * f << "," << b[j] * f << "," << std::setprecision(17)
        << delta_normalised[n] << "," << delta[n] << "," << type[n] << "\n";
    }
  }
  return s.str();
}

std::string sections_csv(const Type2Sections& s, double length_factor, const std::string& unit) {
  std::ostringstream o;
  o.precision(17);
  o << "x[" << unit << "],y[" << unit << "],z[" << unit << "],line,plane,index\n";
  for (const SectionPoint& p : s.points) {
    o << p.p.x() * length_factor << "," << p.p.y() * length_factor << ","
      << p.p.z() * length_factor << "," << to_string(p.line) << "," << p.plane << "," << p.index
      << "\n";
  }
  return o.str();
}

}  // namespace pmloci::loci
