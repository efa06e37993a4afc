#pragma once
/// \file orthoglide.hpp
/// The Orthoglide examples of the stiffness paper (section 4): the 3-PUU variant (section 4.1,
/// eqs. (15)-(19)) and the 3-PRPaR variant with parallelograms (section 4.2, eqs. (20)-(22)
/// and the analytic K_Plg). The paper does not publish the dimensions nor the FEA link
/// compliances; OrthoglideParameters holds documented surrogates (data/stiffness/README.md).
///
/// Frames: the world frame is the paper's: origin at the platform reference point at the
/// isotropic posture Q0, the actuator of leg x moves along x (T_base^x), of leg y along y, of
/// leg z along z (eqs. (15), (16); the second T_base^z of (16) is T_tool^z, see ERRATA). Every
/// leg ends at the platform reference point with world axes (T_tool^i = (T_base^i rotation)^T).

#include <Eigen/Core>

#include "stiffness/beam.hpp"
#include "stiffness/vjm_chain.hpp"

namespace pmloci::stiffness {

/// Parameters of both variants, SI units.
struct OrthoglideParameters {
  double L = 0.0;  ///< leg (bar) length [m] (eq. (17))
  double r = 0.0;  ///< platform offset [m] (eqs. (15), (16))
  double d = 0.0;  ///< parallelogram width [m] (eqs. (21), (22))
  double actuator_compliance = 0.0;  ///< 1/K_act [m/N] (eq. (6))
  Matrix6 foot_compliance = Matrix6::Zero();  ///< K_Foot^{-1} at the foot's end (T_foot = I)
  Matrix6 bar_compliance = Matrix6::Zero();   ///< one parallelogram bar, eq. (14), bar frame
  /// The 3-PUU leg: one bar with the doubled section (section 4.1), eq. (14), leg frame.
  Matrix6 puu_leg_compliance = Matrix6::Zero();
};

/// The three legs, in the order x, y, z.
enum class OrthoglideLeg { x = 0, y = 1, z = 2 };

/// Passive and actuated joint values of one leg for the platform position p [m] (world frame):
/// q0 the actuator, (q1, q2) the first universal joint (R_z(q1) R_y(q2), eq. (19)); the second
/// is q3 = -q2, q4 = -q1 (section 4.1). Branch cos q1, cos q2 > 0.
/// @throws std::invalid_argument if p is out of reach (|p_local,z| >= L or |p_local,y| >= L cos q2).
struct OrthoglideLegPosture {
  double q0 = 0.0, q1 = 0.0, q2 = 0.0;
};
OrthoglideLegPosture orthoglide_leg_posture(const OrthoglideParameters& p, OrthoglideLeg leg,
                                            const Eigen::Vector3d& position);

/// T_base^i of eqs. (15)-(16) (constant), and T_tool^i.
Transform orthoglide_base(const OrthoglideParameters& p, OrthoglideLeg leg);
Transform orthoglide_tool(const OrthoglideParameters& p, OrthoglideLeg leg);

/// 3-PUU leg, eq. (1) with (15)-(19): T_base V_a(q0 + theta0) V_s(foot) R_z(q1) R_y(q2) T_x(L)
/// V_s(leg) R_y(q3) R_z(q4) T_tool. 13 springs, 4 passive joints (the 10 x 10 system of (11)).
Chain orthoglide_puu_leg(const OrthoglideParameters& p, OrthoglideLeg leg,
                         const Eigen::Vector3d& position);

/// How the parallelogram of a 3-PRPaR leg is modelled.
enum class ParallelogramModel {
  analytic,  ///< one 6-dof spring with the analytic K_Plg (section 4.2), in the bar frame
  two_bar,   ///< K_Plg computed numerically from the two bar chains (21), (22)
};

/// 3-PRPaR leg: T_base V_a(q0 + theta0) V_s(foot) R_z(q1) [R_y(q2) T_x(L) V_s(Plg) R_y(-q2)]
/// R_z(-q1 as passive q4) T_tool: eq. (20) with the spring in the frame rotating with the bars
/// (ERRATA), placed before R_y(-q2). The spring's compliance is the pseudo-inverse of K_Plg; the
/// one direction K_Plg leaves free (translation along the bar-frame z, the parallelogram's own
/// mobility) is the motion of the passive q2, so it does not enter the leg stiffness. 7 springs,
/// 3 passive joints (the 9 x 9 system of (11), ERRATA).
Chain orthoglide_prpar_leg(const OrthoglideParameters& p, OrthoglideLeg leg,
                           const Eigen::Vector3d& position,
                           ParallelogramModel model = ParallelogramModel::analytic);

/// Analytic parallelogram stiffness K_Plg of section 4.2 in the frame rotating with the bars
/// (origin midway between the bar ends, x along the bars, y along the joint axes; ERRATA), for
/// bars of compliance `bar` (beam-type: no coupling between (x, y, phi_x, phi_z) and
/// (z, phi_y)), width d [m], bar angle q [rad]. K_11, K_22, K_26, K_44, K_66 are the entries of
/// the inverse of the (x, y, phi_x, phi_z) block of `bar` (a bar pinned about y at both ends).
/// @throws std::invalid_argument if `bar` has the excluded couplings.
Matrix6 parallelogram_stiffness_analytic(const Matrix6& bar, double d, double q);

/// One bar of the parallelogram as a VJM chain, eq. (21) (upper, `upper` true) or (22):
/// T_z(-+d/2) R_y(q + dq1) T_x(L) V_s(bar) R_y(-q + dq2) T_z(+-d/2); world = parallelogram frame.
Chain parallelogram_bar_chain(const Matrix6& bar, double L, double d, double q, bool upper);

/// K_Plg computed with the VJM: K_up + K_dn (eq. (13) over the two bars), re-expressed in the
/// frame rotating with the bars (rotate_to_local with R_y(q)).
Matrix6 parallelogram_stiffness_two_bar(const Matrix6& bar, double L, double d, double q);

/// The three legs (x, y, z) of the 3-PUU or 3-PRPaR Orthoglide at platform position `position`.
std::vector<Chain> orthoglide_puu(const OrthoglideParameters& p, const Eigen::Vector3d& position);
std::vector<Chain> orthoglide_prpar(const OrthoglideParameters& p, const Eigen::Vector3d& position,
                                    ParallelogramModel model = ParallelogramModel::analytic);

/// Translational and rotational compliance of a manipulator stiffness K_m (Table 1): with
/// C = K_m^{-1}, k_tran = largest eigenvalue of the 3 x 3 translational block C_tt [m/N] and
/// k_rot = largest eigenvalue of the rotational block C_rr [rad/(N m)]. NaN if K_m is singular.
struct CompliancePair {
  double translational = 0.0;
  double rotational = 0.0;
};
CompliancePair compliance_pair(const Matrix6& K);

}  // namespace pmloci::stiffness
