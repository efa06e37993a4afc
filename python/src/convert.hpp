#pragma once
/// \file convert.hpp
/// Conversions between Python/numpy values and the library's types, shared by the bindings.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "geometry/mechanism.hpp"
#include "geometry/orientation.hpp"
#include "geometry/pose.hpp"
#include "geometry/units.hpp"

namespace pmloci::python {
namespace py = pybind11;

/// A float64 array, C-contiguous (numpy converts other inputs).
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// `units`: None (the mechanism file's units), "mm,deg"-style text or a (length, angle) tuple.
/// @throws std::invalid_argument naming the accepted forms.
geometry::Units resolve_units(const geometry::Mechanism& m, const py::object& units);

/// "standard" (eq. (1.1)) or "modified" (eq. (3.17)). @throws std::invalid_argument.
bool is_modified_euler(const std::string& euler);

/// Rows [x, y, z, phi, theta, psi] of an (N, 6) array (or one (6,) pose) in `units`, Euler
/// angles of the convention `euler`, as poses in m and rad.
/// @throws std::invalid_argument on a wrong shape or a non-finite value.
std::vector<geometry::Pose> poses_from_array(const Array& poses, const geometry::Units& units,
                                             const std::string& euler);

/// An orientation (phi, theta, psi) in `units` as a rotation matrix.
Eigen::Matrix3d rotation_from_array(const Array& orientation, const geometry::Units& units,
                                    const std::string& euler);

/// A new (N, ...) float64 array.
py::array_t<double> new_array(std::vector<py::ssize_t> shape);

/// fractions.Fraction("p/q").
py::object fraction(const std::string& rational);

/// The (length, angle) names, e.g. ("mm", "deg").
py::tuple units_tuple(const geometry::Units& units);

}  // namespace pmloci::python
