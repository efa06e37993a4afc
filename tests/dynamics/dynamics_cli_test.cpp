// pmloci dynamics / identify / simulate: exit codes, messages, outputs read back and checked
// against the library (the oracle for the numbers).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "dynamics/inertial_model_io.hpp"
#include "dynamics/inverse_dynamics.hpp"
#include "dynamics/trajectory.hpp"
#include "geometry/mechanism_io.hpp"
#include "tests/cli/cli_test_support.hpp"

namespace pmloci::cli::test {
namespace {

const std::string kMech = std::string(PMLOCI_DATA_DIR) + "/mechanisms/prototype_dynamics.json";

const char* kFourier = R"({"q0": [0, 0, 0.35, 0.3, 0, 0], "base_frequency": 3.141592653589793,
  "a": [[0.06, 0.3], [0.02, 0.1], [0.04, 0.2], [-0.03, -0.1], [0.05, 0.25], [0.02, 0.1]],
  "b": [[-0.03, 0.1], [0.04, 0.2], [0.05, -0.2], [0.02, 0.1], [-0.04, 0.1], [0.03, -0.15]]})";

TEST(DynamicsCli, TorquesMatchTheLibrary) {
  const TempDir dir;
  write_text(dir / "traj.json", kFourier);
  const RunResult r = run_cli({"dynamics", kMech, "--fourier", (dir / "traj.json").string(),
                               "--samples", "20", "--out", (dir / "out").string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  // Oracle: the library's inverse dynamics at the trajectory's states.
  const geometry::Mechanism m = geometry::load_mechanism(kMech);
  const dynamics::InertialModel model = *dynamics::load_inertial_model(kMech, m);
  const dynamics::FourierTrajectory tr = dynamics::load_fourier_trajectory((dir / "traj.json").string());
  std::istringstream csv(read_text(dir / "out" / "torques.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_TRUE(contains(line, "tau_theta_12[N m]")) << line;
  int rows = 0;
  while (std::getline(csv, line)) {
    std::vector<double> v;
    std::stringstream ss(line);
    std::string f;
    while (std::getline(ss, f, ',')) v.push_back(std::stod(f));
    ASSERT_EQ(v.size(), 13u);
    const dynamics::Vector6 tau = dynamics::inverse_dynamics(m, model, tr.state(v[0])).tau;
    for (int a = 0; a < 6; ++a) EXPECT_NEAR(v[static_cast<std::size_t>(1 + a)], tau[a], 1e-12 * (1 + tau.norm()));
    ++rows;
  }
  EXPECT_EQ(rows, 20);
  const auto j = nlohmann::json::parse(read_text(dir / "out" / "dynamics.json"));
  EXPECT_EQ(j["units"]["torque"], "N m");
  EXPECT_GT(j["base"]["rank"].get<int>(), 10);
  EXPECT_GT(read_text(dir / "out" / "torques.svg").size(), 1000u);
}

TEST(DynamicsCli, BadInputIsAUsageError) {
  const TempDir dir;
  write_text(dir / "bad.json", R"({"q0": [0, 0, 0.35], "base_frequency": 1, "a": [], "b": []})");
  RunResult r = run_cli({"dynamics", kMech, "--fourier", (dir / "bad.json").string(), "--out", (dir / "o").string()});
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "/q0")) << r.err;
  EXPECT_FALSE(fs::exists(dir / "o"));
  r = run_cli({"dynamics", std::string(PMLOCI_DATA_DIR) + "/mechanisms/prototype_table_3_1.json",
               "--fourier", (dir / "bad.json").string(), "--out", (dir / "o").string()});
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "no \"dynamics\" block")) << r.err;
  r = run_cli({"simulate", kMech, "--fourier", (dir / "bad.json").string(), "--mode", "fast", "--out", (dir / "o").string()});
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "--mode")) << r.err;
}

TEST(DynamicsCli, IdentifyAndSimulateWriteTheirReports) {
  const TempDir dir;
  write_text(dir / "traj.json", kFourier);
  RunResult r = run_cli({"identify", kMech, "--fourier", (dir / "traj.json").string(), "--noise", "0",
                         "--samples", "100", "--out", (dir / "id").string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const auto id = nlohmann::json::parse(read_text(dir / "id" / "identify.json"));
  // Noise-free: the estimates equal the file's base parameters (oracle: base_vector of the file).
  EXPECT_LT(id["least_squares"]["relative_error"].get<double>(), 1e-8);
  r = run_cli({"simulate", kMech, "--fourier", (dir / "traj.json").string(), "--duration", "2",
               "--mode", "adaptive", "--no-figures", "--out", (dir / "sim").string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const auto sim = nlohmann::json::parse(read_text(dir / "sim" / "simulate.json"));
  EXPECT_TRUE(sim["adaptive"]["rms_error_last_period"].is_number());
}

TEST(DynamicsCli, OptimisedExcitingTrajectoryStaysFeasible) {
  // Oracle: every sample of the optimised trajectory passes the same feasibility (the
  // mechanical constraints of section 3.3 are checked by the command; here the library's
  // reachability), and the condition number does not increase.
  const TempDir dir;
  write_text(dir / "start.json", R"({"q0": [0, 0, 0.40, 0.1, 0, 0], "base_frequency": 3.141592653589793,
    "a": [[0.02, 0.01], [0.01, 0.02], [0.02, 0.01], [-0.05, 0.04], [0.05, 0.04], [0.04, -0.05]],
    "b": [[-0.01, 0.02], [0.02, 0.01], [0.01, -0.02], [0.04, 0.05], [-0.05, 0.04], [0.05, 0.04]]})");
  const RunResult r = run_cli({"identify", kMech, "--fourier", (dir / "start.json").string(), "--optimise", "20",
                               "--min-dexterity", "0", "--samples", "100", "--out", (dir / "id").string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const auto j = nlohmann::json::parse(read_text(dir / "id" / "identify.json"));
  EXPECT_LE(j["excitation"]["optimised_condition"].get<double>(), j["excitation"]["initial_condition"].get<double>());
  nlohmann::json tr = j["excitation"]["trajectory"];
  write_text(dir / "opt.json", tr.dump());
  const dynamics::FourierTrajectory opt = dynamics::load_fourier_trajectory((dir / "opt.json").string());
  const geometry::Mechanism m = geometry::load_mechanism(kMech);
  for (int k = 0; k < 60; ++k) {
    EXPECT_TRUE(dynamics::compute_motion(m, opt.state(opt.period() * k / 60)).reachable);
  }
}

}  // namespace
}  // namespace pmloci::cli::test
