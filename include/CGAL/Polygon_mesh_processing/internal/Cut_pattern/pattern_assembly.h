// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Puts a cut pattern together from the flat pieces: cut line (outline, allowance or tabs), fold
// lines (of tabs and allowances, and the folds inside the pieces), labels, then nests the cut lines on sheets and moves everything of a piece with it.
// Labels and tabs are made before nesting, in the piece's own frame, and turn with it.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_PATTERN_ASSEMBLY_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_PATTERN_ASSEMBLY_H

#include <CGAL/Polygon_mesh_processing/Cut_pattern_result.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/cut_lines.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/cut_pattern_data.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/flat_pieces.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/fold_marks.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/pattern_options.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/piece_marks.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/sheet_nesting.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/flat_polygon.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/outcome.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Cut_pattern {

using Developable_common::is_simple_polygon;
using Developable_common::refuse;

inline std::string length_text(double value, const std::string& unit)
{
  std::ostringstream s;
  s.precision(4);
  s << value << ' ' << unit;
  return s.str();
}

// The width of the tab of each run of each piece (0: none): one tab per seam, on the first of its
// two pieces where the cut line stays simple, at full width, then at half width.
inline std::vector<std::vector<double> > choose_tabs(const std::vector<Flat_piece>& pieces,
                                                     const std::vector<std::vector<Seam_run> >& runs,
                                                     std::size_t number_of_marks, double glue_tab_width)
{
  std::vector<std::vector<double> > tab_width(pieces.size());
  for(std::size_t k = 0; k < pieces.size(); ++k)
    tab_width[k].assign(runs[k].size(), 0.);
  if(!(glue_tab_width > 0))
    return tab_width;
  std::vector<char> mark_has_tab(number_of_marks, 0);
  for(int pass = 0; pass < 2; ++pass) // pass 0: the piece with the smaller patch id; 1: the other
    for(std::size_t k = 0; k < pieces.size(); ++k)
      for(std::size_t r = 0; r < runs[k].size(); ++r)
      {
        const Seam_run& run = runs[k][r];
        if(mark_has_tab[run.mark] || (pass == 0) != (pieces[k].patch <= run.neighbor))
          continue;
        for(double width : { glue_tab_width, glue_tab_width / 2 })
        {
          tab_width[k][r] = width;
          if(is_simple_polygon(cut_line_with_tabs(pieces[k].outline, runs[k], tab_width[k])))
          {
            mark_has_tab[run.mark] = 1;
            break;
          }
          tab_width[k][r] = 0;
        }
      }
  return tab_width;
}

// The cut line, fold lines and labels of one piece, in its own frame.
inline bool make_pattern_piece(const Flat_piece& piece, const std::vector<Seam_run>& runs,
                               const std::vector<double>& tab_width, const Pattern_options& options,
                               Pattern_piece& out, Cut_pattern_result& result)
{
  out.patch = piece.patch;
  out.area_3d = piece.area_3d;
  out.outline_area = std::abs(signed_area(piece.outline));
  if(options.seam_allowance > 0)
  {
    out.cut_line = offset_outline(piece.outline, options.seam_allowance);
    if(out.cut_line.size() < 3)
      return refuse(result, Cut_pattern_status::INVALID_PIECE,
                    "the seam allowance of patch " + std::to_string(piece.patch) + " could not be computed");
    Polyline_2d seam_line = piece.outline;
    seam_line.push_back(piece.outline.front());
    out.fold_lines.push_back(seam_line);
  }
  else
  {
    out.cut_line = cut_line_with_tabs(piece.outline, runs, tab_width);
    for(std::size_t r = 0; r < runs.size(); ++r)
      if(tab_width[r] > 0)
        out.fold_lines.push_back(run_polyline(piece.outline, runs[r]));
  }
  out.labels.push_back(piece_number_label(piece.outline, piece.patch));
  for(const Seam_run& run : runs)
    out.labels.push_back(seam_mark_label(piece.outline, run, out.labels.front().height));
  for(const Fold_line& line : fold_lines_of(piece))
  {
    (line.mountain ? out.mountain_folds : out.valley_folds).push_back(line.points);
    out.labels.push_back(fold_angle_label(line, out.labels.front().height));
  }
  return true;
}

// The sheet: the given size, or one square sheet that holds everything.
inline void choose_sheet(const Pattern& pattern, const Pattern_options& options, double& width, double& height)
{
  width = options.sheet_width;
  height = options.sheet_height;
  if(width > 0)
    return;
  double total_area = 0, largest_extent = 0;
  for(const Pattern_piece& piece : pattern.pieces)
  {
    total_area += std::abs(signed_area(piece.cut_line));
    double x0 = piece.cut_line[0][0], x1 = x0, y0 = piece.cut_line[0][1], y1 = y0;
    for(const Point_2d& p : piece.cut_line)
    {
      x0 = (std::min)(x0, p[0]);
      x1 = (std::max)(x1, p[0]);
      y0 = (std::min)(y0, p[1]);
      y1 = (std::max)(y1, p[1]);
    }
    largest_extent = (std::max)({ largest_extent, x1 - x0, y1 - y0 });
  }
  width = height = (std::max)(1.05 * largest_extent + 2 * options.piece_spacing, 2.5 * std::sqrt(total_area));
}

