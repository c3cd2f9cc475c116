// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Few pieces from many: the patches of a segmentation are first refined (patch_refinement.h) so
// that their inner vertices are flat, then neighbours are merged while the union, refined again
// around the seam that disappears, keeps every inner defect within kappa, every vertex within its
// distance bound, and lays flat within the strain bound, its neighbours too (their seam vertices
// move). This is the order of Zhao et al. 2022 (segment coarsely, then make each piece
// developable), here driven by the measured layouts, so that the strain guarantee of the pieces
// holds for every patch of the result.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_PATCH_MERGING_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_PATCH_MERGING_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/fold_lines.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/merging_settings.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_input.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_layout.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_layout_builder.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_refinement.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/seam_smoothing.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/union_cuts.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_patches {

class Patch_merging
{
public:
  Patch_merging(const Patch_input& input, const std::vector<Index>& patch_of, std::size_t number_of_patches,
                const std::vector<Eigen::Vector3d>& reference, const std::vector<char>& is_fixed,
                const Merging_settings& settings)
    : m_input(input), m_patch_of(patch_of), m_number_of_patches(number_of_patches), m_reference(reference),
      m_is_fixed(is_fixed), m_settings(settings), m_adjacency(input)
  {
  }

  void run(Merging_outcome& out)
  {
    out.initial_number_of_patches = m_number_of_patches;
    m_faces_of.assign(m_number_of_patches, std::vector<Index>());
    for(Index f = 0; f < m_patch_of.size(); ++f)
      m_faces_of[m_patch_of[f]].push_back(f);
    refine_all(out);
    merge(false);
    absorb_small_patches();
    // Last, the pairs that only a cut inside the union lets merge (union_cuts.h): tried after the
    // others, so that a ring or a slit never takes a neighbour that a plain merge would have taken
    // (first, they gave bull 85 pieces against 75, drill 9 against 7).
    merge(true);
    smooth_seams();
    finish(out);
  }

private:
  // Refines every patch; a patch that was within the strain bound and is no longer (its seam
  // vertices moved for its neighbours) gets its vertices fixed, and the refinement starts again
  // from the input points, until every patch holds what it held.
  void refine_all(Merging_outcome& out)
  {
    const Patch_input original = m_input;
    const Patch_layout_builder builder(m_input, m_settings.maximum_edge_strain);
    m_layouts.assign(m_number_of_patches, Patch_layout());
    std::vector<char> was_makeable(m_number_of_patches, 0);
    for(std::size_t p = 0; p < m_number_of_patches; ++p)
      if(!m_faces_of[p].empty())
      {
        builder.lay_out(m_faces_of[p], m_layouts[p]);
        was_makeable[p] = m_layouts[p].measures.makeable(m_settings.maximum_edge_strain);
      }
    std::vector<char> fixed = m_is_fixed;
    for(int round = 0; round < 8; ++round)
    {
      m_input = original;
      Refinement_outcome refined;
      Patch_refinement refinement(m_input, m_patch_of, m_number_of_patches, m_reference, fixed, m_settings.refinement);
      refinement.run(refined);
      if(round == 0)
      {
        out.first_refinement_steps = refined.iterations;
        out.initial_max_inner_defect = refined.initial_max_inner_defect;
      }
      set_points(refined.points);
      bool all_hold = true;
      for(std::size_t p = 0; p < m_number_of_patches; ++p)
      {
        if(m_faces_of[p].empty())
          continue;
        builder.lay_out(m_faces_of[p], m_layouts[p]);
        if(was_makeable[p] && !m_layouts[p].measures.makeable(m_settings.maximum_edge_strain))
        {
          all_hold = false;
          for(Index f : m_faces_of[p])
            for(Index v : m_input.faces[f])
              fixed[v] = 1;
        }
      }
      if(all_hold)
      {
        m_is_flat.assign(m_number_of_patches, 1);
        for(std::size_t p = 0; p < m_number_of_patches; ++p)
          m_is_flat[p] = refined.max_inner_defect_of_patch[p] <= m_settings.refinement.maximum_angle_defect;
        return;
      }
    }
    // Not reached in practice; the input points hold what the segmentation measured.
    m_input = original;
    m_is_flat.assign(m_number_of_patches, 0);
    for(std::size_t p = 0; p < m_number_of_patches; ++p)
      if(!m_faces_of[p].empty())
        builder.lay_out(m_faces_of[p], m_layouts[p]);
  }

