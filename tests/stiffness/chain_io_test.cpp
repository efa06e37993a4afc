// Tests of the stiffness model files (data/stiffness/README.md).

#include "stiffness/chain_io.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "stiffness/orthoglide.hpp"

namespace {

using namespace pmloci::stiffness;

const std::string kDir = PMLOCI_DATA_DIR "/stiffness/";

TEST(ChainIo, OrthoglideFilesEqualTheBuilders) {
  // Oracle: the generic element files at Q0 against the C++ builders of orthoglide.hpp with the
  // parameters of orthoglide_surrogate.json (the same numbers, written independently).
  const OrthoglideParameters p = load_orthoglide_parameters(kDir + "orthoglide_surrogate.json");
  const StiffnessModelFile puu = load_stiffness_model(kDir + "orthoglide_3puu_q0.json");
  const StiffnessModelFile prpar = load_stiffness_model(kDir + "orthoglide_3prpar_q0.json");
  ASSERT_EQ(puu.legs.size(), 3u);
  const Matrix6 a = manipulator_stiffness(puu.legs);
  const Matrix6 b = manipulator_stiffness(orthoglide_puu(p, Eigen::Vector3d::Zero()));
  EXPECT_LT((a - b).norm(), 1e-12 * b.norm());
  const Matrix6 c = manipulator_stiffness(prpar.legs);
  const Matrix6 d = manipulator_stiffness(orthoglide_prpar(p, Eigen::Vector3d::Zero()));
  EXPECT_LT((c - d).norm(), 1e-12 * d.norm());
  EXPECT_EQ(puu.leg_names[1], "leg y");
}

TEST(ChainIo, FiveBarModelFile) {
  const FiveBarStiffnessModel m = load_five_bar_model(kDir + "five_bar_prototype.json");
  EXPECT_DOUBLE_EQ(m.actuator_stiffness, 2e4);  // 2e7 N mm/rad
  EXPECT_NEAR(m.link1.E, 210e9, 1e-3);
  EXPECT_NEAR(m.link5.A, M_PI / 4 * 0.03 * 0.03, 1e-15);
}

std::string model_with(const std::string& legs, const std::string& units = R"({"length": "mm", "angle": "deg", "force": "N"})") {
  return R"({"format": "pmloci-stiffness/1", "units": )" + units + R"(, "legs": )" + legs + "}";
}

void expect_error(const std::string& text, const std::string& path, const std::string& fragment) {
  try {
    parse_stiffness_model(text, "test.json");
    ADD_FAILURE() << "no error for " << text;
  } catch (const StiffnessFileError& e) {
    EXPECT_EQ(e.json_path(), path) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("expected"), std::string::npos) << e.what();
  }
}

TEST(ChainIo, StrictValidationNamesPathAndExpectedForm) {
  const std::string ok = R"([{"elements": [{"type": "actuated", "motion": "tx", "value": 0, "compliance": 1e-5}]}])";
  EXPECT_NO_THROW(parse_stiffness_model(model_with(ok), "ok.json"));
  expect_error(model_with(ok, R"({"length": "inch", "angle": "deg", "force": "N"})"), "/units/length", "inch");
  expect_error(model_with(ok, R"({"length": "mm", "angle": "deg"})"), "/units/force", "missing");
  expect_error(model_with(R"([{"elements": [{"type": "actuated", "motion": "tw", "value": 0, "compliance": 1}]}])"),
               "/legs/0/elements/0/motion", "tw");
  expect_error(model_with(R"([{"elements": [{"type": "spring", "motion": "tx"}]}])"),
               "/legs/0/elements/0/type", "unknown element type");
  expect_error(model_with(R"([{"elements": [{"type": "fixed", "motion": "tx", "value": 1, "extra": 2}]}])"),
               "/legs/0/elements/0/extra", "unknown key");
  expect_error(model_with(R"([{"elements": [{"type": "fixed", "motion": "tx", "value": "1"}]}])"),
               "/legs/0/elements/0/value", "not a number");
  expect_error(model_with(R"([{"elements": [{"type": "coupled", "motion": "ry", "value": 0, "coordinate": "q9", "coefficient": -1}]}])"),
               "/legs/0/elements/0/coordinate", "q9");
  expect_error(model_with(R"([{"elements": [{"type": "spring6", "compliance": [[1,0,0,0,0,0],[0,1,0,0,0,0],[0,0,-1,0,0,0],[0,0,0,1,0,0],[0,0,0,0,1,0],[0,0,0,0,0,1]]}]}])"),
               "/legs/0/elements/0/compliance", "positive semidefinite");
  expect_error(model_with(R"([{"elements": [{"type": "spring6", "compliance": [[1,0,0],[0,1,0]]}]}])"),
               "/legs/0/elements/0/compliance", "wrong shape");
  expect_error(model_with(R"([{"elements": [{"type": "spring6", "tube": {"E": 1, "G": 1, "outer": 10, "inner": 20, "L": 5}}]}])"),
               "/legs/0/elements/0/tube/inner", "outer");
  expect_error(model_with(R"([{"elements": [{"type": "fixed", "motion": "tx", "value": 1}]}, {"elements": [{"type": "fixed", "motion": "ty", "value": 1}]}])"),
               "/legs/1", "does not end where leg 1 ends");
  expect_error(model_with(R"([])"), "/legs", "non-empty");
  expect_error(R"({"format": "pmloci-mechanism/1"})", "/format", "pmloci-stiffness/1");
  expect_error("{not json", "", "not valid JSON");
  EXPECT_THROW(load_stiffness_model(kDir + "missing.json"), StiffnessFileError);
}

