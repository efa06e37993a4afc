// Figures of workspace sections with the Type II locus (plotting/section_figure.hpp).
#include "plotting/section_figure.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "geometry/mechanism_io.hpp"
#include "plotting/dexterity_figure.hpp"
#include "geometry/orientation.hpp"
#include "tests/geometry/test_mechanisms.hpp"

namespace pmloci::plotting {
namespace {

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

std::uint32_t big_endian(const std::string& s, std::size_t at) {
  return (static_cast<std::uint32_t>(static_cast<unsigned char>(s[at])) << 24) |
         (static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 1])) << 16) |
         (static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 2])) << 8) |
         static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 3]));
}

// Oracle: the figure's own inputs. The SVG has one path per curve plus the axes, the axis labels
// with units, and the PNG has the requested size and is not blank (a blank image compresses to a
// few hundred bytes).
TEST(SectionFigure, Fig46StyleFigureIsComplete) {
  const geometry::Mechanism m = geometry::load_mechanism(test::mechanism_path("figure_b207_r300.json"));
  const double deg = M_PI / 180;
  const std::string dir = ::testing::TempDir() + "/pmloci_figure_test";
  std::filesystem::remove_all(dir);
  const SectionFigure f =
      plot_workspace_sections(m, geometry::rotation_from_euler({10 * deg, 30 * deg, 30 * deg}),
                              {0.2, 0.3, 0.4}, dir, "sections", "test");
  EXPECT_GT(f.boundary_curves, 3);
  EXPECT_GT(f.locus_curves, 0);
  const std::string svg = read(f.svg);
  ASSERT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_GE(count(svg, "<path"), static_cast<std::size_t>(f.boundary_curves + f.locus_curves));
  EXPECT_EQ(count(svg, "x [mm]"), 3u);
  EXPECT_NE(svg.find("Type II (5a conic)"), std::string::npos);
  const std::string png = read(f.png);
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_EQ(big_endian(png, 16), 1260u);  // IHDR width: 3 panels of 420 px
  EXPECT_EQ(big_endian(png, 20), 460u);
  EXPECT_GT(png.size(), 10000u);
  EXPECT_TRUE(std::filesystem::exists(f.script));
  EXPECT_TRUE(std::filesystem::exists(f.data));
  std::filesystem::remove_all(dir);
}

// Oracle: the map itself. The dexterity figure has the requested size, a colour bar label and
// is not blank.
TEST(DexterityFigure, ImageWithColourBar) {
  const geometry::Mechanism m = geometry::load_mechanism(test::mechanism_path("optimum_1_constant_orientation_table_3_2.json"));
  const loci::DexterityMap map = loci::dexterity_map(
      m, geometry::rotation_from_euler({15 * M_PI / 180, 0, 0}), 0.2, {0, 0}, 0.3, 31);
  const std::string dir = ::testing::TempDir() + "/pmloci_dexterity_figure_test";
  std::filesystem::remove_all(dir);
  const DexterityFigure f = plot_dexterity_map(map, dir, "dexterity", "test");
  const std::string svg = read(f.svg);
  EXPECT_NE(svg.find("dexterity (inverse condition number)"), std::string::npos);
  EXPECT_NE(svg.find("x [mm]"), std::string::npos);
  const std::string png = read(f.png);
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(big_endian(png, 16), 640u);
  EXPECT_EQ(big_endian(png, 20), 560u);
  EXPECT_GT(png.size(), 10000u);
  std::filesystem::remove_all(dir);
}

TEST(SectionFigure, RejectsNoHeights) {
  const geometry::Mechanism m = geometry::load_mechanism(test::mechanism_path("figure_b207_r300.json"));
  EXPECT_THROW(plot_workspace_sections(m, Eigen::Matrix3d::Identity(), {}, ::testing::TempDir(),
                                       "x", "t"),
               std::invalid_argument);
}

}  // namespace
}  // namespace pmloci::plotting
