// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Public types: what write_assembly_map() reports.

#ifndef CGAL_POLYGON_MESH_PROCESSING_ASSEMBLY_MAP_RESULT_H
#define CGAL_POLYGON_MESH_PROCESSING_ASSEMBLY_MAP_RESULT_H

#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {

/*!
 * \ingroup PkgDevelopableApproximationRefPatterns
 * Outcome of `write_assembly_map()`. Every value but `SUCCESS` means that no file was written.
 */
enum class Assembly_map_status
{
  SUCCESS = 0,            ///< the file was written
  EMPTY_MESH,             ///< the mesh has no face, hence no piece
  NOT_TRIANGLE_MESH,      ///< a face is not a triangle
  INVALID_MESH,           ///< the halfedge structure is not valid (`CGAL::is_valid_polygon_mesh()`; isolated vertices are allowed)
  NON_FINITE_COORDINATES, ///< a vertex has a NaN or infinite coordinate
  INVALID_PARAMETER,      ///< a patch id of `face_patch_map` is not in [0, number of faces), or the file name does not end in `.svg`
  WRITE_FAILED            ///< the file could not be written (no partial file is left)
};

/*!
 * \ingroup PkgDevelopableApproximationRefPatterns
 * Returns a short English name of `status`, such as `"write failed"`.
 */
inline const char* to_string(Assembly_map_status status)
{
  switch(status)
  {
    case Assembly_map_status::SUCCESS: return "success";
    case Assembly_map_status::EMPTY_MESH: return "empty mesh";
    case Assembly_map_status::NOT_TRIANGLE_MESH: return "not a triangle mesh";
    case Assembly_map_status::INVALID_MESH: return "invalid mesh";
    case Assembly_map_status::NON_FINITE_COORDINATES: return "non-finite coordinates";
    case Assembly_map_status::INVALID_PARAMETER: return "invalid parameter";
    case Assembly_map_status::WRITE_FAILED: return "write failed";
  }
  return "unknown status";
}

/*!
 * \ingroup PkgDevelopableApproximationRefPatterns
 * One view of an assembly map: what it shows.
 */
struct Assembly_map_view_report
{
  /// the view's title, e.g. `"front (from -y)"`
  std::string name;
  /// the number of pieces of which some part is seen
  std::size_t number_of_visible_pieces = 0;
  /// the number of piece numbers written on the view (on their pieces or beside the model)
  std::size_t number_of_labels = 0;
  /// the number of triangles and triangle fragments drawn (hidden ones are not)
  std::size_t number_of_drawn_polygons = 0;
  /// the number of faces split because their depth order was cyclic
  std::size_t number_of_split_faces = 0;
};

/*!
 * \ingroup PkgDevelopableApproximationRefPatterns
 * What `write_assembly_map()` did. It converts to `true` exactly when the file was written;
 * otherwise `status` and `message` say why.
 */
struct Assembly_map_result
{
  /// `SUCCESS`, or why nothing was written
  Assembly_map_status status = Assembly_map_status::SUCCESS;
  /// a sentence saying what went wrong, empty on success
  std::string message;
  /// the number of pieces (patches with faces)
  std::size_t number_of_pieces = 0;
  /// per patch id: the number written on the piece, from 1, as `make_cut_pattern()` numbers it
  /// (in an order to assemble the pieces: see there); 0 for an id with no face
  std::vector<std::size_t> piece_numbers;
  /// the number of pieces whose number is written on at least one view
  std::size_t number_of_labelled_pieces = 0;
  /// the patch ids of the pieces seen on some view but numbered on none (no room on them, nor beside the model), in increasing order
  std::vector<std::size_t> visible_pieces_without_label;
  /// the patch ids of the pieces seen on no view (hidden inside, or smaller than the drawing's resolution)
  std::vector<std::size_t> hidden_pieces;
  /// the size of the page, in millimetres
  double page_width = 0, page_height = 0;
  /// one report per view, in the order of the page (left to right, top to bottom)
  std::vector<Assembly_map_view_report> views;
  /// `true` if `status` is `SUCCESS`
  explicit operator bool() const { return status == Assembly_map_status::SUCCESS; }
};

} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_ASSEMBLY_MAP_RESULT_H
