#pragma once
/// \file view3d.hpp
/// The interactive 3-D view of the report: the workspace and both Type II loci as triangle
/// meshes and the z-sections of the figures as polylines, drawn by three.js (Debian's
/// libjs-three, copied into the report) with an orbit/zoom control and one check box per layer.
/// Everything works offline from file:// (no fetch: the geometry is a script, view3d_data.js).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "mesh/surface_mesh.hpp"

namespace pmloci::report {

/// One surface of the view.
struct ViewSurface {
  std::string name;    ///< shown next to its check box
  std::string colour;  ///< "#rrggbb"
  double opacity = 1.0;
  mesh::TriangleMesh mesh;  ///< [m]
};

/// One set of polylines of the view (e.g. the sections at one height).
struct ViewLines {
  std::string name;
  std::string colour;
  std::vector<std::vector<Eigen::Vector3d>> polylines;  ///< [m]
};

/// True when three.js (three.min.js, the OrbitControls of its examples, its licence) is installed.
bool view3d_available();

/// Writes DIR/view3d_data.js (the geometry in `unit_scale` units per metre, 0.01 unit
/// resolution), DIR/view3d.js and DIR/three/{three.min.js, OrbitControls.js, LICENSE} and
/// returns the HTML of the view (canvas, check boxes, script tags) for the report.
/// @throws OutputError if a file cannot be written; std::runtime_error if three.js is missing.
std::string write_view3d(const std::string& dir, const std::vector<ViewSurface>& surfaces,
                         const std::vector<ViewLines>& lines, double unit_scale,
                         const std::string& unit);

}  // namespace pmloci::report
