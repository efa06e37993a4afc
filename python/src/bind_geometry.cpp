/// \file bind_geometry.cpp
/// Mechanisms, inverse kinematics, Jacobians and dexterity over arrays of poses.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>

#include "cli/common.hpp"
#include "convert.hpp"
#include "geometry/data_dir.hpp"
#include "geometry/inverse_kinematics.hpp"
#include "geometry/jacobians.hpp"
#include "geometry/mechanism_io.hpp"

namespace pmloci::python {
namespace g = pmloci::geometry;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<std::string> actuated_labels(const g::Mechanism& m) { return cli::actuated_labels(m); }

py::dict ik_arrays(const g::Mechanism& m, const Array& poses_in, const py::object& units_in,
                   const std::string& euler) {
  const g::Units units = resolve_units(m, units_in);
  const std::vector<g::Pose> poses = poses_from_array(poses_in, units, euler);
  const auto n = static_cast<py::ssize_t>(poses.size());
  const auto legs = static_cast<py::ssize_t>(m.legs.size());
  const auto k = static_cast<py::ssize_t>(m.actuated_count());
  const double rpa = g::radians_per(units.angle), mpl = g::metres_per(units.length);
  py::array_t<bool> reachable(n);
  py::array_t<int> failed_leg(n);
  auto actuated = new_array({n, k}), joints = new_array({n, legs, 4}), length = new_array({n, legs}),
       rho = new_array({n, legs});
  std::vector<std::string> reason(static_cast<std::size_t>(n));
  {
    auto r = reachable.mutable_unchecked<1>();
    auto f = failed_leg.mutable_unchecked<1>();
    auto a = actuated.mutable_unchecked<2>();
    auto jt = joints.mutable_unchecked<3>();
    auto len = length.mutable_unchecked<2>();
    auto rh = rho.mutable_unchecked<2>();
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < n; ++i) {
      const g::InverseKinematics ik = g::solve_ik(m, poses[static_cast<std::size_t>(i)]);
      r(i) = ik.reachable;
      f(i) = ik.reachable ? 0 : ik.failed_leg + 1;
      reason[static_cast<std::size_t>(i)] = cli::ik_reason(ik);
      for (py::ssize_t j = 0; j < k; ++j) a(i, j) = ik.reachable ? ik.actuated[j] / rpa : kNaN;
      for (py::ssize_t l = 0; l < legs; ++l) {
        const g::LegKinematics& leg = ik.legs[static_cast<std::size_t>(l)];
        const bool ok = leg.status == g::LegStatus::ok;
        const g::Joint order[4] = {g::Joint::theta1, g::Joint::theta2, g::Joint::theta3, g::Joint::delta_theta3};
        for (int c = 0; c < 4; ++c) jt(i, l, c) = ok ? g::joint_value(leg, order[c]) / rpa : kNaN;
        len(i, l) = leg.M / mpl;
        rh(i, l) = leg.rho / mpl;
      }
    }
  }
  py::dict out;
  out["reachable"] = reachable;
  out["failed_leg"] = failed_leg;
  out["reason"] = reason;  // as `pmloci ik`
  out["actuated"] = actuated;
  out["actuated_names"] = actuated_labels(m);
  out["joints"] = joints;
  out["joint_names"] = std::vector<std::string>{"theta1", "theta2", "theta3", "delta_theta3"};
  out["leg_length"] = length;
  out["rho"] = rho;
  out["units"] = units_tuple(units);
  return out;
}

py::dict jacobian_arrays(const g::Mechanism& m, const Array& poses_in, const py::object& units_in,
                         const std::string& euler, const py::object& characteristic_length) {
  const g::Units units = resolve_units(m, units_in);
  const std::vector<g::Pose> poses = poses_from_array(poses_in, units, euler);
  if (m.actuated_count() != 6)
    throw std::invalid_argument("jacobians: the mechanism has " + std::to_string(m.actuated_count()) +
                                " actuated joints; J is defined for 6");
  const double mpl = g::metres_per(units.length), rpa = g::radians_per(units.angle);
  const double L = characteristic_length.is_none() ? m.characteristic_length
                                                   : characteristic_length.cast<double>() * mpl;
  if (!(L > 0)) throw std::invalid_argument("characteristic_length: expected a length > 0");
  const std::vector<g::ActuatedJoint> rows = g::actuated_joints(m);
  const double fA = cli::det_A_factor(rows, units), fB = cli::det_B_factor(rows, units),
               fJ = cli::det_J_factor(units), fv = mpl / rpa;
  const auto n = static_cast<py::ssize_t>(poses.size());
  py::array_t<bool> reachable(n);
  auto J = new_array({n, 6, 6}), dA = new_array({n}), dB = new_array({n}), dJ = new_array({n}),
       dex = new_array({n});
  {
    auto r = reachable.mutable_unchecked<1>();
    auto j = J.mutable_unchecked<3>();
    auto a = dA.mutable_unchecked<1>(), b = dB.mutable_unchecked<1>(), d = dJ.mutable_unchecked<1>(),
         x = dex.mutable_unchecked<1>();
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < n; ++i) {
      const g::InverseKinematics ik = g::solve_ik(m, poses[static_cast<std::size_t>(i)]);
      r(i) = ik.reachable;
      if (!ik.reachable) {
        for (int u = 0; u < 6; ++u)
          for (int v = 0; v < 6; ++v) j(i, u, v) = kNaN;
        a(i) = b(i) = d(i) = x(i) = kNaN;
        continue;
      }
      const g::Jacobians jac = g::jacobians(m, ik);
      for (int u = 0; u < 6; ++u)
        for (int v = 0; v < 6; ++v) j(i, u, v) = jac.J(u, v) * (v < 3 ? fv : 1.0);
      a(i) = jac.det_A * fA;
      b(i) = jac.det_B * fB;
      d(i) = jac.det_J * fJ;
      x(i) = g::dexterity(jac.J, L);
    }
  }
  py::dict out;
  out["reachable"] = reachable;
  out["J"] = J;
  out["det_A"] = dA;
  out["det_B"] = dB;
  out["det_J"] = dJ;
  out["dexterity"] = dex;
  out["rows"] = actuated_labels(m);
  py::dict u;
  const std::string len = g::to_string(units.length), ang = g::to_string(units.angle);
  u["J"] = "columns vx..vz: " + ang + "/" + len + ", columns wx..wz: " + ang + "/" + ang;
  u["det_A"] = cli::det_A_unit(rows, units);
  u["det_B"] = cli::det_B_unit(rows, units);
  u["det_J"] = cli::det_J_unit(units);
  u["dexterity"] = "1";
  out["units"] = u;
  out["characteristic_length"] = L / mpl;
  return out;
}

}  // namespace

