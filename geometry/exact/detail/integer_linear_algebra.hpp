#pragma once
/// \file integer_linear_algebra.hpp
/// Exact linear algebra on integer 6-vectors (Plücker coordinates scaled to coprime integers):
/// Bareiss rank with a basis of input rows, and the reciprocal space of a span. Internal to
/// geometry/exact.

#include <CGAL/Gmpz.h>

#include <vector>

#include "geometry/exact/detail/line_algebra.hpp"

namespace pmloci::geometry::exact::detail {

/// Rank of the rows by Bareiss fraction-free elimination with row pivoting (each division by
/// the previous pivot is exact). If `basis` is given it receives the indices (increasing) of
/// rows forming a basis of their span: the pivot rows.
int bareiss_rank(std::vector<Line6<CGAL::Gmpz>> rows, std::vector<int>* basis);

/// The reciprocal space span^perp = { y : Omega(v, y) = 0 for every row v } of independent
/// rows, as coprime integer vectors: J ker(B) with J the swap of the direction and moment halves
/// (Omega(x, y) = x^T J y). Dimension 6 - rows.size().
std::vector<Line6<CGAL::Gmpz>> reciprocal_space(const std::vector<Line6<CGAL::Gmpz>>& rows);

}  // namespace pmloci::geometry::exact::detail
