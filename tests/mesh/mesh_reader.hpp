#pragma once
// An independent reader of mesh files for the tests, written apart from the writers
// (mesh/mesh_io.hpp) and the mesher's data structures: it parses binary/ASCII STL, OBJ,
// ASCII/binary PLY and OFF from the file's bytes, welds exactly coincident vertices (what every
// STL importer does) and checks what an importer checks: every edge on at most two faces, no
// pinched vertex (the faces around a vertex form one fan), consistent orientation (the two faces
// of an edge traverse it in opposite directions), no zero-area or duplicate triangle, no
// self-intersection (CGAL::Polygon_mesh_processing::does_self_intersect on the welded mesh), and
// the true distance of every vertex to a surface S = 0: a sign change of S on the vertex's normal
// line within +-d, the smallest d = tol 2^-k found, located by bisection.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace pmloci::test {

struct ReadMesh {
  std::vector<Eigen::Vector3d> v;
  std::vector<std::array<int, 3>> f;
  std::string header;  ///< STL header / first comment block, as read
};

inline std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// Parses a mesh file by its content (binary STL: size 84 + 50 n; "solid": ASCII STL; "ply";
/// "OFF"; otherwise OBJ).
inline ReadMesh read_any_mesh(const std::string& path) {
  const std::string b = file_bytes(path);
  ReadMesh m;
  auto le32 = [&b](std::size_t at) {
    std::uint32_t x = 0;
    for (int k = 3; k >= 0; --k) x = (x << 8) | static_cast<unsigned char>(b.at(at + k));
    return x;
  };
  if (b.size() >= 84 && b.size() == 84 + 50 * static_cast<std::size_t>(le32(80))) {
    m.header = b.substr(0, 80);
    const std::uint32_t n = le32(80);
    for (std::uint32_t t = 0; t < n; ++t) {
      std::array<int, 3> tri{};
      for (int k = 0; k < 3; ++k) {
        float xyz[3];
        std::memcpy(xyz, b.data() + 84 + 50 * t + 12 + 12 * k, 12);
        m.v.emplace_back(xyz[0], xyz[1], xyz[2]);
        tri[k] = static_cast<int>(m.v.size() - 1);
      }
      m.f.push_back(tri);
    }
    return m;
  }
  std::istringstream in(b);
  std::string line;
  if (b.rfind("solid", 0) == 0) {
    std::getline(in, m.header);
    std::string w;
    std::vector<int> loop;
    while (in >> w) {
      if (w == "vertex") {
        double x, y, z;
        in >> x >> y >> z;
        m.v.emplace_back(x, y, z);
        loop.push_back(static_cast<int>(m.v.size() - 1));
      } else if (w == "endloop") {
        if (loop.size() != 3) throw std::runtime_error("STL loop of " + std::to_string(loop.size()));
        m.f.push_back({loop[0], loop[1], loop[2]});
        loop.clear();
      }
    }
    return m;
  }
  if (b.rfind("ply", 0) == 0) {
    long nv = 0, nf = 0;
    bool binary = false;
    while (std::getline(in, line)) {
      std::istringstream l(line);
      std::string a, c;
      l >> a;
      if (a == "format") {
        l >> c;
        binary = c == "binary_little_endian";
      } else if (a == "comment") {
        m.header += line + "\n";
      } else if (a == "element") {
        long n;
        l >> c >> n;
        (c == "vertex" ? nv : nf) = n;
      } else if (a == "end_header") {
        break;
      }
    }
    if (binary) {
      std::size_t at = static_cast<std::size_t>(in.tellg());
      for (long i = 0; i < nv; ++i, at += 24) {
        double xyz[3];
        std::memcpy(xyz, b.data() + at, 24);
        m.v.emplace_back(xyz[0], xyz[1], xyz[2]);
      }
      for (long i = 0; i < nf; ++i, at += 13) {
        if (b.at(at) != 3) throw std::runtime_error("PLY face not a triangle");
        std::int32_t idx[3];
        std::memcpy(idx, b.data() + at + 1, 12);
        m.f.push_back({idx[0], idx[1], idx[2]});
      }
      return m;
    }
    for (long i = 0; i < nv; ++i) {
      double x, y, z;
      in >> x >> y >> z;
      m.v.emplace_back(x, y, z);
    }
    for (long i = 0; i < nf; ++i) {
      int k, a, c, d;
      in >> k >> a >> c >> d;
      if (k != 3) throw std::runtime_error("PLY face not a triangle");
      m.f.push_back({a, c, d});
    }
    return m;
  }
  if (b.rfind("OFF", 0) == 0) {
    std::getline(in, line);
    long nv = -1, nf = 0, ne = 0;
    while (nv < 0 && std::getline(in, line)) {
      if (!line.empty() && line[0] == '#') {
        m.header += line + "\n";
        continue;
      }
      std::istringstream(line) >> nv >> nf >> ne;
    }
    for (long i = 0; i < nv; ++i) {
      double x, y, z;
      in >> x >> y >> z;
      m.v.emplace_back(x, y, z);
    }
    for (long i = 0; i < nf; ++i) {
      int k, a, c, d;
      in >> k >> a >> c >> d;
      if (k != 3) throw std::runtime_error("OFF face not a triangle");
      m.f.push_back({a, c, d});
    }
    return m;
  }
  while (std::getline(in, line)) {  // OBJ
    std::istringstream l(line);
    std::string tag;
    l >> tag;
    if (tag == "#") m.header += line + "\n";
    if (tag == "v") {
      double x, y, z;
      l >> x >> y >> z;
      m.v.emplace_back(x, y, z);
    } else if (tag == "f") {
      std::array<int, 3> t{};
      for (int& i : t) {
        std::string s;
        l >> s;
        i = std::stoi(s) - 1;
      }
      std::string extra;
      if (l >> extra) throw std::runtime_error("OBJ face not a triangle");
      m.f.push_back(t);
    }
  }
  return m;
}

