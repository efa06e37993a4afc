#include "geometry/orientation.hpp"

#include <cmath>
#include <ostream>
#include <sstream>
#include <string>

#include "geometry/check.hpp"
#include "geometry/tolerances.hpp"

namespace pmloci::geometry {

namespace {

/// Largest max-abs entry of Q^T Q - I accepted for a rotation matrix (the header's 1e-9): loose
/// enough for matrices read from files or accumulated products, tight enough that the angles
/// extracted from an accepted matrix are meaningful.
constexpr double kRotationOrthogonalityTolerance = 1e-9;

/// Rotation angle [rad] below which rotation_exp uses the Taylor series of sin(t)/t and
/// (1 - cos t)/t^2. The first omitted terms, t^4/120 and t^4/720, are below 1e-18 there.
constexpr double kExpSeriesThreshold = 1e-4;

/// |vector part| of a unit quaternion below which rotation_log uses 2 atan2(s, w)/s ~ 2/w. The
/// omitted relative term s^2/(3 w^2) is below 1e-16 there (w ~ 1 when s is that small).
constexpr double kLogSeriesThreshold = 1e-8;

/// Empty if `q` is a rotation matrix, otherwise a description of what is wrong with it.
std::string rotation_defect(const Eigen::Matrix3d& q) {
  if (!q.allFinite()) return "got a matrix with a non-finite entry";
  const double orthogonality =
      (q.transpose() * q - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  const double det = q.determinant();
  if (orthogonality <= kRotationOrthogonalityTolerance && det > 0.0) return {};
  std::ostringstream out;
  out << "got max |Q^T Q - I| = " << orthogonality << ", det Q = " << det;
  return out.str();
}

/// The expected form, streamed into every "not a rotation" message.
struct ExpectedRotation {};
std::ostream& operator<<(std::ostream& out, ExpectedRotation) {
  return out << "must be a rotation matrix (finite entries, max |Q^T Q - I| <= "
             << kRotationOrthogonalityTolerance << ", det Q > 0)";
}

bool all_finite(const EulerAngles& e) {
  return std::isfinite(e.phi) && std::isfinite(e.theta) && std::isfinite(e.psi);
}

/// Unit quaternion of an (already checked) rotation matrix, w >= 0. Eigen converts with
/// Shepperd's method (the largest of w, x, y, z is taken from a square root of the diagonal), so
/// the result is accurate at every angle, including near pi.
Eigen::Quaterniond quaternion_unchecked(const Eigen::Matrix3d& q) {
  Eigen::Quaterniond quat(q);
  quat.normalize();
  if (quat.w() < 0.0) quat.coeffs() = -quat.coeffs();
  return quat;
}

/// Rotation vector of an (already checked) rotation matrix. With q = (cos(a/2), sin(a/2) u),
/// w >= 0: a = 2 atan2(|v|, w) in [0, pi] and the rotation vector is a u = (a / |v|) v.
/// atan2 keeps full accuracy near a = pi, where acos((tr Q - 1)/2) would not.
Eigen::Vector3d log_unchecked(const Eigen::Matrix3d& q) {
  const Eigen::Quaterniond quat = quaternion_unchecked(q);
  const Eigen::Vector3d v = quat.vec();
  const double s = v.norm();
  if (s < kLogSeriesThreshold) return (2.0 / quat.w()) * v;
  return (2.0 * std::atan2(s, quat.w()) / s) * v;
}

}  // namespace

Eigen::Matrix3d rotation_from_euler(const EulerAngles& e) {
  return rotation_from_euler_cs(std::cos(e.phi), std::sin(e.phi), std::cos(e.theta),
                                std::sin(e.theta), std::cos(e.psi), std::sin(e.psi));
}

EulerDecomposition euler_from_rotation(const Eigen::Matrix3d& q) {
  const std::string defect = rotation_defect(q);
  PMLOCI_CHECK_ARG(defect.empty(), "q " << ExpectedRotation{} << "; " << defect);
  // Q = Rz(phi) Rx(theta) Ry(psi) =
  //   [[cphi cpsi - sphi stheta spsi, -sphi ctheta, cphi spsi + sphi stheta cpsi],
  //    [sphi cpsi + cphi stheta spsi,  cphi ctheta, sphi spsi - cphi stheta cpsi],
  //    [-ctheta spsi,                  stheta,      ctheta cpsi]].
  // Q(2,1) = sin theta and hypot(Q(0,1), Q(1,1)) = cos theta >= 0, so theta in [-pi/2, pi/2].
  const double ctheta = std::hypot(q(0, 1), q(1, 1));
  EulerDecomposition out;
  out.angles.theta = std::atan2(q(2, 1), ctheta);
  if (ctheta < kEulerSingularTolerance) {
    // Gimbal lock, ctheta = 0, stheta = s = +-1: the top-left block is
    // [[cos(phi + s psi), -s sin(phi + s psi)], [sin(phi + s psi), s cos(phi + s psi)]], so only
    // phi + s psi is defined. With psi = 0, Q = Rz(phi) Rx(theta) and its first column is
    // (cos phi, sin phi, 0).
    out.angles.phi = wrap_angle(std::atan2(q(1, 0), q(0, 0)));
    out.angles.psi = 0.0;
    out.singular = true;
    return out;
  }
  // Column 1 = (-sphi ctheta, cphi ctheta, stheta) with ctheta > 0 gives phi.
  out.angles.phi = wrap_angle(std::atan2(-q(0, 1), q(1, 1)));
  // psi from N = Rz(-phi) Q = Rx(theta) Ry(psi), whose first row is (cpsi, 0, spsi). These
  // entries are O(1) even near the gimbal lock, unlike Q(2,0) = -ctheta spsi and
  // Q(2,2) = ctheta cpsi, so an error in phi is compensated by psi and Q is rebuilt exactly.
  const double cphi = std::cos(out.angles.phi);
  const double sphi = std::sin(out.angles.phi);
  const double n00 = cphi * q(0, 0) + sphi * q(1, 0);
  const double n02 = cphi * q(0, 2) + sphi * q(1, 2);
  out.angles.psi = wrap_angle(std::atan2(n02, n00));
  return out;
}

Eigen::Matrix3d rotation_from_modified_euler(const EulerAngles& e) {
  const double torsion = e.psi - e.phi;
  return rotation_z(std::cos(e.phi), std::sin(e.phi)) *
         rotation_y(std::cos(e.theta), std::sin(e.theta)) *
         rotation_z(std::cos(torsion), std::sin(torsion));
}

EulerDecomposition modified_euler_from_rotation(const Eigen::Matrix3d& q) {
  const std::string defect = rotation_defect(q);
  PMLOCI_CHECK_ARG(defect.empty(), "q " << ExpectedRotation{} << "; " << defect);
  // With sigma = psi - phi, Q = Rz(phi) Ry(theta) Rz(sigma) =
  //   [[cphi ctheta csig - sphi ssig, -cphi ctheta ssig - sphi csig, cphi stheta],
  //    [sphi ctheta csig + cphi ssig, -sphi ctheta ssig + cphi csig, sphi stheta],
  //    [-stheta csig,                  stheta ssig,                  ctheta]].
  // Column 2 = (cphi stheta, sphi stheta, ctheta): stheta = hypot(Q(0,2), Q(1,2)) >= 0, so
  // theta in [0, pi].
  const double stheta = std::hypot(q(0, 2), q(1, 2));
  EulerDecomposition out;
  out.angles.theta = std::atan2(stheta, q(2, 2));
  if (stheta < kEulerSingularTolerance) {
    // theta = 0: Q = Rz(phi + sigma) = Rz(psi). theta = pi: the top-left block is
    // [[-cos(phi - sigma), -sin(phi - sigma)], [-sin(phi - sigma), cos(phi - sigma)]] and only
    // phi - sigma = 2 phi - psi is defined. In both cases phi = 0 leaves Q = Ry(theta) Rz(psi),
    // whose second column is (-ctheta spsi, cpsi, stheta spsi), so Q(1,0) = spsi, Q(1,1) = cpsi.
    out.angles.phi = 0.0;
    out.angles.psi = wrap_angle(std::atan2(q(1, 0), q(1, 1)));
    out.singular = true;
    return out;
  }
  out.angles.phi = wrap_angle(std::atan2(q(1, 2), q(0, 2)));
  // sigma from N = Rz(-phi) Q = Ry(theta) Rz(sigma), whose second row is (ssig, csig, 0): O(1)
  // entries even near theta = 0 or pi, unlike Q(2,0) = -stheta csig and Q(2,1) = stheta ssig.
  const double cphi = std::cos(out.angles.phi);
  const double sphi = std::sin(out.angles.phi);
  const double n10 = -sphi * q(0, 0) + cphi * q(1, 0);
  const double n11 = -sphi * q(0, 1) + cphi * q(1, 1);
  const double sigma = std::atan2(n10, n11);
  out.angles.psi = wrap_angle(out.angles.phi + sigma);
  return out;
}

Eigen::Quaterniond quaternion_from_rotation(const Eigen::Matrix3d& q) {
  const std::string defect = rotation_defect(q);
  PMLOCI_CHECK_ARG(defect.empty(), "q " << ExpectedRotation{} << "; " << defect);
  return quaternion_unchecked(q);
}

Eigen::Matrix3d rotation_from_quaternion(const Eigen::Quaterniond& q) {
  PMLOCI_CHECK_ARG(q.coeffs().allFinite(),
                   "quaternion components must be finite, got (w, x, y, z) = ("
                       << q.w() << ", " << q.x() << ", " << q.y() << ", " << q.z() << ")");
  const double norm = q.coeffs().stableNorm();
  PMLOCI_CHECK_ARG(norm >= kNormalisationTolerance,
                   "quaternion norm must be >= " << kNormalisationTolerance
                                                 << " to define a rotation, got " << norm);
  return Eigen::Quaterniond(q.coeffs() / norm).toRotationMatrix();
}

EulerDecomposition modified_euler_from_euler(const EulerAngles& e) {
  PMLOCI_CHECK_ARG(all_finite(e), "Euler angles must be finite, got (phi, theta, psi) = ("
                                      << e.phi << ", " << e.theta << ", " << e.psi << ")");
  return modified_euler_from_rotation(rotation_from_euler(e));
}

EulerDecomposition euler_from_modified_euler(const EulerAngles& e) {
  PMLOCI_CHECK_ARG(all_finite(e), "modified Euler angles must be finite, got (phi, theta, psi) = ("
                                      << e.phi << ", " << e.theta << ", " << e.psi << ")");
  return euler_from_rotation(rotation_from_modified_euler(e));
}

Eigen::Matrix3d euler_rate_matrix(const EulerAngles& e) {
  // omega = dphi z + dtheta Rz(phi) x + dpsi Rz(phi) Rx(theta) y, with
  // Rz(phi) x = (cphi, sphi, 0) and Rz(phi) Rx(theta) y = (-sphi ctheta, cphi ctheta, stheta).
  const double cphi = std::cos(e.phi);
  const double sphi = std::sin(e.phi);
  const double ctheta = std::cos(e.theta);
  const double stheta = std::sin(e.theta);
  Eigen::Matrix3d r;
  r << 0.0, cphi, -ctheta * sphi,  //
      0.0, sphi, ctheta * cphi,    //
      1.0, 0.0, stheta;
  return r;
}

Eigen::Matrix3d modified_euler_rate_matrix(const EulerAngles& e) {
  // Q = Rz(phi) Ry(theta) Rz(psi - phi):
  // omega = dphi z + dtheta Rz(phi) y + (dpsi - dphi) Rz(phi) Ry(theta) z, with
  // Rz(phi) y = (-sphi, cphi, 0) and Rz(phi) Ry(theta) z = (cphi stheta, sphi stheta, ctheta).
  // Collecting dphi, dtheta, dpsi gives the columns
  //   (-cphi stheta, -sphi stheta, 1 - ctheta), (-sphi, cphi, 0), (cphi stheta, sphi stheta,
  //   ctheta); det = -stheta. 1 - ctheta is evaluated as 2 sin^2(theta/2), free of cancellation.
  const double cphi = std::cos(e.phi);
  const double sphi = std::sin(e.phi);
  const double ctheta = std::cos(e.theta);
  const double stheta = std::sin(e.theta);
  const double half = std::sin(0.5 * e.theta);
  Eigen::Matrix3d r;
  r << -cphi * stheta, -sphi, cphi * stheta,  //
      -sphi * stheta, cphi, sphi * stheta,    //
      2.0 * half * half, 0.0, ctheta;
  return r;
}

Eigen::Vector3d euler_rates_from_angular_velocity(const EulerAngles& e,
                                                  const Eigen::Vector3d& omega) {
  PMLOCI_CHECK_ARG(all_finite(e) && omega.allFinite(),
                   "Euler angles and omega must be finite, got (phi, theta, psi) = ("
                       << e.phi << ", " << e.theta << ", " << e.psi << "), omega = (" << omega.x()
                       << ", " << omega.y() << ", " << omega.z() << ")");
  const double ctheta = std::cos(e.theta);
  PMLOCI_CHECK_ARG(std::abs(ctheta) >= kEulerSingularTolerance,
                   "Euler rates are not defined at the gimbal lock: |cos theta| must be >= "
                       << kEulerSingularTolerance << ", got theta = " << e.theta
                       << " (cos theta = " << ctheta << ")");
  // Rows of eq. (5.26): wx = cphi dtheta - ctheta sphi dpsi, wy = sphi dtheta + ctheta cphi dpsi,
  // wz = dphi + stheta dpsi. Rotating (wx, wy) by -phi separates dtheta and ctheta dpsi.
  const double cphi = std::cos(e.phi);
  const double sphi = std::sin(e.phi);
  const double dtheta = cphi * omega.x() + sphi * omega.y();
  const double dpsi = (-sphi * omega.x() + cphi * omega.y()) / ctheta;
  const double dphi = omega.z() - std::sin(e.theta) * dpsi;
  return {dphi, dtheta, dpsi};
}

Eigen::Matrix3d rotation_exp(const Eigen::Vector3d& w) {
  // Rodrigues: exp([w]x) = I + a [w]x + b [w]x^2, a = sin(t)/t, b = (1 - cos t)/t^2, t = |w|.
  const double t = w.norm();
  double a = 0.0;
  double b = 0.0;
  if (t < kExpSeriesThreshold) {
    const double t2 = t * t;
    a = 1.0 - t2 / 6.0;
    b = 0.5 - t2 / 24.0;
  } else {
    // b = 2 sin^2(t/2) / t^2 avoids the cancellation in 1 - cos t.
    const double half_sinc = std::sin(0.5 * t) / (0.5 * t);
    a = std::sin(t) / t;
    b = 0.5 * half_sinc * half_sinc;
  }
  Eigen::Matrix3d k;
  k << 0.0, -w.z(), w.y(),  //
      w.z(), 0.0, -w.x(),   //
      -w.y(), w.x(), 0.0;
  return Eigen::Matrix3d::Identity() + a * k + b * (k * k);
}

Eigen::Vector3d rotation_log(const Eigen::Matrix3d& q) {
  const std::string defect = rotation_defect(q);
  PMLOCI_CHECK_ARG(defect.empty(), "q " << ExpectedRotation{} << "; " << defect);
  return log_unchecked(q);
}

double rotation_distance(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const std::string defect_a = rotation_defect(a);
  PMLOCI_CHECK_ARG(defect_a.empty(), "a " << ExpectedRotation{} << "; " << defect_a);
  const std::string defect_b = rotation_defect(b);
  PMLOCI_CHECK_ARG(defect_b.empty(), "b " << ExpectedRotation{} << "; " << defect_b);
  // a^T b is not re-checked: two accepted matrices may give a product slightly beyond the
  // orthogonality tolerance, and the quaternion-based log does not need it exact.
  return log_unchecked(a.transpose() * b).norm();
}

double wrap_angle(double a) {
  // std::remainder is exact and returns a value in [-pi, pi] (pi = 2 pi / 2 in doubles); the
  // only value outside (-pi, pi] is -pi, mapped to pi.
  constexpr double kTwoPi = 2.0 * M_PI;
  double r = std::remainder(a, kTwoPi);
  if (r <= -M_PI) r += kTwoPi;
  return r;
}

}  // namespace pmloci::geometry