// Moves every part of each piece where the nesting put its cut line, and reports the pieces.
inline void place_pieces(const Nesting_result& nesting, const std::vector<std::vector<double> >& tab_width,
                         Pattern& pattern, Cut_pattern_result& result)
{
  result.pieces.clear();
  for(std::size_t k = 0; k < pattern.pieces.size(); ++k)
  {
    Pattern_piece& piece = pattern.pieces[k];
    const double rotation = nesting.rotation[k];
    const Point_2d& shift = nesting.translation[k];
    piece.sheet = nesting.sheet[k];
    piece.cut_line = place(piece.cut_line, rotation, shift);
    for(std::vector<Polyline_2d>* lines : { &piece.fold_lines, &piece.mountain_folds, &piece.valley_folds })
      for(Polyline_2d& fold : *lines)
        fold = place(fold, rotation, shift);
    for(Pattern_text& label : piece.labels)
    {
      label.position = place(Polyline_2d(1, label.position), rotation, shift).front();
      label.angle = upright(label.angle + rotation);
    }
    Cut_pattern_piece_report report;
    report.patch = piece.patch;
    report.sheet = piece.sheet;
    report.area_3d = piece.area_3d;
    report.flat_area = piece.outline_area;
    report.cut_area = std::abs(signed_area(piece.cut_line));
    for(double w : tab_width[k])
      report.number_of_tabs += w > 0;
    result.number_of_tabs += report.number_of_tabs;
    report.number_of_mountain_fold_lines = piece.mountain_folds.size();
    report.number_of_valley_fold_lines = piece.valley_folds.size();
    result.number_of_mountain_fold_lines += report.number_of_mountain_fold_lines;
    result.number_of_valley_fold_lines += report.number_of_valley_fold_lines;
    result.pieces.push_back(report);
  }
}

// Fills `pattern` (placed) and the counts of `result`.
inline bool assemble_pattern(const std::vector<Flat_piece>& pieces, const Pattern_options& options,
                             Pattern& pattern, Cut_pattern_result& result)
{
  for(const Flat_piece& piece : pieces)
    if(!is_simple_polygon(piece.outline))
      return refuse(result, Cut_pattern_status::INVALID_PIECE,
                    "the flat outline of patch " + std::to_string(piece.patch) + " is not a simple polygon");

  std::size_t number_of_marks = 0;
  const std::vector<std::vector<Seam_run> > runs = find_seam_runs(pieces, number_of_marks);
  result.number_of_seam_marks = number_of_marks;
  const std::vector<std::vector<double> > tab_width = choose_tabs(pieces, runs, number_of_marks, options.glue_tab_width);
  pattern.pieces.assign(pieces.size(), Pattern_piece());
  for(std::size_t k = 0; k < pieces.size(); ++k)
    if(!make_pattern_piece(pieces[k], runs[k], tab_width[k], options, pattern.pieces[k], result))
      return false;

  double width = 0, height = 0;
  choose_sheet(pattern, options, width, height);
  std::vector<Polyline_2d> cut_lines;
  double total_area = 0;
  for(const Pattern_piece& piece : pattern.pieces)
  {
    cut_lines.push_back(piece.cut_line);
    total_area += std::abs(signed_area(piece.cut_line));
  }
  const Nesting_result nesting = nest_on_sheets(cut_lines, width, height, options.piece_spacing);
  if(nesting.outcome == Nesting_result::Outcome::INVALID_INPUT)
    return refuse(result, Cut_pattern_status::INVALID_PARAMETER,
                  "the sheet (" + length_text(width, options.unit) + " x " + length_text(height, options.unit) +
                    ") or the spacing (" + length_text(options.piece_spacing, options.unit) +
                    ") is not a positive finite size in the pattern's unit");
  if(nesting.outcome == Nesting_result::Outcome::PIECE_TOO_LARGE)
    return refuse(result, Cut_pattern_status::PIECE_TOO_LARGE,
                  "piece " + std::to_string(pattern.pieces[nesting.too_large_piece].patch) + " (" +
                    length_text(nesting.too_large_width, options.unit) + " x " +
                    length_text(nesting.too_large_height, options.unit) +
                    ", with its allowance or tabs) does not fit on a " + length_text(width, options.unit) + " x " +
                    length_text(height, options.unit) + " sheet");

  pattern.sheet_width = width;
  pattern.sheet_height = height;
  pattern.number_of_sheets = nesting.number_of_sheets;
  pattern.sheet_gap = 0.05 * width;
  pattern.unit = options.unit;
  place_pieces(nesting, tab_width, pattern, result);
  result.number_of_pieces = pattern.pieces.size();
  result.number_of_sheets = pattern.number_of_sheets;
  result.sheet_width = width;
  result.sheet_height = height;
  result.unit = options.unit;
  result.material_utilisation = total_area / (double(pattern.number_of_sheets) * width * height);
  return true;
}

} // namespace Cut_pattern
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_PATTERN_ASSEMBLY_H
