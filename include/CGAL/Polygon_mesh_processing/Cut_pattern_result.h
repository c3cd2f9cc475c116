// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Public types of make_cut_pattern() and write_cut_pattern(): the page layout of the PDF files, and
// what both report.

#ifndef CGAL_POLYGON_MESH_PROCESSING_CUT_PATTERN_RESULT_H
#define CGAL_POLYGON_MESH_PROCESSING_CUT_PATTERN_RESULT_H

#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {

/*!
 * \ingroup PkgDevelopableApproximationRefPatterns
 * Outcome of `make_cut_pattern()` and `write_cut_pattern()`. Every value but `SUCCESS` means that
 * no pattern was made (`make_cut_pattern()` leaves it empty) and no file was written.
 */
enum class Cut_pattern_status
{
  SUCCESS = 0,            ///< the file was written
  EMPTY_MESH,             ///< the mesh has no face, hence no piece
  NOT_TRIANGLE_MESH,      ///< a face is not a triangle
  INVALID_MESH,           ///< the halfedge structure is not valid (`CGAL::is_valid_polygon_mesh()`; isolated vertices are allowed)
  NON_FINITE_COORDINATES, ///< a vertex has a NaN or infinite coordinate
  INVALID_PARAMETER,      ///< a named parameter is out of its range (in mesh units or once converted to the pattern's unit), a patch id of `face_patch_map` is not in [0, number of faces), the file name has no known extension, or a PDF's pages would be larger or more than PDF readers open
  INVALID_PIECE,          ///< a patch is not a topological disk, or its flat outline is not finite or not a simple polygon
  PIECE_TOO_LARGE,        ///< a piece does not fit on a sheet in any orientation
  FORMAT_UNAVAILABLE,     ///< DXF was asked for but the package was built without dxflib, or PDF without cairo
  WRITE_FAILED            ///< the file could not be written (no partial file is left)
};

/*!
 * \ingroup PkgDevelopableApproximationRefPatterns
 * The pages of a PDF cut pattern (named parameter `pdf_page` of `write_cut_pattern()`).
 */
enum class Cut_pattern_pdf_page
{
  SHEET = 0, ///< one page per sheet, of the sheet's size (for plotters and large-format printers)
  A4,        ///< each sheet printed on overlapping A4 tiles (210 x 297 mm), to be taped together
  LETTER     ///< each sheet printed on overlapping US Letter tiles (8.5 x 11 in), to be taped together
};

/*!
 * \ingroup PkgDevelopableApproximationRefPatterns
 * Returns a short English name of `status`, such as `"piece too large"`.
 */
inline const char* to_string(Cut_pattern_status status)
{
  switch(status)
  {
    case Cut_pattern_status::SUCCESS: return "success";
    case Cut_pattern_status::EMPTY_MESH: return "empty mesh";
    case Cut_pattern_status::NOT_TRIANGLE_MESH: return "not a triangle mesh";
    case Cut_pattern_status::INVALID_MESH: return "invalid mesh";
    case Cut_pattern_status::NON_FINITE_COORDINATES: return "non-finite coordinates";
    case Cut_pattern_status::INVALID_PARAMETER: return "invalid parameter";
    case Cut_pattern_status::INVALID_PIECE: return "invalid piece";
    case Cut_pattern_status::PIECE_TOO_LARGE: return "piece too large";
    case Cut_pattern_status::FORMAT_UNAVAILABLE: return "format unavailable";
    case Cut_pattern_status::WRITE_FAILED: return "write failed";
  }
  return "unknown status";
}

/*!
 * \ingroup PkgDevelopableApproximationRefPatterns
 * One piece of a cut pattern: where it went and how large it is. Lengths are in the pattern's
 * unit (see `make_cut_pattern()`), areas in its square.
 */
