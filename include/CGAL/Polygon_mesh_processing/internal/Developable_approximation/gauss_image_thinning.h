// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The local step (paper, section 3.1): for every face, collect its neighbourhood N_f by a
// breadth-first search bounded by the radius r and the cone angle omega (eq. 1), fit a plane
// through the origin to the weighted normals of N_f (eq. 2, weighted PCA) and project the face
// normal onto it.

#ifndef CGAL_PMP_INTERNAL_DEVELOPABLE_APPROXIMATION_GAUSS_IMAGE_THINNING_H
#define CGAL_PMP_INTERNAL_DEVELOPABLE_APPROXIMATION_GAUSS_IMAGE_THINNING_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/indexed_mesh.h>

#include <CGAL/tags.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_approximation {

// Per-face geometry of the current iterate, recomputed once per iteration.
struct Face_geometry
{
  std::vector<Eigen::Vector3d> normals;     // unit, or zero for a face that has become degenerate
  std::vector<Eigen::Vector3d> barycenters;
  std::vector<double> areas;

  void compute(const std::vector<Eigen::Vector3d>& points, const std::vector<Triangle>& faces)
  {
    normals.resize(faces.size());
    barycenters.resize(faces.size());
    areas.resize(faces.size());
    for(std::size_t f = 0; f < faces.size(); ++f)
    {
      const Eigen::Vector3d& a = points[faces[f][0]];
      const Eigen::Vector3d& b = points[faces[f][1]];
      const Eigen::Vector3d& c = points[faces[f][2]];
      const Eigen::Vector3d cross = (b - a).cross(c - a);
      const double norm = cross.norm();
      normals[f] = norm > 0 ? Eigen::Vector3d(cross / norm) : Eigen::Vector3d::Zero();
      areas[f] = 0.5 * norm;
      barycenters[f] = (a + b + c) / 3.;
    }
  }
};

// Computes the target normals n'_f of all faces. Owns the per-thread scratch of the search, so a
// run allocates it once and the per-face work allocates nothing.
//
// Choices where the paper is silent:
// - Adjacency of the search (`Settings::adjacency`). Default: faces across *edges*. A neighbourhood
//   is then edge-connected, so it cannot leak through a single vertex across a crease, and each
//   step tests 3 candidates instead of about 12; both criteria of eq. 1 compare a candidate with
//   the seed face f (as the authors' code does), so the two adjacencies differ only at the rim of
//   N_f. The benchmark `developable_approximation_choices` measures both.
// - Weights (`Settings::area_weighted_fit`). Default: eq. 2 alone, as the paper writes it.
//   Multiplying by face area makes the fit independent of how finely a region is tessellated, at
//   the price of letting big faces dominate thin ones; measured by the same benchmark.
class Gauss_image_thinning
{
public:
  Gauss_image_thinning(const Face_graph& adjacency, const Settings& settings)
    : m_adjacency(adjacency), m_settings(settings),
      m_serial_scratch(adjacency.number_of_faces()),
      m_neighborhood_sizes(adjacency.number_of_faces(), 0)
#ifdef CGAL_LINKED_WITH_TBB
    , m_thread_scratch(Scratch(adjacency.number_of_faces()))
#endif
  {}

  // The number of faces in each neighbourhood of the last call.
  const std::vector<Index>& neighborhood_sizes() const { return m_neighborhood_sizes; }

  // Fills `targets` (one unit normal per face; a degenerate face keeps its zero normal) and
  // returns the total number of faces in all neighbourhoods. The result does not depend on the
  // number of threads: faces are independent and the total is an integer sum.
  template <typename ConcurrencyTag>
  std::size_t compute_target_normals(const Face_geometry& geometry,
                                     double cone_angle,
                                     std::vector<Eigen::Vector3d>& targets)
  {
    const std::size_t nf = geometry.normals.size();
    CGAL_precondition(nf == m_neighborhood_sizes.size());
    targets.resize(nf);
    const Query query{ m_settings.neighborhood_radius * m_settings.neighborhood_radius,
                       std::cos(cone_angle),
                       1. / (cone_angle * m_settings.weight_falloff) };

#ifdef CGAL_LINKED_WITH_TBB
    if(std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value)
    {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nf, 256),
                        [&](const tbb::blocked_range<std::size_t>& range) {
                          Scratch& s = m_thread_scratch.local();
                          for(std::size_t f = range.begin(); f != range.end(); ++f)
                            m_neighborhood_sizes[f] = thin(f, geometry, query, s, targets[f]);
                        });
    }
    else
