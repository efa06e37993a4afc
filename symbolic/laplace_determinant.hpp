#pragma once
/// \file laplace_determinant.hpp
/// Determinant of a small square matrix over any commutative ring by Laplace expansion along the
/// rows with memoised minors: the minor of the first k rows on each column subset is computed
/// once (2^n subsets, at most n products each) and zero entries are skipped, which suits the
/// sparse Plücker matrices of the actuated lines (no division, so it works over polynomials).

#include <cstddef>
#include <unordered_map>
#include <vector>

namespace pmloci::symbolic {

/// det(a) for an n x n matrix given by rows (n <= 16). `is_zero(entry)` tells which entries to
/// skip. Ring needs +, -, * and construction from int.
template <class Ring, class IsZero>
Ring laplace_determinant(const std::vector<std::vector<Ring>>& a, IsZero is_zero) {
  const std::size_t n = a.size();
  std::unordered_map<unsigned, Ring> minors{{0u, Ring(1)}};
  for (std::size_t k = 0; k < n; ++k) {
    std::unordered_map<unsigned, Ring> next;
    for (const auto& [mask, minor] : minors) {
      if (is_zero(minor)) continue;
      for (std::size_t j = 0; j < n; ++j) {
        const unsigned bit = 1u << j;
        if ((mask & bit) != 0u || is_zero(a[k][j])) continue;
        // Inserting column j after the chosen columns adds one inversion per chosen column > j.
        const bool negative = (__builtin_popcount(mask >> j) & 1) != 0;
        Ring& slot = next[mask | bit];
        if (negative) {
          slot = slot - a[k][j] * minor;
        } else {
          slot = slot + a[k][j] * minor;
        }
      }
    }
    minors.swap(next);
  }
  const auto it = minors.find((1u << n) - 1u);
  return it == minors.end() ? Ring(0) : it->second;
}

}  // namespace pmloci::symbolic
