#pragma once
/// \file coupled_workspace_figure.hpp
/// The workspace at constant (x, y, psi) with coupled translation and rotation (thesis, section
/// 3.4, Fig. 3.8) of a loci::CoupledWorkspace, in the thesis's cylindrical coordinates: polar
/// angle phi, polar radius theta (modified Euler angles (3.17)), height z, i.e. the Cartesian
/// coordinates (X, Y, Z) = (theta cos phi, theta sin phi, z) of the Phase III matrices (S15).
///   (a) perspective view: the closed boundary surface drawn from the section boundary matrices
///       (one row of n_phi + 1 points per z-section, the first point repeated as in S15), coloured
///       by z, with a few z-sections marked by black bands;
///   (b) top view (optional): the projection of every section (light grey) and the highlighted
///       sections coloured by the constraint active at each boundary point (section 3.4.2), each
///       labelled with its height.
/// The title carries V2 of (3.21) [m rad^2] and (x, y, psi). X and Y in deg or rad (stated on
/// the axes), z in mm. SVG and PNG with the gnuplot script and data next to them.

#include <array>
#include <string>
#include <vector>

#include "geometry/units.hpp"
#include "loci/coupled_workspace.hpp"

namespace pmloci::plotting {

/// Options of plot_coupled_workspace().
struct CoupledFigureOptions {
  /// Unit of X, Y and of the angles in the title (degree or radian).
  geometry::AngleUnit angle_unit = geometry::AngleUnit::degree;
  /// Number of z-sections highlighted in both panels (>= 0), spread evenly over the sections
  /// whose polygon is not reduced to a point; fewer if there are fewer such sections.
  int highlighted_sections = 6;
  /// Draw panel (b), the top view coloured by active constraint; false: panel (a) alone.
  bool constraint_panel = true;
  double view_rot_x = 68.0;  ///< gnuplot `set view` angles of panel (a) [deg]
  double view_rot_z = 28.0;
};

struct CoupledWorkspaceFigure {
  /// DIR/STEM.dat. Index 0: the boundary surface, one block per z-section (increasing z) of
  /// n_phi + 1 lines "X Y z plane line active" (X, Y in the angle unit, z [mm], plane and line
  /// the indices in CoupledWorkspace::sections and in the section, active the ConstraintKind
  /// as an integer); indices 1..K: for each highlighted section a narrow band (two rows at
  /// z -+ 0.6 % of the z extent, points pushed out by 2 % from their mean) that marks it on the
  /// surface; then one index per constraint kind drawn in panel (b) (in ConstraintKind order),
  /// blocks of "X Y z" polylines.
  std::string data;
  std::string script;  ///< DIR/STEM.gp (re-render: gnuplot STEM.gp)
  std::string svg, png;
  int surface_rows = 0;     ///< N_z: z-sections in the surface (degenerate end planes included)
  int surface_columns = 0;  ///< n_phi + 1
  std::vector<int> highlighted;  ///< indices in CoupledWorkspace::sections, increasing z
  /// Polylines drawn in panel (b) per ConstraintKind (index kConstraintKinds: none).
  std::array<int, loci::kConstraintKinds + 1> constraint_pieces{};
};

/// Writes and renders DIR/STEM.{dat,gp,svg,png} (1200 x 560 px with panel (b), 700 x 560 px
/// without). Source: thesis, section 3.4.3.1 (S14-S16) and Fig. 3.8.
/// @param w the workspace (loci::coupled_workspace()), not empty, with >= 2 sections of the same
///   number of boundary points; @param title first title line (e.g. the mechanism's name); a
///   second line gives (x, y, psi), V2 [m rad^2] of (3.21) and the z range.
/// @throws std::invalid_argument for an empty workspace, fewer than 2 sections, sections of
///   unequal sizes or highlighted_sections < 0; std::runtime_error if gnuplot fails.
CoupledWorkspaceFigure plot_coupled_workspace(const loci::CoupledWorkspace& w,
                                              const std::string& dir, const std::string& stem,
                                              const std::string& title,
                                              const CoupledFigureOptions& options = {});

/// Label of a constraint kind for legends: the equation number and the name, e.g.
/// "(3.3) leg_length", "(3.19) det_j_sign", "none (search limit)".
std::string constraint_legend(loci::ConstraintKind kind);

}  // namespace pmloci::plotting
