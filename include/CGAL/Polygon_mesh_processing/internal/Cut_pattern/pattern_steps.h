// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The steps of make_cut_pattern() and write_cut_pattern() that do not depend on the user's types:
// from the flat pieces to the placed pattern (put together and nested), and from the pattern to
// the file (SVG, DXF or PDF). The compiled library holds them; a header-only translation unit has
// them inline.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_PATTERN_STEPS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_PATTERN_STEPS_H

#include <CGAL/Polygon_mesh_processing/Cut_pattern_result.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/cut_pattern_data.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/flat_pieces.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/pattern_assembly.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/pattern_check.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/pattern_options.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/pattern_report.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/svg_writer.h>
#ifdef CGAL_DEVELOPABLE_APPROXIMATION_WITH_DXFLIB
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/dxf_writer.h>
#endif
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/pdf_pages.h>
#ifdef CGAL_DEVELOPABLE_APPROXIMATION_WITH_CAIRO
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/pdf_writer.h>
#endif
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/outcome.h>

#include <string>
#include <vector>

#include <CGAL/Polygon_mesh_processing/internal/Developable_common/compiled_linkage_begin.h>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Cut_pattern {

// Puts the pattern together (pattern_assembly.h); returns false with `result` set, and `pattern`
// empty, if a piece cannot be cut or nested.
CGAL_DEVELOPABLE_APPROXIMATION_COMPILED_STEP
bool make_pattern(const std::vector<Flat_piece>& pieces, const Pattern_options& options, Pattern& pattern,
                  Cut_pattern_result& result)
{
  if(assemble_pattern(pieces, options, pattern, result))
    return true;
  pattern = Pattern();
  return false;
}

// Writes `pattern` in `format` (its PDF pages as `pdf_page` says); fills the figures of `result`
// from the pattern. Returns false with `result` set if the pattern is not one that can be written
// (pattern_check.h), the PDF's pages cannot hold its sheets, or the file cannot be written. A format
// the build lacks was refused by pattern_format().
CGAL_DEVELOPABLE_APPROXIMATION_COMPILED_STEP
bool write_pattern(const Pattern& pattern, Pattern_format format, Cut_pattern_pdf_page pdf_page,
                   const std::string& filename, Cut_pattern_result& result)
{
  const std::string invalid = invalid_pattern(pattern);
  if(!invalid.empty())
    return Developable_common::refuse(result, Cut_pattern_status::INVALID_PARAMETER, invalid);
  report_pattern(pattern, result);
  result.number_of_pages = 0;
  std::string error = "this build cannot write the format of " + filename;
  bool written = false;
  switch(format)
  {
    case Pattern_format::SVG: written = write_pattern_svg(pattern, filename, error); break;
    case Pattern_format::DXF:
#ifdef CGAL_DEVELOPABLE_APPROXIMATION_WITH_DXFLIB
      written = write_pattern_dxf(pattern, filename, error);
#endif
      break;
    case Pattern_format::PDF:
    {
#ifdef CGAL_DEVELOPABLE_APPROXIMATION_WITH_CAIRO
      Pdf_pages pages;
      if(!make_pdf_pages(pattern.sheet_width, pattern.sheet_height, pattern.number_of_sheets, pattern.unit, pdf_page,
                         pages, error))
        return Developable_common::refuse(result, Cut_pattern_status::INVALID_PARAMETER, error);
      written = write_pattern_pdf(pattern, pages, filename, error);
      if(written)
        result.number_of_pages = pages.number_of_pages();
#else
      (void)pdf_page;
#endif
      break;
    }
  }
  return written || Developable_common::refuse(result, Cut_pattern_status::WRITE_FAILED, error);
}

} // namespace Cut_pattern
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#include <CGAL/Polygon_mesh_processing/internal/Developable_common/compiled_linkage_end.h>

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_PATTERN_STEPS_H
