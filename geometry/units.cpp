#include "geometry/units.hpp"

#include <cmath>

#include "geometry/check.hpp"

namespace pmloci::geometry {

double metres_per(LengthUnit unit) { return unit == LengthUnit::millimetre ? 1e-3 : 1.0; }

double radians_per(AngleUnit unit) { return unit == AngleUnit::degree ? M_PI / 180.0 : 1.0; }

std::string to_string(LengthUnit unit) { return unit == LengthUnit::millimetre ? "mm" : "m"; }

std::string to_string(AngleUnit unit) { return unit == AngleUnit::degree ? "deg" : "rad"; }

LengthUnit parse_length_unit(const std::string& text) {
  if (text == "mm") return LengthUnit::millimetre;
  if (text == "m") return LengthUnit::metre;
  PMLOCI_CHECK_ARG(false, "length unit must be \"mm\" or \"m\", got \"" << text << "\"");
  return LengthUnit::metre;
}

AngleUnit parse_angle_unit(const std::string& text) {
  if (text == "deg") return AngleUnit::degree;
  if (text == "rad") return AngleUnit::radian;
  PMLOCI_CHECK_ARG(false, "angle unit must be \"deg\" or \"rad\", got \"" << text << "\"");
  return AngleUnit::radian;
}

}  // namespace pmloci::geometry
