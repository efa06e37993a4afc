#include "report/analysis.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <optional>
#include <sstream>
#include <tuple>

#include "geometry/exact/exact_line.hpp"
#include "geometry/exact/line_variety.hpp"
#include "geometry/exact/mechanism_singularity.hpp"
#include "mesh/cad_mesh.hpp"
#include "mesh/mesh_io.hpp"
#include "geometry/jacobians.hpp"
#include "geometry/orientation.hpp"
#include "loci/coupled_workspace.hpp"
#include "loci/design_sweep.hpp"
#include "loci/dexterity_map.hpp"
#include "loci/locus_surfaces.hpp"
#include "loci/shell_workspace.hpp"
#include "loci/type2_locus.hpp"
#include "plotting/conic_map_figure.hpp"
#include "plotting/coupled_workspace_figure.hpp"
#include "plotting/dexterity_figure.hpp"
#include "plotting/locus_scene.hpp"
#include "plotting/scene_sections_figure.hpp"
#include "plotting/surface3d_figure.hpp"
#include "plotting/surface_figure.hpp"
#include "plotting/top_view_figure.hpp"
#include "report/file_output.hpp"
#include "report/html_report.hpp"
#include "report/staged_directory.hpp"
#include "report/type2_loci.hpp"
#include "report/view3d.hpp"

