// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Public types: what nest_polygons() reports.

#ifndef CGAL_POLYGON_MESH_PROCESSING_POLYGON_NESTING_RESULT_H
#define CGAL_POLYGON_MESH_PROCESSING_POLYGON_NESTING_RESULT_H

#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {

/*!
 * \ingroup PkgDevelopableApproximationRefPatterns
 * Outcome of `nest_polygons()`. Every value but `SUCCESS` means that no polygon was placed (the
 * per-polygon vectors of `Polygon_nesting_result` are empty).
 */
enum class Polygon_nesting_status
{
  SUCCESS = 0,           ///< every polygon is placed
  INVALID_CONTAINER,     ///< a sheet side or the strip height is not finite or not positive
  INVALID_SPACING,       ///< the spacing is negative or not finite
  INVALID_ROTATIONS,     ///< an allowed rotation is not finite, or no rotation is allowed
  NON_FINITE_COORDINATE, ///< a vertex of `Polygon_nesting_result::offending_polygon` is NaN or infinite
  NOT_SIMPLE_POLYGON,    ///< a boundary of `offending_polygon` has fewer than 3 vertices or is not simple, or a hole is not strictly inside its outer boundary or meets another hole
  PIECE_TOO_LARGE        ///< `offending_polygon` fits the sheet (the strip's height) in none of its allowed rotations
};

/*!
 * \ingroup PkgDevelopableApproximationRefPatterns
 * Returns a short English name of `status`, such as `"piece too large"`.
 */
inline const char* to_string(Polygon_nesting_status status)
{
  switch(status)
  {
    case Polygon_nesting_status::SUCCESS: return "success";
    case Polygon_nesting_status::INVALID_CONTAINER: return "invalid container";
    case Polygon_nesting_status::INVALID_SPACING: return "invalid spacing";
    case Polygon_nesting_status::INVALID_ROTATIONS: return "invalid rotations";
    case Polygon_nesting_status::NON_FINITE_COORDINATE: return "non-finite coordinate";
    case Polygon_nesting_status::NOT_SIMPLE_POLYGON: return "not a simple polygon";
    case Polygon_nesting_status::PIECE_TOO_LARGE: return "piece too large";
  }
  return "unknown status";
}

/*!
 * \ingroup PkgDevelopableApproximationRefPatterns
 * The layout that `nest_polygons()` computed. Polygon `i` is placed as
 * \f$ R(\mathrm{rotation}[i])\, p + \mathrm{translation}[i] \f$ for each of its points `p` (a
 * counterclockwise rotation about the origin, then a translation; never a mirror image), on sheet
 * `sheet[i]` = \f$[0, W] \times [0, H]\f$, or in the strip \f$[0, \mathrm{strip\_length}] \times [0, H]\f$.
 * `place_nested_polygon()` computes it with the very expression the nesting used.
 */
struct Polygon_nesting_result
{
  /// what happened
  Polygon_nesting_status status = Polygon_nesting_status::INVALID_CONTAINER;
  /// with `NON_FINITE_COORDINATE`, `NOT_SIMPLE_POLYGON` and `PIECE_TOO_LARGE`: the index of the
  /// first polygon concerned
  std::size_t offending_polygon = 0;
  /// per polygon: its sheet, from 0 (always 0 for a strip)
  std::vector<std::size_t> sheet;
  /// per polygon: its rotation in degrees, counterclockwise, one of the allowed rotations
  std::vector<double> rotation;
  /// per polygon: its translation, applied after the rotation
  std::vector<std::array<double, 2> > translation;
  /// the number of sheets used (1 for a strip, 0 without polygons)
  std::size_t number_of_sheets = 0;
  /// for a strip: the largest x of the placed polygons (the strip starts at x = 0); 0 for sheets
  double strip_length = 0;
  /// the polygons' total area (outer boundaries minus holes) over the area of the sheets used, or
  /// of the strip up to `strip_length`
  double density = 0;
  /// the number of layouts the search evaluated
  std::size_t number_of_evaluations = 0;

  /// true when `status` is `SUCCESS`
  explicit operator bool() const { return status == Polygon_nesting_status::SUCCESS; }
};

} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_POLYGON_NESTING_RESULT_H
