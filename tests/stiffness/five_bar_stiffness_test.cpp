// Tests of the VJM stiffness of the five-bar manipulator (thesis: prototype of Table 3.1 and the
// figure geometry b = 207 mm, r = 300 mm; stiffness paper: eqs. (1)-(14)).

#include "stiffness/five_bar_stiffness.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstring>
#include <random>

#include "geometry/jacobians.hpp"
#include "geometry/mechanism_io.hpp"
#include "geometry/orientation.hpp"
#include "loci/type2_locus.hpp"
#include "stiffness/chain_io.hpp"
#include "test_chains.hpp"

namespace {

using namespace pmloci::stiffness;
namespace g = pmloci::geometry;
namespace l = pmloci::loci;
using pmloci::stiffness::testing::expect_jacobians_match_finite_differences;
using pmloci::stiffness::testing::linear_min_energy;

g::Mechanism mechanism(const std::string& file, bool case2) {
  g::Mechanism m = g::load_mechanism(std::string(PMLOCI_DATA_DIR) + "/mechanisms/" + file);
  if (case2) g::set_actuation(m, {g::Joint::theta1, g::Joint::delta_theta3});
  return m;
}

const FiveBarStiffnessModel& model() {
  static const FiveBarStiffnessModel m =
      load_five_bar_model(PMLOCI_DATA_DIR "/stiffness/five_bar_prototype.json");
  return m;
}

/// Seeded reachable poses away from Type I (sin Dth >= 0.1, rho >= 30 mm).
std::vector<g::Pose> poses(const g::Mechanism& m, unsigned seed, int count) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> xy(-0.25, 0.25), z(0.1, 0.45), a(-0.4, 0.4);
  std::vector<g::Pose> out;
  while (static_cast<int>(out.size()) < count) {
    const g::Pose pose = g::Pose::from_euler({xy(rng), xy(rng), z(rng)}, {a(rng), a(rng), a(rng)});
    const g::InverseKinematics ik = g::solve_ik(m, pose);
    if (!ik.reachable) continue;
    bool ok = true;
    for (const auto& k : ik.legs) ok = ok && k.sin_delta > 0.1 && k.rho > 0.03;
    if (ok) out.push_back(pose);
  }
  return out;
}

double lambda_min(const g::Mechanism& m, const g::Pose& pose) {
  Matrix6 K;
  EXPECT_TRUE(five_bar_stiffness(m, model(), pose, K));
  return summarize(K, m.characteristic_length, Eigen::Vector3d::Zero()).lambda_min;
}

double det_A(const g::Mechanism& m, const g::Pose& pose) {
  const g::InverseKinematics ik = g::solve_ik(m, pose);
  return ik.reachable ? g::jacobians(m, ik).det_A : std::nan("");
}

TEST(FiveBarStiffness, LegChainsReachThePoseAndHaveExactJacobians) {
  // Oracles: the thesis's IK (forward() of the chain must give the pose) and central differences.
  for (bool case2 : {false, true}) {
    const g::Mechanism m = mechanism("prototype_table_3_1.json", case2);
    unsigned seed = case2 ? 200 : 100;
    for (const g::Pose& pose : poses(m, seed, 6)) {
      const g::InverseKinematics ik = g::solve_ik(m, pose);
      for (std::size_t i = 0; i < m.legs.size(); ++i) {
        const Chain c = five_bar_leg_chain(m.legs[i], ik.legs[i], pose, model());
        const Transform T = c.forward();
        EXPECT_LT((T.topRightCorner<3, 1>() - pose.p).norm(), 1e-12);
        EXPECT_LT((T.topLeftCorner<3, 3>() - pose.Q).norm(), 1e-12);
        EXPECT_EQ(c.spring_count(), 14);
        EXPECT_EQ(c.passive_count(), 4);
        expect_jacobians_match_finite_differences(c, seed);
        const LegStiffness ls = leg_stiffness(c);
        EXPECT_EQ(ls.passive_rank, 4);
        EXPECT_EQ(ls.rank, 2);
        const Vector6 dt = (Vector6() << 1e-5, -2e-5, 3e-5, 1e-4, 2e-4, -1e-4).finished();
        const double e = linear_min_energy(c, dt);
        EXPECT_NEAR(0.5 * dt.dot(ls.K * dt), e, 1e-8 * e);
      }
    }
  }
}

