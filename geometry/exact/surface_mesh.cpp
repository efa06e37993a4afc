#include "geometry/exact/surface_mesh.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_domain_with_polyline_features_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/exceptions.h>
#include <CGAL/make_mesh_3.h>
#include <CGAL/refine_mesh_3.h>
#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <thread>
#include <unordered_map>
#include <utility>

#include "geometry/check.hpp"

namespace pmloci::geometry::exact {

namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Domain = CGAL::Mesh_domain_with_polyline_features_3<CGAL::Labeled_mesh_domain_3<K>>;
using Tr = CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;
using C3t3 =
    CGAL::Mesh_complex_3_in_triangulation_3<Tr, Domain::Corner_index, Domain::Curve_index>;
using Criteria = CGAL::Mesh_criteria_3<Tr>;
using Mesh = CGAL::Surface_mesh<Point>;
using Labeling = std::function<int(const Eigen::Vector3d&)>;

/// Bisection of the seeding grid edges stops at tolerance times this.
constexpr double kSeedPrecision = 1e-3;
/// Mesh_3's own bisection (Construct_intersection) stops at tolerance times this.
constexpr double kIntersectionPrecision = 1e-4;
/// Newton projection stops once |S| / |grad S| is below tolerance times this.
constexpr double kProjectionPrecision = 1e-6;
constexpr int kProjectionIterations = 30;
/// A vertex of the clipped surface lies on the region boundary when |R| / |grad R| is below
/// tolerance times this (Mesh_3 put it there by bisection).
constexpr double kOnRegionBoundary = 1e-2;
/// Sine of the angle between the surface and the region boundary below which the curve
/// projection is not attempted (near-tangent intersection).
constexpr double kMinCurveSine = 1e-3;
/// Border cleanup of clipped surfaces (PMP::experimental::remove_almost_degenerate_faces): caps
/// have an angle above this [deg], needles a longest / shortest edge ratio above this (Mesh_3's
/// facets with angles >= 25 deg have at most 2.4), and only edges shorter than this fraction of
/// the facet size are collapsed.
constexpr double kCapAngleDeg = 150.0;
constexpr double kNeedleRatio = 4.0;
constexpr double kCollapseFraction = 0.5;
/// Faces with a border vertex and an angle below this [deg] (or folded) are cut off, in at most
/// kBorderPasses passes.
constexpr double kBorderMinAngleDeg = 5.0;
constexpr int kBorderPasses = 5;
/// Stall detection of Mesh_3's refinement when features are protected: it is stopped after
/// max(kStallCalls, kStallCallsPerVertex x vertices at its start) consecutive calls of the label
/// function without a new vertex (normal refinement inserts one every few hundred calls).
constexpr std::size_t kStallCalls = 2000000;
constexpr std::size_t kStallCallsPerVertex = 500;
/// The vertex count is read every this many calls.
constexpr std::size_t kStallCheckPeriod = 4096;
/// Wall-clock limit [s] of Mesh_3's refinement with protected features: the manifold criterion
/// can also loop without calling the label function at all; then the refinement is stopped
/// after this time (the only non-deterministic decision of the mesher, taken only there).
constexpr int kProtectedRefineSeconds = 30;
/// Default facet_size: the bounding-box diagonal divided by this.
constexpr double kDefaultSizeDivisor = 25.0;

Eigen::Vector3d to_eigen(const Point& p) { return {p.x(), p.y(), p.z()}; }
Point to_point(const Eigen::Vector3d& p) { return Point(p.x(), p.y(), p.z()); }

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
bool project(const ScalarField& S, const GradientField& grad, double tolerance,
             Eigen::Vector3d& p) {
  const Eigen::Vector3d start = p;
  for (int it = 0; it < kProjectionIterations; ++it) {
    const double v = S(p);
    const Eigen::Vector3d g = grad(p);
    const double g2 = g.squaredNorm();
    if (!(g2 > 0.0) || !std::isfinite(v)) return false;
    if (std::abs(v) / std::sqrt(g2) <= tolerance * kProjectionPrecision) return true;
    const Eigen::Vector3d next = p - (v / g2) * g;
    if ((next - start).norm() > tolerance) return false;
    p = next;
  }
  const Eigen::Vector3d g = grad(p);
  return std::abs(S(p)) <= tolerance * kProjectionPrecision * g.norm();
}

/// Gauss-Newton projection onto the curve {S = 0} ∩ {R = 0} (minimum-norm steps solving the
/// two linearised equations); the total move is bounded by `max_move`. Falls back to false when
/// the two gradients are (nearly) parallel.
bool project_to_curve(const ScalarField& S, const GradientField& gS, const ScalarField& R,
                      const GradientField& gR, double tolerance, double max_move,
                      Eigen::Vector3d& p) {
  const Eigen::Vector3d start = p;
  for (int it = 0; it < kProjectionIterations; ++it) {
    const double s = S(p), r = R(p);
    const Eigen::Vector3d a = gS(p), b = gR(p);
    const double na = a.norm(), nb = b.norm();
    if (!(na > 0.0) || !(nb > 0.0) || !std::isfinite(s) || !std::isfinite(r)) return false;
    if (std::abs(s) / na <= tolerance * kProjectionPrecision &&
        std::abs(r) / nb <= tolerance * kProjectionPrecision) {
      return true;
    }
    Eigen::Matrix<double, 2, 3> J;
    J.row(0) = a.transpose() / na;
    J.row(1) = b.transpose() / nb;
    const Eigen::Matrix2d JJ = J * J.transpose();
    if (JJ.determinant() < kMinCurveSine * kMinCurveSine) return false;
    const Eigen::Vector2d f(-s / na, -r / nb);
    const Eigen::Vector3d next = p + J.transpose() * JJ.inverse() * f;
    if ((next - start).norm() > max_move) return false;
    p = next;
  }
  return false;
}

/// Labels of Mesh_3 and which patches to keep. `keep(a, b)` for a < b says whether the facets
/// between labels a and b are output; normals point from a to b.
struct LabelProblem {
  Labeling label;
  std::function<bool(int, int)> keep;
  ScalarField S;
  GradientField grad;
  ScalarField region;            ///< empty for a region boundary (no clipping surface)
  GradientField region_grad;
  bool closed = false;
  bool normal_to_high = true;  ///< normals towards the higher label (else the lower)
};

struct Seed {
  Eigen::Vector3d p;
  int a, b;  // labels, a < b
};

std::vector<Seed> grid_seeds(const LabelProblem& problem, const MeshBounds& box, int n,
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
      for (int k = 0; k < n; ++k) labels[at(i, j, k)] = problem.label(node(i, j, k));

  // Candidates on grid edges; a coarse hash grid of cell min_separation for the thinning.
  std::vector<Seed> seeds;
  std::unordered_map<long long, std::vector<std::size_t>> buckets;
  auto key = [&](const Eigen::Vector3d& p, int dx, int dy, int dz) {
    const long long ix = static_cast<long long>(std::floor((p.x() - box.min.x()) / min_separation)) + dx;
    const long long iy = static_cast<long long>(std::floor((p.y() - box.min.y()) / min_separation)) + dy;
    const long long iz = static_cast<long long>(std::floor((p.z() - box.min.z()) / min_separation)) + dz;
    return (ix * 1000003LL + iy) * 1000003LL + iz;
  };
  auto add = [&](Eigen::Vector3d p0, int l0, Eigen::Vector3d p1, int l1) {
    if (l0 == l1 || (l0 == 0 && l1 == 0)) return;
    // Bisect to the first label change from p0.
    while ((p1 - p0).norm() > precision) {
      const Eigen::Vector3d mid = 0.5 * (p0 + p1);
      const int lm = problem.label(mid);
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

MeshQuality measure(const Mesh& mesh, const ScalarField& S, const GradientField& grad,
                    bool closed_expected);

/// Raises `stop` after `limit` unless destroyed before.
class Watchdog {
 public:
  Watchdog(std::atomic<bool>& stop, std::chrono::seconds limit)
      : thread_([this, &stop, limit] {
          std::unique_lock<std::mutex> lock(mutex_);
          if (!cv_.wait_for(lock, limit, [this] { return done_; })) {
            stop.store(true, std::memory_order_release);
          }
        }) {}
  ~Watchdog() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  bool done_ = false;
  std::thread thread_;  // last: starts after the members it uses
};

/// Counts the label calls during Mesh_3's refinement and raises `stop` when the triangulation
/// has not grown for `window` calls (deterministic: it depends on the calls only).
struct StallWatch {
  const Tr* triangulation = nullptr;  ///< watched while set
  std::size_t window = 0, calls = 0, quiet = 0, last_vertices = 0;
  std::atomic<bool> stop{false};
  void tick() {
    if (triangulation == nullptr || ++calls % kStallCheckPeriod != 0) return;
    const std::size_t n = triangulation->number_of_vertices();
    if (n != last_vertices) {
      last_vertices = n;
      quiet = 0;
    } else if ((quiet += kStallCheckPeriod) >= window) {
      stop.store(true, std::memory_order_release);
    }
  }
};

SurfaceMeshResult run_mesher_once(const LabelProblem& problem, const MeshBounds& box,
                                  const SurfaceMeshOptions& o) {
  check_inputs(box, o);
  const double diagonal = (box.max - box.min).norm();
  const double size = o.facet_size > 0.0 ? o.facet_size : diagonal / kDefaultSizeDivisor;
  // Outside the box everything is label 0, so the meshed region is bounded by the box.
  const Labeling label = [inner = problem.label, box](const Eigen::Vector3d& p) {
    for (int k = 0; k < 3; ++k) {
      if (!(p[k] >= box.min[k] && p[k] <= box.max[k])) return 0;
    }
    return inner(p);
  };
  const auto watch = std::make_shared<StallWatch>();
  Domain domain(
      [label, watch](const Point& p) {
        watch->tick();
        return label(to_eigen(p));
      },
      K::Iso_cuboid_3(to_point(box.min), to_point(box.max)),
      // Mesh_3's error bound is relative to the box diagonal (squared: diag^2 e^2 / 4).
      2.0 * o.tolerance * kIntersectionPrecision / diagonal);
  double edge = o.edge_size;
  if (!(edge > 0.0)) {
    edge = std::min(size, std::sqrt(8.0 * min_feature_radius(o.features) * o.tolerance));
  }
  using namespace CGAL::parameters;
  Criteria criteria(edge_size = edge, facet_angle = o.facet_angle_deg, facet_size = size,
                    facet_distance = o.tolerance);

  C3t3 c3t3;
  Tr& tr = c3t3.triangulation();
  const auto cwp = tr.geom_traits().construct_weighted_point_3_object();
  if (!o.features.empty()) {
    std::vector<std::vector<Point>> polylines;
    for (const Polyline& line : o.features) {
      std::vector<Point> points;
      for (const Eigen::Vector3d& p : line) points.push_back(to_point(p));
      polylines.push_back(std::move(points));
    }
    domain.add_features(polylines.begin(), polylines.end());
    // Mesh_3's protection of the features (what make_mesh_3 does before its initial points).
    CGAL::Mesh_3::internal::init_c3t3_with_features(c3t3, domain, criteria);
  }
  const Eigen::Vector3d centre = 0.5 * (box.min + box.max);
  const Eigen::Vector3d half = 0.5 * (box.max - box.min);
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d corner(c & 1 ? 1.0 : -1.0, c & 2 ? 1.0 : -1.0, c & 4 ? 1.0 : -1.0);
    c3t3.add_far_point(cwp(to_point(centre + 5.0 * corner.cwiseProduct(half))));
  }
  LabelProblem bounded = problem;
  bounded.label = label;
  const std::vector<Seed> seeds =
      grid_seeds(bounded, box, o.seed_grid, o.tolerance * kSeedPrecision, 0.5 * size);
  for (const Seed& s : seeds) {
    const Tr::Vertex_handle v = tr.insert(cwp(to_point(s.p)));
    if (v == Tr::Vertex_handle()) continue;
    c3t3.set_dimension(v, 2);
    c3t3.set_index(v, domain.index_from_surface_patch_index(std::make_pair(s.a, s.b)));
  }
  SurfaceMeshResult result;
  if (seeds.empty()) return result;  // the surface misses the box (at the grid's resolution)
  // A region boundary is one patch: Mesh_3 refines until it is a manifold surface. The clipped
  // zero set has junction curves where three patches meet (edges with three facets), which the
  // manifold criterion would refine forever; its manifoldness is checked afterwards instead.
  // With protected features, the manifold criterion may refine forever where the protecting
  // balls impose a non-manifold configuration (it keeps re-evaluating facets it cannot refine,
  // without inserting anything); the stall watch stops it, and the surface is meshed again
  // without the features.
  CGAL::Mesh_error_code error = CGAL::CGAL_MESH_3_NO_ERROR;
  CGAL::parameters::internal::Mesh_3_options mesh_options;
  if (!o.features.empty()) {
    watch->triangulation = &tr;
    watch->last_vertices = tr.number_of_vertices();
    watch->window = std::max(kStallCalls, kStallCallsPerVertex * tr.number_of_vertices());
    mesh_options.pointer_to_stop_atomic_boolean = &watch->stop;
    mesh_options.pointer_to_error_code = &error;
  }
  std::optional<Watchdog> watchdog;
  if (!o.features.empty()) {
    watchdog.emplace(watch->stop, std::chrono::seconds(kProtectedRefineSeconds));
  }
  if (problem.closed) {
    CGAL::refine_mesh_3(c3t3, domain, criteria, no_perturb(), no_exude(), manifold(),
                        mesh_options);
  } else {
    CGAL::refine_mesh_3(c3t3, domain, criteria, no_perturb(), no_exude(), non_manifold(),
                        mesh_options);
  }
  watchdog.reset();
  watch->triangulation = nullptr;
  if (error != CGAL::CGAL_MESH_3_NO_ERROR) {
    SurfaceMeshOptions without = o;
    without.features.clear();
    SurfaceMeshResult again = run_mesher_once(problem, box, without);
    again.repairs.features_dropped = true;
    return again;
  }

  // Polygon soup of the kept patches, oriented from the lower label to the higher.
  std::vector<Point> points;
  std::vector<bool> on_feature;
  std::vector<std::vector<std::size_t>> polygons;
  std::map<Tr::Vertex_handle, std::size_t> index;
  for (auto f = c3t3.facets_in_complex_begin(); f != c3t3.facets_in_complex_end(); ++f) {
    const Tr::Cell_handle c = f->first;
    const int i = f->second;
    const Tr::Cell_handle m = c->neighbor(i);
    const int lc = c3t3.subdomain_index(c), lm = c3t3.subdomain_index(m);
    if (lc == lm) continue;
    const int a = std::min(lc, lm), b = std::max(lc, lm);
    if (!problem.keep(a, b)) continue;
    ++result.mesh3_facets;
    std::array<Tr::Vertex_handle, 3> v{c->vertex((i + 1) & 3), c->vertex((i + 2) & 3),
                                       c->vertex((i + 3) & 3)};
    // The normal must point towards the cell with the target label.
    const int target = problem.normal_to_high ? b : a;
    const Tr::Vertex_handle apex = lc == target ? c->vertex(i) : m->vertex(m->index(c));
    if (tr.is_infinite(apex)) continue;  // cannot happen with the far points; be safe
    const CGAL::Orientation side =
        CGAL::orientation(tr.point(v[0]).point(), tr.point(v[1]).point(),
                          tr.point(v[2]).point(), tr.point(apex).point());
    // POSITIVE: apex on the side of (v1 - v0) x (v2 - v0); the apex lies in the target cell.
    if (side == CGAL::NEGATIVE) std::swap(v[1], v[2]);
    std::vector<std::size_t> poly;
    for (const Tr::Vertex_handle& vh : v) {
      auto it = index.find(vh);
      if (it == index.end()) {
        // std::map on handles orders by address; the index numbers follow first use, which
        // follows the (deterministic) facet iteration order.
        it = index.emplace(vh, points.size()).first;
        points.push_back(tr.point(vh).point());
        on_feature.push_back(c3t3.in_dimension(vh) <= 1);
      }
      poly.push_back(it->second);
    }
    polygons.push_back(poly);
  }
  // Projection onto the surface.
  // Vertices on the clipping boundary go to the curve S = 0, R = 0 (they may lie up to about a
  // facet size away from S = 0: Mesh_3 placed them on the boundary patch); the others to S = 0.
  // Vertices on the features stay on their polylines.
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (on_feature[k]) {
      ++result.repairs.feature_vertices;
      continue;
    }
    Point& p = points[k];
    Eigen::Vector3d q = to_eigen(p);
    bool ok = false;
    if (problem.region) {
      const double r = problem.region(q), nr = problem.region_grad(q).norm();
      if (nr > 0.0 && std::abs(r) / nr <= o.tolerance * kOnRegionBoundary) {
        Eigen::Vector3d c = q;
        ok = project_to_curve(problem.S, problem.grad, problem.region, problem.region_grad,
                              o.tolerance, size, c);
        if (ok) {
          q = c;
          ++result.repairs.curve_projected;
        }
      }
    }
    if (!ok) ok = project(problem.S, problem.grad, o.tolerance, q);
    if (!ok) ++result.repairs.unprojected_vertices;
    p = to_point(q);
  }
  std::set<Point> feature_points;
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (on_feature[k]) feature_points.insert(points[k]);
  }
  const std::size_t n_points = points.size(), n_polygons = polygons.size();
  PMP::repair_polygon_soup(points, polygons);
  result.repairs.soup_repairs = (n_points - points.size()) + (n_polygons - polygons.size());
  result.repairs.soup_orientable = PMP::orient_polygon_soup(points, polygons);
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  const std::size_t faces_before = mesh.number_of_faces();
  PMP::remove_degenerate_faces(mesh);
  mesh.collect_garbage();
  result.repairs.degenerate_removed = faces_before - mesh.number_of_faces();
  result.repairs.non_manifold_split = PMP::duplicate_non_manifold_vertices(mesh);
  if (problem.closed && !feature_points.empty() && mesh.number_of_faces() > 0) {
    // Next to the protecting balls Mesh_3 leaves a few needles and caps (its refinement points
    // would fall into the balls); collapse and flip them away, the feature vertices fixed.
    // Edges between two feature vertices (the features' chains) are neither flipped nor
    // collapsed.
    auto fixed = mesh.add_property_map<Mesh::Vertex_index, bool>("v:pmloci_feature", false).first;
    auto chain = mesh.add_property_map<Mesh::Edge_index, bool>("e:pmloci_feature", false).first;
    for (const auto v : mesh.vertices()) fixed[v] = feature_points.count(mesh.point(v)) > 0;
    for (const auto e : mesh.edges()) {
      chain[e] = fixed[mesh.vertex(e, 0)] && fixed[mesh.vertex(e, 1)];
    }
    const std::size_t before = mesh.number_of_faces();
    PMP::experimental::remove_almost_degenerate_faces(
        mesh, std::cos(kCapAngleDeg * M_PI / 180.0), kNeedleRatio, kCollapseFraction * size,
        CGAL::parameters::vertex_is_constrained_map(fixed).edge_is_constrained_map(chain));
    mesh.collect_garbage();
    result.repairs.almost_degenerate_removed = before - mesh.number_of_faces();
    mesh.remove_property_map(fixed);
    mesh.remove_property_map(chain);
  }
  if (!problem.closed && mesh.number_of_faces() > 0) {
    // The curve projection leaves needles and caps along the border; collapse and flip them
    // away (vertices keep their projected positions; border vertices are not moved).
    auto border = mesh.add_property_map<Mesh::Vertex_index, bool>("v:pmloci_border", false).first;
    for (const auto h : mesh.halfedges()) {
      if (mesh.is_border(h)) border[mesh.target(h)] = border[mesh.source(h)] = true;
    }
    const std::size_t before = mesh.number_of_faces();
    PMP::experimental::remove_almost_degenerate_faces(
        mesh, std::cos(kCapAngleDeg * M_PI / 180.0), kNeedleRatio, kCollapseFraction * size,
        CGAL::parameters::vertex_is_constrained_map(border));
    mesh.collect_garbage();
    result.repairs.almost_degenerate_removed = before - mesh.number_of_faces();
    mesh.remove_property_map(border);
    // What remains of the border's folds and slivers: faces with a border vertex whose normal
    // disagrees with grad S or whose smallest angle is below kBorderMinAngleDeg are cut off
    // (the border moves inwards by one triangle there; no vertex moves).
    for (int pass = 0; pass < kBorderPasses; ++pass) {
      std::vector<Mesh::Halfedge_index> cut;
      for (const auto f : mesh.faces()) {
        bool on_border = false;
        for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
          on_border |= static_cast<bool>(CGAL::is_border(v, mesh));
        }
        if (!on_border) continue;
        const auto h = mesh.halfedge(f);
        const Eigen::Vector3d p0 = to_eigen(mesh.point(mesh.source(h)));
        const Eigen::Vector3d p1 = to_eigen(mesh.point(mesh.target(h)));
        const Eigen::Vector3d p2 = to_eigen(mesh.point(mesh.target(mesh.next(h))));
        const Eigen::Vector3d n = (p1 - p0).cross(p2 - p0);
        double smallest = 180.0;
        const Eigen::Vector3d p[3] = {p0, p1, p2};
        for (int k = 0; k < 3; ++k) {
          const Eigen::Vector3d e1 = p[(k + 1) % 3] - p[k], e2 = p[(k + 2) % 3] - p[k];
          smallest = std::min(smallest, std::atan2(e1.cross(e2).norm(), e1.dot(e2)) * 180.0 / M_PI);
        }
        if (n.dot(problem.grad((p0 + p1 + p2) / 3.0)) <= 0.0 || smallest < kBorderMinAngleDeg) {
          cut.push_back(h);
        }
      }
      if (cut.empty()) break;
      for (const auto h : cut) CGAL::Euler::remove_face(h, mesh);
      result.repairs.border_faces_removed += cut.size();
      mesh.collect_garbage();
      result.repairs.non_manifold_split += PMP::duplicate_non_manifold_vertices(mesh);
    }
  }
  // Orientation: orient_polygon_soup keeps the first polygon of each component; check globally.
  if (problem.closed) {
    if (CGAL::is_closed(mesh) && !PMP::is_outward_oriented(mesh)) {
      PMP::reverse_face_orientations(mesh);
      result.repairs.reversed = true;
    }
  } else {
    std::size_t agree = 0, disagree = 0;
    for (const auto f : mesh.faces()) {
      const auto h = mesh.halfedge(f);
      const Eigen::Vector3d p0 = to_eigen(mesh.point(mesh.source(h)));
      const Eigen::Vector3d p1 = to_eigen(mesh.point(mesh.target(h)));
      const Eigen::Vector3d p2 = to_eigen(mesh.point(mesh.target(mesh.next(h))));
      const double d = (p1 - p0).cross(p2 - p0).dot(problem.grad((p0 + p1 + p2) / 3.0));
      (d > 0 ? agree : disagree)++;
    }
    if (disagree > agree) {
      PMP::reverse_face_orientations(mesh);
      result.repairs.reversed = true;
    }
  }
  mesh.collect_garbage();
  for (const auto v : mesh.vertices()) result.mesh.vertices.push_back(to_eigen(mesh.point(v)));
  for (const auto f : mesh.faces()) {
    std::array<int, 3> t{};
    int k = 0;
    for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      if (k < 3) t[static_cast<std::size_t>(k)] = static_cast<int>(v.idx());
      ++k;
    }
    PMLOCI_CHECK_ARG(k == 3, "surface mesh: a non-triangular face appeared");
    result.mesh.triangles.push_back(t);
  }
  result.quality = measure(mesh, problem.S, problem.grad, problem.closed);
  return result;
}

