// Cost of the CAD meshes of `pmloci export` (mesh/surface_mesh.hpp on the implicit
// functions of loci/locus_surfaces.hpp): one Type II locus surface of each actuation case at
// 0.5 mm tolerance clipped to the prototype's workspace (data/mechanisms/prototype_table_3_1.json,
// Table 3.1) at (phi, theta, psi) = (10, 30, 30) deg, and the workspace boundary itself: the
// whole shell intersection without protected edges (arg 0, the mesh before the sharp edges were
// protected), cut by z >= 0 without (1) and with (2) its sharp edges protected
// (loci::shell_workspace_edges, chord error 1e-4 x tolerance, as pmloci export).
// Counters: triangles, vertices, min angle [deg], max vertex / centroid distance [mm].
#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <string>

#include "mesh/surface_mesh.hpp"
#include "geometry/mechanism_io.hpp"
#include "geometry/orientation.hpp"
#include "loci/locus_surfaces.hpp"
#include "loci/shell_workspace.hpp"

namespace {

using namespace pmloci;

const geometry::Mechanism& prototype() {
  static const geometry::Mechanism m = geometry::load_mechanism(
      std::string(PMLOCI_DATA_DIR) + "/mechanisms/prototype_table_3_1.json");
  return m;
}

Eigen::Matrix3d orientation() {
  const double deg = M_PI / 180.0;
  return geometry::rotation_from_euler({10 * deg, 30 * deg, 30 * deg});
}

mesh::MeshBounds bounds(const std::vector<loci::LegShell>& shells) {
  const loci::AxisBox b = loci::shell_workspace_bounds(shells);
  const double margin = 0.02 * (b.max - b.min).norm();
  return {b.min - Eigen::Vector3d::Constant(margin), b.max + Eigen::Vector3d::Constant(margin)};
}

void report(benchmark::State& state, const mesh::SurfaceMeshResult& r) {
  state.counters["triangles"] = static_cast<double>(r.quality.triangles);
  state.counters["vertices"] = static_cast<double>(r.quality.vertices);
  state.counters["min_angle_deg"] = r.quality.min_angle_deg;
  state.counters["max_vertex_dist_mm"] = 1e3 * r.quality.max_vertex_distance;
  state.counters["max_centroid_dist_mm"] = 1e3 * r.quality.max_centroid_distance;
  state.counters["closed"] = r.quality.closed;
  state.counters["oriented"] = r.quality.oriented;
  state.counters["components"] = static_cast<double>(r.quality.components);
  state.counters["border_edges"] = static_cast<double>(r.quality.border_edges);
  state.counters["non_manifold"] = static_cast<double>(r.quality.non_manifold_vertices);
  state.counters["rms_vertex_dist_mm"] = 1e3 * r.quality.rms_vertex_distance;
  state.counters["self_intersections"] = static_cast<double>(r.quality.self_intersections);
  state.counters["singular_faces_removed"] = static_cast<double>(r.repairs.singular_faces_removed);
  state.counters["unprojected"] = static_cast<double>(r.repairs.unprojected_vertices);
  state.counters["curve_projected"] = static_cast<double>(r.repairs.curve_projected);
  state.counters["max_aspect"] = r.quality.max_aspect_ratio;
}

void BM_MeshLocus(benchmark::State& state) {
  const auto c = state.range(0) == 1 ? loci::ActuationCase::case1 : loci::ActuationCase::case2;
  const auto shells = loci::leg_shells(prototype(), orientation());
  const loci::ImplicitFunction w = loci::shell_workspace_function(shells);
  const loci::ImplicitFunction s = loci::Type2Surface(prototype(), c, orientation()).function();
  mesh::SurfaceMeshOptions o;
  o.tolerance = 0.5e-3;
  mesh::SurfaceMeshResult r;
  for (auto _ : state) {
    r = mesh::mesh_zero_set(s.value, s.gradient, w.value, w.gradient, bounds(shells),
                                       o);
    benchmark::DoNotOptimize(r.mesh.triangles.data());
  }
  report(state, r);
}
BENCHMARK(BM_MeshLocus)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1);

void BM_MeshWorkspace(benchmark::State& state) {
  const auto shells = loci::leg_shells(prototype(), orientation());
  const bool floor = state.range(0) >= 1, protect = state.range(0) == 2;
  const double z_floor = floor ? 0.0 : -std::numeric_limits<double>::infinity();
  loci::ImplicitFunction w = loci::shell_workspace_function(shells);
  mesh::MeshBounds box = bounds(shells);
  if (floor) {
    w = loci::intersection_function({w, loci::z_floor_function(z_floor)});
    const loci::AxisBox b = loci::shell_workspace_bounds(shells);
    box.min.z() = -0.02 * (b.max - b.min).norm();
  }
  mesh::SurfaceMeshOptions o;
  o.tolerance = 0.5e-3;
  mesh::SurfaceMeshResult r;
  std::size_t edges = 0;
  for (auto _ : state) {
    if (protect) {
      const auto e = loci::shell_workspace_edges(shells, z_floor, std::nullopt, 1e-4 * o.tolerance);
      edges = e.size();
      o.features = loci::edge_polylines(e);
    }
    r = mesh::mesh_region_boundary(w.value, w.gradient, box, o);
    benchmark::DoNotOptimize(r.mesh.triangles.data());
  }
  report(state, r);
  state.counters["volume_m3"] = r.quality.volume;
  state.counters["volume_gk_m3"] = loci::shell_volume(shells, 1e-9, z_floor).volume;
  state.counters["edges"] = static_cast<double>(edges);
  state.counters["feature_vertices"] = static_cast<double>(r.repairs.feature_vertices);
}
BENCHMARK(BM_MeshWorkspace)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
