#include "plotting/dexterity_figure.hpp"

#include <string>

#include "plotting/detail/xy_heat_map.hpp"

namespace pmloci::plotting {

DexterityFigure plot_dexterity_map(const loci::DexterityMap& map, const std::string& dir,
                                   const std::string& stem, const std::string& title) {
  const detail::FigurePaths f = detail::plot_xy_heat_map(
      dir, stem, map.x, map.y,
      [&](std::size_t i, std::size_t j) {
        return map.values(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
      },
      "pmloci dexterity map: x [mm], y [mm], inverse condition number (NaN: unreachable)",
      "set cblabel 'dexterity (inverse condition number)'\nset cbrange [0:*]\n",
      title + "\\nmean " + gnuplot_number(map.mean) + " over " + std::to_string(map.reachable) +
          " reachable nodes",
      "plotting/dexterity_figure.cpp");
  return {f.data, f.script, f.svg, f.png};
}

}  // namespace pmloci::plotting