namespace pmloci::report {

namespace g = pmloci::geometry;
namespace ex = pmloci::geometry::exact;
namespace lc = pmloci::loci;
namespace pl = pmloci::plotting;
namespace fs = std::filesystem;

namespace {

/// Heights z [m] of the pose list.
constexpr double kHeights[3] = {0.200, 0.300, 0.400};
/// Horizontal positions (x, y) [m] of the pose list.
constexpr double kPlanar[4][2] = {{0.0, 0.0}, {0.050, 0.0}, {0.0, 0.050}, {-0.050, -0.050}};
/// Orientations of the pose list: standard Euler angles (1.1) [deg].
constexpr double kOrientationsDeg[2][3] = {{15.0, 0.0, 0.0}, {10.0, 10.0, 10.0}};

/// A pose of the list with its six numbers in the output units and convention.
struct ListedPose {
  g::Pose pose;
  std::array<double, 6> values{};
};

std::vector<ListedPose> pose_list(const AnalysisOptions& options) {
  // Each orientation as a rotation and, when the output convention is its own, its nominal angles
  // (so that 15 deg is printed as 15, not as the round trip through the rotation matrix).
  struct Orientation {
    Eigen::Matrix3d Q;
    bool nominal = false;
    std::array<double, 3> angles{};
  };
  std::vector<Orientation> orientations;
  if (options.orientation) {
    const std::array<double, 3>& o = *options.orientation;
    const g::EulerAngles e{in_angle(o[0], options.units), in_angle(o[1], options.units),
                           in_angle(o[2], options.units)};
    orientations.push_back({rotation_from_angles(e, options.euler), true, o});
  } else {
    const double deg = M_PI / 180.0;
    for (const auto& o : kOrientationsDeg) {
      const g::EulerAngles e{o[0] * deg, o[1] * deg, o[2] * deg};
      orientations.push_back({g::rotation_from_euler(e),
                              options.euler == EulerConvention::standard,
                              {out_angle(e.phi, options.units), out_angle(e.theta, options.units),
                               out_angle(e.psi, options.units)}});
    }
  }
  std::vector<ListedPose> poses;
  for (double z : kHeights) {
    for (const auto& xy : kPlanar) {
      for (const Orientation& o : orientations) {
        ListedPose p;
        p.pose = g::Pose{Eigen::Vector3d(xy[0], xy[1], z), o.Q};
        p.values = values_from_pose(p.pose, options.units, options.euler);
        if (o.nominal) std::copy(o.angles.begin(), o.angles.end(), p.values.begin() + 3);
        poses.push_back(p);
      }
    }
  }
  return poses;
}

std::size_t orientation_count(const AnalysisOptions& options) {
  return options.orientation ? 1 : std::size(kOrientationsDeg);
}

Json orientations_json(const std::vector<ListedPose>& poses, std::size_t count) {
  Json list = Json::array();
  for (std::size_t k = 0; k < count && k < poses.size(); ++k) {
    const std::array<double, 6>& v = poses[k].values;
    list.push_back({{"phi", v[3]}, {"theta", v[4]}, {"psi", v[5]}});
  }
  return list;
}

std::string format_number(double value, const char* format) {
  if (std::isnan(value)) return "-";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

/// A length in the output unit, as text.
std::string length_text(double metres, const g::Units& units) {
  return format_number(out_length(metres, units), "%.6g");
}

std::string number_text(double v) { return format_number(v, "%.6g"); }

/// Rounds a height [m] to the nearest millimetre (round panel titles).
double round_mm(double z) { return std::round(z * 1e3) / 1e3; }

/// A message on one line (gnuplot's errors run over many), at most 400 characters.
std::string short_message(const std::string& text) {
  std::string line;
  std::istringstream in(text);
  for (std::string part; std::getline(in, part);) {
    const std::size_t first = part.find_first_not_of(" \t^");
    if (first == std::string::npos) continue;
    line += (line.empty() ? "" : " ") + part.substr(first);
  }
  if (line.size() > 400) line = line.substr(0, 400) + " ...";
  return line;
}

/// The steps of a run: progress events, the cancellation check between steps.
class Steps {
 public:
  Steps(const AnalysisOptions& options, int count) : options_(options), count_(count) {}
  ~Steps() { end(); }
  /// Ends the current step and starts `name`. @throws Cancelled if the caller asked to stop.
  void next(const std::string& name) {
    end();
    if (options_.cancel != nullptr && options_.cancel->load()) throw Cancelled();
    name_ = name;
    ++index_;
    start_ = std::chrono::steady_clock::now();
    if (options_.progress) options_.progress({name_, index_, count_, false, 0.0});
  }
  /// next() for the last step, numbered `count` whatever was skipped before it.
  void last(const std::string& name) {
    end();
    index_ = count_ - 1;
    next(name);
  }
  /// Ends the current step (if any).
  void end() {
    if (name_.empty()) return;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (options_.progress) options_.progress({name_, index_, count_, true, s});
    name_.clear();
  }

 private:
  const AnalysisOptions& options_;
  int count_ = 0, index_ = 0;
  std::string name_;
  std::chrono::steady_clock::time_point start_;
};

// --- figures, equations, exact classification and the report ---------------------------------

/// A reachable pose of the list, classified exactly and offered to the figures.
struct SamplePose {
  g::Pose pose;
  std::array<double, 6> values{};
  std::size_t list_index = 0;
};

struct FigureInputs {
  const g::Mechanism& mechanism;
  const AnalysisOptions& options;
  g::Units units;
  EulerConvention euler = EulerConvention::standard;
  std::string mechanism_path;
  double characteristic_length = 0.0;
  Eigen::Matrix3d figure_orientation = Eigen::Matrix3d::Identity();
  std::array<double, 3> figure_angles{};  ///< as given, angle unit of the options
  bool default_orientation = true;
  std::vector<SamplePose> sample_poses;
  const AnalysisResult* poses = nullptr;  ///< the pose table of the report
};

struct PoseClassification {
  int list_index = -1;  ///< index in the pose list, -1 for the pose of the top view
  Json json;
};

struct FigureResults {
  std::vector<PoseClassification> classifications;
  Json loci_json;
  Json figures_json = Json::object();
  Json coupled_json;  ///< the workspace at constant (x, y, psi) of the report's figure
  std::vector<std::string> summary, notes;
};

Json figure_json(const std::string& svg, const std::string& png, const std::string& script,
                 const std::string& data) {
  const auto name = [](const std::string& p) { return fs::path(p).filename().string(); };
  return {{"svg", name(svg)}, {"png", name(png)}, {"script", name(script)}, {"data", name(data)}};
}

void add_figure(Report& report, FigureResults& results, const std::string& key,
                const std::string& caption, const std::string& svg, const std::string& png,
                const std::string& script, const std::string& data) {
  const auto name = [](const std::string& p) { return fs::path(p).filename().string(); };
  report.add_figure(caption, name(svg), name(png), name(script), name(data));
  results.figures_json[key] = figure_json(svg, png, script, data);
}

/// Runs `draw`; a failure other than an output error or a cancellation skips the figure: a note
/// in the report and the results, and the files of `stem` (stem.*) removed from `dir`.
template <class Draw>
void guarded(Report& report, FigureResults& results, const std::string& dir,
             const std::string& what, const std::string& stem, Draw&& draw) {
  try {
    draw();
  } catch (const Cancelled&) {
    throw;
  } catch (const OutputError&) {
    throw;
  } catch (const std::exception& e) {
    const std::string note = what + " skipped: " + short_message(e.what());
    report.add_text(note + ".");
    results.notes.push_back(note);
    if (stem.empty()) return;
    std::error_code ec;
    std::vector<fs::path> partial;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      if (it->path().filename().string().rfind(stem + ".", 0) == 0) partial.push_back(it->path());
    }
    for (const fs::path& p : partial) fs::remove(p, ec);
  }
}

/// Exact Grassmann classification of the actuated lines at exactly this double pose.
Json classify_exactly(const g::Mechanism& m, const g::Pose& pose) {
  const ex::ExactPoseAnalysis a = ex::analyze_exact_pose(m, ex::to_exact(pose.p), ex::to_exact(pose.Q));
  Json j;
  j["reachable"] = a.reachable;
  j["det_basis_sign"] = a.det_basis_sign;
  if (!a.reachable) return j;
  j["rank"] = a.rank;
  j["singular"] = a.is_singular;
  j["variety"] = ex::thesis_code(a.span.variety);
  j["det_A_sign"] = a.det_A_sign;
  Json labels = Json::array();
  for (const ex::LabelledLineSet& s : a.sub_cases) labels.push_back(s.label);
  j["sub_cases"] = labels;
  return j;
}

/// Polylines of a layer at height z.
std::vector<const pl::Polyline3*> at_height(const pl::SceneLayer& layer, double z) {
  std::vector<const pl::Polyline3*> out;
  for (const pl::Polyline3& p : layer.polylines) {
    if (!p.empty() && std::abs(p.front().z() - z) < 1e-9) out.push_back(&p);
  }
  return out;
}


/// Tolerance of the report's CAD meshes, relative to the workspace box diagonal.

/// The report's remark on delta of the captions of Figs. 4.3 and 4.4 (README, "δ of Figs.
/// 4.3-4.5").
constexpr const char* kDeltaCaptionNote =
    "The δ printed here is that of the conic normalised so that E1 = 1. It differs from the "
    "captions of Figs. 4.3 and 4.4 of the thesis: at their geometries and orientations this "
    "normalisation gives δ = 0.376 and -0.928 where the captions state 2.382 and -0.048 "
    "(Fig. 4.5: 1.000 both); no normalisation tried (E1 = 1, E2 = 1, E1 E2, the trace; angles "
    "permuted or negated; degrees or radians) reproduces the first two captions.";

/// The heights of the sections, e.g. "200, 300 and 400 mm".
std::string heights_text(const std::vector<double>& heights, const g::Units& units) {
  std::string text;
  for (std::size_t k = 0; k < heights.size(); ++k) {
    if (k > 0) text += k + 1 == heights.size() ? " and " : ", ";
    text += length_text(heights[k], units);
  }
  return text + " " + length_name(units);
}

/// The pose table as an HTML table, every column with its unit.
std::string pose_table_html(const AnalysisResult& result, const g::Units& units) {
  const std::string len = length_name(units), ang = angle_name(units);
  std::string h = "<table class=\"poses\">\n<tr>";
  for (const std::string& c :
       {"x [" + len + "]", "y [" + len + "]", "z [" + len + "]", "φ [" + ang + "]",
        "θ [" + ang + "]", "ψ [" + ang + "]", std::string("reachable"),
        "det A [" + result.det_A_unit + "]", "det J [" + result.det_J_unit + "]",
        std::string("dexterity [1]")}) {
    h += "<th>" + html_escape(c) + "</th>";
  }
  h += "</tr>\n";
  for (const PoseResult& r : result.poses) {
    h += "<tr>";
    for (std::size_t k = 0; k < 6; ++k) h += "<td>" + format_number(r.values[k], "%.4g") + "</td>";
    h += "<td>" + html_escape(r.ik.reachable ? std::string("yes")
                                             : "no: leg " + std::to_string(r.ik.failed_leg + 1) +
                                                   " " + ik_reason(r.ik)) +
         "</td>";
    h += "<td>" + format_number(r.det_A, "%.6g") + "</td><td>" +
         format_number(r.det_J, "%.6g") + "</td><td>" + format_number(r.dexterity, "%.4f") +
         "</td></tr>\n";
  }
  return h + "</table>\n";
}

FigureResults write_analysis_figures(const FigureInputs& in, const std::string& dir,
                                      Steps& steps) {
  const g::Mechanism& m = in.mechanism;
  const Eigen::Matrix3d& Q = in.figure_orientation;
  const std::string len = length_name(in.units), ang = angle_name(in.units);
  FigureResults results;
  Report report("pmloci analyze: " + m.name, PMLOCI_VERSION);
  report.add_input("mechanism file", in.mechanism_path);
  report.add_input("mechanism", m.name);
  report.add_input("source", m.source);
  report.add_input("units", len + ", " + ang);
  report.add_input("Euler angles", euler_description(in.euler));
  std::string actuated;
  for (const std::string& l : actuated_labels(m)) actuated += (actuated.empty() ? "" : ", ") + l;
  report.add_input("actuated joints", actuated);
  report.add_input("characteristic length",
                   length_text(in.characteristic_length, in.units) + " " + len);
  const std::string orientation_text = "(" + number_text(in.figure_angles[0]) + ", " +
                                       number_text(in.figure_angles[1]) + ", " +
                                       number_text(in.figure_angles[2]) + ") " + ang;
  report.add_input("orientation of the figures (φ, θ, ψ)",
                   orientation_text + (in.default_orientation
                                           ? " (default, standard Euler angles (1.1))"
                                           : " (--orientation, " + euler_name(in.euler) +
                                                 " Euler angles)"));
  const g::EulerAngles e = g::euler_from_rotation(Q).angles;
  const double deg = 180.0 / M_PI;
  const std::string title_orientation = "(φ, θ, ψ) = (" + number_text(e.phi * deg) + ", " +
                                        number_text(e.theta * deg) + ", " +
                                        number_text(e.psi * deg) + ") deg";

  report.add_section("Poses", "IK, det A, det J and dexterity at the listed poses (the table "
                              "printed by pmloci analyze); the exact Grassmann classification of "
                              "the actuated lines at every reachable pose is in analysis.json.");
  report.add_html(pose_table_html(*in.poses, in.units));
  report.add_file("analysis.json", "inputs, units and per-pose results");

  // Loci.
  steps.next("Type II loci of both actuation cases");
  const Type2Loci loci = load_or_derive_loci(m, in.mechanism_path, dir, "analyze", true);
  results.loci_json["source"] = loci.source;
  if (!loci.note.empty()) results.loci_json["note"] = loci.note;
  Json files = Json::array();
  for (const auto& f : loci.files) files.push_back(f.first);
  results.loci_json["files"] = files;

  // Workspace at the figures' orientation.
  const std::vector<lc::LegShell> shells = lc::leg_shells(m, Q);
  const lc::ShellVolume volume = lc::shell_volume(shells, 1e-9, 0.0);
  const double volume_unit = std::pow(out_length(1.0, in.units), 3);
  report.add_section("Leg-length workspace and Type II loci at " + orientation_text,
                     "Workspace: intersection of the leg shells of (3.3), z > 0 (3.8); volume " +
                         number_text(volume.volume * volume_unit) + " " + len + "^3, z from " +
                         length_text(volume.z_min, in.units) + " to " +
                         length_text(volume.z_max, in.units) + " " + len +
                         ". Type II loci: case 1 (theta_i2, theta_i3 actuated; the 5a conic, "
                         "a vertical cylinder (4.17)) and case 2 (theta_i1, Dtheta_i3 actuated; "
                         "S'_Q of (4.38)); equations: " +
                         (loci.source.empty() ? loci.note : loci.source) + ".");
  std::vector<double> heights;
  if (volume.volume > 0.0 && volume.z_max > volume.z_min) {
    for (double z : pl::spread_heights(volume.z_min, volume.z_max, 3)) heights.push_back(round_mm(z));
  }
  std::optional<g::Pose> pose_5a;
  pl::LocusScene section_scene;  // also drawn in the 3-D view
  steps.next("z-sections of the workspace and the loci");
  if (!heights.empty()) {
    const std::string label1 = kCase1Label, label2 = kCase2Label;
    guarded(report, results, dir, "The z-section figure", "sections", [&] {
      section_scene = type2_sections_scene(loci, shells, Q, heights, true, true);
      const pl::LocusScene& sections = section_scene;
      const pl::SceneSectionsFigure f = pl::plot_scene_sections(
          sections, heights, dir, "sections", m.name + "   " + title_orientation);
      add_figure(report, results, "sections",
                 "z-sections of the leg-length workspace (black, exact arcs) with the Type II "
                 "loci of case 1 (red) and case 2 (blue, dashed) at z = " +
                     heights_text(heights, in.units) +
                     ", as Figs. 4.6 and 4.9. Lengths in mm.",
                 f.svg, f.png, f.script, f.data);
      for (std::size_t k = 1; k < sections.layers.size(); ++k) {
        if (!sections.layers[k].note.empty()) report.add_text(sections.layers[k].label + ": " +
                                                              sections.layers[k].note + ".");
      }
      // A pose of the case-1 locus for the top view: the middle of the longest piece at the
      // middle height.
      if (loci.case1 && sections.layers.size() > 1) {
        const pl::Polyline3* best = nullptr;
        for (const pl::Polyline3* p : at_height(sections.layers[1], heights[1])) {
          if (best == nullptr || p->size() > best->size()) best = p;
        }
        if (best != nullptr) pose_5a = g::Pose{(*best)[best->size() / 2], Q};
      }
    });

    // 3-D views.
    const std::vector<double> stack = pl::spread_heights(volume.z_min, volume.z_max, 12);
    const pl::SceneLayer workspace3d = pl::workspace_section_layer(shells, stack, 120);
    int n3d = 0;
    for (const auto& [locus, label, colour, caption] :
         {std::tuple{&loci.case1, label1, std::string(kCase1Colour),
                     std::string("Type II locus of case 1 (the 5a cylinder (4.17)) inside the "
                                 "workspace, drawn by 12 z-sections, with the workspace "
                                 "boundary sections, as Figs. 4.3-4.5. Lengths in mm.")},
          std::tuple{&loci.case2, label2, std::string(kCase2Colour),
                     std::string("Type II locus of case 2 (S'_Q = 0) inside the workspace, drawn "
                                 "by 12 z-sections, with the workspace boundary sections, as "
                                 "Fig. 4.8. Lengths in mm.")}}) {
      ++n3d;
      steps.next("3-D view of the case-" + std::to_string(n3d) + " locus");
      if (!*locus) continue;
      const std::string stem = "surface3d_case" + std::to_string(n3d);
      guarded(report, results, dir, "The 3-D view of case " + std::to_string(n3d), stem, [&] {
        pl::LocusScene scene;
        scene.layers.push_back(workspace3d);
        pl::ZeroSetOptions options;
        options.grid = 161;
        scene.layers.push_back(pl::locus_section_layer((*locus)->at_orientation(Q), shells,
                                                       stack, label, colour, options));
        const pl::Surface3dFigure view =
            pl::plot_surface3d(scene, dir, stem, m.name + "   " + title_orientation);
        add_figure(report, results, stem, caption, view.svg, view.png, view.script, view.data);
      });
    }
  } else {
    report.add_text("The workspace is empty at this orientation: no section or 3-D figure.");
  }

  // Conic of condition 5a at the orientation, and the map of its type.
  steps.next("condition 5a: the conic and the map of its type");
  if (loci.case1) guarded(report, results, dir, "The conic type map", "conic_map", [&] {
    const std::array<double, 6> E = pl::conic_coefficients(loci.case1->at_orientation(Q));
    const pl::ConicKind kind = pl::conic_kind(E);
    const double delta = pl::conic_delta_normalised(E);
    Json conic = {{"kind", pl::to_string(kind)}, {"delta_normalised", delta},
                  {"coefficients_of_det_basis", {E[0], E[1], E[2], E[3], E[4], E[5]}},
                  {"coefficient_units", "SI (m), E1 x^2 + E2 y^2 + E3 xy + E4 x + E5 y + E6"}};
    std::string text = "Case-1 conic (4.16) at " + orientation_text + ": " + pl::to_string(kind) +
                       " cylinder, δ (4.18) with E1 = 1: " + number_text(delta) + " [1]";
    if (m.family) {
      const lc::Conic5a k = lc::conic_5a(m, Q);
      conic["type"] = k.type;
      conic["centre"] = {out_length(k.centre.x(), in.units),
                         out_length(k.centre.y(), in.units)};
      conic["semi_axes"] = {out_length(k.semi_axes.x(), in.units),
                            out_length(k.semi_axes.y(), in.units)};
      text += " (" + k.type + ", centre (" + length_text(k.centre.x(), in.units) + ", " +
              length_text(k.centre.y(), in.units) + ") " + len + ")";
    }
    results.loci_json["conic_5a"] = conic;
    report.add_section("Condition 5a", text + ".");
    report.add_text(kDeltaCaptionNote);
    results.summary.push_back(text);
    const double rad = M_PI / 180.0;
    const pl::ConicMap map = pl::conic_type_map(*loci.case1, pl::EulerAngle::theta, -60 * rad,
                                                60 * rad, 81, pl::EulerAngle::psi, -60 * rad,
                                                60 * rad, 81, e.phi);
    const pl::ConicMapFigure f = pl::plot_conic_map(map, dir, "conic_map", m.name);
    add_figure(report, results, "conic_map",
               "Type of the 5a conic and δ (4.18) over (θ, ψ) at the figures' φ: "
               "elliptic " + std::to_string(map.counts[0]) + ", parabolic " +
                   std::to_string(map.counts[1]) + ", hyperbolic " +
                   std::to_string(map.counts[2]) + ", vanishing " +
                   std::to_string(map.counts[3]) + " of " +
                   std::to_string(map.u.size() * map.v.size()) + " orientations.",
               f.svg, f.png, f.script, f.data);
  });
  // Top view at a pose of the case-1 locus (Fig. 4.2), else at the middle of the workspace.
  steps.next("top view at a pose of condition 5a");
  if (!pose_5a && !heights.empty()) pose_5a = g::Pose{Eigen::Vector3d(0, 0, heights[1]), Q};
  if (pose_5a && g::solve_ik(m, *pose_5a).reachable) {
    guarded(report, results, dir, "The top view", "top_view", [&] {
      const pl::TopViewFigure f = pl::plot_top_view(
          m, *pose_5a, dir, "top_view",
          m.name + ", p = (" + number_text(1e3 * pose_5a->p.x()) + ", " +
              number_text(1e3 * pose_5a->p.y()) + ", " + number_text(1e3 * pose_5a->p.z()) +
              ") mm, " + title_orientation);
      add_figure(report, results, "top_view",
                 "Top view at a pose of the case-1 locus (as Fig. 4.2): base, platform and legs "
                 "projected on the base plane, traces d_i of the leg planes; condition 5a holds "
                 "when they meet at P_Δ. Largest distance from P_Δ to a trace: " +
                     number_text(1e3 * f.max_trace_distance) + " mm; (A.16) = " +
                     number_text(f.condition_5a) + " m.",
                 f.svg, f.png, f.script, f.data);
      results.loci_json["top_view"] = {
          {"pose", {out_length(pose_5a->p.x(), in.units),
                    out_length(pose_5a->p.y(), in.units),
                    out_length(pose_5a->p.z(), in.units)}},
          {"p_delta", {out_length(f.p_delta.x(), in.units),
                       out_length(f.p_delta.y(), in.units)}},
          {"max_trace_distance", out_length(f.max_trace_distance, in.units)},
          {"concurrent", f.concurrent},
          {"condition_5a_joint_space_m", f.condition_5a}};
    });
  }

  // Exact classification of the sample poses and of the top view's pose.
  steps.next("exact classification of the poses");
  int singular = 0, classified = 0;
  try {
    for (const SamplePose& s : in.sample_poses) {
      results.classifications.push_back(
          {static_cast<int>(s.list_index), classify_exactly(m, s.pose)});
      ++classified;
      if (results.classifications.back().json.value("singular", false)) ++singular;
    }
    if (pose_5a) {
      Json j = classify_exactly(m, *pose_5a);
      results.loci_json["top_view_pose_classification"] = j;
    }
    report.add_section("Exact classification",
                       "Grassmann classification (geometry/exact, section 4.2.4) of the actuated "
                       "lines at exactly the double poses of the list: " +
                           std::to_string(classified) + " reachable poses classified, " +
                           std::to_string(singular) +
                           " singular (rank < 6). Per pose in analysis.json, key "
                           "exact_classification.");
  } catch (const std::invalid_argument& err) {
    report.add_section("Exact classification",
                       std::string("Not available for this actuation: ") + err.what());
    results.notes.push_back(std::string("exact classification not available: ") + err.what());
  }

  // Dexterity map at the middle height.
  steps.next("dexterity map");
  if (!heights.empty() && m.actuated_count() == 6) {
    report.add_section("Dexterity", "Inverse condition number of the homogeneous Jacobian "
                                    "(section 3.5, Fig. 3.9), L = " +
                                        length_text(in.characteristic_length, in.units) + " " +
                                        len + ".");
    guarded(report, results, dir, "The dexterity map", "dexterity", [&] {
    // The square around the section at that height, 4 % margin.
    double half_width = 1e-3;
    for (const pl::Polyline3& line :
         pl::workspace_section_layer(shells, {heights[1]}, 90).polylines) {
      for (const Eigen::Vector3d& p : line) {
        half_width = std::max({half_width, std::abs(p.x()), std::abs(p.y())});
      }
    }
    half_width *= 1.04;
    const lc::DexterityMap map = lc::dexterity_map(m, Q, heights[1], Eigen::Vector2d::Zero(),
                                                   half_width, 81);
    const pl::DexterityFigure f = pl::plot_dexterity_map(
        map, dir, "dexterity",
        m.name + " z = " + number_text(1e3 * heights[1]) + " mm, " + title_orientation);
    report.add_text("Mean dexterity " + number_text(map.mean) + " [1] over " +
                    std::to_string(map.reachable) + " reachable nodes.");
    add_figure(report, results, "dexterity",
               "Dexterity map at z = " + length_text(heights[1], in.units) + " " + len +
                   " (blank: unreachable). Lengths in mm.",
               f.svg, f.png, f.script, f.data);
    });
  }

  // Workspace volume over (theta, psi) at the figures' phi.
  steps.next("workspace volume over (theta, psi)");
  report.add_section("Workspace volume over orientation",
                     "Volume of the leg-length workspace (z > 0) over (theta, psi) in "
                     "[-36, 36] deg at the figures' phi (Gauss-Kronrod, tolerance 1e-8 m^3).");
  guarded(report, results, dir, "The workspace volume figure", "workspace_volume", [&] {
    const int n = 13;
    const double rad = M_PI / 180.0;
    pl::SurfaceGrid grid;
    for (int i = 0; i < n; ++i) grid.u.push_back(-36.0 + 72.0 * i / (n - 1));
    grid.v = grid.u;
    grid.values.resize(n, n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        const Eigen::Matrix3d R = g::rotation_from_euler(
            {e.phi, grid.u[static_cast<std::size_t>(i)] * rad, grid.v[static_cast<std::size_t>(j)] * rad});
        grid.values(i, j) = lc::shell_volume(lc::leg_shells(m, R), 1e-8, 0.0).volume *
                            (len == "mm" ? 1e3 : volume_unit);
      }
    }
    grid.u_label = "θ";
    grid.u_unit = "deg";
    grid.v_label = "ψ";
    grid.v_unit = "deg";
    grid.value_label = "leg-length workspace volume";
    grid.value_unit = len == "mm" ? "dm^3" : len + "^3";
    const pl::SurfaceFigure f = pl::plot_surface(
        grid, dir, "workspace_volume",
        m.name + ": workspace volume over (θ, ψ), φ = " + number_text(e.phi * deg) + " deg");
    add_figure(report, results, "workspace_volume",
               "Leg-length workspace volume V(theta, psi) at phi = " + number_text(e.phi * deg) +
                   " deg: surface and map, maximum marked.",
               f.svg, f.png, f.script, f.data);
  });

