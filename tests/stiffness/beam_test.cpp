// Tests of the element compliances (stiffness paper, section 3, eq. (14)).

#include "stiffness/beam.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "stiffness/vjm_chain.hpp"

namespace {

using namespace pmloci::stiffness;

const BeamSection kSteelTube = tube_section(210e9, 81e9, 0.04, 0.03);

TEST(Beam, CompliancePrintedEntries) {
  // eq. (14) entries, and the cantilever closed forms they encode (tip deflection F L^3 / 3EI).
  const double L = 0.3;
  const Matrix6 C = beam_compliance(kSteelTube, L);
  const double E = kSteelTube.E, I = kSteelTube.Iz;
  EXPECT_DOUBLE_EQ(C(0, 0), L / (E * kSteelTube.A));
  EXPECT_DOUBLE_EQ(C(1, 1), L * L * L / (3 * E * I));
  EXPECT_DOUBLE_EQ(C(1, 5), L * L / (2 * E * I));
  EXPECT_DOUBLE_EQ(C(2, 4), -L * L / (2 * E * kSteelTube.Iy));
  EXPECT_DOUBLE_EQ(C(3, 3), L / (kSteelTube.G * kSteelTube.J));
  EXPECT_NO_THROW(check_compliance(C, "beam"));
  // Tube section closed forms: A = pi/4 (D^2 - d^2), I = pi/64 (D^4 - d^4).
  EXPECT_NEAR(kSteelTube.A, M_PI / 4 * (0.04 * 0.04 - 0.03 * 0.03), 1e-18);
  EXPECT_NEAR(kSteelTube.Iy, M_PI / 64 * (std::pow(0.04, 4) - std::pow(0.03, 4)), 1e-22);
}

TEST(Beam, BeamEqualsTwoHalvesInSeries) {
  // Oracle: a clamped beam of length L equals two collinear beams of L/2 clamped in series.
  for (double L : {0.1, 0.35, 1.0}) {
    const Matrix6 whole = beam_compliance(kSteelTube, L);
    const Matrix6 half = beam_compliance(kSteelTube, L / 2);
    Transform T = Transform::Identity();
    T(0, 3) = L / 2;
    const Matrix6 series = series_compliance(half, T, half);
    EXPECT_LT((series - whole).cwiseAbs().maxCoeff(), 1e-12 * whole.cwiseAbs().maxCoeff()) << L;
    // Ten segments as well.
    Matrix6 acc = beam_compliance(kSteelTube, L / 10);
    Transform step = Transform::Identity();
    step(0, 3) = L / 10;
    for (int k = 1; k < 10; ++k) acc = series_compliance(acc, step, beam_compliance(kSteelTube, L / 10));
    EXPECT_LT((acc - whole).cwiseAbs().maxCoeff(), 1e-11 * whole.cwiseAbs().maxCoeff()) << L;
  }
}

TEST(Beam, SeriesMatchesVjmChainOfTwoSprings) {
  // Oracle: a chain V_s(C_a) T(a->b) V_s(C_b) has no passive joint, so K = (J C J^T)^{-1}, i.e.
  // its compliance must be the series compliance (expressed at b in world axes; here world = a
  // axes at the base since the chain starts there).
  const Matrix6 Ca = beam_compliance(kSteelTube, 0.2);
  const Matrix6 Cb = beam_compliance(tube_section(70e9, 26e9, 0.03, 0.0), 0.15);
  Transform T = Transform::Identity();
  T.topLeftCorner<3, 3>() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(0, 0, 1)).toRotationMatrix();
  T.topRightCorner<3, 1>() = Eigen::Vector3d(0.1, 0.05, -0.02);
  Chain c;
  c.add_spring6(Ca);
  c.add_constant(T);
  c.add_spring6(Cb);
  const Matrix6 K = leg_stiffness(c).K;
  // The chain's K is in world axes at b; rotate to b's axes.
  const Matrix6 C_chain_b = rotate_to_local(K, T.topLeftCorner<3, 3>()).inverse();
  const Matrix6 C_series = series_compliance(Ca, T, Cb);
  EXPECT_LT((C_chain_b - C_series).cwiseAbs().maxCoeff(), 1e-9 * C_series.cwiseAbs().maxCoeff());
}

TEST(Beam, ComplianceChecksRejectBadMatrices) {
  Matrix6 C = Matrix6::Identity();
  C(0, 0) = -1.0;
  EXPECT_THROW(check_compliance(C, "C"), std::invalid_argument);
  C = Matrix6::Identity();
  C(1, 2) = 0.1;
  EXPECT_THROW(check_compliance(C, "C"), std::invalid_argument);
  C = Matrix6::Identity();
  C(3, 3) = std::nan("");
  EXPECT_THROW(check_compliance(C, "C"), std::invalid_argument);
  EXPECT_NO_THROW(check_compliance(Matrix6::Zero(), "rigid"));  // PSD: a rigid element
  EXPECT_THROW(beam_compliance(kSteelTube, 0.0), std::invalid_argument);
  EXPECT_THROW(tube_section(210e9, 81e9, 0.02, 0.03), std::invalid_argument);
  EXPECT_THROW(actuator_compliance(0.0), std::invalid_argument);
  EXPECT_DOUBLE_EQ(actuator_compliance(std::numeric_limits<double>::infinity()), 0.0);
  EXPECT_DOUBLE_EQ(actuator_compliance(4e6), 2.5e-7);
}

TEST(Beam, PseudoInverseOfSingularStiffness) {
  Matrix6 K = Matrix6::Zero();
  K.diagonal() << 2, 4, 0, 8, 16, 32;
  const Matrix6 C = compliance_pseudo_inverse(K);
  EXPECT_NEAR(C(0, 0), 0.5, 1e-15);
  EXPECT_NEAR(C(2, 2), 0.0, 1e-15);
  EXPECT_LT((K * C * K - K).norm(), 1e-12);
}

}  // namespace
