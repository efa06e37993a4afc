// Tests of the mechanism model (mechanism.hpp) and of the mechanism file format
// (mechanism_io.hpp, data/README.md).

#include "geometry/mechanism_io.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "geometry/mechanism.hpp"
#include "geometry/units.hpp"

#ifndef PMLOCI_DATA_DIR
#error "PMLOCI_DATA_DIR must name the data directory"
#endif

namespace pmloci::geometry {
namespace {

using nlohmann::json;

constexpr double kDeg = M_PI / 180.0;

std::string data_file(const std::string& name) {
  return std::string(PMLOCI_DATA_DIR) + "/mechanisms/" + name;
}

const std::vector<std::string> kBundledFiles = {
    "prototype_table_3_1.json", "optimum_1_constant_orientation_table_3_2.json",
    "optimum_2_coupled_table_3_2.json", "figure_b207_r300.json", "figure_b207_r400.json"};

// Table 3.1 of the thesis [mm] and its 3-decimal cone axes.
const Eigen::Vector3d kTableBase[3] = {
    {140.000, -242.487, 0.0}, {140.000, 242.487, 0.0}, {-280.000, 0.0, 0.0}};
const Eigen::Vector3d kTablePlatform[3] = {
    {103.923, -180.000, 0.0}, {103.923, 180.000, 0.0}, {-207.846, 0.0, 0.0}};
const Eigen::Vector3d kTableConeAxis[3] = {
    {0.354, -0.612, -0.707}, {0.354, 0.612, -0.707}, {-0.707, 0.0, -0.707}};

/// A valid general-form document (Table 3.1, mm and deg), the base of the bad-input cases.
json base_document() {
  return json::parse(R"({
    "format": "pmloci-mechanism/1",
    "name": "test mechanism",
    "source": "Table 3.1",
    "units": {"length": "mm", "angle": "deg"},
    "link_diameter": 30,
    "legs": [
      {"base": [140.0, -242.487, 0], "platform": [103.923, -180.0, 0],
       "l1": 180, "l2": 180, "l5": 360, "cone_axis": [0.354, -0.612, -0.707],
       "cone_half_angle": 35, "stroke_margins": [0, 0], "actuated": ["theta2", "theta3"]},
      {"base": [140.0, 242.487, 0], "platform": [103.923, 180.0, 0],
       "l1": 180, "l2": 180, "l5": 360, "cone_axis": [0.354, 0.612, -0.707],
       "cone_half_angle": 35, "actuated": ["theta2", "theta3"]},
      {"base": [-280.0, 0, 0], "platform": [-207.846, 0, 0],
       "l1": 180, "l2": 180, "l5": 360, "cone_axis": [-0.707, 0, -0.707],
       "cone_half_angle": 35, "actuated": ["theta2", "theta3"]}
    ]
  })");
}

/// A valid equilateral-shorthand document.
json equilateral_document() {
  return json::parse(R"({
    "format": "pmloci-mechanism/1",
    "name": "test family",
    "source": "Table 3.2",
    "units": {"length": "mm", "angle": "deg"},
    "link_diameter": 30,
    "equilateral": {
      "r": 260, "b": 207.846, "alpha1": 8, "alpha2": 50,
      "leg": {"l1": 180, "l2": 180, "l5": 360, "cone_half_angle": 35,
              "actuated": ["theta2", "theta3"]}
    }
  })");
}

/// A leg at azimuth `azimuth_deg` with the given actuated joints (general form, mm/deg).
json leg_at(double azimuth_deg, const json& actuated) {
  const double a = azimuth_deg * kDeg;
  return json{{"base", {300.0 * std::cos(a), 300.0 * std::sin(a), 0.0}},
              {"platform", {200.0 * std::cos(a), 200.0 * std::sin(a), 0.0}},
              {"l1", 180},
              {"l2", 180},
              {"l5", 360},
              {"cone_axis", {0.0, 0.0, -1.0}},
              {"cone_half_angle", 35},
              {"actuated", actuated}};
}

/// An n-leg document; legs 0..5 carry one actuator each (theta2), the others none.
json n_leg_document(int n) {
  json doc = base_document();
  doc["legs"] = json::array();
  for (int i = 0; i < n; ++i) {
    doc["legs"].push_back(leg_at(360.0 * i / n, i < 6 ? json{"theta2"} : json::array()));
  }
  return doc;
}

/// Succeeds when parsing `text` throws a MechanismFileError at JSON path `path` whose what()
/// reads "test.json: <path>: ..." and contains `phrase`.
::testing::AssertionResult TextFailsWith(const std::string& text, const std::string& path,
                                         const std::string& phrase) {
  try {
    parse_mechanism(text, "test.json");
  } catch (const MechanismFileError& e) {
    const std::string what = e.what();
    const std::string prefix = path.empty() ? "test.json: " : "test.json: " + path + ": ";
    if (e.file() != "test.json") {
      return ::testing::AssertionFailure() << "file() is \"" << e.file() << "\"";
    }
    if (e.json_path() != path) {
      return ::testing::AssertionFailure()
             << "json_path() is \"" << e.json_path() << "\", expected \"" << path
             << "\"; what(): " << what;
    }
    if (what.rfind(prefix, 0) != 0) {
      return ::testing::AssertionFailure() << "what() does not start with \"" << prefix
                                           << "\": " << what;
    }
    if (what.find(phrase) == std::string::npos) {
      return ::testing::AssertionFailure() << "what() lacks \"" << phrase << "\": " << what;
    }
    return ::testing::AssertionSuccess() << what;
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "unexpected exception: " << e.what();
  }
  return ::testing::AssertionFailure() << "no exception";
}

