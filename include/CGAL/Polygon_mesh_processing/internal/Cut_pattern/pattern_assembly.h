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
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/mark_placement.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/pattern_options.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/pattern_report.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/piece_marks.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/seam_simplification.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/sheet_nesting.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/flat_polygon.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/outcome.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>

#include <algorithm>
#include <cmath>
#include <iterator>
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
  out.number = piece.number;
  out.outline = piece.outline;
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
  for(double w : tab_width)
    out.number_of_tabs += w > 0;
  const std::vector<Fold_line> folds = fold_lines_of(piece);
  for(const Fold_line& line : folds)
    (line.mountain ? out.mountain_folds : out.valley_folds).push_back(line.points);
  out.number_of_crowded_marks = place_marks(piece, runs, folds, options.minimum_text_height, out);
  return true;
}

inline Polyline_2d convex_hull(const Polyline_2d& polygon)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  std::vector<K::Point_2> points, hull;
  for(const Point_2d& p : polygon)
    points.push_back(K::Point_2(p[0], p[1]));
  CGAL::convex_hull_2(points.begin(), points.end(), std::back_inserter(hull));
  Polyline_2d result;
  for(const K::Point_2& p : hull)
    result.push_back({ p.x(), p.y() });
  return result;
}

// The largest distance between two points of `polygon`: no side of a rectangle that holds it, in
// any orientation, is longer.
inline double diameter(const Polyline_2d& polygon)
{
  double largest = 0;
  for(std::size_t i = 0; i < polygon.size(); ++i)
    for(std::size_t j = i + 1; j < polygon.size(); ++j)
      largest = (std::max)(largest, distance(polygon[i], polygon[j]));
  return largest;
}

// The sheet: the given size, or one square sheet that holds everything (its side at least the
// longest piece's diameter, so that a long thin piece fits in any orientation).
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
    largest_extent = (std::max)(largest_extent, diameter(convex_hull(piece.cut_line)));
  }
  width = height = (std::max)(1.05 * largest_extent + 2 * options.piece_spacing, 2.5 * std::sqrt(total_area)) +
                   2 * options.sheet_margin;
}

// Moves every part of each piece where the nesting put its cut line (inside the sheet's margin).
inline bool place_pieces(const Nesting_result& nesting, double margin, Pattern& pattern, Cut_pattern_result& result)
{
  for(std::size_t k = 0; k < pattern.pieces.size(); ++k)
  {
    Pattern_piece& piece = pattern.pieces[k];
    const double rotation = nesting.rotation[k];
    const Point_2d shift = { nesting.translation[k][0] + margin, nesting.translation[k][1] + margin };
    piece.sheet = nesting.sheet[k];
    piece.rotation = rotation;
    piece.translation = shift;
    piece.cut_line = place(piece.cut_line, rotation, shift);
    piece.outline = place(piece.outline, rotation, shift);
    // Turned and moved in floating point, an outline whose vertices nearly touch may touch.
    if(!is_simple_polygon(piece.cut_line))
      return refuse(result, Cut_pattern_status::INVALID_PIECE,
                    "the cut line of patch " + std::to_string(piece.patch) +
                      " touches itself once placed on the sheet (its outline comes within rounding of itself)");
    for(std::vector<Polyline_2d>* lines : { &piece.fold_lines, &piece.mountain_folds, &piece.valley_folds, &piece.leaders })
      for(Polyline_2d& fold : *lines)
        fold = place(fold, rotation, shift);
    for(Pattern_text& label : piece.labels)
    {
      label.position = place(Polyline_2d(1, label.position), rotation, shift).front();
      label.angle = upright(label.angle + rotation);
    }
  }
  return true;
}

// Fills `pattern` (placed) and the figures of `result`.
inline bool assemble_pattern(const std::vector<Flat_piece>& given_pieces, const Pattern_options& options,
                             Pattern& pattern, Cut_pattern_result& result)
{
  for(const Flat_piece& piece : given_pieces)
    if(!is_simple_polygon(piece.outline))
      return refuse(result, Cut_pattern_status::INVALID_PIECE,
                    "the flat outline of patch " + std::to_string(piece.patch) + " is not a simple polygon");

  std::size_t number_of_marks = 0;
  std::vector<std::vector<Seam_run> > runs = find_seam_runs(given_pieces, number_of_marks);
  pattern = Pattern();
  pattern.number_of_seam_marks = number_of_marks;
  std::vector<Flat_piece> pieces = given_pieces;
  pattern.longest_mate_mismatch = simplify_seams(pieces, runs, options.cut_line_tolerance, options.maximum_edge_strain);
  const std::vector<std::vector<double> > tab_width = choose_tabs(pieces, runs, number_of_marks, options.glue_tab_width);
  pattern.pieces.assign(pieces.size(), Pattern_piece());
  for(std::size_t k = 0; k < pieces.size(); ++k)
    if(!make_pattern_piece(pieces[k], runs[k], tab_width[k], options, pattern.pieces[k], result))
      return false;

  double width = 0, height = 0;
  choose_sheet(pattern, options, width, height);
  std::vector<Polyline_2d> cut_lines;
  for(const Pattern_piece& piece : pattern.pieces)
    cut_lines.push_back(piece.cut_line);
  const double margin = options.sheet_margin;
  if(!(width > 2 * margin && height > 2 * margin))
    return refuse(result, Cut_pattern_status::INVALID_PARAMETER,
                  "the sheet's margin (" + length_text(margin, options.unit) + ") leaves no room on a " +
                    length_text(width, options.unit) + " x " + length_text(height, options.unit) + " sheet");
  const Nesting_result nesting = nest_on_sheets(cut_lines, width - 2 * margin, height - 2 * margin, options.piece_spacing);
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
                    length_text(height, options.unit) + " sheet within its margin of " +
                    length_text(margin, options.unit));

  pattern.sheet_width = width;
  pattern.sheet_height = height;
  pattern.number_of_sheets = nesting.number_of_sheets;
  pattern.unit = options.unit;
  if(!place_pieces(nesting, margin, pattern, result))
    return false;
  report_pattern(pattern, result);
  return true;
}

} // namespace Cut_pattern
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_PATTERN_ASSEMBLY_H
