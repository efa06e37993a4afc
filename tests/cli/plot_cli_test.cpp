// Tests of `pmloci plot` (cli/plot_command.cpp): both figures, the choice of actuation cases, and
// bad options. Oracles: the library (the Type II polynomials of loci::Type2Locus at the figure's
// orientation vanish at every plotted locus point; the curve counts of plotting::
// locus_section_layer; loci::coupled_workspace's V2 and boundary points).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/mechanism_io.hpp"
#include "geometry/orientation.hpp"
#include "loci/coupled_workspace.hpp"
#include "loci/design_sweep.hpp"
#include "loci/type2_locus.hpp"
#include "plotting/locus_scene.hpp"
#include "tests/plotting/figure_checks.hpp"
#include "tests/cli/cli_test_support.hpp"

namespace {

using namespace pmloci::cli::test;  // TempDir, RunResult, run_cli, read_text, ...

namespace fs = std::filesystem;
namespace pt = pmloci::plotting::test;
namespace g = pmloci::geometry;
namespace lc = pmloci::loci;
constexpr double kDeg = M_PI / 180.0;
const std::string kFig43 = PMLOCI_DATA_DIR "/mechanisms/figure_b207_r300.json";
const std::string kOptimum2 = PMLOCI_DATA_DIR "/mechanisms/optimum_2_coupled_table_3_2.json";

/// The number after "<label>: " and before " curves" on stdout, -1 if absent.
int curves_reported(const std::string& out, const std::string& label) {
  const std::size_t p = out.find(label + ": ");
  if (p == std::string::npos) return -1;
  return std::stoi(out.substr(p + label.size() + 2));
}

/// Points (x, y) [mm] of the section data file, per comment label ("# z = Z mm, LABEL").
struct LabelledPoint {
  double z_mm, x_mm, y_mm;
};
std::vector<LabelledPoint> points_of(const std::string& data_path, const std::string& label) {
  std::istringstream in(pt::read_file(data_path));
  std::vector<LabelledPoint> points;
  std::string line;
  bool inside = false;
  double z = 0.0;
  while (std::getline(in, line)) {
    if (line.rfind("# z = ", 0) == 0) {
      z = std::stod(line.substr(6));
      inside = line.find(label) != std::string::npos;
      continue;
    }
    if (line.empty() || line[0] == '#' || !inside) continue;
    std::istringstream row(line);
    LabelledPoint p{z, 0, 0};
    row >> p.x_mm >> p.y_mm;
    points.push_back(p);
  }
  return points;
}

/// First-order distance [m] from (x, y, z) [m] to the zero set of f (|f| / |grad f|, central
/// differences with a 1e-6 m step).
double distance_to_zero_set(const lc::XyzPolynomial& f, double x, double y, double z) {
  const double h = 1e-6;
  const double gx = (f(x + h, y, z) - f(x - h, y, z)) / (2 * h);
  const double gy = (f(x, y + h, z) - f(x, y - h, z)) / (2 * h);
  const double gz = (f(x, y, z + h) - f(x, y, z - h)) / (2 * h);
  return std::abs(f(x, y, z)) / std::sqrt(gx * gx + gy * gy + gz * gz);
}

const char* kCase1 = "Type II, case 1 (theta2, theta3 actuated): 5a conic";
const char* kCase2 = "Type II, case 2 (theta1, dtheta3 actuated)";

// Oracle: the library. With no --case both loci are drawn; every plotted point of either curve
// lies on the zero set of that case's polynomial at (10, 30, 30) deg (to 0.01 mm, the data's
// %.6g), and the curve counts are those of plotting::locus_section_layer at the same heights.
TEST(PlotCli, SectionsDrawBothCasesByDefault) {
  TempDir dir;
  const RunResult r = run_cli({"plot", kFig43, "--out", dir.path().string(), "--z", "250,350"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  for (const std::string ext : {".svg", ".png", ".gp", ".dat"}) {
    EXPECT_TRUE(fs::is_regular_file(dir / ("workspace_sections" + ext))) << ext;
  }
  const g::Mechanism m = g::load_mechanism(kFig43);
  const Eigen::Matrix3d Q = g::rotation_from_euler({10 * kDeg, 30 * kDeg, 30 * kDeg});
  const std::vector<lc::LegShell> shells = lc::leg_shells(m, Q);
  const std::vector<double> heights = {0.250, 0.350};
  for (const auto& [label, c] :
       {std::pair{kCase1, lc::ActuationCase::case1}, std::pair{kCase2, lc::ActuationCase::case2}}) {
    const lc::XyzPolynomial f = lc::Type2Locus::family(m, c).at_orientation(Q);
    const pmloci::plotting::SceneLayer layer =
        pmloci::plotting::locus_section_layer(f, shells, heights, label, "red");
    ASSERT_GT(layer.polylines.size(), 0u) << label;
    EXPECT_EQ(curves_reported(r.out, label), static_cast<int>(layer.polylines.size())) << r.out;
    const std::vector<LabelledPoint> points =
        points_of((dir / "workspace_sections.dat").string(), label);
    EXPECT_EQ(points.size(), pmloci::plotting::point_count(layer)) << label;
    // Grid-edge points are bisected on f itself (on the zero set to the data's %.6g); the end
    // points cut at the workspace boundary lie on a chord between two of them (a grid cell of a
    // few mm: off by micrometres).
    std::size_t on_zero_set = 0;
    for (const LabelledPoint& p : points) {
      const double d = distance_to_zero_set(f, 1e-3 * p.x_mm, 1e-3 * p.y_mm, 1e-3 * p.z_mm);
      EXPECT_LT(d, 1e-4) << label << " at (" << p.x_mm << ", " << p.y_mm << ", " << p.z_mm
                         << ") mm";
      if (d < 1e-6) ++on_zero_set;
    }
    EXPECT_GE(on_zero_set + 2 * layer.polylines.size(), points.size()) << label;
  }
  const std::string svg = pt::read_file((dir / "workspace_sections.svg").string());
  EXPECT_EQ(pt::xml_nesting_error(svg), "");
  EXPECT_EQ(pt::count_of(svg, "x [mm]"), 2u);
  EXPECT_GE(pt::count_of(svg, kCase1), 1u);  // the legend (and gnuplot's <title> of the plot)
  EXPECT_GE(pt::count_of(svg, kCase2), 1u);
  const pt::PngInfo png = pt::png_info((dir / "workspace_sections.png").string());
  EXPECT_TRUE(png.is_png);
  EXPECT_GT(png.bytes, 10000u);
}

// Oracle: the option. --case 1 draws the conic alone, --case 2 the case-2 curves alone.
TEST(PlotCli, SectionsOfOneCase) {
  for (const auto& [option, drawn, absent] :
       {std::tuple{"1", kCase1, kCase2}, std::tuple{"2", kCase2, kCase1}}) {
    TempDir dir;
    const RunResult r = run_cli({"plot", kFig43, "--out", dir.path().string(), "--case", option});
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_GT(curves_reported(r.out, drawn), 0) << r.out;
    EXPECT_EQ(curves_reported(r.out, absent), -1) << r.out;
    const std::string svg = pt::read_file((dir / "workspace_sections.svg").string());
    EXPECT_GE(pt::count_of(svg, drawn), 1u) << option;
    EXPECT_EQ(pt::count_of(svg, absent), 0u) << option;
    EXPECT_FALSE(points_of((dir / "workspace_sections.dat").string(), drawn).empty());
  }
}

/// Files under `root` (recursively), for "no output" checks.
std::set<std::string> files_under(const fs::path& root) {
  std::set<std::string> names;
  std::error_code ec;
  if (!fs::exists(root, ec)) return names;
  for (const auto& e : fs::recursive_directory_iterator(root)) names.insert(e.path().string());
  return names;
}

// Oracle: the usage rules. Bad --figure or --case values, options of the other figure and a
// case the mechanism does not have exit 2, name the option, and write nothing.
TEST(PlotCli, BadOptionsExitTwoWithoutOutput) {
  TempDir dir;
  const fs::path out = dir / "out";
  // A 6-leg mechanism with one actuated joint per leg: no Type II loci (they are derived for 3
  // actuated legs).
  nlohmann::json mech = {{"format", "pmloci-mechanism/1"},
                         {"name", "six legs"},
                         {"source", "test: six legs, one actuated joint each"},
                         {"link_diameter", 30},
                         {"units", {{"length", "mm"}, {"angle", "deg"}}},
                         {"legs", nlohmann::json::array()}};
  for (int k = 0; k < 6; ++k) {
    const double a = (60.0 * k + 10.0) * kDeg, b = (60.0 * k - 10.0) * kDeg;
    mech["legs"].push_back({{"base", {280 * std::cos(a), 280 * std::sin(a), 0}},
                            {"platform", {200 * std::cos(b), 200 * std::sin(b), 0}},
                            {"l1", 180},
                            {"l2", 180},
                            {"l5", 360},
                            {"cone_axis", {0, 0, -1}},
                            {"cone_half_angle", 35},
                            {"actuated", {"theta2"}}});
  }
  const fs::path six = dir / "six_legs.json";
  std::ofstream(six) << mech.dump(2);
  struct Bad {
    std::vector<std::string> args;
    std::string option;
  };
  const std::vector<Bad> bad = {
      {{"plot", kFig43, "--figure", "volume"}, "--figure"},
      {{"plot", kFig43, "--case", "3"}, "--case"},
      {{"plot", kFig43, "--case", ""}, "--case"},
      {{"plot", kFig43, "--figure", "coupled", "--case", "1"}, "--case"},
      {{"plot", kFig43, "--figure", "coupled", "--z", "300"}, "--z"},
      {{"plot", kFig43, "--psi", "2"}, "--psi"},
      {{"plot", kFig43, "--figure", "coupled", "--xy", "1"}, "--xy"},
      {{"plot", kFig43, "--figure", "coupled", "--resolution", "2,150"}, "--resolution"},
      {{"plot", six.string(), "--case", "2"}, "--case"},
      {{"plot", six.string(), "--case", "both"}, "--case"},
  };
  for (const Bad& b : bad) {
    std::vector<std::string> args = b.args;
    args.insert(args.end(), {"--out", out.string()});
    const RunResult r = run_cli(args);
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_NE(r.err.find(b.option), std::string::npos) << describe(r);
    EXPECT_TRUE(r.out.empty()) << describe(r);
    EXPECT_TRUE(files_under(out).empty()) << b.option;
  }
  // Without --case, the same mechanism gets the workspace alone and the reason.
  const RunResult r = run_cli({"plot", six.string(), "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_NE(r.out.find("no Type II loci"), std::string::npos) << r.out;
  EXPECT_EQ(curves_reported(r.out, kCase2), -1);
}

// Oracle: loci::coupled_workspace at the defaults of `pmloci workspace --coupled`
// ((x, y) = (0, 0), psi = phi_av of (3.14), thesis resolution): V2 on stdout and in the title,
// and the first z-section of the data file is that workspace's lowest section.
TEST(PlotCli, CoupledFigureIsTheCoupledWorkspace) {
  TempDir dir;
  const RunResult r =
      run_cli({"plot", kOptimum2, "--figure", "coupled", "--out", dir.path().string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const g::Mechanism m = g::load_mechanism(kOptimum2);
  const lc::CoupledWorkspace w =
      lc::coupled_workspace(m, 0, 0, lc::phi_average(m.family->b, m.family->r, m.family->alpha1));
  const std::size_t p = r.out.find("V2 = ");
  ASSERT_NE(p, std::string::npos) << r.out;
  // Printed in the file's units, mm * deg^2 (1 m rad^2 = 1e3 mm * (180/pi)^2 deg^2).
  const double mm_deg2 = 1e3 * (180 / M_PI) * (180 / M_PI);
  EXPECT_NEAR(std::stod(r.out.substr(p + 5)), w.volume * mm_deg2, 1e-5 * w.volume * mm_deg2);
  EXPECT_NE(r.out.find("mm*deg^2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(std::to_string(w.sections.size()) + " z-sections"), std::string::npos);
  for (const std::string ext : {".svg", ".png", ".gp", ".dat"}) {
    EXPECT_TRUE(fs::is_regular_file(dir / ("coupled_workspace" + ext))) << ext;
  }
  std::istringstream data(pt::read_file((dir / "coupled_workspace.dat").string()));
  std::string line;
  std::size_t j = 0;
  const lc::CoupledSection& s = w.sections.front();
  while (std::getline(data, line) && j < s.theta.size()) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    double X = 0, Y = 0, z = 0;
    row >> X >> Y >> z;
    EXPECT_NEAR(X, s.theta[j] * std::cos(s.phi[j]) / kDeg, 1e-4 + 1e-5 * std::abs(X));
    EXPECT_NEAR(Y, s.theta[j] * std::sin(s.phi[j]) / kDeg, 1e-4 + 1e-5 * std::abs(Y));
    EXPECT_NEAR(z, 1e3 * s.z, 1e-3);
    ++j;
  }
  EXPECT_EQ(j, s.theta.size());
  const std::string svg = pt::read_file((dir / "coupled_workspace.svg").string());
  EXPECT_EQ(pt::xml_nesting_error(svg), "");
  EXPECT_EQ(pt::count_of(svg, "X = θ cos(φ) [deg]"), 2u);
  EXPECT_NE(svg.find("V2 (3.21) = 0.185"), std::string::npos);
  const pt::PngInfo png = pt::png_info((dir / "coupled_workspace.png").string());
  EXPECT_EQ(png.width, 1200u);
  EXPECT_GT(png.bytes, 30000u);
  // --psi and --xy are honoured: the workspace at another psi has another V2.
  TempDir other;
  const RunResult r2 = run_cli({"plot", kOptimum2, "--figure", "coupled", "--psi", "10", "--xy",
                             "20,0", "--resolution", "31,75", "--out", other.path().string()});
  ASSERT_EQ(r2.exit_code, 0) << describe(r2);
  lc::CoupledOptions o;
  o.n_phi = 31;
  o.n_z = 75;
  const lc::CoupledWorkspace w2 = lc::coupled_workspace(m, 0.020, 0, 10 * kDeg, o);
  const std::size_t p2 = r2.out.find("V2 = ");
  ASSERT_NE(p2, std::string::npos);
  EXPECT_NEAR(std::stod(r2.out.substr(p2 + 5)), w2.volume * mm_deg2, 1e-5 * w2.volume * mm_deg2);
}

}  // namespace
