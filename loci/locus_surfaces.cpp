#include "loci/locus_surfaces.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <tuple>

#include <Eigen/LU>

#include "geometry/actuated_line_basis.hpp"
#include "geometry/check.hpp"

namespace pmloci::loci {

namespace {

using Matrix6 = Eigen::Matrix<double, 6, 6>;

Matrix6 basis_at(const std::vector<geometry::LineBasisLeg<double>>& legs,
                 const Eigen::Vector3d& p, const Eigen::Matrix3d& Q) {
  const auto lines = geometry::actuated_line_basis<double>(legs, p, Q);
  Matrix6 M;
  for (int r = 0; r < 6; ++r) M.row(r) = lines[static_cast<std::size_t>(r)].coordinates().transpose();
  return M;
}

}  // namespace

Type2Surface::Type2Surface(const geometry::Mechanism& m, ActuationCase c,
                           const Eigen::Matrix3d& Q)
    : case_(c) {
  geometry::Mechanism copy = m;
  geometry::set_actuation(copy, c == ActuationCase::case1
                                    ? std::vector<geometry::Joint>{geometry::Joint::theta2,
                                                                   geometry::Joint::theta3}
                                    : std::vector<geometry::Joint>{geometry::Joint::theta1,
                                                                   geometry::Joint::delta_theta3});
  PMLOCI_CHECK_ARG(copy.actuated_count() == 6,
                   "Type2Surface(): the mechanism must have 3 actuated legs (6 actuated joints), "
                   "got " << copy.actuated_count() << " actuated joints");
  const auto legs = geometry::line_basis_legs<double>(copy);
  M0_ = basis_at(legs, Eigen::Vector3d::Zero(), Q);
  for (int k = 0; k < 3; ++k) {
    // Rows are affine in p: the difference with the unit step is the exact coefficient (up to
    // rounding of the two evaluations).
    Mk_[k] = basis_at(legs, Eigen::Vector3d::Unit(k), Q) - M0_;
  }
}

Matrix6 Type2Surface::basis_matrix(const Eigen::Vector3d& p) const {
  return M0_ + p.x() * Mk_[0] + p.y() * Mk_[1] + p.z() * Mk_[2];
}

double Type2Surface::value(const Eigen::Vector3d& p) const {
  return basis_matrix(p).partialPivLu().determinant();
}

Eigen::Vector3d Type2Surface::gradient(const Eigen::Vector3d& p) const {
  const Matrix6 M = basis_matrix(p);
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) {
    if (Mk_[k].isZero(0.0)) continue;
    for (int r = 0; r < 6; ++r) {
      if (Mk_[k].row(r).isZero(0.0)) continue;
      Matrix6 R = M;
      R.row(r) = Mk_[k].row(r);
      g[k] += R.partialPivLu().determinant();
    }
  }
  return g;
}

bool Type2Surface::is_vertical_cylinder() const { return Mk_[2].isZero(0.0); }

ImplicitFunction Type2Surface::function() const {
  auto self = std::make_shared<const Type2Surface>(*this);
  return {[self](const Eigen::Vector3d& p) { return self->value(p); },
          [self](const Eigen::Vector3d& p) { return self->gradient(p); }};
}

ImplicitFunction shell_workspace_function(const std::vector<LegShell>& shells) {
  PMLOCI_CHECK_ARG(!shells.empty(), "shell_workspace_function(): no shells");
  auto s = std::make_shared<const std::vector<LegShell>>(shells);
  // The active term: its value and the unit direction from the centre.
  struct Active {
    double value;
    Eigen::Vector3d gradient;
  };
  auto evaluate = [s](const Eigen::Vector3d& p) {
    Active best{-std::numeric_limits<double>::infinity(), Eigen::Vector3d::UnitZ()};
    for (const LegShell& shell : *s) {
      const Eigen::Vector3d d = p - shell.centre;
      const double n = d.norm();
      const Eigen::Vector3d u = n > 0.0 ? Eigen::Vector3d(d / n) : Eigen::Vector3d::UnitZ();
      if (shell.r_in - n > best.value) best = {shell.r_in - n, -u};
      if (n - shell.r_out > best.value) best = {n - shell.r_out, u};
    }
    return best;
  };
  return {[evaluate](const Eigen::Vector3d& p) { return evaluate(p).value; },
          [evaluate](const Eigen::Vector3d& p) { return evaluate(p).gradient; }};
}

