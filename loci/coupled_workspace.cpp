#include "loci/coupled_workspace.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/check.hpp"
#include "geometry/orientation.hpp"

namespace pmloci::loci {

CoupledWorkspace coupled_workspace(const geometry::Mechanism& m, double x, double y, double psi,
                                   const CoupledOptions& o) {
  PMLOCI_CHECK_ARG(o.n_phi >= 3 && o.n_phi <= 100000, "n_phi must be in [3, 100000], got " << o.n_phi);
  PMLOCI_CHECK_ARG(o.n_z >= 2 && o.n_z <= 100000, "n_z must be in [2, 100000], got " << o.n_z);
  PMLOCI_CHECK_ARG(o.n_theta >= 1 && o.n_theta <= 100000,
                   "n_theta must be in [1, 100000], got " << o.n_theta);
  PMLOCI_CHECK_ARG(o.theta_max > 0.0 && o.theta_max < M_PI,
                   "theta_max must be in (0, pi) [rad], got " << o.theta_max);
  PMLOCI_CHECK_ARG(o.tolerance > 0.0 && o.tolerance <= o.theta_max / o.n_theta,
                   "tolerance must be in (0, theta_max / n_theta] [rad], got " << o.tolerance);
  PMLOCI_CHECK_ARG(o.z_f >= 0.0 && std::isfinite(o.z_f), "z_f must be >= 0 [m], got " << o.z_f);
  PMLOCI_CHECK_ARG(std::isfinite(x) && std::isfinite(y) && std::isfinite(psi),
                   "x, y, psi must be finite, got " << x << ", " << y << ", " << psi);
  CoupledWorkspace w;
  w.x = x;
  w.y = y;
  w.psi = psi;
  w.z_f = o.z_f;
  if (w.z_f == 0.0) {
    for (const geometry::Leg& leg : m.legs) w.z_f = std::max(w.z_f, leg.l1 + leg.l5);  // (3.20)
  }
  w.dz = w.z_f / o.n_z;
  ConstraintSet set = o.constraints;
  set.set(ConstraintKind::det_j_sign, false);
  // Q of (3.17) from (X, Y) = (theta cos phi, theta sin phi) without atan2: cos phi = X / theta,
  // sin phi = Y / theta (phi = 0 at theta = 0), and psi - phi by the addition formulas.
  const double cpsi = std::cos(psi), spsi = std::sin(psi);
  auto pose = [&](double z, double X, double Y) {
    const double th = std::sqrt(X * X + Y * Y);
    const double cph = th > 0.0 ? X / th : 1.0, sph = th > 0.0 ? Y / th : 0.0;
    const double cd = cpsi * cph + spsi * sph, sd = spsi * cph - cpsi * sph;  // psi - phi
    const Eigen::Matrix3d Q = geometry::rotation_z(cph, sph) *
                              geometry::rotation_y(std::cos(th), std::sin(th)) *
                              geometry::rotation_z(cd, sd);
    return geometry::Pose{Eigen::Vector3d(x, y, z), Q};
  };
  auto member = [&](double z, double X, double Y, ConstraintKind* k) {
    ++w.evaluations;
    return satisfies_constraints(m, pose(z, X, Y), set, k);
  };
  // S1: the centre height from a z grid at theta = 0 (mechanical constraints).
  double sum = 0.0;
  int count = 0;
  for (int k = 0; k <= o.n_z; ++k) {
    const double z = k * w.dz;
    if (member(z, 0.0, 0.0, nullptr)) {
      sum += z;
      ++count;
    }
  }
  if (count == 0) return w;
  w.z_c = std::round(sum / count / w.dz) * w.dz;
  if (!member(w.z_c, 0.0, 0.0, nullptr)) {
    // The mean node is infeasible (disconnected z intervals): take the feasible node nearest to it.
    double best = 0.0, dist = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= o.n_z; ++k) {
      const double z = k * w.dz;
      if (std::abs(z - w.z_c) < dist && member(z, 0.0, 0.0, nullptr)) {
        best = z;
        dist = std::abs(z - w.z_c);
      }
    }
    w.z_c = best;
  }
  if (o.det_j_sign) {
    // One certified decider for every pose (the checker is rebuilt at each orientation).
    const DetJDecider base = o.constraints.det_j_decider ? o.constraints.det_j_decider(m)
                                                         : interval_det_j_decider(m);
    const DetJDecision ref = base(pose(w.z_c, 0.0, 0.0));
    w.reference_status = ref.status;
    w.reference_det_sign = ref.decided() ? ref.sign : 0.0;
    w.reference_singular = w.reference_det_sign == 0.0;
    if (!w.reference_singular) {
      long long* undecided = &w.undecided_det_j;
      const DetJDecider counted = [base, undecided](const geometry::Pose& p) {
        const DetJDecision d = base(p);
        if (d.status == DetJDecision::Status::undecided) ++*undecided;
        return d;
      };
      set.set(ConstraintKind::det_j_sign, true);
      set.det_j_reference_sign = w.reference_det_sign;
      set.det_j_decider = [counted](const geometry::Mechanism&) { return counted; };
    }
  }
  w.empty = false;
  const double step = o.theta_max / o.n_theta;

