#include "geometry/exact/line_variety.hpp"

#include <array>
#include <utility>
#include <vector>

#include "geometry/check.hpp"
#include "geometry/exact/detail/dependent_subsets.hpp"
#include "geometry/exact/detail/integer_linear_algebra.hpp"
#include "geometry/exact/detail/line_algebra.hpp"
#include "geometry/exact/detail/rational_conversions.hpp"

namespace pmloci::geometry::exact {

namespace d = detail;

namespace {

using Z = CGAL::Gmpz;
using ZLine = d::Line6<Z>;

ExactLine to_exact(const ZLine& l) { return normalized(d::to_exact_line(d::to_rational(l))); }
ExactPoint to_exact(const d::Point4<Z>& p) {
  return normalized(d::to_exact_point(d::to_rational(p)));
}
ExactPlane to_exact(const d::Plane4<Z>& p) {
  return normalized(d::to_exact_plane(d::to_rational(p)));
}
ExactScrew to_screw(const ZLine& c) {
  const ExactLine l = to_exact(c);
  return ExactScrew{l.direction, l.moment};
}

ZLine combination(const Z& a, const ZLine& x, const Z& b, const ZLine& y) {
  ZLine r;
  for (std::size_t i = 0; i < 6; ++i) r[i] = a * x[i] + b * y[i];
  d::make_primitive(r);
  return r;
}

void classify_rank2(const std::vector<ZLine>& b, LineClassification& c) {
  if (d::is_zero(d::omega(b[0], b[1]))) {
    c.variety = LineVariety::flat_pencil;
    c.witness.pencils.push_back(
        ExactPencil{to_exact(d::meet_lines(b[0], b[1])), to_exact(d::join_lines(b[0], b[1]))});
  } else {
    c.variety = LineVariety::skew_pair;
  }
}

void classify_rank3(const std::vector<ZLine>& b, const std::vector<ZLine>& all,
                    LineClassification& c) {
  const Z g01 = d::omega(b[0], b[1]), g02 = d::omega(b[0], b[2]), g12 = d::omega(b[1], b[2]);
  const int zeros = int(d::is_zero(g01)) + int(d::is_zero(g02)) + int(d::is_zero(g12));
  if (zeros == 0) {
    c.variety = LineVariety::regulus;  // det G = 2 g01 g02 g12 != 0
    return;
  }
  if (zeros == 3) {  // G = 0: a plane of the Klein quadric
    const d::Point4<Z> x = d::meet_lines(b[0], b[1]);
    if (d::on_line(b[2], x)) {
      c.variety = LineVariety::bundle;
      c.witness.point = to_exact(x);
    } else {
      c.variety = LineVariety::planar_field;
      c.witness.plane = to_exact(d::join_lines(b[0], b[1]));
    }
    return;
  }
  // rank G = 2: its kernel (cross product of two independent rows) is the common line.
  c.variety = LineVariety::two_pencils;
  const std::array<d::Vec3<Z>, 3> g{d::Vec3<Z>{Z(0), g01, g02}, d::Vec3<Z>{g01, Z(0), g12},
                                    d::Vec3<Z>{g02, g12, Z(0)}};
  d::Vec3<Z> k{Z(0), Z(0), Z(0)};
  for (std::size_t i = 0; i < 3 && d::all_zero(k); ++i) {
    for (std::size_t j = i + 1; j < 3 && d::all_zero(k); ++j) k = d::cross(g[i], g[j]);
  }
  ZLine common;
  for (std::size_t i = 0; i < 6; ++i) common[i] = k[0] * b[0][i] + k[1] * b[1][i] + k[2] * b[2][i];
  d::make_primitive(common);
  c.witness.common_line = to_exact(common);
  // The two pencils: spanned by the common line and an input line of each.
  std::vector<ZLine> pencil_rows{common};
  for (const ZLine& l : all) {
    if (pencil_rows.size() == 3) break;
    std::vector<ZLine> trial = pencil_rows;
    trial.push_back(l);
    if (d::matrix_rank(trial) == static_cast<int>(trial.size())) pencil_rows.push_back(l);
  }
  for (std::size_t i = 1; i < pencil_rows.size(); ++i) {
    c.witness.pencils.push_back(ExactPencil{to_exact(d::meet_lines(common, pencil_rows[i])),
                                            to_exact(d::join_lines(common, pencil_rows[i]))});
  }
}

void classify_rank4(const std::vector<ZLine>& w, LineClassification& c) {
  const Z h11 = d::omega(w[0], w[0]), h12 = d::omega(w[0], w[1]), h22 = d::omega(w[1], w[1]);
  const Z det = h11 * h22 - h12 * h12;
  if (det > 0) {
    c.variety = LineVariety::elliptic_congruence;
  } else if (det < 0) {
    c.variety = LineVariety::hyperbolic_congruence;
    // Transversals s w0 + t w1 with h11 s^2 + 2 h12 s t + h22 t^2 = 0.
    if (d::is_zero(h11)) {
      c.witness.transversals = {to_exact(w[0]),
                                to_exact(combination(h22, w[0], Z(-2) * h12, w[1]))};
    } else if (d::is_zero(h22)) {
      c.witness.transversals = {to_exact(w[1]),
                                to_exact(combination(Z(2) * h12, w[0], -h11, w[1]))};
    } else {
      const Z delta = -det;  // h12^2 - h11 h22 > 0: the transversals are base +- sqrt(delta) w0
      Z root;
      if (d::is_square(delta, &root)) {
        // base = -h12 w0 + h11 w1.
        c.witness.transversals = {to_exact(combination(-h12 + root, w[0], h11, w[1])),
                                  to_exact(combination(-h12 - root, w[0], h11, w[1]))};
      } else {
        ZLine unnormalised_base;
        for (std::size_t i = 0; i < 6; ++i) unnormalised_base[i] = -h12 * w[0][i] + h11 * w[1][i];
        c.witness.conjugate_transversals =
            ConjugateLinePair{d::to_exact_line(d::to_rational(unnormalised_base)),
                              d::to_exact_line(d::to_rational(w[0])), Rational(delta)};
      }
    }
  } else if (d::is_zero(h11) && d::is_zero(h12) && d::is_zero(h22)) {
    c.variety = LineVariety::degenerate_congruence;  // W is a flat pencil of lines
    c.witness.point = to_exact(d::meet_lines(w[0], w[1]));
    c.witness.plane = to_exact(d::join_lines(w[0], w[1]));
  } else {
    c.variety = LineVariety::parabolic_congruence;  // the kernel of H is the double transversal
    const bool first = !d::is_zero(h11) || !d::is_zero(h12);
    c.witness.transversals = {
        to_exact(first ? combination(-h12, w[0], h11, w[1]) : combination(Z(1), w[0], Z(0), w[1]))};
  }
  for (const ZLine& x : w) c.witness.reciprocal_complexes.push_back(to_screw(x));
}

void classify_rank5(const ZLine& w, LineClassification& c) {
  c.witness.reciprocal_complexes.push_back(to_screw(w));
  if (d::is_zero(d::omega(w, w))) {
    c.variety = LineVariety::singular_complex;
    c.witness.singular_line = to_exact(w);
    return;
  }
  c.variety = LineVariety::general_complex;
  const d::Vec3<Z> s = d::direction(w), s0 = d::moment(w);
  const Rational pitch(d::dot(s, s0), d::dot(s, s));
  c.witness.pitch = pitch;
  const auto rational3 = [](const d::Vec3<Z>& v) {
    return ExactVector3(Rational(v[0]), Rational(v[1]), Rational(v[2]));
  };
  const ExactVector3 sq = rational3(s), s0q = rational3(s0);
  c.witness.axis = normalized(ExactLine{sq, s0q - pitch * sq});
}

}  // namespace

std::string thesis_code(LineVariety v) {
  switch (v) {
    case LineVariety::single_line:
      return "1";
    case LineVariety::skew_pair:
      return "";
    case LineVariety::flat_pencil:
      return "2";
    case LineVariety::regulus:
      return "3a";
    case LineVariety::two_pencils:
      return "3b";
    case LineVariety::bundle:
      return "3c";
    case LineVariety::planar_field:
      return "3d";
    case LineVariety::elliptic_congruence:
      return "4a";
    case LineVariety::hyperbolic_congruence:
      return "4b";
    case LineVariety::parabolic_congruence:
      return "4c";
    case LineVariety::degenerate_congruence:
      return "4d";
    case LineVariety::general_complex:
      return "5a";
    case LineVariety::singular_complex:
      return "5b";
    case LineVariety::all_lines:
      return "";
  }
  return "";
}

std::string to_string(LineVariety v) {
  switch (v) {
    case LineVariety::single_line:
      return "single_line";
    case LineVariety::skew_pair:
      return "skew_pair";
    case LineVariety::flat_pencil:
      return "flat_pencil";
    case LineVariety::regulus:
      return "regulus";
    case LineVariety::two_pencils:
      return "two_pencils";
    case LineVariety::bundle:
      return "bundle";
    case LineVariety::planar_field:
      return "planar_field";
    case LineVariety::elliptic_congruence:
      return "elliptic_congruence";
    case LineVariety::hyperbolic_congruence:
      return "hyperbolic_congruence";
    case LineVariety::parabolic_congruence:
      return "parabolic_congruence";
    case LineVariety::degenerate_congruence:
      return "degenerate_congruence";
    case LineVariety::general_complex:
      return "general_complex";
    case LineVariety::singular_complex:
      return "singular_complex";
    case LineVariety::all_lines:
      return "all_lines";
  }
  return "";
}

std::string classical_name(LineVariety v) {
  switch (v) {
    case LineVariety::single_line:
      return "a single line";
    case LineVariety::skew_pair:
      return "two skew lines";
    case LineVariety::flat_pencil:
      return "flat pencil of lines";
    case LineVariety::regulus:
      return "regulus";
    case LineVariety::two_pencils:
      return "two flat pencils with a common line";
    case LineVariety::bundle:
      return "bundle (star) of lines through a point";
    case LineVariety::planar_field:
      return "planar field (ruled plane) of lines";
    case LineVariety::elliptic_congruence:
      return "elliptic congruence";
    case LineVariety::hyperbolic_congruence:
      return "hyperbolic congruence";
    case LineVariety::parabolic_congruence:
      return "parabolic congruence";
    case LineVariety::degenerate_congruence:
      return "degenerate congruence";
    case LineVariety::general_complex:
      return "general linear complex";
    case LineVariety::singular_complex:
      return "singular linear complex";
    case LineVariety::all_lines:
      return "all lines (no dependency)";
  }
  return "";
}

int variety_rank(LineVariety v) {
  switch (v) {
    case LineVariety::single_line:
      return 1;
    case LineVariety::skew_pair:
    case LineVariety::flat_pencil:
      return 2;
    case LineVariety::regulus:
    case LineVariety::two_pencils:
    case LineVariety::bundle:
    case LineVariety::planar_field:
      return 3;
    case LineVariety::elliptic_congruence:
    case LineVariety::hyperbolic_congruence:
    case LineVariety::parabolic_congruence:
    case LineVariety::degenerate_congruence:
      return 4;
    case LineVariety::general_complex:
    case LineVariety::singular_complex:
      return 5;
    case LineVariety::all_lines:
      return 6;
  }
  return 0;
}

int exact_rank(const std::vector<ExactLine>& lines) {
  std::vector<ZLine> rows;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const d::Line6<Rational> q = d::to_line6(lines[i]);
    PMLOCI_CHECK_ARG(!d::all_zero(q), "vector " << i << " is zero");
    rows.push_back(d::primitive_integer_line(q));
  }
  return d::bareiss_rank(rows, nullptr);
}

