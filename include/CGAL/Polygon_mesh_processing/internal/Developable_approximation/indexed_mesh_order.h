// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The orders of the indexed mesh: the points moved into the frame of the paper, the faces along a
// Hilbert curve and grouped into face blocks, the vertices in the order the faces use them, and
// the faces around each vertex. None of it depends on the user's mesh type: order_indexed_mesh()
// is one of the steps of the compiled library.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_INDEXED_MESH_ORDER_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_INDEXED_MESH_ORDER_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/indexed_mesh.h>

#include <CGAL/hilbert_sort.h>
#include <CGAL/property_map.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

#include <CGAL/Polygon_mesh_processing/internal/Developable_common/compiled_linkage_begin.h>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_approximation {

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

// The steps of make_indexed_mesh() after the copy of the user's mesh: `triangles` (each turned to
// start at its smallest vertex index) and `user_across` (the faces across their sides) are in the
// order of the user's faces; `m` holds the points and constrained flags. Returns the new index of
// each vertex.
CGAL_DEVELOPABLE_APPROXIMATION_COMPILED_STEP
std::vector<Index> order_indexed_mesh(std::vector<Triangle>& triangles, const std::vector<std::array<Index, 3> >& user_across,
                                      Indexed_mesh& m)
{
  normalize(triangles, m);
  const std::vector<Index> internal_face = order_faces_along_hilbert_curve(triangles, m);
  m.across.assign(m.faces.size(), { no_face, no_face, no_face });
  for(std::size_t f = 0; f < triangles.size(); ++f)
    for(int k = 0; k < 3; ++k)
      if(user_across[f][k] != no_face)
        m.across[internal_face[f]][k] = internal_face[user_across[f][k]];
  group_into_blocks(m, max_block_size);
  std::vector<Index> new_vertex_index = renumber_vertices(m);
  list_faces_around_vertices(m);
  return new_vertex_index;
}

} // namespace Developable_approximation
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#include <CGAL/Polygon_mesh_processing/internal/Developable_common/compiled_linkage_end.h>

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_INDEXED_MESH_ORDER_H
