// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What write_cut_pattern() requires of a pattern it is given (one that make_cut_pattern() made,
// perhaps edited since): a known unit, sheets of a finite positive size, as many sheets as its
// pieces need and not more than it has pieces, each piece on one of them with a cut line and an
// outline of at least three points, and finite coordinates and text sizes everywhere (the writers
// check the coordinates again once converted to their own units).

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_PATTERN_CHECK_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_PATTERN_CHECK_H

#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/cut_pattern_data.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Cut_pattern {

// Why `pattern` cannot be written ("" if it can).
inline std::string invalid_pattern(const Pattern& pattern)
{
  if(pattern.unit != "mm" && pattern.unit != "cm" && pattern.unit != "m" && pattern.unit != "in")
    return "the pattern's unit must be \"mm\", \"cm\", \"m\" or \"in\", got \"" + pattern.unit + "\"";
  if(pattern.pieces.empty())
    return "the pattern has no piece";
  if(!(pattern.sheet_width > 0 && pattern.sheet_height > 0) || !std::isfinite(pattern.sheet_width * pattern.sheet_height))
    return "the pattern's sheets must have a finite positive size";
  if(pattern.number_of_sheets < 1 || pattern.number_of_sheets > pattern.pieces.size())
    return "the pattern's number of sheets must be in [1, number of pieces], got " +
           std::to_string(pattern.number_of_sheets);
  auto finite_line = [](const Polyline_2d& line) {
    return std::all_of(line.begin(), line.end(), [](const Point_2d& p) { return std::isfinite(p[0]) && std::isfinite(p[1]); });
  };
  for(std::size_t k = 0; k < pattern.pieces.size(); ++k)
  {
    const Pattern_piece& piece = pattern.pieces[k];
    const std::string which = "piece " + std::to_string(k) + " (patch " + std::to_string(piece.patch) + ") of the pattern";
    if(piece.sheet >= pattern.number_of_sheets)
      return which + " is on sheet " + std::to_string(piece.sheet) + " of " + std::to_string(pattern.number_of_sheets);
    if(piece.cut_line.size() < 3 || piece.outline.size() < 3)
      return which + " has a cut line or an outline of fewer than 3 points";
    bool finite = finite_line(piece.cut_line) && finite_line(piece.outline);
    for(const std::vector<Polyline_2d>* lines : { &piece.fold_lines, &piece.mountain_folds, &piece.valley_folds, &piece.leaders })
      for(const Polyline_2d& line : *lines)
        finite = finite && finite_line(line);
    for(const Pattern_text& label : piece.labels)
      finite = finite && std::isfinite(label.position[0]) && std::isfinite(label.position[1]) &&
               std::isfinite(label.angle) && label.height > 0 && std::isfinite(label.height);
    if(!finite)
      return which + " has a coordinate that is not finite, or a text whose height is not positive and finite";
  }
  return "";
}

} // namespace Cut_pattern
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_PATTERN_CHECK_H
