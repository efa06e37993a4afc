#include "dynamics/regressor.hpp"

#include <Eigen/LU>

#include "geometry/check.hpp"

namespace pmloci::dynamics {
namespace {

using Block610 = Eigen::Matrix<double, 6, 10>;

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

/// L(v) with I v = L(v) [I_xx, I_xy, I_xz, I_yy, I_yz, I_zz].
Eigen::Matrix<double, 3, 6> inertia_map(const Eigen::Vector3d& v) {
  Eigen::Matrix<double, 3, 6> l;
  l << v.x(), v.y(), v.z(), 0.0, 0.0, 0.0,  //
      0.0, v.x(), 0.0, v.y(), v.z(), 0.0,   //
      0.0, 0.0, v.x(), 0.0, v.y(), v.z();
  return l;
}

/// Wrench about the frame origin, fixed frame, per standard parameter (Newton-Euler about a
/// moving point, body-frame axes): f = m a + alpha x mc + w x (w x mc),
/// n = I_O alpha + w x I_O w + mc x a, with a = R^T (a_O - g).
Block610 body_regressor(const BodyMotion& b, const Eigen::Vector3d& g) {
  const Eigen::Vector3d a = b.R.transpose() * (b.acceleration - g);
  const Eigen::Vector3d w = b.R.transpose() * b.omega;
  const Eigen::Vector3d al = b.R.transpose() * b.alpha;
  const Eigen::Matrix3d wx = skew(w);
  Block610 y = Block610::Zero();
  y.block<3, 1>(0, 0) = a;
  y.block<3, 3>(0, 1) = skew(al) + wx * wx;
  y.block<3, 3>(3, 1) = -skew(a);
  y.block<3, 6>(3, 4) = inertia_map(al) + wx * inertia_map(w);
  y.topRows<3>() = b.R * y.topRows<3>();
  y.bottomRows<3>() = b.R * y.bottomRows<3>();
  return y;
}

const char* const kBodyNames[10] = {"m [kg]",        "m_cx [kg m]",    "m_cy [kg m]",
                                    "m_cz [kg m]",   "I_xx [kg m^2]",  "I_xy [kg m^2]",
                                    "I_xz [kg m^2]", "I_yy [kg m^2]",  "I_yz [kg m^2]",
                                    "I_zz [kg m^2]"};

}  // namespace

std::vector<std::string> ParameterLayout::names() const {
  std::vector<std::string> out;
  for (int a = 1; a <= 6; ++a) out.push_back("I_rotor_" + std::to_string(a) + " [kg m^2]");
  for (int a = 1; a <= 6; ++a) out.push_back("f_coulomb_" + std::to_string(a) + " [N m]");
  for (int a = 1; a <= 6; ++a) out.push_back("f_viscous_" + std::to_string(a) + " [N m s/rad]");
  for (const char* n : kBodyNames) out.push_back(std::string("platform.") + n);
  for (int i = 0; i < (shared_legs ? 1 : legs); ++i) {
    const std::string leg = shared_legs ? "legs." : "leg" + std::to_string(i + 1) + ".";
    for (int r = 0; r < kMembersPerLeg; ++r) {
      for (const char* n : kBodyNames) out.push_back(leg + member_label(r) + "." + n);
    }
  }
  return out;
}

Eigen::VectorXd parameter_vector(const InertialModel& model, const ParameterLayout& layout) {
  PMLOCI_CHECK_ARG(static_cast<int>(model.legs.size()) == layout.legs,
                   "the layout has " << layout.legs << " legs, the model " << model.legs.size());
  Eigen::VectorXd pi = Eigen::VectorXd::Zero(layout.size());
  for (int a = 0; a < 6; ++a) {
    const ActuatorModel& act = model.actuators[static_cast<std::size_t>(a)];
    pi[a] = act.rotor_inertia;
    pi[6 + a] = act.coulomb;
    pi[12 + a] = act.viscous;
  }
  pi.segment<10>(layout.platform_offset()) = standard_parameters(model.platform);
  for (int i = 0; i < layout.legs; ++i) {
    for (int r = 0; r < kMembersPerLeg; ++r) {
      const Eigen::Matrix<double, 10, 1> p =
          standard_parameters(model.legs[static_cast<std::size_t>(i)][static_cast<std::size_t>(r)]);
      const int off = layout.leg_offset(i) + 10 * r;
      if (layout.shared_legs && i > 0) {
        PMLOCI_CHECK_ARG((pi.segment<10>(off) - p).cwiseAbs().maxCoeff() <=
                             1e-12 * (1.0 + p.cwiseAbs().maxCoeff()),
                         "shared leg parameters need identical legs; leg "
                             << i + 1 << " member " << member_label(r) << " differs from leg 1");
      } else {
        pi.segment<10>(off) = p;
      }
    }
  }
  return pi;
}

Regressor regressor(const geometry::Mechanism& m, const MechanismMotion& mo,
                    const ParameterLayout& layout, const InertialModel& known) {
  PMLOCI_CHECK_ARG(mo.reachable, "the motion is not reachable");
  PMLOCI_CHECK_ARG(static_cast<int>(m.legs.size()) == layout.legs, "layout and mechanism differ");
  const int n = layout.size();
  Regressor y = Regressor::Zero(6, n);
  // Generalised forces in twist space, then tau = J^{-T} (.).
  Eigen::Matrix<double, 6, Eigen::Dynamic> g = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, n - 18);
  g.leftCols<10>() = body_regressor(mo.platform, known.gravity);
  for (int i = 0; i < layout.legs; ++i) {
    const LegMotion& lm = mo.legs[static_cast<std::size_t>(i)];
    Eigen::Matrix<double, 3, 50> sigma;
    for (int r = 0; r < kMembersPerLeg; ++r) {
      const BodyMotion& b = lm.members[static_cast<std::size_t>(r)];
      sigma.middleCols<10>(10 * r) = b.H.transpose() * body_regressor(b, known.gravity);
    }
    g.middleCols<50>(layout.leg_offset(i) - 18) += lm.rate_map.transpose() * sigma;
  }
  y.rightCols(n - 18) = mo.J.transpose().partialPivLu().solve(g);
  for (Eigen::Index a = 0; a < 6; ++a) {
    const double gear = known.actuators[static_cast<std::size_t>(a)].gear_ratio;
    y(a, a) = gear * gear * mo.theta_ddot[a];
    y(a, 6 + a) = smooth_sign(mo.theta_dot[a], known.coulomb_velocity);
    y(a, 12 + a) = mo.theta_dot[a];
  }
  return y;
}

