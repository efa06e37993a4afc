#pragma once
/// \file inertial_model_io.hpp
/// The optional top-level `dynamics` block of a mechanism file (format in data/README.md,
/// "Dynamics block"). SI units only (`"units": "SI"`: m, kg, s, rad, N m). Validation is strict:
/// every problem is a geometry::MechanismFileError naming the file, the JSON path and the expected
/// form.

#include <optional>
#include <string>

#include "dynamics/inertial_model.hpp"
#include "geometry/mechanism.hpp"

namespace pmloci::dynamics {

/// Reads the `dynamics` block of the mechanism file `path` for the already loaded mechanism `m`.
/// @return nullopt when the file has no `dynamics` block.
/// @throws geometry::MechanismFileError on a malformed block or an unreadable file.
std::optional<InertialModel> load_inertial_model(const std::string& path,
                                                 const geometry::Mechanism& m);

/// Same from JSON text; `origin` names the source in messages.
std::optional<InertialModel> parse_inertial_model(const std::string& text,
                                                  const geometry::Mechanism& m,
                                                  const std::string& origin = "<string>");

}  // namespace pmloci::dynamics
