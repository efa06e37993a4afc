// Speed of the locus derivation and of the generated kernels, with ratios measured in one run.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include <Eigen/LU>

#include "geometry/actuated_line_basis.hpp"
#include "geometry/jacobians.hpp"
#include "geometry/mechanism_io.hpp"
#include "geometry/orientation.hpp"
#include "loci/generated/type2_family.gen.hpp"
#include "loci/type2_locus.hpp"
#include "symbolic/ginac_bridge.hpp"
#include "symbolic/locus_table.hpp"
#include "symbolic/type2_derivation.hpp"

namespace {

using namespace pmloci;

// Both cases for the symbolic family: expansion + content/primitive split + irreducibility
// certificate + parallel-platform factorisation.
void BM_DeriveFamilyBothCases(benchmark::State& state) {
  for (auto _ : state) {
    for (auto c : {symbolic::ActuationCase::case1, symbolic::ActuationCase::case2}) {
      const symbolic::Polynomial d = symbolic::type2_determinant(symbolic::family_legs(), c);
      const auto split = symbolic::split_content(d, {symbolic::Var::x, symbolic::Var::y, symbolic::Var::z});
      const auto par = symbolic::factor_polynomial(
          d.substitute(symbolic::Var::stheta, mpq_class(0)).substitute(symbolic::Var::ctheta, mpq_class(1))
              .substitute(symbolic::Var::spsi, mpq_class(0)).substitute(symbolic::Var::cpsi, mpq_class(1)));
      benchmark::DoNotOptimize(split.primitive.size() + par.size());
    }
  }
}
BENCHMARK(BM_DeriveFamilyBothCases)->Unit(benchmark::kMillisecond);

const geometry::Mechanism& asymmetric() {
  static const geometry::Mechanism m = [] {
    geometry::Mechanism p =
        geometry::load_mechanism(std::string(PMLOCI_DATA_DIR) + "/mechanisms/prototype_table_3_1.json");
    p.legs[0].base += Eigen::Vector3d(0.013, -0.021, 0.004);
    p.legs[1].platform += Eigen::Vector3d(-0.011, 0.007, 0.0);
    p.legs[2].base += Eigen::Vector3d(0.02, 0.015, -0.01);
    return p;
  }();
  return m;
}

void BM_DeriveNumericMechanismBothCases(benchmark::State& state) {
  for (auto _ : state) {
    for (auto c : {symbolic::ActuationCase::case1, symbolic::ActuationCase::case2}) {
      const symbolic::Polynomial d = symbolic::type2_determinant(symbolic::mechanism_legs(asymmetric()), c);
      benchmark::DoNotOptimize(symbolic::split_content(d, {symbolic::Var::x, symbolic::Var::y, symbolic::Var::z}).content.size());
    }
  }
}
BENCHMARK(BM_DeriveNumericMechanismBothCases)->Unit(benchmark::kMillisecond);

struct Point {
  double x, y, z;
};
std::vector<Point> points() {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.2, 0.2), z(0.1, 0.5);
  std::vector<Point> p(1024);
  for (auto& q : p) q = {u(rng), u(rng), z(rng)};
  return p;
}
const double kB = 0.207, kR = 0.3;
const double kT[6] = {std::cos(0.17), std::sin(0.17), std::cos(0.52), std::sin(0.52), std::cos(0.52), std::sin(0.52)};

// S_Q at a point from the generated kernel at a fixed orientation (coefficients hoisted).
void BM_Case2KernelAtPoint(benchmark::State& state) {
  const auto ps = points();
  double c[loci::generated::type2_case2_det_size];
  loci::generated::type2_case2_det_coefficients(kB, kR, kT[0], kT[1], kT[2], kT[3], kT[4], kT[5], c);
  std::size_t i = 0;
  for (auto _ : state) {
    const Point& p = ps[i++ & 1023];
    // The kernel's Horner with the coefficients of the fixed orientation.
    benchmark::DoNotOptimize(loci::generated::type2_case2_det_horner(c, p.x, p.y, p.z));
  }
}
BENCHMARK(BM_Case2KernelAtPoint);

// Baseline: build the 6x6 A2 from the line basis at the point and take its determinant (Eigen).
void BM_Case2KernelWithCoefficientsAtPoint(benchmark::State& state) {
  const auto ps = points();
  std::size_t i = 0;
  for (auto _ : state) {
    const Point& p = ps[i++ & 1023];
    benchmark::DoNotOptimize(loci::generated::type2_case2_det(kB, kR, kT[0], kT[1], kT[2], kT[3],
                                                              kT[4], kT[5], p.x, p.y, p.z));
  }
}
BENCHMARK(BM_Case2KernelWithCoefficientsAtPoint);

