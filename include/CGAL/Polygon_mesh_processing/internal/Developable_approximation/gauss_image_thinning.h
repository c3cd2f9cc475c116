// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The local step (paper, section 3.1): for every face, collect its neighbourhood N_f by a
// breadth-first search bounded by the radius r and the cone angle omega (eq. 1), fit a plane
// through the origin to the weighted normals of N_f (eq. 2, weighted PCA) and project the face
// normal onto it.

#ifndef CGAL_PMP_INTERNAL_DEVELOPABLE_APPROXIMATION_GAUSS_IMAGE_THINNING_H
#define CGAL_PMP_INTERNAL_DEVELOPABLE_APPROXIMATION_GAUSS_IMAGE_THINNING_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/cone_weight.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/face_geometry.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/indexed_mesh.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/parallel_loop.h>

#include <CGAL/tags.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/enumerable_thread_specific.h>
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_approximation {

// Computes the target normals n'_f of all faces, in two passes that the iteration report times
// separately: the neighbourhood collection, which sums the weighted scatter matrix A_f of eq. 2
// while it finds the faces of N_f (so N_f is never stored), and the fit, which projects n_f onto
// the plane of A_f's two largest eigenvectors. Owns the per-thread scratch of the search, so a run
// allocates it once and the per-face work allocates nothing.
//
// The search finds N_f of eq. 1: the faces connected to f through faces that share a vertex
// (default) or an edge, whose barycentre is within r of f's and whose normal is within omega of
// n_f. Stepping through edges reaches nearly all of it at three look-ups per face; the faces that
// only a shared vertex reaches are found by scanning the faces around a vertex only where an edge
// step failed: if g shares vertex v with a face of N_f, walk around v from that face towards g;
// either every face on the way passes the tests (then edge steps reach g), or the walk meets a face
// that fails them across an edge at v, and v is scanned. A vertex whose faces do not form one fan
// (non-manifold) is always scanned. So the set is exactly that of a search through vertices, at
// about a third of its look-ups; the tests measure it against a plain search.
//
// Choices where the paper is silent (measured by the benchmark `developable_approximation_choices`,
// 100 iterations, paper defaults otherwise):
// - Adjacency of the search (`Settings::adjacency`). Default: faces that share a *vertex*, as the
//   authors' code does. Both criteria of eq. 1 compare a candidate with the seed face f, so the two
//   adjacencies differ only where N_f is cut by the cone test: stepping across vertices reaches
//   faces that the edge-connected search loses behind one rejected face. On fandisk the 90th
//   percentile of |angle defect| ends 5x lower (5.2e-4 against 2.5e-3) and on the coarse cylinder
//   13x lower (3.6e-4 against 4.6e-3), for the same Hausdorff distance.
// - Weights (`Settings::area_weighted_fit`). Default: eq. 2 alone, as the paper writes it.
//   Weighting by face area as well changed the median |angle defect| by less than 2x either way
//   on the test meshes, with no consistent winner, so the paper's form stays.
class Gauss_image_thinning
{
public:
  Gauss_image_thinning(const Indexed_mesh& mesh, const Settings& settings)
    : m_mesh(mesh), m_settings(settings),
      m_serial_scratch(mesh.faces.size(), mesh.points.size()),
      m_scatters(mesh.faces.size()),
      m_neighborhood_sizes(mesh.faces.size(), 0)
#ifdef CGAL_LINKED_WITH_TBB
    , m_thread_scratch(Scratch(mesh.faces.size(), mesh.points.size()))
#endif
  {}

  // First pass: the search and the weighted sums of every face. Returns the total number of faces
  // in all neighbourhoods. The result does not depend on the number of threads: faces are
  // independent and the total is an integer sum.
  template <typename ConcurrencyTag>
  std::size_t collect_neighborhoods(const Face_geometry& geometry, double cone_angle)
  {
    const std::size_t nf = geometry.samples.size();
    CGAL_precondition(nf == m_neighborhood_sizes.size());
    const Query query = make_query(cone_angle);
    for_each_face<ConcurrencyTag>(nf, [&](std::size_t f, Scratch& s) {
      m_neighborhood_sizes[f] = accumulate(f, geometry, query, s, m_scatters[f]);
    });
    std::size_t total = 0;
    for(Index n : m_neighborhood_sizes)
      total += n;
    return total;
  }

  // Second pass: fills `targets` (one unit normal per face; a degenerate face keeps its zero
  // normal) from the sums of the first pass.
  template <typename ConcurrencyTag>
  void fit_normals(const Face_geometry& geometry, std::vector<Eigen::Vector3d>& targets)
  {
    const std::size_t nf = geometry.samples.size();
    targets.resize(nf);
    for_each_face<ConcurrencyTag>(nf, [&](std::size_t f, Scratch&) {
      targets[f] = fit(geometry.normal(f), m_scatters[f]);
    });
  }

  // The faces of N_f (internal indices, f first) as the search finds them, for the tests.
  std::vector<Index> neighborhood(std::size_t f, const Face_geometry& geometry, double cone_angle)
  {
    const Query query = make_query(cone_angle);
    if(geometry.normal(f).squaredNorm() == 0)
      return std::vector<Index>();
    search(f, geometry, query, m_serial_scratch);
    return std::vector<Index>(m_serial_scratch.queue.begin(), m_serial_scratch.queue.begin() + m_serial_scratch.size);
  }

private:
  typedef std::array<double, 6> Scatter; // xx, xy, xz, yy, yz, zz of the symmetric A_f

  struct Query
  {
    double squared_radius;
    double cos_cone_angle;
    Cone_weight weight;
  };

  Query make_query(double cone_angle) const
  {
    return Query{ m_settings.neighborhood_radius * m_settings.neighborhood_radius, std::cos(cone_angle),
                  Cone_weight(cone_angle, m_settings.weight_falloff) };
  }

  // Per seed, a face is marked accepted (in N_f) or rejected (fails eq. 1) with stamps that grow
  // from seed to seed, so nothing is cleared between seeds; a vertex is marked once scanned.
  struct Scratch
  {
    Scratch(std::size_t nf, std::size_t nv) : face_marks(nf, 0), vertex_marks(nv, 0), queue(nf + 1) {}
    std::vector<std::uint32_t> face_marks;
    std::vector<std::uint32_t> vertex_marks;
    std::uint32_t accepted = 0; // the current seed's marks: accepted, and accepted + 1 = rejected
    std::vector<Index> queue; // N_f is queue[0 .. size)
    std::size_t size = 0;

    void next_seed()
    {
      accepted += 2;
      if(accepted == 0 || accepted + 1 == 0) // wrapped around: forget all marks
      {
        std::fill(face_marks.begin(), face_marks.end(), 0);
        std::fill(vertex_marks.begin(), vertex_marks.end(), 0);
        accepted = 2;
      }
    }
    std::uint32_t rejected() const { return accepted + 1; }
  };

  template <typename ConcurrencyTag, typename PerFace>
  void for_each_face(std::size_t nf, const PerFace& per_face)
  {
    // Faces are in Hilbert order, so a chunk of consecutive seeds searches one region of the mesh
    // and finds its data in cache.
    parallel_loop<ConcurrencyTag>(nf, 512, [&](std::size_t begin, std::size_t end) {
#ifdef CGAL_LINKED_WITH_TBB
      Scratch& s = runs_in_parallel<ConcurrencyTag>() ? m_thread_scratch.local() : m_serial_scratch;
#else
      Scratch& s = m_serial_scratch;
#endif
      for(std::size_t f = begin; f != end; ++f)
        per_face(f, s);
    });
  }

  // Fills s.queue with N_f, in the order found (the seed first).
  void search(std::size_t seed, const Face_geometry& g, const Query& q, Scratch& s) const
  {
    const Face_geometry::Sample& seed_sample = g.samples[seed];
    const Eigen::Vector3d& n_f = seed_sample.normal;
    const Eigen::Vector3d& b_f = seed_sample.barycenter;
    s.next_seed();
    const std::uint32_t accepted = s.accepted, rejected = s.rejected();
    s.queue.resize(m_mesh.faces.size() + 1); // room for every face, so a push need not check
    s.queue[0] = static_cast<Index>(seed);
    s.face_marks[seed] = accepted;

    // eq. 1, both bounds against the seed face f. A degenerate face (zero normal) fails the cone
    // test for omega < 90 degrees and is excluded explicitly for wider cones. Returns the mark.
    // Branch-free: whether a face is new for this seed, and whether it passes, are hard to
    // predict, and a mispredicted branch costs more than testing a face seen before again.
    Index* queue = s.queue.data();
    std::size_t size = 1;
    auto test = [&](Index h) {
      const std::uint32_t mark = s.face_marks[h];
      const Face_geometry::Sample& candidate = g.samples[h];
      bool in = ((candidate.barycenter - b_f).squaredNorm() <= q.squared_radius) &
                (n_f.dot(candidate.normal) >= q.cos_cone_angle);
      if(q.cos_cone_angle <= 0) // a zero normal passes the cone test only then
        in = in && candidate.normal.squaredNorm() > 0;
      const bool fresh = mark < accepted; // not seen for this seed yet
      const std::uint32_t new_mark = fresh ? (in ? accepted : rejected) : mark;
      s.face_marks[h] = new_mark;
      queue[size] = h;
      size += std::size_t(fresh & in);
      return new_mark;
    };
    auto scan_vertex = [&](Index v) {
      if(s.vertex_marks[v] == accepted)
        return;
      s.vertex_marks[v] = accepted;
      const Compressed_rows& around = m_mesh.vertex_faces;
      for(Index k = around.offsets[v]; k != around.offsets[v + 1]; ++k)
        test(around.entries[k]);
    };

    const bool through_vertices = m_settings.adjacency == Face_adjacency::SHARED_VERTEX;
    for(std::size_t head = 0; head < size; ++head)
    {
      const Index f = queue[head];
      const Triangle& t = m_mesh.faces[f];
      const std::array<Index, 3>& across = m_mesh.across[f];
      for(int k = 0; k < 3; ++k)
      {
        if(across[k] == no_face)
          continue;
        if(test(across[k]) == rejected && through_vertices)
        {
          scan_vertex(t[k]);
          scan_vertex(t[(k + 1) % 3]);
        }
      }
      if(through_vertices)
        for(Index v : t)
          if(m_mesh.has_split_fan[v])
            scan_vertex(v);
    }
    s.size = size;
  }

  // The search of one face, then A_f = sum over N_f of w_g n_g n_g^T.
  Index accumulate(std::size_t seed, const Face_geometry& g, const Query& q, Scratch& s, Scatter& a) const
  {
    const Eigen::Vector3d& n_f = g.normal(seed);
    a.fill(0.);
    if(n_f.squaredNorm() == 0) // degenerate now: it has no normal to fit
      return 0;
    search(seed, g, q, s);
    // The six distinct entries, summed as scalars (cheaper than a generic rank-one update).
    double xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
    for(std::size_t i = 0; i < s.size; ++i)
    {
      const Index f = s.queue[i];
      const Eigen::Vector3d& n_g = g.normal(f);
      // eq. 2: w_g = exp(-(angle(n_f, n_g) / (omega sigma))^2)
      double w = q.weight(n_f.dot(n_g));
      if(m_settings.area_weighted_fit)
        w *= g.areas[f];
      const double wx = w * n_g.x(), wy = w * n_g.y(), wz = w * n_g.z();
      xx += wx * n_g.x(); xy += wx * n_g.y(); xz += wx * n_g.z();
      yy += wy * n_g.y(); yz += wy * n_g.z(); zz += wz * n_g.z();
    }
    a = { xx, xy, xz, yy, yz, zz };
    return static_cast<Index>(s.size);
  }

  // The plane through the origin closest to the weighted normals is spanned by the two largest
  // eigenvectors of A_f; projecting onto it removes the component along the smallest one.
  static Eigen::Vector3d fit(const Eigen::Vector3d& n_f, const Scatter& a)
  {
    if(n_f.squaredNorm() == 0)
      return n_f;
    Eigen::Matrix3d scatter;
    scatter << a[0], a[1], a[2],
               a[1], a[3], a[4],
               a[2], a[4], a[5];
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter, Eigen::ComputeEigenvectors);
    const Eigen::Vector3d e = eigen.eigenvectors().col(0);
    const Eigen::Vector3d projected = n_f - n_f.dot(e) * e;
    const double norm = projected.norm();
    // n_f carries weight 1 in A_f, so it is never the smallest eigenvector unless A_f is
    // isotropic; keep n_f then rather than normalising noise.
    return norm > 1e-12 ? Eigen::Vector3d(projected / norm) : n_f;
  }

  const Indexed_mesh& m_mesh;
  const Settings& m_settings;
  // Scratch lives as long as the run, so a thread allocates its marks once, not per iteration.
  Scratch m_serial_scratch;
  std::vector<Scatter> m_scatters;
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
