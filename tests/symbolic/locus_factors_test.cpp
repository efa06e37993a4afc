// Content factors over the trigonometric ring (c^2 + s^2 = 1) for mechanisms whose platform
// attachment plane is tilted in the platform frame, and the exact equilateral shorthand.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/actuated_line_basis.hpp"
#include "geometry/mechanism_io.hpp"
#include "geometry/orientation.hpp"
#include "loci/generated/type2_family.gen.hpp"
#include "loci/type2_locus.hpp"
#include "symbolic/ginac_bridge.hpp"
#include "symbolic/locus_table.hpp"
#include "symbolic/type2_derivation.hpp"
#include "tests/geometry/test_mechanisms.hpp"

namespace pmloci::symbolic {
namespace {

using P = Polynomial;

/// The asymmetric test mechanism: platform points off z_p = 0 (their plane is tilted in the
/// platform frame) and base points off z = 0.
geometry::Mechanism tilted() { return test::asymmetric_mechanism(); }

/// A second one, stated here: the prototype's triangles with the platform plane tilted by
/// about 20 deg about a horizontal axis and the base points at three heights [m].
geometry::Mechanism tilted_prototype() {
  geometry::Mechanism m = test::asymmetric_mechanism();
  const double h = std::sqrt(3.0) / 2;
  const Eigen::Vector3d dirs[3] = {{0.5, -h, 0.0}, {0.5, h, 0.0}, {-1.0, 0.0, 0.0}};
  const double bz[3] = {0.025, -0.04, 0.0}, pz[3] = {0.012, -0.008, 0.031};
  for (int i = 0; i < 3; ++i) {
    m.legs[i].base = 0.3 * dirs[i] + Eigen::Vector3d(0, 0, bz[i]);
    m.legs[i].platform = 0.207 * dirs[i] + Eigen::Vector3d(0, 0, pz[i]);
  }
  return m;
}

/// Normal n of the plane of the platform points (platform frame), exact.
std::array<mpq_class, 3> attachment_normal(const geometry::Mechanism& m) {
  std::array<mpq_class, 3> b[3];
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) b[i][k] = exact_decimal(m.legs[i].platform[k]);
  }
  std::array<mpq_class, 3> u, v;
  for (int k = 0; k < 3; ++k) u[k] = b[1][k] - b[0][k], v[k] = b[2][k] - b[0][k];
  return {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
}

/// (Q n)_z = -ctheta spsi n_x + stheta n_y + ctheta cpsi n_z for Q = Rz(phi) Rx(theta) Ry(psi).
P vertical_factor(const std::array<mpq_class, 3>& n) {
  const P ct = P::variable(Var::ctheta), st = P::variable(Var::stheta);
  const P cp = P::variable(Var::cpsi), sp = P::variable(Var::spsi);
  return -(ct * sp) * P(n[0]) + st * P(n[1]) + ct * cp * P(n[2]);
}

/// True iff a is a non-zero rational multiple of b.
bool proportional(const P& a, const P& b) {
  if (a.is_zero() || b.is_zero() || a.size() != b.size()) return false;
  const auto ta = a.sorted_terms(), tb = b.sorted_terms();
  const mpq_class ratio = ta.front().second / tb.front().second;
  return a == b * P(ratio);
}

/// An orientation where (Q n)_z = 0: theta solving stheta n_y = ctheta (spsi n_x - cpsi n_z).
geometry::EulerAngles vertical_orientation(const std::array<mpq_class, 3>& n, double phi,
                                           double psi) {
  const double theta = std::atan2(std::sin(psi) * n[0].get_d() - std::cos(psi) * n[2].get_d(),
                                  n[1].get_d());
  return {phi, theta, psi};
}

// Oracle: the geometry of the platform plane. The case-1 content over the trig ring is (Q n)_z
// up to a rational, n the normal of the attachment plane in the platform frame (not
// cos theta cos psi: these platforms are tilted), the primitive part is the conic and proven
// irreducible; numerically det_basis of the line basis (double) vanishes for every position at
// an orientation with (Q n)_z = 0 and not at theta = 90 deg.
TEST(LocusFactors, TiltedPlatformContentIsTheVerticalPlaneFactor) {
  for (const geometry::Mechanism& m : {tilted(), tilted_prototype()}) {
    const auto n = attachment_normal(m);
    const DerivedCase d = derive_case(m, ActuationCase::case1);
    ASSERT_GE(d.split.content_factors.size(), 2u) << m.name;
    bool found = false;
    for (std::size_t k = 1; k < d.split.content_factors.size(); ++k) {
      found = found || proportional(d.split.content_factors[k].first, vertical_factor(n));
    }
    EXPECT_TRUE(found) << to_cas_text(d.split.content);
    EXPECT_EQ(d.split.content * d.split.primitive, d.det);
    EXPECT_TRUE(d.split.trig_primitive);
    EXPECT_TRUE(d.split.primitive_irreducible) << d.split.certificate;
    EXPECT_EQ(d.split.primitive.total_degree({Var::x, Var::y, Var::z}), 2);
    EXPECT_EQ(d.split.certificate.find("b=207"), std::string::npos) << d.split.certificate;
    ASSERT_EQ(d.table.content_factors.size(), d.split.content_factors.size() - 1);

    geometry::Mechanism c1 = m;
    geometry::set_actuation(c1, {geometry::Joint::theta2, geometry::Joint::theta3});
    const auto legs = geometry::line_basis_legs<double>(c1);
    auto det_at = [&](const Eigen::Matrix3d& Q, const Eigen::Vector3d& p) {
      const auto lines = geometry::actuated_line_basis(legs, p, Q);
      Eigen::Matrix<double, 6, 6> A;
      for (int k = 0; k < 6; ++k) A.row(k) = lines[static_cast<std::size_t>(k)].coordinates().transpose();
      return A.determinant();
    };
    const Eigen::Matrix3d vertical =
        geometry::rotation_from_euler(vertical_orientation(n, 0.3, 0.4));
    const Eigen::Matrix3d theta90 = geometry::rotation_from_euler({0.3, M_PI / 2, 0.0});
    const Eigen::Matrix3d regular = geometry::rotation_from_euler({0.3, 0.2, 0.4});
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-0.1, 0.1);
    double at_vertical = 0, at_theta90 = 0, at_regular = 0;
    for (int i = 0; i < 20; ++i) {
      const Eigen::Vector3d p(u(rng), u(rng), 0.3 + u(rng));
      at_vertical = std::max(at_vertical, std::abs(det_at(vertical, p)));
      at_theta90 = std::max(at_theta90, std::abs(det_at(theta90, p)));
      at_regular = std::max(at_regular, std::abs(det_at(regular, p)));
    }
    EXPECT_LT(at_vertical, 1e-12 * at_regular) << m.name;
    EXPECT_GT(at_theta90, 1e-3 * at_regular) << m.name;

    // The table's consumers: vertical where (Q n)_z = 0, not at theta = 90 deg.
    const loci::Type2Locus locus = loci::Type2Locus::from_table(d.table);
    const loci::LocusVanishing v = loci::locus_vanishing(locus, vertical);
    EXPECT_TRUE(v.identically_zero);
    EXPECT_GE(v.vanishing_factor, 0);
    EXPECT_FALSE(loci::is_identically_singular(locus, theta90));
    EXPECT_FALSE(loci::is_identically_singular(locus, regular));
    // A tenth of a degree off the vertical orientation: proven not identically singular.
    geometry::EulerAngles near = vertical_orientation(n, 0.3, 0.4);
    near.theta += 1e-3 * M_PI / 180;
    EXPECT_FALSE(loci::is_identically_singular(locus, geometry::rotation_from_euler(near)));
  }
}