TEST(FiveBarStiffness, RigidLinksGiveTheActuatorStiffnessJtKJ) {
  // Oracle: with rigid links the VJM reduces to Gosselin's K = k_act J^T J, J the thesis's
  // Jacobian (eq. (2.29), geometry::jacobians), in both actuation cases.
  FiveBarStiffnessModel rigid = model();
  rigid.link1.E *= 1e9;
  rigid.link1.G *= 1e9;
  rigid.link5 = rigid.link1;
  for (bool case2 : {false, true}) {
    const g::Mechanism m = mechanism("prototype_table_3_1.json", case2);
    for (const g::Pose& pose : poses(m, 300, 5)) {
      Matrix6 K;
      ASSERT_TRUE(five_bar_stiffness(m, rigid, pose, K));
      const g::Jacobians J = g::jacobians(m, g::solve_ik(m, pose));
      const Matrix6 expected = rigid.actuator_stiffness * J.J.transpose() * J.J;
      EXPECT_LT((K - expected).norm(), 1e-6 * expected.norm()) << "case " << (case2 ? 2 : 1);
    }
  }
}

/// The reference scale of lambda_min: median over a grid of the section (z, Q).
double median_lambda(const g::Mechanism& m, const Eigen::Matrix3d& Q, double z) {
  const StiffnessMap map = stiffness_map(m, model(), Q, z, {0.0, 0.0}, 0.3, 31,
                                         m.characteristic_length, Eigen::Vector3d::UnitZ(), 2);
  EXPECT_GT(map.reachable, 100);
  return map.median_lambda_min;
}

TEST(FiveBarStiffness, SmallestEigenvalueVanishesOnTheCase1Conic) {
  // Case 1: points of the conic of condition 5a (loci::conic_5a, eqs. (4.16), (A.12)) at a fixed
  // orientation, on the figure geometry of the equilateral family (Table 3.1 links).
  const g::Mechanism m = mechanism("figure_b207_r300.json", false);
  const double z = 0.3;
  int tested = 0;
  for (const g::EulerAngles e : {g::EulerAngles{0.17, 0.52, 0.52}, g::EulerAngles{-0.4, 0.2, -0.3}}) {
    const Eigen::Matrix3d Q = g::rotation_from_euler(e);
    const double median = median_lambda(m, Q, z);
    const l::Conic5a conic = l::conic_5a(m, Q);
    const double* E = conic.E;
    for (double y = -0.2; y <= 0.2; y += 0.02) {
      // E1 x^2 + (E3 y + E4) x + (E2 y^2 + E5 y + E6) = 0.
      const double a = E[0], b = E[2] * y + E[3], c = E[1] * y * y + E[4] * y + E[5];
      const double disc = b * b - 4 * a * c;
      if (disc < 0 || a == 0.0) continue;
      for (double sign : {-1.0, 1.0}) {
        const double x = (-b + sign * std::sqrt(disc)) / (2 * a);
        const g::Pose pose{Eigen::Vector3d(x, y, z), Q};
        const g::InverseKinematics ik = g::solve_ik(m, pose);
        if (!ik.reachable) continue;
        bool type1 = false;
        for (const auto& k : ik.legs) type1 = type1 || k.sin_delta < 0.05 || k.rho < 0.01;
        if (type1) continue;
        EXPECT_LT(lambda_min(m, pose), 1e-8 * median) << "x = " << x << ", y = " << y;
        ++tested;
      }
    }
  }
  EXPECT_GT(tested, 10);
}

/// Roots of det A along x at (y, z, Q), by bisection on sign changes of a 2 mm scan.
std::vector<double> det_A_roots(const g::Mechanism& m, double y, double z, const Eigen::Matrix3d& Q) {
  std::vector<double> roots;
  double x0 = -0.3, f0 = det_A(m, {Eigen::Vector3d(x0, y, z), Q});
  for (double x1 = x0 + 0.002; x1 <= 0.3; x1 += 0.002) {
    const double f1 = det_A(m, {Eigen::Vector3d(x1, y, z), Q});
    if (!std::isnan(f0) && !std::isnan(f1) && f0 * f1 < 0) {
      double lo = x0, hi = x1, flo = f0;
      for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
        const double mid = 0.5 * (lo + hi);
        const double fm = det_A(m, {Eigen::Vector3d(mid, y, z), Q});
        if (std::isnan(fm)) break;
        if (fm * flo <= 0) {
          hi = mid;
        } else {
          lo = mid;
          flo = fm;
        }
      }
      roots.push_back(0.5 * (lo + hi));
    }
    x0 = x1;
    f0 = f1;
  }
  return roots;
}