/// run_mesher_once, and with features a second chance without them when Mesh_3 fails on them: it
/// can raise a CGAL error ("... is already inserted on surface", Refine_facets_3) after writing
/// dump-bug.mesh and dump-bug.binary.cgal into the working directory; those files are removed
/// again (unless they were there before).
SurfaceMeshResult run_mesher(const LabelProblem& problem, const MeshBounds& box,
                             const SurfaceMeshOptions& o) {
  if (o.features.empty()) return run_mesher_once(problem, box, o);
  check_inputs(box, o);
  const std::array<const char*, 2> dumps{"dump-bug.mesh", "dump-bug.binary.cgal"};
  std::array<bool, 2> existed{};
  std::error_code ec;
  for (std::size_t k = 0; k < dumps.size(); ++k) existed[k] = std::filesystem::exists(dumps[k], ec);
  try {
    return run_mesher_once(problem, box, o);
  } catch (const CGAL::Failure_exception&) {
    for (std::size_t k = 0; k < dumps.size(); ++k) {
      if (!existed[k]) std::filesystem::remove(dumps[k], ec);
    }
  }
  SurfaceMeshOptions without = o;
  without.features.clear();
  SurfaceMeshResult again = run_mesher_once(problem, box, without);
  again.repairs.features_dropped = true;
  return again;
}

