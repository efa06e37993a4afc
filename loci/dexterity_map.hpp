#pragma once
/// \file dexterity_map.hpp
/// Dexterity maps on (x, y) grids at a given z and orientation (thesis, section 3.5, Fig. 3.9):
/// the inverse condition number of the homogeneous Jacobian (geometry::dexterity) at every grid
/// node, NaN where the pose is unreachable. Rows are computed in parallel; every node is
/// independent, so the result is bit-identical for any number of threads.

#include <vector>

#include <Eigen/Core>

#include "geometry/mechanism.hpp"

namespace pmloci::loci {

struct DexterityMap {
  std::vector<double> x, y;  ///< node coordinates [m]
  Eigen::MatrixXd values;    ///< values(i, j) at (x[i], y[j]); NaN where unreachable
  int reachable = 0;
  double mean = 0.0, min = 0.0, max = 0.0;  ///< over the reachable nodes (0 if none)
};

/// @param Q orientation; @param z height [m]; @param centre, half_width the square grid
/// [centre +- half_width]^2 [m]; @param n nodes per side (>= 2); @param threads 0 = all cores.
/// The mechanism must have 6 actuated joints. @throws std::invalid_argument on bad arguments.
DexterityMap dexterity_map(const geometry::Mechanism& m, const Eigen::Matrix3d& Q, double z,
                           const Eigen::Vector2d& centre, double half_width, int n,
                           unsigned threads = 0);

}  // namespace pmloci::loci