void bind_geometry(py::module_& m) {
  py::class_<g::Mechanism>(m, "Mechanism",
                           "A parallel manipulator with 3 to 6 five-bar legs (thesis 1.3, Fig. 1.8); "
                           "load it with load_mechanism() or mechanism_from_dict().")
      .def_readonly("name", &g::Mechanism::name)
      .def_readonly("source", &g::Mechanism::source)
      .def_property_readonly("legs", [](const g::Mechanism& x) { return x.legs.size(); },
                             "Number of legs.")
      .def_property_readonly("units", [](const g::Mechanism& x) { return units_tuple(x.file_units); },
                             "The file's units (length, angle): the default of every units= argument.")
      .def_property_readonly("actuated", &actuated_labels,
                             "Actuated joints in the row order of J (eqs. (4.2), (4.29)), legs from 1.")
      .def_property_readonly("is_equilateral_family", [](const g::Mechanism& x) { return x.family.has_value(); },
                             "True for the equilateral shorthand (section 3.2.2): the generated kernels apply.")
      .def("characteristic_length",
           [](const g::Mechanism& x, const py::object& units) {
             return x.characteristic_length / g::metres_per(resolve_units(x, units).length);
           },
           py::arg("units") = py::none(), "L of the dexterity index (section 3.5) in the length unit.")
      .def("to_json",
           [](const g::Mechanism& x, const py::object& units) {
             return g::mechanism_to_json(x, resolve_units(x, units));
           },
           py::arg("units") = py::none(), "The general (per-leg) form as pmloci-mechanism/1 JSON text.")
      .def("with_actuation",
           [](const g::Mechanism& x, const std::string& joints) {
             g::Mechanism copy = x;
             g::set_actuation(copy, cli::parse_actuation(joints));
             return copy;
           },
           py::arg("actuation"),
           "A copy with the actuated joints of every actuated leg replaced: \"case1\" (theta2,theta3), "
           "\"case2\" (theta1,delta_theta3) or a comma list of joint names.")
      .def("__repr__", [](const g::Mechanism& x) {
        return "<pmloci.Mechanism " + x.name + ": " + std::to_string(x.legs.size()) + " legs, " +
               std::to_string(x.actuated_count()) + " actuated joints>";
      });

  m.def("load_mechanism", &g::load_mechanism, py::arg("path"),
        "Loads and validates a pmloci-mechanism/1 file (data/README.md). Raises MechanismFileError "
        "naming the file, the JSON path and the expected form.");
  m.def("parse_mechanism", &g::parse_mechanism, py::arg("text"), py::arg("origin") = "<string>",
        "Parses pmloci-mechanism/1 JSON text; `origin` names it in error messages.");
  m.def("data_dir", [] { return g::data_dir().string(); },
        "The data directory (mechanisms/, stiffness/): $PMLOCI_DATA_DIR, the installed "
        "<prefix>/share/pmloci, or the build tree's data/.");

  m.def("ik", &ik_arrays, py::arg("mechanism"), py::arg("poses"), py::arg("units") = py::none(),
        py::arg("euler") = "standard",
        "Inverse kinematics (eqs. (2.1)-(2.14)) of every row [x, y, z, phi, theta, psi] of an (N, 6) "
        "array in `units` (default the file's; Euler angles (1.1) or, euler=\"modified\", (3.17)).\n"
        "Returns a dict of arrays: reachable (N), failed_leg (N, 1-based, 0 if reachable), reason "
        "(list, as `pmloci ik`), actuated (N, k) in the angle unit in the order of actuated_names, joints (N, legs, "
        "4) theta1, theta2, theta3, delta_theta3 (NaN for a leg that does not close), leg_length "
        "(N, legs) M_i of (3.3) and rho (N, legs) of (2.5) in the length unit, units. One C++ loop, no Python loop.");
  m.def("jacobians", &jacobian_arrays, py::arg("mechanism"), py::arg("poses"),
        py::arg("units") = py::none(), py::arg("euler") = "standard",
        py::arg("characteristic_length") = py::none(),
        "J (eq. (2.29)), det A, det B (eqs. (4.5)-(4.7), (4.30)), det J and the dexterity index "
        "(section 3.5, L = characteristic_length in the length unit, default the file's) at every "
        "row of an (N, 6) pose array. Returns a dict: reachable (N), J (N, 6, 6), det_A, det_B, "
        "det_J, dexterity (N; NaN where unreachable), rows, units (the unit of each entry, as "
        "`pmloci jacobian`). One C++ loop, no Python loop.");
}

}  // namespace pmloci::python
