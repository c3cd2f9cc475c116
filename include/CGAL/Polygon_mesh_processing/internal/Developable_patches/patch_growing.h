// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Cuts a mesh into patches that can each be made from a flat sheet: grows a patch face by face
// from a seed, keeping it a topological disk and the angle defect of its inner vertices within a
// budget; lays it flat; if the layout breaks the strain bound (or overlaps itself), grows it again
// with half the budget, and after a few halvings keeps only the longest prefix of its growth order
// that holds it (the other faces grow into later patches). Last, small patches join a neighbour
// where the union still holds the bound.
//
// Why these rules:
// - A spherical cap of total curvature K flattens with an edge strain of about K / (6 pi); the
//   patches of a mesh after the flow, neither round nor of one sign, measured about three times
//   that under ARAP (bunny, eps = 0.5 %). Hence the budget: |sum of the inner defects| <= 2 pi eps
//   and sum of their absolute values <= 6 pi eps. The layout is what decides; the budget only keeps
//   the number of retries low. Once it is spent the patch stops: growing on could only add faces
//   around vertices that cannot close (slits), not area.
// - A vertex whose own defect exceeds the budget can never become inner: it stays on a seam.
//   After developable_approximation() these are the vertices where the flow concentrated the Gauss
//   curvature, so the seams follow the creases.
// - Growing by distance from the seed keeps patches round: little seam per area.
// - Each prefix of a growth order is itself a disk (every step keeps the disk), so the prefix
//   search always ends with a piece, and one face is always a piece: the loop terminates.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_PATCH_GROWING_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_PATCH_GROWING_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_input.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_layout_builder.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_patches {

class Patch_growing
{
public:
  Patch_growing(const Patch_input& input, double maximum_edge_strain)
    : m_input(input),
      m_maximum_edge_strain(maximum_edge_strain),
      m_signed_budget(2 * CGAL_PI * maximum_edge_strain),
      m_absolute_budget(3 * m_signed_budget),
      m_compactness(16),
      m_builder(input, maximum_edge_strain),
      m_patch_of(input.number_of_faces(), no_index),
      m_in_growing_patch(input.number_of_faces(), 0),
      m_faces_in_patch_at(input.number_of_wedges(), 0),
      m_is_blocked(input.number_of_wedges(), 0)
  {}

  // Fills `patches` (each a list of faces, the seed first) and their layouts.
  void segment(std::vector<Patch_layout>& layouts)
  {
    layouts.clear();
    const std::vector<Index> seeds = seed_order();
    std::size_t assigned = 0;
    while(assigned < m_input.number_of_faces())
      for(Index seed : seeds)
      {
        if(m_patch_of[seed] != no_index)
          continue;
        Patch_layout layout;
        grow_makeable(seed, layout);
        for(Index f : layout.faces)
          m_patch_of[f] = Index(layouts.size());
        assigned += layout.faces.size();
        layouts.push_back(std::move(layout));
      }
    merge_small_patches(layouts);
  }

  const std::vector<Index>& patch_of() const { return m_patch_of; }

private:
  // The greedy growth leaves small patches where the last seeds fill what is left (around the
  // vertices of large defect). Each patch of fewer than `small_patch` faces, smallest first, joins
  // the neighbour it shares the longest border with whose union is still a makeable piece (the
  // union is laid out and measured like any patch); then the ids are made consecutive again.
  void merge_small_patches(std::vector<Patch_layout>& layouts)
  {
    const std::size_t small_patch = 10;
    std::vector<std::pair<std::size_t, Index> > small;
    for(std::size_t p = 0; p < layouts.size(); ++p)
      if(layouts[p].faces.size() < small_patch)
        small.emplace_back(layouts[p].faces.size(), Index(p));
    std::sort(small.begin(), small.end());
    Patch_layout merged;
    for(const auto& entry : small)
    {
      const Index p = entry.second;
      if(layouts[p].faces.empty() || layouts[p].faces.size() >= small_patch)
        continue; // already merged into another, or grown by merges
      // The neighbours and the length of border shared with each.
      std::vector<std::pair<Index, double> > shared;
      for(Index f : layouts[p].faces)
        for(int k = 0; k < 3; ++k)
        {
          if(m_input.side_is_cut(f, k))
            continue;
          const Index q = m_patch_of[m_input.across[f][k]];
          if(q != p)
            shared.emplace_back(q, m_input.edge_length[m_input.edge_of[f][k]]);
        }
      std::sort(shared.begin(), shared.end());
      std::vector<std::pair<double, Index> > by_length;
      for(std::size_t i = 0; i < shared.size();)
      {
        double length = 0;
        std::size_t j = i;
        for(; j < shared.size() && shared[j].first == shared[i].first; ++j)
          length += shared[j].second;
        by_length.emplace_back(-length, shared[i].first);
        i = j;
      }
      std::sort(by_length.begin(), by_length.end());
      for(const auto& candidate : by_length)
      {
        const Index q = candidate.second;
        std::vector<Index> faces = layouts[q].faces;
        faces.insert(faces.end(), layouts[p].faces.begin(), layouts[p].faces.end());
        m_builder.lay_out(faces, merged);
        if(!merged.measures.makeable(m_maximum_edge_strain))
          continue;
        for(Index f : layouts[p].faces)
          m_patch_of[f] = q;
        layouts[q] = std::move(merged);
        layouts[p] = Patch_layout();
        break;
      }
    }
    // Consecutive ids, in the order of the patches that remain.
    std::vector<Index> new_id(layouts.size(), no_index);
    std::vector<Patch_layout> kept;
    for(std::size_t p = 0; p < layouts.size(); ++p)
      if(!layouts[p].faces.empty())
      {
        new_id[p] = Index(kept.size());
        kept.push_back(std::move(layouts[p]));
      }
    for(Index& id : m_patch_of)
      id = new_id[id];
    layouts.swap(kept);
  }

