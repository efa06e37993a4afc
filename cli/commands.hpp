#pragma once
/// \file commands.hpp
/// The subcommands of the `pmloci` tool. Each add_*_command() registers one subcommand with its
/// options and a callback that does the work; the callback throws CliError (common.hpp) for
/// bad input (exit 2) and runtime failures (exit 1).

#include <CLI/CLI.hpp>
#include <cstddef>
#include <functional>

#include "loci/design_sweep.hpp"

namespace pmloci::cli {

/// `pmloci ik MECH.json (--pose ... | --poses FILE.csv)`: inverse kinematics (thesis, section 2.1).
void add_ik_command(CLI::App& app);

/// `pmloci jacobian MECH.json (--pose ... | --poses FILE.csv)`: Jacobians J, A, B, determinants,
/// dexterity, Plücker lines, passive Jacobians (thesis, section 2.2, chapter 4).
void add_jacobian_command(CLI::App& app);

/// `pmloci fk MECH.json --method newton|encoders ...`: forward kinematics (thesis, section 2.3).
void add_fk_command(CLI::App& app);

/// `pmloci analyze [MECH.json] [--out DIR]`: IK, det J and dexterity over a fixed list of poses of
/// the workspace, written to DIR/analysis.json with a table on stdout.
void add_analyze_command(CLI::App& app);

/// `pmloci derive MECH.json --out DIR`: re-derives the Type II loci of both actuation cases for
/// the mechanism's geometry (tables, C++ kernels, LaTeX, CAS text).
void add_derive_command(CLI::App& app);

/// `pmloci classify MECH.json --pose ... [--exact]`: rank, Grassmann variety, witnesses and the
/// thesis's sub-cases of the six actuated lines (section 4.2.4), and the certified Type II decision.
void add_classify_command(CLI::App& app);

/// `pmloci plot MECH.json ...`: workspace z-sections with the Type II conic (Fig. 4.6).
void add_plot_command(CLI::App& app);

/// `pmloci dexterity MECH.json ...`: dexterity map on an (x, y) grid (Fig. 3.9).
void add_dexterity_command(CLI::App& app);

/// `pmloci stiffness MECH.json (--pose ... | --grid ...) | --legs FILE.json`: VJM stiffness
/// (Pashkevich, Chablat, Wenger 2008), 6 x 6 matrix, eigenvalues, compliance, maps.
void add_stiffness_command(CLI::App& app);

/// `pmloci export MECH.json --what locus1|locus2|workspace ...`: CAD mesh of a Type II locus
/// surface or of the workspace boundary (sections 4.2.8, 4.3.5).
void add_export_command(CLI::App& app);

/// `pmloci workspace MECH.json ...`: V1 with the constraints of section 3.3, or V2 (section 3.4).
void add_workspace_command(CLI::App& app);

/// `pmloci sweep MECH.json --alpha1 a:b:n --r a:b:n ...`: V1 or V2 over a design grid.
void add_sweep_command(CLI::App& app);

/// How `sweep` evaluates its index range: the local parallel loop by default
/// (loci::evaluate_sweep), or a distributed one (the MPI driver). `writes_output` false: the
/// process computes but neither writes the output file nor prints the summary.
struct SweepBackend {
  std::function<loci::SweepResult(const loci::SweepSpec&, std::size_t, std::size_t,
                                  const loci::ParallelOptions&)>
      evaluate = loci::evaluate_sweep;
  bool writes_output = true;
};
/// `sweep` with the given backend (same options and output as add_sweep_command(app)).
void add_sweep_command(CLI::App& app, const SweepBackend& backend);

/// `pmloci dynamics`, `pmloci identify`, `pmloci simulate`: inverse dynamics, identification
/// and the DCCL closed loop (thesis, chapter 5; dynamics_command.cpp).
void add_dynamics_commands(CLI::App& app);

/// `pmloci sections MECH.json --case 1|2 --out FILE.csv|json ...`: z-sections of the Type II
/// locus (section 4.3.5), the conic type map, the singularity-free region around a position.
void add_sections_command(CLI::App& app);

/// Every subcommand above, in the order of `pmloci --help` (the tool and its argument fuzzer).
void add_all_commands(CLI::App& app);

}  // namespace pmloci::cli
