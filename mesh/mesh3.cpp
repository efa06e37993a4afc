#include "mesh/detail/mesh3.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_domain_with_polyline_features_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/exceptions.h>
#include <CGAL/make_mesh_3.h>
#include <CGAL/refine_mesh_3.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

namespace pmloci::mesh::detail {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Domain = CGAL::Mesh_domain_with_polyline_features_3<CGAL::Labeled_mesh_domain_3<K>>;
using Tr = CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;
using C3t3 =
    CGAL::Mesh_complex_3_in_triangulation_3<Tr, Domain::Corner_index, Domain::Curve_index>;
using Criteria = CGAL::Mesh_criteria_3<Tr>;

/// Mesh_3's own bisection (Construct_intersection) stops at this fraction of the tolerance.
constexpr double kIntersectionPrecision = 1e-4;
/// Stall detection with protected features: stop after max(kStallCalls, kStallCallsPerVertex x
/// vertices) consecutive label calls without a new vertex.
constexpr std::size_t kStallCalls = 2000000;
constexpr std::size_t kStallCallsPerVertex = 500;
/// The vertex count (stall, budget, progress) is read every this many label calls.
constexpr std::size_t kCheckPeriod = 4096;
/// Wall-clock limit [s] of the refinement with protected features (the manifold criterion can
/// loop without calling the label function; the only non-deterministic decision, taken only
/// there).
constexpr int kProtectedRefineSeconds = 30;

Eigen::Vector3d to_eigen(const Point& p) { return {p.x(), p.y(), p.z()}; }
Point to_point(const Eigen::Vector3d& p) { return Point(p.x(), p.y(), p.z()); }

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

/// Counts the label calls during the refinement: stall detection (features), the vertex budget
/// and the progress display (all deterministic but the progress timing).
struct Watch {
  const Tr* triangulation = nullptr;  ///< watched while set
  std::size_t stall_window = 0;       ///< 0: no stall detection
  std::size_t max_vertices = 0;       ///< 0: no budget
  std::function<void(std::size_t)> progress;
  std::size_t calls = 0, quiet = 0, last_vertices = 0;
  bool over_budget = false;
  std::chrono::steady_clock::time_point last_progress = std::chrono::steady_clock::now();
  std::atomic<bool> stop{false};
  void tick() {
    if (triangulation == nullptr || ++calls % kCheckPeriod != 0) return;
    const std::size_t n = triangulation->number_of_vertices();
    if (max_vertices > 0 && n > max_vertices) {
      over_budget = true;
      stop.store(true, std::memory_order_release);
    }
    if (progress) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last_progress >= std::chrono::seconds(1)) {
        last_progress = now;
        progress(n);
      }
    }
    if (n != last_vertices) {
      last_vertices = n;
      quiet = 0;
    } else if (stall_window > 0 && (quiet += kCheckPeriod) >= stall_window) {
      stop.store(true, std::memory_order_release);
    }
  }
};

