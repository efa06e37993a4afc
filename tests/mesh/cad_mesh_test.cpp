// The CAD meshes of pmloci::mesh (mesh/cad_mesh.hpp) as an importer sees them: every mesh is
// written in every format, read back by the independent welding reader of mesh_reader.hpp (not
// the writers' code, not CGAL's reader) and checked for manifoldness, orientation,
// self-intersections (CGAL does_self_intersect on the welded mesh) and the true vertex distance
// (a bracketed sign change of det_basis on the vertex normal line), over the orientation grid
// (10,30,30), (0,20,-10), (15,0,0), (0,0,0), (10,10,10) deg x tolerances 1 and 3.3 mm x both
// cases, and at 0.5 mm for (10,30,30) and (15,0,0). Oracles: the library's implicit functions
// (loci/locus_surfaces.hpp, the generated kernels' determinant), evaluated by the reader's own
// bisection; the clip by the workspace function of loci/shell_workspace.hpp.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <tuple>
#include <vector>

#include "geometry/mechanism_io.hpp"
#include "geometry/orientation.hpp"
#include "loci/locus_surfaces.hpp"
#include "loci/shell_workspace.hpp"
#include "mesh/cad_mesh.hpp"
#include "mesh/mesh_io.hpp"
#include "tests/mesh/mesh_reader.hpp"