TEST(FiveBarStiffness, SmallestEigenvalueVanishesOnTheCase2Locus) {
  // Case 2 (theta1, Dtheta3): roots of det A2 (geometry::jacobians) along lines, which are also
  // roots of the generated case-2 kernel (loci::type2_locus_case2).
  const g::Mechanism m = mechanism("figure_b207_r300.json", true);
  const l::Type2Locus locus = l::type2_locus_case2(m);
  const double z = 0.3;
  int tested = 0;
  for (const g::EulerAngles e : {g::EulerAngles{0.17, 0.52, 0.52}, g::EulerAngles{0.3, -0.2, 0.1}}) {
    const Eigen::Matrix3d Q = g::rotation_from_euler(e);
    const double median = median_lambda(m, Q, z);
    for (double y = -0.2; y <= 0.2; y += 0.04) {
      for (double x : det_A_roots(m, y, z, Q)) {
        const g::Pose pose{Eigen::Vector3d(x, y, z), Q};
        const g::InverseKinematics ik = g::solve_ik(m, pose);
        bool type1 = false;
        for (const auto& k : ik.legs) type1 = type1 || k.sin_delta < 0.05 || k.rho < 0.01;
        if (type1) continue;
        // The generated kernel changes sign across the root too.
        const double before = locus.det_basis({Eigen::Vector3d(x - 1e-6, y, z), Q});
        const double after = locus.det_basis({Eigen::Vector3d(x + 1e-6, y, z), Q});
        EXPECT_LT(before * after, 0.0) << "x = " << x << ", y = " << y;
        EXPECT_LT(lambda_min(m, pose), 1e-8 * median) << "x = " << x << ", y = " << y;
        ++tested;
      }
    }
  }
  EXPECT_GT(tested, 5);
}

TEST(FiveBarStiffness, SmallestEigenvalueIsQuadraticInDetA) {
  // Independent oracle: near a Type II root, K_m = W D W^T with W the leg wrenches (rows of A), so
  // lambda_min ~ c det(A)^2: the ratio lambda_min / det(A)^2 tends to a constant.
  for (bool case2 : {false, true}) {
    const g::Mechanism m = mechanism("figure_b207_r300.json", case2);
    const Eigen::Matrix3d Q = g::rotation_from_euler({0.17, 0.52, 0.52});
    const std::vector<double> roots = det_A_roots(m, 0.0, 0.3, Q);
    ASSERT_FALSE(roots.empty());
    const double x = roots.front();
    double ratio[3];
    int k = 0;
    for (double s : {1e-4, 1e-5, 1e-6}) {
      const g::Pose pose{Eigen::Vector3d(x + s, 0.0, 0.3), Q};
      const double d = det_A(m, pose);
      ratio[k++] = lambda_min(m, pose) / (d * d);
    }
    EXPECT_NEAR(ratio[1] / ratio[0], 1.0, 0.02) << "case " << (case2 ? 2 : 1);
    EXPECT_NEAR(ratio[2] / ratio[1], 1.0, 0.002) << "case " << (case2 ? 2 : 1);
  }
}

