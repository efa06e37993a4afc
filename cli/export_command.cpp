/// \file export_command.cpp
/// `pmloci export MECH.json --what locus1|locus2|workspace [--what ...] [--orientation phi,theta,psi]
/// [--box xmin,xmax,ymin,ymax,zmin,zmax] [--clip workspace|box|both] [--z-floor Z|none]
/// [--tolerance T] [--max-triangles N] [--format FMT] --out FILE|DIR`: CAD meshes of the Type II
/// locus surfaces (thesis, sections 4.2.8 and 4.3.5) and of the leg-length workspace boundary at
/// a fixed orientation (mesh/cad_mesh.hpp), each with a JSON sidecar FILE.json. Every mesh is
/// checked as the bytes an importer reads; if one fails, nothing is written (exit 1, the failed
/// check named). Coordinates in the length unit (default: the mechanism file's).

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <iterator>
#include <limits>
#include <memory>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "mesh/cad_mesh.hpp"
#include "mesh/mesh_io.hpp"

namespace pmloci::cli {

namespace {

namespace fs = std::filesystem;

struct ExportOptions {
  std::string mechanism;
  std::vector<std::string> what;
  std::string orientation;
  std::string box;
  std::string clip;
  std::string tolerance;
  std::string facet_angle = "25";
  std::string facet_size;
  std::string z_floor = "0";
  std::string max_triangles;
  std::string format;
  std::string out;
  CommonOptions common;
};

std::string fixed(double v) {
  std::ostringstream s;
  s << std::setprecision(6) << v;
  return s.str();
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// One mesh to write.
struct Job {
  mesh::CadMeshRequest request;
  mesh::CadMeshInfo info;
  std::string path;
  mesh::CadMesh result;
  std::string bytes, sidecar;
};

void run(const ExportOptions& o) {
  // Every option is checked before any computation, so bad input never leaves a file.
  std::vector<std::string> whats;
  for (const std::string& w : o.what) {
    for (const std::string& part : split(w, ',')) {
      if (part != "locus1" && part != "locus2" && part != "workspace") {
        throw usage_error("--what: expected locus1, locus2 or workspace; got \"" + part + "\"");
      }
      if (std::find(whats.begin(), whats.end(), part) == whats.end()) whats.push_back(part);
    }
  }
  if (whats.empty()) throw usage_error("--what: expected locus1, locus2 or workspace");
  std::optional<mesh::MeshFormat> format;
  if (!o.format.empty()) {
    try {
      format = mesh::parse_mesh_format(o.format);
    } catch (const std::invalid_argument&) {
      throw usage_error("--format: expected stl, stl-ascii, obj, ply, ply-binary or off; got \"" +
                        o.format + "\"");
    }
  }
  // --out: a file (one --what) whose extension gives the format, or a directory (several --what,
  // or an existing directory) where the files get names that say what they hold.
  std::error_code ec;
  const bool to_directory = whats.size() > 1 || fs::is_directory(o.out, ec) ||
                            (!o.out.empty() && o.out.back() == '/');
  if (to_directory) {
    if (!fs::is_directory(o.out, ec)) {
      throw usage_error("--out " + o.out + ": with several --what (or a name ending in /), --out "
                        "must be an existing directory");
    }
    if (!format) format = mesh::MeshFormat::stl_binary;
  } else {
    const std::optional<mesh::MeshFormat> implied = mesh::mesh_format_from_extension(o.out);
    if (!implied && !format) {
      throw usage_error("--out " + o.out + ": the extension must be .stl, .obj, .ply or .off "
                        "(or give --format)");
    }
    if (implied && format &&
        mesh::mesh_file_extension(*implied) != mesh::mesh_file_extension(*format)) {
      throw usage_error("--format " + o.format + " does not match the extension of --out " +
                        o.out + " (expected " + mesh::mesh_file_extension(*format) + ")");
    }
    if (!format) format = implied;
    check_output_path(o.out, "--out");
  }
  const Context context = make_context(o.mechanism, o.common);
  const std::string len = length_name(context.units), ang = angle_name(context.units);
  const double scale = 1.0 / geometry::metres_per(context.units.length);
  std::array<double, 3> given{};
  Eigen::Matrix3d Q;
  std::string convention = euler_name(context.euler), angle_unit = ang;
  if (o.orientation.empty()) {
    given = mesh::default_orientation_deg();
    const double deg = M_PI / 180.0;
    Q = geometry::rotation_from_euler({given[0] * deg, given[1] * deg, given[2] * deg});
    convention = "standard";
    angle_unit = "deg";
  } else {
    const OrientationInput orientation = parse_orientation(o.orientation, "--orientation", context);
    given = orientation.given;
    Q = rotation_from_angles(orientation.angles, context.euler);
  }
  mesh::SurfaceMeshOptions mo;
  if (!o.tolerance.empty()) {
    mo.tolerance =
        in_length(parse_number(o.tolerance, "--tolerance", "a length > 0 in " + len), context.units);
    if (!(mo.tolerance > 0.0)) {
      throw usage_error("--tolerance: expected a length > 0 in " + len + "; got \"" +
                        o.tolerance + "\"");
    }
  }
  mo.facet_angle_deg = parse_number(o.facet_angle, "--facet-angle", "an angle in (0, 30] deg");
  if (!(mo.facet_angle_deg > 0.0 && mo.facet_angle_deg <= 30.0)) {
    throw usage_error("--facet-angle: expected an angle in (0, 30] deg; got \"" + o.facet_angle +
                      "\"");
  }
  if (!o.facet_size.empty()) {
    mo.facet_size = in_length(
        parse_number(o.facet_size, "--facet-size", "a length > 0 in " + len), context.units);
    if (!(mo.facet_size > 0.0)) {
      throw usage_error("--facet-size: expected a length > 0 in " + len + "; got \"" +
                        o.facet_size + "\"");
    }
  }
  mo.max_triangles = mesh::kDefaultMaxTriangles;
  if (!o.max_triangles.empty()) {
    const double n = parse_number(o.max_triangles, "--max-triangles",
                                  "a whole number >= 0 (0: unlimited)");
    if (!(n >= 0.0 && n == std::floor(n) && n < 1e15)) {
      throw usage_error("--max-triangles: expected a whole number >= 0 (0: unlimited); got \"" +
                        o.max_triangles + "\"");
    }
    mo.max_triangles = static_cast<std::size_t>(n);
  }
  const bool has_box = !o.box.empty();
  loci::AxisBox user_box;
  if (has_box) {
    const std::vector<double> b =
        parse_number_list(o.box, 6, "--box", "xmin,xmax,ymin,ymax,zmin,zmax in " + len);
    for (int k = 0; k < 3; ++k) {
      user_box.min[k] = in_length(b[static_cast<std::size_t>(2 * k)], context.units);
      user_box.max[k] = in_length(b[static_cast<std::size_t>(2 * k + 1)], context.units);
      if (!(user_box.min[k] < user_box.max[k])) {
        throw usage_error("--box: expected xmin < xmax, ymin < ymax, zmin < zmax in " + len +
                          "; got \"" + o.box + "\"");
      }
    }
  }
  const std::string clip = o.clip.empty() ? (has_box ? "both" : "workspace") : o.clip;
  if (clip != "workspace" && clip != "box" && clip != "both") {
    throw usage_error("--clip: expected workspace, box or both; got \"" + o.clip + "\"");
  }
  if ((clip == "box" || clip == "both") && !has_box) {
    throw usage_error("--clip " + clip + ": needs --box xmin,xmax,ymin,ymax,zmin,zmax");
  }
  double z_floor = -std::numeric_limits<double>::infinity();
  if (o.z_floor != "none") {
    z_floor = in_length(parse_number(o.z_floor, "--z-floor", "a height in " + len + " or none"),
                        context.units);
  }
  if (clip == "box" && std::find(whats.begin(), whats.end(), "workspace") != whats.end()) {
    throw usage_error("--clip box: the workspace is always clipped to itself; use both or "
                      "workspace");
  }
  const std::string mechanism_sha = mesh::sha256_hex(read_bytes(o.mechanism));
  const bool tty = ::isatty(STDERR_FILENO) != 0;

  std::vector<Job> jobs;
  for (const std::string& what : whats) {
    Job job;
    job.request.what = what;
    job.request.Q = Q;
    if (has_box) job.request.box = user_box;
    job.request.clip = clip;
    job.request.z_floor = z_floor;
    job.request.options = mo;
    if (tty) {
      job.request.options.progress = [what](std::size_t vertices) {
        std::cerr << "\rpmloci export: meshing " << what << ": " << vertices << " vertices"
                  << std::flush;
      };
    }
    try {
      job.result = mesh::mesh_for_cad(context.mechanism, job.request);
    } catch (const mesh::MeshBudgetExceeded& e) {
      if (tty) std::cerr << "\n";
      throw runtime_failure("--what " + what + ": " + e.what() +
                            "; raise --max-triangles (0: unlimited) or the --tolerance/--facet-size");
    } catch (const mesh::CadMeshFailure& e) {
      if (tty) std::cerr << "\n";
      throw runtime_failure(e.what());
    } catch (const std::invalid_argument& e) {
      throw usage_error("--what " + what + " (with --tolerance, --facet-size, --box): " +
                        e.what());
    }
    if (tty) std::cerr << "\r" << std::string(60, ' ') << "\r";
    mesh::CadMeshInfo& info = job.info;
    info.what = what;
    info.mechanism_name = context.mechanism.name;
    info.mechanism_file = o.mechanism;
    info.mechanism_sha256 = mechanism_sha;
    info.unit = len;
    info.scale = scale;
    info.angles = given;
    info.angle_unit = angle_unit;
    info.convention = convention;
    info.tolerance = job.result.tolerance;
    const bool on_workspace = what == "workspace" || clip != "box";
    info.clip_text =
        std::string(on_workspace ? "the workspace solid (leg lengths (3.3))" : "") +
        (on_workspace ? (std::isfinite(z_floor) ? ", z >= " + fixed(z_floor * scale) + " " + len
                                                : std::string(", no floor"))
                      : std::string()) +
        (on_workspace && has_box ? ", and " : "") +
        (has_box && clip != "workspace" ? "the box " + o.box + " " + len : "");
    job.path = to_directory ? (fs::path(o.out) / mesh::cad_mesh_file_name(info, *format)).string()
                            : o.out;
    if (job.result.empty()) {
      std::cout << "pmloci export: " << what
                << ": the surface does not meet the region (no mesh written)\n";
      continue;
    }
    job.bytes = mesh::write_mesh(job.result.result.mesh, *format, scale,
                                 mesh::cad_mesh_comments(info));
    // The file as an importer reads it (float coordinates of binary STL included).
    for (const mesh::MeshCheck& c : mesh::verify_mesh_file(
             job.bytes, *format, scale, context.mechanism, job.request, job.result.tolerance)) {
      if (!c.passed) {
        throw runtime_failure("--what " + what + ": the written file would fail the check " +
                              c.name + " (" + fixed(c.value) + "); nothing written");
      }
    }
    job.sidecar = mesh::cad_mesh_sidecar(info, fs::path(job.path).filename().string(), *format,
                                         job.bytes, job.result);
    jobs.push_back(std::move(job));
  }
  for (const Job& job : jobs) {
    write_file_atomically(job.path, job.bytes);
    write_file_atomically(job.path + ".json", job.sidecar);
    const mesh::MeshQuality& q = job.result.result.quality;
    std::cout << "pmloci export: wrote " << job.path << " (" << mesh::to_string(*format) << ", "
              << len << ") and " << job.path << ".json: " << job.info.what << ", "
              << q.vertices << " vertices, " << q.triangles << " triangles, " << q.components
              << " components, " << (q.closed ? "closed" : "open") << " (" << q.border_edges
              << " border edges, " << q.border_edges_off_clip << " off the clip), manifold, "
              << "oriented, no self-intersections; min angle " << fixed(q.min_angle_deg)
              << " deg; tolerance " << fixed(job.result.tolerance * scale) << " " << len
              << ", max vertex distance " << fixed(q.max_vertex_distance * scale) << " " << len
              << ", RMS " << fixed(q.rms_vertex_distance * scale) << " " << len << "\n";
    if (job.info.what == "workspace") {
      std::cout << "pmloci export: sharp edges "
                << (job.result.result.repairs.features_dropped
                        ? "NOT protected (Mesh_3 stalled on them or the protected mesh failed a check; meshed without protection)"
                        : "protected (" + std::to_string(job.result.result.repairs.feature_vertices) +
                              " vertices on them)")
                << "\n";
    }
  }
}

}  // namespace

void add_export_command(CLI::App& app) {
  auto o = std::make_shared<ExportOptions>();
  const std::array<double, 3> d = mesh::default_orientation_deg();
  CLI::App* sub = app.add_subcommand(
      "export",
      "CAD meshes (STL, OBJ, PLY, OFF) of the Type II locus surfaces (sections 4.2.8, 4.3.5) and "
      "of the leg-length workspace boundary at a fixed orientation, clipped to the workspace "
      "solid (z >= 0 included) or to a box; each checked manifold, oriented, without "
      "self-intersections and within the tolerance as read back, with a JSON sidecar FILE.json");
  sub->add_option("mechanism", o->mechanism, "Mechanism file (JSON)")->required();
  sub->add_option("--what", o->what,
                  "locus1 (case 1: theta2, theta3 actuated), locus2 (case 2: theta1, "
                  "delta_theta3) or workspace; repeat or list (locus1,locus2) for several")
      ->required();
  sub->add_option("--orientation", o->orientation,
                  "phi,theta,psi in the angle unit (default " + fixed(d[0]) + "," + fixed(d[1]) +
                      "," + fixed(d[2]) + " deg, standard Euler angles)");
  sub->add_option("--box", o->box, "xmin,xmax,ymin,ymax,zmin,zmax in the length unit");
  sub->add_option("--clip", o->clip,
                  "workspace, box or both (default: workspace; both when --box is given)");
  sub->add_option("--tolerance", o->tolerance,
                  "Mesh tolerance in the length unit: every vertex within it of the surface "
                  "(default " + fixed(mesh::kDefaultRelativeTolerance) +
                      " x the workspace box diagonal; 1.51 mm for the prototype at the default "
                      "orientation)");
  sub->add_option("--facet-angle", o->facet_angle, "Lower bound of facet angles, deg (default 25)");
  sub->add_option("--facet-size", o->facet_size,
                  "Upper bound of facet size in the length unit (default: box diagonal / 25)");
  sub->add_option("--z-floor", o->z_floor,
                  "Floor of the workspace solid in the length unit: z >= Z (default 0, the "
                  "constraint z > 0 of (3.8)); none for the whole shell intersection. Applies to "
                  "every surface clipped to the workspace");
  sub->add_option("--max-triangles", o->max_triangles,
                  "Work budget: refuse (exit 1) meshes of more triangles (default " +
                      std::to_string(mesh::kDefaultMaxTriangles) + "; 0: unlimited)");
  sub->add_option("--format", o->format,
                  "stl (binary), stl-ascii, obj, ply, ply-binary or off (default: from the "
                  "extension of --out; stl for a directory)");
  sub->add_option("--out", o->out,
                  "Output file (.stl, .obj, .ply, .off), or a directory for several --what")
      ->required();
  add_model_options(*sub, o->common);
  sub->callback([o] { run(*o); });
}

}  // namespace pmloci::cli
