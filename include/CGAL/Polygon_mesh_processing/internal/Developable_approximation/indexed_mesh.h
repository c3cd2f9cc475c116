// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The flat, index-based copy of a triangle mesh that the iterations work on: vertex positions in
// the normalised frame of the paper, faces as vertex-index triples, constrained-vertex flags, and
// the face adjacency of the neighbourhood search. It is built once through BGL, so the hot loops
// neither call property maps nor allocate.

#ifndef CGAL_PMP_INTERNAL_DEVELOPABLE_APPROXIMATION_INDEXED_MESH_H
#define CGAL_PMP_INTERNAL_DEVELOPABLE_APPROXIMATION_INDEXED_MESH_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/settings.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <Eigen/Core>

#include <boost/pending/disjoint_sets.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_approximation {

typedef std::uint32_t Index;
typedef std::array<Index, 3> Triangle;

// Compressed rows: the entries of row i are entries[offsets[i]] .. entries[offsets[i+1]-1].
struct Compressed_rows
{
  std::vector<Index> offsets{ 0 };
  std::vector<Index> entries;

  void end_row()
  {
    std::sort(entries.begin() + offsets.back(), entries.end());
    offsets.push_back(static_cast<Index>(entries.size()));
  }
};

// Maps the user's coordinates to the frame of the paper (vertex centroid at the origin, farthest
// vertex at distance 0.5, as the authors' code does), and back.
struct Normalization
{
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double scale = 1; // normalised = (user - center) * scale

  Eigen::Vector3d to_normalized(const Eigen::Vector3d& p) const { return (p - center) * scale; }
  Eigen::Vector3d to_user(const Eigen::Vector3d& q) const { return q / scale + center; }
};

struct Indexed_mesh
{
  std::vector<Eigen::Vector3d> points; // normalised
  std::vector<Triangle> faces;
  std::vector<char> is_constrained;    // never moved
  Compressed_rows edge_neighbors; // per face: the faces across its edges
  Compressed_rows vertex_faces;   // per vertex: its incident faces
  Normalization normalization;
};

// Builds the indexed copy. `vertex_index` and `face_index` are writable maps that receive dense
// indices in the order of `vertices(tmesh)` and `faces(tmesh)`, so that two meshes built the same
// way (a Surface_mesh and a Polyhedron_3 read from one file) get the same indices.
// Preconditions (checked by the caller): a valid, non-empty triangle mesh with finite coordinates
// and no isolated vertex.
template <typename TriangleMesh, typename VertexPointMap, typename VertexIsConstrainedMap,
          typename VertexIndexMap, typename FaceIndexMap, typename GeomTraits>
Indexed_mesh make_indexed_mesh(const TriangleMesh& tmesh,
                               const VertexPointMap& vpm,
                               const VertexIsConstrainedMap& is_constrained,
                               VertexIndexMap& vertex_index,
                               FaceIndexMap& face_index,
                               const GeomTraits& gt)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::face_descriptor face_descriptor;

  Indexed_mesh m;
  const auto x = gt.compute_x_3_object();
  const auto y = gt.compute_y_3_object();
  const auto z = gt.compute_z_3_object();

  Index i = 0;
  for(vertex_descriptor v : vertices(tmesh))
  {
    put(vertex_index, v, i++);
    const auto p = get(vpm, v);
    m.points.emplace_back(CGAL::to_double(x(p)), CGAL::to_double(y(p)), CGAL::to_double(z(p)));
    m.is_constrained.push_back(get(is_constrained, v) ? 1 : 0);
  }

  Index fi = 0;
  for(face_descriptor f : faces(tmesh))
  {
    put(face_index, f, fi++);
    Triangle t;
    int k = 0;
    for(vertex_descriptor v : vertices_around_face(halfedge(f, tmesh), tmesh))
      t[k++] = static_cast<Index>(get(vertex_index, v));
    // Start at the smallest index (same orientation), and below sort every row by index: the
    // order of all sums then depends on the element order only, not on which halfedge the data
    // structure stores for a face or a vertex, so Surface_mesh and Polyhedron_3 agree bit for bit.
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    m.faces.push_back(t);
  }

  // Normalisation: the centroid of the vertices, and their farthest distance from it.
  Normalization& n = m.normalization;
  for(const Eigen::Vector3d& p : m.points)
    n.center += p;
  n.center /= double(m.points.size());
  double radius = 0;
  for(const Eigen::Vector3d& p : m.points)
    radius = (std::max)(radius, (p - n.center).norm());
  n.scale = radius > 0 ? 0.5 / radius : 1.;
  for(Eigen::Vector3d& p : m.points)
    p = n.to_normalized(p);

  // Adjacency, once, by BGL traversal: faces across edges, and faces around vertices (the
  // search steps to the faces sharing a vertex through these).
  m.edge_neighbors.entries.reserve(3 * m.faces.size());
  for(face_descriptor f : faces(tmesh))
  {
    for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tmesh), tmesh))
    {
      const face_descriptor g = face(opposite(h, tmesh), tmesh);
      if(g != GT::null_face())
        m.edge_neighbors.entries.push_back(static_cast<Index>(get(face_index, g)));
    }
    m.edge_neighbors.end_row();
  }
  m.vertex_faces.entries.reserve(3 * m.faces.size());
  for(vertex_descriptor v : vertices(tmesh))
  {
    if(halfedge(v, tmesh) != GT::null_halfedge())
      for(face_descriptor f : faces_around_target(halfedge(v, tmesh), tmesh))
        if(f != GT::null_face())
          m.vertex_faces.entries.push_back(static_cast<Index>(get(face_index, f)));
    m.vertex_faces.end_row();
  }
  return m;
}

// True if every connected component (through faces) has a constrained vertex; with no data
// term (position_weight = 0) the Poisson system of a free component is singular.
inline bool every_component_has_a_constrained_vertex(const Indexed_mesh& m)
{
  const std::size_t nv = m.points.size();
  boost::disjoint_sets_with_storage<> components(nv);
  for(const Triangle& t : m.faces)
  {
    components.union_set(t[0], t[1]);
    components.union_set(t[0], t[2]);
  }
  std::vector<char> anchored(nv, 0);
  for(std::size_t v = 0; v < nv; ++v)
    if(m.is_constrained[v])
      anchored[components.find_set(v)] = 1;
  for(const Triangle& t : m.faces)
    if(!anchored[components.find_set(t[0])])
      return false;
  return true;
}

} // namespace Developable_approximation
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_PMP_INTERNAL_DEVELOPABLE_APPROXIMATION_INDEXED_MESH_H