::testing::AssertionResult FailsWith(const json& doc, const std::string& path,
                                     const std::string& phrase) {
  return TextFailsWith(doc.dump(), path, phrase);
}

/// Relative comparison used by the round trips.
void expect_close(double a, double b, const std::string& what) {
  EXPECT_LE(std::abs(a - b), 1e-12 * std::max(std::abs(a), std::abs(b))) << what << ": " << a
                                                                          << " vs " << b;
}
void expect_close(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const std::string& what) {
  EXPECT_LE((a - b).norm(), 1e-12 * std::max(a.norm(), b.norm()))
      << what << ": " << a.transpose() << " vs " << b.transpose();
}

void expect_same_mechanism(const Mechanism& a, const Mechanism& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.source, b.source);
  expect_close(a.link_diameter, b.link_diameter, "link_diameter");
  expect_close(a.characteristic_length, b.characteristic_length, "characteristic_length");
  ASSERT_EQ(a.legs.size(), b.legs.size());
  for (std::size_t i = 0; i < a.legs.size(); ++i) {
    const Leg& x = a.legs[i];
    const Leg& y = b.legs[i];
    const std::string leg = "leg " + std::to_string(i) + " ";
    expect_close(x.base, y.base, leg + "base");
    expect_close(x.platform, y.platform, leg + "platform");
    expect_close(x.l1, y.l1, leg + "l1");
    expect_close(x.l2, y.l2, leg + "l2");
    expect_close(x.l5, y.l5, leg + "l5");
    expect_close(x.cone_axis, y.cone_axis, leg + "cone_axis");
    expect_close(x.cone_half_angle, y.cone_half_angle, leg + "cone_half_angle");
    expect_close(x.xi1, y.xi1, leg + "xi1");
    expect_close(x.xi2, y.xi2, leg + "xi2");
    EXPECT_EQ(x.actuated, y.actuated) << leg;
  }
}

// ---- Bundled files ------------------------------------------------------------------------------

TEST(MechanismIo, EveryBundledFileLoads) {
  for (const std::string& name : kBundledFiles) {
    SCOPED_TRACE(name);
    Mechanism m;
    ASSERT_NO_THROW(m = load_mechanism(data_file(name)));
    EXPECT_EQ(m.legs.size(), 3u);
    EXPECT_FALSE(m.name.empty());
    EXPECT_NE(m.source.find("Monsarrat 2001"), std::string::npos);
    EXPECT_EQ(m.actuated_count(), 6);
    EXPECT_EQ(m.file_units.length, LengthUnit::millimetre);
    EXPECT_EQ(m.file_units.angle, AngleUnit::degree);
    EXPECT_DOUBLE_EQ(m.link_diameter, 0.030);
    for (const Leg& leg : m.legs) {
      EXPECT_DOUBLE_EQ(leg.l1, 0.180);
      EXPECT_DOUBLE_EQ(leg.l2, 0.180);
      EXPECT_DOUBLE_EQ(leg.l5, 0.360);
      EXPECT_NEAR(leg.cone_half_angle, 35.0 * kDeg, 1e-15);
      EXPECT_EQ(leg.xi1, 0.0);
      EXPECT_EQ(leg.xi2, 0.0);
      EXPECT_NEAR(leg.cone_axis.norm(), 1.0, 1e-15);
      EXPECT_EQ(leg.actuated, (std::vector<Joint>{Joint::theta2, Joint::theta3}));
    }
    EXPECT_NO_THROW(validate(m));
  }
}

TEST(MechanismIo, PrototypeReproducesTable31) {
  const Mechanism m = load_mechanism(data_file("prototype_table_3_1.json"));
  ASSERT_EQ(m.legs.size(), 3u);
  EXPECT_FALSE(m.family.has_value());
  double mean_b = 0.0;
  for (std::size_t i = 0; i < 3; ++i) {
    SCOPED_TRACE(i);
    const Leg& leg = m.legs[i];
    // |b_i| = 120 sqrt(3) mm (the vectors of the table, not the text's b = 207 mm).
    EXPECT_NEAR(leg.platform.norm(), 0.207846, 1e-6);
    EXPECT_LE((leg.base - kTableBase[i] * 1e-3).norm(), 1e-12);
    EXPECT_LE((leg.platform - kTablePlatform[i] * 1e-3).norm(), 1e-12);
    EXPECT_LE((leg.cone_axis - kTableConeAxis[i]).norm(), 1e-3);
    mean_b += leg.platform.norm() / 3.0;
  }
  // Documented default of characteristic_length: the mean |b_i|.
  EXPECT_NEAR(m.characteristic_length, mean_b, 1e-15);
}