  // S4: one section at height z around (xc, yc); false if the centre is infeasible.
  auto section = [&](double z, double xc, double yc, CoupledSection& s) {
    s = CoupledSection{};
    s.z = z;
    s.centre_x = xc;
    s.centre_y = yc;
    const std::size_t n = static_cast<std::size_t>(o.n_phi);
    s.radius.assign(n, 0.0);
    s.phi.assign(n, std::atan2(yc, xc));
    s.theta.assign(n, std::hypot(xc, yc));
    s.active.assign(n, ConstraintKind::none);
    if (!member(z, xc, yc, nullptr)) return false;
    for (std::size_t j = 0; j < n; ++j) {
      const double g = 2 * M_PI * static_cast<double>(j) / o.n_phi;
      const double cg = std::cos(g), sg = std::sin(g);
      double r_in = 0.0, r_out = -1.0;
      ConstraintKind kind = ConstraintKind::none;
      for (int k = 1;; ++k) {
        const double r = k * step;
        if (std::hypot(xc + r * cg, yc + r * sg) > o.theta_max) break;
        if (!member(z, xc + r * cg, yc + r * sg, &kind)) {
          r_out = r;
          break;
        }
        r_in = r;
      }
      if (r_out > 0.0) {
        while (r_out - r_in > o.tolerance) {
          const double r = 0.5 * (r_in + r_out);
          ConstraintKind k2;
          if (member(z, xc + r * cg, yc + r * sg, &k2)) {
            r_in = r;
          } else {
            r_out = r;
            kind = k2;
          }
        }
      }
      const double r = r_out > 0.0 ? 0.5 * (r_in + r_out) : r_in;
      const double X = xc + r * cg, Y = yc + r * sg;
      s.radius[j] = r;
      s.theta[j] = std::hypot(X, Y);
      s.phi[j] = std::atan2(Y, X);
      s.active[j] = kind;
    }
    // Polygon area and centroid (shoelace).
    double a2 = 0.0, cx = 0.0, cy = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      const std::size_t k = (j + 1) % n;
      const double X0 = s.theta[j] * std::cos(s.phi[j]), Y0 = s.theta[j] * std::sin(s.phi[j]);
      const double X1 = s.theta[k] * std::cos(s.phi[k]), Y1 = s.theta[k] * std::sin(s.phi[k]);
      const double cr = X0 * Y1 - X1 * Y0;
      a2 += cr;
      cx += (X0 + X1) * cr;
      cy += (Y0 + Y1) * cr;
    }
    s.area = 0.5 * a2;
    if (std::abs(a2) > 0.0) {
      s.centre_x = cx / (3 * a2);
      s.centre_y = cy / (3 * a2);
    }
    return true;
  };

  // One plane: the section around the current centre (xc, yc), stored with that centre; the
  // centre then moves to the section's centroid (S5, S11). False when the section degenerates.
  auto advance = [&](double z, double& xc, double& yc, std::vector<CoupledSection>& out) {
    CoupledSection s;
    const bool ok = section(z, xc, yc, s);
    const double next_x = s.centre_x, next_y = s.centre_y;
    s.centre_x = xc;
    s.centre_y = yc;
    out.push_back(s);
    if (ok) {
      xc = next_x;
      yc = next_y;
    }
    return ok;
  };
  // Phase I (S3-S7): upwards from z_c.
  std::vector<CoupledSection> up, down;
  double xc = 0.0, yc = 0.0;
  double xc0 = 0.0, yc0 = 0.0;
  for (int k = 0; k <= o.n_z; ++k) {
    if (!advance(w.z_c + k * w.dz, xc, yc, up)) {
      w.top_degenerate = true;
      break;
    }
    if (k == 0) {
      xc0 = xc;
      yc0 = yc;
    }
  }
  // Phase II (S8-S13): downwards from z_c - dz, from the centroid of the section at z_c.
  xc = xc0;
  yc = yc0;
  for (int k = 1; k <= o.n_z; ++k) {
    const double z = w.z_c - k * w.dz;
    if (z < 0.0) break;
    if (!advance(z, xc, yc, down)) {
      w.bottom_degenerate = true;
      break;
    }
  }
  // Phase III (S14): sections in increasing z.
  for (auto it = down.rbegin(); it != down.rend(); ++it) w.sections.push_back(*it);
  for (const CoupledSection& s : up) w.sections.push_back(s);
  const double sector = std::sin(2 * M_PI / o.n_phi);
  for (std::size_t i = 0; i + 1 < w.sections.size(); ++i) {
    const CoupledSection &a = w.sections[i], &b = w.sections[i + 1];
    for (std::size_t j = 0; j < a.radius.size(); ++j) {
      const std::size_t k = (j + 1) % a.radius.size();
      const double tj = 0.5 * (a.radius[j] + b.radius[j]), tk = 0.5 * (a.radius[k] + b.radius[k]);
      w.volume += 0.5 * w.dz * tj * tk * sector;  // (3.21)
    }
    w.volume_polygon += 0.5 * w.dz * (a.area + b.area);
  }
  w.z_min = w.sections.front().z;
  w.z_max = w.sections.back().z;
  for (const CoupledSection& s : w.sections) {
    for (std::size_t j = 0; j < s.radius.size(); ++j) {
      if (s.radius[j] > 0.0) w.max_theta = std::max(w.max_theta, s.theta[j]);
      ++w.active_counts[static_cast<std::size_t>(s.active[j])];
    }
  }
  return w;
}

}  // namespace pmloci::loci
