#pragma once
/// \file regressor.hpp
/// The inverse dynamics linear in the dynamic parameters, tau = Y(q, q_dot, q_ddot) pi
/// (thesis, section 5.2.3, eq. (5.18)), block by block as eq. (5.19): Psi^M (actuators),
/// Psi^PF (platform), Psi^L (legs).
///
/// Standard parametrisation (pmloci's `pi`): per actuator the rotor inertia I_a (column
/// N_a^2 theta_ddot_a; N_a is a known design constant), the Coulomb coefficient f^s_a (column
/// tanh(theta_dot_a / v_s)) and the viscous coefficient f^v_a (column theta_dot_a); per rigid
/// body the 10 standard parameters about its frame origin, body frame
/// [m, m c_x, m c_y, m c_z, I_xx, I_xy, I_xz, I_yy, I_yz, I_zz] (standard_parameters()). Layout:
///   [I_1..I_6, f^s_1..f^s_6, f^v_1..f^v_6 | platform (10) | legs],
/// legs either shared (one set of 5 x 10 for all legs, the thesis's assumption (5.35)) or one
/// set per leg. With these parameters the model is exactly linear (no assumption on the centres
/// of mass or the axes of inertia); the thesis's Theta of (5.21), (5.29), (5.41) is linear only
/// when the centres of mass are known and the principal axes are the member axes
/// (thesis_regressor()).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "dynamics/inertial_model.hpp"
#include "dynamics/motion.hpp"
#include "geometry/mechanism.hpp"

namespace pmloci::dynamics {

using Regressor = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// Column layout of the standard parameter vector.
struct ParameterLayout {
  int legs = 3;             ///< number of legs of the mechanism
  bool shared_legs = true;  ///< one set of member parameters for all legs
  static constexpr int kActuatorColumns = 18;
  static constexpr int kBodyParameters = 10;
  int platform_offset() const { return kActuatorColumns; }
  int leg_offset(int leg) const {
    return kActuatorColumns + kBodyParameters + (shared_legs ? 0 : leg) * 50;
  }
  int size() const { return kActuatorColumns + kBodyParameters + (shared_legs ? 1 : legs) * 50; }
  /// Name and unit of every parameter, e.g. "leg1.V.m_cy [kg m]" or "I_rotor_3 [kg m^2]".
  std::vector<std::string> names() const;
};

/// The standard parameter vector of `model` in `layout`.
/// @throws std::invalid_argument if shared_legs and the legs' inertias differ.
Eigen::VectorXd parameter_vector(const InertialModel& model, const ParameterLayout& layout);

/// Y (6 x layout.size()) at a computed motion: tau = Y pi for every model with the same known
/// constants. Source: eqs. (5.19)-(5.41) in the standard parametrisation.
/// @param known only its constants are used: the gear ratios N_a, the gravity vector [m/s^2]
///   and the Coulomb smoothing velocity v_s [rad/s]; never its inertias or friction.
Regressor regressor(const geometry::Mechanism& m, const MechanismMotion& motion,
                    const ParameterLayout& layout, const InertialModel& known);

/// The thesis's blocks with its 37 parameters Theta = [I_M, f^s (6), f^v (6) | m_PF, I_xx, I_yy,
/// I_zz | (m_r, I^r_xx, I^r_yy, I^r_zz), r = I..V] ((5.21), (5.29), (5.41)), as corrected:
/// the sum over the leg joints includes theta_i1, b_ijr is the twist of the centre of mass, and
/// W (5.27)/(5.33) is built from the body-frame angular velocity and rotated to the fixed frame
/// (the printed W is the fixed-frame one, right only when Q_ir = 1). Valid when the legs are
/// identical, the rotors have one inertia and one gear ratio N_M, the platform's centre of mass
/// is C and every inertia tensor is diagonal in its body frame (thesis_parameters() checks).
struct ThesisRegressor {
  Eigen::Matrix<double, 6, 13> psi_M;   ///< (5.20)
  Eigen::Matrix<double, 6, 4> psi_PF;   ///< (5.28)
  Eigen::Matrix<double, 6, 20> psi_L;   ///< (5.40)
  /// [psi_M psi_PF psi_L] (5.19).
  Eigen::Matrix<double, 6, 37> full() const;
};
/// Variants of the printed formulas, for the errata tests (all true: the corrected model).
struct ThesisVariant {
  bool include_theta1 = true;  ///< false: sum over j = 2, 3 only as printed in (5.13), (5.40)
  bool com_twist = true;       ///< false: b_ijr from the frame origin r_ir as printed in (5.17)
  bool body_frame_w = true;    ///< false: W of (5.27)/(5.33) from the fixed-frame omega
};
ThesisRegressor thesis_regressor(const geometry::Mechanism& m, const MechanismMotion& motion,
                                 const InertialModel& model, const ThesisVariant& variant = {});
/// Theta (37) of a model. @throws std::invalid_argument if the thesis's assumptions fail.
Eigen::Matrix<double, 37, 1> thesis_parameters(const InertialModel& model);

}  // namespace pmloci::dynamics