Mesh3Output refine(const Mesh3Input& in) {
  const MeshBounds& box = in.box;
  const double diagonal = (box.max - box.min).norm();
  const auto watch = std::make_shared<Watch>();
  Domain domain(
      [label = in.label, watch](const Point& p) {
        watch->tick();
        return label(to_eigen(p));
      },
      K::Iso_cuboid_3(to_point(box.min), to_point(box.max)),
      // Mesh_3's error bound is relative to the box diagonal; scale-free, and at most 1e-4 of
      // the diagonal whatever the tolerance.
      2.0 * std::min(in.tolerance, diagonal) * kIntersectionPrecision / diagonal);
  using namespace CGAL::parameters;
  Criteria criteria(edge_size = in.edge_size, facet_angle = in.facet_angle_deg,
                    facet_size = in.facet_size, facet_distance = in.tolerance);

  C3t3 c3t3;
  Tr& tr = c3t3.triangulation();
  const auto cwp = tr.geom_traits().construct_weighted_point_3_object();
  if (!in.features.empty()) {
    std::vector<std::vector<Point>> polylines;
    for (const Polyline& line : in.features) {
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
  for (const Seed& s : in.seeds) {
    const Tr::Vertex_handle v = tr.insert(cwp(to_point(s.p)));
    if (v == Tr::Vertex_handle()) continue;
    c3t3.set_dimension(v, 2);
    c3t3.set_index(v, domain.index_from_surface_patch_index(std::make_pair(s.a, s.b)));
  }
  // A region boundary is one patch: Mesh_3 refines until it is a manifold surface. The clipped
  // zero set has junction curves where three patches meet, which the manifold criterion would
  // refine forever; its manifoldness is made and checked afterwards instead.
  CGAL::Mesh_error_code error = CGAL::CGAL_MESH_3_NO_ERROR;
  CGAL::parameters::internal::Mesh_3_options mesh_options;
  watch->triangulation = &tr;
  watch->last_vertices = tr.number_of_vertices();
  watch->max_vertices = in.max_vertices;
  watch->progress = in.progress;
  mesh_options.pointer_to_stop_atomic_boolean = &watch->stop;
  mesh_options.pointer_to_error_code = &error;
  std::optional<Watchdog> watchdog;
  if (!in.features.empty()) {
    watch->stall_window = std::max(kStallCalls, kStallCallsPerVertex * tr.number_of_vertices());
    watchdog.emplace(watch->stop, std::chrono::seconds(kProtectedRefineSeconds));
  }
  if (in.closed) {
    CGAL::refine_mesh_3(c3t3, domain, criteria, no_perturb(), no_exude(), manifold(),
                        mesh_options);
  } else {
    CGAL::refine_mesh_3(c3t3, domain, criteria, no_perturb(), no_exude(), non_manifold(),
                        mesh_options);
  }
  watchdog.reset();
  watch->triangulation = nullptr;
  Mesh3Output out;
  out.vertices = tr.number_of_vertices();
  out.over_budget = watch->over_budget;
  if (out.over_budget) return out;
  if (!in.features.empty() && (error != CGAL::CGAL_MESH_3_NO_ERROR || watch->stop.load())) {
    out.failed_on_features = true;
    return out;
  }

  // Triangle soup of the kept patches, oriented from the lower label to the higher.
  std::map<Tr::Vertex_handle, int> index;
  for (auto f = c3t3.facets_in_complex_begin(); f != c3t3.facets_in_complex_end(); ++f) {
    const Tr::Cell_handle c = f->first;
    const int i = f->second;
    const Tr::Cell_handle m = c->neighbor(i);
    const int lc = c3t3.subdomain_index(c), lm = c3t3.subdomain_index(m);
    if (lc == lm) continue;
    const int a = std::min(lc, lm), b = std::max(lc, lm);
    if (!in.keep(a, b)) continue;
    ++out.facets;
    std::array<Tr::Vertex_handle, 3> v{c->vertex((i + 1) & 3), c->vertex((i + 2) & 3),
                                       c->vertex((i + 3) & 3)};
    const int target = in.normal_to_high ? b : a;
    const Tr::Vertex_handle apex = lc == target ? c->vertex(i) : m->vertex(m->index(c));
    if (tr.is_infinite(apex)) continue;  // cannot happen with the far points; be safe
    const CGAL::Orientation side =
        CGAL::orientation(tr.point(v[0]).point(), tr.point(v[1]).point(),
                          tr.point(v[2]).point(), tr.point(apex).point());
    // POSITIVE: apex on the side of (v1 - v0) x (v2 - v0); the apex lies in the target cell.
    if (side == CGAL::NEGATIVE) std::swap(v[1], v[2]);
    std::array<int, 3> t{};
    for (std::size_t k = 0; k < 3; ++k) {
      auto it = index.find(v[k]);
      if (it == index.end()) {
        // The numbers follow first use, which follows the (deterministic) facet order.
        it = index.emplace(v[k], static_cast<int>(out.points.size())).first;
        out.points.push_back(to_eigen(tr.point(v[k]).point()));
        out.on_feature.push_back(c3t3.in_dimension(v[k]) <= 1);
      }
      t[k] = it->second;
    }
    out.triangles.push_back(t);
  }
  return out;
}

}  // namespace

Mesh3Output run_mesh3(const Mesh3Input& in) {
  if (in.features.empty()) return refine(in);
  const std::array<const char*, 2> dumps{"dump-bug.mesh", "dump-bug.binary.cgal"};
  std::array<bool, 2> existed{};
  std::error_code ec;
  for (std::size_t k = 0; k < dumps.size(); ++k) existed[k] = std::filesystem::exists(dumps[k], ec);
  try {
    return refine(in);
  } catch (const CGAL::Failure_exception&) {
    for (std::size_t k = 0; k < dumps.size(); ++k) {
      if (!existed[k]) std::filesystem::remove(dumps[k], ec);
    }
  }
  Mesh3Output failed;
  failed.failed_on_features = true;
  return failed;
}

}  // namespace pmloci::mesh::detail
