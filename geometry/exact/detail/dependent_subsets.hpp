#pragma once
/// \file dependent_subsets.hpp
/// Independence of every subset of up to 6 exact 6-vectors and their minimal dependent subsets
/// (the circuits of the matroid), by fraction-free elimination cached over the subset lattice:
/// subset S = T + {e} (e the highest index) is reduced from T's echelon form with one more row.
/// Internal to geometry/exact; T is CGAL::Gmpz or RadicalNumber.

#include <CGAL/Gmpz.h>

#include <algorithm>
#include <array>
#include <bitset>
#include <utility>
#include <vector>

#include "geometry/exact/detail/line_algebra.hpp"
#include "geometry/exact/detail/radical_number.hpp"

namespace pmloci::geometry::exact::detail {

/// Divides an integer 6-vector by the gcd of its entries.
inline void make_primitive(Line6<CGAL::Gmpz>& v) {
  mpz_class g = 0;
  for (const CGAL::Gmpz& x : v) mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), x.mpz());
  if (mpz_cmp_ui(g.get_mpz_t(), 1) <= 0) return;
  for (CGAL::Gmpz& x : v) {
    CGAL::Gmpz q;
    mpz_divexact(q.mpz(), x.mpz(), g.get_mpz_t());
    x = q;
  }
}

/// Divides a 6-vector of radical numbers by the gcd of all its integer coefficients.
inline void make_primitive(Line6<RadicalNumber>& v) {
  mpz_class g = 0;
  for (const RadicalNumber& x : v) x.fold_gcd(g);
  if (mpz_cmp_ui(g.get_mpz_t(), 1) <= 0) return;
  for (RadicalNumber& x : v) x.divide_exact(g);
}

/// Independence of the subsets of n <= 6 vectors, indexed by bitmask (bit i = vector i).
struct SubsetStructure {
  int count = 0;
  std::vector<bool> independent;
  /// Minimal dependent subsets, as bitmasks in increasing order.
  std::vector<unsigned> circuits;

  /// Rank of the vectors of `mask`: the size of its largest independent subset.
  int rank(unsigned mask) const {
    int best = 0;
    for (unsigned sub = mask;; sub = (sub - 1) & mask) {
      if (independent[sub]) best = std::max(best, static_cast<int>(std::bitset<8>(sub).count()));
      if (sub == 0) break;
    }
    return best;
  }
};

template <class T>
struct EchelonRow {
  Line6<T> v;
  int pivot = 0;
};

/// Reduces v against the rows (sorted by pivot, each zero before its pivot); returns the pivot
/// of the remainder, or -1 if v is in their span.
template <class T>
int reduce(Line6<T>& v, const std::vector<EchelonRow<T>>& rows) {
  for (const EchelonRow<T>& r : rows) {
    const std::size_t c = static_cast<std::size_t>(r.pivot);
    if (is_zero(v[c])) continue;
    const T a = r.v[c], b = v[c];
    for (std::size_t j = 0; j < 6; ++j) {
      if (j < c) {
        v[j] = a * v[j];
      } else {
        v[j] = a * v[j] - b * r.v[j];
      }
    }
    make_primitive(v);
  }
  for (int j = 0; j < 6; ++j) {
    if (!is_zero(v[static_cast<std::size_t>(j)])) return j;
  }
  return -1;
}

