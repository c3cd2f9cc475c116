// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The flat, index-based copy of a triangle mesh that the iterations work on: vertex positions in
// the normalised frame of the paper, faces as vertex-index triples, constrained-vertex flags, and
// the face adjacency of the neighbourhood search. It is built once through BGL, so the hot loops
// neither call property maps nor allocate.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_INDEXED_MESH_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_INDEXED_MESH_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_common/indexed_triangle_mesh.h>

#include <CGAL/boost/graph/properties.h>
#include <CGAL/hilbert_sort.h>
#include <CGAL/property_map.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>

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

using Developable_common::Index;
typedef std::array<Index, 3> Triangle;

// Compressed rows: the entries of row i are entries[offsets[i]] .. entries[offsets[i+1]-1].
struct Compressed_rows
{
  std::vector<Index> offsets{ 0 };
  std::vector<Index> entries;
};

// Maps the user's coordinates to the frame of the paper (vertex centroid at the origin, farthest
// vertex at distance 0.5, as the authors' code does; isolated vertices do not count), and back.
struct Normalization
{
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double scale = 1; // normalised = (user - center) * scale

  Eigen::Vector3d to_normalized(const Eigen::Vector3d& p) const { return (p - center) * scale; }
  Eigen::Vector3d to_user(const Eigen::Vector3d& q) const { return q / scale + center; }
};

constexpr Index no_face = Developable_common::no_index;

struct Indexed_mesh
{
  std::vector<Eigen::Vector3d> points; // normalised
  // Faces in the order of a Hilbert curve through their barycentres, so that faces near each
  // other in space are near each other in memory: a neighbourhood search then reads a few cache
  // lines instead of faces scattered over the whole mesh. `user_face[f]` is the position of
  // internal face f in faces(tmesh), for messages.
  std::vector<Triangle> faces;
  std::vector<Index> user_face;
  std::vector<char> is_constrained; // never moved
  // across[f][k]: the face across edge (faces[f][k], faces[f][(k+1)%3]), or no_face on a border.
  std::vector<std::array<Index, 3> > across;
  Compressed_rows vertex_faces;     // per vertex: its incident faces, by internal index

  // Face blocks: small edge-connected groups of faces with consecutive indices (the unit of the
  // neighbourhood search's tests and sets, not a piece of the surface); block p holds faces
  // block_offsets[p] .. block_offsets[p+1]-1. The search tests all faces of a block at once
  // (at no cost when its bounds lie inside or outside both limits of eq. 1).
  std::vector<Index> block_offsets{ 0 };
  std::vector<Index> block_of; // per face
  std::size_t number_of_blocks() const { return block_offsets.size() - 1; }
  Normalization normalization;
};

// The largest block, at most 64 (one bit per face in a 64-bit mask). Measured on bunny_small,
// bunny and blade (100 iterations, paper defaults): 64 was 1.1-1.3x faster than 16, 32 in between.
constexpr std::size_t max_block_size = 64;

// Regroups the faces (already in Hilbert order) into blocks of at most `max_size` faces, grown
// through edges from the first face not yet taken, and renumbers the faces block by block.
inline void group_into_blocks(Indexed_mesh& m, std::size_t max_size)
{
  const std::size_t nf = m.faces.size();
  std::vector<Index> order; // new index -> old index
  order.reserve(nf);
  std::vector<char> taken(nf, 0);
  m.block_offsets.assign(1, 0);
  for(std::size_t first = 0; first < nf; ++first)
  {
    if(taken[first])
      continue;
    const std::size_t begin = order.size();
    order.push_back(static_cast<Index>(first));
    taken[first] = 1;
    for(std::size_t head = begin; head < order.size(); ++head)
      for(Index g : m.across[order[head]])
        if(g != no_face && !taken[g] && order.size() - begin < max_size)
        {
          taken[g] = 1;
          order.push_back(g);
        }
    m.block_offsets.push_back(static_cast<Index>(order.size()));
  }
  std::vector<Index> new_index(nf);
  for(std::size_t f = 0; f < nf; ++f)
    new_index[order[f]] = static_cast<Index>(f);
  std::vector<Triangle> faces(nf);
  std::vector<Index> user_face(nf);
  std::vector<std::array<Index, 3> > across(nf);
  for(std::size_t f = 0; f < nf; ++f)
  {
    faces[f] = m.faces[order[f]];
    user_face[f] = m.user_face[order[f]];
    for(int k = 0; k < 3; ++k)
      across[f][k] = m.across[order[f]][k] == no_face ? no_face : new_index[m.across[order[f]][k]];
  }
  m.faces.swap(faces);
  m.user_face.swap(user_face);
  m.across.swap(across);
  m.block_of.resize(nf);
  for(std::size_t p = 0; p + 1 < m.block_offsets.size(); ++p)
    for(Index f = m.block_offsets[p]; f != m.block_offsets[p + 1]; ++f)
      m.block_of[f] = static_cast<Index>(p);
}

// Renumbers the vertices in the order in which the faces first use them, so that the vertices of
// nearby faces are near each other in memory too. Returns new_index[old index].
inline std::vector<Index> renumber_vertices(Indexed_mesh& m)
{
  const std::size_t nv = m.points.size();
  std::vector<Index> new_index(nv, no_face);
  Index next = 0;
  for(Triangle& t : m.faces)
    for(Index& v : t)
    {
      if(new_index[v] == no_face)
        new_index[v] = next++;
      v = new_index[v];
    }
  // Isolated vertices last: the order of the others is that of the same mesh without them.
  for(Index& n : new_index)
    if(n == no_face)
      n = next++;
  std::vector<Eigen::Vector3d> points(nv);
  std::vector<char> is_constrained(nv);
  for(std::size_t v = 0; v < nv; ++v)
  {
    points[new_index[v]] = m.points[v];
    is_constrained[new_index[v]] = m.is_constrained[v];
  }
  m.points.swap(points);
  m.is_constrained.swap(is_constrained);
  return new_index;
}