TEST(MechanismIo, PrototypeActuatedJointsFollowEq42) {
  const Mechanism m = load_mechanism(data_file("prototype_table_3_1.json"));
  const std::vector<ActuatedJoint> joints = actuated_joints(m);
  // [theta_12, theta_22, theta_32, theta_13, theta_23, theta_33] (legs 0-based here).
  const std::vector<std::pair<int, Joint>> expected = {
      {0, Joint::theta2}, {1, Joint::theta2}, {2, Joint::theta2},
      {0, Joint::theta3}, {1, Joint::theta3}, {2, Joint::theta3}};
  ASSERT_EQ(joints.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(joints[k].leg, expected[k].first) << k;
    EXPECT_EQ(joints[k].joint, expected[k].second) << k;
  }
}

TEST(MechanismIo, FigureFilesReproduceTable31ConeAxes) {
  // Figures use (alpha1, alpha2) = (0, 45 deg), the prototype's cone: Table 3.1 is the oracle.
  const std::vector<std::pair<std::string, double>> files = {{"figure_b207_r300.json", 0.300},
                                                             {"figure_b207_r400.json", 0.400}};
  for (const auto& [name, r] : files) {
    SCOPED_TRACE(name);
    const Mechanism m = load_mechanism(data_file(name));
    ASSERT_TRUE(m.family.has_value());
    EXPECT_DOUBLE_EQ(m.family->r, r);
    EXPECT_DOUBLE_EQ(m.family->b, 0.207);
    EXPECT_EQ(m.family->alpha1, 0.0);
    EXPECT_NEAR(m.family->alpha2, 45.0 * kDeg, 1e-15);
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_LE((m.legs[i].cone_axis - kTableConeAxis[i]).norm(), 1e-3) << i;
      EXPECT_NEAR(m.legs[i].base.norm(), r, 1e-12) << i;
      EXPECT_NEAR(m.legs[i].platform.norm(), 0.207, 1e-12) << i;
      // Same azimuths as Table 3.1.
      EXPECT_LE((m.legs[i].base.normalized() - kTableBase[i].normalized()).norm(), 1e-5) << i;
    }
  }
}

