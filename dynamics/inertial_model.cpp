#include "dynamics/inertial_model.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>

#include "geometry/check.hpp"

namespace pmloci::dynamics {

const char* member_label(int member) {
  static const char* const kLabels[kMembersPerLeg] = {"I", "II", "III", "IV", "V"};
  return member >= 0 && member < kMembersPerLeg ? kLabels[member] : "?";
}

double smooth_sign(double qd, double v_s) { return std::tanh(qd / v_s); }

void validate_body(const RigidBodyInertia& b, const std::string& name) {
  PMLOCI_CHECK_ARG(std::isfinite(b.mass) && b.mass >= 0.0,
                   name << ": the mass must be a finite number >= 0 [kg], got " << b.mass);
  PMLOCI_CHECK_ARG(b.com.allFinite() && b.inertia.allFinite(),
                   name << ": the centre of mass and the inertia must be finite");
  PMLOCI_CHECK_ARG((b.inertia - b.inertia.transpose()).cwiseAbs().maxCoeff() <=
                       1e-12 * (1.0 + b.inertia.cwiseAbs().maxCoeff()),
                   name << ": the inertia tensor must be symmetric");
  const Eigen::Vector3d e = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(b.inertia).eigenvalues();
  const double tol = 1e-12 * (1.0 + e.cwiseAbs().maxCoeff());
  PMLOCI_CHECK_ARG(e.minCoeff() >= -tol, name << ": the inertia tensor must be positive "
                                                 "semi-definite, its smallest principal moment is "
                                              << e.minCoeff() << " kg m^2");
  PMLOCI_CHECK_ARG(e[0] + e[1] >= e[2] - tol,
                   name << ": the principal moments " << e.transpose()
                        << " kg m^2 violate the triangle inequality I1 + I2 >= I3 of a rigid body");
}

void validate(const InertialModel& model, const geometry::Mechanism& m) {
  PMLOCI_CHECK_ARG(model.legs.size() == m.legs.size(), "the inertial model has "
                                                           << model.legs.size()
                                                           << " legs, the mechanism "
                                                           << m.legs.size());
  for (std::size_t i = 0; i < model.legs.size(); ++i) {
    for (int r = 0; r < kMembersPerLeg; ++r) {
      validate_body(model.legs[i][static_cast<std::size_t>(r)],
                    "leg " + std::to_string(i + 1) + " member " + member_label(r));
    }
  }
  validate_body(model.platform, "platform");
  const auto n = static_cast<std::size_t>(m.actuated_count());
  PMLOCI_CHECK_ARG(model.actuators.size() == n, "the inertial model has "
                                                    << model.actuators.size()
                                                    << " actuators, the mechanism " << n
                                                    << " actuated joints");
  for (std::size_t a = 0; a < n; ++a) {
    const ActuatorModel& act = model.actuators[a];
    PMLOCI_CHECK_ARG(std::isfinite(act.rotor_inertia) && act.rotor_inertia >= 0.0 &&
                         std::isfinite(act.gear_ratio) && act.gear_ratio > 0.0 &&
                         std::isfinite(act.coulomb) && act.coulomb >= 0.0 &&
                         std::isfinite(act.viscous) && act.viscous >= 0.0,
                     "actuator " << a + 1
                                 << ": rotor inertia, Coulomb and viscous friction must be >= 0 "
                                    "and the gear ratio > 0");
  }
  PMLOCI_CHECK_ARG(model.gravity.allFinite(), "gravity must be finite [m/s^2]");
  PMLOCI_CHECK_ARG(std::isfinite(model.coulomb_velocity) && model.coulomb_velocity > 0.0,
                   "the Coulomb smoothing velocity must be > 0 [rad/s], got "
                       << model.coulomb_velocity);
}

Eigen::Matrix<double, 10, 1> standard_parameters(const RigidBodyInertia& body) {
  const double m = body.mass;
  const Eigen::Vector3d& c = body.com;
  const Eigen::Matrix3d io =
      body.inertia + m * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  Eigen::Matrix<double, 10, 1> pi;
  pi << m, m * c.x(), m * c.y(), m * c.z(), io(0, 0), io(0, 1), io(0, 2), io(1, 1), io(1, 2),
      io(2, 2);
  return pi;
}

}  // namespace pmloci::dynamics
