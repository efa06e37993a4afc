#include "plotting/surface_figure.hpp"

#include <cmath>
#include <sstream>

#include "geometry/check.hpp"
#include "plotting/detail/figure_output.hpp"
#include "plotting/gnuplot.hpp"

namespace pmloci::plotting {

std::string axis_label(const std::string& label, const std::string& unit) {
  return unit.empty() ? label : label + " [" + unit + "]";
}

SurfaceFigure plot_surface(const SurfaceGrid& grid, const std::string& dir,
                           const std::string& stem, const std::string& title, int iso_lines) {
  PMLOCI_CHECK_ARG(grid.u.size() >= 2 && grid.v.size() >= 2,
                   "plot_surface(): needs >= 2 nodes per axis, got " << grid.u.size() << " x "
                                                                     << grid.v.size());
  PMLOCI_CHECK_ARG(grid.values.rows() == static_cast<Eigen::Index>(grid.u.size()) &&
                       grid.values.cols() == static_cast<Eigen::Index>(grid.v.size()),
                   "plot_surface(): values must be " << grid.u.size() << " x " << grid.v.size()
                                                     << ", got " << grid.values.rows() << " x "
                                                     << grid.values.cols());
  for (std::size_t i = 1; i < grid.u.size(); ++i) {
    PMLOCI_CHECK_ARG(grid.u[i] > grid.u[i - 1], "plot_surface(): u must be strictly increasing");
  }
  for (std::size_t j = 1; j < grid.v.size(); ++j) {
    PMLOCI_CHECK_ARG(grid.v[j] > grid.v[j - 1], "plot_surface(): v must be strictly increasing");
  }
  PMLOCI_CHECK_ARG(iso_lines >= 0, "plot_surface(): iso_lines must be >= 0, got " << iso_lines);
  const detail::FigurePaths paths = detail::figure_paths(dir, stem);
  SurfaceFigure fig{paths.data, paths.script, paths.svg, paths.png};
  for (Eigen::Index i = 0; i < grid.values.rows(); ++i) {
    for (Eigen::Index j = 0; j < grid.values.cols(); ++j) {
      const double z = grid.values(i, j);
      if (!std::isfinite(z)) continue;
      ++fig.finite_nodes;
      if (fig.max_i < 0 || z > fig.max_value) {
        fig.max_i = static_cast<int>(i);
        fig.max_j = static_cast<int>(j);
        fig.max_value = z;
      }
    }
  }
  PMLOCI_CHECK_ARG(fig.finite_nodes > 0, "plot_surface(): the grid has no finite value");
  const std::string ulabel = axis_label(grid.u_label, grid.u_unit);
  const std::string vlabel = axis_label(grid.v_label, grid.v_unit);
  const std::string zlabel = axis_label(grid.value_label, grid.value_unit);
  std::ostringstream data;
  data << "# pmloci surface: " << ulabel << ", " << vlabel << ", " << zlabel
       << " (NaN: undefined)\n";
  for (std::size_t i = 0; i < grid.u.size(); ++i) {
    for (std::size_t j = 0; j < grid.v.size(); ++j) {
      const double z = grid.values(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
      data << gnuplot_number(grid.u[i]) << " " << gnuplot_number(grid.v[j]) << " "
           << (std::isfinite(z) ? gnuplot_number(z) : std::string("NaN")) << "\n";
    }
    data << "\n";
  }
  data << "\n# maximum\n"
       << gnuplot_number(grid.u[static_cast<std::size_t>(fig.max_i)]) << " "
       << gnuplot_number(grid.v[static_cast<std::size_t>(fig.max_j)]) << " "
       << gnuplot_number(fig.max_value) << "\n";
  detail::write_text_file(fig.data, data.str());

  const std::string max_text = "maximum " + gnuplot_number(fig.max_value) + " " +
                               grid.value_unit + " at (" +
                               gnuplot_number(grid.u[static_cast<std::size_t>(fig.max_i)]) +
                               ", " +
                               gnuplot_number(grid.v[static_cast<std::size_t>(fig.max_j)]) + ")";
  std::ostringstream body;
  if (iso_lines > 0) {
    body << "set contour base\nset cntrparam levels auto " << iso_lines
         << "\nunset surface\nset view map\nset table $iso\n"
         << "splot datafile index 0 using 1:2:3 with lines notitle\nunset table\n"
         << "unset contour\nset surface\nunset view\n";
  }
  body << "set multiplot layout 1,2 title " << detail::gnuplot_dquoted(title + "\n" + max_text)
       << " noenhanced font ',12'\n"
       << "set palette rgbformulae 33,13,10\n"
       << "set xlabel " << detail::gnuplot_quoted(ulabel) << " noenhanced\n"
       << "set ylabel " << detail::gnuplot_quoted(vlabel) << " noenhanced\n"
       << "set cblabel " << detail::gnuplot_quoted(zlabel) << " noenhanced\n"
       // (a) surface
       << "set title '(a) surface'\nset view 55,35\nset pm3d depthorder border lc rgb '#555555' "
          "lw 0.3\n"
       // the z label beside its tick labels, not on them (room for it in the left margin)
       << "set zlabel " << detail::gnuplot_quoted(zlabel) << " rotate parallel offset -2,0 noenhanced\n"
       << "set lmargin 10\n"
       << "set xyplane 0\nunset colorbox\nset grid\n"
       << "splot datafile index 0 using 1:2:3 with pm3d notitle, \\\n"
       << "  datafile index 1 using 1:2:3 with points pt 7 ps 1.5 lc rgb 'black' notitle\n"
       // (b) heat map
       // (b) keeps room on the right for the colour bar's label (its value and unit)
       << "set title '(b) map'\nunset pm3d\nset colorbox\nset lmargin -1\nset rmargin 12\n"
          "set key bottom right font ',9' box opaque\n"
       << "plot datafile index 0 using 1:2:3 with image notitle";
  if (iso_lines > 0) {
    body << ", \\\n  $iso using 1:2 with lines lw 1 lc rgb 'black' title 'iso-lines'";
  }
  body << ", \\\n  datafile index 1 using 1:2 with points pt 7 ps 1.5 lc rgb 'black' title "
          "'maximum'\n"
       << "unset multiplot\nunset output\n";
  std::ostringstream gp;
  gp << "# Generated by pmloci (plotting/surface_figure.cpp); edit and re-run: gnuplot "
     << paths.script_name() << "\n"
     << "datafile = " << detail::gnuplot_quoted(paths.data_name()) << "\n"
     << "set terminal svg size 1200,540 dynamic font 'DejaVu Sans,11'\nset output "
     << detail::gnuplot_quoted(paths.svg_name()) << "\n"
     << body.str() << "reset\nset terminal pngcairo size 1200,540 font 'DejaVu Sans,11'\n"
     << "set output " << detail::gnuplot_quoted(paths.png_name()) << "\n"
     << body.str();
  detail::write_text_file(fig.script, gp.str());
  run_gnuplot(dir, paths.script_name());
  return fig;
}

}  // namespace pmloci::plotting
