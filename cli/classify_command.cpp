/// \file classify_command.cpp
/// `pmloci classify`: exact Grassmann classification of the actuated lines at one pose (thesis,
/// sections 4.2.3-4.2.4): rank, variety, witnesses, minimal dependent subsets, thesis sub-cases,
/// and the certified Type II decision.
///
/// Two modes. By default the pose is the double pose given (converted to metres and a rotation
/// matrix) taken as exact input: its lines are analysed exactly and det(basis), det(A) are
/// decided by the certified predicate (decided_by: filter or exact). With --exact the pose is
/// first rounded to the nearest rational pose (geometry/exact/exact_pose.hpp: position in metres
/// and the half-angle tangents of the standard Euler angles (1.1), denominators <= --denominator),
/// so that round values such as theta = 90 deg become exactly singular; everything is then exact
/// (decided_by: exact).
///
/// Output units: lengths in the --units length unit (exact rationals are printed in metres),
/// pitch in length unit per radian.

#include <cmath>
#include <cstdint>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/certified_det_j.hpp"
#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "geometry/exact/exact_line.hpp"
#include "geometry/exact/exact_pose.hpp"
#include "geometry/exact/line_variety.hpp"
#include "geometry/exact/mechanism_singularity.hpp"
#include "geometry/exact/type2_predicate.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "geometry/jacobians.hpp"
#include "loci/locus_distance.hpp"

