// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writes a cut pattern as PDF with cairo, at true scale (one unit of PDF space is 1/72 in), on the
// pages of pdf_pages.h: a page per sheet, or tiles of office paper. The six layers of the SVG and
// DXF writers are drawn in the same order and colours, told apart by line style since cairo makes
// no PDF layers (optional content): SHEET grey, CUT solid red, FOLD dashed blue, MOUNTAIN
// dash-dot brown, VALLEY dashed green (the papercraft conventions), LABEL black text, centred and
// turned as the labels say, the cap height at the label's height. Text is real text (cairo's toy
// API with the system's sans-serif font), so viewers can search it and pdftotext reads it.
//
// Why so:
// - Line widths and dashes are fixed lengths on paper (0.2 mm for a cut), not a fraction of the
//   sheet as in the SVG: the file is printed at 100 %, where a width that grows with the sheet
//   would be 2 mm on a 2 m sheet.
// - The pieces are not filled: on paper a fill only costs ink, and cutters that import PDF want
//   the lines alone.
// - A tile shows only the pieces whose extent meets its window, clipped to it: a sheet on 50
//   tiles does not draw every piece 50 times. The registration marks of an overlap are placed in
//   sheet coordinates, so the same mark is printed at the same place of the sheet on both tiles
//   that share it: laid one on the other, the marks coincide. Crop marks show the window's corners
//   and, in the margin, where the neighbouring tile's window ends.
// - cairo writes into memory, and the bytes are committed at once (Developable_common/file_commit.h):
//   a failure leaves no partial file. Coordinates are checked before cairo sees any.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_PDF_WRITER_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_PDF_WRITER_H

#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/cut_pattern_data.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/pdf_pages.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/cairo_document.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/file_commit.h>

#include <CGAL/number_type_config.h>

#include <cairo-pdf.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Cut_pattern {

namespace pdf_writer_impl {

struct Line_style
{
  double red, green, blue;
  double width_mm;
  std::vector<double> dashes_mm; // empty: solid
};

// The extent of everything a piece draws, in sheet coordinates, for the tiles to skip it.
struct Extent
{
  double x_min = 0, y_min = 0, x_max = 0, y_max = 0;
  bool empty = true;
  void add(double x, double y, double radius = 0)
  {
    x_min = empty ? x - radius : (std::min)(x_min, x - radius);
    y_min = empty ? y - radius : (std::min)(y_min, y - radius);
    x_max = empty ? x + radius : (std::max)(x_max, x + radius);
    y_max = empty ? y + radius : (std::max)(y_max, y + radius);
    empty = false;
  }
  bool meets(double x0, double y0, double x1, double y1) const
  {
    return !empty && x_min <= x1 && x_max >= x0 && y_min <= y1 && y_max >= y0;
  }
};

// The extent of `piece`, or false if a coordinate, height or angle is not finite.
inline bool piece_extent(const Pattern_piece& piece, Extent& extent)
{
  bool finite = true;
  auto add_line = [&](const Polyline_2d& line) {
    for(const Point_2d& p : line)
    {
      finite = finite && std::isfinite(p[0]) && std::isfinite(p[1]);
      extent.add(p[0], p[1]);
    }
  };
  add_line(piece.cut_line);
  for(const auto* lines : { &piece.fold_lines, &piece.mountain_folds, &piece.valley_folds, &piece.leaders })
    for(const Polyline_2d& line : *lines)
      add_line(line);
  for(const Pattern_text& label : piece.labels)
  {
    finite = finite && std::isfinite(label.position[0]) && std::isfinite(label.position[1]) &&
             std::isfinite(label.height) && label.height >= 0 && std::isfinite(label.angle);
    // A glyph is at most about one cap height wide: this circle holds the turned text.
    extent.add(label.position[0], label.position[1], label.height * (1 + double(label.text.size())));
  }
  return finite && std::isfinite(extent.x_max - extent.x_min) && std::isfinite(extent.y_max - extent.y_min);
}

// From sheet coordinates (the pattern's unit, y up) to the page (points, y down): the window's
// top-left corner of the sheet goes to (left, top) of the page.
struct Page_frame
{
  double scale = 1;       // points per unit of the pattern
  double x0 = 0, y1 = 0;  // the window's left and top edges, in the pattern's unit
  double left = 0, top = 0;
  double x(double u) const { return left + scale * (u - x0); }
  double y(double v) const { return top + scale * (y1 - v); }
};

inline void add_polyline(cairo_t* cr, const Page_frame& frame, const Polyline_2d& line, bool closed)
{
  for(std::size_t i = 0; i < line.size(); ++i)
    (i == 0 ? cairo_move_to : cairo_line_to)(cr, frame.x(line[i][0]), frame.y(line[i][1]));
  if(closed && !line.empty())
    cairo_close_path(cr);
}

inline void stroke(cairo_t* cr, const Line_style& style)
{
  std::vector<double> dashes;
  for(double d : style.dashes_mm)
    dashes.push_back(d * pdf_points_per_mm);
  cairo_set_source_rgb(cr, style.red, style.green, style.blue);
  cairo_set_line_width(cr, style.width_mm * pdf_points_per_mm);
  cairo_set_dash(cr, dashes.empty() ? nullptr : dashes.data(), int(dashes.size()), 0);
  cairo_stroke(cr);
}

// `text` centred on (x, y) of the page (or starting there, if `from_left`), turned `angle`
// radians counterclockwise, its capitals `cap_height` points high; `cap_per_size` is the font's cap
// height per point of font size.
inline void centred_text(cairo_t* cr, const std::string& text, double x, double y, double angle, double cap_height,
                         double cap_per_size, bool from_left = false)
{
  if(text.empty() || !(cap_height > 0))
    return;
  cairo_save(cr);
  cairo_translate(cr, x, y);
  cairo_rotate(cr, -angle); // the page's y axis points down
  cairo_set_font_size(cr, cap_height / cap_per_size);
  cairo_text_extents_t extents;
  cairo_text_extents(cr, text.c_str(), &extents);
  cairo_move_to(cr, from_left ? 0. : -(extents.x_bearing + extents.width / 2), cap_height / 2);
  cairo_show_text(cr, text.c_str());
  cairo_restore(cr);
}

// What one page draws of the pattern: the pieces of `sheet` whose extent meets the window
// [x0, x1] x [y0, y1], layer after layer.
struct Page_content
{
  const Pattern& pattern;
  const std::vector<Extent>& extents;
  std::size_t sheet;
  double x0, y0, x1, y1;
  double cap_per_size;

