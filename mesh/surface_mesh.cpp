#include "mesh/surface_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <unordered_map>
#include <utility>

#include <Eigen/Geometry>

#include "geometry/check.hpp"
#include "mesh/detail/mesh3.hpp"

namespace pmloci::mesh {

namespace {

using detail::Seed;

/// Bisection of the seeding grid edges stops at tolerance times this.
constexpr double kSeedPrecision = 1e-3;
/// Newton projection stops once |S| / |grad S| is below tolerance times this.
constexpr double kProjectionPrecision = 1e-6;
constexpr int kProjectionIterations = 30;
/// A vertex of the clipped surface lies on the region boundary when |R| / |grad R| is below
/// tolerance times this (Mesh_3 put it there by bisection).
constexpr double kOnRegionBoundary = 1e-2;
/// Sine of the angle between the surface and the region boundary below which the curve
/// projection is not attempted (near-tangent intersection).
constexpr double kMinCurveSine = 1e-3;
/// Faces of an open mesh with a border vertex and an angle below this [deg] are cut off.
constexpr double kBorderMinAngleDeg = 5.0;
/// Rounds of the finishing loop (file comment, step 5).
constexpr int kFinishRounds = 20;
/// A triangle is degenerate when twice its area is below this times its longest edge squared.
constexpr double kDegenerateRatio = 1e-12;
/// Bracketing of the vertex distance: the search starts at tolerance x 4^-kBracketLevels.
constexpr int kBracketLevels = 10;
constexpr int kBisections = 24;
/// Passes of the removal of faces at unbracketed vertices.
constexpr int kBracketRepairs = 3;
/// Default facet_size: the bounding-box diagonal divided by this.
constexpr double kDefaultSizeDivisor = 25.0;
/// The tolerance may be at most this fraction of the box diagonal (a coarser "mesh" is no
/// approximation of the surface).
constexpr double kMaxRelativeTolerance = 0.05;
/// Tolerance, facet size and edge size must be at least this fraction of the box diagonal: below,
/// the coordinates' rounding (and Mesh_3's integer arithmetic of the protecting balls) fail.
constexpr double kMinRelativeLength = 1e-7;
/// A facet whose Delaunay ball has radius r has at most this area over r^2 (equilateral).
const double kMaxFacetAreaOverSize2 = 3.0 * std::sqrt(3.0) / 4.0;
/// Memory of the mesher per triangle of the result [bytes], for the estimate in messages
/// (measured: peak RSS of `pmloci export` over triangles, case-2 locus of the prototype at 0.5 mm:
/// 71 MB for 16 567 triangles; 984 MB when stopped at 500 000 vertices).
constexpr double kBytesPerTriangle = 4300.0;

void check_inputs(const MeshBounds& b, const SurfaceMeshOptions& o) {
  PMLOCI_CHECK_ARG(std::isfinite(o.tolerance) && o.tolerance > 0.0,
                   "surface mesh: tolerance must be a finite number > 0, got " << o.tolerance);
  PMLOCI_CHECK_ARG(std::isfinite(o.facet_angle_deg) && o.facet_angle_deg > 0.0 &&
                       o.facet_angle_deg <= 30.0,
                   "surface mesh: facet_angle_deg must be in (0, 30], got " << o.facet_angle_deg);
  PMLOCI_CHECK_ARG(std::isfinite(o.facet_size) && o.facet_size >= 0.0,
                   "surface mesh: facet_size must be >= 0 (0: automatic), got " << o.facet_size);
  PMLOCI_CHECK_ARG(o.seed_grid >= 4 && o.seed_grid <= 400,
                   "surface mesh: seed_grid must be in [4, 400], got " << o.seed_grid);
  for (int k = 0; k < 3; ++k) {
    PMLOCI_CHECK_ARG(std::isfinite(b.min[k]) && std::isfinite(b.max[k]) && b.min[k] < b.max[k],
                     "surface mesh: the bounding box must have finite min < max in axis "
                         << k << ", got [" << b.min[k] << ", " << b.max[k] << "]");
  }
  PMLOCI_CHECK_ARG(std::isfinite(o.edge_size) && o.edge_size >= 0.0,
                   "surface mesh: edge_size must be >= 0 (0: automatic), got " << o.edge_size);
  for (std::size_t f = 0; f < o.features.size(); ++f) {
    const Polyline& line = o.features[f];
    const bool closed = line.size() >= 2 && line.front() == line.back();
    PMLOCI_CHECK_ARG(line.size() >= (closed ? 4u : 2u),
                     "surface mesh: features[" << f << "] must have >= 2 points (a closed "
                         "polyline >= 4, its first point repeated), got " << line.size());
    for (std::size_t i = 0; i < line.size(); ++i) {
      const Eigen::Vector3d& p = line[i];
      PMLOCI_CHECK_ARG(p.allFinite() && (p.array() >= b.min.array()).all() &&
                           (p.array() <= b.max.array()).all(),
                       "surface mesh: features[" << f << "][" << i << "] must be a finite point "
                           "inside the bounding box, got (" << p.x() << ", " << p.y() << ", "
                           << p.z() << ")");
      PMLOCI_CHECK_ARG(i == 0 || p != line[i - 1], "surface mesh: features["
                                                       << f << "] repeats point " << i);
    }
  }
}

/// Smallest circumradius of consecutive point triples of the features (infinity if straight).
double min_feature_radius(const std::vector<Polyline>& features) {
  double best = std::numeric_limits<double>::infinity();
  for (const Polyline& line : features) {
    const bool closed = line.front() == line.back();
    const std::size_t n = closed ? line.size() - 1 : line.size();  // distinct points
    const std::size_t triples = closed ? n : (n >= 3 ? n - 2 : 0);
    for (std::size_t i = 0; i < triples; ++i) {
      const Eigen::Vector3d& a = line[i];
      const Eigen::Vector3d& b = line[(i + 1) % n];
      const Eigen::Vector3d& c = line[(i + 2) % n];
      const double twice_area = (b - a).cross(c - a).norm();
      if (!(twice_area > 0.0)) continue;
      best = std::min(best, (b - a).norm() * (c - b).norm() * (a - c).norm() / (2.0 * twice_area));
    }
  }
  return best;
}

/// Newton projection onto S = 0 along grad S; returns false if it did not converge (the point
/// is then left where the last accepted step put it).


/// Labels of Mesh_3 and which patches to keep. `keep(a, b)` for a < b says whether the facets
/// between labels a and b are output; normals point from a to b.
struct LabelProblem {
  detail::Labeling label;
  std::function<bool(int, int)> keep;
  ScalarField S;
  GradientField grad;
  ScalarField region;            ///< empty for a region boundary (no clipping surface)
  GradientField region_grad;
  bool closed = false;
  bool normal_to_high = true;  ///< normals towards the higher label (else the lower)
};

/// Seeds on the grid edges whose end labels differ (bisected to `precision`), thinned greedily
/// to one per `min_separation`.
std::vector<Seed> grid_seeds(const detail::Labeling& label, const MeshBounds& box, int n,
                             double precision, double min_separation) {
  const Eigen::Vector3d step = (box.max - box.min) / double(n - 1);
  auto node = [&](int i, int j, int k) {
    return Eigen::Vector3d(box.min.x() + i * step.x(), box.min.y() + j * step.y(),
                           box.min.z() + k * step.z());
  };
  std::vector<int> labels(static_cast<std::size_t>(n) * n * n);
  auto at = [n](int i, int j, int k) { return (static_cast<std::size_t>(i) * n + j) * n + k; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) labels[at(i, j, k)] = label(node(i, j, k));

  // Candidates on grid edges; a hash grid of cell min_separation for the thinning (cell indices
  // are clamped and hashed in unsigned arithmetic: any separation, however small, is safe).
  std::vector<Seed> seeds;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> buckets;
  const double cells_per_axis = 4.0e9;
  auto cell = [&](double v, double lo) {
    const double c = std::floor((v - lo) / min_separation);
    return static_cast<std::int64_t>(std::clamp(c, -cells_per_axis, cells_per_axis));
  };
  auto key = [&](const Eigen::Vector3d& p, int dx, int dy, int dz) {
    const auto ix = static_cast<std::uint64_t>(cell(p.x(), box.min.x()) + dx);
    const auto iy = static_cast<std::uint64_t>(cell(p.y(), box.min.y()) + dy);
    const auto iz = static_cast<std::uint64_t>(cell(p.z(), box.min.z()) + dz);
    return (ix * 1000003ULL + iy) * 1000003ULL + iz;
  };
  auto add = [&](Eigen::Vector3d p0, int l0, Eigen::Vector3d p1, int l1) {
    if (l0 == l1 || (l0 == 0 && l1 == 0)) return;
    for (int it = 0; it < 200 && (p1 - p0).norm() > precision; ++it) {
      const Eigen::Vector3d mid = 0.5 * (p0 + p1);
      const int lm = label(mid);
      if (lm != l0) {
        p1 = mid;
        l1 = lm;
      } else {
        p0 = mid;
      }
    }
    if (l0 == l1) return;
    const Eigen::Vector3d p = 0.5 * (p0 + p1);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = buckets.find(key(p, dx, dy, dz));
          if (it == buckets.end()) continue;
          for (std::size_t s : it->second) {
            if ((seeds[s].p - p).norm() < min_separation) return;
          }
        }
    buckets[key(p, 0, 0, 0)].push_back(seeds.size());
    seeds.push_back(Seed{p, std::min(l0, l1), std::max(l0, l1)});
  };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const int l = labels[at(i, j, k)];
        if (i + 1 < n) add(node(i, j, k), l, node(i + 1, j, k), labels[at(i + 1, j, k)]);
        if (j + 1 < n) add(node(i, j, k), l, node(i, j + 1, k), labels[at(i, j + 1, k)]);
        if (k + 1 < n) add(node(i, j, k), l, node(i, j, k + 1), labels[at(i, j, k + 1)]);
      }
  return seeds;
}