LineClassification classify_lines(const std::vector<ExactLine>& lines) {
  const std::size_t n = lines.size();
  PMLOCI_CHECK_ARG(n >= 1 && n <= 6, "expected 1 to 6 lines, got " << n);
  std::vector<ZLine> rows;
  for (std::size_t i = 0; i < n; ++i) {
    PMLOCI_CHECK_ARG(is_line(lines[i]), "vector " << i << " is not a line (zero, or d . m = "
                                                  << lines[i].klein() << " != 0)");
    rows.push_back(d::primitive_integer_line(d::to_line6(lines[i])));
  }
  LineClassification c;
  c.rank = d::bareiss_rank(rows, &c.basis);
  std::vector<ZLine> b;
  for (int i : c.basis) b.push_back(rows[static_cast<std::size_t>(i)]);

  if (c.rank < static_cast<int>(n)) {
    const d::SubsetStructure s = d::subset_structure(rows);
    for (unsigned mask : s.circuits) {
      std::vector<int> subset;
      for (int i = 0; i < static_cast<int>(n); ++i) {
        if ((mask >> i & 1u) != 0) subset.push_back(i);
      }
      c.minimal_dependent_subsets.push_back(subset);
    }
  }

  switch (c.rank) {
    case 1:
      c.variety = LineVariety::single_line;
      c.witness.line = to_exact(b[0]);
      break;
    case 2:
      classify_rank2(b, c);
      break;
    case 3:
      classify_rank3(b, rows, c);
      break;
    case 4:
      classify_rank4(d::reciprocal_space(b), c);
      break;
    case 5:
      classify_rank5(d::reciprocal_space(b)[0], c);
      break;
    default:
      c.variety = LineVariety::all_lines;
      break;
  }
  return c;
}

}  // namespace pmloci::geometry::exact
