#pragma once
/// \file emit_cpp.hpp
/// The one deterministic emitter: C++ kernels from exact polynomials (STYLE.md section 3).
///
/// For a polynomial in "main" variables (x, y, z) whose coefficients are polynomials in
/// parameters (b, r, cos/sin of the Euler angles), the emitter writes
///   template <class Scalar> Scalar NAME(params..., mains...)
/// that evaluates: (1) the parameter monomials once each, as a product tree in ascending order
/// of the packed exponent vector (t3 = t1 * cphi ...) - the shared common subexpressions;
/// (2) each main-monomial coefficient as a sum of exact rational constants Scalar(p) / Scalar(q)
/// times those monomials, terms in sorted order; (3) the main polynomial by nested Horner in
/// x, then y, then z. Nothing depends on hashes or symbol serials, so equal input gives
/// byte-identical output; one kernel runs in double, intervals and exact rationals.
/// It also writes NAME_coefficients(params..., Scalar* c) and the exponent table NAME_monomials.

#include <string>
#include <vector>

#include "symbolic/polynomial.hpp"

namespace pmloci::symbolic {

struct KernelSpec {
  std::string name;
  std::string doc;          ///< doc comment lines (without //)
  Polynomial polynomial;
  std::vector<Var> params;  ///< argument order of the parameters
  std::vector<Var> mains;   ///< Horner variables, outermost first
};

/// C++ source of one kernel (the two functions and the table), see the file comment.
std::string emit_cpp_kernel(const KernelSpec& spec);

/// A whole generated header: banner, includes, namespace and kernels.
std::string emit_cpp_header(const std::string& generator, const std::string& derivation,
                            const std::string& name_space, const std::vector<KernelSpec>& kernels);

/// Rational constant as a C++ Scalar expression: Scalar(p) or Scalar(p) / Scalar(q) with int
/// literals; integers beyond 9 digits are built exactly from 9-digit limbs.
std::string cpp_rational(const mpq_class& q);

}  // namespace pmloci::symbolic
