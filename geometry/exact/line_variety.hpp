#pragma once
/// \file line_variety.hpp
/// Exact rank and Grassmann classification of a set of 1 to 6 lines: the linear variety of
/// lines spanned by them (the lines whose Plücker vectors are combinations of theirs). Source:
/// thesis, section 4.2.4 (conditions 1, 2, 3a-3d, 4a-4d, 5a, 5b, after Merlet; the thesis's
/// names are French), with the classical line-geometry names:
///
// clang-format off
/// | rank | thesis | LineVariety           | classical name                                    |
/// |------|--------|-----------------------|---------------------------------------------------|
/// | 1    | 1      | single_line           | one line ("deux droites confondues")              |
/// | 2    | -      | skew_pair             | two skew lines (their span holds no other line)   |
/// | 2    | 2      | flat_pencil           | flat pencil: the lines through a point in a plane |
/// | 3    | 3a     | regulus               | regulus: one ruling of a hyperboloid              |
/// | 3    | 3b     | two_pencils           | two flat pencils with a common line, distinct     |
/// |      |        |                       | centres and planes                                |
/// | 3    | 3c     | bundle                | bundle / star of lines: all lines through a point |
/// | 3    | 3d     | planar_field          | planar field / ruled plane: all lines in a plane  |
/// | 4    | 4a     | elliptic_congruence   | elliptic congruence (no real transversal)         |
/// | 4    | 4b     | hyperbolic_congruence | hyperbolic congruence: the lines meeting two skew |
/// |      |        |                       | lines                                             |
/// | 4    | 4c     | parabolic_congruence  | parabolic congruence (one double transversal)     |
/// | 4    | 4d     | degenerate_congruence | degenerate congruence: the lines in a plane or    |
/// |      |        |                       | through a point of it                             |
/// | 5    | 5a     | general_complex       | general (non-singular) linear complex             |
/// | 5    | 5b     | singular_complex      | singular complex: all lines meeting one line      |
/// | 6    | -      | all_lines             | the whole line space (no linear dependency)       |
// clang-format on
///
/// Decisions (all exact, over the integers after scaling each line to coprime integers):
/// - rank: fraction-free Gaussian elimination (Bareiss), which also picks a basis of input lines;
/// - rank 2: Omega(L1, L2) = 0 (pencil) or not (skew);
/// - rank 3: the Klein form restricted to the span, Gram matrix G_ij = Omega(B_i, B_j) of a basis:
///   rank 3 -> regulus, rank 2 -> two pencils (the kernel of G is their common line), 0 -> a
///   totally isotropic plane of the Klein quadric: a bundle if the third basis line passes through
///   the common point of the first two, else a planar field (rank 1 cannot occur);
/// - rank 4: the pencil W of linear complexes reciprocal to the span (W = span^perp, dimension 2),
///   H = Omega restricted to W: det H < 0 -> two real transversals (hyperbolic; det H = -Delta,
///   Delta the discriminant of the quadratic whose roots are the transversals), det H > 0 -> no
///   real transversal (elliptic), rank H = 1 -> one double transversal (parabolic), H = 0 -> W is
///   a flat pencil of lines (degenerate: the lines through its centre or in its plane);
/// - rank 5: the single reciprocal complex C (W = span^perp, dimension 1): singular iff C lies on
///   the Klein quadric, i.e. C is a line, which every line of the span meets.
///
/// Witnesses are exact and normalised (coprime integer coordinates): see LineVarietyWitness.

#include <optional>
#include <string>
#include <vector>

#include "geometry/exact/exact_line.hpp"

namespace pmloci::geometry::exact {

/// The linear varieties of lines by rank; see the table of the file comment.
enum class LineVariety {
  single_line,
  skew_pair,
  flat_pencil,
  regulus,
  two_pencils,
  bundle,
  planar_field,
  elliptic_congruence,
  hyperbolic_congruence,
  parabolic_congruence,
  degenerate_congruence,
  general_complex,
  singular_complex,
  all_lines,
};

/// The thesis's condition code ("1", "2", "3a" ... "5b"); "" for skew_pair and all_lines, which
/// are not conditions (no dependency).
std::string thesis_code(LineVariety v);
/// Identifier: "single_line", "flat_pencil", ... (the enumerator's name).
std::string to_string(LineVariety v);
/// The classical name of the table of the file comment, e.g. "bundle (star) of lines".
std::string classical_name(LineVariety v);
/// Rank of the variety (1 to 6).
int variety_rank(LineVariety v);

/// A flat pencil of lines: the lines through `centre` in `plane`.
struct ExactPencil {
  ExactPoint centre;
  ExactPlane plane;
};

/// Two conjugate lines base +- sqrt(radicand) offset (radicand > 0 and not a rational square):
/// the transversals of a hyperbolic congruence when they are not rational.
struct ConjugateLinePair {
  ExactLine base;
  ExactLine offset;
  Rational radicand;
};

/// The geometric witnesses of a classification (fields not listed for a variety are empty).
struct LineVarietyWitness {
  /// single_line: the line.
  std::optional<ExactLine> line;
  /// flat_pencil: the pencil; two_pencils: the two pencils (3b).
  std::vector<ExactPencil> pencils;
  /// two_pencils: the line common to the two pencils.
  std::optional<ExactLine> common_line;
  /// bundle: the common point; degenerate_congruence: the point of the degenerate congruence.
  std::optional<ExactPoint> point;
  /// planar_field: the common plane; degenerate_congruence: its plane (it contains `point`).
  std::optional<ExactPlane> plane;
  /// hyperbolic_congruence: the two transversals (directrices) when they are rational;
  /// parabolic_congruence: the single transversal.
  std::vector<ExactLine> transversals;
  /// hyperbolic_congruence: the transversals when they are conjugate irrational lines.
  std::optional<ConjugateLinePair> conjugate_transversals;
  /// Rank 4 and 5: a basis of the linear complexes reciprocal to every line of the span (2 for a
  /// congruence, 1 for a complex).
  std::vector<ExactScrew> reciprocal_complexes;
  /// general_complex: the axis and pitch [m/rad] of the complex's screw; singular_complex: the
  /// line that every line meets (singular_line).
  std::optional<ExactLine> axis;
  std::optional<Rational> pitch;
  std::optional<ExactLine> singular_line;
};

/// Result of classify_lines().
struct LineClassification {
  int rank = 0;
  LineVariety variety = LineVariety::single_line;
  /// Indices of input lines forming a basis of the span (the pivot rows of the elimination).
  std::vector<int> basis;
  /// Every minimal dependent subset of the input (input indices, increasing; subsets in
  /// increasing bitmask order). Each has at most rank + 1 lines.
  std::vector<std::vector<int>> minimal_dependent_subsets;
  LineVarietyWitness witness;
};

/// Exact rank of the lines' Plücker vectors (Bareiss elimination over the integers).
/// @throws std::invalid_argument if a vector is zero.
int exact_rank(const std::vector<ExactLine>& lines);

/// Classifies the linear variety spanned by 1 to 6 lines (see the file comment) and finds its
/// witnesses and the minimal dependent subsets. Invariant under reordering the lines and
/// rescaling each by a non-zero rational. Source: thesis, section 4.2.4.
/// @param lines 1 to 6 Plücker lines (is_line()), lines at infinity allowed.
/// @throws std::invalid_argument for an empty or too large set or a vector that is not a line.
LineClassification classify_lines(const std::vector<ExactLine>& lines);

}  // namespace pmloci::geometry::exact
