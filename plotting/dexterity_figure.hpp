#pragma once
/// \file dexterity_figure.hpp
/// Dexterity map figure with a colour bar (thesis, Fig. 3.9): the map of loci/dexterity_map.hpp
/// drawn by gnuplot as an image, unreachable nodes left blank; SVG and PNG with the script and
/// data next to them.

#include <string>

#include "loci/dexterity_map.hpp"

namespace pmloci::plotting {

struct DexterityFigure {
  std::string data, script, svg, png;
};

/// Writes DIR/STEM.{dat,gp,svg,png}. Axes in mm. @throws std::runtime_error if gnuplot fails.
DexterityFigure plot_dexterity_map(const loci::DexterityMap& map, const std::string& dir,
                                   const std::string& stem, const std::string& title);

}  // namespace pmloci::plotting
