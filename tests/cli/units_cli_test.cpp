// Every subcommand on one mechanism written in mm/deg and the same mechanism written in m/rad:
// the defaults (stated with their units, cli/defaults.hpp) and the given options (converted
// here) must give the same results once the outputs are converted to one unit system. Oracle:
// the mm/deg run of the bundled file; the m/rad copy is written by this test.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>
#include <string>

#include "cli_test_support.hpp"

namespace {

using namespace pmloci::cli::test;
using Json = nlohmann::json;
constexpr double kDeg = M_PI / 180.0;
const std::string kOptimum1 = PMLOCI_DATA_DIR "/mechanisms/optimum_1_constant_orientation_table_3_2.json";

/// The first optimum converted to m and rad (every length / 1000, every angle * pi / 180).
std::string write_si_copy(const TempDir& dir) {
  Json j = Json::parse(read_text(kOptimum1));
  j["units"] = {{"length", "m"}, {"angle", "rad"}};
  j["link_diameter"] = j["link_diameter"].get<double>() / 1000;
  Json& e = j["equilateral"];
  for (const char* k : {"r", "b"}) e[k] = e[k].get<double>() / 1000;
  for (const char* k : {"alpha1", "alpha2"}) e[k] = e[k].get<double>() * kDeg;
  for (const char* k : {"l1", "l2", "l5"}) e["leg"][k] = e["leg"][k].get<double>() / 1000;
  e["leg"]["cone_half_angle"] = e["leg"]["cone_half_angle"].get<double>() * kDeg;
  for (Json& x : e["leg"]["stroke_margins"]) x = x.get<double>() / 1000;
  const fs::path path = dir / "optimum_1_si.json";
  write_text(path, j.dump(2));
  return path.string();
}

/// Runs the command (args after the mechanism) on both files; `mm` and `si` are the extra
/// options of each run (the same values in mm/deg and m/rad); returns both results.
struct Pair {
  RunResult mm, si;
};

class UnitsCli : public ::testing::Test {
 protected:
  TempDir dir_;
  std::string si_ = write_si_copy(dir_);