/// Estimated triangle count of the mesh (file comment, step 2): the area of the kept patches
/// (cells of the seeding grid whose corners have both labels of a kept patch, a cell face each)
/// over the area of a facet of circumradius r = min(facet_size, sqrt(2 tolerance / kappa)) (the
/// facet_distance criterion on a sphere of curvature kappa: sagitta r^2 kappa / 2), kappa the
/// upper quartile of the normal's variation at the seeds; times 4 for Delaunay facets that are
/// not equilateral (calibrated: the case-2 locus of the prototype at (10, 30, 30) deg, 0.5 mm,
/// is estimated at 15 900 triangles and has 16 567); and at least the feature length over
/// edge_size.
double estimate_triangles(const LabelProblem& problem, const detail::Labeling& label,
                          const MeshBounds& box, const SurfaceMeshOptions& o,
                          const std::vector<Seed>& seeds, double size, double edge) {
  const int n = o.seed_grid;
  const Eigen::Vector3d cell = (box.max - box.min) / double(n - 1);
  auto node = [&](int i, int j, int k) {
    return Eigen::Vector3d(box.min.x() + i * cell.x(), box.min.y() + j * cell.y(),
                           box.min.z() + k * cell.z());
  };
  std::vector<int> labels(static_cast<std::size_t>(n) * n * n);
  auto at = [n](int i, int j, int k) { return (static_cast<std::size_t>(i) * n + j) * n + k; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) labels[at(i, j, k)] = label(node(i, j, k));
  std::size_t crossed = 0;
  for (int i = 0; i + 1 < n; ++i)
    for (int j = 0; j + 1 < n; ++j)
      for (int k = 0; k + 1 < n; ++k) {
        bool has[3] = {false, false, false};
        for (int c = 0; c < 8; ++c) {
          const int l = labels[at(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1))];
          if (l >= 0 && l <= 2) has[l] = true;
        }
        bool kept = false;
        for (int a = 0; a < 3; ++a)
          for (int b = a + 1; b < 3; ++b) kept |= has[a] && has[b] && problem.keep(a, b);
        crossed += kept ? 1 : 0;
      }
  const double face = std::min({cell.x() * cell.y(), cell.y() * cell.z(), cell.x() * cell.z()});
  std::vector<double> kappa;
  auto unit_normal = [&problem](const Eigen::Vector3d& p) -> Eigen::Vector3d {
    const Eigen::Vector3d g = problem.grad(p);
    const double len = g.norm();
    return len > 0.0 && std::isfinite(len) ? Eigen::Vector3d(g / len) : Eigen::Vector3d::Zero();
  };
  const double delta = 0.1 * size;
  for (const Seed& s : seeds) {
    if (!problem.keep(s.a, s.b)) continue;
    const Eigen::Vector3d n0 = unit_normal(s.p);
    if (n0.isZero()) continue;
    const Eigen::Vector3d t1 = n0.unitOrthogonal(), t2 = n0.cross(t1);
    double k = 0.0;
    for (const Eigen::Vector3d& t : {t1, t2}) {
      const Eigen::Vector3d n1 = unit_normal(s.p + delta * t);
      if (!n1.isZero()) k = std::max(k, (n1 - n0).norm() / delta);
    }
    kappa.push_back(k);
  }
  double r = size;
  if (!kappa.empty()) {
    const std::size_t q = kappa.size() * 3 / 4;
    std::nth_element(kappa.begin(), kappa.begin() + static_cast<std::ptrdiff_t>(q), kappa.end());
    if (kappa[q] > 0.0) r = std::min(r, std::sqrt(2.0 * o.tolerance / kappa[q]));
  }
  double feature_length = 0.0;
  for (const Polyline& l : o.features) {
    for (std::size_t i = 1; i < l.size(); ++i) feature_length += (l[i] - l[i - 1]).norm();
  }
  return std::max(4.0 * double(crossed) * face / (kMaxFacetAreaOverSize2 * r * r),
                  feature_length / edge);
}

