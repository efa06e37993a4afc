#pragma once
/// \file type2_figures.hpp
/// The Type II loci of a mechanism file and the z-section scene (report/type2_loci.hpp) under the
/// names the subcommands use.

#include "report/type2_loci.hpp"

namespace pmloci::cli {

using report::default_phi_av;
using report::kCase1Colour;
using report::kCase1Label;
using report::kCase2Colour;
using report::kCase2Label;
using report::load_or_derive_loci;
using report::Type2Loci;
using report::type2_sections_scene;

}  // namespace pmloci::cli
