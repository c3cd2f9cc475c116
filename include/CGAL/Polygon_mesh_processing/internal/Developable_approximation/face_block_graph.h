// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The face adjacency of the neighbourhood search, as bit masks over the blocks of the indexed
// mesh: the search then floods a set of faces with a few word operations per face instead of
// following and marking one face at a time.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_FACE_BLOCK_GRAPH_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_FACE_BLOCK_GRAPH_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/indexed_mesh.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/bit_operations.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_approximation {

// A set of faces of one block: bit i is face block_offsets[p] + i.
typedef std::uint64_t Face_mask;
static_assert(max_block_size <= 64, "a block must fit in a Face_mask");

inline Face_mask all_faces_mask(Index block_size)
{
  return block_size >= 64 ? ~Face_mask(0) : (Face_mask(1) << block_size) - 1;
}

// The first face of a non-empty set, and the size of a set.
inline int lowest_face(Face_mask mask) { return Developable_common::lowest_bit(mask); }
inline int number_of_faces(Face_mask mask) { return Developable_common::number_of_bits(mask); }

// Face f's neighbours, the faces that share a vertex with it (as the authors' code steps; see
// Gauss_image_thinning): those in its own block as one mask, those in other blocks as (block, mask) pairs. Faces that
// share a vertex are found from the faces around each vertex, so a non-manifold vertex joins all
// its faces, as in a plain search through vertices. Blocks are connected (Indexed_mesh grows
// them through edges), so a block whose faces all pass eq. 1 is reached whole once one of its
// faces is.
struct Block_graph
{
  struct Neighbors_in_block
  {
    Index block;
    Face_mask faces;
  };
  std::vector<Face_mask> inner;                 // per face
  std::vector<Face_mask> has_outer;             // per block: its faces with outer neighbours
  std::vector<Index> outer_offsets{ 0 };        // per face, into outer
  std::vector<Neighbors_in_block> outer;
  // Per block, the union over its faces: the faces of other blocks next to the block, one entry
  // per block (about 8, where its faces have about 50 entries together), for a block whose
  // faces all join N_f at once.
  std::vector<Index> block_outer_offsets{ 0 };  // per block, into block_outer
  std::vector<Neighbors_in_block> block_outer;

  explicit Block_graph(const Indexed_mesh& m)
  {
    const std::size_t nf = m.faces.size();
    inner.assign(nf, 0);
    has_outer.assign(m.number_of_blocks(), 0);
    outer_offsets.reserve(nf + 1);
    std::vector<Index> neighbors;
    for(std::size_t f = 0; f < nf; ++f)
    {
      neighbors.clear();
      for(Index v : m.faces[f])
        neighbors.insert(neighbors.end(), m.vertex_faces.entries.begin() + m.vertex_faces.offsets[v],
                         m.vertex_faces.entries.begin() + m.vertex_faces.offsets[v + 1]);
      std::sort(neighbors.begin(), neighbors.end()); // by block, since blocks are index ranges
      const Index p = m.block_of[f];
      const std::size_t first_outer = outer.size();
      for(Index g : neighbors)
      {
        if(g == f)
          continue;
        const Index q = m.block_of[g];
        const Face_mask bit = Face_mask(1) << (g - m.block_offsets[q]);
        if(q == p)
          inner[f] |= bit;
        else if(outer.size() > first_outer && outer.back().block == q)
          outer.back().faces |= bit;
        else
          outer.push_back(Neighbors_in_block{ q, bit });
      }
      if(outer.size() > first_outer)
        has_outer[p] |= Face_mask(1) << (f - m.block_offsets[p]);
      outer_offsets.push_back(static_cast<Index>(outer.size()));
    }
    std::vector<Neighbors_in_block> merged;
    for(std::size_t p = 0; p < m.number_of_blocks(); ++p)
    {
      merged.assign(outer.begin() + outer_offsets[m.block_offsets[p]],
                    outer.begin() + outer_offsets[m.block_offsets[p + 1]]);
      std::sort(merged.begin(), merged.end(),
                [](const Neighbors_in_block& a, const Neighbors_in_block& b) { return a.block < b.block; });
      for(const Neighbors_in_block& n : merged)
        if(block_outer.size() > block_outer_offsets.back() && block_outer.back().block == n.block)
          block_outer.back().faces |= n.faces;
        else
          block_outer.push_back(n);
      block_outer_offsets.push_back(static_cast<Index>(block_outer.size()));
    }
  }
};

} // namespace Developable_approximation
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_FACE_BLOCK_GRAPH_H
