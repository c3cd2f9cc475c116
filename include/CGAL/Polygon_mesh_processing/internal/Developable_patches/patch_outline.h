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

// A patch's local numbering: its vertices (wedges) and per face the local indices of its corners.
struct Local_patch
{
  std::vector<Index> faces;    // global face indices, the first is the root of the layout
  std::vector<Index> vertices; // wedge of each local vertex, in order of first appearance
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

// Numbers the patch of the faces `patch_faces` locally. Local vertices come in order of first
// appearance in the faces (not by wedge number), so that the numbering, and the layout, depend
// only on the set of faces: the wedges of a disk are the same whether the other patches' seams
// are known (unfolding) or not (segmentation).
inline void number_locally(const Patch_input& input, const std::vector<Index>& patch_faces, Local_patch& patch)
{
  patch.faces = patch_faces;
  order_from_middle(input, patch.faces);
  std::vector<std::pair<Index, Index> > first_seen; // (wedge, first corner position)
  for(std::size_t i = 0; i < patch.faces.size(); ++i)
    for(int k = 0; k < 3; ++k)
      first_seen.emplace_back(input.corner_wedge[patch.faces[i]][k], Index(3 * i + k));
  std::sort(first_seen.begin(), first_seen.end());
  first_seen.erase(std::unique(first_seen.begin(), first_seen.end(),
                               [](const std::pair<Index, Index>& a, const std::pair<Index, Index>& b) { return a.first == b.first; }),
                   first_seen.end());
  std::vector<std::pair<Index, Index> > by_position(first_seen.size());
  for(std::size_t j = 0; j < first_seen.size(); ++j)
    by_position[j] = { first_seen[j].second, first_seen[j].first };
  std::sort(by_position.begin(), by_position.end());
  patch.vertices.resize(by_position.size());
  std::vector<std::pair<Index, Index> > local_of_wedge(by_position.size());
  for(std::size_t j = 0; j < by_position.size(); ++j)
  {
    patch.vertices[j] = by_position[j].second;
    local_of_wedge[j] = { by_position[j].second, Index(j) };
  }
  std::sort(local_of_wedge.begin(), local_of_wedge.end());
  patch.corners.resize(patch.faces.size());
  for(std::size_t i = 0; i < patch.faces.size(); ++i)
    for(int k = 0; k < 3; ++k)
    {
      const Index w = input.corner_wedge[patch.faces[i]][k];
      patch.corners[i][k] = std::lower_bound(local_of_wedge.begin(), local_of_wedge.end(),
                                             std::make_pair(w, Index(0)))->second;
    }
  patch.sorted_faces.resize(patch.faces.size());
  for(std::size_t i = 0; i < patch.faces.size(); ++i)
    patch.sorted_faces[i] = { patch.faces[i], Index(i) };
  std::sort(patch.sorted_faces.begin(), patch.sorted_faces.end());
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
