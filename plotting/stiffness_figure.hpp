#pragma once
/// \file stiffness_figure.hpp
/// Stiffness map figure with a colour bar: one field of stiffness::StiffnessMap (VJM stiffness of
/// the five-bar manipulator, stiffness/five_bar_stiffness.hpp) drawn by gnuplot as an image,
/// unreachable nodes left blank; SVG and PNG with the script and data next to them, like
/// dexterity_figure.hpp.

#include <string>

#include "stiffness/five_bar_stiffness.hpp"

namespace pmloci::plotting {

/// Which field of the map is drawn.
enum class StiffnessField {
  lambda_min,     ///< log10 of the smallest eigenvalue of the homogeneous stiffness [N/mm]
  translational,  ///< largest translational compliance [mm/N]
  rotational,     ///< largest rotational compliance [rad/(N mm)]
  directional,    ///< compliance along the map's direction [mm/N]
};

struct StiffnessFigure {
  std::string data, script, svg, png;
};

/// Writes DIR/STEM.{dat,gp,svg,png}. Axes in mm; singular nodes (infinite compliance, zero
/// lambda_min) are drawn blank like unreachable ones. @throws std::runtime_error if gnuplot fails.
StiffnessFigure plot_stiffness_map(const stiffness::StiffnessMap& map, StiffnessField field,
                                   const std::string& dir, const std::string& stem,
                                   const std::string& title);

}  // namespace pmloci::plotting
