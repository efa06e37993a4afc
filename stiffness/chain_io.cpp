#include "stiffness/chain_io.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "geometry/json_reader.hpp"

namespace pmloci::stiffness {

namespace {

using Json = nlohmann::json;

/// Strict reader of one file: every error names the file, the JSON path and the expected form.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& problem,
                         const std::string& expected) const {
    throw StiffnessFileError(file_, path, problem + "; expected " + expected);
  }

  void keys(const Json& j, const std::string& path, const std::set<std::string>& allowed) const {
    if (!j.is_object()) fail(path, "not an object", "a JSON object");
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (!allowed.count(it.key())) {
        std::string list;
        for (const std::string& k : allowed) list += (list.empty() ? "" : ", ") + k;
        fail(path + "/" + it.key(), "unknown key", "one of " + list);
      }
    }
  }
  const Json& at(const Json& j, const std::string& path, const std::string& key,
                 const std::string& expected) const {
    if (!j.contains(key)) fail(path + "/" + key, "missing", expected);
    return j.at(key);
  }
  double number(const Json& j, const std::string& path, const std::string& expected) const {
    if (!j.is_number()) fail(path, "not a number", expected);
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(path, "not finite", expected);
    return v;
  }
  double number(const Json& obj, const std::string& path, const std::string& key,
                const std::string& expected) const {
    return number(at(obj, path, key, expected), path + "/" + key, expected);
  }
  double positive(const Json& obj, const std::string& path, const std::string& key,
                  const std::string& expected) const {
    const double v = number(obj, path, key, expected);
    if (!(v > 0.0)) fail(path + "/" + key, "must be > 0, got " + geometry::describe_json(at(obj, path, key, expected)), expected);
    return v;
  }
  /// A number > 0 at obj[key] times `factor` (file unit -> SI); fails if the product is not a
  /// finite number > 0 (e.g. 5e-324 mm is 0 m), quoting the value as written.
  double positive(const Json& obj, const std::string& path, const std::string& key,
                  const std::string& expected, double factor) const {
    const double v = positive(obj, path, key, expected) * factor;
    if (!(v > 0.0 && std::isfinite(v))) {
      fail(path + "/" + key,
           "got " + geometry::describe_json(obj.at(key)) +
               ", which is not a representable number > 0 after conversion to SI units",
           expected);
    }
    return v;
  }
  std::string text(const Json& obj, const std::string& path, const std::string& key,
                   const std::string& expected) const {
    const Json& j = at(obj, path, key, expected);
    if (!j.is_string()) fail(path + "/" + key, "not a string", expected);
    return j.get<std::string>();
  }
  Eigen::MatrixXd matrix(const Json& j, const std::string& path, int rows, int cols,
                         const std::string& expected) const {
    if (!j.is_array() || static_cast<int>(j.size()) != rows) fail(path, "wrong shape", expected);
    Eigen::MatrixXd M(rows, cols);
    for (int r = 0; r < rows; ++r) {
      const Json& row = j[static_cast<std::size_t>(r)];
      const std::string rp = path + "/" + std::to_string(r);
      if (!row.is_array() || static_cast<int>(row.size()) != cols) fail(rp, "wrong shape", expected);
      for (int c = 0; c < cols; ++c) {
        M(r, c) = number(row[static_cast<std::size_t>(c)], rp + "/" + std::to_string(c), expected);
      }
    }
    return M;
  }
  Motion motion(const Json& obj, const std::string& path, const std::string& key) const {
    const std::string name = text(obj, path, key, "one of rx, ry, rz, tx, ty, tz");
    try {
      return parse_motion(name);
    } catch (const std::invalid_argument&) {
      fail(path + "/" + key, "unknown motion \"" + name + "\"", "one of rx, ry, rz, tx, ty, tz");
    }
  }

  // Units: length factor to metres, angle factor to radians.
  void units(const Json& root) {
    const Json& u = at(root, "", "units",
                       "{\"length\": \"mm\" or \"m\", \"angle\": \"deg\" or \"rad\", \"force\": \"N\"}");
    keys(u, "/units", {"length", "angle", "force"});
    const std::string len = text(u, "/units", "length", "\"mm\" or \"m\"");
    const std::string ang = text(u, "/units", "angle", "\"deg\" or \"rad\"");
    const std::string force = text(u, "/units", "force", "\"N\"");
    if (len == "mm") {
      length_ = 1e-3;
    } else if (len == "m") {
      length_ = 1.0;
    } else {
      fail("/units/length", "unknown unit \"" + len + "\"", "\"mm\" or \"m\"");
    }
    if (ang == "deg") {
      angle_ = M_PI / 180.0;
    } else if (ang == "rad") {
      angle_ = 1.0;
    } else {
      fail("/units/angle", "unknown unit \"" + ang + "\"", "\"deg\" or \"rad\"");
    }
    if (force != "N") fail("/units/force", "unknown unit \"" + force + "\"", "\"N\"");
  }
  void format(const Json& root, const std::string& expected_format) const {
    if (!root.is_object()) fail("", "not an object", "a JSON object");
    const std::string f = text(root, "", "format", "\"" + expected_format + "\"");
    if (f != expected_format) fail("/format", "unknown format \"" + f + "\"", "\"" + expected_format + "\"");
  }

  double length() const { return length_; }
  double angle() const { return angle_; }
  /// Value of a motion in SI: lengths for translations, angles for rotations.
  double motion_value(Motion m, double v) const {
    return (m == Motion::tx || m == Motion::ty || m == Motion::tz) ? v * length_ : v * angle_;
  }

  /// A section {"tube": {...}} or {"beam": {...}}; `with_length` reads "L" too.
  BeamSection section(const Json& holder, const std::string& path, double* L) const {
    const bool tube = holder.contains("tube"), beam = holder.contains("beam");
    const std::string expected =
        "\"tube\": {E, G, outer, inner" + std::string(L ? ", L" : "") +
        "} or \"beam\": {E, G, A, Iy, Iz, J" + std::string(L ? ", L" : "") + "}";
    if (tube == beam) fail(path, "needs exactly one of \"tube\" and \"beam\"", expected);
    const double stress = 1.0 / (length_ * length_);  // N/length^2 -> Pa
    BeamSection s;
    if (tube) {
      const Json& t = holder.at("tube");
      const std::string p = path + "/tube";
      std::set<std::string> allowed{"E", "G", "outer", "inner"};
      if (L) allowed.insert("L");
      keys(t, p, allowed);
      const double E = positive(t, p, "E", "Young's modulus > 0 in N/length^2", stress);
      const double G = positive(t, p, "G", "shear modulus > 0 in N/length^2", stress);
      const double outer = positive(t, p, "outer", "outer diameter > 0 in the length unit", length_);
      const double inner = number(t, p, "inner", "inner diameter >= 0 (0: solid)") * length_;
      if (!(inner >= 0.0 && inner < outer)) fail(p + "/inner", "must be in [0, outer)", "0 <= inner < outer");
      s = tube_section(E, G, outer, inner);
      if (L) *L = positive(t, p, "L", "length > 0 in the length unit", length_);
    } else {
      const Json& b = holder.at("beam");
      const std::string p = path + "/beam";
      std::set<std::string> allowed{"E", "G", "A", "Iy", "Iz", "J"};
      if (L) allowed.insert("L");
      keys(b, p, allowed);
      const double l2 = length_ * length_;
      s.E = positive(b, p, "E", "Young's modulus > 0 in N/length^2", stress);
      s.G = positive(b, p, "G", "shear modulus > 0 in N/length^2", stress);
      s.A = positive(b, p, "A", "area > 0 in length^2", l2);
      s.Iy = positive(b, p, "Iy", "second moment > 0 in length^4", l2 * l2);
      s.Iz = positive(b, p, "Iz", "second moment > 0 in length^4", l2 * l2);
      s.J = positive(b, p, "J", "torsion constant > 0 in length^4", l2 * l2);
      if (L) *L = positive(b, p, "L", "length > 0 in the length unit", length_);
    }
    if (holder.contains("scale")) {
      const double k = positive(holder, path, "scale", "a factor > 0 on A, Iy, Iz, J");
      s.A *= k;
      s.Iy *= k;
      s.Iz *= k;
      s.J *= k;
    }
    return s;
  }

  /// A 6 x 6 compliance matrix in file units -> SI.
  Matrix6 compliance(const Json& j, const std::string& path) const {
    const std::string expected =
        "a symmetric positive semidefinite 6 x 6 array (length/N, 1/N, rad/(N length) blocks)";
    Matrix6 C = matrix(j, path, 6, 6, expected);
    C.topLeftCorner<3, 3>() *= length_;
    C.bottomRightCorner<3, 3>() /= length_;
    try {
      check_compliance(C, "compliance");
    } catch (const std::invalid_argument& e) {
      fail(path, e.what(), expected);
    }
    return C;
  }

 private:
  std::string file_;
  double length_ = 1e-3, angle_ = M_PI / 180.0;
};

