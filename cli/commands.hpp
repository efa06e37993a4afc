#pragma once
/// \file commands.hpp
/// The subcommands of the `pmloci` tool. Each add_*_command() registers one subcommand with its
/// options and a callback that does the work; the callback throws CliError (common.hpp) for
/// bad input (exit 2) and runtime failures (exit 1).

#include <CLI/CLI.hpp>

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

}  // namespace pmloci::cli
