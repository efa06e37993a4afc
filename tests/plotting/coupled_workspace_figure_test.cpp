// Tests of plotting/coupled_workspace_figure.hpp (Fig. 3.8). Oracles: the CoupledWorkspace that
// was drawn (every plotted boundary point read back from the data file equals theta (cos phi,
// sin phi) of its section; V2's independent check, the trapezoidal integral of the polygon
// areas, recomputed from the data file alone), the constraint reported at each boundary point,
// and the rendered files (well-formed SVG with the axis labels and units, PNG size, not blank).
#include "plotting/coupled_workspace_figure.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "geometry/mechanism_io.hpp"
#include "loci/design_sweep.hpp"
#include "tests/geometry/test_mechanisms.hpp"
#include "tests/plotting/figure_checks.hpp"

namespace pmloci::plotting {
namespace {

using test::count_of;
using test::png_info;
using test::read_file;
using test::xml_nesting_error;
constexpr double kRadToDeg = 180.0 / M_PI;

std::string fresh_dir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/pmloci_" + name;
  std::filesystem::remove_all(dir);
  return dir;
}

/// The setting of Fig. 3.8: the second optimum of Table 3.2 at (x, y, psi) = (0, 0, psi_av),
/// thesis resolution (n_phi = 61, n_z = 150).
const loci::CoupledWorkspace& fig38() {
  static const loci::CoupledWorkspace w = [] {
    const geometry::Mechanism m =
        geometry::load_mechanism(pmloci::test::mechanism_path("optimum_2_coupled_table_3_2.json"));
    return loci::coupled_workspace(m, 0.0, 0.0,
                                   loci::phi_average(m.family->b, m.family->r, m.family->alpha1));
  }();
  return w;
}

/// A data file split into indices (separated by two blank lines) of blocks (one blank line) of
/// rows of numbers; comment lines skipped.
using Block = std::vector<std::vector<double>>;
std::vector<std::vector<Block>> read_indices(const std::string& path) {
  std::istringstream in(read_file(path));
  std::vector<std::vector<Block>> indices(1);
  std::string line;
  int blanks = 0;
  bool open = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '#') continue;
    if (line.empty()) {
      ++blanks;
      open = false;
      continue;
    }
    if (blanks >= 2 && !indices.back().empty()) indices.emplace_back();
    blanks = 0;
    if (!open) indices.back().emplace_back();
    open = true;
    std::istringstream row(line);
    std::vector<double> values;
    std::string token;
    while (row >> token) values.push_back(std::stod(token));
    indices.back().back().push_back(values);
  }
  return indices;
}

/// Relative agreement of %.6g output.
void expect_printed(double printed, double exact, const std::string& what) {
  EXPECT_NEAR(printed, exact, 1e-5 * std::abs(exact) + 1e-9) << what;
}