#endif
    {
      for(std::size_t f = 0; f < nf; ++f)
        m_neighborhood_sizes[f] = thin(f, geometry, query, m_serial_scratch, targets[f]);
    }

    std::size_t total = 0;
    for(Index n : m_neighborhood_sizes)
      total += n;
    return total;
  }

private:
  struct Query
  {
    double squared_radius;
    double cos_cone_angle;
    double inverse_angle_scale; // 1 / (omega sigma) of eq. 2
  };

  // The search marks a face once per seed with a stamp, so nothing is cleared between seeds.
  struct Scratch
  {
    explicit Scratch(std::size_t nf) : stamps(nf, 0) { queue.reserve(64); }
    std::vector<std::uint32_t> stamps;
    std::uint32_t stamp = 0;
    std::vector<Index> queue;

    std::uint32_t next_stamp()
    {
      if(++stamp == 0) // wrapped around: forget all marks
      {
        std::fill(stamps.begin(), stamps.end(), 0);
        stamp = 1;
      }
      return stamp;
    }
  };

  // One face: neighbourhood search (eq. 1) with the weighted scatter matrix A_f accumulated on
  // the fly, so N_f is never stored; then the projection of n_f onto the fitted plane.
  Index thin(std::size_t seed, const Face_geometry& g, const Query& q, Scratch& s,
             Eigen::Vector3d& target) const
  {
    const Eigen::Vector3d& n_f = g.normals[seed];
    if(n_f.squaredNorm() == 0) // degenerate now: it has no normal to fit
    {
      target = n_f;
      return 0;
    }
    const Eigen::Vector3d& b_f = g.barycenters[seed];
    const std::uint32_t stamp = s.next_stamp();
    s.queue.clear();
    s.queue.push_back(static_cast<Index>(seed));
    s.stamps[seed] = stamp;

    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    for(std::size_t head = 0; head < s.queue.size(); ++head)
    {
      const Index f = s.queue[head];
      const Eigen::Vector3d& n_g = g.normals[f];
      // eq. 2: w_g = exp(-(angle(n_f, n_g) / (omega sigma))^2)
      const double angle = std::acos((std::min)(1., n_f.dot(n_g)));
      const double t = angle * q.inverse_angle_scale;
      double w = std::exp(-t * t);
      if(m_settings.area_weighted_fit)
        w *= g.areas[f];
      scatter.selfadjointView<Eigen::Lower>().rankUpdate(n_g, w);

      for(Index k = m_adjacency.offsets[f]; k != m_adjacency.offsets[f + 1]; ++k)
      {
        const Index h = m_adjacency.neighbors[k];
        if(s.stamps[h] == stamp)
          continue;
        s.stamps[h] = stamp;
        // eq. 1, both bounds against the seed face f; a rejected face is not expanded, so N_f is
        // connected. A degenerate face (zero normal) fails the cone test for omega < 90 degrees
        // and is excluded explicitly for wider cones.
        const Eigen::Vector3d& n_h = g.normals[h];
        if((g.barycenters[h] - b_f).squaredNorm() <= q.squared_radius &&
           n_f.dot(n_h) >= q.cos_cone_angle && n_h.squaredNorm() > 0)
          s.queue.push_back(h);
      }
    }

    // The plane through the origin closest to the weighted normals is spanned by the two largest
    // eigenvectors of A_f; projecting onto it removes the component along the smallest one.
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter, Eigen::ComputeEigenvectors);
    const Eigen::Vector3d e = eigen.eigenvectors().col(0);
    const Eigen::Vector3d projected = n_f - n_f.dot(e) * e;
    const double norm = projected.norm();
    // n_f carries weight 1 in A_f, so it is never the smallest eigenvector unless A_f is
    // isotropic; keep n_f then rather than normalising noise.
    target = norm > 1e-12 ? Eigen::Vector3d(projected / norm) : n_f;
    return static_cast<Index>(s.queue.size());
  }

  const Face_graph& m_adjacency;
  const Settings& m_settings;
  // Scratch lives as long as the run, so a thread allocates its marks once, not per iteration.
  Scratch m_serial_scratch;
  std::vector<Index> m_neighborhood_sizes;
#ifdef CGAL_LINKED_WITH_TBB
  tbb::enumerable_thread_specific<Scratch> m_thread_scratch;
#endif
};

} // namespace Developable_approximation
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_PMP_INTERNAL_DEVELOPABLE_APPROXIMATION_GAUSS_IMAGE_THINNING_H