  Pair run(const std::string& command, std::vector<std::string> mm, std::vector<std::string> si,
           const std::string& out_name = "") {
    std::vector<std::string> a = {command, kOptimum1}, b = {command, si_};
    a.insert(a.end(), mm.begin(), mm.end());
    b.insert(b.end(), si.begin(), si.end());
    if (!out_name.empty()) {
      a.insert(a.end(), {"--out", (dir_ / ("mm_" + out_name)).string()});
      b.insert(b.end(), {"--out", (dir_ / ("si_" + out_name)).string()});
    }
    Pair p{run_cli(a), run_cli(b)};
    EXPECT_EQ(p.mm.exit_code, 0) << describe(p.mm);
    EXPECT_EQ(p.si.exit_code, 0) << describe(p.si);
    return p;
  }
  Json json(const std::string& prefix, const std::string& name) {
    return Json::parse(read_text(dir_ / (prefix + name)));
  }
};

/// Full-precision text of a number (std::to_string keeps 6 decimals).
std::string num(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

/// |a - b| <= tol * max(1, |a|).
void expect_close(double a, double b, double tol, const std::string& what) {
  EXPECT_NEAR(a, b, tol * std::max(1.0, std::abs(a))) << what;
}

TEST_F(UnitsCli, DexterityDefaultsAreTheSameRun) {
  // Defaults: z = 200 mm, (15, 0, 0) deg, half width 300 mm (Fig. 3.9).
  run("dexterity", {"--n", "21"}, {"--n", "21"}, "dex");
  const Json a = json("mm_dex", "/dexterity.json"), b = json("si_dex", "/dexterity.json");
  EXPECT_GT(a["reachable_nodes"].get<int>(), 0);
  EXPECT_EQ(a["reachable_nodes"], b["reachable_nodes"]);
  expect_close(a["mean"], b["mean"], 1e-9, "mean dexterity");
  expect_close(a["z"].get<double>() / 1000, b["z"], 1e-12, "z");
  expect_close(a["orientation"]["phi"].get<double>() * kDeg, b["orientation"]["phi"], 1e-12, "phi");
}

TEST_F(UnitsCli, StiffnessGridDefaultsAreTheSameRun) {
  // Defaults: z = 300 mm, (0, 0, 0), centre (0, 0), half width 300 mm.
  run("stiffness", {"--grid", "--n", "11"}, {"--grid", "--n", "11"}, "stiff");
  const Json a = json("mm_stiff", "/stiffness.json"), b = json("si_stiff", "/stiffness.json");
  EXPECT_GT(a["reachable_nodes"].get<int>(), 0);
  EXPECT_EQ(a["reachable_nodes"], b["reachable_nodes"]);
  // lambda_min in N/mm and N/m.
  expect_close(a["median_lambda_min"].get<double>() * 1000, b["median_lambda_min"], 1e-6, "lambda_min");
}

TEST_F(UnitsCli, StiffnessAtAPose) {
  const Pair p = run("stiffness", {"--pose", "0,0,300,10,5,5"},
                     {"--pose", "0,0,0.3," + num(10 * kDeg) + "," + num(5 * kDeg) + "," +
                                    num(5 * kDeg)});
  const Json a = Json::parse(p.mm.out), b = Json::parse(p.si.out);
  expect_close(a["stiffness"]["lambda_min"].get<double>() * 1000, b["stiffness"]["lambda_min"], 1e-5, "lambda_min");
}

TEST_F(UnitsCli, ExportDefaultOrientationIsTenThirtyThirtyDegrees) {
  // Default (10, 30, 30) deg; in a m/rad file it must not be read as radians, and
  // --euler modified must convert it (the same rotation), not reinterpret it.
  const Pair p = run("export", {"--what", "workspace", "--format", "off", "--tolerance", "5"},
                     {"--what", "workspace", "--format", "off", "--tolerance", "0.005"}, "w.off");
  const std::string a = read_text(dir_ / "mm_w.off"), b = read_text(dir_ / "si_w.off");
  // The default is stated in its own unit, degrees, in both files.
  EXPECT_TRUE(contains(a, "(10,30,30 deg)")) << a.substr(0, 600);
  EXPECT_TRUE(contains(b, "(10,30,30 deg)")) << b.substr(0, 600);
  const RunResult m = run_cli({"export", kOptimum1, "--what", "workspace", "--format", "off", "--tolerance", "5",
                               "--euler", "modified", "--out", (dir_ / "mod.off").string()});
  ASSERT_EQ(m.exit_code, 0) << describe(m);
  // The same rotation in modified angles is not (10, 30, 30).
  EXPECT_FALSE(contains(read_text(dir_ / "mod.off"), "(10, 30, 30) deg"));
  // The same mesh: vertex and face counts of the OFF header lines agree.
  auto counts = [](const std::string& off) {
    std::istringstream in(off);
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#' || line == "OFF") continue;
      return line;
    }
    return std::string();
  };
  EXPECT_EQ(counts(a), counts(b));
  EXPECT_EQ(counts(a), counts(read_text(dir_ / "mod.off")));
}

TEST_F(UnitsCli, SectionsDefaultOrientation) {
  run("sections", {"--case", "1", "--nx", "20", "--ny", "20", "--nz", "5"},
      {"--case", "1", "--nx", "20", "--ny", "20", "--nz", "5"}, "s.json");
  const Json a = json("mm_s", ".json"), b = json("si_s", ".json");
  expect_close(a["orientation"]["phi"].get<double>() * kDeg, b["orientation"]["phi"], 1e-12, "phi");
  EXPECT_EQ(a["points"].size(), b["points"].size());
}

TEST_F(UnitsCli, WorkspaceV1AndV2) {
  run("workspace", {}, {}, "w1");
  const Json a = json("mm_w1", "/workspace.json"), b = json("si_w1", "/workspace.json");
  expect_close(a["volume_m3"], b["volume_m3"], 1e-6, "V1");
  EXPECT_EQ(a["emptiness"], b["emptiness"]);
  run("workspace", {"--coupled", "--resolution", "31,60"}, {"--coupled", "--resolution", "31,60"}, "w2");
  const Json c = json("mm_w2", "/coupled.json"), d = json("si_w2", "/coupled.json");
  expect_close(c["volume_m_rad2"], d["volume_m_rad2"], 1e-6, "V2");
}

TEST_F(UnitsCli, SweepIkJacobianClassify) {
  const Pair s = run("sweep", {"--alpha1", "40:50:2", "--r", "480:520:2", "--out", (dir_ / "a.json").string()},
                     {"--alpha1", num(40 * kDeg) + ":" + num(50 * kDeg) + ":2", "--r",
                      "0.48:0.52:2", "--out", (dir_ / "b.json").string()});
  const Json a = json("a", ".json"), b = json("b", ".json");
  ASSERT_EQ(a["entries"].size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    expect_close(a["entries"][k]["volume"].get<double>() * 1e-9, b["entries"][k]["volume"], 1e-5, "V1 sweep");
  }
  const std::string pose_mm = "20,-10,300,10,20,5";
  const std::string pose_si = "0.02,-0.01,0.3," + num(10 * kDeg) + "," + num(20 * kDeg) +
                              "," + num(5 * kDeg);
  for (const char* cmd : {"ik", "jacobian", "classify"}) {
    const Pair p = run(cmd, {"--pose", pose_mm, "--format", "json"}, {"--pose", pose_si, "--format", "json"});
    const Json x = Json::parse(p.mm.out), y = Json::parse(p.si.out);
    if (std::string(cmd) == "classify") {
      EXPECT_EQ(x["singular"], y["singular"]);
      EXPECT_EQ(x["rank"], y["rank"]);
    } else if (std::string(cmd) == "jacobian") {
      expect_close(x["poses"][0]["dexterity"], y["poses"][0]["dexterity"], 1e-9, "dexterity");
      // det J in (deg/mm)^3 and (rad/m)^3 (three translational columns, rows in the angle unit).
      expect_close(x["poses"][0]["det_J"].get<double>() * 1e9 * std::pow(kDeg, 3), y["poses"][0]["det_J"],
                   1e-6 * std::abs(y["poses"][0]["det_J"].get<double>()), "det J");
    } else {
      const Json& a = x["poses"][0]["legs"][0];
      const Json& b = y["poses"][0]["legs"][0];
      expect_close(a["theta2"].get<double>() * kDeg, b["theta2"], 1e-9, "theta_12");
      expect_close(a["M"].get<double>() / 1000, b["M"], 1e-12, "M_1");
    }
  }
}

}  // namespace
