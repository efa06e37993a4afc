#pragma once
/// \file locus_scene.hpp
/// Plain 3-D geometry for the figures of the Type II loci with the workspace (thesis,
/// Figs. 4.3-4.6, 4.8, 4.9): layers of polylines and triangles in the fixed frame [m]. Any
/// source can fill a layer (the z-sections below, the points of a section algorithm, a surface
/// mesh); the figures (surface3d_figure.hpp, scene_sections_figure.hpp) only read the geometry.
///
/// The builders here sample z-sections: the leg-length workspace boundary from the exact arcs of
/// loci/shell_workspace.hpp, and the zero set of a locus polynomial f(x, y, z) (the
/// loci::XyzPolynomial of Type2Locus::at_orientation, either case) inside the workspace, by
/// marching squares on an (x, y) grid whose crossing points are refined by bisection on f itself,
/// so that every point of a locus curve satisfies f = 0 to the bisection's precision.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "loci/shell_workspace.hpp"
#include "loci/type2_locus.hpp"

namespace pmloci::plotting {

/// A polyline in the fixed frame [m].
using Polyline3 = std::vector<Eigen::Vector3d>;
/// A triangle in the fixed frame [m].
using Triangle3 = std::array<Eigen::Vector3d, 3>;

/// One drawable layer of a scene.
struct SceneLayer {
  std::string label;   ///< legend text (e.g. "Type II, case 1 (5a conic)")
  std::string colour;  ///< gnuplot colour, e.g. "#d62728" or "black"
  int dash_type = 1;   ///< gnuplot dash type of the lines: 1 solid, 2 dashed, 3 dotted, ...
  std::vector<Polyline3> polylines;
  std::vector<Triangle3> triangles;  ///< optional surface mesh (drawn as polygons in 3-D)
  /// Heights [m] at which the polylines are z-sections (empty if they are not); the section
  /// figure draws in panel z the polylines whose points all lie at that height.
  std::vector<double> section_heights;
  /// Free text for the caption, e.g. "the polynomial vanishes identically".
  std::string note;
};

/// A scene: the layers, drawn in order (the workspace first by convention).
struct LocusScene {
  std::vector<SceneLayer> layers;
};

/// The boundary of the z-sections of the leg-length workspace at `heights` [m]: one polyline per
/// exact boundary arc (loci::shell_section), `arc_samples` points per full circle (>= 8).
/// @throws std::invalid_argument for no heights or too few samples.
SceneLayer workspace_section_layer(const std::vector<loci::LegShell>& shells,
                                   const std::vector<double>& heights, int arc_samples = 180);

/// Options of the zero-set sampler.
struct ZeroSetOptions {
  int grid = 241;  ///< nodes per side of the (x, y) grid over the section's bounding box (>= 3)
  int bisections = 52;  ///< bisection steps per crossing (the edge length / 2^52: double precision)
};

/// The zero set of f(x, y, z) at each height inside the leg-length workspace: polylines whose
/// points satisfy f = 0 (bisection on f along grid edges) and loci::in_shells; a curve leaving
/// the workspace is cut at the boundary (bisection on in_shells). Sections without workspace
/// give no curve. If f vanishes identically at a height (e.g. case 1 at phi = 0 with a parallel
/// platform, eq. (4.20)) the layer's note says so and no curve is drawn for it.
/// Source of the locus: Type2Locus::at_orientation (det of the actuated-line basis).
/// @throws std::invalid_argument for no heights or grid < 3.
SceneLayer locus_section_layer(const loci::XyzPolynomial& f,
                               const std::vector<loci::LegShell>& shells,
                               const std::vector<double>& heights, const std::string& label,
                               const std::string& colour, const ZeroSetOptions& options = {});

/// `count` (>= 1) heights evenly spread strictly inside the workspace's z range from z_min to
/// z_max (from loci::shell_volume), e.g. for 3 heights: the quartiles. @throws
/// std::invalid_argument unless z_min < z_max and count >= 1.
std::vector<double> spread_heights(double z_min, double z_max, int count);

/// Counts of a layer, for tests and captions.
std::size_t point_count(const SceneLayer& layer);

}  // namespace pmloci::plotting
