#include "plotting/top_view_figure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <Eigen/Dense>

#include "geometry/check.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "loci/type2_locus.hpp"
#include "plotting/detail/figure_output.hpp"
#include "plotting/gnuplot.hpp"

namespace pmloci::plotting {

namespace {

/// Distance [m] from the common point to every trace below which the traces are drawn and
/// reported as concurrent (condition 5a). 1 micrometre.
constexpr double kConcurrentDistance = 1e-6;
/// Reciprocal condition number of the 2 x 2 normal equations below which the traces are
/// treated as parallel (P_Delta at infinity).
constexpr double kParallelTracesRcond = 1e-10;

std::string mm(double metres) { return gnuplot_number(1e3 * metres); }

void point(std::ostringstream& os, const Eigen::Vector3d& p) {
  os << mm(p.x()) << " " << mm(p.y()) << "\n";
}

}  // namespace

TopViewFigure plot_top_view(const geometry::Mechanism& m, const geometry::Pose& pose,
                            const std::string& dir, const std::string& stem,
                            const std::string& title) {
  const geometry::InverseKinematics ik = geometry::solve_ik(m, pose);
  PMLOCI_CHECK_ARG(ik.reachable, "plot_top_view(): the pose is unreachable (leg "
                                     << ik.failed_leg + 1 << "), its leg planes are undefined");
  TopViewFigure fig;
  fig.condition_5a = loci::condition_5a_joint_space(m, ik);  // throws for < 3 actuated legs
  const detail::FigurePaths paths = detail::figure_paths(dir, stem);
  fig.data = paths.data;
  fig.script = paths.script;
  fig.svg = paths.svg;
  fig.png = paths.png;

  // Traces d_i: n_i . q = c_i with n_i the unit horizontal normal u_i / |u_i| of Delta_i.
  Eigen::Matrix2d N = Eigen::Matrix2d::Zero();
  Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
  std::vector<Eigen::Vector2d> normals, origins;
  for (std::size_t i = 0; i < m.legs.size(); ++i) {
    const geometry::LegKinematics& k = ik.legs[i];
    if (m.legs[i].actuated.empty()) continue;
    const Eigen::Vector2d n = k.u.head<2>().normalized();
    normals.push_back(n);
    origins.push_back(k.P0.head<2>());
    N += n * n.transpose();
    rhs += n * n.dot(k.P0.head<2>());
  }
  const Eigen::JacobiSVD<Eigen::Matrix2d> svd(N);
  const double rcond = svd.singularValues()(1) / svd.singularValues()(0);
  fig.p_delta_finite = rcond > kParallelTracesRcond;
  fig.max_trace_distance = std::numeric_limits<double>::infinity();
  if (fig.p_delta_finite) {
    fig.p_delta = N.ldlt().solve(rhs);
    fig.max_trace_distance = 0.0;
    for (std::size_t i = 0; i < normals.size(); ++i) {
      fig.max_trace_distance = std::max(
          fig.max_trace_distance, std::abs(normals[i].dot(fig.p_delta - origins[i])));
    }
  }
  fig.concurrent = fig.p_delta_finite && fig.max_trace_distance <= kConcurrentDistance;

  // View: the base and the platform, and P_Delta if it is not far away.
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  double reach = 0.0;
  for (const geometry::LegKinematics& k : ik.legs) {
    for (const Eigen::Vector3d& q : {k.P0, k.P5}) {
      lo = lo.cwiseMin(q.head<2>());
      hi = hi.cwiseMax(q.head<2>());
    }
    reach = std::max(reach, k.P0.head<2>().norm());
  }
  const bool p_delta_shown =
      fig.p_delta_finite && fig.p_delta.norm() <= 3.0 * std::max(reach, 1e-3);
  if (p_delta_shown) {
    lo = lo.cwiseMin(fig.p_delta);
    hi = hi.cwiseMax(fig.p_delta);
  }
  const double pad = 0.12 * (hi - lo).maxCoeff() + 1e-3;
  lo -= Eigen::Vector2d::Constant(pad);
  hi += Eigen::Vector2d::Constant(pad);
  const double span = 4.0 * (hi - lo).maxCoeff();

  std::ostringstream data;
  data << "# pmloci top view of the mechanism (base plane projection), x y [mm]\n"
       << "# index 0: base triangle P_i0\n";
  for (std::size_t i = 0; i <= ik.legs.size(); ++i) point(data, ik.legs[i % ik.legs.size()].P0);
  data << "\n\n# index 1: platform P_i5 (projected)\n";
  for (std::size_t i = 0; i <= ik.legs.size(); ++i) point(data, ik.legs[i % ik.legs.size()].P5);
  data << "\n\n# index 2: legs: links P0-P2, P2-P3, P0-P1, P1-P5 (projected)\n";
  for (const geometry::LegKinematics& k : ik.legs) {
    for (const auto& [a, b] : {std::pair{k.P0, k.P2}, std::pair{k.P2, k.P3},
                               std::pair{k.P0, k.P1}, std::pair{k.P1, k.P5}}) {
      point(data, a);
      point(data, b);
      data << "\n";
    }
  }
  data << "\n# index 3: traces d_i of the leg planes on the base plane\n";
  for (std::size_t i = 0; i < normals.size(); ++i) {
    const Eigen::Vector2d t(-normals[i].y(), normals[i].x());
    for (double s : {-span, span}) {
      const Eigen::Vector2d q = origins[i] + s * t;
      data << mm(q.x()) << " " << mm(q.y()) << "\n";
    }
    data << "\n";
  }
  data << "\n# index 4: C' (projection of the platform centre)\n"
       << mm(pose.p.x()) << " " << mm(pose.p.y()) << "\n\n\n# index 5: P_Delta\n";
  if (p_delta_shown) {
    data << mm(fig.p_delta.x()) << " " << mm(fig.p_delta.y()) << "\n";
  } else {
    data << "NaN NaN\n";
  }
  detail::write_text_file(fig.data, data.str());

  std::ostringstream status;
  if (fig.concurrent) {
    status << "condition 5a holds: traces d_1, d_2, d_3 concurrent at P_Delta = (" << mm(fig.p_delta.x())
           << ", " << mm(fig.p_delta.y()) << ") mm";
  } else if (fig.p_delta_finite) {
    status << "condition 5a does not hold: traces " << gnuplot_number(1e3 * fig.max_trace_distance)
           << " mm from their common point";
  } else {
    status << "traces parallel: P_Delta at infinity";
  }
  status << ";  (A.16) = " << gnuplot_number(fig.condition_5a) << " m";
  std::ostringstream body;
  body << "set title " << detail::gnuplot_dquoted(title + "\n" + status.str())
       << " noenhanced font ',10'\n"
       << "set size ratio -1\nset grid\nset xlabel 'x [mm]'\nset ylabel 'y [mm]'\n"
       << "set xrange [" << mm(lo.x()) << ":" << mm(hi.x()) << "]\nset yrange [" << mm(lo.y())
       << ":" << mm(hi.y()) << "]\n"
       << "set clip two\n"  // the traces run across the whole view
       << "set key outside bottom center horizontal maxrows 3 font ',9'\n";
  for (std::size_t i = 0; i < ik.legs.size(); ++i) {
    const Eigen::Vector3d& q = ik.legs[i].P0;
    body << "set label " << i + 1 << " 'P_{" << i + 1 << "0}' at " << mm(q.x()) << ","
         << mm(q.y()) << " offset 0.6,0.6 font ',9'\n";
  }
  if (p_delta_shown) {
    body << "set label 10 'P_{/Symbol D}' at " << mm(fig.p_delta.x()) << ","
         << mm(fig.p_delta.y()) << " offset 0.8,-0.8 font ',10' textcolor rgb '#d62728'\n";
  }
  body << "plot datafile index 3 with lines dt 2 lw 1.5 lc rgb '#1f77b4' title 'traces d_i of "
          "the leg planes {/Symbol D}_i', \\\n"
       << "  datafile index 0 with linespoints lw 2 pt 7 ps 0.8 lc rgb 'black' title 'base "
          "P_{i0}', \\\n"
       << "  datafile index 1 with linespoints lw 2 pt 7 ps 0.8 lc rgb '#2ca02c' title "
          "'platform P_{i5} (projected)', \\\n"
       << "  datafile index 2 with lines lw 2.5 lc rgb '#7f7f7f' title 'legs (projected)', \\\n"
       << "  datafile index 4 with points pt 2 ps 1.5 lw 2 lc rgb '#2ca02c' title \"C'\", \\\n"
       << "  datafile index 5 with points pt 6 ps 2 lw 2.5 lc rgb '#d62728' title 'P_{/Symbol "
          "D}'\n"
       << "unset output\n";
  std::ostringstream gp;
  gp << "# Generated by pmloci (plotting/top_view_figure.cpp); edit and re-run: gnuplot "
     << paths.script_name() << "\n"
     << "datafile = " << detail::gnuplot_quoted(paths.data_name()) << "\n"
     << "set terminal svg size 720,800 dynamic enhanced font 'DejaVu Sans,11'\nset output "
     << detail::gnuplot_quoted(paths.svg_name()) << "\n"
     << body.str() << "set terminal pngcairo size 720,800 enhanced font 'DejaVu Sans,11'\n"
     << "set output " << detail::gnuplot_quoted(paths.png_name()) << "\n"
     << "replot\nunset output\n";
  detail::write_text_file(fig.script, gp.str());
  run_gnuplot(dir, paths.script_name());
  return fig;
}

}  // namespace pmloci::plotting
