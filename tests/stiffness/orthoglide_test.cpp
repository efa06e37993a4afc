// Tests of the Orthoglide examples (stiffness paper, section 4, Table 1) with the surrogate
// parameters of data/stiffness/orthoglide_surrogate.json. Only the paper's qualitative claims
// and closed forms are tested, never its printed numbers (the FEA data are not published).

#include "stiffness/orthoglide.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "stiffness/chain_io.hpp"

namespace {

using namespace pmloci::stiffness;

const OrthoglideParameters& params() {
  static const OrthoglideParameters p =
      load_orthoglide_parameters(PMLOCI_DATA_DIR "/stiffness/orthoglide_surrogate.json");
  return p;
}

// The three points of Table 1: Q0 (isotropic), Q1 and Q2 on the diagonal x = y = z.
const Eigen::Vector3d kQ0(0, 0, 0), kQ1 = Eigen::Vector3d::Constant(-73.65e-3),
                      kQ2 = Eigen::Vector3d::Constant(126.35e-3);

Matrix6 cyclic(const Matrix6& K) {
  // Permutation x -> y -> z -> x of translations and rotations.
  Eigen::Matrix3d P;
  P << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  Matrix6 B = Matrix6::Zero();
  B.topLeftCorner<3, 3>() = P;
  B.bottomRightCorner<3, 3>() = P;
  return B * K * B.transpose();
}

TEST(Orthoglide, LegsEndAtThePlatformPointInBothVariants) {
  // Oracle: the closed-form IK of orthoglide_leg_posture() against forward() of eq. (1).
  for (const Eigen::Vector3d& p : {kQ0, kQ1, kQ2, Eigen::Vector3d(0.05, -0.08, 0.11)}) {
    for (const Chain& c : orthoglide_puu(params(), p)) {
      EXPECT_LT((c.forward().topRightCorner<3, 1>() - p).norm(), 1e-12);
      EXPECT_LT((c.forward().topLeftCorner<3, 3>() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
      EXPECT_EQ(c.spring_count(), 13);  // the 13 x 13 K_theta of eq. (7)
      EXPECT_EQ(c.passive_count(), 4);  // 6 + 4: the 10 x 10 system of (11)
    }
    for (const Chain& c : orthoglide_prpar(params(), p)) {
      EXPECT_LT((c.forward().topRightCorner<3, 1>() - p).norm(), 1e-12);
      EXPECT_EQ(c.passive_count(), 3);  // 6 + 3: the 9 x 9 system (ERRATA)
    }
  }
}

TEST(Orthoglide, ParallelogramAnalyticMatchesTwoBarChainInTheBarFrame) {
  // Oracle: K_Plg of section 4.2 against the VJM of the two bar chains (21), (22), in the frame
  // that rotates with the bars (ERRATA); in the end frame of (20) they differ.
  const Matrix6& bar = params().bar_compliance;
  for (double q : {0.0, 0.2, -0.45, 0.7}) {
    const Matrix6 analytic = parallelogram_stiffness_analytic(bar, params().d, q);
    const Matrix6 numeric = parallelogram_stiffness_two_bar(bar, params().L, params().d, q);
    EXPECT_LT((analytic - numeric).norm(), 1e-9 * analytic.norm()) << "q = " << q;
    if (q != 0.0) {
      const Matrix6 end_frame = rotate_to_local(
          numeric, elementary_transform(Motion::ry, -q).topLeftCorner<3, 3>());
      EXPECT_GT((analytic - end_frame).norm(), 1e-3 * analytic.norm()) << "q = " << q;
    }
  }
}

TEST(Orthoglide, BothParallelogramModelsGiveTheSameManipulator) {
  for (const Eigen::Vector3d& p : {kQ0, kQ1, kQ2}) {
    const Matrix6 a = manipulator_stiffness(orthoglide_prpar(params(), p, ParallelogramModel::analytic));
    const Matrix6 b = manipulator_stiffness(orthoglide_prpar(params(), p, ParallelogramModel::two_bar));
    EXPECT_LT((a - b).norm(), 1e-9 * a.norm());
  }
}

TEST(Orthoglide, CyclicSymmetryOnTheDiagonal) {
  // On x = y = z the three legs are permuted by x -> y -> z: K_m is invariant.
  for (const Eigen::Vector3d& p : {kQ0, kQ1, kQ2}) {
    for (const Matrix6& K : {manipulator_stiffness(orthoglide_puu(params(), p)),
                             manipulator_stiffness(orthoglide_prpar(params(), p))}) {
      EXPECT_LT((cyclic(K) - K).norm(), 1e-9 * K.norm());
    }
  }
}

TEST(Orthoglide, EqualTranslationalComplianceAtTheIsotropicPoint) {
  // Table 1, Q0: both variants give the same k_tran. Closed form at Q0: the legs are mutually
  // orthogonal, along x the x leg alone resists (the U joints / parallelograms of legs y, z let
  // the platform move along x), in series: actuator + foot axial + leg axial, and the doubled
  // 3-PUU section equals the two parallelogram bars: c = c_act + c_foot,11 + L / (2 E A).
  const Matrix6 Cp = manipulator_stiffness(orthoglide_puu(params(), kQ0)).inverse();
  const Matrix6 Cq = manipulator_stiffness(orthoglide_prpar(params(), kQ0)).inverse();
  const double closed = params().actuator_compliance + params().foot_compliance(0, 0) +
                        params().bar_compliance(0, 0) / 2.0;
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_NEAR(Cp(axis, axis), closed, 1e-9 * closed);
    EXPECT_NEAR(Cq(axis, axis), closed, 1e-9 * closed);
  }
}

TEST(Orthoglide, ParallelogramsAreMuchStifferInRotation) {
  // Table 1: the parallelograms reduce the rotational compliance about ten times at Q0, Q1, Q2.
  // With the surrogate data the ratio observed is printed; the claim tested is ratio >= 5.
  for (const Eigen::Vector3d& p : {kQ0, kQ1, kQ2}) {
    const CompliancePair puu = compliance_pair(manipulator_stiffness(orthoglide_puu(params(), p)));
    const CompliancePair prpar =
        compliance_pair(manipulator_stiffness(orthoglide_prpar(params(), p)));
    const double ratio = puu.rotational / prpar.rotational;
    std::printf("point (%g, %g, %g) mm: k_tran %.3g / %.3g mm/N, k_rot %.3g / %.3g rad/(N mm), "
                "ratio %.1f\n",
                1e3 * p.x(), 1e3 * p.y(), 1e3 * p.z(), 1e3 * puu.translational,
                1e3 * prpar.translational, 1e-3 * puu.rotational, 1e-3 * prpar.rotational, ratio);
    EXPECT_GE(ratio, 5.0);
    EXPECT_LE(prpar.translational, puu.translational * (1 + 1e-9));
  }
}

}  // namespace