  void set_points(const std::vector<Eigen::Vector3d>& points)
  {
    for(Index v = 0; v < points.size(); ++v)
      if(points[v] != m_input.points[v])
        move_vertex(v, points[v]);
  }

  void move_vertex(Index v, const Eigen::Vector3d& p)
  {
    m_input.points[v] = p;
    for(Index c = m_adjacency.offset[v]; c < m_adjacency.offset[v + 1]; ++c)
    {
      const Index f = m_adjacency.faces_at[c];
      for(int k = 0; k < 3; ++k)
        m_input.edge_length[m_input.edge_of[f][k]] =
          (m_input.points[m_input.faces[f][(k + 1) % 3]] - m_input.points[m_input.faces[f][k]]).norm();
    }
  }

  // Passes over the pairs of neighbours, the longest shared border relative to the smaller patch
  // first; a patch merges at most once per pass, so that the order of the pairs decides little.
  // A pair that failed is tried again only after one of its patches changed. Stops at the target
  // number of patches, if any. `with_cuts`: only the pairs whose union needs a cut inside it.
  void merge(bool with_cuts)
  {
    std::vector<std::size_t> version(m_number_of_patches, 0);
    std::set<std::pair<std::pair<Index, std::size_t>, std::pair<Index, std::size_t> > > failed;
    std::size_t stamp = 0;
    std::size_t live = 0;
    for(const auto& faces : m_faces_of)
      live += !faces.empty();
    const auto target_reached = [&] { return live <= m_settings.target_number_of_patches; };
    for(bool merged = true; merged && !target_reached();)
    {
      merged = false;
      std::vector<double> area(m_number_of_patches, 0.);
      for(Index f = 0; f < m_patch_of.size(); ++f)
        area[m_patch_of[f]] += m_input.area(f);
      std::vector<std::pair<double, std::pair<Index, Index> > > candidates;
      for(const auto& pair : shared_borders(m_input, m_patch_of))
      {
        const double smaller = (std::min)(area[pair.first.first], area[pair.first.second]);
        candidates.push_back({ -pair.second / std::sqrt((std::max)(smaller, 1e-300)), pair.first });
      }
      std::sort(candidates.begin(), candidates.end());
      std::vector<char> changed(m_number_of_patches, 0);
      for(const auto& candidate : candidates)
      {
        const Index a = candidate.second.first, b = candidate.second.second;
        if(target_reached())
          break;
        if(changed[a] || changed[b])
          continue;
        const auto key = std::make_pair(std::make_pair(a, version[a]), std::make_pair(b, version[b]));
        if(failed.count(key))
          continue;
        std::set<Index> touched;
        if(try_merge(a, b, touched, with_cuts))
        {
          changed[a] = changed[b] = 1;
          version[a] = ++stamp;
          for(Index p : touched) // their seam vertices moved: worth another try
            version[p] = ++stamp;
          merged = true;
          ++m_merges;
          --live;
        }
        else
          failed.insert(key);
      }
    }
  }