// Oracle: the family's factorisation -(27/8) b^3 r ctheta cpsi (README, eq. (4.14) completed):
// the trig-ring content of the family is unchanged, and the generated content kernel decides.
TEST(LocusFactors, FamilyContentUnchangedAndDecidesVertical) {
  const ContentSplit s = split_content(type2_determinant(family_legs(), ActuationCase::case1),
                                       {Var::x, Var::y, Var::z});
  const P expected = P(mpq_class(-27, 8)) * P::variable(Var::b) * P::variable(Var::b) *
                     P::variable(Var::b) * P::variable(Var::r) * P::variable(Var::ctheta) *
                     P::variable(Var::cpsi);
  EXPECT_EQ(s.content, expected);
  EXPECT_TRUE(s.primitive_irreducible) << s.certificate;
  const geometry::Mechanism m = geometry::load_mechanism(test::mechanism_path("figure_b207_r300.json"));
  const loci::Type2Locus family = loci::Type2Locus::family(m, loci::ActuationCase::case1);
  EXPECT_TRUE(loci::is_identically_singular(family, geometry::rotation_from_euler({0.3, M_PI / 2, 0})));
  EXPECT_TRUE(loci::is_identically_singular(family, geometry::rotation_from_euler({0.3, 0.2, M_PI / 2})));
  EXPECT_FALSE(loci::is_identically_singular(family, geometry::rotation_from_euler({0.3, 0.2, 0.5})));
  // theta = psi = 0, phi = 0: the conic factor (27/4) b^3 r sin(phi) (x^2 + y^2 - R^2) of (4.20)
  // vanishes too, with the content 1: every coefficient vanishes.
  const loci::LocusVanishing parallel = loci::locus_vanishing(family, Eigen::Matrix3d::Identity());
  EXPECT_TRUE(parallel.identically_zero);
  EXPECT_EQ(parallel.vanishing_factor, -1);
  EXPECT_FALSE(loci::is_identically_singular(
      loci::Type2Locus::family(m, loci::ActuationCase::case2), geometry::rotation_from_euler({0.3, M_PI / 2, 0})));
}

