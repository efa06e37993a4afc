/// \file sweep_command.cpp
/// `pmloci sweep MECH.json --alpha1 a:b:n --r a:b:n [--alpha2 a:b:n] [--volume v1|v2]
/// --out FILE.csv|json`: V1 or V2 over a grid of the design parameters (alpha1, alpha2, r) of
/// the equilateral family (loci/design_sweep.hpp, thesis 3.3.3.2 and 3.4.3.2), on all cores,
/// bit-identical for any thread count. Progress on stderr when it is a terminal and the run
/// exceeds a second; SIGINT cancels (nothing is written); the output is written atomically.

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/certified_det_j.hpp"
#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "loci/design_sweep.hpp"
#include "plotting/surface_figure.hpp"

namespace pmloci::cli {

namespace {

std::atomic<bool> g_cancel{false};

/// The design axes (with more than one node) on whose first or last node the grid point `index`
/// lies, e.g. "alpha1 at its upper bound": an optimum there may lie outside the grid.
std::vector<std::string> grid_edges(const loci::SweepSpec& spec, std::size_t index) {
  const std::size_t nr = spec.r.size(), na1 = spec.alpha1.size();
  const std::size_t at[3] = {(index / nr) % na1, index / (nr * na1), index % nr};
  const std::size_t n[3] = {na1, spec.alpha2.size(), nr};
  const char* names[3] = {"alpha1", "alpha2", "r"};
  std::vector<std::string> out;
  for (int k = 0; k < 3; ++k) {
    if (n[k] < 2) continue;
    if (at[k] == 0) out.push_back(std::string(names[k]) + " at its lower bound");
    if (at[k] + 1 == n[k]) out.push_back(std::string(names[k]) + " at its upper bound");
  }
  return out;
}

extern "C" void on_sigint(int) { g_cancel.store(true); }

struct SweepOptions {
  std::string mechanism;
  std::string alpha1, alpha2 = "", r;
  std::string volume = "v1";
  std::string out;
  std::string resolution;
  std::string range;  ///< first:last of the flattened grid; empty = all
  std::string figure;  ///< directory of the V(alpha1, r) figure; empty = none
  unsigned threads = 0;
  CommonOptions common;
};

/// "a:b:n" (n >= 1 evenly spaced values from a to b) or a single value, in the unit of `unit`.
std::vector<double> parse_axis(const std::string& text, const std::string& option,
                               const std::string& unit) {
  const std::string expected = "a:b:n (n >= 1 values from a to b) or one value, in " + unit;
  const std::vector<std::string> f = split(text, ':');
  if (f.size() == 1) return {parse_number(f[0], option, expected)};
  if (f.size() != 3) throw usage_error(option + ": expected " + expected + ", got \"" + text + "\"");
  const double a = parse_number(f[0], option, expected), b = parse_number(f[1], option, expected);
  const double n = parse_number(f[2], option, expected);
  if (n < 1 || n > 100000 || n != std::floor(n)) {
    throw usage_error(option + ": the count n must be an integer in [1, 100000], got \"" + f[2] + "\"");
  }
  std::vector<double> v;
  const int count = static_cast<int>(n);
  for (int k = 0; k < count; ++k) v.push_back(count == 1 ? a : a + (b - a) * k / (count - 1));
  return v;
}

/// The certified decision of sign(det J) at the V2 reference ("" for V1).
std::string det_j_reference(const loci::SweepSpec& spec, const loci::SweepEntry& e) {
  return spec.volume == loci::SweepVolume::v2 ? loci::to_string(e.det_j_reference) : "";
}

/// "V = 0: n proven empty, m undecided" over the computed entries.
std::string status_summary(const loci::SweepResult& res) {
  int empty = 0, undecided = 0;
  for (const loci::SweepEntry& e : res.entries) {
    empty += e.emptiness == loci::EmptinessStatus::proven_empty;
    undecided += e.emptiness == loci::EmptinessStatus::undecided;
  }
  return "V = 0: " + std::to_string(empty) + " proven empty, " + std::to_string(undecided) + " undecided";
}

void run(const SweepOptions& o, const SweepBackend& backend) {
  const Context context = make_context(o.mechanism, o.common);
  const geometry::Units& u = context.units;
  const std::string len = length_name(u), ang = angle_name(u);
  loci::SweepSpec spec;
  spec.base = context.mechanism;
  if (!spec.base.family && spec.base.legs.size() != 3) {
    throw usage_error(context.mechanism_path + ": /legs: the sweep needs a mechanism of 3 legs "
                      "(the equilateral family is built from its first leg); got " +
                      std::to_string(spec.base.legs.size()) + " legs");
  }
  for (double a : parse_axis(o.alpha1, "--alpha1", ang)) spec.alpha1.push_back(in_angle(a, u));
  const std::string a2 = o.alpha2.empty() ? "" : o.alpha2;
  if (a2.empty()) {
    spec.alpha2 = {context.mechanism.family ? context.mechanism.family->alpha2 : 0.0};
  } else {
    for (double a : parse_axis(a2, "--alpha2", ang)) spec.alpha2.push_back(in_angle(a, u));
  }
  for (double r : parse_axis(o.r, "--r", len)) {
    if (!(r > 0.0)) throw usage_error("--r: expected lengths > 0 in " + len);
    spec.r.push_back(in_length(r, u));
  }
  if (o.volume == "v1") {
    spec.volume = loci::SweepVolume::v1;
  } else if (o.volume == "v2") {
    spec.volume = loci::SweepVolume::v2;
  } else {
    throw usage_error("--volume: expected v1 or v2, got \"" + o.volume + "\"");
  }
  if (spec.volume == loci::SweepVolume::v2 && context.mechanism.actuated_count() != 6) {
    throw usage_error("--volume v2 applies the det J condition and needs 6 actuated joints");
  }
  spec.constraints.det_j_decider = spec.coupled.constraints.det_j_decider = exact_det_j_factory();
  if (!o.resolution.empty()) {
    const std::vector<double> v = parse_number_list(o.resolution, 2, "--resolution",
                                                    spec.volume == loci::SweepVolume::v1 ? "n_polar,n_azimuth" : "n_phi,n_z");
    if (v[0] < 3 || v[1] < 4 || v[0] > 10000 || v[1] > 10000 || v[0] != std::floor(v[0]) || v[1] != std::floor(v[1])) {
      throw usage_error("--resolution: expected two integers, the first >= 3, the second >= 4, got \"" + o.resolution + "\"");
    }
    spec.ray.n_polar = spec.coupled.n_phi = static_cast<int>(v[0]);
    spec.ray.n_azimuth = spec.coupled.n_z = static_cast<int>(v[1]);
  }
  const bool csv = o.out.size() > 4 && o.out.substr(o.out.size() - 4) == ".csv";
  const bool json = o.out.size() > 5 && o.out.substr(o.out.size() - 5) == ".json";
  if (!csv && !json) throw usage_error("--out: expected a file name ending in .csv or .json, got \"" + o.out + "\"");
  check_output_path(o.out, "--out");
  const std::size_t total = loci::sweep_size(spec);
  std::size_t first = 0, last = total;
  if (!o.range.empty()) {
    const std::vector<std::string> f = split(o.range, ':');
    const std::string expected = "first:last, integers with 0 <= first <= last <= " + std::to_string(total);
    if (f.size() != 2) throw usage_error("--range: expected " + expected);
    const double a = parse_number(f[0], "--range", expected), b = parse_number(f[1], "--range", expected);
    if (a < 0 || b < a || b > static_cast<double>(total) || a != std::floor(a) || b != std::floor(b)) {
      throw usage_error("--range: expected " + expected + ", got \"" + o.range + "\"");
    }
    first = static_cast<std::size_t>(a);
    last = static_cast<std::size_t>(b);
  }

  if (!o.figure.empty()) {
    if (spec.alpha2.size() != 1 || spec.alpha1.size() < 2 || spec.r.size() < 2 || first != 0 ||
        last != total) {
      throw usage_error("--figure: needs one alpha2, at least 2 values of --alpha1 and of --r, and "
                        "the whole grid (no --range)");
    }
    std::error_code ec;
    if (std::filesystem::exists(o.figure, ec) && !std::filesystem::is_directory(o.figure, ec)) {
      throw usage_error("--figure: \"" + o.figure + "\" exists and is not a directory; expected "
                        "a directory (created if missing)");
    }
  }
  g_cancel.store(false);
  auto* previous = std::signal(SIGINT, on_sigint);
  const bool tty = ::isatty(STDERR_FILENO) != 0;
  const auto start = std::chrono::steady_clock::now();
  bool shown = false;
  loci::ParallelOptions po;
  po.threads = o.threads;
  po.cancel = &g_cancel;
  po.progress = [&](std::size_t done, std::size_t n) {
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!tty || t < 1.0) return;
    shown = true;
    std::cerr << "\rpmloci sweep: " << done << "/" << n << " designs, " << static_cast<int>(t) << " s" << std::flush;
  };
  loci::SweepResult res;
  try {
    res = backend.evaluate(spec, first, last, po);
  } catch (...) {
    std::signal(SIGINT, previous);
    throw;
  }
  std::signal(SIGINT, previous);
  if (shown) std::cerr << "\n";
  if (res.cancelled) {
    throw runtime_failure("sweep cancelled after " + std::to_string(res.completed) + " of " +
                          std::to_string(last - first) + " designs; nothing was written to \"" + o.out + "\"");
  }
  if (!backend.writes_output) return;
  const double fl = out_length(1.0, u), fa = out_angle(1.0, u);
  const double vf = spec.volume == loci::SweepVolume::v1 ? fl * fl * fl : fl * fa * fa;
  const std::string vunit = spec.volume == loci::SweepVolume::v1 ? unit_power(len, 3) : len + "*" + ang + "^2";
  const long best = loci::best_entry(res);
  std::string text;
  if (csv) {
    std::vector<std::string> head = {"index", "alpha1[" + ang + "]", "alpha2[" + ang + "]", "r[" + len + "]",
                                     "phi_av[" + ang + "]", std::string(loci::to_string(spec.volume)) + "[" + vunit + "]"};
    for (int k = 0; k <= loci::kConstraintKinds; ++k) head.push_back(std::string("active_") + loci::to_string(static_cast<loci::ConstraintKind>(k)));
    head.insert(head.end(), {"emptiness", "search_boxes", "det_j_reference"});
    text = csv_line(head);
    for (const loci::SweepEntry& e : res.entries) {
      std::vector<std::string> row = {std::to_string(e.index), csv_number(out_angle(e.alpha1, u)),
                                      csv_number(out_angle(e.alpha2, u)), csv_number(out_length(e.r, u)),
                                      csv_number(out_angle(e.phi_av, u)), csv_number(e.volume * vf)};
      for (int k = 0; k <= loci::kConstraintKinds; ++k) row.push_back(std::to_string(e.active_counts[static_cast<std::size_t>(k)]));
      row.insert(row.end(), {loci::to_string(e.emptiness), std::to_string(e.search_boxes), det_j_reference(spec, e)});
      text += csv_line(row);
    }
  } else {
    Json j = json_header("sweep", context);
    j["volume_kind"] = loci::to_string(spec.volume);
    j["volume_unit"] = vunit;
    j["grid"] = {{"n_alpha1", spec.alpha1.size()}, {"n_alpha2", spec.alpha2.size()}, {"n_r", spec.r.size()},
                 {"index", "(i_alpha2 * n_alpha1 + i_alpha1) * n_r + i_r"}, {"first", first}, {"last", last}};
    Json entries = Json::array();
    for (const loci::SweepEntry& e : res.entries) {
      Json c = Json::object();
      for (int k = 0; k <= loci::kConstraintKinds; ++k) c[loci::to_string(static_cast<loci::ConstraintKind>(k))] = e.active_counts[static_cast<std::size_t>(k)];
      entries.push_back({{"index", e.index}, {"alpha1", out_angle(e.alpha1, u)}, {"alpha2", out_angle(e.alpha2, u)},
                         {"r", out_length(e.r, u)}, {"phi_av", std::isnan(e.phi_av) ? Json(nullptr) : Json(out_angle(e.phi_av, u))},
                         {"volume", e.volume * vf}, {"active_constraints", c},
                         {"emptiness", loci::to_string(e.emptiness)}, {"search_boxes", e.search_boxes},
                         {"det_j_reference", det_j_reference(spec, e)}});
    }
    j["entries"] = entries;
    if (best >= 0) {
      j["best_index"] = res.entries[static_cast<std::size_t>(best)].index;
      j["best_on_grid_edge"] = grid_edges(spec, res.entries[static_cast<std::size_t>(best)].index);
    }
    text = j.dump(2) + "\n";
  }
  write_file_atomically(o.out, text);
  if (!o.figure.empty() && backend.writes_output) {
    // V(alpha1, r) as Figs. 3.3 (V1) and 3.7 (V2): surface and heat map, maximum marked.
    plotting::SurfaceGrid grid;
    for (double a : spec.alpha1) grid.u.push_back(out_angle(a, u));
    for (double r : spec.r) grid.v.push_back(out_length(r, u));
    grid.values.resize(static_cast<Eigen::Index>(spec.alpha1.size()),
                       static_cast<Eigen::Index>(spec.r.size()));
    for (const loci::SweepEntry& e : res.entries) {
      const std::size_t i = (e.index / spec.r.size()) % spec.alpha1.size(), j = e.index % spec.r.size();
      grid.values(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = e.volume * vf;
    }
    grid.u_label = "alpha_1";
    grid.u_unit = ang;
    grid.v_label = "r";
    grid.v_unit = len;
    grid.value_label = loci::to_string(spec.volume);
    grid.value_unit = vunit;
    std::error_code ec;
    std::filesystem::create_directories(o.figure, ec);
    if (ec) throw runtime_failure("--figure: cannot create directory \"" + o.figure + "\": " + ec.message());
    const std::string stem = std::string("sweep_") + loci::to_string(spec.volume);
    const plotting::SurfaceFigure f = plotting::plot_surface(
        grid, o.figure, stem,
        context.mechanism.name + ": " + loci::to_string(spec.volume) + "(alpha_1, r), alpha_2 = " +
            csv_number(out_angle(spec.alpha2[0], u)) + " " + ang + "; " + status_summary(res));
    std::cout << "pmloci sweep: figure " << f.svg << ", " << f.png << "\n";
  }
  std::cout << "pmloci sweep: " << res.entries.size() << " designs";
  if (best >= 0) {
    const loci::SweepEntry& e = res.entries[static_cast<std::size_t>(best)];
    std::cout << "; largest " << loci::to_string(spec.volume) << " = " << e.volume * vf << " " << vunit
              << " at alpha1 = " << out_angle(e.alpha1, u) << ", alpha2 = " << out_angle(e.alpha2, u)
              << " " << ang << ", r = " << out_length(e.r, u) << " " << len;
    const std::vector<std::string> edges = grid_edges(spec, e.index);
    for (std::size_t k = 0; k < edges.size(); ++k) std::cout << (k ? ", " : " (on the edge of the grid: ") << edges[k];
    if (!edges.empty()) std::cout << "; the optimum may lie outside the grid: extend that range)";
  }
  std::cout << "; " << status_summary(res) << "; wrote " << o.out << "\n";
}

}  // namespace

void add_sweep_command(CLI::App& app) { add_sweep_command(app, SweepBackend{}); }

void add_sweep_command(CLI::App& app, const SweepBackend& backend) {
  auto o = std::make_shared<SweepOptions>();
  CLI::App* sub = app.add_subcommand(
      "sweep",
      "V1 (constant orientation, 3.3.3.2) or V2 (constant x, y, psi, 3.4.3.2) over a grid of the "
      "design parameters (alpha1, alpha2, r) of the equilateral family, on all cores");
  sub->add_option("mechanism", o->mechanism, "Template mechanism file (JSON): legs, beta, D")->required();
  sub->add_option("--alpha1", o->alpha1, "a:b:n or one value, angle unit")->required();
  sub->add_option("--alpha2", o->alpha2, "a:b:n or one value, angle unit (default: the file's)");
  sub->add_option("--r", o->r, "a:b:n or one value, length unit")->required();
  sub->add_option("--volume", o->volume, "v1 (default) or v2");
  sub->add_option("--out", o->out, "Output file, .csv or .json (written on completion)")->required();
  sub->add_option("--resolution", o->resolution, "n_polar,n_azimuth for v1 (91,61), n_phi,n_z for v2 (61,150)");
  sub->add_option("--range", o->range, "first:last: compute only this index range of the flattened grid");
  sub->add_option("--threads", o->threads, "Worker threads (default 0 = all cores)");
  sub->add_option("--figure", o->figure,
                  "Directory for the figure V(alpha1, r) (Figs. 3.3, 3.7): one alpha2, whole grid");
  add_model_options(*sub, o->common);
  sub->callback([o, backend] { run(*o, backend); });
}

}  // namespace pmloci::cli