  // Workspace at constant (x, y, psi) = (0, 0, psi) of section 3.4 and V2 (3.21), as Fig. 3.8:
  // psi = phi_av of (3.14) at the default orientation (as pmloci workspace --coupled), else the
  // psi of the figures' orientation in the modified Euler angles (3.17).
  steps.next("workspace at constant (x, y, psi)");
  guarded(report, results, dir, "The workspace at constant (x, y, psi)", "coupled_workspace", [&] {
    double psi = 0.0;
    std::string psi_origin;
    if (in.default_orientation) {
      psi = default_phi_av(m);
      psi_origin = m.family ? "phi_av of (3.14)" : "0 (no phi_av: not of the equilateral family)";
    } else {
      psi = g::modified_euler_from_rotation(Q).angles.psi;
      psi_origin = "psi of the figures' orientation in the modified Euler angles (3.17)";
    }
    lc::CoupledOptions co;  // thesis resolution: n_phi = 61, n_theta = 60, n_z = 150
    co.det_j_sign = m.actuated_count() == 6;
    const lc::CoupledWorkspace w = lc::coupled_workspace(m, 0.0, 0.0, psi, co);
    const double fa = out_angle(1.0, in.units);
    report.add_section(
        "Workspace at constant (x, y, psi)",
        "Section 3.4: the reachable (z, phi, theta) at x = y = 0 and psi = " +
            number_text(psi * fa) + " " + ang + " (" + psi_origin +
            "), modified Euler angles (3.17), constraints (3.3), (3.4), (3.7), (3.8)" +
            (co.det_j_sign ? " and the sign of det J (3.19)" : " (det J sign not applied: the "
                                                                 "mechanism does not have 6 "
                                                                 "actuated joints)") +
            ", thesis resolution n_phi = 61, n_theta = 60, n_z = 150.");
    Json coupled = {{"x", 0.0}, {"y", 0.0}, {"psi", psi * fa}, {"psi_origin", psi_origin},
                    {"det_j_sign", co.det_j_sign}, {"empty", w.empty}};
    if (w.empty || w.sections.size() < 2) {
      report.add_text("The workspace at constant (x, y, psi) is empty (no feasible z at "
                      "theta = 0): no figure.");
    } else {
      pl::CoupledFigureOptions fo;
      fo.angle_unit = in.units.angle;
      const pl::CoupledWorkspaceFigure f =
          pl::plot_coupled_workspace(w, dir, "coupled_workspace", m.name, fo);
      add_figure(report, results, "coupled_workspace",
                 "Workspace at constant (x, y, psi) in cylindrical coordinates (X, Y) = "
                 "(theta cos phi, theta sin phi) [" + ang + "], height z [mm], as Fig. 3.8: (a) "
                 "the boundary surface with " + std::to_string(f.highlighted.size()) +
                     " z-sections marked, (b) top view with those sections coloured by the active "
                     "constraint. V2 (3.21) = " + number_text(w.volume) + " m rad^2 (polygon "
                     "integral " + number_text(w.volume_polygon) + "), z from " +
                     length_text(w.z_min, in.units) + " to " + length_text(w.z_max, in.units) +
                     " " + len + ", largest theta " + number_text(w.max_theta * fa) + " " + ang +
                     ".",
                 f.svg, f.png, f.script, f.data);
      coupled["volume_m_rad2"] = w.volume;
      coupled["volume_polygon_m_rad2"] = w.volume_polygon;
      coupled["z_min"] = out_length(w.z_min, in.units);
      coupled["z_max"] = out_length(w.z_max, in.units);
      coupled["max_theta"] = w.max_theta * fa;
      coupled["planes"] = w.sections.size();
    }
    results.coupled_json = coupled;
  });

