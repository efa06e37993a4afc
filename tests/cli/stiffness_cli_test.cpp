// Tests of `pmloci stiffness`: every test runs the executable, checks the exit code and the
// message or output; the numbers are checked against pmloci::stiffness (the oracle).

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/mechanism_io.hpp"
#include "geometry/orientation.hpp"
#include "geometry/pose.hpp"
#include "stiffness/chain_io.hpp"
#include "stiffness/five_bar_stiffness.hpp"
#include "tests/cli/cli_test_support.hpp"

namespace {

using namespace pmloci::cli::test;  // TempDir, RunResult, run_cli, read_text, ...

namespace fs = std::filesystem;
namespace g = pmloci::geometry;
namespace s = pmloci::stiffness;
using nlohmann::json;

const std::string kPrototype = PMLOCI_DATA_DIR "/mechanisms/prototype_table_3_1.json";
const std::string kModel = PMLOCI_DATA_DIR "/stiffness/five_bar_prototype.json";
constexpr double kDeg = M_PI / 180.0;

s::Matrix6 library_stiffness(const g::Pose& pose) {
  const g::Mechanism m = g::load_mechanism(kPrototype);
  s::Matrix6 K;
  EXPECT_TRUE(s::five_bar_stiffness(m, s::load_five_bar_model(kModel), pose, K));
  return K;
}

s::Matrix6 read_matrix(const json& j) {
  s::Matrix6 M;
  for (int i = 0; i < 6; ++i)
    for (int k = 0; k < 6; ++k) M(i, k) = j.at(static_cast<std::size_t>(i)).at(static_cast<std::size_t>(k)).get<double>();
  return M;
}

TEST(CliStiffness, PoseInMillimetresAgreesWithLibrary) {
  const RunResult r = run_cli({"stiffness", kPrototype, "--pose", "20,-30,300,10,5,-5", "--units", "mm,deg"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const json j = json::parse(r.out);
  EXPECT_TRUE(j.at("reachable").get<bool>());
  const s::Matrix6 K = library_stiffness(
      g::Pose::from_euler({0.02, -0.03, 0.3}, {10 * kDeg, 5 * kDeg, -5 * kDeg}));
  const s::Matrix6 out = read_matrix(j.at("stiffness").at("K"));
  // [N/mm, N/rad; N, N mm/rad]
  EXPECT_NEAR(out(0, 0), K(0, 0) * 1e-3, 1e-9 * std::abs(K(0, 0)));
  EXPECT_NEAR(out(0, 4), K(0, 4), 1e-9 * std::abs(K(0, 4)) + 1e-9);
  EXPECT_NEAR(out(5, 5), K(5, 5) * 1e3, 1e-9 * std::abs(K(5, 5)) * 1e3);
  const s::Matrix6 C = read_matrix(j.at("stiffness").at("compliance"));
  EXPECT_NEAR(C(2, 2), K.inverse()(2, 2) * 1e3, 1e-8 * K.inverse()(2, 2) * 1e3);
  EXPECT_EQ(j.at("stiffness").at("eigenvalues_homogeneous").size(), 6u);
  EXPECT_NEAR(j.at("stiffness").at("lambda_min").get<double>(),
              1e-3 * s::summarize(K, g::load_mechanism(kPrototype).characteristic_length, Eigen::Vector3d::UnitZ()).lambda_min,
              1e-9 * j.at("stiffness").at("lambda_min").get<double>());
}

TEST(CliStiffness, MetresAndRadiansGiveTheSameMatrixInSi) {
  const RunResult a = run_cli({"stiffness", kPrototype, "--pose", "20,-30,300,10,5,-5", "--units", "mm,deg"});
  const RunResult b = run_cli({"stiffness", kPrototype, "--pose",
                               "0.02,-0.03,0.3," + std::to_string(10 * kDeg) + "," + std::to_string(5 * kDeg) + "," + std::to_string(-5 * kDeg),
                               "--units", "m,rad"});
  ASSERT_EQ(a.exit_code, 0) << describe(a);
  ASSERT_EQ(b.exit_code, 0) << describe(b);
  const s::Matrix6 Ka = read_matrix(json::parse(a.out).at("stiffness").at("K"));
  const s::Matrix6 Kb = read_matrix(json::parse(b.out).at("stiffness").at("K"));
  EXPECT_NEAR(Ka(1, 1) * 1e3, Kb(1, 1), 1e-5 * Kb(1, 1));
  EXPECT_NEAR(Ka(4, 4) * 1e-3, Kb(4, 4), 1e-5 * Kb(4, 4));
}

TEST(CliStiffness, UnreachablePoseIsAResult) {
  const RunResult r = run_cli({"stiffness", kPrototype, "--pose", "0,0,2000,0,0,0"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const json j = json::parse(r.out);
  EXPECT_FALSE(j.at("reachable").get<bool>());
  EXPECT_TRUE(j.at("stiffness").is_null());
}

TEST(CliStiffness, BadInputExitsWithTwoNamingTheOption) {
  struct Case {
    std::vector<std::string> args;
    std::string option;
  };
  const std::vector<Case> cases = {
      {{"stiffness", kPrototype, "--pose", "1,2,3"}, "--pose"},
      {{"stiffness", kPrototype}, "--pose"},
      {{"stiffness", kPrototype, "--pose", "0,0,300,0,0,0", "--direction", "0,0,0"}, "--direction"},
      {{"stiffness", kPrototype, "--pose", "0,0,300,0,0,0", "--model", kPrototype}, "--model"},
      {{"stiffness", kPrototype, "--grid", "--n", "1"}, "--n"},
      {{"stiffness", kPrototype, "--grid", "--half-width", "-5"}, "--half-width"},
      {{"stiffness", kPrototype, "--grid", "--figure", "colour"}, "--figure"},
      {{"stiffness", "--legs", kPrototype}, "--legs"},
      {{"stiffness", kPrototype, "--pose", "0,0,300,0,0,0", "--units", "inch,deg"}, "--units"},
  };
  for (const Case& c : cases) {
    const RunResult r = run_cli(c.args);
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_NE(r.err.find(c.option), std::string::npos) << describe(r);
  }
}

TEST(CliStiffness, GridWritesCsvJsonAndFigureMatchingTheLibrary) {
  TempDir dir;
  const std::string out = (dir / "map").string();
  const RunResult r = run_cli({"stiffness", kPrototype, "--grid", "--z", "300", "--orientation", "10,0,0",
                               "--half-width", "200", "--n", "9", "--threads", "2", "--out", out,
                               "--figure", "lambda_min", "--units", "mm,deg"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_TRUE(fs::exists(fs::path(out) / "stiffness_lambda_min.png"));
  const json j = json::parse(read_text(fs::path(out) / "stiffness.json"));
  const g::Mechanism m = g::load_mechanism(kPrototype);
  const s::StiffnessMap map = s::stiffness_map(m, s::load_five_bar_model(kModel),
                                               g::rotation_from_euler({10 * kDeg, 0, 0}), 0.3,
                                               {0, 0}, 0.2, 9, m.characteristic_length,
                                               Eigen::Vector3d::UnitZ(), 1);
  EXPECT_EQ(j.at("reachable_nodes").get<int>(), map.reachable);
  std::istringstream csv(read_text(fs::path(out) / "stiffness.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "x[mm],y[mm],lambda_min[N/mm],translational_compliance[mm/N],"
                  "rotational_compliance[rad/(N mm)],directional_compliance[mm/N]");
  int rows = 0, checked = 0;
  while (std::getline(csv, line)) {
    const int i = rows / 9, k = rows % 9;
    ++rows;
    const std::string third = line.substr(0, line.find(',', line.find(',') + 1) + 1);
    const std::string rest = line.substr(third.size());
    const std::string value = rest.substr(0, rest.find(','));
    const double expected = map.lambda_min(i, k);
    if (std::isnan(expected)) {
      EXPECT_EQ(value, "");
    } else {
      EXPECT_NEAR(std::stod(value), 1e-3 * expected, 1e-12 * expected);
      ++checked;
    }
  }
  EXPECT_EQ(rows, 81);
  EXPECT_EQ(checked, map.reachable);
}

TEST(CliStiffness, LegsFileAgreesWithLibrary) {
  const std::string file = PMLOCI_DATA_DIR "/stiffness/orthoglide_3prpar_q0.json";
  const RunResult r = run_cli({"stiffness", "--legs", file});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const json j = json::parse(r.out);
  const s::Matrix6 K = s::manipulator_stiffness(s::load_stiffness_model(file).legs);
  const s::Matrix6 out = read_matrix(j.at("stiffness").at("K"));
  EXPECT_NEAR(out(0, 0), 1e-3 * K(0, 0), 1e-9 * 1e-3 * K(0, 0));
  EXPECT_NEAR(out(3, 3), 1e3 * K(3, 3), 1e-9 * 1e3 * K(3, 3));
  EXPECT_EQ(j.at("legs").size(), 3u);
  EXPECT_EQ(j.at("legs").at(0).at("passive_joints").get<int>(), 3);
}

}  // namespace