Mesh to_cgal(const TriangleMesh& m) {
  Mesh mesh;
  std::vector<Point> points;
  for (const Eigen::Vector3d& p : m.vertices) points.push_back(to_point(p));
  std::vector<std::vector<std::size_t>> polygons;
  for (const auto& t : m.triangles) {
    polygons.push_back({static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]),
                        static_cast<std::size_t>(t[2])});
  }
  if (PMP::is_polygon_soup_a_polygon_mesh(polygons)) {
    PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  }
  return mesh;
}

MeshQuality measure(const Mesh& mesh, const ScalarField& S, const GradientField& grad,
                    bool closed_expected) {
  MeshQuality q;
  q.vertices = mesh.number_of_vertices();
  q.triangles = mesh.number_of_faces();
  q.valid = CGAL::is_valid_polygon_mesh(mesh);
  q.closed = CGAL::is_closed(mesh);
  for (const auto h : mesh.halfedges()) {
    if (mesh.is_border(h)) ++q.border_edges;
  }
  Mesh copy = mesh;
  auto fcc = copy.add_property_map<Mesh::Face_index, std::size_t>("f:cc", 0).first;
  q.components = q.triangles > 0 ? PMP::connected_components(copy, fcc) : 0;
  for (const auto v : mesh.vertices()) {
    if (PMP::is_non_manifold_vertex(v, mesh)) ++q.non_manifold_vertices;
    const Eigen::Vector3d p = to_eigen(mesh.point(v));
    q.max_vertex_distance = std::max(q.max_vertex_distance, std::abs(S(p)) / grad(p).norm());
  }
  q.min_angle_deg = q.triangles > 0 ? 180.0 : 0.0;
  q.min_interior_angle_deg = q.min_angle_deg;
  std::vector<bool> on_border(mesh.number_of_vertices(), false);
  for (const auto h : mesh.halfedges()) {
    if (mesh.is_border(h)) on_border[mesh.target(h).idx()] = on_border[mesh.source(h).idx()] = true;
  }
  std::size_t agree = 0;
  for (const auto f : mesh.faces()) {
    if (PMP::is_degenerate_triangle_face(f, mesh)) ++q.degenerate_faces;
    const auto h = mesh.halfedge(f);
    const Eigen::Vector3d p[3] = {to_eigen(mesh.point(mesh.source(h))),
                                  to_eigen(mesh.point(mesh.target(h))),
                                  to_eigen(mesh.point(mesh.target(mesh.next(h))))};
    double longest = 0.0, perimeter = 0.0;
    bool touches_border = false;
    for (const auto v : CGAL::vertices_around_face(h, mesh)) touches_border |= on_border[v.idx()];
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d e1 = p[(k + 1) % 3] - p[k], e2 = p[(k + 2) % 3] - p[k];
      const double angle = std::atan2(e1.cross(e2).norm(), e1.dot(e2)) * 180.0 / M_PI;
      q.min_angle_deg = std::min(q.min_angle_deg, angle);
      if (!touches_border) q.min_interior_angle_deg = std::min(q.min_interior_angle_deg, angle);
      longest = std::max(longest, e1.norm());
      perimeter += e1.norm();
    }
    const Eigen::Vector3d normal = (p[1] - p[0]).cross(p[2] - p[0]);
    const double area = 0.5 * normal.norm();
    q.max_aspect_ratio = std::max(
        q.max_aspect_ratio, area > 0.0 ? longest * perimeter / (4.0 * std::sqrt(3.0) * area)
                                       : std::numeric_limits<double>::infinity());
    const Eigen::Vector3d c = (p[0] + p[1] + p[2]) / 3.0;
    const Eigen::Vector3d g = grad(c);
    q.max_centroid_distance = std::max(q.max_centroid_distance, std::abs(S(c)) / g.norm());
    if (normal.dot(g) > 0.0) ++agree;
  }
  q.misoriented_faces = q.triangles - agree;
  q.area = q.triangles > 0 ? PMP::area(mesh) : 0.0;
  if (closed_expected) {
    q.oriented = q.closed && q.triangles > 0 && PMP::is_outward_oriented(mesh);
    q.volume = q.closed && q.triangles > 0 ? PMP::volume(mesh) : 0.0;
  } else {
    q.oriented = q.misoriented_faces == 0;
  }
  return q;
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
  SurfaceMeshResult r = run_mesher(problem, bounds, options);
  return r;
}

MeshQuality check_mesh(const TriangleMesh& mesh, const ScalarField& S, const GradientField& grad_S,
                       bool expect_closed) {
  const Mesh m = to_cgal(mesh);
  MeshQuality q = measure(m, S, grad_S, expect_closed);
  if (m.number_of_faces() != mesh.triangles.size()) q.valid = false;  // not a polygon mesh
  return q;
}

}  // namespace pmloci::geometry::exact
