#include "geometry/exact/exact_line.hpp"

#include <array>
#include <vector>

#include "geometry/actuated_line_basis.hpp"
#include "geometry/check.hpp"
#include "geometry/exact/detail/line_algebra.hpp"
#include "geometry/exact/detail/rational_conversions.hpp"

namespace pmloci::geometry::exact {

namespace d = detail;

ExactVector3 ExactPoint::cartesian() const {
  PMLOCI_CHECK_ARG(w != 0, "the point is at infinity");
  return ExactVector3(xyz[0] / w, xyz[1] / w, xyz[2] / w);
}

ExactVector3 to_exact(const Eigen::Vector3d& v) {
  return ExactVector3(Rational(v[0]), Rational(v[1]), Rational(v[2]));
}

ExactMatrix3 to_exact(const Eigen::Matrix3d& m) {
  ExactMatrix3 r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r(i, j) = Rational(m(i, j));
  }
  return r;
}

double to_double(const Rational& q) { return d::nearest_double(q); }

PluckerLine to_double(const ExactLine& line) {
  PluckerLine l;
  for (int i = 0; i < 3; ++i) {
    l.direction[i] = to_double(line.direction[i]);
    l.moment[i] = to_double(line.moment[i]);
  }
  return l;
}

ExactLine line_through_points(const ExactPoint& a, const ExactPoint& b) {
  const ExactLine l = d::to_exact_line(d::join_points(d::to_point4(a), d::to_point4(b)));
  PMLOCI_CHECK_ARG(!d::all_zero(d::to_line6(l)), "the two points coincide (or one is not a point)");
  return l;
}

ExactLine line_through_points(const ExactVector3& a, const ExactVector3& b) {
  return line_through_points(ExactPoint::finite(a), ExactPoint::finite(b));
}

ExactLine line_through(const ExactVector3& a, const ExactVector3& direction) {
  PMLOCI_CHECK_ARG(direction != ExactVector3::Zero(), "the direction must be non-zero");
  return ExactLine::through(a, direction);
}

Rational reciprocal_product(const ExactLine& a, const ExactLine& b) { return a.reciprocal(b); }

bool is_line(const ExactLine& l) { return !d::all_zero(d::to_line6(l)) && l.klein() == 0; }

bool same_line(const ExactLine& a, const ExactLine& b) {
  const d::Line6<Rational> x = d::to_line6(a), y = d::to_line6(b);
  return !d::all_zero(x) && !d::all_zero(y) && d::proportional(x, y);
}

bool same_point(const ExactPoint& a, const ExactPoint& b) {
  const std::array<Rational, 4> x{a.xyz[0], a.xyz[1], a.xyz[2], a.w};
  const std::array<Rational, 4> y{b.xyz[0], b.xyz[1], b.xyz[2], b.w};
  return !d::all_zero(x) && !d::all_zero(y) && d::proportional(x, y);
}

bool same_plane(const ExactPlane& a, const ExactPlane& b) {
  const std::array<Rational, 4> x{a.normal[0], a.normal[1], a.normal[2], a.offset};
  const std::array<Rational, 4> y{b.normal[0], b.normal[1], b.normal[2], b.offset};
  return !d::all_zero(x) && !d::all_zero(y) && d::proportional(x, y);
}

bool lines_meet(const ExactLine& a, const ExactLine& b) { return a.reciprocal(b) == 0; }

bool contains(const ExactLine& l, const ExactPoint& x) {
  return d::on_line(d::to_line6(l), d::to_point4(x));
}

bool contains(const ExactPlane& p, const ExactLine& l) {
  return d::plane_contains_line(d::to_plane4(p), d::to_line6(l));
}

bool contains(const ExactPlane& p, const ExactPoint& x) {
  return d::plane_contains_point(d::to_plane4(p), d::to_point4(x));
}

ExactPoint meet(const ExactLine& a, const ExactLine& b) {
  PMLOCI_CHECK_ARG(lines_meet(a, b) && !same_line(a, b),
                   "the lines must be distinct and meet, got Omega = " << a.reciprocal(b));
  return d::to_exact_point(d::meet_lines(d::to_line6(a), d::to_line6(b)));
}

ExactPlane join(const ExactLine& a, const ExactLine& b) {
  PMLOCI_CHECK_ARG(lines_meet(a, b) && !same_line(a, b),
                   "the lines must be distinct and meet, got Omega = " << a.reciprocal(b));
  return d::to_exact_plane(d::join_lines(d::to_line6(a), d::to_line6(b)));
}

ExactPlane plane_through(const ExactLine& l, const ExactPoint& x) {
  PMLOCI_CHECK_ARG(!contains(l, x), "the point lies on the line");
  return d::to_exact_plane(d::plane_through_point(d::to_line6(l), d::to_point4(x)));
}

ExactLine meet(const ExactPlane& a, const ExactPlane& b) {
  PMLOCI_CHECK_ARG(!same_plane(a, b), "the planes coincide");
  return d::to_exact_line(d::meet_planes(d::to_plane4(a), d::to_plane4(b)));
}

ExactPoint meet(const ExactLine& l, const ExactPlane& p) {
  PMLOCI_CHECK_ARG(!contains(p, l), "the plane contains the line");
  return d::to_exact_point(d::meet_line_plane(d::to_line6(l), d::to_plane4(p)));
}

ExactLine normalized(const ExactLine& l) {
  std::vector<Rational> v{l.direction[0], l.direction[1], l.direction[2],
                          l.moment[0],    l.moment[1],    l.moment[2]};
  d::make_coprime_integers(v);
  return ExactLine{ExactVector3(v[0], v[1], v[2]), ExactVector3(v[3], v[4], v[5])};
}

ExactPoint normalized(const ExactPoint& x) {
  std::vector<Rational> v{x.xyz[0], x.xyz[1], x.xyz[2], x.w};
  d::make_coprime_integers(v);
  // Make w >= 0, or the first non-zero coordinate positive for a point at infinity.
  int s = v[3] != 0 ? CGAL::sign(v[3]) : 0;
  for (int i = 0; i < 3 && s == 0; ++i) s = CGAL::sign(v[static_cast<std::size_t>(i)]);
  if (s < 0) {
    for (Rational& c : v) c = -c;
  }
  return ExactPoint{ExactVector3(v[0], v[1], v[2]), v[3]};
}

ExactPlane normalized(const ExactPlane& p) {
  std::vector<Rational> v{p.normal[0], p.normal[1], p.normal[2], p.offset};
  d::make_coprime_integers(v);
  int s = 0;
  for (int i = 0; i < 4 && s == 0; ++i) s = CGAL::sign(v[static_cast<std::size_t>(i)]);
  if (s < 0) {
    for (Rational& c : v) c = -c;
  }
  return ExactPlane{ExactVector3(v[0], v[1], v[2]), v[3]};
}

std::vector<ExactLine> exact_actuated_line_basis(const Mechanism& m, const ExactVector3& p,
                                                 const ExactMatrix3& Q) {
  const std::vector<ExactLine> about_c =
      actuated_line_basis<Rational>(line_basis_legs<Rational>(m), p, Q);
  std::vector<ExactLine> lines;
  lines.reserve(about_c.size());
  const ExactVector3 minus_p = -p;
  for (const ExactLine& l : about_c) lines.push_back(l.about(minus_p));
  return lines;
}

}  // namespace pmloci::geometry::exact