  // A patch under 1 % of the area or a sliver (perimeter^2 / (4 pi area) over 8) that no merge took
  // tries its two longest-bordering neighbours once more, with twice the rings and twice the steps
  // of a merge: a piece nobody wants to cut. It stays where that fails too (the bounds force it).
  void absorb_small_patches()
  {
    const int rings = m_settings.rings;
    const std::size_t iterations = m_settings.merge_iterations;
    m_settings.rings = 2 * rings;
    m_settings.merge_iterations = 2 * iterations;
    std::vector<double> area(m_number_of_patches, 0.);
    double total = 0;
    for(Index f = 0; f < m_patch_of.size(); ++f)
    {
      area[m_patch_of[f]] += m_input.area(f);
      total += m_input.area(f);
    }
    const auto shared = shared_borders(m_input, m_patch_of);
    std::size_t live = 0;
    for(const auto& faces : m_faces_of)
      live += !faces.empty();
    for(Index p = 0; p < m_number_of_patches; ++p)
    {
      if(live <= m_settings.target_number_of_patches)
        break;
      const double perimeter = m_layouts[p].measures.outline_length;
      if(m_faces_of[p].empty() ||
         !(area[p] < 0.01 * total || perimeter * perimeter > 8 * 4 * CGAL_PI * area[p]))
        continue;
      std::vector<std::pair<double, Index> > neighbours; // longest shared border first
      for(const auto& pair : shared)
        if(pair.first.first == p || pair.first.second == p)
          neighbours.push_back({ -pair.second, pair.first.first == p ? pair.first.second : pair.first.first });
      std::sort(neighbours.begin(), neighbours.end());
      for(std::size_t i = 0; i < neighbours.size() && i < 2; ++i)
      {
        const Index q = neighbours[i].second;
        if(m_faces_of[q].empty())
          continue; // merged into another one in this pass
        std::set<Index> touched;
        if(try_merge(q, p, touched, false))
        {
          ++m_merges;
          --live;
          break;
        }
      }
    }
    m_settings.rings = rings;
    m_settings.merge_iterations = iterations;
  }

  // Merges b into a if the refined union and its neighbours hold the bounds, and gives the
  // neighbours whose vertices moved; else changes nothing. `with_cuts`: only if the union needs a
  // cut inside it (union_cuts.h), with that cut; else only if it needs none.
  bool try_merge(Index a, Index b, std::set<Index>& touched, bool with_cuts)
  {
    const double kappa = m_settings.refinement.maximum_angle_defect;
    const double epsilon = m_settings.maximum_edge_strain;
    for(Index f : m_faces_of[b])
      m_patch_of[f] = a;
    std::vector<Index> united = m_faces_of[a];
    united.insert(united.end(), m_faces_of[b].begin(), m_faces_of[b].end());
    std::sort(united.begin(), united.end());
    // All runs of the former seam but the longest, and slits from the cones it would close.
    const std::vector<Index> cuts = with_cuts ? cuts_kept_in_union(m_input, m_adjacency, m_patch_of, a, m_faces_of[b],
                                                                   m_settings.minimum_cone_defect)
                                              : std::vector<Index>();
    if(with_cuts && cuts.empty())
    {
      for(Index f : m_faces_of[b])
        m_patch_of[f] = b;
      return false; // tried without cuts already
    }
    set_cuts(m_input, cuts, 1);

    // The vertices that may move: those of the union within `rings` rings of the former seam.
    const std::size_t nv = m_input.points.size();
    std::vector<int> ring(nv, -1);
    std::vector<char> in_union(nv, 0);
    for(Index f : united)
      for(int k = 0; k < 3; ++k)
      {
        in_union[m_input.faces[f][k]] = 1;
        const Index g = m_input.across[f][k];
        if(g != no_index && m_patch_of[g] == a &&
           (std::binary_search(m_faces_of[b].begin(), m_faces_of[b].end(), f) !=
            std::binary_search(m_faces_of[b].begin(), m_faces_of[b].end(), g)))
          ring[m_input.faces[f][k]] = ring[m_input.faces[f][(k + 1) % 3]] = 0;
      }
    for(int r = 1; r <= m_settings.rings; ++r)
      for(Index f : united)
      {
        const auto& t = m_input.faces[f];
        if(ring[t[0]] == r - 1 || ring[t[1]] == r - 1 || ring[t[2]] == r - 1)
          for(Index v : t)
            if(ring[v] < 0)
              ring[v] = r;
      }
    std::vector<char> fixed(nv, 1);
    for(Index v = 0; v < nv; ++v)
      if(ring[v] >= 0 && in_union[v] && !m_is_fixed[v])
        fixed[v] = 0;

    // Measured on the part that can change only where the rest of the union is flat already (a
    // patch whose vertices the first refinement had to hold may not be).
    Refinement_settings local = m_settings.refinement;
    local.measure_moving_part_only = m_is_flat[a] && m_is_flat[b];
    local.maximum_iterations = (std::min)(local.maximum_iterations, m_settings.merge_iterations);
    Refinement_outcome refined;
    Patch_refinement refinement(m_input, m_patch_of, m_number_of_patches, m_reference, fixed, local);
    refinement.run(refined);
    const std::vector<double>& defect_before = refined.initial_max_inner_defect_of_patch;
    bool holds = refined.max_inner_defect_of_patch[a] <= kappa;

    // The new geometry, laid out: the union and every other patch at a moved vertex.
    std::vector<std::pair<Index, Eigen::Vector3d> > moved;
    if(holds)
    {
      for(Index v = 0; v < nv; ++v)
        if(refined.points[v] != m_input.points[v])
        {
          moved.emplace_back(v, m_input.points[v]);
          move_vertex(v, refined.points[v]);
          for(Index c = m_adjacency.offset[v]; c < m_adjacency.offset[v + 1]; ++c)
            if(m_patch_of[m_adjacency.faces_at[c]] != a)
              touched.insert(m_patch_of[m_adjacency.faces_at[c]]);
        }
    }
    const Patch_layout_builder builder(m_input, epsilon);
    Patch_layout united_layout;
    std::vector<std::pair<Index, Patch_layout> > neighbour_layouts;
    if(holds)
    {
      builder.lay_out(united, united_layout);
      holds = united_layout.measures.makeable(epsilon) && creases_within_limit(united);
    }
    for(auto p = touched.begin(); holds && p != touched.end(); ++p)
    {
      // A neighbour's inner vertices next to a moved one must stay within what they were.
      holds = refined.max_inner_defect_of_patch[*p] <= (m_is_flat[*p] ? kappa : (std::max)(kappa, defect_before[*p]));
      if(!holds)
        break;
      neighbour_layouts.emplace_back(*p, Patch_layout());
      builder.lay_out(m_faces_of[*p], neighbour_layouts.back().second);
      holds = (neighbour_layouts.back().second.measures.makeable(epsilon) && creases_within_limit(m_faces_of[*p])) ||
              !m_layouts[*p].measures.makeable(epsilon);
    }
    if(!holds)
    {
      for(auto it = moved.rbegin(); it != moved.rend(); ++it)
        move_vertex(it->first, it->second);
      for(Index f : m_faces_of[b])
        m_patch_of[f] = b;
      set_cuts(m_input, cuts, 0);
      return false;
    }
    m_is_flat[a] = 1; // every inner vertex of the union was measured within kappa
    m_faces_of[a].swap(united);
    m_faces_of[b].clear();
    m_layouts[a] = united_layout;
    m_layouts[b] = Patch_layout();
    for(auto& nl : neighbour_layouts)
      m_layouts[nl.first] = nl.second;
    return true;
  }