  // CAD meshes at the figures' orientation: `pmloci export` with a tolerance relative to the
  // workspace's size, coarse enough for the report's time budget.
  if (volume.volume > 0.0 && !in.options.mesher) {
    report.add_section("CAD meshes", "Not computed: no mesher was given to the report.");
    results.notes.push_back("CAD meshes not computed: no mesher given");
  } else if (volume.volume > 0.0) {
    const lc::AxisBox box = lc::shell_workspace_bounds(shells);
    const double tolerance = mesh::default_tolerance(box);
    const double scale = 1.0 / g::metres_per(in.units.length);
    report.add_section("CAD meshes",
                       "Binary STL in " + len + " at " + orientation_text + ", tolerance " +
                           number_text(tolerance * scale) + " " + len +
                           " (Mesh_3 facet distance; " + number_text(mesh::kDefaultRelativeTolerance) +
                           " of the workspace box diagonal); the loci clipped to the workspace, "
                           "the workspace cut by z >= 0 (3.8) with its sharp edges protected; "
                           "every other vertex projected onto its surface. For other tolerances, "
                           "formats or a box: pmloci export.");
    Json meshes = Json::array();
    std::vector<ViewSurface> view_surfaces;
    for (const std::string what : {"locus1", "locus2", "workspace"}) {
      steps.next("CAD mesh of the " + what);
      // A locus whose polynomial vanishes at every section height (rounding-level coefficients,
      // plotting/locus_scene.cpp): every position is singular, there is no surface to mesh.
      const std::string label = what == "locus1" ? kCase1Label : kCase2Label;
      const std::string everywhere =
          "vanishes identically at " + std::to_string(heights.size()) + " of the heights";
      const bool vanishes = std::any_of(
          section_scene.layers.begin(), section_scene.layers.end(), [&](const pl::SceneLayer& l) {
            return what != "workspace" && l.label == label &&
                   l.note.find(everywhere) != std::string::npos;
          });
      if (vanishes) {
        const std::string note = "CAD mesh of the " + what + " skipped: its polynomial vanishes "
                                 "identically at this orientation (estimate: every coefficient "
                                 "at rounding level at all section heights; every position is "
                                 "singular)";
        report.add_text(note + ".");
        results.notes.push_back(note);
        continue;
      }
      CadMesh mesh;
      try {
        mesh = in.options.mesher({&m, what, Q, tolerance, len, orientation_text});
      } catch (const Cancelled&) {
        throw;
      } catch (const std::exception& err) {
        const std::string note = "CAD mesh of the " + what + " skipped: " + short_message(err.what());
        report.add_text(note + ".");
        results.notes.push_back(note);
        continue;
      }
      const mesh::MeshQuality& q = mesh.mesh.quality;
      if (q.triangles == 0) {
        report.add_text(what + ": the surface does not meet the workspace (no mesh).");
        continue;
      }
      const std::string name = "mesh_" + what + ".stl";
      write_file_atomically(
          (fs::path(dir) / name).string(),
          mesh::write_mesh(mesh.mesh.mesh, mesh::MeshFormat::stl_binary, scale, mesh.comments));
      report.add_file(name, std::to_string(q.triangles) + " triangles, " +
                                (q.closed ? "closed" : "open") + ", " +
                                std::to_string(q.components) + " component(s), max vertex "
                                "distance " + number_text(q.max_vertex_distance * scale) + " " +
                                len);
      meshes.push_back({{"file", name}, {"what", what}, {"triangles", q.triangles},
                        {"closed", q.closed}, {"oriented", q.oriented},
                        {"tolerance", tolerance * scale}});
      const bool workspace = what == "workspace";
      view_surfaces.push_back(
          {workspace ? std::string("workspace boundary")
                     : std::string(what == "locus1" ? kCase1Label : kCase2Label),
           workspace ? "#7f7f7f" : (what == "locus1" ? kCase1Colour : kCase2Colour),
           workspace ? 0.3 : 1.0, std::move(mesh.mesh.mesh)});
    }
    results.loci_json["meshes"] = meshes;

    // The interactive view of the meshes with the sections of the figures.
    steps.next("interactive 3-D view");
    report.add_section("Interactive 3-D view",
                       "The CAD meshes above and the z-sections of the figures" +
                           (heights.empty() ? std::string()
                                            : " (z = " + heights_text(heights, in.units) + ")") +
                           ", rotatable and zoomable.");
    if (view_surfaces.empty()) {
      report.add_text("No mesh to show.");
    } else {
      guarded(report, results, dir, "The interactive 3-D view", "view3d", [&] {
        std::vector<ViewLines> lines;
        for (const pl::SceneLayer& layer : section_scene.layers) {
          lines.push_back({"sections z = " + heights_text(heights, in.units) + ": " +
                               (layer.label.empty() ? "workspace" : layer.label),
                           layer.colour.empty() ? "#000000" : layer.colour, layer.polylines});
        }
        report.add_html(write_view3d(dir, view_surfaces, lines, scale, len));
      });
    }
  }