AxisBox shell_workspace_bounds(const std::vector<LegShell>& shells) {
  PMLOCI_CHECK_ARG(!shells.empty(), "shell_workspace_bounds(): no shells");
  AxisBox b;
  b.min = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
  b.max = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  for (const LegShell& s : shells) {
    b.min = b.min.cwiseMax(s.centre - Eigen::Vector3d::Constant(s.r_out));
    b.max = b.max.cwiseMin(s.centre + Eigen::Vector3d::Constant(s.r_out));
  }
  return b;
}

ImplicitFunction box_function(const AxisBox& box) {
  for (int k = 0; k < 3; ++k) {
    PMLOCI_CHECK_ARG(std::isfinite(box.min[k]) && std::isfinite(box.max[k]) &&
                         box.min[k] < box.max[k],
                     "box_function(): expected finite min < max in axis " << k << ", got ["
                                                                          << box.min[k] << ", "
                                                                          << box.max[k] << "]");
  }
  auto evaluate = [box](const Eigen::Vector3d& p, Eigen::Vector3d* g) {
    double best = -std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
      if (box.min[k] - p[k] > best) {
        best = box.min[k] - p[k];
        if (g) *g = -Eigen::Vector3d::Unit(k);
      }
      if (p[k] - box.max[k] > best) {
        best = p[k] - box.max[k];
        if (g) *g = Eigen::Vector3d::Unit(k);
      }
    }
    return best;
  };
  return {[evaluate](const Eigen::Vector3d& p) { return evaluate(p, nullptr); },
          [evaluate](const Eigen::Vector3d& p) {
            Eigen::Vector3d g = Eigen::Vector3d::UnitZ();
            evaluate(p, &g);
            return g;
          }};
}

ImplicitFunction intersection_function(const std::vector<ImplicitFunction>& functions) {
  PMLOCI_CHECK_ARG(!functions.empty(), "intersection_function(): no functions");
  auto f = std::make_shared<const std::vector<ImplicitFunction>>(functions);
  auto argmax = [f](const Eigen::Vector3d& p, double* value) {
    std::size_t best = 0;
    double v = (*f)[0].value(p);
    for (std::size_t k = 1; k < f->size(); ++k) {
      const double w = (*f)[k].value(p);
      if (w > v) {
        v = w;
        best = k;
      }
    }
    if (value) *value = v;
    return best;
  };
  return {[argmax](const Eigen::Vector3d& p) {
            double v = 0.0;
            argmax(p, &v);
            return v;
          },
          [f, argmax](const Eigen::Vector3d& p) { return (*f)[argmax(p, nullptr)].gradient(p); }};
}

AxisBox intersect_boxes(const AxisBox& a, const AxisBox& b) {
  return AxisBox{a.min.cwiseMax(b.min), a.max.cwiseMin(b.max)};
}

ImplicitFunction z_floor_function(double z_floor) {
  PMLOCI_CHECK_ARG(std::isfinite(z_floor),
                   "z_floor_function(): z_floor must be a finite height [m], got " << z_floor);
  return {[z_floor](const Eigen::Vector3d& p) { return z_floor - p.z(); },
          [](const Eigen::Vector3d&) { return Eigen::Vector3d(0.0, 0.0, -1.0); }};
}

