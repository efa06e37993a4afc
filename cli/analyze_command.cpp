/// \file analyze_command.cpp
/// `pmloci analyze`: inverse kinematics, det A, det J and the dexterity index over a fixed list
/// of poses of the workspace; writes DIR/analysis.json and prints a table.
///
/// The pose list (documented in --help): positions z in {200, 300, 400} mm above the base,
/// (x, y) in {(0, 0), (50, 0), (0, 50), (-50, -50)} mm, each at the orientations (standard Euler
/// angles (1.1)) (phi, theta, psi) = (15, 0, 0) deg and (10, 10, 10) deg; 24 poses. For the
/// prototype of Table 3.1 (leg lengths M_i between 180 and 540 mm) 21 of them are reachable; the
/// three others, at z = 200 mm with the tilted orientation, have leg 1 too short.
/// `--orientation` replaces the two orientations by one.
///
/// Besides analysis.json and the table, analyze writes into DIR (all files staged in a
/// temporary directory next to DIR and moved in at the end, so that a failure leaves no partial
/// output): the Type II locus equations of both actuation cases (the checked-in family kernels
/// for mechanisms of the equilateral family, else derived exactly as `pmloci derive` does), the
/// figures (z-sections of the workspace with both loci, 3-D view, top view at a pose satisfying
/// condition 5a, conic type map, dexterity map, workspace volume over two orientation angles,
/// the workspace at constant (x, y, psi) of section 3.4 as Fig. 3.8) as SVG + PNG with their
/// gnuplot scripts and data, and DIR/index.html linking everything.
/// The figures are drawn at the orientation of --orientation, else at
/// mesh::default_orientation_deg() = (10, 30, 30) deg, the default of `pmloci export`.

#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/derive.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "geometry/jacobians.hpp"
#include "cli/report.hpp"
#include "cli/type2_figures.hpp"
#include "geometry/exact/exact_line.hpp"
#include "mesh/cad_mesh.hpp"
#include "mesh/mesh_io.hpp"
#include "geometry/exact/line_variety.hpp"
#include "geometry/exact/mechanism_singularity.hpp"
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