TEST(MechanismIo, OptimumFilesFollowTable32) {
  struct Expected {
    std::string name;
    double r, alpha1, alpha2;
  };
  const std::vector<Expected> files = {
      {"optimum_1_constant_orientation_table_3_2.json", 0.504, 45.0 * kDeg, 0.0},
      {"optimum_2_coupled_table_3_2.json", 0.260, 8.0 * kDeg, 50.0 * kDeg}};
  for (const Expected& e : files) {
    SCOPED_TRACE(e.name);
    const Mechanism m = load_mechanism(data_file(e.name));
    ASSERT_TRUE(m.family.has_value());
    EXPECT_DOUBLE_EQ(m.family->r, e.r);
    EXPECT_NEAR(m.family->alpha1, e.alpha1, 1e-15);
    EXPECT_NEAR(m.family->alpha2, e.alpha2, 1e-15);
    for (std::size_t i = 0; i < 3; ++i) {
      const Leg& leg = m.legs[i];
      EXPECT_NEAR(leg.base.norm(), e.r, 1e-12) << i;
      EXPECT_NEAR(leg.platform.norm(), 0.207846, 1e-12) << i;
      // Definition of section 3.2.2: -j' makes the angle alpha2 with the platform plane, and
      // its projection on that plane makes the angle alpha1 with -b_i.
      const Eigen::Vector3d minus_j = -leg.cone_axis;
      EXPECT_NEAR(std::asin(minus_j.z()), e.alpha2, 1e-12) << i;
      const Eigen::Vector3d projection(minus_j.x(), minus_j.y(), 0.0);
      const double c = projection.normalized().dot(-leg.platform.normalized());
      EXPECT_NEAR(std::acos(std::min(1.0, c)), e.alpha1, 1e-7) << i;
    }
    // The three legs are images of each other by rotations of 120 degrees about z.
    const Eigen::Matrix3d rz =
        Eigen::AngleAxisd(120.0 * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    EXPECT_LE((rz * m.legs[0].cone_axis - m.legs[1].cone_axis).norm(), 1e-12);
    EXPECT_LE((rz * m.legs[1].cone_axis - m.legs[2].cone_axis).norm(), 1e-12);
    EXPECT_LE((rz * m.legs[1].base - m.legs[2].base).norm(), 1e-12);
  }
}

TEST(Mechanism, EquilateralLegsReproduceTable31) {
  EquilateralFamily f;
  f.r = 0.280;
  f.b = 0.120 * std::sqrt(3.0);
  f.alpha1 = 0.0;
  f.alpha2 = 45.0 * kDeg;
  Leg leg_template;
  leg_template.l1 = 0.18;
  leg_template.l2 = 0.18;
  leg_template.l5 = 0.36;
  leg_template.cone_half_angle = 35.0 * kDeg;
  leg_template.actuated = {Joint::theta2, Joint::theta3};
  const std::vector<Leg> legs = equilateral_legs(f, leg_template);
  ASSERT_EQ(legs.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    SCOPED_TRACE(i);
    EXPECT_LE((legs[i].base - kTableBase[i] * 1e-3).norm(), 1e-6);  // table: 3 decimals in mm
    EXPECT_LE((legs[i].platform - kTablePlatform[i] * 1e-3).norm(), 1e-6);
    EXPECT_LE((legs[i].cone_axis - kTableConeAxis[i]).norm(), 1e-3);
    EXPECT_NEAR(legs[i].cone_axis.norm(), 1.0, 1e-15);
    EXPECT_EQ(legs[i].l5, 0.36);
    EXPECT_EQ(legs[i].actuated, leg_template.actuated);
  }
}

// ---- Round trips --------------------------------------------------------------------------------

TEST(MechanismIo, RoundTripMillimetreDegree) {
  for (const std::string& name : kBundledFiles) {
    SCOPED_TRACE(name);
    const Mechanism m = load_mechanism(data_file(name));
    const Units units{LengthUnit::millimetre, AngleUnit::degree};
    const Mechanism back = parse_mechanism(mechanism_to_json(m, units), "round trip");
    expect_same_mechanism(m, back);
    EXPECT_EQ(back.file_units.length, LengthUnit::millimetre);
    EXPECT_EQ(back.file_units.angle, AngleUnit::degree);
  }
}

TEST(MechanismIo, RoundTripMetreRadian) {
  for (const std::string& name : kBundledFiles) {
    SCOPED_TRACE(name);
    const Mechanism m = load_mechanism(data_file(name));
    const Units units{LengthUnit::metre, AngleUnit::radian};
    const std::string text = mechanism_to_json(m, units);
    const json doc = json::parse(text);
    EXPECT_EQ(doc["units"]["length"], "m");
    EXPECT_EQ(doc["units"]["angle"], "rad");
    EXPECT_NEAR(doc["legs"][0]["cone_half_angle"].get<double>(), 35.0 * kDeg, 1e-15);
    const Mechanism back = parse_mechanism(text, "round trip");
    expect_same_mechanism(m, back);
  }
}

TEST(MechanismIo, RoundTripKeepsOptionalFields) {
  json doc = base_document();
  doc["characteristic_length"] = 150;
  doc["legs"][1]["stroke_margins"] = {5, 7.5};
  doc["legs"][2]["actuated"] = {"theta3", "theta2"};
  const Mechanism m = parse_mechanism(doc.dump());
  EXPECT_DOUBLE_EQ(m.characteristic_length, 0.150);
  EXPECT_DOUBLE_EQ(m.legs[1].xi1, 0.005);
  EXPECT_DOUBLE_EQ(m.legs[1].xi2, 0.0075);
  for (const Units units : {Units{LengthUnit::millimetre, AngleUnit::degree},
                            Units{LengthUnit::metre, AngleUnit::radian},
                            Units{LengthUnit::millimetre, AngleUnit::radian}}) {
    expect_same_mechanism(m, parse_mechanism(mechanism_to_json(m, units)));
  }
}

// ---- Accepted variants ------------------------------------------------------------------------

TEST(MechanismIo, PassiveFourthLegLoads) {
  json doc = base_document();
  json fourth = doc["legs"][0];
  fourth["base"] = {0, 0, 0};
  fourth["platform"] = {0, 50, 0};
  fourth["actuated"] = json::array();
  doc["legs"].push_back(fourth);
  const Mechanism m = parse_mechanism(doc.dump());
  ASSERT_EQ(m.legs.size(), 4u);
  EXPECT_TRUE(m.legs[3].actuated.empty());
  EXPECT_EQ(m.actuated_count(), 6);
  const std::vector<ActuatedJoint> joints = actuated_joints(m);
  ASSERT_EQ(joints.size(), 6u);
  for (const ActuatedJoint& j : joints) EXPECT_NE(j.leg, 3);
}

TEST(MechanismIo, SixLegsWithOneActuatorEachLoad) {
  const Mechanism m = parse_mechanism(n_leg_document(6).dump());
  ASSERT_EQ(m.legs.size(), 6u);
  EXPECT_EQ(m.actuated_count(), 6);
  const std::vector<ActuatedJoint> joints = actuated_joints(m);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(joints[k].leg, k);
}

TEST(MechanismIo, MetreRadianFileAndExplicitCharacteristicLength) {
  json doc = equilateral_document();
  doc["units"] = {{"length", "m"}, {"angle", "rad"}};
  doc["characteristic_length"] = 0.25;
  doc["equilateral"]["r"] = 0.26;
  doc["equilateral"]["b"] = 0.2;
  doc["equilateral"]["alpha1"] = 0.1;
  doc["equilateral"]["alpha2"] = 0.8;
  doc["equilateral"]["leg"]["l1"] = 0.18;
  doc["equilateral"]["leg"]["l2"] = 0.18;
  doc["equilateral"]["leg"]["l5"] = 0.36;
  doc["equilateral"]["leg"]["cone_half_angle"] = 0.6;
  doc["link_diameter"] = 0.03;
  const Mechanism m = parse_mechanism(doc.dump());
  EXPECT_EQ(m.characteristic_length, 0.25);
  EXPECT_EQ(m.legs[0].cone_half_angle, 0.6);
  EXPECT_NEAR(m.legs[2].base.norm(), 0.26, 1e-15);
  EXPECT_EQ(m.family->alpha2, 0.8);
}

TEST(MechanismIo, ConeHalfAngleOf180DegreesIsAccepted) {
  json doc = base_document();
  doc["legs"][0]["cone_half_angle"] = 180;
  EXPECT_NEAR(parse_mechanism(doc.dump()).legs[0].cone_half_angle, M_PI, 1e-15);
}

// ---- Rejected inputs ------------------------------------------------------------------------

TEST(MechanismIo, RejectsUnknownTopLevelKey) {
  json doc = base_document();
  doc["colour"] = "red";
  EXPECT_TRUE(FailsWith(doc, "/colour", "unknown key \"colour\""));
  EXPECT_TRUE(FailsWith(doc, "/colour", "allowed keys here: format, name, source, notes, units"));
}

TEST(MechanismIo, RejectsUnknownKeyInLeg) {
  json doc = base_document();
  doc["legs"][1]["mass"] = 1.5;
  EXPECT_TRUE(FailsWith(doc, "/legs/1/mass", "unknown key \"mass\""));
  EXPECT_TRUE(FailsWith(doc, "/legs/1/mass", "cone_half_angle, stroke_margins, actuated"));
}

TEST(MechanismIo, RejectsUnknownKeyInUnitsAndEscapesThePointer) {
  json doc = base_document();
  doc["units"]["time/unit"] = "s";
  EXPECT_TRUE(FailsWith(doc, "/units/time~1unit", "allowed keys here: length, angle"));
}

TEST(MechanismIo, RejectsPerLegKeysInEquilateralTemplate) {
  json doc = equilateral_document();
  doc["equilateral"]["leg"]["base"] = {0, 0, 0};
  EXPECT_TRUE(FailsWith(doc, "/equilateral/leg/base", "unknown key \"base\""));
  json doc2 = equilateral_document();
  doc2["equilateral"]["alpha3"] = 0;
  EXPECT_TRUE(FailsWith(doc2, "/equilateral/alpha3", "allowed keys here: r, b, alpha1, alpha2, leg"));
}

TEST(MechanismIo, RejectsStringForNumber) {
  json doc = base_document();
  doc["legs"][0]["l1"] = "180";
  EXPECT_TRUE(FailsWith(doc, "/legs/0/l1", "must be a number > 0 (length in mm); got \"180\""));
}

TEST(MechanismIo, RejectsBooleanForNumber) {
  json doc = base_document();
  doc["link_diameter"] = true;
  EXPECT_TRUE(FailsWith(doc, "/link_diameter", "must be a number > 0 (length in mm); got true"));
}

TEST(MechanismIo, RejectsNumberForArray) {
  json doc = base_document();
  doc["legs"][0]["base"] = 5;
  EXPECT_TRUE(FailsWith(doc, "/legs/0/base", "must be an array of 3 numbers [x, y, z] (length in mm"));
}

TEST(MechanismIo, RejectsTwoElementVector) {
  json doc = base_document();
  doc["legs"][2]["platform"] = {1, 2};
  EXPECT_TRUE(FailsWith(doc, "/legs/2/platform", "must be an array of 3 numbers [x, y, z]"));
  EXPECT_TRUE(FailsWith(doc, "/legs/2/platform", "got [1,2]"));
}

TEST(MechanismIo, RejectsNonNumberVectorElement) {
  json doc = base_document();
  doc["legs"][0]["cone_axis"][1] = nullptr;
  EXPECT_TRUE(FailsWith(doc, "/legs/0/cone_axis/1", "must be a number"));
}

TEST(MechanismIo, RejectsNumberOutOfDoubleRange) {
  json doc = base_document();
  doc["legs"][0]["l1"] = 12345.5;
  std::string text = doc.dump();
  text.replace(text.find("12345.5"), 7, "1e400");
  EXPECT_TRUE(TextFailsWith(text, "/legs/0/l1", "must be a finite number; got 1e400"));

  json doc2 = base_document();
  doc2["legs"][1]["base"][1] = 12345.5;
  std::string text2 = doc2.dump();
  text2.replace(text2.find("12345.5"), 7, "-1e400");
  EXPECT_TRUE(TextFailsWith(text2, "/legs/1/base/1", "finite"));
}

TEST(MechanismIo, RejectsNegativeLength) {
  json doc = base_document();
  doc["legs"][2]["l5"] = -3;
  EXPECT_TRUE(FailsWith(doc, "/legs/2/l5", "must be a number > 0 (length in mm); got -3"));
}

TEST(MechanismIo, RejectsZeroLength) {
  json doc = base_document();
  doc["link_diameter"] = 0;
  EXPECT_TRUE(FailsWith(doc, "/link_diameter", "must be a number > 0 (length in mm); got 0"));
  json doc2 = equilateral_document();
  doc2["equilateral"]["r"] = 0.0;
  EXPECT_TRUE(FailsWith(doc2, "/equilateral/r", "must be a number > 0"));
  json doc3 = base_document();
  doc3["characteristic_length"] = 0;
  EXPECT_TRUE(FailsWith(doc3, "/characteristic_length", "must be a number > 0"));
}

TEST(MechanismIo, RejectsL5NotAboveL2) {
  json doc = base_document();
  doc["legs"][1]["l5"] = 180;
  EXPECT_TRUE(FailsWith(doc, "/legs/1/l5", "the inner sphere of (4.9) does not exist"));
  EXPECT_TRUE(FailsWith(doc, "/legs/1/l5", "must be > l2 = 180 mm"));
}

TEST(MechanismIo, RejectsEmptyStrokeRange) {
  json doc = base_document();
  doc["legs"][0]["stroke_margins"] = {200, 160};  // 360 - 180 + 200 >= 360 + 180 - 160
  EXPECT_TRUE(FailsWith(doc, "/legs/0/stroke_margins", "empty stroke range of (3.3)"));
}

TEST(MechanismIo, RejectsNegativeStrokeMargin) {
  json doc = base_document();
  doc["legs"][0]["stroke_margins"] = {-1, 0};
  EXPECT_TRUE(FailsWith(doc, "/legs/0/stroke_margins/0", "must be a number >= 0 (length in mm)"));
  doc["legs"][0]["stroke_margins"] = {1, 2, 3};
  EXPECT_TRUE(FailsWith(doc, "/legs/0/stroke_margins", "an array [xi1, xi2] of 2 numbers"));
}

TEST(MechanismIo, RejectsConeAxisThatIsNotUnit) {
  json doc = base_document();
  doc["legs"][0]["cone_axis"] = {0, 0, -1.01};
  EXPECT_TRUE(FailsWith(doc, "/legs/0/cone_axis", "must be a unit vector"));
}

TEST(MechanismIo, RejectsConeHalfAngleOutOfRange) {
  json doc = base_document();
  doc["legs"][2]["cone_half_angle"] = 0;
  EXPECT_TRUE(FailsWith(doc, "/legs/2/cone_half_angle", "must be a number in (0, 180]"));
  doc["legs"][2]["cone_half_angle"] = 181;
  EXPECT_TRUE(FailsWith(doc, "/legs/2/cone_half_angle", "got 181"));
}

TEST(MechanismIo, RejectsCoincidentBasePoints) {
  json doc = base_document();
  doc["legs"][2]["base"] = doc["legs"][0]["base"];
  EXPECT_TRUE(FailsWith(doc, "/legs/2/base", "coincides with /legs/0/base"));
  // 1e-7 mm = 1e-10 m apart: closer than kCoincidentPointTolerance after unit conversion.
  json doc2 = base_document();
  doc2["legs"][1]["base"] = {140.0, -242.487 + 1e-7, 0};
  EXPECT_TRUE(FailsWith(doc2, "/legs/1/base", "coincides with /legs/0/base"));
}

TEST(MechanismIo, RejectsCoincidentPlatformPoints) {
  json doc = base_document();
  doc["legs"][1]["platform"] = doc["legs"][0]["platform"];
  EXPECT_TRUE(FailsWith(doc, "/legs/1/platform", "coincides with /legs/0/platform"));
}

TEST(MechanismIo, RejectsCollinearPlatform) {
  json doc = base_document();
  doc["legs"][0]["platform"] = {100, 0, 0};
  doc["legs"][1]["platform"] = {0, 0, 0};
  doc["legs"][2]["platform"] = {-100, 0, 0};
  EXPECT_TRUE(FailsWith(doc, "/legs", "collinear"));
  EXPECT_TRUE(FailsWith(doc, "/legs", "the platform must be a proper body"));
}

TEST(MechanismIo, RejectsUnknownActuationName) {
  json doc = base_document();
  doc["legs"][0]["actuated"] = {"theta2", "theta4"};
  EXPECT_TRUE(FailsWith(doc, "/legs/0/actuated/1", "unknown joint name \"theta4\""));
  EXPECT_TRUE(FailsWith(doc, "/legs/0/actuated/1",
                        "accepted names: theta1, theta2, theta3, delta_theta3"));
}

TEST(MechanismIo, RejectsRepeatedJoint) {
  json doc = base_document();
  doc["legs"][1]["actuated"] = {"theta3", "theta3"};
  EXPECT_TRUE(FailsWith(doc, "/legs/1/actuated/1", "repeats joint \"theta3\""));
}

TEST(MechanismIo, RejectsThreeJointsInALeg) {
  json doc = base_document();
  doc["legs"][0]["actuated"] = {"theta1", "theta2", "theta3"};
  EXPECT_TRUE(FailsWith(doc, "/legs/0/actuated", "must list at most 2 joints"));
}

TEST(MechanismIo, RejectsTotalActuatedJointsOtherThanSix) {
  json doc = base_document();
  doc["legs"][2]["actuated"] = {"theta2"};
  EXPECT_TRUE(FailsWith(doc, "/legs", "5 actuated joints in total; expected 6"));
  json doc2 = equilateral_document();
  doc2["equilateral"]["leg"]["actuated"] = {"theta1"};
  EXPECT_TRUE(FailsWith(doc2, "/equilateral/leg/actuated", "3 actuated joints in total"));
}

TEST(MechanismIo, RejectsTwoLegs) {
  json doc = base_document();
  doc["legs"].erase(2);
  EXPECT_TRUE(FailsWith(doc, "/legs", "must be an array of 3 to 6 leg objects; got 2 legs"));
}

TEST(MechanismIo, RejectsSevenLegs) {
  EXPECT_TRUE(FailsWith(n_leg_document(7), "/legs", "3 to 6 leg objects; got 7 legs"));
}

TEST(MechanismIo, RejectsLegThatIsNotAnObject) {
  json doc = base_document();
  doc["legs"][1] = 3;
  EXPECT_TRUE(FailsWith(doc, "/legs/1", "must be a leg object; got 3"));
}

TEST(MechanismIo, RejectsBothLegsAndEquilateral) {
  json doc = base_document();
  doc["equilateral"] = equilateral_document()["equilateral"];
  EXPECT_TRUE(FailsWith(doc, "", "exactly one of them"));
}

TEST(MechanismIo, RejectsNeitherLegsNorEquilateral) {
  json doc = base_document();
  doc.erase("legs");
  EXPECT_TRUE(FailsWith(doc, "", "has neither \"legs\" nor \"equilateral\""));
}

TEST(MechanismIo, RejectsBadUnitString) {
  json doc = base_document();
  doc["units"]["length"] = "cm";
  EXPECT_TRUE(FailsWith(doc, "/units/length", "must be \"mm\" or \"m\"; got \"cm\""));
  json doc2 = base_document();
  doc2["units"]["angle"] = "grad";
  EXPECT_TRUE(FailsWith(doc2, "/units/angle", "must be \"deg\" or \"rad\""));
}

TEST(MechanismIo, RejectsMissingRequiredKey) {
  json doc = base_document();
  doc["legs"][1].erase("l2");
  EXPECT_TRUE(FailsWith(doc, "/legs/1/l2", "missing required key; expected a number > 0"));
  json doc2 = base_document();
  doc2.erase("source");
  EXPECT_TRUE(FailsWith(doc2, "/source", "missing required key"));
  json doc3 = base_document();
  doc3["units"].erase("angle");
  EXPECT_TRUE(FailsWith(doc3, "/units/angle", "missing required key"));
  json doc4 = base_document();
  doc4["legs"][0].erase("actuated");
  EXPECT_TRUE(FailsWith(doc4, "/legs/0/actuated", "missing required key"));
}

TEST(MechanismIo, RejectsWrongFormat) {
  json doc = base_document();
  doc["format"] = "pmloci-mechanism/2";
  EXPECT_TRUE(FailsWith(doc, "/format", "must be the string \"pmloci-mechanism/1\""));
  doc.erase("format");
  EXPECT_TRUE(FailsWith(doc, "/format", "missing required key"));
}

TEST(MechanismIo, RejectsDuplicateKey) {
  std::string text = base_document().dump();
  const std::string l1 = "\"l1\":180";
  text.replace(text.find(l1), l1.size(), "\"l1\":180,\"l1\":190");
  EXPECT_TRUE(TextFailsWith(text, "/legs/0/l1", "duplicate key \"l1\""));
}

TEST(MechanismIo, RejectsEmptyText) {
  EXPECT_TRUE(TextFailsWith("", "", "is empty"));
  EXPECT_TRUE(TextFailsWith(" \n\t ", "", "is empty"));
}

TEST(MechanismIo, RejectsTextThatIsNotJson) {
  EXPECT_TRUE(TextFailsWith("{\"format\": \"pmloci-mechanism/1\",", "", "is not valid JSON"));
  EXPECT_TRUE(TextFailsWith("{\"link_diameter\": NaN}", "", "is not valid JSON"));
  EXPECT_TRUE(TextFailsWith("mechanism: prototype", "", "is not valid JSON"));
}

TEST(MechanismIo, RejectsTopLevelArray) {
  EXPECT_TRUE(TextFailsWith("[1, 2, 3]", "", "the top level must be a JSON object"));
  EXPECT_TRUE(TextFailsWith("42", "", "the top level must be a JSON object"));
}

TEST(MechanismIo, RejectsDeepNesting) {
  const std::string text = "{\"legs\": " + std::string(100000, '[');
  EXPECT_TRUE(TextFailsWith(text, "/legs/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0",
                            "nested more than 32 levels deep"));
}

TEST(MechanismIo, RejectsTextLargerThanTheLimit) {
  const std::string text = base_document().dump() + std::string(kMaxMechanismFileBytes, ' ');
  EXPECT_TRUE(TextFailsWith(text, "", "larger than the limit"));
}

TEST(MechanismIo, RejectsHugeFileBeforeReading) {
  const std::string path = ::testing::TempDir() + "pmloci_mechanism_io_huge.json";
  {
    std::ofstream out(path, std::ios::binary);
    out << base_document().dump() << std::string(kMaxMechanismFileBytes + 16, ' ');
  }
  try {
    load_mechanism(path);
    ADD_FAILURE() << "no exception";
  } catch (const MechanismFileError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.json_path(), "");
    EXPECT_NE(std::string(e.what()).find("larger than the limit of 1048576 bytes"),
              std::string::npos)
        << e.what();
  }
  std::remove(path.c_str());
}

