#include "plotting/stiffness_figure.hpp"

#include <cmath>
#include <string>

#include "plotting/detail/xy_heat_map.hpp"

namespace pmloci::plotting {

namespace {

/// Display value of one node in the figure's units (NaN: blank).
double display(const stiffness::StiffnessMap& map, StiffnessField field, Eigen::Index i,
               Eigen::Index j) {
  switch (field) {
    case StiffnessField::lambda_min: {
      const double v = 1e-3 * map.lambda_min(i, j);  // N/m -> N/mm
      return v > 0.0 ? std::log10(v) : std::nan("");
    }
    case StiffnessField::translational:
      return 1e3 * map.translational(i, j);  // m/N -> mm/N
    case StiffnessField::rotational:
      return 1e-3 * map.rotational(i, j);  // rad/(N m) -> rad/(N mm)
    case StiffnessField::directional:
      return 1e3 * map.directional(i, j);
  }
  return std::nan("");
}

const char* label(StiffnessField field) {
  switch (field) {
    case StiffnessField::lambda_min:
      return "log10 smallest eigenvalue of K_h [N/mm]";
    case StiffnessField::translational:
      return "largest translational compliance [mm/N]";
    case StiffnessField::rotational:
      return "largest rotational compliance [rad/(N mm)]";
    case StiffnessField::directional:
      return "compliance along the direction [mm/N]";
  }
  return "";
}

}  // namespace

StiffnessFigure plot_stiffness_map(const stiffness::StiffnessMap& map, StiffnessField field,
                                   const std::string& dir, const std::string& stem,
                                   const std::string& title) {
  const detail::FigurePaths f = detail::plot_xy_heat_map(
      dir, stem, map.x, map.y,
      [&](std::size_t i, std::size_t j) {
        return display(map, field, static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
      },
      std::string("pmloci stiffness map: x [mm], y [mm], ") + label(field) +
          " (NaN: unreachable or singular)",
      std::string("set cblabel '") + label(field) + "'\n",
      title + "\\n" + std::to_string(map.reachable) + " reachable nodes",
      "plotting/stiffness_figure.cpp");
  return {f.data, f.script, f.svg, f.png};
}

}  // namespace pmloci::plotting
