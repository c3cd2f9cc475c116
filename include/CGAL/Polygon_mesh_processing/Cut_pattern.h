// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Public types: the placed cut pattern that make_cut_pattern() computes and write_cut_pattern()
// writes: every piece's lines, marks and placement, in the pattern's unit.

#ifndef CGAL_POLYGON_MESH_PROCESSING_CUT_PATTERN_H
#define CGAL_POLYGON_MESH_PROCESSING_CUT_PATTERN_H

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {

/*!
 * \ingroup PkgDevelopableApproximationRefPatterns
 * A text of a cut pattern (layer `LABEL`): a piece number, a seam code or a fold angle.
 */
struct Cut_pattern_text
{
  /// the centre of the text, on its sheet
  std::array<double, 2> position = { { 0, 0 } };
  /// its cap height (at least the pattern's `minimum_text_height`)
  double height = 0;
  /// its direction, in radians, counterclockwise from the x axis (texts are kept upright:
  /// in \f$(-\pi/2, \pi/2]\f$)
  double angle = 0;
  /// the text: digits for a piece number, capital letters for a seam code, e.g. `"90°"` (UTF-8) for a fold
  std::string text;
};

/*!
 * \ingroup PkgDevelopableApproximationRefPatterns
 * One piece of a cut pattern, placed on its sheet. Polygons and polylines are lists of points in
 * the sheet's frame \f$[0, W] \times [0, H]\f$, in the pattern's unit; closed polygons do not
 * repeat their first point.
 *
 * The placement maps the piece's flat position (the `halfedge_uv_map` given to
 * `make_cut_pattern()`, times the conversion to the pattern's unit) to the sheet:
 * \f$ p_{\mathrm{sheet}} = R(\mathrm{rotation})\, p_{\mathrm{flat}} + \mathrm{translation} \f$,
 * a counterclockwise rotation about the origin, then a translation, never a mirror image.
 */
struct Cut_pattern_piece
{
  /// the patch id of the piece (in `face_patch_map`)
  std::size_t patch = 0;
  /// the number written on it, from 1, in an order to assemble the pieces (see `make_cut_pattern()`)
  std::size_t number = 0;
  /// the sheet it is placed on, from 0
  std::size_t sheet = 0;
  /// its placement: the rotation, in radians, counterclockwise ...
  double rotation = 0;
  /// ... then the translation, in the pattern's unit
  std::array<double, 2> translation = { { 0, 0 } };
  /// closed, counterclockwise: where the sheet is cut (layer `CUT`): the outline, the outline
  /// grown by the seam allowance, or the outline with its glue tabs
  std::vector<std::array<double, 2> > cut_line;
  /// closed, counterclockwise: the piece's outline (its seam line), as simplified within the
  /// pattern's `cut_line_tolerance`
  std::vector<std::array<double, 2> > outline;
  /// open (layer `FOLD`): where each glue tab folds, or, with an allowance, the closed outline
  /// (first point repeated at the end), the line to sew or glue on
  std::vector<std::vector<std::array<double, 2> > > fold_lines;
  /// open: the folds inside the piece, seen from the printed side (the outside of the surface),
  /// layers `MOUNTAIN` (convex there) and `VALLEY` (concave)
  std::vector<std::vector<std::array<double, 2> > > mountain_folds, valley_folds;
  /// the piece's number first, then its seam codes, then its fold angles (layer `LABEL`)
  std::vector<Cut_pattern_text> labels;
  /// open (layer `LABEL`): from a seam or a fold to its mark, where the mark had to move away
  std::vector<std::vector<std::array<double, 2> > > leaders;
  /// the area of the 3D piece, in the square of the pattern's unit
  double area_3d = 0;
  /// the area inside the outline
  double outline_area = 0;
  /// the number of its seams that carry a glue tab
  std::size_t number_of_tabs = 0;
  /// the number of its marks that found no room clear of the other marks and the fold lines
  std::size_t number_of_crowded_marks = 0;
};

/*!
 * \ingroup PkgDevelopableApproximationRefPatterns
 * A placed cut pattern, as `make_cut_pattern()` computes it: the pieces nested on sheets of one
 * size, everything in the pattern's unit. `write_cut_pattern()` writes it (its SVG and DXF files
 * put sheet `k` at \f$ x = k\,(W + W/20) \f$; its PDF files give each sheet its own pages).
 * A program that drives its own cutter can read the pieces' lines here instead of a file.
 */
struct Cut_pattern
{
  /// the pieces, in patch order
  std::vector<Cut_pattern_piece> pieces;
  /// the size of a sheet, \f$W \times H\f$
  double sheet_width = 0, sheet_height = 0;
  /// the number of sheets
  std::size_t number_of_sheets = 0;
  /// the unit: `"mm"`, `"cm"`, `"m"` or `"in"`
  std::string unit;
  /// the number of seams marked (each seam: one code on each of its two pieces)
  std::size_t number_of_seam_marks = 0;
  /// the largest difference in length between the two sides of a seam
  double longest_mate_mismatch = 0;
};

} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_CUT_PATTERN_H
