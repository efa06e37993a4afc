// Tests of the CGAL mesher (mesh/surface_mesh.hpp) and the mesh files
// (mesh/mesh_io.hpp) on surfaces with closed-form oracles: a sphere (volume 4/3 pi R^3,
// area 4 pi R^2), a plane cut by a ball (area of the disk pi (R^2 - d^2)), a cylinder cut by a
// box (lateral area 2 pi r h), a lens of two balls with a sharp edge (volume pi (4R + d)(2R - d)^2
// / 12) and, with its edge circle protected, the same lens and a ball cut by a plane (cap volume
// pi (R - h)^2 (2R + h) / 3, edge circle in closed form) and the clipped plane with its border
// circle protected. Files are read back with CGAL's
// readers (CGAL::IO::read_polygon_soup), an independent implementation of the formats.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "mesh/mesh_io.hpp"
#include "mesh/surface_mesh.hpp"
#include "tests/mesh/mesh_reader.hpp"

namespace {

namespace fs = std::filesystem;
using namespace pmloci::mesh;
using Eigen::Vector3d;

struct Sphere {
  Vector3d c;
  double r;
  double value(const Vector3d& p) const { return (p - c).norm() - r; }
  Vector3d gradient(const Vector3d& p) const { return (p - c).normalized(); }
};

MeshBounds cube(double h) { return {Vector3d::Constant(-h), Vector3d::Constant(h)}; }

SurfaceMeshOptions options(double tolerance) {
  SurfaceMeshOptions o;
  o.tolerance = tolerance;
  return o;
}

SurfaceMeshResult sphere_mesh(const Sphere& s, double tolerance) {
  return mesh_region_boundary([s](const Vector3d& p) { return s.value(p); },
                              [s](const Vector3d& p) { return s.gradient(p); }, cube(0.4),
                              options(tolerance));
}

void expect_clean(const MeshQuality& q, bool closed) {
  EXPECT_TRUE(q.valid);
  EXPECT_EQ(q.closed, closed);
  EXPECT_TRUE(q.oriented);
  EXPECT_EQ(q.non_manifold_vertices, 0u);
  EXPECT_EQ(q.degenerate_faces, 0u);
  EXPECT_GT(q.triangles, 0u);
}

class TempDir {
 public:
  TempDir() {
    std::string name = (fs::temp_directory_path() / "pmloci_mesh_test_XXXXXX").string();
    std::vector<char> b(name.begin(), name.end());
    b.push_back('\0');
    if (::mkdtemp(b.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = b.data();
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  fs::path operator/(const std::string& f) const { return path_ / f; }

 private:
  fs::path path_;
};

void write_bytes(const fs::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary);
  out << bytes;
}

// Oracle: 4/3 pi R^3 and 4 pi R^2. An inscribed mesh whose facets stay within the tolerance t
// of the sphere loses at most area * t of volume, i.e. 3 t / R relatively.
TEST(SurfaceMesh, SphereIsClosedOutwardOnTheSurfaceWithTheVolumeOfTheBall) {
  const Sphere s{{0.01, 0.02, 0.03}, 0.3};
  const double t = 1e-3;
  const SurfaceMeshResult r = sphere_mesh(s, t);
  expect_clean(r.quality, true);
  EXPECT_EQ(r.quality.components, 1u);
  EXPECT_EQ(r.quality.border_edges, 0u);
  EXPECT_LE(r.quality.max_vertex_distance, 1e-3 * t);
  EXPECT_LE(r.quality.max_centroid_distance, t);  // Mesh_3 facet_distance
  EXPECT_GE(r.quality.min_angle_deg, 20.0);
  EXPECT_LE(r.quality.max_aspect_ratio, 4.0);
  const double volume = 4.0 / 3.0 * M_PI * std::pow(s.r, 3);
  EXPECT_LT(r.quality.volume, volume);
  EXPECT_GT(r.quality.volume, volume * (1.0 - 3.0 * t / s.r));
  EXPECT_NEAR(r.quality.area, 4.0 * M_PI * s.r * s.r, 4.0 * M_PI * s.r * s.r * 2.0 * t / s.r);
  EXPECT_EQ(r.repairs.unprojected_vertices, 0u);
  EXPECT_EQ(r.repairs.singular_faces_removed, 0u);
  EXPECT_EQ(r.repairs.self_intersecting_removed, 0u);
  // Euler characteristic of a sphere: V - E + F = 2 with E = 3F/2.
  EXPECT_EQ(static_cast<long>(r.quality.vertices) - static_cast<long>(r.quality.triangles) / 2, 2);
}

TEST(SurfaceMesh, SmallerToleranceGivesMoreTrianglesAndASmallerVolumeDefect) {
  const Sphere s{{0.0, 0.0, 0.0}, 0.3};
  const SurfaceMeshResult coarse = sphere_mesh(s, 4e-3), fine = sphere_mesh(s, 1e-3);
  const double volume = 4.0 / 3.0 * M_PI * std::pow(s.r, 3);
  EXPECT_GT(fine.quality.triangles, coarse.quality.triangles);
  EXPECT_LT(volume - fine.quality.volume, volume - coarse.quality.volume);
}

// Oracle: the plane z = z0 + a x at distance d = z0 / sqrt(1 + a^2) from the centre of a ball of
// radius R cuts a disk of area pi (R^2 - d^2); its boundary is a circle, so one border loop.
TEST(SurfaceMesh, PlaneClippedToABallIsTheDiskOrientedAlongTheGradient) {
  const double z0 = 0.05, a = 0.3, R = 0.2, t = 5e-4;
  const auto S = [=](const Vector3d& p) { return p.z() - z0 - a * p.x(); };
  const auto G = [=](const Vector3d&) { return Vector3d(-a, 0.0, 1.0); };
  const auto ball = [=](const Vector3d& p) { return p.norm() - R; };
  const auto ball_gradient = [=](const Vector3d& p) { return Vector3d(p.normalized()); };
  const SurfaceMeshResult r = mesh_zero_set(S, G, ball, ball_gradient, cube(0.25), options(t));
  expect_clean(r.quality, false);
  EXPECT_EQ(r.quality.components, 1u);
  EXPECT_EQ(r.quality.misoriented_faces, 0u);
  EXPECT_LE(r.quality.max_vertex_distance, 1e-6);
  const double d = z0 / std::sqrt(1 + a * a);
  const double disk = M_PI * (R * R - d * d);
  // The mesh's border follows the circle within the facet size: a relative area error of a few
  // percent at most (the border polygon is inscribed up to the label bisection).
  EXPECT_NEAR(r.quality.area, disk, 0.03 * disk);
  // Every vertex lies in the ball up to the mesher's bisection precision.
  for (const Vector3d& p : r.mesh.vertices) EXPECT_LE(p.norm(), R + t);
  // A disk: Euler characteristic 1.
  const long e = (3 * static_cast<long>(r.quality.triangles) + static_cast<long>(r.quality.border_edges)) / 2;
  EXPECT_EQ(static_cast<long>(r.quality.vertices) - e + static_cast<long>(r.quality.triangles), 1);
}

// Oracle: the lateral area 2 pi r h of a vertical cylinder of radius r cut by |z| <= h / 2 (the
// shape of the case-1 locus, a cylinder over the conic).
TEST(SurfaceMesh, CylinderClippedToABoxHasTheLateralArea) {
  const double rc = 0.15, h = 0.2, t = 5e-4;
  const auto S = [=](const Vector3d& p) { return p.x() * p.x() + p.y() * p.y() - rc * rc; };
  const auto G = [=](const Vector3d& p) { return Vector3d(2 * p.x(), 2 * p.y(), 0.0); };
  const auto slab = [=](const Vector3d& p) { return std::abs(p.z()) - h / 2; };
  const auto slab_gradient = [=](const Vector3d& p) { return Vector3d(0, 0, p.z() > 0 ? 1 : -1); };
  const SurfaceMeshResult r = mesh_zero_set(S, G, slab, slab_gradient, cube(0.25), options(t));
  expect_clean(r.quality, false);
  EXPECT_EQ(r.quality.components, 1u);
  EXPECT_NEAR(r.quality.area, 2 * M_PI * rc * h, 0.03 * 2 * M_PI * rc * h);
  for (const Vector3d& p : r.mesh.vertices) EXPECT_NEAR(std::hypot(p.x(), p.y()), rc, 1e-6);
  // Normals along grad S: outward from the axis.
  EXPECT_EQ(r.quality.misoriented_faces, 0u);
}

// Oracle: two balls of radius R at distance d intersect in a lens of volume
// pi (4R + d)(2R - d)^2 / 12. The edge circle is a sharp feature that is not protected: the
// vertices still lie on the spheres; the volume defect stays of the order of area * tolerance.
TEST(SurfaceMesh, LensOfTwoBallsIsClosedWithTheLensVolume) {
  const double R = 0.2, d = 0.2, t = 1e-3;
  const Sphere a{{-d / 2, 0, 0}, R}, b{{d / 2, 0, 0}, R};
  const auto F = [=](const Vector3d& p) { return std::max(a.value(p), b.value(p)); };
  const auto G = [=](const Vector3d& p) {
    return a.value(p) >= b.value(p) ? a.gradient(p) : b.gradient(p);
  };
  const SurfaceMeshResult r = mesh_region_boundary(F, G, cube(0.25), options(t));
  expect_clean(r.quality, true);
  EXPECT_EQ(r.quality.components, 1u);
  EXPECT_LE(r.quality.max_vertex_distance, 1e-3 * t);
  const double volume = M_PI * (4 * R + d) * std::pow(2 * R - d, 2) / 12.0;
  EXPECT_NEAR(r.quality.volume, volume, r.quality.area * 2 * t);
  std::cout << "lens: " << r.quality.triangles << " triangles, max centroid distance "
            << r.quality.max_centroid_distance << " m (tolerance " << t << " m), min angle "
            << r.quality.min_angle_deg << " deg\n";
}

// ---- Protected sharp edges (SurfaceMeshOptions::features) -----------------------------------

/// A circle (centre, unit axis, radius): the closed-form oracle of a sharp edge.
struct Circle {
  Vector3d c, axis;
  double r;
  double distance(const Vector3d& p) const {
    const Vector3d q = p - c;
    const double along = q.dot(axis);
    return std::hypot((q - along * axis).norm() - r, along);
  }
  /// A closed polyline on the circle whose chords are within `chord` of it.
  Polyline sample(double chord) const {
    const Vector3d e1 = axis.cross(std::abs(axis.x()) < 0.9 ? Vector3d::UnitX() : Vector3d::UnitY())
                            .normalized();
    const Vector3d e2 = axis.cross(e1);
    const int n = static_cast<int>(std::ceil(2 * M_PI / (2 * std::acos(1 - chord / r))));
    Polyline line;
    for (int k = 0; k < n; ++k) {
      const double t = 2 * M_PI * k / n;
      line.push_back(c + r * (std::cos(t) * e1 + std::sin(t) * e2));
    }
    line.push_back(line.front());
    return line;
  }
};

/// The mesh edges with both ends on the circle (within `on`): the feature as the mesh has it.
/// Returns their number, the sum of the angles they subtend at the circle's centre (2 pi for a
/// closed chain around it) and the largest distance to the circle of 11 points per edge.
struct FeatureEdges {
  std::size_t count = 0;
  double angle = 0.0, max_distance = 0.0;
};
FeatureEdges feature_edges(const TriangleMesh& m, const Circle& circle, double on) {
  std::set<std::pair<int, int>> seen;
  FeatureEdges out;
  for (const auto& t : m.triangles) {
    for (int k = 0; k < 3; ++k) {
      const int a = std::min(t[k], t[(k + 1) % 3]), b = std::max(t[k], t[(k + 1) % 3]);
      const Vector3d& pa = m.vertices[static_cast<std::size_t>(a)];
      const Vector3d& pb = m.vertices[static_cast<std::size_t>(b)];
      if (circle.distance(pa) > on || circle.distance(pb) > on || !seen.insert({a, b}).second) {
        continue;
      }
      ++out.count;
      const Vector3d u = (pa - circle.c) - (pa - circle.c).dot(circle.axis) * circle.axis;
      const Vector3d v = (pb - circle.c) - (pb - circle.c).dot(circle.axis) * circle.axis;
      out.angle += std::atan2(u.cross(v).norm(), u.dot(v));
      for (int i = 0; i <= 10; ++i) {
        out.max_distance = std::max(out.max_distance, circle.distance(pa + (pb - pa) * (i / 10.0)));
      }
    }
  }
  return out;
}

// Oracles: the lens of two balls of radius R at distance d, volume pi (4R + d)(2R - d)^2 / 12,
// with its edge circle (x = 0, radius sqrt(R^2 - d^2 / 4)) protected. Bounds stated: vertices
// within 1e-3 t of the spheres (the feature vertices lie on the polyline, sampled to 1e-4 t);
// facet centroids within 1.25 t (Mesh_3's facet_distance t, plus the sagitta of the facets
// that have an edge on the circle); the mesh edges along the circle within t of it (their
// sagitta e^2 / 8 rho with e <= edge_size = sqrt(8 rho t)) and a closed chain around it (the
// angles they subtend sum to 2 pi).
TEST(SurfaceMesh, LensWithProtectedEdgeFollowsTheCircle) {
  const double R = 0.2, d = 0.2, t = 1e-3;
  const Sphere a{{-d / 2, 0, 0}, R}, b{{d / 2, 0, 0}, R};
  const auto F = [=](const Vector3d& p) { return std::max(a.value(p), b.value(p)); };
  const auto G = [=](const Vector3d& p) {
    return a.value(p) >= b.value(p) ? a.gradient(p) : b.gradient(p);
  };
  const Circle edge{{0, 0, 0}, {1, 0, 0}, std::sqrt(R * R - d * d / 4)};
  SurfaceMeshOptions o = options(t);
  o.features = {edge.sample(1e-4 * t)};
  const SurfaceMeshResult r = mesh_region_boundary(F, G, cube(0.25), o);
  const SurfaceMeshResult plain = mesh_region_boundary(F, G, cube(0.25), options(t));
  expect_clean(r.quality, true);
  EXPECT_EQ(r.quality.components, 1u);
  EXPECT_EQ(r.quality.border_edges, 0u);
  EXPECT_LE(r.quality.max_vertex_distance, 1e-3 * t);
  EXPECT_LE(r.quality.max_centroid_distance, 1.25 * t);
  EXPECT_GT(r.repairs.feature_vertices, 20u);
  const double volume = M_PI * (4 * R + d) * std::pow(2 * R - d, 2) / 12.0;
  EXPECT_LT(r.quality.volume, volume);  // inscribed
  EXPECT_NEAR(r.quality.volume, volume, r.quality.area * t);
  const FeatureEdges fe = feature_edges(r.mesh, edge, 1e-4 * t * 1.001 + 1e-12);
  EXPECT_GE(fe.count, 20u);
  EXPECT_LE(fe.max_distance, t);
  EXPECT_NEAR(fe.angle, 2 * M_PI, 1e-9);
  // Unprotected, the edge circle is not a chain of mesh edges.
  const FeatureEdges unprotected = feature_edges(plain.mesh, edge, 1e-4 * t * 1.001 + 1e-12);
  EXPECT_LT(unprotected.angle, M_PI);
  std::cout << "lens, protected: " << r.quality.triangles << " triangles, max centroid distance "
            << r.quality.max_centroid_distance / t << " t, feature edges " << fe.count
            << " (max distance to the circle " << fe.max_distance / t << " t); unprotected: "
            << plain.quality.triangles << " triangles, max centroid distance "
            << plain.quality.max_centroid_distance / t << " t\n";
}

// Oracles: a ball of radius R cut by the plane z = h (the region z >= h, a spherical cap of
// volume pi (R - h)^2 (2R + h) / 3); the circle z = h, radius sqrt(R^2 - h^2), protected. The
// flat face's vertices lie on the plane; same bounds as for the lens; a rerun is identical.
TEST(SurfaceMesh, BallCutByAPlaneWithProtectedEdgeIsTheCap) {
  const double R = 0.2, h = 0.05, t = 1e-3;
  const Sphere ball{{0, 0, 0}, R};
  const auto F = [=](const Vector3d& p) { return std::max(ball.value(p), h - p.z()); };
  const auto G = [=](const Vector3d& p) {
    return ball.value(p) >= h - p.z() ? ball.gradient(p) : Vector3d(0, 0, -1);
  };
  const Circle edge{{0, 0, h}, {0, 0, 1}, std::sqrt(R * R - h * h)};
  SurfaceMeshOptions o = options(t);
  o.features = {edge.sample(1e-4 * t)};
  const SurfaceMeshResult r = mesh_region_boundary(F, G, cube(0.25), o);
  expect_clean(r.quality, true);
  EXPECT_EQ(r.quality.components, 1u);
  EXPECT_LE(r.quality.max_vertex_distance, 1e-3 * t);
  EXPECT_LE(r.quality.max_centroid_distance, 1.25 * t);
  const double volume = M_PI * (R - h) * (R - h) * (2 * R + h) / 3.0;
  EXPECT_LT(r.quality.volume, volume);
  EXPECT_NEAR(r.quality.volume, volume, r.quality.area * t);
  std::size_t flat = 0;
  for (const Vector3d& p : r.mesh.vertices) {
    EXPECT_GE(p.z(), h - 1e-3 * t);
    if (std::abs(p.z() - h) < 1e-3 * t) ++flat;
  }
  EXPECT_GT(flat, 20u);
  const FeatureEdges fe = feature_edges(r.mesh, edge, 1e-4 * t * 1.001 + 1e-12);
  EXPECT_LE(fe.max_distance, t);
  EXPECT_NEAR(fe.angle, 2 * M_PI, 1e-9);
  const SurfaceMeshResult again = mesh_region_boundary(F, G, cube(0.25), o);
  EXPECT_EQ(write_mesh(r.mesh, MeshFormat::ply_binary, 1.0, {"x"}),
            write_mesh(again.mesh, MeshFormat::ply_binary, 1.0, {"x"}));
  std::cout << "cap, protected: " << r.quality.triangles << " triangles, max centroid distance "
            << r.quality.max_centroid_distance / t << " t\n";
}

// Oracle: the plane z = z0 clipped to a ball of radius R is a disk of area pi (R^2 - z0^2) whose
// border is the circle z = z0, radius sqrt(R^2 - z0^2); with the circle protected, the mesh's
// border edges are a chain on it (within t; subtended angles summing to 2 pi).
TEST(SurfaceMesh, ClippedPlaneWithProtectedBorderHasTheCircleAsBorder) {
  const double z0 = 0.05, R = 0.2, t = 5e-4;
  const auto S = [=](const Vector3d& p) { return p.z() - z0; };
  const auto G = [=](const Vector3d&) { return Vector3d(0.0, 0.0, 1.0); };
  const auto ball = [=](const Vector3d& p) { return p.norm() - R; };
  const auto ball_gradient = [=](const Vector3d& p) { return Vector3d(p.normalized()); };
  const Circle border{{0, 0, z0}, {0, 0, 1}, std::sqrt(R * R - z0 * z0)};
  SurfaceMeshOptions o = options(t);
  o.features = {border.sample(1e-4 * t)};
  const SurfaceMeshResult r = mesh_zero_set(S, G, ball, ball_gradient, cube(0.25), o);
  expect_clean(r.quality, false);
  EXPECT_EQ(r.quality.components, 1u);
  EXPECT_LE(r.quality.max_vertex_distance, 1e-6);
  const FeatureEdges fe = feature_edges(r.mesh, border, 1e-4 * t * 1.001 + 1e-12);
  EXPECT_EQ(fe.count, r.quality.border_edges);
  EXPECT_LE(fe.max_distance, t);
  EXPECT_NEAR(fe.angle, 2 * M_PI, 1e-9);
  const double disk = M_PI * (R * R - z0 * z0);
  EXPECT_LT(r.quality.area, disk);
  EXPECT_NEAR(r.quality.area, disk, 2 * M_PI * border.r * t);
}

TEST(SurfaceMesh, BadFeaturesThrowNamingTheField) {
  const Sphere s{{0, 0, 0}, 0.1};
  const auto F = [s](const Vector3d& p) { return s.value(p); };
  const auto G = [s](const Vector3d& p) { return s.gradient(p); };
  const std::vector<Polyline> bad = {
      {Vector3d(0, 0, 0)},                                               // one point
      {Vector3d(0, 0, 0), Vector3d(1, 0, 0)},                            // outside the box
      {Vector3d(0, 0, 0), Vector3d(0, 0, 0), Vector3d(0.1, 0, 0)},       // repeated point
      {Vector3d(0, 0, 0), Vector3d(std::nan(""), 0, 0)},                 // not finite
      {Vector3d(0, 0, 0), Vector3d(0.1, 0, 0), Vector3d(0, 0, 0)},       // closed, 2 points
  };
  for (const Polyline& line : bad) {
    SurfaceMeshOptions o = options(1e-3);
    o.features = {line};
    try {
      mesh_region_boundary(F, G, cube(0.2), o);
      ADD_FAILURE() << "feature accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("features[0]"), std::string::npos) << e.what();
    }
  }
  SurfaceMeshOptions o = options(1e-3);
  o.edge_size = -1;
  EXPECT_THROW(mesh_region_boundary(F, G, cube(0.2), o), std::invalid_argument);
}

TEST(SurfaceMesh, SameInputGivesTheSameMesh) {
  const Sphere s{{0.01, 0.0, -0.02}, 0.25};
  const SurfaceMeshResult a = sphere_mesh(s, 2e-3), b = sphere_mesh(s, 2e-3);
  ASSERT_EQ(a.mesh.vertices.size(), b.mesh.vertices.size());
  ASSERT_EQ(a.mesh.triangles, b.mesh.triangles);
  for (std::size_t k = 0; k < a.mesh.vertices.size(); ++k) {
    EXPECT_EQ(a.mesh.vertices[k], b.mesh.vertices[k]);
  }
  EXPECT_EQ(write_mesh(a.mesh, MeshFormat::stl_binary, 1e3, {"x"}),
            write_mesh(b.mesh, MeshFormat::stl_binary, 1e3, {"x"}));
}

TEST(SurfaceMesh, SurfaceMissingTheRegionGivesAnEmptyMesh) {
  const auto S = [](const Vector3d& p) { return p.z() - 10.0; };
  const auto G = [](const Vector3d&) { return Vector3d(0, 0, 1); };
  const SurfaceMeshResult r = mesh_zero_set(
      S, G, [](const Vector3d& p) { return p.norm() - 0.1; },
      [](const Vector3d& p) { return Vector3d(p.normalized()); }, cube(0.2), options(1e-3));
  EXPECT_TRUE(r.mesh.vertices.empty());
  EXPECT_TRUE(r.mesh.triangles.empty());
}

TEST(SurfaceMesh, BadOptionsThrowNamingTheField) {
  const Sphere s{{0, 0, 0}, 0.1};
  const auto F = [s](const Vector3d& p) { return s.value(p); };
  const auto G = [s](const Vector3d& p) { return s.gradient(p); };
  for (double t : {0.0, -1.0, std::nan("")}) {
    try {
      mesh_region_boundary(F, G, cube(0.2), options(t));
      ADD_FAILURE() << "tolerance " << t << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("tolerance"), std::string::npos) << e.what();
    }
  }
  SurfaceMeshOptions o = options(1e-3);
  o.facet_angle_deg = 45;
  EXPECT_THROW(mesh_region_boundary(F, G, cube(0.2), o), std::invalid_argument);
  MeshBounds flat = cube(0.2);
  flat.max.z() = flat.min.z();
  EXPECT_THROW(mesh_region_boundary(F, G, flat, options(1e-3)), std::invalid_argument);
  EXPECT_THROW(parse_mesh_format("stlx"), std::invalid_argument);
}

// Every format, read back with the independent reader of mesh_reader.hpp: the same triangles, coordinates = scale * internal (binary
// STL: within binary32 rounding), closed and outward, every vertex on the sphere; a second write
// gives the same bytes.
TEST(MeshIo, EveryFormatReadsBackInTheOutputUnit) {
  const Sphere s{{0.01, 0.02, 0.03}, 0.3};
  const SurfaceMeshResult r = sphere_mesh(s, 4e-3);
  ASSERT_GT(r.mesh.triangles.size(), 100u);
  const Sphere mm{1e3 * s.c, 1e3 * s.r};
  TempDir dir;
  const std::vector<std::string> comments = {"units: mm", "tolerance: 4 mm"};
  for (MeshFormat f : {MeshFormat::stl_binary, MeshFormat::stl_ascii, MeshFormat::obj,
                       MeshFormat::ply_ascii, MeshFormat::ply_binary, MeshFormat::off}) {
    SCOPED_TRACE(to_string(f));
    EXPECT_EQ(parse_mesh_format(to_string(f)), f);
    const std::string ext = f == MeshFormat::stl_binary || f == MeshFormat::stl_ascii ? "stl"
                            : f == MeshFormat::obj                                   ? "obj"
                            : f == MeshFormat::off                                   ? "off"
                                                                                     : "ply";
    const fs::path path = dir / ("sphere." + ext);
    const std::string bytes = write_mesh(r.mesh, f, 1e3, comments);
    EXPECT_EQ(bytes, write_mesh(r.mesh, f, 1e3, comments));
    write_bytes(path, bytes);
    const pmloci::test::ReadMesh raw = pmloci::test::read_any_mesh(path.string());
    const TriangleMesh back{raw.v, raw.f};
    ASSERT_EQ(back.triangles.size(), r.mesh.triangles.size());
    if (f != MeshFormat::stl_binary && f != MeshFormat::stl_ascii) {
      ASSERT_EQ(back.vertices.size(), r.mesh.vertices.size());
    }
    // The library's own parser of its files (the export's verification) agrees.
    const TriangleMesh parsed = read_mesh_bytes(bytes, f);
    ASSERT_EQ(parsed.triangles.size(), back.triangles.size());
    const bool single = f == MeshFormat::stl_binary;
    // Text formats and binary64 keep the doubles exactly; STL binary32 is exact to 2^-24.
    for (std::size_t t = 0; t < r.mesh.triangles.size(); ++t) {
      for (int k = 0; k < 3; ++k) {
        const Vector3d written = 1e3 * r.mesh.vertices[static_cast<std::size_t>(r.mesh.triangles[t][k])];
        const Vector3d read = back.vertices[static_cast<std::size_t>(back.triangles[t][k])];
        if (single) {
          EXPECT_LE((written - read).cwiseAbs().maxCoeff(), 1e3 * 6e-8);
        } else {
          EXPECT_EQ(written, read);
        }
      }
    }
    const MeshQuality q = check_mesh(
        back, [mm](const Vector3d& p) { return mm.value(p); },
        [mm](const Vector3d& p) { return mm.gradient(p); }, {}, {}, 4.0, true);
    expect_clean(q, true);
    // mm: the projection's precision is 1e-6 x the 4 mm tolerance; binary32 adds ~3e-5 mm.
    EXPECT_LE(q.max_vertex_distance, single ? 1e-3 : 4e-6 * 1.01);
  }
}

TEST(MeshIo, BadArgumentsThrow) {
  TriangleMesh m;
  m.vertices = {Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 1, 0)};
  m.triangles = {{0, 1, 3}};
  EXPECT_THROW(write_mesh(m, MeshFormat::obj, 1.0, {}), std::invalid_argument);
  m.triangles = {{0, 1, 2}};
  EXPECT_THROW(write_mesh(m, MeshFormat::obj, 0.0, {}), std::invalid_argument);
  EXPECT_THROW(write_mesh(m, MeshFormat::obj, 1.0, {"two\nlines"}), std::invalid_argument);
  EXPECT_THROW(read_mesh_bytes("solid?", MeshFormat::stl_binary), std::invalid_argument);
  EXPECT_EQ(mesh_format_from_extension("a/b.STL"), MeshFormat::stl_binary);
  EXPECT_EQ(mesh_format_from_extension("a.ply"), MeshFormat::ply_ascii);
  EXPECT_FALSE(mesh_format_from_extension("a.stl/b").has_value());
}

}  // namespace
