// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The way back from the normalised frame of the iterations to the user's mesh: the normalisation
// reported in the result, and the final points written into the user's point map, checked first
// so that nothing non-finite is ever written.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_USER_COORDINATES_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_USER_COORDINATES_H

#include <CGAL/Polygon_mesh_processing/Developable_approximation_result.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/indexed_mesh.h>

#include <boost/property_map/property_map.hpp>

#include <Eigen/Core>

#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_approximation {

inline void report_normalization(const Normalization& n, Developable_approximation_result& result)
{
  result.normalization_center = { { n.center.x(), n.center.y(), n.center.z() } };
  result.normalization_scale = n.scale;
}

// Writes `moved` (normalised, in the internal vertex order) into `vpm`, or nothing if a point does
// not map back to finite user coordinates (then `result` says so). `vertex_of` gives the user's
// vertex of each internal index. A vertex that did not move (constrained, or no iteration done)
// keeps its exact point rather than the round trip through the normalised frame.
template <typename VertexDescriptors, typename VertexPointMap>
void write_points_back(const std::vector<Eigen::Vector3d>& moved, const Indexed_mesh& mesh,
                       const VertexDescriptors& vertex_of, const VertexPointMap& vpm,
                       Developable_approximation_result& result)
{
  typedef typename boost::property_traits<VertexPointMap>::value_type Point;
  std::vector<Eigen::Vector3d> user_points(moved.size());
  for(std::size_t i = 0; i < moved.size(); ++i)
  {
    user_points[i] = mesh.normalization.to_user(moved[i]);
    if(!user_points[i].allFinite())
    {
      result.status = Developable_approximation_status::SOLVE_FAILED;
      result.message = "the result overflows the range of double in the mesh's coordinates";
      return;
    }
  }
  for(std::size_t i = 0; i < moved.size(); ++i)
    if(moved[i] != mesh.points[i])
      put(vpm, vertex_of[i], Point(user_points[i].x(), user_points[i].y(), user_points[i].z()));
}

} // namespace Developable_approximation
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_USER_COORDINATES_H
