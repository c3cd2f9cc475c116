// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The marks of one piece, sized and placed: its number, a code on each seam, the angle of each
// fold. Sizes come from what they label (piece_marks.h, fold_marks.h) but never below the minimum
// cap height, and the number never above five times it (a 78 mm number on a large piece helped
// nobody); places come from label_layout.h, the number first (it gets the middle), then the seam
// codes, then the fold angles (of the folds at least 5 minimum heights long). A code or angle that
// had to leave its line gets a leader to it.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_MARK_PLACEMENT_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_MARK_PLACEMENT_H

#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/cut_lines.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/cut_pattern_data.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/flat_pieces.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/fold_marks.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/label_layout.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/piece_marks.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Cut_pattern {

// A fold line shorter than this many minimum cap heights is drawn without its angle: on organic
// shapes short creases are many, and their angles would cover the piece.
constexpr double minimum_labelled_fold = 5;

// Places `label` beside `line` (left of it, or on either side with `both_sides`), at its middle
// first, then further along it, then further from it, then anywhere inside the piece; adds a
// leader if it is not beside the line. Returns false if it fits nowhere (it stays at the middle).
inline bool place_along(Pattern_text& label, const Polyline_2d& line, bool both_sides, Label_layout& layout,
                        Pattern_piece& out)
{
  const double length = polyline_length(line), h = label.height;
  Point_2d middle, direction;
  point_on_polyline(line, length / 2, middle, direction);
  std::vector<Point_2d> candidates;
  auto add = [&](double s, double offset) {
    Point_2d p, d;
    point_on_polyline(line, s, p, d);
    candidates.push_back({ { p[0] - offset * h * d[1], p[1] + offset * h * d[0] } });
  };
  const double offset = 1.0;
  for(double fraction : { 0.5, 0.35, 0.65, 0.2, 0.8 })
    for(double side : { 1., -1. })
      if(side > 0 || both_sides)
        add(fraction * length, side * offset);
  const std::size_t beside = candidates.size();
  for(double further : { 2.5, 4., 6. })
    for(double side : { 1., -1. })
      if(side > 0 || both_sides)
        add(length / 2, side * further);
  label.angle = upright(std::atan2(direction[1], direction[0]));
  label.position = candidates.front();
  const int where = layout.place(label, candidates, middle);
  if(where >= int(beside))
    out.leaders.push_back(leader_line(middle, label));
  return where >= 0;
}

// The marks of `piece` in its own frame, into `out.labels` (the number first) and `out.leaders`;
// returns the number of marks that found no room.
inline std::size_t place_marks(const Flat_piece& piece, const std::vector<Seam_run>& runs,
                               const std::vector<Fold_line>& folds, double minimum_height, Pattern_piece& out)
{
  std::vector<Polyline_2d> fold_polylines;
  for(const Fold_line& fold : folds)
    fold_polylines.push_back(fold.points);
  Label_layout layout(piece.outline, fold_polylines);
  std::size_t crowded = 0;

  // The number: at the middle of its chord, as large as fits there within [1, 5] minimum heights.
  Pattern_text number = piece_number_label(piece.outline, piece.number);
  const Point_2d middle = number.position;
  const double largest = (std::min)(5 * minimum_height, (std::max)(number.height, minimum_height));
  bool placed = false;
  for(double h = largest; !placed && h >= minimum_height * 0.999 && h > 0; h *= 0.8)
  {
    number.height = (std::max)(h, minimum_height);
    placed = layout.place(number, { middle }, middle, false, false) >= 0;
  }
  if(!placed)
  {
    number.height = minimum_height;
    placed = layout.place(number, { middle }, middle) >= 0;
  }
  crowded += !placed;
  out.labels.push_back(number);

  // A code or an angle: sized to its line as before, within [1, 1.5] minimum heights.
  const auto sized = [&](Pattern_text label) {
    label.height = (std::min)((std::max)(label.height, minimum_height), 1.5 * minimum_height);
    return label;
  };
  for(const Seam_run& run : runs)
  {
    Pattern_text code = sized(seam_mark_label(piece.outline, run, number.height));
    crowded += !place_along(code, run_polyline(piece.outline, run), false, layout, out);
    out.labels.push_back(code);
  }
  for(const Fold_line& fold : folds)
  {
    if(fold.length < minimum_labelled_fold * minimum_height)
      continue;
    Pattern_text angle = sized(fold_angle_label(fold, number.height));
    crowded += !place_along(angle, fold.points, true, layout, out);
    out.labels.push_back(angle);
  }
  return crowded;
}

} // namespace Cut_pattern
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_MARK_PLACEMENT_H
