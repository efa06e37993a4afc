// The C++ example of README.md, verbatim between the markers, run as a test.
#include <gtest/gtest.h>

#include <iostream>

// README-BEGIN
#include "geometry/jacobians.hpp"
#include "geometry/mechanism_io.hpp"
#include "loci/type2_locus.hpp"

int readme_example(const std::string& data_dir) {
  using namespace pmloci;
  const geometry::Mechanism m = geometry::load_mechanism(data_dir + "/mechanisms/figure_b207_r300.json");
  const double deg = M_PI / 180;  // internal units: m, rad
  const auto pose = geometry::Pose::from_euler({0.02, -0.01, 0.30}, {10 * deg, 30 * deg, 30 * deg});
  const geometry::InverseKinematics ik = geometry::solve_ik(m, pose);   // eqs. (2.1)-(2.14)
  if (!ik.reachable) return 1;
  const geometry::Jacobians jac = geometry::jacobians(m, ik);          // eq. (2.29), (4.5)-(4.7)
  const loci::Type2Locus locus = loci::type2_locus_case1(m);           // generated kernel
  std::cout << "det(A1) = " << jac.det_A << ", dexterity = "
            << geometry::dexterity(jac.J, m.characteristic_length)
            << ", 5a conic: " << loci::conic_5a(m, pose.Q).type
            << ", det of line basis = " << locus.det_basis(pose) << "\n";
  return 0;
}
// README-END

TEST(Readme, ExampleRuns) { EXPECT_EQ(readme_example(PMLOCI_DATA_DIR), 0); }
