#pragma once
/// \file five_bar_stiffness.hpp
/// VJM stiffness of the thesis's manipulator (three five-bar legs, spherical joints at P_i5).
///
/// Leg model (one Chain per leg, world = fixed frame R, eq. (1) of the stiffness paper):
///   T(P_i0) R_z(theta_i1) R_x(theta_i3) [R_z(90 deg) T_x(l_i1) V_s(link l1)] R_z(-90 deg)
///   R_x(theta_i2 - theta_i3) [R_z(90 deg) T_x(l_i5) V_s(link l5)] R_align R_x R_y R_z T(-b_i),
/// i.e. the base joint theta_i1 (about z through P_i0), the proximal link l_i1 (joint theta_i3
/// about x'), the relative joint at P_i1 between l_i1 and the distal link (whose absolute angle is
/// theta_i2: the parallelogram keeps it parallel to l_i2), the distal link l_i5 to P_i5, the
/// spherical joint as three passive revolutes about orthogonal axes at zero after a constant
/// alignment R_align (a ball joint has no gimbal lock, so the three axes are chosen orthogonal),
/// and the platform vector -b_i back to C. The end frame is the platform frame at C.
/// Links l_i1 and l_i5 are beams (eq. (14), x along the link). l_i2 and the parallelogram bar
/// P_i2 P_i3 are rigid: they only transmit theta_i2.
/// Actuators: a 1-dof spring (stiffness k_act [N m/rad]) on every actuated joint. The planar
/// coordinates (theta_i3, Delta) of the chain are linear in the joint angles: theta_i3 = (1, 0),
/// theta_i2 = theta_i3 + Delta = (1, 1), Delta theta_i3 = -Delta = (0, -1); the actuated ones are
/// spring coordinates, the remaining direction (if any) a passive coordinate. Case 1 (theta_i2,
/// theta_i3 actuated): theta_i1 and the spherical joint passive; case 2 (theta_i1, Delta
/// theta_i3): theta_i3 and the spherical joint passive. Any other actuation works the same way.
///
/// Conventions: twists (dp of C, dphi) and wrenches (force, moment about C), fixed-frame axes,
/// force first; K in [N/m, N/rad, N m/rad] blocks.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "geometry/inverse_kinematics.hpp"
#include "geometry/mechanism.hpp"
#include "geometry/pose.hpp"
#include "stiffness/beam.hpp"
#include "stiffness/vjm_chain.hpp"

