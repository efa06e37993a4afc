#include "plotting/time_series_figure.hpp"

#include <sstream>
#include <stdexcept>

#include "plotting/detail/figure_output.hpp"
#include "plotting/gnuplot.hpp"

namespace pmloci::plotting {

TimeSeriesFigure plot_time_series(const std::vector<double>& time,
                                  const std::vector<TimeSeriesPanel>& panels,
                                  const std::string& dir, const std::string& stem,
                                  const std::string& title) {
  if (panels.empty()) throw std::invalid_argument("plot_time_series(): no panel");
  for (const TimeSeriesPanel& p : panels) {
    if (p.labels.size() != p.values.size()) {
      throw std::invalid_argument("plot_time_series(): one label per curve");
    }
    for (const auto& v : p.values) {
      if (v.size() != time.size()) {
        throw std::invalid_argument("plot_time_series(): every curve needs one value per time");
      }
    }
  }
  const detail::FigurePaths f = detail::figure_paths(dir, stem);
  std::ostringstream dat;
  dat << "# pmloci time series (plotting/time_series_figure.cpp): t [s]";
  for (const TimeSeriesPanel& p : panels) {
    for (const std::string& l : p.labels) dat << ", " << l << " " << p.y_label;
  }
  dat << "\n";
  for (std::size_t s = 0; s < time.size(); ++s) {
    dat << gnuplot_number(time[s]);
    for (const TimeSeriesPanel& p : panels) {
      for (const auto& v : p.values) dat << " " << gnuplot_number(v[s]);
    }
    dat << "\n";
  }
  detail::write_text_file(f.data, dat.str());

  const int height = 260 * static_cast<int>(panels.size()) + 60;
  std::ostringstream body;
  body << "set multiplot layout " << panels.size() << ",1 title "
       << detail::gnuplot_dquoted(title) << "\n";
  std::size_t col = 2;
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const TimeSeriesPanel& p = panels[k];
    body << "set xlabel 't [s]'\nset ylabel " << detail::gnuplot_quoted(p.y_label) << "\n"
         << (p.log_y ? "set logscale y\n" : "unset logscale y\n")
         << "set key outside right\nset grid\nplot ";
    for (std::size_t c = 0; c < p.values.size(); ++c, ++col) {
      body << (c ? ", " : "") << "'" << f.data_name() << "' using 1:" << col
           << " with lines title " << detail::gnuplot_quoted(p.labels[c]) << " noenhanced";
    }
    body << "\n";
  }
  body << "unset multiplot\nunset output\n";
  std::ostringstream gp;
  gp << "# pmloci time series figure; regenerate with: gnuplot " << f.script_name() << "\n"
     << "set terminal svg size 900," << height << " dynamic enhanced font 'Helvetica,11'\n"
     << "set output '" << f.svg_name() << "'\n"
     << body.str()
     << "set terminal pngcairo size 900," << height << " enhanced font 'Helvetica,11'\n"
     << "set output '" << f.png_name() << "'\n"
     << body.str();
  detail::write_text_file(f.script, gp.str());
  run_gnuplot(dir, f.script_name());
  return {f.data, f.script, f.svg, f.png};
}

}  // namespace pmloci::plotting
