// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The face adjacency of the neighbourhood search, as bit masks over the patches of the indexed
// mesh: the search then floods a set of faces with a few word operations per face instead of
// following and marking one face at a time.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_PATCH_GRAPH_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_PATCH_GRAPH_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/indexed_mesh.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/settings.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_approximation {

// A set of faces of one patch: bit i is face patch_offsets[p] + i.
typedef std::uint64_t Face_mask;
static_assert(max_patch_size <= 64, "a patch must fit in a Face_mask");

inline Face_mask all_faces_mask(Index patch_size)
{
  return patch_size >= 64 ? ~Face_mask(0) : (Face_mask(1) << patch_size) - 1;
}

// The index of the lowest set bit of a non-zero mask (std::countr_zero and std::popcount are
// C++20; the package builds as C++17).
inline int lowest_face(Face_mask mask)
{
#if defined(__GNUC__) || defined(__clang__)
  return __builtin_ctzll(mask);
#else
  int i = 0;
  while(!(mask & 1))
  {
    mask >>= 1;
    ++i;
  }
  return i;
#endif
}

inline int number_of_faces(Face_mask mask)
{
#if defined(__GNUC__) || defined(__clang__)
  return __builtin_popcountll(mask);
#else
  int n = 0;
  for(; mask; mask &= mask - 1)
    ++n;
  return n;
#endif
}

// Face f's neighbours (faces that share a vertex with it, or an edge, as the settings say):
// those in its own patch as one mask, those in other patches as (patch, mask) pairs. Faces that
// share a vertex are found from the faces around each vertex, so a non-manifold vertex joins all
// its faces, as in a plain search through vertices. Patches are connected (Indexed_mesh grows
// them through edges), so a patch whose faces all pass eq. 1 is reached whole once one of its
// faces is.
struct Patch_graph
{
  struct Neighbors_in_patch
  {
    Index patch;
    Face_mask faces;
  };
  std::vector<Face_mask> inner;                 // per face
  std::vector<Face_mask> has_outer;             // per patch: its faces with outer neighbours
  std::vector<Index> outer_offsets{ 0 };        // per face, into outer
  std::vector<Neighbors_in_patch> outer;
  // Per patch, the union over its faces: the faces of other patches next to the patch, one entry
  // per patch (about 8, where its faces have about 50 entries together), for a patch whose
  // faces all join N_f at once.
  std::vector<Index> patch_outer_offsets{ 0 };  // per patch, into patch_outer
  std::vector<Neighbors_in_patch> patch_outer;

  Patch_graph(const Indexed_mesh& m, Face_adjacency adjacency)
  {
    const std::size_t nf = m.faces.size();
    inner.assign(nf, 0);
    has_outer.assign(m.number_of_patches(), 0);
    outer_offsets.reserve(nf + 1);
    std::vector<Index> neighbors;
    for(std::size_t f = 0; f < nf; ++f)
    {
      neighbors.clear();
      if(adjacency == Face_adjacency::SHARED_VERTEX)
      {
        for(Index v : m.faces[f])
          neighbors.insert(neighbors.end(), m.vertex_faces.entries.begin() + m.vertex_faces.offsets[v],
                           m.vertex_faces.entries.begin() + m.vertex_faces.offsets[v + 1]);
      }
      else
      {
        for(Index g : m.across[f])
          if(g != no_face)
            neighbors.push_back(g);
      }
      std::sort(neighbors.begin(), neighbors.end()); // by patch, since patches are index ranges
      const Index p = m.patch_of[f];
      const std::size_t first_outer = outer.size();
      for(Index g : neighbors)
      {
        if(g == f)
          continue;
        const Index q = m.patch_of[g];
        const Face_mask bit = Face_mask(1) << (g - m.patch_offsets[q]);
        if(q == p)
          inner[f] |= bit;
        else if(outer.size() > first_outer && outer.back().patch == q)
          outer.back().faces |= bit;
        else
          outer.push_back(Neighbors_in_patch{ q, bit });
      }
      if(outer.size() > first_outer)
        has_outer[p] |= Face_mask(1) << (f - m.patch_offsets[p]);
      outer_offsets.push_back(static_cast<Index>(outer.size()));
    }
    std::vector<Neighbors_in_patch> merged;
    for(std::size_t p = 0; p < m.number_of_patches(); ++p)
    {
      merged.assign(outer.begin() + outer_offsets[m.patch_offsets[p]],
                    outer.begin() + outer_offsets[m.patch_offsets[p + 1]]);
      std::sort(merged.begin(), merged.end(),
                [](const Neighbors_in_patch& a, const Neighbors_in_patch& b) { return a.patch < b.patch; });
      for(const Neighbors_in_patch& n : merged)
        if(patch_outer.size() > patch_outer_offsets.back() && patch_outer.back().patch == n.patch)
          patch_outer.back().faces |= n.faces;
        else
          patch_outer.push_back(n);
      patch_outer_offsets.push_back(static_cast<Index>(patch_outer.size()));
    }
  }
};

} // namespace Developable_approximation
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_PATCH_GRAPH_H
