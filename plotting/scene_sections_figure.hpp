#pragma once
/// \file scene_sections_figure.hpp
/// z-section panels of a LocusScene (locus_scene.hpp), as the thesis's Figs. 4.6 and 4.9: one
/// panel per height with the workspace boundary and every locus layer's curves at that height
/// (e.g. both actuation cases superposed). Axes in mm, equal scales, one legend entry per layer.
/// SVG and PNG with the gnuplot script and data next to them.

#include <string>
#include <vector>

#include "plotting/locus_scene.hpp"

namespace pmloci::plotting {

struct SceneSectionsFigure {
  std::string data, script, svg, png;
  /// Polylines drawn per layer (all panels), in the order of the scene's layers.
  std::vector<int> curves_per_layer;
};

/// Writes and renders DIR/STEM.{dat,gp,svg,png}, (420 n) x 480 px for n heights. A polyline
/// belongs to the panel of height z when all its points have |z_point - z| <= 1e-9 m.
/// @param heights the panels' heights [m] (1 to 6).
/// @throws std::invalid_argument for 0 or more than 6 heights; std::runtime_error if gnuplot
/// fails.
SceneSectionsFigure plot_scene_sections(const LocusScene& scene, const std::vector<double>& heights,
                                        const std::string& dir, const std::string& stem,
                                        const std::string& title);

}  // namespace pmloci::plotting
