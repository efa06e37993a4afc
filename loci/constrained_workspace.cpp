#include "loci/constrained_workspace.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "geometry/check.hpp"
#include "geometry/orientation.hpp"
#include "loci/shell_workspace.hpp"

namespace pmloci::loci {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// A closed-form limit along a ray and the constraint it belongs to.
struct Limit {
  double t = kInf;
  ConstraintKind kind = ConstraintKind::none;
  void take(double value, ConstraintKind k) {
    if (value < t) {
      t = value;
      kind = k;
    }
  }
};

/// Exit parameter of the ray c + t d (|d| = 1) from the ball (s, R) that contains c.
double ball_exit(const Eigen::Vector3d& c, const Eigen::Vector3d& d, const Eigen::Vector3d& s,
                 double R) {
  const Eigen::Vector3d w = c - s;
  const double b = d.dot(w), q = w.squaredNorm() - R * R;
  return -b + std::sqrt(std::max(0.0, b * b - q));
}

/// First entry parameter (> 0) of the ray into the ball (s, R) that does not contain c, or inf.
double ball_entry(const Eigen::Vector3d& c, const Eigen::Vector3d& d, const Eigen::Vector3d& s,
                  double R) {
  const Eigen::Vector3d w = c - s;
  const double b = d.dot(w), q = w.squaredNorm() - R * R;
  const double disc = b * b - q;
  if (disc <= 0.0) return kInf;
  const double t = -b - std::sqrt(disc);
  return t > 0.0 ? t : kInf;
}

/// Exit of the ray from the vertical cylinder x^2 + y^2 < R^2 that contains c, or inf.
double cylinder_exit(const Eigen::Vector3d& c, const Eigen::Vector3d& d, double R) {
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a <= 0.0) return kInf;
  const double b = c.x() * d.x() + c.y() * d.y(), q = c.x() * c.x() + c.y() * c.y() - R * R;
  return (-b + std::sqrt(std::max(0.0, b * b - a * q))) / a;
}

/// The constraints of `set` that have no closed form along a ray.
ConstraintSet marched_part(const ConstraintSet& set) {
  ConstraintSet s = set;
  s.set(ConstraintKind::leg_length, false)
      .set(ConstraintKind::z_floor, false)
      .set(ConstraintKind::rotation_sign, false)
      .set(ConstraintKind::singular_cylinder, false);
  return s;
}

bool any_on(const ConstraintSet& s) {
  return std::any_of(s.on.begin(), s.on.end(), [](bool b) { return b; });
}

double standard_phi(const Eigen::Matrix3d& Q) { return std::atan2(-Q(0, 1), Q(1, 1)); }

}  // namespace

Eigen::Vector3d ConstantOrientationWorkspace::boundary_point(int i, int j) const {
  const double p = polar[static_cast<std::size_t>(i)], a = azimuth[static_cast<std::size_t>(j)];
  const Eigen::Vector3d d(std::sin(p) * std::cos(a), std::sin(p) * std::sin(a), std::cos(p));
  return centre + radius[static_cast<std::size_t>(i * n_azimuth + j)] * d;
}

std::array<Eigen::Vector3d, 2> leg_length_bounding_box(const geometry::Mechanism& m,
                                                       const Eigen::Matrix3d& Q,
                                                       const ConstraintSet& set) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(-kInf), hi = Eigen::Vector3d::Constant(kInf);
  for (const LegShell& s : leg_shells(m, Q)) {
    lo = lo.cwiseMax(s.centre - Eigen::Vector3d::Constant(s.r_out));
    hi = hi.cwiseMin(s.centre + Eigen::Vector3d::Constant(s.r_out));
  }
  if (set.enabled(ConstraintKind::z_floor)) lo.z() = std::max(lo.z(), 0.0);
  return {lo, hi};
}

