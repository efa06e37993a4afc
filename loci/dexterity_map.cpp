#include "loci/dexterity_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/check.hpp"
#include "geometry/jacobians.hpp"
#include "loci/parallel.hpp"

namespace pmloci::loci {

DexterityMap dexterity_map(const geometry::Mechanism& m, const Eigen::Matrix3d& Q, double z,
                           const Eigen::Vector2d& centre, double half_width, int n,
                           unsigned threads) {
  PMLOCI_CHECK_ARG(n >= 2 && n <= 4096, "n must be in [2, 4096], got " << n);
  PMLOCI_CHECK_ARG(half_width > 0.0 && std::isfinite(half_width),
                   "half_width must be a finite number > 0 [m], got " << half_width);
  PMLOCI_CHECK_ARG(m.actuated_count() == 6,
                   "needs 6 actuated joints, the mechanism has " << m.actuated_count());
  DexterityMap map;
  for (int k = 0; k < n; ++k) {
    const double t = -half_width + 2 * half_width * k / (n - 1);
    map.x.push_back(centre.x() + t);
    map.y.push_back(centre.y() + t);
  }
  map.values.resize(n, n);
  const double L = m.characteristic_length;
  const auto row = [&](std::size_t i) {
    Eigen::Matrix<double, 6, 6> J;
    double det = 0.0;
    for (int j = 0; j < n; ++j) {
      const geometry::Pose pose{Eigen::Vector3d(map.x[i], map.y[static_cast<std::size_t>(j)], z),
                                Q};
      const bool ok = geometry::solve_ik(m, pose).reachable && geometry::jacobian6(m, pose, J, det);
      map.values(static_cast<Eigen::Index>(i), j) =
          ok ? geometry::dexterity(J, L) : std::numeric_limits<double>::quiet_NaN();
    }
  };
  // Each row writes only its own slots: the map does not depend on the threads that ran.
  ParallelOptions options;
  options.threads = threads;
  parallel_for(0, static_cast<std::size_t>(n), row, options);
  double sum = 0.0;
  map.min = std::numeric_limits<double>::infinity();
  map.max = -map.min;
  for (Eigen::Index i = 0; i < map.values.size(); ++i) {
    const double v = map.values.data()[i];
    if (std::isnan(v)) continue;
    ++map.reachable;
    sum += v;
    map.min = std::min(map.min, v);
    map.max = std::max(map.max, v);
  }
  if (map.reachable == 0) {
    map.min = map.max = 0.0;
  } else {
    map.mean = sum / map.reachable;
  }
  return map;
}

}  // namespace pmloci::loci
