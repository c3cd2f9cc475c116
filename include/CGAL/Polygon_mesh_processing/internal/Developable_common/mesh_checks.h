// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The checks every function of the package makes of a mesh before it reads anything else of it,
// so that it refuses, with a status and a sentence, what it cannot process: no face, a broken
// halfedge structure (checked first: walks around a broken face or vertex may never end), a face
// that is not a triangle (where triangles are needed), a NaN or infinite coordinate. Isolated
// vertices are allowed, non-manifold vertices where the halfedge structure holds them, and
// degenerate faces.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_MESH_CHECKS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_MESH_CHECKS_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_common/outcome.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/without_isolated_vertices.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_common {

// The faces a function takes.
enum class Faces_accepted
{
  TRIANGLES, // refuses other faces with NOT_TRIANGLE_MESH
  POLYGONS
};

// Checks `tmesh` (called `name` in the messages: "mesh", "reference") and returns true, or sets
// the status and message of `result` and returns false. The status enum of `Result` has the
// values EMPTY_MESH, INVALID_MESH, NON_FINITE_COORDINATES and, where triangles are required,
// NOT_TRIANGLE_MESH.
template <Faces_accepted accepted, typename Result, typename PolygonMesh, typename VertexPointMap, typename GeomTraits>
bool check_mesh(const PolygonMesh& tmesh, const VertexPointMap& vpm, const GeomTraits& gt, const std::string& name,
                Result& result)
{
  typedef boost::graph_traits<PolygonMesh> Graph_traits;
  typedef decltype(Result::status) Status;

  if(faces(tmesh).empty())
    return refuse(result, Status::EMPTY_MESH, "the " + name + " has no face");
  // The package indexes elements with 32-bit integers, Eigen's sparse matrices with int.
  if(num_vertices(tmesh) >= std::size_t((std::numeric_limits<int>::max)()) ||
     num_faces(tmesh) >= std::size_t((std::numeric_limits<int>::max)()))
    return refuse(result, Status::INVALID_MESH, "the " + name + " has 2^31 or more vertices or faces");
  if(!is_valid_polygon_mesh_but_isolated_vertices(tmesh))
    return refuse(result, Status::INVALID_MESH,
                  "the halfedge structure of the " + name + " is not valid (CGAL::is_valid_polygon_mesh())");
  if constexpr(accepted == Faces_accepted::TRIANGLES)
  {
    // As CGAL::is_triangle_mesh(), but saying which face (the structure is valid: walks end).
    std::size_t position = 0, non_triangles = 0, first_position = 0, first_sides = 0;
    for(typename Graph_traits::face_descriptor f : faces(tmesh))
    {
      const std::size_t sides = halfedges_around_face(halfedge(f, tmesh), tmesh).size();
      if(sides != 3 && non_triangles++ == 0)
      {
        first_position = position;
        first_sides = sides;
      }
      ++position;
    }
    if(non_triangles > 0)
      return refuse(result, Status::NOT_TRIANGLE_MESH,
                    std::to_string(non_triangles) +
                      (non_triangles > 1 ? " faces are not triangles" : " face is not a triangle") +
                      ", the first at position " + std::to_string(first_position) + " in faces(" + name +
                      "), with " + std::to_string(first_sides) + " sides; triangulate the " + name +
                      " first (CGAL::Polygon_mesh_processing::triangulate_faces())");
  }

  const auto x = gt.compute_x_3_object();
  const auto y = gt.compute_y_3_object();
  const auto z = gt.compute_z_3_object();
  std::size_t position = 0;
  for(typename Graph_traits::vertex_descriptor v : vertices(tmesh))
  {
    const auto p = get(vpm, v);
    if(!std::isfinite(CGAL::to_double(x(p))) || !std::isfinite(CGAL::to_double(y(p))) ||
       !std::isfinite(CGAL::to_double(z(p))))
      return refuse(result, Status::NON_FINITE_COORDINATES,
                    "the vertex at position " + std::to_string(position) + " in vertices(" + name +
                      ") has a NaN or infinite coordinate");
    ++position;
  }
  return true;
}

} // namespace Developable_common
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_MESH_CHECKS_H
