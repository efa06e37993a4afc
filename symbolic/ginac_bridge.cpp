#include "symbolic/ginac_bridge.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace pmloci::symbolic {

namespace {

mpq_class to_mpq(const GiNaC::numeric& n) {
  if (!n.is_rational()) throw std::invalid_argument("from_ginac(): non-rational coefficient");
  std::ostringstream num, den;
  num << n.numer();
  den << n.denom();
  mpq_class q(mpz_class(num.str()), mpz_class(den.str()));
  q.canonicalize();
  return q;
}

GiNaC::numeric to_numeric(const mpq_class& q) {
  return GiNaC::numeric(q.get_str().c_str());
}

void add_ginac_term(const GiNaC::ex& t, Polynomial& out) {
  Monomial m = 0;
  GiNaC::ex rest = t;
  for (int v = 0; v < kVarCount; ++v) {
    const GiNaC::symbol& s = ginac_symbol(static_cast<Var>(v));
    const int d = t.degree(s);
    if (d < 0) throw std::invalid_argument("from_ginac(): negative power");
    if (d > 0) {
      m += monomial(static_cast<Var>(v), d);
      rest = rest.coeff(s, d);
    }
  }
  if (!GiNaC::is_a<GiNaC::numeric>(rest)) {
    throw std::invalid_argument("from_ginac(): not a polynomial in the derivation variables");
  }
  Polynomial term;
  term.add_term(0, to_mpq(GiNaC::ex_to<GiNaC::numeric>(rest)));
  // Re-reduce: the monomial may contain s^2 or sqrt3^2.
  Polynomial mono(1);
  for (int v = 0; v < kVarCount; ++v) {
    for (int k = exponent(m, static_cast<Var>(v)); k > 0; --k) {
      mono *= Polynomial::variable(static_cast<Var>(v));
    }
  }
  out += term * mono;
}

std::string latex_var(Var v) {
  switch (v) {
    case Var::cphi:
      return "c_\\phi";
    case Var::sphi:
      return "s_\\phi";
    case Var::ctheta:
      return "c_\\theta";
    case Var::stheta:
      return "s_\\theta";
    case Var::cpsi:
      return "c_\\psi";
    case Var::spsi:
      return "s_\\psi";
    case Var::sqrt3:
      return "\\sqrt{3}";
    default:
      return var_name(v);
  }
}

/// The Euler angles' (cos, sin) variables and the half-angle tangents t_k = tan(angle_k / 2).
constexpr Var kCos[3] = {Var::cphi, Var::ctheta, Var::cpsi};
constexpr Var kSin[3] = {Var::sphi, Var::stheta, Var::spsi};
const GiNaC::symbol& half_angle_symbol(int k) {
  static const GiNaC::symbol t[3] = {GiNaC::symbol("tphi"), GiNaC::symbol("ttheta"),
                                     GiNaC::symbol("tpsi")};
  return t[k];
}

/// Degree of p as a trigonometric polynomial in angle k: max over terms of e(c_k) + e(s_k).
int trig_degree(const Polynomial& p, int k) {
  int d = 0;
  for (const auto& [m, c] : p.terms()) d = std::max(d, exponent(m, kCos[k]) + exponent(m, kSin[k]));
  return d;
}

/// p * prod_k (1 + t_k^2)^D_k with c_k = (1 - t_k^2) / (1 + t_k^2), s_k = 2 t_k / (1 + t_k^2): a
/// polynomial in the t_k (and the other variables), expanded.
GiNaC::ex half_angle_numerator(const Polynomial& p, const int D[3]) {
  GiNaC::exvector terms;
  for (const auto& [m, c] : p.sorted_terms()) {
    GiNaC::ex t = to_numeric(c);
    for (int v = 0; v < kVarCount; ++v) {
      const Var var = static_cast<Var>(v);
      if (std::find(std::begin(kCos), std::end(kCos), var) != std::end(kCos) ||
          std::find(std::begin(kSin), std::end(kSin), var) != std::end(kSin)) {
        continue;
      }
      if (exponent(m, var) > 0) t *= GiNaC::pow(ginac_symbol(var), exponent(m, var));
    }
    for (int k = 0; k < 3; ++k) {
      const GiNaC::symbol& tk = half_angle_symbol(k);
      const int ec = exponent(m, kCos[k]), es = exponent(m, kSin[k]);
      t *= GiNaC::pow(1 - tk * tk, ec) * GiNaC::pow(2 * tk, es) * GiNaC::pow(1 + tk * tk, D[k] - ec - es);
    }
    terms.push_back(t);
  }
  return GiNaC::ex(GiNaC::add(terms)).expand();
}

/// g / prod_k (1 + t_k^2)^d_k as a trigonometric polynomial: t^n / (1 + t^2)^d =
/// ((1 - c) / 2)^a (s / 2)^b ((1 + c) / 2)^(d - a - b), b = n mod 2, a = (n - b) / 2 (n <= 2d).
/// @throws std::logic_error if some degree of g in t_k exceeds 2 d_k.
Polynomial from_half_angle(const GiNaC::ex& g, const int d[3]) {
  const GiNaC::ex e = g.expand();
  const GiNaC::exvector terms =
      GiNaC::is_a<GiNaC::add>(e) ? GiNaC::exvector(e.begin(), e.end()) : GiNaC::exvector{e};
  Polynomial out;
  const Polynomial half(mpq_class(1, 2));
  for (const GiNaC::ex& term : terms) {
    if (term.is_zero()) continue;
    GiNaC::ex rest = term;
    Polynomial factor(1);
    for (int k = 0; k < 3; ++k) {
      const GiNaC::symbol& tk = half_angle_symbol(k);
      const int n = rest.degree(tk);
      if (n > 2 * d[k]) throw std::logic_error("from_half_angle(): degree exceeds 2 d");
      rest = rest.coeff(tk, n);
      const int b = n % 2, a = (n - b) / 2;
      const Polynomial c = Polynomial::variable(kCos[k]), s = Polynomial::variable(kSin[k]);
      for (int i = 0; i < a; ++i) factor *= (Polynomial(1) - c) * half;
      for (int i = 0; i < b; ++i) factor *= s * half;
      for (int i = 0; i < d[k] - a - b; ++i) factor *= (Polynomial(1) + c) * half;
    }
    out += from_ginac(rest) * factor;
  }
  return out;
}

/// True when the gcd of `numerators` (non-zero) is proven free of every t_k: for each k the other
/// variables are set to integers where the leading coefficient in t_k of the first numerator does
/// not vanish (so the gcd keeps its degree in t_k, being a divisor of it), and the univariate gcd
/// of the specialised numerators is a constant. Fast (univariate gcds); false means "not proven".
bool half_angle_gcd_is_constant(const std::vector<GiNaC::ex>& numerators) {
  const GiNaC::ex others[2] = {ginac_symbol(Var::b), ginac_symbol(Var::r)};
  for (int k = 0; k < 3; ++k) {
    const GiNaC::symbol& tk = half_angle_symbol(k);
    bool proven = false;
    for (int attempt = 0; attempt < 4 && !proven; ++attempt) {
      GiNaC::lst values;
      int v = 2 + attempt;
      for (int j = 0; j < 3; ++j) {
        if (j != k) values.append(half_angle_symbol(j) == v++);
      }
      for (const GiNaC::ex& o : others) values.append(o == 3 * v++);
      const GiNaC::ex first = numerators.front().expand();
      const int degree = first.degree(tk);
      if (first.lcoeff(tk).subs(values).expand().is_zero()) continue;
      GiNaC::ex g = first.subs(values).expand();
      for (std::size_t j = 1; j < numerators.size() && g.degree(tk) > 0; ++j) {
        g = GiNaC::gcd(g, numerators[j].subs(values).expand());
      }
      proven = degree == 0 || g.degree(tk) == 0;
    }
    if (!proven) return false;
  }
  return true;
}

/// The part of the content of `prim` (coefficients `groups` in the main variables) that the
/// gcd in Q[c, s] after s^2 -> 1 - c^2 cannot see: the trigonometric ring is not a UFD
/// (s^2 = (1 - c)(1 + c)), but its image under the half-angle tangents, Q[t][1 / (1 + t^2)], is.
/// Computes G = gcd of the half-angle numerators (without the units 1 + t_k^2), the order m_k of
/// the common zero at t_k = infinity (angle_k = pi), and returns h = G / prod (1 + t_k^2)^d_k
/// with d_k = (deg_k G + m'_k) / 2, m'_k the largest m <= m_k making the sum even, with the
/// quotients q_j (prim's coefficients / h, trigonometric polynomials). Afterwards the
/// quotients have a trivial half-angle gcd and a common zero of order <= 1 at infinity, so no
/// non-unit of the ring divides them all: prim / h is primitive. Returns false when h = 1.
bool trig_ring_content(const std::vector<std::pair<Monomial, Polynomial>>& groups, Polynomial& h,
                       std::vector<Polynomial>& quotients) {
  int D[3];
  for (int k = 0; k < 3; ++k) {
    D[k] = 0;
    for (const auto& [m, c] : groups) D[k] = std::max(D[k], trig_degree(c, k));
  }
  std::vector<GiNaC::ex> numerators;
  for (const auto& [m, c] : groups) numerators.push_back(half_angle_numerator(c, D));
  std::vector<std::size_t> order(numerators.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return numerators[a].nops() < numerators[b].nops();
  });
  std::vector<GiNaC::ex> sorted;
  for (std::size_t i : order) {
    if (!numerators[i].is_zero()) sorted.push_back(numerators[i]);
  }
  GiNaC::ex G = 0;
  if (sorted.empty() || half_angle_gcd_is_constant(sorted)) {
    G = 1;
  } else {
    for (const GiNaC::ex& n : sorted) {
      G = GiNaC::gcd(G, n);
      if (GiNaC::is_a<GiNaC::numeric>(G)) break;
    }
  }
  int g_deg[3], d[3];
  bool trivial = true;
  for (int k = 0; k < 3; ++k) {
    const GiNaC::symbol& tk = half_angle_symbol(k);
    GiNaC::ex q;
    while (!GiNaC::is_a<GiNaC::numeric>(G) && GiNaC::divide(G, 1 + tk * tk, q)) G = q.expand();
    g_deg[k] = GiNaC::is_a<GiNaC::numeric>(G) ? 0 : G.degree(tk);
    int infinity = 1 << 10;
    for (const GiNaC::ex& n : numerators) {
      if (!n.is_zero()) infinity = std::min(infinity, 2 * D[k] - n.degree(tk));
    }
    const int m = (g_deg[k] + infinity) % 2 == 0 ? infinity : infinity - 1;
    d[k] = (g_deg[k] + m) / 2;
    trivial = trivial && d[k] == 0;
  }
  if (trivial) return false;
  if (GiNaC::is_a<GiNaC::numeric>(G)) G = 1;
  h = from_half_angle(G, d);
  int rest[3];
  for (int k = 0; k < 3; ++k) rest[k] = D[k] - d[k];
  quotients.clear();
  for (std::size_t j = 0; j < groups.size(); ++j) {
    GiNaC::ex q;
    if (!GiNaC::divide(numerators[j], G, q)) throw std::logic_error("trig_ring_content(): gcd");
    quotients.push_back(from_half_angle(q, rest));
    if (h * quotients.back() != groups[j].second) {
      throw std::logic_error("trig_ring_content(): h * quotient != coefficient");
    }
  }
  return true;
}

}  // namespace

