// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Refuses, with a status and a sentence, the parameters and meshes the method cannot process,
// before anything is computed or written: values out of range, empty, non-triangle, invalid or
// non-finite input. Non-manifold vertices (where the halfedge structure holds them), isolated
// vertices and degenerate faces are processed, not refused.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_INPUT_CHECKS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_INPUT_CHECKS_H

#include <CGAL/Polygon_mesh_processing/Developable_approximation_result.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/indexed_mesh.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/settings.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/without_isolated_vertices.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <string>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_approximation {

inline bool refuse(Developable_approximation_result& result, Developable_approximation_status status,
                   const std::string& message)
{
  result.status = status;
  result.message = message;
  return false;
}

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

template <typename TriangleMesh, typename VertexPointMap, typename GeomTraits>
bool check_input_mesh(const TriangleMesh& tmesh, const VertexPointMap& vpm, const GeomTraits& gt,
                      Developable_approximation_result& result)
{
  typedef boost::graph_traits<TriangleMesh> Graph_traits;

  if(faces(tmesh).empty())
    return refuse(result, Developable_approximation_status::EMPTY_MESH, "the mesh has no face");
  // Eigen's sparse matrices index with int.
  if(num_vertices(tmesh) >= std::size_t((std::numeric_limits<int>::max)()) ||
     num_faces(tmesh) >= std::size_t((std::numeric_limits<int>::max)()))
    return refuse(result, Developable_approximation_status::INVALID_MESH,
                  "the mesh has 2^31 or more vertices or faces");
  // Before anything walks around faces: a broken structure can make such walks endless.
  // Isolated vertices are allowed (they are left where they are).
  if(!is_valid_polygon_mesh_but_isolated_vertices(tmesh))
    return refuse(result, Developable_approximation_status::INVALID_MESH,
                  "the halfedge structure of the mesh is not valid (CGAL::is_valid_polygon_mesh())");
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
    return refuse(result, Developable_approximation_status::NOT_TRIANGLE_MESH,
                  std::to_string(non_triangles) + " face" + (non_triangles > 1 ? "s are not triangles" : " is not a triangle") +
                    ", the first at position " + std::to_string(first_position) +
                    " in faces(mesh), with " + std::to_string(first_sides) +
                    " sides; triangulate the mesh first (CGAL::Polygon_mesh_processing::triangulate_faces())");

  const auto x = gt.compute_x_3_object();
  const auto y = gt.compute_y_3_object();
  const auto z = gt.compute_z_3_object();
  std::size_t vertex_position = 0;
  for(typename Graph_traits::vertex_descriptor v : vertices(tmesh))
  {
    const auto p = get(vpm, v);
    if(!std::isfinite(CGAL::to_double(x(p))) || !std::isfinite(CGAL::to_double(y(p))) ||
       !std::isfinite(CGAL::to_double(z(p))))
      return refuse(result, Developable_approximation_status::NON_FINITE_COORDINATES,
                    "the vertex at position " + std::to_string(vertex_position) +
                      " in vertices(mesh) has a NaN or infinite coordinate");
    ++vertex_position;
  }

  return true;
}

} // namespace Developable_approximation
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_INPUT_CHECKS_H
