// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The input of surface_deviation(): the checks that make it refuse a mesh, with a sentence,
// before CGAL's distance code sees it (that code only has preconditions, which are assertions,
// and walks that a broken structure would make endless), and the bounding box of the points of
// the faces in double precision.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABILITY_MEASURES_DEVIATION_INPUT_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABILITY_MEASURES_DEVIATION_INPUT_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/without_isolated_vertices.h>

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

// Why `tmesh` (called `name` in the sentence) cannot be measured, or "" if it can: it has a face,
// a valid halfedge structure (isolated vertices allowed: CGAL 5.5 counts them invalid, CGAL 6
// does not), only triangles, and finite coordinates at every vertex (CGAL's distance code takes
// the bounding box of all of them, isolated vertices included).
template <typename TriangleMesh, typename VertexPointMap, typename GeomTraits>
std::string why_not_measurable(const TriangleMesh& tmesh, const VertexPointMap& vpm, const GeomTraits& gt,
                               const std::string& name)
{
  typedef boost::graph_traits<TriangleMesh> Graph_traits;

  if(faces(tmesh).empty())
    return "the " + name + " has no face";
  if(!Developable_approximation::is_valid_polygon_mesh_but_isolated_vertices(tmesh))
    return "the halfedge structure of the " + name + " is not valid (CGAL::is_valid_polygon_mesh())";
  std::size_t position = 0, non_triangles = 0, first_position = 0;
  for(typename Graph_traits::face_descriptor f : faces(tmesh))
  {
    if(halfedges_around_face(halfedge(f, tmesh), tmesh).size() != 3 && non_triangles++ == 0)
      first_position = position;
    ++position;
  }
  if(non_triangles > 0)
    return std::to_string(non_triangles) + " face" + (non_triangles > 1 ? "s" : "") + " of the " + name +
           (non_triangles > 1 ? " are not triangles" : " is not a triangle") + ", the first at position " +
           std::to_string(first_position) +
           " in faces(); triangulate it first (CGAL::Polygon_mesh_processing::triangulate_faces())";

  const auto x = gt.compute_x_3_object();
  const auto y = gt.compute_y_3_object();
  const auto z = gt.compute_z_3_object();
  position = 0;
  for(typename Graph_traits::vertex_descriptor v : vertices(tmesh))
  {
    const auto p = get(vpm, v);
    if(!std::isfinite(CGAL::to_double(x(p))) || !std::isfinite(CGAL::to_double(y(p))) ||
       !std::isfinite(CGAL::to_double(z(p))))
      return "the vertex at position " + std::to_string(position) + " in vertices() of the " + name +
             " has a NaN or infinite coordinate";
    ++position;
  }
  return std::string();
}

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

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABILITY_MEASURES_DEVIATION_INPUT_H
