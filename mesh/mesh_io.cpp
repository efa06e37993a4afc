#include "mesh/mesh_io.hpp"

#include <Eigen/Geometry>

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cctype>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "geometry/check.hpp"

namespace pmloci::mesh {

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
      std::string header = comments.empty() ? std::string("pmloci binary STL") : comments.front();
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
      // The name line holds the summary (first comment) only, without the format's keywords
      // (readers that scan tokens would take "vertex" in a name for a vertex).
      std::string name;
      std::istringstream words(comments.empty() ? std::string("pmloci") : comments.front());
      for (std::string w; words >> w;) {
        for (const char* k : {"solid", "endsolid", "facet", "endfacet", "normal", "outer", "loop",
                              "endloop", "vertex"}) {
          if (w == k) w = "_" + w;
        }
        name += (name.empty() ? "" : " ") + w;
      }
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

std::string mesh_file_extension(MeshFormat format) {
  switch (format) {
    case MeshFormat::stl_binary:
    case MeshFormat::stl_ascii: return ".stl";
    case MeshFormat::obj: return ".obj";
    case MeshFormat::ply_ascii:
    case MeshFormat::ply_binary: return ".ply";
    case MeshFormat::off: return ".off";
  }
  return ".stl";
}

std::optional<MeshFormat> mesh_format_from_extension(const std::string& path) {
  const std::size_t dot = path.rfind('.');
  const std::size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return std::nullopt;
  std::string ext = path.substr(dot);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".stl") return MeshFormat::stl_binary;
  if (ext == ".obj") return MeshFormat::obj;
  if (ext == ".ply") return MeshFormat::ply_ascii;
  if (ext == ".off") return MeshFormat::off;
  return std::nullopt;
}

namespace {

std::uint32_t get_u32(const std::string& b, std::size_t at) {
  PMLOCI_CHECK_ARG(at + 4 <= b.size(), "read_mesh_bytes(): truncated file");
  std::uint32_t v = 0;
  for (int k = 3; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(b[at + static_cast<std::size_t>(k)]);
  return v;
}

template <class T>
T get_raw(const std::string& b, std::size_t at) {
  PMLOCI_CHECK_ARG(at + sizeof(T) <= b.size(), "read_mesh_bytes(): truncated file");
  T v;
  std::memcpy(&v, b.data() + at, sizeof(T));
  return v;
}

}  // namespace

TriangleMesh read_mesh_bytes(const std::string& bytes, MeshFormat format) {
  TriangleMesh m;
  std::istringstream in(bytes);
  std::string line;
  auto tri = [&m](long a, long b, long c) {
    const long n = static_cast<long>(m.vertices.size());
    PMLOCI_CHECK_ARG(a >= 0 && b >= 0 && c >= 0 && a < n && b < n && c < n,
                     "read_mesh_bytes(): vertex index out of range");
    m.triangles.push_back({static_cast<int>(a), static_cast<int>(b), static_cast<int>(c)});
  };
  switch (format) {
    case MeshFormat::stl_binary: {
      const std::uint32_t n = get_u32(bytes, 80);
      PMLOCI_CHECK_ARG(bytes.size() == 84 + 50 * static_cast<std::size_t>(n),
                       "read_mesh_bytes(): binary STL size does not match its triangle count");
      for (std::uint32_t f = 0; f < n; ++f) {
        const std::size_t at = 84 + 50 * static_cast<std::size_t>(f) + 12;
        for (int v = 0; v < 3; ++v) {
          Eigen::Vector3d p;
          for (int k = 0; k < 3; ++k) {
            p[k] = get_raw<float>(bytes, at + static_cast<std::size_t>(12 * v + 4 * k));
          }
          m.vertices.push_back(p);
        }
        tri(3L * f, 3L * f + 1, 3L * f + 2);
      }
      return m;
    }
    case MeshFormat::stl_ascii: {
      std::string word;
      while (in >> word) {
        if (word != "vertex") continue;
        Eigen::Vector3d p;
        in >> p.x() >> p.y() >> p.z();
        PMLOCI_CHECK_ARG(static_cast<bool>(in), "read_mesh_bytes(): bad STL vertex");
        m.vertices.push_back(p);
        if (m.vertices.size() % 3 == 0) {
          const long n = static_cast<long>(m.vertices.size());
          tri(n - 3, n - 2, n - 1);
        }
      }
      return m;
    }
    case MeshFormat::obj: {
      while (std::getline(in, line)) {
        std::istringstream l(line);
        std::string tag;
        l >> tag;
        if (tag == "v") {
          Eigen::Vector3d p;
          l >> p.x() >> p.y() >> p.z();
          m.vertices.push_back(p);
        } else if (tag == "f") {
          long a = 0, b = 0, c = 0;
          l >> a >> b >> c;
          tri(a - 1, b - 1, c - 1);
        }
      }
      return m;
    }
    case MeshFormat::off:
    case MeshFormat::ply_ascii:
    case MeshFormat::ply_binary: {
      long nv = -1, nf = -1;
      std::size_t body = 0;
      if (format == MeshFormat::off) {
        while (std::getline(in, line)) {
          if (line.empty() || line[0] == '#' || line == "OFF") continue;
          std::istringstream(line) >> nv >> nf;
          break;
        }
      } else {
        while (std::getline(in, line)) {
          std::istringstream l(line);
          std::string a, b;
          long n = 0;
          l >> a >> b >> n;
          if (a == "element" && b == "vertex") nv = n;
          if (a == "element" && b == "face") nf = n;
          if (a == "end_header") break;
        }
        body = static_cast<std::size_t>(in.tellg());
      }
      PMLOCI_CHECK_ARG(nv >= 0 && nf >= 0, "read_mesh_bytes(): no vertex/face counts");
      if (format == MeshFormat::ply_binary) {
        std::size_t at = body;
        for (long v = 0; v < nv; ++v, at += 24) {
          m.vertices.emplace_back(get_raw<double>(bytes, at), get_raw<double>(bytes, at + 8),
                                  get_raw<double>(bytes, at + 16));
        }
        for (long f = 0; f < nf; ++f, at += 13) {
          PMLOCI_CHECK_ARG(at < bytes.size() && bytes[at] == 3, "read_mesh_bytes(): not a triangle");
          tri(get_u32(bytes, at + 1), get_u32(bytes, at + 5), get_u32(bytes, at + 9));
        }
        return m;
      }
      for (long v = 0; v < nv; ++v) {
        Eigen::Vector3d p;
        in >> p.x() >> p.y() >> p.z();
        m.vertices.push_back(p);
      }
      for (long f = 0; f < nf; ++f) {
        long k = 0, a = 0, b = 0, c = 0;
        in >> k >> a >> b >> c;
        PMLOCI_CHECK_ARG(static_cast<bool>(in) && k == 3, "read_mesh_bytes(): not a triangle");
        tri(a, b, c);
      }
      return m;
    }
  }
  return m;
}

}  // namespace pmloci::mesh