/// Limits of every stiffness file format (a five-bar model needs 3 levels, a leg file 6).
geometry::JsonLimits limits(const std::string& format) {
  geometry::JsonLimits l;
  l.max_bytes = std::size_t{1} << 20;
  l.max_depth = 32;
  l.format = format;
  l.needed_depth = 6;
  return l;
}

/// Reads `path` through the strict JSON layer (json_reader.hpp).
/// @throws StiffnessFileError naming the file and the JSON path.
Json parse_file(const std::string& path, const std::string& format) {
  try {
    return geometry::read_json_file(path, limits(format));
  } catch (const geometry::InputFileError& e) {
    throw StiffnessFileError(e.file(), e.json_path(), e.problem());
  }
}

void read_element(const Reader& rd, const Json& e, const std::string& p, Chain& c,
                  std::map<std::string, Chain::Coordinate>& named) {
  const std::string type = rd.text(e, p, "type",
                                   "one of fixed, constant, passive, coupled, universal, actuated, "
                                   "spring6, parallelogram");
  if (type == "fixed") {
    rd.keys(e, p, {"type", "motion", "value"});
    const Motion m = rd.motion(e, p, "motion");
    c.add_fixed(m, rd.motion_value(m, rd.number(e, p, "value", "a number (length or angle unit)")));
  } else if (type == "constant") {
    rd.keys(e, p, {"type", "rotation", "translation"});
    Transform T = Transform::Identity();
    T.topLeftCorner<3, 3>() = rd.matrix(rd.at(e, p, "rotation", "a 3 x 3 rotation matrix"),
                                        p + "/rotation", 3, 3, "a 3 x 3 rotation matrix");
    const Json& tr = rd.at(e, p, "translation", "[x, y, z] in the length unit");
    if (!tr.is_array() || tr.size() != 3) rd.fail(p + "/translation", "wrong shape", "[x, y, z] in the length unit");
    for (std::size_t k = 0; k < 3; ++k) {
      T(static_cast<Eigen::Index>(k), 3) =
          rd.number(tr[k], p + "/translation/" + std::to_string(k), "a length") * rd.length();
    }
    try {
      c.add_constant(T);
    } catch (const std::invalid_argument& ex) {
      rd.fail(p + "/rotation", ex.what(), "a proper orthogonal 3 x 3 matrix");
    }
  } else if (type == "passive") {
    rd.keys(e, p, {"type", "motion", "value", "name"});
    const Motion m = rd.motion(e, p, "motion");
    const double v = rd.motion_value(m, rd.number(e, p, "value", "the nominal value"));
    std::string name = e.contains("name") ? rd.text(e, p, "name", "a string") : "";
    if (!name.empty() && named.count(name)) rd.fail(p + "/name", "duplicate name \"" + name + "\"", "a unique name");
    const Chain::Coordinate q = c.add_passive(m, v, name);
    if (!name.empty()) named[name] = q;
  } else if (type == "coupled") {
    rd.keys(e, p, {"type", "motion", "value", "coordinate", "coefficient"});
    const Motion m = rd.motion(e, p, "motion");
    const double v = rd.motion_value(m, rd.number(e, p, "value", "the nominal value"));
    const std::string name = rd.text(e, p, "coordinate", "the name of an earlier passive joint");
    if (!named.count(name)) rd.fail(p + "/coordinate", "unknown coordinate \"" + name + "\"", "the name of an earlier passive joint");
    c.add_joint(m, v, named[name], rd.number(e, p, "coefficient", "a number"));
  } else if (type == "universal") {
    rd.keys(e, p, {"type", "motions", "values"});
    const Json& ms = rd.at(e, p, "motions", "[\"rz\", \"ry\"] (two different rotations)");
    const Json& vs = rd.at(e, p, "values", "[q1, q2] in the angle unit");
    if (!ms.is_array() || ms.size() != 2 || !ms[0].is_string() || !ms[1].is_string())
      rd.fail(p + "/motions", "wrong form", "two rotation names, e.g. [\"rz\", \"ry\"]");
    if (!vs.is_array() || vs.size() != 2) rd.fail(p + "/values", "wrong form", "[q1, q2] in the angle unit");
    Motion m[2];
    double v[2];
    for (std::size_t k = 0; k < 2; ++k) {
      const std::string mp = p + "/motions/" + std::to_string(k);
      try {
        m[k] = parse_motion(ms[k].get<std::string>());
      } catch (const std::invalid_argument&) {
        rd.fail(mp, "unknown motion", "rx, ry or rz");
      }
      v[k] = rd.number(vs[k], p + "/values/" + std::to_string(k), "an angle") * rd.angle();
    }
    try {
      c.add_universal(m[0], v[0], m[1], v[1]);
    } catch (const std::invalid_argument& ex) {
      rd.fail(p + "/motions", ex.what(), "two rotations about different axes");
    }
  } else if (type == "actuated") {
    rd.keys(e, p, {"type", "motion", "value", "compliance"});
    const Motion m = rd.motion(e, p, "motion");
    const bool rot = m == Motion::rx || m == Motion::ry || m == Motion::rz;
    const double v = rd.motion_value(m, rd.number(e, p, "value", "the actuator's nominal value"));
    double comp = rd.number(e, p, "compliance",
                            rot ? "compliance >= 0 in rad/(N length)" : "compliance >= 0 in length/N");
    if (comp < 0.0) rd.fail(p + "/compliance", "negative", "a compliance >= 0");
    comp = rot ? comp / rd.length() : comp * rd.length();
    c.add_actuated(m, v, comp);
  } else if (type == "spring6") {
    rd.keys(e, p, {"type", "compliance", "beam", "tube", "scale"});
    if (e.contains("compliance")) {
      if (e.contains("beam") || e.contains("tube") || e.contains("scale"))
        rd.fail(p, "\"compliance\" excludes \"beam\", \"tube\", \"scale\"", "one compliance description");
      c.add_spring6(rd.compliance(e.at("compliance"), p + "/compliance"));
    } else {
      double L = 0.0;
      const BeamSection s = rd.section(e, p, &L);
      c.add_spring6(beam_compliance(s, L));
    }
  } else if (type == "parallelogram") {
    rd.keys(e, p, {"type", "length", "width", "angle", "bar", "model"});
    const double L = rd.positive(e, p, "length", "bar length > 0 in the length unit", rd.length());
    const double d = rd.positive(e, p, "width", "width > 0 in the length unit", rd.length());
    const double q = rd.number(e, p, "angle", "bar angle q in the angle unit") * rd.angle();
    const std::string model = rd.text(e, p, "model", "\"analytic\" or \"two_bar\"");
    if (model != "analytic" && model != "two_bar") rd.fail(p + "/model", "unknown model", "\"analytic\" or \"two_bar\"");
    const Json& bar = rd.at(e, p, "bar", "{\"tube\": ...} or {\"beam\": ...} without L");
    rd.keys(bar, p + "/bar", {"tube", "beam", "scale"});
    const Matrix6 Cb = beam_compliance(rd.section(bar, p + "/bar", nullptr), L);
    const Matrix6 K = model == "analytic" ? parallelogram_stiffness_analytic(Cb, d, q)
                                          : parallelogram_stiffness_two_bar(Cb, L, d, q);
    const Matrix6 C = compliance_pseudo_inverse(K);
    const Chain::Coordinate qc = c.add_passive(Motion::ry, q, "parallelogram");
    c.add_fixed(Motion::tx, L);
    c.add_spring6(C);
    c.add_joint(Motion::ry, -q, qc, -1.0);
  } else {
    rd.fail(p + "/type", "unknown element type \"" + type + "\"",
            "one of fixed, constant, passive, coupled, universal, actuated, spring6, parallelogram");
  }
}


