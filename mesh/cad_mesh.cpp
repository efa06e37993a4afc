#include "mesh/cad_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iomanip>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "geometry/check.hpp"
#include "geometry/exact/type2_predicate.hpp"
#include "geometry/pose.hpp"
#include "loci/shell_workspace.hpp"

namespace pmloci::mesh {

namespace {

/// The meshing box exceeds the region's box by this fraction of its diagonal on every side.
constexpr double kBoundsMargin = 0.02;

std::string number_text(double v) {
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

loci::ActuationCase case_of(const std::string& what) {
  return what == "locus1" ? loci::ActuationCase::case1 : loci::ActuationCase::case2;
}

bool clips_to_workspace(const CadMeshRequest& r) { return r.what == "workspace" || r.clip != "box"; }

}  // namespace

std::array<double, 3> default_orientation_deg() { return {10.0, 30.0, 30.0}; }

double default_tolerance(const loci::AxisBox& b) {
  return kDefaultRelativeTolerance * (b.max - b.min).norm();
}

CadRegion cad_region(const geometry::Mechanism& m, const CadMeshRequest& request) {
  PMLOCI_CHECK_ARG(request.what == "locus1" || request.what == "locus2" ||
                       request.what == "workspace",
                   "CAD mesh: what must be locus1, locus2 or workspace, got \"" << request.what
                                                                                 << "\"");
  PMLOCI_CHECK_ARG(request.clip == "workspace" || request.clip == "box" || request.clip == "both",
                   "CAD mesh: clip must be workspace, box or both, got \"" << request.clip << "\"");
  PMLOCI_CHECK_ARG(request.clip == "workspace" || request.box.has_value(),
                   "CAD mesh: clip " << request.clip << " needs a box");
  const std::vector<loci::LegShell> shells = loci::leg_shells(m, request.Q);
  const bool use_workspace = clips_to_workspace(request);
  const bool use_box = request.clip != "workspace" && request.box.has_value();
  const bool use_floor = use_workspace && std::isfinite(request.z_floor);
  loci::AxisBox region_box = use_workspace ? loci::shell_workspace_bounds(shells) : *request.box;
  if (use_workspace && use_box) region_box = loci::intersect_boxes(region_box, *request.box);
  if (use_floor) region_box.min.z() = std::max(region_box.min.z(), request.z_floor);
  CadRegion region;
  for (int k = 0; k < 3; ++k) {
    if (!(region_box.min[k] < region_box.max[k])) {
      region.empty = true;
      return region;
    }
  }
  const double margin = kBoundsMargin * (region_box.max - region_box.min).norm();
  region.bounds = {region_box.min - Eigen::Vector3d::Constant(margin),
                   region_box.max + Eigen::Vector3d::Constant(margin)};
  std::vector<loci::ImplicitFunction> parts;
  if (use_workspace) parts.push_back(loci::shell_workspace_function(shells));
  if (use_floor) parts.push_back(loci::z_floor_function(request.z_floor));
  if (use_box) parts.push_back(loci::box_function(*request.box));
  region.function = loci::intersection_function(parts);
  return region;
}

IdenticalSingularity identically_singular(const geometry::Mechanism& m, loci::ActuationCase c,
                                          const Eigen::Matrix3d& Q) {
  geometry::Mechanism copy = m;
  geometry::set_actuation(copy, c == loci::ActuationCase::case1
                                    ? std::vector<geometry::Joint>{geometry::Joint::theta2,
                                                                   geometry::Joint::theta3}
                                    : std::vector<geometry::Joint>{geometry::Joint::theta1,
                                                                   geometry::Joint::delta_theta3});
  const geometry::exact::Type2Predicate predicate(copy);
  const loci::Type2Surface surface(m, c, Q);
  // 7 distinct values per coordinate, spread over the size of the mechanism (any distinct
  // values do; powers of two keep the exact numbers short).
  double size = 0.0;
  for (const geometry::Leg& leg : m.legs) size = std::max(size, leg.base.norm() + leg.l2 + leg.l5);
  if (!(size > 0.0)) size = 1.0;
  const double step = std::ldexp(1.0, static_cast<int>(std::floor(std::log2(size))) - 2);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 7; ++j)
      for (int k = 0; k < 7; ++k) {
        points.emplace_back(step * (i - 3) + step / 8, step * (j - 3) + step / 16,
                            step * (k + 1) + step / 32);
      }
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Matrix<double, 6, 6> M = surface.basis_matrix(p);
    double hadamard = 1.0;
    for (int r = 0; r < 6; ++r) hadamard *= M.row(r).norm();
    if (std::abs(surface.value(p)) > kNumericallyZero * hadamard) {
      return IdenticalSingularity::not_identically_zero;
    }
  }
  for (const Eigen::Vector3d& p : points) {
    geometry::Pose pose;
    pose.p = p;
    pose.Q = Q;
    const std::optional<int> filtered = predicate.filtered_sign_det_basis(pose);
    if ((filtered && *filtered != 0) || predicate.exact_sign_det_basis(pose) != 0) {
      return IdenticalSingularity::undecided;
    }
  }
  return IdenticalSingularity::identically_zero;
}