// Oracle: the workspace itself. Index 0 holds the Phase III matrices X, Y, Z (S15): one block per
// section, n_phi + 1 points, the first repeated, X = theta cos phi, Y = theta sin phi in deg.
TEST(CoupledWorkspaceFigure, PlottedBoundaryIsTheWorkspaceBoundary) {
  const loci::CoupledWorkspace& w = fig38();
  ASSERT_FALSE(w.empty);
  const std::string dir = fresh_dir("coupled_fig38");
  const CoupledWorkspaceFigure fig = plot_coupled_workspace(w, dir, "coupled", "second optimum");
  const std::size_t n = w.sections.front().theta.size();
  EXPECT_EQ(fig.surface_rows, static_cast<int>(w.sections.size()));
  EXPECT_EQ(fig.surface_columns, static_cast<int>(n) + 1);
  const auto indices = read_indices(fig.data);
  ASSERT_GE(indices.size(), 3u);
  const std::vector<Block>& surface = indices[0];
  ASSERT_EQ(surface.size(), w.sections.size());
  // V2's independent check recomputed from the plotted points only: shoelace area of each
  // section [rad^2], trapezoidal rule over z [m] (loci::CoupledWorkspace::volume_polygon).
  double volume = 0.0, previous_area = 0.0, previous_z = 0.0;
  for (std::size_t i = 0; i < surface.size(); ++i) {
    const loci::CoupledSection& s = w.sections[i];
    ASSERT_EQ(surface[i].size(), n + 1) << "section " << i;
    double area2 = 0.0;
    for (std::size_t c = 0; c <= n; ++c) {
      const std::vector<double>& row = surface[i][c];
      ASSERT_EQ(row.size(), 6u);
      const std::size_t j = c % n;
      expect_printed(row[0], kRadToDeg * s.theta[j] * std::cos(s.phi[j]), "X");
      expect_printed(row[1], kRadToDeg * s.theta[j] * std::sin(s.phi[j]), "Y");
      expect_printed(row[2], 1e3 * s.z, "z");
      EXPECT_EQ(row[3], static_cast<double>(i));
      EXPECT_EQ(row[4], static_cast<double>(j));
      EXPECT_EQ(row[5], static_cast<double>(static_cast<int>(s.active[j])));
      if (c < n) {
        const std::vector<double>& next = surface[i][c + 1];
        area2 += (row[0] * next[1] - next[0] * row[1]) / (kRadToDeg * kRadToDeg);
      }
    }
    const double area = 0.5 * area2, z = 1e-3 * surface[i][0][2];
    if (i > 0) volume += 0.5 * (z - previous_z) * (area + previous_area);
    previous_area = area;
    previous_z = z;
  }
  EXPECT_NEAR(volume, w.volume_polygon, 1e-4 * w.volume_polygon);
  // ... and agrees with V2 of (3.21) to the 0.5 % of tests/loci/coupled_workspace_test.cpp.
  EXPECT_NEAR(volume, w.volume, 5e-3 * w.volume);

  // Indices 1..K: the bands of the highlighted sections, spread over the proper sections in
  // increasing z: two rows at z -+ h around the section's z, whose points, pulled back by the
  // 2 % push from their mean, are the section's boundary points.
  ASSERT_EQ(fig.highlighted.size(), 6u);
  ASSERT_GE(indices.size(), 1 + fig.highlighted.size());
  for (std::size_t k = 0; k < fig.highlighted.size(); ++k) {
    if (k > 0) {
      EXPECT_GT(fig.highlighted[k], fig.highlighted[k - 1]);
    }
    const loci::CoupledSection& s = w.sections[static_cast<std::size_t>(fig.highlighted[k])];
    const std::vector<Block>& band = indices[1 + k];
    ASSERT_EQ(band.size(), 2u);
    double mx = 0.0, my = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      mx += kRadToDeg * s.theta[j] * std::cos(s.phi[j]) / static_cast<double>(n);
      my += kRadToDeg * s.theta[j] * std::sin(s.phi[j]) / static_cast<double>(n);
    }
    EXPECT_NEAR(0.5 * (band[0][0][2] + band[1][0][2]), 1e3 * s.z, 1e-3);
    EXPECT_LT(band[0][0][2], 1e3 * s.z);
    for (const Block& row : band) {
      ASSERT_EQ(row.size(), n + 1);
      for (std::size_t c = 0; c <= n; ++c) {
        const std::size_t j = c % n;
        EXPECT_NEAR(mx + (row[c][0] - mx) / 1.02, kRadToDeg * s.theta[j] * std::cos(s.phi[j]),
                    1e-3);
        EXPECT_NEAR(my + (row[c][1] - my) / 1.02, kRadToDeg * s.theta[j] * std::sin(s.phi[j]),
                    1e-3);
      }
    }
  }

  // The next indices: the pieces per active constraint. Each piece's inner points are boundary
  // points of a highlighted section at its z whose reported constraint is the piece's; together
  // the pieces hold every boundary point of the highlighted sections exactly once.
  std::vector<int> kinds;
  for (int k = 0; k <= loci::kConstraintKinds; ++k) {
    if (fig.constraint_pieces[static_cast<std::size_t>(k)] > 0) kinds.push_back(k);
  }
  ASSERT_EQ(indices.size(), 1 + fig.highlighted.size() + kinds.size());
  const std::size_t first_piece_index = 1 + fig.highlighted.size();
  std::size_t inner_points = 0;
  for (std::size_t q = 0; q < kinds.size(); ++q) {
    const std::vector<Block>& pieces = indices[first_piece_index + q];
    EXPECT_EQ(static_cast<int>(pieces.size()),
              fig.constraint_pieces[static_cast<std::size_t>(kinds[q])]);
    for (const Block& piece : pieces) {
      ASSERT_GE(piece.size(), 3u);
      const double z = 1e-3 * piece.front()[2];
      const loci::CoupledSection* s = nullptr;
      for (int i : fig.highlighted) {
        if (std::abs(w.sections[static_cast<std::size_t>(i)].z - z) < 1e-6)
          s = &w.sections[static_cast<std::size_t>(i)];
      }
      ASSERT_NE(s, nullptr) << "piece at z = " << z;
      // A closed piece (one constraint all round) repeats its first point; an open one starts
      // and ends half-way to the neighbouring boundary points.
      const bool closed =
          piece.front()[0] == piece.back()[0] && piece.front()[1] == piece.back()[1];
      for (std::size_t p = closed ? 0 : 1; p + 1 < piece.size(); ++p) {
        // The boundary point of s nearest to this plotted point.
        std::size_t best = 0;
        double best_d = 1e300;
        for (std::size_t j = 0; j < n; ++j) {
          const double d = std::hypot(piece[p][0] - kRadToDeg * s->theta[j] * std::cos(s->phi[j]),
                                      piece[p][1] - kRadToDeg * s->theta[j] * std::sin(s->phi[j]));
          if (d < best_d) {
            best_d = d;
            best = j;
          }
        }
        EXPECT_LT(best_d, 1e-3);  // deg; %.6g output, points >= 1 deg apart
        EXPECT_EQ(static_cast<int>(s->active[best]), kinds[q]);
        ++inner_points;
      }
    }
  }
  EXPECT_EQ(inner_points, fig.highlighted.size() * n);
  // det J is never the active constraint at the second optimum (active_counts, as in
  // tests/loci/coupled_workspace_test.cpp, DetJSignNeverBindsInsideTheMechanicalLimits).
  EXPECT_EQ(fig.constraint_pieces[static_cast<std::size_t>(loci::ConstraintKind::det_j_sign)], 0);

  // The rendered files: panels (a) and (b) label X and Y with their unit; z [mm] on the z axis
  // and the colour bar; the title carries V2; one legend entry per drawn constraint; at least
  // one drawn path per surface quadrilateral (pm3d).
  const std::string svg = read_file(fig.svg);
  EXPECT_EQ(xml_nesting_error(svg), "");
  EXPECT_EQ(count_of(svg, "X = θ cos(φ) [deg]"), 2u);
  EXPECT_EQ(count_of(svg, "Y = θ sin(φ) [deg]"), 2u);
  EXPECT_EQ(count_of(svg, "z [mm]"), 2u);
  EXPECT_GE(count_of(svg, "V2 (3.21) = "), 1u);
  EXPECT_GE(count_of(svg, "m rad^2"), 1u);
  for (int k : kinds) {
    EXPECT_EQ(count_of(svg, constraint_legend(static_cast<loci::ConstraintKind>(k))), 1u) << k;
  }
  EXPECT_EQ(count_of(svg, "z = "), fig.highlighted.size());
  EXPECT_GE(count_of(svg, "<path"), (w.sections.size() - 1) * n);
  const test::PngInfo png = png_info(fig.png);
  ASSERT_TRUE(png.is_png);
  EXPECT_EQ(png.width, 1200u);
  EXPECT_EQ(png.height, 560u);
  EXPECT_GT(png.bytes, 30000u) << "looks blank";
  EXPECT_NE(read_file(fig.script).find("datafile = 'coupled.dat'"), std::string::npos);
}