void BM_Case2EigenDetAtPoint(benchmark::State& state) {
  const auto ps = points();
  geometry::Mechanism m =
      geometry::load_mechanism(std::string(PMLOCI_DATA_DIR) + "/mechanisms/figure_b207_r300.json");
  geometry::set_actuation(m, {geometry::Joint::theta1, geometry::Joint::delta_theta3});
  const auto legs = geometry::line_basis_legs<double>(m);
  const Eigen::Matrix3d Q = geometry::rotation_from_euler({0.17, 0.52, 0.52});
  std::size_t i = 0;
  for (auto _ : state) {
    const Point& p = ps[i++ & 1023];
    const auto lines = geometry::actuated_line_basis(legs, Eigen::Vector3d(p.x, p.y, p.z), Q);
    Eigen::Matrix<double, 6, 6> A;
    for (int k = 0; k < 6; ++k) A.row(k) = lines[static_cast<std::size_t>(k)].coordinates().transpose();
    benchmark::DoNotOptimize(A.partialPivLu().determinant());
  }
}
BENCHMARK(BM_Case2EigenDetAtPoint);

// det_basis at a general pose (position and orientation change at every point), both cases:
// the structured line-basis determinant of Type2Locus::det_basis() for the family kernels and
// for a derived table, next to the polynomial route and the Eigen baseline (build the 6 x 6
// basis matrix A, LU determinant). Ratios in the closing note.
std::vector<geometry::Pose> general_poses() {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.1, 0.1), z(0.2, 0.4), a(-0.8, 0.8);
  std::vector<geometry::Pose> poses;
  for (int i = 0; i < 1024; ++i) {
    poses.push_back(geometry::Pose::from_euler({u(rng), u(rng), z(rng)}, {a(rng), a(rng), a(rng)}));
  }
  return poses;
}

loci::ActuationCase bench_case(const benchmark::State& state) {
  return state.range(0) == 1 ? loci::ActuationCase::case1 : loci::ActuationCase::case2;
}

geometry::Mechanism figure_mechanism(loci::ActuationCase c) {
  geometry::Mechanism m =
      geometry::load_mechanism(std::string(PMLOCI_DATA_DIR) + "/mechanisms/figure_b207_r300.json");
  if (c == loci::ActuationCase::case2) {
    geometry::set_actuation(m, {geometry::Joint::theta1, geometry::Joint::delta_theta3});
  }
  return m;
}

void BM_GeneralPoseEigenDet(benchmark::State& state) {
  const auto poses = general_poses();
  const auto legs = geometry::line_basis_legs<double>(figure_mechanism(bench_case(state)));
  std::size_t i = 0;
  for (auto _ : state) {
    const geometry::Pose& pose = poses[i++ & 1023];
    const auto lines = geometry::actuated_line_basis(legs, pose.p, pose.Q);
    Eigen::Matrix<double, 6, 6> A;
    for (int k = 0; k < 6; ++k) A.row(k) = lines[static_cast<std::size_t>(k)].coordinates().transpose();
    benchmark::DoNotOptimize(A.partialPivLu().determinant());
  }
}
BENCHMARK(BM_GeneralPoseEigenDet)->Arg(1)->Arg(2);

void BM_GeneralPoseFamilyPolynomial(benchmark::State& state) {
  const auto poses = general_poses();
  const loci::Type2Locus locus = loci::Type2Locus::family(figure_mechanism(bench_case(state)), bench_case(state));
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(locus.det_basis_polynomial(poses[i++ & 1023]));
}
BENCHMARK(BM_GeneralPoseFamilyPolynomial)->Arg(1)->Arg(2);

void BM_GeneralPoseFamilyDetBasis(benchmark::State& state) {
  const auto poses = general_poses();
  const loci::Type2Locus locus = loci::Type2Locus::family(figure_mechanism(bench_case(state)), bench_case(state));
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(locus.det_basis(poses[i++ & 1023]));
}
BENCHMARK(BM_GeneralPoseFamilyDetBasis)->Arg(1)->Arg(2);

void BM_GeneralPoseTableDetBasis(benchmark::State& state) {
  const auto poses = general_poses();
  const auto c = state.range(0) == 1 ? symbolic::ActuationCase::case1 : symbolic::ActuationCase::case2;
  const loci::Type2Locus locus = loci::Type2Locus::from_table(symbolic::derive_case(asymmetric(), c).table);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(locus.det_basis(poses[i++ & 1023]));
}
BENCHMARK(BM_GeneralPoseTableDetBasis)->Arg(1)->Arg(2);

// The conic at a fixed orientation: points per second (items/s).
void BM_ConicPoints(benchmark::State& state) {
  const auto ps = points();
  double c[loci::generated::type2_case1_conic_size];
  loci::generated::type2_case1_conic_coefficients(kB, kR, kT[0], kT[1], kT[2], kT[3], kT[4], kT[5], c);
  for (auto _ : state) {
    double acc = 0.0;
    for (const Point& p : ps) acc += loci::generated::type2_case1_conic_horner(c, p.x, p.y);
    benchmark::DoNotOptimize(acc);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * 1024);
}
BENCHMARK(BM_ConicPoints);

}  // namespace
