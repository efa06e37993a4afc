#pragma once
// Mechanisms and seeded random poses shared by the geometry tests.

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "geometry/inverse_kinematics.hpp"
#include "geometry/mechanism.hpp"
#include "geometry/mechanism_io.hpp"
#include "geometry/orientation.hpp"
#include "geometry/pose.hpp"

namespace pmloci::test {

using geometry::Joint;

inline std::string mechanism_path(const std::string& file) {
  return std::string(PMLOCI_DATA_DIR) + "/mechanisms/" + file;
}

/// The bundled mechanism files (data/mechanisms/).
inline std::vector<std::string> bundled_mechanisms() {
  return {"prototype_table_3_1.json", "optimum_1_constant_orientation_table_3_2.json",
          "optimum_2_coupled_table_3_2.json", "figure_b207_r300.json", "figure_b207_r400.json"};
}

/// A deliberately non-symmetric 3-leg mechanism [m]: irregular base and platform triangles,
/// different link lengths per leg, platform points off the z_p = 0 plane.
inline geometry::Mechanism asymmetric_mechanism(std::vector<Joint> actuation = {Joint::theta2,
                                                                                Joint::theta3}) {
  geometry::Mechanism m;
  m.name = "asymmetric test mechanism";
  m.source = "tests/geometry/test_mechanisms.hpp";
  const double deg = M_PI / 180.0;
  struct Row {
    Eigen::Vector3d base, platform;
    double l1, l2, l5;
  };
  const Row rows[3] = {
      {{0.150, -0.230, 0.010}, {0.090, -0.170, 0.005}, 0.170, 0.160, 0.350},
      {{0.120, 0.260, -0.020}, {0.110, 0.190, -0.010}, 0.185, 0.175, 0.370},
      {{-0.300, 0.030, 0.000}, {-0.200, -0.020, 0.015}, 0.195, 0.180, 0.340},
  };
  for (const Row& r : rows) {
    geometry::Leg leg;
    leg.base = r.base;
    leg.platform = r.platform;
    leg.l1 = r.l1;
    leg.l2 = r.l2;
    leg.l5 = r.l5;
    leg.cone_axis = Eigen::Vector3d(0.3, -0.2, -0.93).normalized();
    leg.cone_half_angle = 35 * deg;
    leg.actuated = actuation;
    m.legs.push_back(leg);
  }
  m.link_diameter = 0.03;
  double mean_b = 0.0;
  for (const auto& leg : m.legs) mean_b += leg.platform.norm() / 3.0;
  m.characteristic_length = mean_b;
  return m;
}

struct PoseSamplerOptions {
  double max_tilt_deg = 30.0;  ///< |phi|, |theta|, |psi| bound [deg]
  double min_rho = 0.02;       ///< keep P_i5 this far [m] from the vertical through P_i0
  double min_sin_delta = 0.05; ///< keep away from Type I (stretched/folded legs)
};

/// Seeded random reachable poses: uniform in a box around the base centre, Euler angles uniform
/// in +-max_tilt, rejected unless every leg reaches with margins (rho, sin Delta theta_i3).
inline std::vector<geometry::Pose> random_reachable_poses(const geometry::Mechanism& m,
                                                          unsigned seed, int count,
                                                          const PoseSamplerOptions& o = {}) {
  std::mt19937 rng(seed);
  double reach = 0.0;
  for (const auto& leg : m.legs) reach = std::max(reach, leg.max_length());
  std::uniform_real_distribution<double> xy(-0.6 * reach, 0.6 * reach), z(0.0, reach);
  std::uniform_real_distribution<double> angle(-o.max_tilt_deg * M_PI / 180.0,
                                               o.max_tilt_deg * M_PI / 180.0);
  std::vector<geometry::Pose> poses;
  for (int attempt = 0; attempt < 10000 * count && static_cast<int>(poses.size()) < count;
       ++attempt) {
    const Eigen::Vector3d p(xy(rng), xy(rng), z(rng));
    const geometry::EulerAngles e{angle(rng), angle(rng), angle(rng)};
    const geometry::Pose pose = geometry::Pose::from_euler(p, e);
    const geometry::InverseKinematics ik = geometry::solve_ik(m, pose);
    if (!ik.reachable) continue;
    bool margins = true;
    for (const auto& k : ik.legs) margins = margins && k.rho > o.min_rho && k.sin_delta > o.min_sin_delta;
    if (margins) poses.push_back(pose);
  }
  return poses;
}

}  // namespace pmloci::test
