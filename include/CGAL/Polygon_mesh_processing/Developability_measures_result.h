// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Public types: what the developability measures report, angle_defects() and
// angle_defect_statistics() (how far a mesh is from developable) and surface_deviation() (how far
// it is from a reference surface).

#ifndef CGAL_POLYGON_MESH_PROCESSING_DEVELOPABILITY_MEASURES_RESULT_H
#define CGAL_POLYGON_MESH_PROCESSING_DEVELOPABILITY_MEASURES_RESULT_H

#include <cstddef>
#include <string>

namespace CGAL {
namespace Polygon_mesh_processing {

/*!
 * \ingroup PkgDevelopableApproximationRefMeasures
 * Outcome of `angle_defects()` and `angle_defect_statistics()`. Every value but `SUCCESS` means
 * that nothing was measured (and no value of the output map written).
 */
enum class Angle_defect_status
{
  SUCCESS = 0,            ///< the angle defects were measured
  EMPTY_MESH,             ///< the mesh has no face
  INVALID_MESH,           ///< the halfedge structure is not valid (`CGAL::is_valid_polygon_mesh()`; isolated vertices are allowed)
  NON_FINITE_COORDINATES, ///< a vertex has a NaN or infinite coordinate
  INVALID_PARAMETER       ///< the named parameter `angle_defect_threshold` is negative or not a number
};

/*!
 * \ingroup PkgDevelopableApproximationRefMeasures
 * Returns a short English name of `status`, such as `"invalid mesh"`.
 */
inline const char* to_string(Angle_defect_status status)
{
  switch(status)
  {
    case Angle_defect_status::SUCCESS: return "success";
    case Angle_defect_status::EMPTY_MESH: return "empty mesh";
    case Angle_defect_status::INVALID_MESH: return "invalid mesh";
    case Angle_defect_status::NON_FINITE_COORDINATES: return "non-finite coordinates";
    case Angle_defect_status::INVALID_PARAMETER: return "invalid parameter";
  }
  return "unknown status";
}

/*!
 * \ingroup PkgDevelopableApproximationRefMeasures
 * Statistics of the angle defects of the interior vertices of a mesh, as `angle_defects()` and
 * `angle_defect_statistics()` compute them. The <em>angle defect</em> of an interior vertex is
 * \f$ |2\pi - \sum_i \theta_i| \f$, where the \f$ \theta_i \f$ are the angles of its faces at the
 * vertex, in radians; it is 0 exactly where the surface can be unrolled flat around the vertex.
 * Vertices on a border, non-manifold vertices and isolated vertices have none and are left out.
 * It converts to `true` exactly when the mesh was measured; otherwise `status` and `message` say
 * why, and every figure is 0.
 */
struct Angle_defect_statistics
{
  /// `SUCCESS`, or why the mesh was not measured
  Angle_defect_status status = Angle_defect_status::SUCCESS;
  /// a sentence saying why the mesh was not measured, empty on success
  std::string message;
  /// the number of interior vertices (those with an angle defect)
  std::size_t number_of_interior_vertices = 0;
  /// the number of interior vertices whose angle defect is below the threshold (named parameter
  /// `angle_defect_threshold`)
  std::size_t number_of_developable_vertices = 0;
  /// `number_of_developable_vertices / number_of_interior_vertices`, the <em>developable
  /// fraction</em>; 0 without interior vertex
  double developable_fraction = 0;
  /// the mean angle defect
  double mean = 0;
  /// the median: the value at position \f$ \lfloor n/2 \rfloor \f$ of the \f$ n \f$ angle defects
  /// in increasing order
  double median = 0;
  /// the value at position \f$ \lfloor 9n/10 \rfloor \f$ in increasing order
  double percentile_90 = 0;
  /// the largest angle defect
  double max = 0;
  /// the sum of the angle defects (the total absolute Gauss curvature of the interior), in radians
  double total = 0;

