// The only unit of pmloci::mesh that instantiates CGAL::Polygon_mesh_processing (Mesh_3 is in
// mesh3.cpp): self-intersection pairs of a finished mesh.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <iterator>

#include "geometry/check.hpp"
#include "mesh/surface_mesh.hpp"

namespace pmloci::mesh {

std::vector<std::pair<int, int>> self_intersecting_pairs(const TriangleMesh& m) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Mesh = CGAL::Surface_mesh<K::Point_3>;
  std::vector<K::Point_3> points;
  points.reserve(m.vertices.size());
  for (const Eigen::Vector3d& p : m.vertices) points.emplace_back(p.x(), p.y(), p.z());
  std::vector<std::vector<std::size_t>> polygons;
  polygons.reserve(m.triangles.size());
  for (const auto& t : m.triangles) {
    polygons.push_back({static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]),
                        static_cast<std::size_t>(t[2])});
  }
  PMLOCI_CHECK_ARG(PMP::is_polygon_soup_a_polygon_mesh(polygons),
                   "self_intersecting_pairs(): the triangles do not form a polygon mesh");
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  // polygon_soup_to_polygon_mesh adds the faces in order: face index k is triangle k.
  std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
  PMP::self_intersections(mesh.faces(), mesh, std::back_inserter(pairs));
  std::vector<std::pair<int, int>> out;
  out.reserve(pairs.size());
  for (const auto& [a, b] : pairs) out.emplace_back(static_cast<int>(a.idx()), static_cast<int>(b.idx()));
  return out;
}

}  // namespace pmloci::mesh
