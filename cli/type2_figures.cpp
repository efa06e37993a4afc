#include "cli/type2_figures.hpp"

#include <cmath>
#include <filesystem>
#include <system_error>

#include "cli/common.hpp"
#include "cli/derive.hpp"
#include "geometry/data_dir.hpp"
#include "loci/design_sweep.hpp"

namespace pmloci::cli {

namespace g = pmloci::geometry;
namespace fs = std::filesystem;

Type2Loci load_or_derive_loci(const g::Mechanism& m, const std::string& mechanism_path,
                              const std::string& dir, const std::string& command,
                              bool copy_family_files) {
  Type2Loci out;
  if (m.family) {
    out.case1 = pmloci::loci::Type2Locus::family(m, pmloci::loci::ActuationCase::case1);
    out.case2 = pmloci::loci::Type2Locus::family(m, pmloci::loci::ActuationCase::case2);
    out.source = "the checked-in generated kernels of the equilateral family "
                 "(loci/generated/type2_family.gen.hpp, symbolic b, r)";
    if (!copy_family_files) return out;
    for (const auto& [ext, what] :
         {std::pair<std::string, std::string>{"gen.hpp", "C++ kernels (symbolic b, r)"},
          {"gen.tex", "LaTeX of the loci"},
          {"gen.txt", "text for Maple, Mathematica, SymPy"}}) {
      const fs::path source = pmloci::geometry::generated_dir() / ("type2_family." + ext);
      std::error_code ec;
      if (!fs::is_regular_file(source, ec)) continue;
      const std::string name = "type2_family." + ext;
      fs::copy_file(source, fs::path(dir) / name, fs::copy_options::overwrite_existing, ec);
      if (ec) throw runtime_failure("cannot copy " + source.string() + ": " + ec.message());
      out.files.emplace_back(name, what + std::string(" (copy of loci/generated/") + name + ")");
    }
    if (out.files.empty()) out.note = "the generated family files were not found";
    return out;
  }
  DerivedLoci derived;
  try {
    derived = derive_loci_files(m, mechanism_path, dir, command);
  } catch (const std::invalid_argument& e) {
    out.note = std::string("no Type II loci: ") + e.what();
    return out;
  }
  out.case1 = pmloci::loci::Type2Locus::from_table(derived.case1);
  out.case2 = pmloci::loci::Type2Locus::from_table(derived.case2);
  out.files = derived.files;
  out.source = "derived exactly from the mechanism file's rationals (as pmloci derive)";
  return out;
}

plotting::LocusScene type2_sections_scene(const Type2Loci& type2,
                                          const std::vector<pmloci::loci::LegShell>& shells,
                                          const Eigen::Matrix3d& Q,
                                          const std::vector<double>& heights, bool case1,
                                          bool case2) {
  plotting::LocusScene sections;
  sections.layers.push_back(plotting::workspace_section_layer(shells, heights));
  if (case1 && type2.case1) {
    sections.layers.push_back(plotting::locus_section_layer(
        type2.case1->at_orientation(Q), shells, heights, kCase1Label, kCase1Colour));
  }
  if (case2 && type2.case2) {
    sections.layers.push_back(plotting::locus_section_layer(
        type2.case2->at_orientation(Q), shells, heights, kCase2Label, kCase2Colour));
    sections.layers.back().dash_type = 2;  // visible where it runs along the case-1 conic
  }
  return sections;
}

double default_phi_av(const geometry::Mechanism& m) {
  if (!m.family) return 0.0;
  const double phi = loci::phi_average(m.family->b, m.family->r, m.family->alpha1);
  return std::isnan(phi) ? 0.0 : phi;
}

}  // namespace pmloci::cli