namespace pmloci::stiffness {

/// Elastic parameters of the five-bar legs (SI units).
struct FiveBarStiffnessModel {
  double actuator_stiffness = 0.0;  ///< k_act [N m/rad], every actuated joint
  BeamSection link1;                ///< section of l_i1
  BeamSection link5;                ///< section of l_i5
};

/// Default model: solid steel cylinders (E = 210 GPa, G = 81 GPa) of the mechanism's
/// link_diameter D (eq. (3.7)) for l_i1 and l_i5, k_act = 2e4 N m/rad (surrogates, see
/// data/stiffness/README.md). @throws std::invalid_argument if link_diameter <= 0.
FiveBarStiffnessModel default_five_bar_model(const geometry::Mechanism& m);

/// The VJM chain of one leg at a solved posture (file comment). @param k solved IK of the leg
/// (status ok). @throws std::invalid_argument if the leg is not solved.
Chain five_bar_leg_chain(const geometry::Leg& leg, const geometry::LegKinematics& k,
                         const geometry::Pose& pose, const FiveBarStiffnessModel& model);
/// The same, written into `chain` (cleared first; its storage is reused, no allocation in loops).
void five_bar_leg_chain(const geometry::Leg& leg, const geometry::LegKinematics& k,
                        const geometry::Pose& pose, const FiveBarStiffnessModel& model,
                        Chain& chain);

/// The leg models of a mechanism with its elastic parameters, built once: everything of the leg
/// chains (file comment) that does not depend on the pose (actuation structure and the planar
/// coordinate basis, beam compliances of eq. (14) in the link frames, actuator compliances,
/// link lengths and attachment points), validated at construction. Per pose only the frames of
/// the chain are formed, in closed form from the IK angles (section 2.1 of the thesis):
///   theta_i1 about z through P_i0; theta_i3 and the relative joint about a = R_z(theta_i1) x
///   through P_i0 and P_i1 = P_i0 + l_i1 R_z(theta_i1) R_x(theta_i3) y; the link l_i1 spring frame
///   R_z(theta_i1) R_x(theta_i3) R_z(90 deg) at P_i1, the link l_i5 spring frame
///   R_z(theta_i1) R_x(theta_i2) R_z(90 deg) at P_i5 = P_i1 + l_i5 R_z(theta_i1) R_x(theta_i2) y;
///   the spherical joint's axes Q x, Q y, Q z at P_i5; the end C = P_i5 - Q b_i,
/// which is the product of eq. (1) with the constant factors multiplied out (R_align makes the
/// frame after the alignment exactly Q). The Jacobian columns are those of Chain::jacobians(),
/// S is accumulated block by block as in Chain::compliance_product() (eq. (10)) without forming
/// J_theta, and the leg stiffness is leg_stiffness(PassiveJacobian, S) (eq. (11)). The result equals
/// leg_stiffness(five_bar_leg_chain(...)) up to rounding; no heap allocation per pose.
class FiveBarStiffness {
 public:
  /// @throws std::invalid_argument on a bad model (actuator stiffness <= 0, beam section or link
  /// length not > 0) or a leg with more than two planar actuated joints.
  FiveBarStiffness(const geometry::Mechanism& m, const FiveBarStiffnessModel& model);

  std::size_t leg_count() const { return models_.size(); }

  /// J_q and S of one leg at a solved posture (fixed-frame axes, about the chain's end C).
  struct LegJacobians {
    PassiveJacobian J_q;          ///< 6 x passive coordinates, eq. (2), Chain::jacobians() order
    Matrix6 S = Matrix6::Zero();  ///< J_theta K_theta^{-1} J_theta^T, eq. (10) [m/N, 1/N, rad/(N m)]
    Eigen::Vector3d end = Eigen::Vector3d::Zero();  ///< end point of the chain (= C) [m]
  };
  /// @param i leg index, @param k its solved IK (status ok; not checked here).
  LegJacobians leg_jacobians(std::size_t i, const geometry::LegKinematics& k,
                             const geometry::Pose& pose) const;
  /// Stiffness of leg i (eq. (11)) at a solved posture: leg_stiffness() of leg_jacobians().
  LegStiffness leg_stiffness(std::size_t i, const geometry::LegKinematics& k,
                             const geometry::Pose& pose) const;
  /// K_m = sum_i K_i (eq. (13)) at `pose`, about C, fixed-frame axes.
  /// @return false (K unspecified) if a leg cannot reach the pose.
  bool stiffness(const geometry::Pose& pose, Matrix6& K) const;

  /// Pose-independent part of one leg chain.
  struct LegModel {
    double l1 = 0.0, l5 = 0.0;      ///< link lengths l_i1, l_i5 [m]
    Eigen::Vector3d platform = Eigen::Vector3d::Zero();  ///< b_i, platform frame [m]
    bool theta1_spring = false;     ///< theta_i1 actuated (spring coordinate) or passive
    int planar_springs = 0;         ///< actuated planar coordinates (0, 1 or 2)
    /// Columns: (d theta_i3, d Delta) per unit planar coordinate, springs first (file comment).
    Eigen::Matrix2d planar_basis = Eigen::Matrix2d::Identity();
    double actuator_compliance = 0.0;  ///< 1 / k_act [rad/(N m)]
    Matrix6 link1 = Matrix6::Zero();   ///< beam compliance of l_i1 (eq. (14)), its own frame
    Matrix6 link5 = Matrix6::Zero();   ///< beam compliance of l_i5 (eq. (14)), its own frame
    int passive_count = 0;          ///< columns of J_q
  };
  /// Builds the model of one leg. @throws std::invalid_argument as the constructor.
  static LegModel leg_model(const geometry::Leg& leg, const FiveBarStiffnessModel& model);
  /// leg_jacobians() of a leg model at the solved posture k of its leg.
  static LegJacobians leg_jacobians(const LegModel& leg, const geometry::LegKinematics& k,
                                    const geometry::Pose& pose);

