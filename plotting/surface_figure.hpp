#pragma once
/// \file surface_figure.hpp
/// Generic figure of a function z(u, v) sampled on a grid, for the volume surfaces V(alpha1, r)
/// of the thesis's Figs. 3.3 and 3.7, the coupled workspace of Fig. 3.8 or any other map:
/// (a) a perspective surface (pm3d) and (b) a heat map with iso-lines, axes labelled with their
/// units, the grid's largest value marked. The grid is plain data (its producer chooses the
/// units); SVG and PNG with the gnuplot script and data next to them.

#include <string>
#include <vector>

#include <Eigen/Core>

namespace pmloci::plotting {

/// z(u, v) on a grid, numbers in the units named by the labels (as drawn).
struct SurfaceGrid {
  std::vector<double> u, v;  ///< strictly increasing node coordinates (>= 2 each)
  Eigen::MatrixXd values;    ///< values(i, j) at (u[i], v[j]); NaN where undefined
  std::string u_label, u_unit;          ///< e.g. "alpha_1", "deg"
  std::string v_label, v_unit;          ///< e.g. "r", "mm"
  std::string value_label, value_unit;  ///< e.g. "V", "mm^3"
};

struct SurfaceFigure {
  std::string data, script, svg, png;
  /// Node of the largest finite value (-1 if none) and the value.
  int max_i = -1, max_j = -1;
  double max_value = 0.0;
  int finite_nodes = 0;
};

/// "label [unit]" (or the label alone for an empty unit).
std::string axis_label(const std::string& label, const std::string& unit);

/// Writes and renders DIR/STEM.{dat,gp,svg,png} (1200 x 540 px). @param iso_lines number of
/// iso-lines in the heat map (0: none). @throws std::invalid_argument for a grid whose sizes
/// disagree, with fewer than 2 nodes per axis or non-increasing coordinates, or without a
/// finite value; std::runtime_error if gnuplot fails.
SurfaceFigure plot_surface(const SurfaceGrid& grid, const std::string& dir,
                           const std::string& stem, const std::string& title, int iso_lines = 8);

}  // namespace pmloci::plotting
