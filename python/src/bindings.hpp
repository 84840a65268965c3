#pragma once
// The parts of the Python module cmcl (docs/python.md), each adding its functions to the
// extension module `_cmcl`; the Python package cmcl (python/cmcl/) builds its API on them.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>

namespace cmcl::python {

namespace py = pybind11;

/// compress, mmd, register_method and the random stream handed to a method.
void add_methods(py::module_& m);
/// cli, load_scenario and run.
void add_runs(py::module_& m);

/// An (N, 2) float64 array named `what`, checked as `cmcl compress` checks its points: finite,
/// within +-1e6 m, at least one row. Throws py::value_error naming the argument.
py::array_t<double, py::array::c_style> point_array(const py::handle& points, const std::string& what);

}  // namespace cmcl::python
