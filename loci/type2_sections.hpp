#pragma once
/// \file type2_sections.hpp
/// z-sections of the Type II loci at a fixed orientation (thesis, sections 4.2.8 and 4.3.5,
/// Figs. 4.6 and 4.9): the algorithm S1-S9 of 4.3.5 on a grid of n_x x n_y x n_z nodes. The
/// locus polynomial (S_Q of (4.38)-(4.42) for case 2, det of the basis = const * (Q n)_z * F_Q
/// of (4.16) for case 1, n the normal of the platform attachment plane) is collapsed to a dense trivariate polynomial with double coefficients
/// (DenseLocus); per z-plane its bivariate coefficients (the matrix C of (4.42)), per grid line
/// the univariate coefficients by Horner, whose real roots inside the box are isolated by the
/// derivative cascade (RealRoots below). Points outside the workspace (a membership predicate,
/// by default the leg-length workspace of shell_workspace.hpp) are dropped.
///
/// Case 1 also gets the conic sampled as polylines per z-section (the conic F_Q(x, y) = 0 does
/// not depend on z, for any geometry: every leg plane is vertical, so a vertical translation of
/// the platform maps the three pencils of actuated lines onto themselves) and the conic type map
/// over two orientation angles. Lengths in metres, angles in radians.

#include <array>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "geometry/mechanism.hpp"
#include "geometry/orientation.hpp"
#include "geometry/polynomial_roots.hpp"
#include "loci/shell_workspace.hpp"
#include "loci/type2_locus.hpp"

namespace pmloci::loci {

/// Membership in the workspace: true iff the point [m] belongs to it. Empty: every point.
using Membership = std::function<bool(const Eigen::Vector3d&)>;

/// The leg-length workspace (in_shells()) as a Membership.
Membership shell_membership(const std::vector<LegShell>& shells);

/// Axis-aligned box [m].
struct Box3 {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero();
  Eigen::Vector3d hi = Eigen::Vector3d::Zero();
  double volume() const { return (hi - lo).prod(); }
};

/// Bounding box of the intersection of the outer spheres of `shells`, with z >= z_floor
/// (use 0 for the constraint z > 0 of (3.8), -infinity for none). Empty box (lo > hi in some
/// coordinate) when the outer spheres do not intersect.
Box3 shell_bounding_box(const std::vector<LegShell>& shells, double z_floor);

/// The root finder of geometry/polynomial_roots.hpp, used by the sections below.
using geometry::is_zero_polynomial;
using geometry::kMaxRootDegree;
using geometry::real_roots_in_interval;

/// The locus polynomial at one orientation, dense in (x, y, z): c[(i * (dy + 1) + j) * (dz + 1)
/// + k] is the coefficient of x^i y^j z^k [det_basis units, lengths in m].
struct DenseLocus {
  int dx = 0, dy = 0, dz = 0;
  std::vector<double> c;
  /// max |c| times the largest monomial magnitude over the box it was built for: the scale of
  /// the values, for relative tolerances.
  double scale = 0.0;

