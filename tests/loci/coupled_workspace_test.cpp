// Tests of loci/coupled_workspace.hpp: V2 of section 3.4 (workspace at constant x, y, psi).
// Oracles: Table 3.2 (V2, Delta z), the independent polygon-area integral, a finer resolution,
// the constraint report at the boundary points, and the 120-degree symmetry of the mechanism.

#include "loci/coupled_workspace.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "geometry/mechanism_io.hpp"
#include "geometry/orientation.hpp"
#include "loci/design_sweep.hpp"

namespace {

namespace g = pmloci::geometry;
namespace l = pmloci::loci;
using l::ConstraintKind;
constexpr double kDeg = M_PI / 180.0;

g::Mechanism load(const std::string& name) {
  return g::load_mechanism(PMLOCI_DATA_DIR "/mechanisms/" + name + ".json");
}

double psi_av(const g::Mechanism& m) {
  return l::phi_average(m.family->b, m.family->r, m.family->alpha1);
}

// Table 3.2, V2 [m rad^2]: prototype 0.185, first optimum 0.103, second optimum 0.190. pmloci
// gives 0.179, 0.114, 0.185 with n_phi = 61, n_z = 150, D = 30 mm, xi = 0 (the thesis gives
// neither D nor xi; (3.7) is never active here, so D does not matter). Tolerances: 5 % for the
// prototype and the second optimum; 12 % for the first optimum, whose V2 differs by +10 % (an
// unexplained difference, reported in the README rather than tuned away).
TEST(CoupledWorkspace, SecondOptimumV2Thesis0190) {
  const g::Mechanism m = load("optimum_2_coupled_table_3_2");
  const l::CoupledWorkspace w = l::coupled_workspace(m, 0, 0, psi_av(m));
  EXPECT_NEAR(w.volume, 0.190, 0.05 * 0.190);
  // Table 3.2: Delta z = +-180 mm, the z extent of this workspace: 185.4 mm. Tolerance 5 %: the
  // table rounds to 10 mm (2.8 %) and the end planes are 3.6 mm apart (2 %).
  EXPECT_NEAR(0.5 * (w.z_max - w.z_min), 0.180, 0.05 * 0.180);
  EXPECT_TRUE(w.top_degenerate);
  EXPECT_FALSE(w.reference_singular);
}

TEST(CoupledWorkspace, PrototypeV2Thesis0185) {
  // Prototype: alpha1 = 0, so psi_av = 0 and the reference pose (theta = 0, psi = 0) lies on the
  // parallel-platform singularity phi = 0 (3.10): det J = 0 there, and its sign cannot be used.
  const g::Mechanism m = g::load_mechanism(PMLOCI_DATA_DIR "/mechanisms/prototype_table_3_1.json");
  const l::CoupledWorkspace w = l::coupled_workspace(m, 0, 0, 0.0);
  EXPECT_TRUE(w.reference_singular);
  EXPECT_NEAR(w.volume, 0.185, 0.05 * 0.185);
  EXPECT_NEAR(0.5 * (w.z_max - w.z_min), 0.180, 0.05 * 0.180);
}

TEST(CoupledWorkspace, FirstOptimumV2Thesis0103) {
  const g::Mechanism m = load("optimum_1_constant_orientation_table_3_2");
  const l::CoupledWorkspace w = l::coupled_workspace(m, 0, 0, psi_av(m));
  EXPECT_NEAR(w.volume, 0.103, 0.12 * 0.103);
  EXPECT_NEAR(0.5 * (w.z_max - w.z_min), 0.190, 0.05 * 0.190);  // Table 3.2: Delta z = +-190 mm
}

TEST(CoupledWorkspace, ThesisFormulaAgreesWithPolygonIntegralAndConverges) {
  // (3.21) against the shoelace areas integrated by the trapezoidal rule (0.5 %), and the
  // thesis's resolution against n_phi = 121, n_z = 300 (1 %).
  const g::Mechanism m = load("optimum_2_coupled_table_3_2");
  l::CoupledOptions o;
  o.det_j_sign = false;
  const l::CoupledWorkspace w = l::coupled_workspace(m, 0, 0, psi_av(m), o);
  EXPECT_NEAR(w.volume / w.volume_polygon, 1.0, 5e-3);
  o.n_phi = 121;
  o.n_z = 300;
  const l::CoupledWorkspace f = l::coupled_workspace(m, 0, 0, psi_av(m), o);
  EXPECT_NEAR(w.volume / f.volume, 1.0, 1e-2) << w.volume << " vs " << f.volume;
}

TEST(CoupledWorkspace, DetJSignNeverBindsInsideTheMechanicalLimits) {
  // The thesis found det J of constant sign in the singularity-free region; at the second
  // optimum the det J condition is never the active one, so V2 is the same with and without it.
  const g::Mechanism m = load("optimum_2_coupled_table_3_2");
  l::CoupledOptions o;
  const l::CoupledWorkspace with = l::coupled_workspace(m, 0, 0, psi_av(m), o);
  o.det_j_sign = false;
  const l::CoupledWorkspace without = l::coupled_workspace(m, 0, 0, psi_av(m), o);
  EXPECT_EQ(with.active_counts[static_cast<std::size_t>(ConstraintKind::det_j_sign)], 0);
  EXPECT_DOUBLE_EQ(with.volume, without.volume);
  EXPECT_NE(with.reference_det_sign, 0.0);
}

TEST(CoupledWorkspace, BoundaryPointsAreFeasibleInsideAndViolatedOutside) {
  const g::Mechanism m = load("optimum_2_coupled_table_3_2");
  l::CoupledOptions o;
  o.n_z = 30;
  o.n_phi = 13;
  const double psi = psi_av(m);
  const l::CoupledWorkspace w = l::coupled_workspace(m, 0, 0, psi, o);
  l::ConstraintSet set = l::ConstraintSet::coupled(w.reference_det_sign);
  int checked = 0;
  for (const l::CoupledSection& s : w.sections) {
    for (std::size_t j = 0; j < s.radius.size(); ++j) {
      if (s.radius[j] <= 0.0 || s.active[j] == ConstraintKind::none) continue;
      const double g_angle = 2 * M_PI * static_cast<double>(j) / o.n_phi;
      auto at = [&](double r) {
        const double X = s.centre_x + r * std::cos(g_angle), Y = s.centre_y + r * std::sin(g_angle);
        return g::Pose{Eigen::Vector3d(0, 0, s.z),
                       g::rotation_from_modified_euler({std::atan2(Y, X), std::hypot(X, Y), psi})};
      };
      EXPECT_TRUE(l::satisfies_constraints(m, at(s.radius[j] - o.tolerance), set));
      EXPECT_TRUE(l::evaluate_constraints(m, at(s.radius[j] + o.tolerance), set).violated(s.active[j]));
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(CoupledWorkspace, SectionsKeepTheThreefoldSymmetryCentre) {
  // Rotating the equilateral mechanism by 120 deg maps (phi, theta, psi) to (phi + 120, theta,
  // psi) at x = y = 0, so every section is symmetric and its centroid stays at theta = 0.
  const g::Mechanism m = load("optimum_2_coupled_table_3_2");
  l::CoupledOptions o;
  o.n_z = 40;
  o.n_phi = 60;  // a multiple of 3: the lines map onto each other
  const l::CoupledWorkspace w = l::coupled_workspace(m, 0, 0, psi_av(m), o);
  for (const l::CoupledSection& s : w.sections) {
    EXPECT_NEAR(s.centre_x, 0.0, 1e-3);
    EXPECT_NEAR(s.centre_y, 0.0, 1e-3);
    for (std::size_t j = 0; j + 20 < s.radius.size(); ++j) EXPECT_NEAR(s.radius[j], s.radius[j + 20], 2e-4);
  }
}

TEST(CoupledWorkspace, BadOptionsNameTheField) {
  const g::Mechanism m = load("optimum_2_coupled_table_3_2");
  l::CoupledOptions o;
  o.n_phi = 2;
  try {
    l::coupled_workspace(m, 0, 0, 0, o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("n_phi"), std::string::npos);
  }
  o = {};
  o.theta_max = 4.0;
  EXPECT_THROW(l::coupled_workspace(m, 0, 0, 0, o), std::invalid_argument);
}

}  // namespace

namespace {

TEST(CoupledWorkspace, DetJConditionAtAParallelReferenceIsDecidedAlikeForEveryR) {
  // alpha1 = 0 gives psi_av = 0: at the reference pose (theta = 0, psi = 0) the platform is
  // parallel with phi = 0, where det J vanishes identically in x, y, z ((4.20), the factor
  // sin phi). The double det J there is exactly 0 for some r and rounding noise (~1e-26) for
  // others; the certified decision must treat every r alike: the sign is never taken from the
  // noise, the det J condition is dropped, and V2 equals V2 without it (oracle: the run with
  // det_j_sign off, the README's 0.110-0.177 m rad^2 for r = 210-240 mm).
  const g::Mechanism base = load("optimum_2_coupled_table_3_2");
  l::SweepSpec spec;
  spec.base = base;
  for (int k = 0; k <= 13; ++k) {
    const double r = 0.210 + 0.010 * k;
    const g::Mechanism m = l::design_mechanism(spec, 0.0, base.family->alpha2, r);
    const double psi = l::phi_average(m.family->b, r, 0.0);
    ASSERT_EQ(psi, 0.0);
    l::CoupledOptions with, without;
    without.det_j_sign = false;
    const l::CoupledWorkspace a = l::coupled_workspace(m, 0, 0, psi, with);
    const l::CoupledWorkspace b = l::coupled_workspace(m, 0, 0, psi, without);
    SCOPED_TRACE(::testing::Message() << "r = " << r << " m: V2 " << a.volume << " / " << b.volume
                                      << ", reference " << l::to_string(a.reference_status));
    EXPECT_TRUE(a.reference_singular);
    EXPECT_NE(a.reference_status, l::DetJDecision::Status::decided);  // the filter cannot tell
    EXPECT_EQ(a.volume, b.volume);
    if (r < 0.2405) {
      EXPECT_GT(a.volume, 0.10);
      EXPECT_LT(a.volume, 0.19);
    }
  }
}

TEST(CoupledWorkspace, DetJConditionUsesTheCertifiedDeciderItIsGiven) {
  // A decider that is never sure makes every pose with the condition on "outside" except the
  // reference, which is itself undecided: the condition is dropped, V2 as without it. A decider
  // that always answers the reference's sign reproduces V2 without the condition as well.
  const g::Mechanism m = load("optimum_2_coupled_table_3_2");
  const double psi = psi_av(m);
  l::CoupledOptions none, always, plain;
  plain.det_j_sign = false;
  none.constraints.det_j_decider = [](const g::Mechanism&) {
    return [](const g::Pose&) { return l::DetJDecision{l::DetJDecision::Status::undecided, 0}; };
  };
  always.constraints.det_j_decider = [](const g::Mechanism&) {
    return [](const g::Pose&) { return l::DetJDecision{l::DetJDecision::Status::decided, 1}; };
  };
  const l::CoupledWorkspace a = l::coupled_workspace(m, 0, 0, psi, none);
  const l::CoupledWorkspace b = l::coupled_workspace(m, 0, 0, psi, always);
  const l::CoupledWorkspace c = l::coupled_workspace(m, 0, 0, psi, plain);
  EXPECT_EQ(a.reference_status, l::DetJDecision::Status::undecided);
  EXPECT_EQ(a.volume, c.volume);
  EXPECT_EQ(b.reference_status, l::DetJDecision::Status::decided);
  EXPECT_EQ(b.volume, c.volume);
  // The default (interval) decider decides the second optimum's reference and every sampled pose
  // but a few next to the locus.
  const l::CoupledWorkspace d = l::coupled_workspace(m, 0, 0, psi);
  EXPECT_EQ(d.reference_status, l::DetJDecision::Status::decided);
  EXPECT_LT(d.undecided_det_j, d.evaluations / 1000 + 1);
}

}  // namespace
