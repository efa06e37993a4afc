#include "geometry/exact/detail/rational_conversions.hpp"

#include <mpfr.h>

namespace pmloci::geometry::exact::detail {

double nearest_double(const CGAL::Gmpq& q) {
  mpfr_t x;
  mpfr_init2(x, 53);
  mpfr_set_q(x, q.mpq(), MPFR_RNDN);
  const double r = mpfr_get_d(x, MPFR_RNDN);
  mpfr_clear(x);
  return r;
}

void make_coprime_integers(std::vector<CGAL::Gmpq>& v) {
  mpz_t lcm, gcd, t;
  mpz_init_set_ui(lcm, 1);
  mpz_init_set_ui(gcd, 0);
  mpz_init(t);
  for (const CGAL::Gmpq& q : v) mpz_lcm(lcm, lcm, mpq_denref(q.mpq()));
  for (const CGAL::Gmpq& q : v) {
    // numerator * (lcm / denominator)
    mpz_divexact(t, lcm, mpq_denref(q.mpq()));
    mpz_mul(t, t, mpq_numref(q.mpq()));
    mpz_gcd(gcd, gcd, t);
  }
  if (mpz_sgn(gcd) != 0) {
    for (CGAL::Gmpq& q : v) {
      mpz_divexact(t, lcm, mpq_denref(q.mpq()));
      mpz_mul(t, t, mpq_numref(q.mpq()));
      mpz_divexact(t, t, gcd);
      q = CGAL::Gmpq(CGAL::Gmpz(t));
    }
  }
  mpz_clear(lcm);
  mpz_clear(gcd);
  mpz_clear(t);
}

Line6<CGAL::Gmpz> primitive_integer_line(const Line6<CGAL::Gmpq>& v) {
  std::vector<CGAL::Gmpq> w(v.begin(), v.end());
  make_coprime_integers(w);
  Line6<CGAL::Gmpz> r;
  for (std::size_t i = 0; i < 6; ++i) r[i] = w[i].numerator();
  return r;
}

bool is_square(const CGAL::Gmpz& n, CGAL::Gmpz* root) {
  if (mpz_sgn(n.mpz()) < 0 || mpz_perfect_square_p(n.mpz()) == 0) return false;
  if (root != nullptr) {
    CGAL::Gmpz r;
    mpz_sqrt(r.mpz(), n.mpz());
    *root = r;
  }
  return true;
}

}  // namespace pmloci::geometry::exact::detail