const GiNaC::symbol& ginac_symbol(Var v) {
  static const std::vector<GiNaC::symbol> symbols = [] {
    std::vector<GiNaC::symbol> s;
    for (int i = 0; i < kVarCount; ++i) s.emplace_back(var_name(static_cast<Var>(i)));
    return s;
  }();
  return symbols[static_cast<std::size_t>(v)];
}

GiNaC::ex to_ginac(const Polynomial& p) {
  GiNaC::exvector terms;
  for (const auto& [m, c] : p.sorted_terms()) {
    GiNaC::ex t = to_numeric(c);
    for (int v = 0; v < kVarCount; ++v) {
      const int e = exponent(m, static_cast<Var>(v));
      if (e > 0) t *= GiNaC::pow(ginac_symbol(static_cast<Var>(v)), e);
    }
    terms.push_back(t);
  }
  return GiNaC::add(terms);
}

Polynomial from_ginac(const GiNaC::ex& e) {
  const GiNaC::ex x = e.expand();
  Polynomial out;
  if (GiNaC::is_a<GiNaC::add>(x)) {
    for (std::size_t i = 0; i < x.nops(); ++i) add_ginac_term(x.op(i), out);
  } else if (!x.is_zero()) {
    add_ginac_term(x, out);
  }
  return out;
}

