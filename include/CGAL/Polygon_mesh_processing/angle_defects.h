// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Public API: angle_defects() and angle_defect_statistics(), how far a mesh is from developable,
// measured by the angle defect (discrete Gauss curvature) of its interior vertices.

#ifndef CGAL_POLYGON_MESH_PROCESSING_ANGLE_DEFECTS_H
#define CGAL_POLYGON_MESH_PROCESSING_ANGLE_DEFECTS_H

#include <CGAL/Polygon_mesh_processing/Developability_measures_result.h>
#include <CGAL/Polygon_mesh_processing/Developable_approximation_named_parameters.h>
#include <CGAL/Polygon_mesh_processing/internal/Developability_measures/angle_defect_measure.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/property_map.h>


namespace CGAL {
namespace Polygon_mesh_processing {

/*!
 * \ingroup PkgDevelopableApproximationRefMeasures
 *
 * \brief computes the signed angle defect \f$ 2\pi - \sum_i \theta_i \f$ of every interior vertex
 * of `pmesh`, the discrete Gauss curvature at the vertex, in radians.
 *
 * The \f$ \theta_i \f$ are the angles at the vertex of its incident faces. The defect is positive
 * where the surface is locally convex or concave (like a cone's apex), negative at a saddle, and 0
 * where it can be unrolled flat. A vertex is <em>interior</em> if it has an incident face, no
 * incident border halfedge, and a single umbrella of faces (it is not non-manifold); the values of
 * the other vertices in `angle_defect_map` are left as they were. The function also returns the
 * statistics of the defects, as `angle_defect_statistics()` does.
 *
 * It refuses, with a status and a message and without writing to `angle_defect_map`, a mesh
 * without face, an invalid halfedge structure (as `CGAL::is_valid_polygon_mesh()` finds it on the
 * mesh without its isolated vertices), a NaN or infinite coordinate, and a negative or NaN
 * `angle_defect_threshold`.
 *
 * \tparam PolygonMesh a model of `FaceListGraph`
 * \tparam VertexAngleDefectMap a model of `WritablePropertyMap` with
 *         `boost::graph_traits<PolygonMesh>::%vertex_descriptor` as key type and `double` as value type
 * \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
 *
 * \param pmesh a polygon mesh (faces need not be triangles)
 * \param angle_defect_map receives the angle defect of each interior vertex
 * \param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones
 *        listed below
 *
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{angle_defect_threshold}
 *     \cgalParamDescription{a vertex counts as developable if its angle defect is below this
 *       value, in radians (for the statistics returned)}
 *     \cgalParamType{`double`, \f$ \ge 0 \f$}
 *     \cgalParamDefault{`1e-3`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{vertex_point_map}
 *     \cgalParamDescription{a property map associating points to the vertices of `pmesh`}
 *     \cgalParamType{a class model of `ReadablePropertyMap` with
 *       `boost::graph_traits<PolygonMesh>::%vertex_descriptor` as key type and `%Point_3` as value type}
 *     \cgalParamDefault{`boost::get(CGAL::vertex_point, pmesh)`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{geom_traits}
 *     \cgalParamDescription{an instance of a geometric traits class; its `FT` must convert to
 *       `double` with `CGAL::to_double()`}
 *     \cgalParamType{a class model of `Kernel`}
 *     \cgalParamDefault{a \cgal Kernel deduced from the point type, using `CGAL::Kernel_traits`}
 *   \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * \pre `pmesh` is a valid polygon mesh (isolated vertices allowed) with at least one face and
 * finite coordinates, and `angle_defect_threshold` is at least 0. All are checked before anything
 * is computed: a call that breaks one is refused with a status and a message, and writes nothing.
 *
 * \returns the statistics of the angle defects (`Angle_defect_statistics::number_of_interior_vertices`
 *          values were written), or a status other than `SUCCESS` and nothing written
 *
 * \cgalExample{Developable_approximation/developable_measures_example.cpp}
 *
 * \sa `angle_defect_statistics()`
 */
template <typename PolygonMesh, typename VertexAngleDefectMap,
          typename NamedParameters = parameters::Default_named_parameters>
Angle_defect_statistics angle_defects(const PolygonMesh& pmesh, VertexAngleDefectMap angle_defect_map,
                                      const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename GetGeomTraits<PolygonMesh, NamedParameters>::type Geom_traits;
  namespace np_tags = internal::Developable_common::internal_np;

  const Geom_traits gt = choose_parameter<Geom_traits>(get_parameter(np, CGAL::internal_np::geom_traits));
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, pmesh));
  const double threshold = choose_parameter(get_parameter(np, np_tags::angle_defect_threshold), 1e-3);
  return internal::Developability_measures::measure_angle_defects(
    pmesh, vpm, gt, threshold, [&](const auto& v, double defect) { put(angle_defect_map, v, defect); });
}

/*!
 * \ingroup PkgDevelopableApproximationRefMeasures
 *
 * \brief measures how far `pmesh` is from developable: statistics of the angle defects
 * \f$ |2\pi - \sum_i \theta_i| \f$ of its interior vertices, and the share of them that are
 * developable (below a threshold).
 *
 * Interior vertices are those of `angle_defects()`. The input is checked and refused as by
 * `angle_defects()`.
 *
 * \tparam PolygonMesh a model of `FaceListGraph`
 * \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
 *
 * \param pmesh a polygon mesh (faces need not be triangles)
 * \param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones
 *        listed below
 *
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{angle_defect_threshold}
 *     \cgalParamDescription{a vertex counts as developable if its angle defect is below this
 *       value, in radians}
 *     \cgalParamType{`double`, \f$ \ge 0 \f$}
 *     \cgalParamDefault{`1e-3`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{vertex_point_map}
 *     \cgalParamDescription{a property map associating points to the vertices of `pmesh`}
 *     \cgalParamType{a class model of `ReadablePropertyMap` with
 *       `boost::graph_traits<PolygonMesh>::%vertex_descriptor` as key type and `%Point_3` as value type}
 *     \cgalParamDefault{`boost::get(CGAL::vertex_point, pmesh)`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{geom_traits}
 *     \cgalParamDescription{an instance of a geometric traits class; its `FT` must convert to
 *       `double` with `CGAL::to_double()`}
 *     \cgalParamType{a class model of `Kernel`}
 *     \cgalParamDefault{a \cgal Kernel deduced from the point type, using `CGAL::Kernel_traits`}
 *   \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * \pre `pmesh` is a valid polygon mesh (isolated vertices allowed) with at least one face and
 * finite coordinates, and `angle_defect_threshold` is at least 0. All are checked before anything
 * is computed: a call that breaks one is refused with a status and a message, and writes nothing.
 *
 * \returns the statistics, or a status other than `SUCCESS` and every figure 0
 *
 * \cgalExample{Developable_approximation/developable_measures_example.cpp}
 *
 * \sa `angle_defects()`
 */
template <typename PolygonMesh, typename NamedParameters = parameters::Default_named_parameters>
Angle_defect_statistics angle_defect_statistics(const PolygonMesh& pmesh,
                                                const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename GetGeomTraits<PolygonMesh, NamedParameters>::type Geom_traits;
  namespace np_tags = internal::Developable_common::internal_np;

  const Geom_traits gt = choose_parameter<Geom_traits>(get_parameter(np, CGAL::internal_np::geom_traits));
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, pmesh));
  const double threshold = choose_parameter(get_parameter(np, np_tags::angle_defect_threshold), 1e-3);
  return internal::Developability_measures::measure_angle_defects(pmesh, vpm, gt, threshold,
                                                                  [](const auto&, double) {});
}

} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_ANGLE_DEFECTS_H