  // Flattest faces first (least angle defect at their corners), so that patches start inside
  // smooth regions and end at creases.
  std::vector<Index> seed_order() const
  {
    const std::size_t nf = m_input.number_of_faces();
    std::vector<std::pair<double, Index> > cost(nf);
    for(Index f = 0; f < nf; ++f)
    {
      double c = 0;
      for(Index v : m_input.faces[f])
        c += m_input.can_be_interior[v] ? std::abs(m_input.angle_defect[v]) : 0.;
      cost[f] = { c, f };
    }
    std::sort(cost.begin(), cost.end());
    std::vector<Index> order(nf);
    for(std::size_t i = 0; i < nf; ++i)
      order[i] = cost[i].second;
    return order;
  }

  // A patch while it grows from a seed: its faces in the order they joined, the candidates next to
  // it (nearest the seed first), its area, perimeter and the angle defects of its inner vertices,
  // and the wedges it touches (whose marks are cleared when the growth ends).
  struct Growth
  {
    typedef std::pair<double, Index> Candidate; // (distance to the seed, face)
    std::vector<Index> faces;
    std::vector<Index> touched_wedges;
    std::priority_queue<Candidate, std::vector<Candidate>, std::greater<Candidate> > candidates;
    Eigen::Vector3d center;
    double signed_defect = 0, absolute_defect = 0;
    double area = 0, perimeter = 0;
  };

  // The perimeter of the growing patch once face f has joined it (a side shared with the patch
  // leaves the border, the others join it).
  double perimeter_with(const Growth& growth, Index f) const
  {
    double perimeter = growth.perimeter;
    for(int k = 0; k < 3; ++k)
      perimeter += (!m_input.side_is_cut(f, k) && m_in_growing_patch[m_input.across[f][k]] ? -1. : 1.) *
                   m_input.edge_length[m_input.edge_of[f][k]];
    return perimeter;
  }

  void add_face(Growth& growth, Index f)
  {
    growth.faces.push_back(f);
    growth.area += m_input.area(f);
    growth.perimeter = perimeter_with(growth, f);
    m_in_growing_patch[f] = 1;
    for(Index w : m_input.corner_wedge[f])
      if(m_faces_in_patch_at[w]++ == 0)
        growth.touched_wedges.push_back(w);
    for(int k = 0; k < 3; ++k)
    {
      const Index g = m_input.across[f][k];
      if(!m_input.side_is_cut(f, k) && m_patch_of[g] == no_index && !m_in_growing_patch[g])
        growth.candidates.emplace((m_input.centroid(g) - growth.center).norm(), g);
    }
  }

  void end_growth(const Growth& growth)
  {
    for(Index f : growth.faces)
      m_in_growing_patch[f] = 0;
    for(Index w : growth.touched_wedges)
    {
      m_faces_in_patch_at[w] = 0;
      m_is_blocked[w] = 0;
    }
  }