std::vector<std::pair<Polynomial, int>> factor_polynomial(const Polynomial& p) {
  std::vector<std::pair<Polynomial, int>> out;
  if (p.is_zero()) return {{Polynomial(0), 1}};
  const GiNaC::ex f = GiNaC::factor(to_ginac(p));
  const GiNaC::exvector factors =
      GiNaC::is_a<GiNaC::mul>(f) ? GiNaC::exvector(f.begin(), f.end()) : GiNaC::exvector{f};
  mpq_class constant = 1;
  std::vector<std::pair<Polynomial, int>> rest;
  for (const GiNaC::ex& g : factors) {
    GiNaC::ex base = g;
    int mult = 1;
    if (GiNaC::is_a<GiNaC::power>(g) && GiNaC::is_a<GiNaC::numeric>(g.op(1))) {
      base = g.op(0);
      mult = GiNaC::ex_to<GiNaC::numeric>(g.op(1)).to_int();
    }
    if (GiNaC::is_a<GiNaC::numeric>(base)) {
      mpq_class c = to_mpq(GiNaC::ex_to<GiNaC::numeric>(base));
      for (int k = 0; k < mult; ++k) constant *= c;
      continue;
    }
    // Normalise the factor to coprime integer coefficients (sign as GiNaC gives it); the scale
    // goes into the constant.
    Polynomial f = from_ginac(base);
    mpz_class num_gcd = 0, den_lcm = 1;
    for (const auto& [m, c] : f.terms()) {
      mpz_gcd(num_gcd.get_mpz_t(), num_gcd.get_mpz_t(), c.get_num_mpz_t());
      mpz_lcm(den_lcm.get_mpz_t(), den_lcm.get_mpz_t(), c.get_den_mpz_t());
    }
    mpq_class scale(num_gcd, den_lcm);
    scale.canonicalize();
    f = f * Polynomial(mpq_class(1 / scale));
    for (int k = 0; k < mult; ++k) constant *= scale;
    rest.emplace_back(f, mult);
  }
  // Deterministic order: by size, then by text.
  std::sort(rest.begin(), rest.end(), [](const auto& a, const auto& b) {
    if (a.first.size() != b.first.size()) return a.first.size() < b.first.size();
    return to_cas_text(a.first) < to_cas_text(b.first);
  });
  out.emplace_back(Polynomial(constant), 1);
  out.insert(out.end(), rest.begin(), rest.end());
  return out;
}