  /// `true` if `status` is `SUCCESS`
  explicit operator bool() const { return status == Angle_defect_status::SUCCESS; }
};

/*!
 * \ingroup PkgDevelopableApproximationRefMeasures
 * Outcome of `surface_deviation()`. Every value but `SUCCESS` means that nothing was measured.
 */
enum class Surface_deviation_status
{
  SUCCESS = 0,            ///< the distances were measured
  EMPTY_MESH,             ///< a mesh has no face
  NOT_TRIANGLE_MESH,      ///< a face is not a triangle
  INVALID_MESH,           ///< the halfedge structure of a mesh is not valid (`CGAL::is_valid_polygon_mesh()`; isolated vertices are allowed)
  NON_FINITE_COORDINATES, ///< a vertex has a NaN or infinite coordinate
  COORDINATES_TOO_LARGE,  ///< squared distances between the meshes overflow `double`
  DEGENERATE_REFERENCE,   ///< the vertices of the reference are all at one point
  INVALID_PARAMETER       ///< `relative_hausdorff_error_bound` is not positive and finite, or gives no error bound in `double`
};

/*!
 * \ingroup PkgDevelopableApproximationRefMeasures
 * Returns a short English name of `status`, such as `"degenerate reference"`.
 */
inline const char* to_string(Surface_deviation_status status)
{
  switch(status)
  {
    case Surface_deviation_status::SUCCESS: return "success";
    case Surface_deviation_status::EMPTY_MESH: return "empty mesh";
    case Surface_deviation_status::NOT_TRIANGLE_MESH: return "not a triangle mesh";
    case Surface_deviation_status::INVALID_MESH: return "invalid mesh";
    case Surface_deviation_status::NON_FINITE_COORDINATES: return "non-finite coordinates";
    case Surface_deviation_status::COORDINATES_TOO_LARGE: return "coordinates too large";
    case Surface_deviation_status::DEGENERATE_REFERENCE: return "degenerate reference";
    case Surface_deviation_status::INVALID_PARAMETER: return "invalid parameter";
  }
  return "unknown status";
}

/*!
 * \ingroup PkgDevelopableApproximationRefMeasures
 * How far a mesh is from a reference surface, as `surface_deviation()` measures it. Distances are
 * in the units of the meshes' coordinates. It converts to `true` exactly when the distances were
 * measured; otherwise `status` and `message` say why, and every figure is 0.
 */
struct Surface_deviation
{
  /// `SUCCESS`, or why nothing was measured
  Surface_deviation_status status = Surface_deviation_status::SUCCESS;
  /// a sentence saying why nothing was measured, empty on success
  std::string message;
  /// the symmetric Hausdorff distance: the larger of `reference_to_mesh` and `mesh_to_reference`
  double hausdorff_distance = 0;
  /// the one-sided Hausdorff distance from the reference to the mesh: the largest distance from a
  /// point of the reference surface to the mesh surface (large where the mesh misses part of the
  /// reference)
  double reference_to_mesh = 0;
  /// the one-sided Hausdorff distance from the mesh to the reference: the largest distance from a
  /// point of the mesh surface to the reference surface (large where the mesh moved away from the
  /// reference)
  double mesh_to_reference = 0;
  /// the largest distance from a vertex of the mesh to the reference surface, computed for every
  /// vertex (no sampling, no error bound; exact up to the kernel's arithmetic). It is at most
  /// `mesh_to_reference + error_bound`.
  double max_vertex_distance = 0;
  /// the length of the diagonal of the axis-aligned bounding box of the vertices of the
  /// reference's faces
  double reference_diagonal = 0;
  /// the bound on the error of the three Hausdorff distances: each is within `error_bound` of the
  /// true distance. It is the named parameter `relative_hausdorff_error_bound` times
  /// `reference_diagonal`.
  double error_bound = 0;

  /// `true` if `status` is `SUCCESS`
  explicit operator bool() const { return status == Surface_deviation_status::SUCCESS; }
  /// `hausdorff_distance` in percent of `reference_diagonal` (0 if the diagonal is 0)
  double hausdorff_percent() const
  {
    return reference_diagonal > 0 ? 100 * hausdorff_distance / reference_diagonal : 0;
  }
  /// `max_vertex_distance` in percent of `reference_diagonal` (0 if the diagonal is 0)
  double max_vertex_distance_percent() const
  {
    return reference_diagonal > 0 ? 100 * max_vertex_distance / reference_diagonal : 0;
  }
};

} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_DEVELOPABILITY_MEASURES_RESULT_H
