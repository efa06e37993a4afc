#include "geometry/exact/mesh_io.hpp"

#include <Eigen/Geometry>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include "geometry/check.hpp"

namespace pmloci::geometry::exact {

namespace {

/// Shortest decimal text that reads back to the same double (fixed, locale-independent).
std::string number(double v) {
  std::array<char, 64> buffer{};
  const auto r = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v);
  return std::string(buffer.data(), r.ptr);
}

void put_u32(std::string& out, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<char>((v >> (8 * k)) & 0xFFu));
}
void put_u64(std::string& out, std::uint64_t v) {
  for (int k = 0; k < 8; ++k) out.push_back(static_cast<char>((v >> (8 * k)) & 0xFFu));
}
void put_f32(std::string& out, float f) {
  std::uint32_t u = 0;
  std::memcpy(&u, &f, sizeof u);
  put_u32(out, u);
}
void put_f64(std::string& out, double d) {
  std::uint64_t u = 0;
  std::memcpy(&u, &d, sizeof u);
  put_u64(out, u);
}

std::string joined(const std::vector<std::string>& comments, const std::string& separator) {
  std::string s;
  for (std::size_t k = 0; k < comments.size(); ++k) s += (k ? separator : "") + comments[k];
  return s;
}

}  // namespace

MeshFormat parse_mesh_format(const std::string& text) {
  if (text == "stl") return MeshFormat::stl_binary;
  if (text == "stl-ascii") return MeshFormat::stl_ascii;
  if (text == "obj") return MeshFormat::obj;
  if (text == "ply") return MeshFormat::ply_ascii;
  if (text == "ply-binary") return MeshFormat::ply_binary;
  if (text == "off") return MeshFormat::off;
  PMLOCI_CHECK_ARG(false, "mesh format: expected stl, stl-ascii, obj, ply, ply-binary or off, got \""
                              << text << "\"");
  return MeshFormat::stl_binary;
}

std::string to_string(MeshFormat format) {
  switch (format) {
    case MeshFormat::stl_binary: return "stl";
    case MeshFormat::stl_ascii: return "stl-ascii";
    case MeshFormat::obj: return "obj";
    case MeshFormat::ply_ascii: return "ply";
    case MeshFormat::ply_binary: return "ply-binary";
    case MeshFormat::off: return "off";
  }
  return "stl";
}

