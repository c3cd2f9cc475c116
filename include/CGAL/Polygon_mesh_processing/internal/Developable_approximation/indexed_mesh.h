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

  // Isolated vertices (of no face) take no part: they are held fixed, keep their exact point and
  // sit at the origin of the normalised frame, so that a far or huge one changes nothing.
  std::vector<char> of_a_face(m.points.size(), 0);
  for(const Triangle& t : user_triangles)
    for(Index v : t)
      of_a_face[v] = 1;
  // Normalisation: the centroid of the vertices of the faces, and their farthest distance from it.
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
  group_into_patches(m, max_patch_size);
  const std::vector<Index> new_vertex_index = renumber_vertices(m);
  for(vertex_descriptor v : vertices(tmesh))
    put(vertex_index, v, new_vertex_index[get(vertex_index, v)]);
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

#endif // CGAL_PMP_INTERNAL_DEVELOPABLE_APPROXIMATION_INDEXED_MESH_H
