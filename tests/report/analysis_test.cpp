// Tests of report/analysis.hpp: the main job called as a library function, without the
// command-line tool. Oracles: pmloci::geometry (IK, Jacobians) for the numbers, the directory
// on disk for the outputs, the events received for progress and cancellation.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "geometry/jacobians.hpp"
#include "geometry/mechanism_io.hpp"
#include "geometry/orientation.hpp"
#include "report/analysis.hpp"
#include "tests/cli/cli_test_support.hpp"

namespace {

namespace fs = std::filesystem;
namespace g = pmloci::geometry;
namespace rp = pmloci::report;
using pmloci::cli::test::read_text;
using pmloci::cli::test::TempDir;
using pmloci::cli::test::write_text;

const std::string kPrototype = PMLOCI_DATA_DIR "/mechanisms/prototype_table_3_1.json";

rp::AnalysisOptions prototype_options(const fs::path& out) {
  rp::AnalysisOptions o;
  o.mechanism_path = kPrototype;
  o.mechanism = g::load_mechanism(kPrototype);
  o.units = o.mechanism.file_units;
  o.characteristic_length = o.mechanism.characteristic_length;
  o.out_dir = out.string();
  o.figures = false;
  return o;
}

std::set<std::string> names(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

// Oracle: geometry::solve_ik and geometry::jacobians at the first pose (0, 0, 200 mm,
// 15, 0, 0 deg), det J converted to (deg/mm)^3.
TEST(Analysis, PosesAgainstTheGeometryLibrary) {
  TempDir tmp;
  const rp::AnalysisOptions o = prototype_options(tmp / "out");
  const rp::AnalysisResult r = rp::analyze(o);
  ASSERT_EQ(r.poses.size(), 24u);
  EXPECT_EQ(r.det_J_unit, "(deg/mm)^3");
  const double deg = M_PI / 180.0;
  const g::Pose pose{Eigen::Vector3d(0, 0, 0.2), g::rotation_from_euler({15 * deg, 0, 0})};
  const g::InverseKinematics ik = g::solve_ik(o.mechanism, pose);
  ASSERT_EQ(r.poses[0].ik.reachable, ik.reachable);
  ASSERT_TRUE(ik.reachable);
  const double s = 1e-3 / deg;
  const double det_J = g::jacobians(o.mechanism, ik).det_J * s * s * s;
  EXPECT_NEAR(r.poses[0].det_J, det_J, 1e-12 * std::abs(det_J));
  EXPECT_DOUBLE_EQ(r.poses[0].values[3], 15.0);
  // The file on disk is the result's JSON.
  EXPECT_EQ(names(tmp / "out"), (std::set<std::string>{"analysis.json"}));
  const nlohmann::json j = nlohmann::json::parse(read_text(tmp / "out" / "analysis.json"));
  EXPECT_EQ(j["command"], "analyze");
  EXPECT_EQ(j["poses"].size(), 24u);
  EXPECT_EQ(j["poses"][0]["det_J"].get<double>(), r.poses[0].det_J);
  EXPECT_EQ(names(tmp.path()), (std::set<std::string>{"out"}));
  // Every printed number of the text carries its unit.
  const std::string table = rp::pose_table_text(o, r);
  EXPECT_NE(table.find("det_J[(deg/mm)^3]"), std::string::npos) << table;
  EXPECT_NE(table.find("dexterity[1]"), std::string::npos) << table;
  const std::string w = rp::workspace_text(o, r);
  EXPECT_NE(w.find("mm^3 (+- "), std::string::npos) << w;
  EXPECT_NE(w.find(" mm^3), z from "), std::string::npos) << w;
}

// Every step that starts also ends, in order; the staging directory is announced and retired.
TEST(Analysis, ReportsProgressAndTheStagingDirectory) {
  TempDir tmp;
  rp::AnalysisOptions o = prototype_options(tmp / "out");
  std::vector<rp::ProgressEvent> events;
  std::vector<std::string> staging;
  o.progress = [&](const rp::ProgressEvent& e) { events.push_back(e); };
  o.staging = [&](const std::string& p) { staging.push_back(p); };
  rp::analyze(o);
  ASSERT_FALSE(events.empty());
  ASSERT_EQ(events.size() % 2, 0u);
  for (std::size_t k = 0; k < events.size(); k += 2) {
    EXPECT_FALSE(events[k].finished);
    EXPECT_TRUE(events[k + 1].finished);
    EXPECT_EQ(events[k].step, events[k + 1].step);
    EXPECT_EQ(events[k].index, static_cast<int>(k / 2 + 1));
    EXPECT_LE(events[k].index, events[k].count);
    EXPECT_GE(events[k + 1].seconds, 0.0);
  }
  ASSERT_EQ(staging.size(), 2u);
  EXPECT_EQ(fs::path(staging[0]).parent_path(), tmp.path());
  EXPECT_EQ(staging[1], "");
}

// Cancelled at the second step: DIR keeps its previous content, no staging directory is left.
TEST(Analysis, CancellationLeavesThePreviousContent) {
  TempDir tmp;
  fs::create_directory(tmp / "out");
  write_text(tmp / "out" / "analysis.json", "{\"command\": \"analyze\", \"previous\": true}");
  rp::AnalysisOptions o = prototype_options(tmp / "out");
  std::atomic<bool> cancel{false};
  o.cancel = &cancel;
  o.progress = [&](const rp::ProgressEvent& e) {
    if (e.index == 2 && e.finished) cancel = true;
  };
  EXPECT_THROW(rp::analyze(o), rp::Cancelled);
  EXPECT_EQ(read_text(tmp / "out" / "analysis.json"),
            "{\"command\": \"analyze\", \"previous\": true}");
  EXPECT_EQ(names(tmp.path()), (std::set<std::string>{"out"}));
}

TEST(Analysis, RefusesToReplaceAForeignDirectory) {
  TempDir tmp;
  fs::create_directory(tmp / "out");
  write_text(tmp / "out" / "notes.txt", "mine");
  EXPECT_THROW(rp::analyze(prototype_options(tmp / "out")), std::invalid_argument);
  EXPECT_EQ(names(tmp / "out"), (std::set<std::string>{"notes.txt"}));
  rp::AnalysisOptions o = prototype_options(tmp / "new");
  o.characteristic_length = 0.0;
  EXPECT_THROW(rp::analyze(o), std::invalid_argument);
  EXPECT_FALSE(fs::exists(tmp / "new"));
}

}  // namespace
