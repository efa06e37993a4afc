#pragma once
/// \file time_series_figure.hpp
/// Curves over time (torques along a trajectory, tracking errors and parameter estimates of a
/// closed-loop simulation, thesis chapter 5): SVG and PNG rendered by gnuplot from the script and
/// data written next to them, like the other figures.

#include <string>
#include <vector>

namespace pmloci::plotting {

struct TimeSeriesFigure {
  std::string data, script, svg, png;
};

/// One panel: curves `values[k][s]` (k = curve, s = sample) over `time` [s].
struct TimeSeriesPanel {
  std::string y_label;              ///< with its unit, e.g. "tau [N m]"
  std::vector<std::string> labels;  ///< one per curve
  std::vector<std::vector<double>> values;
  bool log_y = false;
};

/// Writes DIR/STEM.{dat,gp,svg,png}: the panels stacked vertically, a shared time axis [s].
/// @throws std::invalid_argument on mismatched sizes; std::runtime_error if gnuplot fails.
TimeSeriesFigure plot_time_series(const std::vector<double>& time,
                                  const std::vector<TimeSeriesPanel>& panels,
                                  const std::string& dir, const std::string& stem,
                                  const std::string& title);

}  // namespace pmloci::plotting
