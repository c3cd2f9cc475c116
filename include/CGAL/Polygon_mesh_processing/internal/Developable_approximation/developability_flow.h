// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The developability-increasing flow of Algorithm 1: set up once (factor the Poisson system), then
// per iteration thin the Gauss image (local step) and stitch the rotated triangles (global step),
// with the cone angle of eq. 3, until the iteration count or the convergence test stops it.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_DEVELOPABILITY_FLOW_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_DEVELOPABILITY_FLOW_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/face_geometry.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/gauss_image_thinning.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/indexed_mesh.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/poisson_stitching.h>
#include <CGAL/Polygon_mesh_processing/Developable_approximation_result.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/settings.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/outcome.h>

#include <CGAL/number_type_config.h>

#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <limits>
#include <sstream>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_approximation {

// The bound of `maximum_deviation`: a vertex farther than `d` from its input position is brought
// back onto the sphere of radius `d` about it (the closest point of the allowed ball), so that the
// next local step sees the mesh the bound allows. Returns how many were.
inline std::size_t bring_within_deviation(std::vector<Eigen::Vector3d>& points,
                                          const std::vector<Eigen::Vector3d>& input, double d)
{
  if(!(d < std::numeric_limits<double>::infinity()))
    return 0;
  std::size_t count = 0;
  for(std::size_t v = 0; v < points.size(); ++v)
  {
    const Eigen::Vector3d offset = points[v] - input[v];
    const double distance = offset.norm();
    if(distance > d)
    {
      points[v] = input[v] + offset * (d / distance);
      ++count;
    }
  }
  return count;
}

// The largest distance of a vertex of `points` from its input position.
inline double largest_deviation(const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector3d>& input)
{
  double largest = 0;
  for(std::size_t v = 0; v < points.size(); ++v)
    largest = (std::max)(largest, (points[v] - input[v]).norm());
  return largest;
}

template <typename SparseSolver, typename ConcurrencyTag>
class Developability_flow
{
  typedef std::chrono::steady_clock Clock;

public:
  Developability_flow(const Indexed_mesh& mesh, const Settings& settings, const SparseSolver& solver)
    : m_mesh(mesh), m_settings(settings),
      m_thinning(mesh, settings),
      m_stitching(mesh, settings, solver),
      m_points(mesh.points)
  {}

  // Starts the run from `points` (in the normalised frame) instead of the input; the data terms and
  // the deviation bound still refer to the input. Called before set_up().
  void start_from(const std::vector<Eigen::Vector3d>& points) { m_points = points; }

  // Computes the initial geometry and factors the system. On failure, `result` says why.
  bool set_up(Developable_approximation_result& result)
  {
    m_geometry.template compute<ConcurrencyTag>(m_points, m_mesh.faces);
    if(!m_stitching.factor())
      return Developable_common::refuse(result, Developable_approximation_status::FACTORIZATION_FAILED,
                                        "the sparse linear solver could not factor the system matrix");
    return true;
  }

  // Runs Algorithm 1 from the initial mesh. `visitor` sees each iteration and may stop the run.
  template <typename Visitor>
  void run(Visitor& visitor, Developable_approximation_result& result)
  {
    for(std::size_t k = 0; k < std::size_t(m_settings.number_of_iterations); ++k)
    {
      Developable_approximation_iteration report;
      if(!iterate(k, report))
      {
        Developable_common::refuse(result, Developable_approximation_status::SOLVE_FAILED,
                                   "the solve of iteration " + std::to_string(k + 1) +
                                     " failed or produced non-finite coordinates");
        return;
      }
      result.number_of_iterations = report.iteration;
      result.max_displacement = report.max_displacement;
      result.final_cone_angle = report.cone_angle;
      result.max_deviation = max_deviation();
      if(m_settings.at_minimum_cone_angle(k) && m_settings.convergence_threshold > 0 &&
         report.max_displacement < m_settings.convergence_threshold)
        result.converged = true;
      if(!visitor(static_cast<const Developable_approximation_iteration&>(report)))
      {
        result.stopped_by_visitor = true;
        return;
      }
      if(result.converged)
        return;
    }
  }

  // The current vertex positions, in the normalised frame.
  const std::vector<Eigen::Vector3d>& points() const { return m_points; }

private:
  bool iterate(std::size_t k, Developable_approximation_iteration& report)
  {
    const double omega = m_settings.cone_angle(k);
    const Clock::time_point start = Clock::now();
    // m_geometry holds the normals of m_points: computed by set_up() or the previous iteration.
    const std::size_t total_size =
      m_thinning.template collect_neighborhoods<ConcurrencyTag>(m_geometry, omega);
    const Clock::time_point collected = Clock::now();
    m_thinning.template fit_normals<ConcurrencyTag>(m_geometry, m_targets);
    const Clock::time_point local_end = Clock::now();

    if(!m_stitching.template solve<ConcurrencyTag>(m_points, m_geometry, m_targets, m_next))
      return false;
    report.vertices_at_deviation_bound = bound_deviation(m_next);
    double max_displacement = 0;
    for(std::size_t v = 0; v < m_points.size(); ++v)
      max_displacement = (std::max)(max_displacement, (m_next[v] - m_points[v]).norm());
    m_points.swap(m_next);
    m_geometry.template compute<ConcurrencyTag>(m_points, m_mesh.faces);
    const Clock::time_point end = Clock::now();

    report.iteration = k + 1;
    report.cone_angle = omega * (180. / CGAL_PI);
    report.max_displacement = max_displacement;
    report.mean_neighborhood_size = double(total_size) / double(m_mesh.faces.size());
    report.neighborhood_seconds = std::chrono::duration<double>(collected - start).count();
    report.normal_fit_seconds = std::chrono::duration<double>(local_end - collected).count();
    report.local_step_seconds = std::chrono::duration<double>(local_end - start).count();
    report.global_step_seconds = std::chrono::duration<double>(end - local_end).count();
    return true;
  }

  // The bound of `maximum_deviation`: see bring_within_deviation().
  std::size_t bound_deviation(std::vector<Eigen::Vector3d>& points) const
  {
    return bring_within_deviation(points, m_mesh.points, m_settings.maximum_deviation_normalized);
  }

  double max_deviation() const { return largest_deviation(m_points, m_mesh.points); }

  const Indexed_mesh& m_mesh;
  const Settings& m_settings;
  Gauss_image_thinning m_thinning;
  Poisson_stitching<SparseSolver> m_stitching;
  Face_geometry m_geometry;
  std::vector<Eigen::Vector3d> m_points;
  std::vector<Eigen::Vector3d> m_next;
  std::vector<Eigen::Vector3d> m_targets;
};

} // namespace Developable_approximation
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_DEVELOPABILITY_FLOW_H
