#include "plotting/coupled_workspace_figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "geometry/check.hpp"
#include "plotting/detail/figure_output.hpp"
#include "plotting/gnuplot.hpp"

namespace pmloci::plotting {

namespace {

using loci::ConstraintKind;
using loci::CoupledSection;

/// Colours of the constraint kinds, in ConstraintKind order (none last).
constexpr const char* kConstraintColours[loci::kConstraintKinds + 1] = {
    "#d62728", "#1f77b4", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f"};

/// Radial scale of the bands that mark the highlighted sections on the surface.
constexpr double kBandScale = 1.02;

std::string short_number(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

/// Boundary point j of a section in the figure's angle unit: (X, Y) of S15.
struct PlanePoint {
  double X = 0.0, Y = 0.0;
};

PlanePoint boundary_point(const CoupledSection& s, std::size_t j, double angle_scale) {
  return {angle_scale * s.theta[j] * std::cos(s.phi[j]),
          angle_scale * s.theta[j] * std::sin(s.phi[j])};
}

/// A polyline of a highlighted section drawn in one constraint's colour.
struct Piece {
  ConstraintKind kind = ConstraintKind::none;
  std::vector<PlanePoint> points;
};

/// The closed boundary of `s` cut into maximal runs of boundary points with the same active
/// constraint; a run extends half-way to the neighbouring points of another constraint, so
/// that the pieces together cover the polygon.
std::vector<Piece> constraint_pieces(const CoupledSection& s, double angle_scale) {
  const std::size_t n = s.active.size();
  std::vector<Piece> pieces;
  if (n == 0) return pieces;
  const auto point = [&](std::size_t j) { return boundary_point(s, j % n, angle_scale); };
  const auto mid = [&](std::size_t a, std::size_t b) {
    const PlanePoint p = point(a), q = point(b);
    return PlanePoint{0.5 * (p.X + q.X), 0.5 * (p.Y + q.Y)};
  };
  std::size_t start = n;  // a point whose predecessor has another constraint
  for (std::size_t j = 0; j < n; ++j) {
    if (s.active[j] != s.active[(j + n - 1) % n]) {
      start = j;
      break;
    }
  }
  if (start == n) {  // one constraint all around: the closed polygon
    Piece p{s.active[0], {}};
    for (std::size_t j = 0; j <= n; ++j) p.points.push_back(point(j));
    pieces.push_back(p);
    return pieces;
  }
  std::size_t j = start;
  do {
    Piece p{s.active[j], {mid(j + n - 1, j)}};
    std::size_t k = j;
    while (true) {
      p.points.push_back(point(k));
      if (s.active[(k + 1) % n] != p.kind) break;
      k = (k + 1) % n;
    }
    p.points.push_back(mid(k, k + 1));
    pieces.push_back(p);
    j = (k + 1) % n;
  } while (j != start);
  return pieces;
}

}  // namespace

std::string constraint_legend(ConstraintKind kind) {
  switch (kind) {
    case ConstraintKind::leg_length:
      return "(3.3) leg_length";
    case ConstraintKind::cone:
      return "(3.4) cone";
    case ConstraintKind::interference:
      return "(3.7) interference";
    case ConstraintKind::z_floor:
      return "(3.8) z_floor";
    case ConstraintKind::rotation_sign:
      return "(3.10) rotation_sign";
    case ConstraintKind::singular_cylinder:
      return "(3.11) singular_cylinder";
    case ConstraintKind::det_j_sign:
      return "(3.19) det_j_sign";
    case ConstraintKind::none:
      break;
  }
  return "none (search limit)";
}

CoupledWorkspaceFigure plot_coupled_workspace(const loci::CoupledWorkspace& w,
                                              const std::string& dir, const std::string& stem,
                                              const std::string& title,
                                              const CoupledFigureOptions& options) {
  PMLOCI_CHECK_ARG(!w.empty,
                   "plot_coupled_workspace(): the workspace is empty (no feasible z "
                   "at theta = 0)");
  PMLOCI_CHECK_ARG(w.sections.size() >= 2,
                   "plot_coupled_workspace(): needs >= 2 z-sections, got " << w.sections.size());
  const std::size_t n = w.sections.front().theta.size();
  PMLOCI_CHECK_ARG(n >= 3,
                   "plot_coupled_workspace(): needs >= 3 boundary points per section, got " << n);
  for (std::size_t i = 0; i < w.sections.size(); ++i) {
    const CoupledSection& s = w.sections[i];
    PMLOCI_CHECK_ARG(
        s.theta.size() == n && s.phi.size() == n && s.active.size() == n && s.radius.size() == n,
        "plot_coupled_workspace(): section " << i << " has " << s.theta.size()
                                             << " boundary points, expected " << n);
  }
  PMLOCI_CHECK_ARG(options.highlighted_sections >= 0,
                   "plot_coupled_workspace(): highlighted_sections must be >= 0, got "
                       << options.highlighted_sections);
  const bool degrees = options.angle_unit == geometry::AngleUnit::degree;
  const double angle_scale = degrees ? 180.0 / M_PI : 1.0;
  const std::string ang = degrees ? "deg" : "rad";

  const detail::FigurePaths paths = detail::figure_paths(dir, stem);
  CoupledWorkspaceFigure fig;
  fig.data = paths.data;
  fig.script = paths.script;
  fig.svg = paths.svg;
  fig.png = paths.png;
  fig.surface_rows = static_cast<int>(w.sections.size());
  fig.surface_columns = static_cast<int>(n) + 1;

  // Highlighted sections: evenly spread over the sections that are not reduced to a point.
  std::vector<int> proper;
  for (std::size_t i = 0; i < w.sections.size(); ++i) {
    const std::vector<double>& r = w.sections[i].radius;
    if (*std::max_element(r.begin(), r.end()) > 0.0) proper.push_back(static_cast<int>(i));
  }
  const std::size_t count =
      std::min(proper.size(), static_cast<std::size_t>(options.highlighted_sections));
  for (std::size_t k = 0; k < count; ++k) {
    fig.highlighted.push_back(proper[static_cast<std::size_t>((static_cast<double>(k) + 0.5) *
                                                              static_cast<double>(proper.size()) /
                                                              static_cast<double>(count))]);
  }

  // Data: the surface (S15), the bands of the highlighted sections, the pieces per constraint.
  std::ostringstream data;
  data << "# pmloci: workspace at constant (x, y, psi) (thesis 3.4, Fig. 3.8), x = "
       << gnuplot_number(1e3 * w.x) << " mm, y = " << gnuplot_number(1e3 * w.y)
       << " mm, psi = " << gnuplot_number(angle_scale * w.psi) << " " << ang
       << ", V2 (3.21) = " << gnuplot_number(w.volume) << " m rad^2\n"
       << "# index 0: boundary surface, one block per z-section (increasing z), n_phi + 1 points "
          "(first repeated)\n"
       << "# X = theta cos phi [" << ang << "], Y = theta sin phi [" << ang
       << "], z [mm], plane, line, active constraint (0 (3.3), 1 (3.4), 2 (3.7), 3 (3.8), "
          "4 (3.10), 5 (3.11), 6 (3.19), 7 none)\n";
  for (std::size_t i = 0; i < w.sections.size(); ++i) {
    const CoupledSection& s = w.sections[i];
    for (std::size_t c = 0; c <= n; ++c) {
      const std::size_t j = c % n;
      const PlanePoint p = boundary_point(s, j, angle_scale);
      data << gnuplot_number(p.X) << " " << gnuplot_number(p.Y) << " " << gnuplot_number(1e3 * s.z)
           << " " << i << " " << j << " " << static_cast<int>(s.active[j]) << "\n";
    }
    data << "\n";
  }
  // Indices 1..K: a narrow band around each highlighted section, drawn as part of the surface
  // so that pm3d's depth sorting hides its back half (lines would be painted under pm3d).
  const double band = 0.006 * 1e3 * std::max(w.z_max - w.z_min, 1e-3);  // half-height [mm]
  for (std::size_t k = 0; k < fig.highlighted.size(); ++k) {
    const CoupledSection& s = w.sections[static_cast<std::size_t>(fig.highlighted[k])];
    double mx = 0.0, my = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      const PlanePoint p = boundary_point(s, j, angle_scale);
      mx += p.X / static_cast<double>(n);
      my += p.Y / static_cast<double>(n);
    }
    data << "\n\n# index " << k + 1 << ": band of the highlighted z-section " << fig.highlighted[k]
         << " at z = " << gnuplot_number(1e3 * s.z) << " mm: X Y [" << ang << "] z [mm] at z -+ "
         << gnuplot_number(band) << " mm, pushed out by " << gnuplot_number(kBandScale)
         << " from the vertex mean (" << gnuplot_number(mx) << ", " << gnuplot_number(my) << ")\n";
    for (const double dz : {-band, band}) {
      for (std::size_t c = 0; c <= n; ++c) {
        const PlanePoint p = boundary_point(s, c % n, angle_scale);
        data << gnuplot_number(mx + kBandScale * (p.X - mx)) << " "
             << gnuplot_number(my + kBandScale * (p.Y - my)) << " "
             << gnuplot_number(1e3 * s.z + dz) << "\n";
      }
      data << "\n";
    }
  }
  // Pieces per constraint kind (panel (b)).
  std::array<std::vector<std::pair<double, Piece>>, loci::kConstraintKinds + 1> by_kind;
  if (options.constraint_panel) {
    for (int i : fig.highlighted) {
      const CoupledSection& s = w.sections[static_cast<std::size_t>(i)];
      for (Piece& p : constraint_pieces(s, angle_scale)) {
        by_kind[static_cast<std::size_t>(p.kind)].emplace_back(s.z, std::move(p));
      }
    }
  }
  std::array<int, loci::kConstraintKinds + 1> kind_index{};
  kind_index.fill(-1);
  int index = 1 + static_cast<int>(fig.highlighted.size());
  for (std::size_t k = 0; k < by_kind.size(); ++k) {
    if (by_kind[k].empty()) continue;
    fig.constraint_pieces[k] = static_cast<int>(by_kind[k].size());
    kind_index[k] = index++;
    data << "\n\n# index " << kind_index[k] << ": active constraint "
         << constraint_legend(static_cast<ConstraintKind>(k)) << ", X Y [" << ang << "] z [mm]\n";
    for (const auto& [z, piece] : by_kind[k]) {
      for (const PlanePoint& p : piece.points) {
        data << gnuplot_number(p.X) << " " << gnuplot_number(p.Y) << " " << gnuplot_number(1e3 * z)
             << "\n";
      }
      data << "\n";
    }
  }
  detail::write_text_file(fig.data, data.str());

  const std::string xlabel = "X = theta cos(phi) [" + ang + "]";
  const std::string ylabel = "Y = theta sin(phi) [" + ang + "]";
  const std::string subtitle =
      "(x, y, psi) = (" + short_number(1e3 * w.x) + " mm, " + short_number(1e3 * w.y) + " mm, " +
      short_number(angle_scale * w.psi) + " " + ang + "),  V2 (3.21) = " + short_number(w.volume) +
      " m rad^2,  z in [" + short_number(1e3 * w.z_min) + ", " + short_number(1e3 * w.z_max) +
      "] mm,  max theta = " + short_number(angle_scale * w.max_theta) + " " + ang;
  std::ostringstream body;
  body << "set multiplot" << (options.constraint_panel ? " layout 1,2" : "") << " title "
       << detail::gnuplot_dquoted(title + "\n" + subtitle) << " noenhanced font ',12'\n"
       << "set palette rgbformulae 33,13,10\n"
       // (a) perspective view of the boundary surface.
       << "set title '(a) perspective view: boundary surface (modified Euler angles (3.17))' "
          "noenhanced\n"
       << "set view " << gnuplot_number(options.view_rot_x) << ","
       << gnuplot_number(options.view_rot_z) << "\nset view equal xy\nset xyplane 0\nset grid\n"
       << "set xtics font ',8'\nset ytics font ',8'\nset ztics font ',8'\n"
       << "set xlabel " << detail::gnuplot_quoted(xlabel) << " noenhanced offset -2,-0.5\n"
       << "set ylabel " << detail::gnuplot_quoted(ylabel) << " noenhanced offset 4,-0.5\n"
       << "set zlabel 'z [mm]' rotate parallel noenhanced\n"
       << "set cblabel 'z [mm]' noenhanced\nset colorbox\n"
       << "set pm3d depthorder border lc rgb '#303030' lw 0.25\n"
       << "set style fill transparent solid 0.85\n"
       << "set key at screen " << (options.constraint_panel ? "0.25" : "0.5")
       << ",0.06 center bottom horizontal font ',9'\n"
       << "splot datafile index 0 using 1:2:3 with pm3d notitle";
  if (!fig.highlighted.empty()) {
    body << ", \\\n  for [k=1:" << fig.highlighted.size()
         << "] datafile index k using 1:2:3 with pm3d fc rgb 'black' notitle, \\\n"
         << "  NaN with lines lw 2.5 lc rgb 'black' title "
         << detail::gnuplot_quoted("highlighted z-sections (" +
                                   std::to_string(fig.highlighted.size()) + ")");
  }
  body << "\n";
  if (options.constraint_panel) {
    body << "unset pm3d\nunset colorbox\nunset view\nset size ratio -1\n"
         // Room inside the axes for the labels of the outer sections.
         << "set offsets graph 0.1, graph 0.1, graph 0.06, graph 0.06\n"
         << "set xlabel " << detail::gnuplot_quoted(xlabel) << " noenhanced offset 0,0\n"
         << "set ylabel " << detail::gnuplot_quoted(ylabel) << " noenhanced offset 0,0\n"
         << "set title '(b) top view: all z-sections (grey), highlighted ones by active "
            "constraint' noenhanced\n"
         << "set key outside right top vertical font ',9' title 'active constraint'\n";
    int label = 1;
    for (std::size_t k = 0; k < fig.highlighted.size(); ++k) {
      const CoupledSection& s = w.sections[static_cast<std::size_t>(fig.highlighted[k])];
      // Labels go round the polygons so that nested sections do not stack them.
      const std::size_t j = (k * n / fig.highlighted.size() + n / 8) % n;
      const PlanePoint p = boundary_point(s, j, angle_scale);
      const double dx = p.X - angle_scale * s.centre_x, dy = p.Y - angle_scale * s.centre_y;
      const double d = std::hypot(dx, dy);
      const double ux = d > 0.0 ? dx / d : 1.0, uy = d > 0.0 ? dy / d : 0.0;
      body << "set label " << label++ << " "
           << detail::gnuplot_quoted("z = " + short_number(1e3 * s.z) + " mm") << " at "
           << gnuplot_number(p.X) << "," << gnuplot_number(p.Y) << " "
           << (ux >= 0.0 ? "left" : "right") << " offset character " << gnuplot_number(0.8 * ux)
           << "," << gnuplot_number(0.8 * uy) << " front font ',8' noenhanced\n";
    }
    body << "plot datafile index 0 using 1:2 with lines lw 0.5 lc rgb '#c8c8c8' title "
            "'all z-sections'";
    for (std::size_t k = 0; k < kind_index.size(); ++k) {
      if (kind_index[k] < 0) continue;
      body << ", \\\n  datafile index " << kind_index[k] << " using 1:2 with lines lw 2.5 lc rgb '"
           << kConstraintColours[k] << "' title "
           << detail::gnuplot_quoted(constraint_legend(static_cast<ConstraintKind>(k)));
    }
    body << "\n";
  }
  body << "unset multiplot\nunset output\n";

  const int width = options.constraint_panel ? 1200 : 700;
  std::ostringstream gp;
  gp << "# Generated by pmloci (plotting/coupled_workspace_figure.cpp); edit and re-run: gnuplot "
     << paths.script_name() << "\n"
     << "datafile = " << detail::gnuplot_quoted(paths.data_name()) << "\n"
     << "set terminal svg size " << width
     << ",560 dynamic font 'DejaVu Sans,11'\nset termoption noenhanced\nset output "
     << detail::gnuplot_quoted(paths.svg_name()) << "\n"
     << body.str() << "reset\nset terminal pngcairo size " << width
     << ",560 font 'DejaVu Sans,11'\nset termoption noenhanced\nset output "
     << detail::gnuplot_quoted(paths.png_name()) << "\n"
     << body.str();
  detail::write_text_file(fig.script, gp.str());
  run_gnuplot(dir, paths.script_name());
  return fig;
}

}  // namespace pmloci::plotting