/// A root of S on the line p + t n, |t| <= max_t, by bisection of a sign change nearest to p
/// (searched at max_t 4^-k, k = kBracketLevels ... 0). Returns the bracket's far end |t| (an
/// upper bound of the distance to that root) and moves p onto the bracket's midpoint if `move`.
std::optional<double> bracket_root(const ScalarField& S, Eigen::Vector3d& p,
                                   const Eigen::Vector3d& n, double max_t, bool move) {
  const double s0 = S(p);
  if (!std::isfinite(s0)) return std::nullopt;
  if (s0 == 0.0) return 0.0;
  for (int level = kBracketLevels; level >= 0; --level) {
    const double d = max_t * std::pow(0.25, level);
    for (const double sign : {1.0, -1.0}) {
      const double s1 = S(p + sign * d * n);
      if (!std::isfinite(s1) || ((s1 > 0.0) == (s0 > 0.0) && s1 != 0.0)) continue;
      double lo = 0.0, hi = d;  // S(p + sign lo n) has the sign of s0, S(p + sign hi n) not
      for (int it = 0; it < kBisections; ++it) {
        const double mid = 0.5 * (lo + hi);
        const double sm = S(p + sign * mid * n);
        if (sm != 0.0 && (sm > 0.0) == (s0 > 0.0)) {
          lo = mid;
        } else {
          hi = mid;
        }
      }
      if (move) p += sign * 0.5 * (lo + hi) * n;
      return move ? 0.5 * (hi - lo) : hi;
    }
  }
  return std::nullopt;
}

/// Newton projection onto S = 0 along grad S; false if it did not converge within `tolerance`.
bool project(const ScalarField& S, const GradientField& grad, double tolerance,
             Eigen::Vector3d& p) {
  const Eigen::Vector3d start = p;
  Eigen::Vector3d q = p;
  for (int it = 0; it < kProjectionIterations; ++it) {
    const double v = S(q);
    const Eigen::Vector3d g = grad(q);
    const double g2 = g.squaredNorm();
    if (!(g2 > 0.0) || !std::isfinite(v) || !std::isfinite(g2)) return false;
    if (std::abs(v) / std::sqrt(g2) <= tolerance * kProjectionPrecision) {
      p = q;
      return true;
    }
    const Eigen::Vector3d next = q - (v / g2) * g;
    if ((next - start).norm() > tolerance) return false;
    q = next;
  }
  return false;
}

/// Gauss-Newton projection onto the curve {S = 0} ∩ {R = 0} (minimum-norm steps solving the
/// two linearised equations); the total move is bounded by `max_move`. False when the two
/// gradients are (nearly) parallel or it does not converge.
bool project_to_curve(const ScalarField& S, const GradientField& gS, const ScalarField& R,
                      const GradientField& gR, double tolerance, double max_move,
                      Eigen::Vector3d& p) {
  const Eigen::Vector3d start = p;
  Eigen::Vector3d q = p;
  for (int it = 0; it < kProjectionIterations; ++it) {
    const double s = S(q), r = R(q);
    const Eigen::Vector3d a = gS(q), b = gR(q);
    const double na = a.norm(), nb = b.norm();
    if (!(na > 0.0) || !(nb > 0.0) || !std::isfinite(s) || !std::isfinite(r)) return false;
    if (std::abs(s) / na <= tolerance * kProjectionPrecision &&
        std::abs(r) / nb <= tolerance * kProjectionPrecision) {
      p = q;
      return true;
    }
    Eigen::Matrix<double, 2, 3> J;
    J.row(0) = a.transpose() / na;
    J.row(1) = b.transpose() / nb;
    const Eigen::Matrix2d JJ = J * J.transpose();
    if (JJ.determinant() < kMinCurveSine * kMinCurveSine) return false;
    const Eigen::Vector2d f(-s / na, -r / nb);
    const Eigen::Vector3d next = q + J.transpose() * JJ.inverse() * f;
    if ((next - start).norm() > max_move) return false;
    q = next;
  }
  return false;
}

double triangle_min_angle_deg(const Eigen::Vector3d (&p)[3]) {
  double smallest = 180.0;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d e1 = p[(k + 1) % 3] - p[k], e2 = p[(k + 2) % 3] - p[k];
    smallest = std::min(smallest, std::atan2(e1.cross(e2).norm(), e1.dot(e2)) * 180.0 / M_PI);
  }
  return smallest;
}

