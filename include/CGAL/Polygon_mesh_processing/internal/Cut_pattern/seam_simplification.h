// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Cut lines with fewer vertices that still mate: each seam is simplified once, for both of its
// pieces, so that the two edges a person joins are the same line.
//
// A piece's outline follows mesh edges: hundreds of short sides, with wiggles far below what a
// knife or a laser resolves. Each run of the outline (a seam, or a stretch of the mesh's border)
// is simplified by Douglas-Peucker within `tolerance` of itself, and within the strain budget
// (maximum_edge_strain) times each chord: the piece's shape then changes no more, relative to its
// size there, than the flattening's strain changes it. The two sides of a seam are the
// same mesh vertices seen in two flat pieces, in opposite orders: a vertex is kept on both if
// either side needs it, so both sides are chords between the same mesh vertices and have the same
// length up to the strain of the flattening (the flat pieces lay each mesh edge within the strain
// bound of its 3D length). Kept always: the ends of the runs (where three pieces meet) and the
// outline vertices where a fold line ends, so that folds end on the cut line. A piece whose
// simplified outline would not be simple keeps all its vertices, and so do the seams it shares.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_SEAM_SIMPLIFICATION_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_SEAM_SIMPLIFICATION_H

#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/cut_pattern_data.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/flat_pieces.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/piece_marks.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/flat_polygon.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Cut_pattern {

namespace seam_simplification_detail {

inline double distance_to_chord(const Point_2d& p, const Point_2d& a, const Point_2d& b)
{
  const double dx = b[0] - a[0], dy = b[1] - a[1], l2 = dx * dx + dy * dy;
  const double t = l2 > 0 ? (std::max)(0., (std::min)(1., ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2)) : 0.;
  return std::hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy);
}

// Douglas-Peucker on the outline vertices first .. first + count (modulo n): flags the vertices
// that keep the polyline within `tolerance` of the original, and within `relative_tolerance` times
// the length of each chord (its ends are flagged by the caller).
inline void flag_douglas_peucker(const Polyline_2d& outline, std::size_t first, std::size_t count, double tolerance,
                                 double relative_tolerance, std::vector<char>& keep)
{
  const std::size_t n = outline.size();
  std::vector<std::pair<std::size_t, std::size_t> > spans(1, { 0, count });
  while(!spans.empty())
  {
    const std::pair<std::size_t, std::size_t> span = spans.back();
    spans.pop_back();
    if(span.second <= span.first + 1)
      continue;
    const Point_2d& a = outline[(first + span.first) % n];
    const Point_2d& b = outline[(first + span.second) % n];
    double farthest = -1;
    std::size_t at = span.first;
    for(std::size_t j = span.first + 1; j < span.second; ++j)
    {
      const double d = distance_to_chord(outline[(first + j) % n], a, b);
      if(d > farthest)
        farthest = d, at = j;
    }
    if(farthest > (std::min)(tolerance, relative_tolerance * distance(a, b)))
    {
      keep[(first + at) % n] = 1;
      spans.push_back({ span.first, at });
      spans.push_back({ at, span.second });
    }
  }
}

} // namespace seam_simplification_detail

// The stretches of an outline between changes of neighbour: the seam runs and the mesh's border.
inline std::vector<std::pair<std::size_t, std::size_t> > outline_stretches(const Flat_piece& piece)
{
  const std::size_t n = piece.outline.size();
  std::vector<std::size_t> starts;
  for(std::size_t i = 0; i < n; ++i)
    if(piece.side_neighbor[i] != piece.side_neighbor[(i + n - 1) % n])
      starts.push_back(i);
  std::vector<std::pair<std::size_t, std::size_t> > stretches; // first side, number of sides
  if(starts.empty())
  {
    // One neighbour all round: two stretches, so that each has two kept ends.
    stretches.push_back({ 0, n / 2 });
    stretches.push_back({ n / 2, n - n / 2 });
    return stretches;
  }
  for(std::size_t s = 0; s < starts.size(); ++s)
  {
    const std::size_t next = starts[(s + 1) % starts.size()];
    stretches.push_back({ starts[s], (next + n - starts[s]) % n == 0 ? n : (next + n - starts[s]) % n });
  }
  return stretches;
}