namespace {

/// Arcs shorter than this fraction of the largest sphere radius are dropped (degenerate
/// contacts: double roots, four surfaces through a point).
constexpr double kMinArcFraction = 1e-12;
/// An arc's midpoint satisfies a constraint when g <= this fraction of the largest radius (it
/// lies at a finite distance from every other surface, so any small value works).
constexpr double kFeasibleFraction = 1e-12;
/// Norm of n1 x n2 below which two planes are parallel.
constexpr double kParallelPlanes = 1e-12;
/// Whole circles get at least this many segments.
constexpr int kMinCircleSegments = 8;

/// A boundary surface: a sphere |p - c| = r or a plane n . p = d (|n| = 1), with the side of
/// the region: g(p) <= 0 inside (outer sphere |p - c| - r, inner sphere r - |p - c|, plane
/// n . p - d with n pointing out of the region).
struct Surface {
  WorkspaceSurface id;
  bool sphere = true;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  double r = 0.0;
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  double d = 0.0;
  double constraint(const Eigen::Vector3d& p) const {
    if (!sphere) return n.dot(p) - d;
    const double distance = (p - c).norm();
    return id.kind == WorkspaceSurface::Kind::inner_sphere ? r - distance : distance - r;
  }
};

/// The intersection curve of two surfaces: a circle m + rho (cos t e1 + sin t e2) with normal u,
/// or (rho = 0) the line m + t u.
struct Curve {
  bool circle = true;
  Eigen::Vector3d m = Eigen::Vector3d::Zero(), u = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d e1 = Eigen::Vector3d::UnitX(), e2 = Eigen::Vector3d::UnitY();
  double rho = 0.0;
  Eigen::Vector3d at(double t) const {
    return circle ? Eigen::Vector3d(m + rho * (std::cos(t) * e1 + std::sin(t) * e2))
                  : Eigen::Vector3d(m + t * u);
  }
  double parameter(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d w = p - m;
    return circle ? std::atan2(w.dot(e2), w.dot(e1)) : w.dot(u);
  }
};

Curve circle_curve(const Eigen::Vector3d& centre, const Eigen::Vector3d& normal, double radius) {
  Curve k;
  k.circle = true;
  k.m = centre;
  k.u = normal;
  k.rho = radius;
  int axis = 0;
  for (int i = 1; i < 3; ++i) {
    if (std::abs(normal[i]) < std::abs(normal[axis])) axis = i;
  }
  k.e1 = normal.cross(Eigen::Vector3d::Unit(axis)).normalized();
  k.e2 = normal.cross(k.e1);
  return k;
}

std::optional<Curve> sphere_plane(const Surface& s, const Surface& p) {
  const double h = p.n.dot(s.c) - p.d;
  if (!(std::abs(h) < s.r)) return std::nullopt;
  return circle_curve(s.c - h * p.n, p.n, std::sqrt(s.r * s.r - h * h));
}

std::optional<Curve> make_curve(const Surface& a, const Surface& b) {
  if (a.sphere && b.sphere) {
    const Eigen::Vector3d v = b.c - a.c;
    const double d = v.norm();
    if (!(d > 0.0) || !(d < a.r + b.r) || !(d > std::abs(a.r - b.r))) return std::nullopt;
    const Eigen::Vector3d u = v / d;
    const double along = (d * d + a.r * a.r - b.r * b.r) / (2.0 * d);
    const double rho2 = a.r * a.r - along * along;
    if (!(rho2 > 0.0)) return std::nullopt;
    return circle_curve(a.c + along * u, u, std::sqrt(rho2));
  }
  if (a.sphere) return sphere_plane(a, b);
  if (b.sphere) return sphere_plane(b, a);
  const Eigen::Vector3d v = a.n.cross(b.n);
  if (v.norm() < kParallelPlanes) return std::nullopt;
  const Eigen::Vector3d u = v.normalized();
  // The point of both planes on the plane through the origin normal to the line.
  const Eigen::Vector3d n3 = u;
  const double det = a.n.dot(b.n.cross(n3));
  Curve k;
  k.circle = false;
  k.u = u;
  k.m = (a.d * b.n.cross(n3) + b.d * n3.cross(a.n)) / det;
  return k;
}

/// Parameters where the surface s crosses the curve (transversal crossings only).
std::vector<double> crossings(const Curve& k, const Surface& s) {
  std::vector<double> out;
  if (k.circle) {
    // g(t) = gamma + alpha cos t + beta sin t.
    double alpha, beta, gamma;
    if (s.sphere) {
      const Eigen::Vector3d w = k.m - s.c;
      alpha = 2.0 * k.rho * k.e1.dot(w);
      beta = 2.0 * k.rho * k.e2.dot(w);
      gamma = w.squaredNorm() + k.rho * k.rho - s.r * s.r;
    } else {
      alpha = k.rho * s.n.dot(k.e1);
      beta = k.rho * s.n.dot(k.e2);
      gamma = s.n.dot(k.m) - s.d;
    }
    const double R = std::hypot(alpha, beta);
    if (!(R > 0.0) || !(std::abs(gamma) < R)) return out;
    const double phi = std::atan2(beta, alpha), delta = std::acos(-gamma / R);
    out = {phi - delta, phi + delta};
  } else if (s.sphere) {
    const Eigen::Vector3d w = k.m - s.c;
    const double b = k.u.dot(w), q = w.squaredNorm() - s.r * s.r;
    const double disc = b * b - q;
    if (!(disc > 0.0)) return out;
    const double root = std::sqrt(disc);
    // Stable: the larger root in magnitude first, the other from the product q.
    const double big = b > 0.0 ? -b - root : -b + root;
    out = {big, big != 0.0 ? q / big : -big};
  } else {
    const double nv = s.n.dot(k.u);
    if (std::abs(nv) < kParallelPlanes) return out;
    out = {(s.d - s.n.dot(k.m)) / nv};
  }
  return out;
}

struct Split {
  double t;
  Eigen::Vector3d p;
};

}  // namespace