/// Topology of a triangle list: faces per undirected edge with their direction.
struct EdgeUse {
  int face;
  bool forward;  ///< the face traverses the edge from the smaller index to the larger
};
using EdgeKey = std::uint64_t;
EdgeKey edge_key(int a, int b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b)),
             hi = static_cast<std::uint64_t>(std::max(a, b));
  return (lo << 32) | hi;
}
std::unordered_map<EdgeKey, std::vector<EdgeUse>> edge_map(
    const std::vector<std::array<int, 3>>& tris) {
  std::unordered_map<EdgeKey, std::vector<EdgeUse>> edges;
  edges.reserve(tris.size() * 2);
  for (int f = 0; f < static_cast<int>(tris.size()); ++f) {
    const auto& t = tris[static_cast<std::size_t>(f)];
    for (int k = 0; k < 3; ++k) {
      const int a = t[static_cast<std::size_t>(k)], b = t[static_cast<std::size_t>((k + 1) % 3)];
      edges[edge_key(a, b)].push_back({f, a < b});
    }
  }
  return edges;
}

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[static_cast<std::size_t>(x)] != x) {
      x = parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
    }
    return x;
  }
  void unite(int a, int b) { parent[static_cast<std::size_t>(find(a))] = find(b); }
};

/// Welds exactly coincident points; returns the new index of every old point.
std::vector<int> weld(const std::vector<Eigen::Vector3d>& points,
                      std::vector<Eigen::Vector3d>& welded) {
  std::map<std::array<double, 3>, int> index;
  std::vector<int> map(points.size());
  welded.clear();
  for (std::size_t k = 0; k < points.size(); ++k) {
    const std::array<double, 3> key{points[k].x(), points[k].y(), points[k].z()};
    auto it = index.find(key);
    if (it == index.end()) {
      it = index.emplace(key, static_cast<int>(welded.size())).first;
      welded.push_back(points[k]);
    }
    map[k] = it->second;
  }
  return map;
}

bool degenerate(const std::vector<Eigen::Vector3d>& v, const std::array<int, 3>& t) {
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return true;
  const Eigen::Vector3d& a = v[static_cast<std::size_t>(t[0])];
  const Eigen::Vector3d& b = v[static_cast<std::size_t>(t[1])];
  const Eigen::Vector3d& c = v[static_cast<std::size_t>(t[2])];
  const double longest = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  return !((b - a).cross(c - a).norm() > kDegenerateRatio * longest);
}

std::array<int, 3> sorted(std::array<int, 3> t) {
  std::sort(t.begin(), t.end());
  return t;
}

/// Counts of the topological checks (MeshQuality) of a welded triangle list.
struct Topology {
  std::size_t non_manifold_edges = 0, pinched = 0, inconsistent = 0, border = 0;
  std::vector<int> component;  ///< per face
  std::size_t components = 0;
  std::vector<char> bad_face;  ///< faces at a non-manifold edge, inconsistent edge or pinch
};

Topology topology(const std::vector<std::array<int, 3>>& tris, std::size_t n_vertices,
                  bool keep_largest_fan) {
  Topology topo;
  topo.bad_face.assign(tris.size(), 0);
  const auto edges = edge_map(tris);
  UnionFind faces(tris.size());
  for (const auto& [key, uses] : edges) {
    if (uses.size() == 1) ++topo.border;
    if (uses.size() > 2) {
      ++topo.non_manifold_edges;
      for (const EdgeUse& u : uses) topo.bad_face[static_cast<std::size_t>(u.face)] = 1;
      continue;
    }
    if (uses.size() == 2) {
      faces.unite(uses[0].face, uses[1].face);
      if (uses[0].forward == uses[1].forward) {
        ++topo.inconsistent;
        topo.bad_face[static_cast<std::size_t>(uses[0].face)] = 1;
        topo.bad_face[static_cast<std::size_t>(uses[1].face)] = 1;
      }
    }
  }
  // Fans at every vertex: its faces joined through its manifold edges.
  std::vector<std::vector<int>> around(n_vertices);
  for (int f = 0; f < static_cast<int>(tris.size()); ++f) {
    for (int v : tris[static_cast<std::size_t>(f)]) around[static_cast<std::size_t>(v)].push_back(f);
  }
  for (std::size_t v = 0; v < n_vertices; ++v) {
    const std::vector<int>& fs = around[v];
    if (fs.size() < 2) continue;
    std::map<int, int> local;
    for (std::size_t k = 0; k < fs.size(); ++k) local[fs[k]] = static_cast<int>(k);
    UnionFind fan(fs.size());
    for (int f : fs) {
      for (int w : tris[static_cast<std::size_t>(f)]) {
        if (w == static_cast<int>(v)) continue;
        const auto it = edges.find(edge_key(static_cast<int>(v), w));
        if (it == edges.end() || it->second.size() != 2) continue;
        fan.unite(local[it->second[0].face], local[it->second[1].face]);
      }
    }
    std::map<int, std::size_t> size;
    for (std::size_t k = 0; k < fs.size(); ++k) ++size[fan.find(static_cast<int>(k))];
    if (size.size() < 2) continue;
    ++topo.pinched;
    int largest = size.begin()->first;
    for (const auto& [root, count] : size) {
      if (count > size[largest]) largest = root;
    }
    for (std::size_t k = 0; k < fs.size(); ++k) {
      if (!keep_largest_fan || fan.find(static_cast<int>(k)) != largest) {
        topo.bad_face[static_cast<std::size_t>(fs[k])] = 1;
      }
    }
  }
  std::map<int, int> ids;
  topo.component.resize(tris.size());
  for (std::size_t f = 0; f < tris.size(); ++f) {
    const int root = faces.find(static_cast<int>(f));
    const auto it = ids.emplace(root, static_cast<int>(ids.size())).first;
    topo.component[f] = it->second;
  }
  topo.components = ids.size();
  return topo;
}

