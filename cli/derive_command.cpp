/// \file derive_command.cpp
/// `pmloci derive MECH.json --out DIR`: re-derives the Type II loci of both actuation cases for
/// the mechanism's own geometry (exact rationals from the file's decimals) and writes
///   DIR/<name>.loci.json   coefficient tables (exact rationals and doubles), the factorisation
///                          and the mechanism fingerprint (a second run with the same mechanism
///                          only reports that DIR is up to date);
///   DIR/<name>_type2.gen.hpp  C++ kernels template <class Scalar> (cos/sin of (1.1), x, y, z);
///   DIR/<name>_type2.tex   LaTeX; DIR/<name>_type2.txt Maple, <name>_type2.m Mathematica,
///   <name>_type2.py SymPy: each case as its content factors times the primitive part.
/// Lengths in metres (pmloci's internal unit), orientation by the standard Euler angles (1.1).

#include <filesystem>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/derive.hpp"
#include "cli/output_files.hpp"
#include "geometry/mechanism_io.hpp"
#include "loci/locus_table_file.hpp"

namespace pmloci::cli {

namespace {

std::string file_stem(const std::string& path) {
  return std::filesystem::path(path).stem().string();
}

struct Options {
  std::string mechanism;
  std::string out;
  bool force = false;
};

void run(const Options& o) {
  const geometry::Mechanism m = [&] {
    try {
      geometry::Mechanism loaded = geometry::load_mechanism(o.mechanism);
      geometry::require_three_actuated_legs(loaded, o.mechanism);
      return loaded;
    } catch (const geometry::MechanismFileError& e) {
      throw usage_error(e.what());
    }
  }();
  const std::string print = mechanism_fingerprint(m);
  const std::filesystem::path dir(o.out);
  const std::string stem = file_stem(o.mechanism);
  const std::filesystem::path json_path = dir / (stem + ".loci.json");
  if (!o.force && std::filesystem::exists(json_path)) {
    try {
      if (loci::read_locus_table_file(json_path.string(), loci::ActuationCase::case2)
              .mechanism_fingerprint == print) {
        std::cout << "pmloci derive: " << json_path.string() << " is up to date (fingerprint "
                  << print << ")\n";
        return;
      }
    } catch (const geometry::InputFileError&) {
      // Unreadable or damaged old output: derive again.
    }
  }
  OutputDirectory out_dir(o.out, "--out");
  const DerivedLoci d = derive_loci_files(m, o.mechanism, o.out, "derive");
  out_dir.commit();
  std::cout << "pmloci derive: " << m.name << ": both cases derived in " << d.seconds << " s\n";
  for (const std::string& line : d.summary) std::cout << "  " << line << "\n";
  std::cout << "  lengths in m, c*/s* = cos/sin of the Euler angles (1.1); wrote into " << o.out
            << ":";
  for (const auto& [name, what] : d.files) std::cout << " " << name;
  std::cout << "\n";
}

}  // namespace

DerivedLoci derive_loci_files(const geometry::Mechanism& m, const std::string& mechanism_path,
                              const std::string& dir, const std::string& command) {
  report::DerivedLoci d = report::derive_loci(m, mechanism_path, command);
  DerivedLoci out{std::move(d.case1), std::move(d.case2), {}, d.fingerprint, d.seconds,
                  std::move(d.summary)};
  for (const report::DerivedFile& f : d.files) {
    write_file_atomically((std::filesystem::path(dir) / f.name).string(), f.content);
    out.files.emplace_back(f.name, f.description);
  }
  return out;
}

void add_derive_command(CLI::App& app) {
  auto options = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "derive",
      "Derive the Type II loci of both actuation cases for this mechanism's geometry (exact "
      "rationals): coefficient tables (JSON), C++ kernels, LaTeX and CAS text in --out DIR. "
      "Lengths in m, orientation by the standard Euler angles (1.1).");
  sub->add_option("mechanism", options->mechanism, "Mechanism file (JSON)")->required();
  sub->add_option("--out", options->out, "Output directory (created if missing)")->required();
  sub->add_flag("--force", options->force, "Derive even if DIR holds up-to-date equations");
  sub->callback([options] { run(*options); });
}

}  // namespace pmloci::cli