// Oracle: the options as given. Radians on the axes; without panel (b) a single panel of
// 700 x 560 px and no constraint pieces.
TEST(CoupledWorkspaceFigure, RadiansAndSinglePanel) {
  const loci::CoupledWorkspace& w = fig38();
  CoupledFigureOptions o;
  o.angle_unit = geometry::AngleUnit::radian;
  o.constraint_panel = false;
  o.highlighted_sections = 3;
  const std::string dir = fresh_dir("coupled_rad");
  const CoupledWorkspaceFigure fig = plot_coupled_workspace(w, dir, "c", "t", o);
  EXPECT_EQ(fig.highlighted.size(), 3u);
  for (int c : fig.constraint_pieces) EXPECT_EQ(c, 0);
  const std::string svg = read_file(fig.svg);
  EXPECT_EQ(xml_nesting_error(svg), "");
  EXPECT_EQ(count_of(svg, "X = θ cos(φ) [rad]"), 1u);
  EXPECT_EQ(count_of(svg, "[deg]"), 0u);
  const auto indices = read_indices(fig.data);
  ASSERT_EQ(indices.size(), 1u + 3u);  // surface and three bands, no constraint pieces
  const loci::CoupledSection& s = w.sections[1];
  expect_printed(indices[0][1][0][0], s.theta[0] * std::cos(s.phi[0]), "X [rad]");
  const test::PngInfo png = png_info(fig.png);
  EXPECT_EQ(png.width, 700u);
  EXPECT_GT(png.bytes, 20000u);
}

TEST(CoupledWorkspaceFigure, BadInputNamesTheProblem) {
  const std::string dir = fresh_dir("coupled_bad");
  loci::CoupledWorkspace empty;
  try {
    plot_coupled_workspace(empty, dir, "c", "t");
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("empty"), std::string::npos) << e.what();
  }
  CoupledFigureOptions o;
  o.highlighted_sections = -1;
  EXPECT_THROW(plot_coupled_workspace(fig38(), dir, "c", "t", o), std::invalid_argument);
  loci::CoupledWorkspace ragged = fig38();
  ragged.sections[1].theta.pop_back();
  EXPECT_THROW(plot_coupled_workspace(ragged, dir, "c", "t"), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(dir + "/c.png"));
}

TEST(CoupledWorkspaceFigure, ConstraintLegendsCiteTheEquations) {
  EXPECT_EQ(constraint_legend(loci::ConstraintKind::leg_length), "(3.3) leg_length");
  EXPECT_EQ(constraint_legend(loci::ConstraintKind::det_j_sign), "(3.19) det_j_sign");
  EXPECT_EQ(constraint_legend(loci::ConstraintKind::none), "none (search limit)");
}

}  // namespace
}  // namespace pmloci::plotting