/// Drops unused vertices.
TriangleMesh compact(const std::vector<Eigen::Vector3d>& v,
                     const std::vector<std::array<int, 3>>& tris) {
  TriangleMesh out;
  std::vector<int> map(v.size(), -1);
  for (const auto& t : tris) {
    std::array<int, 3> u{};
    for (std::size_t k = 0; k < 3; ++k) {
      int& m = map[static_cast<std::size_t>(t[k])];
      if (m < 0) {
        m = static_cast<int>(out.vertices.size());
        out.vertices.push_back(v[static_cast<std::size_t>(t[k])]);
      }
      u[k] = m;
    }
    out.triangles.push_back(u);
  }
  return out;
}

Eigen::Vector3d face_normal(const TriangleMesh& m, const std::array<int, 3>& t) {
  const Eigen::Vector3d& a = m.vertices[static_cast<std::size_t>(t[0])];
  return (m.vertices[static_cast<std::size_t>(t[1])] - a)
      .cross(m.vertices[static_cast<std::size_t>(t[2])] - a);
}

Eigen::Vector3d centroid(const TriangleMesh& m, const std::array<int, 3>& t) {
  return (m.vertices[static_cast<std::size_t>(t[0])] + m.vertices[static_cast<std::size_t>(t[1])] +
          m.vertices[static_cast<std::size_t>(t[2])]) / 3.0;
}

/// Area-weighted vertex normals (unit; zero where undefined).
std::vector<Eigen::Vector3d> vertex_normals(const TriangleMesh& m) {
  std::vector<Eigen::Vector3d> n(m.vertices.size(), Eigen::Vector3d::Zero());
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d fn = face_normal(m, t);
    for (int v : t) n[static_cast<std::size_t>(v)] += fn;
  }
  for (Eigen::Vector3d& x : n) {
    const double len = x.norm();
    x = len > 0.0 ? Eigen::Vector3d(x / len) : Eigen::Vector3d::Zero();
  }
  return n;
}

/// Bracketed distance of every vertex (MeshQuality::max_vertex_distance); NaN where S has no
/// sign change within +-tolerance on the vertex's normal line.
std::vector<double> vertex_distances(const TriangleMesh& m, const ScalarField& S,
                                     const GradientField& grad, double tolerance) {
  const std::vector<Eigen::Vector3d> normals = vertex_normals(m);
  std::vector<double> out(m.vertices.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t k = 0; k < m.vertices.size(); ++k) {
    Eigen::Vector3d p = m.vertices[k];
    Eigen::Vector3d n = normals[k];
    if (n.isZero()) n = grad(p).normalized();
    if (const std::optional<double> d = bracket_root(S, p, n, tolerance, false)) out[k] = *d;
  }
  return out;
}

/// Orients every component of a consistently oriented mesh along grad S (the majority of its
/// faces' normal . grad S; outward for a region boundary {F <= 0}, cavities included). True if
/// any flipped.
bool orient_components(TriangleMesh& m, const GradientField& grad) {
  const Topology topo = topology(m.triangles, m.vertices.size(), true);
  std::vector<double> score(topo.components, 0.0);
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    const auto& t = m.triangles[f];
    const Eigen::Vector3d n = face_normal(m, t);
    // Along grad S: for a region boundary grad F points outward, also on a cavity's surface.
    const double d = n.dot(grad(centroid(m, t)));
    const double s = d > 0.0 ? 1.0 : (d < 0.0 ? -1.0 : 0.0);
    score[static_cast<std::size_t>(topo.component[f])] += s;
  }
  bool flipped = false;
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    if (score[static_cast<std::size_t>(topo.component[f])] < 0.0) {
      std::swap(m.triangles[f][1], m.triangles[f][2]);
      flipped = true;
    }
  }
  return flipped;
}

/// Propagates a consistent orientation through the manifold edges of every component (faces
/// are flipped to agree with the first face reached, breadth first).
void propagate_orientation(std::vector<std::array<int, 3>>& tris) {
  const auto edges = edge_map(tris);
  std::vector<char> seen(tris.size(), 0);
  std::vector<int> queue;
  for (std::size_t start = 0; start < tris.size(); ++start) {
    if (seen[start]) continue;
    seen[start] = 1;
    queue.assign(1, static_cast<int>(start));
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const auto& t = tris[static_cast<std::size_t>(queue[q])];
      for (int k = 0; k < 3; ++k) {
        const int a = t[static_cast<std::size_t>(k)], b = t[static_cast<std::size_t>((k + 1) % 3)];
        const auto it = edges.find(edge_key(a, b));
        if (it->second.size() != 2) continue;
        const int other = it->second[0].face == queue[q] ? it->second[1].face : it->second[0].face;
        auto& u = tris[static_cast<std::size_t>(other)];
        if (seen[static_cast<std::size_t>(other)]) continue;
        seen[static_cast<std::size_t>(other)] = 1;
        // The neighbour must traverse the edge b -> a.
        bool same = false;
        for (int j = 0; j < 3; ++j) {
          same |= u[static_cast<std::size_t>(j)] == a && u[static_cast<std::size_t>((j + 1) % 3)] == b;
        }
        if (same) std::swap(u[1], u[2]);
        queue.push_back(other);
      }
    }
  }
}

}  // namespace

