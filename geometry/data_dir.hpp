#pragma once
/// \file data_dir.hpp
/// Where the bundled data files (mechanisms/, stiffness/, generated/) are found at run time.
#include <filesystem>

namespace pmloci::geometry {

/// The data directory, the first of: (1) the environment variable PMLOCI_DATA_DIR; (2)
/// `<ancestor>/share/pmloci` for the nearest of the 5 ancestors of the directory of the shared
/// object holding this code (a Python extension module, say), then of the running executable:
/// an installed tree, wherever it was moved (`<prefix>/bin/pmloci` finds `<prefix>/share/pmloci`); (3) the source tree's `data/` when the running
/// executable lies inside the build tree it was built in. A candidate counts only when it holds
/// `mechanisms/`.
/// @throws std::runtime_error naming the places tried when none holds the data, or when
/// PMLOCI_DATA_DIR is set to a directory without `mechanisms/`.
std::filesystem::path data_dir();

/// Directory of the generated locus kernels and their LaTeX/CAS text: `data_dir()/generated`
/// when it exists (installed tree), else the source tree's `loci/generated` (build tree).
/// @throws std::runtime_error when neither exists.
std::filesystem::path generated_dir();

}  // namespace pmloci::geometry
