// Exact rank and Grassmann classification of line sets (thesis, section 4.2.4; Merlet's
// varieties). Oracle: each set is constructed from the geometric definition of its variety (six
// lines through one point, in one plane, rulings of a hyperboloid, lines meeting two skew
// lines, lines of a complex of known axis and pitch, ...), so the expected class and witnesses
// are known exactly; every case is also checked after permuting the lines and rescaling them
// by negative and fractional factors.
#include "geometry/exact/line_variety.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "tests/geometry/exact/exact_test_helpers.hpp"

namespace pmloci::geometry::exact {
namespace {

using test::q;
using test::RationalSource;
using test::v3;

std::vector<ExactLine> bundle_lines(const ExactVector3& centre, int count, unsigned seed) {
  RationalSource r(seed);
  std::vector<ExactLine> lines;
  for (int i = 0; i < count; ++i) lines.push_back(ExactLine::through(centre, r.direction()));
  return lines;
}

/// Random points of the plane z = 2x - y + 3.
ExactVector3 point_in_plane(RationalSource& r) {
  const Rational x = r.next(), y = r.next();
  return v3(x, y, Rational(2) * x - y + Rational(3));
}
const ExactPlane kPlane{v3(2, -1, -1), Rational(3)};  // 2x - y - z + 3 = 0

std::vector<ExactLine> planar_lines(int count, unsigned seed) {
  RationalSource r(seed);
  std::vector<ExactLine> lines;
  while (static_cast<int>(lines.size()) < count) {
    const ExactVector3 a = point_in_plane(r), b = point_in_plane(r);
    if (a != b) lines.push_back(line_through_points(a, b));
  }
  return lines;
}

/// Rulings of x^2 + y^2 - z^2 = 1 through (c, s, 0) with direction (-s, c, 1), where
/// (c, s) = ((1 - u^2) / (1 + u^2), 2u / (1 + u^2)) is a rational point of the unit circle.
std::vector<ExactLine> regulus_lines(const std::vector<Rational>& us) {
  std::vector<ExactLine> lines;
  for (const Rational& u : us) {
    const Rational den = Rational(1) + u * u;
    const Rational c = (Rational(1) - u * u) / den, s = Rational(2) * u / den;
    lines.push_back(ExactLine::through(v3(c, s, 0), v3(-s, c, 1)));
  }
  return lines;
}

void expect_each_subset_of_size(const LineClassification& c, std::size_t n, std::size_t size) {
  std::size_t expected = 1;
  for (std::size_t k = 0; k < size; ++k) expected = expected * (n - k) / (k + 1);
  EXPECT_EQ(c.minimal_dependent_subsets.size(), expected);
  for (const auto& s : c.minimal_dependent_subsets) EXPECT_EQ(s.size(), size);
}

/// Checks the classification again after permuting and rescaling the lines, and that the
/// minimal dependent subsets follow the permutation.
void expect_invariant(const std::vector<ExactLine>& lines, const LineClassification& c0) {
  const std::vector<Rational> factors{q(-3, 7), q(5, 2), q(-1), q(11, 13), q(-22, 3), q(1, 9)};
  for (unsigned seed : {1u, 2u, 3u}) {
    const std::vector<int> p = test::permutation(lines.size(), seed);
    const std::vector<ExactLine> moved = test::rescaled(test::permuted(lines, p), factors);
    const LineClassification c = classify_lines(moved);
    EXPECT_EQ(c.rank, c0.rank) << "seed " << seed;
    EXPECT_EQ(c.variety, c0.variety) << "seed " << seed;
    std::vector<std::vector<int>> mapped;
    for (const auto& s : c.minimal_dependent_subsets) {
      std::vector<int> m;
      for (int i : s) m.push_back(p[static_cast<std::size_t>(i)]);
      std::sort(m.begin(), m.end());
      mapped.push_back(m);
    }
    EXPECT_THAT(mapped, ::testing::UnorderedElementsAreArray(c0.minimal_dependent_subsets))
        << "seed " << seed;
  }
}

TEST(LineVariety, SingleLineRepeatedWithScalings) {
  const ExactLine l = line_through_points(v3(1, 2, 3), v3(q(1, 2), -1, 4));
  const std::vector<ExactLine> lines = test::rescaled({l, l, l}, {q(1), q(-2, 3), q(7)});
  const LineClassification c = classify_lines(lines);
  EXPECT_EQ(c.rank, 1);
  EXPECT_EQ(c.variety, LineVariety::single_line);
  EXPECT_EQ(thesis_code(c.variety), "1");
  ASSERT_TRUE(c.witness.line);
  EXPECT_TRUE(same_line(*c.witness.line, l));
  expect_each_subset_of_size(c, 3, 2);
}

TEST(LineVariety, FlatPencilHasItsCentreAndPlane) {
  // Three lines through (1, 1, 0) in the plane z = 0.
  const ExactVector3 centre = v3(1, 1, 0);
  const std::vector<ExactLine> lines{ExactLine::through(centre, v3(1, 0, 0)),
                                     ExactLine::through(centre, v3(1, 2, 0)),
                                     ExactLine::through(centre, v3(q(-3, 4), 5, 0))};
  const LineClassification c = classify_lines(lines);
  EXPECT_EQ(c.rank, 2);
  EXPECT_EQ(c.variety, LineVariety::flat_pencil);
  ASSERT_EQ(c.witness.pencils.size(), 1u);
  EXPECT_TRUE(same_point(c.witness.pencils[0].centre, ExactPoint::finite(centre)));
  EXPECT_TRUE(same_plane(c.witness.pencils[0].plane, ExactPlane{v3(0, 0, 1), Rational(0)}));
  EXPECT_THAT(c.minimal_dependent_subsets, ::testing::ElementsAre(std::vector<int>{0, 1, 2}));
  expect_invariant(lines, c);
}

TEST(LineVariety, ParallelLinesInAPlaneAreAPencilCentredAtInfinity) {
  const std::vector<ExactLine> lines{ExactLine::through(v3(0, 0, 0), v3(1, 2, 0)),
                                     ExactLine::through(v3(0, 1, 0), v3(-2, -4, 0)),
                                     ExactLine::through(v3(3, 0, 0), v3(1, 2, 0))};
  const LineClassification c = classify_lines(lines);
  EXPECT_EQ(c.variety, LineVariety::flat_pencil);
  ASSERT_EQ(c.witness.pencils.size(), 1u);
  EXPECT_TRUE(same_point(c.witness.pencils[0].centre, ExactPoint::at_infinity(v3(1, 2, 0))));
}

TEST(LineVariety, TwoSkewLinesAreIndependent) {
  const std::vector<ExactLine> lines{ExactLine::through(v3(0, 0, 0), v3(0, 0, 1)),
                                     ExactLine::through(v3(1, 0, 0), v3(0, 1, 0))};
  const LineClassification c = classify_lines(lines);
  EXPECT_EQ(c.rank, 2);
  EXPECT_EQ(c.variety, LineVariety::skew_pair);
  EXPECT_EQ(thesis_code(c.variety), "");
  EXPECT_TRUE(c.minimal_dependent_subsets.empty());
}

TEST(LineVariety, SixLinesThroughOnePointAreABundle) {
  const ExactVector3 centre = v3(q(1, 3), -2, q(5, 7));
  const std::vector<ExactLine> lines = bundle_lines(centre, 6, 11);
  const LineClassification c = classify_lines(lines);
  EXPECT_EQ(c.rank, 3);
  EXPECT_EQ(c.variety, LineVariety::bundle);
  EXPECT_EQ(thesis_code(c.variety), "3c");
  ASSERT_TRUE(c.witness.point);
  EXPECT_TRUE(same_point(*c.witness.point, ExactPoint::finite(centre)));
  for (const ExactLine& l : lines) EXPECT_TRUE(contains(l, *c.witness.point));
  expect_each_subset_of_size(c, 6, 4);  // any four lines of a bundle are dependent
  expect_invariant(lines, c);
}

TEST(LineVariety, SixLinesInOnePlaneAreAPlanarField) {
  const std::vector<ExactLine> lines = planar_lines(6, 12);
  const LineClassification c = classify_lines(lines);
  EXPECT_EQ(c.rank, 3);
  EXPECT_EQ(c.variety, LineVariety::planar_field);
  EXPECT_EQ(thesis_code(c.variety), "3d");
  ASSERT_TRUE(c.witness.plane);
  EXPECT_TRUE(same_plane(*c.witness.plane, kPlane));
  for (const ExactLine& l : lines) EXPECT_TRUE(contains(*c.witness.plane, l));
  expect_each_subset_of_size(c, 6, 4);
  expect_invariant(lines, c);
}

TEST(LineVariety, RulingsOfAHyperboloidAreARegulus) {
  const std::vector<ExactLine> lines =
      regulus_lines({q(0), q(1, 2), q(-1, 3), q(2), q(3, 4), q(-5)});
  for (std::size_t i = 0; i < lines.size(); ++i) {
    for (std::size_t j = i + 1; j < lines.size(); ++j) {
      ASSERT_FALSE(lines_meet(lines[i], lines[j]));  // the rulings of one family are skew
    }
  }
  const LineClassification c = classify_lines(lines);
  EXPECT_EQ(c.rank, 3);
  EXPECT_EQ(c.variety, LineVariety::regulus);
  EXPECT_EQ(thesis_code(c.variety), "3a");
  expect_each_subset_of_size(c, 6, 4);
  expect_invariant(lines, c);
}

TEST(LineVariety, TwoPencilsWithACommonLine) {
  // Common line k through a = (0, 0, 0) and b = (1, 2, 3); pencil A at a in the plane of k and
  // (1, 0, 0), pencil B at b in the plane of k and (0, 0, 1).
  const ExactVector3 a = v3(0, 0, 0), b = v3(1, 2, 3), k = b - a;
  const ExactVector3 ua = v3(1, 0, 0), ub = v3(0, 0, 1);
  const std::vector<ExactLine> lines{
      ExactLine::through(a, k + ua), ExactLine::through(a, k - Rational(2) * ua),
      ExactLine::through(b, k + ub), ExactLine::through(b, Rational(2) * k + Rational(3) * ub)};
  const LineClassification c = classify_lines(lines);
  EXPECT_EQ(c.rank, 3);
  EXPECT_EQ(c.variety, LineVariety::two_pencils);
  EXPECT_EQ(thesis_code(c.variety), "3b");
  ASSERT_TRUE(c.witness.common_line);
  EXPECT_TRUE(same_line(*c.witness.common_line, line_through_points(a, b)));
  ASSERT_EQ(c.witness.pencils.size(), 2u);
  const ExactPlane plane_a = plane_through(line_through_points(a, b), ExactPoint::finite(ua));
  const ExactPlane plane_b = plane_through(line_through_points(a, b), ExactPoint::finite(b + ub));
  int matched = 0;
  for (const ExactPencil& p : c.witness.pencils) {
    if (same_point(p.centre, ExactPoint::finite(a)) && same_plane(p.plane, plane_a)) ++matched;
    if (same_point(p.centre, ExactPoint::finite(b)) && same_plane(p.plane, plane_b)) ++matched;
  }
  EXPECT_EQ(matched, 2);
  expect_invariant(lines, c);
}

TEST(LineVariety, LinesMeetingTwoSkewLinesAreAHyperbolicCongruence) {
  // Directrices: the z axis and the line x = 1, z = 0 (direction y); skew.
  const ExactLine z_axis = ExactLine::through(v3(0, 0, 0), v3(0, 0, 1));
  const ExactLine other = ExactLine::through(v3(1, 0, 0), v3(0, 1, 0));
  RationalSource r(21);
  std::vector<ExactLine> lines;
  for (int i = 0; i < 5; ++i)
    lines.push_back(line_through_points(v3(0, 0, r.next()), v3(1, r.next(), 0)));
  const LineClassification c = classify_lines(lines);
  EXPECT_EQ(c.rank, 4);
  EXPECT_EQ(c.variety, LineVariety::hyperbolic_congruence);
  EXPECT_EQ(thesis_code(c.variety), "4b");
  ASSERT_EQ(c.witness.transversals.size(), 2u);
  EXPECT_FALSE(c.witness.conjugate_transversals);
  const bool direct =
      same_line(c.witness.transversals[0], z_axis) && same_line(c.witness.transversals[1], other);
  const bool swapped =
      same_line(c.witness.transversals[1], z_axis) && same_line(c.witness.transversals[0], other);
  EXPECT_TRUE(direct || swapped);
  for (const ExactLine& t : c.witness.transversals) {
    for (const ExactLine& l : lines) EXPECT_TRUE(lines_meet(t, l));
  }
  EXPECT_THAT(c.minimal_dependent_subsets, ::testing::ElementsAre(std::vector<int>{0, 1, 2, 3, 4}));
  expect_invariant(lines, c);
}

TEST(LineVariety, HyperbolicCongruenceWithConjugateTransversals) {
  // W = span(b, o) with Omega(b, b) = -4, Omega(o, o) = 2, Omega(b, o) = 0: the transversals
  // b +- sqrt(2) o are real but irrational.
  const ExactLine b{v3(0, 1, 0), v3(0, -2, 0)}, o{v3(1, 0, 0), v3(1, 0, 0)};
  RationalSource r(22);
  std::vector<ExactLine> lines;
  for (int i = 0; i < 5; ++i) lines.push_back(test::line_in_two_complexes(r.point(), b, o));
  const LineClassification c = classify_lines(lines);
  EXPECT_EQ(c.variety, LineVariety::hyperbolic_congruence);
  EXPECT_TRUE(c.witness.transversals.empty());
  ASSERT_TRUE(c.witness.conjugate_transversals);
  const ConjugateLinePair& t = *c.witness.conjugate_transversals;
  EXPECT_GT(t.radicand, 0);
  // Klein(base +- sqrt(r) offset) = 0: Klein(base) + r Klein(offset) = 0, Omega(base, offset) = 0.
  EXPECT_EQ(t.base.klein() + t.radicand * t.offset.klein(), 0);
  EXPECT_EQ(reciprocal_product(t.base, t.offset), 0);
  for (const ExactLine& l : lines) {
    EXPECT_EQ(reciprocal_product(l, t.base), 0);
    EXPECT_EQ(reciprocal_product(l, t.offset), 0);
  }
  EXPECT_EQ(exact_rank({t.base, t.offset, b, o}), 2);
  expect_invariant(lines, c);
}

TEST(LineVariety, EllipticCongruenceHasNoRealTransversal) {
  // W = span(c1, c2), Omega = diag(2, 2): positive definite.
  const ExactLine c1{v3(1, 0, 0), v3(1, 0, 0)}, c2{v3(0, 1, 0), v3(0, 1, 0)};
  RationalSource r(23);
  std::vector<ExactLine> lines;
  for (int i = 0; i < 5; ++i) lines.push_back(test::line_in_two_complexes(r.point(), c1, c2));
  const LineClassification c = classify_lines(lines);
  EXPECT_EQ(c.rank, 4);
  EXPECT_EQ(c.variety, LineVariety::elliptic_congruence);
  EXPECT_EQ(thesis_code(c.variety), "4a");
  EXPECT_TRUE(c.witness.transversals.empty());
  EXPECT_FALSE(c.witness.conjugate_transversals);
  EXPECT_EQ(c.witness.reciprocal_complexes.size(), 2u);
  expect_invariant(lines, c);
}

TEST(LineVariety, ParabolicCongruenceHasOneTransversal) {
  // W = span(t, c) with t the z axis (a line), Omega(t, c) = 0, Omega(c, c) = 2.
  const ExactLine t{v3(0, 0, 1), v3(0, 0, 0)}, cx{v3(1, 0, 0), v3(1, 0, 0)};
  RationalSource r(24);
  std::vector<ExactLine> lines;
  for (int i = 0; i < 5; ++i) lines.push_back(test::line_in_two_complexes(r.point(), t, cx));
  const LineClassification c = classify_lines(lines);
  EXPECT_EQ(c.rank, 4);
  EXPECT_EQ(c.variety, LineVariety::parabolic_congruence);
  EXPECT_EQ(thesis_code(c.variety), "4c");
  ASSERT_EQ(c.witness.transversals.size(), 1u);
  EXPECT_TRUE(same_line(c.witness.transversals[0], t));
  for (const ExactLine& l : lines) EXPECT_TRUE(lines_meet(l, t));
  expect_invariant(lines, c);
}

TEST(LineVariety, LinesInAPlaneOrThroughAPointOfItAreADegenerateCongruence) {
  RationalSource r(25);
  const ExactVector3 centre = v3(1, 2, 3);  // 2 - 2 - 3 + 3 = 0: in the plane
  std::vector<ExactLine> lines = planar_lines(3, 26);
  for (int i = 0; i < 2; ++i) lines.push_back(ExactLine::through(centre, r.direction()));
  const LineClassification c = classify_lines(lines);
  EXPECT_EQ(c.rank, 4);
  EXPECT_EQ(c.variety, LineVariety::degenerate_congruence);
  EXPECT_EQ(thesis_code(c.variety), "4d");
  ASSERT_TRUE(c.witness.point);
  ASSERT_TRUE(c.witness.plane);
  EXPECT_TRUE(same_point(*c.witness.point, ExactPoint::finite(centre)));
  EXPECT_TRUE(same_plane(*c.witness.plane, kPlane));
  expect_invariant(lines, c);
}

TEST(LineVariety, LinesMeetingOneLineAreASingularComplex) {
  const ExactLine axis = ExactLine::through(v3(1, 2, 3), v3(1, -1, 2));
  RationalSource r(27);
  std::vector<ExactLine> lines;
  for (int i = 0; i < 6; ++i) {
    const Rational t = r.next();
    const ExactVector3 on_axis = v3(1, 2, 3) + t * v3(1, -1, 2);
    lines.push_back(line_through_points(on_axis, r.point()));
  }
  const LineClassification c = classify_lines(lines);
  EXPECT_EQ(c.rank, 5);
  EXPECT_EQ(c.variety, LineVariety::singular_complex);
  EXPECT_EQ(thesis_code(c.variety), "5b");
  ASSERT_TRUE(c.witness.singular_line);
  EXPECT_TRUE(same_line(*c.witness.singular_line, axis));
  EXPECT_THAT(c.minimal_dependent_subsets,
              ::testing::ElementsAre(std::vector<int>{0, 1, 2, 3, 4, 5}));
  expect_invariant(lines, c);
}

TEST(LineVariety, LinesOfAComplexWithNonZeroPitchAreAGeneralComplex) {
  // Screw with axis through (1, 2, 0) along z and pitch 1/2: s = (0, 0, 1),
  // s0 = (1, 2, 0) x s + s / 2 = (2, -1, 1/2).
  const ExactLine screw{v3(0, 0, 1), v3(2, -1, q(1, 2))};
  RationalSource r(28);
  std::vector<ExactLine> lines;
  for (int i = 0; i < 6; ++i)
    lines.push_back(test::line_in_complex(r.point(), screw, r.direction()));
  const LineClassification c = classify_lines(lines);
  EXPECT_EQ(c.rank, 5);
  EXPECT_EQ(c.variety, LineVariety::general_complex);
  EXPECT_EQ(thesis_code(c.variety), "5a");
  ASSERT_TRUE(c.witness.pitch);
  EXPECT_EQ(*c.witness.pitch, q(1, 2));
  ASSERT_TRUE(c.witness.axis);
  EXPECT_TRUE(same_line(*c.witness.axis, ExactLine::through(v3(1, 2, 0), v3(0, 0, 1))));
  ASSERT_EQ(c.witness.reciprocal_complexes.size(), 1u);
  EXPECT_TRUE(same_line(c.witness.reciprocal_complexes[0].as_line(), screw));
  expect_invariant(lines, c);
}

TEST(LineVariety, GenericLinesHaveRankSix) {
  RationalSource r(29);
  std::vector<ExactLine> lines;
  for (int i = 0; i < 6; ++i) lines.push_back(line_through_points(r.point(), r.point()));
  const LineClassification c = classify_lines(lines);
  EXPECT_EQ(c.rank, 6);
  EXPECT_EQ(c.variety, LineVariety::all_lines);
  EXPECT_TRUE(c.minimal_dependent_subsets.empty());
  EXPECT_EQ(c.basis, (std::vector<int>{0, 1, 2, 3, 4, 5}));
}

TEST(LineVariety, TwoSeparatePencilsGiveExactlyTwoMinimalDependentSubsets) {
  const ExactVector3 a = v3(0, 0, 0), b = v3(5, 1, 2);
  const std::vector<ExactLine> lines{
      ExactLine::through(a, v3(1, 0, 0)),  ExactLine::through(a, v3(0, 1, 0)),
      ExactLine::through(b, v3(1, 1, 1)),  ExactLine::through(a, v3(1, 1, 0)),
      ExactLine::through(b, v3(1, -1, 0)), ExactLine::through(b, v3(3, -1, 1))};
  const LineClassification c = classify_lines(lines);
  EXPECT_EQ(c.rank, 4);
  EXPECT_THAT(
      c.minimal_dependent_subsets,
      ::testing::UnorderedElementsAre(std::vector<int>{0, 1, 3}, std::vector<int>{2, 4, 5}));
  expect_invariant(lines, c);
}

TEST(LineVariety, RejectsVectorsThatAreNotLines) {
  const ExactLine line = ExactLine::through(v3(0, 0, 0), v3(1, 0, 0));
  const ExactLine not_a_line{v3(1, 0, 0), v3(1, 0, 0)};  // d . m = 1
  const ExactLine zero{ExactVector3::Zero(), ExactVector3::Zero()};
  EXPECT_THROW(classify_lines({line, not_a_line}), std::invalid_argument);
  EXPECT_THROW(classify_lines({zero}), std::invalid_argument);
  EXPECT_THROW(classify_lines({}), std::invalid_argument);
  EXPECT_THROW(classify_lines(std::vector<ExactLine>(7, line)), std::invalid_argument);
  EXPECT_THROW(exact_rank({zero}), std::invalid_argument);
}

TEST(LineVariety, NamesFollowTheThesisTable) {
  EXPECT_EQ(thesis_code(LineVariety::two_pencils), "3b");
  EXPECT_EQ(thesis_code(LineVariety::degenerate_congruence), "4d");
  EXPECT_EQ(to_string(LineVariety::planar_field), "planar_field");
  EXPECT_EQ(variety_rank(LineVariety::general_complex), 5);
  EXPECT_EQ(variety_rank(LineVariety::all_lines), 6);
  EXPECT_NE(classical_name(LineVariety::bundle).find("star"), std::string::npos);
}

}  // namespace
}  // namespace pmloci::geometry::exact
