// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The local step (paper, section 3.1): for every face, collect its neighbourhood N_f by a
// breadth-first search bounded by the radius r and the cone angle omega (eq. 1), fit a plane
// through the origin to the weighted normals of N_f (eq. 2, weighted PCA) and project the face
// normal onto it.

#ifndef CGAL_PMP_INTERNAL_DEVELOPABLE_APPROXIMATION_GAUSS_IMAGE_THINNING_H
#define CGAL_PMP_INTERNAL_DEVELOPABLE_APPROXIMATION_GAUSS_IMAGE_THINNING_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/face_geometry.h>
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

// Computes the target normals n'_f of all faces. Owns the per-thread scratch of the search, so a
// run allocates it once and the per-face work allocates nothing.
//
// Choices where the paper is silent (measured by the benchmark `developable_approximation_choices`,
// 100 iterations, paper defaults otherwise):
// - Adjacency of the search (`Settings::adjacency`). Default: faces that share a *vertex*, as the
//   authors' code does. Both criteria of eq. 1 compare a candidate with the seed face f, so the two
//   adjacencies differ only where N_f is cut by the cone test: stepping across vertices reaches
//   faces that the edge-connected search loses behind one rejected face. On fandisk the 90th
//   percentile of |angle defect| ends 5x lower (5.2e-4 against 2.5e-3) and on the coarse cylinder
//   13x lower (3.6e-4 against 4.6e-3), for the same Hausdorff distance and about 1.1-1.5x the time
//   of the shared-edge search.
// - Weights (`Settings::area_weighted_fit`). Default: eq. 2 alone, as the paper writes it.
//   Weighting by face area as well changed the median |angle defect| by less than 2x either way
//   on the test meshes, with no consistent winner, so the paper's form stays.
class Gauss_image_thinning
{
public:
  Gauss_image_thinning(const Indexed_mesh& mesh, const Settings& settings)
    : m_mesh(mesh), m_settings(settings),
      m_serial_scratch(mesh.faces.size(), mesh.points.size()),
      m_neighborhood_sizes(mesh.faces.size(), 0)
#ifdef CGAL_LINKED_WITH_TBB
    , m_thread_scratch(Scratch(mesh.faces.size(), mesh.points.size()))
#endif
  {}

  // Fills `targets` (one unit normal per face; a degenerate face keeps its zero normal) and
  // returns the total number of faces in all neighbourhoods. The result does not depend on the
  // number of threads: faces are independent and the total is an integer sum.
  template <typename ConcurrencyTag>
  std::size_t compute_target_normals(const Face_geometry& geometry,
                                     double cone_angle,
                                     std::vector<Eigen::Vector3d>& targets)
  {
    const std::size_t nf = geometry.samples.size();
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

  // The search marks a face (and a vertex) once per seed with a stamp, so nothing is cleared
  // between seeds.
  struct Scratch
  {
    Scratch(std::size_t nf, std::size_t nv) : face_stamps(nf, 0), vertex_stamps(nv, 0) { queue.reserve(64); }
    std::vector<std::uint32_t> face_stamps;
    std::vector<std::uint32_t> vertex_stamps;
    std::uint32_t stamp = 0;
    std::vector<Index> queue;

    std::uint32_t next_stamp()
    {
      if(++stamp == 0) // wrapped around: forget all marks
      {
        std::fill(face_stamps.begin(), face_stamps.end(), 0);
        std::fill(vertex_stamps.begin(), vertex_stamps.end(), 0);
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
    const Face_geometry::Sample& seed_sample = g.samples[seed];
    const Eigen::Vector3d& n_f = seed_sample.normal;
    if(n_f.squaredNorm() == 0) // degenerate now: it has no normal to fit
    {
      target = n_f;
      return 0;
    }
    const Eigen::Vector3d& b_f = seed_sample.barycenter;
    const std::uint32_t stamp = s.next_stamp();
    s.queue.clear();
    s.queue.push_back(static_cast<Index>(seed));
    s.face_stamps[seed] = stamp;

    // The six distinct entries of the symmetric A_f, summed as scalars (cheaper than a generic
    // rank-one update of a 3x3 matrix).
    double xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
    for(std::size_t head = 0; head < s.queue.size(); ++head)
    {
      const Index f = s.queue[head];
      const Eigen::Vector3d& n_g = g.samples[f].normal;
      // eq. 2: w_g = exp(-(angle(n_f, n_g) / (omega sigma))^2)
      const double angle = std::acos((std::min)(1., n_f.dot(n_g)));
      const double t = angle * q.inverse_angle_scale;
      double w = std::exp(-t * t);
      if(m_settings.area_weighted_fit)
        w *= g.areas[f];
      const double wx = w * n_g.x(), wy = w * n_g.y(), wz = w * n_g.z();
      xx += wx * n_g.x(); xy += wx * n_g.y(); xz += wx * n_g.z();
      yy += wy * n_g.y(); yz += wy * n_g.z(); zz += wz * n_g.z();

      // eq. 1, both bounds against the seed face f; a rejected face is not expanded, so N_f is
      // connected. A degenerate face (zero normal) fails the cone test for omega < 90 degrees
      // and is excluded explicitly for wider cones.
      auto consider = [&](Index h) {
        if(s.face_stamps[h] == stamp)
          return;
        s.face_stamps[h] = stamp;
        const Face_geometry::Sample& candidate = g.samples[h];
        if((candidate.barycenter - b_f).squaredNorm() <= q.squared_radius &&
           n_f.dot(candidate.normal) >= q.cos_cone_angle && candidate.normal.squaredNorm() > 0)
          s.queue.push_back(h);
      };
      if(m_settings.adjacency == Face_adjacency::SHARED_EDGE)
      {
        const Compressed_rows& across = m_mesh.edge_neighbors;
        for(Index k = across.offsets[f]; k != across.offsets[f + 1]; ++k)
          consider(across.entries[k]);
      }
      else
      {
        // Through the vertices, each once per seed: every face sharing a vertex with f is
        // considered, with about a third of the look-ups of a face-to-face vertex adjacency.
        const Compressed_rows& around = m_mesh.vertex_faces;
        for(Index v : m_mesh.faces[f])
        {
          if(s.vertex_stamps[v] == stamp)
            continue;
          s.vertex_stamps[v] = stamp;
          for(Index k = around.offsets[v]; k != around.offsets[v + 1]; ++k)
            consider(around.entries[k]);
        }
      }
    }
    Eigen::Matrix3d scatter;
    scatter << xx, xy, xz,
               xy, yy, yz,
               xz, yz, zz;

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

  const Indexed_mesh& m_mesh;
  const Settings& m_settings;
  // Scratch lives as long as the run, so a thread allocates its marks once, not per iteration.
  Scratch m_serial_scratch;
  std::vector<Index> m_neighborhood_sizes; // per face, summed serially so the total is exact
#ifdef CGAL_LINKED_WITH_TBB
  tbb::enumerable_thread_specific<Scratch> m_thread_scratch;
#endif
};

} // namespace Developable_approximation
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_PMP_INTERNAL_DEVELOPABLE_APPROXIMATION_GAUSS_IMAGE_THINNING_H