loci::ImplicitFunction cad_surface_function(const geometry::Mechanism& m,
                                            const CadMeshRequest& request) {
  if (request.what == "workspace") return cad_region(m, request).function;
  return loci::Type2Surface(m, case_of(request.what), request.Q).function();
}

CadMesh mesh_for_cad(const geometry::Mechanism& m, const CadMeshRequest& request) {
  const CadRegion region = cad_region(m, request);
  CadMesh out;
  SurfaceMeshOptions options = request.options;
  const std::vector<loci::LegShell> shells = loci::leg_shells(m, request.Q);
  if (!(options.tolerance > 0.0)) {
    options.tolerance = default_tolerance(loci::shell_workspace_bounds(shells));
  }
  out.tolerance = options.tolerance;
  if (region.empty) return out;
  const bool closed = request.what == "workspace";
  if (closed) {
    if (request.protect_edges) {
      const bool use_box = request.clip != "workspace" && request.box.has_value();
      options.features = loci::edge_polylines(loci::shell_workspace_edges(
          shells, std::isfinite(request.z_floor) ? request.z_floor
                                                 : -std::numeric_limits<double>::infinity(),
          use_box ? request.box : std::nullopt, kFeatureChordFraction * options.tolerance));
    }
    out.result = mesh_region_boundary(region.function.value, region.function.gradient,
                                      region.bounds, options);
  } else {
    const loci::ActuationCase c = case_of(request.what);
    const IdenticalSingularity singular = identically_singular(m, c, request.Q);
    const std::string det = "det of the case-" + std::to_string(static_cast<int>(c)) +
                            " actuated lines (Pluecker basis, (4.10))";
    if (singular == IdenticalSingularity::identically_zero) {
      throw CadMeshFailure(request.what + ": " + det +
                           " vanishes identically at this orientation (proven by exact "
                           "evaluation): every position is Type II singular, there is no "
                           "surface to mesh");
    }
    if (singular == IdenticalSingularity::undecided) {
      throw CadMeshFailure(
          request.what + ": " + det + " vanishes identically at this orientation up to the "
          "precision of the mechanism's data (|det| < " + number_text(kNumericallyZero) +
          " x its Hadamard bound everywhere; exactly zero or not: undecided): every position "
          "is Type II singular or nearly so; its zero set would be rounding noise, not meshed");
    }
    const loci::ImplicitFunction S = loci::Type2Surface(m, c, request.Q).function();
    out.result = mesh_zero_set(S.value, S.gradient, region.function.value,
                               region.function.gradient, region.bounds, options);
  }
  out.checks = mesh_checks(out.result.quality, options.tolerance, closed);
  if (out.empty()) return out;
  for (const MeshCheck& check : out.checks) {
    if (!check.passed) {
      throw CadMeshDefective(request.what + ": the mesh fails its check " + check.name + " (" +
                             number_text(check.value) + ")");
    }
  }
  return out;
}

std::vector<MeshCheck> verify_mesh_file(const std::string& bytes, MeshFormat format, double scale,
                                        const geometry::Mechanism& m,
                                        const CadMeshRequest& request, double tolerance) {
  TriangleMesh back = read_mesh_bytes(bytes, format);
  for (Eigen::Vector3d& p : back.vertices) p /= scale;
  const loci::ImplicitFunction S = cad_surface_function(m, request);
  const bool closed = request.what == "workspace";
  const CadRegion region = cad_region(m, request);
  const MeshQuality q = check_mesh(back, S.value, S.gradient,
                                   closed ? ScalarField() : region.function.value,
                                   closed ? GradientField() : region.function.gradient,
                                   tolerance, closed);
  return mesh_checks(q, tolerance, closed);
}

std::string what_description(const std::string& what) {
  return what == "workspace" ? "leg-length workspace boundary (3.3)"
         : what == "locus1"  ? "Type II locus, case 1 (theta_i2, theta_i3 actuated)"
                             : "Type II locus, case 2 (theta_i1, dtheta_i3 actuated)";
}

