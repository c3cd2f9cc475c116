// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The flow of Algorithm 1 with the default solver and either concurrency, behind a signature that
// names no user type: the step of developable_approximation() that the compiled library holds.
// Only the library compiles it (a header-only translation unit runs Developability_flow directly,
// with any solver).

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_DEFAULT_FLOW_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_DEFAULT_FLOW_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/compiled_steps.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/default_solver.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/flow_runs.h>

#include <CGAL/tags.h>

#include <Eigen/Core>

#include <vector>

#include <CGAL/Polygon_mesh_processing/internal/Developable_common/compiled_linkage_begin.h>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_approximation {

// As developable_approximation() runs the flow: `points` receives the result, in the normalised
// frame, unless `result` says the run failed.
template <typename ConcurrencyTag>
void run_flow(const Indexed_mesh& mesh, const Settings& settings, const Iteration_visitor& visitor,
              Developable_approximation_result& result, std::vector<Eigen::Vector3d>& points)
{
  Iteration_visitor copy = visitor; // the runs take it by reference
  run_developability_flow<Default_solver, ConcurrencyTag>(mesh, settings, Default_solver(), copy, result, points);
}

CGAL_DEVELOPABLE_APPROXIMATION_COMPILED_STEP
void run_flow_with_default_solver(const Indexed_mesh& mesh, const Settings& settings, bool parallel,
                                  const Iteration_visitor& visitor, Developable_approximation_result& result,
                                  std::vector<Eigen::Vector3d>& points)
{
  if(parallel)
    run_flow<CGAL::Parallel_if_available_tag>(mesh, settings, visitor, result, points);
  else
    run_flow<CGAL::Sequential_tag>(mesh, settings, visitor, result, points);
}

} // namespace Developable_approximation
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#include <CGAL/Polygon_mesh_processing/internal/Developable_common/compiled_linkage_end.h>

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_DEFAULT_FLOW_H
