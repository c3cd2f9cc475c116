// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The numeric parameters of the method, their defaults (the paper's, section 4), their valid
// ranges, and the cone-angle schedule of eq. 3; the default visitor.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_SETTINGS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_SETTINGS_H

#include <CGAL/Polygon_mesh_processing/Developable_approximation_named_parameters.h>
#include <CGAL/Polygon_mesh_processing/Developable_approximation_result.h>

#include <CGAL/number_type_config.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_approximation {

struct Settings
{
  long long number_of_iterations = 100;
  double minimum_cone_angle = 2.5;  // degrees
  double initial_cone_angle = 25;   // degrees
  double cone_angle_decay = 0.95;
  double neighborhood_radius = 0.1; // in units of the mesh scaled to a unit-diameter sphere
  // If given, r is this many mean edge lengths of the input instead (resolved by
  // resolve_settings() once the mesh is indexed).
  bool relative_radius_given = false;
  double neighborhood_radius_in_edge_lengths = 0;
  double weight_falloff = 2;        // sigma of eq. 2
  double position_weight = 1e-3;    // lambda_pos of eq. 7
  double fairing_weight = 1e-5;     // lambda_fair of eq. 7
  double convergence_threshold = 1e-3;
  // Beyond the paper. A second data term, lambda_in M |V - V_input|^2, which pulls toward the
  // input (the paper's pulls toward the previous iterate, V of Algorithm 1, so it only slows the
  // drift); 0 leaves it out.
  double input_position_weight = 0;
  // The largest distance a vertex may move from its input position, in the user's units; after
  // each global step a vertex farther away is brought back onto the sphere of that radius. Every
  // point of a face then stays within it of the same point of the input face (the faces are
  // affine images), so it bounds the Hausdorff distance. Infinite: no bound.
  double maximum_deviation = std::numeric_limits<double>::infinity();
  // The same bound in the normalised frame (set by `resolve_settings()`).
  double maximum_deviation_normalized = std::numeric_limits<double>::infinity();
  // If given, a bound that follows the mesh: this ratio times the largest vertex deviation that a
  // first run, at the defaults (the paper's flow), reaches on it; the run with these settings then
  // starts from that first run's result, brought within the bound (flow_runs.h).
  bool maximum_deviation_ratio_given = false;
  double maximum_deviation_ratio = 0;

  // Whether eq. 3 has reached minimum_cone_angle at the 0-based iteration k. The convergence test
  // waits for it: without the wait, the test stopped runs after 3-15 iterations at 12-23 degrees,
  // so that minimum_cone_angle changed nothing; with it, the developable fraction rose on all
  // seven meshes of the benchmark `developable_approximation_quality`. The paper's runs (a fixed
  // number of iterations) have convergence_threshold = 0, which the wait does not change.
  bool at_minimum_cone_angle(std::size_t k) const
  {
    return initial_cone_angle * std::pow(cone_angle_decay, double(k)) <= minimum_cone_angle;
  }

  // Eq. 3, in radians, for the 0-based iteration k.
  double cone_angle(std::size_t k) const
  {
    const double degrees = (std::max)(initial_cone_angle * std::pow(cone_angle_decay, double(k)),
                                      minimum_cone_angle);
    return degrees * (CGAL_PI / 180.);
  }

