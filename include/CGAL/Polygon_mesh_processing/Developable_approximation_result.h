// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The types `developable_approximation()` reports with: the status and result of a run, and the
// progress of each iteration (seen by the visitor).

#ifndef CGAL_POLYGON_MESH_PROCESSING_DEVELOPABLE_APPROXIMATION_RESULT_H
#define CGAL_POLYGON_MESH_PROCESSING_DEVELOPABLE_APPROXIMATION_RESULT_H

#include <array>
#include <cstddef>
#include <string>

namespace CGAL {
namespace Polygon_mesh_processing {

/*!
 * \ingroup PkgDevelopableApproximationRefApproximation
 * Outcome of `developable_approximation()`. Every value but `SUCCESS` means that the mesh was
 * left exactly as it was.
 */
enum class Developable_approximation_status
{
  SUCCESS = 0,            ///< the mesh was deformed (possibly stopped early by the visitor)
  EMPTY_MESH,             ///< the mesh has no face
  NOT_TRIANGLE_MESH,      ///< a face is not a triangle
  INVALID_MESH,           ///< the halfedge structure is not valid (`CGAL::is_valid_polygon_mesh()`; isolated vertices are allowed)
  NON_FINITE_COORDINATES, ///< a vertex has a NaN or infinite coordinate
  INVALID_PARAMETER,      ///< a named parameter is out of its range
  FACTORIZATION_FAILED,   ///< the sparse solver could not factor the system matrix
  SOLVE_FAILED            ///< a solve failed or produced non-finite coordinates
};

/*!
 * \ingroup PkgDevelopableApproximationRefApproximation
 * Returns a short English name of `status`, such as `"invalid mesh"`.
 */
inline const char* to_string(Developable_approximation_status status)
{
  switch(status)
  {
    case Developable_approximation_status::SUCCESS: return "success";
    case Developable_approximation_status::EMPTY_MESH: return "empty mesh";
    case Developable_approximation_status::NOT_TRIANGLE_MESH: return "not a triangle mesh";
    case Developable_approximation_status::INVALID_MESH: return "invalid mesh";
    case Developable_approximation_status::NON_FINITE_COORDINATES: return "non-finite coordinates";
    case Developable_approximation_status::INVALID_PARAMETER: return "invalid parameter";
    case Developable_approximation_status::FACTORIZATION_FAILED: return "factorization failed";
    case Developable_approximation_status::SOLVE_FAILED: return "solve failed";
  }
  return "unknown status";
}

/*!
 * \ingroup PkgDevelopableApproximationRefApproximation
 * What `developable_approximation()` returns. It converts to `true` exactly when the mesh was
 * deformed; otherwise `status` and `message` say why nothing was changed.
 */
struct Developable_approximation_result
{
  /// `SUCCESS`, or why the mesh was left untouched
  Developable_approximation_status status = Developable_approximation_status::SUCCESS;
  /// a sentence for the user, empty on success
  std::string message;
  /// the number of local-global iterations done (with `SOLVE_FAILED`: those before the failing
  /// one, none of which is applied to the mesh)
  std::size_t number_of_iterations = 0;
  /// `true` if the run stopped because the largest vertex displacement of an iteration fell
  /// below the convergence threshold (a test made once the cone angle has reached its minimum)
  bool converged = false;
  /// `true` if the visitor asked to stop
  bool stopped_by_visitor = false;
  /// the largest vertex displacement of the last iteration, in the normalised frame (the unit of
  /// `convergence_threshold`); `max_displacement_in_mesh_units()` gives it in the mesh's units
  double max_displacement = 0;
  /// the cone angle \f$ \omega \f$ of the last iteration done, in degrees (0 if none was done)
  double final_cone_angle = 0;
  /// the centre of the normalisation, in the mesh's coordinates: the centroid of the vertices of
  /// the faces (set once the input has passed its checks)
  std::array<double, 3> normalization_center = { { 0., 0., 0. } };
  /// the scale of the normalisation: a point \f$ p \f$ of the mesh is at
  /// \f$ (p - c) \cdot s \f$ in the normalised frame, with \f$ c \f$ = `normalization_center` and
  /// \f$ s \f$ = `normalization_scale`, which puts the farthest vertex at distance 0.5
  double normalization_scale = 1;

  /// the largest distance of a vertex of the result from its input position, in the normalised
  /// frame; `max_deviation_in_mesh_units()` gives it in the mesh's units. It bounds the Hausdorff
  /// distance between input and result (each point of a face lies this close, at most, to the
  /// same point of the input face), and is at most the named parameter `maximum_deviation`.
  double max_deviation = 0;

  /// with the named parameter `maximum_deviation_ratio`: the number of iterations of the first run
  /// (at the defaults), which `number_of_iterations` includes; 0 otherwise
  std::size_t reference_run_iterations = 0;
  /// with the named parameter `maximum_deviation_ratio`: the largest vertex deviation the first
  /// run reached, in the normalised frame (the bound is the ratio times it); 0 otherwise
  double reference_run_max_deviation = 0;

  /// `max_displacement` in the units of the mesh's coordinates
  double max_displacement_in_mesh_units() const { return max_displacement / normalization_scale; }
  /// `max_deviation` in the units of the mesh's coordinates
  double max_deviation_in_mesh_units() const { return max_deviation / normalization_scale; }

  /// `true` if `status` is `SUCCESS`
  explicit operator bool() const { return status == Developable_approximation_status::SUCCESS; }
};

/*!
 * \ingroup PkgDevelopableApproximationRefApproximation
 * What the visitor of `developable_approximation()` sees after each iteration. The visitor is a
 * callable `bool(const Developable_approximation_iteration&)`; returning `false` stops the run,
 * which then ends successfully with the mesh of that iteration.
 *
 * Named parameters are stored by value, so the function calls a copy of the visitor given to
 * `visitor()`. A visitor that keeps state the caller reads afterwards (a counter, a log) is passed
 * by reference with `std::ref`: `CGAL::parameters::minimum_cone_angle(5).visitor(std::ref(my_visitor))`.
 */
struct Developable_approximation_iteration
{
  /// the number of iterations done so far (1 after the first)
  std::size_t iteration = 0;
  /// `true` for the iterations of the first run that the named parameter `maximum_deviation_ratio`
  /// makes (numbered from 1; those of the bounded run follow them)
  bool in_reference_run = false;
  /// the cone angle \f$ \omega \f$ of this iteration, in degrees
  double cone_angle = 0;
  /// the largest vertex displacement of this iteration, in normalised units
  double max_displacement = 0;
  /// the number of vertices that the named parameter `maximum_deviation` held back in this
  /// iteration (0 without the bound)
  std::size_t vertices_at_deviation_bound = 0;
  /// the mean number of faces in a neighbourhood \f$ \mathcal{N}_f \f$ (the face itself included)
  double mean_neighborhood_size = 0;
  /// wall-clock seconds of the neighbourhood collection of this iteration (the searches, with the
  /// weighted sums of eq. 2 accumulated as the faces are found)
  double neighborhood_seconds = 0;
  /// wall-clock seconds of the normal fitting of this iteration (eigen-decompositions and projections)
  double normal_fit_seconds = 0;
  /// wall-clock seconds of the local step: `neighborhood_seconds + normal_fit_seconds`
  double local_step_seconds = 0;
  /// wall-clock seconds of the global step (right-hand side and solve) of this iteration
  double global_step_seconds = 0;
};

} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_DEVELOPABLE_APPROXIMATION_RESULT_H