TEST(ChainIo, UnitsAreConverted) {
  // The same actuator in mm and in m gives the same stiffness (1e-5 mm/N = 1e-8 m/N).
  const StiffnessModelFile mm = parse_stiffness_model(model_with(R"([{"elements": [{"type": "actuated", "motion": "tx", "value": 3, "compliance": 1e-5}]}])"), "mm");
  const StiffnessModelFile m = parse_stiffness_model(model_with(R"([{"elements": [{"type": "actuated", "motion": "tx", "value": 0.003, "compliance": 1e-8}]}])",
                                                                R"({"length": "m", "angle": "rad", "force": "N"})"), "m");
  EXPECT_NEAR(leg_stiffness(mm.legs[0]).K(0, 0), 1e8, 1e-3);
  EXPECT_NEAR(leg_stiffness(m.legs[0]).K(0, 0), 1e8, 1e-3);
  EXPECT_NEAR(mm.legs[0].forward()(0, 3), 0.003, 1e-15);
}

/// Writes `text` to a fresh file in the test's temporary directory and returns its path.
std::string temp_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "pmloci_chain_io_" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

/// The StiffnessFileError of loading five-bar model `text`.
StiffnessFileError five_bar_error(const std::string& name, const std::string& text) {
  const std::string path = temp_file(name, text);
  try {
    load_five_bar_model(path);
  } catch (const StiffnessFileError& e) {
    std::remove(path.c_str());
    return e;
  }
  std::remove(path.c_str());
  ADD_FAILURE() << "accepted " << name;
  return StiffnessFileError("", "", "");
}

const std::string kFiveBarHead =
    R"({"format": "pmloci-stiffness-five-bar/1", "units": {"length": "mm", "angle": "deg", "force": "N"}, )";
const std::string kFiveBarLinks =
    R"("link1": {"tube": {"E": 210000, "G": 81000, "outer": 30, "inner": 0}}, "link5": {"tube": {"E": 210000, "G": 81000, "outer": 30, "inner": 0}})";

TEST(ChainIo, DeepNestingIsAnErrorNotACrash) {
  // A value nested 200 000 arrays deep (400 kB) crashed the loader with a stack overflow.
  const std::string deep = std::string(200000, '[') + std::string(200000, ']');
  const StiffnessFileError e =
      five_bar_error("deep.json", kFiveBarHead + R"("notes": )" + deep + ", " + kFiveBarLinks + "}");
  EXPECT_EQ(e.json_path().substr(0, 8), "/notes/0") << e.what();
  EXPECT_NE(std::string(e.what()).find("nested more than 32 levels"), std::string::npos)
      << e.what();
}

TEST(ChainIo, NumberOverflowAndDuplicateKeyNameFileAndPath) {
  const StiffnessFileError overflow =
      five_bar_error("overflow.json", kFiveBarHead + R"("actuator_stiffness": 1e400, )" + kFiveBarLinks + "}");
  EXPECT_EQ(overflow.json_path(), "/actuator_stiffness") << overflow.what();
  EXPECT_NE(std::string(overflow.what()).find("1e400"), std::string::npos);
  EXPECT_NE(std::string(overflow.what()).find("overflow.json"), std::string::npos);
  EXPECT_EQ(std::string(overflow.what()).find("json.exception"), std::string::npos);
  const StiffnessFileError twice = five_bar_error(
      "twice.json", kFiveBarHead + R"("actuator_stiffness": 2e7, "actuator_stiffness": 3e7, )" + kFiveBarLinks + "}");
  EXPECT_EQ(twice.json_path(), "/actuator_stiffness") << twice.what();
  EXPECT_NE(std::string(twice.what()).find("duplicate key"), std::string::npos);
  // The leg-file format reads through the same layer.
  expect_error(model_with(R"([{"elements": [{"type": "fixed", "motion": "tx", "value": 1, "value": 2}]}])"),
               "/legs/0/elements/0/value", "duplicate key");
}

TEST(ChainIo, ValueThatVanishesInSiUnitsIsNamed) {
  // 5e-324 mm is > 0 in the file and 0 m after conversion.
  const StiffnessFileError e = five_bar_error(
      "tiny.json", kFiveBarHead + R"("actuator_stiffness": 5e-324, )" + kFiveBarLinks + "}");
  EXPECT_EQ(e.json_path(), "/actuator_stiffness") << e.what();
  EXPECT_NE(std::string(e.what()).find("5e-324"), std::string::npos) << e.what();
}

}  // namespace