  report.add_section("Equations", loci.source.empty()
                                      ? loci.note
                                      : "Type II loci of both actuation cases, " + loci.source +
                                            ". Lengths in m.");
  for (const auto& [name, description] : loci.files) report.add_file(name, description);

  if (!results.notes.empty()) {
    report.add_section("Notes", "What this report could not compute, and why.");
    for (const std::string& note : results.notes) report.add_text(note + ".");
  }
  write_file_atomically((fs::path(dir) / "index.html").string(), report.html());
  results.summary.push_back("figures: " + std::to_string(results.figures_json.size()) +
                            " (SVG, PNG, gnuplot script and data each)");
  return results;
}



}  // namespace

std::string pose_table_text(const AnalysisOptions& options, const AnalysisResult& result) {
  const std::string len = length_name(options.units);
  const std::string ang = angle_name(options.units);
  std::string text;
  char line[512];
  std::snprintf(line, sizeof line, "%10s %10s %10s %10s %10s %10s  %-15s %18s %18s %12s\n",
                ("x[" + len + "]").c_str(), ("y[" + len + "]").c_str(), ("z[" + len + "]").c_str(),
                ("phi[" + ang + "]").c_str(), ("theta[" + ang + "]").c_str(),
                ("psi[" + ang + "]").c_str(), "reach", ("det_A[" + result.det_A_unit + "]").c_str(),
                ("det_J[" + result.det_J_unit + "]").c_str(), "dexterity[1]");
  text += line;
  int reachable = 0;
  for (const PoseResult& r : result.poses) {
    std::string reach = "yes";
    if (r.ik.reachable) {
      ++reachable;
    } else {
      reach = "leg " + std::to_string(r.ik.failed_leg + 1) + " " + ik_reason(r.ik);
    }
    std::snprintf(line, sizeof line,
                  "%10.4g %10.4g %10.4g %10.4g %10.4g %10.4g  %-15s %18s %18s %12s\n", r.values[0],
                  r.values[1], r.values[2], r.values[3], r.values[4], r.values[5], reach.c_str(),
                  format_number(r.det_A, "%.6g").c_str(), format_number(r.det_J, "%.6g").c_str(),
                  format_number(r.dexterity, "%.4f").c_str());
    text += line;
  }
  text += std::to_string(result.poses.size()) + " poses, " + std::to_string(reachable) +
          " reachable\n";
  return text;
}

