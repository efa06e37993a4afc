/// \file bind_exact.cpp
/// Exact classification of the actuated lines at a pose (Grassmann geometry, thesis 4.2.3-4.2.4)
/// with its witnesses; exact rationals become Python Fractions.
#include <pybind11/stl.h>

#include <sstream>

#include "convert.hpp"
#include "geometry/exact/exact_pose.hpp"
#include "geometry/exact/mechanism_singularity.hpp"

namespace pmloci::python {
namespace g = pmloci::geometry;
namespace ex = pmloci::geometry::exact;

namespace {

py::object frac(const ex::Rational& q) {
  std::ostringstream s;
  s << q.numerator();
  if (q.denominator() != 1) s << "/" << q.denominator();
  return fraction(s.str());
}
py::list fracs(const ex::ExactVector3& v) {
  py::list out;
  for (int k = 0; k < 3; ++k) out.append(frac(v[k]));
  return out;
}
py::dict line(const ex::ExactLine& l) {
  py::dict d;
  d["direction"] = fracs(l.direction);
  d["moment"] = fracs(l.moment);
  return d;
}
py::dict point(const ex::ExactPoint& p) {
  py::dict d;
  d["xyz"] = fracs(p.xyz);
  d["w"] = frac(p.w);
  return d;
}
py::dict plane(const ex::ExactPlane& p) {
  py::dict d;
  d["normal"] = fracs(p.normal);
  d["offset"] = frac(p.offset);
  return d;
}
template <class T, class F>
py::object optional(const std::optional<T>& v, F f) {
  return v ? py::object(f(*v)) : py::object(py::none());
}

py::dict witnesses(const ex::LineVarietyWitness& w) {
  py::dict d;
  d["line"] = optional(w.line, line);
  py::list pencils;
  for (const ex::ExactPencil& p : w.pencils) {
    py::dict pd;
    pd["centre"] = point(p.centre);
    pd["plane"] = plane(p.plane);
    pencils.append(pd);
  }
  d["pencils"] = pencils;
  d["common_line"] = optional(w.common_line, line);
  d["point"] = optional(w.point, point);
  d["plane"] = optional(w.plane, plane);
  py::list transversals;
  for (const ex::ExactLine& l : w.transversals) transversals.append(line(l));
  d["transversals"] = transversals;
  d["conjugate_transversals"] = optional(w.conjugate_transversals, [](const ex::ConjugateLinePair& c) {
    py::dict cd;
    cd["base"] = line(c.base);
    cd["offset"] = line(c.offset);
    cd["radicand"] = frac(c.radicand);
    return cd;
  });
  py::list complexes;
  for (const ex::ExactScrew& s : w.reciprocal_complexes) {
    py::dict sd;
    sd["s"] = fracs(s.s);
    sd["s0"] = fracs(s.s0);
    complexes.append(sd);
  }
  d["reciprocal_complexes"] = complexes;
  d["axis"] = optional(w.axis, line);
  d["pitch"] = optional(w.pitch, frac);
  d["singular_line"] = optional(w.singular_line, line);
  return d;
}

std::vector<std::string> names(const ex::ExactPoseAnalysis& a, const std::vector<int>& lines) {
  std::vector<std::string> out;
  for (int i : lines) out.push_back(a.lines[static_cast<std::size_t>(i)].name);
  return out;
}

py::dict classify(const g::Mechanism& m, const Array& pose_in, const py::object& units, bool exact,
                  std::int64_t denominator, const std::string& euler) {
  if (pose_in.ndim() != 1)
    throw std::invalid_argument("pose: expected one pose [x, y, z, phi, theta, psi]");
  const g::Pose pose = poses_from_array(pose_in, resolve_units(m, units), euler).front();
  if (denominator < 1) throw std::invalid_argument("denominator: expected an integer >= 1");
  std::optional<ex::ExactPose> exact_pose;
  ex::ExactPoseAnalysis a;
  {
    py::gil_scoped_release release;
    if (exact) {
      exact_pose = ex::nearest_exact_pose(pose, denominator);
      a = ex::analyze_exact_pose(m, *exact_pose);
    } else {
      a = ex::analyze_exact_pose(m, ex::to_exact(pose.p), ex::to_exact(pose.Q));
    }
  }
  py::dict d;
  d["exact"] = exact;
  if (exact_pose) {
    py::dict e;
    e["position_m"] = fracs(exact_pose->position);
    e["tan_half_phi"] = frac(exact_pose->tan_half_phi);
    e["tan_half_theta"] = frac(exact_pose->tan_half_theta);
    e["tan_half_psi"] = frac(exact_pose->tan_half_psi);
    d["exact_pose"] = e;
  }
  d["decided_by"] = exact ? "exact arithmetic at the rational pose"
                          : "exact arithmetic at the binary-rational pose of the doubles";
  d["actuation"] = ex::to_string(a.actuation);
  std::vector<std::string> line_names;
  for (const ex::ActuatedLineName& n : a.lines) line_names.push_back(n.name);
  d["lines"] = line_names;
  d["reachable"] = a.reachable;
  d["failed_leg"] = a.reachable ? py::object(py::none()) : py::object(py::int_(a.failed_leg + 1));
  d["reason"] = g::to_string(a.failure);
  d["det_basis_sign"] = a.det_basis_sign;
  if (!a.reachable) {
    d["singular"] = py::none();
    d["det_A_sign"] = py::none();
    return d;
  }
  d["det_A_sign"] = a.det_A_sign;
  d["rank"] = a.rank;
  d["singular"] = a.is_singular;
  py::dict variety;
  variety["code"] = ex::thesis_code(a.span.variety);
  variety["name"] = ex::to_string(a.span.variety);
  variety["description"] = ex::classical_name(a.span.variety);
  d["variety"] = variety;
  d["witnesses"] = witnesses(a.span.witness);
  d["common_leg_plane_line"] = optional(a.common_leg_plane_line, line);
  std::vector<int> type1;
  for (std::size_t i = 0; i < a.type1.size(); ++i)
    if (a.type1[i]) type1.push_back(static_cast<int>(i) + 1);
  d["type1_legs"] = type1;
  py::list subsets;
  for (const std::vector<int>& s : a.minimal_dependent_subsets) subsets.append(names(a, s));
  d["minimal_dependent_subsets"] = subsets;
  py::list cases;
  for (const ex::LabelledLineSet& s : a.sub_cases) {
    py::dict c;
    c["label"] = s.label;
    c["lines"] = names(a, s.lines);
    c["rank"] = s.rank;
    c["variety"] = ex::to_string(s.variety);
    c["minimal"] = s.minimal;
    cases.append(c);
  }
  d["sub_cases"] = cases;
  return d;
}

}  // namespace

void bind_exact(py::module_& m) {
  m.def("classify", &classify, py::arg("mechanism"), py::arg("pose"), py::arg("units") = py::none(),
        py::arg("exact") = true, py::arg("denominator") = 1000000, py::arg("euler") = "standard",
        "Exact rank, Grassmann variety (thesis 4.2.3-4.2.4) with its witnesses, minimal dependent "
        "subsets and the thesis's sub-cases of the six actuated lines at one pose (a (6,) array in "
        "`units`). exact=True first rounds the pose to the nearest rational pose (half-angle "
        "tangents, denominators <= denominator; position in metres) and decides everything "
        "exactly there, as `pmloci classify --exact`; exact=False decides exactly for the binary "
        "rationals of the double pose. Witness coordinates are Fractions in metres (lines: "
        "direction and moment about O; points homogeneous (xyz, w); planes n.x + offset w = 0).");
}

}  // namespace pmloci::python
