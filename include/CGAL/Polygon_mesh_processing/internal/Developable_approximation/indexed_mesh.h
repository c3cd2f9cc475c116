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

typedef std::uint32_t Index;
typedef std::array<Index, 3> Triangle;

// Compressed rows: the entries of row i are entries[offsets[i]] .. entries[offsets[i+1]-1].
struct Compressed_rows
{
  std::vector<Index> offsets{ 0 };
  std::vector<Index> entries;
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

constexpr Index no_face = Index(-1);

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
  // True for a vertex whose incident faces are not one fan of faces joined by the edges at the
  // vertex (a non-manifold vertex): the search cannot reach its faces through edges alone.
  std::vector<char> has_split_fan;
  Normalization normalization;
};

// Fills has_split_fan: a small search around each vertex through the edges incident to it.
inline void find_split_fans(Indexed_mesh& m)
{
  const std::size_t nv = m.points.size();
  m.has_split_fan.assign(nv, 0);
  std::vector<Index> fan;
  for(std::size_t v = 0; v < nv; ++v)
  {
    const Index first = m.vertex_faces.offsets[v], last = m.vertex_faces.offsets[v + 1];
    if(last == first)
      continue;
    fan.assign(1, m.vertex_faces.entries[first]);
    for(std::size_t head = 0; head < fan.size(); ++head)
    {
      const Triangle& t = m.faces[fan[head]];
      for(int k = 0; k < 3; ++k)
      {
        const Index g = m.across[fan[head]][k];
        if(g == no_face || (t[k] != v && t[(k + 1) % 3] != v) ||
           std::find(fan.begin(), fan.end(), g) != fan.end())
          continue;
        fan.push_back(g);
      }
    }
    m.has_split_fan[v] = fan.size() < std::size_t(last - first) ? 1 : 0;
  }
}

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

  std::vector<Triangle> user_triangles;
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
    user_triangles.push_back(t);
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

  // Internal face order: CGAL's Hilbert sort of the barycentres (deterministic: the median
  // policy depends on the input sequence only).
  typedef CGAL::Simple_cartesian<double> Sort_kernel;
  std::vector<Sort_kernel::Point_3> barycenters;
  barycenters.reserve(user_triangles.size());
  for(const Triangle& t : user_triangles)
  {
    const Eigen::Vector3d b = (m.points[t[0]] + m.points[t[1]] + m.points[t[2]]) / 3.;
    barycenters.emplace_back(b.x(), b.y(), b.z());
  }
  std::vector<std::size_t> order(user_triangles.size());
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
    m.faces[f] = user_triangles[order[f]];
    m.user_face[f] = static_cast<Index>(order[f]);
    internal_face[order[f]] = static_cast<Index>(f);
  }

  // Adjacency, once, by BGL traversal: the face across each edge.
  m.across.assign(m.faces.size(), { no_face, no_face, no_face });
  for(face_descriptor f : faces(tmesh))
  {
    const Index fi_internal = internal_face[get(face_index, f)];
    const Triangle& t = m.faces[fi_internal];
    for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tmesh), tmesh))
    {
      const face_descriptor g = face(opposite(h, tmesh), tmesh);
      if(g == GT::null_face())
        continue;
      const Index source_index = static_cast<Index>(get(vertex_index, source(h, tmesh)));
      const int k = int(std::find(t.begin(), t.end(), source_index) - t.begin());
      m.across[fi_internal][k] = internal_face[get(face_index, g)];
    }
  }
  // The faces around each vertex, from the triangles themselves (every incident face is listed,
  // also around a non-manifold vertex).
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
  find_split_fans(m);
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
