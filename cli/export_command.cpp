/// \file export_command.cpp
/// `pmloci export MECH.json --what locus1|locus2|workspace [--orientation phi,theta,psi]
/// [--box xmin,xmax,ymin,ymax,zmin,zmax] [--clip workspace|box|both] [--tolerance T]
/// --format stl|stl-ascii|obj|ply|ply-binary|off --out FILE`: a CAD mesh of a Type II locus
/// surface (thesis, sections 4.2.8 and 4.3.5) or of the leg-length workspace boundary at a fixed
/// orientation, by the CGAL mesher of geometry/exact/surface_mesh.hpp on the implicit functions of
/// loci/locus_surfaces.hpp; the workspace mesh is cut by the floor z >= --z-floor (default 0) and
/// its sharp edges are protected (Mesh_3 polyline features). Coordinates in the length unit
/// (default: the mechanism file's).

#include <cmath>
#include <iomanip>
#include <limits>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/defaults.hpp"
#include "cli/derive.hpp"
#include "cli/mesh_export.hpp"
#include "geometry/exact/mesh_io.hpp"
#include "geometry/exact/surface_mesh.hpp"
#include "loci/locus_surfaces.hpp"
#include "loci/shell_workspace.hpp"

namespace pmloci::cli {

namespace {

namespace ex = geometry::exact;

struct ExportOptions {
  std::string mechanism;
  std::string what;
  std::string orientation;  ///< empty: kOrientation
  std::string box;
  std::string clip;
  std::string tolerance;
  std::string facet_angle = "25";
  std::string facet_size;
  std::string z_floor = "0";
  std::string format;
  std::string out;
  CommonOptions common;
};

/// Default orientation (10, 30, 30) deg, standard Euler angles (Fig. 4.3).
const OrientationDefault kOrientation{{10, 30, 30}, geometry::AngleUnit::degree};
/// Default tolerance: 0.5 mm.
constexpr double kDefaultTolerance = 0.5e-3;
/// The meshing box exceeds the region's box by this fraction of its diagonal on every side.
constexpr double kBoundsMargin = 0.02;

std::string fixed(double v) {
  std::ostringstream s;
  s << std::setprecision(6) << v;
  return s.str();
}

std::string one_line(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return s;
}

void run(const ExportOptions& o) {
  // Every option is checked before any computation, so bad input never leaves a file.
  if (o.what != "locus1" && o.what != "locus2" && o.what != "workspace") {
    throw usage_error("--what: expected locus1, locus2 or workspace; got \"" + o.what + "\"");
  }
  ex::MeshFormat format{};
  try {
    format = ex::parse_mesh_format(o.format);
  } catch (const std::invalid_argument&) {
    throw usage_error("--format: expected stl, stl-ascii, obj, ply, ply-binary or off; got \"" +
                      o.format + "\"");
  }
  const Context context = make_context(o.mechanism, o.common);
  check_output_path(o.out, "--out");
  const std::string len = length_name(context.units);
  const OrientationInput orientation = parse_orientation(
      text_or_default(o.orientation, kOrientation, context), "--orientation", context);
  const Eigen::Matrix3d Q = rotation_from_angles(orientation.angles, context.euler);
  ex::SurfaceMeshOptions mo;
  mo.tolerance = o.tolerance.empty()
                     ? kDefaultTolerance
                     : in_length(parse_number(o.tolerance, "--tolerance", "a length > 0 in " + len),
                                 context.units);
  if (!(mo.tolerance > 0.0)) {
    throw usage_error("--tolerance: expected a length > 0 in " + len + "; got \"" + o.tolerance +
                      "\"");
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
  std::string clip = o.clip.empty() ? (has_box ? "both" : "workspace") : o.clip;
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
    if (!std::isfinite(z_floor)) {
      throw usage_error("--z-floor: expected a finite height in " + len + " or none; got \"" +
                        o.z_floor + "\"");
    }
  }
  if (o.what == "workspace" && clip == "box") {
    throw usage_error("--clip box: the workspace is always clipped to itself; use both or "
                      "workspace");
  }

  CadMeshRequest request;
  request.what = o.what;
  request.Q = Q;
  if (has_box) request.box = user_box;
  request.clip = clip;
  request.z_floor = z_floor;
  request.options = mo;
  const ex::SurfaceMeshResult result = mesh_for_cad(context.mechanism, request);
  const double scale = 1.0 / geometry::metres_per(context.units.length);
  const std::array<double, 3>& a = orientation.given;
  const std::vector<std::string> comments = cad_mesh_comments(
      o.what, len, mo.tolerance * scale, context.mechanism.name,
      "(" + fixed(a[0]) + ", " + fixed(a[1]) + ", " + fixed(a[2]) + ") " +
          angle_name(context.units) + ", " + euler_name(context.euler) + " Euler angles",
      clip + (has_box ? " (box " + o.box + " " + len + ")" : "") +
          (o.what == "workspace"
               ? (o.z_floor == "none" ? ", no floor" : ", z >= " + o.z_floor + " " + len)
               : ""));
  write_file_atomically(o.out, ex::write_mesh(result.mesh, format, scale, comments));
  const ex::MeshQuality& q = result.quality;
  std::cout << "pmloci export: wrote " << o.out << " (" << ex::to_string(format) << ", " << len
            << "): " << q.vertices << " vertices, " << q.triangles << " triangles, "
            << q.components << " components, " << (q.closed ? "closed" : "open") << " ("
            << q.border_edges << " border edges), " << (q.oriented ? "oriented" : "NOT oriented")
            << ", " << q.non_manifold_vertices << " non-manifold vertices, "
            << q.degenerate_faces << " degenerate faces; min angle " << fixed(q.min_angle_deg)
            << " deg (off the border " << fixed(q.min_interior_angle_deg)
            << " deg), max aspect ratio " << fixed(q.max_aspect_ratio)
            << "; tolerance " << fixed(mo.tolerance * scale) << " " << len
            << ", max vertex distance " << fixed(q.max_vertex_distance * scale) << " " << len
            << ", max centroid distance " << fixed(q.max_centroid_distance * scale) << " " << len
            << "\n";
  if (q.triangles == 0) {
    std::cout << "pmloci export: the surface does not meet the region (empty mesh)\n";
  } else if (o.what == "workspace") {
    if (result.repairs.features_dropped) {
      std::cout << "pmloci export: sharp edges NOT protected (Mesh_3 stalled on them; meshed "
                   "without protection)\n";
    } else {
      std::cout << "pmloci export: sharp edges protected (" << result.repairs.feature_vertices
                << " vertices on them)\n";
    }
  }
}

}  // namespace

ex::SurfaceMeshResult mesh_for_cad(const geometry::Mechanism& m, const CadMeshRequest& request) {
  const std::vector<loci::LegShell> shells = loci::leg_shells(m, request.Q);
  const bool use_workspace = request.clip != "box";
  const bool use_box = request.clip != "workspace" && request.box.has_value();
  // The floor cuts the workspace mesh only: the loci are clipped to the shells (clipping them
  // by the floor as well made CGAL 5.5's experimental remove_almost_degenerate_faces crash in the
  // border cleanup of the case-2 locus at (10, 10, 10) deg, 2 mm).
  const bool use_floor =
      request.what == "workspace" && use_workspace && std::isfinite(request.z_floor);
  loci::AxisBox region_box = use_workspace ? loci::shell_workspace_bounds(shells) : *request.box;
  if (use_workspace && use_box) region_box = loci::intersect_boxes(region_box, *request.box);
  if (use_floor) region_box.min.z() = std::max(region_box.min.z(), request.z_floor);
  for (int k = 0; k < 3; ++k) {
    if (!(region_box.min[k] < region_box.max[k])) return {};
  }
  const double margin = kBoundsMargin * (region_box.max - region_box.min).norm();
  const ex::MeshBounds bounds{region_box.min - Eigen::Vector3d::Constant(margin),
                              region_box.max + Eigen::Vector3d::Constant(margin)};
  std::vector<loci::ImplicitFunction> parts;
  if (use_workspace) parts.push_back(loci::shell_workspace_function(shells));
  if (use_floor) parts.push_back(loci::z_floor_function(request.z_floor));
  if (use_box) parts.push_back(loci::box_function(*request.box));
  const loci::ImplicitFunction region = loci::intersection_function(parts);
  if (request.what == "workspace") {
    ex::SurfaceMeshOptions options = request.options;
    if (request.protect_edges) {
      options.features = loci::edge_polylines(loci::shell_workspace_edges(
          shells, use_floor ? request.z_floor : -std::numeric_limits<double>::infinity(),
          use_box ? request.box : std::nullopt, kFeatureChordFraction * options.tolerance));
    }
    return ex::mesh_region_boundary(region.value, region.gradient, bounds, options);
  }
  const loci::ActuationCase c =
      request.what == "locus1" ? loci::ActuationCase::case1 : loci::ActuationCase::case2;
  if (const loci::LocusVanishing v = loci::locus_vanishing(type2_locus_for(m, c), request.Q);
      v.identically_zero) {
    throw runtime_failure("--what " + request.what + ": at this orientation det_basis vanishes "
                          "identically (derived factor " + v.reason + " = 0" +
                          (c == loci::ActuationCase::case1 && v.vanishing_factor >= 0
                               ? ": the platform attachment plane is vertical" : "") +
                          "): the whole region is Type II singular and there is no surface to mesh");
  }
  const loci::ImplicitFunction S = loci::Type2Surface(m, c, request.Q).function();
  return ex::mesh_zero_set(S.value, S.gradient, region.value, region.gradient, bounds,
                           request.options);
}

std::vector<std::string> cad_mesh_comments(const std::string& what, const std::string& unit,
                                           double tolerance_in_unit,
                                           const std::string& mechanism_name,
                                           const std::string& orientation_text,
                                           const std::string& clip_text) {
  const std::string what_text =
      what == "workspace" ? "leg-length workspace boundary (3.3)"
      : what == "locus1"  ? "Type II locus, case 1 (theta_i2, theta_i3 actuated)"
                          : "Type II locus, case 2 (theta_i1, dtheta_i3 actuated)";
  return {"units: " + unit,
          "tolerance: " + fixed(tolerance_in_unit) + " " + unit,
          "pmloci " PMLOCI_VERSION " export: " + what_text,
          "mechanism: " + one_line(mechanism_name),
          "orientation (phi, theta, psi) = " + one_line(orientation_text),
          "clip: " + one_line(clip_text)};
}

void add_export_command(CLI::App& app) {
  auto o = std::make_shared<ExportOptions>();
  CLI::App* sub = app.add_subcommand(
      "export",
      "CAD mesh (STL, OBJ, PLY, OFF) of a Type II locus surface (sections 4.2.8, 4.3.5) or of "
      "the leg-length workspace boundary at a fixed orientation, clipped to the workspace or "
      "to a box; CGAL Mesh_3 with the stated tolerance, checked manifold and oriented");
  sub->add_option("mechanism", o->mechanism, "Mechanism file (JSON)")->required();
  sub->add_option("--what", o->what,
                  "locus1 (case 1: theta2, theta3 actuated), locus2 (case 2: theta1, "
                  "delta_theta3) or workspace")
      ->required();
  sub->add_option("--orientation", o->orientation,
                  "phi,theta,psi in the angle unit (default " + describe(kOrientation) + ")");
  sub->add_option("--box", o->box, "xmin,xmax,ymin,ymax,zmin,zmax in the length unit");
  sub->add_option("--clip", o->clip,
                  "workspace, box or both (default: workspace; both when --box is given)");
  sub->add_option("--tolerance", o->tolerance,
                  "Mesh tolerance in the length unit (Mesh_3 facet_distance; default 0.5 mm)");
  sub->add_option("--facet-angle", o->facet_angle, "Lower bound of facet angles, deg (default 25)");
  sub->add_option("--facet-size", o->facet_size,
                  "Upper bound of facet size in the length unit (default: box diagonal / 25)");
  sub->add_option("--z-floor", o->z_floor,
                  "Floor of the workspace mesh (--what workspace) in the length unit: it is cut "
                  "by z >= Z (default 0, the constraint z > 0 of (3.8)); none for the whole "
                  "shell intersection. Loci are clipped to the shells only");
  sub->add_option("--format", o->format, "stl (binary), stl-ascii, obj, ply, ply-binary or off")
      ->required();
  sub->add_option("--out", o->out, "Output file")->required();
  add_model_options(*sub, o->common);
  sub->callback([o] { run(*o); });
}

}  // namespace pmloci::cli
