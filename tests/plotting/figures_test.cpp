// Figures of the loci, the mechanism and grids: surface3d_figure, scene_sections_figure,
// top_view_figure, conic_map_figure, surface_figure.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "geometry/inverse_kinematics.hpp"
#include "geometry/mechanism_io.hpp"
#include "geometry/orientation.hpp"
#include "plotting/conic_map_figure.hpp"
#include "plotting/scene_sections_figure.hpp"
#include "plotting/surface3d_figure.hpp"
#include "plotting/surface_figure.hpp"
#include "plotting/top_view_figure.hpp"
#include "tests/geometry/test_mechanisms.hpp"
#include "tests/plotting/figure_checks.hpp"

namespace pmloci::plotting {
namespace {

constexpr double kDeg = M_PI / 180.0;
using test::count_of;
using test::png_info;
using test::read_file;
using test::xml_nesting_error;

/// A fresh directory under the test temp dir.
std::string fresh_dir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/pmloci_" + name;
  if (!::testing::Test::HasFailure()) std::filesystem::remove_all(dir);
  return dir;
}

void expect_png(const std::string& path, std::uint32_t width, std::uint32_t height) {
  const test::PngInfo info = png_info(path);
  ASSERT_TRUE(info.is_png) << path;
  EXPECT_EQ(info.width, width) << path;
  EXPECT_EQ(info.height, height) << path;
  EXPECT_GT(info.bytes, 10000u) << path << " looks blank";
}

/// The Fig. 4.3 setting: (b, r) = (207, 300) mm, (10, 30, 30) deg.
struct Fig43 {
  geometry::Mechanism m = geometry::load_mechanism(pmloci::test::mechanism_path("figure_b207_r300.json"));
  Eigen::Matrix3d Q = geometry::rotation_from_euler({10 * kDeg, 30 * kDeg, 30 * kDeg});
  std::vector<loci::LegShell> shells = loci::leg_shells(m, Q);
};

LocusScene scene_of(const Fig43& f, const std::vector<double>& heights) {
  LocusScene scene;
  scene.layers.push_back(workspace_section_layer(f.shells, heights));
  scene.layers.push_back(locus_section_layer(loci::type2_locus_case1(f.m).at_orientation(f.Q),
                                             f.shells, heights, "case 1 conic", "#d62728"));
  scene.layers.push_back(locus_section_layer(loci::type2_locus_case2(f.m).at_orientation(f.Q),
                                             f.shells, heights, "case 2 surface", "#1f77b4"));
  return scene;
}

// Oracle: the scene that was drawn. One path per (panel, layer) block with curves, the axis
// labels of every panel, the legend of every layer; well-formed SVG; PNG of the stated size.
TEST(SceneSectionsFigure, PanelsWithBothLoci) {
  const Fig43 f;
  const std::vector<double> heights = {0.2, 0.3, 0.4};
  const LocusScene scene = scene_of(f, heights);
  const std::string dir = fresh_dir("scene_sections");
  const SceneSectionsFigure fig = plot_scene_sections(scene, heights, dir, "sections", "test");
  ASSERT_EQ(fig.curves_per_layer.size(), 3u);
  EXPECT_GT(fig.curves_per_layer[0], 3);
  EXPECT_GT(fig.curves_per_layer[1], 0);
  EXPECT_GT(fig.curves_per_layer[2], 0);
  const std::string svg = read_file(fig.svg);
  EXPECT_EQ(xml_nesting_error(svg), "");
  EXPECT_EQ(count_of(svg, "x [mm]"), 3u);
  EXPECT_EQ(count_of(svg, "y [mm]"), 3u);
  EXPECT_GE(count_of(svg, "case 1 conic"), 1u);
  EXPECT_GE(count_of(svg, "case 2 surface"), 1u);
  int blocks = 0;
  for (int c : fig.curves_per_layer) blocks += c > 0;
  EXPECT_GE(count_of(svg, "<path"), static_cast<std::size_t>(blocks));
  expect_png(fig.png, 1260, 480 + 16 * 3);
  EXPECT_TRUE(std::filesystem::exists(fig.script));
  EXPECT_THROW(plot_scene_sections(scene, {}, dir, "x", "t"), std::invalid_argument);
  if (!::testing::Test::HasFailure()) std::filesystem::remove_all(dir);
}

// Oracle: the scene. Both panels labelled with units, every layer in the legend, the empty layer
// named as such, the triangles drawn.
TEST(Surface3dFigure, PerspectiveAndTopView) {
  const Fig43 f;
  LocusScene scene = scene_of(f, spread_heights(0.1, 0.5, 6));
  SceneLayer mesh;
  mesh.label = "a mesh";
  mesh.colour = "#2ca02c";
  mesh.triangles.push_back({Eigen::Vector3d(0, 0, 0.2), Eigen::Vector3d(0.1, 0, 0.2),
                            Eigen::Vector3d(0, 0.1, 0.3)});
  scene.layers.push_back(mesh);
  SceneLayer empty;
  empty.label = "empty layer";
  empty.colour = "black";
  scene.layers.push_back(empty);
  const std::string dir = fresh_dir("surface3d");
  const Surface3dFigure fig = plot_surface3d(scene, dir, "view3d", "test");
  EXPECT_EQ(fig.drawn_layers, 4);
  const std::string svg = read_file(fig.svg);
  EXPECT_EQ(xml_nesting_error(svg), "");
  EXPECT_GE(count_of(svg, "x [mm]"), 2u);  // the svg terminal writes 3-D axis labels twice
  EXPECT_GE(count_of(svg, "z [mm]"), 1u);
  EXPECT_NE(svg.find("(a) perspective view"), std::string::npos);
  EXPECT_NE(svg.find("(b) top view"), std::string::npos);
  EXPECT_NE(svg.find("empty layer (none in the workspace)"), std::string::npos);
  EXPECT_NE(svg.find("a mesh"), std::string::npos);
  EXPECT_GE(count_of(svg, "<path"), 8u);  // 4 drawn layers in each panel
  expect_png(fig.png, 1200, 560);
  EXPECT_THROW(plot_surface3d(LocusScene{}, dir, "x", "t"), std::invalid_argument);
  if (!::testing::Test::HasFailure()) std::filesystem::remove_all(dir);
}

// Oracle: condition 5a itself. At a point of the case-1 locus (sampled from det(basis)) the
// traces d_i are concurrent (distance <= 1 um) and (A.16) is ~0; at the centre of the workspace
// of the same orientation they are not (the conic does not pass there).
TEST(TopViewFigure, TracesConcurrentExactlyOnTheLocus) {
  const Fig43 f;
  const SceneLayer layer = locus_section_layer(loci::type2_locus_case1(f.m).at_orientation(f.Q),
                                               f.shells, {0.3}, "c1", "red");
  ASSERT_FALSE(layer.polylines.empty());
  const Polyline3& line = layer.polylines.front();
  const geometry::Pose on{line[line.size() / 2], f.Q};
  const std::string dir = fresh_dir("top_view");
  const TopViewFigure fig = plot_top_view(f.m, on, dir, "top", "test");
  EXPECT_TRUE(fig.p_delta_finite);
  EXPECT_TRUE(fig.concurrent);
  EXPECT_LT(fig.max_trace_distance, 1e-9);
  EXPECT_LT(std::abs(fig.condition_5a), 1e-9);
  const std::string svg = read_file(fig.svg);
  EXPECT_EQ(xml_nesting_error(svg), "");
  EXPECT_NE(svg.find("x [mm]"), std::string::npos);
  EXPECT_NE(svg.find("condition 5a holds"), std::string::npos);
  EXPECT_NE(svg.find("traces d"), std::string::npos);
  // Greek letters as Unicode text (a browser has no "Symbol" font: it shows "D" for Delta).
  EXPECT_NE(svg.find("Δ"), std::string::npos);
  EXPECT_EQ(svg.find("Symbol"), std::string::npos);
  expect_png(fig.png, 720, 800);

  const geometry::Pose off{Eigen::Vector3d(0.0, 0.0, 0.3), f.Q};
  ASSERT_TRUE(geometry::solve_ik(f.m, off).reachable);
  const double at_centre = loci::type2_locus_case1(f.m).det_basis(off);
  ASSERT_GT(std::abs(at_centre), 0.0);
  const TopViewFigure other = plot_top_view(f.m, off, dir, "top_off", "test");
  EXPECT_FALSE(other.concurrent);
  EXPECT_GT(other.max_trace_distance, 1e-4);
  EXPECT_GT(std::abs(other.condition_5a), 1e-6);
  EXPECT_NE(read_file(other.svg).find("does not hold"), std::string::npos);

  const geometry::Pose far{Eigen::Vector3d(0, 0, 5.0), f.Q};
  EXPECT_THROW(plot_top_view(f.m, far, dir, "x", "t"), std::invalid_argument);
  if (!::testing::Test::HasFailure()) std::filesystem::remove_all(dir);
}

// Oracle: loci::conic_5a (the generated conic kernel), an independent evaluation of the same
// conic: the kind from the case-1 det(basis) and delta normalised to E1 = 1 agree at every node
// away from the vanishing content factor; the parallel platform gives delta = 1 (circle, (4.20)).
TEST(ConicMap, AgreesWithTheConicKernel) {
  const Fig43 f;
  const loci::Type2Locus c1 = loci::type2_locus_case1(f.m);
  const ConicMap map = conic_type_map(c1, EulerAngle::theta, -60 * kDeg, 60 * kDeg, 25,
                                      EulerAngle::psi, -60 * kDeg, 60 * kDeg, 25, 10 * kDeg);
  EXPECT_EQ(map.fixed_angle, EulerAngle::phi);
  int compared = 0;
  for (std::size_t i = 0; i < map.u.size(); ++i) {
    for (std::size_t j = 0; j < map.v.size(); ++j) {
      const Eigen::Matrix3d Q = geometry::rotation_from_euler({10 * kDeg, map.u[i], map.v[j]});
      const loci::Conic5a k = loci::conic_5a(f.m, Q);
      const auto kind = static_cast<ConicKind>(map.kind(static_cast<int>(i), static_cast<int>(j)));
      const std::string expected = (k.type == "hyperbola" || k.type == "line pair") ? "hyperbolic"
                                   : (k.type == "parabola" || k.type == "parallel lines")
                                       ? "parabolic"
                                       : "elliptic";
      EXPECT_EQ(to_string(kind), expected) << "theta " << map.u[i] << " psi " << map.v[j];
      EXPECT_NEAR(map.delta(static_cast<int>(i), static_cast<int>(j)), k.delta_normalised,
                  1e-9 * std::max(1.0, std::abs(k.delta_normalised)));
      ++compared;
    }
  }
  EXPECT_EQ(compared, 625);
  EXPECT_GT(map.counts[0], 0);
  EXPECT_GT(map.counts[2], 0);  // both types occur on this range
  // theta = psi = 0 is the middle node: the circle of (4.20), delta = 1.
  EXPECT_NEAR(map.delta(12, 12), 1.0, 1e-12);

  const std::string dir = fresh_dir("conic_map");
  const ConicMapFigure fig = plot_conic_map(map, dir, "conic_map", "test");
  const std::string svg = read_file(fig.svg);
  EXPECT_EQ(xml_nesting_error(svg), "");
  EXPECT_NE(svg.find("elliptic"), std::string::npos);
  EXPECT_NE(svg.find("hyperbolic"), std::string::npos);
  EXPECT_EQ(count_of(svg, "[deg]"), 4u);  // two axes in two panels
  // Greek letters as Unicode text, not the "Symbol" font that browsers show as Latin letters.
  EXPECT_EQ(count_of(svg, "θ [deg]"), 2u);
  EXPECT_EQ(count_of(svg, "ψ [deg]"), 2u);
  EXPECT_GE(count_of(svg, "δ"), 2u);
  EXPECT_EQ(svg.find("Symbol"), std::string::npos);
  expect_png(fig.png, 1200, 540);
  if (!::testing::Test::HasFailure()) std::filesystem::remove_all(dir);
}

// Oracle: (4.20). At theta = psi = 0 and phi = 0 the conic vanishes (all of the plane is
// singular); the map marks that node and only that node as vanishing on a phi-theta grid.
TEST(ConicMap, VanishingAtTheIdentity) {
  const Fig43 f;
  const ConicMap map = conic_type_map(loci::type2_locus_case1(f.m), EulerAngle::phi, -20 * kDeg,
                                      20 * kDeg, 5, EulerAngle::theta, -20 * kDeg, 20 * kDeg, 5, 0);
  EXPECT_EQ(map.counts[static_cast<int>(ConicKind::vanishing)], 1);
  EXPECT_EQ(map.kind(2, 2), static_cast<int>(ConicKind::vanishing));
  EXPECT_TRUE(std::isnan(map.delta(2, 2)));
  EXPECT_THROW(conic_type_map(loci::type2_locus_case1(f.m), EulerAngle::phi, 0, 1, 5,
                              EulerAngle::phi, 0, 1, 5, 0),
               std::invalid_argument);
  EXPECT_THROW(conic_type_map(loci::type2_locus_case2(f.m), EulerAngle::phi, 0, 1, 5,
                              EulerAngle::psi, 0, 1, 5, 0),
               std::invalid_argument);
}

TEST(ConicMap, KindByDeltaSign) {
  EXPECT_EQ(conic_kind({1, 1, 0, 0, 0, -1}), ConicKind::elliptic);    // circle
  EXPECT_EQ(conic_kind({1, -1, 0, 0, 0, -1}), ConicKind::hyperbolic);  // x^2 - y^2 = 1
  EXPECT_EQ(conic_kind({1, 0, 0, 0, -1, 0}), ConicKind::parabolic);    // y = x^2
  EXPECT_EQ(conic_kind({0, 0, 0, 0, 0, 0}), ConicKind::vanishing);
  EXPECT_DOUBLE_EQ(conic_delta_normalised({2, 8, 0, 0, 0, -1}), 4.0);  // (2*8) / 2^2
  loci::XyzPolynomial cubic;
  cubic.exponents = {{3, 0, 0}};
  cubic.coefficients = {1.0};
  EXPECT_THROW(conic_coefficients(cubic), std::invalid_argument);
}

// Oracle: a closed-form surface z = 10 - (u - 1)^2 - (v - 2)^2 whose maximum is at (1, 2).
TEST(SurfaceFigure, ClosedFormSurfaceAndMaximum) {
  SurfaceGrid grid;
  for (int i = 0; i <= 20; ++i) grid.u.push_back(-1.0 + 0.2 * i);
  for (int j = 0; j <= 30; ++j) grid.v.push_back(0.1 * j + 0.5);
  grid.values.resize(21, 31);
  for (int i = 0; i <= 20; ++i) {
    for (int j = 0; j <= 30; ++j) {
      const double u = grid.u[static_cast<std::size_t>(i)], v = grid.v[static_cast<std::size_t>(j)];
      grid.values(i, j) = (u > 2.5) ? std::nan("") : 10 - (u - 1) * (u - 1) - (v - 2) * (v - 2);
    }
  }
  grid.u_label = "alpha_1";
  grid.u_unit = "deg";
  grid.v_label = "r";
  grid.v_unit = "mm";
  grid.value_label = "V";
  grid.value_unit = "mm^3";
  const std::string dir = fresh_dir("surface");
  const SurfaceFigure fig = plot_surface(grid, dir, "surface", "test");
  EXPECT_EQ(fig.max_i, 10);
  EXPECT_EQ(fig.max_j, 15);
  EXPECT_NEAR(fig.max_value, 10.0, 1e-12);
  EXPECT_EQ(fig.finite_nodes, 18 * 31);
  const std::string svg = read_file(fig.svg);
  EXPECT_EQ(xml_nesting_error(svg), "");
  EXPECT_EQ(count_of(svg, "alpha_1 [deg]"), 2u);
  EXPECT_EQ(count_of(svg, "r [mm]"), 2u);
  EXPECT_GE(count_of(svg, "V [mm^3]"), 2u);
  EXPECT_NE(svg.find("maximum"), std::string::npos);
  expect_png(fig.png, 1200, 540);
  if (!::testing::Test::HasFailure()) std::filesystem::remove_all(dir);
  SurfaceGrid bad = grid;
  bad.values.resize(3, 3);
  EXPECT_THROW(plot_surface(bad, dir, "x", "t"), std::invalid_argument);
  bad = grid;
  bad.u[3] = bad.u[2];
  EXPECT_THROW(plot_surface(bad, dir, "x", "t"), std::invalid_argument);
  bad = grid;
  bad.values.setConstant(std::nan(""));
  EXPECT_THROW(plot_surface(bad, dir, "x", "t"), std::invalid_argument);
  EXPECT_EQ(axis_label("V", ""), "V");
}

// Oracle: hand-made documents for the well-formedness check used above.
TEST(FigureChecks, XmlNesting) {
  EXPECT_EQ(xml_nesting_error("<?xml version='1.0'?><svg a='>'><g><path d='M0'/></g></svg>"), "");
  EXPECT_NE(xml_nesting_error("<svg><g></svg>"), "");
  EXPECT_NE(xml_nesting_error("<svg><g>"), "");
  EXPECT_NE(xml_nesting_error("<svg/><svg/>"), "");
}

}  // namespace
}  // namespace pmloci::plotting
