#include "cli/defaults.hpp"

#include "geometry/orientation.hpp"

namespace pmloci::cli {

namespace {

std::string join(const std::vector<double>& v) {
  std::string s;
  for (std::size_t k = 0; k < v.size(); ++k) s += (k ? "," : "") + csv_number(v[k]);
  return s;
}

/// The values in `from`, written in the length unit of `context` (verbatim if it is `from`).
std::string lengths_in(const std::vector<double>& values, geometry::LengthUnit from, const Context& context) {
  std::vector<double> v = values;
  if (from != context.units.length) {
    for (double& x : v) x = out_length(x * geometry::metres_per(from), context.units);
  }
  return join(v);
}

}  // namespace

std::string text_or_default(const std::string& given, const LengthDefault& d, const Context& context) {
  return given.empty() ? lengths_in({d.value}, d.unit, context) : given;
}

std::string text_or_default(const std::string& given, const LengthsDefault& d, const Context& context) {
  return given.empty() ? lengths_in(d.values, d.unit, context) : given;
}

std::string text_or_default(const std::string& given, const OrientationDefault& d, const Context& context) {
  if (!given.empty()) return given;
  if (d.unit == context.units.angle && context.euler == EulerConvention::standard) {
    return join({d.values[0], d.values[1], d.values[2]});
  }
  const double f = geometry::radians_per(d.unit);
  const geometry::Pose pose{Eigen::Vector3d::Zero(),
                            geometry::rotation_from_euler({d.values[0] * f, d.values[1] * f, d.values[2] * f})};
  const std::array<double, 6> v = values_from_pose(pose, context.units, context.euler);
  return join({v[3], v[4], v[5]});
}

std::string describe(const LengthDefault& d) {
  return csv_number(d.value) + " " + geometry::to_string(d.unit);
}

std::string describe(const LengthsDefault& d) {
  return join(d.values) + " " + geometry::to_string(d.unit);
}

std::string describe(const OrientationDefault& d) {
  return "(" + join({d.values[0], d.values[1], d.values[2]}) + ") " + geometry::to_string(d.unit) +
         " (standard Euler angles, converted to --units and --euler)";
}

}  // namespace pmloci::cli
