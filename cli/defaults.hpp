#pragma once
/// \file defaults.hpp
/// Numeric option defaults with their units. A default is stated in SI (m, rad) or as a rotation
/// in the standard Euler angles (1.1), and converted to the text the user would have typed in the
/// command's units (--units, default the mechanism file's) and Euler convention (--euler), so an
/// absent option and the option given with the converted value are the same run, whatever the
/// units of the file. Options with such defaults are declared as empty strings.

#include <array>
#include <string>
#include <vector>

#include "cli/common.hpp"
#include "geometry/units.hpp"

namespace pmloci::cli {

/// A default length and the unit it is stated in, e.g. {200, millimetre}.
struct LengthDefault {
  double value = 0.0;
  geometry::LengthUnit unit = geometry::LengthUnit::metre;
};
/// A default list of lengths ("x,y") in one unit.
struct LengthsDefault {
  std::vector<double> values;
  geometry::LengthUnit unit = geometry::LengthUnit::metre;
};
/// A default orientation: standard Euler angles (1.1) in `unit`.
struct OrientationDefault {
  std::array<double, 3> values{};
  geometry::AngleUnit unit = geometry::AngleUnit::radian;
};

/// `given` if not empty, else the default written in the length unit of `context`.
std::string text_or_default(const std::string& given, const LengthDefault& d, const Context& context);
/// `given` if not empty, else the lengths written in the length unit of `context`, comma separated.
std::string text_or_default(const std::string& given, const LengthsDefault& d, const Context& context);
/// `given` if not empty, else "phi,theta,psi" of the default rotation in the angle unit and
/// Euler convention of `context`.
std::string text_or_default(const std::string& given, const OrientationDefault& d, const Context& context);

/// Help text of a default with its unit: "200 mm", "(15, 0, 0) deg (standard Euler angles)".
std::string describe(const LengthDefault& d);
std::string describe(const LengthsDefault& d);
std::string describe(const OrientationDefault& d);

}  // namespace pmloci::cli