namespace pmloci::cli {

namespace g = pmloci::geometry;
namespace ex = pmloci::geometry::exact;

namespace {

struct ClassifyOptions {
  std::string mechanism;
  std::string pose;
  bool exact = false;
  std::int64_t denominator = 1000000;
  std::string format = "text";
  std::string output;
  CommonOptions common;
};

/// Everything the output needs.
struct ClassifyResult {
  PoseInput input;
  std::optional<ex::ExactPose> exact_pose;
  ex::ExactPoseAnalysis analysis;
  ex::Type2Decision det_basis;
  std::optional<ex::Type2Decision> det_A;
  /// The double pose analysed (the rounded one with --exact) and its values in the user's units.
  g::Pose analysed;
  std::array<double, 6> analysed_values{};
  /// Largest change of a position coordinate [length unit] and of an angle [angle unit] by the
  /// rounding of --exact.
  double position_shift = 0.0, angle_shift = 0.0;
  /// Certified distance to the Type II locus at the pose's orientation, and dexterity.
  std::optional<loci::LocusDistance> distance;
  double dexterity = std::nan(""), dexterity_at_nearest = std::nan("");
};

/// A rounding shift worth a warning: 1e-3 of the length unit, 1e-3 of the angle unit.
constexpr double kRoundingWarning = 1e-3;

/// Dexterity (jacobians.hpp) at a pose, NaN if unreachable.
double dexterity_at(const g::Mechanism& m, const g::Pose& pose) {
  const g::InverseKinematics ik = g::solve_ik(m, pose);
  if (!ik.reachable) return std::nan("");
  return g::dexterity(g::jacobians(m, ik).J, m.characteristic_length);
}

Json number_or_null(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

/// "n/d", or "n" for an integer.
std::string rational(const ex::Rational& q) {
  std::ostringstream s;
  s << q.numerator();
  if (q.denominator() != 1) s << "/" << q.denominator();
  return s.str();
}

Json rationals(const ex::ExactVector3& v) {
  return {rational(v[0]), rational(v[1]), rational(v[2])};
}

Json doubles(const Eigen::Vector3d& v) { return {v[0], v[1], v[2]}; }

Eigen::Vector3d approximate(const ex::ExactVector3& v) {
  return {ex::to_double(v[0]), ex::to_double(v[1]), ex::to_double(v[2])};
}

/// Unit vector along v != 0, scaled exactly first (normalised witnesses can have coefficients
/// beyond the double range).
Eigen::Vector3d unit(const ex::ExactVector3& v) {
  ex::Rational largest = 0;
  for (int i = 0; i < 3; ++i) {
    const ex::Rational a = v[i] < 0 ? -v[i] : v[i];
    if (a > largest) largest = a;
  }
  if (largest == 0) return Eigen::Vector3d::Zero();
  return approximate(v / largest).normalized();
}

/// Readable form of a line: its point nearest O [length unit] and unit direction, or "at
/// infinity" with its moment direction (the normal of its planes).
struct LineView {
  bool at_infinity = false;
  Eigen::Vector3d point = Eigen::Vector3d::Zero(), direction = Eigen::Vector3d::Zero();
};

LineView view(const ex::ExactLine& l, const g::Units& units) {
  LineView v;
  if (l.direction == ex::ExactVector3::Zero()) {
    v.at_infinity = true;
    v.direction = unit(l.moment);
    return v;
  }
  const ex::ExactVector3 foot = l.direction.cross(l.moment) / l.direction.squaredNorm();
  v.point = approximate(foot) / g::metres_per(units.length);
  v.direction = unit(l.direction);
  return v;
}

Json line_json(const ex::ExactLine& l, const g::Units& units) {
  const LineView v = view(l, units);
  Json j;
  j["exact"] = {{"direction", rationals(l.direction)}, {"moment", rationals(l.moment)}};
  j["at_infinity"] = v.at_infinity;
  if (v.at_infinity) {
    j["plane_normal"] = doubles(v.direction);
  } else {
    j["point"] = doubles(v.point);
    j["direction"] = doubles(v.direction);
  }
  return j;
}

Json point_json(const ex::ExactPoint& p, const g::Units& units) {
  Json j;
  j["exact"] = {rational(p.xyz[0]), rational(p.xyz[1]), rational(p.xyz[2]), rational(p.w)};
  j["at_infinity"] = !p.is_finite();
  if (p.is_finite()) {
    j["point"] = doubles(approximate(p.cartesian()) / g::metres_per(units.length));
  } else {
    j["direction"] = doubles(unit(p.xyz));
  }
  return j;
}

/// Signed distance [m] of O to the plane along its unit normal: n0 / |n|.
double plane_offset(const ex::ExactPlane& p) {
  // The point of the plane nearest O is -n0 n / |n|^2, exactly.
  const ex::ExactVector3 foot = (-p.offset / p.normal.squaredNorm()) * p.normal;
  return -approximate(foot).dot(unit(p.normal));
}

Json plane_json(const ex::ExactPlane& p, const g::Units& units) {
  Json j;
  j["exact"] = {rational(p.normal[0]), rational(p.normal[1]), rational(p.normal[2]),
                rational(p.offset)};
  if (p.normal != ex::ExactVector3::Zero()) {
    j["normal"] = doubles(unit(p.normal));
    j["offset"] = plane_offset(p) / g::metres_per(units.length);
  }
  return j;
}

Json screw_json(const ex::ExactScrew& s) {
  return {{"s", rationals(s.s)}, {"s0", rationals(s.s0)}};
}

Json witness_json(const ex::LineVarietyWitness& w, const g::Units& units) {
  Json j = Json::object();
  if (w.line) j["line"] = line_json(*w.line, units);
  if (!w.pencils.empty()) {
    Json list = Json::array();
    for (const ex::ExactPencil& p : w.pencils) {
      list.push_back(
          {{"centre", point_json(p.centre, units)}, {"plane", plane_json(p.plane, units)}});
    }
    j["pencils"] = list;
  }
  if (w.common_line) j["common_line"] = line_json(*w.common_line, units);
  if (w.point) j["point"] = point_json(*w.point, units);
  if (w.plane) j["plane"] = plane_json(*w.plane, units);
  if (!w.transversals.empty()) {
    Json list = Json::array();
    for (const ex::ExactLine& t : w.transversals) list.push_back(line_json(t, units));
    j["transversals"] = list;
  }
  if (w.conjugate_transversals) {
    const ex::ConjugateLinePair& c = *w.conjugate_transversals;
    j["conjugate_transversals"] = {{"form", "base +- sqrt(radicand) offset"},
                                   {"base", line_json(c.base, units)},
                                   {"offset", line_json(c.offset, units)},
                                   {"radicand", rational(c.radicand)}};
  }
  if (!w.reciprocal_complexes.empty()) {
    Json list = Json::array();
    for (const ex::ExactScrew& s : w.reciprocal_complexes) list.push_back(screw_json(s));
    j["reciprocal_complexes"] = list;
  }
  if (w.axis) j["axis"] = line_json(*w.axis, units);
  if (w.pitch) {
    j["pitch"] = {{"exact_m_per_rad", rational(*w.pitch)},
                  {"value", ex::to_double(*w.pitch) / g::metres_per(units.length)},
                  {"unit", length_name(units) + "/rad"}};
  }
  if (w.singular_line) j["singular_line"] = line_json(*w.singular_line, units);
  return j;
}

std::vector<std::string> names(const ex::ExactPoseAnalysis& a, const std::vector<int>& lines) {
  std::vector<std::string> out;
  for (int i : lines) out.push_back(a.lines[static_cast<std::size_t>(i)].name);
  return out;
}

std::string braces(const std::vector<std::string>& items) {
  std::string s = "{";
  for (std::size_t i = 0; i < items.size(); ++i) s += (i ? ", " : "") + items[i];
  return s + "}";
}

std::string sign_text(int s) { return s > 0 ? "+1" : (s < 0 ? "-1" : "0"); }

std::string decided_by(const ClassifyResult& r) {
  return r.exact_pose ? "exact" : ex::to_string(r.det_basis.decided_by);
}

Json exact_pose_json(const ex::ExactPose& p) {
  return {{"position_m", rationals(p.position)},
          {"tan_half_phi", rational(p.tan_half_phi)},
          {"tan_half_theta", rational(p.tan_half_theta)},
          {"tan_half_psi", rational(p.tan_half_psi)}};
}

std::string json_output(const Context& context, const ClassifyResult& r) {
  const ex::ExactPoseAnalysis& a = r.analysis;
  Json root = json_header("classify", context);
  root["pose"] = pose_json(r.input.values);
  root["exact"] = r.exact_pose.has_value();
  if (r.exact_pose) root["exact_pose"] = exact_pose_json(*r.exact_pose);
  root["actuation"] = ex::to_string(a.actuation);
  Json lines = Json::array();
  for (const ex::ActuatedLineName& n : a.lines) lines.push_back(n.name);
  root["lines"] = lines;
  root["reachable"] = a.reachable;
  root["failed_leg"] = a.reachable ? Json(nullptr) : Json(a.failed_leg + 1);
  root["reason"] = g::to_string(a.failure);
  root["decided_by"] = decided_by(r);
  root["det_basis_sign"] = r.exact_pose ? a.det_basis_sign : r.det_basis.sign;
  if (!a.reachable) {
    root["singular"] = nullptr;
    root["det_A_sign"] = nullptr;
    return root.dump(2) + "\n";
  }
  root["det_A_sign"] =
      r.exact_pose ? Json(a.det_A_sign) : (r.det_A ? Json(r.det_A->sign) : Json(nullptr));
  root["rank"] = a.rank;
  root["singular"] = a.is_singular;
  root["analysed_pose"] = pose_json(r.analysed_values);
  if (r.exact_pose) {
    root["rounding_shift"] = {{"position", r.position_shift}, {"angle", r.angle_shift}};
  }
  if (r.distance) {
    const double f = 1.0 / g::metres_per(context.units.length);
    const loci::LocusDistance& d = *r.distance;
    root["locus_distance"] = {
        {"lower", d.lower * f},
        {"upper", number_or_null(d.upper * f)},
        {"proven", "no Type II point within the cube of half-width lower (interval enclosure of "
                   "det(basis)); a certified sign change of det J within upper along the gradient"},
        {"nearest_point", d.nearest ? Json(doubles(*d.nearest * f)) : Json(nullptr)},
        {"dexterity_at_nearest", number_or_null(r.dexterity_at_nearest)}};
  }
  root["dexterity"] = number_or_null(r.dexterity);
  root["variety"] = {{"code", ex::thesis_code(a.span.variety)},
                     {"name", ex::to_string(a.span.variety)},
                     {"description", ex::classical_name(a.span.variety)}};
  root["witnesses"] = witness_json(a.span.witness, context.units);
  root["common_leg_plane_line"] =
      a.common_leg_plane_line ? line_json(*a.common_leg_plane_line, context.units) : Json(nullptr);
  Json type1 = Json::array();
  for (std::size_t i = 0; i < a.type1.size(); ++i) {
    if (a.type1[i]) type1.push_back(static_cast<int>(i) + 1);
  }
  root["type1_legs"] = type1;
  Json subsets = Json::array();
  for (const std::vector<int>& s : a.minimal_dependent_subsets) subsets.push_back(names(a, s));
  root["minimal_dependent_subsets"] = subsets;
  Json cases = Json::array();
  for (const ex::LabelledLineSet& s : a.sub_cases) {
    cases.push_back({{"label", s.label},
                     {"lines", names(a, s.lines)},
                     {"rank", s.rank},
                     {"variety", ex::to_string(s.variety)},
                     {"minimal", s.minimal}});
  }
  root["sub_cases"] = cases;
  return root.dump(2) + "\n";
}

std::string vec_text(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s.precision(9);
  s << "(" << v[0] << ", " << v[1] << ", " << v[2] << ")";
  return s.str();
}

std::string line_text(const ex::ExactLine& l, const g::Units& units) {
  const LineView v = view(l, units);
  if (v.at_infinity) return "line at infinity of the planes with normal " + vec_text(v.direction);
  return "through " + vec_text(v.point) + " " + length_name(units) + ", direction " +
         vec_text(v.direction);
}

std::string point_text(const ex::ExactPoint& p, const g::Units& units) {
  if (!p.is_finite()) return "at infinity in direction " + vec_text(unit(p.xyz));
  return vec_text(approximate(p.cartesian()) / g::metres_per(units.length)) + " " +
         length_name(units);
}

std::string plane_text(const ex::ExactPlane& p, const g::Units& units) {
  if (p.normal == ex::ExactVector3::Zero()) return "the plane at infinity";
  std::ostringstream s;
  s.precision(9);
  s << "normal n = " << vec_text(unit(p.normal)) << ", n.x + "
    << plane_offset(p) / g::metres_per(units.length) << " " << length_name(units) << " = 0";
  return s.str();
}

std::string text_output(const Context& context, const ClassifyResult& r) {
  const ex::ExactPoseAnalysis& a = r.analysis;
  const g::Units& u = context.units;
  std::ostringstream s;
  s.precision(9);
  s << "mechanism: " << context.mechanism.name << " (" << context.mechanism_path << ")\n";
  std::vector<int> all;
  for (std::size_t i = 0; i < a.lines.size(); ++i) all.push_back(static_cast<int>(i));
  s << "actuation: " << ex::to_string(a.actuation) << ", lines " << braces(names(a, all)) << "\n";
  s << "pose: x, y, z = " << r.input.values[0] << ", " << r.input.values[1] << ", "
    << r.input.values[2] << " " << length_name(u) << "; phi, theta, psi = " << r.input.values[3]
    << ", " << r.input.values[4] << ", " << r.input.values[5] << " " << angle_name(u) << " ("
    << euler_name(context.euler) << ")\n";
  if (r.exact_pose) {
    const std::array<double, 6>& v = r.analysed_values;
    s << "rounded pose: x, y, z = " << v[0] << ", " << v[1] << ", " << v[2] << " " << length_name(u)
      << "; phi, theta, psi = " << v[3] << ", " << v[4] << ", " << v[5] << " " << angle_name(u)
      << " (moved by up to " << r.position_shift << " " << length_name(u) << " and "
      << r.angle_shift << " " << angle_name(u) << ")\n";
    const ex::ExactPose& e = *r.exact_pose;
    s << "exact pose: p = (" << rational(e.position[0]) << ", " << rational(e.position[1]) << ", "
      << rational(e.position[2]) << ") m, tan(phi/2) = " << rational(e.tan_half_phi)
      << ", tan(theta/2) = " << rational(e.tan_half_theta)
      << ", tan(psi/2) = " << rational(e.tan_half_psi) << "\n";
  }
  s << "decided_by: " << decided_by(r) << "\n";
  s << "det(basis) sign: " << sign_text(r.exact_pose ? a.det_basis_sign : r.det_basis.sign) << "\n";
  if (!a.reachable) {
    s << "reachable: no (leg " << a.failed_leg + 1 << ": " << g::to_string(a.failure) << ")\n";
    return s.str();
  }
  s << "reachable: yes\n";
  const int det_a = r.exact_pose ? a.det_A_sign : (r.det_A ? r.det_A->sign : 0);
  s << "det(A) sign: " << sign_text(det_a) << "\n";
  s << "rank: " << a.rank << "\n";
  s << "singular: " << (a.is_singular ? "yes (Type II: the actuated lines are dependent)" : "no")
    << "\n";
  s << "dexterity: " << r.dexterity << "\n";
  if (r.distance) {
    const loci::LocusDistance& d = *r.distance;
    const double f = 1.0 / g::metres_per(u.length);
    s << "distance to the Type II locus at this orientation: in [" << d.lower * f << ", "
      << d.upper * f << "] " << length_name(u)
      << " (proven: no locus point within the cube of half-width " << d.lower * f
      << " " << length_name(u) << " (interval enclosure of det(basis)); a certified sign change of det J within "
      << d.upper * f << " " << length_name(u) << " along the gradient)\n";
    if (d.nearest) {
      s << "nearest locus point found (on the gradient ray, not proven nearest): "
        << vec_text(*d.nearest * f) << " " << length_name(u)
        << ", dexterity there " << r.dexterity_at_nearest << "\n";
    }
  }
  const std::string code = ex::thesis_code(a.span.variety);
  s << "variety: " << (code.empty() ? "-" : code) << " " << ex::to_string(a.span.variety) << " ("
    << ex::classical_name(a.span.variety) << ")\n";
  const ex::LineVarietyWitness& w = a.span.witness;
  if (w.line) s << "  line: " << line_text(*w.line, u) << "\n";
  for (const ex::ExactPencil& p : w.pencils) {
    s << "  pencil: centre " << point_text(p.centre, u) << "; plane " << plane_text(p.plane, u)
      << "\n";
  }
  if (w.common_line) s << "  common line: " << line_text(*w.common_line, u) << "\n";
  if (w.point) s << "  point: " << point_text(*w.point, u) << "\n";
  if (w.plane) s << "  plane: " << plane_text(*w.plane, u) << "\n";
  for (const ex::ExactLine& t : w.transversals) s << "  transversal: " << line_text(t, u) << "\n";
  if (w.conjugate_transversals) {
    s << "  transversals: base +- sqrt(" << rational(w.conjugate_transversals->radicand)
      << ") offset (conjugate irrational lines)\n";
  }
  if (w.axis) s << "  axis: " << line_text(*w.axis, u) << "\n";
  if (w.pitch) {
    s << "  pitch: " << ex::to_double(*w.pitch) / g::metres_per(u.length) << " " << length_name(u)
      << "/rad\n";
  }
  if (w.singular_line) s << "  singular line: " << line_text(*w.singular_line, u) << "\n";
  if (a.common_leg_plane_line) {
    s << "common line of the leg planes (d_Delta): " << line_text(*a.common_leg_plane_line, u)
      << "\n";
  }
  for (std::size_t i = 0; i < a.type1.size(); ++i) {
    if (a.type1[i]) s << "leg " << i + 1 << " at the Type I boundary (sin Delta theta_i3 = 0)\n";
  }
  s << "minimal dependent subsets:";
  if (a.minimal_dependent_subsets.empty()) s << " none";
  s << "\n";
  for (const std::vector<int>& set : a.minimal_dependent_subsets) {
    s << "  " << braces(names(a, set)) << "\n";
  }
  s << "sub-cases:";
  if (a.sub_cases.empty()) s << " none";
  s << "\n";
  for (const ex::LabelledLineSet& set : a.sub_cases) {
    s << "  " << set.label << " " << braces(names(a, set.lines)) << " "
      << ex::to_string(set.variety) << (set.minimal ? "" : " (not minimal)") << "\n";
  }
  return s.str();
}

void run_classify(const ClassifyOptions& options) {
  CommonOptions common = options.common;
  common.output = options.output;
  const Context context = make_context(options.mechanism, common);
  ClassifyResult r;
  r.input = parse_pose(options.pose, "--pose", context.units, context.euler);
  const g::Mechanism& m = context.mechanism;
  try {
    const ex::Type2Predicate predicate(m);
    if (options.exact) {
      r.exact_pose = ex::nearest_exact_pose(r.input.pose, options.denominator);
      r.analysis = ex::analyze_exact_pose(m, *r.exact_pose);
    } else {
      r.analysis =
          ex::analyze_exact_pose(m, ex::to_exact(r.input.pose.p), ex::to_exact(r.input.pose.Q));
      r.det_basis = predicate.is_type2_singular(r.input.pose);
      r.det_A = predicate.sign_det_A(r.input.pose);
    }
    r.analysed = r.exact_pose ? ex::to_pose(*r.exact_pose) : r.input.pose;
    r.analysed_values = values_from_pose(r.analysed, context.units, context.euler);
    for (std::size_t k = 0; k < 6; ++k) {
      double shift = std::abs(r.analysed_values[k] - r.input.values[k]);
      if (k >= 3) shift = std::min(shift, std::abs(out_angle(2 * M_PI, context.units) - shift));
      (k < 3 ? r.position_shift : r.angle_shift) = std::max(k < 3 ? r.position_shift : r.angle_shift, shift);
    }
    if (r.exact_pose && (r.position_shift > kRoundingWarning || r.angle_shift > kRoundingWarning)) {
      std::cerr << "pmloci classify: warning: --exact --denominator " << options.denominator
                << " moved the pose by up to " << r.position_shift << " " << length_name(context.units)
                << " and " << r.angle_shift << " " << angle_name(context.units)
                << " (half-angle tangents and metres with denominators <= " << options.denominator
                << "); give a larger --denominator to stay closer\n";
    }
    if (r.analysis.reachable) {
      r.dexterity = dexterity_at(m, r.analysed);
      loci::LocusDistanceOptions lo;
      lo.decider = exact_det_j_factory();
      r.distance = loci::locus_distance(m, r.analysed, lo);
      if (r.distance->nearest) {
        r.dexterity_at_nearest = dexterity_at(m, g::Pose{*r.distance->nearest, r.analysed.Q});
      }
    }
  } catch (const std::invalid_argument& e) {
    throw usage_error(context.mechanism_path +
                      ": classify needs 6 actuated joints in legs whose actuation has a polynomial "
                      "line basis (two of theta2, theta3, delta_theta3, or theta1 with "
                      "delta_theta3, or one of theta1, delta_theta3; see --actuation): " +
                      e.what());
  }
  write_output(context,
               options.format == "json" ? json_output(context, r) : text_output(context, r));
}

}  // namespace

void add_classify_command(CLI::App& app) {
  auto options = std::make_shared<ClassifyOptions>();
  CLI::App* sub = app.add_subcommand(
      "classify", "Exact Grassmann classification of the actuated lines at one pose");
  sub->footer(
      "Exact rank of the six actuated Plücker lines at the pose (thesis, section 4.2.3), the "
      "linear variety they span with its witnesses (conditions 1, 2, 3a-3d, 4a-4d, 5a, 5b of "
      "section 4.2.4), every minimal dependent subset of the lines (d_12 = leg 1, theta2; d_1D3 = "
      "leg 1, delta_theta3), the thesis's sub-cases (1-1 ... 5b) and whether the pose is Type II "
      "singular. By default the double pose given is analysed exactly as given and det(basis), "
      "det(A) are decided by an interval filter with an exact fallback (decided_by). --exact "
      "first rounds the pose to the nearest rational pose (position in metres and the half-angle "
      "tangents of the standard Euler angles, denominators <= --denominator), so that round "
      "values such as theta = 90 deg are exactly on the loci. Exact values are printed in metres; "
      "an unreachable pose is a result (exit code 0).");
  add_mechanism_argument(*sub, options->mechanism, true);
  sub->add_option("--pose", options->pose,
                  "The pose x,y,z,phi,theta,psi in the --units (e.g. \"0,0,300,10,30,30\")")
      ->required();
  add_model_options(*sub, options->common);
  CLI::Option* exact =
      sub->add_flag("--exact", options->exact,
                    "Round the pose to the nearest rational pose and decide everything exactly");
  sub->add_option("--denominator", options->denominator,
                  "Largest denominator of the rational pose of --exact (position in metres, "
                  "half-angle tangents); errors <= 1/(2 N) m and 1/N rad")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1000000000000000}))
      ->needs(exact)
      ->capture_default_str();
  sub->add_option("--format", options->format, "Output format: text or json")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();
  sub->add_option("--output", options->output, "Output file, written atomically. Default: stdout");
  sub->callback([options]() { run_classify(*options); });
}

}  // namespace pmloci::cli
