// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The pages of a PDF cut pattern, before anything is drawn: one page per sheet at the sheet's
// size, or every sheet cut into tiles of A4 or Letter paper that overlap, to be printed at 100 %
// and taped together. A tile is a window onto its sheet, `pdf_tile_margin_mm` inside the paper's
// edges (office printers leave 3 to 6 mm blank), and neighbouring windows share a band
// `pdf_tile_overlap_mm` wide, where the registration marks are (pdf_writer.h).
//
// Both paper orientations are tried; the one that needs fewer tiles is used (portrait on a tie).
// Pages are checked against the limits of PDF readers before the file is made: a page side of at
// most 14400 units of 1/72 in (200 in, 5080 mm: PDF's Annex C, which Acrobat enforces), and a
// bounded number of pages.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_PDF_PAGES_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_PDF_PAGES_H

#include <CGAL/Polygon_mesh_processing/Cut_pattern_result.h>
#include <CGAL/Polygon_mesh_processing/Developable_approximation_named_parameters.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/outcome.h>

#include <CGAL/Named_function_parameters.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Cut_pattern {

constexpr double pdf_points_per_mm = 72 / 25.4;
constexpr double pdf_tile_margin_mm = 12;
constexpr double pdf_tile_overlap_mm = 10;
constexpr double pdf_largest_page_mm = 14400 / pdf_points_per_mm;
constexpr std::size_t pdf_most_pages = 10000;

inline double millimetres_per_unit(const std::string& unit)
{
  return unit == "cm" ? 10. : unit == "m" ? 1000. : unit == "in" ? 25.4 : 1.;
}

// The named parameter pdf_page, the only one of write_cut_pattern() of a pattern.
template <typename NamedParameters>
Cut_pattern_pdf_page pdf_page_parameter(const NamedParameters& np)
{
  return parameters::choose_parameter(parameters::get_parameter(np, Developable_common::internal_np::pdf_page),
                                      Cut_pattern_pdf_page::SHEET);
}

inline bool check_pdf_page(Cut_pattern_pdf_page page, Cut_pattern_result& result)
{
  return page == Cut_pattern_pdf_page::SHEET || page == Cut_pattern_pdf_page::A4 ||
         page == Cut_pattern_pdf_page::LETTER ||
         Developable_common::refuse(result, Cut_pattern_status::INVALID_PARAMETER,
                                    "named parameter pdf_page must be SHEET, A4 or LETTER, got " +
                                      std::to_string(int(page)));
}

// Where the pages go: in millimetres, on the paper and on the sheet.
struct Pdf_pages
{
  bool tiled = false;
  double page_width = 0, page_height = 0; // the paper, mm
  double margin = 0;                      // from the paper's edge to the window, mm (0 untiled)
  double window_width = 0, window_height = 0; // the part of a sheet one page shows, mm
  std::size_t rows = 1, columns = 1;      // tiles per sheet
  std::size_t sheets = 1;

  std::size_t number_of_pages() const { return sheets * rows * columns; }
  // The sheet coordinates (mm, y up from the sheet's bottom edge) of the left and bottom edges of
  // the window of tile (row, column); row 0 is at the top of the sheet, as one reads.
  double window_x(std::size_t column) const { return double(column) * (window_width - overlap()); }
  double window_y(std::size_t row, double sheet_height) const
  {
    return sheet_height - window_height - double(row) * (window_height - overlap());
  }
  double overlap() const { return tiled ? pdf_tile_overlap_mm : 0.; }
};

// Windows of `window` mm, overlapping by the overlap, needed to cover `length` mm; a double, so
// that a huge sheet cannot overflow an integer.
inline double tiles_along(double length, double window)
{
  if(length <= window)
    return 1;
  // The small tolerance keeps a sheet that fits exactly from getting a last tile of nothing.
  return std::ceil((length - pdf_tile_overlap_mm) / (window - pdf_tile_overlap_mm) - 1e-9);
}

// The pages for `sheets` sheets of `width` x `height` in `unit`. Returns false, with `error` set,
// when a page would be larger than PDF readers open, or there would be too many pages.
inline bool make_pdf_pages(double width, double height, std::size_t sheets, const std::string& unit,
                           Cut_pattern_pdf_page paper, Pdf_pages& pages, std::string& error)
{
  const double mm = millimetres_per_unit(unit);
  const double sheet_width = mm * width, sheet_height = mm * height;
  std::ostringstream size;
  size.precision(6);
  size << width << " x " << height << ' ' << unit;
  pages = Pdf_pages();
  pages.sheets = (std::max)(std::size_t(1), sheets);
  if(!(sheet_width > 0) || !(sheet_height > 0) || !std::isfinite(sheet_width) || !std::isfinite(sheet_height))
  {
    error = "the sheet (" + size.str() + ") has no finite size in millimetres";
    return false;
  }
  if(paper == Cut_pattern_pdf_page::SHEET)
  {
    if(sheet_width > pdf_largest_page_mm || sheet_height > pdf_largest_page_mm)
    {
      error = "a PDF page of the sheet's size (" + size.str() + ") would be larger than the 5080 mm (200 in) that PDF "
              "readers open: print it on tiles (pdf_page A4 or LETTER), or use smaller sheets";
      return false;
    }
    pages.page_width = pages.window_width = sheet_width;
    pages.page_height = pages.window_height = sheet_height;
    return true;
  }
  const bool a4 = paper == Cut_pattern_pdf_page::A4;
  const double short_side = a4 ? 210. : 215.9, long_side = a4 ? 297. : 279.4;
  pages.tiled = true;
  pages.margin = pdf_tile_margin_mm;
  std::size_t best = 0;
  for(bool landscape : { false, true })
  {
    const double w = landscape ? long_side : short_side, h = landscape ? short_side : long_side;
    const double window_w = w - 2 * pdf_tile_margin_mm, window_h = h - 2 * pdf_tile_margin_mm;
    const double columns = tiles_along(sheet_width, window_w), rows = tiles_along(sheet_height, window_h);
    if(best != 0 && !(rows * columns < double(pages.rows * pages.columns)))
      continue;
    if(rows * columns * double(pages.sheets) > double(pdf_most_pages))
      continue;
    pages.page_width = w;
    pages.page_height = h;
    pages.window_width = window_w;
    pages.window_height = window_h;
    pages.columns = std::size_t(columns);
    pages.rows = std::size_t(rows);
    best = pages.number_of_pages();
  }
  if(best == 0)
  {
    error = std::string("printing ") + std::to_string(pages.sheets) + " sheet(s) of " + size.str() + " on " +
            (a4 ? "A4" : "Letter") + " tiles would take more than " + std::to_string(pdf_most_pages) +
            " pages: use pdf_page SHEET, or smaller sheets";
    return false;
  }
  return true;
}

} // namespace Cut_pattern
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_PDF_PAGES_H