TEST(MechanismIo, LoadReportsTheFileName) {
  const std::string path = ::testing::TempDir() + "pmloci_mechanism_io_bad.json";
  {
    json doc = base_document();
    doc["legs"][2]["l5"] = -3;
    std::ofstream out(path, std::ios::binary);
    out << doc.dump(2);
  }
  try {
    load_mechanism(path);
    ADD_FAILURE() << "no exception";
  } catch (const MechanismFileError& e) {
    EXPECT_EQ(std::string(e.what()),
              path + ": /legs/2/l5: must be a number > 0 (length in mm); got -3");
  }
  std::remove(path.c_str());
}

TEST(MechanismIo, RejectsMissingFile) {
  const std::string path = data_file("no_such_mechanism.json");
  try {
    load_mechanism(path);
    ADD_FAILURE() << "no exception";
  } catch (const MechanismFileError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(std::string(e.what()).find("no such file"), std::string::npos) << e.what();
  }
}

TEST(MechanismIo, RejectsDirectory) {
  EXPECT_THROW(load_mechanism(std::string(PMLOCI_DATA_DIR)), MechanismFileError);
}

// ---- The model --------------------------------------------------------------------------------

TEST(Mechanism, JointNamesRoundTrip) {
  for (const Joint j : {Joint::theta1, Joint::theta2, Joint::theta3, Joint::delta_theta3}) {
    EXPECT_EQ(parse_joint(to_string(j)), j);
  }
  EXPECT_EQ(to_string(Joint::delta_theta3), "delta_theta3");
  try {
    parse_joint("Theta1");
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("theta1, theta2, theta3, delta_theta3"),
              std::string::npos);
  }
}