Eigen::Matrix<double, 6, 37> ThesisRegressor::full() const {
  Eigen::Matrix<double, 6, 37> y;
  y << psi_M, psi_PF, psi_L;
  return y;
}

namespace {

/// W of (5.27): I omega_dot + omega x (I omega) = W [I_xx, I_yy, I_zz] for a diagonal I.
Eigen::Matrix3d thesis_w(const Eigen::Vector3d& w, const Eigen::Vector3d& wd) {
  Eigen::Matrix3d m;
  m << wd.x(), -w.y() * w.z(), w.y() * w.z(),  //
      w.x() * w.z(), wd.y(), -w.x() * w.z(),    //
      -w.x() * w.y(), w.x() * w.y(), wd.z();
  return m;
}

/// Columns (m, I_xx, I_yy, I_zz) of the wrench a body needs, at its centre of mass (force) and
/// about it (moment), fixed frame; the centre of mass c is known.
Eigen::Matrix<double, 6, 4> thesis_body(const BodyMotion& b, const Eigen::Vector3d& c,
                                        const Eigen::Vector3d& g, bool body_frame_w) {
  const Eigen::Vector3d cw = b.R * c;
  const Eigen::Vector3d ac = b.acceleration + b.alpha.cross(cw) + b.omega.cross(b.omega.cross(cw));
  Eigen::Matrix<double, 6, 4> y = Eigen::Matrix<double, 6, 4>::Zero();
  y.block<3, 1>(0, 0) = ac - g;
  y.block<3, 3>(3, 1) = body_frame_w
                            ? Eigen::Matrix3d(b.R * thesis_w(b.R.transpose() * b.omega,
                                                             b.R.transpose() * b.alpha))
                            : thesis_w(b.omega, b.alpha);
  return y;
}

}  // namespace

