// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A patch in its own numbering, and its outline: the local vertices (one per wedge, so that a
// vertex on a seam inside the patch is there once per side), the local corners of each face, and
// the loop of sides around the patch, with what makes the patch a topological disk. The layouts
// (patch_layout.h) and the cut patterns (which read the user's flat positions along the outline)
// both walk the outline through this header.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_PATCH_OUTLINE_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_PATCH_OUTLINE_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_input.h>

#include <boost/pending/disjoint_sets.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_patches {

// A side of the outline: side k (from corner k to corner k + 1) of the local face `face`.
struct Outline_side
{
  Index face;
  int side;
};

// A patch's local numbering: its vertices (fans of its corners at a mesh vertex) and per face the
// local indices of its corners.
struct Local_patch
{
  std::vector<Index> faces;    // global face indices, the first is the root of the layout
  std::vector<Index> vertices; // a wedge at the mesh vertex of each local vertex, in order of first appearance
  std::vector<std::array<Index, 3> > corners;
  std::vector<std::pair<Index, Index> > sorted_faces; // (global face, local face), sorted

  // The local index of global face f, or no_index if it is not in the patch.
  Index local_of(Index f) const
  {
    const auto it = std::lower_bound(sorted_faces.begin(), sorted_faces.end(), std::make_pair(f, Index(0)));
    return it != sorted_faces.end() && it->first == f ? it->second : no_index;
  }
  // The local index of the face across side k of global face f, or no_index if that side is cut
  // (a border, a seam) or leads out of the patch.
  Index across_in_patch(const Patch_input& input, Index f, int k) const
  {
    return input.side_is_cut(f, k) ? no_index : local_of(input.across[f][k]);
  }
};

// The border of a patch and what it says of its topology.
struct Patch_outline
{
  // The border loop through the first local vertex on the border, counterclockwise (the whole
  // border of a disk; one of the loops of an annulus); empty if the walk does not close.
  std::vector<Outline_side> sides;
  bool is_disk = false;  // connected through its inner edges, V - E + F = 1, one border loop that passes each vertex once
  std::size_t number_of_edges = 0; // of the flat piece: a seam inside the patch counts twice
  double area = 0;   // in 3D
  double length = 0; // of the border, in 3D

  // The local vertex at the start of outline side i.
  Index vertex(const Local_patch& patch, std::size_t i) const { return patch.corners[sides[i].face][sides[i].side]; }
};

// Sorted, then the face nearest the middle of the patch first: the breadth-first layout starts
// there, so that its paths (and their rounding) stay short.
inline void order_from_middle(const Patch_input& input, std::vector<Index>& faces)
{
  std::sort(faces.begin(), faces.end());
  Eigen::Vector3d middle = Eigen::Vector3d::Zero();
  for(Index f : faces)
    middle += input.centroid(f);
  middle /= double(faces.size());
  std::size_t root = 0;
  double nearest = std::numeric_limits<double>::infinity();
  for(std::size_t i = 0; i < faces.size(); ++i)
  {
    const double d = (input.centroid(faces[i]) - middle).squaredNorm();
    if(d < nearest)
    {
      nearest = d;
      root = i;
    }
  }
  std::rotate(faces.begin(), faces.begin() + std::ptrdiff_t(root), faces.begin() + std::ptrdiff_t(root) + 1);
}

