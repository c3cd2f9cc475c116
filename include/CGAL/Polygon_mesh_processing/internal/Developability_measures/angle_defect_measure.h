// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What angle_defects() and angle_defect_statistics() share: the checks of their input and the
// statistics of the angle defects of the interior vertices.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABILITY_MEASURES_ANGLE_DEFECT_MEASURE_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABILITY_MEASURES_ANGLE_DEFECT_MEASURE_H

#include <CGAL/Polygon_mesh_processing/Developability_measures_result.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/angle_defect.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/mesh_checks.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/outcome.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developability_measures {

// The statistics of the angle defects of `pmesh`, after its checks; `visit(v, signed defect)` is
// called for each interior vertex v, in the order of vertices(pmesh), once the checks are passed.
template <typename PolygonMesh, typename VertexPointMap, typename GeomTraits, typename Visit>
Angle_defect_statistics measure_angle_defects(const PolygonMesh& pmesh, const VertexPointMap& vpm,
                                              const GeomTraits& gt, double threshold, const Visit& visit)
{
  Angle_defect_statistics s;
  if(!(threshold >= 0))
  {
    std::ostringstream why;
    why << "named parameter angle_defect_threshold must be >= 0 (got " << threshold << ")";
    Developable_common::refuse(s, Angle_defect_status::INVALID_PARAMETER, why.str());
    return s;
  }
  if(!Developable_common::check_mesh<Developable_common::Faces_accepted::POLYGONS>(pmesh, vpm, gt, "mesh", s))
    return s;

  // A defect that is not finite (coordinates so large that products overflow) counts as an
  // interior vertex above the threshold and is left out of the other figures.
  std::vector<double> defects;
  Developable_common::for_each_interior_angle_defect(pmesh, vpm, gt, [&](const auto& v, std::size_t, double defect) {
    visit(v, defect);
    ++s.number_of_interior_vertices;
    if(std::isfinite(defect))
      defects.push_back(std::abs(defect));
  });
  for(double d : defects)
  {
    s.total += d;
    s.max = (std::max)(s.max, d);
    s.number_of_developable_vertices += d < threshold;
  }
  if(s.number_of_interior_vertices > 0)
    s.developable_fraction = double(s.number_of_developable_vertices) / double(s.number_of_interior_vertices);
  if(defects.empty())
    return s;
  s.mean = s.total / double(defects.size());
  std::sort(defects.begin(), defects.end());
  s.median = defects[defects.size() / 2];
  s.percentile_90 = defects[(defects.size() * 9) / 10];
  return s;
}

} // namespace Developability_measures
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABILITY_MEASURES_ANGLE_DEFECT_MEASURE_H
