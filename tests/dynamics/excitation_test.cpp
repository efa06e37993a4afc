// Exciting trajectories (section 5.3.2): the optimised Fourier trajectory against the thesis's
// sequential identification motions.
#include "dynamics/excitation.hpp"

#include <gtest/gtest.h>

#include <iostream>

#include "dynamics/identification.hpp"
#include "dynamics/inverse_dynamics.hpp"
#include "tests/dynamics/test_dynamics.hpp"

namespace pmloci::test {
namespace {

struct Fixture {
  geometry::Mechanism m = geometry::load_mechanism(dynamics_prototype_path());
  dynamics::InertialModel model = prototype_inertial_model(m);
  dynamics::BaseParameters base;
  Fixture() {
    model.gravity = Eigen::Vector3d(0, 0, -9.81);
    base = dynamics::base_parameters(m, model, {}, dynamics::sample_states(m, 3, 80));
  }
};

dynamics::FourierTrajectory fourier(const Eigen::Matrix<double, 6, 1>& amplitude) {
  dynamics::FourierTrajectory tr;
  tr.q0 << 0.0, 0.0, 0.35, 0.3, 0.0, 0.0;
  tr.base_frequency = M_PI;
  tr.a.resize(6, 3);
  tr.b.resize(6, 3);
  for (int k = 0; k < 6; ++k) {
    for (int l = 0; l < 3; ++l) {
      tr.a(k, l) = amplitude[k] * M_PI * (l + 1) * 0.5 * std::cos(1.3 * k + 0.7 * l);
      tr.b(k, l) = amplitude[k] * M_PI * (l + 1) * 0.5 * std::sin(2.1 * k + 0.3 * l);
    }
  }
  return tr;
}

/// Rank (Gram-Schmidt on unit columns, tolerance 1e-7) and scaled condition of a stack.
std::pair<int, double> rank_and_condition(const Eigen::MatrixXd& w) {
  const Eigen::VectorXd n = w.colwise().norm();
  Eigen::MatrixXd q(w.rows(), 0);
  for (Eigen::Index j = 0; j < w.cols(); ++j) {
    if (n[j] == 0.0) continue;
    Eigen::VectorXd v = w.col(j) / n[j];
    for (int p = 0; p < 2; ++p) v -= q * (q.transpose() * v);
    if (v.norm() > 1e-7) {
      q.conservativeResize(Eigen::NoChange, q.cols() + 1);
      q.col(q.cols() - 1) = v.normalized();
    }
  }
  return {static_cast<int>(q.cols()), dynamics::scaled_condition(w)};
}

TEST(Excitation, OptimisedFourierVersusTheThesisMotions) {
  const Fixture f;
  const auto nb = static_cast<int>(f.base.base.size());
  // Feasibility here: reachable with margins (the CLI adds the constraints of chapter 3 and the
  // Type II distance).
  auto feasible = [&](const dynamics::PlatformState& st) {
    for (const auto& leg : f.m.legs) {
      const auto k = geometry::solve_leg_ik(leg, st.pose);
      if (k.status != geometry::LegStatus::ok || k.sin_delta < 0.15 || k.rho < 0.03) return false;
    }
    return true;
  };
  Eigen::Matrix<double, 6, 1> amp;
  amp << 0.03, 0.03, 0.03, 0.12, 0.12, 0.12;
  const dynamics::FourierTrajectory start = fourier(amp);
  dynamics::ExcitationOptions o;
  o.iterations = 120;
  const dynamics::ExcitationResult opt = dynamics::optimise_excitation(f.m, f.model, f.base, start, feasible, o);
  EXPECT_LE(opt.condition, opt.initial_condition);
  const Eigen::MatrixXd w_opt = dynamics::stacked_base_regressor(f.m, f.model, f.base, opt.trajectory, 60, feasible);
  ASSERT_GT(w_opt.rows(), 0);
  EXPECT_EQ(rank_and_condition(w_opt).first, nb);

  // The thesis's motions (5.3.2): (1) joint-space motions of one actuator at a time, (2) pure
  // platform rotations about x, y, z, (3) a pure translation.
  std::vector<Eigen::MatrixXd> blocks;
  const dynamics::PlatformState centre = start.state(0.0);
  const dynamics::MechanismMotion mc = dynamics::compute_motion(f.m, centre);
  Eigen::MatrixXd w1(0, nb);
  for (int a = 0; a < 6; ++a) {
    for (int k = 0; k < 20; ++k) {
      const double t = 2.0 * k / 20, w = M_PI;
      dynamics::Vector6 th = mc.theta, thd = dynamics::Vector6::Zero(), thdd = thd;
      th[a] += 0.1 * std::sin(w * t);
      thd[a] = 0.1 * w * std::cos(w * t);
      thdd[a] = -0.1 * w * w * std::sin(w * t);
      const auto st = dynamics::platform_state_from_joints(f.m, th, thd, thdd, centre.pose);
      ASSERT_TRUE(st.has_value());
      w1.conservativeResize(w1.rows() + 6, Eigen::NoChange);
      w1.bottomRows<6>() = f.base.base_columns(
          dynamics::regressor(f.m, dynamics::compute_motion(f.m, *st), f.base.layout, f.model));
    }
  }
  Eigen::Matrix<double, 6, 1> rot, trans;
  rot << 0, 0, 0, 0.12, 0.12, 0.12;
  trans << 0.03, 0.03, 0.03, 0, 0, 0;
  const Eigen::MatrixXd w2 = dynamics::stacked_base_regressor(f.m, f.model, f.base, fourier(rot), 60, feasible);
  const Eigen::MatrixXd w3 = dynamics::stacked_base_regressor(f.m, f.model, f.base, fourier(trans), 60, feasible);
  ASSERT_GT(w2.rows(), 0);
  ASSERT_GT(w3.rows(), 0);
  Eigen::MatrixXd all(w1.rows() + w2.rows() + w3.rows(), nb);
  all << w1, w2, w3;
  const auto r1 = rank_and_condition(w1), r2 = rank_and_condition(w2), r3 = rank_and_condition(w3),
             ra = rank_and_condition(all), ro = rank_and_condition(w_opt);
  std::cout << "base parameters " << nb << "; rank/condition: joint motions " << r1.first << "/"
            << r1.second << ", rotations " << r2.first << "/" << r2.second << ", translation "
            << r3.first << "/" << r3.second << ", the three stacked " << ra.first << "/" << ra.second
            << "; Fourier start " << opt.initial_condition << ", optimised " << ro.first << "/"
            << ro.second << "\n";
  // Each of the thesis's motion types alone leaves base parameters unexcited.
  EXPECT_LT(r2.first, nb);
  EXPECT_LT(r3.first, nb);
}

}  // namespace
}  // namespace pmloci::test
