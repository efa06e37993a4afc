#include "geometry/exact/detail/integer_linear_algebra.hpp"

#include <CGAL/Gmpq.h>

#include <algorithm>
#include <numeric>
#include <utility>

#include "geometry/check.hpp"
#include "geometry/exact/detail/rational_conversions.hpp"

namespace pmloci::geometry::exact::detail {

int bareiss_rank(std::vector<Line6<CGAL::Gmpz>> m, std::vector<int>* basis) {
  const std::size_t n = m.size();
  std::vector<int> index(n);
  std::iota(index.begin(), index.end(), 0);
  CGAL::Gmpz previous(1), t;
  std::size_t r = 0;
  for (std::size_t col = 0; col < 6 && r < n; ++col) {
    std::size_t p = r;
    while (p < n && is_zero(m[p][col])) ++p;
    if (p == n) continue;
    std::swap(m[r], m[p]);
    std::swap(index[r], index[p]);
    for (std::size_t i = r + 1; i < n; ++i) {
      for (std::size_t j = col + 1; j < 6; ++j) {
        t = m[r][col] * m[i][j] - m[i][col] * m[r][j];
        PMLOCI_ASSERT(mpz_divisible_p(t.mpz(), previous.mpz()) != 0);
        CGAL::Gmpz q;
        mpz_divexact(q.mpz(), t.mpz(), previous.mpz());
        m[i][j] = q;
      }
      m[i][col] = CGAL::Gmpz(0);
    }
    previous = m[r][col];
    ++r;
  }
  if (basis != nullptr) {
    basis->assign(index.begin(), index.begin() + static_cast<std::ptrdiff_t>(r));
    std::sort(basis->begin(), basis->end());
  }
  return static_cast<int>(r);
}

std::vector<Line6<CGAL::Gmpz>> reciprocal_space(const std::vector<Line6<CGAL::Gmpz>>& rows) {
  using Q = CGAL::Gmpq;
  // Reduced row echelon form over the rationals.
  std::vector<std::array<Q, 6>> a;
  for (const Line6<CGAL::Gmpz>& row : rows) a.push_back(to_rational(row));
  std::vector<int> pivot_col;
  std::size_t r = 0;
  for (std::size_t col = 0; col < 6 && r < a.size(); ++col) {
    std::size_t p = r;
    while (p < a.size() && is_zero(a[p][col])) ++p;
    if (p == a.size()) continue;
    std::swap(a[r], a[p]);
    const Q inv = Q(1) / a[r][col];
    for (Q& x : a[r]) x *= inv;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (i == r || is_zero(a[i][col])) continue;
      const Q f = a[i][col];
      for (std::size_t j = 0; j < 6; ++j) a[i][j] -= f * a[r][j];
    }
    pivot_col.push_back(static_cast<int>(col));
    ++r;
  }
  std::vector<Line6<CGAL::Gmpz>> result;
  for (int free = 0; free < 6; ++free) {
    if (std::find(pivot_col.begin(), pivot_col.end(), free) != pivot_col.end()) continue;
    Line6<Q> z;
    for (Q& x : z) x = 0;
    z[static_cast<std::size_t>(free)] = 1;
    for (std::size_t k = 0; k < pivot_col.size(); ++k) {
      z[static_cast<std::size_t>(pivot_col[k])] = -a[k][static_cast<std::size_t>(free)];
    }
    // y = J z: swap the direction and moment halves.
    const Line6<Q> y{z[3], z[4], z[5], z[0], z[1], z[2]};
    result.push_back(primitive_integer_line(y));
  }
  return result;
}

}  // namespace pmloci::geometry::exact::detail
