#include "plotting/surface3d_figure.hpp"

#include <sstream>

#include "geometry/check.hpp"
#include "plotting/detail/figure_output.hpp"
#include "plotting/gnuplot.hpp"

namespace pmloci::plotting {

namespace {

std::string mm(double metres) { return gnuplot_number(1e3 * metres); }

void write_point(std::ostringstream& os, const Eigen::Vector3d& p) {
  os << mm(p.x()) << " " << mm(p.y()) << " " << mm(p.z()) << "\n";
}

}  // namespace

Surface3dFigure plot_surface3d(const LocusScene& scene, const std::string& dir,
                               const std::string& stem, const std::string& title,
                               double view_rot_x, double view_rot_z) {
  PMLOCI_CHECK_ARG(!scene.layers.empty(), "plot_surface3d(): the scene has no layers");
  const detail::FigurePaths paths = detail::figure_paths(dir, stem);
  Surface3dFigure fig{paths.data, paths.script, paths.svg, paths.png, 0};
  std::ostringstream data;
  data << "# pmloci: 3-D scene of the Type II loci and the workspace; x y z [mm]\n";
  // Index of each layer's polyline block and triangle block (-1: none).
  std::vector<int> line_block(scene.layers.size(), -1), triangle_block(scene.layers.size(), -1);
  int block = 0;
  for (std::size_t k = 0; k < scene.layers.size(); ++k) {
    const SceneLayer& layer = scene.layers[k];
    if (!layer.polylines.empty()) {
      data << "# layer " << k << ": " << layer.label << " (polylines)\n";
      for (const Polyline3& line : layer.polylines) {
        for (const Eigen::Vector3d& p : line) write_point(data, p);
        data << "\n";
      }
      data << "\n";
      line_block[k] = block++;
    }
    if (!layer.triangles.empty()) {
      data << "# layer " << k << ": " << layer.label << " (triangles)\n";
      for (const Triangle3& t : layer.triangles) {
        for (const Eigen::Vector3d& p : t) write_point(data, p);
        data << "\n";
      }
      data << "\n";
      triangle_block[k] = block++;
    }
    if (line_block[k] >= 0 || triangle_block[k] >= 0) ++fig.drawn_layers;
  }
  detail::write_text_file(fig.data, data.str());

  const auto legend = [](const SceneLayer& layer, bool empty) {
    return detail::gnuplot_quoted(layer.label + (empty ? " (none in the workspace)" : ""));
  };
  std::ostringstream body;
  // (a) perspective
  body << "set multiplot layout 1,2 title " << detail::gnuplot_quoted(title)
       << " font ',12' margins 0.08,0.98,0.1,0.8 spacing 0.1,0.1\n"
       << "set title '(a) perspective view (equal scales)'\n"
       << "set view equal xyz\nset view " << gnuplot_number(view_rot_x) << ","
       << gnuplot_number(view_rot_z) << ",1.25\nset xyplane 0\nset grid\n"
       << "set xtics font ',8'\nset ytics font ',8'\nset ztics font ',8'\n"
       << "set xlabel 'x [mm]'\nset ylabel 'y [mm]'\n"
       << "set zlabel 'z [mm]' rotate by 90 offset 1.5,0\n"
       // The legend across the top, under the title, for both panels.
       << "set key at screen 0.5,0.935 center top horizontal maxrows 2 font ',9' samplen 2\n"
       << "set style fill transparent solid 0.35 noborder\n"
       << "splot ";
  bool first = true;
  for (std::size_t k = 0; k < scene.layers.size(); ++k) {
    const SceneLayer& layer = scene.layers[k];
    const std::string colour = detail::gnuplot_quoted(layer.colour);
    const int lw = k == 0 ? 1 : 2;
    if (line_block[k] < 0 && triangle_block[k] < 0) {
      body << (first ? "" : ", \\\n  ") << "NaN with lines lc rgb " << colour << " title "
           << legend(layer, true);
      first = false;
      continue;
    }
    bool titled = false;
    if (triangle_block[k] >= 0) {
      body << (first ? "" : ", \\\n  ") << "datafile index " << triangle_block[k]
           << " with polygons fc rgb " << colour << " title " << legend(layer, false);
      titled = true;
      first = false;
    }
    if (line_block[k] >= 0) {
      body << (first ? "" : ", \\\n  ") << "datafile index " << line_block[k]
           << " with lines lw " << lw << " dt " << layer.dash_type << " lc rgb " << colour << " "
           << (titled ? std::string("notitle") : "title " + legend(layer, false));
      first = false;
    }
  }
  body << "\n";
  // (b) top view
  body << "set title '(b) top view'\nunset view\nset size ratio -1\nunset key\n"
       << "set xlabel 'x [mm]'\nset ylabel 'y [mm]'\nplot ";
  first = true;
  for (std::size_t k = 0; k < scene.layers.size(); ++k) {
    const SceneLayer& layer = scene.layers[k];
    const std::string colour = detail::gnuplot_quoted(layer.colour);
    if (line_block[k] >= 0) {
      body << (first ? "" : ", \\\n  ") << "datafile index " << line_block[k]
           << " using 1:2 with lines lw " << (k == 0 ? 1 : 2) << " dt " << layer.dash_type
           << " lc rgb " << colour
           << " notitle";
      first = false;
    }
    if (triangle_block[k] >= 0) {
      body << (first ? "" : ", \\\n  ") << "datafile index " << triangle_block[k]
           << " using 1:2 with filledcurves closed fc rgb " << colour << " notitle";
      first = false;
    }
  }
  if (first) body << "NaN notitle";
  body << "\nunset multiplot\nunset output\n";

  std::ostringstream gp;
  gp << "# Generated by pmloci (plotting/surface3d_figure.cpp); edit and re-run: gnuplot "
     << paths.script_name() << "\n"
     << "datafile = " << detail::gnuplot_quoted(paths.data_name()) << "\n";
  gp << "set terminal svg size 1200,560 dynamic font 'DejaVu Sans,11'\nset output "
     << detail::gnuplot_quoted(paths.svg_name()) << "\n"
     << body.str();
  gp << "reset\nset terminal pngcairo size 1200,560 font 'DejaVu Sans,11'\nset output "
     << detail::gnuplot_quoted(paths.png_name()) << "\n"
     << body.str();
  detail::write_text_file(fig.script, gp.str());
  run_gnuplot(dir, paths.script_name());
  return fig;
}

}  // namespace pmloci::plotting