namespace pmloci::cli {

namespace g = pmloci::geometry;
namespace fs = std::filesystem;

namespace {

struct AnalyzeOptions {
  std::string mechanism = PMLOCI_DATA_DIR "/mechanisms/prototype_table_3_1.json";
  std::string out = "pmloci-out";
  std::string orientation;
  std::string characteristic_length;
  bool no_figures = false;
  CommonOptions common;
};

/// Heights z [m] of the pose list.
constexpr double kHeights[3] = {0.200, 0.300, 0.400};
/// Horizontal positions (x, y) [m] of the pose list.
constexpr double kPlanar[4][2] = {{0.0, 0.0}, {0.050, 0.0}, {0.0, 0.050}, {-0.050, -0.050}};
/// Orientations of the pose list: standard Euler angles (1.1) [deg].
constexpr double kOrientationsDeg[2][3] = {{15.0, 0.0, 0.0}, {10.0, 10.0, 10.0}};

struct AnalysisRow {
  std::array<double, 6> values{};
  g::InverseKinematics ik;
  double det_A = std::nan("");
  double det_J = std::nan("");
  double dexterity = std::nan("");
};

/// A pose of the list with its six numbers in the output units and convention.
struct ListedPose {
  g::Pose pose;
  std::array<double, 6> values{};
};

std::vector<ListedPose> pose_list(const AnalyzeOptions& options, const Context& context) {
  // Each orientation as a rotation and, when the output convention is its own, its nominal angles
  // (so that 15 deg is printed as 15, not as the round trip through the rotation matrix).
  struct Orientation {
    Eigen::Matrix3d Q;
    bool nominal = false;
    std::array<double, 3> angles{};
  };
  std::vector<Orientation> orientations;
  if (!options.orientation.empty()) {
    const OrientationInput o = parse_orientation(options.orientation, "--orientation", context);
    orientations.push_back({rotation_from_angles(o.angles, context.euler), true, o.given});
  } else {
    const double deg = M_PI / 180.0;
    for (const auto& o : kOrientationsDeg) {
      const g::EulerAngles e{o[0] * deg, o[1] * deg, o[2] * deg};
      orientations.push_back({g::rotation_from_euler(e),
                              context.euler == EulerConvention::standard,
                              {out_angle(e.phi, context.units), out_angle(e.theta, context.units),
                               out_angle(e.psi, context.units)}});
    }
  }
  std::vector<ListedPose> poses;
  for (double z : kHeights) {
    for (const auto& xy : kPlanar) {
      for (const Orientation& o : orientations) {
        ListedPose p;
        p.pose = g::Pose{Eigen::Vector3d(xy[0], xy[1], z), o.Q};
        p.values = values_from_pose(p.pose, context.units, context.euler);
        if (o.nominal) std::copy(o.angles.begin(), o.angles.end(), p.values.begin() + 3);
        poses.push_back(p);
      }
    }
  }
  return poses;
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

std::string table(const Context& context, const std::vector<AnalysisRow>& rows,
                  const std::string& file) {
  const std::vector<g::ActuatedJoint> joints = g::actuated_joints(context.mechanism);
  const std::string len = length_name(context.units);
  const std::string ang = angle_name(context.units);
  std::string text;
  text += "pmloci analyze: " + context.mechanism.name + " (" + context.mechanism_path + ")\n";
  text +=
      "units: " + len + ", " + ang + "; Euler angles: " + euler_description(context.euler) + "\n";
  char line[512];
  std::snprintf(line, sizeof line, "%10s %10s %10s %10s %10s %10s  %-15s %18s %18s %10s\n",
                ("x[" + len + "]").c_str(), ("y[" + len + "]").c_str(), ("z[" + len + "]").c_str(),
                ("phi[" + ang + "]").c_str(), ("theta[" + ang + "]").c_str(),
                ("psi[" + ang + "]").c_str(), "reach",
                ("det_A[" + det_A_unit(joints, context.units) + "]").c_str(),
                ("det_J[" + det_J_unit(context.units) + "]").c_str(), "dexterity");
  text += line;
  int reachable = 0;
  for (const AnalysisRow& r : rows) {
    std::string reach = "yes";
    if (r.ik.reachable) {
      ++reachable;
    } else {
      reach = "leg " + std::to_string(r.ik.failed_leg + 1) + " " + ik_reason(r.ik);
    }
    std::snprintf(line, sizeof line,
                  "%10.4g %10.4g %10.4g %10.4g %10.4g %10.4g  %-15s %18s %18s %10s\n", r.values[0],
                  r.values[1], r.values[2], r.values[3], r.values[4], r.values[5], reach.c_str(),
                  format_number(r.det_A, "%.6g").c_str(), format_number(r.det_J, "%.6g").c_str(),
                  format_number(r.dexterity, "%.4f").c_str());
    text += line;
  }
  text += std::to_string(rows.size()) + " poses, " + std::to_string(reachable) +
          " reachable; written to " + file + "\n";
  return text;
}

// --- figures, equations, exact classification and the report ---------------------------------

namespace ex = pmloci::geometry::exact;
namespace lc = pmloci::loci;
namespace pl = pmloci::plotting;

/// A reachable pose of the list, classified exactly and offered to the figures.
struct SamplePose {
  g::Pose pose;
  std::array<double, 6> values{};
  std::size_t list_index = 0;
};

struct FigureInputs {
  const Context& context;
  std::string mechanism_path;
  double characteristic_length = 0.0;
  Eigen::Matrix3d figure_orientation = Eigen::Matrix3d::Identity();
  std::array<double, 3> figure_angles{};  ///< as given, angle unit of the context
  bool default_orientation = true;
  std::vector<SamplePose> sample_poses;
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
  std::string summary;
};

/// Output files written into a staging directory next to DIR and moved into DIR by commit();
/// removed if commit() is never reached (a failure leaves DIR as it was).
class StagedOutput {
 public:
  explicit StagedOutput(const std::string& out) : out_(out) {
    fs::path parent = fs::absolute(fs::path(out)).parent_path();
    std::error_code ec;
    fs::create_directories(parent, ec);
    std::string pattern =
        (parent / ("." + fs::path(out).filename().string() + ".pmloci-XXXXXX")).string();
    std::vector<char> buffer(pattern.begin(), pattern.end());
    buffer.push_back('\0');
    if (::mkdtemp(buffer.data()) == nullptr) {
      throw runtime_failure("--out: cannot create a staging directory next to \"" + out + "\"");
    }
    path_ = buffer.data();
  }
  ~StagedOutput() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;
  const std::string& path() const { return path_; }
  /// Moves every staged file into DIR (each rename is atomic) and removes the staging directory.
  void commit() {
    std::error_code ec;
    fs::create_directories(out_, ec);
    if (ec) {
      throw runtime_failure("--out: cannot create directory \"" + out_ + "\": " + ec.message());
    }
    for (const auto& entry : fs::directory_iterator(path_)) {
      const fs::path target = fs::path(out_) / entry.path().filename();
      fs::rename(entry.path(), target, ec);
      if (ec) {
        throw runtime_failure("--out: cannot move " + entry.path().string() + " to " +
                              target.string() + ": " + ec.message());
      }
    }
  }

 private:
  std::string out_;
  std::string path_;
};

/// A length in the output unit, as text.
std::string length_text(double metres, const Context& context) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6g", out_length(metres, context.units));
  return buffer;
}

std::string number_text(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

/// Rounds a height [m] to the nearest millimetre (round panel titles).
double round_mm(double z) { return std::round(z * 1e3) / 1e3; }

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
constexpr double kReportMeshRelativeTolerance = 2e-3;

FigureResults write_analysis_figures(const FigureInputs& in, const std::string& dir) {
  const g::Mechanism& m = in.context.mechanism;
  const Eigen::Matrix3d& Q = in.figure_orientation;
  const std::string len = length_name(in.context.units), ang = angle_name(in.context.units);
  FigureResults results;
  Report report("pmloci analyze: " + m.name, PMLOCI_VERSION);
  report.add_input("mechanism file", in.mechanism_path);
  report.add_input("mechanism", m.name);
  report.add_input("source", m.source);
  report.add_input("units", len + ", " + ang);
  report.add_input("Euler angles", euler_description(in.context.euler));
  std::string actuated;
  for (const std::string& l : actuated_labels(m)) actuated += (actuated.empty() ? "" : ", ") + l;
  report.add_input("actuated joints", actuated);
  report.add_input("characteristic length",
                   length_text(in.characteristic_length, in.context) + " " + len);
  const std::string orientation_text = "(" + number_text(in.figure_angles[0]) + ", " +
                                       number_text(in.figure_angles[1]) + ", " +
                                       number_text(in.figure_angles[2]) + ") " + ang;
  report.add_input("orientation of the figures (phi, theta, psi)",
                   orientation_text + (in.default_orientation
                                           ? " (default, standard Euler angles (1.1))"
                                           : " (--orientation, " + euler_name(in.context.euler) +
                                                 " Euler angles)"));
  const g::EulerAngles e = g::euler_from_rotation(Q).angles;
  const double deg = 180.0 / M_PI;
  const std::string title_orientation = "(phi, theta, psi) = (" + number_text(e.phi * deg) + ", " +
                                        number_text(e.theta * deg) + ", " +
                                        number_text(e.psi * deg) + ") deg";

  report.add_section("Poses", "IK, det A, det J and dexterity at the listed poses (the table "
                              "printed by pmloci analyze), with the exact Grassmann "
                              "classification of the actuated lines at every reachable pose.");
  report.add_file("analysis.json", "inputs, units and per-pose results");

  // Loci.
  const Type2Loci loci = load_or_derive_loci(m, in.mechanism_path, dir, "analyze", true);
  results.loci_json["source"] = loci.source;
  if (!loci.note.empty()) results.loci_json["note"] = loci.note;
  Json files = Json::array();
  for (const auto& f : loci.files) files.push_back(f.first);
  results.loci_json["files"] = files;

  // Workspace at the figures' orientation.
  const std::vector<lc::LegShell> shells = lc::leg_shells(m, Q);
  const lc::ShellVolume volume = lc::shell_volume(shells, 1e-9, 0.0);
  const double volume_unit = std::pow(out_length(1.0, in.context.units), 3);
  report.add_section("Leg-length workspace and Type II loci at " + orientation_text,
                     "Workspace: intersection of the leg shells of (3.3), z > 0 (3.8); volume " +
                         number_text(volume.volume * volume_unit) + " " + len + "^3, z from " +
                         length_text(volume.z_min, in.context) + " to " +
                         length_text(volume.z_max, in.context) + " " + len +
                         ". Type II loci: case 1 (theta_i2, theta_i3 actuated; the 5a conic, "
                         "a vertical cylinder (4.17)) and case 2 (theta_i1, Dtheta_i3 actuated; "
                         "S'_Q of (4.38)); equations: " +
                         (loci.source.empty() ? loci.note : loci.source) + ".");
  std::vector<double> heights;
  if (volume.volume > 0.0 && volume.z_max > volume.z_min) {
    for (double z : pl::spread_heights(volume.z_min, volume.z_max, 3)) heights.push_back(round_mm(z));
  }
  std::ostringstream summary;
  std::optional<g::Pose> pose_5a;
  if (!heights.empty()) {
    const std::string label1 = kCase1Label, label2 = kCase2Label;
    const pl::LocusScene sections = type2_sections_scene(loci, shells, Q, heights, true, true);
    const pl::SceneSectionsFigure f = pl::plot_scene_sections(
        sections, heights, dir, "sections", m.name + "   " + title_orientation);
    add_figure(report, results, "sections",
               "z-sections of the leg-length workspace (black, exact arcs) with the Type II loci "
               "of case 1 (red) and case 2 (blue, dashed), as Figs. 4.6 and 4.9. Lengths in mm.",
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
      if (!*locus) continue;
      pl::LocusScene scene;
      scene.layers.push_back(workspace3d);
      pl::ZeroSetOptions options;
      options.grid = 161;
      scene.layers.push_back(pl::locus_section_layer((*locus)->at_orientation(Q), shells, stack,
                                                     label, colour, options));
      const std::string stem = "surface3d_case" + std::to_string(n3d);
      const pl::Surface3dFigure view =
          pl::plot_surface3d(scene, dir, stem, m.name + "   " + title_orientation);
      add_figure(report, results, stem, caption, view.svg, view.png, view.script, view.data);
    }
  } else {
    report.add_text("The workspace is empty at this orientation: no section or 3-D figure.");
  }

  // Conic of condition 5a at the orientation, and the map of its type.
  if (loci.case1) {
    const std::array<double, 6> E = pl::conic_coefficients(loci.case1->at_orientation(Q));
    const pl::ConicKind kind = pl::conic_kind(E);
    const double delta = pl::conic_delta_normalised(E);
    Json conic = {{"kind", pl::to_string(kind)}, {"delta_normalised", delta},
                  {"coefficients_of_det_basis", {E[0], E[1], E[2], E[3], E[4], E[5]}},
                  {"coefficient_units", "SI (m), E1 x^2 + E2 y^2 + E3 xy + E4 x + E5 y + E6"}};
    std::string text = "Case-1 conic (4.16) at " + orientation_text + ": " + pl::to_string(kind) +
                       " cylinder, delta (4.18) with E1 = 1: " + number_text(delta);
    if (m.family) {
      const lc::Conic5a k = lc::conic_5a(m, Q);
      conic["type"] = k.type;
      conic["centre"] = {out_length(k.centre.x(), in.context.units),
                         out_length(k.centre.y(), in.context.units)};
      conic["semi_axes"] = {out_length(k.semi_axes.x(), in.context.units),
                            out_length(k.semi_axes.y(), in.context.units)};
      text += " (" + k.type + ", centre (" + length_text(k.centre.x(), in.context) + ", " +
              length_text(k.centre.y(), in.context) + ") " + len + ")";
    }
    results.loci_json["conic_5a"] = conic;
    report.add_section("Condition 5a", text + ".");
    summary << text << "\n";
    const double rad = M_PI / 180.0;
    const pl::ConicMap map = pl::conic_type_map(*loci.case1, pl::EulerAngle::theta, -60 * rad,
                                                60 * rad, 81, pl::EulerAngle::psi, -60 * rad,
                                                60 * rad, 81, e.phi);
    const pl::ConicMapFigure f = pl::plot_conic_map(map, dir, "conic_map", m.name);
    add_figure(report, results, "conic_map",
               "Type of the 5a conic and delta (4.18) over (theta, psi) at the figures' phi: "
               "elliptic " + std::to_string(map.counts[0]) + ", parabolic " +
                   std::to_string(map.counts[1]) + ", hyperbolic " +
                   std::to_string(map.counts[2]) + ", vanishing " +
                   std::to_string(map.counts[3]) + " of " +
                   std::to_string(map.u.size() * map.v.size()) + " orientations.",
               f.svg, f.png, f.script, f.data);
  }
  // Top view at a pose of the case-1 locus (Fig. 4.2), else at the middle of the workspace.
  if (!pose_5a && !heights.empty()) pose_5a = g::Pose{Eigen::Vector3d(0, 0, heights[1]), Q};
  if (pose_5a && g::solve_ik(m, *pose_5a).reachable) {
    try {
      const pl::TopViewFigure f = pl::plot_top_view(
          m, *pose_5a, dir, "top_view",
          m.name + ", p = (" + number_text(1e3 * pose_5a->p.x()) + ", " +
              number_text(1e3 * pose_5a->p.y()) + ", " + number_text(1e3 * pose_5a->p.z()) +
              ") mm, " + title_orientation);
      add_figure(report, results, "top_view",
                 "Top view at a pose of the case-1 locus (as Fig. 4.2): base, platform and legs "
                 "projected on the base plane, traces d_i of the leg planes; condition 5a holds "
                 "when they meet at P_Delta. Largest distance from P_Delta to a trace: " +
                     number_text(1e3 * f.max_trace_distance) + " mm; (A.16) = " +
                     number_text(f.condition_5a) + " m.",
                 f.svg, f.png, f.script, f.data);
      results.loci_json["top_view"] = {
          {"pose", {out_length(pose_5a->p.x(), in.context.units),
                    out_length(pose_5a->p.y(), in.context.units),
                    out_length(pose_5a->p.z(), in.context.units)}},
          {"p_delta", {out_length(f.p_delta.x(), in.context.units),
                       out_length(f.p_delta.y(), in.context.units)}},
          {"max_trace_distance", out_length(f.max_trace_distance, in.context.units)},
          {"concurrent", f.concurrent},
          {"condition_5a_joint_space_m", f.condition_5a}};
    } catch (const std::invalid_argument& err) {
      report.add_text(std::string("No top view: ") + err.what());
    }
  }

  // Exact classification of the sample poses and of the top view's pose.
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
  }

  // Dexterity map at the middle height.
  if (!heights.empty() && m.actuated_count() == 6) {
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
    report.add_section("Dexterity", "Inverse condition number of the homogeneous Jacobian "
                                    "(section 3.5, Fig. 3.9), L = " +
                                        length_text(in.characteristic_length, in.context) + " " +
                                        len + "; mean " + number_text(map.mean) + " over " +
                                        std::to_string(map.reachable) + " reachable nodes.");
    add_figure(report, results, "dexterity",
               "Dexterity map at z = " + length_text(heights[1], in.context) + " " + len +
                   " (blank: unreachable). Lengths in mm.",
               f.svg, f.png, f.script, f.data);
  }

  // Workspace volume over (theta, psi) at the figures' phi.
  {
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
    grid.u_label = "theta";
    grid.u_unit = "deg";
    grid.v_label = "psi";
    grid.v_unit = "deg";
    grid.value_label = "leg-length workspace volume";
    grid.value_unit = len == "mm" ? "dm^3" : len + "^3";
    const pl::SurfaceFigure f = pl::plot_surface(
        grid, dir, "workspace_volume",
        m.name + ": workspace volume over (theta, psi), phi = " + number_text(e.phi * deg) + " deg");
    report.add_section("Workspace volume over orientation",
                       "Volume of the leg-length workspace (z > 0) over (theta, psi) in "
                       "[-36, 36] deg at the figures' phi (Gauss-Kronrod, tolerance 1e-8 m^3).");
    add_figure(report, results, "workspace_volume",
               "Leg-length workspace volume V(theta, psi) at phi = " + number_text(e.phi * deg) +
                   " deg: surface and map, maximum marked.",
               f.svg, f.png, f.script, f.data);
  }

  // Workspace at constant (x, y, psi) = (0, 0, psi) of section 3.4 and V2 (3.21), as Fig. 3.8:
  // psi = phi_av of (3.14) at the default orientation (as pmloci workspace --coupled), else the
  // psi of the figures' orientation in the modified Euler angles (3.17).
  {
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
    const double fa = out_angle(1.0, in.context.units);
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
      fo.angle_unit = in.context.units.angle;
      const pl::CoupledWorkspaceFigure f =
          pl::plot_coupled_workspace(w, dir, "coupled_workspace", m.name, fo);
      add_figure(report, results, "coupled_workspace",
                 "Workspace at constant (x, y, psi) in cylindrical coordinates (X, Y) = "
                 "(theta cos phi, theta sin phi) [" + ang + "], height z [mm], as Fig. 3.8: (a) "
                 "the boundary surface with " + std::to_string(f.highlighted.size()) +
                     " z-sections marked, (b) top view with those sections coloured by the active "
                     "constraint. V2 (3.21) = " + number_text(w.volume) + " m rad^2 (polygon "
                     "integral " + number_text(w.volume_polygon) + "), z from " +
                     length_text(w.z_min, in.context) + " to " + length_text(w.z_max, in.context) +
                     " " + len + ", largest theta " + number_text(w.max_theta * fa) + " " + ang +
                     ".",
                 f.svg, f.png, f.script, f.data);
      coupled["volume_m_rad2"] = w.volume;
      coupled["volume_polygon_m_rad2"] = w.volume_polygon;
      coupled["z_min"] = out_length(w.z_min, in.context.units);
      coupled["z_max"] = out_length(w.z_max, in.context.units);
      coupled["max_theta"] = w.max_theta * fa;
      coupled["planes"] = w.sections.size();
    }
    results.coupled_json = coupled;
  }