std::vector<std::string> cad_mesh_comments(const CadMeshInfo& in) {
  const std::string tol = number_text(in.tolerance * in.scale) + " " + in.unit;
  const std::string angles = number_text(in.angles[0]) + "," + number_text(in.angles[1]) + "," +
                             number_text(in.angles[2]) + " " + in.angle_unit;
  const std::string short_what = in.what == "workspace" ? "workspace" : in.what == "locus1"
                                     ? "TypeII locus case1"
                                     : "TypeII locus case2";
  return {
      "pmloci " + short_what + " units " + in.unit + " tol " + tol + " orient " + angles,
      "pmloci " PMLOCI_VERSION " export: " + what_description(in.what),
      "mechanism: " + one_line(in.mechanism_name) + " (" + one_line(in.mechanism_file) + ")",
      "orientation (phi, theta, psi) = (" + angles + "), " + in.convention +
          (in.convention == "modified" ? " Euler angles (3.17)" : " Euler angles (1.1)"),
      "units: " + in.unit + "; frame: the base frame, origin at the base centre O, z up",
      in.what == "workspace"
          ? std::string("the solid of the positions of the platform centre C reachable with the "
                        "leg lengths of (3.3) at this orientation")
          : std::string("a locus is the set of positions of the platform centre C at this fixed "
                        "orientation where the actuated lines are dependent"),
      "clip: " + one_line(in.clip_text),
      "tolerance: " + tol + " (every vertex within it of the surface, bracketed root)"};
}

std::string cad_mesh_file_name(const CadMeshInfo& in, MeshFormat format) {
  std::string stem = in.mechanism_file;
  const std::size_t slash = stem.find_last_of('/');
  if (slash != std::string::npos) stem = stem.substr(slash + 1);
  const std::size_t dot = stem.rfind('.');
  if (dot != std::string::npos && dot > 0) stem = stem.substr(0, dot);
  if (stem.empty()) stem = "mechanism";
  const std::string what = in.what == "locus1"   ? "locus1_case1"
                           : in.what == "locus2" ? "locus2_case2"
                                                 : "workspace";
  auto angle = [](double a) {
    std::string s = number_text(a);
    std::replace(s.begin(), s.end(), '-', 'm');
    return s;
  };
  return what + "_" + stem + "_" + angle(in.angles[0]) + "_" + angle(in.angles[1]) + "_" +
         angle(in.angles[2]) + in.angle_unit + "_tol" + number_text(in.tolerance * in.scale) +
         in.unit + mesh_file_extension(format);
}

std::string cad_mesh_sidecar(const CadMeshInfo& in, const std::string& file_name,
                             MeshFormat format, const std::string& bytes, const CadMesh& mesh) {
  using Json = nlohmann::ordered_json;
  const MeshQuality& q = mesh.result.quality;
  const MeshRepairs& r = mesh.result.repairs;
  Json checks = Json::array();
  for (const MeshCheck& c : mesh.checks) {
    const bool length = c.name == "max_vertex_distance";
    checks.push_back({{"name", c.name},
                      {"value", length ? c.value * in.scale : c.value},
                      {"unit", length ? in.unit : "1"},
                      {"passed", c.passed}});
  }
  Json j;
  j["format"] = "pmloci-mesh-sidecar/1";
  j["pmloci_version"] = PMLOCI_VERSION;
  j["file"] = {{"name", file_name}, {"format", to_string(format)}, {"sha256", sha256_hex(bytes)},
               {"bytes", bytes.size()}};
  j["mechanism"] = {{"name", in.mechanism_name},
                    {"file", in.mechanism_file},
                    {"sha256", in.mechanism_sha256}};
  j["what"] = in.what;
  j["description"] = what_description(in.what);
  if (in.what != "workspace") j["case"] = in.what == "locus1" ? 1 : 2;
  j["orientation"] = {{"phi", in.angles[0]},
                      {"theta", in.angles[1]},
                      {"psi", in.angles[2]},
                      {"unit", in.angle_unit},
                      {"convention", in.convention == "modified"
                                         ? "modified Euler angles (3.17): Q = Rz(phi) Ry(theta) "
                                           "Rz(psi - phi)"
                                         : "standard Euler angles (1.1): Q = Rz(phi) Rx(theta) "
                                           "Ry(psi)"}};
  j["units"] = {{"length", in.unit}};
  j["frame"] = "base frame: origin at the base centre O, z up (normal to the base plane)";
  j["meaning"] = in.what == "workspace"
                     ? "boundary of the set of positions of the platform centre C reachable at "
                       "this orientation (leg lengths (3.3)), cut by the floor"
                     : "set of positions of the platform centre C at this fixed orientation where "
                       "the actuated lines are linearly dependent (det of their Pluecker basis = 0)";
  j["tolerance"] = {{"value", mesh.tolerance * in.scale}, {"unit", in.unit},
                    {"meaning", "every vertex lies within it of the surface: a sign change of "
                                "the implicit function on the vertex's normal line"}};
  j["clip"] = in.clip_text;
  j["counts"] = {{"vertices", q.vertices},
                 {"triangles", q.triangles},
                 {"components", q.components},
                 {"border_edges", q.border_edges},
                 {"border_edges_off_clip", q.border_edges_off_clip},
                 {"closed", q.closed}};
  j["measures"] = {{"max_vertex_distance", q.max_vertex_distance * in.scale},
                   {"rms_vertex_distance", q.rms_vertex_distance * in.scale},
                   {"min_angle_deg", q.min_angle_deg},
                   {"min_interior_angle_deg", q.min_interior_angle_deg},
                   {"max_aspect_ratio", q.max_aspect_ratio},
                   {"area", q.area * in.scale * in.scale},
                   {"volume", q.volume * in.scale * in.scale * in.scale},
                   {"length_unit", in.unit}};
  j["checks"] = checks;
  j["repairs"] = {{"welded_points", r.welded_points},
                  {"degenerate_removed", r.degenerate_removed},
                  {"duplicate_removed", r.duplicate_removed},
                  {"singular_faces_removed", r.singular_faces_removed},
                  {"self_intersecting_removed", r.self_intersecting_removed},
                  {"small_components_removed", r.small_components_removed},
                  {"unbracketed_faces_removed", r.unbracketed_faces_removed},
                  {"bisected_vertices", r.bisected_vertices},
                  {"curve_projected", r.curve_projected},
                  {"feature_vertices", r.feature_vertices},
                  {"features_dropped", r.features_dropped}};
  j["singular_points"] =
      "where the surface is singular (sheets that cross or touch, pinch points), the faces "
      "there are removed: the surface is cut open; border_edges_off_clip counts those borders";
  return j.dump(2) + "\n";
}