/// Welds exactly coincident vertices.
inline ReadMesh weld(const ReadMesh& in) {
  ReadMesh out;
  out.header = in.header;
  std::map<std::array<double, 3>, int> index;
  std::vector<int> map;
  for (const Eigen::Vector3d& p : in.v) {
    const auto it = index.emplace(std::array<double, 3>{p.x(), p.y(), p.z()},
                                  static_cast<int>(out.v.size()));
    if (it.second) out.v.push_back(p);
    map.push_back(it.first->second);
  }
  for (const auto& t : in.f) out.f.push_back({map.at(t[0]), map.at(t[1]), map.at(t[2])});
  return out;
}

struct ImporterReport {
  std::size_t triangles = 0, vertices = 0;
  std::size_t non_manifold_edges = 0, pinched_vertices = 0, inconsistent_edges = 0;
  std::size_t degenerate = 0, duplicates = 0, border_edges = 0, components = 0;
  std::size_t smallest_component = 0;
  bool self_intersects = true;
  std::size_t unbracketed = 0;
  double max_distance = 0.0;
  double signed_volume = 0.0;
};

/// The checks of the file comment on a welded mesh. S in the file's units; `tolerance` bounds
/// the bracketing search.
inline ImporterReport importer_checks(const ReadMesh& m,
                                      const std::function<double(const Eigen::Vector3d&)>& S,
                                      double tolerance) {
  ImporterReport r;
  r.triangles = m.f.size();
  r.vertices = m.v.size();
  std::map<std::pair<int, int>, std::vector<std::pair<int, bool>>> edges;
  std::set<std::array<int, 3>> seen;
  std::vector<Eigen::Vector3d> normal(m.v.size(), Eigen::Vector3d::Zero());
  for (int i = 0; i < static_cast<int>(m.f.size()); ++i) {
    const auto& t = m.f[i];
    const Eigen::Vector3d n = (m.v[t[1]] - m.v[t[0]]).cross(m.v[t[2]] - m.v[t[0]]);
    if (!(n.norm() > 0.0)) ++r.degenerate;
    r.signed_volume += m.v[t[0]].dot(m.v[t[1]].cross(m.v[t[2]])) / 6.0;
    auto s = t;
    std::sort(s.begin(), s.end());
    if (!seen.insert(s).second) ++r.duplicates;
    for (int k = 0; k < 3; ++k) {
      normal[t[k]] += n;
      const int a = t[k], b = t[(k + 1) % 3];
      edges[{std::min(a, b), std::max(a, b)}].push_back({i, a < b});
    }
  }
  std::vector<int> parent(m.f.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> find = [&](int x) { return parent[x] == x ? x : parent[x] = find(parent[x]); };
  for (const auto& [e, uses] : edges) {
    if (uses.size() == 1) ++r.border_edges;
    if (uses.size() > 2) ++r.non_manifold_edges;
    if (uses.size() == 2) {
      parent[find(uses[0].first)] = find(uses[1].first);
      if (uses[0].second == uses[1].second) ++r.inconsistent_edges;
    }
  }
  std::map<int, std::size_t> comp;
  for (int i = 0; i < static_cast<int>(m.f.size()); ++i) ++comp[find(i)];
  r.components = comp.size();
  r.smallest_component = m.f.empty() ? 0 : m.f.size();
  for (const auto& [c, n] : comp) r.smallest_component = std::min(r.smallest_component, n);
  // Pinched vertices: faces around a vertex joined through the edges at it with two faces.
  std::vector<std::vector<int>> around(m.v.size());
  for (int i = 0; i < static_cast<int>(m.f.size()); ++i)
    for (int v : m.f[i]) around[v].push_back(i);
  for (int v = 0; v < static_cast<int>(m.v.size()); ++v) {
    std::map<int, int> fan;
    for (int f : around[v]) fan[f] = f;
    std::function<int(int)> root = [&](int x) { return fan[x] == x ? x : fan[x] = root(fan[x]); };
    for (int f : around[v])
      for (int w : m.f[f]) {
        if (w == v) continue;
        const auto& uses = edges[{std::min(v, w), std::max(v, w)}];
        if (uses.size() == 2) fan[root(uses[0].first)] = root(uses[1].first);
      }
    std::set<int> roots;
    for (int f : around[v]) roots.insert(root(f));
    if (roots.size() > 1) ++r.pinched_vertices;
  }
  if (r.non_manifold_edges == 0 && r.pinched_vertices == 0 && r.inconsistent_edges == 0 &&
      !m.f.empty()) {
    using K = CGAL::Exact_predicates_inexact_constructions_kernel;
    std::vector<K::Point_3> pts;
    for (const auto& p : m.v) pts.emplace_back(p.x(), p.y(), p.z());
    std::vector<std::vector<std::size_t>> polys;
    for (const auto& t : m.f) polys.push_back({std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])});
    CGAL::Surface_mesh<K::Point_3> sm;
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(pts, polys, sm);
    r.self_intersects = CGAL::Polygon_mesh_processing::does_self_intersect(sm);
  }
  for (std::size_t v = 0; v < m.v.size(); ++v) {
    const Eigen::Vector3d n = normal[v].normalized();
    const Eigen::Vector3d& p = m.v[v];
    const double s0 = S(p);
    double best = -1.0;
    if (s0 == 0.0) best = 0.0;
    for (int k = 20; k >= 0 && best < 0.0; --k) {
      const double d = tolerance * std::ldexp(1.0, -k);
      for (double sign : {1.0, -1.0}) {
        const double s1 = S(p + sign * d * n);
        if (s1 == 0.0 || (s1 > 0.0) != (s0 > 0.0)) {
          double lo = 0.0, hi = d;
          for (int it = 0; it < 30; ++it) {
            const double mid = 0.5 * (lo + hi);
            const double sm = S(p + sign * mid * n);
            ((sm != 0.0 && (sm > 0.0) == (s0 > 0.0)) ? lo : hi) = mid;
          }
          best = best < 0.0 ? hi : std::min(best, hi);
        }
      }
    }
    if (best < 0.0) {
      ++r.unbracketed;
    } else {
      r.max_distance = std::max(r.max_distance, best);
    }
  }
  return r;
}

}  // namespace pmloci::test