 private:
  std::vector<geometry::Leg> legs_;  // for the IK
  std::vector<LegModel> models_;
};

/// Manipulator stiffness K_m = sum_i K_i (eq. (13)) at `pose`, about C, fixed-frame axes, by the
/// leg models of FiveBarStiffness (built on the stack per call; reuse a FiveBarStiffness object
/// in loops). @return false (K unspecified) if a leg cannot reach the pose.
/// @throws std::invalid_argument on a bad model (as FiveBarStiffness).
bool five_bar_stiffness(const geometry::Mechanism& m, const FiveBarStiffnessModel& model,
                        const geometry::Pose& pose, Matrix6& K);
/// The same by the general VJM chains: five_bar_leg_chain() and leg_stiffness(const Chain&) per
/// leg (the reference the fast path is tested against).
bool five_bar_stiffness_by_chains(const geometry::Mechanism& m,
                                  const FiveBarStiffnessModel& model, const geometry::Pose& pose,
                                  Matrix6& K);

/// K_h = D K D with D = diag(1, 1, 1, 1/L, 1/L, 1/L): the stiffness for twists (dp, L dphi),
/// all entries in [N/m] (rotations measured as displacements of a point at distance L).
Matrix6 homogeneous_stiffness(const Matrix6& K, double L);

/// Scalar summaries of a manipulator stiffness.
struct StiffnessSummary {
  double lambda_min = 0.0;  ///< smallest eigenvalue of homogeneous_stiffness(K, L) [N/m]
  /// Largest eigenvalue of the 3 x 3 translational block of C = K^{-1} [m/N] (inf if singular).
  double translational_compliance = 0.0;
  /// Largest eigenvalue of the rotational block of C [rad/(N m)] (inf if singular).
  double rotational_compliance = 0.0;
  /// u^T C_tt u for the unit direction u given to summarize() [m/N] (inf if singular).
  double directional_compliance = 0.0;
};
/// @param L characteristic length [m] > 0; @param u direction (normalised here; zero: not used).
StiffnessSummary summarize(const Matrix6& K, double L, const Eigen::Vector3d& u);

/// Stiffness maps on an (x, y) grid at height z and orientation Q (like loci/dexterity_map.hpp):
/// the StiffnessSummary fields at every node, NaN where unreachable. Rows run in parallel; every
/// node is independent, so the maps are bit-identical for any thread count.
struct StiffnessMap {
  std::vector<double> x, y;  ///< node coordinates [m]
  Eigen::MatrixXd lambda_min, translational, rotational, directional;  ///< (i, j) at (x_i, y_j)
  int reachable = 0;
  double median_lambda_min = 0.0;  ///< over the reachable nodes
};
/// @param n nodes per side in [2, 4096]; @param threads 0 = all cores; @param L characteristic
/// length [m]; @param u direction of `directional`. @throws std::invalid_argument on bad input.
StiffnessMap stiffness_map(const geometry::Mechanism& m, const FiveBarStiffnessModel& model,
                           const Eigen::Matrix3d& Q, double z, const Eigen::Vector2d& centre,
                           double half_width, int n, double L, const Eigen::Vector3d& u,
                           unsigned threads = 0);

}  // namespace pmloci::stiffness
