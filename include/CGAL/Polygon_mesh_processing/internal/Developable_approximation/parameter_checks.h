// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Refuses, with a status and a sentence, the parameters the method cannot work with, before
// anything is computed or written: values out of range, and the settings that do not fit the mesh
// (the mesh itself is checked by Developable_common::check_mesh()).

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_PARAMETER_CHECKS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_PARAMETER_CHECKS_H

#include <CGAL/Polygon_mesh_processing/Developable_approximation_result.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/indexed_mesh.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/settings.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/outcome.h>

#include <cmath>
#include <string>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_approximation {

using Developable_common::refuse;

// The values of the named parameters, each in its range.
inline bool check_settings(const Settings& settings, Developable_approximation_result& result)
{
  const std::string invalid = settings.first_invalid_value();
  return invalid.empty() || refuse(result, Developable_approximation_status::INVALID_PARAMETER, invalid);
}

// The settings that depend on the mesh: the radius given in edge lengths becomes a radius, the
// deviation bound moves to the normalised frame, and a run without data term needs a fixed vertex
// in each component.
inline bool resolve_settings(const Settings& settings, const Indexed_mesh& mesh, Settings& resolved,
                             Developable_approximation_result& result)
{
  resolved = settings;
  resolved.maximum_deviation_normalized = settings.maximum_deviation * mesh.normalization.scale;
  if(settings.position_weight == 0 && settings.input_position_weight == 0 &&
     !every_component_has_a_constrained_vertex(mesh))
    return refuse(result, Developable_approximation_status::INVALID_PARAMETER,
                  "named parameters position_weight = 0 and input_position_weight = 0 require a constrained vertex in every "
                  "connected component of the mesh (otherwise the system is singular)");
  if(settings.relative_radius_given)
  {
    resolved.neighborhood_radius = settings.neighborhood_radius_in_edge_lengths * mean_edge_length(mesh);
    if(!(resolved.neighborhood_radius > 0) || !std::isfinite(resolved.neighborhood_radius))
      return refuse(result, Developable_approximation_status::INVALID_PARAMETER,
                    "named parameter neighborhood_radius_in_edge_lengths gives no positive radius on this mesh");
  }
  return true;
}

} // namespace Developable_approximation
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_PARAMETER_CHECKS_H