std::vector<WorkspaceEdge> shell_workspace_edges(const std::vector<LegShell>& shells,
                                                 double z_floor,
                                                 const std::optional<AxisBox>& box,
                                                 double max_chord_error) {
  PMLOCI_CHECK_ARG(!shells.empty(), "shell_workspace_edges(): no shells");
  PMLOCI_CHECK_ARG(!std::isnan(z_floor) && z_floor < std::numeric_limits<double>::infinity(),
                   "shell_workspace_edges(): z_floor must be a height [m] or -infinity, got "
                       << z_floor);
  PMLOCI_CHECK_ARG(std::isfinite(max_chord_error) && max_chord_error > 0.0,
                   "shell_workspace_edges(): max_chord_error must be a length > 0 [m], got "
                       << max_chord_error);
  if (box) {
    for (int k = 0; k < 3; ++k) {
      PMLOCI_CHECK_ARG(std::isfinite(box->min[k]) && std::isfinite(box->max[k]) &&
                           box->min[k] < box->max[k],
                       "shell_workspace_edges(): the box must have finite min < max in axis "
                           << k << ", got [" << box->min[k] << ", " << box->max[k] << "]");
    }
  }
  using Kind = WorkspaceSurface::Kind;
  std::vector<Surface> surfaces;
  double scale = 0.0;
  for (std::size_t i = 0; i < shells.size(); ++i) {
    const LegShell& s = shells[i];
    PMLOCI_CHECK_ARG(s.centre.allFinite() && std::isfinite(s.r_out) && s.r_out > 0.0 &&
                         std::isfinite(s.r_in) && s.r_in < s.r_out,
                     "shell_workspace_edges(): shell " << i << " must have a finite centre and "
                         "r_in < r_out, r_out > 0; got r_in " << s.r_in << ", r_out " << s.r_out);
    scale = std::max(scale, s.r_out);
    Surface outer;
    outer.id = {Kind::outer_sphere, static_cast<int>(i)};
    outer.c = s.centre;
    outer.r = s.r_out;
    surfaces.push_back(outer);
    if (s.r_in > 0.0) {
      Surface inner = outer;
      inner.id = {Kind::inner_sphere, static_cast<int>(i)};
      inner.r = s.r_in;
      surfaces.push_back(inner);
    }
  }
  // The floor, unless it coincides with the box's bottom face (the same plane twice would give
  // every edge on it twice).
  if (std::isfinite(z_floor) && !(box && box->min.z() == z_floor)) {
    Surface floor;
    floor.id = {Kind::floor, 0};
    floor.sphere = false;
    floor.n = Eigen::Vector3d(0.0, 0.0, -1.0);
    floor.d = -z_floor;
    surfaces.push_back(floor);
  }
  if (box) {
    for (int k = 0; k < 3; ++k) {
      for (int side = 0; side < 2; ++side) {
        Surface face;
        face.id = {Kind::box_face, 2 * k + side};
        face.sphere = false;
        face.n = (side == 0 ? -1.0 : 1.0) * Eigen::Vector3d::Unit(k);
        face.d = side == 0 ? -box->min[k] : box->max[k];
        surfaces.push_back(face);
      }
    }
  }
  const int n = static_cast<int>(surfaces.size());

  // Corners of every triple i < j < k, computed once from the first pair meeting in a curve.
  std::map<std::array<int, 3>, std::vector<Eigen::Vector3d>> corners;
  auto corners_of = [&](int a, int b, int c) -> const std::vector<Eigen::Vector3d>& {
    std::array<int, 3> key{a, b, c};
    std::sort(key.begin(), key.end());
    auto it = corners.find(key);
    if (it != corners.end()) return it->second;
    std::vector<Eigen::Vector3d> points;
    const std::array<std::array<int, 3>, 3> orders{
        {{key[0], key[1], key[2]}, {key[0], key[2], key[1]}, {key[1], key[2], key[0]}}};
    for (const auto& o : orders) {
      const std::optional<Curve> k = make_curve(surfaces[static_cast<std::size_t>(o[0])],
                                                surfaces[static_cast<std::size_t>(o[1])]);
      if (!k) continue;
      for (double t : crossings(*k, surfaces[static_cast<std::size_t>(o[2])])) {
        points.push_back(k->at(t));
      }
      break;
    }
    return corners.emplace(key, points).first->second;
  };
  auto feasible = [&](const Eigen::Vector3d& p, int a, int b) {
    for (int k = 0; k < n; ++k) {
      if (k == a || k == b) continue;
      if (!(surfaces[static_cast<std::size_t>(k)].constraint(p) <= kFeasibleFraction * scale)) {
        return false;
      }
    }
    return true;
  };

  std::vector<WorkspaceEdge> edges;
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      const std::optional<Curve> curve = make_curve(surfaces[static_cast<std::size_t>(a)],
                                                    surfaces[static_cast<std::size_t>(b)]);
      if (!curve) continue;
      std::vector<Split> splits;
      for (int c = 0; c < n; ++c) {
        if (c == a || c == b) continue;
        for (const Eigen::Vector3d& p : corners_of(a, b, c)) {
          double t = curve->parameter(p);
          if (curve->circle && t < 0.0) t += 2.0 * M_PI;
          splits.push_back({t, p});
        }
      }
      std::sort(splits.begin(), splits.end(), [](const Split& x, const Split& y) {
        return x.t < y.t || (x.t == y.t && std::make_tuple(x.p.x(), x.p.y(), x.p.z()) <
                                               std::make_tuple(y.p.x(), y.p.y(), y.p.z()));
      });
      WorkspaceEdge base;
      base.first = surfaces[static_cast<std::size_t>(a)].id;
      base.second = surfaces[static_cast<std::size_t>(b)].id;
      base.centre = curve->m;
      base.normal = curve->u;
      base.radius = curve->circle ? curve->rho : 0.0;
      const double min_length = kMinArcFraction * scale;
      if (curve->circle) {
        const double step = max_chord_error < curve->rho
                                ? std::min(0.5 * M_PI, 2.0 * std::acos(1.0 - max_chord_error /
                                                                                 curve->rho))
                                : 0.5 * M_PI;
        if (splits.empty()) {
          if (!feasible(curve->at(0.0), a, b)) continue;
          const int segments = std::max(kMinCircleSegments,
                                        static_cast<int>(std::ceil(2.0 * M_PI / step)));
          WorkspaceEdge e = base;
          e.closed = true;
          for (int k = 0; k < segments; ++k) {
            e.points.push_back(curve->at(2.0 * M_PI * k / segments));
          }
          e.points.push_back(e.points.front());
          edges.push_back(std::move(e));
          continue;
        }
        for (std::size_t s = 0; s < splits.size(); ++s) {
          const Split& from = splits[s];
          const bool last = s + 1 == splits.size();
          const Split& to = last ? splits.front() : splits[s + 1];
          const double t0 = from.t, t1 = last ? to.t + 2.0 * M_PI : to.t;
          if (!((t1 - t0) * curve->rho > min_length)) continue;
          if (!feasible(curve->at(0.5 * (t0 + t1)), a, b)) continue;
          const int segments = std::max(1, static_cast<int>(std::ceil((t1 - t0) / step)));
          WorkspaceEdge e = base;
          e.points.push_back(from.p);
          for (int k = 1; k < segments; ++k) {
            e.points.push_back(curve->at(t0 + (t1 - t0) * k / segments));
          }
          e.points.push_back(to.p);
          edges.push_back(std::move(e));
        }
      } else {
        for (std::size_t s = 0; s + 1 < splits.size(); ++s) {
          const Split& from = splits[s];
          const Split& to = splits[s + 1];
          if (!(to.t - from.t > min_length)) continue;
          if (!feasible(curve->at(0.5 * (from.t + to.t)), a, b)) continue;
          WorkspaceEdge e = base;
          e.points = {from.p, to.p};
          edges.push_back(std::move(e));
        }
      }
    }
  }
  return edges;
}

std::vector<std::vector<Eigen::Vector3d>> edge_polylines(const std::vector<WorkspaceEdge>& edges) {
  std::vector<std::vector<Eigen::Vector3d>> out;
  out.reserve(edges.size());
  for (const WorkspaceEdge& e : edges) out.push_back(e.points);
  return out;
}

}  // namespace pmloci::loci