TriangleMesh finish_mesh(const TriangleMesh& soup, const GradientField& grad, bool closed,
                         MeshRepairs& repairs) {
  std::vector<Eigen::Vector3d> v;
  const std::vector<int> map = weld(soup.vertices, v);
  repairs.welded_points += soup.vertices.size() - v.size();
  std::vector<std::array<int, 3>> tris;
  tris.reserve(soup.triangles.size());
  for (const auto& t : soup.triangles) {
    tris.push_back({map[static_cast<std::size_t>(t[0])], map[static_cast<std::size_t>(t[1])],
                    map[static_cast<std::size_t>(t[2])]});
  }
  auto remove = [&tris](const std::vector<char>& bad) {
    std::vector<std::array<int, 3>> kept;
    kept.reserve(tris.size());
    for (std::size_t f = 0; f < tris.size(); ++f) {
      if (!bad[f]) kept.push_back(tris[f]);
    }
    const std::size_t removed = tris.size() - kept.size();
    tris.swap(kept);
    return removed;
  };
  for (int round = 0; round < kFinishRounds; ++round) {
    std::size_t changed = 0;
    {  // degenerate and duplicate faces
      std::vector<char> bad(tris.size(), 0);
      std::map<std::array<int, 3>, std::size_t> seen;
      std::size_t deg = 0, dup = 0;
      for (std::size_t f = 0; f < tris.size(); ++f) {
        if (degenerate(v, tris[f])) {
          bad[f] = 1;
          ++deg;
        } else if (!seen.emplace(sorted(tris[f]), f).second) {
          bad[f] = 1;
          ++dup;
        }
      }
      repairs.degenerate_removed += deg;
      repairs.duplicate_removed += dup;
      changed += remove(bad);
    }
    propagate_orientation(tris);
    {  // singular places: non-manifold edges, inconsistent edges, pinched vertices
      const Topology topo = topology(tris, v.size(), true);
      const std::size_t removed = remove(topo.bad_face);
      repairs.singular_faces_removed += removed;
      changed += removed;
    }
    TriangleMesh m{v, tris};
    if (orient_components(m, grad)) repairs.reversed = true;
    tris = m.triangles;
    if (!closed) {  // folds: faces against grad S; slivers on the border
      const auto edges = edge_map(tris);
      std::vector<char> on_border(v.size(), 0);
      for (const auto& [key, uses] : edges) {
        if (uses.size() == 1) {
          on_border[static_cast<std::size_t>(key >> 32)] = 1;
          on_border[static_cast<std::size_t>(key & 0xFFFFFFFFULL)] = 1;
        }
      }
      std::vector<char> bad(tris.size(), 0);
      for (std::size_t f = 0; f < tris.size(); ++f) {
        const auto& t = tris[f];
        const Eigen::Vector3d p[3] = {v[static_cast<std::size_t>(t[0])],
                                      v[static_cast<std::size_t>(t[1])],
                                      v[static_cast<std::size_t>(t[2])]};
        const bool border = on_border[static_cast<std::size_t>(t[0])] ||
                            on_border[static_cast<std::size_t>(t[1])] ||
                            on_border[static_cast<std::size_t>(t[2])];
        const double d = (p[1] - p[0]).cross(p[2] - p[0]).dot(grad((p[0] + p[1] + p[2]) / 3.0));
        bad[f] = d < 0.0 || (border && triangle_min_angle_deg(p) < kBorderMinAngleDeg);
      }
      const std::size_t removed = remove(bad);
      repairs.singular_faces_removed += removed;
      changed += removed;
    }
    {  // stray components
      const Topology topo = topology(tris, v.size(), true);
      std::vector<std::size_t> size(topo.components, 0);
      for (int c : topo.component) ++size[static_cast<std::size_t>(c)];
      std::vector<char> bad(tris.size(), 0);
      for (std::size_t f = 0; f < tris.size(); ++f) {
        bad[f] = size[static_cast<std::size_t>(topo.component[f])] < kMinComponentTriangles;
      }
      const std::size_t removed = remove(bad);
      repairs.small_components_removed += removed;
      changed += removed;
    }
    if (changed > 0) continue;
    // A manifold, consistently oriented mesh now: remove the faces that intersect others.
    const TriangleMesh m2 = compact(v, tris);
    const auto pairs = self_intersecting_pairs(m2);
    if (pairs.empty()) return m2;
    std::vector<char> bad(tris.size(), 0);
    for (const auto& [a, b] : pairs) bad[static_cast<std::size_t>(a)] = bad[static_cast<std::size_t>(b)] = 1;
    repairs.self_intersecting_removed += remove(bad);
  }
  return compact(v, tris);
}

MeshQuality check_mesh(const TriangleMesh& input, const ScalarField& S, const GradientField& grad,
                       const ScalarField& R, const GradientField& grad_R, double tolerance,
                       bool expect_closed) {
  MeshQuality q;
  TriangleMesh m;
  {
    const std::vector<int> map = weld(input.vertices, m.vertices);
    for (const auto& t : input.triangles) {
      m.triangles.push_back({map[static_cast<std::size_t>(t[0])], map[static_cast<std::size_t>(t[1])],
                             map[static_cast<std::size_t>(t[2])]});
    }
    m = compact(m.vertices, m.triangles);
  }
  q.vertices = m.vertices.size();
  q.triangles = m.triangles.size();
  std::set<std::array<int, 3>> seen;
  for (const auto& t : m.triangles) {
    if (degenerate(m.vertices, t)) ++q.degenerate_faces;
    if (!seen.insert(sorted(t)).second) ++q.duplicate_faces;
  }
  const Topology topo = topology(m.triangles, m.vertices.size(), false);
  q.non_manifold_edges = topo.non_manifold_edges;
  q.non_manifold_vertices = topo.pinched;
  q.inconsistent_edges = topo.inconsistent;
  q.border_edges = topo.border;
  q.closed = q.border_edges == 0 && q.triangles > 0;
  q.components = topo.components;
  std::vector<std::size_t> size(topo.components, 0);
  for (int c : topo.component) ++size[static_cast<std::size_t>(c)];
  for (std::size_t s : size) q.small_components += s < kMinComponentTriangles ? 1 : 0;
  q.valid = q.triangles > 0 && q.non_manifold_edges == 0 && q.non_manifold_vertices == 0 &&
            q.inconsistent_edges == 0 && q.degenerate_faces == 0 && q.duplicate_faces == 0;
  if (q.valid) q.self_intersections = self_intersecting_pairs(m).size();
  // Border edges off the clip.
  std::vector<char> on_border(m.vertices.size(), 0);
  for (const auto& [key, uses] : edge_map(m.triangles)) {
    if (uses.size() != 1) continue;
    const std::size_t a = key >> 32, b = key & 0xFFFFFFFFULL;
    on_border[a] = on_border[b] = 1;
    if (!R) continue;
    auto off = [&](std::size_t i) {
      const Eigen::Vector3d& p = m.vertices[i];
      return !(std::abs(R(p)) <= tolerance * grad_R(p).norm());
    };
    if (off(a) || off(b)) ++q.border_edges_off_clip;
  }
  // Distances by bracketing along the vertex normals.
  double sum2 = 0.0;
  for (const double d : vertex_distances(m, S, grad, tolerance)) {
    if (!(d >= 0.0)) {
      ++q.unbracketed_vertices;
      continue;
    }
    q.max_vertex_distance = std::max(q.max_vertex_distance, d);
    sum2 += d * d;
  }
  q.rms_vertex_distance = q.vertices > 0 ? std::sqrt(sum2 / double(q.vertices)) : 0.0;
  q.min_angle_deg = q.triangles > 0 ? 180.0 : 0.0;
  q.min_interior_angle_deg = q.min_angle_deg;
  std::size_t agree = 0;
  double volume = 0.0;
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d p[3] = {m.vertices[static_cast<std::size_t>(t[0])],
                                  m.vertices[static_cast<std::size_t>(t[1])],
                                  m.vertices[static_cast<std::size_t>(t[2])]};
    const bool touches_border = on_border[static_cast<std::size_t>(t[0])] ||
                                on_border[static_cast<std::size_t>(t[1])] ||
                                on_border[static_cast<std::size_t>(t[2])];
    double longest = 0.0, perimeter = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double e = (p[(k + 1) % 3] - p[k]).norm();
      longest = std::max(longest, e);
      perimeter += e;
    }
    const double angle = triangle_min_angle_deg(p);
    q.min_angle_deg = std::min(q.min_angle_deg, angle);
    if (!touches_border) q.min_interior_angle_deg = std::min(q.min_interior_angle_deg, angle);
    const Eigen::Vector3d normal = (p[1] - p[0]).cross(p[2] - p[0]);
    const double area = 0.5 * normal.norm();
    q.area += area;
    volume += p[0].dot(p[1].cross(p[2])) / 6.0;
    q.max_aspect_ratio = std::max(
        q.max_aspect_ratio, area > 0.0 ? longest * perimeter / (4.0 * std::sqrt(3.0) * area)
                                       : std::numeric_limits<double>::infinity());
    const Eigen::Vector3d c = (p[0] + p[1] + p[2]) / 3.0;
    const Eigen::Vector3d g = grad(c);
    q.max_centroid_distance = std::max(q.max_centroid_distance, std::abs(S(c)) / g.norm());
    if (!(normal.dot(g) < 0.0)) ++agree;
  }
  q.misoriented_faces = q.triangles - agree;
  if (expect_closed) {
    q.volume = q.closed ? volume : 0.0;
    q.oriented = q.closed && q.valid && volume > 0.0;
  } else {
    q.oriented = q.triangles > 0 && q.misoriented_faces == 0 && q.inconsistent_edges == 0;
  }
  return q;
}