  // Returns an empty string if every value is in its range, else a sentence naming the first
  // value that is not.
  std::string first_invalid_value() const
  {
    std::ostringstream out;
    auto check = [&out](bool ok, const char* name, double value, const char* range) {
      if(!ok && out.tellp() == 0)
        out << "named parameter " << name << " = " << value << " is invalid: it must be " << range;
    };
    auto finite = [](double x) { return std::isfinite(x); };
    check(number_of_iterations >= 0, "number_of_iterations", double(number_of_iterations), ">= 0");
    check(finite(minimum_cone_angle) && minimum_cone_angle > 0 && minimum_cone_angle <= 180,
          "minimum_cone_angle", minimum_cone_angle, "in (0, 180] degrees");
    check(finite(initial_cone_angle) && initial_cone_angle > 0 && initial_cone_angle <= 180,
          "initial_cone_angle", initial_cone_angle, "in (0, 180] degrees");
    check(!(minimum_cone_angle > initial_cone_angle), "minimum_cone_angle", minimum_cone_angle,
          "at most initial_cone_angle");
    check(finite(cone_angle_decay) && cone_angle_decay > 0 && cone_angle_decay <= 1,
          "cone_angle_decay", cone_angle_decay, "in (0, 1]");
    check(finite(neighborhood_radius) && neighborhood_radius > 0,
          "neighborhood_radius", neighborhood_radius, "finite and > 0");
    check(!relative_radius_given || (finite(neighborhood_radius_in_edge_lengths) && neighborhood_radius_in_edge_lengths > 0),
          "neighborhood_radius_in_edge_lengths", neighborhood_radius_in_edge_lengths, "finite and > 0");
    check(finite(weight_falloff) && weight_falloff > 0,
          "weight_falloff", weight_falloff, "finite and > 0");
    check(finite(position_weight) && position_weight >= 0,
          "position_weight", position_weight, "finite and >= 0");
    check(finite(fairing_weight) && fairing_weight >= 0,
          "fairing_weight", fairing_weight, "finite and >= 0");
    check(finite(convergence_threshold) && convergence_threshold >= 0,
          "convergence_threshold", convergence_threshold, "finite and >= 0 (0 disables the test)");
    check(finite(input_position_weight) && input_position_weight >= 0,
          "input_position_weight", input_position_weight, "finite and >= 0");
    check(maximum_deviation > 0, "maximum_deviation", maximum_deviation, "> 0");
    check(!maximum_deviation_ratio_given || (finite(maximum_deviation_ratio) && maximum_deviation_ratio > 0),
          "maximum_deviation_ratio", maximum_deviation_ratio, "finite and > 0");
    return out.str();
  }
};

// The visitor of a run without visitor (the default of the named parameter `visitor`).
struct Continue_always
{
  bool operator()(const Developable_approximation_iteration&) const { return true; }
};

template <typename NamedParameters>
Settings settings_from_named_parameters(const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  namespace np_tags = Developable_common::internal_np;

  Settings s;
  s.number_of_iterations = static_cast<long long>(
    choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), s.number_of_iterations));
  s.minimum_cone_angle = choose_parameter(get_parameter(np, np_tags::minimum_cone_angle), s.minimum_cone_angle);
  s.initial_cone_angle = choose_parameter(get_parameter(np, np_tags::initial_cone_angle), s.initial_cone_angle);
  s.cone_angle_decay = choose_parameter(get_parameter(np, np_tags::cone_angle_decay), s.cone_angle_decay);
  s.neighborhood_radius = choose_parameter(get_parameter(np, np_tags::neighborhood_radius), s.neighborhood_radius);
  typedef typename CGAL::internal_np::Lookup_named_param_def<
    np_tags::neighborhood_radius_in_edge_lengths_t, NamedParameters, CGAL::internal_np::Param_not_found>::type Relative_radius;
  s.relative_radius_given = !std::is_same<Relative_radius, CGAL::internal_np::Param_not_found>::value;
  if(s.relative_radius_given)
    s.neighborhood_radius_in_edge_lengths =
      choose_parameter(get_parameter(np, np_tags::neighborhood_radius_in_edge_lengths), 0.);
  s.weight_falloff = choose_parameter(get_parameter(np, np_tags::weight_falloff), s.weight_falloff);
  s.position_weight = choose_parameter(get_parameter(np, np_tags::position_weight), s.position_weight);
  s.fairing_weight = choose_parameter(get_parameter(np, np_tags::fairing_weight), s.fairing_weight);
  s.convergence_threshold =
    choose_parameter(get_parameter(np, np_tags::convergence_threshold), s.convergence_threshold);
  s.input_position_weight =
    choose_parameter(get_parameter(np, np_tags::input_position_weight), s.input_position_weight);
  s.maximum_deviation = choose_parameter(get_parameter(np, np_tags::maximum_deviation), s.maximum_deviation);
  typedef typename CGAL::internal_np::Lookup_named_param_def<
    np_tags::maximum_deviation_ratio_t, NamedParameters, CGAL::internal_np::Param_not_found>::type Deviation_ratio;
  s.maximum_deviation_ratio_given = !std::is_same<Deviation_ratio, CGAL::internal_np::Param_not_found>::value;
  if(s.maximum_deviation_ratio_given)
    s.maximum_deviation_ratio = choose_parameter(get_parameter(np, np_tags::maximum_deviation_ratio), 0.);
  return s;
}

} // namespace Developable_approximation
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_SETTINGS_H
