// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The discrete Gauss curvature that measures developability: the angle defect
// 2 pi - (sum of the corner angles) at each interior vertex, and summary statistics of it. Used by
// the command-line program, the tests and the benchmarks; the start of the developability
// analysis of the roadmap.

#ifndef CGAL_PMP_INTERNAL_DEVELOPABLE_APPROXIMATION_ANGLE_DEFECTS_H
#define CGAL_PMP_INTERNAL_DEVELOPABLE_APPROXIMATION_ANGLE_DEFECTS_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_approximation {

// The angle defect of every interior vertex of a triangle mesh, in radians, in the order of
// vertices(tmesh); border and isolated vertices are skipped.
template <typename TriangleMesh, typename VertexPointMap>
std::vector<double> interior_angle_defects(const TriangleMesh& tmesh, const VertexPointMap& vpm)
{
  typedef boost::graph_traits<TriangleMesh> Graph_traits;
  auto position = [&](typename Graph_traits::vertex_descriptor v) {
    const auto& p = get(vpm, v);
    return Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  };
  std::vector<double> defects;
  for(typename Graph_traits::vertex_descriptor v : vertices(tmesh))
  {
    // isolated first: CGAL::is_border() walks around halfedge(v), which an isolated vertex has not
    if(halfedge(v, tmesh) == Graph_traits::null_halfedge() || CGAL::is_border(v, tmesh))
      continue;
    const Eigen::Vector3d o = position(v);
    double angles = 0;
    for(typename Graph_traits::halfedge_descriptor h : halfedges_around_target(v, tmesh))
    {
      // corner at v of the face of h: between (source(h) - v) and (target(next(h)) - v)
      const Eigen::Vector3d a = position(source(h, tmesh)) - o;
      const Eigen::Vector3d b = position(target(next(h, tmesh), tmesh)) - o;
      angles += std::atan2(a.cross(b).norm(), a.dot(b));
    }
    defects.push_back(2 * 3.14159265358979323846 - angles);
  }
  return defects;
}

template <typename TriangleMesh>
std::vector<double> interior_angle_defects(const TriangleMesh& tmesh)
{
  return interior_angle_defects(tmesh, get(CGAL::vertex_point, tmesh));
}

// Statistics of |angle defect| over the interior vertices, in radians.
struct Angle_defect_statistics
{
  std::size_t count = 0;
  double mean = 0;
  double median = 0;
  double percentile_90 = 0;
  double max = 0;
  double sum = 0; // total absolute curvature

  static Angle_defect_statistics of(std::vector<double> defects)
  {
    Angle_defect_statistics s;
    s.count = defects.size();
    if(defects.empty())
      return s;
    for(double& d : defects)
    {
      d = std::abs(d);
      s.sum += d;
      s.max = (std::max)(s.max, d);
    }
    s.mean = s.sum / double(defects.size());
    std::sort(defects.begin(), defects.end());
    s.median = defects[defects.size() / 2];
    s.percentile_90 = defects[(defects.size() * 9) / 10];
    return s;
  }
};

} // namespace Developable_approximation
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_PMP_INTERNAL_DEVELOPABLE_APPROXIMATION_ANGLE_DEFECTS_H
