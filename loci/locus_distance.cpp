#include "loci/locus_distance.hpp"

#include <cmath>
#include <limits>

#include "geometry/actuated_line_basis.hpp"
#include "geometry/check.hpp"

namespace pmloci::loci {

namespace {

/// det(basis) at (p, Q) in double (for the gradient direction only).
double det_basis(const std::vector<geometry::LineBasisLeg<double>>& legs, const Eigen::Vector3d& p,
                 const Eigen::Matrix3d& Q) {
  const std::vector<geometry::PluckerLine> lines = geometry::actuated_line_basis<double>(legs, p, Q);
  Eigen::Matrix<double, 6, 6> A;
  for (int i = 0; i < 6; ++i) {
    A.block<1, 3>(i, 0) = lines[static_cast<std::size_t>(i)].direction.transpose();
    A.block<1, 3>(i, 3) = lines[static_cast<std::size_t>(i)].moment.transpose();
  }
  return A.partialPivLu().determinant();
}

}  // namespace

LocusDistance locus_distance(const geometry::Mechanism& m, const geometry::Pose& pose,
                             const LocusDistanceOptions& o) {
  PMLOCI_CHECK_ARG(o.max_distance > 0.0 && o.tolerance > 0.0 && o.tolerance < o.max_distance,
                   "locus_distance(): need 0 < tolerance < max_distance [m], got "
                       << o.tolerance << " and " << o.max_distance);
  const DetJDecider decide = o.decider ? o.decider(m) : interval_det_j_decider(m);
  const std::vector<geometry::LineBasisLeg<double>> legs = geometry::line_basis_legs<double>(m);
  LocusDistance r;
  const DetJDecision at = decide(pose);
  r.status_at_pose = at.status;
  r.sign_at_pose = at.decided() ? at.sign : 0;
  if (at.decided() && at.sign == 0) {
    r.nearest = pose.p;
    return r;
  }
  // Lower bound: the largest cube (bisected half-width) whose det(basis) enclosure excludes 0.
  auto cube_free = [&](double h) {
    const Eigen::Vector3d d = Eigen::Vector3d::Constant(h);
    return !det_basis_enclosure(m, pose.p - d, pose.p + d, pose.Q).contains_zero();
  };
  double free = 0.0, blocked = o.max_distance;
  if (at.decided() && cube_free(blocked)) free = blocked;
  while (at.decided() && blocked - free > o.tolerance) {
    const double h = 0.5 * (free + blocked);
    (cube_free(h) ? free : blocked) = h;
  }
  r.lower = free;
  // Upper bound: a certified sign change along -sign(S) grad S.
  const double h = 1e-6;
  Eigen::Vector3d g;
  for (int a = 0; a < 3; ++a) {
    Eigen::Vector3d e = Eigen::Vector3d::Zero();
    e[a] = h;
    g[a] = (det_basis(legs, pose.p + e, pose.Q) - det_basis(legs, pose.p - e, pose.Q)) / (2 * h);
  }
  const double s0 = det_basis(legs, pose.p, pose.Q);
  r.upper = std::numeric_limits<double>::infinity();
  if (!(g.norm() > 0.0)) return r;
  r.direction = (s0 > 0.0 ? -g : g).normalized();
  auto sign_at = [&](double t) { return decide(geometry::Pose{pose.p + t * r.direction, pose.Q}); };
  // The reference sign: at p, or (undecided at p) the first decided sign on the ray.
  int s_ref = r.sign_at_pose;
  double t_in = 0.0, t_out = -1.0;
  for (double t = o.tolerance; t <= o.max_distance; t *= 2.0) {
    const DetJDecision d = sign_at(t);
    if (d.status == DetJDecision::Status::undefined) break;  // left the reachable set
    if (!d.decided()) continue;
    if (s_ref == 0) {
      s_ref = d.sign;
      t_in = t;
      continue;
    }
    if (d.sign == s_ref) {
      t_in = t;
      continue;
    }
    t_out = t;
    break;
  }
  if (t_out < 0.0 || s_ref == 0) return r;
  if (r.sign_at_pose == 0) t_in = 0.0;  // undecided at p: a locus point may be at p itself
  while (t_out - t_in > o.tolerance) {
    const double t = 0.5 * (t_in + t_out);
    const DetJDecision d = sign_at(t);
    if (!d.decided()) break;  // the bracket [t_in, t_out] stays certified; it is not refined
    (d.sign == s_ref ? t_in : t_out) = t;
  }
  r.upper = t_out;
  r.nearest = pose.p + 0.5 * (t_in + t_out) * r.direction;
  return r;
}

}  // namespace pmloci::loci
