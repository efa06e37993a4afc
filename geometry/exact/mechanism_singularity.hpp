#pragma once
/// \file mechanism_singularity.hpp
/// Exact Type II singularity analysis of the mechanism at a rational pose: the rank of the six
/// actuated lines, every minimal dependent subset, the variety they span and the thesis's
/// sub-cases. Source: thesis, sections 4.2.4 (case 1) and 4.3.3.2 (case 2).
///
/// The actuated lines (thesis, eqs. (4.12), (4.44), (4.45)) pass through P_i5 = p + Q b_i with the
/// directions w of jacobians.hpp: u_i for theta_i1 (line d_i1), s_i for Delta theta_i3 (d_iD3, D
/// standing for the thesis's Delta), and for theta_i2 and theta_i3 (d_i2, d_i3) the links of the
/// five-bar: d_i2 is parallel to P_i0 P_i1 (link l_i1), d_i3 is the line P_i1 P_i5 (links l_i2,
/// l_i5), with the IK branch of inverse_kinematics.hpp. In the leg plane Delta_i, with
/// s_i = P_i5 - P_i0, rho^2 = s_x^2 + s_y^2, M^2 = |s|^2, alpha = (M^2 + l1^2 - l5^2) / 2,
/// beta = (M^2 - l1^2 + l5^2) / 2, D = l1^2 M^2 - alpha^2 and w_i = (-s_z s_x, -s_z s_y, rho^2)
/// (in Delta_i, orthogonal to s_i):
///   dir(d_i2) = alpha s_i + sqrt(D / rho^2) w_i,   dir(d_i3) = beta s_i - sqrt(D / rho^2) w_i.
/// So d_i2 and d_i3 are exact in Q(sqrt(D / rho^2)), one radical per leg; their dependencies are
/// decided exactly in Z[sqrt e_1, sqrt e_2, sqrt e_3] (detail/radical_number.hpp). D = 0 is the
/// Type I boundary (sin Delta theta_i3 = 0), where d_i2 and d_i3 coincide (sub-case 1-1).
///
/// Sub-case labels, case 1 (theta_i2, theta_i3 actuated in the 3 legs; section 4.2.4). Each is
/// attached to a set S of actuated lines with rank(S) = |S| - 1, from the geometry of the
/// variety spanned by S and the legs S draws on ("2 + 1" = both lines of one leg and one line of
/// another):
///   1-1  {d_i2, d_i3}: the two lines of a leg coincide (Type I boundary);
///   1-2  two lines of different legs coincide (their leg planes coincide);
///   2-1  2 + 1 lines forming a flat pencil: d_jk in Delta_i through P_i5;
///   2-2  1 + 1 + 1 lines forming a flat pencil (in the platform plane, concurrent);
///   3a   four lines in a regulus (the thesis proves it impossible);
///   3b-1 2 + 2: the pencils of legs i, j share the line P_i5 P_j5 = Delta_i cap Delta_j, with
///        distinct planes (P_i5 and P_j5 on one vertical line; eq. (4.14));
///   3b-2 2 + 1 + 1 spanning two pencils with a common line;
///   3c-1 2 + 2 spanning a bundle (impossible: P_i5 = P_j5);  3c-2 2 + 1 + 1 spanning a bundle;
///   3d   four lines in a plane (two leg planes coincide);
///   4a   five lines in an elliptic congruence;
///   4b-2 2 + 2 + 1 in a hyperbolic congruence whose transversals are Delta_i cap Delta_j and
///        P_i5 P_j5; 4b-1 any other hyperbolic one (the thesis's d' in Delta_i through P_j5, d'' in
///        Delta_j through P_i5: impossible for a minimal set);
///   4c   five lines spanning a parabolic congruence (the 3b-1 pencils plus a line meeting their
///        common line);
///   4d-2 five lines in a degenerate congruence whose plane is a leg plane; 4d-1 one whose plane
///        is not (the thesis's platform-plane case, impossible);
///   5a, 5b the six lines when their rank is 5: general or singular complex.
/// Labels 1-1 to 4d are given to minimal dependent sets only, except 4c, which only non-minimal
/// sets can span (two full pencils and a line that is not in their span). A set that merely adds
/// lines to a dependency in general position is not a new sub-case.
/// For other actuations (case 2: the thesis labels no sub-cases) the label is the condition code
/// of the variety ("2", "3d", ...), under the same rules.
///
/// Relation to the thesis's locus (4.16): the thesis calls condition 5a the configurations where
/// the three leg planes Delta_i share a vertical line d_Delta. Then every actuated line meets
/// d_Delta, so the six lines span a *singular* complex (5b) with singular line d_Delta (the
/// thesis notes that the 5a and 5b loci coincide); ExactPoseAnalysis::common_leg_plane_line
/// reports d_Delta. For case 1, with q_i = Q b_i, det(basis) factors exactly as
///   det(basis) = -det[1, q_iy, -q_ix]_{i=1..3} * det[s_ix, s_iy, q_ix s_iy - q_iy s_ix]_{i=1..3}
/// (generalised Laplace expansion along the three vertical basis lines, whose only non-zero
/// 3 x 3 minor is on the columns d_z, m_x, m_y): the first factor vanishes iff the horizontal
/// projections of P_15, P_25, P_35 are collinear (platform plane vertical: cos theta cos psi = 0
/// for a planar platform; 3b-1 when two projections coincide), the second iff the leg planes
/// share a vertical line (d_Delta). A general complex (5a) arises on the first factor.