ConstantOrientationWorkspace constant_orientation_workspace(const geometry::Mechanism& m,
                                                            const Eigen::Matrix3d& Q,
                                                            const ConstraintSet& set,
                                                            const RaySearchOptions& o) {
  PMLOCI_CHECK_ARG(o.n_polar >= 3 && o.n_polar <= 100000, "n_polar must be in [3, 100000], got " << o.n_polar);
  PMLOCI_CHECK_ARG(o.n_azimuth >= 4 && o.n_azimuth <= 100000,
                   "n_azimuth must be in [4, 100000], got " << o.n_azimuth);
  PMLOCI_CHECK_ARG(o.march_step > 0.0 && std::isfinite(o.march_step),
                   "march_step must be a finite length > 0 [m], got " << o.march_step);
  PMLOCI_CHECK_ARG(o.tolerance > 0.0 && o.tolerance <= o.march_step,
                   "tolerance must be in (0, march_step] [m], got " << o.tolerance);
  PMLOCI_CHECK_ARG(o.centre_grid >= 2 && o.centre_grid <= 200,
                   "centre_grid must be in [2, 200], got " << o.centre_grid);
  ConstantOrientationWorkspace w;
  w.n_polar = o.n_polar;
  w.n_azimuth = o.n_azimuth;
  for (int i = 0; i < o.n_polar; ++i) w.polar.push_back(M_PI * i / (o.n_polar - 1));
  for (int j = 0; j < o.n_azimuth; ++j) w.azimuth.push_back(2 * M_PI * j / (o.n_azimuth - 1));
  const std::size_t nrays = static_cast<std::size_t>(o.n_polar * o.n_azimuth);
  w.radius.assign(nrays, 0.0);
  w.active.assign(nrays, ConstraintKind::none);
  w.intervals.assign(nrays, 0);

  const ConstraintChecker full(m, Q, set), marched(m, Q, marched_part(set));
  auto member = [&](const Eigen::Vector3d& p, const ConstraintChecker& s, ConstraintKind* first) {
    ++w.evaluations;
    return s(p, first);
  };
  // (3.10) is constant at constant orientation.
  if (set.enabled(ConstraintKind::rotation_sign) && !(standard_phi(Q) > 0.0)) {
    w.emptiness = EmptinessStatus::proven_empty;
    return w;
  }

  // S3: the centre: centroid of the feasible nodes of a grid over [lo, hi] (and of `extra`), or
  // the feasible candidate nearest to it; false if there is none.
  auto grid_centre = [&](const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                         const std::vector<Eigen::Vector3d>& extra) {
    std::vector<Eigen::Vector3d> feasible = extra;
    const int n = o.centre_grid;
    for (int a = 0; a < n; ++a) {
      for (int b = 0; b < n; ++b) {
        for (int c = 0; c < n; ++c) {
          const Eigen::Vector3d f((a + 0.5) / n, (b + 0.5) / n, (c + 0.5) / n);
          const Eigen::Vector3d p = lo + f.cwiseProduct(hi - lo);
          if (member(p, full, nullptr)) feasible.push_back(p);
        }
      }
    }
    if (feasible.empty()) return false;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& p : feasible) mean += p;
    mean /= static_cast<double>(feasible.size());
    if (member(mean, full, nullptr)) {
      w.centre = mean;
    } else {
      w.centre = *std::min_element(feasible.begin(), feasible.end(),
                                   [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
                                     return (a - mean).squaredNorm() < (b - mean).squaredNorm();
                                   });
    }
    return true;
  };
  const auto box = leg_length_bounding_box(m, Q, set);
  if (o.centre) {
    w.centre = *o.centre;
    if (!member(w.centre, full, nullptr)) return w;
  } else if ((box[0].array() >= box[1].array()).any() || !grid_centre(box[0], box[1], {})) {
    // No node of the grid is feasible: the certified search decides.
    const FeasibleSearchResult found = find_feasible_point(m, Q, set, o.search);
    w.search_boxes = found.boxes;
    w.evaluations += found.boxes;
    w.emptiness = found.status;
    if (found.status != EmptinessStatus::not_empty) return w;
    grid_centre(found.region[0], found.region[1], {found.point});
  }
  w.emptiness = EmptinessStatus::not_empty;
  w.empty = false;

  const std::vector<LegShell> shells = leg_shells(m, Q);
  const double R_cyl = set.enabled(ConstraintKind::singular_cylinder)
                           ? singular_cylinder_radius(m, set, standard_phi(Q))
                           : kInf;
  const bool march = any_on(marched_part(set));
  const Eigen::Vector3d c = w.centre;

  // Bisects [t_in, t_out] (inside, outside) to the tolerance; returns (t, kind outside).
  auto bisect = [&](double t_in, double t_out, const Eigen::Vector3d& d, const ConstraintChecker& s,
                    bool in_to_out, ConstraintKind k_out) {
    ConstraintKind kind = k_out;
    while (std::abs(t_out - t_in) > o.tolerance) {
      const double t = 0.5 * (t_in + t_out);
      ConstraintKind k;
      if (member(c + t * d, s, &k) == in_to_out) {
        t_in = t;
      } else {
        t_out = t;
        kind = in_to_out ? k : kind;
      }
    }
    return std::pair<double, ConstraintKind>(0.5 * (t_in + t_out), kind);
  };

  auto trace = [&](const Eigen::Vector3d& d, double& r_first, ConstraintKind& label, int& count,
                   double& r3) {
    Limit convex, first;
    for (const LegShell& s : shells) {
      if (set.enabled(ConstraintKind::leg_length)) {
        convex.take(ball_exit(c, d, s.centre, s.r_out), ConstraintKind::leg_length);
        first.take(ball_entry(c, d, s.centre, s.r_in), ConstraintKind::leg_length);
      }
    }
    if (set.enabled(ConstraintKind::z_floor) && d.z() < 0.0) {
      convex.take(-c.z() / d.z(), ConstraintKind::z_floor);
    }
    if (set.enabled(ConstraintKind::singular_cylinder)) {
      convex.take(cylinder_exit(c, d, R_cyl), ConstraintKind::singular_cylinder);
    }
    first.take(convex.t, convex.kind);
    if (!std::isfinite(convex.t)) {
      // Only marched constraints: bound the ray by the outer spheres anyway (no leg reaches beyond).
      for (const LegShell& s : shells) convex.take(ball_exit(c, d, s.centre, s.r_out), ConstraintKind::leg_length);
      first.take(convex.t, convex.kind);
    }
    if (o.mode == RayMode::first_exit) {
      r_first = first.t;
      label = first.kind;
      count = 1;
      if (march) {
        // Samples: k * march_step below the closed-form bound; when the bound is a leg-length
        // sphere, also bound - {27, 9, 3, 1} * tolerance: near a stretched or folded leg the
        // link directions turn like the square root of the distance to the limit, so a cone
        // violation can hide in the last millimetres; then the bound itself.
        const bool refine = first.kind == ConstraintKind::leg_length;
        constexpr double kNearLimit[] = {27.0, 9.0, 3.0, 1.0};
        double t_prev = 0.0;
        int k = 1, near = 0;
        for (;;) {
          double t = k * o.march_step;
          if (refine) {
            while (near < 4 && first.t - kNearLimit[near] * o.tolerance <= t_prev) ++near;
            if (near < 4 && first.t - kNearLimit[near] * o.tolerance < t) {
              t = first.t - kNearLimit[near++] * o.tolerance;
            } else if (t >= first.t) {
              t = first.t;
            } else {
              ++k;
            }
          } else if (t >= first.t) {
            t = first.t;
          } else {
            ++k;
          }
          ConstraintKind kind;
          if (!member(c + t * d, marched, &kind)) {
            const auto hit = bisect(t_prev, t, d, marched, true, kind);
            r_first = hit.first;
            label = hit.second;
            break;
          }
          if (t >= first.t) break;
          t_prev = t;
        }
      }
      r3 = r_first * r_first * r_first;
      return;
    }
    // all_crossings: march the full membership up to the convex exit.
    const double end = convex.t;
    bool inside = true;
    double t_prev = 0.0, start = 0.0;
    count = 0;
    r3 = 0.0;
    r_first = -1.0;
    for (int k = 1;; ++k) {
      const double t = std::min(k * o.march_step, end);
      ConstraintKind kind = ConstraintKind::none;
      const bool in = t >= end ? false : member(c + t * d, full, &kind);
      if (t >= end && inside) {
        // The convex exit closes the last interval exactly; check the non-convex part just before.
        ConstraintKind k2;
        const double t_last = end * (1.0 - 1e-12);
        if (member(c + t_last * d, full, &k2)) {
          r3 += end * end * end - start * start * start;
          ++count;
          if (r_first < 0) {
            r_first = end;
            label = convex.kind;
          }
          break;
        }
        kind = k2;
      }
      if (inside && !in) {
        const auto hit = bisect(t_prev, std::min(t, end), d, full, true, kind);
        r3 += hit.first * hit.first * hit.first - start * start * start;
        ++count;
        if (r_first < 0) {
          r_first = hit.first;
          label = hit.second;
        }
        inside = false;
      } else if (!inside && in) {
        start = bisect(t, t_prev, d, full, true, kind).first;
        inside = true;
      }
      if (t >= end) break;
      t_prev = t;
    }
  };

  const int na = o.n_azimuth - 1;  // distinct azimuths
  const double dpolar = M_PI / (o.n_polar - 1), daz = 2 * M_PI / na;
  double volume = 0.0;
  for (int i = 0; i < o.n_polar; ++i) {
    const double p = w.polar[static_cast<std::size_t>(i)];
    const bool pole = i == 0 || i == o.n_polar - 1;
    const double weight = (pole ? 0.5 : 1.0) * dpolar * daz * std::sin(p) / 3.0;
    for (int j = 0; j < na; ++j) {
      const std::size_t at = static_cast<std::size_t>(i * o.n_azimuth + j);
      if (pole && j > 0) {
        const std::size_t first = static_cast<std::size_t>(i * o.n_azimuth);
        w.radius[at] = w.radius[first];
        w.active[at] = w.active[first];
        w.intervals[at] = w.intervals[first];
        continue;
      }
      const double a = w.azimuth[static_cast<std::size_t>(j)];
      const Eigen::Vector3d d(std::sin(p) * std::cos(a), std::sin(p) * std::sin(a), std::cos(p));
      double r = 0.0, r3 = 0.0;
      ConstraintKind label = ConstraintKind::none;
      int count = 0;
      trace(d, r, label, count, r3);
      w.radius[at] = r;
      w.active[at] = label;
      w.intervals[at] = count;
      volume += weight * r3;
    }
    const std::size_t last = static_cast<std::size_t>(i * o.n_azimuth + na);
    const std::size_t first = static_cast<std::size_t>(i * o.n_azimuth);
    w.radius[last] = w.radius[first];
    w.active[last] = w.active[first];
    w.intervals[last] = w.intervals[first];
  }
  w.volume = volume;
  for (int i = 0; i < o.n_polar; ++i) {
    const bool pole = i == 0 || i == o.n_polar - 1;
    for (int j = 0; j < (pole ? 1 : na); ++j) {
      const std::size_t at = static_cast<std::size_t>(i * o.n_azimuth + j);
      ++w.active_counts[static_cast<std::size_t>(w.active[at])];
      if (w.intervals[at] > 1) ++w.non_star_rays;
    }
  }
  return w;
}