  // Grows a disk from `seed` over unassigned faces, within `share` of the budget; returns its
  // faces in the order they joined.
  std::vector<Index> grow(Index seed, double share)
  {
    const double signed_budget = share * m_signed_budget, absolute_budget = share * m_absolute_budget;
    Growth growth;
    growth.center = m_input.centroid(seed);
    add_face(growth, seed);
    while(!growth.candidates.empty())
    {
      const Index f = growth.candidates.top().second;
      growth.candidates.pop();
      if(m_in_growing_patch[f])
        continue;
      // Sides shared with the patch (a seam is not shared), and corners already in it.
      const auto& wedges = m_input.corner_wedge[f];
      if(m_is_blocked[wedges[0]] || m_is_blocked[wedges[1]] || m_is_blocked[wedges[2]])
        continue;
      int shared_sides = 0, corners_in = 0, free_side = -1;
      for(int k = 0; k < 3; ++k)
      {
        if(!m_input.side_is_cut(f, k) && m_in_growing_patch[m_input.across[f][k]])
          ++shared_sides;
        else
          free_side = k;
        corners_in += m_faces_in_patch_at[wedges[k]] > 0;
      }
      if(shared_sides == 1 && corners_in == 2) // glued along one edge: still a disk
      {
        // A face that adds a vertex lengthens the border; where vertices cannot close (their
        // defects are above the budget) the patch would grow as a tree of triangles, valid but
        // with a seam through every vertex. Keep it compact: perimeter^2 <= 16 (4 pi area), a
        // strip about 60 times longer than wide.
        const double new_perimeter = perimeter_with(growth, f), new_area = growth.area + m_input.area(f);
        if(growth.faces.size() <= 4 || new_perimeter * new_perimeter <= m_compactness * 4 * CGAL_PI * new_area)
          add_face(growth, f);
        continue;
      }
      if(shared_sides != 2 || corners_in != 3)
        continue; // it would pinch the patch or close a hole
      // Two sides: the corner between them, opposite the free side, becomes an inner vertex (its
      // umbrella closes).
      const Index w = wedges[(free_side + 2) % 3];
      const double defect = m_input.angle_defect[m_input.wedge_vertex[w]];
      if(!m_input.wedge_is_closed[w] || m_faces_in_patch_at[w] + 1 != m_input.wedge_faces[w] ||
         std::abs(defect) > signed_budget)
      {
        // A cone vertex (or one that cannot be inner): it stays on the border. Growing on around it
        // would wrap the patch around it with a slit, which overlaps itself once flat where the
        // vertex is a saddle.
        m_is_blocked[w] = 1;
        continue;
      }
      if(std::abs(growth.signed_defect + defect) > signed_budget ||
         growth.absolute_defect + std::abs(defect) > absolute_budget)
        break; // the budget is spent: growing on would only add slits, not area around inner vertices
      growth.signed_defect += defect;
      growth.absolute_defect += std::abs(defect);
      add_face(growth, f);
    }
    end_growth(growth);
    return growth.faces;
  }

  // Grows from `seed` and lays the patch flat; while it breaks the bound, grows it again with half
  // the budget (one layout each, of a smaller patch); after a few halvings, keeps the longest
  // makeable prefix of the last growth, found by bisection (its other faces return to the pool).
  void grow_makeable(Index seed, Patch_layout& layout)
  {
    std::vector<Index> grown;
    for(double share = 1; share > 0.1; share /= 2)
    {
      grown = grow(seed, share);
      m_builder.lay_out(grown, layout);
      if(layout.measures.makeable(m_maximum_edge_strain) || grown.size() == 1)
        return;
    }
    keep_makeable_prefix(grown, layout);
  }

  void keep_makeable_prefix(const std::vector<Index>& grown, Patch_layout& layout) const
  {
    std::size_t good = 1, bad = grown.size();
    Patch_layout good_layout, trial;
    m_builder.lay_out(std::vector<Index>(grown.begin(), grown.begin() + 1), good_layout);
    while(bad - good > 1)
    {
      const std::size_t middle = good + (bad - good) / 2;
      m_builder.lay_out(std::vector<Index>(grown.begin(), grown.begin() + middle), trial);
      if(trial.measures.makeable(m_maximum_edge_strain))
      {
        good = middle;
        std::swap(good_layout, trial);
      }
      else
        bad = middle;
    }
    layout = std::move(good_layout);
  }

  const Patch_input& m_input;
  double m_maximum_edge_strain;
  double m_signed_budget, m_absolute_budget;
  double m_compactness; // largest perimeter^2 / (4 pi area) of a growing patch
  Patch_layout_builder m_builder;
  std::vector<Index> m_patch_of;
  std::vector<char> m_in_growing_patch;
  std::vector<Index> m_faces_in_patch_at; // per wedge
  std::vector<char> m_is_blocked; // wedges the growing patch must not wrap around
};

} // namespace Developable_patches
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_PATCH_GROWING_H
