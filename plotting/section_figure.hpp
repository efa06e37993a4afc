#pragma once
/// \file section_figure.hpp
/// Figure of z-sections of the constant-orientation workspace with the Type II locus of case 1
/// superposed (as the thesis's Fig. 4.6): one panel per height, the leg-length workspace boundary
/// (exact circular arcs, loci/shell_workspace.hpp) and the part of the 5a conic inside it
/// (loci/type2_locus.hpp). Rendered by gnuplot from a generated script and data file that are
/// kept next to the images, so users can edit and re-render them.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "geometry/mechanism.hpp"

namespace pmloci::plotting {

struct SectionFigure {
  std::string data;    ///< DIR/STEM.dat: blocks of x y [mm], one per curve
  std::string script;  ///< DIR/STEM.gp: the gnuplot script (re-render: gnuplot STEM.gp)
  std::string svg;     ///< DIR/STEM.svg
  std::string png;     ///< DIR/STEM.png
  int boundary_curves = 0;  ///< workspace boundary arcs drawn (all panels)
  int locus_curves = 0;     ///< conic pieces drawn inside the workspace (all panels)
};

/// Writes and renders the figure. Lengths on the axes in mm.
/// @param Q orientation of the platform; @param heights z of the panels [m];
/// @param title figure title (the orientation is appended).
/// The conic is drawn only for mechanisms of the equilateral family (generated kernel); other
/// mechanisms get the workspace alone.
/// @throws std::invalid_argument for no heights; std::runtime_error if gnuplot fails.
SectionFigure plot_workspace_sections(const geometry::Mechanism& m, const Eigen::Matrix3d& Q,
                                      const std::vector<double>& heights, const std::string& dir,
                                      const std::string& stem, const std::string& title);

}  // namespace pmloci::plotting
