#pragma once
/// \file beam.hpp
/// Compliances of the elements of a VJM leg (stiffness paper, section 3): the beam compliance of
/// eq. (14), beams in series (section 3.2, "une série de poutres assemblées en série par
/// encastrement"), user 6 x 6 matrices and actuator compliances (section 3.1).
///
/// Beam frame: origin at the beam's free END, x along the beam (from the clamped base to the
/// end), y and z the principal axes of the section (I_z is the second moment for bending in the
/// x-y plane, I_y in the x-z plane). The compliance maps the wrench (force, moment about the end)
/// applied at the end, in the beam frame, to the end's displacement (dp, dphi) in the same frame.
/// Units: [m/N] (translation/force), [1/N] (coupling), [rad/(N m)] (rotation/moment).

#include <string>

#include <Eigen/Core>

#include "stiffness/vjm_chain.hpp"

namespace pmloci::stiffness {

/// Cross-section and material of a beam (SI units).
struct BeamSection {
  double E = 0.0;   ///< Young's modulus [Pa]
  double G = 0.0;   ///< shear modulus [Pa]
  double A = 0.0;   ///< area [m^2]
  double Iy = 0.0;  ///< second moment about y [m^4]
  double Iz = 0.0;  ///< second moment about z [m^4]
  double J = 0.0;   ///< torsion constant (polar moment of a circular section) [m^4]
};

/// Circular tube of outer diameter `outer` and inner diameter `inner` (0: solid) [m]:
/// A = pi/4 (D^2 - d^2), I_y = I_z = pi/64 (D^4 - d^4), J = 2 I_y.
/// @throws std::invalid_argument unless 0 <= inner < outer and E, G > 0.
BeamSection tube_section(double E, double G, double outer, double inner);

/// Beam compliance of eq. (14) (printed as stiffness, it is the compliance: ERRATA):
/// c11 = L/EA, c22 = L^3/3EI_z, c33 = L^3/3EI_y, c44 = L/GJ, c55 = L/EI_y, c66 = L/EI_z,
/// c26 = c62 = L^2/2EI_z, c35 = c53 = -L^2/2EI_y, in the beam frame (file comment).
/// @param L length [m] > 0. @throws std::invalid_argument on non-positive inputs.
Matrix6 beam_compliance(const BeamSection& section, double L);

/// Adjoint transfer of a twist from frame a to frame b, where b has origin `r` and rotation `R`
/// in frame a (b = a * [R r; 0 1]): dt_b = X dt_a with X = [[R^T, -R^T [r]x], [0, R^T]].
Matrix6 twist_transfer(const Eigen::Matrix3d& R, const Eigen::Vector3d& r);

/// Two elastic elements clamped in series: element A ends at frame a (compliance C_a there),
/// element B is clamped to a and ends at frame b = a * T_ab (compliance C_b there). The
/// compliance at b is C = X C_a X^T + C_b, X = twist_transfer(R_ab, p_ab) (section 3.2).
Matrix6 series_compliance(const Matrix6& C_a, const Transform& T_ab, const Matrix6& C_b);

/// Checks that `C` is a symmetric positive semidefinite matrix (finite, |C - C^T| <= 1e-9 |C|,
/// eigenvalues >= -1e-12 * max eigenvalue); `what` names it in the message.
/// @throws std::invalid_argument naming `what` and the offending property.
void check_compliance(const Eigen::MatrixXd& C, const std::string& what);

/// Compliance of a symmetric PSD stiffness that may be singular: the pseudo-inverse
/// K^+ (eigenvalues below 1e-12 * the largest are zero), e.g. K_Plg, whose free direction is the
/// parallelogram's own mobility.
Matrix6 compliance_pseudo_inverse(const Matrix6& K);

/// Actuator compliance 1/K_act of eq. (6) from the actuator stiffness [N/m or N m/rad] (> 0; an
/// infinite stiffness gives 0). @throws std::invalid_argument if k <= 0 or NaN.
double actuator_compliance(double k_act);

}  // namespace pmloci::stiffness
