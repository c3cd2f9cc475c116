// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The largest distance from a vertex of one triangle mesh to the surface of another: an AABB tree
// over the faces of the surface, one closest-point query per vertex, no sampling. The squared
// distances are the kernel's (exact with exact constructions); only the largest is rounded to double.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABILITY_MEASURES_VERTEX_TO_SURFACE_DISTANCE_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABILITY_MEASURES_VERTEX_TO_SURFACE_DISTANCE_H

#include <CGAL/version.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_tree.h>
// CGAL 6 renamed AABB_traits to AABB_traits_3 and deprecated the old header.
#if CGAL_VERSION_NR >= 1060000000
#include <CGAL/AABB_traits_3.h>
#else
#include <CGAL/AABB_traits.h>
#endif
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cmath>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developability_measures {

// max over the vertices v of `tmesh` that have a face of the distance from v to the faces of
// `surface`. Preconditions: `surface` has a face; both meshes are valid triangle meshes.
template <typename GeomTraits, typename TriangleMesh, typename VertexPointMap, typename SurfaceMesh,
          typename SurfaceVertexPointMap>
double max_vertex_to_surface_distance(const TriangleMesh& tmesh, const VertexPointMap& vpm,
                                      const SurfaceMesh& surface, const SurfaceVertexPointMap& surface_vpm)
{
  typedef AABB_face_graph_triangle_primitive<SurfaceMesh, SurfaceVertexPointMap> Primitive;
#if CGAL_VERSION_NR >= 1060000000
  typedef AABB_traits_3<GeomTraits, Primitive> Traits;
#else
  typedef AABB_traits<GeomTraits, Primitive> Traits;
#endif
  typedef AABB_tree<Traits> Tree;
  typedef boost::graph_traits<TriangleMesh> Graph_traits;

  Tree tree(faces(surface).begin(), faces(surface).end(), surface, surface_vpm);
  tree.build();
  tree.accelerate_distance_queries();

  // Compared in the kernel's number type: with exact constructions, the largest is found exactly.
  bool first = true;
  typename GeomTraits::FT largest(0);
  for(typename Graph_traits::vertex_descriptor v : vertices(tmesh))
  {
    if(halfedge(v, tmesh) == Graph_traits::null_halfedge()) // isolated: not on the surface
      continue;
    const typename GeomTraits::FT d = tree.squared_distance(get(vpm, v));
    if(first || d > largest)
      largest = d;
    first = false;
  }
  return std::sqrt(CGAL::to_double(largest));
}

} // namespace Developability_measures
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABILITY_MEASURES_VERTEX_TO_SURFACE_DISTANCE_H