  // Straightens the seams of the result (seam_smoothing.h), then refines every patch again. Kept
  // only where every patch still holds what it held: lays flat within the strain bound if it did,
  // and no inner defect above kappa or its former largest. A patch that does not gets its vertices
  // held, and the smoothing starts again from the merged result without them.
  void smooth_seams()
  {
    if(m_settings.seam_smoothing_cycles <= 0 || m_settings.seam_smoothing_rounds <= 0)
      return;
    const double kappa = m_settings.refinement.maximum_angle_defect;
    const double epsilon = m_settings.maximum_edge_strain;
    Refinement_outcome before;
    Patch_refinement measure(m_input, m_patch_of, m_number_of_patches, m_reference, m_is_fixed, no_steps());
    measure.run(before);
    const Patch_input merged_input = m_input;
    const std::vector<Index> merged_patch_of = m_patch_of;
    const Faces_at_vertices& adjacency = m_adjacency;
    std::vector<char> held = m_is_fixed;
    for(int attempt = 0; attempt < 4; ++attempt)
    {
      // Each smoothing moves a seam vertex only as far as its inner neighbours stay within
      // 2 kappa; the refinement brings them back within kappa, and the seams can move on.
      for(int cycle = 0; cycle < m_settings.seam_smoothing_cycles; ++cycle)
      {
        for(int pass = 0; pass < 3; ++pass)
        {
          if(remove_seam_teeth(m_input, adjacency, held, kappa, m_patch_of) == 0)
            break;
        }
        Patch_input smoothed = m_input;
        for(int round = 0; round < m_settings.seam_smoothing_rounds; ++round)
          smooth_seam_vertices(smoothed, adjacency, m_patch_of, m_reference, held, m_settings.refinement.maximum_deviation,
                               kappa);
        set_points(smoothed.points);
        Refinement_settings local = m_settings.refinement;
        local.measure_moving_part_only = true;
        local.maximum_iterations = (std::min)(local.maximum_iterations, m_settings.merge_iterations);
        Refinement_outcome refined;
        Patch_refinement refinement(m_input, m_patch_of, m_number_of_patches, m_reference,
                                    vertices_away_from_seams(m_input, m_patch_of, held, 3), local);
        refinement.run(refined);
        set_points(refined.points);
      }
      Refinement_outcome after; // every inner vertex, not only those of the last refinement
      Patch_refinement measure_after(m_input, m_patch_of, m_number_of_patches, m_reference, m_is_fixed, no_steps());
      measure_after.run(after);

      std::vector<std::vector<Index> > faces_of(m_number_of_patches);
      for(Index f = 0; f < m_patch_of.size(); ++f)
        faces_of[m_patch_of[f]].push_back(f);
      const Patch_layout_builder builder(m_input, epsilon);
      std::vector<Patch_layout> layouts(m_number_of_patches);
      bool all_hold = true;
      for(std::size_t p = 0; p < m_number_of_patches; ++p)
      {
        if(faces_of[p].empty())
          continue;
        builder.lay_out(faces_of[p], layouts[p]);
        const bool was_makeable = !m_faces_of[p].empty() && m_layouts[p].measures.makeable(epsilon);
        if((was_makeable && !(layouts[p].measures.makeable(epsilon) && creases_within_limit(faces_of[p]))) ||
           after.max_inner_defect_of_patch[p] > (std::max)(kappa, before.max_inner_defect_of_patch[p]))
        {
          all_hold = false;
          for(Index f : faces_of[p])
            for(Index v : m_input.faces[f])
              held[v] = 1;
          for(Index f : m_faces_of[p]) // its faces before the teeth moved
            for(Index v : m_input.faces[f])
              held[v] = 1;
        }
      }
      if(all_hold)
      {
        m_faces_of.swap(faces_of);
        m_layouts.swap(layouts);
        return;
      }
      m_input = merged_input;
      m_patch_of = merged_patch_of;
    }
  }

