#pragma once
/// \file analysis.hpp
/// The main job of pmloci as a library function: a mechanism in, a directory out. analyze()
/// solves the inverse kinematics (section 2.2), det A, det J (3.19) and the dexterity index
/// (section 3.5) over a fixed list of poses, the leg-length workspace volume ((3.3), (3.8)), and
/// (unless `figures` is off) the Type II loci of both actuation cases ((4.5), (4.30)) with their
/// figures, the condition-5a conic (4.16)-(4.18), the exact classification of the poses
/// (section 4.2.4), the workspace at constant (x, y, psi) (section 3.4, Fig. 3.8), CAD meshes,
/// an interactive 3-D view and DIR/index.html linking everything.
///
/// The pose list: positions z in {200, 300, 400} mm above the base, (x, y) in {(0, 0), (50, 0),
/// (0, 50), (-50, -50)} mm, each at the orientations (standard Euler angles (1.1))
/// (phi, theta, psi) = (15, 0, 0) deg and (10, 10, 10) deg; 24 poses. `orientation` replaces the
/// two orientations by one, which is also the orientation of the figures (default (10, 30, 30)
/// deg).
///
/// DIR is replaced in one step: everything is written into a staging directory next to it
/// (".DIR.pmloci-XXXXXX"), which is then exchanged with DIR (renameat2 RENAME_EXCHANGE), so that
/// DIR is at every moment either its previous content or the complete new one; the previous
/// content is removed after the exchange. Staging directories left by a killed run are removed
/// by the next run into the same DIR (a live run holds a lock on its own). The function installs
/// no signal handler and prints nothing: progress goes to a callback, a cancellation flag stops
/// it between steps, and the staging directory is announced so that a caller's signal handler
/// can remove it.
///
/// A figure or mesh that cannot be computed (an empty workspace, a mesher or gnuplot failure, an
/// identically vanishing determinant) is skipped with a note in the report and in
/// AnalysisResult::notes; only output errors (disk full, permissions) fail the whole job.

#include <array>
#include <atomic>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mesh/surface_mesh.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "geometry/mechanism.hpp"
#include "geometry/units.hpp"
#include "report/output_conventions.hpp"

namespace pmloci::report {

/// One step of analyze(), reported when it starts and when it ends.
struct ProgressEvent {
  std::string step;      ///< what is computed, e.g. "CAD mesh of the case-2 locus"
  int index = 0;         ///< 1-based number of the step
  int count = 0;         ///< number of steps of this run
  bool finished = false; ///< false: starting; true: done after `seconds`
  double seconds = 0.0;  ///< wall time of the step [s] (when finished)
};

/// What the report asks the CAD mesher for: a Type II locus surface ("locus1", "locus2") or the
/// workspace boundary ("workspace") at orientation Q, clipped to the workspace, within
/// `tolerance` [m] of the surface.
struct CadMeshJob {
  const geometry::Mechanism* mechanism = nullptr;
  std::string what;
  Eigen::Matrix3d Q = Eigen::Matrix3d::Identity();
  double tolerance = 0.0;        ///< [m]
  std::string unit;              ///< length unit of the written file
  std::string orientation_text;  ///< e.g. "(10, 10, 10) deg", for the file's comments
};

/// A mesh for the report and the comment lines of its file.
struct CadMesh {
  mesh::SurfaceMeshResult mesh;
  std::vector<std::string> comments;
};

/// The CAD mesher (the one of `pmloci export`). @throws std::exception when the surface cannot
/// be meshed (the mesh is then skipped with the message as note).
using CadMesher = std::function<CadMesh(const CadMeshJob&)>;

/// The inputs of analyze().
struct AnalysisOptions {
  std::string mechanism_path;     ///< recorded in the outputs; names the derived equation files
  geometry::Mechanism mechanism;  ///< with the actuation to analyse
  geometry::Units units;          ///< units of every output number (default mm, deg)
  EulerConvention euler = EulerConvention::standard;  ///< of the orientations in and out
  /// One orientation (phi, theta, psi) in `units.angle` and convention `euler` that replaces the
  /// two of the pose list and is the figures' orientation; empty: the two defaults, figures at
  /// mesh::default_orientation_deg() = (10, 30, 30) deg, the default of `pmloci export`.
  std::optional<std::array<double, 3>> orientation;
  /// Characteristic length L of the dexterity index [m] (finite, > 0).
  double characteristic_length = 0.0;
  std::string out_dir = "pmloci-out";  ///< DIR, replaced as a whole (see the file comment)
  bool figures = true;  ///< false: analysis.json only (no equations, figures, meshes, report)
  /// Called at the start and end of every step; may be empty.
  std::function<void(const ProgressEvent&)> progress;
  /// When set and true, analyze() stops at the next step with Cancelled (DIR untouched).
  const std::atomic<bool>* cancel = nullptr;
  /// Called with the staging directory's path when it is created and with "" once it is gone
  /// (committed or removed); may be empty.
  std::function<void(const std::string&)> staging;
  /// The CAD mesher; empty: no meshes (the report says so).
  CadMesher mesher;
};

/// One pose of the list with its results in the output units (NaN where unreachable).
struct PoseResult {
  std::array<double, 6> values{};  ///< x, y, z [length unit], phi, theta, psi [angle unit]
  geometry::InverseKinematics ik;
  double det_A = 0.0;      ///< [det_A_unit]
  double det_J = 0.0;      ///< [det_J_unit]
  double dexterity = 0.0;  ///< [1]
};

/// The leg-length workspace ((3.3), z > 0 of (3.8)) at one orientation of the list.
struct WorkspaceVolume {
  std::array<double, 3> orientation{};  ///< phi, theta, psi [angle unit]
  double volume = 0.0;                  ///< [length unit^3]
  double error_estimate = 0.0;          ///< of the quadrature [length unit^3]
  double z_min = 0.0, z_max = 0.0;      ///< [length unit]
};

/// What analyze() computed and wrote.
struct AnalysisResult {
  std::vector<PoseResult> poses;
  std::string det_A_unit, det_J_unit;
  std::vector<WorkspaceVolume> workspaces;
  Json analysis;                   ///< the content of DIR/analysis.json
  std::vector<std::string> notes;  ///< figures and meshes skipped, and why
  std::vector<std::string> summary;  ///< one line per result of the figures (conic, counts)
  std::string analysis_path;       ///< DIR/analysis.json
  std::string report_path;         ///< DIR/index.html; empty without figures
};

/// analyze() was stopped by AnalysisOptions::cancel; DIR is untouched.
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("cancelled") {}
};

/// Runs the main job (see the file comment).
/// @throws std::invalid_argument for bad options (DIR not a directory, or a non-empty
/// directory holding no previous analysis; L not > 0); OutputError (report/file_output.hpp) if
/// DIR cannot be written; Cancelled.
AnalysisResult analyze(const AnalysisOptions& options);

/// The pose table as text (one header line with units, one line per pose, a count line).
std::string pose_table_text(const AnalysisOptions& options, const AnalysisResult& result);

/// The leg-length workspace lines of the result, one per orientation, each number with its unit.
std::string workspace_text(const AnalysisOptions& options, const AnalysisResult& result);

}  // namespace pmloci::report
