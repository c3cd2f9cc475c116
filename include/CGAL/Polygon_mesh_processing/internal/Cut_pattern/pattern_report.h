// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The figures of a placed cut pattern (Cut_pattern_result), all read from the pattern itself, so
// that make_cut_pattern() and write_cut_pattern() of a pattern report the same: per piece its
// areas, marks and how its outline reads; in all, the sheets against the area bound and the
// utilisation of the full sheets.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_PATTERN_REPORT_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_PATTERN_REPORT_H

#include <CGAL/Polygon_mesh_processing/Cut_pattern_result.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/cut_pattern_data.h>

#include <CGAL/number_type_config.h>

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Cut_pattern {

// How the outline of a piece reads: its vertices, those that turn by more than 10 degrees (and
// against the outline, reflex), and its total turning in full turns (1 for a convex outline).
inline void report_outline_turns(const Polyline_2d& outline, Cut_pattern_piece_report& report)
{
  const std::size_t n = outline.size();
  report.outline_vertices = n;
  double turning = 0;
  for(std::size_t i = 0; i < n; ++i)
  {
    const Point_2d& a = outline[(i + n - 1) % n];
    const Point_2d& b = outline[i];
    const Point_2d& c = outline[(i + 1) % n];
    const double ux = b[0] - a[0], uy = b[1] - a[1], vx = c[0] - b[0], vy = c[1] - b[1];
    const double turn = std::atan2(ux * vy - uy * vx, ux * vx + uy * vy) * 180 / CGAL_PI;
    report.outline_sharp_turns += std::abs(turn) > 10;
    report.outline_reflex_turns += turn < -10;
    turning += std::abs(turn);
  }
  report.outline_turns = turning / 360;
}

// Fills every figure of `result` but its status, message and number of pages.
inline void report_pattern(const Pattern& pattern, Cut_pattern_result& result)
{
  result.number_of_pieces = pattern.pieces.size();
  result.number_of_sheets = pattern.number_of_sheets;
  result.sheet_width = pattern.sheet_width;
  result.sheet_height = pattern.sheet_height;
  result.unit = pattern.unit;
  result.number_of_seam_marks = pattern.number_of_seam_marks;
  result.longest_mate_mismatch = pattern.longest_mate_mismatch;
  result.number_of_tabs = result.number_of_mountain_fold_lines = result.number_of_valley_fold_lines = 0;
  result.number_of_leaders = result.number_of_crowded_marks = 0;
  result.smallest_text_height = 0;
  result.pieces.clear();
  double total_area = 0, area_on_full_sheets = 0;
  for(const Pattern_piece& piece : pattern.pieces)
  {
    Cut_pattern_piece_report report;
    report.patch = piece.patch;
    report.number = piece.number;
    report.sheet = piece.sheet;
    report.area_3d = piece.area_3d;
    report.flat_area = piece.outline_area;
    report.cut_area = std::abs(signed_area(piece.cut_line));
    report_outline_turns(piece.outline, report);
    report.number_of_tabs = piece.number_of_tabs;
    report.number_of_mountain_fold_lines = piece.mountain_folds.size();
    report.number_of_valley_fold_lines = piece.valley_folds.size();
    result.number_of_tabs += report.number_of_tabs;
    result.number_of_mountain_fold_lines += report.number_of_mountain_fold_lines;
    result.number_of_valley_fold_lines += report.number_of_valley_fold_lines;
    result.number_of_leaders += piece.leaders.size();
    result.number_of_crowded_marks += piece.number_of_crowded_marks;
    for(const Pattern_text& label : piece.labels)
      if(result.smallest_text_height == 0 || label.height < result.smallest_text_height)
        result.smallest_text_height = label.height;
    total_area += report.cut_area;
    if(piece.sheet + 1 < pattern.number_of_sheets)
      area_on_full_sheets += report.cut_area;
    result.pieces.push_back(report);
  }
  // The material: the utilisation of all sheets and of the full ones (all but the last), and
  // the fewest sheets the pieces' area could fit on.
  const double sheet_area = pattern.sheet_width * pattern.sheet_height;
  const double sheets = double(pattern.number_of_sheets);
  result.material_utilisation = sheets > 0 ? total_area / (sheets * sheet_area) : 0.;
  result.full_sheet_utilisation = pattern.number_of_sheets > 1 ? area_on_full_sheets / ((sheets - 1) * sheet_area)
                                                                : result.material_utilisation;
  result.sheets_lower_bound =
    sheet_area > 0 ? static_cast<std::size_t>((std::max)(1., std::ceil(total_area / sheet_area - 1e-9))) : 0;
}

} // namespace Cut_pattern
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_PATTERN_REPORT_H
