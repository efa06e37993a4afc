#pragma once
/// \file conic_map_figure.hpp
/// Map of the type of the 5a conic (elliptic, parabolic or hyperbolic cylinder of (4.17)) and
/// of delta = E1 E2 - E3^2 / 4 (eq. (4.18), coefficients normalised so that E1 = 1, as in
/// loci::Conic5a::delta_normalised) over two standard Euler angles (1.1), the third fixed.
/// The conic at each orientation is the case-1 locus F_Q(x, y) = 0 of Type2Locus::at_orientation
/// (the family kernels or a table derived by `pmloci derive`), whose content factor
/// cos(theta) cos(psi) scales every E_i alike and so changes neither delta nor the type.
/// Figure: (a) the type, (b) delta with its zero contour (the parabolic orientations); SVG and
/// PNG with the gnuplot script and data next to them.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "loci/type2_locus.hpp"

namespace pmloci::plotting {

/// The three standard Euler angles (1.1).
enum class EulerAngle { phi, theta, psi };
/// "phi", "theta", "psi".
std::string to_string(EulerAngle a);

/// Type of the conic E1 x^2 + E2 y^2 + E3 xy + E4 x + E5 y + E6 = 0 by the sign of delta, i.e.
/// the type of loci::classify_conic() grouped.
enum class ConicKind {
  elliptic = 0,    ///< delta > 0 (ellipse, circle, point or no real point)
  parabolic = 1,   ///< delta = 0 relative to max |E_i|^2 (loci::kConicRelativeTolerance)
  hyperbolic = 2,  ///< delta < 0 (hyperbola or line pair)
  vanishing = 3,   ///< every E_i is 0 (all of the plane is singular, e.g. phi = 0, (4.20))
};
/// "elliptic", "parabolic", "hyperbolic", "vanishing".
std::string to_string(ConicKind k);

/// The E1..E6 of (4.16) read off a case-1 locus polynomial: loci::conic_coefficients().
/// @throws std::invalid_argument unless f is of degree <= 2 in (x, y) and free of z.
using loci::conic_coefficients;
/// The kind of loci::classify_conic(E); `vanishing` when max |E_i| <= `zero_scale` (or all 0).
ConicKind conic_kind(const std::array<double, 6>& E, double zero_scale = 0.0);
/// delta of (4.18) with E1 = 1 (NaN if E1 = 0): loci::classify_conic(E).delta_normalised.
double conic_delta_normalised(const std::array<double, 6>& E);

/// The map: kind(i, j) and delta(i, j) at (u[i], v[j]) [rad].
struct ConicMap {
  EulerAngle u_angle = EulerAngle::theta, v_angle = EulerAngle::psi, fixed_angle = EulerAngle::phi;
  double fixed_value = 0.0;  ///< [rad]
  std::vector<double> u, v;
  Eigen::MatrixXi kind;
  Eigen::MatrixXd delta;  ///< normalised delta, NaN where E1 = 0 or the conic vanishes
  int counts[4] = {0, 0, 0, 0};  ///< nodes per ConicKind
};

/// Samples the map on [u_min, u_max] x [v_min, v_max] [rad], n_u x n_v nodes (>= 2 each), with
/// the remaining angle at `fixed_value` [rad]. A node is `vanishing` when max |E_i| is below
/// 1e-9 of the largest max |E_i| of the map (the exact zero of cos(theta) cos(psi) or of
/// sin(phi) in (4.20) rounds to ~1e-16 of it); the others are classified by
/// loci::classify_conic() (the same classification as loci::conic_type_map(); this map keeps
/// the content factor of at_orientation(), so the family's Q_zz = 0 orientations are
/// `vanishing` here, like a table's).
/// @param case1 the case-1 locus (Type2Locus::family(m, case1) or from_table()).
/// @throws std::invalid_argument if u_angle == v_angle, for a case-2 locus, or bad ranges.
ConicMap conic_type_map(const loci::Type2Locus& case1, EulerAngle u_angle, double u_min,
                        double u_max, int n_u, EulerAngle v_angle, double v_min, double v_max,
                        int n_v, double fixed_value);

struct ConicMapFigure {
  std::string data, script, svg, png;
};

/// Writes and renders DIR/STEM.{dat,gp,svg,png} (1200 x 540 px); angles on the axes in degrees.
/// delta is drawn clipped to [-3, 3] (the colour bar says so). @throws std::runtime_error if
/// gnuplot fails.
ConicMapFigure plot_conic_map(const ConicMap& map, const std::string& dir, const std::string& stem,
                              const std::string& title);

}  // namespace pmloci::plotting