TEST(Mechanism, SetActuationSwitchesPrototypeToCase2) {
  Mechanism m = load_mechanism(data_file("prototype_table_3_1.json"));
  set_actuation(m, {Joint::theta1, Joint::delta_theta3});
  EXPECT_EQ(m.actuated_count(), 6);
  // [theta_11, theta_21, theta_31, Dtheta_13, Dtheta_23, Dtheta_33] (eq. (4.29)).
  const std::vector<ActuatedJoint> joints = actuated_joints(m);
  const std::vector<std::pair<int, Joint>> expected = {
      {0, Joint::theta1},       {1, Joint::theta1},       {2, Joint::theta1},
      {0, Joint::delta_theta3}, {1, Joint::delta_theta3}, {2, Joint::delta_theta3}};
  ASSERT_EQ(joints.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(joints[k].leg, expected[k].first) << k;
    EXPECT_EQ(joints[k].joint, expected[k].second) << k;
  }
  EXPECT_NO_THROW(validate(m));
}

TEST(Mechanism, SetActuationLeavesPassiveLegsPassive) {
  json doc = base_document();
  json fourth = doc["legs"][0];
  fourth["base"] = {0, 0, 0};
  fourth["platform"] = {0, 50, 0};
  fourth["actuated"] = json::array();
  doc["legs"].push_back(fourth);
  Mechanism m = parse_mechanism(doc.dump());
  set_actuation(m, {Joint::theta1, Joint::delta_theta3});
  EXPECT_TRUE(m.legs[3].actuated.empty());
  EXPECT_EQ(m.actuated_count(), 6);
}

