// Tests of `pmloci sections`: exit codes, messages, outputs; the numbers are checked against
// pmloci::loci (type2_sections, conic_type_map, singularity_free_region), the oracle.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/mechanism_io.hpp"
#include "geometry/orientation.hpp"
#include "loci/shell_workspace.hpp"
#include "loci/singularity_free_region.hpp"
#include "loci/type2_locus.hpp"
#include "loci/type2_sections.hpp"
#include "tests/cli/cli_test_support.hpp"

namespace {

using namespace pmloci::cli::test;  // TempDir, RunResult, run_cli, read_text, ...

namespace fs = std::filesystem;
namespace g = pmloci::geometry;
namespace l = pmloci::loci;
using nlohmann::json;

const std::string kFigure = PMLOCI_DATA_DIR "/mechanisms/figure_b207_r300.json";
const std::string kPrototype = PMLOCI_DATA_DIR "/mechanisms/prototype_table_3_1.json";
constexpr double kDeg = M_PI / 180.0;

std::vector<std::vector<std::string>> read_csv(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(read_text(p));
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream s(line);
    std::string x;
    while (std::getline(s, x, ',')) f.push_back(x);
    rows.push_back(f);
  }
  return rows;
}

l::Type2Sections library_sections(const g::Mechanism& m, const l::Type2Locus& locus,
                                  const g::EulerAngles& e, int nx, int ny, int nz) {
  const Eigen::Matrix3d Q = g::rotation_from_euler(e);
  const auto shells = l::leg_shells(m, Q);
  l::SectionGrid grid;
  grid.box = l::shell_bounding_box(shells, 0.0);
  grid.nx = nx;
  grid.ny = ny;
  grid.nz = nz;
  return l::type2_sections(locus, Q, grid, l::shell_membership(shells));
}

// Oracle: the library's sections at the same orientation and grid, in mm.
TEST(SectionsCli, CsvPointsAreTheLibrarys) {
  TempDir dir;
  const std::string out = (dir / "s.csv").string();
  const RunResult r = run_cli({"sections", kFigure, "--case", "2", "--orientation", "10,30,30",
                               "--nx", "20", "--ny", "24", "--nz", "6", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const g::Mechanism m = g::load_mechanism(kFigure);
  const l::Type2Sections s = library_sections(
      m, l::Type2Locus::family(m, l::ActuationCase::case2), {10 * kDeg, 30 * kDeg, 30 * kDeg}, 20, 24, 6);
  const auto rows = read_csv(out);
  ASSERT_EQ(rows.size(), s.points.size() + 1);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"x[mm]", "y[mm]", "z[mm]", "line", "plane", "index"}));
  ASSERT_GT(s.points.size(), 10u);
  for (std::size_t k = 0; k < s.points.size(); ++k) {
    for (int d = 0; d < 3; ++d) {
      EXPECT_NEAR(std::stod(rows[k + 1][static_cast<std::size_t>(d)]), s.points[k].p[d] * 1e3, 1e-9);
    }
    EXPECT_EQ(rows[k + 1][3], l::to_string(s.points[k].line));
  }
  // The same in metres: every length divided by 1000.
  const std::string out_m = (dir / "m.csv").string();
  ASSERT_EQ(run_cli({"sections", kFigure, "--case", "2", "--orientation", "10,30,30", "--nx", "20",
                     "--ny", "24", "--nz", "6", "--units", "m,deg", "--out", out_m})
                .exit_code,
            0);
  const auto rows_m = read_csv(out_m);
  ASSERT_EQ(rows_m.size(), rows.size());
  EXPECT_EQ(rows_m[0][0], "x[m]");
  for (std::size_t k = 1; k < rows.size(); ++k) {
    EXPECT_NEAR(std::stod(rows_m[k][1]) * 1e3, std::stod(rows[k][1]), 1e-9);
  }
}

