// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The numbers of the pieces, in an order to assemble them: the largest piece is 1, and each next
// number goes to the piece that shares the longest seam (in 3D) with the pieces numbered so far,
// so that every piece joins what is already built and neighbours get near numbers. A model in
// several parts starts each part at its largest remaining piece. The cut pattern and the assembly
// map number from the same mesh with this one function, so their numbers agree.
//
// The figures are summed in edge and face order of the indexed mesh (which both callers build
// from edges(tmesh) and faces(tmesh)), and ties go to the larger piece, then the smaller patch id:
// the numbers depend on the mesh and its patch ids only.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_ASSEMBLY_ORDER_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_ASSEMBLY_ORDER_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_common/indexed_triangle_mesh.h>

#include <algorithm>
#include <cstddef>
#include <queue>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Cut_pattern {

// Per patch id in [0, number_of_patches): its number from 1, or 0 if it has no face.
inline std::vector<std::size_t> assembly_numbers(const Developable_common::Indexed_triangle_mesh& mesh,
                                                 const std::vector<Developable_common::Index>& patch_of,
                                                 std::size_t number_of_patches)
{
  using Developable_common::Index;
  using Developable_common::no_index;
  const std::size_t nf = mesh.faces.size();
  std::vector<double> area(number_of_patches, 0.);
  std::vector<char> has_faces(number_of_patches, 0);
  // Per edge between two patches: the two patches and the edge's length, found once per edge.
  std::vector<std::tuple<Index, Index, double> > edge_seam(mesh.number_of_edges, std::make_tuple(no_index, no_index, 0.));
  for(std::size_t f = 0; f < nf; ++f)
  {
    const auto& v = mesh.faces[f];
    const Eigen::Vector3d& a = mesh.points[v[0]];
    area[patch_of[f]] += 0.5 * (mesh.points[v[1]] - a).cross(mesh.points[v[2]] - a).norm();
    has_faces[patch_of[f]] = 1;
    for(int k = 0; k < 3; ++k)
    {
      const Index g = mesh.across[f][std::size_t(k)];
      if(g == no_index || patch_of[g] == patch_of[f])
        continue;
      edge_seam[mesh.edge_of[f][std::size_t(k)]] =
        std::make_tuple((std::min)(patch_of[f], patch_of[g]), (std::max)(patch_of[f], patch_of[g]),
                        (mesh.points[v[std::size_t(k)]] - mesh.points[v[std::size_t(k + 1) % 3]]).norm());
    }
  }
  // The seams between patches: each pair once, with its length.
  std::vector<std::vector<std::pair<Index, double> > > neighbours(number_of_patches);
  {
    std::vector<std::tuple<Index, Index, double> > pairs;
    for(const auto& e : edge_seam)
      if(std::get<0>(e) != no_index)
        pairs.push_back(e);
    std::stable_sort(pairs.begin(), pairs.end(), [](const std::tuple<Index, Index, double>& x, const std::tuple<Index, Index, double>& y) {
      return std::get<0>(x) < std::get<0>(y) || (std::get<0>(x) == std::get<0>(y) && std::get<1>(x) < std::get<1>(y));
    });
    for(std::size_t i = 0; i < pairs.size();)
    {
      const Index p = std::get<0>(pairs[i]), q = std::get<1>(pairs[i]);
      double length = 0;
      for(; i < pairs.size() && std::get<0>(pairs[i]) == p && std::get<1>(pairs[i]) == q; ++i)
        length += std::get<2>(pairs[i]);
      neighbours[p].emplace_back(q, length);
      neighbours[q].emplace_back(p, length);
    }
  }

  // Greedy, with a queue of (seam to the numbered pieces, area, -patch): entries made stale by a
  // longer seam are skipped when they come out.
  typedef std::tuple<double, double, long long> Entry;
  std::priority_queue<Entry> frontier;
  std::vector<double> attached(number_of_patches, 0.);
  std::vector<std::size_t> number(number_of_patches, 0);
  std::vector<Index> by_area;
  for(std::size_t p = 0; p < number_of_patches; ++p)
    if(has_faces[p])
      by_area.push_back(Index(p));
  std::stable_sort(by_area.begin(), by_area.end(), [&](Index a, Index b) { return area[a] > area[b]; });
  std::size_t next = 1, largest_left = 0;
  while(next <= by_area.size())
  {
    Index p = no_index;
    while(!frontier.empty() && p == no_index)
    {
      const Entry top = frontier.top();
      frontier.pop();
      const Index q = Index(-std::get<2>(top));
      if(number[q] == 0 && std::get<0>(top) == attached[q])
        p = q;
    }
    if(p == no_index) // a new part of the model
    {
      while(number[by_area[largest_left]] != 0)
        ++largest_left;
      p = by_area[largest_left];
    }
    number[p] = next++;
    for(const auto& n : neighbours[p])
      if(number[n.first] == 0)
      {
        attached[n.first] += n.second;
        frontier.emplace(attached[n.first], area[n.first], -static_cast<long long>(n.first));
      }
  }
  return number;
}

} // namespace Cut_pattern
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_ASSEMBLY_ORDER_H
