/// \file bind_loci.cpp
/// Type II loci evaluators, the 5a conic, the sections of 4.3.5, the workspaces V1, V2 and the
/// exact-shell z-sections of the leg-length workspace.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <cmath>

#include "convert.hpp"
#include "loci/constrained_workspace.hpp"
#include "loci/coupled_workspace.hpp"
#include "loci/shell_workspace.hpp"
#include "loci/type2_locus.hpp"
#include "loci/type2_sections.hpp"

namespace pmloci::python {
namespace g = pmloci::geometry;
namespace l = pmloci::loci;

namespace {

l::ActuationCase actuation_case(int c) {
  if (c == 1) return l::ActuationCase::case1;
  if (c == 2) return l::ActuationCase::case2;
  throw std::invalid_argument("case: expected 1 (theta_i2, theta_i3) or 2 (theta_i1, Dtheta_i3), got " +
                              std::to_string(c));
}

/// A polynomial in (x, y, z) whose coefficients are for lengths in `length_unit`.
struct Polynomial {
  l::XyzPolynomial p;  ///< in the length unit
  std::string length_unit;
};

Polynomial scaled(const l::XyzPolynomial& si, const g::Units& units) {
  Polynomial out{si, g::to_string(units.length)};
  const double mpl = g::metres_per(units.length);
  for (std::size_t t = 0; t < si.exponents.size(); ++t) {
    const auto& e = si.exponents[t];
    out.p.coefficients[t] *= std::pow(mpl, e[0] + e[1] + e[2]);
  }
  return out;
}

py::array_t<double> evaluate(const l::XyzPolynomial& p, const Array& points) {
  if (points.ndim() < 1 || points.shape(points.ndim() - 1) != 3)
    throw std::invalid_argument("points: expected an (N, 3) array of (x, y, z)");
  const py::ssize_t n = points.size() / 3;
  auto out = new_array({n});
  auto o = out.mutable_unchecked<1>();
  const double* v = points.data();
  py::gil_scoped_release release;
  for (py::ssize_t i = 0; i < n; ++i) o(i) = p(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
  return out;
}

py::array_t<double> det_basis(const l::Type2Locus& locus, const g::Mechanism& m, const Array& poses_in,
                              const py::object& units, const std::string& euler) {
  const std::vector<g::Pose> poses = poses_from_array(poses_in, resolve_units(m, units), euler);
  const auto n = static_cast<py::ssize_t>(poses.size());
  auto out = new_array({n});
  auto o = out.mutable_unchecked<1>();
  py::gil_scoped_release release;
  for (py::ssize_t i = 0; i < n; ++i) o(i) = locus.det_basis(poses[static_cast<std::size_t>(i)]);
  return out;
}

py::dict conic_dict(const l::Conic5a& c, const g::Units& units) {
  py::dict d;
  const double mpl = g::metres_per(units.length);
  // E1 x^2 + E2 y^2 + E3 xy + E4 x + E5 y + E6 with x, y in the length unit.
  const int degree[6] = {2, 2, 2, 1, 1, 0};
  std::vector<double> E(6);
  for (int k = 0; k < 6; ++k) E[k] = c.E[k] * std::pow(mpl, degree[k]);
  d["E"] = E;
  d["type"] = c.type;
  d["delta_normalised"] = c.delta_normalised;
  d["centre"] = std::vector<double>{c.centre.x() / mpl, c.centre.y() / mpl};
  d["semi_axes"] = std::vector<double>{c.semi_axes.x() / mpl, c.semi_axes.y() / mpl};
  d["length_unit"] = g::to_string(units.length);
  return d;
}

}  // namespace

void bind_loci(py::module_& m) {
  py::class_<Polynomial>(m, "XyzPolynomial",
                         "The Type II locus at one orientation: a polynomial in (x, y, z), coefficients "
                         "for lengths in length_unit.")
      .def_property_readonly("exponents",
                             [](const Polynomial& p) {
                               py::array_t<int> e({static_cast<py::ssize_t>(p.p.exponents.size()), py::ssize_t{3}});
                               auto v = e.mutable_unchecked<2>();
                               for (std::size_t t = 0; t < p.p.exponents.size(); ++t)
                                 for (int k = 0; k < 3; ++k) v(static_cast<py::ssize_t>(t), k) = p.p.exponents[t][k];
                               return e;
                             },
                             "(K, 3) exponents of x, y, z.")
      .def_property_readonly("coefficients", [](const Polynomial& p) { return py::array(py::cast(p.p.coefficients)); },
                             "(K,) coefficients.")
      .def_readonly("length_unit", &Polynomial::length_unit)
      .def("__call__", [](const Polynomial& p, const Array& pts) { return evaluate(p.p, pts); }, py::arg("points"),
           "Values at an (N, 3) array of points in length_unit (vectorised).")
      .def("__len__", [](const Polynomial& p) { return p.p.exponents.size(); });

  py::class_<l::Type2Locus>(m, "Type2Locus",
                            "Type II singularity locus of one actuation case: det of the polynomial Plücker "
                            "basis of the actuated lines (geometry/actuated_line_basis.hpp), eqs. (4.5) and "
                            "(4.30); case 1: det(A1) = det_basis * prod_i(-sin Dtheta_i3 / rho_i) (4.14), "
                            "case 2: det(A2) = det_basis (4.38).")
      .def_property_readonly("case", [](const l::Type2Locus& x) { return static_cast<int>(x.actuation()); })
      .def("det_basis", &det_basis, py::arg("mechanism"), py::arg("poses"), py::arg("units") = py::none(),
           py::arg("euler") = "standard",
           "det_basis at every row of an (N, 6) pose array in `units` (vectorised); the value is for "
           "lengths in metres, as the derived tables.")
      .def("at_orientation",
           [](const l::Type2Locus& x, const g::Mechanism& mech, const Array& o, const py::object& units,
              const std::string& euler) {
             const g::Units u = resolve_units(mech, units);
             return scaled(x.at_orientation(rotation_from_array(o, u, euler)), u);
           },
           py::arg("mechanism"), py::arg("orientation"), py::arg("units") = py::none(), py::arg("euler") = "standard",
           "The locus at the orientation (phi, theta, psi) in `units` as an XyzPolynomial in the length "
           "unit (case 1: the cylinder over the 5a conic (4.16) times the other factors).");

  m.def("type2_locus",
        [](const g::Mechanism& mech, int c) { return l::Type2Locus::family(mech, actuation_case(c)); },
        py::arg("mechanism"), py::arg("case") = 1,
        "The generated kernels (loci/generated/type2_family.gen.hpp) for a mechanism of the equilateral "
        "family; other geometries: derive(mechanism)['case1'].locus().");
  m.def("_type2_locus_from_table",
        [](int c, const std::vector<std::array<int, 9>>& exponents, const std::vector<std::string>& rationals,
           const std::vector<double>& values) {
          l::LocusTable t;
          t.actuation = actuation_case(c);
          for (std::size_t i = 0; i < exponents.size(); ++i) t.terms.push_back({exponents[i], rationals.at(i), values.at(i)});
          return l::Type2Locus::from_table(t);
        });
  m.def("load_locus_table",
        [](const std::string& path, int c) { return l::Type2Locus::from_table(l::load_locus_table(path, actuation_case(c))); },
        py::arg("path"), py::arg("case"), "The locus of case 1 or 2 from a `pmloci derive` DIR/<name>.loci.json file.");

  m.def("conic_5a",
        [](const g::Mechanism& mech, const Array& o, const py::object& units, const std::string& euler) {
          const g::Units u = resolve_units(mech, units);
          return conic_dict(l::conic_5a(mech, rotation_from_array(o, u, euler)), u);
        },
        py::arg("mechanism"), py::arg("orientation"), py::arg("units") = py::none(), py::arg("euler") = "standard",
        "The conic of condition 5a (case 1) at an orientation: E1 x^2 + E2 y^2 + E3 xy + E4 x + E5 y + E6 = 0 "
        "(eqs. (4.16), (A.12)) with x, y in the length unit, and its type by (4.18).");

  m.def("sections",
        [](const g::Mechanism& mech, int c, const Array& o, const py::object& units, std::array<int, 3> n,
           const py::object& box, const std::string& euler) {
          const g::Units u = resolve_units(mech, units);
          const double mpl = g::metres_per(u.length);
          const Eigen::Matrix3d Q = rotation_from_array(o, u, euler);
          const std::vector<l::LegShell> shells = l::leg_shells(mech, Q);
          l::SectionGrid grid;
          grid.nx = n[0];
          grid.ny = n[1];
          grid.nz = n[2];
          if (box.is_none()) {
            grid.box = l::shell_bounding_box(shells, 0.0);
          } else {
            const auto b = box.cast<std::array<double, 6>>();
            grid.box.lo = Eigen::Vector3d(b[0], b[2], b[4]) * mpl;
            grid.box.hi = Eigen::Vector3d(b[1], b[3], b[5]) * mpl;
          }
          if (!(grid.box.lo.array() < grid.box.hi.array()).all())
            throw std::runtime_error("sections: empty box (the leg-length workspace at this orientation is empty?)");
          const l::Type2Locus locus = l::Type2Locus::family(mech, actuation_case(c));
          l::Type2Sections s;
          {
            py::gil_scoped_release release;
            s = l::type2_sections(locus, Q, grid, l::shell_membership(shells));
          }
          auto pts = new_array({static_cast<py::ssize_t>(s.points.size()), 3});
          py::array_t<int> plane(static_cast<py::ssize_t>(s.points.size()));
          auto pv = pts.mutable_unchecked<2>();
          auto pl = plane.mutable_unchecked<1>();
          for (std::size_t i = 0; i < s.points.size(); ++i) {
            for (int k = 0; k < 3; ++k) pv(static_cast<py::ssize_t>(i), k) = s.points[i].p[k] / mpl;
            pl(static_cast<py::ssize_t>(i)) = s.points[i].plane;
          }
          py::dict d;
          d["points"] = pts;
          d["plane"] = plane;
          d["box"] = std::vector<double>{grid.box.lo.x() / mpl, grid.box.hi.x() / mpl, grid.box.lo.y() / mpl,
                                         grid.box.hi.y() / mpl, grid.box.lo.z() / mpl, grid.box.hi.z() / mpl};
          d["lines"] = s.lines;
          d["roots_in_box"] = s.roots_in_box;
          d["length_unit"] = g::to_string(u.length);
          return d;
        },
        py::arg("mechanism"), py::arg("case"), py::arg("orientation"), py::arg("units") = py::none(),
        py::arg("n") = std::array<int, 3>{160, 200, 100}, py::arg("box") = py::none(), py::arg("euler") = "standard",
        "Type II sections by the algorithm S1-S9 of section 4.3.5 (family kernels), inside the "
        "leg-length workspace: points (M, 3) in the length unit, their z-plane index, the box "
        "(x0, x1, y0, y1, z0, z1; default the workspace's bounding box), grid n = (nx, ny, nz).");

  m.def("workspace_v1",
        [](const g::Mechanism& mech, const Array& o, const py::object& units, std::array<int, 2> resolution,
           const std::string& euler) {
          const g::Units u = resolve_units(mech, units);
          l::RaySearchOptions opt;
          opt.n_polar = resolution[0];
          opt.n_azimuth = resolution[1];
          l::ConstantOrientationWorkspace w;
          const Eigen::Matrix3d Q = rotation_from_array(o, u, euler);
          {
            py::gil_scoped_release release;
            w = l::constant_orientation_workspace(mech, Q, l::ConstraintSet::constant_orientation(), opt);
          }
          const double mpl = g::metres_per(u.length);
          py::dict d;
          d["volume"] = w.volume / (mpl * mpl * mpl);
          d["volume_unit"] = g::to_string(u.length) + "^3";
          d["empty"] = w.empty;
          d["centre"] = std::vector<double>{w.centre.x() / mpl, w.centre.y() / mpl, w.centre.z() / mpl};
          auto radius = new_array({w.n_polar, w.n_azimuth});
          auto rv = radius.mutable_unchecked<2>();
          for (int i = 0; i < w.n_polar; ++i)
            for (int j = 0; j < w.n_azimuth; ++j) rv(i, j) = w.radius[static_cast<std::size_t>(i * w.n_azimuth + j)] / mpl;
          d["radius"] = radius;
          std::vector<std::string> active;
          for (l::ConstraintKind k : w.active) active.emplace_back(l::to_string(k));
          d["active"] = active;
          d["length_unit"] = g::to_string(u.length);
          return d;
        },
        py::arg("mechanism"), py::arg("orientation"), py::arg("units") = py::none(),
        py::arg("resolution") = std::array<int, 2>{91, 61}, py::arg("euler") = "standard",
        "V1, the constant-orientation workspace with the constraints of the thesis (3.3), (3.4), (3.7), "
        "(3.8), by the ray search of section 3.3.3.2 (steps S3-S7): volume in length_unit^3, the "
        "first-exit radius of every ray (n_polar, n_azimuth) and its active constraint.");

  m.def("workspace_v2",
        [](const g::Mechanism& mech, double x, double y, double psi, const py::object& units,
           std::array<int, 2> resolution) {
          const g::Units u = resolve_units(mech, units);
          const double mpl = g::metres_per(u.length), rpa = g::radians_per(u.angle);
          l::CoupledOptions opt;
          opt.n_phi = resolution[0];
          opt.n_z = resolution[1];
          l::CoupledWorkspace w;
          {
            py::gil_scoped_release release;
            w = l::coupled_workspace(mech, x * mpl, y * mpl, psi * rpa, opt);
          }
          py::dict d;
          d["volume"] = w.volume / (mpl * rpa * rpa);
          d["volume_unit"] = g::to_string(u.length) + "*" + g::to_string(u.angle) + "^2";  // as `pmloci workspace --coupled`
          d["empty"] = w.empty;
          d["z_min"] = w.z_min / mpl;
          d["z_max"] = w.z_max / mpl;
          d["max_theta"] = w.max_theta / rpa;
          d["units"] = units_tuple(u);
          return d;
        },
        py::arg("mechanism"), py::arg("x"), py::arg("y"), py::arg("psi"), py::arg("units") = py::none(),
        py::arg("resolution") = std::array<int, 2>{61, 150},
        "V2, the coupled workspace at constant (x, y, psi) (section 3.4, volume by (3.21)) in "
        "length_unit·angle_unit^2; resolution = (n_phi, n_z).");

  m.def("shell_section",
        [](const g::Mechanism& mech, const Array& o, double z, const py::object& units, const std::string& euler) {
          const g::Units u = resolve_units(mech, units);
          const double mpl = g::metres_per(u.length);
          const l::ShellSection s = l::shell_section(l::leg_shells(mech, rotation_from_array(o, u, euler)), z * mpl);
          py::list arcs;
          for (const l::SectionArc& a : s.arcs) {
            py::dict d;
            d["centre"] = std::vector<double>{a.centre.x() / mpl, a.centre.y() / mpl};
            d["radius"] = a.radius / mpl;
            d["from"] = a.from;
            d["to"] = a.to;
            d["outer"] = a.outer;
            d["leg"] = a.leg + 1;
            arcs.append(d);
          }
          py::dict d;
          d["arcs"] = arcs;
          d["area"] = s.area / (mpl * mpl);
          d["area_unit"] = g::to_string(u.length) + "^2";
          d["length_unit"] = g::to_string(u.length);
          return d;
        },
        py::arg("mechanism"), py::arg("orientation"), py::arg("z"), py::arg("units") = py::none(),
        py::arg("euler") = "standard",
        "The z-section of the leg-length workspace (intersection of the spherical shells of (3.3)): "
        "its boundary arcs (centre, radius in the length unit, angles from/to in rad, leg from 1) and area.");
}

}  // namespace pmloci::python
