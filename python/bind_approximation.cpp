// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// developable_approximation() and its quality preset, on NumPy arrays.

#include "binding_results.h"

#include <CGAL/Polygon_mesh_processing/developable_approximation.h>

#include <limits>

namespace developable_python {

namespace {

typedef PMP::internal::Developable_approximation::Settings Settings;

// The method's parameters as the keyword arguments give them.
struct Method
{
  long long number_of_iterations;
  double minimum_cone_angle, initial_cone_angle, cone_angle_decay, neighborhood_radius;
  std::optional<double> neighborhood_radius_in_edge_lengths;
  double weight_falloff, position_weight, fairing_weight, convergence_threshold, input_position_weight, maximum_deviation;
  std::optional<double> maximum_deviation_ratio;
};

// Calls the Python callback with the GIL held; a False (or any false value but None) stops the
// run, and so does an exception, which is kept on the thread and raised once the run is over.
struct Python_visitor
{
  py::object* callback;
  bool* raised;

  bool operator()(const PMP::Developable_approximation_iteration& iteration) const
  {
    if(callback->is_none())
      return true;
    py::gil_scoped_acquire acquire;
    try
    {
      const py::object answer = (*callback)(iteration);
      return answer.is_none() || py::bool_(answer);
    }
    catch(py::error_already_set& error)
    {
      error.restore();
      *raised = true;
      return false;
    }
  }
};

py::tuple approximate(py::handle V_object, py::handle F_object, const Method& method, py::handle constrained,
                      py::object callback, long long number_of_threads)
{
  const Real_array V = real_array(V_object, "V", 3);
  const Index_array F = index_array(F_object, "F", 3);
  const std::vector<char> is_constrained = vertex_mask(constrained, "vertex_is_constrained", std::size_t(V.shape(0)));
  if(!callback.is_none() && !PyCallable_Check(callback.ptr()))
    refuse("INVALID_PARAMETER", "callback must be callable or None");
  const Mesh_arrays arrays = mesh_arrays(V, F);
  Mesh mesh;
  PMP::Developable_approximation_result result;
  bool raised = false;
  {
    py::gil_scoped_release release;
    make_mesh(arrays, mesh);
    auto fixed = mesh.add_property_map<Vertex, bool>("v:developable_python_fixed", false).first;
    for(const Vertex v : mesh.vertices())
      fixed[v] = is_constrained[v.idx()] != 0;
    const Thread_limit limit(number_of_threads);
    const auto np = CGAL::parameters::developable_approximation_parameters()
                      .number_of_iterations(method.number_of_iterations)
                      .minimum_cone_angle(method.minimum_cone_angle)
                      .initial_cone_angle(method.initial_cone_angle)
                      .cone_angle_decay(method.cone_angle_decay)
                      .weight_falloff(method.weight_falloff)
                      .position_weight(method.position_weight)
                      .fairing_weight(method.fairing_weight)
                      .convergence_threshold(method.convergence_threshold)
                      .input_position_weight(method.input_position_weight)
                      .maximum_deviation(method.maximum_deviation)
                      .vertex_is_constrained_map(fixed)
                      .visitor(Python_visitor{ &callback, &raised });
    // neighborhood_radius_in_edge_lengths replaces neighborhood_radius when given at all;
    // maximum_deviation_ratio makes two runs when given at all.
    auto with_radius = [&method, &mesh](const auto& parameters) {
      return method.neighborhood_radius_in_edge_lengths
               ? PMP::developable_approximation(
                   mesh, parameters.neighborhood_radius_in_edge_lengths(*method.neighborhood_radius_in_edge_lengths))
               : PMP::developable_approximation(mesh, parameters.neighborhood_radius(method.neighborhood_radius));
    };
    result = method.maximum_deviation_ratio ? with_radius(np.maximum_deviation_ratio(*method.maximum_deviation_ratio))
                                            : with_radius(np);
  }
  if(raised)
    throw py::error_already_set();
  refuse_unless(result, approximation_status_names);
  return py::make_tuple(points_array(mesh), result);
}

} // namespace

void register_approximation(py::module_& m)
{
  using namespace pybind11::literals;
  const Settings defaults;
  m.def(
    "developable_approximation",
    [](Array_like V, Array_like F, long long number_of_iterations, double minimum_cone_angle,
       double initial_cone_angle, double cone_angle_decay, double neighborhood_radius,
       std::optional<double> neighborhood_radius_in_edge_lengths, double weight_falloff, double position_weight,
       double fairing_weight, double convergence_threshold, double input_position_weight, double maximum_deviation,
       std::optional<double> maximum_deviation_ratio, Optional_array_like vertex_is_constrained,
       Optional_callback callback, long long number_of_threads) {
      const Method method{ number_of_iterations, minimum_cone_angle, initial_cone_angle, cone_angle_decay,
                           neighborhood_radius, neighborhood_radius_in_edge_lengths, weight_falloff,
                           position_weight, fairing_weight, convergence_threshold, input_position_weight,
                           maximum_deviation, maximum_deviation_ratio };
      return approximate(V, F, method, vertex_is_constrained, callback, number_of_threads);
    },
    "V"_a, "F"_a, py::kw_only(), "number_of_iterations"_a = defaults.number_of_iterations,
    "minimum_cone_angle"_a = defaults.minimum_cone_angle, "initial_cone_angle"_a = defaults.initial_cone_angle,
    "cone_angle_decay"_a = defaults.cone_angle_decay, "neighborhood_radius"_a = defaults.neighborhood_radius,
    "neighborhood_radius_in_edge_lengths"_a = py::none(), "weight_falloff"_a = defaults.weight_falloff,
    "position_weight"_a = defaults.position_weight, "fairing_weight"_a = defaults.fairing_weight,
    "convergence_threshold"_a = defaults.convergence_threshold,
    "input_position_weight"_a = defaults.input_position_weight, "maximum_deviation"_a = defaults.maximum_deviation,
    "maximum_deviation_ratio"_a = py::none(), "vertex_is_constrained"_a = py::none(), "callback"_a = py::none(), "number_of_threads"_a = 0,
    R"(Deforms the triangle mesh (V, F) into a nearby piecewise developable one by Gauss image thinning
(CGAL::Polygon_mesh_processing::developable_approximation()); returns (new V, result).

V: (n, 3) reals (float64 or float32, any layout; copied). F: (m, 3) integers of any width.
The keyword arguments are the C++ named parameters, with their defaults (angles in degrees;
neighborhood_radius in the unit-diameter frame; maximum_deviation in mesh units, inf: no bound;
neighborhood_radius_in_edge_lengths, if given, replaces neighborhood_radius; maximum_deviation_ratio,
if given, first runs at the defaults and bounds the deviation by that ratio of the first run's largest
one, as the C++ named parameter does).
vertex_is_constrained: a boolean mask of n values or an array of vertex indices that stay put.
callback(iteration: Developable_approximation_iteration) is called after every iteration; a False
return stops the run (result.stopped_by_visitor), an exception stops it and is raised again.
number_of_threads: at most that many threads (0: all cores); the result does not depend on it.
The GIL is released during the computation. Raises developable.Error (a ValueError) with the
package's message if the mesh or a parameter is refused; V and F are never modified.)");

  m.def(
    "developable_approximation_quality_parameters",
    [](std::optional<double> maximum_deviation) {
      // Read from the C++ presets, so that the two cannot differ.
      namespace impl = PMP::internal::Developable_approximation;
      if(maximum_deviation)
      {
        const Settings preset = impl::settings_from_named_parameters(
          CGAL::parameters::developable_approximation_quality_parameters(*maximum_deviation));
        return py::dict("minimum_cone_angle"_a = preset.minimum_cone_angle,
                        "position_weight"_a = preset.position_weight,
                        "input_position_weight"_a = preset.input_position_weight,
                        "convergence_threshold"_a = preset.convergence_threshold,
                        "maximum_deviation"_a = preset.maximum_deviation);
      }
      const Settings preset =
        impl::settings_from_named_parameters(CGAL::parameters::developable_approximation_quality_parameters());
      return py::dict("minimum_cone_angle"_a = preset.minimum_cone_angle,
                      "initial_cone_angle"_a = preset.initial_cone_angle,
                      "position_weight"_a = preset.position_weight,
                      "input_position_weight"_a = preset.input_position_weight,
                      "convergence_threshold"_a = preset.convergence_threshold,
                      "number_of_iterations"_a = preset.number_of_iterations,
                      "maximum_deviation_ratio"_a = preset.maximum_deviation_ratio);
    },
    "maximum_deviation"_a = py::none(),
    R"(The quality preset (C++ developable_approximation_quality_parameters()) as keyword arguments:
developable_approximation(V, F, **developable_approximation_quality_parameters()), whose deviation bound
follows the mesh (0.37 x the largest deviation of a first run at the defaults); with d, the preset with
that fixed tolerance: no vertex moves farther than d (mesh units) from its input position. Further
keywords override it:
developable_approximation(V, F, **{**developable_approximation_quality_parameters(), "maximum_deviation": 0.5}).)");
}

} // namespace developable_python
