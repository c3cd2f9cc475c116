// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Public API: angle_defects() and angle_defect_statistics(), how far a mesh is from developable,
// measured by the angle defect (discrete Gauss curvature) of its interior vertices.

#ifndef CGAL_POLYGON_MESH_PROCESSING_ANGLE_DEFECTS_H
#define CGAL_POLYGON_MESH_PROCESSING_ANGLE_DEFECTS_H

#include <CGAL/Polygon_mesh_processing/Developable_approximation_named_parameters.h>
#include <CGAL/Polygon_mesh_processing/internal/Developability_measures/vertex_angle_defects.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {

/*!
 * \ingroup PkgDevelopableApproximationRef
 * Statistics of the angle defects of the interior vertices of a mesh, as
 * `angle_defect_statistics()` computes them. The <em>angle defect</em> of an interior vertex is
 * \f$ |2\pi - \sum_i \theta_i| \f$, where the \f$ \theta_i \f$ are the angles of its faces at the
 * vertex, in radians; it is 0 exactly where the surface can be unrolled flat around the vertex.
 * Vertices on a border, non-manifold vertices and isolated vertices have none and are left out.
 */
struct Angle_defect_statistics
{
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
};

/*!
 * \ingroup PkgDevelopableApproximationRef
 *
 * \brief computes the signed angle defect \f$ 2\pi - \sum_i \theta_i \f$ of every interior vertex
 * of `pmesh`, the discrete Gauss curvature at the vertex, in radians.
 *
 * The \f$ \theta_i \f$ are the angles at the vertex of its incident faces. The defect is positive
 * where the surface is locally convex or concave (like a cone's apex), negative at a saddle, and 0
 * where it can be unrolled flat. A vertex is <em>interior</em> if it has an incident face, no
 * incident border halfedge, and a single umbrella of faces (it is not non-manifold); the values of
 * the other vertices in `angle_defect_map` are left as they were.
 *
 * \tparam PolygonMesh a model of `FaceListGraph`
 * \tparam VertexAngleDefectMap a model of `WritablePropertyMap` with
 *         `boost::graph_traits<PolygonMesh>::%vertex_descriptor` as key type and `double` as value type
 * \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
 *
 * \param pmesh a polygon mesh (faces need not be triangles); a precondition is that it is a valid
 *        polygon mesh (`CGAL::is_valid_polygon_mesh()`)
 * \param angle_defect_map receives the angle defect of each interior vertex
 * \param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones
 *        listed below
 *
 * \cgalNamedParamsBegin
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
 * \returns the number of interior vertices
 *
 * \sa `angle_defect_statistics()`
 */
template <typename PolygonMesh, typename VertexAngleDefectMap,
          typename NamedParameters = parameters::Default_named_parameters>
std::size_t angle_defects(const PolygonMesh& pmesh, VertexAngleDefectMap angle_defect_map,
                          const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename GetGeomTraits<PolygonMesh, NamedParameters>::type Geom_traits;
  typedef typename boost::graph_traits<PolygonMesh>::vertex_descriptor vertex_descriptor;

  const Geom_traits gt = choose_parameter<Geom_traits>(get_parameter(np, CGAL::internal_np::geom_traits));
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, pmesh));
  std::size_t count = 0;
  internal::Developability_measures::for_each_interior_angle_defect(
    pmesh, vpm, gt, [&](vertex_descriptor v, double defect) {
      put(angle_defect_map, v, defect);
      ++count;
    });
  return count;
}

/*!
 * \ingroup PkgDevelopableApproximationRef
 *
 * \brief measures how far `pmesh` is from developable: statistics of the angle defects
 * \f$ |2\pi - \sum_i \theta_i| \f$ of its interior vertices, and the share of them that are
 * developable (below a threshold).
 *
 * Interior vertices are those of `angle_defects()`. An angle defect that is not finite (a vertex
 * with a non-finite coordinate, or next to one) counts as an interior vertex above the threshold
 * and is left out of the other figures.
 *
 * \tparam PolygonMesh a model of `FaceListGraph`
 * \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
 *
 * \param pmesh a polygon mesh; a precondition is that it is a valid polygon mesh
 *        (`CGAL::is_valid_polygon_mesh()`)
 * \param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones
 *        listed below
 *
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{angle_defect_threshold}
 *     \cgalParamDescription{a vertex counts as developable if its angle defect is below this
 *       value, in radians}
 *     \cgalParamType{`double`}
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
 * \sa `angle_defects()`
 */
template <typename PolygonMesh, typename NamedParameters = parameters::Default_named_parameters>
Angle_defect_statistics angle_defect_statistics(const PolygonMesh& pmesh,
                                                const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename GetGeomTraits<PolygonMesh, NamedParameters>::type Geom_traits;
  typedef typename boost::graph_traits<PolygonMesh>::vertex_descriptor vertex_descriptor;
  namespace np_tags = internal::Developable_approximation::internal_np;

  const Geom_traits gt = choose_parameter<Geom_traits>(get_parameter(np, CGAL::internal_np::geom_traits));
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, pmesh));
  const double threshold = choose_parameter(get_parameter(np, np_tags::angle_defect_threshold), 1e-3);

  Angle_defect_statistics s;
  std::vector<double> defects;
  internal::Developability_measures::for_each_interior_angle_defect(
    pmesh, vpm, gt, [&](vertex_descriptor, double defect) {
      ++s.number_of_interior_vertices;
      if(std::isfinite(defect))
        defects.push_back(std::abs(defect));
    });
  if(s.number_of_interior_vertices == 0)
    return s;
  for(double d : defects)
  {
    s.total += d;
    s.max = (std::max)(s.max, d);
    s.number_of_developable_vertices += d < threshold;
  }
  s.developable_fraction = double(s.number_of_developable_vertices) / double(s.number_of_interior_vertices);
  if(defects.empty())
    return s;
  s.mean = s.total / double(defects.size());
  std::sort(defects.begin(), defects.end());
  s.median = defects[defects.size() / 2];
  s.percentile_90 = defects[(defects.size() * 9) / 10];
  return s;
}

} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_ANGLE_DEFECTS_H