std::vector<MeshCheck> mesh_checks(const MeshQuality& q, double tolerance, bool expect_closed) {
  auto zero = [](const std::string& name, std::size_t n) {
    return MeshCheck{name, static_cast<double>(n), n == 0};
  };
  std::vector<MeshCheck> checks{
      MeshCheck{"valid", q.valid ? 1.0 : 0.0, q.valid},
      zero("non_manifold_edges", q.non_manifold_edges),
      zero("non_manifold_vertices", q.non_manifold_vertices),
      zero("degenerate_faces", q.degenerate_faces),
      zero("duplicate_faces", q.duplicate_faces),
      zero("inconsistent_edges", q.inconsistent_edges),
      zero("self_intersections", q.self_intersections),
      zero("small_components", q.small_components),
      MeshCheck{"oriented", q.oriented ? 1.0 : 0.0, q.oriented},
      zero("unbracketed_vertices", q.unbracketed_vertices),
      MeshCheck{"max_vertex_distance", q.max_vertex_distance,
                q.max_vertex_distance <= tolerance}};
  if (expect_closed) checks.push_back(MeshCheck{"closed", q.closed ? 1.0 : 0.0, q.closed});
  return checks;
}

namespace {

SurfaceMeshResult run_mesher(const LabelProblem& problem, const MeshBounds& box,
                             const SurfaceMeshOptions& o) {
  check_inputs(box, o);
  const double diagonal = (box.max - box.min).norm();
  PMLOCI_CHECK_ARG(o.tolerance <= kMaxRelativeTolerance * diagonal,
                   "surface mesh: tolerance must be at most " << kMaxRelativeTolerance
                       << " of the meshing box's diagonal (" << diagonal << "), got "
                       << o.tolerance);
  PMLOCI_CHECK_ARG(o.tolerance >= kMinRelativeLength * diagonal,
                   "surface mesh: tolerance must be at least " << kMinRelativeLength
                       << " of the meshing box's diagonal (" << diagonal << "), got "
                       << o.tolerance);
  const double size = o.facet_size > 0.0 ? o.facet_size : diagonal / kDefaultSizeDivisor;
  PMLOCI_CHECK_ARG(size >= kMinRelativeLength * diagonal,
                   "surface mesh: facet_size must be at least " << kMinRelativeLength
                       << " of the meshing box's diagonal (" << diagonal << "), got " << size);
  double edge = o.edge_size;
  if (!(edge > 0.0)) {
    edge = std::min(size, std::sqrt(8.0 * min_feature_radius(o.features) * o.tolerance));
  }
  PMLOCI_CHECK_ARG(edge >= kMinRelativeLength * diagonal,
                   "surface mesh: edge_size must be at least " << kMinRelativeLength
                       << " of the meshing box's diagonal (" << diagonal << "), got " << edge);
  // Outside the box everything is label 0, so the meshed region is bounded by the box.
  const detail::Labeling label = [inner = problem.label, box](const Eigen::Vector3d& p) {
    for (int k = 0; k < 3; ++k) {
      if (!(p[k] >= box.min[k] && p[k] <= box.max[k])) return 0;
    }
    return inner(p);
  };
  detail::Mesh3Input in;
  in.seeds = grid_seeds(label, box, o.seed_grid, std::min(o.tolerance, diagonal) * kSeedPrecision,
                        0.5 * size);
  SurfaceMeshResult result;
  if (in.seeds.empty()) return result;  // the surface misses the box (at the grid's resolution)
  if (o.max_triangles > 0) {
    const double estimate = estimate_triangles(problem, label, box, o, in.seeds, size, edge);
    if (estimate > double(o.max_triangles)) {
      throw MeshBudgetExceeded(
          "the mesh would have about " + std::to_string(static_cast<long long>(estimate)) +
          " triangles (about " + std::to_string(static_cast<long long>(
                                     estimate * kBytesPerTriangle / 1e6)) +
          " MB; estimated before meshing), more than the budget of " +
          std::to_string(o.max_triangles) + " triangles");
    }
  }
  in.label = label;
  in.keep = problem.keep;
  in.closed = problem.closed;
  in.normal_to_high = problem.normal_to_high;
  in.box = box;
  in.tolerance = o.tolerance;
  in.facet_angle_deg = o.facet_angle_deg;
  in.facet_size = size;
  in.edge_size = edge;
  in.features = o.features;
  in.max_vertices = o.max_triangles > 0 ? o.max_triangles / 2 + in.seeds.size() : 0;
  in.progress = o.progress;
  detail::Mesh3Output out = detail::run_mesh3(in);
  if (out.failed_on_features) {
    in.features.clear();
    out = detail::run_mesh3(in);
    result.repairs.features_dropped = true;
  }
  if (out.over_budget) {
    throw MeshBudgetExceeded("the mesher stopped at " + std::to_string(out.vertices) +
                             " vertices: the mesh would exceed the budget of " +
                             std::to_string(o.max_triangles) + " triangles");
  }
  result.mesh3_facets = out.facets;

  // Projection onto the surface (file comment, step 4).
  TriangleMesh soup{out.points, out.triangles};
  const std::vector<Eigen::Vector3d> normals = vertex_normals(soup);
  for (std::size_t k = 0; k < soup.vertices.size(); ++k) {
    if (out.on_feature[k]) {
      ++result.repairs.feature_vertices;
      continue;
    }
    Eigen::Vector3d q = soup.vertices[k];
    bool ok = false;
    if (problem.region) {
      const double r = problem.region(q), nr = problem.region_grad(q).norm();
      if (nr > 0.0 && std::abs(r) / nr <= o.tolerance * kOnRegionBoundary) {
        ok = project_to_curve(problem.S, problem.grad, problem.region, problem.region_grad,
                              o.tolerance, size, q);
        if (ok) ++result.repairs.curve_projected;
      }
    }
    if (!ok) ok = project(problem.S, problem.grad, o.tolerance, q);
    if (!ok) {
      Eigen::Vector3d n = problem.grad(q);
      n = n.allFinite() && n.norm() > 0.0 ? Eigen::Vector3d(n.normalized()) : normals[k];
      if (!n.isZero() && bracket_root(problem.S, q, n, o.tolerance, true)) {
        ok = true;
        ++result.repairs.bisected_vertices;
      }
    }
    if (!ok) ++result.repairs.unprojected_vertices;
    soup.vertices[k] = q;
  }
  result.mesh = finish_mesh(soup, problem.grad, problem.closed, result.repairs);
  // Vertices whose distance cannot be bracketed (e.g. where the mesh normal is far from the
  // surface's): their faces are removed and the mesh finished again (at most kBracketRepairs).
  for (int pass = 0; pass < kBracketRepairs; ++pass) {
    const std::vector<double> d =
        vertex_distances(result.mesh, problem.S, problem.grad, o.tolerance);
    TriangleMesh kept{result.mesh.vertices, {}};
    for (const auto& t : result.mesh.triangles) {
      if (d[static_cast<std::size_t>(t[0])] >= 0.0 && d[static_cast<std::size_t>(t[1])] >= 0.0 &&
          d[static_cast<std::size_t>(t[2])] >= 0.0) {
        kept.triangles.push_back(t);
      }
    }
    if (kept.triangles.size() == result.mesh.triangles.size()) break;
    result.repairs.unbracketed_faces_removed += result.mesh.triangles.size() - kept.triangles.size();
    result.mesh = finish_mesh(kept, problem.grad, problem.closed, result.repairs);
  }
  result.quality = check_mesh(result.mesh, problem.S, problem.grad, problem.region,
                              problem.region_grad, o.tolerance, problem.closed);
  if (problem.closed && !o.features.empty()) {
    // With protected features Mesh_3 can leave pinched vertices next to the protecting balls;
    // their removal opens the surface. A closed surface that fails a check is meshed again
    // without the features (Mesh_3's manifold criterion alone).
    for (const MeshCheck& c : mesh_checks(result.quality, o.tolerance, true)) {
      if (c.passed) continue;
      SurfaceMeshOptions without = o;
      without.features.clear();
      SurfaceMeshResult again = run_mesher(problem, box, without);
      again.repairs.features_dropped = true;
      return again;
    }
  }
  return result;
}

}  // namespace