// Oracle: conic_type_map(), conic_section_polylines() and singularity_free_region_convergence()
// of the library with the same inputs.
TEST(SectionsCli, JsonWithConicTypeMapAndRegion) {
  TempDir dir;
  const std::string out = (dir / "s.json").string(), map = (dir / "map.csv").string();
  const RunResult r = run_cli({"sections", kFigure, "--case", "1", "--orientation", "10,30,30",
                               "--nx", "16", "--ny", "16", "--nz", "4", "--out", out, "--type-map",
                               map, "--type-map-range", "-40,40,9", "--pose", "0,0,300",
                               "--region-n", "16"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const json j = json::parse(read_text(out));
  EXPECT_EQ(j["case"], 1);
  EXPECT_EQ(j["depends_on_z"], false);
  EXPECT_EQ(j["conic"]["type"], "ellipse");  // Fig. 4.3
  ASSERT_EQ(j["planes"].size(), 4u);
  const g::Mechanism m = g::load_mechanism(kFigure);
  const Eigen::Matrix3d Q = g::rotation_from_euler({10 * kDeg, 30 * kDeg, 30 * kDeg});
  const auto shells = l::leg_shells(m, Q);
  const l::Box3 box = l::shell_bounding_box(shells, 0.0);
  std::size_t polyline_points = 0;
  for (const auto& plane : j["planes"]) {
    const auto lines = l::conic_section_polylines(l::conic_5a(m, Q), plane["z"].get<double>() * 1e-3,
                                                  box, l::shell_membership(shells), 720);
    ASSERT_EQ(plane["conic_polylines"].size(), lines.size());
    for (std::size_t t = 0; t < lines.size(); ++t) {
      ASSERT_EQ(plane["conic_polylines"][t].size(), lines[t].points.size());
      polyline_points += lines[t].points.size();
      EXPECT_NEAR(plane["conic_polylines"][t][0][0].get<double>(), lines[t].points[0].x() * 1e3, 1e-9);
    }
  }
  EXPECT_GT(polyline_points, 0u);
  // Region.
  const l::DenseLocus d =
      l::make_dense_locus(l::Type2Locus::family(m, l::ActuationCase::case1).at_orientation(Q), box);
  l::VoxelGrid vg;
  vg.box = box;
  vg.n = {16, 16, 16};
  const l::RegionConvergence rc = l::singularity_free_region_convergence(
      d, Eigen::Vector3d(0, 0, 0.3), vg, l::shell_membership(shells));
  ASSERT_TRUE(rc.fine.seed_valid);
  EXPECT_EQ(j["region"]["seed_valid"], true);
  EXPECT_EQ(j["region"]["volume_unit"], "mm^3");
  EXPECT_NEAR(j["region"]["fine"]["volume"].get<double>(), rc.fine.volume * 1e9, 1e-3);
  EXPECT_NEAR(j["region"]["coarse"]["volume"].get<double>(), rc.coarse.volume * 1e9, 1e-3);
  EXPECT_NEAR(j["region"]["difference"].get<double>(), rc.difference * 1e9, 1e-3);
  EXPECT_NE(r.out.find("singularity-free region"), std::string::npos);
  // Type map: 9 x 9 nodes of (theta, psi), phi from --orientation.
  const auto rows = read_csv(map);
  ASSERT_EQ(rows.size(), 82u);
  EXPECT_EQ(rows[0][0], "theta[deg]");
  std::vector<double> v;
  for (int i = 0; i < 9; ++i) v.push_back((-40 + 10 * i) * kDeg);
  const l::ConicTypeMap lib = l::conic_type_map(m, {1, 2}, {10 * kDeg, 30 * kDeg, 30 * kDeg}, v, v);
  for (std::size_t k = 0; k < 81; ++k) EXPECT_EQ(rows[k + 1][4], lib.type[k]);
}

// Oracle: the table that `pmloci derive` writes, read by the library.
TEST(SectionsCli, NonFamilyMechanismNeedsTheDerivedTable) {
  TempDir dir;
  const std::string out = (dir / "p.csv").string();
  RunResult r = run_cli({"sections", kPrototype, "--case", "2", "--out", out});
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_NE(r.err.find("--loci"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  r = run_cli({"derive", kPrototype, "--out", (dir / "derived").string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  std::string table;
  for (const auto& e : fs::directory_iterator(dir / "derived")) {
    if (e.path().string().find(".loci.json") != std::string::npos) table = e.path().string();
  }
  ASSERT_FALSE(table.empty());
  r = run_cli({"sections", kPrototype, "--case", "2", "--loci", table, "--nx", "12", "--ny", "12",
               "--nz", "4", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const g::Mechanism m = g::load_mechanism(kPrototype);
  const l::Type2Sections s = library_sections(
      m, l::Type2Locus::from_table(l::load_locus_table(table, l::ActuationCase::case2)),
      {10 * kDeg, 10 * kDeg, 10 * kDeg}, 12, 12, 4);
  EXPECT_EQ(read_csv(out).size(), s.points.size() + 1);
  EXPECT_GT(s.points.size(), 0u);
}

TEST(SectionsCli, BadInputNamesTheOption) {
  TempDir dir;
  const std::string out = (dir / "x.csv").string();
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--case", "3", "--out", out}, "--case"},
      {{"--case", "2", "--out", (dir / "x.txt").string()}, "--out"},
      {{"--case", "2", "--out", (dir / "missing" / "x.csv").string()}, "--out"},
      {{"--case", "2", "--nx", "1", "--out", out}, "--nx"},
      {{"--case", "2", "--nz", "abc", "--out", out}, "--nz"},
      {{"--case", "2", "--box", "1,2,3", "--out", out}, "--box"},
      {{"--case", "2", "--box", "100,-100,-100,100,0,300", "--out", out}, "--box"},
      {{"--case", "2", "--orientation", "10,x,10", "--out", out}, "--orientation"},
      {{"--case", "2", "--pose", "0,0,9000", "--out", out}, "--pose"},
      {{"--case", "2", "--pose", "0,0", "--out", out}, "--pose"},
      {{"--case", "2", "--type-map", (dir / "m.csv").string(), "--out", out}, "--type-map"},
      {{"--case", "1", "--type-map", (dir / "m.csv").string(), "--type-map-angles", "theta,chi",
        "--out", out},
       "--type-map-angles"},
      {{"--case", "1", "--type-map", (dir / "m.csv").string(), "--type-map-range", "5,1,3",
        "--out", out},
       "--type-map-range"},
      {{"--case", "2", "--loci", (dir / "none.loci.json").string(), "--out", out}, "--loci"},
      {{"--out", out}, "--case"},
  };
  for (const auto& [args, option] : cases) {
    std::vector<std::string> a = {"sections", kFigure};
    a.insert(a.end(), args.begin(), args.end());
    const RunResult r = run_cli(a);
    EXPECT_EQ(r.exit_code, 2) << option << "\n" << describe(r);
    EXPECT_NE(r.err.find(option), std::string::npos) << option << "\n" << r.err;
    EXPECT_FALSE(fs::exists(out)) << option;
    EXPECT_FALSE(fs::exists(dir / "m.csv")) << option;
  }
}

}  // namespace
