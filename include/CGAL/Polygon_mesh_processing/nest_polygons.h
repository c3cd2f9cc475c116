// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Public API: nest_polygons(), true-shape nesting of polygons (with holes) on sheets or along a
// strip, and place_nested_polygon(), a polygon where the nesting put it.

#ifndef CGAL_POLYGON_MESH_PROCESSING_NEST_POLYGONS_H
#define CGAL_POLYGON_MESH_PROCESSING_NEST_POLYGONS_H

#include <CGAL/Polygon_mesh_processing/Polygon_nesting_result.h>
#include <CGAL/Polygon_mesh_processing/internal/Polygon_nesting/nesting_input.h>
#include <CGAL/Polygon_mesh_processing/internal/Polygon_nesting/nesting_piece.h>
#include <CGAL/Polygon_mesh_processing/internal/Polygon_nesting/raster_nesting.h>

#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {

/*!
 * \ingroup PkgDevelopableApproximationRefPatterns
 * The container and the search of `nest_polygons()`. A plain options struct rather than named
 * parameters: the rotations are a list, and the container is one of two kinds.
 */
struct Polygon_nesting_options
{
  /// the kind of container
  enum class Container
  {
    SHEETS, ///< sheets of `sheet_width` x `sheet_height`, as many as needed
    STRIP   ///< a strip of `strip_height`, as short as possible
  };
  /// sheets or a strip
  Container container = Container::SHEETS;
  /// the sheets' size, both finite and \f$ > 0 \f$ with `SHEETS`
  double sheet_width = 0, sheet_height = 0;
  /// the strip's fixed height (along y), finite and \f$ > 0 \f$ with `STRIP`; its length (along x,
  /// from 0) is what the nesting minimises
  double strip_height = 0;
  /// the least distance between two placed polygons, finite and \f$ \ge 0 \f$ (none to the
  /// container's border)
  double piece_spacing = 0;
  /// the rotations a polygon may take, in degrees counterclockwise (repeats modulo 360 are
  /// ignored); empty: `number_of_free_rotations` evenly spaced ones, \f$ 360 k / n \f$
  std::vector<double> allowed_rotations = { 0, 90, 180, 270 };
  /// with no `allowed_rotations`, how many evenly spaced rotations ("free" orientation)
  std::size_t number_of_free_rotations = 16;
  /// the search's budget: the number of layouts it evaluates (at least the two greedy ones); the
  /// result depends on it, never on the machine's speed or threads
  std::size_t number_of_evaluations = 200;
  /// the raster's resolution: cells across the median polygon's shorter side (bounded so that
  /// the container's shorter side has 256 to 4096 cells); finer costs time, coarser density
  double cells_per_piece = 40;

  /// sheets of `width` x `height`
  static Polygon_nesting_options sheets(double width, double height)
  {
    Polygon_nesting_options options;
    options.sheet_width = width;
    options.sheet_height = height;
    return options;
  }
  /// a strip of `height`
  static Polygon_nesting_options strip(double height)
  {
    Polygon_nesting_options options;
    options.container = Container::STRIP;
    options.strip_height = height;
    return options;
  }
};

/*!
 * \ingroup PkgDevelopableApproximationRefPatterns
 *
 * \brief places `polygons` without overlap on as few sheets as possible, or along a strip as short
 * as possible, each turned by one of the allowed rotations (never mirrored).
 *
 * Any two placed polygons are at least `options.piece_spacing` apart (with spacing 0, their
 * interiors are disjoint), and each lies inside its sheet, or in the strip
 * \f$ [0, \mathrm{strip\_length}] \times [0, \mathrm{strip\_height}] \f$. A polygon with holes may
 * get other polygons in its holes, at the spacing from it.
 *
 * The method is true-shape bottom-left fill on a fine raster, whose placement order a local search
 * improves: each polygon, in its allowed rotations, is rounded out to the cells it may touch (a
 * conservative mask, holes left free); in a given order each goes to the first sheet where it fits,
 * at the position whose top (for a strip: whose end) is lowest, then leftmost, which also fills
 * gaps and holes; a piece that fits no sheet opens a new one, so the sheets before the last are
 * filled first. The search then swaps and moves polygons in the order, keeping the changes that
 * make the layout no worse (fewer sheets, then less area on the last sheet, so that the others
 * are full, then a lower last sheet; or a shorter strip), and restarting from the best layout when
 * it is stuck, for
 * `options.number_of_evaluations` layouts. The raster rounds each polygon out by about a cell on
 * each side, which costs density in proportion to `1 / options.cells_per_piece`.
 *
 * The result is deterministic: the same input and options give the same layout to the last bit,
 * on any machine and with any number of threads (the search is single-threaded, with a fixed
 * seed, and its budget counts layouts, not seconds).
 *
 * \tparam PolygonRange a range of `CGAL::Polygon_2<K>` or of `CGAL::Polygon_with_holes_2<K>`,
 * with any kernel `K` whose number type converts to `double` with `CGAL::to_double()`
 * (boundaries in any orientation)
 *
 * \param polygons the polygons to place
 * \param options the container, the spacing, the rotations and the search's budget
 *
 * \pre every polygon's outer boundary and holes are simple, with at least 3 finite vertices, each
 * hole strictly inside its boundary and apart from the other holes; the sheet or the strip has
 * finite positive sides; the spacing is finite and at least 0; the allowed rotations are finite and
 * not empty. All are checked before anything is computed: a call that breaks one is refused with a
 * status and a message, and places nothing.
 *
 * \returns the layout (`Polygon_nesting_result`): the sheet, rotation and translation of each
 * polygon, the number of sheets or the strip's length, and the density; on bad input a status
 * that says which and, for a polygon, which one, with nothing placed.
 *
 * \cgalExample{Developable_approximation/nest_polygons_example.cpp}
 */