  bool creases_within_limit(const std::vector<Index>& faces) const
  {
    return creases_within(m_input, m_patch_of, faces, m_settings.crease_angle_limit);
  }

  Refinement_settings no_steps() const
  {
    Refinement_settings s = m_settings.refinement;
    s.maximum_iterations = 0;
    return s;
  }

  // The patches renumbered 0, 1, ... in the order of their first face, with their layouts, and
  // the final defects and deviations.
  void finish(Merging_outcome& out)
  {
    std::vector<Index> id(m_number_of_patches, no_index);
    Index next = 0;
    out.patch_of.resize(m_patch_of.size());
    for(Index f = 0; f < m_patch_of.size(); ++f)
    {
      if(id[m_patch_of[f]] == no_index)
        id[m_patch_of[f]] = next++;
      out.patch_of[f] = id[m_patch_of[f]];
    }
    out.layouts.assign(next, Patch_layout());
    for(std::size_t p = 0; p < m_number_of_patches; ++p)
      if(id[p] != no_index)
        out.layouts[id[p]] = m_layouts[p];
    out.merges = m_merges;
    Patch_refinement measure(m_input, out.patch_of, next, m_reference, m_is_fixed, no_steps());
    measure.run(out.refinement);
    out.points = m_input.points;
    out.edge_is_cut = m_input.edge_is_user_seam;
  }

  Patch_input m_input; // its points and edge lengths follow the refinement
  std::vector<Index> m_patch_of;
  std::size_t m_number_of_patches;
  const std::vector<Eigen::Vector3d>& m_reference;
  const std::vector<char>& m_is_fixed;
  Merging_settings m_settings;
  Faces_at_vertices m_adjacency;
  std::vector<std::vector<Index> > m_faces_of;   // per patch, sorted
  std::vector<Patch_layout> m_layouts;          // per patch
  std::vector<char> m_is_flat;                  // per patch: every inner defect within kappa
  std::size_t m_merges = 0;
};

} // namespace Developable_patches
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_PATCHES_PATCH_MERGING_H
