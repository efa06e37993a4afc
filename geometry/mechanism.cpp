#include "geometry/mechanism.hpp"

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "geometry/check.hpp"
#include "geometry/tolerances.hpp"

namespace pmloci::geometry {

namespace {

bool is_finite(const Eigen::Vector3d& v) { return v.allFinite(); }

/// Index pair (i, j), i < j, of the first two points closer than kCoincidentPointTolerance;
/// (-1, -1) if there is none.
std::pair<int, int> first_coincident(const std::vector<Eigen::Vector3d>& points) {
  for (std::size_t j = 1; j < points.size(); ++j) {
    for (std::size_t i = 0; i < j; ++i) {
      if ((points[j] - points[i]).norm() < kCoincidentPointTolerance) {
        return {static_cast<int>(i), static_cast<int>(j)};
      }
    }
  }
  return {-1, -1};
}

/// True when every point lies within kCoincidentPointTolerance of the line through the two
/// points farthest apart (which are assumed distinct).
bool all_collinear(const std::vector<Eigen::Vector3d>& points) {
  std::size_t a = 0;
  std::size_t b = 0;
  double widest = -1.0;
  for (std::size_t j = 1; j < points.size(); ++j) {
    for (std::size_t i = 0; i < j; ++i) {
      const double d = (points[j] - points[i]).norm();
      if (d > widest) {
        widest = d;
        a = i;
        b = j;
      }
    }
  }
  if (widest < kCoincidentPointTolerance) return true;
  const Eigen::Vector3d u = (points[b] - points[a]) / widest;
  for (const Eigen::Vector3d& p : points) {
    if ((p - points[a]).cross(u).norm() >= kCoincidentPointTolerance) return false;
  }
  return true;
}

void check_joint_list(const std::vector<Joint>& joints, const std::string& where) {
  PMLOCI_CHECK_ARG(joints.size() <= 2, where << " lists " << joints.size()
                                             << " actuated joints; at most 2 are allowed");
  PMLOCI_CHECK_ARG(joints.size() < 2 || joints[0] != joints[1],
                   where << " repeats the joint " << to_string(joints[0])
                         << "; the actuated joints of a leg must be distinct");
}

}  // namespace

std::string to_string(Joint joint) {
  switch (joint) {
    case Joint::theta1:
      return "theta1";
    case Joint::theta2:
      return "theta2";
    case Joint::theta3:
      return "theta3";
    case Joint::delta_theta3:
      return "delta_theta3";
  }
  PMLOCI_CHECK_ARG(false, "invalid Joint value " << static_cast<int>(joint));
  return {};
}

Joint parse_joint(const std::string& name) {
  if (name == "theta1") return Joint::theta1;
  if (name == "theta2") return Joint::theta2;
  if (name == "theta3") return Joint::theta3;
  if (name == "delta_theta3") return Joint::delta_theta3;
  PMLOCI_CHECK_ARG(false, "unknown joint name \"" << name
                                                  << "\"; accepted names: theta1, theta2, theta3, "
                                                     "delta_theta3");
  return Joint::theta1;
}

int Mechanism::actuated_count() const {
  std::size_t count = 0;
  for (const Leg& leg : legs) count += leg.actuated.size();
  return static_cast<int>(count);
}

std::vector<ActuatedJoint> actuated_joints(const Mechanism& m) {
  std::vector<ActuatedJoint> joints;
  for (std::size_t slot = 0; slot < 2; ++slot) {
    for (std::size_t i = 0; i < m.legs.size(); ++i) {
      if (m.legs[i].actuated.size() > slot) {
        joints.push_back({static_cast<int>(i), m.legs[i].actuated[slot]});
      }
    }
  }
  return joints;
}

std::vector<Leg> equilateral_legs(const EquilateralFamily& family, const Leg& leg_template) {
  PMLOCI_CHECK_ARG(std::isfinite(family.r) && family.r > 0.0,
                   "family.r must be a finite number > 0 [m], got " << family.r);
  PMLOCI_CHECK_ARG(std::isfinite(family.b) && family.b > 0.0,
                   "family.b must be a finite number > 0 [m], got " << family.b);
  PMLOCI_CHECK_ARG(std::isfinite(family.alpha1) && std::isfinite(family.alpha2),
                   "family.alpha1 and family.alpha2 must be finite [rad], got "
                       << family.alpha1 << " and " << family.alpha2);
  const double azimuths[3] = {-M_PI / 3.0, M_PI / 3.0, M_PI};
  std::vector<Leg> legs;
  legs.reserve(3);
  for (const double a : azimuths) {
    Leg leg = leg_template;
    // cos(pi) and sin(pi) are not exactly -1 and 0 in floating point; use the exact values for
    // leg 3 so that its points lie exactly on the x axis, as in Table 3.1.
    const double ca = (a == M_PI) ? -1.0 : std::cos(a);
    const double sa = (a == M_PI) ? 0.0 : std::sin(a);
    leg.base = family.r * Eigen::Vector3d(ca, sa, 0.0);
    leg.platform = family.b * Eigen::Vector3d(ca, sa, 0.0);
    const double c2 = std::cos(family.alpha2);
    leg.cone_axis = Eigen::Vector3d(c2 * std::cos(a - family.alpha1),
                                    c2 * std::sin(a - family.alpha1), -std::sin(family.alpha2));
    legs.push_back(leg);
  }
  return legs;
}

void set_actuation(Mechanism& m, const std::vector<Joint>& joints) {
  check_joint_list(joints, "the requested actuation");
  for (Leg& leg : m.legs) {
    if (!leg.actuated.empty()) leg.actuated = joints;
  }
}

void validate(const Mechanism& m) {
  PMLOCI_CHECK_ARG(m.legs.size() >= 3 && m.legs.size() <= 6,
                   "a mechanism must have 3 to 6 legs, got " << m.legs.size());
  PMLOCI_CHECK_ARG(std::isfinite(m.link_diameter) && m.link_diameter > 0.0,
                   "link_diameter must be a finite number > 0 [m], got " << m.link_diameter);
  PMLOCI_CHECK_ARG(std::isfinite(m.characteristic_length) && m.characteristic_length > 0.0,
                   "characteristic_length must be a finite number > 0 [m], got "
                       << m.characteristic_length);
  if (m.family) {
    PMLOCI_CHECK_ARG(std::isfinite(m.family->r) && m.family->r > 0.0,
                     "family.r must be a finite number > 0 [m], got " << m.family->r);
    PMLOCI_CHECK_ARG(std::isfinite(m.family->b) && m.family->b > 0.0,
                     "family.b must be a finite number > 0 [m], got " << m.family->b);
    PMLOCI_CHECK_ARG(std::isfinite(m.family->alpha1) && std::isfinite(m.family->alpha2),
                     "family.alpha1 and family.alpha2 must be finite [rad]");
  }

  std::vector<Eigen::Vector3d> bases;
  std::vector<Eigen::Vector3d> platforms;
  for (std::size_t i = 0; i < m.legs.size(); ++i) {
    const Leg& leg = m.legs[i];
    const std::string name = "legs[" + std::to_string(i) + "]";
    PMLOCI_CHECK_ARG(is_finite(leg.base), name << ".base must be finite [m]");
    PMLOCI_CHECK_ARG(is_finite(leg.platform), name << ".platform must be finite [m]");
    PMLOCI_CHECK_ARG(std::isfinite(leg.l1) && leg.l1 > 0.0,
                     name << ".l1 must be a finite number > 0 [m], got " << leg.l1);
    PMLOCI_CHECK_ARG(std::isfinite(leg.l2) && leg.l2 > 0.0,
                     name << ".l2 must be a finite number > 0 [m], got " << leg.l2);
    PMLOCI_CHECK_ARG(std::isfinite(leg.l5) && leg.l5 > 0.0,
                     name << ".l5 must be a finite number > 0 [m], got " << leg.l5);
    PMLOCI_CHECK_ARG(leg.l5 > leg.l2, name << ".l5 (" << leg.l5 << " m) must exceed l2 (" << leg.l2
                                           << " m): the inner sphere of (4.9) does not exist");
    PMLOCI_CHECK_ARG(is_finite(leg.cone_axis) &&
                         std::abs(leg.cone_axis.norm() - 1.0) <= kUnitVectorTolerance,
                     name << ".cone_axis must be a unit vector (| |v| - 1 | <= "
                          << kUnitVectorTolerance << "), got norm " << leg.cone_axis.norm());
    // The angle unit conversion of 180 deg may land one rounding step above pi.
    PMLOCI_CHECK_ARG(std::isfinite(leg.cone_half_angle) && leg.cone_half_angle > 0.0 &&
                         leg.cone_half_angle <= M_PI + 4.0 * std::numeric_limits<double>::epsilon(),
                     name << ".cone_half_angle must be in (0, pi] [rad], got "
                          << leg.cone_half_angle);
    PMLOCI_CHECK_ARG(std::isfinite(leg.xi1) && leg.xi1 >= 0.0,
                     name << ".xi1 must be a finite number >= 0 [m], got " << leg.xi1);
    PMLOCI_CHECK_ARG(std::isfinite(leg.xi2) && leg.xi2 >= 0.0,
                     name << ".xi2 must be a finite number >= 0 [m], got " << leg.xi2);
    PMLOCI_CHECK_ARG(leg.min_length() < leg.max_length(),
                     name << " has an empty stroke range of (3.3): l5 - l2 + xi1 = "
                          << leg.min_length() << " m >= l5 + l1 - xi2 = " << leg.max_length()
                          << " m (xi1, xi2 too large)");
    check_joint_list(leg.actuated, name + ".actuated");
    bases.push_back(leg.base);
    platforms.push_back(leg.platform);
  }

  const auto [bi, bj] = first_coincident(bases);
  PMLOCI_CHECK_ARG(bi < 0, "legs[" << bi << "].base and legs[" << bj
                                   << "].base coincide (distance < " << kCoincidentPointTolerance
                                   << " m)");
  const auto [pi, pj] = first_coincident(platforms);
  PMLOCI_CHECK_ARG(pi < 0, "legs[" << pi << "].platform and legs[" << pj
                                   << "].platform coincide (distance < "
                                   << kCoincidentPointTolerance << " m)");
  PMLOCI_CHECK_ARG(!all_collinear(platforms),
                   "the platform points of all legs are collinear (within "
                       << kCoincidentPointTolerance << " m); the platform must be a proper body");
  PMLOCI_CHECK_ARG(m.actuated_count() == 6,
                   "the legs carry " << m.actuated_count()
                                     << " actuated joints in total; a 6-dof mechanism needs 6");
}

}  // namespace pmloci::geometry