TEST(FiveBarStiffness, SmallestEigenvalueStaysAwayFromZeroOffTheLoci) {
  // Grid points of the section farther than 5 mm from every Type II locus (no sign change of
  // det A on the 8 points of the 5 mm square around them, and |det A| not smaller there than at
  // the point's 5 mm neighbours would allow) and from Type I (sin Dth >= 0.1, rho >= 30 mm).
  for (bool case2 : {false, true}) {
    const g::Mechanism m = mechanism("figure_b207_r300.json", case2);
    const double z = 0.3;
    const Eigen::Matrix3d Q = g::rotation_from_euler({0.17, 0.52, 0.52});
    const double median = median_lambda(m, Q, z);
    int tested = 0;
    for (double x = -0.28; x <= 0.28; x += 0.02) {
      for (double y = -0.28; y <= 0.28; y += 0.02) {
        const g::Pose pose{Eigen::Vector3d(x, y, z), Q};
        const g::InverseKinematics ik = g::solve_ik(m, pose);
        if (!ik.reachable) continue;
        bool away = true;
        for (const auto& k : ik.legs) away = away && k.sin_delta >= 0.1 && k.rho >= 0.03;
        const double d0 = det_A(m, pose);
        for (double dx : {-0.005, 0.0, 0.005}) {
          for (double dy : {-0.005, 0.0, 0.005}) {
            const double d = det_A(m, {Eigen::Vector3d(x + dx, y + dy, z), Q});
            away = away && !std::isnan(d) && d * d0 > 0;
          }
        }
        if (!away) continue;
        EXPECT_GT(lambda_min(m, pose), 1e-3 * median) << "x = " << x << ", y = " << y;
        ++tested;
      }
    }
    EXPECT_GT(tested, 50) << "case " << (case2 ? 2 : 1);
  }
}

TEST(FiveBarStiffness, MapIsBitIdenticalForAnyThreadCountAndMatchesPointwise) {
  const g::Mechanism m = mechanism("prototype_table_3_1.json", false);
  const Eigen::Matrix3d Q = g::rotation_from_euler({0.1, 0.05, -0.1});
  const Eigen::Vector3d u(1, 1, 0);
  const double L = m.characteristic_length;
  const StiffnessMap one = stiffness_map(m, model(), Q, 0.3, {0.01, -0.02}, 0.25, 17, L, u, 1);
  for (unsigned threads : {2u, 3u, 0u}) {
    const StiffnessMap other = stiffness_map(m, model(), Q, 0.3, {0.01, -0.02}, 0.25, 17, L, u, threads);
    for (const auto& [a, b] : {std::pair{&one.lambda_min, &other.lambda_min},
                               std::pair{&one.translational, &other.translational},
                               std::pair{&one.rotational, &other.rotational},
                               std::pair{&one.directional, &other.directional}}) {
      EXPECT_EQ(0, std::memcmp(a->data(), b->data(), sizeof(double) * static_cast<std::size_t>(a->size())));
    }
  }
  int reachable = 0;
  for (int i = 0; i < 17; ++i) {
    for (int j = 0; j < 17; ++j) {
      const g::Pose pose{Eigen::Vector3d(one.x[static_cast<std::size_t>(i)], one.y[static_cast<std::size_t>(j)], 0.3), Q};
      Matrix6 K;
      const bool ok = five_bar_stiffness(m, model(), pose, K);
      EXPECT_EQ(ok, g::solve_ik(m, pose).reachable);
      EXPECT_EQ(std::isnan(one.lambda_min(i, j)), !ok);
      if (!ok) continue;
      ++reachable;
      const StiffnessSummary s = summarize(K, L, u);
      EXPECT_EQ(s.lambda_min, one.lambda_min(i, j));
      // Directional compliance: u^T C_tt u lies between the extreme eigenvalues of C_tt.
      EXPECT_LE(s.directional_compliance, s.translational_compliance * (1 + 1e-12));
      const Matrix6 C = K.inverse();
      const Eigen::Vector3d n = u.normalized();
      EXPECT_NEAR(s.directional_compliance, n.dot(C.topLeftCorner<3, 3>() * n), 1e-9 * s.directional_compliance);
    }
  }
  EXPECT_EQ(reachable, one.reachable);
  EXPECT_GT(reachable, 50);
  EXPECT_THROW(stiffness_map(m, model(), Q, 0.3, {0, 0}, 0.25, 1, L, u), std::invalid_argument);
  EXPECT_THROW(stiffness_map(m, model(), Q, 0.3, {0, 0}, -1, 5, L, u), std::invalid_argument);
}

TEST(FiveBarStiffness, HomogeneousStiffnessScalesRotations) {
  Matrix6 K = Matrix6::Identity();
  const Matrix6 Kh = homogeneous_stiffness(K, 0.2);
  EXPECT_DOUBLE_EQ(Kh(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(Kh(4, 4), 25.0);
  EXPECT_THROW(homogeneous_stiffness(K, 0.0), std::invalid_argument);
}

}  // namespace
