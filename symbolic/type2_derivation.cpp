#include "symbolic/type2_derivation.hpp"

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <stdexcept>
#include <string>

#include "geometry/actuated_line_basis.hpp"
#include "geometry/check.hpp"
#include "geometry/orientation.hpp"
#include "symbolic/eigen_scalar.hpp"
#include "symbolic/laplace_determinant.hpp"

namespace pmloci::symbolic {

using P = Polynomial;
using Vec = Eigen::Matrix<P, 3, 1>;

std::vector<SymbolicLeg> family_legs() {
  const P b = P::variable(Var::b), r = P::variable(Var::r), w = P::variable(Var::sqrt3);
  // Azimuths -60, +60, 180 deg (Table 3.1, (A.2)-(A.3)).
  return {
      SymbolicLeg{{r / 2, -(r * w) / 2, P(0)}, {b / 2, -(b * w) / 2, P(0)}},
      SymbolicLeg{{r / 2, (r * w) / 2, P(0)}, {b / 2, (b * w) / 2, P(0)}},
      SymbolicLeg{{-r, P(0), P(0)}, {-b, P(0), P(0)}},
  };
}

mpq_class exact_decimal(double v) {
  PMLOCI_CHECK_ARG(std::isfinite(v), "coordinate must be finite, got " << v);
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof(buf), v);
  std::string text(buf, res.ptr);
  // Split mantissa and exponent, then build mantissa_digits * 10^(exp - fraction digits).
  int exp10 = 0;
  const auto e = text.find_first_of("eE");
  if (e != std::string::npos) {
    exp10 = std::stoi(text.substr(e + 1));
    text = text.substr(0, e);
  }
  bool negative = false;
  if (!text.empty() && text[0] == '-') {
    negative = true;
    text = text.substr(1);
  }
  const auto dot = text.find('.');
  if (dot != std::string::npos) {
    exp10 -= static_cast<int>(text.size() - dot - 1);
    text.erase(dot, 1);
  }
  mpz_class mantissa(text, 10);
  mpz_class ten_power;
  mpz_ui_pow_ui(ten_power.get_mpz_t(), 10, static_cast<unsigned long>(std::abs(exp10)));
  mpq_class q = exp10 >= 0 ? mpq_class(mantissa * ten_power) : mpq_class(mantissa, ten_power);
  q.canonicalize();
  return negative ? mpq_class(-q) : q;
}

mpq_class exact_length(double v, geometry::LengthUnit unit) {
  const double per = geometry::metres_per(unit);
  if (per == 1.0) return exact_decimal(v);
  // The shortest decimal x in the file's unit that the loader maps to v (= x * per).
  char buf[64];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof(buf), "%.*g", digits, v / per);
    const double x = std::strtod(buf, nullptr);
    if (x * per == v) return exact_decimal(x) * exact_decimal(per);
  }
  return exact_decimal(v);
}

std::vector<SymbolicLeg> mechanism_legs(const geometry::Mechanism& m) {
  if (m.family.has_value()) {
    // The shorthand: its points exactly, from b and r and the azimuths -60, +60, 180 deg
    // (rationals and sqrt3), when the legs are still those of the shorthand.
    const std::vector<geometry::Leg> built = geometry::equilateral_legs(*m.family, m.legs.front());
    bool same = m.legs.size() == built.size();
    for (std::size_t i = 0; same && i < built.size(); ++i) {
      same = m.legs[i].base == built[i].base && m.legs[i].platform == built[i].platform &&
             !m.legs[i].actuated.empty();
    }
    if (same) {
      const P b(exact_length(m.family->b, m.file_units.length));
      const P r(exact_length(m.family->r, m.file_units.length));
      std::vector<SymbolicLeg> legs = family_legs();
      for (SymbolicLeg& leg : legs) {
        for (int k = 0; k < 3; ++k) {
          leg.base[k] = leg.base[k].substitute(Var::r, r);
          leg.platform[k] = leg.platform[k].substitute(Var::b, b);
        }
      }
      return legs;
    }
  }
  std::vector<SymbolicLeg> legs;
  for (const geometry::Leg& leg : m.legs) {
    if (leg.actuated.empty()) continue;
    SymbolicLeg s;
    for (int k = 0; k < 3; ++k) {
      s.base[k] = P(exact_decimal(leg.base[k]));
      s.platform[k] = P(exact_decimal(leg.platform[k]));
    }
    legs.push_back(s);
  }
  PMLOCI_CHECK_ARG(legs.size() == 3, "the loci are derived for 3 actuated legs, the mechanism has "
                                         << legs.size());
  return legs;
}

Polynomial type2_determinant(const std::vector<SymbolicLeg>& legs, ActuationCase c) {
  using geometry::Joint;
  const std::vector<Joint> joints = c == ActuationCase::case1
                                        ? std::vector<Joint>{Joint::theta2, Joint::theta3}
                                        : std::vector<Joint>{Joint::theta1, Joint::delta_theta3};
  std::vector<geometry::LineBasisLeg<P>> basis_legs;
  for (const SymbolicLeg& leg : legs) {
    basis_legs.push_back(geometry::LineBasisLeg<P>{
        Vec(leg.base[0], leg.base[1], leg.base[2]),
        Vec(leg.platform[0], leg.platform[1], leg.platform[2]), joints});
  }
  const auto Q = geometry::rotation_from_euler_cs<P>(
      P::variable(Var::cphi), P::variable(Var::sphi), P::variable(Var::ctheta),
      P::variable(Var::stheta), P::variable(Var::cpsi), P::variable(Var::spsi));
  const Vec p(P::variable(Var::x), P::variable(Var::y), P::variable(Var::z));
  const auto lines = geometry::actuated_line_basis(basis_legs, p, Q);
  std::vector<std::vector<P>> rows;
  for (const auto& line : lines) {
    const auto v = line.coordinates();
    rows.push_back({v[0], v[1], v[2], v[3], v[4], v[5]});
  }
  return laplace_determinant(rows, [](const P& e) { return e.is_zero(); });
}

}  // namespace pmloci::symbolic
