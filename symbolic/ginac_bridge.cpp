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
    rest.emplace_back(from_ginac(base), mult);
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
  // Irreducibility certificate: rational points on the three unit circles and rational b, r.
  const int total = s.primitive.total_degree(main);
  const mpq_class points[3][2] = {{mpq_class(3, 5), mpq_class(4, 5)},
                                  {mpq_class(5, 13), mpq_class(12, 13)},
                                  {mpq_class(8, 17), mpq_class(15, 17)}};
  if (s.primitive.degree(Var::sqrt3) > 0) {
    s.certificate = "not attempted: the primitive part contains sqrt3";
    return s;
  }
  for (int shift = 0; shift < 3 && !s.primitive_irreducible; ++shift) {
    Polynomial spec = s.primitive;
    const Var cs[3][2] = {{Var::cphi, Var::sphi}, {Var::ctheta, Var::stheta}, {Var::cpsi, Var::spsi}};
    std::ostringstream text;
    for (int k = 0; k < 3; ++k) {
      const auto& pt = points[(k + shift) % 3];
      spec = spec.substitute(cs[k][0], pt[0]).substitute(cs[k][1], pt[1]);
      text << var_name(cs[k][0]) << "=" << pt[0] << ", " << var_name(cs[k][1]) << "=" << pt[1] << "; ";
    }
    spec = spec.substitute(Var::b, mpq_class(207, 1000)).substitute(Var::r, mpq_class(3 + shift, 10));
    text << "b=207/1000, r=" << mpq_class(3 + shift, 10);
    if (spec.total_degree(main) != total) continue;
    const auto f = factor_polynomial(spec);
    if (f.size() == 2 && f[1].second == 1) {
      s.primitive_irreducible = true;
      s.certificate = "irreducible over Q at " + text.str();
    }
  }
  if (!s.primitive_irreducible && s.certificate.empty()) {
    s.certificate = "no irreducible specialisation found at the three test points";
  }
  return s;
}

std::string to_cas_text(const Polynomial& p) {
  if (p.is_zero()) return "0";
  std::ostringstream os;
  bool first = true;
  for (const auto& [m, c] : p.sorted_terms()) {
    os << (first ? "" : " + ") << "(" << c.get_str() << ")";
    if (m != 0) os << "*" << monomial_text(m);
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
