#pragma once
/// \file type2_loci.hpp
/// The Type II loci of a mechanism file and the z-section scene, shared by the report and the
/// figures of `pmloci plot`.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "geometry/mechanism.hpp"
#include "loci/shell_workspace.hpp"
#include "loci/type2_locus.hpp"
#include "plotting/locus_scene.hpp"

namespace pmloci::report {

/// The Type II loci of both actuation cases of a mechanism, as the figures of `pmloci analyze`
/// and `pmloci plot` draw them.
struct Type2Loci {
  std::optional<loci::Type2Locus> case1, case2;  ///< empty when not available (see note)
  std::string source;  ///< where the evaluators come from (family kernels or derived table)
  std::vector<std::pair<std::string, std::string>> files;  ///< equation files in DIR, descriptions
  std::string note;    ///< why the loci are missing, or a remark on the files
};

/// The loci for `m`: the checked-in generated kernels of the equilateral family
/// (loci/generated/type2_family.gen.hpp, symbolic b, r) when m.family is set, copied into DIR if
/// `copy_family_files`; otherwise derived exactly from the file's rationals as `pmloci derive`
/// does (report/derived_loci.hpp), the equation files written into DIR (which must exist) with
/// `command` recorded in them. A mechanism without 3 actuated legs has no loci (note set, no
/// throw). Source: thesis, eqs. (4.5) (case 1) and (4.30) (case 2).
/// @throws OutputError (report/file_output.hpp) if a file cannot be written or copied.
Type2Loci load_or_derive_loci(const geometry::Mechanism& m, const std::string& mechanism_path,
                              const std::string& dir, const std::string& command,
                              bool copy_family_files);

/// Legend labels and colours of the loci in the figures.
inline constexpr const char* kCase1Label = "Type II, case 1 (theta2, theta3 actuated): 5a conic";
inline constexpr const char* kCase2Label = "Type II, case 2 (theta1, dtheta3 actuated)";
inline constexpr const char* kCase1Colour = "#d62728";
inline constexpr const char* kCase2Colour = "#1f77b4";

/// The scene of the z-section figure of Figs. 4.6 and 4.9 (plotting/scene_sections_figure.hpp):
/// layer 0 the leg-length workspace boundary at `heights` [m] (exact arcs of (3.3)), then the
/// Type II curves at orientation Q of case 1 (red, solid) if `case1` and of case 2 (blue,
/// dashed, visible where it runs along the case-1 conic) if `case2`, each only if `type2` has it.
/// @throws std::invalid_argument for no heights.
plotting::LocusScene type2_sections_scene(const Type2Loci& type2,
                                          const std::vector<loci::LegShell>& shells,
                                          const Eigen::Matrix3d& Q,
                                          const std::vector<double>& heights, bool case1,
                                          bool case2);

/// phi_av of (3.14) for a mechanism of the equilateral family, 0 otherwise [rad]: the default
/// orientation (phi_av, 0, 0) of `pmloci workspace` and psi of the coupled workspace.
double default_phi_av(const geometry::Mechanism& m);

}  // namespace pmloci::report