SurfaceMeshResult mesh_zero_set(const ScalarField& S, const GradientField& grad_S,
                                const ScalarField& R, const GradientField& grad_R,
                                const MeshBounds& bounds, const SurfaceMeshOptions& options) {
  PMLOCI_CHECK_ARG(S && grad_S && R && grad_R, "mesh_zero_set(): empty callable");
  LabelProblem problem;
  problem.label = [S, R](const Eigen::Vector3d& p) {
    if (!(R(p) <= 0.0)) return 0;
    return S(p) < 0.0 ? 1 : 2;
  };
  problem.region = R;
  problem.region_grad = grad_R;
  problem.keep = [](int a, int b) { return a == 1 && b == 2; };
  problem.S = S;
  problem.grad = grad_S;
  problem.closed = false;
  return run_mesher(problem, bounds, options);
}

SurfaceMeshResult mesh_region_boundary(const ScalarField& F, const GradientField& grad_F,
                                       const MeshBounds& bounds,
                                       const SurfaceMeshOptions& options) {
  PMLOCI_CHECK_ARG(F && grad_F, "mesh_region_boundary(): empty callable");
  LabelProblem problem;
  problem.label = [F](const Eigen::Vector3d& p) { return F(p) <= 0.0 ? 1 : 0; };
  problem.keep = [](int a, int b) { return a == 0 && b == 1; };
  problem.S = F;
  problem.grad = grad_F;
  problem.closed = true;
  problem.normal_to_high = false;  // outward: from inside (1) towards outside (0)
  return run_mesher(problem, bounds, options);
}

}  // namespace pmloci::mesh
