/// \file convert.cpp
/// Python/numpy conversions (convert.hpp).
#include "convert.hpp"

#include <cmath>
#include <stdexcept>


namespace pmloci::python {

geometry::Units resolve_units(const geometry::Mechanism& m, const py::object& units) {
  if (units.is_none()) return m.file_units;
  std::vector<std::string> parts;
  if (py::isinstance<py::str>(units)) {
    const std::string text = units.cast<std::string>();
    const auto comma = text.find(',');
    if (comma != std::string::npos) parts = {text.substr(0, comma), text.substr(comma + 1)};
  } else if (py::isinstance<py::tuple>(units) || py::isinstance<py::list>(units)) {
    for (const py::handle item : units) parts.push_back(py::str(item).cast<std::string>());
  }
  if (parts.size() == 2) {
    return geometry::Units{geometry::parse_length_unit(parts[0]), geometry::parse_angle_unit(parts[1])};
  }
  throw std::invalid_argument(
      "units: expected None (the file's units), \"mm,deg\"-style text or a (length, angle) tuple "
      "with length mm|m and angle deg|rad");
}

bool is_modified_euler(const std::string& euler) {
  if (euler == "standard") return false;
  if (euler == "modified") return true;
  throw std::invalid_argument("euler: expected \"standard\" (eq. (1.1)) or \"modified\" (eq. (3.17)), got \"" +
                              euler + "\"");
}

namespace {
Eigen::Matrix3d rotation(double phi, double theta, double psi, bool modified) {
  const geometry::EulerAngles e{phi, theta, psi};
  return modified ? geometry::rotation_from_modified_euler(e) : geometry::rotation_from_euler(e);
}
}  // namespace

std::vector<geometry::Pose> poses_from_array(const Array& poses, const geometry::Units& units,
                                             const std::string& euler) {
  const bool modified = is_modified_euler(euler);
  const bool one = poses.ndim() == 1 && poses.shape(0) == 6;
  if (!one && !(poses.ndim() == 2 && poses.shape(1) == 6))
    throw std::invalid_argument(
        "poses: expected an (N, 6) array (or one (6,) pose) of [x, y, z, phi, theta, psi]");
  const py::ssize_t n = one ? 1 : poses.shape(0);
  const double* v = poses.data();
  const double mpl = geometry::metres_per(units.length), rpa = geometry::radians_per(units.angle);
  std::vector<geometry::Pose> out(static_cast<std::size_t>(n));
  for (py::ssize_t i = 0; i < n; ++i) {
    const double* q = v + 6 * i;
    for (int k = 0; k < 6; ++k) {
      if (!std::isfinite(q[k]))
        throw std::invalid_argument("poses: row " + std::to_string(i) + ", column " +
                                    std::to_string(k) + " is not a finite number");
    }
    out[static_cast<std::size_t>(i)] =
        geometry::Pose{Eigen::Vector3d(q[0], q[1], q[2]) * mpl,
                       rotation(q[3] * rpa, q[4] * rpa, q[5] * rpa, modified)};
  }
  return out;
}

Eigen::Matrix3d rotation_from_array(const Array& orientation, const geometry::Units& units,
                                    const std::string& euler) {
  if (orientation.ndim() != 1 || orientation.shape(0) != 3)
    throw std::invalid_argument("orientation: expected 3 angles (phi, theta, psi)");
  const double* o = orientation.data();
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(o[k])) throw std::invalid_argument("orientation: angles must be finite");
  }
  const double rpa = geometry::radians_per(units.angle);
  return rotation(o[0] * rpa, o[1] * rpa, o[2] * rpa, is_modified_euler(euler));
}

py::array_t<double> new_array(std::vector<py::ssize_t> shape) { return py::array_t<double>(shape); }

py::object fraction(const std::string& rational) {
  return py::module_::import("fractions").attr("Fraction")(rational);
}

py::tuple units_tuple(const geometry::Units& units) {
  return py::make_tuple(geometry::to_string(units.length), geometry::to_string(units.angle));
}

}  // namespace pmloci::python
