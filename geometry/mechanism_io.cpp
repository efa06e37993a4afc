#include "geometry/mechanism_io.hpp"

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

#include "geometry/tolerances.hpp"

namespace pmloci::geometry {

namespace {

using json = nlohmann::json;

constexpr const char* kFormatName = "pmloci-mechanism/1";
constexpr const char* kJointNames = "theta1, theta2, theta3, delta_theta3";
/// Longest excerpt of a file's value quoted in a message [characters].
constexpr std::size_t kQuoteLimit = 60;
/// Deepest nesting of arrays and objects accepted; a valid file needs 4 levels.
constexpr std::size_t kMaxNesting = 32;

std::string error_text(const std::string& file, const std::string& path,
                       const std::string& message) {
  return path.empty() ? file + ": " + message : file + ": " + path + ": " + message;
}

// ---- JSON Pointers (RFC 6901) ------------------------------------------------------------------

std::string escape_token(const std::string& token) {
  std::string out;
  out.reserve(token.size());
  for (const char c : token) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

std::string child(const std::string& path, const std::string& key) {
  return path + "/" + escape_token(key);
}

std::string child(const std::string& path, std::size_t index) {
  return path + "/" + std::to_string(index);
}

// ---- Describing values in messages -----------------------------------------------------------

std::string shorten(std::string text) {
  if (text.size() > kQuoteLimit) {
    text.resize(kQuoteLimit - 3);
    text += "...";
  }
  return text;
}

/// Compact ASCII JSON text of a scalar (never called on containers of unbounded depth).
std::string dump_scalar(const json& v) {
  return v.dump(-1, ' ', true, json::error_handler_t::replace);
}

std::string quote(const std::string& text) { return shorten(dump_scalar(json(text))); }

std::string format_number(double x) {
  std::ostringstream out;
  out << std::setprecision(12) << x;
  return out.str();
}

/// A short description of a value for "got ..." (bounded in length, no deep recursion).
std::string describe(const json& v) {
  switch (v.type()) {
    case json::value_t::array: {
      bool flat = v.size() <= 6;
      for (const json& e : v) flat = flat && e.is_primitive();
      if (flat) {
        return shorten(dump_scalar(v)) + " (an array of " + std::to_string(v.size()) +
               (v.size() == 1 ? " element)" : " elements)");
      }
      return "an array of " + std::to_string(v.size()) + (v.size() == 1 ? " element" : " elements");
    }
    case json::value_t::object:
      return v.empty() ? "{} (an empty object)"
                       : "an object with " + std::to_string(v.size()) +
                             (v.size() == 1 ? " key" : " keys");
    case json::value_t::string:
      return shorten(dump_scalar(v)) + " (a string)";
    case json::value_t::boolean:
      return dump_scalar(v) + " (a boolean)";
    case json::value_t::null:
      return "null";
    case json::value_t::number_float:
      if (!std::isfinite(v.get<double>())) return "a non-finite number";
      return dump_scalar(v);
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
      return dump_scalar(v);
    case json::value_t::binary:
    case json::value_t::discarded:
      break;
  }
  return std::string("a value of type ") + v.type_name();
}

std::string join(std::initializer_list<const char*> names) {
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

// ---- Path tracking during parsing ---------------------------------------------------------------

/// Follows the parser's events to know the JSON Pointer of the value being read, so that
/// duplicate keys and numbers out of the range of a double are reported with their path.
class PathTracker {
 public:
  explicit PathTracker(const std::string& origin) : origin_(origin) {}

  bool on_event(json::parse_event_t event, const json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        if (frames_.size() >= kMaxNesting) {
          throw MechanismFileError(origin_, pending_path(),
                                   "arrays and objects are nested more than " +
                                       std::to_string(kMaxNesting) +
                                       " levels deep; a mechanism file needs 4");
        }
        enter_child();
        frames_.push_back(Frame{event == json::parse_event_t::object_start, {}, 0, {}});
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        if (!frames_.empty()) frames_.pop_back();
        break;
      case json::parse_event_t::key: {
        if (frames_.empty() || !frames_.back().object || !parsed.is_string()) break;
        Frame& top = frames_.back();
        std::string key = parsed.get<std::string>();
        if (!top.keys.insert(key).second) {
          throw MechanismFileError(origin_, parent_path() + "/" + escape_token(key),
                                   "duplicate key " + quote(key) +
                                       "; each key may appear only once in an object");
        }
        top.key = std::move(key);
        break;
      }
      case json::parse_event_t::value:
        enter_child();
        break;
    }
    return true;
  }

  /// Path of the value the parser is about to read.
  std::string pending_path() const {
    std::string path = parent_path();
    if (!frames_.empty()) {
      const Frame& top = frames_.back();
      path += "/" + (top.object ? escape_token(top.key) : std::to_string(top.next));
    }
    return path;
  }

 private:
  struct Frame {
    bool object = false;
    std::string key;        // current key (objects)
    std::size_t next = 0;   // number of elements started so far (arrays)
    std::set<std::string> keys;
  };

  void enter_child() {
    if (!frames_.empty() && !frames_.back().object) ++frames_.back().next;
  }

  /// Path of the innermost open container.
  std::string parent_path() const {
    std::string path;
    for (std::size_t k = 0; k + 1 < frames_.size(); ++k) {
      const Frame& f = frames_[k];
      path += "/" + (f.object ? escape_token(f.key) : std::to_string(f.next - 1));
    }
    return path;
  }

  std::string origin_;
  std::vector<Frame> frames_;
};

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
    return x * metres_per(units_.length);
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
    leg.cone_half_angle = beta * radians_per(units.angle);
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
  r.check_keys(doc, "",
               {"format", "name", "source", "notes", "units", "link_diameter",
                "characteristic_length", "legs", "equilateral", "dynamics"});
  // "dynamics" (optional): the inertial model, read and validated by pmloci::dynamics.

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
    r.fail("", e.what());
  }
  return m;
}

}  // namespace