MonteCarloVolume monte_carlo_volume(const geometry::Mechanism& m, const Eigen::Matrix3d& Q,
                                    const ConstraintSet& set, std::int64_t samples,
                                    std::uint64_t seed, const Eigen::Vector3d& centre,
                                    double visibility_step) {
  PMLOCI_CHECK_ARG(samples > 0, "samples must be > 0, got " << samples);
  PMLOCI_CHECK_ARG(visibility_step > 0.0, "visibility_step must be > 0 [m], got " << visibility_step);
  MonteCarloVolume mc;
  mc.samples = samples;
  const auto box = leg_length_bounding_box(m, Q, set);
  if ((box[0].array() >= box[1].array()).any()) return mc;
  const double box_volume = (box[1] - box[0]).prod();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::int64_t visible = 0;
  const ConstraintChecker inside(m, Q, set);
  for (std::int64_t k = 0; k < samples; ++k) {
    const Eigen::Vector3d f(u(rng), u(rng), u(rng));
    const Eigen::Vector3d p = box[0] + f.cwiseProduct(box[1] - box[0]);
    if (!inside(p)) continue;
    ++mc.inside;
    const double len = (p - centre).norm();
    const int steps = static_cast<int>(std::ceil(len / visibility_step));
    bool seen = true;
    for (int s = 1; s < steps && seen; ++s) {
      seen = inside(centre + (p - centre) * (double(s) / steps));
    }
    if (seen) ++visible;
  }
  const double frac = static_cast<double>(mc.inside) / static_cast<double>(samples);
  mc.volume = frac * box_volume;
  mc.standard_error = box_volume * std::sqrt(frac * (1 - frac) / static_cast<double>(samples));
  mc.visible_volume = box_volume * static_cast<double>(visible) / static_cast<double>(samples);
  return mc;
}