// The steps of make_indexed_mesh(), in order.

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

// Moves the points into the frame of the paper: the centroid of the vertices of the faces at the
// origin, their farthest at distance 0.5. Isolated vertices (of no face) take no part: they are
// held fixed, keep their exact point and sit at the origin, so that a far or huge one changes
// nothing.
inline void normalize(const std::vector<Triangle>& triangles, Indexed_mesh& m)
{
  std::vector<char> of_a_face(m.points.size(), 0);
  for(const Triangle& t : triangles)
    for(Index v : t)
      of_a_face[v] = 1;
  Normalization& n = m.normalization;
  std::size_t count = 0;
  for(std::size_t v = 0; v < m.points.size(); ++v)
    if(of_a_face[v])
    {
      n.center += m.points[v];
      ++count;
    }
  n.center /= double(count);
  double radius = 0;
  for(std::size_t v = 0; v < m.points.size(); ++v)
    if(of_a_face[v])
      radius = (std::max)(radius, (m.points[v] - n.center).norm());
  n.scale = radius > 0 ? 0.5 / radius : 1.;
  for(std::size_t v = 0; v < m.points.size(); ++v)
    if(of_a_face[v])
      m.points[v] = n.to_normalized(m.points[v]);
    else
    {
      m.points[v] = Eigen::Vector3d::Zero();
      m.is_constrained[v] = 1;
    }
}

// Stores the triangles in the order of CGAL's Hilbert sort of their barycentres (deterministic:
// the median policy depends on the input sequence only). Returns the internal index of each
// user face.
inline std::vector<Index> order_faces_along_hilbert_curve(const std::vector<Triangle>& triangles, Indexed_mesh& m)
{
  typedef CGAL::Simple_cartesian<double> Sort_kernel;
  std::vector<Sort_kernel::Point_3> barycenters;
  barycenters.reserve(triangles.size());
  for(const Triangle& t : triangles)
  {
    const Eigen::Vector3d b = (m.points[t[0]] + m.points[t[1]] + m.points[t[2]]) / 3.;
    barycenters.emplace_back(b.x(), b.y(), b.z());
  }
  std::vector<std::size_t> order(triangles.size());
  for(std::size_t f = 0; f < order.size(); ++f)
    order[f] = f;
  typedef CGAL::Spatial_sort_traits_adapter_3<
    Sort_kernel, typename CGAL::Pointer_property_map<Sort_kernel::Point_3>::type> Sort_traits;
  CGAL::hilbert_sort(order.begin(), order.end(), Sort_traits(CGAL::make_property_map(barycenters)));
  std::vector<Index> internal_face(order.size());
  m.faces.resize(order.size());
  m.user_face.resize(order.size());
  for(std::size_t f = 0; f < order.size(); ++f)
  {
    m.faces[f] = triangles[order[f]];
    m.user_face[f] = static_cast<Index>(order[f]);
    internal_face[order[f]] = static_cast<Index>(f);
  }
  return internal_face;
}

// The faces around each vertex, from the triangles themselves (every incident face is listed,
// also around a non-manifold vertex), each row in increasing order.
inline void list_faces_around_vertices(Indexed_mesh& m)
{
  std::vector<Index> degree(m.points.size() + 1, 0);
  for(const Triangle& t : m.faces)
    for(Index v : t)
      ++degree[v + 1];
  m.vertex_faces.offsets.assign(m.points.size() + 1, 0);
  for(std::size_t v = 0; v < m.points.size(); ++v)
    m.vertex_faces.offsets[v + 1] = m.vertex_faces.offsets[v] + degree[v + 1];
  m.vertex_faces.entries.resize(m.vertex_faces.offsets.back());
  std::vector<Index> fill(m.vertex_faces.offsets.begin(), m.vertex_faces.offsets.end() - 1);
  for(std::size_t f = 0; f < m.faces.size(); ++f) // increasing f: every row comes out sorted
    for(Index v : m.faces[f])
      m.vertex_faces.entries[fill[v]++] = static_cast<Index>(f);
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
  normalize(triangles, m);
  const std::vector<Index> internal_face = order_faces_along_hilbert_curve(triangles, m);
  m.across.assign(m.faces.size(), { no_face, no_face, no_face });
  for(std::size_t f = 0; f < triangles.size(); ++f)
    for(int k = 0; k < 3; ++k)
      if(user_across[f][k] != no_face)
        m.across[internal_face[f]][k] = internal_face[user_across[f][k]];
  group_into_blocks(m, max_block_size);
  const std::vector<Index> new_vertex_index = renumber_vertices(m);
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> user_vertex(vertex_of.size());
  for(std::size_t v = 0; v < vertex_of.size(); ++v)
    user_vertex[new_vertex_index[v]] = vertex_of[v];
  vertex_of.swap(user_vertex);
  list_faces_around_vertices(m);
  return m;
}

// The mean length of the edges, in the normalised frame (each edge once).
inline double mean_edge_length(const Indexed_mesh& m)
{
  double sum = 0;
  std::size_t count = 0;
  for(std::size_t f = 0; f < m.faces.size(); ++f)
    for(int k = 0; k < 3; ++k)
      if(m.across[f][k] == no_face || m.across[f][k] > f)
      {
        sum += (m.points[m.faces[f][k]] - m.points[m.faces[f][(k + 1) % 3]]).norm();
        ++count;
      }
  return count ? sum / double(count) : 0.;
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

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_INDEXED_MESH_H
