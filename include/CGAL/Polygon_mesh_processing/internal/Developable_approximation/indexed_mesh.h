// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The flat, index-based copy of a triangle mesh that the iterations work on: vertex positions in
// the normalised frame of the paper, faces as vertex-index triples, constrained-vertex flags, and
// the face adjacency of the neighbourhood search. It is built once through BGL, so the hot loops
// neither call property maps nor allocate.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_INDEXED_MESH_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_INDEXED_MESH_H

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
// vertex at distance 0.5, as the authors' code does; isolated vertices do not count), and back.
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

  // Patches: small edge-connected groups of faces with consecutive indices; patch p holds faces
  // patch_offsets[p] .. patch_offsets[p+1]-1. The search tests all faces of a patch at once
  // (at no cost when its bounds lie inside or outside both limits of eq. 1).
  std::vector<Index> patch_offsets{ 0 };
  std::vector<Index> patch_of; // per face
  std::size_t number_of_patches() const { return patch_offsets.size() - 1; }
  Normalization normalization;
};

// The largest patch, at most 64 (one bit per face in a 64-bit mask). Measured on bunny_small,
// bunny and blade (100 iterations, paper defaults): 64 was 1.1-1.3x faster than 16, 32 in between.
constexpr std::size_t max_patch_size = 64;

// Regroups the faces (already in Hilbert order) into patches of at most `max_size` faces, grown
// through edges from the first face not yet taken, and renumbers the faces patch by patch.
inline void group_into_patches(Indexed_mesh& m, std::size_t max_size)
{
  const std::size_t nf = m.faces.size();
  std::vector<Index> order; // new index -> old index
  order.reserve(nf);
  std::vector<char> taken(nf, 0);
  m.patch_offsets.assign(1, 0);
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
    m.patch_offsets.push_back(static_cast<Index>(order.size()));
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
  m.patch_of.resize(nf);
  for(std::size_t p = 0; p + 1 < m.patch_offsets.size(); ++p)
    for(Index f = m.patch_offsets[p]; f != m.patch_offsets[p + 1]; ++f)
      m.patch_of[f] = static_cast<Index>(p);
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

// The points and constrained flags, in the order of vertices(tmesh), which `vertex_index` records.
template <typename TriangleMesh, typename VertexPointMap, typename VertexIsConstrainedMap,
          typename VertexIndexMap, typename GeomTraits>
void copy_vertices(const TriangleMesh& tmesh, const VertexPointMap& vpm,
                   const VertexIsConstrainedMap& is_constrained, VertexIndexMap& vertex_index,
                   const GeomTraits& gt, Indexed_mesh& m)
{
  const auto x = gt.compute_x_3_object();
  const auto y = gt.compute_y_3_object();
  const auto z = gt.compute_z_3_object();
  Index i = 0;
  for(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v : vertices(tmesh))
  {
    put(vertex_index, v, i++);
    const auto p = get(vpm, v);
    m.points.emplace_back(CGAL::to_double(x(p)), CGAL::to_double(y(p)), CGAL::to_double(z(p)));
    m.is_constrained.push_back(get(is_constrained, v) ? 1 : 0);
  }
}

// The triangles in the order of faces(tmesh), which `face_index` records. Each starts at its
// smallest vertex index (same orientation), and later every row is sorted by index: the order of
// all sums then depends on the element order only, not on which halfedge the data structure
// stores for a face or a vertex, so Surface_mesh and Polyhedron_3 agree bit for bit.
template <typename TriangleMesh, typename VertexIndexMap, typename FaceIndexMap>
std::vector<Triangle> user_triangles(const TriangleMesh& tmesh, const VertexIndexMap& vertex_index,
                                     FaceIndexMap& face_index)
{
  std::vector<Triangle> triangles;
  triangles.reserve(num_faces(tmesh));
  Index fi = 0;
  for(typename boost::graph_traits<TriangleMesh>::face_descriptor f : faces(tmesh))
  {
    put(face_index, f, fi++);
    Triangle t;
    int k = 0;
    for(auto v : vertices_around_face(halfedge(f, tmesh), tmesh))
      t[k++] = static_cast<Index>(get(vertex_index, v));
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    triangles.push_back(t);
  }
  return triangles;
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

// The face across each edge, by BGL traversal.
template <typename TriangleMesh, typename VertexIndexMap, typename FaceIndexMap>
void find_faces_across_edges(const TriangleMesh& tmesh, const VertexIndexMap& vertex_index,
                             const FaceIndexMap& face_index, const std::vector<Index>& internal_face,
                             Indexed_mesh& m)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  m.across.assign(m.faces.size(), { no_face, no_face, no_face });
  for(typename GT::face_descriptor f : faces(tmesh))
  {
    const Index fi = internal_face[get(face_index, f)];
    const Triangle& t = m.faces[fi];
    for(typename GT::halfedge_descriptor h : halfedges_around_face(halfedge(f, tmesh), tmesh))
    {
      const typename GT::face_descriptor g = face(opposite(h, tmesh), tmesh);
      if(g == GT::null_face())
        continue;
      const Index source_index = static_cast<Index>(get(vertex_index, source(h, tmesh)));
      const int k = int(std::find(t.begin(), t.end(), source_index) - t.begin());
      m.across[fi][k] = internal_face[get(face_index, g)];
    }
  }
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

// Builds the indexed copy. `vertex_index` and `face_index` are writable maps: `face_index`
// receives the positions in `faces(tmesh)`, and `vertex_index` the internal index of each vertex
// (`points[get(vertex_index, v)]` is v's point). All orders derive from the order of
// `vertices(tmesh)` and `faces(tmesh)` and the geometry only, so that two meshes built the same
// way (a Surface_mesh and a Polyhedron_3 read from one file) get the same indices.
// Preconditions (checked by the caller): a valid, non-empty triangle mesh with finite coordinates
// (isolated vertices allowed).
template <typename TriangleMesh, typename VertexPointMap, typename VertexIsConstrainedMap,
          typename VertexIndexMap, typename FaceIndexMap, typename GeomTraits>
Indexed_mesh make_indexed_mesh(const TriangleMesh& tmesh,
                               const VertexPointMap& vpm,
                               const VertexIsConstrainedMap& is_constrained,
                               VertexIndexMap& vertex_index,
                               FaceIndexMap& face_index,
                               const GeomTraits& gt)
{
  Indexed_mesh m;
  copy_vertices(tmesh, vpm, is_constrained, vertex_index, gt, m);
  const std::vector<Triangle> triangles = user_triangles(tmesh, vertex_index, face_index);
  normalize(triangles, m);
  const std::vector<Index> internal_face = order_faces_along_hilbert_curve(triangles, m);
  find_faces_across_edges(tmesh, vertex_index, face_index, internal_face, m);
  group_into_patches(m, max_patch_size);
  const std::vector<Index> new_vertex_index = renumber_vertices(m);
  for(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v : vertices(tmesh))
    put(vertex_index, v, new_vertex_index[get(vertex_index, v)]);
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
