// Dexterity maps (thesis, section 3.5, Fig. 3.9).
#include "loci/dexterity_map.hpp"

#include <gtest/gtest.h>

#include "geometry/jacobians.hpp"
#include "geometry/orientation.hpp"
#include "tests/geometry/test_mechanisms.hpp"

namespace pmloci::loci {
namespace {

// Oracle: geometry::dexterity of jacobians() at each node; unreachable nodes are NaN exactly
// where the IK says so; any thread count gives the same bits.
TEST(DexterityMap, NodesEqualThePointwiseIndexForAnyThreadCount) {
  const geometry::Mechanism m =
      geometry::load_mechanism(test::mechanism_path("optimum_1_constant_orientation_table_3_2.json"));
  const Eigen::Matrix3d Q = geometry::rotation_from_euler({15 * M_PI / 180, 0, 0});
  const DexterityMap one = dexterity_map(m, Q, 0.2, {0, 0}, 0.3, 41, 1);
  const DexterityMap four = dexterity_map(m, Q, 0.2, {0, 0}, 0.3, 41, 4);
  ASSERT_EQ(one.values.rows(), 41);
  int reachable = 0;
  for (int i = 0; i < 41; ++i) {
    for (int j = 0; j < 41; ++j) {
      const geometry::Pose pose{Eigen::Vector3d(one.x[static_cast<std::size_t>(i)], one.y[static_cast<std::size_t>(j)], 0.2), Q};
      const geometry::InverseKinematics ik = geometry::solve_ik(m, pose);
      const double v = one.values(i, j);
      EXPECT_EQ(std::isnan(v), !ik.reachable);
      if (ik.reachable) {
        ++reachable;
        EXPECT_NEAR(v, geometry::dexterity(geometry::jacobians(m, ik).J, m.characteristic_length),
                    1e-12);
      }
      const double w = four.values(i, j);
      EXPECT_TRUE((std::isnan(v) && std::isnan(w)) || v == w);
    }
  }
  EXPECT_EQ(one.reachable, reachable);
  EXPECT_GT(reachable, 100);
  EXPECT_GE(one.min, 0.0);
  EXPECT_LE(one.max, 1.0);
  RecordProperty("mean_dexterity_optimum1_z200_phi15", std::to_string(one.mean));
  EXPECT_THROW(dexterity_map(m, Q, 0.2, {0, 0}, 0.3, 1), std::invalid_argument);
  EXPECT_THROW(dexterity_map(m, Q, 0.2, {0, 0}, -1.0, 11), std::invalid_argument);
}

}  // namespace
}  // namespace pmloci::loci
