#include "dynamics/trajectory.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "geometry/mechanism_io.hpp"

#include "geometry/check.hpp"
#include "geometry/orientation.hpp"

namespace pmloci::dynamics {

void FourierTrajectory::coordinates(double t, Vector6& q, Vector6& qd, Vector6& qdd) const {
  q = q0;
  qd.setZero();
  qdd.setZero();
  for (int l = 1; l <= harmonics(); ++l) {
    const double w = l * base_frequency, s = std::sin(w * t), c = std::cos(w * t);
    for (int k = 0; k < 6; ++k) {
      const double ak = a(k, l - 1), bk = b(k, l - 1);
      q[k] += (ak * s - bk * c) / w;
      qd[k] += ak * c + bk * s;
      qdd[k] += w * (-ak * s + bk * c);
    }
  }
}

PlatformState FourierTrajectory::state(double t) const {
  Vector6 q, qd, qdd;
  coordinates(t, q, qd, qdd);
  return state_from_coordinates(q, qd, qdd);
}

Eigen::VectorXd FourierTrajectory::coefficients() const {
  Eigen::VectorXd c(2 * a.size());
  c << Eigen::Map<const Eigen::VectorXd>(a.data(), a.size()),
      Eigen::Map<const Eigen::VectorXd>(b.data(), b.size());
  return c;
}

void FourierTrajectory::set_coefficients(const Eigen::VectorXd& c) {
  PMLOCI_CHECK_ARG(c.size() == 2 * a.size(), "expected " << 2 * a.size() << " coefficients");
  a = Eigen::Map<const Eigen::MatrixXd>(c.data(), 6, a.cols());
  b = Eigen::Map<const Eigen::MatrixXd>(c.data() + a.size(), 6, a.cols());
}

PlatformState state_from_coordinates(const Vector6& q, const Vector6& qd, const Vector6& qdd) {
  PlatformState st;
  const geometry::EulerAngles e{q[3], q[4], q[5]};
  st.pose = geometry::Pose::from_euler(q.head<3>(), e);
  const Eigen::Matrix3d r = geometry::euler_rate_matrix(e);  // (5.26)
  const double cf = std::cos(q[3]), sf = std::sin(q[3]), ct = std::cos(q[4]), st_ = std::sin(q[4]);
  const double fd = qd[3], td = qd[4];
  Eigen::Matrix3d rd;  // d/dt of (5.26)
  rd << 0.0, -sf * fd, st_ * td * sf - ct * cf * fd,  //
      0.0, cf * fd, -st_ * td * cf - ct * sf * fd,     //
      0.0, 0.0, ct * td;
  st.velocity = qd.head<3>();
  st.acceleration = qdd.head<3>();
  st.angular_velocity = r * qd.tail<3>();
  st.angular_acceleration = r * qdd.tail<3>() + rd * qd.tail<3>();
  return st;
}

FourierTrajectory parse_fourier_trajectory(const std::string& text, const std::string& origin) {
  using json = nlohmann::json;
  auto fail = [&](const std::string& path, const std::string& msg) {
    throw geometry::MechanismFileError(origin, path, msg);
  };
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {
    fail("", std::string("is not valid JSON: ") + e.what());
  }
  if (!doc.is_object()) fail("", "must be an object {q0, base_frequency, a, b}");
  for (auto it = doc.begin(); it != doc.end(); ++it) {
    if (it.key() != "q0" && it.key() != "base_frequency" && it.key() != "a" && it.key() != "b" &&
        it.key() != "notes") {
      fail("/" + it.key(), "unknown key; allowed keys here: q0, base_frequency, a, b, notes");
    }
  }
  for (const char* k : {"q0", "base_frequency", "a", "b"}) {
    if (!doc.contains(k)) fail(std::string("/") + k, "missing required key");
  }
  auto number = [&](const json& v, const std::string& path, const std::string& form) {
    if (!v.is_number() || !std::isfinite(v.get<double>())) fail(path, "must be " + form);
    return v.get<double>();
  };
  FourierTrajectory tr;
  const json& q0 = doc["q0"];
  if (!q0.is_array() || q0.size() != 6) {
    fail("/q0", "must be an array of 6 numbers [x, y, z, phi, theta, psi] (m, rad)");
  }
  for (int k = 0; k < 6; ++k) tr.q0[k] = number(q0[static_cast<std::size_t>(k)], "/q0/" + std::to_string(k), "a number (m or rad)");
  tr.base_frequency = number(doc["base_frequency"], "/base_frequency", "a number > 0 (rad/s)");
  if (!(tr.base_frequency > 0.0)) fail("/base_frequency", "must be a number > 0 (rad/s)");
  std::size_t harmonics = 0;
  for (const char* k : {"a", "b"}) {
    const json& m = doc[k];
    const std::string path = std::string("/") + k;
    if (!m.is_array() || m.size() != 6) fail(path, "must be an array of 6 arrays of L numbers (one per coordinate)");
    for (std::size_t r = 0; r < 6; ++r) {
      if (!m[r].is_array() || m[r].empty()) fail(path + "/" + std::to_string(r), "must be an array of L >= 1 numbers");
      if (harmonics == 0) harmonics = m[r].size();
      if (m[r].size() != harmonics) {
        fail(path + "/" + std::to_string(r), "must have " + std::to_string(harmonics) + " numbers like the others");
      }
    }
  }
  tr.a.resize(6, static_cast<Eigen::Index>(harmonics));
  tr.b.resize(6, static_cast<Eigen::Index>(harmonics));
  for (std::size_t r = 0; r < 6; ++r) {
    for (std::size_t l = 0; l < harmonics; ++l) {
      const std::string suffix = "/" + std::to_string(r) + "/" + std::to_string(l);
      tr.a(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(l)) = number(doc["a"][r][l], "/a" + suffix, "a number (m/s or rad/s)");
      tr.b(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(l)) = number(doc["b"][r][l], "/b" + suffix, "a number (m/s or rad/s)");
    }
  }
  return tr;
}

namespace {
std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw geometry::MechanismFileError(path, "", "cannot be opened for reading");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

FourierTrajectory load_fourier_trajectory(const std::string& path) {
  return parse_fourier_trajectory(read_text(path), path);
}

std::vector<TrajectorySample> load_trajectory_csv(const std::string& path) {
  std::istringstream in(read_text(path));
  std::string line;
  int number = 0;
  bool header = false;
  std::vector<TrajectorySample> out;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    const std::string where = "line " + std::to_string(number);
    if (!header) {
      if (line != kTrajectoryCsvHeader) {
        throw geometry::MechanismFileError(path, where, std::string("the header must be ") + kTrajectoryCsvHeader + " (SI units)");
      }
      header = true;
      continue;
    }
    std::vector<double> v;
    std::istringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ',')) {
      std::size_t used = 0;
      double x = 0.0;
      try {
        x = std::stod(field, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || !std::isfinite(x)) {
        throw geometry::MechanismFileError(path, where + ", column " + std::to_string(v.size() + 1), "must be a finite number; got \"" + field + "\"");
      }
      v.push_back(x);
    }
    if (v.size() != 19) {
      throw geometry::MechanismFileError(path, where, "must have 19 numbers (" + std::string(kTrajectoryCsvHeader) + "); got " + std::to_string(v.size()));
    }
    if (!out.empty() && !(v[0] > out.back().t)) {
      throw geometry::MechanismFileError(path, where + ", column 1", "times must increase strictly");
    }
    Vector6 q, qd, qdd;
    for (int k = 0; k < 6; ++k) {
      q[k] = v[static_cast<std::size_t>(1 + k)];
      qd[k] = v[static_cast<std::size_t>(7 + k)];
      qdd[k] = v[static_cast<std::size_t>(13 + k)];
    }
    out.push_back({v[0], state_from_coordinates(q, qd, qdd)});
  }
  if (!header) throw geometry::MechanismFileError(path, "", std::string("is empty; expected the header ") + kTrajectoryCsvHeader);
  return out;
}

}  // namespace pmloci::dynamics
