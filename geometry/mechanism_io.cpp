#include "geometry/mechanism_io.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <ios>
#include <iomanip>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "geometry/json_reader.hpp"
#include "geometry/tolerances.hpp"

namespace pmloci::geometry {

namespace {

using json = nlohmann::json;

constexpr const char* kFormatName = "pmloci-mechanism/1";
constexpr const char* kJointNames = "theta1, theta2, theta3, delta_theta3";
/// Deepest nesting of arrays and objects accepted; a valid file needs 4 levels.
constexpr std::size_t kMaxNesting = 32;

/// Optional top-level blocks of a mechanism file that other modules read from the same file
/// (this loader accepts them as they are; their own readers check them): "dynamics", the
/// inertial model read and validated by pmloci::dynamics (dynamics/inertial_model_io.hpp).
constexpr std::array<const char*, 1> kOptionalBlocks{"dynamics"};

JsonLimits mechanism_limits() {
  JsonLimits limits;
  limits.max_bytes = kMaxMechanismFileBytes;
  limits.max_depth = kMaxNesting;
  limits.format = kFormatName;
  limits.needed_depth = 4;
  return limits;
}

using geometry::describe_json;

std::string child(const std::string& path, const std::string& key) { return json_child(path, key); }
std::string child(const std::string& path, std::size_t index) { return json_child(path, index); }

std::string quote(const std::string& text) { return json_quote(text); }

std::string format_number(double x) {
  std::ostringstream out;
  out << std::setprecision(12) << x;
  return out.str();
}

std::string describe(const json& v) { return describe_json(v); }

std::string join(const std::vector<const char*>& names) {
  std::string out;
  for (const char* name : names) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

// ---- Geometric checks --------------------------------------------------------------------------

/// Indices (i, j), i < j, of the first two points closer than kCoincidentPointTolerance, and
/// their distance; nullopt if all are distinct.
struct CoincidentPair {
  std::size_t i = 0;
  std::size_t j = 0;
  double distance = 0.0;
};

std::optional<CoincidentPair> first_coincident(const std::vector<Eigen::Vector3d>& points) {
  for (std::size_t j = 1; j < points.size(); ++j) {
    for (std::size_t i = 0; i < j; ++i) {
      const double d = (points[j] - points[i]).norm();
      if (d < kCoincidentPointTolerance) return CoincidentPair{i, j, d};
    }
  }
  return std::nullopt;
}

/// True when every point lies within kCoincidentPointTolerance of the line through the two
/// points farthest apart.
bool all_collinear(const std::vector<Eigen::Vector3d>& points) {
  std::size_t a = 0;
  std::size_t b = 0;
  double widest = -1.0;
  for (std::size_t j = 1; j < points.size(); ++j) {
    for (std::size_t i = 0; i < j; ++i) {
      const double d = (points[j] - points[i]).norm();
      if (d > widest) {
        widest = d;
        a = i;
        b = j;
      }
    }
  }
  if (widest < kCoincidentPointTolerance) return true;
  const Eigen::Vector3d u = (points[b] - points[a]) / widest;
  for (const Eigen::Vector3d& p : points) {
    if ((p - points[a]).cross(u).norm() >= kCoincidentPointTolerance) return false;
  }
  return true;
}

// ---- Reading values -----------------------------------------------------------------------------

class Reader {
 public:
  explicit Reader(const std::string& origin) : origin_(origin) {}

  [[noreturn]] void fail(const std::string& path, const std::string& message) const {
    throw MechanismFileError(origin_, path, message);
  }

  void set_units(const Units& units) { units_ = units; }
  const Units& units() const { return units_; }
  std::string length_note() const { return "(length in " + to_string(units_.length) + ")"; }
  std::string angle_note() const { return "(angle in " + to_string(units_.angle) + ")"; }
  /// A length in internal units [m] printed in the file's unit.
  std::string in_file_length(double metres) const {
    return format_number(metres / metres_per(units_.length)) + " " + to_string(units_.length);
  }

  void expect_object(const json& v, const std::string& path, const std::string& form) const {
    if (!v.is_object()) fail(path, "must be " + form + "; got " + describe(v));
  }

  void check_keys(const json& object, const std::string& path,
                  std::initializer_list<const char*> allowed) const {
    check_keys(object, path, std::vector<const char*>(allowed));
  }
  void check_keys(const json& object, const std::string& path,
                  const std::vector<const char*>& allowed) const {
    for (auto it = object.begin(); it != object.end(); ++it) {
      bool known = false;
      for (const char* name : allowed) known = known || it.key() == name;
      if (!known) {
        fail(child(path, it.key()),
             "unknown key " + quote(it.key()) + "; allowed keys here: " + join(allowed));
      }
    }
  }

  static const json* find(const json& object, const char* key) {
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
  }

  const json& need(const json& object, const std::string& path, const char* key,
                   const std::string& form) const {
    const json* v = find(object, key);
    if (v == nullptr) fail(child(path, key), "missing required key; expected " + form);
    return *v;
  }

  std::string string_value(const json& v, const std::string& path,
                           const std::string& form) const {
    if (!v.is_string()) fail(path, "must be " + form + "; got " + describe(v));
    return v.get<std::string>();
  }

  double number(const json& v, const std::string& path, const std::string& form) const {
    if (!v.is_number()) fail(path, "must be " + form + "; got " + describe(v));
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(path, "must be " + form + "; got a non-finite number");
    return x;
  }

  /// A number > 0 in the file's length unit, returned in metres.
  double positive_length(const json& v, const std::string& path) const {
    const std::string form = "a number > 0 " + length_note();
    const double x = number(v, path, form);
    if (!(x > 0.0)) fail(path, "must be " + form + "; got " + describe(v));
    return converted_positive(x, metres_per(units_.length), v, path, form, "m");
  }

  /// x (> 0, as written in the file at `path`) times `factor` into the internal unit `unit`;
  /// fails if the product is no longer a finite number > 0 (e.g. 5e-324 mm is 0 m).
  double converted_positive(double x, double factor, const json& v, const std::string& path,
                            const std::string& form, const std::string& unit) const {
    const double converted = x * factor;
    if (!(converted > 0.0 && std::isfinite(converted))) {
      fail(path, "must be " + form + "; got " + describe(v) +
                     ", which is not a representable number > 0 after conversion to " + unit +
                     " (" + format_number(converted) + " " + unit + ")");
    }
    return converted;
  }

  double need_length(const json& object, const std::string& path, const char* key) const {
    return positive_length(need(object, path, key, "a number > 0 " + length_note()),
                           child(path, key));
  }

  /// A finite number in the file's angle unit, returned in radians.
  double need_angle(const json& object, const std::string& path, const char* key) const {
    const std::string form = "a number " + angle_note();
    return number(need(object, path, key, form), child(path, key), form) *
           radians_per(units_.angle);
  }

  /// An array of 3 finite numbers, returned as is.
  Eigen::Vector3d vector3(const json& v, const std::string& path, const std::string& note) const {
    const std::string form = "an array of 3 numbers [x, y, z] " + note;
    if (!v.is_array() || v.size() != 3) fail(path, "must be " + form + "; got " + describe(v));
    Eigen::Vector3d out;
    for (std::size_t k = 0; k < 3; ++k) {
      out[static_cast<Eigen::Index>(k)] = number(v[k], child(path, k), "a number " + note);
    }
    return out;
  }

  /// A point [x, y, z] in the file's length unit, returned in metres.
  Eigen::Vector3d need_point(const json& object, const std::string& path, const char* key,
                             const std::string& frame) const {
    const std::string note = length_note() + ", " + frame;
    return vector3(need(object, path, key, "an array of 3 numbers [x, y, z] " + note),
                   child(path, key), note) *
           metres_per(units_.length);
  }

 private:
  std::string origin_;
  Units units_;
};

Units read_units(const Reader& r, const json& doc) {
  const std::string form = R"(an object {"length": "mm" or "m", "angle": "deg" or "rad"})";
  const json& units = r.need(doc, "", "units", form);
  r.expect_object(units, "/units", form);
  r.check_keys(units, "/units", {"length", "angle"});
  Units out;
  const json& length = r.need(units, "/units", "length", R"("mm" or "m")");
  if (!length.is_string()) r.fail("/units/length", R"(must be "mm" or "m"; got )" + describe(length));
  try {
    out.length = parse_length_unit(length.get<std::string>());
  } catch (const std::invalid_argument&) {
    r.fail("/units/length", R"(must be "mm" or "m"; got )" + describe(length));
  }
  const json& angle = r.need(units, "/units", "angle", R"("deg" or "rad")");
  if (!angle.is_string()) r.fail("/units/angle", R"(must be "deg" or "rad"; got )" + describe(angle));
  try {
    out.angle = parse_angle_unit(angle.get<std::string>());
  } catch (const std::invalid_argument&) {
    r.fail("/units/angle", R"(must be "deg" or "rad"; got )" + describe(angle));
  }
  return out;
}

std::vector<Joint> read_actuation(const Reader& r, const json& v, const std::string& path) {
  const std::string form =
      std::string("an array of 0, 1 or 2 distinct joint names among ") + kJointNames;
  if (!v.is_array()) r.fail(path, "must be " + form + "; got " + describe(v));
  if (v.size() > 2) {
    r.fail(path, "must list at most 2 joints (" + form + "); got " + std::to_string(v.size()) +
                     " joints");
  }
  std::vector<Joint> joints;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const std::string element = child(path, k);
    if (!v[k].is_string()) {
      r.fail(element, std::string("must be a joint name among ") + kJointNames + "; got " +
                          describe(v[k]));
    }
    const std::string name = v[k].get<std::string>();
    Joint joint = Joint::theta1;
    try {
      joint = parse_joint(name);
    } catch (const std::invalid_argument&) {
      r.fail(element, "unknown joint name " + quote(name) + "; accepted names: " + kJointNames);
    }
    for (const Joint previous : joints) {
      if (previous == joint) {
        r.fail(element, "repeats joint " + quote(name) +
                            "; the actuated joints of a leg must be distinct");
      }
    }
    joints.push_back(joint);
  }
  return joints;
}

/// Reads a leg object. `general`: the per-leg form of "legs" (with base, platform and
/// cone_axis); otherwise the template of the equilateral shorthand.
Leg read_leg(const Reader& r, const json& v, const std::string& path, bool general) {
  if (general) {
    r.expect_object(v, path, "a leg object");
    r.check_keys(v, path,
                 {"base", "platform", "l1", "l2", "l5", "cone_axis", "cone_half_angle",
                  "stroke_margins", "actuated"});
  } else {
    r.expect_object(v, path, "an object with the per-leg keys");
    r.check_keys(v, path,
                 {"l1", "l2", "l5", "cone_half_angle", "stroke_margins", "actuated"});
  }
  const Units& units = r.units();
  Leg leg;
  if (general) {
    leg.base = r.need_point(v, path, "base", "p_i0 in the fixed frame");
    leg.platform = r.need_point(v, path, "platform", "b_i in the platform frame");
  }
  leg.l1 = r.need_length(v, path, "l1");
  leg.l2 = r.need_length(v, path, "l2");
  leg.l5 = r.need_length(v, path, "l5");
  if (!(leg.l5 > leg.l2)) {
    r.fail(child(path, "l5"), "must be > l2 = " + r.in_file_length(leg.l2) +
                                  ", otherwise the inner sphere of (4.9) does not exist; got " +
                                  describe(v["l5"]));
  }

  if (general) {
    const std::string note = "(unit vector j'_i in the platform frame)";
    const Eigen::Vector3d axis = r.vector3(
        r.need(v, path, "cone_axis", "an array of 3 numbers [x, y, z] " + note),
        child(path, "cone_axis"), note);
    const double norm = axis.norm();
    if (!(std::abs(norm - 1.0) <= kUnitVectorTolerance)) {
      r.fail(child(path, "cone_axis"),
             "must be a unit vector [x, y, z] (| |v| - 1 | <= " +
                 format_number(kUnitVectorTolerance) + "); got a vector of norm " +
                 format_number(norm));
    }
    leg.cone_axis = axis / norm;
  }

  {
    const bool degrees = units.angle == AngleUnit::degree;
    const double limit = degrees ? 180.0 : M_PI;
    const std::string form = "a number in (0, " + format_number(limit) +
                             "] (half-angle of the mobility cone, angle in " +
                             to_string(units.angle) + ")";
    const std::string at = child(path, "cone_half_angle");
    const double beta = r.number(r.need(v, path, "cone_half_angle", form), at, form);
    if (!(beta > 0.0 && beta <= limit)) {
      r.fail(at, "must be " + form + "; got " + format_number(beta));
    }
    leg.cone_half_angle =
        r.converted_positive(beta, radians_per(units.angle), v["cone_half_angle"], at, form, "rad");
  }

  const std::string margins_path = child(path, "stroke_margins");
  if (const json* margins = Reader::find(v, "stroke_margins")) {
    const std::string note = r.length_note();
    const std::string form = "an array [xi1, xi2] of 2 numbers >= 0 " + note;
    if (!margins->is_array() || margins->size() != 2) {
      r.fail(margins_path, "must be " + form + "; got " + describe(*margins));
    }
    double xi[2] = {0.0, 0.0};
    for (std::size_t k = 0; k < 2; ++k) {
      const std::string at = child(margins_path, k);
      const std::string element_form = "a number >= 0 " + note;
      xi[k] = r.number((*margins)[k], at, element_form);
      if (!(xi[k] >= 0.0)) r.fail(at, "must be " + element_form + "; got " + format_number(xi[k]));
    }
    leg.xi1 = xi[0] * metres_per(units.length);
    leg.xi2 = xi[1] * metres_per(units.length);
  }
  if (!(leg.min_length() < leg.max_length())) {
    r.fail(Reader::find(v, "stroke_margins") != nullptr ? margins_path : path,
           "gives an empty stroke range of (3.3): l5 - l2 + xi1 = " +
               r.in_file_length(leg.min_length()) + " >= l5 + l1 - xi2 = " +
               r.in_file_length(leg.max_length()) + "; expected xi1 + xi2 < l1 + l2");
  }

  leg.actuated = read_actuation(
      r,
      r.need(v, path, "actuated",
             std::string("an array of 0, 1 or 2 distinct joint names among ") + kJointNames),
      child(path, "actuated"));
  return leg;
}

Mechanism read_document(const json& doc, const std::string& origin) {
  Reader r(origin);
  if (!doc.is_object()) {
    r.fail("", "the top level must be a JSON object (format " + std::string(kFormatName) +
                   "); got " + describe(doc));
  }
  const std::string format_form = "the string \"" + std::string(kFormatName) + "\"";
  const json& format = r.need(doc, "", "format", format_form);
  if (!format.is_string() || format.get<std::string>() != kFormatName) {
    r.fail("/format", "must be " + format_form + "; got " + describe(format));
  }
  std::vector<const char*> top_level = {"format", "name", "source", "notes", "units",
                                        "link_diameter", "characteristic_length", "legs",
                                        "equilateral"};
  top_level.insert(top_level.end(), kOptionalBlocks.begin(), kOptionalBlocks.end());
  r.check_keys(doc, "", top_level);

  Mechanism m;
  m.name = r.string_value(r.need(doc, "", "name", "a string (the mechanism's name)"), "/name",
                          "a string (the mechanism's name)");
  const std::string source_form = "a string (the table or figure the numbers come from)";
  m.source = r.string_value(r.need(doc, "", "source", source_form), "/source", source_form);
  if (const json* notes = Reader::find(doc, "notes")) {
    r.string_value(*notes, "/notes", "a string");
  }
  m.file_units = read_units(r, doc);
  r.set_units(m.file_units);

  m.link_diameter = r.need_length(doc, "", "link_diameter");
  std::optional<double> characteristic_length;
  if (const json* l = Reader::find(doc, "characteristic_length")) {
    characteristic_length = r.positive_length(*l, "/characteristic_length");
  }

  const json* legs = Reader::find(doc, "legs");
  const json* family = Reader::find(doc, "equilateral");
  if (legs != nullptr && family != nullptr) {
    r.fail("", "has both \"legs\" and \"equilateral\"; expected exactly one of them");
  }
  if (legs == nullptr && family == nullptr) {
    r.fail("", "has neither \"legs\" nor \"equilateral\"; expected exactly one of them");
  }

  std::string base_path;
  std::string platform_path;
  std::string collinear_path;
  std::string actuation_path;
  if (legs != nullptr) {
    const std::string form = "an array of 3 to 6 leg objects";
    if (!legs->is_array()) r.fail("/legs", "must be " + form + "; got " + describe(*legs));
    if (legs->size() < 3 || legs->size() > 6) {
      r.fail("/legs", "must be " + form + "; got " + std::to_string(legs->size()) +
                          (legs->size() == 1 ? " leg" : " legs"));
    }
    for (std::size_t i = 0; i < legs->size(); ++i) {
      m.legs.push_back(read_leg(r, (*legs)[i], child("/legs", i), true));
    }
    collinear_path = "/legs";
    actuation_path = "/legs";
  } else {
    const std::string path = "/equilateral";
    r.expect_object(*family, path,
                    R"(an object {"r", "b", "alpha1", "alpha2", "leg"} (the equilateral family))");
    r.check_keys(*family, path, {"r", "b", "alpha1", "alpha2", "leg"});
    EquilateralFamily f;
    f.r = r.need_length(*family, path, "r");
    f.b = r.need_length(*family, path, "b");
    f.alpha1 = r.need_angle(*family, path, "alpha1");
    f.alpha2 = r.need_angle(*family, path, "alpha2");
    const Leg leg_template = read_leg(
        r,
        r.need(*family, path, "leg",
               "an object with the per-leg keys l1, l2, l5, cone_half_angle, stroke_margins "
               "(optional) and actuated"),
        path + "/leg", false);
    m.legs = equilateral_legs(f, leg_template);
    m.family = f;
    base_path = path + "/r";
    platform_path = path + "/b";
    collinear_path = path + "/b";
    actuation_path = path + "/leg/actuated";
  }

  // Attachment points.
  std::vector<Eigen::Vector3d> bases;
  std::vector<Eigen::Vector3d> platforms;
  for (const Leg& leg : m.legs) {
    bases.push_back(leg.base);
    platforms.push_back(leg.platform);
  }
  const auto leg_field = [](std::size_t i, const char* field) {
    return child(child("/legs", i), field);
  };
  if (const auto pair = first_coincident(bases)) {
    const std::string detail = " (distance " + r.in_file_length(pair->distance) + " < " +
                               format_number(kCoincidentPointTolerance) + " m)";
    if (legs != nullptr) {
      r.fail(leg_field(pair->j, "base"), "coincides with " + leg_field(pair->i, "base") + detail +
                                             "; expected distinct base points");
    }
    r.fail(base_path, "gives coincident base points" + detail + "; expected a larger r");
  }
  if (const auto pair = first_coincident(platforms)) {
    const std::string detail = " (distance " + r.in_file_length(pair->distance) + " < " +
                               format_number(kCoincidentPointTolerance) + " m)";
    if (legs != nullptr) {
      r.fail(leg_field(pair->j, "platform"), "coincides with " + leg_field(pair->i, "platform") +
                                                 detail + "; expected distinct platform points");
    }
    r.fail(platform_path, "gives coincident platform points" + detail + "; expected a larger b");
  }
  if (all_collinear(platforms)) {
    r.fail(collinear_path, "the platform points of all legs are collinear (within " +
                               format_number(kCoincidentPointTolerance) +
                               " m of one line); the platform must be a proper body");
  }

  // Actuation.
  const int actuated = m.actuated_count();
  if (actuated != 6) {
    r.fail(actuation_path, "the legs carry " + std::to_string(actuated) +
                               " actuated joints in total; expected 6 (total number of actuated "
                               "joints over all legs of a 6-dof mechanism)");
  }

  if (characteristic_length) {
    m.characteristic_length = *characteristic_length;
  } else {
    double sum = 0.0;
    for (const Leg& leg : m.legs) sum += leg.platform.norm();
    m.characteristic_length = sum / static_cast<double>(m.legs.size());
  }

  try {
    validate(m);
  } catch (const std::invalid_argument& e) {
    // Every check of validate() is made above with its JSON path; this is a safety net that
    // must not show the library function's name.
    std::string what = e.what();
    const std::string prefix = "validate(): ";
    if (what.rfind(prefix, 0) == 0) what = what.substr(prefix.size());
    r.fail("", "is not a valid mechanism: " + what);
  }
  return m;
}

}  // namespace

Mechanism parse_mechanism(const std::string& text, const std::string& origin) {
  try {
    return read_document(parse_json_strict(text, origin, mechanism_limits()), origin);
  } catch (const InputFileError& e) {
    if (dynamic_cast<const MechanismFileError*>(&e) != nullptr) throw;
    throw MechanismFileError(e.file(), e.json_path(), e.problem());
  }
}

Mechanism load_mechanism(const std::string& path) {
  try {
    return read_document(read_json_file(path, mechanism_limits()), path);
  } catch (const InputFileError& e) {
    if (dynamic_cast<const MechanismFileError*>(&e) != nullptr) throw;
    throw MechanismFileError(e.file(), e.json_path(), e.problem());
  }
}

std::string mechanism_to_json(const Mechanism& m, const Units& units) {
  validate(m);
  using ordered = nlohmann::ordered_json;
  const double per_length = metres_per(units.length);
  const double per_angle = radians_per(units.angle);
  const auto length_vector = [per_length](const Eigen::Vector3d& v) {
    return ordered::array({v.x() / per_length, v.y() / per_length, v.z() / per_length});
  };

  ordered doc = ordered::object();
  doc["format"] = kFormatName;
  doc["name"] = m.name;
  doc["source"] = m.source;
  doc["units"] = ordered::object();
  doc["units"]["length"] = to_string(units.length);
  doc["units"]["angle"] = to_string(units.angle);
  doc["link_diameter"] = m.link_diameter / per_length;
  doc["characteristic_length"] = m.characteristic_length / per_length;
  ordered legs = ordered::array();
  for (const Leg& leg : m.legs) {
    ordered l = ordered::object();
    l["base"] = length_vector(leg.base);
    l["platform"] = length_vector(leg.platform);
    l["l1"] = leg.l1 / per_length;
    l["l2"] = leg.l2 / per_length;
    l["l5"] = leg.l5 / per_length;
    l["cone_axis"] = ordered::array({leg.cone_axis.x(), leg.cone_axis.y(), leg.cone_axis.z()});
    l["cone_half_angle"] = leg.cone_half_angle / per_angle;
    l["stroke_margins"] = ordered::array({leg.xi1 / per_length, leg.xi2 / per_length});
    ordered actuated = ordered::array();
    for (const Joint joint : leg.actuated) actuated.push_back(to_string(joint));
    l["actuated"] = std::move(actuated);
    legs.push_back(std::move(l));
  }
  doc["legs"] = std::move(legs);
  return doc.dump(2, ' ', false, ordered::error_handler_t::replace) + "\n";
}

void require_three_actuated_legs(const Mechanism& m, const std::string& origin) {
  int actuated_legs = 0;
  for (const Leg& leg : m.legs) actuated_legs += leg.actuated.empty() ? 0 : 1;
  if (actuated_legs == 3) return;
  throw MechanismFileError(
      origin, "/legs",
      std::to_string(m.legs.size()) + " legs, " + std::to_string(actuated_legs) +
          " of them actuated (" + std::to_string(m.actuated_count()) +
          " actuated joints): the Type II loci (derive, analyze) are derived for the thesis's "
          "actuation cases 1 and 2, two actuated joints in each of exactly 3 legs (the other legs "
          "passive, \"actuated\": []); ik, jacobian, fk, classify, workspace, dexterity and stiffness "
          "accept this file; expected 3 actuated legs");
}

}  // namespace pmloci::geometry