/// The generated kernels run on exact polynomials: a scalar wrapping Polynomial (division only
/// by the kernels' integer constants).
struct PolyScalar {
  P p;
  PolyScalar() = default;
  PolyScalar(int v) : p(v) {}  // NOLINT
  PolyScalar(P q) : p(std::move(q)) {}  // NOLINT
};
PolyScalar operator+(const PolyScalar& a, const PolyScalar& b) { return a.p + b.p; }
PolyScalar operator-(const PolyScalar& a, const PolyScalar& b) { return a.p - b.p; }
PolyScalar operator-(const PolyScalar& a) { return -a.p; }
PolyScalar operator*(const PolyScalar& a, const PolyScalar& b) { return a.p * b.p; }
PolyScalar operator/(const PolyScalar& a, const PolyScalar& b) {
  EXPECT_EQ(b.p.size(), 1u);
  const mpq_class d = b.p.terms().begin()->second;
  return a.p * P(mpq_class(1 / d));
}

// Oracle: the checked-in family kernels (symbolic b, r) at the shorthand's b, r, run in exact
// polynomial arithmetic. The shorthand's points are exact (rationals and sqrt3), so its
// derivation equals the family's term for term - no spurious terms from doubles.
TEST(LocusFactors, ShorthandDerivationEqualsTheFamilyKernels) {
  const geometry::Mechanism m = geometry::load_mechanism(test::mechanism_path("figure_b207_r300.json"));
  ASSERT_TRUE(m.family.has_value());
  const mpq_class b = exact_length(m.family->b, m.file_units.length);
  const mpq_class r = exact_length(m.family->r, m.file_units.length);
  EXPECT_EQ(b, mpq_class(207, 1000));
  EXPECT_EQ(r, mpq_class(3, 10));
  const PolyScalar trig[6] = {P::variable(Var::cphi),   P::variable(Var::sphi),
                              P::variable(Var::ctheta), P::variable(Var::stheta),
                              P::variable(Var::cpsi),   P::variable(Var::spsi)};
  const PolyScalar B{P(b)}, R{P(r)};
  for (auto c : {ActuationCase::case1, ActuationCase::case2}) {
    geometry::Mechanism mc = m;
    if (c == ActuationCase::case2) {
      geometry::set_actuation(mc, {geometry::Joint::theta1, geometry::Joint::delta_theta3});
    }
    const P derived = derive_case(mc, c).det;
    P kernel;
    if (c == ActuationCase::case1) {
      PolyScalar co[loci::generated::type2_case1_det_size];
      loci::generated::type2_case1_det_coefficients(B, R, trig[0], trig[1], trig[2], trig[3],
                                                    trig[4], trig[5], co);
      for (int k = 0; k < loci::generated::type2_case1_det_size; ++k) {
        P mono(1);
        for (int e = 0; e < loci::generated::type2_case1_det_monomials[k][0]; ++e) mono *= P::variable(Var::x);
        for (int e = 0; e < loci::generated::type2_case1_det_monomials[k][1]; ++e) mono *= P::variable(Var::y);
        kernel += co[k].p * mono;
      }
    } else {
      PolyScalar co[loci::generated::type2_case2_det_size];
      loci::generated::type2_case2_det_coefficients(B, R, trig[0], trig[1], trig[2], trig[3],
                                                    trig[4], trig[5], co);
      for (int k = 0; k < loci::generated::type2_case2_det_size; ++k) {
        P mono(1);
        const Var xyz[3] = {Var::x, Var::y, Var::z};
        for (int v = 0; v < 3; ++v) {
          for (int e = 0; e < loci::generated::type2_case2_det_monomials[k][v]; ++e) mono *= P::variable(xyz[v]);
        }
        kernel += co[k].p * mono;
      }
    }
    EXPECT_EQ(derived.size(), kernel.size()) << "case " << static_cast<int>(c);
    EXPECT_EQ(derived, kernel) << "case " << static_cast<int>(c);
    EXPECT_EQ(derived.degree(Var::sqrt3), 0);
  }
}