constexpr const char* kModelFormat = "pmloci-stiffness/1";

StiffnessModelFile model_from_json(const Json& root, const std::string& origin) {
  Reader rd(origin);
  rd.format(root, kModelFormat);
  rd.keys(root, "", {"format", "name", "source", "notes", "units", "legs"});
  rd.units(root);
  StiffnessModelFile out;
  out.name = root.contains("name") ? rd.text(root, "", "name", "a string") : "";
  out.source = root.contains("source") ? rd.text(root, "", "source", "a string") : "";
  if (root.contains("notes")) rd.text(root, "", "notes", "a string");
  out.metres = rd.length() == 1.0;
  out.degrees = rd.angle() != 1.0;
  const Json& legs = rd.at(root, "", "legs", "a non-empty array of legs {\"name\", \"elements\"}");
  if (!legs.is_array() || legs.empty()) rd.fail("/legs", "not a non-empty array", "a non-empty array of legs");
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const std::string p = "/legs/" + std::to_string(i);
    rd.keys(legs[i], p, {"name", "elements"});
    out.leg_names.push_back(legs[i].contains("name") ? rd.text(legs[i], p, "name", "a string")
                                                     : "leg " + std::to_string(i + 1));
    const Json& els = rd.at(legs[i], p, "elements", "a non-empty array of elements");
    if (!els.is_array() || els.empty()) rd.fail(p + "/elements", "not a non-empty array", "a non-empty array of elements");
    Chain c;
    std::map<std::string, Chain::Coordinate> named;
    for (std::size_t k = 0; k < els.size(); ++k) {
      const std::string ep = p + "/elements/" + std::to_string(k);
      try {
        read_element(rd, els[k], ep, c, named);
      } catch (const StiffnessFileError&) {
        throw;
      } catch (const std::invalid_argument& e) {
        rd.fail(ep, e.what(), "a valid element");
      }
    }
    out.legs.push_back(std::move(c));
  }
  // Every leg must end at the same point (eq. (13)).
  const Eigen::Vector3d end = out.legs.front().forward().topRightCorner<3, 1>();
  for (std::size_t i = 1; i < out.legs.size(); ++i) {
    const Eigen::Vector3d e = out.legs[i].forward().topRightCorner<3, 1>();
    if ((e - end).norm() > 1e-9)
      rd.fail("/legs/" + std::to_string(i), "the leg does not end where leg 1 ends",
              "every leg ending at the platform reference point");
  }
  return out;
}

}  // namespace

