// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The package's result structures as read-only Python classes (the C++ field names; enumerations
// as the names of their enumerators), and the names of the status enumerations, by value.

#ifndef DEVELOPABLE_PYTHON_BINDING_RESULTS_H
#define DEVELOPABLE_PYTHON_BINDING_RESULTS_H

#include "binding_arrays.h"

#include <CGAL/Polygon_mesh_processing/Cut_pattern_result.h>
#include <CGAL/Polygon_mesh_processing/Developability_measures_result.h>
#include <CGAL/Polygon_mesh_processing/Developable_approximation_result.h>
#include <CGAL/Polygon_mesh_processing/Developable_patches_result.h>

namespace developable_python {

namespace PMP = CGAL::Polygon_mesh_processing;

// Indexed by the enumerators' values, which run from 0 in the order of their declarations.
extern const char* const approximation_status_names[];
extern const char* const angle_defect_status_names[];
extern const char* const surface_deviation_status_names[];
extern const char* const patches_status_names[];
extern const char* const cut_pattern_status_names[];
extern const char* const unfolding_method_names[];

// The pieces of a mesh as Python sees them (see the module's documentation of `Patches`).
struct Patches
{
  Index_array face_patch, seam_edges, fold_edges;
  Real_array fold_angles;
  py::object uv = py::none();
  PMP::Developable_patches_result report;
};

// `call(np)`, or `call(add(np, value))` if the optional value is given: a named parameter whose
// absence means something (a derived default, or no bound) is passed only when given. Each
// optional parameter doubles the instantiations of `call`.
template <typename NP, typename Add, typename Call>
auto with_optional(const NP& np, const std::optional<double>& value, Add add, Call call)
{
  return value ? call(add(np, *value)) : call(np);
}

// developable.Error, set by developable_module.cpp.
extern PyObject* error_type;

void register_results(py::module_& m);
void register_approximation(py::module_& m);
void register_measures(py::module_& m);
void register_pieces(py::module_& m);
void register_pattern(py::module_& m);

} // namespace developable_python

#endif // DEVELOPABLE_PYTHON_BINDING_RESULTS_H
