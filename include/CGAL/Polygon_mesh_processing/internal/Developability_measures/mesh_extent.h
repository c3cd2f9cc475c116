// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The extent of the input of surface_deviation(), in double precision: the bounding box of the
// points of the faces, which gives the reference's diagonal, and of all points, which CGAL's
// distance code takes (the checks that come before are the package's, in mesh_checks.h: CGAL's
// distance code only has preconditions, which are assertions, and walks that a broken structure
// would make endless).

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABILITY_MEASURES_MESH_EXTENT_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABILITY_MEASURES_MESH_EXTENT_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developability_measures {

struct Box
{
  double min[3] = { std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                    std::numeric_limits<double>::infinity() };
  double max[3] = { -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                    -std::numeric_limits<double>::infinity() };

  void add(double x, double y, double z)
  {
    const double p[3] = { x, y, z };
    for(int i = 0; i < 3; ++i)
    {
      min[i] = (std::min)(min[i], p[i]);
      max[i] = (std::max)(max[i], p[i]);
    }
  }
  void add(const Box& other)
  {
    add(other.min[0], other.min[1], other.min[2]);
    add(other.max[0], other.max[1], other.max[2]);
  }
  // The squared length of the diagonal, which overflows to infinity where its square root would not.
  double squared_diagonal() const
  {
    double s = 0;
    for(int i = 0; i < 3; ++i)
      s += (max[i] - min[i]) * (max[i] - min[i]);
    return s;
  }
};

// The axis-aligned bounding box of the vertices of the faces of `tmesh` (isolated vertices are no
// part of the surface), which gives the reference's diagonal; `of_all_vertices` grows to hold
// every vertex, isolated ones included, as CGAL's distance code takes their box.
template <typename TriangleMesh, typename VertexPointMap, typename GeomTraits>
Box bounding_box(const TriangleMesh& tmesh, const VertexPointMap& vpm, const GeomTraits& gt, Box& of_all_vertices)
{
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  const auto x = gt.compute_x_3_object();
  const auto y = gt.compute_y_3_object();
  const auto z = gt.compute_z_3_object();
  Box of_faces;
  for(typename Graph_traits::vertex_descriptor v : vertices(tmesh))
  {
    const auto p = get(vpm, v);
    const double px = CGAL::to_double(x(p)), py = CGAL::to_double(y(p)), pz = CGAL::to_double(z(p));
    of_all_vertices.add(px, py, pz);
    if(halfedge(v, tmesh) != Graph_traits::null_halfedge())
      of_faces.add(px, py, pz);
  }
  return of_faces;
}

} // namespace Developability_measures
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABILITY_MEASURES_MESH_EXTENT_H