StiffnessModelFile parse_stiffness_model(const std::string& text, const std::string& origin) {
  Json root;
  try {
    root = geometry::parse_json_strict(text, origin, limits(kModelFormat));
  } catch (const geometry::InputFileError& e) {
    throw StiffnessFileError(e.file(), e.json_path(), e.problem());
  }
  return model_from_json(root, origin);
}

StiffnessModelFile load_stiffness_model(const std::string& path) {
  return model_from_json(parse_file(path, kModelFormat), path);
}

OrthoglideParameters load_orthoglide_parameters(const std::string& path) {
  const Json root = parse_file(path, "pmloci-stiffness-orthoglide/1");
  Reader rd(path);
  rd.format(root, "pmloci-stiffness-orthoglide/1");
  rd.keys(root, "", {"format", "name", "source", "notes", "units", "L", "r", "d",
                     "actuator_compliance", "foot", "bar", "puu_leg_scale"});
  rd.units(root);
  OrthoglideParameters p;
  p.L = rd.positive(root, "", "L", "leg length > 0 in the length unit", rd.length());
  p.r = rd.number(root, "", "r", "platform offset >= 0 in the length unit") * rd.length();
  if (p.r < 0.0) rd.fail("/r", "negative", "platform offset >= 0");
  p.d = rd.positive(root, "", "d", "parallelogram width > 0 in the length unit", rd.length());
  p.actuator_compliance =
      rd.positive(root, "", "actuator_compliance", "compliance > 0 in length/N", rd.length());
  double Lf = 0.0;
  const BeamSection foot = rd.section(rd.at(root, "", "foot", "{\"tube\"|\"beam\": {..., L}}"), "/foot", &Lf);
  p.foot_compliance = beam_compliance(foot, Lf);
  const Json& bar = rd.at(root, "", "bar", "{\"tube\"|\"beam\": {...}} without L (L is the leg length)");
  rd.keys(bar, "/bar", {"tube", "beam"});
  BeamSection s = rd.section(bar, "/bar", nullptr);
  p.bar_compliance = beam_compliance(s, p.L);
  const double k = rd.positive(root, "", "puu_leg_scale", "factor > 0 on the bar section for the 3-PUU leg");
  s.A *= k;
  s.Iy *= k;
  s.Iz *= k;
  s.J *= k;
  p.puu_leg_compliance = beam_compliance(s, p.L);
  return p;
}

FiveBarStiffnessModel load_five_bar_model(const std::string& path) {
  const Json root = parse_file(path, "pmloci-stiffness-five-bar/1");
  Reader rd(path);
  rd.format(root, "pmloci-stiffness-five-bar/1");
  rd.keys(root, "", {"format", "name", "source", "notes", "units", "actuator_stiffness", "link1", "link5"});
  rd.units(root);
  FiveBarStiffnessModel m;
  m.actuator_stiffness =
      rd.positive(root, "", "actuator_stiffness", "stiffness > 0 in N length/rad", rd.length());
  for (const char* key : {"link1", "link5"}) {
    const Json& j = rd.at(root, "", key, "{\"tube\"|\"beam\": {...}} without L");
    rd.keys(j, std::string("/") + key, {"tube", "beam"});
    (std::string(key) == "link1" ? m.link1 : m.link5) = rd.section(j, std::string("/") + key, nullptr);
  }
  return m;
}

}  // namespace pmloci::stiffness