MechanismFileError::MechanismFileError(const std::string& file, const std::string& path,
                                       const std::string& message)
    : std::runtime_error(error_text(file, path, message)), file_(file), path_(path) {}

Mechanism parse_mechanism(const std::string& text, const std::string& origin) {
  if (text.size() > kMaxMechanismFileBytes) {
    throw MechanismFileError(origin, "",
                             "is " + std::to_string(text.size()) +
                                 " bytes, larger than the limit of " +
                                 std::to_string(kMaxMechanismFileBytes) + " bytes");
  }
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw MechanismFileError(origin, "",
                             "is empty; expected a JSON object (format " +
                                 std::string(kFormatName) + ")");
  }
  PathTracker tracker(origin);
  json doc;
  try {
    doc = json::parse(text, [&tracker](int /*depth*/, json::parse_event_t event, json& parsed) {
      return tracker.on_event(event, parsed);
    });
  } catch (const json::out_of_range& e) {
    // nlohmann reports numbers beyond the range of a double (e.g. 1e400) this way.
    std::string what = e.what();
    const std::string marker = "parsing '";
    const std::size_t at = what.find(marker);
    std::string token;
    if (at != std::string::npos) {
      token = what.substr(at + marker.size());
      if (!token.empty() && token.back() == '\'') token.pop_back();
    }
    throw MechanismFileError(origin, tracker.pending_path(),
                             "must be a finite number; got " +
                                 (token.empty() ? std::string("a number") : shorten(token)) +
                                 ", which is out of the range of a double");
  } catch (const json::exception& e) {
    std::string what = e.what();
    const std::size_t bracket = what.find("] ");
    if (what.rfind("[json.exception.", 0) == 0 && bracket != std::string::npos) {
      what = what.substr(bracket + 2);
    }
    throw MechanismFileError(origin, "", "is not valid JSON: " + what);
  }
  return read_document(doc, origin);
}

Mechanism load_mechanism(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (status.type() == fs::file_type::not_found) {
    throw MechanismFileError(path, "", "no such file; expected a mechanism file (JSON)");
  }
  if (ec) throw MechanismFileError(path, "", "cannot be accessed: " + ec.message());
  if (!fs::is_regular_file(status)) {
    throw MechanismFileError(path, "", "is not a regular file; expected a mechanism file (JSON)");
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw MechanismFileError(path, "", "cannot be accessed: " + ec.message());
  if (size > kMaxMechanismFileBytes) {
    throw MechanismFileError(path, "",
                             "is " + std::to_string(size) + " bytes, larger than the limit of " +
                                 std::to_string(kMaxMechanismFileBytes) + " bytes");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MechanismFileError(path, "", "cannot be opened for reading");
  // Read at most one byte beyond the limit, in case the file grew since its size was taken.
  std::string text(kMaxMechanismFileBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw MechanismFileError(path, "", "could not be read");
  text.resize(static_cast<std::size_t>(in.gcount()));
  return parse_mechanism(text, path);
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