  // CAD meshes at the figures' orientation: exactly `pmloci export` with its defaults (tolerance
  // mesh::default_tolerance(), clip: the workspace solid with z >= 0), each with its sidecar.
  if (volume.volume > 0.0) {
    const double tolerance = mesh::default_tolerance(lc::shell_workspace_bounds(shells));
    const double scale = 1.0 / g::metres_per(in.context.units.length);
    report.add_section("CAD meshes",
                       "Binary STL in " + len + " at " + orientation_text + ", tolerance " +
                           number_text(tolerance * scale) + " " + len + " (" +
                           number_text(mesh::kDefaultRelativeTolerance) +
                           " of the workspace box diagonal, the default of pmloci export); every "
                           "surface clipped to the workspace solid (z >= 0 (3.8) included), the "
                           "workspace's sharp edges protected; each file checked manifold, "
                           "oriented, without self-intersections and within the tolerance as "
                           "read back, with a JSON sidecar (.json). Reproduced by pmloci export "
                           "MECH --what W --orientation as stated.");
    Json meshes = Json::array();
    for (const std::string what : {"locus1", "locus2", "workspace"}) {
      mesh::CadMeshRequest request;
      request.what = what;
      request.Q = Q;
      request.options.tolerance = tolerance;
      request.options.max_triangles = mesh::kDefaultMaxTriangles;
      mesh::CadMesh result;
      try {
        result = mesh::mesh_for_cad(m, request);
      } catch (const std::exception& err) {  // identically singular, budget, failed check
        report.add_text(what + ": " + err.what() + " (no mesh).");
        continue;
      }
      const mesh::MeshQuality& q = result.result.quality;
      if (result.empty()) {
        report.add_text(what + ": the surface does not meet the workspace (no mesh).");
        continue;
      }
      mesh::CadMeshInfo info;
      info.what = what;
      info.mechanism_name = m.name;
      info.mechanism_file = in.mechanism_path;
      info.unit = len;
      info.scale = scale;
      info.angles = in.figure_angles;
      info.angle_unit = ang;
      info.convention = euler_name(in.context.euler);
      info.clip_text = "the workspace solid (leg lengths (3.3)), z >= 0 " + len;
      info.tolerance = tolerance;
      const std::string name = mesh::cad_mesh_file_name(info, mesh::MeshFormat::stl_binary);
      const std::string bytes = mesh::write_mesh(result.result.mesh, mesh::MeshFormat::stl_binary,
                                                 scale, mesh::cad_mesh_comments(info));
      write_file_atomically((fs::path(dir) / name).string(), bytes);
      write_file_atomically((fs::path(dir) / (name + ".json")).string(),
                            mesh::cad_mesh_sidecar(info, name, mesh::MeshFormat::stl_binary,
                                                   bytes, result));
      report.add_file(name, std::to_string(q.triangles) + " triangles, " +
                                (q.closed ? "closed" : "open") + ", " +
                                std::to_string(q.components) + " component(s), max vertex "
                                "distance " + number_text(q.max_vertex_distance * scale) + " " +
                                len + " (sidecar " + name + ".json)");
      report.add_file(name + ".json", "sidecar of " + name + ": metadata and every check");
      meshes.push_back({{"file", name}, {"sidecar", name + ".json"}, {"what", what},
                        {"triangles", q.triangles}, {"closed", q.closed}, {"oriented", q.oriented},
                        {"tolerance", tolerance * scale}});
    }
    results.loci_json["meshes"] = meshes;
  }