ContentSplit split_content(const Polynomial& p, const std::vector<Var>& main) {
  ContentSplit s;
  const auto groups = p.collect(main);
  // Monomial content: the smallest exponent of every other variable over all terms.
  Monomial common = 0;
  for (int v = 0; v < kVarCount; ++v) {
    if (std::find(main.begin(), main.end(), static_cast<Var>(v)) != main.end()) continue;
    int e = 1 << 10;
    for (const auto& [m, c] : p.terms()) e = std::min(e, exponent(m, static_cast<Var>(v)));
    if (!p.is_zero() && e > 0) common += monomial(static_cast<Var>(v), e);
  }
  // Polynomial gcd of the coefficients divided by the monomial content, smallest first; stop as
  // soon as it is a number.
  std::vector<GiNaC::ex> coeffs;
  for (const auto& [m, coeff] : groups) coeffs.push_back(to_ginac(coeff));
  std::sort(coeffs.begin(), coeffs.end(),
            [](const GiNaC::ex& a, const GiNaC::ex& b) { return a.nops() < b.nops(); });
  GiNaC::ex mono = to_ginac([&] {
    Polynomial q;
    q.add_term(common, 1);
    return q;
  }());
  GiNaC::ex g = 0;
  for (const GiNaC::ex& c : coeffs) {
    GiNaC::ex reduced;
    if (!GiNaC::divide(c, mono, reduced)) throw std::logic_error("split_content(): monomial");
    g = GiNaC::gcd(g, reduced);
    if (GiNaC::is_a<GiNaC::numeric>(g)) break;
  }
  if (g.is_zero()) g = 1;
  Polynomial prim;
  if (GiNaC::is_a<GiNaC::numeric>(g)) {
    // Monomial content only: divide exponent-wise, no GiNaC round trip.
    for (const auto& [m, c] : p.terms()) prim.add_term(m - common, c);
    g = mono;
  } else {
    g = (g * mono).expand();
    GiNaC::ex q;
    if (!GiNaC::divide(to_ginac(p), g, q)) {
      throw std::logic_error("split_content(): gcd does not divide the polynomial");
    }
    prim = from_ginac(q);
  }
  // The content over the trigonometric ring that the gcd above cannot see (trig_ring_content).
  if (prim.degree(Var::sqrt3) == 0 && !prim.is_zero()) {
    const auto prim_groups = prim.collect(main);
    Polynomial h;
    std::vector<Polynomial> quotients;
    if (trig_ring_content(prim_groups, h, quotients)) {
      Polynomial rest;
      for (std::size_t j = 0; j < prim_groups.size(); ++j) {
        Polynomial mono;
        mono.add_term(prim_groups[j].first, 1);
        rest += quotients[j] * mono;
      }
      prim = rest;
      g = (g * to_ginac(h)).expand();
    }
    s.trig_primitive = true;
  }
  // Move the primitive part's rational content and sign into the content.
  mpz_class num_gcd = 0, den_lcm = 1;
  for (const auto& [m, c] : prim.terms()) {
    mpz_gcd(num_gcd.get_mpz_t(), num_gcd.get_mpz_t(), c.get_num_mpz_t());
    mpz_lcm(den_lcm.get_mpz_t(), den_lcm.get_mpz_t(), c.get_den_mpz_t());
  }
  mpq_class scale(num_gcd, den_lcm);
  scale.canonicalize();
  const auto sorted = prim.sorted_terms();
  if (!sorted.empty() && sorted.back().second < 0) scale = -scale;
  if (scale == 0) scale = 1;
  s.primitive = prim * Polynomial(mpq_class(1 / scale));
  s.content = from_ginac(g) * Polynomial(scale);
  if (s.content * s.primitive != p) {
    throw std::logic_error("split_content(): content * primitive != p");
  }
  s.content_factors = factor_polynomial(s.content);
  // Irreducibility certificate: rational points on the three unit circles (and rational b, r
  // when the polynomial has them). Only a primitive part proven primitive over the trig ring
  // can be called irreducible (Gauss's lemma in Q[t][1 / (1 + t^2)]).
  if (!s.trig_primitive) {
    s.certificate = "not attempted: the primitive part contains sqrt3";
    return s;
  }
  const int total = s.primitive.total_degree(main);
  const mpq_class points[3][2] = {{mpq_class(3, 5), mpq_class(4, 5)},
                                  {mpq_class(5, 13), mpq_class(12, 13)},
                                  {mpq_class(8, 17), mpq_class(15, 17)}};
  const bool has_b = s.primitive.degree(Var::b) > 0, has_r = s.primitive.degree(Var::r) > 0;
  for (int shift = 0; shift < 3 && !s.primitive_irreducible; ++shift) {
    Polynomial spec = s.primitive;
    std::ostringstream text;
    for (int k = 0; k < 3; ++k) {
      const auto& pt = points[(k + shift) % 3];
      spec = spec.substitute(kCos[k], pt[0]).substitute(kSin[k], pt[1]);
      text << (k ? "; " : "") << var_name(kCos[k]) << "=" << pt[0] << ", " << var_name(kSin[k])
           << "=" << pt[1];
    }
    if (has_b) {
      spec = spec.substitute(Var::b, mpq_class(207, 1000));
      text << "; b=207/1000";
    }
    if (has_r) {
      spec = spec.substitute(Var::r, mpq_class(3 + shift, 10));
      text << "; r=" << mpq_class(3 + shift, 10);
    }
    if (spec.total_degree(main) != total) continue;
    const auto f = factor_polynomial(spec);
    if (f.size() == 2 && f[1].second == 1) {
      s.primitive_irreducible = true;
      s.certificate = "primitive over the trigonometric ring (half-angle gcd 1) and irreducible "
                      "over Q at " + text.str();
    }
  }
  if (!s.primitive_irreducible) {
    s.certificate = "no irreducible specialisation found at the three test points";
  }
  return s;
}

