// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The flat, index-based copy of a triangle mesh that the iterations work on: vertex positions in
// the normalised frame of the paper, faces as vertex-index triples, constrained-vertex flags, and
// the face adjacency of the neighbourhood search. It is built once (mesh_indexing.h, in the
// orders of indexed_mesh_order.h), so the hot loops neither call property maps nor allocate.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_INDEXED_MESH_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_INDEXED_MESH_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_common/indexed_triangle_mesh.h>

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
