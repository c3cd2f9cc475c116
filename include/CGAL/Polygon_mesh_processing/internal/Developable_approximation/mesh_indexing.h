// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The indexed mesh (indexed_mesh.h) made from a user's triangle mesh: the copy through BGL
// (Developable_common/indexed_triangle_mesh.h), then the orders of indexed_mesh_order.h, which the
// compiled library holds when it is linked.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_MESH_INDEXING_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_MESH_INDEXING_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/indexed_mesh.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/indexed_triangle_mesh.h>
#ifdef CGAL_DEVELOPABLE_APPROXIMATION_USE_LIBRARY
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/compiled_steps.h>
#else
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/indexed_mesh_order.h>
#endif

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_approximation {

// The points and constrained flags of the mesh's copy, and its triangles in the order of its
// faces, each turned to start at its smallest vertex index (same orientation), with the faces
// across their sides; later every row is sorted by index: the order of all sums then depends on
// the element order only, not on which halfedge the data structure stores for a face, so that
// Surface_mesh and Polyhedron_3 agree bit for bit.
template <typename TriangleMesh, typename VertexIsConstrainedMap>
void take_copy(Developable_common::Indexed_triangle_mesh& copy,
               const Developable_common::Mesh_descriptors<TriangleMesh>& descriptors,
               const VertexIsConstrainedMap& is_constrained, Indexed_mesh& m, std::vector<Triangle>& triangles,
               std::vector<std::array<Index, 3> >& across)
{
  m.points.swap(copy.points);
  m.is_constrained.reserve(descriptors.vertices.size());
  for(const auto& v : descriptors.vertices)
    m.is_constrained.push_back(get(is_constrained, v) ? 1 : 0);
  const std::size_t nf = copy.faces.size();
  triangles.resize(nf);
  across.resize(nf);
  for(std::size_t f = 0; f < nf; ++f)
  {
    const Triangle& t = copy.faces[f];
    const int first = int(std::min_element(t.begin(), t.end()) - t.begin());
    for(int k = 0; k < 3; ++k)
    {
      triangles[f][k] = t[(k + first) % 3];
      across[f][k] = copy.across[f][(k + first) % 3];
    }
  }
}

// Builds the indexed copy, and `vertex_of`, the user's vertex of each internal vertex index. All
// orders derive from the order of `vertices(tmesh)` and `faces(tmesh)` and the geometry only, so
// that two meshes built the same way (a Surface_mesh and a Polyhedron_3 read from one file) get
// the same indices. Preconditions (checked by the caller): a valid, non-empty triangle mesh with
// finite coordinates (isolated vertices allowed).
template <typename TriangleMesh, typename VertexPointMap, typename VertexIsConstrainedMap, typename GeomTraits>
Indexed_mesh make_indexed_mesh(const TriangleMesh& tmesh, const VertexPointMap& vpm,
                               const VertexIsConstrainedMap& is_constrained, const GeomTraits& gt,
                               std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& vertex_of)
{
  Indexed_mesh m;
  std::vector<Triangle> triangles;
  std::vector<std::array<Index, 3> > user_across; // by user face index
  {
    std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor> faces_in_order;
    for(typename boost::graph_traits<TriangleMesh>::face_descriptor f : faces(tmesh))
      faces_in_order.push_back(f);
    Developable_common::Indexed_triangle_mesh copy;
    Developable_common::Mesh_descriptors<TriangleMesh> descriptors;
    Developable_common::index_triangle_mesh(tmesh, vpm, gt, faces_in_order, copy, descriptors);
    take_copy(copy, descriptors, is_constrained, m, triangles, user_across);
    vertex_of.swap(descriptors.vertices);
  }
  const std::vector<Index> new_vertex_index = order_indexed_mesh(triangles, user_across, m);
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> user_vertex(vertex_of.size());
  for(std::size_t v = 0; v < vertex_of.size(); ++v)
    user_vertex[new_vertex_index[v]] = vertex_of[v];
  vertex_of.swap(user_vertex);
  return m;
}

} // namespace Developable_approximation
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_MESH_INDEXING_H