std::string to_cas_text(const Polynomial& p) { return to_cas_text(p, CasDialect::maple); }

std::string to_cas_text(const Polynomial& p, CasDialect dialect) {
  if (p.is_zero()) return "0";
  const bool sympy = dialect == CasDialect::sympy;
  std::ostringstream os;
  bool first = true;
  for (const auto& [m, c] : p.sorted_terms()) {
    os << (first ? "" : " + ");
    if (sympy && c.get_den() != 1) {
      os << "Rational(" << c.get_num().get_str() << ", " << c.get_den().get_str() << ")";
    } else {
      os << "(" << c.get_str() << ")";
    }
    if (m != 0) {
      std::string mono = monomial_text(m);
      if (sympy) {
        for (std::size_t i = mono.find('^'); i != std::string::npos; i = mono.find('^', i)) {
          mono.replace(i, 1, "**");
        }
      }
      os << "*" << mono;
    }
    first = false;
  }
  return os.str();
}

std::string to_latex(const Polynomial& p) {
  if (p.is_zero()) return "0";
  std::ostringstream os;
  bool first = true;
  for (const auto& [m, c] : p.sorted_terms()) {
    const mpq_class a = abs(c);
    os << (c < 0 ? (first ? "-" : " - ") : (first ? "" : " + "));
    const bool unit = a == 1 && m != 0;
    std::string factors;
    if (!unit) {
      factors = a.get_den() == 1 ? a.get_num().get_str()
                                 : "\\frac{" + a.get_num().get_str() + "}{" + a.get_den().get_str() + "}";
    }
    for (int v = 0; v < kVarCount; ++v) {
      const int e = exponent(m, static_cast<Var>(v));
      if (e == 0) continue;
      factors += (factors.empty() ? "" : " ") + latex_var(static_cast<Var>(v));
      if (e > 1) factors += "^{" + std::to_string(e) + "}";
    }
    os << factors;
    first = false;
  }
  return os.str();
}

}  // namespace pmloci::symbolic
