/// \file sections_command.cpp
/// `pmloci sections MECH.json --case 1|2 [--orientation phi,theta,psi] [--nx N --ny N --nz N]
/// [--box x0,x1,y0,y1,z0,z1] [--loci FILE.loci.json] --out FILE.csv|FILE.json [--type-map FILE.csv]
/// [--pose x,y,z [--region-n N]]`: z-sections of the Type II locus (loci/type2_sections.hpp,
/// thesis 4.3.5, Figs. 4.6, 4.9), the conic type map (case 1) and the singularity-free region
/// around a position (loci/singularity_free_region.hpp).

#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/defaults.hpp"
#include "loci/shell_workspace.hpp"
#include "loci/singularity_free_region.hpp"
#include "loci/locus_table_file.hpp"
#include "loci/type2_locus.hpp"
#include "loci/type2_sections.hpp"

namespace pmloci::cli {

namespace {

struct SectionsOptions {
  std::string mechanism;
  std::string actuation_case;
  std::string orientation;  ///< empty: kOrientation
  int nx = 160, ny = 200, nz = 100;
  std::string box;
  std::string loci;
  std::string out;
  std::string type_map;
  std::string type_map_angles = "theta,psi";
  std::string type_map_range;  ///< empty: -60 deg, 60 deg, 25 values
  std::string pose;
  int region_n = 48;
  int conic_samples = 720;
  CommonOptions common;
};

/// Default orientation (10, 10, 10) deg, standard Euler angles (Fig. 4.8 (a)).
const OrientationDefault kOrientation{{10, 10, 10}, geometry::AngleUnit::degree};

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

int angle_index(const std::string& name) {
  if (name == "phi") return 0;
  if (name == "theta") return 1;
  if (name == "psi") return 2;
  throw usage_error("--type-map-angles: expected two distinct names among phi, theta, psi (e.g. "
                    "\"theta,psi\"), got \"" + name + "\"");
}

void run(const SectionsOptions& o) {
  const Context context = make_context(o.mechanism, o.common);
  const geometry::Units& u = context.units;
  const std::string len = length_name(u), ang = angle_name(u);
  const geometry::Mechanism& m = context.mechanism;
  if (o.actuation_case != "1" && o.actuation_case != "2") {
    throw usage_error("--case: expected 1 (theta_i2, theta_i3 actuated) or 2 (theta_i1, "
                      "delta_theta_i3 actuated), got \"" + o.actuation_case + "\"");
  }
  const loci::ActuationCase c =
      o.actuation_case == "1" ? loci::ActuationCase::case1 : loci::ActuationCase::case2;
  if (o.out.empty()) throw usage_error("--out: expected an output file FILE.csv or FILE.json");
  const bool json_out = ends_with(o.out, ".json");
  if (!json_out && !ends_with(o.out, ".csv")) {
    throw usage_error("--out: expected a file name ending in .csv or .json, got \"" + o.out + "\"");
  }
  check_output_path(o.out, "--out");
  if (!o.type_map.empty()) {
    if (!ends_with(o.type_map, ".csv")) {
      throw usage_error("--type-map: expected a file name ending in .csv, got \"" + o.type_map + "\"");
    }
    check_output_path(o.type_map, "--type-map");
    if (c != loci::ActuationCase::case1) {
      throw usage_error("--type-map: the conic type map is of case 1 (the 5a conic); use --case 1");
    }
  }
  for (const auto& [value, name] : {std::pair{o.nx, "--nx"}, {o.ny, "--ny"}, {o.nz, "--nz"}}) {
    if (value < 2 || value > 4000) {
      throw usage_error(std::string(name) + ": expected an integer in [2, 4000], got " +
                        std::to_string(value));
    }
  }
  if (o.region_n < 2 || o.region_n > 256) {
    throw usage_error("--region-n: expected an integer in [2, 256], got " + std::to_string(o.region_n));
  }
  if (o.conic_samples < 16 || o.conic_samples > 100000) {
    throw usage_error("--conic-samples: expected an integer in [16, 100000]");
  }
  const OrientationInput orientation = parse_orientation(
      text_or_default(o.orientation, kOrientation, context), "--orientation", context);
  const Eigen::Matrix3d Q = rotation_from_angles(orientation.angles, context.euler);

  // The locus: the family kernels or a derived table.
  loci::Type2Locus locus;
  if (!o.loci.empty()) {
    loci::LocusTableFile table;
    try {
      table = loci::read_locus_table_file(o.loci, c);
    } catch (const geometry::InputFileError& e) {
      throw usage_error(std::string("--loci: ") + e.what());
    }
    check_locus_table_mechanism(table, o.loci, "--loci", context);
    locus = loci::Type2Locus::from_table(table.table);
  } else if (!m.family) {
    throw usage_error("--loci: mechanism \"" + m.name +
                      "\" is not of the equilateral family; derive its loci with `pmloci derive " +
                      o.mechanism + " --out DIR` and pass --loci DIR/<name>.loci.json");
  } else {
    locus = loci::Type2Locus::family(m, c);
  }

  const std::vector<loci::LegShell> shells = loci::leg_shells(m, Q);
  loci::SectionGrid grid;
  grid.nx = o.nx;
  grid.ny = o.ny;
  grid.nz = o.nz;
  if (o.box.empty()) {
    grid.box = loci::shell_bounding_box(shells, 0.0);
    if (!(grid.box.lo.array() < grid.box.hi.array()).all()) {
      throw runtime_failure("the leg-length workspace at this orientation is empty (no box); give --box");
    }
  } else {
    const std::vector<double> b = parse_number_list(o.box, 6, "--box", "x0,x1,y0,y1,z0,z1 in " + len);
    grid.box.lo = Eigen::Vector3d(in_length(b[0], u), in_length(b[2], u), in_length(b[4], u));
    grid.box.hi = Eigen::Vector3d(in_length(b[1], u), in_length(b[3], u), in_length(b[5], u));
    if (!(grid.box.lo.array() < grid.box.hi.array()).all()) {
      throw usage_error("--box: expected x0 < x1, y0 < y1, z0 < z1 (x0,x1,y0,y1,z0,z1 in " + len +
                        "), got \"" + o.box + "\"");
    }
  }
  const loci::Membership inside = loci::shell_membership(shells);
  const loci::Type2Sections sec = loci::type2_sections(locus, Q, grid, inside);

  // Optional: the singularity-free region around --pose.
  Json region;
  if (!o.pose.empty()) {
    const std::vector<double> p = parse_number_list(o.pose, 3, "--pose", "x,y,z in " + len);
    const Eigen::Vector3d seed(in_length(p[0], u), in_length(p[1], u), in_length(p[2], u));
    if (!((seed.array() >= grid.box.lo.array()).all() && (seed.array() <= grid.box.hi.array()).all())) {
      throw usage_error("--pose: the position must lie in the box of the sections");
    }
    loci::VoxelGrid vg;
    vg.box = grid.box;
    vg.n = {o.region_n, o.region_n, o.region_n};
    const loci::RegionConvergence rc =
        loci::singularity_free_region_convergence(sec.locus, seed, vg, inside);
    const double f3 = std::pow(out_length(1.0, u), 3);
    region = {{"pose", {{"x", p[0]}, {"y", p[1]}, {"z", p[2]}}},
              {"seed_valid", rc.coarse.seed_valid && rc.fine.seed_valid},
              {"reason", rc.coarse.seed_valid ? rc.fine.reason : rc.coarse.reason},
              {"sign_det_J", rc.fine.sign},
              {"volume_unit", unit_power(len, 3)},
              {"coarse", {{"n", o.region_n}, {"volume", rc.coarse.volume * f3},
                          {"workspace_volume", rc.coarse.workspace_volume * f3},
                          {"sliver_edges", rc.coarse.sliver_edges}}},
              {"fine", {{"n", 2 * o.region_n}, {"volume", rc.fine.volume * f3},
                        {"workspace_volume", rc.fine.workspace_volume * f3},
                        {"sliver_edges", rc.fine.sliver_edges}}},
              {"difference", rc.difference * f3}};
    std::cout << "pmloci sections: singularity-free region around (" << o.pose << ") " << len
              << ": ";
    if (rc.coarse.seed_valid && rc.fine.seed_valid) {
      std::cout << rc.fine.volume * f3 << " " << unit_power(len, 3) << " at " << 2 * o.region_n
                << "^3 voxels (" << rc.coarse.volume * f3 << " at " << o.region_n
                << "^3, difference " << rc.difference * f3 << "); workspace "
                << rc.fine.workspace_volume * f3 << "\n";
    } else {
      std::cout << "none: " << region["reason"].get<std::string>() << "\n";
    }
  }

  // Optional: the conic type map.
  if (!o.type_map.empty()) {
    const std::vector<std::string> names = split(o.type_map_angles, ',');
    if (names.size() != 2) {
      throw usage_error("--type-map-angles: expected two names among phi, theta, psi, got \"" +
                        o.type_map_angles + "\"");
    }
    const std::array<int, 2> varied{angle_index(names[0]), angle_index(names[1])};
    if (varied[0] == varied[1]) throw usage_error("--type-map-angles: expected two distinct names");
    const std::string range =
        !o.type_map_range.empty()                    ? o.type_map_range
        : u.angle == geometry::AngleUnit::degree ? std::string("-60,60,25")
                                                 : csv_number(-M_PI / 3) + "," + csv_number(M_PI / 3) + ",25";
    const std::vector<double> r =
        parse_number_list(range, 3, "--type-map-range", "min,max,count in " + ang);
    const int n = static_cast<int>(r[2]);
    if (!(r[0] < r[1]) || r[2] != n || n < 2 || n > 2001) {
      throw usage_error("--type-map-range: expected min < max and an integer count in [2, 2001], "
                        "got \"" + range + "\"");
    }
    std::vector<double> values;
    for (int i = 0; i < n; ++i) values.push_back(in_angle(r[0] + (r[1] - r[0]) * i / (n - 1), u));
    const loci::ConicTypeMap map =
        loci::conic_type_map(locus, varied, orientation.angles, values, values);
    write_file_atomically(o.type_map, map.csv(ang == "deg"));
  }

  const double lf = out_length(1.0, u);
  if (!json_out) {
    write_file_atomically(o.out, loci::sections_csv(sec, lf, len));
  } else {
    Json j = json_header("sections", context);
    j["case"] = static_cast<int>(c);
    j["orientation"] = {{"phi", orientation.given[0]}, {"theta", orientation.given[1]},
                        {"psi", orientation.given[2]}};
    j["grid"] = {{"nx", o.nx}, {"ny", o.ny}, {"nz", o.nz},
                 {"box", {grid.box.lo.x() * lf, grid.box.hi.x() * lf, grid.box.lo.y() * lf,
                          grid.box.hi.y() * lf, grid.box.lo.z() * lf, grid.box.hi.z() * lf}}};
    j["workspace"] = "leg-length workspace (spherical shells of (3.3))";
    j["locus"] = o.loci.empty() ? "generated family kernels" : o.loci;
    j["depends_on_z"] = sec.locus.depends_on_z(loci::kCoefficientRelativeTolerance);
    j["lines"] = sec.lines;
    j["roots_in_box"] = sec.roots_in_box;
    j["zero_lines"] = sec.zero_lines;
    j["platform_vertical"] = sec.platform_vertical;
    Json planes = Json::array();
    for (int k = 0; k < grid.nz; ++k) {
      Json pts = Json::array();
      for (std::size_t t = sec.plane_begin[static_cast<std::size_t>(k)];
           t < sec.plane_begin[static_cast<std::size_t>(k) + 1]; ++t) {
        const loci::SectionPoint& p = sec.points[t];
        pts.push_back({p.p.x() * lf, p.p.y() * lf, loci::to_string(p.line)});
      }
      Json plane = {{"z", grid.z(k) * lf}, {"points", pts}};
      if (c == loci::ActuationCase::case1 && m.family) {
        const loci::Conic5a conic = loci::conic_5a(m, Q);
        Json lines = Json::array();
        for (const loci::ConicPolyline& l :
             loci::conic_section_polylines(conic, grid.z(k), grid.box, inside, o.conic_samples)) {
          Json line = Json::array();
          for (const Eigen::Vector2d& q : l.points) line.push_back({q.x() * lf, q.y() * lf});
          lines.push_back(line);
        }
        plane["conic_polylines"] = lines;
      }
      planes.push_back(plane);
    }
    if (c == loci::ActuationCase::case1 && m.family) {
      const loci::Conic5a conic = loci::conic_5a(m, Q);
      j["conic"] = {{"type", conic.type}, {"delta_normalised", conic.delta_normalised},
                    {"delta", conic.delta}};
    }
    j["planes"] = planes;
    if (!o.pose.empty()) j["region"] = region;
    write_file_atomically(o.out, j.dump(1) + "\n");
  }
  std::cout << "pmloci sections: case " << static_cast<int>(c) << ", " << sec.lines << " lines, "
            << sec.roots_in_box << " roots in the box, " << sec.points.size()
            << " in the workspace; wrote " << o.out;
  if (!o.type_map.empty()) std::cout << ", " << o.type_map;
  std::cout << "\n";
  if (sec.platform_vertical) {
    std::cout << "pmloci sections: the platform plane is vertical (Q_zz = 0): every position is "
                 "Type II singular; the points are those of the conic factor\n";
  }
}

}  // namespace

void add_sections_command(CLI::App& app) {
  auto o = std::make_shared<SectionsOptions>();
  CLI::App* sub = app.add_subcommand(
      "sections",
      "z-sections of the Type II locus at one orientation (thesis 4.3.5, Figs. 4.6, 4.9): the "
      "real roots along every x- and y-line of an nx x ny x nz grid inside the leg-length "
      "workspace; optionally the conic type map (case 1) and the singularity-free region volume "
      "around --pose");
  sub->add_option("mechanism", o->mechanism, "Mechanism file (JSON)")->required();
  sub->add_option("--case", o->actuation_case,
                  "Actuation case: 1 (theta_i2, theta_i3) or 2 (theta_i1, delta_theta_i3)")
      ->required();
  sub->add_option("--orientation", o->orientation,
                  "phi,theta,psi in the angle unit (default " + describe(kOrientation) + ", Fig. 4.8 (a))");
  sub->add_option("--nx", o->nx, "x-values of the grid (default 160)");
  sub->add_option("--ny", o->ny, "y-values of the grid (default 200)");
  sub->add_option("--nz", o->nz, "z-planes (default 100)");
  sub->add_option("--box", o->box,
                  "x0,x1,y0,y1,z0,z1 in the length unit (default: the bounding box of the "
                  "outer spheres, z >= 0)");
  sub->add_option("--loci", o->loci,
                  "Locus table of `pmloci derive` (DIR/<name>.loci.json); required for mechanisms "
                  "outside the equilateral family");
  sub->add_option("--out", o->out,
                  "Output file: .csv (the section points) or .json (points, conic polylines of "
                  "case 1, region)")
      ->required();
  sub->add_option("--type-map", o->type_map,
                  "Also write the conic type map (case 1) to this .csv file");
  sub->add_option("--type-map-angles", o->type_map_angles,
                  "The two varied angles of the type map (default theta,psi; the third is taken "
                  "from --orientation)");
  sub->add_option("--type-map-range", o->type_map_range,
                  "min,max,count of both varied angles, angle unit (default -60 deg, 60 deg, 25)");
  sub->add_option("--pose", o->pose,
                  "x,y,z in the length unit: report the singularity-free region around it "
                  "(volume at --region-n and twice it)");
  sub->add_option("--region-n", o->region_n, "Voxels per axis of the coarse region grid (default 48)");
  sub->add_option("--conic-samples", o->conic_samples,
                  "Samples per conic branch in the JSON polylines (default 720)");
  add_model_options(*sub, o->common);
  sub->callback([o] { run(*o); });
}

}  // namespace pmloci::cli
