// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Public API: surface_deviation(), how far a mesh (typically the result of
// developable_approximation()) is from a reference surface (typically its input): the one-sided
// and symmetric Hausdorff distances with a bounded error, and the exact largest distance of the
// mesh's vertices.

#ifndef CGAL_POLYGON_MESH_PROCESSING_SURFACE_DEVIATION_H
#define CGAL_POLYGON_MESH_PROCESSING_SURFACE_DEVIATION_H

#include <CGAL/Polygon_mesh_processing/Developability_measures_result.h>
#include <CGAL/Polygon_mesh_processing/Developable_approximation_named_parameters.h>
#include <CGAL/Polygon_mesh_processing/internal/Developability_measures/mesh_extent.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/mesh_checks.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/outcome.h>
#include <CGAL/Polygon_mesh_processing/internal/Developability_measures/vertex_to_surface_distance.h>

// CGAL 5.5's distance.h calls CGAL::midpoint() on Point_3 by its qualified name, so the 3D global
// functions must be declared before it, whatever the user included first.
#include <CGAL/Kernel/global_functions_3.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <type_traits>

namespace CGAL {
namespace Polygon_mesh_processing {

/*!
 * \ingroup PkgDevelopableApproximationRefMeasures
 *
 * \brief measures how far the surface of `mesh` is from the surface of `reference`: the one-sided
 * and symmetric Hausdorff distances, within a chosen error, and the largest distance from a
 * vertex of `mesh` to `reference`, computed exactly.
 *
 * Typically `reference` is a copy of the input of `developable_approximation()` and `mesh` its
 * result, but any two triangle meshes can be compared; they need not have the same connectivity.
 * All distances are in the units of the meshes' coordinates.
 *
 * The one-sided Hausdorff distances are computed by \cgal's
 * `CGAL::Polygon_mesh_processing::bounded_error_Hausdorff_distance()` with the error bound
 * \f$ \varepsilon = \f$ `relative_hausdorff_error_bound` \f$ \times \f$ `reference_diagonal`
 * (returned as `error_bound`): each reported Hausdorff distance is within \f$ \varepsilon \f$ of
 * the true one, so a distance below \f$ \varepsilon \f$ may be reported as any value up to
 * \f$ \varepsilon \f$, except that identical meshes give exactly 0. The largest vertex distance
 * comes from an AABB tree over the faces of `reference`, with one closest-point query per vertex
 * of `mesh`. Isolated vertices are no part of the surfaces and are ignored, but their coordinates
 * must be finite. See \ref DevApproxSurfaceDeviation.
 *
 * \warning In a build with \cgal's assertions on (without `NDEBUG` or `CGAL_NDEBUG`),
 * `bounded_error_Hausdorff_distance()` of \cgal 5.5 and 6.0 can throw `CGAL::Assertion_exception`
 * on valid meshes; the function lets it pass. Release builds do not check these assertions.
 *
 * \tparam TriangleMesh1 a model of `FaceListGraph`
 * \tparam TriangleMesh2 a model of `FaceListGraph`; its points must have the same type as those of
 *         `TriangleMesh1`
 * \tparam NamedParameters1 a sequence of \ref bgl_namedparameters "Named Parameters"
 * \tparam NamedParameters2 a sequence of \ref bgl_namedparameters "Named Parameters"
 *
 * \param reference the reference triangle mesh
 * \param mesh the triangle mesh compared with it
 * \param np_reference an optional sequence of \ref bgl_namedparameters "Named Parameters" for
 *        `reference`, among the ones listed below
 * \param np_mesh an optional sequence of \ref bgl_namedparameters "Named Parameters" for `mesh`,
 *        among the ones listed below but `relative_hausdorff_error_bound`
 *
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{vertex_point_map}
 *     \cgalParamDescription{a property map associating points to the vertices of `reference`
 *       (in `np_reference`) or of `mesh` (in `np_mesh`)}
 *     \cgalParamType{a class model of `ReadablePropertyMap` with
 *       `boost::graph_traits<TriangleMeshX>::%vertex_descriptor` as key type and `%Point_3` as value type}
 *     \cgalParamDefault{`boost::get(CGAL::vertex_point, reference)`, `boost::get(CGAL::vertex_point, mesh)`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{geom_traits}
 *     \cgalParamDescription{an instance of a geometric traits class, for each mesh; its `FT` must
 *       convert to `double` with `CGAL::to_double()`}
 *     \cgalParamType{a class model of `Kernel`}
 *     \cgalParamDefault{a \cgal Kernel deduced from the point type, using `CGAL::Kernel_traits`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{relative_hausdorff_error_bound}
 *     \cgalParamDescription{the bound on the error of the Hausdorff distances, as a fraction of
 *       `reference_diagonal`; a smaller bound takes more time}
 *     \cgalParamType{`double`}
 *     \cgalParamDefault{`1e-4`}
 *     \cgalParamExtra{read from `np_reference` only; it must be positive and finite}
 *   \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * \pre both meshes are valid triangle meshes (isolated vertices allowed) with at least one face and
 * finite coordinates whose squared distances do not overflow `double`, the reference's vertices are
 * not all at one point, and `relative_hausdorff_error_bound` is positive and finite. All are
 * checked before anything is computed: a call that breaks one is refused with a status and a
 * message, and writes nothing.
 *
 * \returns the distances, or a status other than `SUCCESS` and the reason
 *
 * \cgalExample{Developable_approximation/developable_measures_example.cpp}
 *
 * \sa `angle_defect_statistics()`
 */
template <typename TriangleMesh1, typename TriangleMesh2,
          typename NamedParameters1 = parameters::Default_named_parameters,
          typename NamedParameters2 = parameters::Default_named_parameters>
Surface_deviation surface_deviation(const TriangleMesh1& reference, const TriangleMesh2& mesh,
                                    const NamedParameters1& np_reference = parameters::default_values(),
                                    const NamedParameters2& np_mesh = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename GetGeomTraits<TriangleMesh1, NamedParameters1>::type Reference_traits;
  typedef typename GetGeomTraits<TriangleMesh2, NamedParameters2>::type Mesh_traits;
  // CGAL's distance code measures both meshes with the first one's kernel.
  static_assert(std::is_same<typename Reference_traits::Point_3, typename Mesh_traits::Point_3>::value,
                "surface_deviation(): the points of the two meshes must have the same type");
  namespace np_tags = internal::Developable_common::internal_np;
  namespace measures = internal::Developability_measures;
  namespace common = internal::Developable_common;

  const Reference_traits gt_reference =
    choose_parameter<Reference_traits>(get_parameter(np_reference, CGAL::internal_np::geom_traits));
  const Mesh_traits gt_mesh = choose_parameter<Mesh_traits>(get_parameter(np_mesh, CGAL::internal_np::geom_traits));
  const auto vpm_reference = choose_parameter(get_parameter(np_reference, CGAL::internal_np::vertex_point),
                                              get_const_property_map(CGAL::vertex_point, reference));
  const auto vpm_mesh = choose_parameter(get_parameter(np_mesh, CGAL::internal_np::vertex_point),
                                         get_const_property_map(CGAL::vertex_point, mesh));
  const double relative_bound =
    choose_parameter(get_parameter(np_reference, np_tags::relative_hausdorff_error_bound), 1e-4);

  Surface_deviation result;
  const auto refuse = [&result](Surface_deviation_status status, const std::string& why) {
    result = Surface_deviation();
    common::refuse(result, status, why);
    return result;
  };
  if(!(relative_bound > 0) || !std::isfinite(relative_bound))
  {
    std::ostringstream why;
    why << "named parameter relative_hausdorff_error_bound must be positive and finite (got " << relative_bound << ")";
    return refuse(Surface_deviation_status::INVALID_PARAMETER, why.str());
  }
  if(!common::check_mesh<common::Faces_accepted::TRIANGLES>(reference, vpm_reference, gt_reference, "reference", result) ||
     !common::check_mesh<common::Faces_accepted::TRIANGLES>(mesh, vpm_mesh, gt_mesh, "mesh", result))
    return result;

  measures::Box all_vertices;
  const measures::Box reference_box = measures::bounding_box(reference, vpm_reference, gt_reference, all_vertices);
  measures::bounding_box(mesh, vpm_mesh, gt_mesh, all_vertices);
  // CGAL's distance code squares lengths up to twice the diagonal of all the vertices.
  if(!std::isfinite(4 * all_vertices.squared_diagonal()))
    return refuse(Surface_deviation_status::COORDINATES_TOO_LARGE,
                  "the coordinates are too large: squared distances between the meshes overflow double precision");
  const double diagonal = std::sqrt(reference_box.squared_diagonal());
  if(!(diagonal > 0))
    return refuse(Surface_deviation_status::DEGENERATE_REFERENCE,
                  "the vertices of the reference are all at one point (its bounding box has a zero diagonal)");
  const double error_bound = relative_bound * diagonal;
  if(!(error_bound > 0) || !std::isfinite(error_bound))
    return refuse(Surface_deviation_status::INVALID_PARAMETER,
                  "named parameter relative_hausdorff_error_bound gives an error bound of 0 or infinity "
                  "in double precision");

  // Fresh packs: the user's may hold this package's tags, which are not CGAL's business.
  const auto np_1 = parameters::vertex_point_map(vpm_reference).geom_traits(gt_reference);
  const auto np_2 = parameters::vertex_point_map(vpm_mesh).geom_traits(gt_mesh);
  result.reference_to_mesh =
    bounded_error_Hausdorff_distance<CGAL::Sequential_tag>(reference, mesh, error_bound, np_1, np_2);
  result.mesh_to_reference =
    bounded_error_Hausdorff_distance<CGAL::Sequential_tag>(mesh, reference, error_bound, np_2, np_1);
  result.max_vertex_distance =
    measures::max_vertex_to_surface_distance<Reference_traits>(mesh, vpm_mesh, reference, vpm_reference);
  result.hausdorff_distance = (std::max)(result.reference_to_mesh, result.mesh_to_reference);
  result.reference_diagonal = diagonal;
  result.error_bound = error_bound;
  // The check above keeps every squared distance finite; a distance that is not would be a bug.
  CGAL_postcondition(std::isfinite(result.hausdorff_distance) && std::isfinite(result.max_vertex_distance));
  return result;
}

} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_SURFACE_DEVIATION_H