TEST(Mechanism, SetActuationRejectsBadListsAndKeepsTheMechanism) {
  Mechanism m = load_mechanism(data_file("prototype_table_3_1.json"));
  EXPECT_THROW(set_actuation(m, {Joint::theta1, Joint::theta2, Joint::theta3}),
               std::invalid_argument);
  EXPECT_THROW(set_actuation(m, {Joint::theta2, Joint::theta2}), std::invalid_argument);
  EXPECT_EQ(m.legs[0].actuated, (std::vector<Joint>{Joint::theta2, Joint::theta3}));
}

TEST(Mechanism, ValidateNamesLegAndField) {
  const Mechanism good = load_mechanism(data_file("prototype_table_3_1.json"));
  EXPECT_NO_THROW(validate(good));
  const auto message = [](const Mechanism& m) -> std::string {
    try {
      validate(m);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "no exception";
  };
  Mechanism m = good;
  m.legs[1].l5 = m.legs[1].l2;
  EXPECT_NE(message(m).find("legs[1].l5"), std::string::npos) << message(m);
  m = good;
  m.legs[2].l1 = -1.0;
  EXPECT_NE(message(m).find("legs[2].l1"), std::string::npos) << message(m);
  m = good;
  m.legs[0].cone_axis = Eigen::Vector3d(0.0, 0.0, -2.0);
  EXPECT_NE(message(m).find("legs[0].cone_axis"), std::string::npos) << message(m);
  m = good;
  m.legs[2].base = m.legs[0].base;
  EXPECT_NE(message(m).find("legs[0].base and legs[2].base coincide"), std::string::npos)
      << message(m);
  m = good;
  m.legs[2].actuated = {Joint::theta2};
  EXPECT_NE(message(m).find("5 actuated joints"), std::string::npos) << message(m);
  m = good;
  m.legs[0].xi1 = 0.2;
  m.legs[0].xi2 = 0.2;
  EXPECT_NE(message(m).find("legs[0] has an empty stroke range"), std::string::npos)
      << message(m);
  m = good;
  m.characteristic_length = 0.0;
  EXPECT_NE(message(m).find("characteristic_length"), std::string::npos) << message(m);
}

TEST(Mechanism, MechanismToJsonRejectsInvalidMechanism) {
  Mechanism m = load_mechanism(data_file("prototype_table_3_1.json"));
  m.legs[0].l1 = std::nan("");
  EXPECT_THROW(mechanism_to_json(m, Units{}), std::invalid_argument);
}

}  // namespace
}  // namespace pmloci::geometry