/// Independence of every subset of `rows` (at most 6) and the minimal dependent subsets.
template <class T>
SubsetStructure subset_structure(const std::vector<Line6<T>>& rows) {
  const int n = static_cast<int>(rows.size());
  const unsigned full = 1u << n;
  SubsetStructure s;
  s.count = n;
  s.independent.assign(full, false);
  s.independent[0] = true;
  std::vector<std::vector<EchelonRow<T>>> echelon(full);
  for (unsigned mask = 1; mask < full; ++mask) {
    int top = 0;
    while ((mask >> (top + 1)) != 0) ++top;
    const unsigned rest = mask & ~(1u << top);
    if (!s.independent[rest])
      continue;  // contains a dependent subset: neither independent nor minimal
    Line6<T> v = rows[static_cast<std::size_t>(top)];
    const int pivot = reduce(v, echelon[rest]);
    if (pivot >= 0) {
      s.independent[mask] = true;
      std::vector<EchelonRow<T>> e = echelon[rest];
      auto at = e.begin();
      while (at != e.end() && at->pivot < pivot) ++at;
      e.insert(at, EchelonRow<T>{v, pivot});
      echelon[mask] = std::move(e);
    } else {
      bool minimal = true;
      for (int i = 0; i < n && minimal; ++i) {
        if ((mask >> i & 1u) != 0) minimal = s.independent[mask & ~(1u << i)];
      }
      if (minimal) s.circuits.push_back(mask);
    }
  }
  return s;
}

/// Rank of a small matrix (rows of equal length) by fraction-free elimination; zero tests exact.
template <class T, std::size_t C>
int matrix_rank(std::vector<std::array<T, C>> m) {
  int rank = 0;
  for (std::size_t col = 0; col < C && rank < static_cast<int>(m.size()); ++col) {
    std::size_t r = static_cast<std::size_t>(rank), p = r;
    while (p < m.size() && is_zero(m[p][col])) ++p;
    if (p == m.size()) continue;
    std::swap(m[r], m[p]);
    for (std::size_t i = r + 1; i < m.size(); ++i) {
      if (is_zero(m[i][col])) continue;
      const T a = m[r][col], b = m[i][col];
      for (std::size_t j = 0; j < C; ++j) m[i][j] = a * m[i][j] - b * m[r][j];
    }
    ++rank;
  }
  return rank;
}

/// Determinant by Laplace expansion along the rows with the minors of the bottom rows memoised
/// by column bitmask: the minor on the bottom k rows and columns S is
/// sum_{j in S} (-1)^{position of j in S} a[N-k][j] minor(bottom k-1 rows, S \ {j}).
/// Evaluated forwards, level by level, from the non-zero minors only, and skipping the entries
/// that are exactly zero, so a sparse matrix costs far fewer than the N 2^(N-1) products of a
/// dense one (192 for N = 6). T needs +, -, *, T(0), T(1); `zero(x)` tells whether x is exactly
/// zero.
template <class T, std::size_t N, class ZeroTest>
T laplace_determinant(const std::array<std::array<T, N>, N>& a, ZeroTest zero) {
  static_assert(N >= 1 && N <= 6, "laplace_determinant: 1 <= N <= 6");
  constexpr unsigned kFull = (1u << N) - 1;
  std::array<T, (1u << N)> minor;
  std::array<unsigned, 20> level{}, next{};  // masks with non-zero minors; C(6, 3) = 20 at most
  std::size_t level_size = 1, next_size = 0;
  std::array<bool, (1u << N)> present{};
  minor[0] = T(1);
  level[0] = 0;
  for (std::size_t k = 1; k <= N; ++k) {
    const std::array<T, N>& row = a[N - k];
    next_size = 0;
    for (std::size_t m = 0; m < level_size; ++m) {
      const unsigned sub = level[m];
      if (zero(minor[sub])) continue;
      for (std::size_t j = 0; j < N; ++j) {
        const unsigned bit = 1u << j;
        if ((sub & bit) != 0 || zero(row[j])) continue;
        const unsigned target = sub | bit;
        const bool odd = (std::bitset<8>(sub & (bit - 1)).count() & 1u) != 0;
        const T term = row[j] * minor[sub];
        if (!present[target]) {
          present[target] = true;
          minor[target] = odd ? T(0) - term : term;
          next[next_size++] = target;
        } else if (odd) {
          minor[target] -= term;
        } else {
          minor[target] += term;
        }
      }
    }
    std::swap(level, next);
    level_size = next_size;
  }
  return present[kFull] ? minor[kFull] : T(0);
}

}  // namespace pmloci::geometry::exact::detail
