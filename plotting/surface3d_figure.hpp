#pragma once
/// \file surface3d_figure.hpp
/// 3-D view of the Type II surfaces with the workspace (thesis, Figs. 4.3-4.5 and 4.8): (a) a
/// perspective view (gnuplot splot) and (b) the top view of a LocusScene (locus_scene.hpp):
/// polylines, e.g. stacked z-sections of the locus cylinder (case 1, (4.17)) or of the case-2
/// surface, triangles of a surface mesh, and the workspace boundary sections. Axes in mm with
/// equal scales. SVG and PNG with the gnuplot script and data next to them.

#include <string>

#include "plotting/locus_scene.hpp"

namespace pmloci::plotting {

struct Surface3dFigure {
  std::string data;    ///< DIR/STEM.dat: per layer one block of x y z [mm] (blank lines between
                       ///< polylines), then one block of triangles if the layer has any
  std::string script;  ///< DIR/STEM.gp (re-render: gnuplot STEM.gp)
  std::string svg, png;
  int drawn_layers = 0;  ///< layers with at least one polyline or triangle
};

/// Writes and renders DIR/STEM.{dat,gp,svg,png} (1200 x 560 px). Empty layers are listed in the
/// legend as "(none in the workspace)". @param view_rot_x, view_rot_z gnuplot's `set view`
/// angles [deg] of the perspective panel.
/// @throws std::invalid_argument for a scene without layers; std::runtime_error if gnuplot fails.
Surface3dFigure plot_surface3d(const LocusScene& scene, const std::string& dir,
                               const std::string& stem, const std::string& title,
                               double view_rot_x = 62.0, double view_rot_z = 32.0);

}  // namespace pmloci::plotting
