#pragma once
/// \file eigen_scalar.hpp
/// Eigen::NumTraits for the exact Polynomial ring, so that the templated geometry
/// (orientation.hpp, actuated_line_basis.hpp) runs on polynomials.

#include <Eigen/Core>

#include "symbolic/polynomial.hpp"

namespace Eigen {
template <>
struct NumTraits<pmloci::symbolic::Polynomial>
    : GenericNumTraits<pmloci::symbolic::Polynomial> {
  using Real = pmloci::symbolic::Polynomial;
  using NonInteger = pmloci::symbolic::Polynomial;
  using Nested = pmloci::symbolic::Polynomial;
  using Literal = pmloci::symbolic::Polynomial;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1,
    AddCost = 3,
    MulCost = 3
  };
};
}  // namespace Eigen
