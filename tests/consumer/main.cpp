// IK, Jacobians, dexterity and the Type II locus of case 1 at one pose of the Fig. 4.3 mechanism,
// (b, r) = (207, 300) mm. Built against an installed pmloci (find_package(pmloci), target
// pmloci::loci); the mechanism file is argv[1] or the installed data/mechanisms file.
#include <cmath>
#include <cstdio>
#include <string>

#include "geometry/jacobians.hpp"
#include "geometry/mechanism_io.hpp"
#include "loci/type2_locus.hpp"

int main(int argc, char** argv) {
  using namespace pmloci;
  const std::string file =
      argc > 1 ? argv[1] : PMLOCI_EXAMPLE_DATA_DIR "/mechanisms/figure_b207_r300.json";
  const geometry::Mechanism m = geometry::load_mechanism(file);  // lengths in m, angles in rad
  const double deg = M_PI / 180;
  // x, y, z = 20, -10, 300 mm; (phi, theta, psi) = (10, 30, 30) deg, standard Euler angles (1.1)
  const auto pose = geometry::Pose::from_euler({0.02, -0.01, 0.30}, {10 * deg, 30 * deg, 30 * deg});
  const geometry::InverseKinematics ik = geometry::solve_ik(m, pose);  // eqs. (2.1)-(2.14)
  if (!ik.reachable) {
    std::printf("unreachable (leg %d)\n", ik.failed_leg + 1);
    return 1;
  }
  const geometry::Jacobians jac = geometry::jacobians(m, ik);  // eqs. (2.29), (4.5)-(4.7)
  const loci::Type2Locus locus = loci::type2_locus_case1(m);   // generated kernel (4.14)
  std::printf("actuated joints [deg]:");
  for (int i = 0; i < ik.actuated.size(); ++i) std::printf(" %.4f", ik.actuated[i] / deg);
  // SI units of the case-1 rows (theta_i2, theta_i3): A [m^3], B [m^6], J [(rad/m)^3]
  std::printf("\ndet A = %.6e m^3, det B = %.6e m^6, det J = %.6e (rad/m)^3\n", jac.det_A, jac.det_B,
              jac.det_J);
  std::printf("dexterity = %.6f (L = %.1f mm)\n", geometry::dexterity(jac.J, m.characteristic_length),
              m.characteristic_length * 1e3);
  std::printf("5a conic at this orientation: %s\n", loci::conic_5a(m, pose.Q).type.c_str());
  // det(A1) = det_basis * prod_i(-sin Dtheta_i3 / rho_i), eq. (4.14): det_basis in m^6
  std::printf("det of the actuated-line basis = %.6e m^6\n", locus.det_basis(pose));
  return 0;
}
