#include "plotting/locus_scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include "geometry/check.hpp"

namespace pmloci::plotting {

namespace {

/// Relative size of the coefficients of f(x, y, z0) (collapsed at one height) below which f is
/// treated as vanishing identically at that height, relative to the sum of the magnitudes of
/// the terms that were added into them (double rounding of cancelling terms is ~1e-16 of it).
constexpr double kVanishingRelative = 1e-11;
/// Bisection steps on in_shells when a curve leaves the workspace (edge / 2^40).
constexpr int kBoundaryBisections = 40;

/// f(x, y) at a fixed height: dense coefficients c(i, j) of x^i y^j.
struct Bivariate {
  Eigen::MatrixXd c;
  double operator()(double x, double y) const {
    double value = 0.0, xp = 1.0;
    for (Eigen::Index i = 0; i < c.rows(); ++i) {
      double row = 0.0, yp = 1.0;
      for (Eigen::Index j = 0; j < c.cols(); ++j) {
        row += c(i, j) * yp;
        yp *= y;
      }
      value += row * xp;
      xp *= x;
    }
    return value;
  }
};

/// Collapses f at height z; `vanishes` is set when every collapsed coefficient is negligible.
Bivariate at_height(const loci::XyzPolynomial& f, double z, bool& vanishes) {
  int dx = 0, dy = 0;
  for (const auto& e : f.exponents) {
    dx = std::max(dx, e[0]);
    dy = std::max(dy, e[1]);
  }
  Bivariate b{Eigen::MatrixXd::Zero(dx + 1, dy + 1)};
  Eigen::MatrixXd magnitude = Eigen::MatrixXd::Zero(dx + 1, dy + 1);
  for (std::size_t k = 0; k < f.exponents.size(); ++k) {
    const auto& e = f.exponents[k];
    const double term = f.coefficients[k] * std::pow(z, e[2]);
    b.c(e[0], e[1]) += term;
    magnitude(e[0], e[1]) += std::abs(term);
  }
  // Compare on a common length scale (1 m): a coefficient and its magnitude share their units.
  vanishes = true;
  for (Eigen::Index i = 0; i < b.c.rows(); ++i) {
    for (Eigen::Index j = 0; j < b.c.cols(); ++j) {
      if (std::abs(b.c(i, j)) > kVanishingRelative * magnitude(i, j)) vanishes = false;
    }
  }
  return b;
}

/// Root of g on [a, b] where g(a) and g(b) have opposite signs (g(a) <= 0 < g(b) or reverse).
template <class G>
Eigen::Vector2d bisect(const G& g, Eigen::Vector2d a, Eigen::Vector2d b, int steps) {
  const bool a_positive = g(a) > 0.0;
  for (int k = 0; k < steps; ++k) {
    const Eigen::Vector2d m = 0.5 * (a + b);
    if ((g(m) > 0.0) == a_positive) {
      a = m;
    } else {
      b = m;
    }
  }
  return 0.5 * (a + b);
}

/// Zero-set polylines of f on the grid (marching squares, saddles resolved by f at the cell
/// centre), each crossing refined by bisection.
std::vector<std::vector<Eigen::Vector2d>> zero_set(const Bivariate& f, double x0, double x1,
                                                   double y0, double y1, int n, int bisections) {
  const auto xs = [&](int i) { return x0 + (x1 - x0) * i / (n - 1); };
  const auto ys = [&](int j) { return y0 + (y1 - y0) * j / (n - 1); };
  Eigen::MatrixXd v(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) v(i, j) = f(xs(i), ys(j));
  }
  const auto g = [&](const Eigen::Vector2d& p) { return f(p.x(), p.y()); };
  std::vector<Eigen::Vector2d> points;
  std::map<std::pair<int, int>, int> edge_point;  // key: (2 * (i * n + j) + vertical, 0)
  const auto crossing = [&](int i, int j, bool vertical) {
    const int key = 2 * (i * n + j) + (vertical ? 1 : 0);
    const auto found = edge_point.find({key, 0});
    if (found != edge_point.end()) return found->second;
    const Eigen::Vector2d a(xs(i), ys(j));
    const Eigen::Vector2d b = vertical ? Eigen::Vector2d(xs(i), ys(j + 1))
                                       : Eigen::Vector2d(xs(i + 1), ys(j));
    points.push_back(bisect(g, a, b, bisections));
    const int id = static_cast<int>(points.size()) - 1;
    edge_point[{key, 0}] = id;
    return id;
  };
  std::vector<std::vector<int>> neighbours;
  const auto link = [&](int p, int q) {
    if (static_cast<int>(neighbours.size()) <= std::max(p, q)) neighbours.resize(std::max(p, q) + 1);
    neighbours[static_cast<std::size_t>(p)].push_back(q);
    neighbours[static_cast<std::size_t>(q)].push_back(p);
  };
  for (int i = 0; i + 1 < n; ++i) {
    for (int j = 0; j + 1 < n; ++j) {
      const bool b0 = v(i, j) > 0, b1 = v(i + 1, j) > 0, b2 = v(i + 1, j + 1) > 0,
                 b3 = v(i, j + 1) > 0;
      const bool bottom = b0 != b1, right = b1 != b2, top = b3 != b2, left = b0 != b3;
      const int count = bottom + right + top + left;
      if (count == 0) continue;
      const auto B = [&] { return crossing(i, j, false); };
      const auto R = [&] { return crossing(i + 1, j, true); };
      const auto T = [&] { return crossing(i, j + 1, false); };
      const auto L = [&] { return crossing(i, j, true); };
      if (count == 2) {
        std::vector<int> ends;
        if (bottom) ends.push_back(B());
        if (right) ends.push_back(R());
        if (top) ends.push_back(T());
        if (left) ends.push_back(L());
        link(ends[0], ends[1]);
      } else {  // saddle: four crossings
        const bool centre = f(0.5 * (xs(i) + xs(i + 1)), 0.5 * (ys(j) + ys(j + 1))) > 0;
        if (centre == b0) {  // corners 0 and 2 joined through the centre
          link(B(), R());
          link(T(), L());
        } else {
          link(L(), B());
          link(R(), T());
        }
      }
    }
  }
  neighbours.resize(points.size());
  std::vector<bool> used(points.size(), false);
  std::vector<std::vector<Eigen::Vector2d>> lines;
  const auto walk = [&](int start) {
    std::vector<Eigen::Vector2d> line{points[static_cast<std::size_t>(start)]};
    used[static_cast<std::size_t>(start)] = true;
    int previous = -1, current = start;
    for (;;) {
      int next = -1;
      for (int q : neighbours[static_cast<std::size_t>(current)]) {
        if (q != previous && !used[static_cast<std::size_t>(q)]) {
          next = q;
          break;
        }
      }
      if (next < 0) {
        // Closed loop: back at the start.
        for (int q : neighbours[static_cast<std::size_t>(current)]) {
          if (q == start && previous != start && line.size() > 2) {
            line.push_back(points[static_cast<std::size_t>(start)]);
            break;
          }
        }
        break;
      }
      used[static_cast<std::size_t>(next)] = true;
      line.push_back(points[static_cast<std::size_t>(next)]);
      previous = current;
      current = next;
    }
    if (line.size() > 1) lines.push_back(line);
  };
  // Open curves (ends on the grid border) first, then loops.
  for (std::size_t p = 0; p < points.size(); ++p) {
    if (!used[p] && neighbours[p].size() == 1) walk(static_cast<int>(p));
  }
  for (std::size_t p = 0; p < points.size(); ++p) {
    if (!used[p]) walk(static_cast<int>(p));
  }
  return lines;
}

/// Samples the arcs of a section: one polyline per arc.
std::vector<Polyline3> arc_polylines(const loci::ShellSection& section, int samples) {
  std::vector<Polyline3> out;
  for (const loci::SectionArc& a : section.arcs) {
    const int n = std::max(2, static_cast<int>(samples * (a.to - a.from) / (2 * M_PI)));
    Polyline3 line;
    for (int i = 0; i <= n; ++i) {
      const double t = a.from + (a.to - a.from) * i / n;
      line.emplace_back(a.centre.x() + a.radius * std::cos(t),
                        a.centre.y() + a.radius * std::sin(t), section.z);
    }
    out.push_back(line);
  }
  return out;
}

}  // namespace

