// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The fold lines of a piece, as a person folds them: the fold edges inside the piece (flat_pieces.h)
// joined into polylines, one per crease, mountain and valley apart (the papercraft conventions
// draw them in two line styles), each with its angle written beside it once. A crease runs over
// tens of mesh edges; drawn edge by edge, its dashes would restart at every vertex and its angle
// would be written tens of times.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_FOLD_MARKS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_FOLD_MARKS_H

#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/cut_pattern_data.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/flat_pieces.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/piece_marks.h>

#include <CGAL/number_type_config.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Cut_pattern {

struct Fold_line
{
  Polyline_2d points;
  bool mountain = true;
  double angle = 0; // degrees, the largest |angle| of its edges
  double length = 0;
};

// The folds of `piece` joined into polylines: two fold edges of the same kind continue each other
// at a vertex where only they meet and they turn by at most 30 degrees (else they are two creases
// that meet, as at a cube's corner). A vertex is keyed by its mesh vertex and its flat point: a
// vertex on a slit is two points of the piece. Deterministic: in the order of the folds.
inline std::vector<Fold_line> fold_lines_of(const Flat_piece& piece)
{
  typedef std::pair<std::size_t, std::pair<double, double> > Key;
  const auto key = [](std::size_t v, const Point_2d& p) { return Key(v, { p[0], p[1] }); };
  std::vector<Fold_line> lines;
  for(int kind = 0; kind < 2; ++kind) // mountain, then valley
  {
    std::vector<std::size_t> folds;
    for(std::size_t i = 0; i < piece.folds.size(); ++i)
      if((piece.folds[i].angle > 0) == (kind == 0))
        folds.push_back(i);
    std::map<Key, std::vector<std::size_t> > at; // the folds (positions in `folds`) at each vertex
    for(std::size_t j = 0; j < folds.size(); ++j)
    {
      const Flat_fold& f = piece.folds[folds[j]];
      at[key(f.vertex_a, f.a)].push_back(j);
      at[key(f.vertex_b, f.b)].push_back(j);
    }
    std::vector<char> used(folds.size(), 0);
    // From the fold `j` through its end `end` (0: a, 1: b), appends the points of the chain.
    const auto walk = [&](std::size_t j, int end, Polyline_2d& points, double& angle, double& length) {
      for(;;)
      {
        const Flat_fold& f = piece.folds[folds[j]];
        const Point_2d& p = end == 0 ? f.a : f.b;
        const std::size_t v = end == 0 ? f.vertex_a : f.vertex_b;
        const std::vector<std::size_t>& next = at[key(v, p)];
        if(next.size() != 2)
          return;
        const std::size_t k = next[0] == j ? next[1] : next[0];
        if(used[k])
          return; // a closed loop
        const Flat_fold& g = piece.folds[folds[k]];
        const bool from_a = g.vertex_a == v && g.a == p;
        const Point_2d& q = end == 0 ? f.b : f.a; // the other end of the fold we come along
        const Point_2d& r = from_a ? g.b : g.a;  // the far end of the next one
        const double ux = p[0] - q[0], uy = p[1] - q[1], wx = r[0] - p[0], wy = r[1] - p[1];
        if(std::atan2(std::abs(ux * wy - uy * wx), ux * wx + uy * wy) > CGAL_PI / 6)
          return;
        used[k] = 1;
        points.push_back(from_a ? g.b : g.a);
        angle = (std::max)(angle, std::abs(g.angle));
        length += distance(g.a, g.b);
        j = k;
        end = from_a ? 1 : 0;
      }
    };
    for(std::size_t j = 0; j < folds.size(); ++j)
    {
      if(used[j])
        continue;
      used[j] = 1;
      const Flat_fold& f = piece.folds[folds[j]];
      Fold_line line;
      line.mountain = kind == 0;
      line.angle = std::abs(f.angle);
      line.length = distance(f.a, f.b);
      Polyline_2d backward(1, f.a), forward(1, f.b);
      walk(j, 0, backward, line.angle, line.length);
      walk(j, 1, forward, line.angle, line.length);
      line.points.assign(backward.rbegin(), backward.rend());
      line.points.insert(line.points.end(), forward.begin(), forward.end());
      lines.push_back(std::move(line));
    }
  }
  return lines;
}

// The angle of a fold line ("90°"), written along it at its middle, beside the line, sized to it
// and to the piece's number as the seam marks are.
inline Pattern_text fold_angle_label(const Fold_line& line, double piece_label_height)
{
  Point_2d middle, direction;
  point_on_polyline(line.points, line.length / 2, middle, direction);
  // Beside the line, so that the text does not sit on the dashes.
  return label_along(std::to_string(int(std::lround(line.angle))) + "\xC2\xB0", middle, direction, line.length,
                     piece_label_height, 0.9);
}

} // namespace Cut_pattern
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_FOLD_MARKS_H
