#pragma once
/// \file chain_io.hpp
/// Stiffness model files (JSON), documented in data/stiffness/README.md:
/// - "pmloci-stiffness/1": a manipulator (or a single leg) as VJM chains of elements;
/// - "pmloci-stiffness-orthoglide/1": the parameters of the Orthoglide builders (orthoglide.hpp);
/// - "pmloci-stiffness-five-bar/1": the elastic model of the five-bar legs
///   (five_bar_stiffness.hpp).
/// Every file states its units: "units": {"length": "mm"|"m", "angle": "deg"|"rad",
/// "force": "N"}. Derived units follow: moduli E, G in N/length^2, areas length^2, second moments
/// length^4, compliances length/N (translation), 1/N (coupling), rad/(N length) (rotation;
/// compliances are always per radian). Validation is strict: unknown keys, wrong types,
/// non-finite numbers and impossible values are errors naming the JSON path and expected form.

#include <stdexcept>
#include <string>
#include <vector>

#include "stiffness/five_bar_stiffness.hpp"
#include "stiffness/orthoglide.hpp"
#include "geometry/input_file_error.hpp"
#include "stiffness/vjm_chain.hpp"

namespace pmloci::stiffness {

/// Error in a stiffness file: what() reads "<file>: <json path>: <problem>; expected <form>".
/// Derives from std::invalid_argument (bad input).
class StiffnessFileError : public geometry::InputFileError {
 public:
  using geometry::InputFileError::InputFileError;
};

/// A manipulator read from a "pmloci-stiffness/1" file (lengths in metres inside).
struct StiffnessModelFile {
  std::string name, source;
  std::vector<std::string> leg_names;
  std::vector<Chain> legs;
  bool metres = false;  ///< file length unit was m (else mm)
  bool degrees = true;  ///< file angle unit was deg
};

/// Element types of a leg's "elements" list (lengths and angles in the file's units):
///   {"type": "fixed", "motion": "tx", "value": 310}                 constant elementary transform
///   {"type": "constant", "rotation": [[3x3]], "translation": [3]}   constant transform
///   {"type": "passive", "motion": "rz", "value": 0, "name": "q1"}   passive joint
///   {"type": "coupled", "motion": "ry", "value": 0, "coordinate": "q2", "coefficient": -1}
///                                                                   factor of a named passive joint
///   {"type": "universal", "motions": ["rz", "ry"], "values": [0, 0]}
///   {"type": "actuated", "motion": "tx", "value": 0, "compliance": 2e-5}   V_a + 1-dof spring
///   {"type": "spring6", "compliance": [[6x6]]} | {"type": "spring6", "beam": {E, G, A, Iy, Iz,
///     J, L}} | {"type": "spring6", "tube": {E, G, outer, inner, L}} | add "scale": s (> 0) to
///     multiply the section properties A, Iy, Iz, J by s
///   {"type": "parallelogram", "length": L, "width": d, "angle": q, "bar": {"tube"|"beam": ...},
///     "model": "analytic"|"two_bar"}                                eq. (20) as in orthoglide.hpp
/// @throws StiffnessFileError.
StiffnessModelFile load_stiffness_model(const std::string& path);
StiffnessModelFile parse_stiffness_model(const std::string& text, const std::string& origin);

/// Reads "pmloci-stiffness-orthoglide/1": {"L", "r", "d", "actuator_compliance", "foot": tube or
/// beam, "bar": tube or beam, "puu_leg_scale"}. @throws StiffnessFileError.
OrthoglideParameters load_orthoglide_parameters(const std::string& path);

/// Reads "pmloci-stiffness-five-bar/1": {"actuator_stiffness" [N length/rad], "link1": tube or
/// beam section, "link5": tube or beam section (without L: the lengths are the mechanism's)}.
/// @throws StiffnessFileError.
FiveBarStiffnessModel load_five_bar_model(const std::string& path);

}  // namespace pmloci::stiffness
