// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What stays cut when two patches merge, so that their union can still be laid flat in one piece:
// - where the two patches share their border in several runs (their union would be a ring round a
//   limb, or round the middle of a box), only the longest run is glued; the others stay seams
//   inside the piece, as the line that opens a cylinder;
// - a vertex that concentrates curvature (a cube's corner, a cone's apex) can never become flat
//   inside a piece, so two patches that meet there could never merge, and a cube would stay six
//   squares. Paper and sheet metal are made otherwise: the piece goes round the cone with a slit
//   from the cone to its border, which the cone's defect opens in the flat (a cube's net, a cone's
//   sector). Where the glued run would close the umbrella of such a cone, its shortest path along
//   the run to a vertex that stays on the border remains cut. Only a cone whose defect is positive
//   and at least the fold angle gets one: the slit then opens by at least that angle in the flat,
//   never a zero-width cut; a saddle (negative defect) cut open would overlap itself.
// The merge keeps the union only if it still lays flat within the bounds (patch_merging.h). Here
// too: setting the cuts, and the shared borders a merge would glue.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_UNION_CUTS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_UNION_CUTS_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_input.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/seam_smoothing.h>

#include <algorithm>
#include <map>
#include <cstddef>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_patches {

// The edges to keep cut when two patches become patch `united` (`patch_of` gives it to the faces of
// both already), `former_faces` (sorted) the faces of one of them: the runs of their shared border
// but the longest, and, for every vertex of that run that would become inner with an angle defect
// of at least `minimum_cone_defect` (radians; 0: no slit), the shortest path along the run to a
// vertex that stays on the border. Paths towards a common vertex share their edges (a
// shortest-path forest), so the slits are trees hanging from the border, and the union of two
// disks stays a disk. Deterministic: ties go to the smaller index.
inline std::vector<Index> cuts_kept_in_union(const Patch_input& input, const Faces_at_vertices& adjacency,
                                     const std::vector<Index>& patch_of, Index united,
                                     const std::vector<Index>& former_faces, double minimum_cone_defect)
{
  std::vector<Index> cuts;
  const auto in_former = [&](Index f) { return std::binary_search(former_faces.begin(), former_faces.end(), f); };
  // The former seam: sides between the two parts, not cut by the user. Edges by index, each once.
  std::vector<std::pair<Index, std::pair<Index, Index> > > seam_edges; // (edge, (vertex, vertex))
  for(Index f : former_faces)
    for(int k = 0; k < 3; ++k)
    {
      const Index g = input.across[f][k];
      if(g == no_index || patch_of[g] != united || in_former(g) || input.side_is_cut(f, k))
        continue;
      seam_edges.push_back({ input.edge_of[f][k], { input.faces[f][k], input.faces[f][(k + 1) % 3] } });
    }
  if(seam_edges.empty())
    return cuts;
  std::sort(seam_edges.begin(), seam_edges.end());

  // The vertices of the former seam, numbered locally in index order.
  std::vector<Index> vertices;
  for(const auto& e : seam_edges)
  {
    vertices.push_back(e.second.first);
    vertices.push_back(e.second.second);
  }
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  const auto local = [&](Index v) { return Index(std::lower_bound(vertices.begin(), vertices.end(), v) - vertices.begin()); };
  std::vector<std::vector<std::pair<Index, std::size_t> > > around(vertices.size()); // (neighbour, seam edge)
  for(std::size_t i = 0; i < seam_edges.size(); ++i)
  {
    const Index a = local(seam_edges[i].second.first), b = local(seam_edges[i].second.second);
    around[a].push_back({ b, i });
    around[b].push_back({ a, i });
  }

  // The runs: connected parts of the shared border. All but the longest stay cut.
  std::vector<Index> run_of(vertices.size(), no_index);
  std::vector<double> run_length;
  for(std::size_t i = 0; i < vertices.size(); ++i)
  {
    if(run_of[i] != no_index)
      continue;
    const Index run = Index(run_length.size());
    run_length.push_back(0.);
    std::vector<Index> stack(1, Index(i));
    run_of[i] = run;
    while(!stack.empty())
    {
      const Index v = stack.back();
      stack.pop_back();
      for(const auto& next : around[v])
        if(run_of[next.first] == no_index)
        {
          run_of[next.first] = run;
          stack.push_back(next.first);
        }
    }
  }
  for(const auto& e : seam_edges)
    run_length[run_of[local(e.second.first)]] += input.edge_length[e.first];
  const Index glued = Index(std::max_element(run_length.begin(), run_length.end()) - run_length.begin());
  for(const auto& e : seam_edges)
    if(run_of[local(e.second.first)] != glued)
      cuts.push_back(e.first);

  // A vertex becomes inner if it can be interior, its umbrella is one wedge without a cut, and
  // every face at it is in the union.
  std::vector<char> becomes_inner(vertices.size(), 0), is_cone(vertices.size(), 0);
  bool any_cone = false;
  for(std::size_t i = 0; i < vertices.size(); ++i)
  {
    const Index v = vertices[i];
    if(run_of[i] != glued || !input.can_be_interior[v] || !(minimum_cone_defect > 0))
      continue;
    bool inner = true;
    for(Index c = adjacency.offset[v]; c < adjacency.offset[v + 1] && inner; ++c)
    {
      const Index f = adjacency.faces_at[c];
      const auto& t = input.faces[f];
      const int k = t[0] == v ? 0 : t[1] == v ? 1 : 2;
      inner = patch_of[f] == united && input.wedge_is_closed[input.corner_wedge[f][k]];
    }
    becomes_inner[i] = inner;
    is_cone[i] = inner && angle_defect_at(input, adjacency, v) >= minimum_cone_defect;
    any_cone = any_cone || is_cone[i];
  }
  if(!any_cone)
    return cuts;

  // A glued run that is a closed loop closes the surface (or fills a hole): there, slits from
  // the cones to the vertices already on a cut must join into one tree, so the loop is cut along
  // one arc through all of them and glued along the longest gap between two.
  bool is_loop = true;
  for(std::size_t i = 0; i < vertices.size() && is_loop; ++i)
    is_loop = run_of[i] != glued || around[i].size() == 2;
  if(is_loop)
  {
    Index start = 0;
    while(run_of[start] != glued)
      ++start;
    std::vector<Index> loop(1, start);        // its vertices in order
    std::vector<std::size_t> loop_edges;      // edge i from loop[i] to loop[i + 1] (cyclic)
    for(Index previous = no_index, v = start;;)
    {
      const auto& n = around[v];
      const std::size_t pick = (previous == no_index) ? (n[0].first < n[1].first ? 0 : 1) : (n[0].first == previous ? 1 : 0);
      loop_edges.push_back(n[pick].second);
      previous = v;
      v = n[pick].first;
      if(v == start)
        break;
      loop.push_back(v);
    }
    std::vector<std::size_t> must; // positions of the cones and of the vertices on a cut
    for(std::size_t i = 0; i < loop.size(); ++i)
      if(is_cone[loop[i]] || !becomes_inner[loop[i]])
        must.push_back(i);
    if(must.size() < 2)
      return cuts; // nothing to join: glued whole, the merge fails on the cone's defect
    std::size_t longest = 0;
    double longest_length = -1;
    for(std::size_t j = 0; j < must.size(); ++j)
    {
      const std::size_t from = must[j], to = j + 1 < must.size() ? must[j + 1] : must[0] + loop.size();
      double length = 0;
      for(std::size_t i = from; i < to; ++i)
        length += input.edge_length[seam_edges[loop_edges[i % loop.size()]].first];
      if(length > longest_length)
      {
        longest_length = length;
        longest = j;
      }
    }
    const std::size_t from = must[longest], to = longest + 1 < must.size() ? must[longest + 1] : must[0] + loop.size();
    for(std::size_t i = 0; i < loop.size(); ++i)
      if(!((i >= from && i < to) || (i + loop.size() >= from && i + loop.size() < to)))
        cuts.push_back(seam_edges[loop_edges[i]].first);
    std::sort(cuts.begin(), cuts.end());
    return cuts;
  }

  // Dijkstra from every vertex of the glued run that stays on the border, over that run.
  const double infinity = std::numeric_limits<double>::infinity();
  std::vector<double> distance(vertices.size(), infinity);
  std::vector<std::size_t> through(vertices.size(), std::size_t(-1)); // the seam edge towards the border
  typedef std::pair<double, Index> Entry;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry> > queue;
  for(std::size_t i = 0; i < vertices.size(); ++i)
    if(run_of[i] == glued && !becomes_inner[i])
    {
      distance[i] = 0;
      queue.push({ 0., Index(i) });
    }
  while(!queue.empty())
  {
    const Entry top = queue.top();
    queue.pop();
    if(top.first > distance[top.second])
      continue;
    for(const auto& next : around[top.second])
    {
      const double d = top.first + input.edge_length[seam_edges[next.second].first];
      if(d < distance[next.first])
      {
        distance[next.first] = d;
        through[next.first] = next.second;
        queue.push({ d, next.first });
      }
    }
  }

  std::vector<char> is_slit(seam_edges.size(), 0);
  for(std::size_t i = 0; i < vertices.size(); ++i)
  {
    if(!is_cone[i] || distance[i] == infinity)
      continue; // a cone that no path leaves stays inner: the merge fails on its defect
    for(Index v = Index(i); through[v] != std::size_t(-1) && !is_slit[through[v]];)
    {
      const std::size_t e = through[v];
      is_slit[e] = 1;
      const Index a = local(seam_edges[e].second.first), b = local(seam_edges[e].second.second);
      v = a == v ? b : a;
    }
  }
  for(std::size_t i = 0; i < seam_edges.size(); ++i)
    if(is_slit[i])
      cuts.push_back(seam_edges[i].first);
  std::sort(cuts.begin(), cuts.end());
  return cuts;
}

// Cuts (1) or glues (0) `edges`, and numbers the wedges again.
inline void set_cuts(Patch_input& input, const std::vector<Index>& edges, char cut)
{
  if(edges.empty())
    return;
  for(Index e : edges)
    input.edge_is_user_seam[e] = cut;
  make_wedges(input);
}

// The shared border length of each pair of neighbouring patches (a < b), cuts left out: what a
// merge would glue.
inline std::map<std::pair<Index, Index>, double> shared_borders(const Patch_input& input, const std::vector<Index>& patch_of)
{
  std::map<std::pair<Index, Index>, double> shared;
  for(Index f = 0; f < patch_of.size(); ++f)
    for(int k = 0; k < 3; ++k)
    {
      const Index g = input.across[f][k];
      if(g == no_index || patch_of[g] == patch_of[f] || input.edge_is_user_seam[input.edge_of[f][k]])
        continue;
      if(patch_of[f] < patch_of[g])
        shared[{ patch_of[f], patch_of[g] }] += input.edge_length[input.edge_of[f][k]];
    }
  return shared;
}

} // namespace Developable_patches
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_UNION_CUTS_H