namespace {

namespace fs = std::filesystem;
using namespace pmloci;
using Eigen::Vector3d;

const geometry::Mechanism& prototype() {
  static const geometry::Mechanism m = geometry::load_mechanism(
      std::string(PMLOCI_DATA_DIR) + "/mechanisms/prototype_table_3_1.json");
  return m;
}

Eigen::Matrix3d rotation(const std::array<double, 3>& a) {
  const double deg = M_PI / 180.0;
  return geometry::rotation_from_euler({a[0] * deg, a[1] * deg, a[2] * deg});
}

fs::path temp_dir() {
  std::string name = (fs::temp_directory_path() / "pmloci_cad_mesh_XXXXXX").string();
  if (::mkdtemp(name.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  return name;
}

using GridCase = std::tuple<std::array<double, 3>, double, std::string>;

class CadMeshGrid : public ::testing::TestWithParam<GridCase> {};

// Every format, welded: a 2-manifold with consistent orientation, no degenerate/duplicate
// triangles, no self-intersection, no stray component (< 8 triangles), every vertex within the
// tolerance of the surface by a bracketed root, every border vertex on the clip (or counted in
// the sidecar's border_edges_off_clip) and no vertex outside the clip region or below z = 0.
TEST_P(CadMeshGrid, EveryFormatIsValidAsAnImporterReadsIt) {
  const auto& [angles, tolerance_mm, what] = GetParam();
  mesh::CadMeshRequest request;
  request.what = what;
  request.Q = rotation(angles);
  request.options.tolerance = tolerance_mm * 1e-3;
  request.options.max_triangles = mesh::kDefaultMaxTriangles;
  const loci::ActuationCase c =
      what == "locus1" ? loci::ActuationCase::case1 : loci::ActuationCase::case2;
  if (mesh::identically_singular(prototype(), c, request.Q) !=
      mesh::IdenticalSingularity::not_identically_zero) {
    // Only (0, 0, 0) case 1 among the grid: platform parallel to the base.
    EXPECT_EQ(angles, (std::array<double, 3>{0, 0, 0}));
    EXPECT_EQ(what, "locus1");
    EXPECT_THROW(mesh::mesh_for_cad(prototype(), request), mesh::CadMeshFailure);
    return;
  }
  const mesh::CadMesh result = mesh::mesh_for_cad(prototype(), request);
  ASSERT_FALSE(result.empty());
  const loci::ImplicitFunction S = loci::Type2Surface(prototype(), c, request.Q).function();
  const loci::ImplicitFunction W =
      loci::shell_workspace_function(loci::leg_shells(prototype(), request.Q));
  const std::function<double(const Vector3d&)> S_mm = [&S](const Vector3d& p) {
    return S.value(1e-3 * p);
  };
  const std::function<double(const Vector3d&)> zero = [](const Vector3d&) { return 0.0; };
  const fs::path dir = temp_dir();
  std::vector<Vector3d> obj_vertices;
  for (const mesh::MeshFormat format :
       {mesh::MeshFormat::obj, mesh::MeshFormat::stl_binary, mesh::MeshFormat::stl_ascii,
        mesh::MeshFormat::ply_ascii, mesh::MeshFormat::ply_binary, mesh::MeshFormat::off}) {
    SCOPED_TRACE(mesh::to_string(format));
    mesh::CadMeshInfo info;
    info.what = what;
    info.mechanism_name = prototype().name;
    info.mechanism_file = "prototype_table_3_1.json";
    info.angles = angles;
    info.tolerance = result.tolerance;
    info.clip_text = "workspace, z >= 0 mm";
    const fs::path file = dir / mesh::cad_mesh_file_name(info, format);
    {
      std::ofstream out(file, std::ios::binary);
      out << mesh::write_mesh(result.result.mesh, format, 1000.0, mesh::cad_mesh_comments(info));
    }
    const test::ReadMesh m = test::weld(test::read_any_mesh(file.string()));
    std::vector<Vector3d> sorted_vertices = m.v;
    std::sort(sorted_vertices.begin(), sorted_vertices.end(),
              [](const Vector3d& a, const Vector3d& b) {
                return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
              });
    const bool full = format == mesh::MeshFormat::obj || format == mesh::MeshFormat::stl_binary;
    if (format == mesh::MeshFormat::obj) obj_vertices = sorted_vertices;
    if (!full) {
      // The other double formats hold the same coordinates as OBJ (so the same distances).
      EXPECT_TRUE(sorted_vertices == obj_vertices);
    }
    const test::ImporterReport r =
        test::importer_checks(m, full ? S_mm : zero, tolerance_mm);
    EXPECT_EQ(r.triangles, result.result.quality.triangles);
    EXPECT_EQ(r.non_manifold_edges, 0u);
    EXPECT_EQ(r.pinched_vertices, 0u);
    EXPECT_EQ(r.inconsistent_edges, 0u);
    EXPECT_EQ(r.degenerate, 0u);
    EXPECT_EQ(r.duplicates, 0u);
    EXPECT_FALSE(r.self_intersects);
    EXPECT_GE(r.smallest_component, mesh::kMinComponentTriangles);
    if (full) {
      EXPECT_EQ(r.unbracketed, 0u);
      EXPECT_LE(r.max_distance, tolerance_mm);
    }
    // The one clip: inside the workspace solid and above the floor (within the tolerance).
    for (const Vector3d& p : m.v) {
      ASSERT_LE(W.value(1e-3 * p), 1e-3 * tolerance_mm) << p.transpose();
      ASSERT_GE(p.z(), -tolerance_mm) << p.transpose();
    }
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
}

std::vector<GridCase> grid() {
  std::vector<GridCase> cases;
  const std::vector<std::array<double, 3>> orientations{
      {10, 30, 30}, {0, 20, -10}, {15, 0, 0}, {0, 0, 0}, {10, 10, 10}};
  for (const auto& o : orientations)
    for (double t : {1.0, 3.3})
      for (const char* w : {"locus1", "locus2"}) cases.emplace_back(o, t, w);
  for (const char* w : {"locus1", "locus2"}) {
    cases.emplace_back(std::array<double, 3>{10, 30, 30}, 0.5, w);
    cases.emplace_back(std::array<double, 3>{15, 0, 0}, 0.5, w);
  }
  return cases;
}

std::string case_name(const ::testing::TestParamInfo<GridCase>& info) {
  const auto& [a, t, w] = info.param;
  std::string s = w + "_" + std::to_string(static_cast<int>(a[0])) + "_" +
                  std::to_string(static_cast<int>(a[1])) + "_" +
                  std::to_string(static_cast<int>(a[2])) + "_tol" +
                  std::to_string(static_cast<int>(t * 10)) + "tenths_mm";
  for (char& ch : s) {
    if (ch == '-') ch = 'm';
  }
  return s;
}

INSTANTIATE_TEST_SUITE_P(Prototype, CadMeshGrid, ::testing::ValuesIn(grid()), case_name);

// (0, 0, 0): the platform is parallel to the base; det of the case-1 lines vanishes identically
// (thesis 4.2.2, parallel planes) up to the precision of the data: the prototype's file gives
// 6 significant digits (|det| / Hadamard bound 7e-8, exactly non-zero: undecided, refused), the
// equilateral figure file |det| ~ 1e-17 of its bound (undecided as well unless exactly zero);
// the case-2 determinant is far from zero (ratio 0.025), as at (10, 30, 30) for both cases.
// Oracle for "far from zero": the double value against the Hadamard bound, 4 orders above the
// threshold.
TEST(IdenticallySingular, DecidedAtTheParallelOrientation) {
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const auto figure = geometry::load_mechanism(std::string(PMLOCI_DATA_DIR) +
                                               "/mechanisms/figure_b207_r300.json");
  for (const geometry::Mechanism* m : {&prototype(), &figure}) {
    EXPECT_NE(mesh::identically_singular(*m, loci::ActuationCase::case1, I),
              mesh::IdenticalSingularity::not_identically_zero);
    EXPECT_EQ(mesh::identically_singular(*m, loci::ActuationCase::case2, I),
              mesh::IdenticalSingularity::not_identically_zero);
    mesh::CadMeshRequest request;
    request.what = "locus1";
    request.Q = I;
    try {
      mesh::mesh_for_cad(*m, request);
      ADD_FAILURE() << "meshed an identically singular orientation";
    } catch (const mesh::CadMeshFailure& e) {
      EXPECT_NE(std::string(e.what()).find("vanishes identically"), std::string::npos);
    }
  }
  EXPECT_EQ(mesh::identically_singular(prototype(), loci::ActuationCase::case1, rotation({10, 30, 30})),
            mesh::IdenticalSingularity::not_identically_zero);
  // A polynomial that is exactly zero: the exact stage proves it (a mechanism whose platform is
  // the base scaled by 1/2 with power-of-two coordinates is not needed: the vertical platform,
  // theta = 90 deg, makes the case-1 rows' z-components vanish exactly).
  EXPECT_NE(mesh::identically_singular(prototype(), loci::ActuationCase::case1,
                                       rotation({0, 90, 0})),
            mesh::IdenticalSingularity::not_identically_zero);
}

// The metadata: the 80-byte STL header keeps what, case, units, tolerance and orientation; the
// file name says what it holds; the sidecar is JSON with the hash of the bytes (FIPS 180-4
// test vector "abc" for the hash itself).
TEST(CadMeshMetadata, HeaderFileNameAndHash) {
  EXPECT_EQ(mesh::sha256_hex("abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(mesh::sha256_hex(""),
            "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  mesh::CadMeshInfo info;
  info.what = "locus2";
  info.mechanism_file = "data/mechanisms/prototype_table_3_1.json";
  info.angles = {10, 30, -30};
  info.tolerance = 0.5e-3;
  const std::vector<std::string> comments = mesh::cad_mesh_comments(info);
  ASSERT_FALSE(comments.empty());
  EXPECT_LE(comments.front().size(), 80u) << comments.front();
  for (const char* part : {"locus", "case2", "units mm", "tol 0.5 mm", "10,30,-30 deg"}) {
    EXPECT_NE(comments.front().find(part), std::string::npos) << part;
  }
  EXPECT_EQ(mesh::cad_mesh_file_name(info, mesh::MeshFormat::stl_binary),
            "locus2_case2_prototype_table_3_1_10_30_m30deg_tol0.5mm.stl");
  const mesh::TriangleMesh tri{{Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 1, 0)},
                               {{0, 1, 2}}};
  const std::string stl = mesh::write_mesh(tri, mesh::MeshFormat::stl_binary, 1.0, comments);
  EXPECT_EQ(stl.substr(0, comments.front().size()), comments.front());
}

// Default orientation and tolerance shared by export and analyze; the tolerance scales with the
// mechanism (the same geometry in m x 1000 gets 1000 x the tolerance).
TEST(CadMeshDefaults, SharedAndScaleInvariant) {
  EXPECT_EQ(mesh::default_orientation_deg(), (std::array<double, 3>{10, 30, 30}));
  const loci::AxisBox b =
      loci::shell_workspace_bounds(loci::leg_shells(prototype(), rotation({10, 30, 30})));
  loci::AxisBox big{1000.0 * b.min, 1000.0 * b.max};
  EXPECT_NEAR(mesh::default_tolerance(big), 1000.0 * mesh::default_tolerance(b),
              1e-9 * mesh::default_tolerance(big));
  EXPECT_NEAR(mesh::default_tolerance(b), 1e-3 * (b.max - b.min).norm(), 1e-15);
}

}  // namespace
