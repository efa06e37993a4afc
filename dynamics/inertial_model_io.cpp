#include "dynamics/inertial_model_io.hpp"

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <sstream>

#include <nlohmann/json.hpp>

#include "geometry/mechanism_io.hpp"

namespace pmloci::dynamics {
namespace {

using json = nlohmann::json;
using geometry::MechanismFileError;

std::string describe(const json& v) {
  if (v.is_object()) return "an object";
  if (v.is_array()) return "an array of " + std::to_string(v.size()) + " elements";
  std::string text = v.dump();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return text;
}

struct Reader {
  std::string origin;

  [[noreturn]] void fail(const std::string& path, const std::string& message) const {
    throw MechanismFileError(origin, path, message);
  }

  void object(const json& v, const std::string& path, const std::string& form) const {
    if (!v.is_object()) fail(path, "must be " + form + "; got " + describe(v));
  }

  void keys(const json& v, const std::string& path, std::initializer_list<const char*> allowed,
            std::initializer_list<const char*> required) const {
    std::string list;
    for (const char* k : allowed) list += std::string(list.empty() ? "" : ", ") + k;
    for (auto it = v.begin(); it != v.end(); ++it) {
      bool known = false;
      for (const char* k : allowed) known = known || it.key() == k;
      if (!known) fail(path + "/" + it.key(), "unknown key \"" + it.key() + "\"; allowed keys here: " + list);
    }
    for (const char* k : required) {
      if (!v.contains(k)) fail(path + "/" + k, "missing required key; allowed keys here: " + list);
    }
  }

  double number(const json& v, const std::string& path, const std::string& form, double lo,
                bool strict) const {
    if (!v.is_number()) fail(path, "must be " + form + "; got " + describe(v));
    const double x = v.get<double>();
    if (!std::isfinite(x) || (strict ? !(x > lo) : !(x >= lo))) {
      fail(path, "must be " + form + "; got " + describe(v));
    }
    return x;
  }

  Eigen::VectorXd numbers(const json& v, const std::string& path, std::size_t n,
                          const std::string& form) const {
    if (!v.is_array() || v.size() != n) fail(path, "must be " + form + "; got " + describe(v));
    Eigen::VectorXd out(static_cast<Eigen::Index>(n));
    for (std::size_t k = 0; k < n; ++k) {
      if (!v[k].is_number() || !std::isfinite(v[k].get<double>())) {
        fail(path + "/" + std::to_string(k), "must be a finite number (" + form + ")");
      }
      out[static_cast<Eigen::Index>(k)] = v[k].get<double>();
    }
    return out;
  }

  RigidBodyInertia body(const json& v, const std::string& path, const std::string& frame) const {
    object(v, path, "a body object {\"mass\", \"com\", \"inertia\"}");
    keys(v, path, {"mass", "com", "inertia"}, {"mass", "com", "inertia"});
    RigidBodyInertia b;
    b.mass = number(v["mass"], path + "/mass", "a number >= 0 (mass in kg)", 0.0, false);
    b.com = numbers(v["com"], path + "/com", 3,
                    "an array of 3 numbers [x, y, z] (centre of mass in m, " + frame + ")");
    const Eigen::VectorXd in = numbers(
        v["inertia"], path + "/inertia", 6,
        "an array of 6 numbers [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] (kg m^2, about the centre of mass, " +
            frame + " axes)");
    b.inertia << in[0], in[3], in[4], in[3], in[1], in[5], in[4], in[5], in[2];
    try {
      validate_body(b, "body");
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      const auto at = what.find("body: ");
      fail(path + "/inertia",
           (at == std::string::npos ? what : what.substr(at + 6)) +
               "; expected the tensor of a rigid body (positive semi-definite, I1 + I2 >= I3)");
    }
    return b;
  }

  std::array<RigidBodyInertia, kMembersPerLeg> leg(const json& v, const std::string& path) const {
    object(v, path, "an object with the members \"I\", \"II\", \"III\", \"IV\", \"V\"");
    keys(v, path, {"I", "II", "III", "IV", "V"}, {"I", "II", "III", "IV", "V"});
    std::array<RigidBodyInertia, kMembersPerLeg> out;
    for (int r = 0; r < kMembersPerLeg; ++r) {
      out[static_cast<std::size_t>(r)] =
          body(v[member_label(r)], path + "/" + member_label(r), "member frame");
    }
    return out;
  }