SceneLayer workspace_section_layer(const std::vector<loci::LegShell>& shells,
                                   const std::vector<double>& heights, int arc_samples) {
  PMLOCI_CHECK_ARG(!heights.empty(), "workspace_section_layer(): needs at least one height");
  PMLOCI_CHECK_ARG(arc_samples >= 8,
                   "workspace_section_layer(): arc_samples must be >= 8, got " << arc_samples);
  SceneLayer layer;
  layer.label = "workspace boundary (leg lengths, (3.3))";
  layer.colour = "black";
  layer.section_heights = heights;
  for (double z : heights) {
    for (Polyline3& p : arc_polylines(loci::shell_section(shells, z), arc_samples)) {
      layer.polylines.push_back(std::move(p));
    }
  }
  return layer;
}

SceneLayer locus_section_layer(const loci::XyzPolynomial& f,
                               const std::vector<loci::LegShell>& shells,
                               const std::vector<double>& heights, const std::string& label,
                               const std::string& colour, const ZeroSetOptions& options) {
  PMLOCI_CHECK_ARG(!heights.empty(), "locus_section_layer(): needs at least one height");
  PMLOCI_CHECK_ARG(options.grid >= 3,
                   "locus_section_layer(): grid must be >= 3 nodes, got " << options.grid);
  SceneLayer layer;
  layer.label = label;
  layer.colour = colour;
  layer.section_heights = heights;
  std::vector<double> vanishing;
  for (double z : heights) {
    const loci::ShellSection section = loci::shell_section(shells, z);
    if (section.arcs.empty()) continue;
    double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
    for (const Polyline3& p : arc_polylines(section, 360)) {
      for (const Eigen::Vector3d& q : p) {
        x0 = std::min(x0, q.x());
        x1 = std::max(x1, q.x());
        y0 = std::min(y0, q.y());
        y1 = std::max(y1, q.y());
      }
    }
    const double pad = 0.02 * std::max(x1 - x0, y1 - y0) + 1e-6;
    bool vanishes = false;
    const Bivariate g = at_height(f, z, vanishes);
    if (vanishes) {
      vanishing.push_back(z);
      continue;
    }
    const auto inside = [&](const Eigen::Vector2d& p) {
      return loci::in_shells(shells, Eigen::Vector3d(p.x(), p.y(), z));
    };
    const auto inside_value = [&](const Eigen::Vector2d& p) { return inside(p) ? 1.0 : -1.0; };
    for (const auto& line : zero_set(g, x0 - pad, x1 + pad, y0 - pad, y1 + pad, options.grid,
                                     options.bisections)) {
      Polyline3 piece;
      const auto flush = [&] {
        if (piece.size() > 1) layer.polylines.push_back(piece);
        piece.clear();
      };
      for (std::size_t k = 0; k < line.size(); ++k) {
        const bool in = inside(line[k]);
        if (k > 0 && in != inside(line[k - 1])) {
          const Eigen::Vector2d cut =
              bisect(inside_value, line[k - 1], line[k], kBoundaryBisections);
          piece.emplace_back(cut.x(), cut.y(), z);
          if (!in) flush();
        }
        if (in) piece.emplace_back(line[k].x(), line[k].y(), z);
      }
      flush();
    }
  }
  if (!vanishing.empty()) {
    layer.note = "the locus polynomial vanishes identically at " +
                 std::to_string(vanishing.size()) + " of the heights (every point is singular)";
  }
  return layer;
}

std::vector<double> spread_heights(double z_min, double z_max, int count) {
  PMLOCI_CHECK_ARG(z_min < z_max, "spread_heights(): needs z_min < z_max, got " << z_min << ", "
                                                                                << z_max);
  PMLOCI_CHECK_ARG(count >= 1, "spread_heights(): count must be >= 1, got " << count);
  std::vector<double> z;
  for (int k = 1; k <= count; ++k) z.push_back(z_min + (z_max - z_min) * k / (count + 1));
  return z;
}

std::size_t point_count(const SceneLayer& layer) {
  std::size_t n = 0;
  for (const Polyline3& p : layer.polylines) n += p.size();
  return n + 3 * layer.triangles.size();
}

}  // namespace pmloci::plotting