  template <typename Draw>
  void for_each_piece(Draw draw) const
  {
    for(std::size_t k = 0; k < pattern.pieces.size(); ++k)
      if(pattern.pieces[k].sheet == sheet && extents[k].meets(x0, y0, x1, y1))
        draw(pattern.pieces[k]);
  }

  void draw(cairo_t* cr, const Page_frame& frame) const
  {
    const Line_style sheet_style{ 0.6, 0.6, 0.6, 0.15, {} }, cut{ 0.816, 0, 0, 0.2, {} },
      fold{ 0, 0.314, 0.816, 0.15, { 3, 1.5 } }, mountain{ 0.627, 0.314, 0, 0.25, { 5, 1.5, 1, 1.5 } },
      valley{ 0, 0.502, 0.251, 0.25, { 3, 1.5 } }, leader{ 0, 0, 0, 0.1, {} };
    cairo_rectangle(cr, frame.x(0), frame.y(pattern.sheet_height), frame.scale * pattern.sheet_width,
                    frame.scale * pattern.sheet_height);
    stroke(cr, sheet_style);
    for_each_piece([&](const Pattern_piece& p) { add_polyline(cr, frame, p.cut_line, true); });
    stroke(cr, cut);
    auto fold_layer = [&](const Line_style& style, std::vector<Polyline_2d> Pattern_piece::*lines) {
      for_each_piece([&](const Pattern_piece& p) {
        for(const Polyline_2d& line : p.*lines)
          add_polyline(cr, frame, line, false);
      });
      stroke(cr, style);
    };
    fold_layer(fold, &Pattern_piece::fold_lines);
    fold_layer(mountain, &Pattern_piece::mountain_folds);
    fold_layer(valley, &Pattern_piece::valley_folds);
    fold_layer(leader, &Pattern_piece::leaders);
    cairo_set_source_rgb(cr, 0, 0, 0);
    for_each_piece([&](const Pattern_piece& p) {
      for(const Pattern_text& label : p.labels)
        centred_text(cr, label.text, frame.x(label.position[0]), frame.y(label.position[1]), label.angle,
                     frame.scale * label.height, cap_per_size);
    });
  }
};

// A registration mark, a circle and a cross, centred on (x, y) of the page.
inline void add_target(cairo_t* cr, double x, double y)
{
  const double r = 2.5 * pdf_points_per_mm, arm = 4 * pdf_points_per_mm;
  cairo_new_sub_path(cr);
  cairo_arc(cr, x, y, r, 0, 2 * CGAL_PI);
  cairo_move_to(cr, x - arm, y);
  cairo_line_to(cr, x + arm, y);
  cairo_move_to(cr, x, y - arm);
  cairo_line_to(cr, x, y + arm);
}

inline void add_segment(cairo_t* cr, double x0, double y0, double x1, double y1)
{
  cairo_move_to(cr, x0, y0);
  cairo_line_to(cr, x1, y1);
}

// The marks of tile (row, column) around and in its window: crop marks at its corners, ticks
// where the neighbours' windows end, registration marks in the middle of each overlap, the tile's
// name and a scale bar to check the print.
inline void draw_tile_marks(cairo_t* cr, const Pdf_pages& pages, std::size_t sheet, std::size_t row,
                            std::size_t column, double cap_per_size)
{
  const double mm = pdf_points_per_mm, left = pages.margin * mm, top = left;
  const double w = pages.window_width * mm, h = pages.window_height * mm, right = left + w, bottom = top + h;
  const double o = pages.overlap() * mm, near_gap = 2 * mm, far_gap = 7 * mm;
  const bool has_left = column > 0, has_right = column + 1 < pages.columns, has_top = row > 0,
             has_bottom = row + 1 < pages.rows;
  // Vertical ticks above and below the window at x; horizontal ticks left and right of it at y.
  auto vertical_ticks = [&](double x) {
    add_segment(cr, x, top - near_gap, x, top - far_gap);
    add_segment(cr, x, bottom + near_gap, x, bottom + far_gap);
  };
  auto horizontal_ticks = [&](double y) {
    add_segment(cr, left - near_gap, y, left - far_gap, y);
    add_segment(cr, right + near_gap, y, right + far_gap, y);
  };
  vertical_ticks(left);
  vertical_ticks(right);
  horizontal_ticks(top);
  horizontal_ticks(bottom);
  if(has_left)
    vertical_ticks(left + o);
  if(has_right)
    vertical_ticks(right - o);
  if(has_top)
    horizontal_ticks(top + o);
  if(has_bottom)
    horizontal_ticks(bottom - o);
  // In the middle of the overlap (5 mm from the edge), a target 8 mm across stays in the window.
  for(double at : { 0.25, 0.75 })
  {
    if(has_left)
      add_target(cr, left + o / 2, top + at * h);
    if(has_right)
      add_target(cr, right - o / 2, top + at * h);
    if(has_top)
      add_target(cr, left + at * w, top + o / 2);
    if(has_bottom)
      add_target(cr, left + at * w, bottom - o / 2);
  }
  // The scale bar: 50 mm, its ends marked, clear of the ticks.
  const double bar_x = left + o + 5 * mm, bar_y = bottom + 0.5 * pages.margin * mm;
  add_segment(cr, bar_x, bar_y, bar_x + 50 * mm, bar_y);
  add_segment(cr, bar_x, bar_y - mm, bar_x, bar_y + mm);
  add_segment(cr, bar_x + 50 * mm, bar_y - mm, bar_x + 50 * mm, bar_y + mm);
  stroke(cr, Line_style{ 0, 0, 0, 0.1, {} });

  const std::string name = "sheet " + std::to_string(sheet + 1) + " of " + std::to_string(pages.sheets) + ", row " +
                           std::to_string(row + 1) + " of " + std::to_string(pages.rows) + ", column " +
                           std::to_string(column + 1) + " of " + std::to_string(pages.columns);
  cairo_set_source_rgb(cr, 0, 0, 0);
  centred_text(cr, name + " - tape the tiles with their marks over each other", left + w / 2, top / 2 + 1.5 * mm, 0,
               2 * mm, cap_per_size);
  centred_text(cr, "this bar is 50 mm long: print at 100 % (actual size)", bar_x + 55 * mm, bar_y, 0, 1.8 * mm,
               cap_per_size, true);
#if CAIRO_VERSION >= CAIRO_VERSION_ENCODE(1, 16, 0)
  cairo_pdf_surface_set_page_label(cairo_get_target(cr), name.c_str());
#endif
}

} // namespace pdf_writer_impl

