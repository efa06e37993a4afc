#include "loci/singularity_free_region.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

#include "geometry/check.hpp"
#include "geometry/polynomial_roots.hpp"

namespace pmloci::loci {

namespace {

/// Largest voxel count of one grid (memory: about 5 bytes per voxel).
constexpr long kMaxVoxels = 1L << 27;

/// Voxel state: the sign of the polynomial (-1, 0, 1) at an in-workspace centre, or outside.
constexpr std::int8_t kOutside = 2;

using geometry::horner;

inline int sign_of(double v) { return (v > 0.0) - (v < 0.0); }

/// Coefficients a[0..degree(axis)] of the polynomial on the line through q parallel to `axis`.
int line_coefficients(const DenseLocus& L, int axis, const Eigen::Vector3d& q, double* a) {
  const int d[3] = {L.dx, L.dy, L.dz};
  const int n = d[axis];
  for (int e = 0; e <= n; ++e) a[e] = 0.0;
  for (int i = 0; i <= L.dx; ++i) {
    for (int j = 0; j <= L.dy; ++j) {
      for (int k = 0; k <= L.dz; ++k) {
        const int ex[3] = {i, j, k};
        double v = L.coefficient(i, j, k);
        for (int t = 0; t < 3; ++t) {
          if (t != axis) v *= std::pow(q[t], ex[t]);
        }
        a[ex[axis]] += v;
      }
    }
  }
  return n;
}

/// True iff the polynomial has a root on the axis-parallel segment q -> q + (t1 - q[axis]) e_axis.
bool segment_crosses(const DenseLocus& L, int axis, const Eigen::Vector3d& q, double t1) {
  double a[kMaxRootDegree + 1], roots[kMaxRootDegree];
  const int n = line_coefficients(L, axis, q, a);
  const double lo = std::min(q[axis], t1), hi = std::max(q[axis], t1);
  if (!(lo < hi)) return false;
  if (is_zero_polynomial(a, n)) return true;
  return real_roots_in_interval(a, n, lo, hi, roots) > 0;
}

void check_grid(const VoxelGrid& g) {
  PMLOCI_CHECK_ARG(g.n[0] >= 2 && g.n[1] >= 2 && g.n[2] >= 2,
                   "voxel counts must be >= 2, got " << g.n[0] << ", " << g.n[1] << ", " << g.n[2]);
  PMLOCI_CHECK_ARG(static_cast<long>(g.n[0]) * g.n[1] * g.n[2] <= kMaxVoxels,
                   "at most " << kMaxVoxels << " voxels, got " << g.n[0] << " x " << g.n[1] << " x "
                              << g.n[2]);
  PMLOCI_CHECK_ARG((g.box.lo.array() < g.box.hi.array()).all() && g.box.lo.allFinite() &&
                       g.box.hi.allFinite(),
                   "the box must be finite with lo < hi in x, y and z");
}

}  // namespace

int locus_side(const DenseLocus& locus, const Eigen::Vector3d& p) { return sign_of(locus(p)); }

Membership positive_side(const DenseLocus& locus, const Membership& inside) {
  return [locus, inside](const Eigen::Vector3d& p) {
    return (!inside || inside(p)) && locus(p) > 0.0;
  };
}

Eigen::Vector3d VoxelGrid::step() const {
  return (box.hi - box.lo).cwiseQuotient(Eigen::Vector3d(n[0], n[1], n[2]));
}

Eigen::Vector3d VoxelGrid::centre(int i, int j, int k) const {
  return box.lo + (Eigen::Vector3d(i, j, k).array() + 0.5).matrix().cwiseProduct(step());
}

SideVolumes side_volumes(const DenseLocus& locus, const VoxelGrid& grid, const Membership& inside) {
  check_grid(grid);
  long pos = 0, neg = 0, all = 0;
  for (int i = 0; i < grid.n[0]; ++i) {
    for (int j = 0; j < grid.n[1]; ++j) {
      for (int k = 0; k < grid.n[2]; ++k) {
        const Eigen::Vector3d p = grid.centre(i, j, k);
        if (inside && !inside(p)) continue;
        ++all;
        const int s = locus_side(locus, p);
        pos += s > 0;
        neg += s < 0;
      }
    }
  }
  const double v = grid.voxel_volume();
  return {static_cast<double>(pos) * v, static_cast<double>(neg) * v, static_cast<double>(all) * v};
}

bool SingularityFreeRegion::contains(int i, int j, int k) const {
  if (i < 0 || j < 0 || k < 0 || i >= grid.n[0] || j >= grid.n[1] || k >= grid.n[2]) return false;
  return in_region[static_cast<std::size_t>((i * grid.n[1] + j) * grid.n[2] + k)] != 0;
}

SingularityFreeRegion singularity_free_region(const DenseLocus& L, const Eigen::Vector3d& seed,
                                              const VoxelGrid& grid, const Membership& inside) {
  check_grid(grid);
  PMLOCI_CHECK_ARG(seed.allFinite() && (seed.array() >= grid.box.lo.array()).all() &&
                       (seed.array() <= grid.box.hi.array()).all(),
                   "the seed (" << seed.transpose() << ") must lie in the box");
  const int n0 = grid.n[0], n1 = grid.n[1], n2 = grid.n[2];
  const std::size_t N = static_cast<std::size_t>(n0) * static_cast<std::size_t>(n1) *
                        static_cast<std::size_t>(n2);
  auto idx = [&](int i, int j, int k) {
    return static_cast<std::size_t>((i * n1 + j) * n2 + k);
  };
  SingularityFreeRegion R;
  R.grid = grid;
  R.in_region.assign(N, 0);
  const Eigen::Vector3d h = grid.step();
  std::vector<double> c[3];
  for (int d = 0; d < 3; ++d) {
    c[d].resize(static_cast<std::size_t>(grid.n[static_cast<std::size_t>(d)]));
    for (int i = 0; i < grid.n[static_cast<std::size_t>(d)]; ++i) {
      c[d][static_cast<std::size_t>(i)] = grid.box.lo[d] + (i + 0.5) * h[d];
    }
  }
  const int dx = L.dx, dy = L.dy, dz = L.dz;
  const double* coef = L.c.data();
  auto at = [&](int i, int j, int k) { return coef + (i * (dy + 1) + j) * (dz + 1) + k; };

  // Voxel states, the z-lines' roots (edges (i, j, k) - (i, j, k + 1)) on the way.
  std::vector<std::int8_t> state(N, kOutside);
  std::vector<std::uint8_t> blocked[3] = {std::vector<std::uint8_t>(N, 0),
                                          std::vector<std::uint8_t>(N, 0),
                                          std::vector<std::uint8_t>(N, 0)};
  double a[kMaxRootDegree + 1], roots[kMaxRootDegree];
  double D[kMaxRootDegree + 1][kMaxRootDegree + 1];  // D[j][k] = sum_i c_ijk x^i
  double B[kMaxRootDegree + 1][kMaxRootDegree + 1];  // B[i][j] = sum_k c_ijk z^k
  // Blocks the edges of the line along `axis` (edge e at index_of(e)) that contain a root of the
  // line polynomial a[0..degree], or every edge if the polynomial vanishes identically.
  auto block_roots = [&](int axis, int degree, auto&& index_of) {
    std::vector<std::uint8_t>& b = blocked[axis];
    const int edges = grid.n[static_cast<std::size_t>(axis)] - 1;
    const std::vector<double>& centres = c[axis];
    if (is_zero_polynomial(a, degree)) {
      for (int e = 0; e < edges; ++e) b[index_of(e)] = 1;
      return;
    }
    const int count = real_roots_in_interval(a, degree, centres.front(), centres.back(), roots);
    for (int t = 0; t < count; ++t) {
      const int e = static_cast<int>(std::floor((roots[t] - centres.front()) / h[axis]));
      b[index_of(std::clamp(e, 0, edges - 1))] = 1;
    }
  };
  for (int i = 0; i < n0; ++i) {
    const double x = c[0][static_cast<std::size_t>(i)];
    for (int j = 0; j <= dy; ++j) {
      for (int k = 0; k <= dz; ++k) {
        double v = *at(dx, j, k);
        for (int e = dx - 1; e >= 0; --e) v = v * x + *at(e, j, k);
        D[j][k] = v;
      }
    }
    for (int j = 0; j < n1; ++j) {
      const double y = c[1][static_cast<std::size_t>(j)];
      for (int k = 0; k <= dz; ++k) {
        double v = D[dy][k];
        for (int e = dy - 1; e >= 0; --e) v = v * y + D[e][k];
        a[k] = v;
      }
      for (int k = 0; k < n2; ++k) {
        const double z = c[2][static_cast<std::size_t>(k)];
        if (inside && !inside(Eigen::Vector3d(x, y, z))) continue;
        ++R.workspace_voxels;
        state[idx(i, j, k)] = static_cast<std::int8_t>(sign_of(horner(a, dz, z)));
      }
      block_roots(2, dz, [&](int e) { return idx(i, j, e); });
    }
  }
  // x- and y-lines, plane by plane.
  for (int k = 0; k < n2; ++k) {
    const double z = c[2][static_cast<std::size_t>(k)];
    for (int i = 0; i <= dx; ++i) {
      for (int j = 0; j <= dy; ++j) B[i][j] = horner(at(i, j, 0), dz, z);
    }
    for (int j = 0; j < n1; ++j) {
      const double y = c[1][static_cast<std::size_t>(j)];
      for (int i = 0; i <= dx; ++i) a[i] = horner(B[i], dy, y);
      block_roots(0, dx, [&](int e) { return idx(e, j, k); });
    }
    for (int i = 0; i < n0; ++i) {
      const double x = c[0][static_cast<std::size_t>(i)];
      for (int j = 0; j <= dy; ++j) {
        double v = B[dx][j];
        for (int e = dx - 1; e >= 0; --e) v = v * x + B[e][j];
        a[j] = v;
      }
      block_roots(1, dy, [&](int e) { return idx(i, e, k); });
    }
  }
  const double vv = grid.voxel_volume();
  R.workspace_volume = static_cast<double>(R.workspace_voxels) * vv;

  // The seed and its voxel.
  if (inside && !inside(seed)) {
    R.reason = "the seed is outside the workspace";
    return R;
  }
  R.sign = sign_of(L(seed));
  if (R.sign == 0) {
    R.reason = "the seed is on the Type II locus";
    return R;
  }
  // The seed's voxel, or the nearest of its 26 neighbours, whose centre is in the workspace, of
  // the seed's sign and joined to the seed by three axis-parallel segments free of the locus.
  int base[3];
  for (int d = 0; d < 3; ++d) {
    base[d] = std::clamp(static_cast<int>(std::floor((seed[d] - grid.box.lo[d]) / h[d])), 0,
                         grid.n[static_cast<std::size_t>(d)] - 1);
  }
  std::size_t s0 = N;
  double best = std::numeric_limits<double>::infinity();
  bool any_inside = false;
  for (int di = -1; di <= 1; ++di) {
    for (int dj = -1; dj <= 1; ++dj) {
      for (int dk = -1; dk <= 1; ++dk) {
        const int v[3] = {base[0] + di, base[1] + dj, base[2] + dk};
        bool ok = true;
        for (int d = 0; d < 3; ++d) ok = ok && v[d] >= 0 && v[d] < grid.n[static_cast<std::size_t>(d)];
        if (!ok) continue;
        const std::size_t w = idx(v[0], v[1], v[2]);
        any_inside = any_inside || state[w] != kOutside;
        if (state[w] != R.sign) continue;
        const Eigen::Vector3d sc = grid.centre(v[0], v[1], v[2]);
        const double dist = (sc - seed).norm();
        if (dist >= best) continue;
        Eigen::Vector3d q = seed;
        for (int d = 0; d < 3 && ok; ++d) {
          ok = !segment_crosses(L, d, q, sc[d]);
          q[d] = sc[d];
        }
        if (!ok) continue;
        best = dist;
        s0 = w;
      }
    }
  }
  if (s0 == N) {
    R.reason = any_inside ? "no voxel centre next to the seed is on its side of the Type II locus; "
                            "refine the grid"
                          : "no voxel centre next to the seed is in the workspace; refine the grid";
    return R;
  }
  R.seed_valid = true;

  // Breadth-first flood fill over unblocked face edges.
  std::deque<std::size_t> queue;
  R.in_region[s0] = 1;
  queue.push_back(s0);
  const int stride[3] = {n1 * n2, n2, 1};
  // Calls f(w, blocked edge?, dir) for the face neighbours w of voxel v that have the region's
  // sign (dir = +1 when w follows v along its axis).
  auto for_each_neighbour = [&](std::size_t v, auto&& f) {
    const int ijk[3] = {static_cast<int>(v) / stride[0], (static_cast<int>(v) / stride[1]) % n1,
                        static_cast<int>(v) % n2};
    for (int d = 0; d < 3; ++d) {
      for (int dir : {-1, 1}) {
        const int m = ijk[d] + dir;
        if (m < 0 || m >= grid.n[static_cast<std::size_t>(d)]) continue;
        const std::size_t w = static_cast<std::size_t>(static_cast<long>(v) + dir * stride[d]);
        if (state[w] != R.sign) continue;
        f(w, blocked[d][dir > 0 ? v : w] != 0, dir);
      }
    }
  };
  while (!queue.empty()) {
    const std::size_t v = queue.front();
    queue.pop_front();
    ++R.voxels;
    for_each_neighbour(v, [&](std::size_t w, bool edge_blocked, int) {
      if (edge_blocked || R.in_region[w]) return;
      R.in_region[w] = 1;
      queue.push_back(w);
    });
  }
  // Blocked edges between two centres of the region's sign, at least one in the region: each
  // counted once (from its lower end when both are in the region).
  for (std::size_t v = 0; v < N; ++v) {
    if (!R.in_region[v]) continue;
    for_each_neighbour(v, [&](std::size_t w, bool edge_blocked, int dir) {
      if (edge_blocked && (dir > 0 || !R.in_region[w])) ++R.sliver_edges;
    });
  }
  R.volume = static_cast<double>(R.voxels) * vv;
  return R;
}

RegionConvergence singularity_free_region_convergence(const DenseLocus& locus,
                                                      const Eigen::Vector3d& seed,
                                                      const VoxelGrid& coarse,
                                                      const Membership& inside) {
  RegionConvergence c;
  c.coarse = singularity_free_region(locus, seed, coarse, inside);
  VoxelGrid fine = coarse;
  for (int& n : fine.n) n *= 2;
  c.fine = singularity_free_region(locus, seed, fine, inside);
  c.difference = c.fine.volume - c.coarse.volume;
  return c;
}

}  // namespace pmloci::loci
