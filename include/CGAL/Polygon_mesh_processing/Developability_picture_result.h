// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Public types: what write_developability_picture() reports.

#ifndef CGAL_POLYGON_MESH_PROCESSING_DEVELOPABILITY_PICTURE_RESULT_H
#define CGAL_POLYGON_MESH_PROCESSING_DEVELOPABILITY_PICTURE_RESULT_H

#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {

/*!
 * \ingroup PkgDevelopableApproximationRefMeasures
 * Outcome of `write_developability_picture()`. Every value but `SUCCESS` means that no file was
 * written.
 */
enum class Developability_picture_status
{
  SUCCESS = 0,            ///< the file was written
  EMPTY_MESH,             ///< a mesh has no face
  NOT_TRIANGLE_MESH,      ///< a face is not a triangle
  INVALID_MESH,           ///< the halfedge structure is not valid (`CGAL::is_valid_polygon_mesh()`; isolated vertices are allowed)
  NON_FINITE_COORDINATES, ///< a vertex has a NaN or infinite coordinate
  INVALID_PARAMETER,      ///< a file name that does not end in `.svg` or `.png`, a negative `angle_defect_threshold`, or a patch id not in [0, number of faces)
  FORMAT_UNAVAILABLE,     ///< a `.png` file from a build without cairo (`CGAL_DEVELOPABLE_APPROXIMATION_WITH_CAIRO` not defined)
  WRITE_FAILED            ///< the file could not be written (no partial file is left)
};

/*!
 * \ingroup PkgDevelopableApproximationRefMeasures
 * Returns a short English name of `status`, such as `"write failed"`.
 */
inline const char* to_string(Developability_picture_status status)
{
  switch(status)
  {
    case Developability_picture_status::SUCCESS: return "success";
    case Developability_picture_status::EMPTY_MESH: return "empty mesh";
    case Developability_picture_status::NOT_TRIANGLE_MESH: return "not a triangle mesh";
    case Developability_picture_status::INVALID_MESH: return "invalid mesh";
    case Developability_picture_status::NON_FINITE_COORDINATES: return "non-finite coordinates";
    case Developability_picture_status::INVALID_PARAMETER: return "invalid parameter";
    case Developability_picture_status::FORMAT_UNAVAILABLE: return "format unavailable";
    case Developability_picture_status::WRITE_FAILED: return "write failed";
  }
  return "unknown status";
}

/*!
 * \ingroup PkgDevelopableApproximationRefMeasures
 * One panel of a picture: a mesh drawn from the picture's view.
 */
struct Developability_picture_panel
{
  /// the panel's title, as written above it, e.g. `"result: 79.1 % of the interior vertices developable"`
  /// or `"the result in 22 pieces"`
  std::string title;
  /// the number of interior vertices of the mesh, and of those whose |angle defect| is below
  /// `angle_defect_threshold` (as `angle_defect_statistics()` counts them)
  std::size_t number_of_interior_vertices = 0, number_of_developable_vertices = 0;
  /// the number of pieces drawn, and of the edges drawn as folds inside them (the pieces panel
  /// only; 0 on the others)
  std::size_t number_of_pieces = 0, number_of_fold_edges = 0;
  /// the number of triangles and triangle fragments drawn (hidden ones are not)
  std::size_t number_of_drawn_polygons = 0;
};

/*!
 * \ingroup PkgDevelopableApproximationRefMeasures
 * What `write_developability_picture()` did. It converts to `true` exactly when the file was
 * written; otherwise `status` and `message` say why.
 */
struct Developability_picture_result
{
  /// `SUCCESS`, or why nothing was written
  Developability_picture_status status = Developability_picture_status::SUCCESS;
  /// a sentence saying what went wrong, empty on success
  std::string message;
  /// the panels, left to right: the input, the result and, if a `face_patch_map` was given, the pieces
  std::vector<Developability_picture_panel> panels;
  /// the |angle defect| (radians) drawn in the darkest colour of the scale: larger ones are drawn so too
  double colour_scale_maximum = 0;
  /// the size of the picture, in millimetres (the SVG's size)
  double width = 0, height = 0;
  /// the size of a PNG picture, in pixels (0 for SVG)
  std::size_t pixel_width = 0, pixel_height = 0;
  /// `true` if `status` is `SUCCESS`
  explicit operator bool() const { return status == Developability_picture_status::SUCCESS; }
};

} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_DEVELOPABILITY_PICTURE_RESULT_H
