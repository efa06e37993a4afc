#pragma once
/// \file gnuplot.hpp
/// Runs gnuplot (Debian's gnuplot-nox) on a script written next to its data.

#include <string>

namespace pmloci::plotting {

/// Runs `gnuplot SCRIPT` in directory `dir`. @throws std::runtime_error with gnuplot's output if
/// it cannot be started or fails.
void run_gnuplot(const std::string& dir, const std::string& script);

/// A number for scripts and data files (%.6g).
std::string gnuplot_number(double v);

}  // namespace pmloci::plotting