  ActuatorModel actuator(const json& v, const std::string& path) const {
    object(v, path, "an actuator object {\"rotor_inertia\", \"gear_ratio\", \"coulomb\", \"viscous\"}");
    keys(v, path, {"rotor_inertia", "gear_ratio", "coulomb", "viscous"},
         {"rotor_inertia", "gear_ratio", "coulomb", "viscous"});
    ActuatorModel a;
    a.rotor_inertia = number(v["rotor_inertia"], path + "/rotor_inertia",
                             "a number >= 0 (kg m^2, about the rotor axis)", 0.0, false);
    a.gear_ratio = number(v["gear_ratio"], path + "/gear_ratio",
                          "a number > 0 (rotor speed / joint speed)", 0.0, true);
    a.coulomb = number(v["coulomb"], path + "/coulomb", "a number >= 0 (N m)", 0.0, false);
    a.viscous = number(v["viscous"], path + "/viscous", "a number >= 0 (N m s/rad)", 0.0, false);
    return a;
  }
};

}  // namespace

std::optional<InertialModel> parse_inertial_model(const std::string& text,
                                                  const geometry::Mechanism& m,
                                                  const std::string& origin) {
  const Reader r{origin};
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {
    r.fail("", std::string("is not valid JSON: ") + e.what());
  }
  if (!doc.is_object() || !doc.contains("dynamics")) return std::nullopt;
  const json& d = doc["dynamics"];
  const std::string p = "/dynamics";
  r.object(d, p, "an object (the inertial model, data/README.md)");
  r.keys(d, p,
         {"units", "notes", "gravity", "coulomb_velocity", "legs", "platform", "actuators"},
         {"units", "gravity", "coulomb_velocity", "legs", "platform", "actuators"});
  if (!d["units"].is_string() || d["units"].get<std::string>() != "SI") {
    r.fail(p + "/units", "must be the string \"SI\" (m, kg, s, rad, N m); got " + describe(d["units"]));
  }
  if (d.contains("notes") && !d["notes"].is_string()) {
    r.fail(p + "/notes", "must be a string; got " + describe(d["notes"]));
  }
  InertialModel model;
  model.gravity = r.numbers(d["gravity"], p + "/gravity", 3,
                            "an array of 3 numbers (gravity acceleration, m/s^2, fixed frame; "
                            "[0, 0, 0] for the statically balanced model of section 5.2.1.2)");
  model.coulomb_velocity = r.number(d["coulomb_velocity"], p + "/coulomb_velocity",
                                    "a number > 0 (v_s of tanh(qd / v_s), rad/s)", 0.0, true);

  const json& legs = d["legs"];
  if (legs.is_array()) {
    if (legs.size() != m.legs.size()) {
      r.fail(p + "/legs", "must be one leg object for all legs or an array of " +
                              std::to_string(m.legs.size()) + " leg objects (one per leg); got " +
                              describe(legs));
    }
    for (std::size_t i = 0; i < legs.size(); ++i) {
      model.legs.push_back(r.leg(legs[i], p + "/legs/" + std::to_string(i)));
    }
  } else {
    model.legs.assign(m.legs.size(), r.leg(legs, p + "/legs"));
  }
  model.platform = r.body(d["platform"], p + "/platform", "platform frame R_p, from C");

  const json& acts = d["actuators"];
  const auto n = static_cast<std::size_t>(m.actuated_count());
  if (acts.is_array()) {
    if (acts.size() != n) {
      r.fail(p + "/actuators", "must be one actuator object for all actuated joints or an array of " +
                                   std::to_string(n) + " (the actuated joints in row order); got " +
                                   describe(acts));
    }
    for (std::size_t a = 0; a < n; ++a) {
      model.actuators.push_back(r.actuator(acts[a], p + "/actuators/" + std::to_string(a)));
    }
  } else {
    model.actuators.assign(n, r.actuator(acts, p + "/actuators"));
  }
  try {
    validate(model, m);
  } catch (const std::invalid_argument& e) {
    r.fail(p, e.what());
  }
  return model;
}

std::optional<InertialModel> load_inertial_model(const std::string& path,
                                                 const geometry::Mechanism& m) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MechanismFileError(path, "", "cannot be opened for reading");
  std::ostringstream text;
  text << in.rdbuf();
  if (text.str().size() > geometry::kMaxMechanismFileBytes) {
    throw MechanismFileError(path, "", "is larger than the limit of 1 MiB");
  }
  return parse_inertial_model(text.str(), m, path);
}

}  // namespace pmloci::dynamics
