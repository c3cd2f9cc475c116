// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Public API: write_cut_pattern(), a cut pattern written as SVG, DXF or PDF for cutting machines
// and people: the placed pattern of make_cut_pattern(), or the flat pieces of a mesh made into one
// and written in one call.

#ifndef CGAL_POLYGON_MESH_PROCESSING_WRITE_CUT_PATTERN_H
#define CGAL_POLYGON_MESH_PROCESSING_WRITE_CUT_PATTERN_H

#include <CGAL/Polygon_mesh_processing/Cut_pattern.h>
#include <CGAL/Polygon_mesh_processing/Cut_pattern_result.h>
#include <CGAL/Polygon_mesh_processing/Developable_approximation_named_parameters.h>
#include <CGAL/Polygon_mesh_processing/make_cut_pattern.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/pattern_from_mesh.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/pattern_options.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/pdf_pages.h>

#include <CGAL/Named_function_parameters.h>

#include <string>

namespace CGAL {
namespace Polygon_mesh_processing {

/*!
 * \ingroup PkgDevelopableApproximationRefPatterns
 *
 * \brief writes the placed cut pattern `pattern` (as `make_cut_pattern()` makes it) to `filename`,
 * at true scale: SVG (extension `.svg`), DXF (`.dxf`, AutoCAD 2000) or PDF (`.pdf`), for laser
 * and knife cutters, plotters and printers.
 *
 * The file has six layers:
 * - `CUT`: one closed polygon per piece, where the sheet is cut (`Cut_pattern_piece::cut_line`);
 * - `FOLD`: where a glue tab folds, or, with an allowance, the outline (the line to sew or glue on);
 * - `MOUNTAIN` and `VALLEY`: the folds inside the pieces, mountain dash-dot and valley dashed, as
 *   papercraft patterns draw them;
 * - `LABEL`: the texts (piece numbers, seam codes, fold angles) and the leader lines;
 * - `SHEET`: the sheets, side by side (sheet `k` at \f$ x = k\,(W + W/20) \f$) in SVG and DXF.
 *
 * SVG files are in millimetres whatever the pattern's unit (one unit of the view box is a
 * millimetre); DXF files are in the pattern's unit, which their `$INSUNITS` names.
 * A PDF file (written with cairo) is made to be printed at 100 %: one page per sheet, of the
 * sheet's size (a sheet side may be at most 5080 mm, the largest page PDF readers open), or, with
 * `pdf_page` `A4` or `LETTER`, each sheet cut into overlapping tiles of that paper, with
 * registration marks to lay them one on the other, crop marks and a 50 mm bar to check the scale.
 * PDF pages keep no layers here: the layers are told apart by line style and colour, the labels
 * are searchable text, and lines have fixed widths on paper (0.2 mm for a cut). See
 * \ref DevApproxCutPatterns.
 *
 * \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
 *
 * \param filename the file to write, ending in `.svg`, `.dxf` or `.pdf`
 * \param pattern a placed pattern; it may have been changed since `make_cut_pattern()`, within
 *        what is checked below
 * \param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones
 *        listed below
 *
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{pdf_page}
 *     \cgalParamDescription{the pages of a PDF file: one per sheet, of its size, or each sheet on
 *       overlapping tiles of A4 or US Letter paper (see above); ignored for SVG and DXF}
 *     \cgalParamType{`CGAL::Polygon_mesh_processing::Cut_pattern_pdf_page`}
 *     \cgalParamDefault{`Cut_pattern_pdf_page::SHEET`}
 *   \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * \pre `filename` ends in `.svg`, `.dxf` or `.pdf` (with the library the format needs), and
 * `pattern` can be written (a known unit, sheets of a finite positive size, as many sheets as its
 * pieces use and not more than it has pieces, a cut line and an outline of at least 3 points per
 * piece, finite coordinates, positive text heights). All are checked before anything is computed: a
 * call that breaks one is refused with a status and a message, and writes nothing.
 *
 * \returns the pattern's figures, computed from `pattern` as `make_cut_pattern()` computes them,
 * and `number_of_pages` (of a PDF file; 0 for SVG and DXF); a status other than `SUCCESS` and a
 * message if nothing was written: a file name without a known extension, a `pdf_page` out of its
 * values, a pattern that cannot be written (a unit other than `"mm"`, `"cm"`, `"m"`, `"in"`, no
 * piece, sheets not of a finite positive size, a number of sheets not in [1, number of pieces], a
 * piece on a sheet beyond them, a cut line or outline of fewer than 3 points, a non-finite
 * coordinate or text height), a PDF page per sheet larger than 5080 mm or tiles that would take
 * more than 10000 pages (all `INVALID_PARAMETER`), DXF without dxflib or PDF without cairo
 * (`FORMAT_UNAVAILABLE`, the message says what is missing), or a file that cannot be written
 * (`WRITE_FAILED`). The file is written under a temporary name and renamed over `filename` when
 * complete (an existing file is replaced), so that no partial file is left.
 *
 * \cgalExample{Developable_approximation/developable_cut_pattern_example.cpp}
 *
 * \sa `make_cut_pattern()`, `write_assembly_map()`
 */
template <typename NamedParameters = parameters::Default_named_parameters>
Cut_pattern_result write_cut_pattern(const std::string& filename, const Cut_pattern& pattern,
                                     const NamedParameters& np = parameters::default_values())
{
  namespace impl = internal::Cut_pattern;
  Cut_pattern_result result;
  impl::Pattern_format format;
  const Cut_pattern_pdf_page pdf_page = impl::pdf_page_parameter(np);
  if(impl::pattern_format(filename, format, result) && impl::check_pdf_page(pdf_page, result))
    impl::write_pattern(pattern, format, pdf_page, filename, result);
  return result;
}

/*!
 * \ingroup PkgDevelopableApproximationRefPatterns
 *
 * \brief writes the flat pieces of `tmesh` to `filename` as a cut pattern: `make_cut_pattern()`
 * then `write_cut_pattern()` of the pattern, in one call.
 *
 * It takes the named parameters of both (those of `make_cut_pattern()` and `pdf_page`), and
 * refuses what either refuses, before anything is computed for what can be checked first (the
 * file's extension, the format's library, a given sheet too large for a PDF page). The figures it
 * returns are those of both.
 *
 * \pre the preconditions of `make_cut_pattern()`, and `filename` ends in `.svg`, `.dxf` or `.pdf`
 * (with the library the format needs). All are checked: a call that breaks one is refused with a
 * status and a message, and writes nothing.
 *
 * \cgalExample{Developable_approximation/developable_cut_pattern_example.cpp}
 *
 * \sa `make_cut_pattern()`, `segment_developable_patches()`, `unfold_developable_patches()`
 */
template <typename TriangleMesh, typename FacePatchMap, typename HalfedgeUVMap,
          typename NamedParameters = parameters::Default_named_parameters>
Cut_pattern_result write_cut_pattern(const std::string& filename, const TriangleMesh& tmesh,
                                     const FacePatchMap& face_patch_map, const HalfedgeUVMap& halfedge_uv_map,
                                     const NamedParameters& np = parameters::default_values())
{
  namespace impl = internal::Cut_pattern;
  Cut_pattern_result result;
  impl::Pattern_format format;
  const Cut_pattern_pdf_page pdf_page = impl::pdf_page_parameter(np);
  if(!impl::pattern_format(filename, format, result) || !impl::check_pdf_page(pdf_page, result))
    return result;
  Cut_pattern pattern;
  if(impl::pattern_from_mesh(tmesh, face_patch_map, halfedge_uv_map, np, &format, pdf_page, pattern, result))
    impl::write_pattern(pattern, format, pdf_page, filename, result);
  return result;
}

} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_WRITE_CUT_PATTERN_H