std::string sha256_hex(const std::string& bytes) {
  static const std::uint32_t k[64] = {
      0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4,
      0xab1c5ed5, 0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe,
      0x9bdc06a7, 0xc19bf174, 0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f,
      0x4a7484aa, 0x5cb0a9dc, 0x76f988da, 0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7,
      0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967, 0x27b70a85, 0x2e1b2138, 0x4d2c6dfc,
      0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85, 0xa2bfe8a1, 0xa81a664b,
      0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070, 0x19a4c116,
      0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
      0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7,
      0xc67178f2};
  std::uint32_t h[8] = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                        0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
  std::string msg = bytes;
  const std::uint64_t bits = static_cast<std::uint64_t>(bytes.size()) * 8;
  msg.push_back(static_cast<char>(0x80));
  while (msg.size() % 64 != 56) msg.push_back('\0');
  for (int i = 7; i >= 0; --i) msg.push_back(static_cast<char>((bits >> (8 * i)) & 0xFF));
  auto rotr = [](std::uint32_t x, int n) { return (x >> n) | (x << (32 - n)); };
  for (std::size_t off = 0; off < msg.size(); off += 64) {
    std::uint32_t w[64];
    for (int i = 0; i < 16; ++i) {
      w[i] = 0;
      for (int b = 0; b < 4; ++b) {
        w[i] = (w[i] << 8) | static_cast<unsigned char>(msg[off + static_cast<std::size_t>(4 * i + b)]);
      }
    }
    for (int i = 16; i < 64; ++i) {
      const std::uint32_t s0 = rotr(w[i - 15], 7) ^ rotr(w[i - 15], 18) ^ (w[i - 15] >> 3);
      const std::uint32_t s1 = rotr(w[i - 2], 17) ^ rotr(w[i - 2], 19) ^ (w[i - 2] >> 10);
      w[i] = w[i - 16] + s0 + w[i - 7] + s1;
    }
    std::uint32_t a = h[0], b = h[1], c = h[2], d = h[3], e = h[4], f = h[5], g = h[6], hh = h[7];
    for (int i = 0; i < 64; ++i) {
      const std::uint32_t S1 = rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25);
      const std::uint32_t ch = (e & f) ^ (~e & g);
      const std::uint32_t t1 = hh + S1 + ch + k[i] + w[i];
      const std::uint32_t S0 = rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22);
      const std::uint32_t maj = (a & b) ^ (a & c) ^ (b & c);
      const std::uint32_t t2 = S0 + maj;
      hh = g;
      g = f;
      f = e;
      e = d + t1;
      d = c;
      c = b;
      b = a;
      a = t1 + t2;
    }
    h[0] += a; h[1] += b; h[2] += c; h[3] += d; h[4] += e; h[5] += f; h[6] += g; h[7] += hh;
  }
  std::ostringstream s;
  for (std::uint32_t x : h) s << std::hex << std::setw(8) << std::setfill('0') << x;
  return s.str();
}

}  // namespace pmloci::mesh