// Writes `pattern` on `pages` (make_pdf_pages()) to `filename`. Returns false with `error` set,
// and writes nothing, if a coordinate is not finite or cairo fails.
inline bool write_pattern_pdf(const Pattern& pattern, const Pdf_pages& pages, const std::string& filename,
                              std::string& error)
{
  using namespace pdf_writer_impl;
  using Developable_common::append_bytes;
  using Developable_common::Cairo_document;
  std::vector<Extent> extents(pattern.pieces.size());
  for(std::size_t k = 0; k < pattern.pieces.size(); ++k)
    if(!piece_extent(pattern.pieces[k], extents[k]))
    {
      error = "the pattern has a coordinate that is not finite; nothing written to " + filename;
      return false;
    }
  const double mm = millimetres_per_unit(pattern.unit), pt = pdf_points_per_mm;
  std::string bytes;
  Cairo_document document;
  document.surface =
    cairo_pdf_surface_create_for_stream(append_bytes, &bytes, pt * pages.page_width, pt * pages.page_height);
  document.cr = cairo_create(document.surface);
  cairo_t* cr = document.cr;
#if CAIRO_VERSION >= CAIRO_VERSION_ENCODE(1, 16, 0)
  cairo_pdf_surface_set_metadata(document.surface, CAIRO_PDF_METADATA_TITLE, "Cut pattern");
  cairo_pdf_surface_set_metadata(document.surface, CAIRO_PDF_METADATA_CREATOR,
                                 "CGAL Developable_approximation, write_cut_pattern()");
#endif
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  // The font's cap height per point of size, measured on "H" (DejaVu Sans: 0.73).
  cairo_set_font_size(cr, 100);
  cairo_text_extents_t h;
  cairo_text_extents(cr, "H", &h);
  const double cap_per_size = h.height > 0 ? h.height / 100 : 0.7;

  for(std::size_t sheet = 0; sheet < pages.sheets && cairo_status(cr) == CAIRO_STATUS_SUCCESS; ++sheet)
    for(std::size_t row = 0; row < pages.rows; ++row)
      for(std::size_t column = 0; column < pages.columns; ++column)
      {
        cairo_pdf_surface_set_size(document.surface, pt * pages.page_width, pt * pages.page_height);
        Page_frame frame;
        frame.scale = pt * mm;
        frame.x0 = pages.window_x(column) / mm;
        const double y0 = pages.window_y(row, mm * pattern.sheet_height) / mm;
        frame.y1 = y0 + pages.window_height / mm;
        frame.left = frame.top = pt * pages.margin;
        const Page_content content{ pattern, extents, sheet, frame.x0, y0, frame.x0 + pages.window_width / mm,
                                    frame.y1, cap_per_size };
        cairo_save(cr);
        cairo_rectangle(cr, frame.left, frame.top, pt * pages.window_width, pt * pages.window_height);
        cairo_clip(cr);
        content.draw(cr, frame);
        cairo_restore(cr);
        if(pages.tiled)
          draw_tile_marks(cr, pages, sheet, row, column, cap_per_size);
#if CAIRO_VERSION >= CAIRO_VERSION_ENCODE(1, 16, 0)
        else
          cairo_pdf_surface_set_page_label(document.surface, ("sheet " + std::to_string(sheet + 1)).c_str());
#endif
        cairo_show_page(cr);
      }
  cairo_status_t status = cairo_status(cr);
  cairo_surface_finish(document.surface);
  if(status == CAIRO_STATUS_SUCCESS)
    status = cairo_surface_status(document.surface);
  if(status != CAIRO_STATUS_SUCCESS)
  {
    error = "cairo could not make the PDF (" + std::string(cairo_status_to_string(status)) + "); nothing written to " +
            filename;
    return false;
  }
  return Developable_common::commit_file(filename, bytes, error);
}

} // namespace Cut_pattern
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_PDF_WRITER_H
