#pragma once
/// \file singularity_free_region.hpp
/// Regions of the constant-orientation workspace bounded by the Type II locus (thesis, section
/// 4.2.8, Figs. 4.3-4.5, eq. (4.25)): the side det > 0 of the locus and its volume, and the
/// largest singularity-free connected region around a pose by a voxel flood fill.
///
/// Sign convention: in both cases sign(det J) = sign(det_basis) inside the workspace, where the
/// leg factors are finite and non-zero (case 1: det A1 = det_basis prod_i(-sin Dth_i3 / rho_i)
/// and det(-B1) = prod_i(-l_i1 l_i5 sin^2 Dth_i3) < 0; case 2: det A2 = det_basis and
/// det(-B2) = prod_i |u_i|^2 l_i1 l_i5 sin Dth_i3 > 0, J = -B^{-1} A). So the thesis's region
/// det(J1) > 0 of (4.25) is {det_basis > 0}.
///
/// Flood fill: voxels of a regular grid over a box; a voxel belongs to the region iff its centre
/// is in the workspace (membership predicate) and the locus polynomial has the seed's sign there;
/// two face neighbours are connected iff the locus polynomial restricted to the grid line through
/// both centres has no real root between them. The roots are those of the section algorithm
/// (type2_sections.hpp, degree-4/4/3 univariate problems along x, y and z), so a thin sliver of
/// the other sign between two centres, where both centres have the seed's sign, blocks the edge.
/// Lengths in metres, volumes in m^3.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "geometry/pose.hpp"
#include "loci/type2_locus.hpp"
#include "loci/type2_sections.hpp"

namespace pmloci::loci {

/// Sign (-1, 0, +1) of the locus polynomial at p, i.e. of det J (file comment).
int locus_side(const DenseLocus& locus, const Eigen::Vector3d& p);

/// The points of the workspace on the side det J > 0 (eq. (4.25)) of the locus: a predicate.
Membership positive_side(const DenseLocus& locus, const Membership& inside);

/// Voxel grid: n[d] cells along axis d over `box`; centres lo + (i + 1/2) h.
struct VoxelGrid {
  Box3 box;
  std::array<int, 3> n{64, 64, 64};
  Eigen::Vector3d step() const;
  Eigen::Vector3d centre(int i, int j, int k) const;
  double voxel_volume() const { return step().prod(); }
};

/// Volumes of the two sides of the locus inside the workspace, midpoint rule on the voxels.
struct SideVolumes {
  double positive = 0.0;   ///< det J > 0 [m^3]
  double negative = 0.0;   ///< det J < 0 [m^3]
  double workspace = 0.0;  ///< all voxel centres in the workspace [m^3]
};
/// @throws std::invalid_argument on a bad grid.
SideVolumes side_volumes(const DenseLocus& locus, const VoxelGrid& grid, const Membership& inside);

/// The flood-filled region.
struct SingularityFreeRegion {
  bool seed_valid = false;
  std::string reason;             ///< why the seed gives no region (empty when valid)
  int sign = 0;                   ///< sign of det J in the region
  VoxelGrid grid;
  std::size_t voxels = 0;         ///< voxels in the region
  double volume = 0.0;            ///< voxels * voxel volume [m^3]
  std::size_t workspace_voxels = 0;  ///< voxels whose centre is in the workspace
  double workspace_volume = 0.0;  ///< [m^3]
  /// Edges between two region-sign, in-workspace centres blocked although both centres have the
  /// seed's sign (an even number of roots between them: a sliver).
  std::size_t sliver_edges = 0;
  std::vector<std::uint8_t> in_region;  ///< per voxel, index (i * n1 + j) * n2 + k
  bool contains(int i, int j, int k) const;
};

/// Largest singularity-free connected region around `seed` (its position; the orientation is
/// the one the locus was collapsed at). Source: the regions of Figs. 4.3-4.5 / (4.25), made
/// connected. @param grid n >= 2 along every axis, non-empty box containing the seed.
/// The fill starts from the voxel centre nearest to the seed among its voxel and the 26
/// neighbours that is in the workspace, of the seed's sign, and joined to the seed by three
/// axis-parallel segments free of the locus.
/// \note No region (seed_valid false, a reason) when the seed is outside the workspace, on the
/// locus, or no such voxel centre exists (the grid is too coarse there).
SingularityFreeRegion singularity_free_region(const DenseLocus& locus, const Eigen::Vector3d& seed,
                                              const VoxelGrid& grid, const Membership& inside);

/// The region at grid n and at 2 n, and the difference of the volumes (convergence).
struct RegionConvergence {
  SingularityFreeRegion coarse, fine;
  double difference = 0.0;  ///< fine.volume - coarse.volume [m^3]
};
RegionConvergence singularity_free_region_convergence(const DenseLocus& locus,
                                                      const Eigen::Vector3d& seed,
                                                      const VoxelGrid& coarse,
                                                      const Membership& inside);

}  // namespace pmloci::loci