std::array<CoordinateRange, 6> coordinate_ranges(const geometry::Mechanism& m,
                                                 const std::array<double, 6>& q0,
                                                 const ConstraintSet& set, bool modified,
                                                 double length_step, double angle_step) {
  PMLOCI_CHECK_ARG(length_step > 0.0 && angle_step > 0.0,
                   "steps must be > 0, got " << length_step << " m and " << angle_step << " rad");
  auto pose_of = [&](const std::array<double, 6>& q) {
    const geometry::EulerAngles e{q[3], q[4], q[5]};
    return geometry::Pose{Eigen::Vector3d(q[0], q[1], q[2]),
                          modified ? geometry::rotation_from_modified_euler(e)
                                   : geometry::rotation_from_euler(e)};
  };
  std::array<CoordinateRange, 6> out;
  for (int c = 0; c < 6; ++c) out[static_cast<std::size_t>(c)] = {q0[static_cast<std::size_t>(c)], q0[static_cast<std::size_t>(c)]};
  if (!satisfies_constraints(m, pose_of(q0), set)) return out;
  for (int c = 0; c < 6; ++c) {
    const double step = c < 3 ? length_step : angle_step;
    const double reach = c < 3 ? 1.0 : M_PI;
    for (int sign = -1; sign <= 1; sign += 2) {
      auto at = [&](double t, ConstraintKind* k) {
        std::array<double, 6> q = q0;
        q[static_cast<std::size_t>(c)] += sign * t;
        return satisfies_constraints(m, pose_of(q), set, k);
      };
      double t_in = 0.0, t_out = -1.0;
      ConstraintKind kind = ConstraintKind::none;
      for (int k = 1; k * step <= reach + 1e-12; ++k) {
        if (!at(k * step, &kind)) {
          t_out = k * step;
          break;
        }
        t_in = k * step;
      }
      if (t_out > 0.0) {
        while (t_out - t_in > 1e-6 * step) {
          const double t = 0.5 * (t_in + t_out);
          ConstraintKind k;
          if (at(t, &k)) {
            t_in = t;
          } else {
            t_out = t;
            kind = k;
          }
        }
      }
      CoordinateRange& r = out[static_cast<std::size_t>(c)];
      const double edge = q0[static_cast<std::size_t>(c)] + sign * 0.5 * (t_in + std::max(t_in, t_out));
      if (sign < 0) {
        r.lower = edge;
        r.lower_active = kind;
      } else {
        r.upper = edge;
        r.upper_active = kind;
      }
    }
  }
  return out;
}

}  // namespace pmloci::loci