template <typename PolygonRange>
Polygon_nesting_result nest_polygons(const PolygonRange& polygons, const Polygon_nesting_options& options)
{
  namespace pn = internal::Polygon_nesting;
  Polygon_nesting_result result;
  const bool strip = options.container == Polygon_nesting_options::Container::STRIP;
  const double width = strip ? 0 : options.sheet_width, height = strip ? options.strip_height : options.sheet_height;
  if(!(std::isfinite(height) && height > 0) || (!strip && !(std::isfinite(width) && width > 0)))
    return result;
  result.status = Polygon_nesting_status::INVALID_SPACING;
  if(!(std::isfinite(options.piece_spacing) && options.piece_spacing >= 0))
    return result;
  result.status = Polygon_nesting_status::INVALID_ROTATIONS;
  for(double degrees : options.allowed_rotations)
    if(!std::isfinite(degrees))
      return result;
  const std::vector<pn::Rotation> rotations =
    pn::rotations_of(options.allowed_rotations, options.number_of_free_rotations);
  if(rotations.empty())
    return result;

  std::vector<pn::Piece> pieces;
  for(const auto& polygon : polygons)
  {
    pn::Piece piece;
    piece.rings = pn::rings_of(polygon);
    piece.rotations = rotations;
    result.offending_polygon = pieces.size();
    result.status = Polygon_nesting_status::NON_FINITE_COORDINATE;
    if(!pn::finite_rings(piece.rings))
      return result;
    result.status = Polygon_nesting_status::NOT_SIMPLE_POLYGON;
    if(!pn::valid_rings(piece.rings))
      return result;
    pieces.push_back(std::move(piece));
  }
  result.offending_polygon = 0;

  pn::Container container;
  container.strip = strip;
  container.width = width;
  container.height = height;
  pn::Nesting_settings settings;
  settings.spacing = options.piece_spacing;
  settings.cells_per_piece = options.cells_per_piece > 0 ? options.cells_per_piece : 40;
  settings.evaluations = options.number_of_evaluations;
  const pn::Nested_pieces nested = pn::nest_pieces(pieces, container, settings);
  if(!nested.placed)
  {
    result.status = Polygon_nesting_status::PIECE_TOO_LARGE;
    result.offending_polygon = nested.too_large_piece;
    return result;
  }
  result.status = Polygon_nesting_status::SUCCESS;
  double total_area = 0;
  for(std::size_t i = 0; i < pieces.size(); ++i)
  {
    result.sheet.push_back(nested.sheet[i]);
    result.rotation.push_back(pieces[i].rotations[nested.rotation[i]].degrees);
    result.translation.push_back(nested.translation[i]);
    total_area += pn::piece_area(pieces[i]);
  }
  result.number_of_sheets = nested.number_of_sheets;
  result.strip_length = nested.strip_length;
  result.number_of_evaluations = (std::max)(settings.evaluations, std::size_t(2));
  const double used = strip ? height * nested.strip_length : width * height * double(nested.number_of_sheets);
  result.density = used > 0 ? total_area / used : 0;
  return result;
}

/*!
 * \ingroup PkgDevelopableApproximationRefPatterns
 * Returns `polygon` rotated by `rotation` degrees (counterclockwise, about the origin) then
 * translated by `translation`, computed in `double` with the expression that `nest_polygons()`
 * used, so that its guarantees hold for the returned coordinates (as they are, exactly).
 */
template <typename K, typename C>
CGAL::Polygon_2<K, C> place_nested_polygon(const CGAL::Polygon_2<K, C>& polygon, double rotation,
                                           const std::array<double, 2>& translation)
{
  namespace pn = internal::Polygon_nesting;
  CGAL::Polygon_2<K, C> placed;
  for(const pn::Point_2d& p : pn::place(pn::ring_of(polygon), pn::make_rotation(rotation), translation))
    placed.push_back(typename K::Point_2(p[0], p[1]));
  return placed;
}

/*!
 * \ingroup PkgDevelopableApproximationRefPatterns
 * The same for a polygon with holes.
 */
template <typename K, typename C>
CGAL::Polygon_with_holes_2<K, C> place_nested_polygon(const CGAL::Polygon_with_holes_2<K, C>& polygon,
                                                      double rotation, const std::array<double, 2>& translation)
{
  CGAL::Polygon_with_holes_2<K, C> placed(place_nested_polygon(polygon.outer_boundary(), rotation, translation));
  for(auto h = polygon.holes_begin(); h != polygon.holes_end(); ++h)
    placed.add_hole(place_nested_polygon(*h, rotation, translation));
  return placed;
}

} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_NEST_POLYGONS_H
