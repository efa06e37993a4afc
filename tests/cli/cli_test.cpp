// Tests of the pmloci command-line tool: every test runs the executable, checks the exit code
// and the message or output; the numbers are checked against the library (the oracle).

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/inverse_kinematics.hpp"
#include "geometry/jacobians.hpp"
#include "geometry/mechanism.hpp"
#include "geometry/mechanism_io.hpp"
#include "loci/shell_workspace.hpp"
#include "geometry/pose.hpp"
#include "tests/cli/cli_test_support.hpp"

namespace {

using namespace pmloci::cli::test;  // TempDir, RunResult, run_cli, read_text, ...

namespace fs = std::filesystem;
namespace g = pmloci::geometry;
using nlohmann::json;

const std::string kPrototype = PMLOCI_DATA_DIR "/mechanisms/prototype_table_3_1.json";
constexpr double kDeg = M_PI / 180.0;

/// Names of the entries of `dir`.
std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  return names;
}

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

std::string join(const std::vector<double>& values, const std::string& separator = ",") {
  std::string s;
  for (std::size_t k = 0; k < values.size(); ++k) s += (k ? separator : "") + number(values[k]);
  return s;
}

/// Library IK at a pose given in mm and deg (standard Euler angles (1.1)).
g::InverseKinematics library_ik(const g::Mechanism& m, double x, double y, double z, double phi,
                                double theta, double psi) {
  const g::Pose pose = g::Pose::from_euler(Eigen::Vector3d(x, y, z) * 1e-3,
                                           g::EulerAngles{phi * kDeg, theta * kDeg, psi * kDeg});
  return g::solve_ik(m, pose);
}

// --- help -------------------------------------------------------------------------------------

TEST(CliHelp, AppListsSubcommands) {
  const RunResult r = run_cli({"--help"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  for (const char* sub : {"ik", "jacobian", "fk", "analyze"}) {
    EXPECT_TRUE(contains(r.out, sub)) << sub << "\n" << describe(r);
  }
}

TEST(CliHelp, EverySubcommandDescribesItsOptions) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"ik", {"--pose", "--poses", "--units", "--euler", "--actuation", "--format", "--output"}},
      {"jacobian",
       {"--pose", "--poses", "--characteristic-length", "--units", "--format", "--output"}},
      {"fk",
       {"--method", "--joints", "--initial", "--leg-angles", "--max-iterations", "--tolerance",
        "--units"}},
      {"analyze", {"--out", "--orientation", "--units", "--euler", "--actuation"}}};
  for (const auto& [sub, options] : cases) {
    const RunResult r = run_cli({sub, "--help"});
    ASSERT_EQ(r.exit_code, 0) << sub << "\n" << describe(r);
    for (const std::string& option : options) {
      EXPECT_TRUE(contains(r.out, option)) << sub << " " << option << "\n" << describe(r);
    }
    // Descriptions state the units.
    EXPECT_TRUE(contains(r.out, "unit")) << sub << "\n" << describe(r);
    EXPECT_TRUE(r.err.empty()) << describe(r);
  }
}

TEST(CliHelp, VersionIsPrinted) {
  const RunResult r = run_cli({"--version"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "0.1.0")) << describe(r);
}

// --- ik ---------------------------------------------------------------------------------------

