#pragma once
/// \file units.hpp
/// Units. Internally pmloci works in metres [m] and radians [rad]. Mechanism files and the
/// command line state their units explicitly ("mm" or "m", "deg" or "rad"); values are converted
/// on input and back on output.

#include <string>

namespace pmloci::geometry {

enum class LengthUnit { millimetre, metre };
enum class AngleUnit { degree, radian };

/// A unit system for input and output.
struct Units {
  LengthUnit length = LengthUnit::metre;
  AngleUnit angle = AngleUnit::radian;
};

/// Metres per `unit` (1e-3 for mm, 1 for m).
double metres_per(LengthUnit unit);
/// Radians per `unit` (pi/180 for deg, 1 for rad).
double radians_per(AngleUnit unit);

/// "mm" or "m".
std::string to_string(LengthUnit unit);
/// "deg" or "rad".
std::string to_string(AngleUnit unit);

/// Parses "mm" or "m". @throws std::invalid_argument naming the expected forms.
LengthUnit parse_length_unit(const std::string& text);
/// Parses "deg" or "rad". @throws std::invalid_argument naming the expected forms.
AngleUnit parse_angle_unit(const std::string& text);

}  // namespace pmloci::geometry