std::string workspace_text(const AnalysisOptions& options, const AnalysisResult& result) {
  const std::string len = length_name(options.units), ang = angle_name(options.units);
  std::string text;
  for (const WorkspaceVolume& w : result.workspaces) {
    char line[320];
    std::snprintf(line, sizeof line,
                  "leg-length workspace at (%g, %g, %g) %s: volume %.6g %s^3 (+- %.1e %s^3), z "
                  "from %.6g to %.6g %s (z > 0)\n",
                  w.orientation[0], w.orientation[1], w.orientation[2], ang.c_str(), w.volume,
                  len.c_str(), w.error_estimate, len.c_str(), w.z_min, w.z_max, len.c_str());
    text += line;
  }
  return text;
}

namespace {
void write_outputs(const AnalysisOptions& options, const std::vector<ListedPose>& poses,
                   StagedDirectory& stage, Steps& steps, Json& root, AnalysisResult& result);
}  // namespace

AnalysisResult analyze(const AnalysisOptions& options) {
  const g::Mechanism& m = options.mechanism;
  const g::Units& units = options.units;
  if (!(options.characteristic_length > 0.0) || !std::isfinite(options.characteristic_length)) {
    throw std::invalid_argument("characteristic length: expected a finite length > 0 [m], got " +
                                number_text(options.characteristic_length));
  }
  if (options.out_dir.empty()) throw std::invalid_argument("output directory: empty path");
  if (!replaceable_output(options.out_dir)) {
    throw std::invalid_argument(
        "output directory \"" + options.out_dir +
        "\" is not a directory, or holds files other than a previous pmloci analyze output "
        "(no analysis.json of analyze): it would be replaced as a whole; expected a new, empty "
        "or previous analyze directory");
  }
  Steps steps(options, options.figures ? 17 : 3);
  steps.next("inverse kinematics, det A, det J and dexterity at the listed poses");
  const std::vector<ListedPose> poses = pose_list(options);
  const std::vector<g::ActuatedJoint> joints = g::actuated_joints(m);
  AnalysisResult result;
  result.det_A_unit = det_A_unit(joints, units);
  result.det_J_unit = det_J_unit(units);
  const double nan = std::nan("");
  for (const ListedPose& pose : poses) {
    PoseResult r;
    r.values = pose.values;
    r.ik = g::solve_ik(m, pose.pose);
    r.det_A = r.det_J = r.dexterity = nan;
    if (r.ik.reachable) {
      const g::Jacobians jac = g::jacobians(m, r.ik);
      r.det_A = jac.det_A * det_A_factor(joints, units);
      r.det_J = jac.det_J * det_J_factor(units);
      r.dexterity = g::dexterity(jac.J, options.characteristic_length);
    }
    result.poses.push_back(r);
  }

  Json root = json_header("analyze", options.mechanism_path, m, units, options.euler);
  Json inputs;
  inputs["mechanism_path"] = options.mechanism_path;
  inputs["mechanism_name"] = m.name;
  inputs["mechanism_source"] = m.source;
  inputs["units"] = root["units"];
  inputs["euler"] = root["euler"];
  inputs["actuated_joints"] = root["actuated_joints"];
  inputs["characteristic_length"] = out_length(options.characteristic_length, units);
  inputs["pmloci_version"] = PMLOCI_VERSION;
  inputs["pose_list"] =
      "z in {200, 300, 400} mm, (x, y) in {(0, 0), (50, 0), (0, 50), (-50, -50)} mm, at each "
      "orientation listed";
  // The orientations vary fastest in the list: the first poses carry each orientation once.
  inputs["orientations"] = orientations_json(poses, orientation_count(options));
  root["inputs"] = inputs;
  root["det_units"] = {
      {"det_A", result.det_A_unit}, {"det_J", result.det_J_unit}, {"dexterity", "1"}};
  Json list = Json::array();
  int reachable = 0;
  for (const PoseResult& r : result.poses) {
    Json p;
    p["pose"] = pose_json(r.values);
    add_reachability(p, r.ik);
    if (r.ik.reachable) ++reachable;
    p["det_A"] = r.ik.reachable ? Json(r.det_A) : Json(nullptr);
    p["det_J"] = r.ik.reachable ? Json(r.det_J) : Json(nullptr);
    p["dexterity"] = r.ik.reachable ? Json(r.dexterity) : Json(nullptr);
    list.push_back(p);
  }
  root["poses"] = list;
  root["summary"] = {{"poses", result.poses.size()}, {"reachable", reachable}};

  // Leg-length workspace (intersection of the spherical shells of (3.3), z > 0 of (3.8)) at each
  // orientation of the list.
  steps.next("leg-length workspace volume");
  Json workspaces = Json::array();
  const double volume_unit = std::pow(out_length(1.0, units), 3);
  for (std::size_t k = 0; k < orientation_count(options) && k < poses.size(); ++k) {
    const lc::ShellVolume v = lc::shell_volume(lc::leg_shells(m, poses[k].pose.Q), 1e-9, 0.0);
    const std::array<double, 6>& a = poses[k].values;
    result.workspaces.push_back({{a[3], a[4], a[5]},
                                 v.volume * volume_unit,
                                 v.error_estimate * volume_unit,
                                 out_length(v.z_min, units),
                                 out_length(v.z_max, units)});
    workspaces.push_back({{"orientation", {{"phi", a[3]}, {"theta", a[4]}, {"psi", a[5]}}},
                          {"volume", v.volume * volume_unit},
                          {"error_estimate", v.error_estimate * volume_unit},
                          {"z_range", {out_length(v.z_min, units), out_length(v.z_max, units)}}});
  }
  root["leg_length_workspace"] = {
      {"definition", "intersection of the shells r_in <= |p - (p_i0 - Q b_i)| <= r_out of (3.3) "
                     "over all legs, z > 0 (3.8); volume by adaptive Gauss-Kronrod over z-sections "
                     "bounded by exact circular arcs"},
      {"volume_unit", length_name(units) + "^3"},
      {"orientations", workspaces}};

  StagedDirectory stage(options.out_dir);
  if (options.staging) options.staging(stage.path());
  struct Announce {
    const AnalysisOptions& o;
    ~Announce() {
      if (o.staging) o.staging("");
    }
  } announce{options};
  result.analysis_path = (fs::path(stage.target()) / "analysis.json").string();
  try {
    write_outputs(options, poses, stage, steps, root, result);
  } catch (const OutputError& e) {
    // Name the destination in DIR, not the staging directory the file was written to.
    std::string message = e.what();
    for (std::size_t at = message.find(stage.path()); at != std::string::npos;
         at = message.find(stage.path(), at + stage.target().size())) {
      message.replace(at, stage.path().size(), stage.target());
    }
    throw OutputError(message);
  }
  result.analysis = std::move(root);
  return result;
}

