// Speed of the kinematic kernels. The figure of merit is the ratio to a straightforward Eigen
// MatrixXd implementation of the same formulas, measured in the same run.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include "geometry/forward_kinematics.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "geometry/jacobians.hpp"
#include "geometry/mechanism_io.hpp"
#include "geometry/orientation.hpp"

namespace {

using namespace pmloci::geometry;

const Mechanism& prototype() {
  static const Mechanism m =
      load_mechanism(std::string(PMLOCI_DATA_DIR) + "/mechanisms/prototype_table_3_1.json");
  return m;
}

/// 256 reachable, regular poses of the prototype (seeded).
const std::vector<Pose>& poses() {
  static const std::vector<Pose> ps = [] {
    std::vector<Pose> out;
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> xy(-0.15, 0.15), z(0.15, 0.45), a(-0.4, 0.4);
    while (out.size() < 256) {
      const Pose p = Pose::from_euler({xy(rng), xy(rng), z(rng)}, {a(rng), a(rng), a(rng)});
      const InverseKinematics ik = solve_ik(prototype(), p);
      if (ik.reachable && dexterity(jacobians(prototype(), ik).J, 0.2) > 0.02) out.push_back(p);
    }
    return out;
  }();
  return ps;
}

// pmloci: IK of all legs + 6 x 6 J + det, allocation-free (jacobian6).
void BM_IkJacobianDet(benchmark::State& state) {
  const Mechanism& m = prototype();
  const auto& ps = poses();
  Eigen::Matrix<double, 6, 6> J;
  double det = 0.0;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(jacobian6(m, ps[i++ & 255], J, det));
    benchmark::DoNotOptimize(det);
  }
}
BENCHMARK(BM_IkJacobianDet);

// Baseline: the same formulas (2.1), (2.6)-(2.14), (2.24)-(2.25), (2.29) written plainly with
// Eigen MatrixXd / VectorXd, trigonometric functions for every angle, determinant by LU.
double baseline_det(const Mechanism& m, const Pose& pose) {
  Eigen::MatrixXd J(6, 6);
  for (int i = 0; i < 3; ++i) {
    const Leg& leg = m.legs[static_cast<std::size_t>(i)];
    Eigen::VectorXd qb = pose.Q * leg.platform;
    Eigen::VectorXd s = pose.p + qb - leg.base;
    const double M2 = s.squaredNorm();
    const double rho = std::sqrt(s[0] * s[0] + s[1] * s[1]);
    const double t1 = std::atan2(-s[0] / rho, s[1] / rho);
    const double cd = (M2 - leg.l5 * leg.l5 - leg.l1 * leg.l1) / (2 * leg.l5 * leg.l1);
    const double d = std::acos(cd);
    Eigen::MatrixXd T(2, 2);
    T << leg.l1 * std::cos(d) + leg.l5, leg.l1 * std::sin(d), -leg.l1 * std::sin(d),
        leg.l1 * std::cos(d) + leg.l5;
    Eigen::VectorXd sp(2);
    sp << rho, s[2];
    Eigen::VectorXd cs = T * sp / M2;
    const double t2 = std::atan2(cs[1], cs[0]), t3 = t2 + d;
    Eigen::VectorXd v2(3), v3(3);
    v2 << -std::sin(t1) * std::cos(t3), std::cos(t1) * std::cos(t3), std::sin(t3);
    v2 /= leg.l5 * std::sin(d);
    v3 << -std::sin(t1) * std::cos(t2), std::cos(t1) * std::cos(t2), std::sin(t2);
    v3 /= -leg.l1 * std::sin(d);
    Eigen::Vector3d q3 = qb;
    J.block(i, 0, 1, 3) = v2.transpose();
    J.block(i, 3, 1, 3) = q3.cross(Eigen::Vector3d(v2)).transpose();
    J.block(i + 3, 0, 1, 3) = v3.transpose();
    J.block(i + 3, 3, 1, 3) = q3.cross(Eigen::Vector3d(v3)).transpose();
  }
  return J.determinant();
}

void BM_IkJacobianDet_MatrixXdBaseline(benchmark::State& state) {
  const Mechanism& m = prototype();
  const auto& ps = poses();
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(baseline_det(m, ps[i++ & 255]));
}
BENCHMARK(BM_IkJacobianDet_MatrixXdBaseline);

// The full result structure (J, A, B, lines, determinants), as the CLI uses it.
void BM_IkAndJacobians(benchmark::State& state) {
  const Mechanism& m = prototype();
  const auto& ps = poses();
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(jacobians(m, solve_ik(m, ps[i++ & 255])).det_J);
}
BENCHMARK(BM_IkAndJacobians);

// Newton FK from 5 mm / 5 deg away; items/s = solves per second.
void BM_NewtonFk(benchmark::State& state) {
  const Mechanism& m = prototype();
  const auto& ps = poses();
  std::vector<Eigen::VectorXd> targets;
  std::vector<Pose> starts;
  std::mt19937 rng(2);
  std::normal_distribution<double> g;
  for (const Pose& p : ps) {
    targets.push_back(solve_ik(m, p).actuated);
    const Eigen::Vector3d dp = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized() * 0.005;
    const Eigen::Vector3d w = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized() * (5 * M_PI / 180);
    starts.push_back(Pose{p.p + dp, rotation_exp(w) * p.Q});
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & 255;
    benchmark::DoNotOptimize(solve_fk_newton(m, targets[k], starts[k]).iterations);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_NewtonFk);

}  // namespace

BENCHMARK_MAIN();