TEST(CliIk, ReachablePoseAgreesWithLibrary) {
  const RunResult r = run_cli({"ik", kPrototype, "--pose", "0,0,300,15,0,0", "--units", "mm,deg"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const json j = json::parse(r.out);
  EXPECT_EQ(j["units"]["length"], "mm");
  EXPECT_EQ(j["units"]["angle"], "deg");
  EXPECT_TRUE(contains(j["euler"].get<std::string>(), "standard (1.1)"));
  EXPECT_EQ(j["actuated_joints"],
            json({"theta_12", "theta_22", "theta_32", "theta_13", "theta_23", "theta_33"}));
  ASSERT_EQ(j["poses"].size(), 1u);
  const json& p = j["poses"][0];
  EXPECT_TRUE(p["reachable"].get<bool>());
  EXPECT_TRUE(p["failed_leg"].is_null());
  EXPECT_EQ(p["reason"], "ok");
  ASSERT_EQ(p["actuated"].size(), 6u);

  const g::Mechanism m = g::load_mechanism(kPrototype);
  const g::InverseKinematics ik = library_ik(m, 0, 0, 300, 15, 0, 0);
  ASSERT_TRUE(ik.reachable);
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(p["actuated"][static_cast<std::size_t>(k)].get<double>(), ik.actuated[k] / kDeg,
                1e-9)
        << "actuated " << k;
  }
  ASSERT_EQ(p["legs"].size(), ik.legs.size());
  for (std::size_t i = 0; i < ik.legs.size(); ++i) {
    const json& leg = p["legs"][i];
    EXPECT_EQ(leg["leg"], i + 1);
    EXPECT_EQ(leg["status"], "ok");
    EXPECT_NEAR(leg["theta1"].get<double>(), ik.legs[i].theta1 / kDeg, 1e-9);
    EXPECT_NEAR(leg["theta2"].get<double>(), ik.legs[i].theta2 / kDeg, 1e-9);
    EXPECT_NEAR(leg["theta3"].get<double>(), ik.legs[i].theta3 / kDeg, 1e-9);
    EXPECT_NEAR(leg["delta_theta3"].get<double>(), ik.legs[i].delta_theta3 / kDeg, 1e-9);
    EXPECT_NEAR(leg["M"].get<double>(), ik.legs[i].M * 1e3, 1e-9);
    EXPECT_NEAR(leg["rho"].get<double>(), ik.legs[i].rho * 1e3, 1e-9);
  }
}

TEST(CliIk, MetresAndRadiansAgreeWithLibrary) {
  const RunResult r =
      run_cli({"ik", kPrototype, "--pose", "0.05,0,0.3,0.2,0.1,-0.1", "--units", "m,rad"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const json j = json::parse(r.out);
  EXPECT_EQ(j["units"]["length"], "m");
  const g::Mechanism m = g::load_mechanism(kPrototype);
  const g::InverseKinematics ik = g::solve_ik(
      m, g::Pose::from_euler(Eigen::Vector3d(0.05, 0, 0.3), g::EulerAngles{0.2, 0.1, -0.1}));
  ASSERT_TRUE(ik.reachable);
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(j["poses"][0]["actuated"][static_cast<std::size_t>(k)].get<double>(),
                ik.actuated[k], 1e-12);
  }
}

TEST(CliIk, UnreachablePoseIsAResult) {
  const RunResult r = run_cli({"ik", kPrototype, "--pose", "0,0,2000,0,0,0", "--units", "mm,deg"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const json j = json::parse(r.out);
  const json& p = j["poses"][0];
  EXPECT_FALSE(p["reachable"].get<bool>());
  EXPECT_EQ(p["reason"], "too_long");
  const g::InverseKinematics ik = library_ik(g::load_mechanism(kPrototype), 0, 0, 2000, 0, 0, 0);
  ASSERT_FALSE(ik.reachable);
  EXPECT_EQ(p["failed_leg"].get<int>(), ik.failed_leg + 1);  // legs are numbered from 1
  EXPECT_TRUE(p["actuated"].is_null());
  EXPECT_EQ(p["legs"][0]["status"], "too_long");
}

TEST(CliIk, NegativeCoordinatesAreAccepted) {
  const RunResult r =
      run_cli({"ik", kPrototype, "--pose", "-50,-50,300,-10,0,0", "--units", "mm,deg"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const json j = json::parse(r.out);
  EXPECT_DOUBLE_EQ(j["poses"][0]["pose"]["x"].get<double>(), -50.0);
  EXPECT_DOUBLE_EQ(j["poses"][0]["pose"]["phi"].get<double>(), -10.0);
}

TEST(CliIk, PosesCsvGivesOneResultPerPose) {
  TempDir dir;
  write_text(dir / "poses.csv",
             "# prototype poses, mm and deg\n"
             "x,y,z,phi,theta,psi\n"
             "0,0,300,15,0,0\n"
             "\n"
             "# an unreachable one\n"
             "0,0,2000,0,0,0\n");
  const RunResult r =
      run_cli({"ik", kPrototype, "--poses", (dir / "poses.csv").string(), "--units", "mm,deg"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const json j = json::parse(r.out);
  ASSERT_EQ(j["poses"].size(), 2u);
  EXPECT_TRUE(j["poses"][0]["reachable"].get<bool>());
  EXPECT_FALSE(j["poses"][1]["reachable"].get<bool>());
}

TEST(CliIk, PosesCsvColumnsInAnyOrderWithUnits) {
  TempDir dir;
  write_text(dir / "poses.csv", "z[mm], y[mm], x[mm], psi, theta, phi\n300,0,0,0,0,15\n");
  const RunResult r =
      run_cli({"ik", kPrototype, "--poses", (dir / "poses.csv").string(), "--units", "mm,deg"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const json p = json::parse(r.out)["poses"][0]["pose"];
  EXPECT_DOUBLE_EQ(p["z"].get<double>(), 300.0);
  EXPECT_DOUBLE_EQ(p["phi"].get<double>(), 15.0);
}

TEST(CliIk, CsvFormatHasUnitsInHeader) {
  const RunResult r = run_cli(
      {"ik", kPrototype, "--pose", "0,0,300,15,0,0", "--units", "mm,deg", "--format", "csv"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  std::istringstream lines(r.out);
  std::string header, row, extra;
  ASSERT_TRUE(std::getline(lines, header));
  ASSERT_TRUE(std::getline(lines, row));
  EXPECT_FALSE(std::getline(lines, extra)) << describe(r);
  EXPECT_EQ(header.rfind("x[mm],y[mm],z[mm],phi[deg],theta[deg],psi[deg],reachable", 0), 0u)
      << header;
  EXPECT_TRUE(contains(header, "theta_12[deg]")) << header;
  EXPECT_TRUE(contains(header, "leg1.M[mm]")) << header;
  EXPECT_EQ(row.rfind("0,0,300,15,0,0,true,,ok,", 0), 0u) << row;
}

TEST(CliIk, ActuationCase2NamesTheJoints) {
  const RunResult r = run_cli(
      {"ik", kPrototype, "--pose", "0,0,300,15,0,0", "--units", "mm,deg", "--actuation", "case2"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const json j = json::parse(r.out);
  EXPECT_EQ(j["actuated_joints"],
            json({"theta_11", "theta_21", "theta_31", "dtheta_13", "dtheta_23", "dtheta_33"}));
  g::Mechanism m = g::load_mechanism(kPrototype);
  g::set_actuation(m, {g::Joint::theta1, g::Joint::delta_theta3});
  const g::InverseKinematics ik = library_ik(m, 0, 0, 300, 15, 0, 0);
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(j["poses"][0]["actuated"][static_cast<std::size_t>(k)].get<double>(),
                ik.actuated[k] / kDeg, 1e-9);
  }
}

// --- jacobian ---------------------------------------------------------------------------------

TEST(CliJacobian, AgreesWithLibraryInSiUnits) {
  const double phi = 15 * kDeg;
  const RunResult r = run_cli(
      {"jacobian", kPrototype, "--pose", "0,0,0.3," + number(phi) + ",0,0", "--units", "m,rad"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const json j = json::parse(r.out);
  const json& p = j["poses"][0];
  ASSERT_TRUE(p["reachable"].get<bool>());
  ASSERT_EQ(p["J"].size(), 6u);
  for (const json& row : p["J"]) EXPECT_EQ(row.size(), 6u);
  EXPECT_EQ(p["rows"], j["actuated_joints"]);

  const g::Mechanism m = g::load_mechanism(kPrototype);
  const g::InverseKinematics ik =
      g::solve_ik(m, g::Pose::from_euler(Eigen::Vector3d(0, 0, 0.3), g::EulerAngles{phi, 0, 0}));
  const g::Jacobians jac = g::jacobians(m, ik);
  EXPECT_NEAR(p["det_J"].get<double>(), jac.det_J, 1e-12 * std::abs(jac.det_J));
  EXPECT_NEAR(p["det_A"].get<double>(), jac.det_A, 1e-12 * std::abs(jac.det_A));
  EXPECT_NEAR(p["det_B"].get<double>(), jac.det_B, 1e-12 * std::abs(jac.det_B));
  EXPECT_NEAR(p["dexterity"].get<double>(), g::dexterity(jac.J, m.characteristic_length), 1e-14);
  EXPECT_NEAR(j["characteristic_length"].get<double>(), m.characteristic_length, 1e-15);
  for (std::size_t r6 = 0; r6 < 6; ++r6) {
    for (std::size_t c = 0; c < 6; ++c) {
      const auto er = static_cast<Eigen::Index>(r6), ec = static_cast<Eigen::Index>(c);
      EXPECT_NEAR(p["J"][r6][c].get<double>(), jac.J(er, ec),
                  1e-12 * (1 + std::abs(jac.J(er, ec))));
      EXPECT_NEAR(p["A"][r6][c].get<double>(), jac.A(er, ec),
                  1e-12 * (1 + std::abs(jac.A(er, ec))));
    }
    EXPECT_NEAR(p["B"][r6].get<double>(), jac.B[static_cast<Eigen::Index>(r6)], 1e-15);
  }
  ASSERT_EQ(p["lines"].size(), 6u);
  EXPECT_EQ(p["lines"][0]["joint"], "theta_12");
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(p["lines"][0]["direction"][k].get<double>(),
                jac.lines[0].direction[static_cast<Eigen::Index>(k)], 1e-15);
    EXPECT_NEAR(p["lines"][0]["moment"][k].get<double>(),
                jac.lines[0].moment[static_cast<Eigen::Index>(k)], 1e-15);
  }
  // Case 1 (theta2, theta3): theta1 is passive in every leg, so J_1p (eq. (4.22)) is reported.
  ASSERT_EQ(p["passive"].size(), 1u);
  EXPECT_EQ(p["passive"][0]["name"], "J_1p");
  EXPECT_EQ(p["passive"][0]["rows"], json({"theta_11", "theta_21", "theta_31"}));
  const g::JacobianMatrix j1p = g::passive_jacobian(m, ik, g::Joint::theta1);
  EXPECT_NEAR(p["passive"][0]["matrix"][0][0].get<double>(), j1p(0, 0),
              1e-12 * (1 + std::abs(j1p(0, 0))));
}

TEST(CliJacobian, MillimetresAndDegreesScaleTheDeterminants) {
  const RunResult r =
      run_cli({"jacobian", kPrototype, "--pose", "0,0,300,15,0,0", "--units", "mm,deg"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const json j = json::parse(r.out);
  const json& p = j["poses"][0];
  const g::Mechanism m = g::load_mechanism(kPrototype);
  const g::Jacobians jac = g::jacobians(m, library_ik(m, 0, 0, 300, 15, 0, 0));
  // theta_dot [deg] = J [mm, deg]: columns vx..vz scale by (1e-3 m/mm) / (pi/180 rad/deg).
  const double s = 1e-3 / kDeg;
  EXPECT_NEAR(p["det_J"].get<double>(), jac.det_J * s * s * s,
              1e-12 * std::abs(jac.det_J * s * s * s));
  EXPECT_NEAR(p["J"][0][0].get<double>(), jac.J(0, 0) * s, 1e-12);
  EXPECT_NEAR(p["J"][0][3].get<double>(), jac.J(0, 3), 1e-12);
  // Case 1: unit directions, moments and B in mm, det A in mm^3.
  EXPECT_NEAR(p["det_A"].get<double>(), jac.det_A * 1e9, 1e-12 * std::abs(jac.det_A * 1e9));
  EXPECT_EQ(j["matrix_units"]["det_A"], "mm^3");
  EXPECT_EQ(j["matrix_units"]["det_J"], "(deg/mm)^3");
  EXPECT_NEAR(p["dexterity"].get<double>(), g::dexterity(jac.J, m.characteristic_length), 1e-14);
}

TEST(CliJacobian, Case2ReportsJ2p) {
  const RunResult r = run_cli({"jacobian", kPrototype, "--pose", "0,0,300,15,0,0", "--units",
                               "mm,deg", "--actuation", "theta1,delta_theta3"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const json p = json::parse(r.out)["poses"][0];
  ASSERT_EQ(p["passive"].size(), 1u);
  EXPECT_EQ(p["passive"][0]["name"], "J_2p");
  EXPECT_EQ(p["passive"][0]["joint"], "theta3");
  EXPECT_EQ(p["rows"][3], "dtheta_13");
}

TEST(CliJacobian, CsvHeaderNamesUnits) {
  const RunResult r = run_cli(
      {"jacobian", kPrototype, "--pose", "0,0,300,15,0,0", "--units", "mm,deg", "--format", "csv"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  std::istringstream lines(r.out);
  std::string header, row;
  ASSERT_TRUE(std::getline(lines, header));
  ASSERT_TRUE(std::getline(lines, row));
  for (const char* column :
       {"x[mm]", "psi[deg]", "det_A[mm^3]", "det_J[(deg/mm)^3]", "dexterity[1]",
        "J.theta_12.vx[deg/mm]", "J.theta_33.wz[deg/deg]", "A.theta_12.mx[mm]", "B.theta_12[mm]"}) {
    EXPECT_TRUE(contains(header, column)) << column << "\n" << header;
  }
  const auto count = [](const std::string& s) { return std::count(s.begin(), s.end(), ','); };
  EXPECT_EQ(count(header), count(row));
}

TEST(CliJacobian, UnreachablePoseIsAResult) {
  const RunResult r =
      run_cli({"jacobian", kPrototype, "--pose", "0,0,2000,0,0,0", "--units", "mm,deg"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const json p = json::parse(r.out)["poses"][0];
  EXPECT_FALSE(p["reachable"].get<bool>());
  EXPECT_EQ(p["reason"], "too_long");
  EXPECT_FALSE(p.contains("J"));
}

TEST(CliJacobian, CharacteristicLengthOverride) {
  const RunResult r = run_cli({"jacobian", kPrototype, "--pose", "0,0,300,15,0,0", "--units",
                               "mm,deg", "--characteristic-length", "100"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const json j = json::parse(r.out);
  const g::Mechanism m = g::load_mechanism(kPrototype);
  const g::Jacobians jac = g::jacobians(m, library_ik(m, 0, 0, 300, 15, 0, 0));
  EXPECT_DOUBLE_EQ(j["characteristic_length"].get<double>(), 100.0);
  EXPECT_NEAR(j["poses"][0]["dexterity"].get<double>(), g::dexterity(jac.J, 0.1), 1e-14);
}

// --- fk ---------------------------------------------------------------------------------------

/// IK of the prototype at a pose [mm, deg] through the tool itself.
json ik_pose(const std::string& pose) {
  const RunResult r = run_cli({"ik", kPrototype, "--pose", pose, "--units", "mm,deg"});
  EXPECT_EQ(r.exit_code, 0) << describe(r);
  return json::parse(r.out)["poses"][0];
}

void expect_pose(const json& pose, const std::vector<double>& expected, double tolerance) {
  const char* names[6] = {"x", "y", "z", "phi", "theta", "psi"};
  for (std::size_t k = 0; k < 6; ++k) {
    EXPECT_NEAR(pose[names[k]].get<double>(), expected[k], tolerance) << names[k];
  }
}

TEST(CliFk, NewtonRecoversThePoseFromAPerturbedStart) {
  const std::vector<double> target = {20, -10, 320, 12, 4, -6};
  const json ik = ik_pose(join(target));
  ASSERT_TRUE(ik["reachable"].get<bool>());
  std::vector<double> joints;
  for (const json& v : ik["actuated"]) joints.push_back(v.get<double>());
  const RunResult r = run_cli({"fk", kPrototype, "--method", "newton", "--joints", join(joints),
                               "--initial", "25,-5,310,10,5,-5", "--units", "mm,deg"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const json j = json::parse(r.out);
  EXPECT_EQ(j["status"], "converged");
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_GT(j["iterations"].get<int>(), 0);
  EXPECT_EQ(j["residual_unit"], "deg");
  EXPECT_LT(j["residual"].get<double>(), 1e-9);
  expect_pose(j["pose"], target, 1e-6);
}

TEST(CliFk, EncodersRecoverThePose) {
  const std::vector<double> target = {-30, 40, 280, -8, 6, 3};
  const json ik = ik_pose(join(target));
  ASSERT_TRUE(ik["reachable"].get<bool>());
  std::string legs;
  for (const json& leg : ik["legs"]) {
    if (!legs.empty()) legs += ";";
    legs += join(
        {leg["theta1"].get<double>(), leg["theta2"].get<double>(), leg["theta3"].get<double>()});
  }
  const RunResult r = run_cli(
      {"fk", kPrototype, "--method", "encoders", "--leg-angles", legs, "--units", "mm,deg"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const json j = json::parse(r.out);
  EXPECT_EQ(j["status"], "converged");
  EXPECT_EQ(j["residual_unit"], "mm");
  expect_pose(j["pose"], target, 1e-6);
}

TEST(CliFk, NonConvergenceIsExitCode1WithTheStatus) {
  const json ik = ik_pose("20,-10,320,12,4,-6");
  std::vector<double> joints;
  for (const json& v : ik["actuated"]) joints.push_back(v.get<double>());
  const RunResult r =
      run_cli({"fk", kPrototype, "--method", "newton", "--joints", join(joints), "--initial",
               "25,-5,310,10,5,-5", "--units", "mm,deg", "--max-iterations", "1"});
  ASSERT_EQ(r.exit_code, 1) << describe(r);
  EXPECT_TRUE(contains(r.err, "did not converge")) << describe(r);
  EXPECT_TRUE(contains(r.err, "max_iterations")) << describe(r);
  const json j = json::parse(r.out);
  EXPECT_EQ(j["status"], "max_iterations");
  EXPECT_FALSE(j["converged"].get<bool>());
}

TEST(CliFk, CsvFormat) {
  const json ik = ik_pose("0,0,300,15,0,0");
  std::vector<double> joints;
  for (const json& v : ik["actuated"]) joints.push_back(v.get<double>());
  const RunResult r =
      run_cli({"fk", kPrototype, "--method", "newton", "--joints", join(joints), "--initial",
               "0,0,310,10,0,0", "--units", "mm,deg", "--format", "csv"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_EQ(r.out.rfind("method,status,x[mm],y[mm],z[mm],phi[deg],theta[deg],psi[deg],"
                        "iterations,residual[deg]\nnewton,converged,",
                        0),
            0u)
      << describe(r);
}

TEST(CliFk, MethodOptionsAreChecked) {
  RunResult r = run_cli({"fk", kPrototype, "--method", "newton", "--initial", "0,0,300,0,0,0"});
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "--joints")) << describe(r);
  EXPECT_TRUE(contains(r.err, "theta_12")) << describe(r);

  r = run_cli(
      {"fk", kPrototype, "--method", "newton", "--joints", "1,2,3", "--initial", "0,0,300,0,0,0"});
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "--joints: expected 6 comma-separated numbers")) << describe(r);

  r = run_cli({"fk", kPrototype, "--method", "encoders", "--leg-angles", "1,2,3;4,5,6"});
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "--leg-angles")) << describe(r);

  r = run_cli({"fk", kPrototype, "--method", "encoders", "--leg-angles", "1,2,3;4,5,6;7,x,9"});
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "--leg-angles (leg 3)")) << describe(r);
  EXPECT_TRUE(contains(r.err, "\"x\"")) << describe(r);

  r = run_cli({"fk", kPrototype, "--method", "bisection"});
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "--method")) << describe(r);
}

// --- analyze ----------------------------------------------------------------------------------

TEST(CliAnalyze, WritesAnalysisJson) {
  TempDir dir;
  const fs::path out = dir / "out";
  const RunResult r = run_cli({"analyze", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const fs::path file = out / "analysis.json";
  ASSERT_TRUE(fs::exists(file)) << describe(r);
  const std::vector<std::string> names = entries(out);
  EXPECT_NE(std::find(names.begin(), names.end(), "analysis.json"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "index.html"), names.end());
  const json j = json::parse(read_text(file));
  EXPECT_EQ(j["inputs"]["pmloci_version"], "0.1.0");
  EXPECT_EQ(j["inputs"]["mechanism_path"], kPrototype);
  EXPECT_EQ(j["inputs"]["mechanism_name"], g::load_mechanism(kPrototype).name);
  EXPECT_EQ(j["units"]["length"], "mm");
  EXPECT_EQ(j["units"]["angle"], "deg");
  ASSERT_EQ(j["poses"].size(), 24u);
  int reachable = 0;
  for (const json& p : j["poses"]) {
    ASSERT_TRUE(p.contains("pose") && p.contains("det_A") && p.contains("det_J") &&
                p.contains("dexterity"));
    if (p["reachable"].get<bool>()) {
      ++reachable;
      EXPECT_TRUE(p["det_J"].is_number());
      EXPECT_GE(p["dexterity"].get<double>(), 0.0);
      EXPECT_LE(p["dexterity"].get<double>(), 1.0);
    }
  }
  EXPECT_GE(reachable, 13) << "most listed poses should lie in the prototype's workspace";
  EXPECT_EQ(j["summary"]["reachable"].get<int>(), reachable);
  // The first pose (0, 0, 200 mm, 15, 0, 0 deg) against the library.
  const json& first = j["poses"][0];
  expect_pose(first["pose"], {0, 0, 200, 15, 0, 0}, 1e-12);
  const g::Mechanism m = g::load_mechanism(kPrototype);
  const g::InverseKinematics ik = library_ik(m, 0, 0, 200, 15, 0, 0);
  ASSERT_EQ(first["reachable"].get<bool>(), ik.reachable);
  if (ik.reachable) {
    const g::Jacobians jac = g::jacobians(m, ik);
    const double s = 1e-3 / kDeg;
    EXPECT_NEAR(first["det_J"].get<double>(), jac.det_J * s * s * s,
                1e-12 * std::abs(jac.det_J * s * s * s));
  }
  EXPECT_TRUE(contains(r.out, "x[mm]")) << describe(r);
  EXPECT_TRUE(contains(r.out, "24 poses")) << describe(r);
}

TEST(CliAnalyze, OrientationOverride) {
  TempDir dir;
  const RunResult r =
      run_cli({"analyze", kPrototype, "--out", (dir / "o").string(), "--orientation", "5,0,0"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const json j = json::parse(read_text(dir / "o" / "analysis.json"));
  ASSERT_EQ(j["poses"].size(), 12u);
  for (const json& p : j["poses"]) EXPECT_DOUBLE_EQ(p["pose"]["phi"].get<double>(), 5.0);
}

TEST(CliAnalyze, MissingMechanismLeavesNothing) {
  TempDir dir;
  const fs::path out = dir / "out";
  const std::string missing = (dir / "missing.json").string();
  const RunResult r = run_cli({"analyze", missing, "--out", out.string()});
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, missing)) << describe(r);
  EXPECT_TRUE(r.out.empty()) << describe(r);
  EXPECT_TRUE(!fs::exists(out) || fs::is_empty(out));
}

// --- bad input --------------------------------------------------------------------------------

/// Runs `args` and expects exit code 2 with every one of `parts` in stderr and nothing on stdout.
void expect_usage_error(const std::vector<std::string>& args,
                        std::initializer_list<std::string> parts) {
  const RunResult r = run_cli(args);
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  for (const std::string& part : parts) {
    EXPECT_TRUE(contains(r.err, part)) << "missing \"" << part << "\"\n" << describe(r);
  }
  EXPECT_TRUE(r.out.empty()) << describe(r);
}

TEST(CliBadInput, UnknownOption) {
  expect_usage_error({"ik", kPrototype, "--pose", "0,0,300,0,0,0", "--bogus"}, {"--bogus"});
}

TEST(CliBadInput, UnknownSubcommandOrNone) {
  expect_usage_error({"frobnicate"}, {"frobnicate"});
  expect_usage_error({}, {"subcommand"});
}

TEST(CliBadInput, MissingMechanismArgument) {
  expect_usage_error({"ik", "--pose", "0,0,300,0,0,0"}, {"MECH.json", "required"});
}

TEST(CliBadInput, MissingPose) { expect_usage_error({"ik", kPrototype}, {"--pose", "--poses"}); }

TEST(CliBadInput, PoseWithFiveNumbers) {
  expect_usage_error({"ik", kPrototype, "--pose", "1,2,3,4,5", "--units", "mm,deg"},
                     {"--pose: expected 6 comma-separated numbers x,y,z,phi,theta,psi in mm,deg",
                      "got \"1,2,3,4,5\""});
}

TEST(CliBadInput, PoseWithALetter) {
  expect_usage_error({"ik", kPrototype, "--pose", "0,0,300,a,0,0"},
                     {"--pose", "field 4", "\"a\"", "not a finite number"});
  expect_usage_error({"ik", kPrototype, "--pose", "a,b,c,d,e,f"}, {"--pose", "\"a,b,c,d,e,f\""});
}

TEST(CliBadInput, PoseWithNan) {
  expect_usage_error({"ik", kPrototype, "--pose", "0,0,nan,0,0,0"},
                     {"--pose", "\"nan\"", "not a finite number"});
  expect_usage_error({"ik", kPrototype, "--pose", "0,0,inf,0,0,0"}, {"--pose", "\"inf\""});
  expect_usage_error({"ik", kPrototype, "--pose", "0,0,1e999,0,0,0"}, {"--pose", "\"1e999\""});
}

TEST(CliBadInput, BadUnits) {
  expect_usage_error({"ik", kPrototype, "--pose", "0,0,300,0,0,0", "--units", "km,deg"},
                     {"--units", "mm", "deg", "\"km,deg\""});
  expect_usage_error({"ik", kPrototype, "--pose", "0,0,300,0,0,0", "--units", "mm"},
                     {"--units", "\"mm\""});
}

TEST(CliBadInput, UnknownActuation) {
  expect_usage_error({"ik", kPrototype, "--pose", "0,0,300,0,0,0", "--actuation", "theta9"},
                     {"--actuation", "\"theta9\"", "case1", "delta_theta3"});
}

TEST(CliBadInput, BadEulerAndFormat) {
  expect_usage_error({"ik", kPrototype, "--pose", "0,0,300,0,0,0", "--euler", "zyz"},
                     {"--euler", "zyz"});
  expect_usage_error({"ik", kPrototype, "--pose", "0,0,300,0,0,0", "--format", "xml"},
                     {"--format", "xml"});
}

TEST(CliBadInput, MechanismFileMissing) {
  TempDir dir;
  const std::string missing = (dir / "nope.json").string();
  expect_usage_error({"ik", missing, "--pose", "0,0,300,0,0,0"}, {missing, "not found"});
  expect_usage_error({"jacobian", missing, "--pose", "0,0,300,0,0,0"}, {missing});
}

TEST(CliBadInput, MechanismFileNotJson) {
  TempDir dir;
  const std::string file = (dir / "broken.json").string();
  write_text(file, "this is { not JSON\n");
  expect_usage_error({"ik", file, "--pose", "0,0,300,0,0,0"}, {file});
}

TEST(CliBadInput, MechanismFileInvalid) {
  TempDir dir;
  const std::string file = (dir / "empty_object.json").string();
  write_text(file, "{}\n");
  expect_usage_error({"ik", file, "--pose", "0,0,300,0,0,0"}, {file});
}

TEST(CliBadInput, PosesCsvMissingColumn) {
  TempDir dir;
  const std::string file = (dir / "poses.csv").string();
  write_text(file, "# comment\nx,y,z,phi,theta\n0,0,300,0,0\n");
  expect_usage_error({"ik", kPrototype, "--poses", file},
                     {file + ":2", "missing column \"psi\"", "x,y,z,phi,theta,psi"});
}

TEST(CliBadInput, PosesCsvExtraColumn) {
  TempDir dir;
  const std::string file = (dir / "poses.csv").string();
  write_text(file, "x,y,z,phi,theta,psi,w\n0,0,300,0,0,0,1\n");
  expect_usage_error({"ik", kPrototype, "--poses", file}, {file + ":1", "\"w\""});
}

TEST(CliBadInput, PosesCsvBadNumber) {
  TempDir dir;
  const std::string file = (dir / "poses.csv").string();
  write_text(file, "x,y,z,phi,theta,psi\n0,0,300,15,0,0\n0,0,abc,0,0,0\n");
  expect_usage_error({"ik", kPrototype, "--poses", file, "--units", "mm,deg"},
                     {file + ":3", "column \"z\"", "\"abc\"", "mm"});
}

TEST(CliBadInput, PosesCsvWrongFieldCountAndNoHeader) {
  TempDir dir;
  const std::string file = (dir / "poses.csv").string();
  write_text(file, "x,y,z,phi,theta,psi\n0,0,300,15,0\n");
  expect_usage_error({"ik", kPrototype, "--poses", file}, {file + ":2", "got 5"});
  write_text(file, "# only a comment\n");
  expect_usage_error({"ik", kPrototype, "--poses", file}, {file, "header"});
  expect_usage_error({"ik", kPrototype, "--poses", (dir / "none.csv").string()},
                     {(dir / "none.csv").string()});
}

TEST(CliBadInput, PoseAndPosesAreExclusive) {
  TempDir dir;
  const std::string file = (dir / "poses.csv").string();
  write_text(file, "x,y,z,phi,theta,psi\n0,0,300,15,0,0\n");
  expect_usage_error({"ik", kPrototype, "--pose", "0,0,300,0,0,0", "--poses", file},
                     {"--pose", "--poses"});
}

TEST(CliBadInput, OutputIntoNonexistentDirectory) {
  TempDir dir;
  const fs::path target = dir / "no_such_dir" / "result.json";
  const RunResult r =
      run_cli({"ik", kPrototype, "--pose", "0,0,300,15,0,0", "--output", target.string()});
  EXPECT_TRUE(r.exit_code == 1 || r.exit_code == 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "--output")) << describe(r);
  EXPECT_TRUE(contains(r.err, (dir / "no_such_dir").string())) << describe(r);
  EXPECT_FALSE(fs::exists(target));
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{});
}

TEST(CliBadInput, BadCharacteristicLength) {
  expect_usage_error(
      {"jacobian", kPrototype, "--pose", "0,0,300,15,0,0", "--characteristic-length", "-3"},
      {"--characteristic-length", "> 0"});
}

// --- output files -----------------------------------------------------------------------------

TEST(CliOutput, OutputFileIsWrittenAtomically) {
  TempDir dir;
  const fs::path target = dir / "result.json";
  const RunResult r =
      run_cli({"ik", kPrototype, "--pose", "0,0,300,15,0,0", "--output", target.string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_TRUE(r.out.empty()) << describe(r);
  ASSERT_TRUE(fs::exists(target));
  EXPECT_TRUE(json::parse(read_text(target))["poses"][0]["reachable"].get<bool>());
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"result.json"});  // no *.tmp* left
}

TEST(CliOutput, ExistingFileIsReplaced) {
  TempDir dir;
  const fs::path target = dir / "result.csv";
  write_text(target, "old content\n");
  const RunResult r = run_cli({"jacobian", kPrototype, "--pose", "0,0,300,15,0,0", "--format",
                               "csv", "--output", target.string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const std::string text = read_text(target);
  EXPECT_EQ(text.rfind("x[mm],", 0), 0u) << text;
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"result.csv"});
}

TEST(CliOutput, FailedRunLeavesNoOutputFile) {
  TempDir dir;
  const fs::path target = dir / "result.json";
  const RunResult r =
      run_cli({"ik", kPrototype, "--pose", "0,0,300,x,0,0", "--output", target.string()});
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_EQ(entries(dir.path()), std::vector<std::string>{});
}

}  // namespace

namespace pmloci::cli_test_derive {
// `pmloci derive`: files written, the structure of the thesis's S_Q (46 monomials, degrees
// 4, 4, 3, total 5; case 1 a conic), and a second run that finds DIR up to date.
TEST(CliDerive, WritesTablesAndIsIdempotent) {
  TempDir dir;
  const RunResult r = run_cli({"derive", kPrototype, "--out", dir.path().string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  for (const std::string f : {"prototype_table_3_1.loci.json", "prototype_table_3_1_type2.gen.hpp",
                              "prototype_table_3_1_type2.tex", "prototype_table_3_1_type2.txt"}) {
    EXPECT_TRUE(fs::exists(dir.path() / f)) << f;
  }
  const auto j = nlohmann::json::parse(read_text(dir.path() / "prototype_table_3_1.loci.json"));
  EXPECT_EQ(j["case2"]["monomials_xyz"], 46);
  EXPECT_EQ(j["case2"]["degree"]["x"], 4);
  EXPECT_EQ(j["case2"]["degree"]["y"], 4);
  EXPECT_EQ(j["case2"]["degree"]["z"], 3);
  EXPECT_EQ(j["case2"]["degree"]["total"], 5);
  EXPECT_EQ(j["case1"]["degree"]["total"], 2);
  EXPECT_EQ(j["case1"]["degree"]["z"], 0);
  EXPECT_TRUE(j["case1"]["primitive_irreducible"].get<bool>());
  EXPECT_TRUE(contains(read_text(dir.path() / "prototype_table_3_1_type2.gen.hpp"), "DO NOT EDIT"));
  const RunResult again = run_cli({"derive", kPrototype, "--out", dir.path().string()});
  ASSERT_EQ(again.exit_code, 0) << describe(again);
  EXPECT_TRUE(contains(again.out, "up to date")) << describe(again);
}

TEST(CliDerive, BadInputExitsTwo) {
  TempDir dir;
  const RunResult missing = run_cli({"derive", "/nonexistent/m.json", "--out", dir.path().string()});
  EXPECT_EQ(missing.exit_code, 2) << describe(missing);
  EXPECT_TRUE(contains(missing.err, "no such file")) << describe(missing);
  const RunResult no_out = run_cli({"derive", kPrototype});
  EXPECT_EQ(no_out.exit_code, 2) << describe(no_out);
  EXPECT_TRUE(contains(no_out.err, "--out")) << describe(no_out);
}
}  // namespace pmloci::cli_test_derive

namespace pmloci::cli_test_classify {
// `pmloci classify`: theta = 90 deg is the thesis's sub-case 3b-1 (eq. (4.14)), decided exactly.
TEST(CliClassify, ThetaNinetyIsSubCase3b1) {
  const RunResult r = run_cli({"classify", kPrototype, "--pose", "10,0,300,15,90,0", "--exact",
                               "--format", "json"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(contains(r.out, "3b-1")) << r.out;
  EXPECT_TRUE(contains(r.out, "\"rank\": 5") || contains(r.out, "\"rank\":5")) << r.out;
  const RunResult regular = run_cli({"classify", kPrototype, "--pose", "10,0,300,15,10,5"});
  ASSERT_EQ(regular.exit_code, 0) << describe(regular);
  EXPECT_TRUE(contains(regular.out, "rank: 6")) << regular.out;
}

TEST(CliClassify, BadPoseExitsTwo) {
  const RunResult r = run_cli({"classify", kPrototype, "--pose", "1,2,3"});
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "--pose")) << describe(r);
}
}  // namespace pmloci::cli_test_classify

namespace pmloci::cli_test_workspace {
// Oracle: the library (loci::shell_volume) for the volume reported by the main job, in mm^3.
TEST(CliAnalyze, ReportsTheLegLengthWorkspaceVolume) {
  TempDir dir;
  const RunResult r = run_cli({"analyze", "--out", dir.path().string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const auto j = nlohmann::json::parse(read_text(dir.path() / "analysis.json"));
  const auto& w = j["leg_length_workspace"];
  EXPECT_EQ(w["volume_unit"], "mm^3");
  ASSERT_EQ(w["orientations"].size(), 2u);
  const g::Mechanism m = g::load_mechanism(kPrototype);
  const auto shells = loci::leg_shells(m, g::rotation_from_euler({15 * M_PI / 180, 0, 0}));
  const double expected = loci::shell_volume(shells, 1e-9, 0.0).volume * 1e9;
  EXPECT_NEAR(w["orientations"][0]["volume"].get<double>(), expected, 1e-9 * expected);
  EXPECT_TRUE(contains(r.out, "leg-length workspace")) << r.out;
}
}  // namespace pmloci::cli_test_workspace

namespace pmloci::cli_test_plot {
TEST(CliPlot, WritesTheFigureAndItsSources) {
  TempDir dir;
  const RunResult r = run_cli({"plot", PMLOCI_DATA_DIR "/mechanisms/figure_b207_r300.json", "--out",
                               dir.path().string(), "--z", "250,350"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  for (const std::string ext : {".svg", ".png", ".gp", ".dat"}) {
    EXPECT_TRUE(fs::exists(dir.path() / ("workspace_sections" + ext))) << ext;
  }
  const RunResult bad = run_cli({"plot", kPrototype, "--out", dir.path().string(), "--z", "abc"});
  EXPECT_EQ(bad.exit_code, 2) << describe(bad);
  EXPECT_TRUE(contains(bad.err, "--z")) << describe(bad);
}
}  // namespace pmloci::cli_test_plot

namespace pmloci::cli_test_dexterity {
TEST(CliDexterity, WritesMapSummaryAndFigure) {
  TempDir dir;
  const RunResult r = run_cli({"dexterity", PMLOCI_DATA_DIR "/mechanisms/optimum_1_constant_orientation_table_3_2.json",
                               "--out", dir.path().string(), "--n", "21"});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  for (const std::string f : {"dexterity.csv", "dexterity.json", "dexterity.png", "dexterity.svg"}) {
    EXPECT_TRUE(fs::exists(dir.path() / f)) << f;
  }
  const auto j = nlohmann::json::parse(read_text(dir.path() / "dexterity.json"));
  EXPECT_GT(j["reachable_nodes"].get<int>(), 0);
  EXPECT_TRUE(contains(read_text(dir.path() / "dexterity.csv"), "x[mm],y[mm],dexterity"));
  const RunResult bad = run_cli({"dexterity", kPrototype, "--out", dir.path().string(), "--n", "1"});
  EXPECT_EQ(bad.exit_code, 2) << describe(bad);
  EXPECT_TRUE(contains(bad.err, "--n")) << describe(bad);
}
}  // namespace pmloci::cli_test_dexterity