struct Cut_pattern_piece_report
{
  /// the patch id of the piece
  std::size_t patch = 0;
  /// the number written on it, from 1, in an order to assemble the pieces (see `make_cut_pattern()`)
  std::size_t number = 0;
  /// the sheet it is nested on, from 0
  std::size_t sheet = 0;
  /// the area of the 3D patch
  double area_3d = 0;
  /// the area inside its outline, flat (without allowance or tabs)
  double flat_area = 0;
  /// the area inside its cut line (with allowance or tabs): the material it takes
  double cut_area = 0;
  /// the number of its seam runs that carry a glue tab
  std::size_t number_of_tabs = 0;
  /// its outline as written (after the cut lines' simplification): the number of vertices, of
  /// those that turn by more than 10 degrees, of those that turn so against the outline (reflex),
  /// and its total turning in full turns (1 for a convex outline; a jagged one turns many times)
  std::size_t outline_vertices = 0, outline_sharp_turns = 0, outline_reflex_turns = 0;
  double outline_turns = 0;
  /// the number of its fold lines (each a polyline along one crease), mountain and valley
  std::size_t number_of_mountain_fold_lines = 0, number_of_valley_fold_lines = 0;
};

/*!
 * \ingroup PkgDevelopableApproximationRefPatterns
 * What `make_cut_pattern()` or `write_cut_pattern()` did, and the pattern's figures. It converts
 * to `true` exactly when the pattern was made (and, for `write_cut_pattern()`, written); otherwise
 * `status` and `message` say why.
 */
struct Cut_pattern_result
{
  /// `SUCCESS`, or why nothing was made or written
  Cut_pattern_status status = Cut_pattern_status::SUCCESS;
  /// a sentence saying what went wrong, empty on success
  std::string message;
  /// the number of pieces (patches with faces)
  std::size_t number_of_pieces = 0;
  /// the number of sheets the pieces are nested on
  std::size_t number_of_sheets = 0;
  /// the sheet size used, in the pattern's unit
  double sheet_width = 0, sheet_height = 0;
  /// the number of pages of a PDF file (a page per sheet, or per tile); `0` for SVG and DXF
  std::size_t number_of_pages = 0;
  /// the unit of the file: `"mm"`, `"cm"`, `"m"` or `"in"`
  std::string unit;
  /// the number of seams marked (each seam: one code on each of its two pieces)
  std::size_t number_of_seam_marks = 0;
  /// the number of glue tabs
  std::size_t number_of_tabs = 0;
  /// the number of fold lines drawn (mountain and valley), each with its angle written beside it
  std::size_t number_of_mountain_fold_lines = 0, number_of_valley_fold_lines = 0;
  /// the largest difference in length between the two sides of a seam, the edges a person joins
  /// (both are the same mesh vertices: they differ by the strain of the flattening)
  double longest_mate_mismatch = 0;
  /// the smallest cap height of a text of the pattern (at least `minimum_text_height`)
  double smallest_text_height = 0;
  /// the number of seam codes and fold angles that had to move away from their line, each joined
  /// to it by a leader line
  std::size_t number_of_leaders = 0;
  /// the number of marks that found no room inside their piece clear of the other marks and the
  /// fold lines (the piece is too small for them at `minimum_text_height`): they overlap something
  std::size_t number_of_crowded_marks = 0;
  /// the sum of the pieces' cut areas over the area of the sheets used
  double material_utilisation = 0;
  /// the same over the full sheets, every sheet but the last (with one sheet, `material_utilisation`)
  double full_sheet_utilisation = 0;
  /// the fewest sheets the pieces' cut areas could cover: their sum over a sheet's area, rounded
  /// up (no nesting uses fewer sheets)
  std::size_t sheets_lower_bound = 0;
  /// one report per piece, in patch order
  std::vector<Cut_pattern_piece_report> pieces;
  /// `true` if `status` is `SUCCESS`
  explicit operator bool() const { return status == Cut_pattern_status::SUCCESS; }
};

} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_CUT_PATTERN_RESULT_H
