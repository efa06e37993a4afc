/// \file analyze_command.cpp
/// `pmloci analyze`: the main job of the library (report/analysis.hpp) on the command line:
/// parses the options, runs report::analyze() with the CAD mesher of `pmloci export`, shows its
/// progress on a terminal and prints the pose table and the summary. SIGINT and SIGTERM stop
/// the run between two steps; the staging directory is then removed and DIR keeps its previous
/// content.

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "mesh/cad_mesh.hpp"
#include "geometry/mechanism_io.hpp"
#include "report/analysis.hpp"
#include "report/file_output.hpp"
#include "report/staged_directory.hpp"

namespace pmloci::cli {

namespace fs = std::filesystem;

namespace {

struct AnalyzeOptions {
  std::string mechanism = default_data_file("mechanisms/prototype_table_3_1.json");
  std::string out = "pmloci-out";
  std::string orientation;
  std::string characteristic_length;
  bool no_figures = false;
  CommonOptions common;
};

/// Set by SIGINT/SIGTERM: report::analyze() stops at its next step.
std::atomic<bool> g_cancel{false};
volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_stop_signal(int signo) {
  g_signal = signo;
  g_cancel.store(true);
}

/// The CAD meshes of the report: `pmloci export`'s mesher (mesh/cad_mesh.hpp), its checks and
/// file comments. @throws std::exception when the mesh cannot be made or fails a check.
report::CadMesh report_mesh(const report::CadMeshJob& job) {
  mesh::CadMeshRequest request;
  request.what = job.what;
  request.Q = job.Q;
  request.options.tolerance = job.tolerance;
  request.options.max_triangles = mesh::kDefaultMaxTriangles;
  mesh::CadMesh made = mesh::mesh_for_cad(*job.mechanism, request);
  for (const mesh::MeshCheck& check : made.checks) {
    if (!check.passed) throw std::runtime_error("mesh check failed: " + check.name);
  }
  mesh::CadMeshInfo info;
  info.what = job.what;
  info.mechanism_name = job.mechanism->name;
  info.unit = job.unit;
  info.scale = 1.0 / geometry::metres_per(geometry::parse_length_unit(job.unit));
  info.clip_text = "the workspace solid (leg lengths (3.3)), z >= 0";
  info.tolerance = made.tolerance;
  report::CadMesh out;
  out.mesh = std::move(made.result);
  out.comments = mesh::cad_mesh_comments(info);
  return out;
}

/// Progress on a terminal (stderr), one line per step rewritten in place; nothing otherwise.
void show_progress(const report::ProgressEvent& e) {
  char line[256];
  if (!e.finished) {
    std::snprintf(line, sizeof line, "\r\033[Kpmloci analyze: [%d/%d] %s ...", e.index, e.count,
                  e.step.c_str());
  } else if (e.seconds >= 1.0) {
    std::snprintf(line, sizeof line, "\r\033[Kpmloci analyze: [%d/%d] %s: %.1f s\n", e.index,
                  e.count, e.step.c_str(), e.seconds);
  } else {
    std::snprintf(line, sizeof line, "\r\033[K");
  }
  std::cerr << line << std::flush;
}

void run_analyze(const AnalyzeOptions& options) {
  const Context context = make_context(options.mechanism, options.common);
  geometry::require_three_actuated_legs(context.mechanism, context.mechanism_path);
  report::AnalysisOptions in;
  in.mechanism_path = options.mechanism;
  in.mechanism = context.mechanism;
  in.units = context.units;
  in.euler = context.euler;
  in.characteristic_length = characteristic_length(options.characteristic_length, context);
  if (!options.orientation.empty()) {
    in.orientation = parse_orientation(options.orientation, "--orientation", context).given;
  }
  if (options.out.empty()) throw usage_error("--out: empty path; expected a directory");
  std::error_code ec;
  if (fs::exists(options.out, ec) && !fs::is_directory(options.out, ec)) {
    throw usage_error("--out: \"" + options.out +
                      "\" exists and is not a directory; expected a "
                      "directory (created if missing)");
  }
  if (!report::replaceable_output(options.out)) {
    throw usage_error("--out: \"" + options.out +
                      "\" holds files other than a previous pmloci analyze output; analyze "
                      "replaces DIR as a whole: expected a new, empty or previous analyze "
                      "directory");
  }
  in.out_dir = options.out;
  in.figures = !options.no_figures;
  in.mesher = report_mesh;
  if (::isatty(STDERR_FILENO)) in.progress = show_progress;
  in.cancel = &g_cancel;
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  struct sigaction old_int {}, old_term {};
  ::sigaction(SIGINT, &action, &old_int);
  ::sigaction(SIGTERM, &action, &old_term);
  report::AnalysisResult result;
  try {
    result = report::analyze(in);
  } catch (const report::Cancelled&) {
    // The staging directory is gone; end as the signal would have.
    if (in.progress) std::cerr << "\r\033[K" << std::flush;
    const int signo = g_signal != 0 ? static_cast<int>(g_signal) : SIGTERM;
    std::signal(signo, SIG_DFL);
    std::raise(signo);
    throw runtime_failure("cancelled");
  } catch (const report::OutputError& e) {
    throw runtime_failure(e.what());
  }
  ::sigaction(SIGINT, &old_int, nullptr);
  ::sigaction(SIGTERM, &old_term, nullptr);
  std::cout << "pmloci analyze: " << context.mechanism.name << " (" << context.mechanism_path
            << ")\n"
            << "units: " << length_name(context.units) << ", " << angle_name(context.units)
            << "; Euler angles: " << euler_description(context.euler) << "\n"
            << report::pose_table_text(in, result) << "written to "
            << (fs::path(options.out) / "analysis.json").string() << "\n"
            << report::workspace_text(in, result);
  for (const std::string& line : result.summary) std::cout << line << "\n";
  for (const std::string& note : result.notes) std::cout << "note: " << note << "\n";
  if (!result.report_path.empty()) {
    std::cout << "report: " << (fs::path(options.out) / "index.html").string() << "\n";
  }
  std::cout.flush();
  if (!std::cout) throw runtime_failure("stdout: write failed");
}

}  // namespace

void add_analyze_command(CLI::App& app) {
  auto options = std::make_shared<AnalyzeOptions>();
  CLI::App* sub = app.add_subcommand(
      "analyze", "IK, det A, det J and dexterity over a fixed list of workspace poses");
  sub->footer(
      "Analyses a fixed list of 24 poses of the workspace: z in {200, 300, 400} mm, (x, y) in "
      "{(0,0), (50,0), (0,50), (-50,-50)} mm, orientations (standard Euler angles (1.1)) "
      "(15,0,0) and (10,10,10) deg. For each pose: reachable or not (IK), det_A, det_J and the "
      "dexterity index. Writes DIR/analysis.json (inputs, units, per-pose results, the exact "
      "Grassmann classification of each reachable pose) and prints a table. Also writes the "
      "Type II locus equations of both actuation cases (LaTeX, C++, CAS text), the figures "
      "(workspace z-sections with both loci, 3-D view, top view at a pose of condition 5a, "
      "conic type map, dexterity map, workspace volume over (theta, psi), the workspace at "
      "constant (x, y, psi) = (0, 0, phi_av) of section 3.4 with V2 as Fig. 3.8) as SVG and PNG "
      "with their gnuplot scripts and data, and DIR/index.html linking everything; the figures use "
      "--orientation, else (10,10,10) deg. Without a mechanism file it uses the prototype of "
      "Table 3.1.");
  sub->add_option("MECH.json", options->mechanism,
                  "Mechanism description file (JSON, format in data/README.md; lengths and "
                  "angles in the units the file declares)")
      ->capture_default_str();
  sub->add_option("--out", options->out,
                  "Output directory (created if missing); receives analysis.json, numbers in the "
                  "--units units")
      ->capture_default_str();
  sub->add_option("--orientation", options->orientation,
                  "One orientation phi,theta,psi in the angle unit (--euler convention) that "
                  "replaces the two default orientations");
  add_characteristic_length_option(*sub, options->characteristic_length);
  sub->add_flag("--no-figures", options->no_figures,
                "Write analysis.json and the table only (no equations, figures or index.html)");
  add_model_options(*sub, options->common);
  sub->callback([options]() { run_analyze(*options); });
}

}  // namespace pmloci::cli
