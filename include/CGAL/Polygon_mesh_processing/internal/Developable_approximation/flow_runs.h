// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// How developable_approximation() runs the flow: once, or, with the named parameter
// `maximum_deviation_ratio`, twice: a first run at the defaults measures how far the paper's flow
// moves this mesh, and a second run, with the user's settings, starts from its result brought
// within the ratio of that distance and stays within it.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_FLOW_RUNS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_FLOW_RUNS_H

#include <CGAL/Polygon_mesh_processing/Developable_approximation_result.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/developability_flow.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/indexed_mesh.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/settings.h>

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_approximation {

// The settings of the first run of `maximum_deviation_ratio`: the defaults (the paper's flow with
// the default convergence test, no bound, no pull toward the input), with the given neighbourhood,
// weight falloff and fairing, which shape the flow on this mesh rather than say how far it goes.
inline Settings reference_run_settings(const Settings& settings)
{
  Settings reference;
  reference.neighborhood_radius = settings.neighborhood_radius; // resolved to the mesh
  reference.weight_falloff = settings.weight_falloff;
  reference.fairing_weight = settings.fairing_weight;
  return reference;
}

// Runs the flow with `settings` (resolved) and `solver`; `points` receives the result, in the
// normalised frame, unless `result` says the run failed.
template <typename SparseSolver, typename ConcurrencyTag, typename Visitor>
void run_developability_flow(const Indexed_mesh& mesh, const Settings& settings, const SparseSolver& solver,
                             Visitor& visitor, Developable_approximation_result& result,
                             std::vector<Eigen::Vector3d>& points)
{
  typedef Developability_flow<SparseSolver, ConcurrencyTag> Flow;
  if(!settings.maximum_deviation_ratio_given)
  {
    Flow flow(mesh, settings, solver);
    if(flow.set_up(result))
      flow.run(visitor, result);
    if(result)
      points = flow.points();
    return;
  }

  const Settings reference = reference_run_settings(settings);
  {
    Flow first(mesh, reference, solver);
    auto marked = [&visitor](const Developable_approximation_iteration& iteration) {
      Developable_approximation_iteration copy = iteration;
      copy.in_reference_run = true;
      return bool(visitor(static_cast<const Developable_approximation_iteration&>(copy)));
    };
    if(first.set_up(result))
      first.run(marked, result);
    if(!result)
      return;
    points = first.points();
  }
  const std::size_t first_iterations = result.number_of_iterations;
  result.reference_run_iterations = first_iterations;
  result.reference_run_max_deviation = result.max_deviation;
  if(result.stopped_by_visitor)
    return; // the mesh of the iteration the visitor stopped at, as for any run

  // The bound; a smaller maximum_deviation of the user's wins.
  Settings bounded = settings;
  bounded.maximum_deviation_normalized = (std::min)(settings.maximum_deviation_normalized,
                                                    settings.maximum_deviation_ratio * result.max_deviation);
  // Starting from the first run's result, within the bound, instead of from the input: the second
  // run then refines a surface that is already developable where the bound lets it be, and needs
  // fewer iterations (the benchmark `developable_approximation_quality` gives both costs).
  bring_within_deviation(points, mesh.points, bounded.maximum_deviation_normalized);
  result.number_of_iterations = 0;
  result.converged = false;
  result.max_deviation = largest_deviation(points, mesh.points);
  Flow second(mesh, bounded, solver);
  second.start_from(points);
  auto numbered = [&visitor, first_iterations](const Developable_approximation_iteration& iteration) {
    Developable_approximation_iteration copy = iteration;
    copy.iteration += first_iterations;
    return bool(visitor(static_cast<const Developable_approximation_iteration&>(copy)));
  };
  if(second.set_up(result))
    second.run(numbered, result);
  result.number_of_iterations += first_iterations;
  if(result)
    points = second.points();
}

} // namespace Developable_approximation
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_FLOW_RUNS_H