ThesisRegressor thesis_regressor(const geometry::Mechanism& m, const MechanismMotion& mo,
                                 const InertialModel& model, const ThesisVariant& variant) {
  PMLOCI_CHECK_ARG(mo.reachable, "the motion is not reachable");
  ThesisRegressor out;
  const double nm = model.actuators.front().gear_ratio;
  out.psi_M.setZero();
  for (Eigen::Index a = 0; a < 6; ++a) {
    out.psi_M(a, 0) = mo.theta_ddot[a] * nm * nm;
    out.psi_M(a, 1 + a) = smooth_sign(mo.theta_dot[a], model.coulomb_velocity);
    out.psi_M(a, 7 + a) = mo.theta_dot[a];
  }
  const Eigen::PartialPivLU<Matrix6> jt(mo.J.transpose());
  out.psi_PF = jt.solve(thesis_body(mo.platform, Eigen::Vector3d::Zero(), model.gravity,
                                    variant.body_frame_w));
  Eigen::Matrix<double, 6, 20> g = Eigen::Matrix<double, 6, 20>::Zero();
  for (std::size_t i = 0; i < m.legs.size(); ++i) {
    const LegMotion& lm = mo.legs[i];
    Eigen::Matrix<double, 3, 20> psi_i;  // sigma_ij per parameter, j = 1, 2, 3 (5.37)
    for (std::size_t r = 0; r < kMembersPerLeg; ++r) {
      const BodyMotion& b = lm.members[r];
      const Eigen::Vector3d c = model.legs[i][r].com;
      Eigen::Matrix<double, 6, 3> bjr = b.H;  // b_ijr of (5.17): twist per joint rate
      if (variant.com_twist) bjr.topRows<3>() -= skew(b.R * c) * b.H.bottomRows<3>();
      psi_i.middleCols<4>(4 * static_cast<Eigen::Index>(r)) =
          bjr.transpose() * thesis_body(b, c, model.gravity, variant.body_frame_w);
    }
    Eigen::Matrix<double, 3, 6> l = lm.rate_map;  // rows L_ij^T (5.15), j = 1, 2, 3
    if (!variant.include_theta1) l.row(0).setZero();
    g += l.transpose() * psi_i;
  }
  out.psi_L = jt.solve(g);
  return out;
}

Eigen::Matrix<double, 37, 1> thesis_parameters(const InertialModel& model) {
  auto diagonal = [](const RigidBodyInertia& b, const std::string& name) {
    const Eigen::Matrix3d off = b.inertia - Eigen::Matrix3d(b.inertia.diagonal().asDiagonal());
    PMLOCI_CHECK_ARG(off.cwiseAbs().maxCoeff() <= 1e-12 * (1.0 + b.inertia.cwiseAbs().maxCoeff()),
                     name << ": the thesis's parameters need a diagonal inertia tensor (5.23), (5.31)");
  };
  Eigen::Matrix<double, 37, 1> th;
  const ActuatorModel& a0 = model.actuators.front();
  th[0] = a0.rotor_inertia;
  for (int a = 0; a < 6; ++a) {
    const ActuatorModel& act = model.actuators[static_cast<std::size_t>(a)];
    PMLOCI_CHECK_ARG(act.rotor_inertia == a0.rotor_inertia && act.gear_ratio == a0.gear_ratio,
                     "the thesis's I_M, N_M need identical rotors (5.20)");
    th[1 + a] = act.coulomb;
    th[7 + a] = act.viscous;
  }
  PMLOCI_CHECK_ARG(model.platform.com.isZero(0.0), "the thesis puts the platform's centre of mass at C");
  diagonal(model.platform, "platform");
  th.segment<4>(13) << model.platform.mass, model.platform.inertia.diagonal();
  for (std::size_t i = 0; i < model.legs.size(); ++i) {
    for (std::size_t r = 0; r < kMembersPerLeg; ++r) {
      const RigidBodyInertia& b = model.legs[i][r];
      diagonal(b, std::string("member ") + member_label(static_cast<int>(r)));
      const RigidBodyInertia& b0 = model.legs[0][r];
      PMLOCI_CHECK_ARG(b.mass == b0.mass && b.com == b0.com && b.inertia == b0.inertia,
                       "the thesis's Theta^L needs identical legs (5.35)");
      th.segment<4>(17 + 4 * static_cast<Eigen::Index>(r)) << b.mass, b.inertia.diagonal();
    }
  }
  return th;
}

}  // namespace pmloci::dynamics
