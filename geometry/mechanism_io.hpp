#pragma once
/// \file mechanism_io.hpp
/// Reading and writing mechanism description files (JSON). The format is documented in
/// data/README.md. Validation is strict: unknown keys, wrong types, non-finite numbers,
/// non-positive lengths, impossible legs (l5 <= l2), coincident attachment points, unknown joint
/// names and wrong actuated-joint counts are errors naming the JSON path and the expected form.

#include <stdexcept>
#include <string>

#include "geometry/input_file_error.hpp"
#include "geometry/mechanism.hpp"

namespace pmloci::geometry {

/// Error in a mechanism file. what() reads "<file>: <json path>: <problem>; expected <form>";
/// json_path() is the JSON Pointer of the offending value, e.g. "/legs/2/l5" ("" for the whole
/// document).
class MechanismFileError : public InputFileError {
 public:
  using InputFileError::InputFileError;
};

/// Maximum size of a mechanism file [bytes]; larger files are rejected before parsing.
inline constexpr std::size_t kMaxMechanismFileBytes = 1 << 20;

/// Loads and validates a mechanism file. @throws MechanismFileError.
Mechanism load_mechanism(const std::string& path);

/// Parses and validates mechanism JSON text; `origin` names the source in messages.
/// @throws MechanismFileError.
Mechanism parse_mechanism(const std::string& text, const std::string& origin = "<string>");

/// Writes the general (per-leg) form in `units` as JSON text; parse_mechanism() reads it back.
std::string mechanism_to_json(const Mechanism& m, const Units& units);

/// The Type II loci of `pmloci derive` and `pmloci analyze` (thesis chapter 4) are those of the
/// actuation cases 1 (theta_i2, theta_i3) and 2 (theta_i1, Dtheta_i3) of three actuated legs
/// (eqs. (4.2), (4.29)); other legs must be passive. @throws MechanismFileError naming `origin`,
/// "/legs", what the file has and what is supported, when `m` has not exactly three actuated legs.
void require_three_actuated_legs(const Mechanism& m, const std::string& origin);

}  // namespace pmloci::geometry
