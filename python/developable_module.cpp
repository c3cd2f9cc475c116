// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The Python module `developable`: the package's chain (approximation, measures, pieces, cut
// pattern) on NumPy arrays, built from the same headers as the C++ programs.

#include "binding_results.h"

namespace developable_python {
PyObject* error_type = nullptr;
} // namespace developable_python

PYBIND11_MODULE(developable, m)
{
  using namespace developable_python;
  m.doc() = "Piecewise developable approximation of triangle meshes (Binninger et al., SGP 2021), "
            "their measures, flat pieces and cut patterns, on NumPy arrays: V (n, 3) reals, F (m, 3) "
            "integers. The functions are those of the C++ package CGAL::Polygon_mesh_processing, with "
            "their named parameters as keyword arguments.";
  m.attr("__version__") = DEVELOPABLE_PYTHON_VERSION;

  // A ValueError, so that `except ValueError` catches refusals; `status` names the C++ status.
  error_type = PyErr_NewExceptionWithDoc(
    "developable.Error",
    "A refused input or parameter: the package's message; `status` is the name of the C++ status "
    "(e.g. \"INVALID_PARAMETER\"), or \"INVALID_ARRAY\" for an array of the wrong shape or type.",
    PyExc_ValueError, nullptr);
  m.attr("Error") = py::handle(error_type);
  py::register_exception_translator([](std::exception_ptr p) {
    try
    {
      if(p)
        std::rethrow_exception(p);
    }
    catch(const Refusal& refusal)
    {
      py::object error = py::reinterpret_steal<py::object>(PyObject_CallFunction(error_type, "s", refusal.message.c_str()));
      if(!error)
        return; // the call set its own exception
      error.attr("status") = refusal.status;
      PyErr_SetObject(error_type, error.ptr());
    }
  });

  register_results(m);
  register_approximation(m);
  register_measures(m);
  register_pieces(m);
  register_pattern(m);
}