std::string write_mesh(const TriangleMesh& mesh, MeshFormat format, double scale,
                       const std::vector<std::string>& comments) {
  PMLOCI_CHECK_ARG(std::isfinite(scale) && scale > 0.0,
                   "write_mesh(): scale must be a finite number > 0, got " << scale);
  for (const std::string& c : comments) {
    PMLOCI_CHECK_ARG(c.find_first_of("\r\n") == std::string::npos,
                     "write_mesh(): a comment must be one line");
  }
  const int n = static_cast<int>(mesh.vertices.size());
  std::vector<Eigen::Vector3d> v;
  v.reserve(mesh.vertices.size());
  for (const Eigen::Vector3d& p : mesh.vertices) {
    PMLOCI_CHECK_ARG(p.allFinite(), "write_mesh(): non-finite vertex coordinate");
    v.push_back(scale * p);
  }
  for (const auto& t : mesh.triangles) {
    for (int i : t) {
      PMLOCI_CHECK_ARG(i >= 0 && i < n, "write_mesh(): vertex index " << i << " out of [0, " << n
                                                                      << ")");
    }
  }
  auto normal = [&](const std::array<int, 3>& t) {
    const Eigen::Vector3d a = v[static_cast<std::size_t>(t[0])], b = v[static_cast<std::size_t>(t[1])],
                          c = v[static_cast<std::size_t>(t[2])];
    const Eigen::Vector3d nrm = (b - a).cross(c - a);
    const double len = nrm.norm();
    return len > 0.0 ? Eigen::Vector3d(nrm / len) : Eigen::Vector3d::Zero();
  };
  auto point = [&](int i) {
    const Eigen::Vector3d& p = v[static_cast<std::size_t>(i)];
    return number(p.x()) + " " + number(p.y()) + " " + number(p.z());
  };
  std::string out;
  switch (format) {
    case MeshFormat::stl_binary: {
      std::string header = "pmloci binary STL; " + joined(comments, "; ");
      header.resize(80, ' ');
      out += header;
      put_u32(out, static_cast<std::uint32_t>(mesh.triangles.size()));
      for (const auto& t : mesh.triangles) {
        const Eigen::Vector3d nrm = normal(t);
        for (int k = 0; k < 3; ++k) put_f32(out, static_cast<float>(nrm[k]));
        for (int i : t) {
          for (int k = 0; k < 3; ++k) put_f32(out, static_cast<float>(v[static_cast<std::size_t>(i)][k]));
        }
        out.push_back('\0');
        out.push_back('\0');
      }
      break;
    }
    case MeshFormat::stl_ascii: {
      const std::string name = "pmloci " + joined(comments, "; ");
      out += "solid " + name + "\n";
      for (const auto& t : mesh.triangles) {
        const Eigen::Vector3d nrm = normal(t);
        out += "  facet normal " + number(nrm.x()) + " " + number(nrm.y()) + " " +
               number(nrm.z()) + "\n    outer loop\n";
        for (int i : t) out += "      vertex " + point(i) + "\n";
        out += "    endloop\n  endfacet\n";
      }
      out += "endsolid " + name + "\n";
      break;
    }
    case MeshFormat::obj: {
      for (const std::string& c : comments) out += "# " + c + "\n";
      for (int i = 0; i < n; ++i) out += "v " + point(i) + "\n";
      for (const auto& t : mesh.triangles) {
        out += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " +
               std::to_string(t[2] + 1) + "\n";
      }
      break;
    }
    case MeshFormat::ply_ascii:
    case MeshFormat::ply_binary: {
      const bool binary = format == MeshFormat::ply_binary;
      out += "ply\nformat ";
      out += binary ? "binary_little_endian" : "ascii";
      out += " 1.0\n";
      for (const std::string& c : comments) out += "comment " + c + "\n";
      out += "element vertex " + std::to_string(n) +
             "\nproperty double x\nproperty double y\nproperty double z\n";
      out += "element face " + std::to_string(mesh.triangles.size()) +
             "\nproperty list uchar int vertex_indices\nend_header\n";
      if (binary) {
        for (const Eigen::Vector3d& p : v) {
          for (int k = 0; k < 3; ++k) put_f64(out, p[k]);
        }
        for (const auto& t : mesh.triangles) {
          out.push_back(static_cast<char>(3));
          for (int i : t) put_u32(out, static_cast<std::uint32_t>(i));
        }
      } else {
        for (int i = 0; i < n; ++i) out += point(i) + "\n";
        for (const auto& t : mesh.triangles) {
          out += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " +
                 std::to_string(t[2]) + "\n";
        }
      }
      break;
    }
    case MeshFormat::off: {
      out += "OFF\n";
      for (const std::string& c : comments) out += "# " + c + "\n";
      out += std::to_string(n) + " " + std::to_string(mesh.triangles.size()) + " 0\n";
      for (int i = 0; i < n; ++i) out += point(i) + "\n";
      for (const auto& t : mesh.triangles) {
        out += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " +
               std::to_string(t[2]) + "\n";
      }
      break;
    }
  }
  return out;
}

TriangleMesh read_mesh(const std::string& path) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<K::Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
  if (!CGAL::IO::read_polygon_soup(path, points, polygons)) {
    throw std::runtime_error(path + ": CGAL::IO::read_polygon_soup could not read the file");
  }
  TriangleMesh m;
  for (const K::Point_3& p : points) m.vertices.emplace_back(p.x(), p.y(), p.z());
  for (const auto& poly : polygons) {
    if (poly.size() != 3) throw std::runtime_error(path + ": a polygon is not a triangle");
    m.triangles.push_back(
        {static_cast<int>(poly[0]), static_cast<int>(poly[1]), static_cast<int>(poly[2])});
  }
  return m;
}

}  // namespace pmloci::geometry::exact
