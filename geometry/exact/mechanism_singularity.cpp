#include "geometry/exact/mechanism_singularity.hpp"

#include <mpfr.h>

#include <algorithm>
#include <array>
#include <bitset>
#include <climits>
#include <string>
#include <vector>

#include "geometry/check.hpp"
#include "geometry/exact/detail/dependent_subsets.hpp"
#include "geometry/exact/detail/leg_factors.hpp"
#include "geometry/exact/detail/line_algebra.hpp"
#include "geometry/exact/detail/radical_number.hpp"
#include "geometry/exact/detail/rational_conversions.hpp"

namespace pmloci::geometry::exact {

namespace d = detail;

namespace {

using Z = CGAL::Gmpz;
using R = d::RadicalNumber;
using RLine = d::Line6<R>;

/// The exact geometry of one leg at the pose.
struct LegGeometry {
  ExactVector3 P0, P5, s;
  Rational rho2, M2, alpha, beta, D;
  LegStatus status = LegStatus::ok;
};

LegGeometry leg_geometry(const Leg& leg, const ExactVector3& p, const ExactMatrix3& Q) {
  LegGeometry g;
  g.P0 = to_exact(leg.base);
  g.P5 = p + Q * to_exact(leg.platform);
  g.s = g.P5 - g.P0;
  g.rho2 = g.s[0] * g.s[0] + g.s[1] * g.s[1];
  g.M2 = g.rho2 + g.s[2] * g.s[2];
  const Rational l1(leg.l1), l5(leg.l5);
  const Rational l1s = l1 * l1, l5s = l5 * l5;
  g.alpha = (g.M2 + l1s - l5s) / 2;
  g.beta = (g.M2 - l1s + l5s) / 2;
  g.D = l1s * g.M2 - g.alpha * g.alpha;  // = ((l1+l5)^2 - M^2)(M^2 - (l5-l1)^2) / 4
  if (g.D < 0) {
    const Rational shortest = (l5 - l1) * (l5 - l1);
    g.status = g.M2 < shortest ? LegStatus::too_short : LegStatus::too_long;
  } else if (g.rho2 == 0) {
    g.status = LegStatus::above_base;
  }
  return g;
}

/// Integer multiple (positive factor) of the rational vector r + sqrt(e) y as radical numbers;
/// `radical` < 0 when there is no radical part.
RLine radical_line(const d::Line6<Rational>& r, const d::Line6<Rational>& y, int radical,
                   const d::RadicalBasis& basis) {
  mpz_class lcm = 1;
  for (const Rational& q : r) mpz_lcm(lcm.get_mpz_t(), lcm.get_mpz_t(), mpq_denref(q.mpq()));
  for (const Rational& q : y) mpz_lcm(lcm.get_mpz_t(), lcm.get_mpz_t(), mpq_denref(q.mpq()));
  RLine out;
  for (std::size_t i = 0; i < 6; ++i) {
    mpz_class a, b;
    mpz_divexact(a.get_mpz_t(), lcm.get_mpz_t(), mpq_denref(r[i].mpq()));
    a *= mpz_class(mpq_numref(r[i].mpq()));
    out[i] = R(a);
    if (radical >= 0) {
      mpz_divexact(b.get_mpz_t(), lcm.get_mpz_t(), mpq_denref(y[i].mpq()));
      b *= mpz_class(mpq_numref(y[i].mpq()));
      out[i] += R::radical(basis, radical, b);
    }
  }
  d::make_primitive(out);
  return out;
}

d::Line6<Rational> line_through_vec(const ExactVector3& a, const ExactVector3& dir) {
  return d::to_line6(ExactLine::through(a, dir));
}

/// Double approximation of a line of radical numbers (for display only): each coordinate is
/// evaluated in 128-bit MPFR arithmetic and the line scaled by a power of two before rounding,
/// since its integer coefficients may exceed the double range.
PluckerLine approximate(const RLine& l) {
  std::array<mpfr_t, 6> x;
  mpfr_t term, root;
  mpfr_init2(term, 128);
  mpfr_init2(root, 128);
  long top = LONG_MIN;
  for (std::size_t i = 0; i < 6; ++i) {
    mpfr_init2(x[i], 128);
    mpfr_set_zero(x[i], 1);
    for (unsigned mask = 0; mask < R::kComponents; ++mask) {
      const mpz_class& c = l[i].coefficient(mask);
      if (mpz_sgn(c.get_mpz_t()) == 0) continue;
      mpfr_set_z(term, c.get_mpz_t(), MPFR_RNDN);
      if (mask != 0) {
        mpfr_set_z(root, l[i].basis()->factor(mask).get_mpz_t(), MPFR_RNDN);
        mpfr_sqrt(root, root, MPFR_RNDN);
        mpfr_mul(term, term, root, MPFR_RNDN);
      }
      mpfr_add(x[i], x[i], term, MPFR_RNDN);
    }
    if (!mpfr_zero_p(x[i])) top = std::max(top, static_cast<long>(mpfr_get_exp(x[i])));
  }
  PluckerLine out;
  for (std::size_t i = 0; i < 6; ++i) {
    if (top != LONG_MIN) mpfr_mul_2si(x[i], x[i], -top, MPFR_RNDN);
    const double v = mpfr_get_d(x[i], MPFR_RNDN);
    if (i < 3) {
      out.direction[static_cast<int>(i)] = v;
    } else {
      out.moment[static_cast<int>(i) - 3] = v;
    }
    mpfr_clear(x[i]);
  }
  mpfr_clear(term);
  mpfr_clear(root);
  return out;
}

std::string line_name(int leg, Joint joint) {
  const std::string i = std::to_string(leg + 1);
  switch (joint) {
    case Joint::theta1:
      return "d_" + i + "1";
    case Joint::theta2:
      return "d_" + i + "2";
    case Joint::theta3:
      return "d_" + i + "3";
    case Joint::delta_theta3:
      return "d_" + i + "D3";
  }
  return "";
}

/// The variety spanned by independent radical lines (1 to 4 of them), decided from the Klein
/// form restricted to their span (see line_variety.hpp): for 4 lines, sign(det G) = -sign(det H)
/// since Omega has determinant -1, so det G > 0 is hyperbolic, det G < 0 elliptic, rank G = 3
/// parabolic, rank G = 2 degenerate.
LineVariety radical_variety(const std::vector<RLine>& b) {
  switch (b.size()) {
    case 1:
      return LineVariety::single_line;
    case 2:
      return d::is_zero(d::omega(b[0], b[1])) ? LineVariety::flat_pencil : LineVariety::skew_pair;
    case 3: {
      const int zeros = int(d::is_zero(d::omega(b[0], b[1]))) +
                        int(d::is_zero(d::omega(b[0], b[2]))) +
                        int(d::is_zero(d::omega(b[1], b[2])));
      if (zeros == 0) return LineVariety::regulus;
      if (zeros < 3) return LineVariety::two_pencils;
      return d::on_line(b[2], d::meet_lines(b[0], b[1])) ? LineVariety::bundle
                                                         : LineVariety::planar_field;
    }
    case 4: {
      std::array<std::array<R, 4>, 4> g;
      std::vector<std::array<R, 4>> rows;
      for (std::size_t i = 0; i < 4; ++i) {
        for (std::size_t j = 0; j < 4; ++j) g[i][j] = i == j ? R(0) : d::omega(b[i], b[j]);
        rows.push_back(g[i]);
      }
      const int rank = d::matrix_rank(rows);
      if (rank == 2) return LineVariety::degenerate_congruence;
      if (rank == 3) return LineVariety::parabolic_congruence;
      const int s = d::sign_of(d::laplace_determinant(g, [](const R& x) { return d::is_zero(x); }));
      return s > 0 ? LineVariety::hyperbolic_congruence : LineVariety::elliptic_congruence;
    }
    default:
      PMLOCI_ASSERT(false);
      return LineVariety::all_lines;
  }
}

std::vector<int> indices(unsigned mask, int n) {
  std::vector<int> v;
  for (int i = 0; i < n; ++i) {
    if ((mask >> i & 1u) != 0) v.push_back(i);
  }
  return v;
}

int popcount(unsigned mask) { return static_cast<int>(std::bitset<8>(mask).count()); }

/// Vertical plane Delta_i through P_i0 and P_i5: normal u_i = (s_y, -s_x, 0).
ExactPlane leg_plane(const LegGeometry& g) {
  const ExactVector3 u(g.s[1], -g.s[0], Rational(0));
  return ExactPlane{u, -u.dot(g.P0)};
}

/// The line common to all planes, if there is one (planes may repeat).
std::optional<ExactLine> common_line(const std::vector<ExactPlane>& planes) {
  for (std::size_t i = 0; i < planes.size(); ++i) {
    for (std::size_t j = i + 1; j < planes.size(); ++j) {
      if (same_plane(planes[i], planes[j])) continue;
      const ExactLine l = meet(planes[i], planes[j]);
      for (const ExactPlane& p : planes) {
        if (!contains(p, l)) return std::nullopt;
      }
      return normalized(l);
    }
  }
  return std::nullopt;  // all planes coincide
}

int det_sign(const std::vector<ExactLine>& lines) {
  if (lines.size() != 6) return 0;
  std::array<std::array<Z, 6>, 6> a;
  for (std::size_t i = 0; i < 6; ++i) a[i] = d::primitive_integer_line(d::to_line6(lines[i]));
  return d::sign_of(d::laplace_determinant(a, [](const Z& x) { return d::is_zero(x); }));
}

}  // namespace

std::string to_string(ActuationCase c) {
  switch (c) {
    case ActuationCase::case1:
      return "case1";
    case ActuationCase::case2:
      return "case2";
    case ActuationCase::other:
      return "other";
  }
  return "";
}

ActuationCase actuation_case(const Mechanism& m) {
  int legs1 = 0, legs2 = 0, actuated_legs = 0;
  for (const Leg& leg : m.legs) {
    if (leg.actuated.empty()) continue;
    ++actuated_legs;
    auto has = [&](Joint j) {
      return std::find(leg.actuated.begin(), leg.actuated.end(), j) != leg.actuated.end();
    };
    if (leg.actuated.size() == 2 && has(Joint::theta2) && has(Joint::theta3)) ++legs1;
    if (leg.actuated.size() == 2 && has(Joint::theta1) && has(Joint::delta_theta3)) ++legs2;
  }
  if (actuated_legs == 3 && legs1 == 3) return ActuationCase::case1;
  if (actuated_legs == 3 && legs2 == 3) return ActuationCase::case2;
  return ActuationCase::other;
}

bool has_sub_case(const ExactPoseAnalysis& analysis, const std::string& label) {
  return std::any_of(analysis.sub_cases.begin(), analysis.sub_cases.end(),
                     [&](const LabelledLineSet& s) { return s.label == label; });
}

ExactPoseAnalysis analyze_exact_pose(const Mechanism& m, const ExactPose& pose) {
  return analyze_exact_pose(m, pose.position, exact_rotation(pose));
}

ExactPoseAnalysis analyze_exact_pose(const Mechanism& m, const ExactVector3& p,
                                     const ExactMatrix3& Q) {
  PMLOCI_CHECK_ARG(m.actuated_count() == 6,
                   "the mechanism must have 6 actuated joints, got " << m.actuated_count());
  ExactPoseAnalysis a;
  a.actuation = actuation_case(m);
  const std::vector<ActuatedJoint> joints = actuated_joints(m);
  // The polynomial basis (throws for an actuation without one); rows in the order of joints.
  const std::vector<ExactLine> basis = exact_actuated_line_basis(m, p, Q);
  for (const ActuatedJoint& j : joints) {
    a.lines.push_back(ActuatedLineName{j.leg, j.joint, line_name(j.leg, j.joint)});
  }

  a.det_basis_sign = det_sign(basis);
  std::vector<LegGeometry> legs;
  for (std::size_t i = 0; i < m.legs.size(); ++i) {
    legs.push_back(leg_geometry(m.legs[i], p, Q));
    if (legs.back().status != LegStatus::ok && a.failed_leg < 0) {
      a.failed_leg = static_cast<int>(i);
      a.failure = legs.back().status;
    }
  }
  if (a.failed_leg >= 0) return a;
  a.reachable = true;
  for (const LegGeometry& g : legs) a.type1.push_back(g.D == 0);
  a.det_A_sign = a.det_basis_sign;
  for (std::size_t i = 0; i < m.legs.size(); ++i) {
    const int order = d::pencil_order_sign(m.legs[i]);
    if (order != 0) a.det_A_sign *= a.type1[i] ? 0 : order;
  }

  // The actuated lines, exact in Z[sqrt e_i] with one radical per leg that needs it.
  d::RadicalBasis radicals;
  std::vector<int> radical_of_leg(m.legs.size(), -1);
  std::vector<Rational> sqrt_scale(m.legs.size(), Rational(0));  // sqrt(D / rho^2) = scale sqrt(e)
  for (std::size_t i = 0; i < m.legs.size(); ++i) {
    const Leg& leg = m.legs[i];
    const bool needs = std::any_of(leg.actuated.begin(), leg.actuated.end(), [](Joint j) {
      return j == Joint::theta2 || j == Joint::theta3;
    });
    const LegGeometry& g = legs[i];
    if (!needs || g.D == 0) continue;
    const Rational E = g.D / g.rho2;  // canonical num / den
    const Z e = E.numerator() * E.denominator();
    Z root;
    const Rational inv_den = Rational(1) / Rational(E.denominator());
    if (d::is_square(e, &root)) {
      sqrt_scale[i] = Rational(root) * inv_den;  // rational square root
    } else {
      radical_of_leg[i] = radicals.add(mpz_class(e.mpz()));
      sqrt_scale[i] = inv_den;
    }
  }
  std::vector<RLine> lines;
  for (const ActuatedJoint& j : joints) {
    const LegGeometry& g = legs[static_cast<std::size_t>(j.leg)];
    const std::size_t leg = static_cast<std::size_t>(j.leg);
    const ExactVector3 w(-g.s[2] * g.s[0], -g.s[2] * g.s[1], g.rho2);
    d::Line6<Rational> r{}, y{};
    for (Rational& x : y) x = 0;
    int radical = -1;
    switch (j.joint) {
      case Joint::theta1:
        r = line_through_vec(g.P5, ExactVector3(g.s[1], -g.s[0], Rational(0)));
        break;
      case Joint::delta_theta3:
        r = line_through_vec(g.P5, g.s);
        break;
      case Joint::theta2:
      case Joint::theta3: {
        const bool two = j.joint == Joint::theta2;
        const Rational sign = two ? Rational(1) : Rational(-1);
        const Rational coefficient = two ? g.alpha : g.beta;
        if (radical_of_leg[leg] >= 0) {
          r = line_through_vec(g.P5, coefficient * g.s);
          y = line_through_vec(g.P5, sign * sqrt_scale[leg] * w);
          radical = radical_of_leg[leg];
        } else {
          r = line_through_vec(g.P5, coefficient * g.s + sign * sqrt_scale[leg] * w);
        }
        break;
      }
    }
    lines.push_back(radical_line(r, y, radical, radicals));
    a.approximate_lines.push_back(approximate(lines.back()));
  }

  // The rational span: the polynomial basis, a Type I pencil leg reduced to its single line.
  for (std::size_t k = 0; k < joints.size(); ++k) {
    const std::size_t leg = static_cast<std::size_t>(joints[k].leg);
    const bool pencil = m.legs[leg].actuated.size() == 2 &&
                        std::none_of(m.legs[leg].actuated.begin(), m.legs[leg].actuated.end(),
                                     [](Joint j) { return j == Joint::theta1; });
    if (pencil && a.type1[leg]) {
      const bool first =
          std::none_of(joints.begin(), joints.begin() + static_cast<long>(k),
                       [&](const ActuatedJoint& x) { return x.leg == joints[k].leg; });
      if (first) a.span_lines.push_back(normalized(line_through(legs[leg].P5, legs[leg].s)));
    } else {
      a.span_lines.push_back(normalized(basis[k]));
    }
  }
  a.span = classify_lines(a.span_lines);
  a.rank = a.span.rank;
  a.is_singular = a.rank < 6;

  std::vector<ExactPlane> planes;
  for (const LegGeometry& g : legs) planes.push_back(leg_plane(g));
  a.common_leg_plane_line = common_line(planes);
  if (!a.is_singular) return a;

  // Dependencies of the actuated lines themselves.
  const int n = static_cast<int>(lines.size());
  const d::SubsetStructure s = d::subset_structure(lines);
  for (unsigned mask : s.circuits) a.minimal_dependent_subsets.push_back(indices(mask, n));

  const bool case1 = a.actuation == ActuationCase::case1;
  auto variety_of = [&](unsigned mask) {
    // A basis of the set: its largest independent subset (found greedily by the subset table).
    unsigned basis_mask = 0;
    for (int i = 0; i < n; ++i) {
      const unsigned trial = basis_mask | (1u << i);
      if ((mask >> i & 1u) != 0 && s.independent[trial]) basis_mask = trial;
    }
    std::vector<RLine> b;
    for (int i : indices(basis_mask, n)) b.push_back(lines[static_cast<std::size_t>(i)]);
    return radical_variety(b);
  };
  auto legs_of = [&](unsigned mask) {
    std::vector<int> count(m.legs.size(), 0);
    for (int i : indices(mask, n))
      ++count[static_cast<std::size_t>(a.lines[static_cast<std::size_t>(i)].leg)];
    return count;
  };
  auto full_legs = [&](unsigned mask) {
    std::vector<int> full;
    const std::vector<int> count = legs_of(mask);
    for (std::size_t i = 0; i < count.size(); ++i) {
      if (count[i] == 2) full.push_back(static_cast<int>(i));
    }
    return full;
  };
  // Rational classification of the span of two full leg pencils (rows of the basis).
  auto pencils_span = [&](int i, int j) {
    std::vector<ExactLine> b;
    for (std::size_t k = 0; k < joints.size(); ++k) {
      if (joints[k].leg == i || joints[k].leg == j) b.push_back(basis[k]);
    }
    return classify_lines(b);
  };

  auto case1_label = [&](unsigned mask, LineVariety v) -> std::string {
    const int size = popcount(mask);
    const std::vector<int> full = full_legs(mask);
    switch (size) {
      case 2:
        return full.size() == 1 ? "1-1" : "1-2";
      case 3:
        return full.size() == 1 ? "2-1" : "2-2";
      case 4:
        switch (v) {
          case LineVariety::regulus:
            return "3a";
          case LineVariety::two_pencils:
            return full.size() == 2 ? "3b-1" : "3b-2";
          case LineVariety::bundle:
            return full.size() == 2 ? "3c-1" : "3c-2";
          case LineVariety::planar_field:
            return "3d";
          default:
            return thesis_code(v);
        }
      case 5: {
        if (v == LineVariety::elliptic_congruence) return "4a";
        if (v == LineVariety::parabolic_congruence) return "4c";
        if (full.size() != 2) return thesis_code(v);
        const int i = full[0], j = full[1];
        const LineClassification c = pencils_span(i, j);
        if (v == LineVariety::hyperbolic_congruence) {
          const std::size_t ui = static_cast<std::size_t>(i), uj = static_cast<std::size_t>(j);
          const ExactLine vertical = meet(leg_plane(legs[ui]), leg_plane(legs[uj]));
          const ExactLine edge = line_through_points(legs[ui].P5, legs[uj].P5);
          auto is_transversal = [&](const ExactLine& l) {
            return std::any_of(c.witness.transversals.begin(), c.witness.transversals.end(),
                               [&](const ExactLine& t) { return same_line(t, l); });
          };
          return is_transversal(vertical) && is_transversal(edge) ? "4b-2" : "4b-1";
        }
        if (v == LineVariety::degenerate_congruence && c.witness.plane) {
          const bool leg_plane_case = std::any_of(
              legs.begin(), legs.end(),
              [&](const LegGeometry& g) { return same_plane(leg_plane(g), *c.witness.plane); });
          return leg_plane_case ? "4d-2" : "4d-1";
        }
        return thesis_code(v);
      }
      default:
        return thesis_code(v);
    }
  };

  for (unsigned mask : s.circuits) {
    const int size = popcount(mask);
    if (size == 6) continue;  // labelled with the six lines below
    const LineVariety v = variety_of(mask);
    a.sub_cases.push_back(LabelledLineSet{case1 ? case1_label(mask, v) : thesis_code(v),
                                          indices(mask, n), size - 1, v, true});
  }
  // Parabolic congruences spanned by non-minimal five-line sets (thesis's 4c).
  if (n == 6) {
    for (int out = n - 1; out >= 0; --out) {
      const unsigned mask = 0x3Fu & ~(1u << out);
      if (s.independent[mask] || s.rank(mask) != 4) continue;
      if (std::find(s.circuits.begin(), s.circuits.end(), mask) != s.circuits.end()) continue;
      const LineVariety v = variety_of(mask);
      if (v == LineVariety::parabolic_congruence) {
        a.sub_cases.push_back(LabelledLineSet{"4c", indices(mask, n), 4, v, false});
      }
    }
  }
  if (a.rank == 5 && n == 6) {
    const unsigned all = (1u << n) - 1;
    const bool minimal = std::find(s.circuits.begin(), s.circuits.end(), all) != s.circuits.end();
    a.sub_cases.push_back(
        LabelledLineSet{thesis_code(a.span.variety), indices(all, n), 5, a.span.variety, minimal});
  }
  return a;
}

}  // namespace pmloci::geometry::exact