  double operator()(const Eigen::Vector3d& p) const;
  /// Gradient [value units / m].
  Eigen::Vector3d gradient(const Eigen::Vector3d& p) const;
  /// sum_k |c_k| |monomial_k(p)|: the magnitude against which rounding errors of the value at p
  /// are measured.
  double magnitude(const Eigen::Vector3d& p) const;
  double coefficient(int i, int j, int k) const {
    return c[static_cast<std::size_t>((i * (dy + 1) + j) * (dz + 1) + k)];
  }
  /// True iff some coefficient with a power of z > 0 is non-zero beyond `relative` times the
  /// largest coefficient (case 1: false for every mechanism, see the file comment).
  bool depends_on_z(double relative) const;
};

/// Relative size below which the z-coefficients of a DenseLocus count as zero in reports
/// (depends_on_z()): the rounding level of coefficients computed in double.
inline constexpr double kCoefficientRelativeTolerance = 1e-12;

/// Dense form of the polynomial (duplicate exponents summed). @param box scales DenseLocus::scale.
DenseLocus make_dense_locus(const XyzPolynomial& p, const Box3& box);

/// Which grid line a section point comes from.
enum class LineDirection {
  along_x = 0,  ///< fixed (y, z), root in x (thesis S7, "sections longitudinales")
  along_y = 1,  ///< fixed (x, z), root in y (thesis S6, "sections transversales")
  along_z = 2,  ///< fixed (x, y), root in z (used by the flood fill)
};
/// "x", "y", "z".
const char* to_string(LineDirection d);

/// The grid of S1: n_x x-values, n_y y-values and n_z z-planes, each equally spaced from lo to
/// hi inclusive (n >= 2; the thesis's step (z_max - z_min)/n_z gives n_z + 1 planes, we take
/// n_z planes with both ends included).
struct SectionGrid {
  Box3 box;
  int nx = 160, ny = 200, nz = 100;
  double x(int i) const;
  double y(int j) const;
  double z(int k) const;
};

/// A point of a locus section [m].
struct SectionPoint {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  LineDirection line = LineDirection::along_x;
  int plane = 0;  ///< z-plane index k
  int index = 0;  ///< index of the fixed coordinate: j (y_j) for along_x, i (x_i) for along_y
};

/// Sections of the Type II locus at one orientation.
struct Type2Sections {
  ActuationCase actuation = ActuationCase::case2;
  SectionGrid grid;
  DenseLocus locus;
  std::vector<SectionPoint> points;       ///< inside the workspace, plane by plane
  std::vector<std::size_t> plane_begin;   ///< points of plane k: [plane_begin[k], plane_begin[k+1])
  long lines = 0;                         ///< univariate problems solved
  long roots_in_box = 0;                  ///< real roots in the box, before the workspace test
  long zero_lines = 0;                    ///< lines on which the polynomial vanishes identically
  /// A derived content factor of the locus vanishes at the orientation (locus_vanishing():
  /// certified enclosure; case 1: the platform attachment plane is vertical, (Q n)_z = 0 with n
  /// its normal in the platform frame, cos theta cos psi = 0 for the family, section 4.2.4 with
  /// theta or psi = +-pi/2): every position is Type II singular; the points are those of the
  /// rounding noise of the other factor. Set by the Type2Locus overload only.
  bool platform_vertical = false;
};

/// The algorithm S1-S9 of section 4.3.5 (both cases). Source: thesis, section 4.3.5.
/// @param locus the Type II locus (family kernels or a derived table).
/// @param Q orientation (rotation matrix).
/// @param grid n_x, n_y, n_z >= 2, non-empty box [m].
/// @param inside workspace membership (empty: the whole box).
/// @throws std::invalid_argument on a bad grid.
Type2Sections type2_sections(const Type2Locus& locus, const Eigen::Matrix3d& Q,
                             const SectionGrid& grid, const Membership& inside);

/// The same from an already collapsed polynomial (used by the benchmarks and the flood fill).
Type2Sections type2_sections(const DenseLocus& locus, ActuationCase actuation,
                             const SectionGrid& grid, const Membership& inside);

/// A piece of the 5a conic inside a workspace section: consecutive points (x, y) [m].
struct ConicPolyline {
  std::vector<Eigen::Vector2d> points;
};

/// The 5a conic (case 1) in the plane z, sampled as polylines and cut to the box and to the
/// workspace (each piece starts and ends on the workspace boundary, located by bisection on the
/// curve parameter, or at the box). Parametrisation by type (Conic5a): ellipse/circle
/// centre + a cos t u + b sin t v; hyperbola centre +- a cosh s u + b sinh s v; parabola and
/// parallel lines along their axis; line pairs through the centre. Source: eqs. (4.16)-(4.18).
/// @param conic conic_5a() at the orientation; @param samples points per branch (>= 16).
/// \note Empty for the types point, empty, whole plane.
std::vector<ConicPolyline> conic_section_polylines(const Conic5a& conic, double z,
                                                   const Box3& box, const Membership& inside,
                                                   int samples);

/// The conic type map: delta and type of the 5a conic (conic_5a() of the case-1 locus) on a
/// grid of two of the Euler angles (1.1), the third fixed. Source: eq. (4.18) and the
/// classification of classify_conic().
struct ConicTypeMap {
  std::array<int, 2> varied{1, 2};   ///< indices of the varied angles: 0 phi, 1 theta, 2 psi
  geometry::EulerAngles fixed;        ///< the fixed angle's value is taken from here [rad]
  std::vector<double> a, b;           ///< values of the first and second varied angle [rad]
  /// Row-major: entry (i, j) at i * b.size() + j.
  std::vector<double> delta_normalised, delta;
  std::vector<std::string> type;
  /// CSV with header angle names [deg or rad per `degrees`], delta_normalised, delta, type.
  std::string csv(bool degrees) const;
};
/// The map for any case-1 locus: the family kernels (delta in the kernel's normalisation) or a
/// table derived for any mechanism (delta of the collapsed det_basis, which carries the content
/// factor, which changes neither the type nor delta_normalised; "whole plane" where the collapsed
/// coefficients cancel to rounding, see conic_5a(const Type2Locus&, ...)).
/// @param case1 Type2Locus::family(m, case1) or Type2Locus::from_table() of a case-1 table.
/// @param varied two distinct indices in {0, 1, 2}; @param a, b angle values [rad].
/// @throws std::invalid_argument for a case-2 locus, a bad `varied` or empty `a`, `b`.
ConicTypeMap conic_type_map(const Type2Locus& case1, std::array<int, 2> varied,
                            const geometry::EulerAngles& fixed, const std::vector<double>& a,
                            const std::vector<double>& b);
/// The same through the family kernels of `m` (Type2Locus::family(m, case1)).
/// @throws std::invalid_argument if the mechanism is not of the family (derive its table and
/// use the Type2Locus overload) or `varied` is bad.
ConicTypeMap conic_type_map(const geometry::Mechanism& m, std::array<int, 2> varied,
                            const geometry::EulerAngles& fixed, const std::vector<double>& a,
                            const std::vector<double>& b);

/// CSV of the section points: x, y, z [m times `length_factor`], line ("x"/"y"), plane, index.
std::string sections_csv(const Type2Sections& s, double length_factor, const std::string& unit);

}  // namespace pmloci::loci
