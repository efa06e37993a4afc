#include "plotting/conic_map_figure.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "geometry/check.hpp"
#include "geometry/orientation.hpp"
#include "plotting/detail/figure_output.hpp"
#include "plotting/gnuplot.hpp"

namespace pmloci::plotting {

namespace {

/// A node whose max |E_i| is below this fraction of the map's largest is `vanishing`.
constexpr double kVanishingRelative = 1e-9;
/// delta is drawn clipped to [-kDeltaClip, kDeltaClip].
constexpr double kDeltaClip = 3.0;

double degrees(double radians) { return radians * 180.0 / M_PI; }

std::string angle_symbol(EulerAngle a) {
  switch (a) {
    case EulerAngle::phi: return "{/Symbol f}";
    case EulerAngle::theta: return "{/Symbol q}";
    case EulerAngle::psi: return "{/Symbol y}";
  }
  return "";
}

/// The kind of a classified conic (loci::classify_conic()) by its type.
ConicKind kind_of(const loci::Conic5a& k) {
  if (k.type == "whole plane") return ConicKind::vanishing;
  if (k.type == "parabola" || k.type == "parallel lines") return ConicKind::parabolic;
  if (k.type == "hyperbola" || k.type == "line pair") return ConicKind::hyperbolic;
  return ConicKind::elliptic;  // ellipse, circle, point, empty
}

}  // namespace

std::string to_string(EulerAngle a) {
  switch (a) {
    case EulerAngle::phi: return "phi";
    case EulerAngle::theta: return "theta";
    case EulerAngle::psi: return "psi";
  }
  return "";
}

std::string to_string(ConicKind k) {
  switch (k) {
    case ConicKind::elliptic: return "elliptic";
    case ConicKind::parabolic: return "parabolic";
    case ConicKind::hyperbolic: return "hyperbolic";
    case ConicKind::vanishing: return "vanishing";
  }
  return "";
}

ConicKind conic_kind(const std::array<double, 6>& E, double zero_scale) {
  double scale = 0.0;
  for (double e : E) scale = std::max(scale, std::abs(e));
  if (scale <= zero_scale) return ConicKind::vanishing;
  return kind_of(loci::classify_conic(E));
}

double conic_delta_normalised(const std::array<double, 6>& E) {
  return loci::classify_conic(E).delta_normalised;
}

ConicMap conic_type_map(const loci::Type2Locus& case1, EulerAngle u_angle, double u_min,
                        double u_max, int n_u, EulerAngle v_angle, double v_min, double v_max,
                        int n_v, double fixed_value) {
  PMLOCI_CHECK_ARG(case1.actuation() == loci::ActuationCase::case1,
                   "conic_type_map(): needs the case-1 locus (the 5a conic)");
  PMLOCI_CHECK_ARG(u_angle != v_angle, "conic_type_map(): the two map angles must differ, got "
                                           << to_string(u_angle) << " twice");
  PMLOCI_CHECK_ARG(n_u >= 2 && n_v >= 2, "conic_type_map(): needs >= 2 nodes per axis, got "
                                             << n_u << " x " << n_v);
  PMLOCI_CHECK_ARG(std::isfinite(u_min) && std::isfinite(u_max) && u_min < u_max &&
                       std::isfinite(v_min) && std::isfinite(v_max) && v_min < v_max &&
                       std::isfinite(fixed_value),
                   "conic_type_map(): expected finite ranges with min < max");
  ConicMap map;
  map.u_angle = u_angle;
  map.v_angle = v_angle;
  for (EulerAngle a : {EulerAngle::phi, EulerAngle::theta, EulerAngle::psi}) {
    if (a != u_angle && a != v_angle) map.fixed_angle = a;
  }
  map.fixed_value = fixed_value;
  for (int i = 0; i < n_u; ++i) map.u.push_back(u_min + (u_max - u_min) * i / (n_u - 1));
  for (int j = 0; j < n_v; ++j) map.v.push_back(v_min + (v_max - v_min) * j / (n_v - 1));
  std::vector<std::array<double, 6>> E(static_cast<std::size_t>(n_u * n_v));
  double largest = 0.0;
  for (int i = 0; i < n_u; ++i) {
    for (int j = 0; j < n_v; ++j) {
      double angles[3] = {0, 0, 0};
      angles[static_cast<int>(u_angle)] = map.u[static_cast<std::size_t>(i)];
      angles[static_cast<int>(v_angle)] = map.v[static_cast<std::size_t>(j)];
      angles[static_cast<int>(map.fixed_angle)] = fixed_value;
      const Eigen::Matrix3d Q =
          geometry::rotation_from_euler(geometry::EulerAngles{angles[0], angles[1], angles[2]});
      auto& e = E[static_cast<std::size_t>(i * n_v + j)];
      e = loci::conic_coefficients(case1.at_orientation(Q));
      for (double c : e) largest = std::max(largest, std::abs(c));
    }
  }
  map.kind.resize(n_u, n_v);
  map.delta.resize(n_u, n_v);
  for (int i = 0; i < n_u; ++i) {
    for (int j = 0; j < n_v; ++j) {
      const auto& e = E[static_cast<std::size_t>(i * n_v + j)];
      double scale = 0.0;
      for (double c : e) scale = std::max(scale, std::abs(c));
      // The map-relative test first (rounding noise of a vanishing content factor), then the
      // classification of loci::classify_conic().
      const loci::Conic5a conic = loci::classify_conic(e);
      const ConicKind k = scale <= kVanishingRelative * largest ? ConicKind::vanishing
                                                                 : kind_of(conic);
      map.kind(i, j) = static_cast<int>(k);
      map.delta(i, j) = k == ConicKind::vanishing ? std::nan("") : conic.delta_normalised;
      ++map.counts[static_cast<int>(k)];
    }
  }
  return map;
}

ConicMapFigure plot_conic_map(const ConicMap& map, const std::string& dir, const std::string& stem,
                              const std::string& title) {
  const detail::FigurePaths paths = detail::figure_paths(dir, stem);
  ConicMapFigure fig{paths.data, paths.script, paths.svg, paths.png};
  std::ostringstream data;
  data << "# pmloci map of the 5a conic: " << to_string(map.u_angle) << " [deg], "
       << to_string(map.v_angle) << " [deg], kind (0 elliptic, 1 parabolic, 2 hyperbolic, 3 "
       << "vanishing), delta (4.18) with E1 = 1; " << to_string(map.fixed_angle) << " = "
       << gnuplot_number(degrees(map.fixed_value)) << " deg\n";
  for (std::size_t i = 0; i < map.u.size(); ++i) {
    for (std::size_t j = 0; j < map.v.size(); ++j) {
      const auto ii = static_cast<Eigen::Index>(i), jj = static_cast<Eigen::Index>(j);
      const double d = map.delta(ii, jj);
      data << gnuplot_number(degrees(map.u[i])) << " " << gnuplot_number(degrees(map.v[j])) << " "
           << map.kind(ii, jj) << " " << (std::isnan(d) ? std::string("NaN") : gnuplot_number(d))
           << "\n";
    }
    data << "\n";
  }
  detail::write_text_file(fig.data, data.str());

  const std::string ulabel = angle_symbol(map.u_angle) + " [deg]";
  const std::string vlabel = angle_symbol(map.v_angle) + " [deg]";
  const std::string clip = gnuplot_number(kDeltaClip);
  std::ostringstream body;
  body << "set contour base\nset cntrparam levels discrete 0\nunset surface\nset view map\n"
       << "set table $zero\nsplot datafile using 1:2:4 with lines notitle\nunset table\n"
       << "unset contour\nset surface\n"
       << "set multiplot layout 1,2 title "
       << detail::gnuplot_dquoted(title + "\n" + angle_symbol(map.fixed_angle) + " = " +
                                  gnuplot_number(degrees(map.fixed_value)) + " deg")
       << " font ',12'\n"
       << "set xlabel '" << ulabel << "'\nset ylabel '" << vlabel << "'\n"
       << "set xrange [" << gnuplot_number(degrees(map.u.front())) << ":"
       << gnuplot_number(degrees(map.u.back())) << "]\nset yrange ["
       << gnuplot_number(degrees(map.v.front())) << ":" << gnuplot_number(degrees(map.v.back()))
       << "]\nset size ratio -1\nset key bottom right font ',9' box opaque\n"
       // (a) the type
       << "set title '(a) type of the Type II cylinder (4.17)'\n"
       << "set palette maxcolors 4\n"
       << "set palette defined (0 '#4575b4', 1 '#fee090', 2 '#d73027', 3 '#999999')\n"
       << "set cbrange [-0.5:3.5]\n"
       << "set cbtics ('elliptic' 0, 'parabolic' 1, 'hyperbolic' 2, 'vanishing' 3)\n"
       << "plot datafile using 1:2:3 with image notitle, \\\n"
       << "  $zero using 1:2 with lines lw 2 lc rgb 'black' title 'parabolic ({/Symbol d} = 0)'\n"
       // (b) delta
       << "set title '(b) {/Symbol d} = E_1E_2 - E_3^2/4 (4.18), E_1 = 1'\n"
       << "set palette maxcolors 0\n"
       << "set palette defined (-" << clip << " '#2166ac', 0 'white', " << clip << " '#b2182b')\n"
       << "set cbrange [-" << clip << ":" << clip << "]\nset cbtics auto\n"
       << "set cblabel '{/Symbol d} (clipped to [-" << clip << ", " << clip << "])'\n"
       << "plot datafile using 1:2:($4 > " << clip << " ? " << clip << " : ($4 < -" << clip
       << " ? -" << clip << " : $4)) with image notitle, \\\n"
       << "  $zero using 1:2 with lines lw 2 lc rgb 'black' title '{/Symbol d} = 0'\n"
       << "unset multiplot\nunset output\n";
  std::ostringstream gp;
  gp << "# Generated by pmloci (plotting/conic_map_figure.cpp); edit and re-run: gnuplot "
     << paths.script_name() << "\n"
     << "datafile = " << detail::gnuplot_quoted(paths.data_name()) << "\n"
     << "set terminal svg size 1200,540 dynamic enhanced font 'DejaVu Sans,11'\nset output "
     << detail::gnuplot_quoted(paths.svg_name()) << "\n"
     << body.str() << "reset\n"
     << "set terminal pngcairo size 1200,540 enhanced font 'DejaVu Sans,11'\nset output "
     << detail::gnuplot_quoted(paths.png_name()) << "\n"
     << body.str();
  detail::write_text_file(fig.script, gp.str());
  run_gnuplot(dir, paths.script_name());
  return fig;
}

}  // namespace pmloci::plotting