#include <optional>
#include <string>
#include <vector>

#include "geometry/exact/exact_line.hpp"
#include "geometry/exact/exact_pose.hpp"
#include "geometry/exact/line_variety.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "geometry/mechanism.hpp"

namespace pmloci::geometry::exact {

/// The thesis's actuation cases.
enum class ActuationCase {
  case1,  ///< theta_i2 and theta_i3 in each of the 3 legs (section 4.2)
  case2,  ///< theta_i1 and Delta theta_i3 in each of the 3 legs (section 4.3, 3-RRRS)
  other,  ///< any other actuation with a polynomial line basis
};
/// "case1", "case2", "other".
std::string to_string(ActuationCase c);
/// The actuation case of a mechanism.
ActuationCase actuation_case(const Mechanism& m);

/// One actuated line: leg (0-based), joint and the thesis's name (d_12, d_13, d_11, d_1D3, ...;
/// legs numbered from 1 in names).
struct ActuatedLineName {
  int leg = 0;
  Joint joint = Joint::theta2;
  std::string name;
};

/// A set of actuated lines with rank |lines| - 1 and its label (see the file comment).
struct LabelledLineSet {
  std::string label;
  /// Indices into ExactPoseAnalysis::lines, increasing.
  std::vector<int> lines;
  int rank = 0;
  LineVariety variety = LineVariety::single_line;
  /// True for a minimal dependent set.
  bool minimal = false;
};

/// Result of analyze_exact_pose().
struct ExactPoseAnalysis {
  /// Every leg closes (|l5 - l1| <= M_i <= l5 + l1, the stroke limits of eq. (3.3) are not
  /// applied) and P_i5 is not above P_i0 (rho_i > 0). Otherwise only failed_leg, failure, lines
  /// and det_basis_sign are set.
  bool reachable = false;
  int failed_leg = -1;
  LegStatus failure = LegStatus::ok;
  ActuationCase actuation = ActuationCase::other;
  /// The actuated lines, in the order of actuated_joints() (rows of A).
  std::vector<ActuatedLineName> lines;
  /// Double approximations of the actuated lines (moments about O), for display.
  std::vector<PluckerLine> approximate_lines;
  /// Per leg: at the Type I boundary, sin Delta theta_i3 = 0 (D = 0).
  std::vector<bool> type1;
  /// Exact rank of the six actuated lines; is_singular = rank < 6 (Type II, thesis 4.2.3).
  int rank = 0;
  bool is_singular = false;
  /// Exact sign of det of the polynomial basis (actuated_line_basis.hpp), which does not vanish
  /// at the Type I boundary (see type2_predicate.hpp).
  int det_basis_sign = 0;
  /// Exact sign of det(A) of jacobians.hpp (reachable poses only): det_basis_sign times the
  /// signs of the leg factors det T_i (type2_predicate.hpp), 0 at the Type I boundary.
  int det_A_sign = 0;
  /// Rational lines spanning the same space as the actuated lines (the polynomial basis, with a
  /// Type I leg's pencil replaced by its single line), and the classification of that span with
  /// its witnesses (its own basis and subsets refer to span_lines).
  std::vector<ExactLine> span_lines;
  LineClassification span;
  /// Every minimal dependent subset of the actuated lines (indices into lines).
  std::vector<std::vector<int>> minimal_dependent_subsets;
  /// The labelled sets (thesis sub-cases for case 1, condition codes otherwise).
  std::vector<LabelledLineSet> sub_cases;
  /// The line common to all leg planes Delta_i when there is one (the thesis's d_Delta,
  /// vertical, or at infinity if the planes are parallel).
  std::optional<ExactLine> common_leg_plane_line;
};

/// Analyses the actuated lines of `m` at the rational pose (p, Q) (see the file comment).
/// @param p position of C [m]; @param Q rotation R_p -> R (need not be orthogonal: the lines of
/// exactly this p and Q are analysed).
/// @throws std::invalid_argument unless m has 6 actuated joints in legs whose actuation has a
/// polynomial line basis (actuated_line_basis.hpp).
ExactPoseAnalysis analyze_exact_pose(const Mechanism& m, const ExactVector3& p,
                                     const ExactMatrix3& Q);
/// analyze_exact_pose() at an exact pose with rational Euler half-angle tangents.
ExactPoseAnalysis analyze_exact_pose(const Mechanism& m, const ExactPose& pose);

/// True iff `analysis` has a labelled set with this label.
bool has_sub_case(const ExactPoseAnalysis& analysis, const std::string& label);

}  // namespace pmloci::geometry::exact
