// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The steps of developable_approximation() that the compiled library
// CGAL::Developable_approximation_library holds, declared for a translation unit that links it
// (CGAL_DEVELOPABLE_APPROXIMATION_USE_LIBRARY): they do not depend on the user's mesh type, so
// they are compiled once in the library instead of in every user's program. A header-only
// translation unit defines them inline instead (indexed_mesh_order.h, default_flow.h).

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_COMPILED_STEPS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_COMPILED_STEPS_H

#include <CGAL/Polygon_mesh_processing/Developable_approximation_result.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/indexed_mesh.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/settings.h>

#include <Eigen/Core>

#include <array>
#include <functional>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_approximation {

// The user's visitor, seen through a type the library knows.
typedef std::function<bool(const Developable_approximation_iteration&)> Iteration_visitor;

// indexed_mesh_order.h
std::vector<Index> order_indexed_mesh(std::vector<Triangle>& triangles, const std::vector<std::array<Index, 3> >& user_across,
                                      Indexed_mesh& m);

// default_flow.h
void run_flow_with_default_solver(const Indexed_mesh& mesh, const Settings& settings, bool parallel,
                                  const Iteration_visitor& visitor, Developable_approximation_result& result,
                                  std::vector<Eigen::Vector3d>& points);

} // namespace Developable_approximation
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_COMPILED_STEPS_H