// Simplifies the outlines of `pieces` and renumbers `runs` (find_seam_runs()) to the vertices
// kept; returns the largest difference in length between the two sides of a seam.
inline double simplify_seams(std::vector<Flat_piece>& pieces, std::vector<std::vector<Seam_run> >& runs,
                             double tolerance, double relative_tolerance)
{
  namespace detail = seam_simplification_detail;
  const std::size_t m = pieces.size();
  std::vector<std::vector<char> > keep(m);
  if(tolerance > 0)
    for(std::size_t k = 0; k < m; ++k)
    {
      const Flat_piece& piece = pieces[k];
      keep[k].assign(piece.outline.size(), 0);
      std::set<std::pair<double, double> > fold_ends;
      for(const Flat_fold& f : piece.folds)
      {
        fold_ends.insert({ f.a[0], f.a[1] });
        fold_ends.insert({ f.b[0], f.b[1] });
      }
      for(std::size_t i = 0; i < piece.outline.size(); ++i)
        if(fold_ends.count({ piece.outline[i][0], piece.outline[i][1] }))
          keep[k][i] = 1;
      for(const std::pair<std::size_t, std::size_t>& stretch : outline_stretches(piece))
      {
        keep[k][stretch.first] = 1;
        detail::flag_douglas_peucker(piece.outline, stretch.first, stretch.second, tolerance, relative_tolerance,
                                     keep[k]);
      }
    }
  else
    for(std::size_t k = 0; k < m; ++k)
      keep[k].assign(pieces[k].outline.size(), 1);

  // The two sides of each seam: (piece, run) by mark.
  std::vector<std::vector<std::pair<std::size_t, std::size_t> > > sides;
  for(std::size_t k = 0; k < m; ++k)
    for(std::size_t r = 0; r < runs[k].size(); ++r)
    {
      if(runs[k][r].mark >= sides.size())
        sides.resize(runs[k][r].mark + 1);
      sides[runs[k][r].mark].push_back({ k, r });
    }
  const auto run_vertex = [&](std::size_t k, std::size_t r, std::size_t j) {
    return (runs[k][r].first + j) % pieces[k].outline.size();
  };
  const auto keep_all_of_run = [&](std::size_t k, std::size_t r) {
    for(std::size_t j = 0; j <= runs[k][r].count; ++j)
      keep[k][run_vertex(k, r, j)] = 1;
  };
  // Whether two sides are the same mesh edges in opposite orders (not a loop round a piece, whose
  // two starts need not meet).
  const auto sides_pair = [&](const std::pair<std::size_t, std::size_t>& a, const std::pair<std::size_t, std::size_t>& b) {
    const Seam_run& ra = runs[a.first][a.second];
    const Seam_run& rb = runs[b.first][b.second];
    if(ra.count != rb.count || ra.count >= pieces[a.first].outline.size() || rb.count >= pieces[b.first].outline.size())
      return false;
    for(std::size_t j = 0; j < ra.count; ++j)
      if(pieces[a.first].side_edge[run_vertex(a.first, a.second, j)] !=
         pieces[b.first].side_edge[run_vertex(b.first, b.second, ra.count - 1 - j)])
        return false;
    return true;
  };
  // A vertex kept on one side is kept on the other (opposite order); sides that do not pair
  // vertex for vertex keep everything.
  const auto pair_sides = [&]() {
    for(const auto& seam : sides)
    {
      if(seam.size() == 2 && sides_pair(seam[0], seam[1]))
      {
        const std::size_t count = runs[seam[0].first][seam[0].second].count;
        for(std::size_t j = 0; j <= count; ++j)
        {
          char& a = keep[seam[0].first][run_vertex(seam[0].first, seam[0].second, j)];
          char& b = keep[seam[1].first][run_vertex(seam[1].first, seam[1].second, count - j)];
          a = b = char(a || b);
        }
      }
      else
        for(const auto& side : seam)
          keep_all_of_run(side.first, side.second);
    }
  };
  pair_sides();

  // Outlines that are not simple keep everything, as do the seams they share; repeat until none.
  std::vector<Polyline_2d> outlines(m);
  for(bool changed = true; changed;)
  {
    changed = false;
    for(std::size_t k = 0; k < m; ++k)
    {
      outlines[k].clear();
      for(std::size_t i = 0; i < pieces[k].outline.size(); ++i)
        if(keep[k][i])
          outlines[k].push_back(pieces[k].outline[i]);
      if(outlines[k].size() != pieces[k].outline.size() && !Developable_common::is_simple_polygon(outlines[k]))
      {
        std::fill(keep[k].begin(), keep[k].end(), char(1));
        for(std::size_t r = 0; r < runs[k].size(); ++r)
          for(const auto& side : sides[runs[k][r].mark])
            keep_all_of_run(side.first, side.second);
        changed = true;
      }
    }
    if(changed)
      pair_sides();
  }

  // The new outlines, sides and runs.
  for(std::size_t k = 0; k < m; ++k)
  {
    Flat_piece& piece = pieces[k];
    const std::size_t n = piece.outline.size();
    std::vector<std::size_t> new_index(n, 0);
    Flat_piece simplified = piece;
    simplified.outline.clear();
    simplified.side_edge.clear();
    simplified.side_neighbor.clear();
    for(std::size_t i = 0; i < n; ++i)
    {
      new_index[i] = simplified.outline.size();
      if(keep[k][i])
      {
        simplified.outline.push_back(piece.outline[i]);
        simplified.side_edge.push_back(piece.side_edge[i]);
        simplified.side_neighbor.push_back(piece.side_neighbor[i]);
      }
    }
    const std::size_t kept = simplified.outline.size();
    for(Seam_run& run : runs[k])
    {
      const std::size_t first = new_index[run.first % n] % kept;
      const std::size_t last = new_index[(run.first + run.count) % n] % kept;
      std::size_t count = (last + kept - first) % kept;
      if(count == 0)
        count = kept; // a run all round the piece
      run.first = first;
      run.count = count;
      run.length = 0;
      for(std::size_t j = 0; j < count; ++j)
        run.length += distance(simplified.outline[(first + j) % kept], simplified.outline[(first + j + 1) % kept]);
    }
    piece = std::move(simplified);
  }

  double mismatch = 0;
  for(const auto& seam : sides)
    if(seam.size() == 2)
      mismatch = (std::max)(mismatch, std::abs(runs[seam[0].first][seam[0].second].length -
                                               runs[seam[1].first][seam[1].second].length));
  return mismatch;
}

} // namespace Cut_pattern
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_SEAM_SIMPLIFICATION_H