  report.add_section("Equations", loci.source.empty()
                                      ? loci.note
                                      : "Type II loci of both actuation cases, " + loci.source +
                                            ". Lengths in m.");
  for (const auto& [name, description] : loci.files) report.add_file(name, description);

  write_file_atomically((fs::path(dir) / "index.html").string(), report.html());
  results.summary = summary.str() + "figures: " + std::to_string(results.figures_json.size()) +
                    " (SVG, PNG, gnuplot script and data each)\n";
  return results;
}


void run_analyze(const AnalyzeOptions& options) {
  const Context context = make_context(options.mechanism, options.common);
  const double length = characteristic_length(options.characteristic_length, context);
  std::error_code ec;
  if (options.out.empty()) throw usage_error("--out: empty path; expected a directory");
  if (fs::exists(options.out, ec) && !fs::is_directory(options.out, ec)) {
    throw usage_error("--out: \"" + options.out +
                      "\" exists and is not a directory; expected a "
                      "directory (created if missing)");
  }
  const std::vector<ListedPose> poses = pose_list(options, context);
  const std::vector<g::ActuatedJoint> joints = g::actuated_joints(context.mechanism);

  std::vector<AnalysisRow> rows;
  for (const ListedPose& pose : poses) {
    AnalysisRow r;
    r.values = pose.values;
    r.ik = g::solve_ik(context.mechanism, pose.pose);
    if (r.ik.reachable) {
      const g::Jacobians jac = g::jacobians(context.mechanism, r.ik);
      r.det_A = jac.det_A * det_A_factor(joints, context.units);
      r.det_J = jac.det_J * det_J_factor(context.units);
      r.dexterity = g::dexterity(jac.J, length);
    }
    rows.push_back(r);
  }

  Json root = json_header("analyze", context);
  Json inputs;
  inputs["mechanism_path"] = context.mechanism_path;
  inputs["mechanism_name"] = context.mechanism.name;
  inputs["mechanism_source"] = context.mechanism.source;
  inputs["units"] = root["units"];
  inputs["euler"] = root["euler"];
  inputs["actuated_joints"] = root["actuated_joints"];
  inputs["characteristic_length"] = out_length(length, context.units);
  inputs["pmloci_version"] = PMLOCI_VERSION;
  inputs["pose_list"] =
      "z in {200, 300, 400} mm, (x, y) in {(0, 0), (50, 0), (0, 50), (-50, -50)} mm, at each "
      "orientation listed";
  // The orientations vary fastest in the list: the first poses carry each orientation once.
  inputs["orientations"] =
      orientations_json(poses, options.orientation.empty() ? std::size(kOrientationsDeg) : 1);
  root["inputs"] = inputs;
  root["det_units"] = {{"det_A", det_A_unit(joints, context.units)},
                       {"det_J", det_J_unit(context.units)},
                       {"dexterity", "1"}};
  Json list = Json::array();
  int reachable = 0;
  for (const AnalysisRow& r : rows) {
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
  root["summary"] = {{"poses", rows.size()}, {"reachable", reachable}};
  // Leg-length workspace (intersection of the spherical shells of (3.3), z > 0 of (3.8)) at each
  // orientation of the list.
  Json workspaces = Json::array();
  std::string workspace_text;
  const double volume_unit = std::pow(out_length(1.0, context.units), 3);
  const std::size_t orientation_count =
      options.orientation.empty() ? std::size(kOrientationsDeg) : 1;
  for (std::size_t k = 0; k < orientation_count && k < poses.size(); ++k) {
    const pmloci::loci::ShellVolume v = pmloci::loci::shell_volume(
        pmloci::loci::leg_shells(context.mechanism, poses[k].pose.Q), 1e-9, 0.0);
    const std::array<double, 6>& a = poses[k].values;
    workspaces.push_back({{"orientation", {{"phi", a[3]}, {"theta", a[4]}, {"psi", a[5]}}},
                          {"volume", v.volume * volume_unit},
                          {"error_estimate", v.error_estimate * volume_unit},
                          {"z_range", {out_length(v.z_min, context.units),
                                       out_length(v.z_max, context.units)}}});
    char line[256];
    std::snprintf(line, sizeof line,
                  "leg-length workspace at (%g, %g, %g) %s: volume %.6g %s^3 (+- %.1e), z > 0\n",
                  a[3], a[4], a[5], angle_name(context.units).c_str(), v.volume * volume_unit,
                  length_name(context.units).c_str(), v.error_estimate * volume_unit);
    workspace_text += line;
  }
  root["leg_length_workspace"] = {
      {"definition", "intersection of the shells r_in <= |p - (p_i0 - Q b_i)| <= r_out of (3.3) "
                     "over all legs, z > 0 (3.8); volume by adaptive Gauss-Kronrod over z-sections "
                     "bounded by exact circular arcs"},
      {"volume_unit", length_name(context.units) + "^3"},
      {"orientations", workspaces}};

  const std::string file = (fs::path(options.out) / "analysis.json").string();
  if (options.no_figures) {
    fs::create_directories(options.out, ec);
    if (ec) {
      throw runtime_failure("--out: cannot create directory \"" + options.out +
                            "\": " + ec.message());
    }
    write_file_atomically(file, root.dump(2) + "\n");
    std::cout << table(context, rows, file) << workspace_text;
    std::cout.flush();
    if (!std::cout) throw runtime_failure("stdout: write failed");
    return;
  }

  // Figures, equations, exact classification and the report, staged next to DIR.
  FigureInputs in{context, options.mechanism, length, {}, {}, options.orientation.empty(), {}};
  if (!options.orientation.empty()) {
    in.figure_orientation = poses.front().pose.Q;
    in.figure_angles = {poses.front().values[3], poses.front().values[4], poses.front().values[5]};
  } else {
    const double deg = M_PI / 180.0;
    const std::array<double, 3> o = mesh::default_orientation_deg();  // shared with export
    in.figure_orientation = g::rotation_from_euler({o[0] * deg, o[1] * deg, o[2] * deg});
    in.figure_angles = {out_angle(o[0] * deg, context.units), out_angle(o[1] * deg, context.units),
                        out_angle(o[2] * deg, context.units)};
  }
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (rows[k].ik.reachable) in.sample_poses.push_back({poses[k].pose, poses[k].values, k});
  }
  StagedOutput stage(options.out);
  const FigureResults figures = write_analysis_figures(in, stage.path());
  for (const PoseClassification& c : figures.classifications) {
    if (c.list_index >= 0) {
      root["poses"][static_cast<std::size_t>(c.list_index)]["exact_classification"] = c.json;
    }
  }
  root["type2_loci"] = figures.loci_json;
  root["figures"] = figures.figures_json;
  root["coupled_workspace"] = figures.coupled_json;
  root["report"] = "index.html";
  write_file_atomically((fs::path(stage.path()) / "analysis.json").string(), root.dump(2) + "\n");
  // Every link of the report must resolve inside DIR before anything is moved there.
  const std::vector<std::string> broken =
      broken_links((fs::path(stage.path()) / "index.html").string());
  if (!broken.empty()) throw runtime_failure("index.html: unresolved link " + broken.front());
  stage.commit();
  std::cout << table(context, rows, file) << workspace_text << figures.summary
            << "report: " << (fs::path(options.out) / "index.html").string() << "\n";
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
