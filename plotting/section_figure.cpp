#include "plotting/section_figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "geometry/check.hpp"
#include "geometry/orientation.hpp"
#include "loci/shell_workspace.hpp"
#include "loci/type2_locus.hpp"
#include "plotting/gnuplot.hpp"

namespace pmloci::plotting {

namespace {

constexpr int kArcSamples = 180;     ///< points per full circle of a boundary arc
constexpr int kConicSamples = 1200;  ///< x samples across a panel for the conic

using Curve = std::vector<Eigen::Vector2d>;

/// Pieces of the conic's real branches inside the section: for each x, the roots in y of
/// E2 y^2 + (E3 x + E5) y + (E1 x^2 + E4 x + E6) = 0, kept where the point is in the workspace.
std::vector<Curve> conic_pieces(const loci::Conic5a& k, const std::vector<loci::LegShell>& shells,
                                double z, double x0, double x1) {
  std::vector<Curve> pieces;
  Curve branch[2];
  auto flush = [&](int b) {
    if (branch[b].size() > 1) pieces.push_back(branch[b]);
    branch[b].clear();
  };
  const double E1 = k.E[0], E2 = k.E[1], E3 = k.E[2], E4 = k.E[3], E5 = k.E[4], E6 = k.E[5];
  // Sample x uniformly plus where the discriminant in y vanishes (the vertical tangents), so
  // that the two branches meet there.
  std::vector<double> xs;
  for (int i = 0; i <= kConicSamples; ++i) xs.push_back(x0 + (x1 - x0) * i / kConicSamples);
  {
    // disc(x) = (E3 x + E5)^2 - 4 E2 (E1 x^2 + E4 x + E6) = A x^2 + B x + C.
    const double A = E3 * E3 - 4 * E2 * E1, B = 2 * E3 * E5 - 4 * E2 * E4, C = E5 * E5 - 4 * E2 * E6;
    const double d = B * B - 4 * A * C;
    if (std::abs(A) > 1e-300 && d >= 0.0) {
      for (double t : {(-B - std::sqrt(d)) / (2 * A), (-B + std::sqrt(d)) / (2 * A)}) {
        if (t > x0 && t < x1) xs.push_back(t);
      }
    }
    std::sort(xs.begin(), xs.end());
  }
  for (const double x : xs) {
    const double a = E2, b = E3 * x + E5, c = E1 * x * x + E4 * x + E6;
    double y[2];
    bool ok = false;
    if (std::abs(a) > 1e-300) {
      const double scale = b * b + std::abs(4 * a * c);
      double disc = b * b - 4 * a * c;
      if (disc < 0.0 && disc > -1e-12 * scale) disc = 0.0;  // the tangent sample itself
      if (disc >= 0.0) {
        y[0] = (-b - std::sqrt(disc)) / (2 * a);
        y[1] = (-b + std::sqrt(disc)) / (2 * a);
        ok = true;
      }
    } else if (std::abs(b) > 1e-300) {
      y[0] = y[1] = -c / b;
      ok = true;
    }
    for (int s = 0; s < 2; ++s) {
      if (ok && loci::in_shells(shells, Eigen::Vector3d(x, y[s], z))) {
        branch[s].emplace_back(x, y[s]);
      } else {
        flush(s);
      }
    }
  }
  flush(0);
  flush(1);
  return pieces;
}

std::string fmt(double v) { return gnuplot_number(v); }

}  // namespace

SectionFigure plot_workspace_sections(const geometry::Mechanism& m, const Eigen::Matrix3d& Q,
                                      const std::vector<double>& heights, const std::string& dir,
                                      const std::string& stem, const std::string& title) {
  PMLOCI_CHECK_ARG(!heights.empty(), "needs at least one height");
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  SectionFigure fig;
  const fs::path base = fs::path(dir) / stem;
  fig.data = base.string() + ".dat";
  fig.script = base.string() + ".gp";
  fig.svg = base.string() + ".svg";
  fig.png = base.string() + ".png";

  const std::vector<loci::LegShell> shells = loci::leg_shells(m, Q);
  const bool conic = m.family.has_value();
  std::ostringstream data;
  // Per panel: the index ranges of its boundary blocks and conic blocks in the data file.
  std::vector<std::pair<int, int>> boundary_blocks, locus_blocks;
  int block = 0;
  double extent = 0.0;
  for (const loci::LegShell& s : shells) extent = std::max(extent, s.centre.head<2>().norm() + s.r_out);
  for (double z : heights) {
    const loci::ShellSection section = loci::shell_section(shells, z);
    const int first = block;
    for (const loci::SectionArc& a : section.arcs) {
      const int n = std::max(2, static_cast<int>(kArcSamples * (a.to - a.from) / (2 * M_PI)));
      data << "# boundary z=" << fmt(z) << " leg " << a.leg + 1 << (a.outer ? " outer\n" : " inner\n");
      for (int i = 0; i <= n; ++i) {
        const double t = a.from + (a.to - a.from) * i / n;
        data << fmt(1e3 * (a.centre.x() + a.radius * std::cos(t))) << " "
             << fmt(1e3 * (a.centre.y() + a.radius * std::sin(t))) << "\n";
      }
      data << "\n\n";
      ++block;
    }
    boundary_blocks.emplace_back(first, block);
    fig.boundary_curves += block - first;
    const int lfirst = block;
    if (conic) {
      const loci::Conic5a k = loci::conic_5a(m, Q);
      for (const Curve& c : conic_pieces(k, shells, z, -extent, extent)) {
        data << "# type II conic z=" << fmt(z) << "\n";
        for (const Eigen::Vector2d& p : c) data << fmt(1e3 * p.x()) << " " << fmt(1e3 * p.y()) << "\n";
        data << "\n\n";
        ++block;
      }
    }
    locus_blocks.emplace_back(lfirst, block);
    fig.locus_curves += block - lfirst;
  }
  {
    std::ofstream os(fig.data);
    os << "# pmloci: z-sections of the leg-length workspace and the Type II locus (case 1), mm\n"
       << data.str();
    if (!os) throw std::runtime_error("cannot write " + fig.data);
  }
  const geometry::EulerAngles e = geometry::euler_from_rotation(Q).angles;
  const double deg = 180.0 / M_PI;
  const std::string orientation = "(phi, theta, psi) = (" + fmt(e.phi * deg) + ", " +
                                  fmt(e.theta * deg) + ", " + fmt(e.psi * deg) + ") deg";
  const int n = static_cast<int>(heights.size());
  const std::string data_name = fs::path(fig.data).filename().string();
  std::ostringstream gp;
  gp << "# Generated by pmloci (plotting/section_figure.cpp); edit and re-run: gnuplot "
     << fs::path(fig.script).filename().string() << "\n"
     << "datafile = '" << data_name << "'\n"
     << "set size ratio -1\nset grid\nset key bottom right font ',9'\n"
     << "set xlabel 'x [mm]'\nset ylabel 'y [mm]'\n";
  auto panels = [&](const std::string& terminal, const std::string& output) {
    gp << "set terminal " << terminal << "\nset output '" << output << "'\n"
       << "set multiplot layout 1," << n << " title '" << title << "  " << orientation << "'\n";
    for (int p = 0; p < n; ++p) {
      gp << "set title 'z = " << fmt(1e3 * heights[static_cast<std::size_t>(p)]) << " mm'\n";
      gp << "plot ";
      bool first = true;
      for (int b = boundary_blocks[static_cast<std::size_t>(p)].first;
           b < boundary_blocks[static_cast<std::size_t>(p)].second; ++b) {
        gp << (first ? "" : ", ") << "datafile index " << b
           << " with lines lw 2 lc rgb 'black' "
           << (b == boundary_blocks[static_cast<std::size_t>(p)].first ? "title 'workspace boundary'"
                                                                      : "notitle");
        first = false;
      }
      for (int b = locus_blocks[static_cast<std::size_t>(p)].first;
           b < locus_blocks[static_cast<std::size_t>(p)].second; ++b) {
        gp << (first ? "" : ", ") << "datafile index " << b << " with lines lw 2 lc rgb 'red' "
           << (b == locus_blocks[static_cast<std::size_t>(p)].first ? "title 'Type II (5a conic)'"
                                                                   : "notitle");
        first = false;
      }
      if (first) gp << "NaN notitle";
      gp << "\n";
    }
    gp << "unset multiplot\nunset output\n";
  };
  const int width = 420 * n, height = 460;
  panels("svg size " + std::to_string(width) + "," + std::to_string(height) + " dynamic",
         fs::path(fig.svg).filename().string());
  panels("pngcairo size " + std::to_string(width) + "," + std::to_string(height),
         fs::path(fig.png).filename().string());
  {
    std::ofstream os(fig.script);
    os << gp.str();
    if (!os) throw std::runtime_error("cannot write " + fig.script);
  }
  run_gnuplot(fs::path(dir).string(), fs::path(fig.script).filename().string());
  return fig;
}

}  // namespace pmloci::plotting