namespace {

void write_outputs(const AnalysisOptions& options, const std::vector<ListedPose>& poses,
                   StagedDirectory& stage, Steps& steps, Json& root, AnalysisResult& result) {
  const g::Units& units = options.units;
  const g::Mechanism& m = options.mechanism;
  if (options.figures) {
    // Figures, equations, exact classification and the report, staged next to DIR.
    FigureInputs in{m, options, units, options.euler, options.mechanism_path,
                    options.characteristic_length, {}, {}, !options.orientation, {}, &result};
    if (options.orientation) {
      in.figure_orientation = poses.front().pose.Q;
      in.figure_angles = *options.orientation;
    } else {
      // The default of pmloci export (mesh/cad_mesh.hpp), so that each mesh of the report is
      // reproduced by export with its defaults.
      const double deg = M_PI / 180.0;
      const std::array<double, 3> o = mesh::default_orientation_deg();
      in.figure_orientation = g::rotation_from_euler({o[0] * deg, o[1] * deg, o[2] * deg});
      in.figure_angles = {out_angle(o[0] * deg, units), out_angle(o[1] * deg, units),
                          out_angle(o[2] * deg, units)};
    }
    for (std::size_t k = 0; k < result.poses.size(); ++k) {
      if (result.poses[k].ik.reachable) in.sample_poses.push_back({poses[k].pose, poses[k].values, k});
    }
    const FigureResults figures = write_analysis_figures(in, stage.path(), steps);
    for (const PoseClassification& c : figures.classifications) {
      if (c.list_index >= 0) {
        root["poses"][static_cast<std::size_t>(c.list_index)]["exact_classification"] = c.json;
      }
    }
    root["type2_loci"] = figures.loci_json;
    root["figures"] = figures.figures_json;
    root["coupled_workspace"] = figures.coupled_json;
    root["notes"] = figures.notes;
    root["report"] = "index.html";
    result.notes = figures.notes;
    result.summary = figures.summary;
    result.report_path = (fs::path(stage.target()) / "index.html").string();
  }
  steps.last("writing " + stage.target());
  write_file_atomically((fs::path(stage.path()) / "analysis.json").string(), root.dump(2) + "\n");
  if (options.figures) {
    // Every link of the report must resolve inside DIR before anything is moved there.
    const std::vector<std::string> broken =
        broken_links((fs::path(stage.path()) / "index.html").string());
    if (!broken.empty()) throw OutputError("index.html: unresolved link " + broken.front());
  }
  if (options.cancel != nullptr && options.cancel->load()) throw Cancelled();
  stage.commit();
}

}  // namespace

}  // namespace pmloci::report
