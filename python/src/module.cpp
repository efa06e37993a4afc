/// \file module.cpp
/// The extension module pmloci._pmloci; the package pmloci (python/pmloci/__init__.py) re-exports
/// it. Lengths and angles are in `units` (default: the mechanism file's), as on the command line.
#include <pybind11/pybind11.h>

#include "geometry/mechanism_io.hpp"

namespace pmloci::python {
void bind_geometry(pybind11::module_& m);
void bind_loci(pybind11::module_& m);
void bind_exact(pybind11::module_& m);
void bind_symbolic(pybind11::module_& m);
void bind_stiffness(pybind11::module_& m);
}  // namespace pmloci::python

PYBIND11_MODULE(_pmloci, m) {
  m.doc() = "pmloci: singularity analysis of parallel manipulators with five-bar legs (Monsarrat 2001)";
  // A bad mechanism file: ValueError subclass; its message names the file, JSON path and the
  // expected form (geometry/mechanism_io.hpp). std::invalid_argument -> ValueError,
  // std::runtime_error -> RuntimeError (pybind11's translation), with the C++ messages.
  pybind11::register_exception<pmloci::geometry::MechanismFileError>(m, "MechanismFileError",
                                                                      PyExc_ValueError);
  m.attr("__version__") = PMLOCI_VERSION;
  pmloci::python::bind_geometry(m);
  pmloci::python::bind_loci(m);
  pmloci::python::bind_exact(m);
  pmloci::python::bind_symbolic(m);
  pmloci::python::bind_stiffness(m);
}
