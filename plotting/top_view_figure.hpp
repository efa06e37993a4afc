#pragma once
/// \file top_view_figure.hpp
/// Top view of the mechanism at a pose (thesis, Fig. 4.2): base triangle P_i0, platform P_i5
/// and its centre C (projected on the base plane (x, y)), the legs (links P_i0 P_i2, P_i2 P_i3,
/// P_i0 P_i1, P_i1 P_i5), and the traces d_i of the vertical leg planes Delta_i on the base plane
/// (the line through P_i0 and P'_i5; a vertical plane is seen edge-on, so Delta_i and d_i
/// coincide in this view). Condition 5a of section 4.2.4.5 (4.2.6.1) holds when the three d_i
/// are concurrent at P_Delta; the figure marks the least-squares common point of the traces and
/// states how far it is from each trace, and the joint-space value (A.16) of
/// loci::condition_5a_joint_space. SVG and PNG with the gnuplot script and data next to them.

#include <string>

#include <Eigen/Core>

#include "geometry/mechanism.hpp"
#include "geometry/pose.hpp"

namespace pmloci::plotting {

struct TopViewFigure {
  std::string data, script, svg, png;
  /// Least-squares common point of the traces d_i [m] (base plane); meaningful if finite.
  Eigen::Vector2d p_delta = Eigen::Vector2d::Zero();
  /// False when the traces are (nearly) parallel, so that P_Delta is at infinity.
  bool p_delta_finite = false;
  /// Largest distance from p_delta to a trace d_i [m]: 0 exactly when condition 5a holds.
  double max_trace_distance = 0.0;
  /// True when max_trace_distance <= 1 micrometre (the figure then says "condition 5a holds").
  bool concurrent = false;
  /// det of (A.16) at the pose (loci::condition_5a_joint_space), dimension m.
  double condition_5a = 0.0;
};

/// Writes and renders DIR/STEM.{dat,gp,svg,png} (720 x 800 px). Lengths on the axes in mm.
/// @param m a mechanism with 3 actuated legs; @param pose a reachable pose (fixed frame, m).
/// @throws std::invalid_argument if the pose is unreachable (the leg planes are then undefined)
/// or the mechanism has fewer than 3 actuated legs; std::runtime_error if gnuplot fails.
TopViewFigure plot_top_view(const geometry::Mechanism& m, const geometry::Pose& pose,
                            const std::string& dir, const std::string& stem,
                            const std::string& title);

}  // namespace pmloci::plotting