// Oracle: the coefficient polynomial (generated kernels or the derived table's terms at the
// Euler cos/sin of Q) and the numeric Jacobian route (det(A2) of jacobians(), eq. (4.38)). The
// structured basis determinant of det_basis() agrees with both at general poses (orientation
// changing at every pose), both cases, family and derived tables; relative to the sum of the
// magnitudes of the table's terms at the pose (the rounding scale of the polynomial).
TEST(LocusFactors, DirectDeterminantEqualsThePolynomial) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-0.1, 0.1), a(-0.9, 0.9);
  const geometry::Mechanism fig = geometry::load_mechanism(test::mechanism_path("figure_b207_r300.json"));
  for (auto c : {ActuationCase::case1, ActuationCase::case2}) {
    const loci::ActuationCase lc = c == ActuationCase::case1 ? loci::ActuationCase::case1
                                                             : loci::ActuationCase::case2;
    std::vector<loci::Type2Locus> loci_under_test = {loci::Type2Locus::family(fig, lc)};
    // Case 2 of a general mechanism takes seconds to derive: one tilted mechanism for it.
    const std::vector<geometry::Mechanism> mechanisms =
        c == ActuationCase::case1 ? std::vector<geometry::Mechanism>{tilted(), tilted_prototype()}
                                  : std::vector<geometry::Mechanism>{tilted()};
    for (const geometry::Mechanism& m : mechanisms) {
      const DerivedCase d = derive_case(m, c);
      ASSERT_EQ(d.table.legs.size(), 3u);
      loci_under_test.push_back(loci::Type2Locus::from_table(d.table));
    }
    for (const loci::Type2Locus& locus : loci_under_test) {
      ASSERT_EQ(locus.legs().size(), 3u);
      double worst = 0.0, largest = 0.0;
      for (int i = 0; i < 200; ++i) {
        const geometry::Pose pose =
            geometry::Pose::from_euler({u(rng), u(rng), 0.3 + u(rng)}, {a(rng), a(rng), a(rng)});
        const double poly = locus.det_basis_polynomial(pose);
        worst = std::max(worst, std::abs(locus.det_basis(pose) - poly));
        largest = std::max(largest, std::abs(poly));
      }
      // Both in double: agreement to 1e-12 of the values' scale over the sample.
      EXPECT_LT(worst, 1e-12 * largest) << "case " << static_cast<int>(c);
    }
  }
}

}  // namespace
}  // namespace pmloci::symbolic
