// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The angle defect 2 pi - (sum of the corner angles) at each interior vertex of a polygon mesh,
// the discrete Gauss curvature by which developability is measured (angle_defects()) and by which
// the pieces decide where a patch may grow (segment_developable_patches()). Interior means: with an
// incident face, no border halfedge around it, and one umbrella of faces (a non-manifold vertex,
// where the halfedge structure holds one, has several; its angle sum means nothing).

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_ANGLE_DEFECT_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_ANGLE_DEFECT_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/number_type_config.h>

#include <cmath>
#include <cstddef>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_common {

// Calls visit(v, i, 2 pi - angle sum) for each interior vertex v, in the order of vertices(pmesh);
// i is the position of v in that order.
// Preconditions: a valid polygon mesh (walks around vertices must end).
template <typename PolygonMesh, typename VertexPointMap, typename GeomTraits, typename Visit>
void for_each_interior_angle_defect(const PolygonMesh& pmesh, const VertexPointMap& vpm,
                                    const GeomTraits& gt, const Visit& visit)
{
  typedef boost::graph_traits<PolygonMesh> Graph_traits;
  typedef typename Graph_traits::vertex_descriptor vertex_descriptor;
  typedef typename Graph_traits::halfedge_descriptor halfedge_descriptor;

  // A vertex has one umbrella when the walk around it meets every halfedge that points to it.
  auto pointing_to = get(CGAL::dynamic_vertex_property_t<std::size_t>(), pmesh);
  for(vertex_descriptor v : vertices(pmesh))
    put(pointing_to, v, 0);
  for(halfedge_descriptor h : halfedges(pmesh))
    put(pointing_to, target(h, pmesh), get(pointing_to, target(h, pmesh)) + 1);

  const auto x = gt.compute_x_3_object();
  const auto y = gt.compute_y_3_object();
  const auto z = gt.compute_z_3_object();
  struct Vector
  {
    double x, y, z;
  };
  auto vector_to = [&](vertex_descriptor from, vertex_descriptor to) {
    const auto p = get(vpm, from);
    const auto q = get(vpm, to);
    return Vector{ CGAL::to_double(x(q)) - CGAL::to_double(x(p)), CGAL::to_double(y(q)) - CGAL::to_double(y(p)),
                   CGAL::to_double(z(q)) - CGAL::to_double(z(p)) };
  };

  std::size_t position = 0;
  for(vertex_descriptor v : vertices(pmesh))
  {
    const std::size_t i = position++;
    if(halfedge(v, pmesh) == Graph_traits::null_halfedge()) // isolated
      continue;
    double angle_sum = 0;
    std::size_t around = 0;
    bool interior = true;
    for(halfedge_descriptor h : halfedges_around_target(v, pmesh))
    {
      ++around;
      if(is_border(h, pmesh))
      {
        interior = false;
        break;
      }
      // The corner at v of the face of h, between the edges to source(h) and to target(next(h)).
      const Vector a = vector_to(v, source(h, pmesh));
      const Vector b = vector_to(v, target(next(h, pmesh), pmesh));
      const double cx = a.y * b.z - a.z * b.y, cy = a.z * b.x - a.x * b.z, cz = a.x * b.y - a.y * b.x;
      angle_sum += std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), a.x * b.x + a.y * b.y + a.z * b.z);
    }
    if(interior && around == get(pointing_to, v))
      visit(v, i, 2 * CGAL_PI - angle_sum);
  }
}

} // namespace Developable_common
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_ANGLE_DEFECT_H
