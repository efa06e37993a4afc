#pragma once
/// \file mechanism.hpp
/// The mechanism model: a platform carried by 3 to 6 five-bar legs (thesis, section 1.3,
/// Fig. 1.8). Internal units: metres and radians. Loaded from JSON by load_mechanism()
/// (mechanism_io.hpp); the file format is documented in data/README.md.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "geometry/units.hpp"

namespace pmloci::geometry {

/// A joint of a five-bar leg that can carry an actuator (thesis, section 2.2):
/// theta_i1 (rotation of the leg plane about the vertical axis through P_i0), theta_i2 and
/// theta_i3 (the two proximal links, about the horizontal axis x' through P_i0), and
/// Delta theta_i3 = theta_i3 - theta_i2 (the relative angle of the parallelogram).
enum class Joint { theta1, theta2, theta3, delta_theta3 };

/// "theta1", "theta2", "theta3" or "delta_theta3": the names used in files and on the CLI.
std::string to_string(Joint joint);
/// Parses a joint name. @throws std::invalid_argument naming the four accepted names.
Joint parse_joint(const std::string& name);

/// One five-bar leg (thesis, Fig. 1.8 and 3.1). All vectors in metres.
struct Leg {
  /// p_i0: base attachment point P_i0, fixed frame R [m].
  Eigen::Vector3d base = Eigen::Vector3d::Zero();
  /// b_i: platform attachment point P_i5, platform frame R_p, from C [m].
  Eigen::Vector3d platform = Eigen::Vector3d::Zero();
  /// l_i1: proximal link driven by theta_i3 (and the parallel bar P_i2 P_i3) [m].
  double l1 = 0.0;
  /// l_i2: proximal link driven by theta_i2 (P_i0 P_i2) [m].
  double l2 = 0.0;
  /// l_i5: distal link P_i1 P_i5 [m]; must exceed l2.
  double l5 = 0.0;
  /// j'_i: unit axis of the spherical joint's mobility cone, platform frame (eq. (3.6)).
  Eigen::Vector3d cone_axis = -Eigen::Vector3d::UnitZ();
  /// beta_i: half-angle of the mobility cone [rad] (eq. (3.4); see ERRATA: it is a half-angle).
  double cone_half_angle = 0.0;
  /// xi_i1, xi_i2: stroke margins of eq. (3.3) [m]:
  /// l5 - l2 + xi1 <= M_i <= l5 + l1 - xi2.
  double xi1 = 0.0;
  double xi2 = 0.0;
  /// Actuated joints of this leg, 0 (passive leg), 1 or 2 of them, in the file's order.
  std::vector<Joint> actuated;

  /// Lower bound of the leg length M_i of eq. (3.3) [m].
  double min_length() const { return l5 - l2 + xi1; }
  /// Upper bound of the leg length M_i of eq. (3.3) [m].
  double max_length() const { return l5 + l1 - xi2; }
};

/// The thesis's equilateral family (section 3.2.2): three legs at azimuths -60, +60 and 180 deg,
/// |p_i0| = r, |b_i| = b, cone axes from (alpha1, alpha2) by eq. (3.6) as corrected in
/// ERRATA: j'_i = (cos a2 cos(a_i - a1), cos a2 sin(a_i - a1), -sin a2).
struct EquilateralFamily {
  double r = 0.0;       ///< base radius [m]
  double b = 0.0;       ///< platform radius [m]
  double alpha1 = 0.0;  ///< [rad]
  double alpha2 = 0.0;  ///< [rad]
};

/// A parallel manipulator with five-bar legs.
struct Mechanism {
  std::string name;
  /// Where the numbers come from (table, figure).
  std::string source;
  std::vector<Leg> legs;
  /// D of eq. (3.7): diameter of the cylinders that model the links [m].
  double link_diameter = 0.0;
  /// Characteristic length L [m] that makes the Jacobian dimensionally homogeneous for the
  /// dexterity index (jacobians.hpp). Default (file key absent): the mean |b_i|.
  double characteristic_length = 0.0;
  /// Units the file was written in; used for output by the CLI.
  Units file_units;
  /// Set when the file used the equilateral shorthand.
  std::optional<EquilateralFamily> family;

  /// Number of actuated joints (6 for a non-redundant 6-dof mechanism).
  int actuated_count() const;
};

/// The actuated joints in the order of the rows of J: the first actuated joint of every leg
/// (leg order), then the second one of every leg that has two. For the thesis's case 1 this is
/// [theta_12, theta_22, theta_32, theta_13, theta_23, theta_33] (eq. (4.2)); for case 2
/// [theta_11, theta_21, theta_31, Dtheta_13, Dtheta_23, Dtheta_33] (eq. (4.29)).
struct ActuatedJoint {
  int leg = 0;
  Joint joint = Joint::theta1;
};
std::vector<ActuatedJoint> actuated_joints(const Mechanism& m);

/// Builds the three legs of the equilateral family. Leg i sits at azimuth a_i in
/// {-60, +60, 180} deg: p_i0 = r (cos a_i, sin a_i, 0), b_i = b (cos a_i, sin a_i, 0) (Table 3.1).
/// The remaining leg parameters are copied from `leg_template`.
std::vector<Leg> equilateral_legs(const EquilateralFamily& family, const Leg& leg_template);

/// Replaces the actuated joints of every actuated leg by `joints` (used by --actuation).
/// @throws std::invalid_argument if `joints` has more than 2 entries or repeats a joint.
void set_actuation(Mechanism& m, const std::vector<Joint>& joints);

/// Checks every invariant a loaded mechanism must satisfy (the file loader checks them with
/// JSON paths); @throws std::invalid_argument naming the leg and field.
void validate(const Mechanism& m);

}  // namespace pmloci::geometry
