// Tests of `pmloci workspace` and `pmloci sweep`: run the executable, check exit codes, messages
// and outputs; the library (pmloci::loci) is the oracle for the numbers.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/mechanism_io.hpp"
#include "geometry/orientation.hpp"
#include "loci/constrained_workspace.hpp"
#include "loci/coupled_workspace.hpp"
#include "loci/design_sweep.hpp"
#include "loci/shell_workspace.hpp"
#include "tests/cli/cli_test_support.hpp"

namespace {

using namespace pmloci::cli::test;  // TempDir, RunResult, run_cli, read_text, ...

namespace fs = std::filesystem;
namespace g = pmloci::geometry;
namespace l = pmloci::loci;
using nlohmann::json;

const std::string kOptimum1 = PMLOCI_DATA_DIR "/mechanisms/optimum_1_constant_orientation_table_3_2.json";
const std::string kOptimum2 = PMLOCI_DATA_DIR "/mechanisms/optimum_2_coupled_table_3_2.json";
constexpr double kDeg = M_PI / 180.0;

TEST(WorkspaceCli, V1MatchesTheLibraryAndWritesBoundaryPoints) {
  TempDir dir;
  const std::string out = (dir.path() / "ws").string();
  const RunResult r = run_cli({"workspace", kOptimum1, "--resolution", "31,21", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(read_text(fs::path(out) / "workspace.json"));
  const g::Mechanism m = g::load_mechanism(kOptimum1);
  l::RaySearchOptions o;
  o.n_polar = 31;
  o.n_azimuth = 21;
  const double phi = l::phi_average(m.family->b, m.family->r, m.family->alpha1);
  const l::ConstantOrientationWorkspace w = l::constant_orientation_workspace(
      m, g::rotation_from_euler({phi, 0, 0}), l::ConstraintSet::constant_orientation(), o);
  EXPECT_DOUBLE_EQ(j["volume_m3"].get<double>(), w.volume);
  EXPECT_NEAR(j["volume"].get<double>(), w.volume * 1e9, 1e-6 * w.volume * 1e9);  // mm^3
  EXPECT_EQ(j["volume_unit"], "mm^3");
  EXPECT_NEAR(j["orientation"]["phi"].get<double>(), phi / kDeg, 1e-9);
  EXPECT_EQ(j["active_constraints"]["cone"].get<int>(), w.active_counts[1]);
  const std::string csv = read_text(fs::path(out) / "workspace_boundary.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 31 * 21);
  EXPECT_NE(csv.find("cone"), std::string::npos);
  EXPECT_NE(r.out.find("V1 = "), std::string::npos);
}

TEST(WorkspaceCli, ConstraintPresetsCombineWithNamesAndEquationNumbers) {
  TempDir dir;
  const std::string out = (dir.path() / "ws").string();
  const RunResult r = run_cli({"workspace", kOptimum1, "--constraints", "mechanical,3.11,det_j_sign",
                               "--resolution", "11,9", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(read_text(fs::path(out) / "workspace.json"));
  const std::vector<std::string> on = j["constraints"].get<std::vector<std::string>>();
  const std::vector<std::string> expected = {"leg_length", "cone", "interference", "z_floor",
                                             "singular_cylinder", "det_j_sign"};
  EXPECT_EQ(on, expected);
  EXPECT_GT(j["volume_m3"].get<double>(), 0.0);
}

TEST(WorkspaceCli, CoupledV2MatchesTheLibrary) {
  TempDir dir;
  const std::string out = (dir.path() / "cw").string();
  const RunResult r = run_cli({"workspace", kOptimum2, "--coupled", "--xy", "0,0", "--psi", "1.6",
                               "--resolution", "13,30", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(read_text(fs::path(out) / "coupled.json"));
  l::CoupledOptions o;
  o.n_phi = 13;
  o.n_z = 30;
  const l::CoupledWorkspace w = l::coupled_workspace(g::load_mechanism(kOptimum2), 0, 0, 1.6 * kDeg, o);
  EXPECT_DOUBLE_EQ(j["volume_m_rad2"].get<double>(), w.volume);
  EXPECT_EQ(j["planes"].get<std::size_t>(), w.sections.size());
  const std::string csv = read_text(fs::path(out) / "coupled_surface.csv");
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), 1 + 13 * w.sections.size());
}

TEST(WorkspaceCli, BadInputExitsTwoNamingTheOption) {
  TempDir dir;
  const std::string out = (dir.path() / "ws").string();
  struct Case {
    std::vector<std::string> args;
    std::string option;
  };
  const std::vector<Case> cases = {
      {{"workspace", kOptimum1, "--constraints", "cones", "--out", out}, "--constraints"},
      {{"workspace", kOptimum1, "--resolution", "2,21", "--out", out}, "--resolution"},
      {{"workspace", kOptimum1, "--resolution", "31", "--out", out}, "--resolution"},
      {{"workspace", kOptimum1, "--orientation", "1,2", "--out", out}, "--orientation"},
      {{"workspace", kOptimum1, "--mode", "some", "--out", out}, "--mode"},
      {{"workspace", kOptimum1, "--psi", "3", "--out", out}, "--coupled"},
      {{"workspace", kOptimum1, "--coupled", "--xy", "a,b", "--out", out}, "--xy"},
      {{"sweep", kOptimum1, "--alpha1", "0:10", "--r", "400", "--out", out + ".csv"}, "--alpha1"},
      {{"sweep", kOptimum1, "--alpha1", "45", "--r", "400:500:0", "--out", out + ".csv"}, "--r"},
      {{"sweep", kOptimum1, "--alpha1", "45", "--r", "400", "--out", out + ".txt"}, "--out"},
      {{"sweep", kOptimum1, "--alpha1", "45", "--r", "400", "--volume", "v3", "--out", out + ".csv"}, "--volume"},
      {{"sweep", kOptimum1, "--alpha1", "45", "--r", "400", "--range", "0:9", "--out", out + ".csv"}, "--range"},
  };
  for (const Case& c : cases) {
    const RunResult r = run_cli(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.option << ": " << r.err;
    EXPECT_NE(r.err.find(c.option), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(out + ".csv"));
}

// pmloci workspace --shells: exact z-sections and the volume of the leg-length shells. Oracle:
// loci::shell_section (double) for the arcs and areas (mm, mm^2), loci::shell_volume converged to
// 1e-13 m^3 for the volume.
TEST(WorkspaceCli, ShellsWritesExactSectionsAndTheVolume) {
  TempDir dir;
  const std::string out = (dir.path() / "sh").string();
  const std::string mech = PMLOCI_DATA_DIR "/mechanisms/figure_b207_r300.json";
  const RunResult r = run_cli({"workspace", mech, "--shells", "--orientation", "10,30,30", "--z",
                               "225,300,2000", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(read_text(fs::path(out) / "shell_sections.json"));
  const std::vector<l::LegShell> shells =
      l::leg_shells(g::load_mechanism(mech), g::rotation_from_euler({10 * kDeg, 30 * kDeg, 30 * kDeg}));
  ASSERT_EQ(j["sections"].size(), 3u);
  EXPECT_EQ(j["area_unit"], "mm^2");
  for (std::size_t k = 0; k < 3; ++k) {
    const json& s = j["sections"][k];
    const double z = s["z"].get<double>() * 1e-3;
    const l::ShellSection d = l::shell_section(shells, z);
    EXPECT_NEAR(s["area"].get<double>(), d.area * 1e6, 1e-12 * 1e6 * std::max(d.area, 1e-3)) << z;
    EXPECT_LE(s["area_enclosure"][0].get<double>(), s["area"].get<double>() + s["area_bound"].get<double>());
    ASSERT_EQ(s["arcs"].size(), d.arcs.size()) << z;
    for (const json& a : s["arcs"]) {
      int matches = 0;
      for (const l::SectionArc& b : d.arcs) {
        const double from = a["from"].get<double>() * kDeg, to = a["to"].get<double>() * kDeg;
        matches += b.leg + 1 == a["leg"].get<int>() && b.outer == (a["sphere"] == "outer") &&
                   std::abs(b.from - from) < 1e-9 && std::abs(b.to - to) < 1e-9 &&
                   std::abs(b.radius * 1e3 - a["radius"].get<double>()) < 1e-9;
      }
      EXPECT_EQ(matches, 1) << a.dump();
      // The start lies on the arc's circle (mm).
      const double dx = a["start"][0].get<double>() - a["centre"][0].get<double>();
      const double dy = a["start"][1].get<double>() - a["centre"][1].get<double>();
      EXPECT_NEAR(std::hypot(dx, dy), a["radius"].get<double>(), 1e-9);
    }
  }
  EXPECT_EQ(j["sections"][0]["topology"]["loops"].get<int>(), 1);
  EXPECT_TRUE(j["sections"][2]["empty"].get<bool>());  // z = 2 m: above every shell
  const l::ShellVolume reference = l::shell_volume(shells, 1e-13, 0.0);
  const json& v = j["volume"];
  EXPECT_EQ(v["unit"], "mm^3");
  EXPECT_NEAR(v["value_m3"].get<double>(), reference.volume,
              v["error_bound"].get<double>() * 1e-9 + reference.error_estimate);
  EXPECT_GT(v["error_bound"].get<double>(), 0.0);
  EXPECT_LT(v["error_bound"].get<double>() * 1e-9, 1e-9);
  EXPECT_EQ(v["z_floor"].get<double>(), 0.0);
  EXPECT_NEAR(v["z_max"].get<double>(), reference.z_max * 1e3, 1e-9);
  EXPECT_NE(r.out.find("exact sections"), std::string::npos);
  // Default heights: five inside the z range.
  const std::string out2 = (dir.path() / "sh2").string();
  const RunResult r2 = run_cli({"workspace", mech, "--shells", "--out", out2});
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  EXPECT_EQ(json::parse(read_text(fs::path(out2) / "shell_sections.json"))["sections"].size(), 5u);
}

TEST(WorkspaceCli, ShellsBadZExitsTwoAndWritesNothing) {
  TempDir dir;
  const std::string out = (dir.path() / "sh").string();
  const std::string mech = PMLOCI_DATA_DIR "/mechanisms/figure_b207_r300.json";
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--shells", "--z", "a,b"}, {"--shells", "--z", ""},
        {"--shells", "--z", "100,,200"}, {"--shells", "--z", "nan"}, {"--z", "200"},
        {"--shells", "--coupled"}, {"--shells", "--resolution", "31,21"}}) {
    std::vector<std::string> all = {"workspace", mech};
    all.insert(all.end(), args.begin(), args.end());
    all.insert(all.end(), {"--out", out});
    const RunResult r = run_cli(all);
    EXPECT_EQ(r.exit_code, 2) << args.back() << ": " << r.err;
    EXPECT_NE(r.err.find("--"), std::string::npos) << r.err;
    if (args.size() >= 2 && args[args.size() - 2] == "--z") {
      EXPECT_NE(r.err.find("--z"), std::string::npos) << r.err;
    }
    EXPECT_FALSE(fs::exists(fs::path(out) / "shell_sections.json"));
  }
}

TEST(SweepCli, CsvAndJsonMatchTheLibraryAndRangesMerge) {
  TempDir dir;
  const std::string csv = (dir.path() / "s.csv").string(), js = (dir.path() / "s.json").string();
  const std::vector<std::string> common = {"sweep", kOptimum1, "--alpha1", "40:50:2", "--alpha2", "0",
                                           "--r", "480:520:2", "--resolution", "31,21"};
  std::vector<std::string> a = common;
  a.insert(a.end(), {"--out", csv, "--threads", "2"});
  const RunResult r1 = run_cli(a);
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  std::vector<std::string> b = common;
  b.insert(b.end(), {"--out", js, "--range", "1:3", "--threads", "1"});
  const RunResult r2 = run_cli(b);
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  l::SweepSpec s;
  s.base = g::load_mechanism(kOptimum1);
  s.alpha1 = {40 * kDeg, 50 * kDeg};
  s.alpha2 = {0.0};
  s.r = {0.480, 0.520};
  s.ray.n_polar = 31;
  s.ray.n_azimuth = 21;
  const l::SweepResult ref = l::evaluate_sweep(s, 0, 4);
  std::istringstream lines(read_text(csv));
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line.rfind("index,alpha1[deg],alpha2[deg],r[mm],phi_av[deg],v1[mm^3]", 0), 0u) << line;
  for (std::size_t k = 0; k < 4; ++k) {
    ASSERT_TRUE(std::getline(lines, line));
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    EXPECT_EQ(std::stod(f[5]), ref.entries[k].volume * 1e9) << line;
  }
  const json j = json::parse(read_text(js));
  ASSERT_EQ(j["entries"].size(), 2u);
  EXPECT_EQ(j["entries"][0]["index"].get<int>(), 1);
  EXPECT_DOUBLE_EQ(j["entries"][1]["volume"].get<double>(), ref.entries[2].volume * 1e9);
  EXPECT_NE(r1.out.find("largest v1"), std::string::npos);
}

TEST(SweepCli, SigintCancelsAndWritesNothing) {
  // A sweep far longer than the test; SIGINT after 1 s stops it: exit 1, no output file, no
  // temporary file left behind.
  TempDir dir;
  const std::string out = (dir.path() / "long.csv").string();
  std::string cmd = quote(PMLOCI_CLI_PATH) + " sweep " + quote(kOptimum1) +
                    " --alpha1 10:80:40 --r 300:700:40 --threads 1 --out " + quote(out) +
                    " >/dev/null 2>" + quote((dir.path() / "err.txt").string()) + " & pid=$!; sleep 1; kill -INT $pid; wait $pid";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  EXPECT_NE(read_text(dir.path() / "err.txt").find("cancelled"), std::string::npos);
  EXPECT_FALSE(fs::exists(out));
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir.path())) files += e.path().filename() != "err.txt";
  EXPECT_EQ(files, 0);
}

}  // namespace

// The V1(alpha1, r) figure of a sweep (Figs. 3.3, 3.7): the data file holds exactly the volumes
// of the CSV (oracle: the sweep's own output), the SVG and PNG exist, and misuse exits 2.
TEST(SweepCli, FigureHoldsTheSweptVolumes) {
  TempDir dir;
  const std::string csv = (dir.path() / "s.csv").string();
  const fs::path fig = dir.path() / "fig";
  const RunResult r = run_cli({"sweep", kOptimum1, "--alpha1", "30:50:3", "--r", "460:520:3",
                               "--resolution", "19,13", "--out", csv, "--figure", fig.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_TRUE(fs::exists(fig / "sweep_v1.svg"));
  ASSERT_TRUE(fs::exists(fig / "sweep_v1.png"));
  EXPECT_GT(fs::file_size(fig / "sweep_v1.png"), 10000u);
  const std::string svg = read_text(fig / "sweep_v1.svg");
  EXPECT_NE(svg.find("alpha"), std::string::npos);
  std::vector<double> volumes;
  {
    std::istringstream lines(read_text(csv));
    std::string line;
    std::getline(lines, line);
    while (std::getline(lines, line)) {
      std::vector<std::string> f;
      std::stringstream ss(line);
      for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
      volumes.push_back(std::stod(f[5]));
    }
  }
  ASSERT_EQ(volumes.size(), 9u);
  std::vector<double> plotted;
  {
    std::istringstream lines(read_text(fig / "sweep_v1.dat"));
    std::string line;
    while (std::getline(lines, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream ss(line);
      double a = 0, rr = 0, v = 0;
      if (ss >> a >> rr >> v) plotted.push_back(v);
    }
  }
  ASSERT_GE(plotted.size(), 9u);
  for (double v : volumes) {
    bool found = false;
    for (double p : plotted) found = found || std::abs(p - v) <= 1e-5 * std::abs(v);  // 6 digits in the data file
    EXPECT_TRUE(found) << "volume " << v << " not in the figure data";
  }
  const RunResult bad = run_cli({"sweep", kOptimum1, "--alpha1", "30:50:3", "--r", "460:520:3",
                                 "--alpha2", "0:10:2", "--out", csv, "--figure", fig.string()});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--figure"), std::string::npos) << bad.err;
}
