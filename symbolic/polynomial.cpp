#include "symbolic/polynomial.hpp"

#include <algorithm>
#include <stdexcept>

namespace pmloci::symbolic {

namespace {

constexpr std::pair<Var, Var> kTrigPairs[3] = {
    {Var::sphi, Var::cphi}, {Var::stheta, Var::ctheta}, {Var::spsi, Var::cpsi}};

}  // namespace

const char* var_name(Var v) {
  static const char* const names[kVarCount] = {"x",     "y",      "z",    "cphi",
                                               "sphi",  "ctheta", "stheta", "cpsi",
                                               "spsi",  "b",      "r",    "sqrt3"};
  return names[static_cast<int>(v)];
}

Polynomial::Polynomial(int c) {
  if (c != 0) terms_.emplace(0, mpq_class(c));
}

Polynomial::Polynomial(double c) {
  if (c != 0.0) terms_.emplace(0, mpq_class(c));
}

Polynomial::Polynomial(const mpq_class& c) {
  if (c != 0) terms_.emplace(0, c);
}

Polynomial Polynomial::variable(Var v) {
  Polynomial p;
  p.terms_.emplace(monomial(v), mpq_class(1));
  return p;
}

void Polynomial::add_term(Monomial m, const mpq_class& c) {
  if (c == 0) return;
  auto [it, inserted] = terms_.emplace(m, c);
  if (!inserted) {
    it->second += c;
    if (it->second == 0) terms_.erase(it);
  }
}

void Polynomial::add_reduced(Monomial m, const mpq_class& c) {
  for (const auto& [s, co] : kTrigPairs) {
    if (exponent(m, s) >= 2) {  // s^2 = 1 - c^2
      const Monomial base = m - monomial(s, 2);
      add_reduced(base, c);
      add_reduced(base + monomial(co, 2), -c);
      return;
    }
  }
  if (exponent(m, Var::sqrt3) >= 2) {
    add_reduced(m - monomial(Var::sqrt3, 2), 3 * c);
    return;
  }
  add_term(m, c);
}

Polynomial& Polynomial::operator+=(const Polynomial& o) {
  for (const auto& [m, c] : o.terms_) add_term(m, c);
  return *this;
}

Polynomial& Polynomial::operator-=(const Polynomial& o) {
  for (const auto& [m, c] : o.terms_) add_term(m, -c);
  return *this;
}

Polynomial operator*(const Polynomial& a, const Polynomial& b) {
  Polynomial out;
  if (a.terms_.empty() || b.terms_.empty()) return out;
  out.terms_.reserve(a.terms_.size() * b.terms_.size() / 2 + 1);
  mpq_class prod;
  for (const auto& [ma, ca] : a.terms_) {
    for (const auto& [mb, cb] : b.terms_) {
      const Monomial m = ma + mb;  // fields stay < 32: every input degree is <= 15 (below)
      prod = ca * cb;
      out.add_reduced(m, prod);
    }
  }
  // Keep every 5-bit exponent field far from overflowing in the next product.
  for (const auto& term : out.terms_) {
    for (int v = 0; v < kVarCount; ++v) {
      if (exponent(term.first, static_cast<Var>(v)) > 15) {
        throw std::overflow_error("Polynomial: degree > 15 in " +
                                  std::string(var_name(static_cast<Var>(v))));
      }
    }
  }
  return out;
}

Polynomial& Polynomial::operator*=(const Polynomial& o) { return *this = *this * o; }

Polynomial operator-(Polynomial a) {
  for (auto& [m, c] : a.terms_) c = -c;
  return a;
}

Polynomial operator/(Polynomial a, int d) {
  for (auto& [m, c] : a.terms_) c /= d;
  return a;
}

bool Polynomial::operator==(const Polynomial& o) const {
  if (terms_.size() != o.terms_.size()) return false;
  for (const auto& [m, c] : terms_) {
    auto it = o.terms_.find(m);
    if (it == o.terms_.end() || it->second != c) return false;
  }
  return true;
}

std::vector<std::pair<Monomial, mpq_class>> Polynomial::sorted_terms() const {
  std::vector<std::pair<Monomial, mpq_class>> v(terms_.begin(), terms_.end());
  std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  return v;
}

int Polynomial::degree(Var v) const {
  int d = 0;
  for (const auto& [m, c] : terms_) d = std::max(d, exponent(m, v));
  return d;
}

int Polynomial::total_degree(const std::vector<Var>& vars) const {
  int d = 0;
  for (const auto& [m, c] : terms_) {
    int t = 0;
    for (Var v : vars) t += exponent(m, v);
    d = std::max(d, t);
  }
  return d;
}

Polynomial Polynomial::substitute(Var v, const mpq_class& value) const {
  Polynomial out;
  for (const auto& [m, c] : terms_) {
    const int e = exponent(m, v);
    mpq_class f = c;
    for (int k = 0; k < e; ++k) f *= value;
    out.add_term(m - monomial(v, e), f);
  }
  return out;
}

Polynomial Polynomial::substitute(Var v, const Polynomial& p) const {
  Polynomial out;
  std::vector<Polynomial> powers{Polynomial(1)};
  for (const auto& [m, c] : terms_) {
    const int e = exponent(m, v);
    while (static_cast<int>(powers.size()) <= e) powers.push_back(powers.back() * p);
    Polynomial t;
    t.terms_.emplace(m - monomial(v, e), c);
    out += t * powers[static_cast<std::size_t>(e)];
  }
  return out;
}

std::vector<std::pair<Monomial, Polynomial>> Polynomial::collect(
    const std::vector<Var>& vars) const {
  Monomial mask = 0;
  for (Var v : vars) mask |= monomial(v, 31);
  std::unordered_map<Monomial, Polynomial> groups;
  for (const auto& [m, c] : terms_) groups[m & mask].add_term(m & ~mask, c);
  std::vector<std::pair<Monomial, Polynomial>> out(groups.begin(), groups.end());
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  return out;
}

double Polynomial::evaluate(const std::array<double, kVarCount>& values) const {
  double sum = 0.0;
  for (const auto& [m, c] : terms_) {
    double t = c.get_d();
    for (int v = 0; v < kVarCount; ++v) {
      for (int k = exponent(m, static_cast<Var>(v)); k > 0; --k) t *= values[static_cast<std::size_t>(v)];
    }
    sum += t;
  }
  return sum;
}

std::string monomial_text(Monomial m) {
  std::string s;
  for (int v = 0; v < kVarCount; ++v) {
    const int e = exponent(m, static_cast<Var>(v));
    if (e == 0) continue;
    if (!s.empty()) s += "*";
    s += var_name(static_cast<Var>(v));
    if (e > 1) s += "^" + std::to_string(e);
  }
  return s.empty() ? "1" : s;
}

}  // namespace pmloci::symbolic
