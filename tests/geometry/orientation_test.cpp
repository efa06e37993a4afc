#include "geometry/orientation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "geometry/tolerances.hpp"

namespace pmloci::geometry {
namespace {

constexpr double kPi = M_PI;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Round-trip tolerance on matrix entries and angles.
constexpr double kTight = 1e-12;

/// A few units in the last place of 1: rounding of a short computation on O(1) entries.
constexpr double kRounding = 4e-15;

double max_abs_diff(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

/// |a - b| modulo 2 pi, computed without wrap_angle (which is under test).
double angle_diff(double a, double b) { return std::abs(std::remainder(a - b, 2.0 * kPi)); }

bool in_half_open_pi_range(double a) { return a > -kPi && a <= kPi; }

/// vect of the skew-symmetric part of m: (m21 - m12, m02 - m20, m10 - m01) / 2.
Eigen::Vector3d vect(const Eigen::Matrix3d& m) {
  return 0.5 * Eigen::Vector3d(m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1));
}

/// (q a) a^T for a rotation a: the rotation q with absolute rounding errors of a few ulp of 1 in
/// every entry, as a matrix from a generic source has (the closed forms keep small entries such
/// as ctheta * spsi to relative precision instead).
Eigen::Matrix3d with_absolute_rounding(const Eigen::Matrix3d& q, const Eigen::Matrix3d& a) {
  const Eigen::Matrix3d qa = q * a;
  return qa * a.transpose();
}

EulerAngles add(const EulerAngles& e, const Eigen::Vector3d& d, double t) {
  return {e.phi + t * d.x(), e.theta + t * d.y(), e.psi + t * d.z()};
}

Eigen::Matrix3d axis_angle(double angle, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}

/// Returns the message of the std::invalid_argument thrown by f; records a failure if none is.
std::string invalid_argument_message(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected std::invalid_argument";
  return {};
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

class Sampler {
 public:
  explicit Sampler(std::uint32_t seed) : rng_(seed) {}
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  double normal() { return std::normal_distribution<double>(0.0, 1.0)(rng_); }
  Eigen::Vector3d unit_vector() {
    Eigen::Vector3d v(normal(), normal(), normal());
    return v.normalized();
  }
  Eigen::Quaterniond quaternion() {
    return Eigen::Quaterniond(normal(), normal(), normal(), normal());
  }
  Eigen::Matrix3d rotation() { return quaternion().normalized().toRotationMatrix(); }
  /// Standard Euler angles in the ranges returned by euler_from_rotation.
  EulerAngles standard_angles() {
    return {uniform(-kPi, kPi), uniform(-0.5 * kPi, 0.5 * kPi), uniform(-kPi, kPi)};
  }
  /// Modified Euler angles in the ranges returned by modified_euler_from_rotation.
  EulerAngles modified_angles() {
    return {uniform(-kPi, kPi), uniform(0.0, kPi), uniform(-kPi, kPi)};
  }
  Eigen::Vector3d rates() { return {uniform(-2.0, 2.0), uniform(-2.0, 2.0), uniform(-2.0, 2.0)}; }

 private:
  std::mt19937 rng_;
};

// --- Forward maps ----------------------------------------------------------------------------

// Oracle: the matrix printed in the thesis, eq. (1.1).
TEST(Orientation, EulerMatrixMatchesPrintedEq1_1) {
  constexpr std::uint32_t kSeed = 11;
  Sampler sampler(kSeed);
  for (int i = 0; i < 500; ++i) {
    SCOPED_TRACE(::testing::Message() << "seed " << kSeed << ", sample " << i);
    const double phi = sampler.uniform(-kPi, kPi);
    const double theta = sampler.uniform(-kPi, kPi);
    const double psi = sampler.uniform(-kPi, kPi);
    const double cf = std::cos(phi), sf = std::sin(phi);
    const double ct = std::cos(theta), st = std::sin(theta);
    const double cp = std::cos(psi), sp = std::sin(psi);
    Eigen::Matrix3d printed;
    printed << cf * cp - sf * st * sp, -sf * ct, cf * sp + sf * st * cp,  //
        sf * cp + cf * st * sp, cf * ct, sf * sp - cf * st * cp,          //
        -ct * sp, st, ct * cp;
    EXPECT_LE(max_abs_diff(rotation_from_euler({phi, theta, psi}), printed), kRounding);
  }
}

// Oracle: the definition Q = Rz(phi) Rx(theta) Ry(psi) (eq. (1.1)) built with Eigen::AngleAxisd,
// independent of the rotation_x/y/z templates.
TEST(Orientation, EulerMatrixMatchesAxisAngleProduct) {
  constexpr std::uint32_t kSeed = 12;
  Sampler sampler(kSeed);
  for (int i = 0; i < 200; ++i) {
    SCOPED_TRACE(::testing::Message() << "seed " << kSeed << ", sample " << i);
    const EulerAngles e{sampler.uniform(-kPi, kPi), sampler.uniform(-kPi, kPi),
                        sampler.uniform(-kPi, kPi)};
    const Eigen::Matrix3d expected = axis_angle(e.phi, Eigen::Vector3d::UnitZ()) *
                                     axis_angle(e.theta, Eigen::Vector3d::UnitX()) *
                                     axis_angle(e.psi, Eigen::Vector3d::UnitY());
    EXPECT_LE(max_abs_diff(rotation_from_euler(e), expected), 1e-14);
  }
}

// Oracle: the definition Q = Rz(phi) Ry(theta) Rz(psi - phi) of eq. (3.17) built with
// Eigen::AngleAxisd, and its stated consequence that the third column (the platform normal) is
// (cos phi sin theta, sin phi sin theta, cos theta): phi is the azimuth, theta the tilt.
TEST(Orientation, ModifiedEulerMatrixMatchesDefinitionEq3_17) {
  constexpr std::uint32_t kSeed = 13;
  Sampler sampler(kSeed);
  for (int i = 0; i < 200; ++i) {
    SCOPED_TRACE(::testing::Message() << "seed " << kSeed << ", sample " << i);
    const EulerAngles e{sampler.uniform(-kPi, kPi), sampler.uniform(-kPi, kPi),
                        sampler.uniform(-kPi, kPi)};
    const Eigen::Matrix3d q = rotation_from_modified_euler(e);
    const Eigen::Matrix3d expected = axis_angle(e.phi, Eigen::Vector3d::UnitZ()) *
                                     axis_angle(e.theta, Eigen::Vector3d::UnitY()) *
                                     axis_angle(e.psi - e.phi, Eigen::Vector3d::UnitZ());
    EXPECT_LE(max_abs_diff(q, expected), 1e-14);
    const Eigen::Vector3d normal(std::cos(e.phi) * std::sin(e.theta),
                                 std::sin(e.phi) * std::sin(e.theta), std::cos(e.theta));
    EXPECT_LE((q.col(2) - normal).cwiseAbs().maxCoeff(), kRounding);
  }
}

// --- Inverse maps ----------------------------------------------------------------------------

// Oracle: rotation_from_euler (checked against eq. (1.1) above); the angles themselves are
// compared where they are unique (cos theta well away from 0).
TEST(Orientation, EulerRoundTrip) {
  constexpr std::uint32_t kSeed = 21;
  Sampler sampler(kSeed);
  int compared_angles = 0;
  for (int i = 0; i < 2000; ++i) {
    SCOPED_TRACE(::testing::Message() << "seed " << kSeed << ", sample " << i);
    const EulerAngles e = sampler.standard_angles();
    const Eigen::Matrix3d q = rotation_from_euler(e);
    const EulerDecomposition d = euler_from_rotation(q);
    EXPECT_FALSE(d.singular);
    EXPECT_LE(max_abs_diff(rotation_from_euler(d.angles), q), kTight);
    EXPECT_TRUE(in_half_open_pi_range(d.angles.phi)) << d.angles.phi;
    EXPECT_TRUE(in_half_open_pi_range(d.angles.psi)) << d.angles.psi;
    EXPECT_GE(d.angles.theta, -0.5 * kPi);
    EXPECT_LE(d.angles.theta, 0.5 * kPi);
    if (std::cos(e.theta) > 1e-2) {
      ++compared_angles;
      EXPECT_LE(angle_diff(d.angles.phi, e.phi), kTight);
      EXPECT_LE(std::abs(d.angles.theta - e.theta), kTight);
      EXPECT_LE(angle_diff(d.angles.psi, e.psi), kTight);
    }
  }
  EXPECT_GT(compared_angles, 1900);
}

// Oracle: rotation_from_euler. Angles outside the returned ranges give another triple of the
// same rotation, which must lie in the documented ranges.
TEST(Orientation, EulerInverseOfArbitraryAnglesIsInRange) {
  constexpr std::uint32_t kSeed = 22;
  Sampler sampler(kSeed);
  for (int i = 0; i < 1000; ++i) {
    SCOPED_TRACE(::testing::Message() << "seed " << kSeed << ", sample " << i);
    const EulerAngles e{sampler.uniform(-10.0, 10.0), sampler.uniform(-10.0, 10.0),
                        sampler.uniform(-10.0, 10.0)};
    const Eigen::Matrix3d q = rotation_from_euler(e);
    const EulerDecomposition d = euler_from_rotation(q);
    EXPECT_LE(max_abs_diff(rotation_from_euler(d.angles), q), kTight);
    EXPECT_TRUE(in_half_open_pi_range(d.angles.phi));
    EXPECT_TRUE(in_half_open_pi_range(d.angles.psi));
    EXPECT_LE(std::abs(d.angles.theta), 0.5 * kPi);
  }
}

// Oracle: rotation_from_modified_euler (checked against eq. (3.17) above).
TEST(Orientation, ModifiedEulerRoundTrip) {
  constexpr std::uint32_t kSeed = 23;
  Sampler sampler(kSeed);
  int compared_angles = 0;
  for (int i = 0; i < 2000; ++i) {
    SCOPED_TRACE(::testing::Message() << "seed " << kSeed << ", sample " << i);
    const EulerAngles e = sampler.modified_angles();
    const Eigen::Matrix3d q = rotation_from_modified_euler(e);
    const EulerDecomposition d = modified_euler_from_rotation(q);
    EXPECT_FALSE(d.singular);
    EXPECT_LE(max_abs_diff(rotation_from_modified_euler(d.angles), q), kTight);
    EXPECT_TRUE(in_half_open_pi_range(d.angles.phi)) << d.angles.phi;
    EXPECT_TRUE(in_half_open_pi_range(d.angles.psi)) << d.angles.psi;
    EXPECT_GE(d.angles.theta, 0.0);
    EXPECT_LE(d.angles.theta, kPi);
    if (std::sin(e.theta) > 1e-2) {
      ++compared_angles;
      EXPECT_LE(angle_diff(d.angles.phi, e.phi), kTight);
      EXPECT_LE(std::abs(d.angles.theta - e.theta), kTight);
      EXPECT_LE(angle_diff(d.angles.psi, e.psi), kTight);
    }
  }
  EXPECT_GT(compared_angles, 1900);
}

// Oracle: rotation_from_modified_euler, for random rotations (not built from modified angles).
TEST(Orientation, ModifiedEulerInverseOfRandomRotations) {
  constexpr std::uint32_t kSeed = 24;
  Sampler sampler(kSeed);
  for (int i = 0; i < 1000; ++i) {
    SCOPED_TRACE(::testing::Message() << "seed " << kSeed << ", sample " << i);
    const Eigen::Matrix3d q = sampler.rotation();
    const EulerDecomposition d = modified_euler_from_rotation(q);
    EXPECT_LE(max_abs_diff(rotation_from_modified_euler(d.angles), q), kTight);
    EXPECT_TRUE(in_half_open_pi_range(d.angles.phi));
    EXPECT_TRUE(in_half_open_pi_range(d.angles.psi));
    EXPECT_GE(d.angles.theta, 0.0);
    EXPECT_LE(d.angles.theta, kPi);
  }
}

// Oracle: the range (-pi, pi] of the header. atan2 returns -pi for a -0.0 first argument; the
// inverse maps must return +pi for a half turn about z whatever the signs of the zero entries.
TEST(Orientation, HalfTurnAboutZGivesPlusPi) {
  for (const double zero : {0.0, -0.0}) {
    SCOPED_TRACE(::testing::Message() << "zero entries " << zero);
    Eigen::Matrix3d q;
    q << -1.0, zero, zero, zero, -1.0, zero, zero, zero, 1.0;
    const EulerDecomposition standard = euler_from_rotation(q);
    EXPECT_EQ(standard.angles.phi, kPi);
    EXPECT_EQ(standard.angles.theta, 0.0);
    EXPECT_EQ(standard.angles.psi, 0.0);
    const EulerDecomposition modified = modified_euler_from_rotation(q);
    EXPECT_TRUE(modified.singular);
    EXPECT_EQ(modified.angles.phi, 0.0);
    EXPECT_EQ(modified.angles.psi, kPi);
  }
}

// Oracle: eq. (1.1) at theta = +-pi/2, where the top-left block is a rotation by phi + psi
// (theta = pi/2) or phi - psi (theta = -pi/2); the header fixes psi = 0.
TEST(Orientation, EulerGimbalLock) {
  constexpr std::uint32_t kSeed = 31;
  Sampler sampler(kSeed);
  const std::vector<double> offsets = {0.0, 1e-14, -1e-14, 3e-13, -3e-13};
  for (int i = 0; i < 200; ++i) {
    const double phi = sampler.uniform(-kPi, kPi);
    const double psi = sampler.uniform(-kPi, kPi);
    for (const double sign : {1.0, -1.0}) {
      for (const double offset : offsets) {
        const double theta = sign * 0.5 * kPi + offset;
        SCOPED_TRACE(::testing::Message() << "seed " << kSeed << ", sample " << i
                                          << ", theta = pi/2 * " << sign << " + " << offset);
        const Eigen::Matrix3d q = rotation_from_euler({phi, theta, psi});
        const EulerDecomposition d = euler_from_rotation(q);
        EXPECT_TRUE(d.singular);
        EXPECT_EQ(d.angles.psi, 0.0);
        EXPECT_LE(std::abs(d.angles.theta - sign * 0.5 * kPi), 1e-12);
        EXPECT_LE(angle_diff(d.angles.phi, phi + sign * psi), kTight);
        EXPECT_TRUE(in_half_open_pi_range(d.angles.phi));
        EXPECT_LE(max_abs_diff(rotation_from_euler(d.angles), q), kTight);
      }
    }
    // Exactly cos theta = 0, built from the (cos, sin) pairs.
    for (const double sign : {1.0, -1.0}) {
      SCOPED_TRACE(::testing::Message() << "seed " << kSeed << ", sample " << i
                                        << ", exact cos theta = 0, sin theta = " << sign);
      const Eigen::Matrix3d q = rotation_from_euler_cs(std::cos(phi), std::sin(phi), 0.0, sign,
                                                       std::cos(psi), std::sin(psi));
      const EulerDecomposition d = euler_from_rotation(q);
      EXPECT_TRUE(d.singular);
      EXPECT_EQ(d.angles.psi, 0.0);
      EXPECT_EQ(d.angles.theta, sign * 0.5 * kPi);
      EXPECT_LE(max_abs_diff(rotation_from_euler(d.angles), q), kTight);
    }
  }
}

// Oracle: rotation_from_euler. Just outside the gimbal-lock band (cos theta from 1e-1 down to
// 1e-11) the decomposition is regular and must still rebuild Q to 1e-12: phi and psi are each
// ill-conditioned there, so this fails if they are extracted independently of each other (the
// input is also given with absolute rounding errors, see with_absolute_rounding).
TEST(Orientation, EulerNearGimbalLockRebuildsExactly) {
  constexpr std::uint32_t kSeed = 32;
  Sampler sampler(kSeed);
  for (int i = 0; i < 100; ++i) {
    const double phi = sampler.uniform(-kPi, kPi);
    const double psi = sampler.uniform(-kPi, kPi);
    const Eigen::Matrix3d mixer = sampler.rotation();
    for (const double sign : {1.0, -1.0}) {
      for (int k = 1; k <= 11; ++k) {
        const double theta = sign * (0.5 * kPi - std::pow(10.0, -k));
        SCOPED_TRACE(::testing::Message() << "seed " << kSeed << ", sample " << i << ", theta "
                                          << theta << ", cos theta 1e-" << k);
        const std::vector<Eigen::Matrix3d> inputs = {
            rotation_from_euler({phi, theta, psi}),
            with_absolute_rounding(rotation_from_euler({phi, theta, psi}), mixer)};
        for (const Eigen::Matrix3d& q : inputs) {
          const EulerDecomposition d = euler_from_rotation(q);
          EXPECT_FALSE(d.singular);
          EXPECT_LE(max_abs_diff(rotation_from_euler(d.angles), q), kTight);
        }
      }
    }
  }
}

// Oracle: eq. (3.17) at theta = 0 (Q = Rz(psi)) and theta = pi (only 2 phi - psi is defined);
// the header fixes phi = 0.
TEST(Orientation, ModifiedEulerSingularities) {
  constexpr std::uint32_t kSeed = 33;
  Sampler sampler(kSeed);
  for (int i = 0; i < 200; ++i) {
    const double phi = sampler.uniform(-kPi, kPi);
    const double psi = sampler.uniform(-kPi, kPi);
    for (const double theta : {0.0, 1e-14, -1e-14, 3e-13}) {
      SCOPED_TRACE(::testing::Message()
                   << "seed " << kSeed << ", sample " << i << ", theta " << theta);
      const Eigen::Matrix3d q = rotation_from_modified_euler({phi, theta, psi});
      const EulerDecomposition d = modified_euler_from_rotation(q);
      EXPECT_TRUE(d.singular);
      EXPECT_EQ(d.angles.phi, 0.0);
      EXPECT_LE(std::abs(d.angles.theta), 1e-12);
      EXPECT_LE(angle_diff(d.angles.psi, psi), kTight);
      EXPECT_TRUE(in_half_open_pi_range(d.angles.psi));
      EXPECT_LE(max_abs_diff(rotation_from_modified_euler(d.angles), q), kTight);
      EXPECT_LE(max_abs_diff(axis_angle(psi, Eigen::Vector3d::UnitZ()), q), 1e-12);
    }
    for (const double offset : {0.0, 1e-14, -1e-14, -3e-13}) {
      const double theta = kPi + offset;
      SCOPED_TRACE(::testing::Message()
                   << "seed " << kSeed << ", sample " << i << ", theta = pi + " << offset);
      const Eigen::Matrix3d q = rotation_from_modified_euler({phi, theta, psi});
      const EulerDecomposition d = modified_euler_from_rotation(q);
      EXPECT_TRUE(d.singular);
      EXPECT_EQ(d.angles.phi, 0.0);
      EXPECT_LE(std::abs(d.angles.theta - kPi), 1e-12);
      EXPECT_LE(angle_diff(2.0 * d.angles.phi - d.angles.psi, 2.0 * phi - psi), kTight);
      EXPECT_TRUE(in_half_open_pi_range(d.angles.psi));
      EXPECT_LE(max_abs_diff(rotation_from_modified_euler(d.angles), q), kTight);
    }
    // Exactly sin theta = 0, built from elementary rotations with exact (cos, sin) pairs.
    for (const double ctheta : {1.0, -1.0}) {
      SCOPED_TRACE(::testing::Message()
                   << "seed " << kSeed << ", sample " << i << ", exact cos theta = " << ctheta);
      const double torsion = psi - phi;
      const Eigen::Matrix3d q = rotation_z(std::cos(phi), std::sin(phi)) * rotation_y(ctheta, 0.0) *
                                rotation_z(std::cos(torsion), std::sin(torsion));
      const EulerDecomposition d = modified_euler_from_rotation(q);
      EXPECT_TRUE(d.singular);
      EXPECT_EQ(d.angles.phi, 0.0);
      EXPECT_EQ(d.angles.theta, ctheta > 0.0 ? 0.0 : kPi);
      EXPECT_LE(max_abs_diff(rotation_from_modified_euler(d.angles), q), kTight);
    }
  }
}

// Oracle: rotation_from_modified_euler, just outside the singular band at theta = 0 and pi
// (sin theta from 1e-1 down to 1e-11), where phi and psi - phi are ill-conditioned separately;
// inputs also with absolute rounding errors as above.
TEST(Orientation, ModifiedEulerNearSingularityRebuildsExactly) {
  constexpr std::uint32_t kSeed = 34;
  Sampler sampler(kSeed);
  for (int i = 0; i < 100; ++i) {
    const double phi = sampler.uniform(-kPi, kPi);
    const double psi = sampler.uniform(-kPi, kPi);
    const Eigen::Matrix3d mixer = sampler.rotation();
    for (int k = 1; k <= 11; ++k) {
      const double small = std::pow(10.0, -k);
      for (const double theta : {small, kPi - small}) {
        SCOPED_TRACE(::testing::Message() << "seed " << kSeed << ", sample " << i << ", theta "
                                          << theta << ", sin theta 1e-" << k);
        const std::vector<Eigen::Matrix3d> inputs = {
            rotation_from_modified_euler({phi, theta, psi}),
            with_absolute_rounding(rotation_from_modified_euler({phi, theta, psi}), mixer)};
        for (const Eigen::Matrix3d& q : inputs) {
          const EulerDecomposition d = modified_euler_from_rotation(q);
          EXPECT_FALSE(d.singular);
          EXPECT_LE(max_abs_diff(rotation_from_modified_euler(d.angles), q), kTight);
        }
      }
    }
  }
}

// --- Quaternions -----------------------------------------------------------------------------

// Oracle: the textbook matrix of a unit quaternion (w, v):
// Q = (w^2 - |v|^2) I + 2 v v^T + 2 w [v]x.
TEST(Orientation, QuaternionRoundTrip) {
  constexpr std::uint32_t kSeed = 41;
  Sampler sampler(kSeed);
  for (int i = 0; i < 1000; ++i) {
    SCOPED_TRACE(::testing::Message() << "seed " << kSeed << ", sample " << i);
    const Eigen::Quaterniond raw = sampler.quaternion();
    const Eigen::Quaterniond unit = raw.normalized();
    const double w = unit.w();
    const Eigen::Vector3d v = unit.vec();
    Eigen::Matrix3d vx;
    vx << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
    const Eigen::Matrix3d textbook = (w * w - v.squaredNorm()) * Eigen::Matrix3d::Identity() +
                                     2.0 * v * v.transpose() + 2.0 * w * vx;

    const Eigen::Matrix3d q = rotation_from_quaternion(raw);
    EXPECT_LE(max_abs_diff(q, textbook), 1e-14);
    // Not normalised by the caller, and of either sign: the same rotation.
    EXPECT_LE(max_abs_diff(rotation_from_quaternion(Eigen::Quaterniond(-3.5 * raw.coeffs())), q),
              1e-14);

    const Eigen::Quaterniond back = quaternion_from_rotation(q);
    EXPECT_GE(back.w(), 0.0);
    EXPECT_NEAR(back.norm(), 1.0, kRounding);
    const double sign = w >= 0.0 ? 1.0 : -1.0;
    EXPECT_LE((back.coeffs() - sign * unit.coeffs()).cwiseAbs().maxCoeff(), kTight);
  }
}

// Oracle: a half turn about u is the quaternion (0, +-u) and the matrix 2 u u^T - I.
TEST(Orientation, QuaternionOfHalfTurns) {
  constexpr std::uint32_t kSeed = 42;
  Sampler sampler(kSeed);
  std::vector<Eigen::Vector3d> axes = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                       Eigen::Vector3d::UnitZ(),
                                       Eigen::Vector3d(1.0, 1.0, 0.0).normalized()};
  for (int i = 0; i < 200; ++i) axes.push_back(sampler.unit_vector());
  for (std::size_t i = 0; i < axes.size(); ++i) {
    SCOPED_TRACE(::testing::Message() << "seed " << kSeed << ", axis " << i);
    const Eigen::Vector3d& u = axes[i];
    const Eigen::Matrix3d q = 2.0 * u * u.transpose() - Eigen::Matrix3d::Identity();
    const Eigen::Quaterniond quat = quaternion_from_rotation(q);
    EXPECT_GE(quat.w(), 0.0);
    EXPECT_LE(quat.w(), kRounding);
    EXPECT_NEAR(std::abs(quat.vec().dot(u)), 1.0, kRounding);
    EXPECT_LE(max_abs_diff(rotation_from_quaternion(quat), q), kTight);
    const Eigen::Quaterniond plus(0.0, u.x(), u.y(), u.z());
    const Eigen::Quaterniond minus(0.0, -u.x(), -u.y(), -u.z());
    EXPECT_LE(max_abs_diff(rotation_from_quaternion(plus), q), kRounding);
    EXPECT_LE(max_abs_diff(rotation_from_quaternion(minus), q), kRounding);
  }
}

// Oracle: the header's @throws (|q| < kNormalisationTolerance or a non-finite component).
TEST(Orientation, QuaternionRejectsZeroAndNonFinite) {
  const std::vector<Eigen::Quaterniond> bad = {
      Eigen::Quaterniond(0.0, 0.0, 0.0, 0.0),  Eigen::Quaterniond(1e-13, 0.0, 0.0, 0.0),
      Eigen::Quaterniond(kNaN, 0.0, 0.0, 0.0), Eigen::Quaterniond(1.0, 0.0, kNaN, 0.0),
      Eigen::Quaterniond(1.0, 0.0, 0.0, kInf), Eigen::Quaterniond(-kInf, 0.0, 0.0, 0.0)};
  for (std::size_t i = 0; i < bad.size(); ++i) {
    SCOPED_TRACE(::testing::Message() << "case " << i);
    const std::string message = invalid_argument_message([&] { rotation_from_quaternion(bad[i]); });
    EXPECT_TRUE(contains(message, "rotation_from_quaternion")) << message;
    EXPECT_TRUE(contains(message, "quaternion")) << message;
  }
  // Small but normalisable.
  const Eigen::Quaterniond small(0.0, 1e-11, 0.0, 0.0);
  EXPECT_LE(max_abs_diff(rotation_from_quaternion(small),
                         Eigen::Matrix3d(Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal())),
            kRounding);
}

// Oracle: the header's @throws (not a rotation: |Q^T Q - I| > 1e-9, det Q < 0, or non-finite).
TEST(Orientation, NonRotationMatricesAreRejected) {
  const Eigen::Matrix3d rotation = axis_angle(0.7, Eigen::Vector3d(1.0, 2.0, 3.0).normalized());
  Eigen::Matrix3d with_nan = rotation;
  with_nan(1, 2) = kNaN;
  Eigen::Matrix3d with_inf = rotation;
  with_inf(0, 0) = kInf;
  Eigen::Matrix3d perturbed = rotation;
  perturbed(2, 0) += 1e-6;
  const std::vector<Eigen::Matrix3d> bad = {
      Eigen::Matrix3d(Eigen::Vector3d(1.0, 1.0, -1.0).asDiagonal()),  // reflection
      -rotation,                                                      // improper, det -1
      2.0 * rotation,                                                 // scaled
      (1.0 + 1e-7) * Eigen::Matrix3d::Identity(),                     // slightly scaled
      Eigen::Matrix3d::Zero(),
      with_nan,
      with_inf,
      perturbed};
  for (std::size_t i = 0; i < bad.size(); ++i) {
    SCOPED_TRACE(::testing::Message() << "case " << i);
    const Eigen::Matrix3d& m = bad[i];
    const std::vector<std::pair<std::string, std::function<void()>>> calls = {
        {"euler_from_rotation", [&] { euler_from_rotation(m); }},
        {"modified_euler_from_rotation", [&] { modified_euler_from_rotation(m); }},
        {"quaternion_from_rotation", [&] { quaternion_from_rotation(m); }},
        {"rotation_log", [&] { rotation_log(m); }},
        {"rotation_distance", [&] { rotation_distance(m, rotation); }},
        {"rotation_distance", [&] { rotation_distance(rotation, m); }}};
    for (const auto& [name, call] : calls) {
      SCOPED_TRACE(name);
      const std::string message = invalid_argument_message(call);
      EXPECT_TRUE(contains(message, name + "()")) << message;
      EXPECT_TRUE(contains(message, "rotation matrix")) << message;
      EXPECT_TRUE(contains(message, "det Q")) << message;
    }
  }
}

// Oracle: the header's tolerance 1e-9 on |Q^T Q - I|: matrices within it are accepted.
TEST(Orientation, NearlyOrthogonalMatricesAreAccepted) {
  const Eigen::Matrix3d rotation = axis_angle(0.7, Eigen::Vector3d(1.0, 2.0, 3.0).normalized());
  Eigen::Matrix3d perturbed = rotation;
  perturbed(2, 0) += 1e-11;
  for (const Eigen::Matrix3d& m : {perturbed, Eigen::Matrix3d((1.0 + 4e-10) * rotation)}) {
    EXPECT_NO_THROW(euler_from_rotation(m));
    EXPECT_NO_THROW(modified_euler_from_rotation(m));
    EXPECT_NO_THROW(quaternion_from_rotation(m));
    EXPECT_NO_THROW(rotation_log(m));
  }
  // Each factor is accepted (|Q^T Q - I| ~ 8e-10) although a^T b is not (~1.6e-9).
  const Eigen::Matrix3d a = (1.0 + 4e-10) * rotation;
  const Eigen::Matrix3d b = (1.0 + 4e-10) * axis_angle(0.3, Eigen::Vector3d::UnitZ()) * rotation;
  double distance = 0.0;
  EXPECT_NO_THROW(distance = rotation_distance(a, b));
  EXPECT_NEAR(distance, 0.3, 1e-9);
}

// --- Angular velocity ------------------------------------------------------------------------

/// omega = vect(dQ/dt Q^T) (eq. (2.15)) by central differences of the rotation along the angle
/// path angles + t rates.
template <class RotationOf>
Eigen::Vector3d finite_difference_omega(RotationOf rotation_of, const EulerAngles& e,
                                        const Eigen::Vector3d& rates) {
  constexpr double kStep = 1e-5;
  const Eigen::Matrix3d dq =
      (rotation_of(add(e, rates, kStep)) - rotation_of(add(e, rates, -kStep))) / (2.0 * kStep);
  return vect(dq * rotation_of(e).transpose());
}

// Oracle: central finite differences of rotation_from_euler (eq. (1.1)), omega = vect(dQ Q^T).
// The relative error is taken w.r.t. max(|omega|, |rates|), which bounds |omega| / |R|.
TEST(Orientation, EulerRateMatrixMatchesFiniteDifferences) {
  constexpr std::uint32_t kSeed = 51;
  Sampler sampler(kSeed);
  for (int i = 0; i < 500; ++i) {
    SCOPED_TRACE(::testing::Message() << "seed " << kSeed << ", sample " << i);
    const EulerAngles e{sampler.uniform(-kPi, kPi), sampler.uniform(-kPi, kPi),
                        sampler.uniform(-kPi, kPi)};
    const Eigen::Vector3d rates = sampler.rates();
    const Eigen::Vector3d omega = euler_rate_matrix(e) * rates;
    const Eigen::Vector3d expected = finite_difference_omega(
        [](const EulerAngles& a) { return rotation_from_euler(a); }, e, rates);
    EXPECT_LE((omega - expected).norm(), 1e-6 * std::max(expected.norm(), rates.norm()));
  }
}

// Oracle: central finite differences of rotation_from_modified_euler (eq. (3.17)).
TEST(Orientation, ModifiedEulerRateMatrixMatchesFiniteDifferences) {
  constexpr std::uint32_t kSeed = 52;
  Sampler sampler(kSeed);
  for (int i = 0; i < 500; ++i) {
    SCOPED_TRACE(::testing::Message() << "seed " << kSeed << ", sample " << i);
    const EulerAngles e{sampler.uniform(-kPi, kPi), sampler.uniform(-kPi, kPi),
                        sampler.uniform(-kPi, kPi)};
    const Eigen::Vector3d rates = sampler.rates();
    const Eigen::Vector3d omega = modified_euler_rate_matrix(e) * rates;
    const Eigen::Vector3d expected = finite_difference_omega(
        [](const EulerAngles& a) { return rotation_from_modified_euler(a); }, e, rates);
    EXPECT_LE((omega - expected).norm(), 1e-6 * std::max(expected.norm(), rates.norm()));
  }
}

// Oracle: eq. (5.26) as printed, and cofactor expansion of its determinant along the first
// column: det R = 1 * (cphi * ctheta cphi + ctheta sphi * sphi) = +cos theta. For the modified
// angles, adding column 3 to column 1 gives (0, 0, 1) and det = -sin theta.
TEST(Orientation, RateMatrixEntriesAndDeterminants) {
  constexpr std::uint32_t kSeed = 53;
  Sampler sampler(kSeed);
  for (int i = 0; i < 500; ++i) {
    SCOPED_TRACE(::testing::Message() << "seed " << kSeed << ", sample " << i);
    const EulerAngles e{sampler.uniform(-kPi, kPi), sampler.uniform(-kPi, kPi),
                        sampler.uniform(-kPi, kPi)};
    const double cf = std::cos(e.phi), sf = std::sin(e.phi);
    const double ct = std::cos(e.theta), st = std::sin(e.theta);
    Eigen::Matrix3d printed;
    printed << 0.0, cf, -ct * sf, 0.0, sf, ct * cf, 1.0, 0.0, st;
    const Eigen::Matrix3d r = euler_rate_matrix(e);
    EXPECT_LE(max_abs_diff(r, printed), kRounding);
    EXPECT_NEAR(r.determinant(), ct, 1e-14);
    EXPECT_NEAR(modified_euler_rate_matrix(e).determinant(), -st, 1e-14);
  }
}

// Oracle: euler_rate_matrix (eq. (5.26), checked above by finite differences).
TEST(Orientation, EulerRatesInvertRateMatrix) {
  constexpr std::uint32_t kSeed = 61;
  Sampler sampler(kSeed);
  for (int i = 0; i < 1000; ++i) {
    SCOPED_TRACE(::testing::Message() << "seed " << kSeed << ", sample " << i);
    const EulerAngles e = sampler.standard_angles();
    if (std::abs(std::cos(e.theta)) < 1e-2) continue;
    const Eigen::Vector3d rates = sampler.rates();
    const Eigen::Matrix3d r = euler_rate_matrix(e);
    EXPECT_LE((euler_rates_from_angular_velocity(e, r * rates) - rates).norm(), 1e-12);
    const Eigen::Vector3d omega = sampler.rates();
    EXPECT_LE((r * euler_rates_from_angular_velocity(e, omega) - omega).norm(), 1e-12);
  }
  // Close to the gimbal lock the rates are large but still solve R t = omega.
  const EulerAngles near{0.4, 0.5 * kPi - 1e-6, -1.1};
  const Eigen::Vector3d omega(0.3, -0.2, 0.5);
  Eigen::Vector3d rates = Eigen::Vector3d::Zero();
  ASSERT_NO_THROW(rates = euler_rates_from_angular_velocity(near, omega));
  EXPECT_LE((euler_rate_matrix(near) * rates - omega).norm(), 1e-9);
}

// Oracle: the header's @throws (|cos theta| < kEulerSingularTolerance: R is singular).
TEST(Orientation, EulerRatesThrowAtGimbalLock) {
  const Eigen::Vector3d omega(0.1, 0.2, 0.3);
  for (const double theta : {0.5 * kPi, -0.5 * kPi, 0.5 * kPi + 1e-14, -0.5 * kPi - 1e-14}) {
    SCOPED_TRACE(::testing::Message() << "theta " << theta);
    ASSERT_LT(std::abs(std::cos(theta)), kEulerSingularTolerance);
    const std::string message = invalid_argument_message([&] {
      euler_rates_from_angular_velocity({0.3, theta, 0.2}, omega);
    });
    EXPECT_TRUE(contains(message, "euler_rates_from_angular_velocity()")) << message;
    EXPECT_TRUE(contains(message, "gimbal lock")) << message;
  }
  EXPECT_THROW(euler_rates_from_angular_velocity({0.0, kNaN, 0.0}, omega), std::invalid_argument);
  EXPECT_THROW(euler_rates_from_angular_velocity({0.0, 0.1, 0.0}, Eigen::Vector3d(kNaN, 0, 0)),
               std::invalid_argument);
}

// --- exp / log / distance --------------------------------------------------------------------

// Oracle: Eigen::AngleAxisd for exp; the known rotation vector for log (|w| < pi, so unique).
TEST(Orientation, ExpLogRoundTrip) {
  constexpr std::uint32_t kSeed = 71;
  Sampler sampler(kSeed);
  std::vector<double> angles = {0.0,  1e-300, 1e-10, 1e-8,       9.99e-5,    1e-4,       1.001e-4,
                                1e-3, 1.0,    3.0,   kPi - 1e-6, kPi - 1e-9, kPi - 1e-12};
  for (int i = 0; i < 1000; ++i) angles.push_back(sampler.uniform(0.0, kPi));
  for (std::size_t i = 0; i < angles.size(); ++i) {
    SCOPED_TRACE(::testing::Message()
                 << "seed " << kSeed << ", case " << i << ", |w| = " << angles[i]);
    const Eigen::Vector3d u = sampler.unit_vector();
    const Eigen::Vector3d w = angles[i] * u;
    const Eigen::Matrix3d q = rotation_exp(w);
    EXPECT_LE(max_abs_diff(q, axis_angle(angles[i], u)), kRounding);
    EXPECT_LE((q.transpose() * q - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), kRounding);
    const Eigen::Vector3d back = rotation_log(q);
    EXPECT_LE((back - w).norm(), kTight);
    // Relative accuracy for small rotations.
    EXPECT_LE((back - w).norm(), 1e-14 * w.norm() + 1e-15) << back.transpose();
  }
}

// Oracle: a half turn about u has rotation vector +-pi u and matrix 2 u u^T - I; log must be
// exact at angle pi (where acos of the trace and the skew part both fail).
TEST(Orientation, LogOfHalfTurns) {
  constexpr std::uint32_t kSeed = 72;
  Sampler sampler(kSeed);
  std::vector<Eigen::Vector3d> axes = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                       Eigen::Vector3d::UnitZ()};
  for (int i = 0; i < 200; ++i) axes.push_back(sampler.unit_vector());
  for (std::size_t i = 0; i < axes.size(); ++i) {
    SCOPED_TRACE(::testing::Message() << "seed " << kSeed << ", axis " << i);
    const Eigen::Vector3d& u = axes[i];
    for (const Eigen::Matrix3d& q :
         {Eigen::Matrix3d(2.0 * u * u.transpose() - Eigen::Matrix3d::Identity()),
          rotation_exp(kPi * u)}) {
      const Eigen::Vector3d w = rotation_log(q);
      EXPECT_NEAR(w.norm(), kPi, 1e-12);
      EXPECT_LE(std::min((w - kPi * u).norm(), (w + kPi * u).norm()), 1e-12);
      EXPECT_LE(max_abs_diff(rotation_exp(w), q), 1e-14);
    }
  }
}

// Oracle: the definition |log(a^T b)| with b = a exp([w]x), |w| < pi, so the distance is |w|.
TEST(Orientation, RotationDistance) {
  constexpr std::uint32_t kSeed = 73;
  Sampler sampler(kSeed);
  for (int i = 0; i < 500; ++i) {
    SCOPED_TRACE(::testing::Message() << "seed " << kSeed << ", sample " << i);
    const Eigen::Matrix3d a = sampler.rotation();
    const Eigen::Vector3d w = sampler.uniform(0.0, kPi) * sampler.unit_vector();
    const Eigen::Matrix3d b = a * rotation_exp(w);
    EXPECT_NEAR(rotation_distance(a, b), w.norm(), kTight);
    EXPECT_NEAR(rotation_distance(b, a), w.norm(), kTight);
    EXPECT_NEAR(rotation_distance(a, a), 0.0, kRounding);
    // Left-invariance: d(c a, c b) = d(a, b).
    const Eigen::Matrix3d c = sampler.rotation();
    EXPECT_NEAR(rotation_distance(c * a, c * b), w.norm(), kTight);
  }
}

// Oracle: the header's range (-pi, pi], and equality modulo 2 pi checked with sin and cos.
TEST(Orientation, WrapAngle) {
  EXPECT_EQ(wrap_angle(0.0), 0.0);
  EXPECT_EQ(wrap_angle(kPi), kPi);
  EXPECT_EQ(wrap_angle(-kPi), kPi);
  EXPECT_EQ(wrap_angle(1.0), 1.0);
  EXPECT_EQ(wrap_angle(-1.0), -1.0);
  EXPECT_NEAR(wrap_angle(3.0 * kPi), kPi, kRounding);
  EXPECT_NEAR(wrap_angle(2.0 * kPi + 0.1), 0.1, kRounding);
  EXPECT_NEAR(wrap_angle(-2.0 * kPi - 0.1), -0.1, kRounding);
  EXPECT_NEAR(wrap_angle(7.0), 7.0 - 2.0 * kPi, kRounding);
  constexpr std::uint32_t kSeed = 81;
  Sampler sampler(kSeed);
  for (int i = 0; i < 1000; ++i) {
    SCOPED_TRACE(::testing::Message() << "seed " << kSeed << ", sample " << i);
    const double a = sampler.uniform(-100.0, 100.0);
    const double r = wrap_angle(a);
    EXPECT_TRUE(in_half_open_pi_range(r)) << r;
    EXPECT_NEAR(std::sin(r), std::sin(a), 1e-13);
    EXPECT_NEAR(std::cos(r), std::cos(a), 1e-13);
  }
}

// --- Conversions between conventions ---------------------------------------------------------

// Oracle: composing the inverse map with the forward map of the other convention (the header
// defines the conversions through the rotation matrix).
TEST(Orientation, ConversionsAgreeWithMatrixPath) {
  constexpr std::uint32_t kSeed = 91;
  Sampler sampler(kSeed);
  for (int i = 0; i < 1000; ++i) {
    SCOPED_TRACE(::testing::Message() << "seed " << kSeed << ", sample " << i);
    const EulerAngles standard = sampler.standard_angles();
    const EulerDecomposition to_modified = modified_euler_from_euler(standard);
    const EulerDecomposition via_matrix =
        modified_euler_from_rotation(rotation_from_euler(standard));
    EXPECT_EQ(to_modified.singular, via_matrix.singular);
    EXPECT_LE(angle_diff(to_modified.angles.phi, via_matrix.angles.phi), kTight);
    EXPECT_LE(std::abs(to_modified.angles.theta - via_matrix.angles.theta), kTight);
    EXPECT_LE(angle_diff(to_modified.angles.psi, via_matrix.angles.psi), kTight);
    EXPECT_LE(max_abs_diff(rotation_from_modified_euler(to_modified.angles),
                           rotation_from_euler(standard)),
              kTight);

    const EulerAngles modified = sampler.modified_angles();
    const EulerDecomposition to_standard = euler_from_modified_euler(modified);
    EXPECT_LE(max_abs_diff(rotation_from_euler(to_standard.angles),
                           rotation_from_modified_euler(modified)),
              kTight);
    // And back again.
    const EulerDecomposition again = modified_euler_from_euler(to_standard.angles);
    if (std::sin(modified.theta) > 1e-2) {
      EXPECT_LE(angle_diff(again.angles.phi, modified.phi), 1e-11);
      EXPECT_LE(std::abs(again.angles.theta - modified.theta), 1e-11);
      EXPECT_LE(angle_diff(again.angles.psi, modified.psi), 1e-11);
    }
  }
}

// Oracle: hand-derived cases. Ry(a) (standard (0, 0, a)) is a tilt a about y with no torsion:
// modified (0, a, 0). Rx(a) (standard (0, a, 0)) is a tilt about x, whose normal
// (0, -sin a, cos a) has azimuth -pi/2: modified (-pi/2, a, 0). Rz(a) has no tilt: modified
// theta = 0 (singular), psi = a. Conversely modified (0, a, 0) = Ry(a) is standard (0, 0, a).
TEST(Orientation, ConversionKnownValues) {
  for (const double a : {0.3, 1.0, 2.5}) {
    SCOPED_TRACE(::testing::Message() << "a = " << a);
    const EulerDecomposition tilt_y = modified_euler_from_euler({0.0, 0.0, a});
    EXPECT_FALSE(tilt_y.singular);
    EXPECT_NEAR(tilt_y.angles.phi, 0.0, kRounding);
    EXPECT_NEAR(tilt_y.angles.theta, a, kRounding);
    EXPECT_NEAR(tilt_y.angles.psi, 0.0, kRounding);

    const double b = std::min(a, 1.4);  // standard theta within [-pi/2, pi/2]
    const EulerDecomposition tilt_x = modified_euler_from_euler({0.0, b, 0.0});
    EXPECT_NEAR(tilt_x.angles.phi, -0.5 * kPi, kRounding);
    EXPECT_NEAR(tilt_x.angles.theta, b, kRounding);
    EXPECT_NEAR(tilt_x.angles.psi, 0.0, kRounding);

    const EulerDecomposition torsion = modified_euler_from_euler({a, 0.0, 0.0});
    EXPECT_TRUE(torsion.singular);
    EXPECT_EQ(torsion.angles.phi, 0.0);
    EXPECT_EQ(torsion.angles.theta, 0.0);
    EXPECT_NEAR(torsion.angles.psi, a, kRounding);

    const EulerDecomposition back = euler_from_modified_euler({0.0, a, 0.0});
    EXPECT_FALSE(back.singular);
    EXPECT_NEAR(back.angles.phi, 0.0, kRounding);
    EXPECT_NEAR(back.angles.theta, 0.0, kRounding);
    EXPECT_NEAR(back.angles.psi, a, kRounding);
  }
}

TEST(Orientation, ConversionsRejectNonFiniteAngles) {
  EXPECT_THROW(modified_euler_from_euler({kNaN, 0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(euler_from_modified_euler({0.0, kInf, 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace pmloci::geometry