// Numbers the patch of the faces `patch_faces` locally. A local vertex is a fan of the patch's
// corners at one vertex, joined across the sides inside the patch that are not cut: a vertex the
// patch passes twice (its fans apart, separated by other patches or by a cut) is two local
// vertices, as it is two points of the flat piece. Local vertices come in order of first
// appearance in the faces, so that the numbering, and the layout, depend only on the set of faces
// (the same in segmentation and unfolding).
inline void number_locally(const Patch_input& input, const std::vector<Index>& patch_faces, Local_patch& patch)
{
  patch.faces = patch_faces;
  order_from_middle(input, patch.faces);
  const std::size_t nf = patch.faces.size();
  patch.sorted_faces.resize(nf);
  for(std::size_t i = 0; i < nf; ++i)
    patch.sorted_faces[i] = { patch.faces[i], Index(i) };
  std::sort(patch.sorted_faces.begin(), patch.sorted_faces.end());

  boost::disjoint_sets_with_storage<> fans(3 * nf);
  for(std::size_t i = 0; i < nf; ++i)
  {
    const Index f = patch.faces[i];
    for(int k = 0; k < 3; ++k)
    {
      const Index j = patch.across_in_patch(input, f, k);
      if(j == no_index || j < Index(i))
        continue; // seen from the other side, or not inside the patch
      const Index g = patch.faces[j];
      for(int end = 0; end < 2; ++end)
      {
        const Index v = input.faces[f][(k + end) % 3];
        for(int c = 0; c < 3; ++c)
          if(input.faces[g][c] == v)
            fans.union_set(3 * i + (k + end) % 3, 3 * std::size_t(j) + c);
      }
    }
  }
  // Numbered in the order of their first corner, whichever corner the union-find keeps as the
  // representative of a set; each remembers the wedge of that corner (for its mesh vertex).
  std::vector<Index> local_of_root(3 * nf, no_index);
  patch.vertices.clear();
  patch.corners.resize(nf);
  for(std::size_t i = 0; i < nf; ++i)
    for(int k = 0; k < 3; ++k)
    {
      const std::size_t root = fans.find_set(3 * i + k);
      if(local_of_root[root] == no_index)
      {
        local_of_root[root] = Index(patch.vertices.size());
        patch.vertices.push_back(input.corner_wedge[patch.faces[i]][k]);
      }
      patch.corners[i][k] = local_of_root[root];
    }
}

// Whether the faces of the patch are connected through its inner edges.
inline bool is_connected(const Patch_input& input, const Local_patch& patch)
{
  std::vector<Index> reached{ 0 }; // local indices
  std::vector<char> seen(patch.faces.size(), 0);
  seen[0] = 1;
  for(std::size_t i = 0; i < reached.size(); ++i)
    for(int k = 0; k < 3; ++k)
    {
      const Index j = patch.across_in_patch(input, patch.faces[reached[i]], k);
      if(j != no_index && !seen[j])
      {
        seen[j] = 1;
        reached.push_back(j);
      }
    }
  return reached.size() == patch.faces.size();
}

// The outline of the patch, from the border side at the first local vertex that has one: each
// local vertex starts at most one border side of a disk, so the loop goes from side to side
// through the vertex where the previous one ends. A vertex that starts two (the patch touches
// itself there) makes the patch no disk, and leaves the loop empty.
inline void trace_outline(const Patch_input& input, const Local_patch& patch, Patch_outline& outline)
{
  outline = Patch_outline();
  const std::size_t nv = patch.vertices.size();
  const Outline_side none = { no_index, 0 };
  std::vector<Outline_side> side_from(nv, none);
  bool border_vertex_twice = false;
  std::size_t border_edges = 0, inner_sides = 0;
  for(std::size_t i = 0; i < patch.faces.size(); ++i)
  {
    const Index f = patch.faces[i];
    outline.area += input.area(f);
    for(int k = 0; k < 3; ++k)
    {
      if(patch.across_in_patch(input, f, k) != no_index)
      {
        ++inner_sides;
        continue;
      }
      ++border_edges;
      outline.length += input.edge_length[input.edge_of[f][k]];
      const Index from = patch.corners[i][k];
      if(side_from[from].face != no_index)
        border_vertex_twice = true;
      side_from[from] = { Index(i), k };
    }
  }
  outline.number_of_edges = border_edges + inner_sides / 2;
  const bool euler_disk = nv + patch.faces.size() == outline.number_of_edges + 1;

  if(border_edges > 0 && !border_vertex_twice)
  {
    Index start = no_index;
    for(Index v = 0; v < nv && start == no_index; ++v)
      if(side_from[v].face != no_index)
        start = v;
    Index v = start;
    do
    {
      const Outline_side side = side_from[v];
      outline.sides.push_back(side);
      v = patch.corners[side.face][(side.side + 1) % 3];
    } while(side_from[v].face != no_index && v != start && outline.sides.size() <= border_edges);
    if(v != start)
      outline.sides.clear();
  }
  const bool one_loop = !outline.sides.empty() && outline.sides.size() == border_edges;
  outline.is_disk = euler_disk && one_loop && is_connected(input, patch);
}

} // namespace Developable_patches
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_PATCH_OUTLINE_H
