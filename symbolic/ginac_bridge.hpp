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
  /// True when the primitive part is proven irreducible over the field of rational functions
  /// of the remaining variables: it has a specialisation at rational values that is irreducible
  /// over Q with the same total degree in `main` (a factorisation would survive it).
  bool primitive_irreducible = false;
  /// The specialisation used, as text.
  std::string certificate;
};
ContentSplit split_content(const Polynomial& p, const std::vector<Var>& main);

/// Polynomial as plain text readable by Maple, Mathematica and SymPy (x^2*cphi*(3/8)).
std::string to_cas_text(const Polynomial& p);
/// Polynomial as LaTeX (c_\phi for cphi, \sqrt{3} for sqrt3), terms in deterministic order.
std::string to_latex(const Polynomial& p);

}  // namespace pmloci::symbolic
