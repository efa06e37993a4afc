#pragma once
/// \file ginac_bridge.hpp
/// GiNaC side of the derivations: conversion of exact polynomials to GiNaC expressions and back,
/// exact factorisation (content, primitive part, irreducible factors) and the irreducibility
/// certificate by specialisation.

#include <string>
#include <utility>
#include <vector>

#include <ginac/ginac.h>

#include "symbolic/polynomial.hpp"

namespace pmloci::symbolic {

/// The GiNaC symbol of each variable (created once).
const GiNaC::symbol& ginac_symbol(Var v);
/// Polynomial -> expanded GiNaC expression.
GiNaC::ex to_ginac(const Polynomial& p);
/// Expanded polynomial GiNaC expression in the variables' symbols with rational coefficients ->
/// Polynomial (normal form). @throws std::invalid_argument for anything else.
Polynomial from_ginac(const GiNaC::ex& e);

/// Irreducible factors over Q of a polynomial with their multiplicities; the first entry is the
/// rational constant (multiplicity 1). Their product equals p exactly.
std::vector<std::pair<Polynomial, int>> factor_polynomial(const Polynomial& p);

/// p = content * primitive, where content is the gcd of the coefficients of p as a polynomial in
/// `main` (it is free of those variables) and primitive is the rest.
struct ContentSplit {
  Polynomial content;
  Polynomial primitive;
  std::vector<std::pair<Polynomial, int>> content_factors;  ///< factor_polynomial(content)
  /// True when the content was computed over the trigonometric ring (c_k^2 + s_k^2 = 1): the
  /// gcd in Q[c, s] completed by the gcd of the half-angle images in Q[t_phi, t_theta, t_psi]
  /// (with the common zeros at angle = pi), so that no non-unit of the ring divides every
  /// coefficient of the primitive part. False when the polynomial contains sqrt3.
  bool trig_primitive = false;
  /// True when the primitive part is proven irreducible: it is primitive over the trig ring
  /// (trig_primitive) and has a specialisation at rational values that is irreducible over Q
  /// with the same total degree in `main` (a factorisation over the fraction field would
  /// survive it; Gauss's lemma in the UFD Q[t][1 / (1 + t^2)] gives the ring).
  bool primitive_irreducible = false;
  /// The specialisation used, as text.
  std::string certificate;
};
ContentSplit split_content(const Polynomial& p, const std::vector<Var>& main);

/// Polynomial as plain text readable by Maple and Mathematica ((3/8)*x^2*cphi).
std::string to_cas_text(const Polynomial& p);
/// The computer algebra systems `pmloci derive` writes for.
enum class CasDialect { maple, mathematica, sympy };
/// Polynomial as text that parses in that system as written: Maple and Mathematica
/// (3/8)*x^2*cphi, SymPy Rational(3, 8)*x**2*cphi (exact rationals, not Python floats).
std::string to_cas_text(const Polynomial& p, CasDialect dialect);
/// Polynomial as LaTeX (c_\phi for cphi, \sqrt{3} for sqrt3), terms in deterministic order.
std::string to_latex(const Polynomial& p);

}  // namespace pmloci::symbolic
