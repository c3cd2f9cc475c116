// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The local step (paper, section 3.1): for every face, collect its neighbourhood N_f by a
// breadth-first search bounded by the radius r and the cone angle omega (eq. 1), fit a plane
// through the origin to the weighted normals of N_f (eq. 2, weighted PCA) and project the face
// normal onto it.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_GAUSS_IMAGE_THINNING_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_GAUSS_IMAGE_THINNING_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/cone_weight.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/face_geometry.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/indexed_mesh.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/neighborhood_search.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/parallel_loop.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/settings.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/symmetric_eigen_batch.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/vector_instructions.h>

#include <CGAL/tags.h>

#include <Eigen/Core>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/enumerable_thread_specific.h>
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <vector>

#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/vector_instructions_begin.h>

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
// The search (Neighborhood_search) finds N_f as bit masks over blocks of faces; this class sums
// eq. 2 over it in one pass over arrays of normals (whole blocks where they lie, the faces of
// partial blocks gathered), with the weight polynomial (Cone_weight) inlined at a fixed degree,
// so that faces are independent multiply-adds that vectorise.
//
// Choices where the paper is silent (each measured against its alternative, 100 iterations,
// paper defaults otherwise; the alternatives were removed since):
// - Adjacency of the search: faces that share a *vertex*, as the authors' code does, rather than
//   an edge. Both criteria of eq. 1 compare a candidate with the seed face f, so the two
//   adjacencies differ only where N_f is cut by the cone test: stepping across vertices reaches
//   faces that the edge-connected search loses behind one rejected face. On fandisk the 90th
//   percentile of |angle defect| ends 5x lower (5.2e-4 against 2.5e-3) and on the coarse cylinder
//   13x lower (3.6e-4 against 4.6e-3), for the same Hausdorff distance. It costs about 1.2x the
//   time of the shared-edge search (bunny, omega = 25 degrees, one thread: 0.138 s against
//   0.115 s for the neighbourhoods and sums of all faces).
// - Weights: eq. 2 alone, as the paper writes it. Weighting by face area as well changed the
//   median |angle defect| by less than 2x either way on the test meshes, with no consistent
//   winner.
class Gauss_image_thinning
{
public:
  Gauss_image_thinning(const Indexed_mesh& mesh, const Settings& settings)
    : m_mesh(mesh), m_settings(settings),
      m_search(mesh, settings.neighborhood_radius),
      m_serial_scratch(mesh),
      m_scatters(mesh.faces.size()),
      m_neighborhood_sizes(mesh.faces.size(), 0)
#ifdef CGAL_LINKED_WITH_TBB
    , m_thread_scratch(Scratch(mesh))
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
    m_search.prepare<ConcurrencyTag>(geometry, cone_angle);
    const Cone_weight weight(cone_angle, m_settings.weight_falloff);
    for_each_face<ConcurrencyTag>(nf, [&](std::size_t f, Scratch& s) {
      m_neighborhood_sizes[f] = accumulate(f, geometry, weight, s, m_scatters[f]);
    });
    std::size_t total = 0;
    for(Index n : m_neighborhood_sizes)
      total += n;
    return total;
  }

  // Second pass: fills `targets` (one unit normal per face; a degenerate face keeps its zero
  // normal) from the sums of the first pass, eigen-solving batches of consecutive faces.
  template <typename ConcurrencyTag>
  void fit_normals(const Face_geometry& geometry, std::vector<Eigen::Vector3d>& targets)
  {
    constexpr std::size_t width = Symmetric_eigen_batch::width;
    const std::size_t nf = geometry.samples.size();
    targets.resize(nf);
    parallel_loop<ConcurrencyTag>(nf, 512, [&](std::size_t begin, std::size_t end) {
      Symmetric_eigen_batch batch;
      for(std::size_t first = begin; first < end; first += width)
      {
        const std::size_t size = (std::min)(width, end - first);
        batch.clear();
        for(std::size_t i = 0; i < size; ++i)
          batch.set(i, m_scatters[first + i]);
        batch.solve();
        for(std::size_t i = 0; i < size; ++i)
          targets[first + i] = project(geometry.normal(first + i), batch.smallest_eigenvector(i));
      }
    });
  }

private:
  typedef std::array<double, 6> Scatter; // xx, xy, xz, yy, yz, zz of the symmetric A_f

  // Normals of faces of N_f that the search found in parts of blocks, gathered into arrays;
  // faces of whole blocks are read where they are.
  struct Gathered_normals
  {
    static constexpr std::size_t capacity = 256;
    double x[capacity], y[capacity], z[capacity];
    std::size_t size = 0;
  };

  // The six distinct entries of A_f (xx, xy, xz, yy, yz, zz), each summed in `lanes` partial sums
  // (one AVX register, two SSE2 registers), and combined in a fixed order: the result depends on
  // N_f and the order of the search only, not on the instructions used.
  struct Weighted_sums
  {
    static constexpr std::size_t lanes = 4;
    double entries[6][lanes] = {};

    Scatter total() const
    {
      static_assert(lanes == 4, "the sums below combine four lanes");
      Scatter a;
      for(int e = 0; e < 6; ++e)
        a[e] = (entries[e][0] + entries[e][1]) + (entries[e][2] + entries[e][3]);
      return a;
    }
  };

  struct Scratch
  {
    explicit Scratch(const Indexed_mesh& m) : search(m) {}
    Neighborhood_search::Scratch search;
    Gathered_normals gathered;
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

  // The search of one face, then A_f = sum over N_f of w_g n_g n_g^T.
  Index accumulate(std::size_t seed, const Face_geometry& g, const Cone_weight& weight, Scratch& s, Scatter& a) const
  {
    const Eigen::Vector3d& n_f = g.normal(seed);
    a.fill(0.);
    if(n_f.squaredNorm() == 0) // degenerate now: it has no normal to fit
      return 0;
    m_search.search(seed, g, s.search);
    std::size_t size = 0;
    weight.with_fixed_degree([&](const auto& w) { size = sum_weighted(n_f, w, s, a); });
    return static_cast<Index>(size);
  }

  // A_f over the N_f that the scratch holds; returns |N_f|.
  template <typename Weight>
  std::size_t sum_weighted(const Eigen::Vector3d& n_f, const Weight& weight, Scratch& s, Scatter& a) const
  {
    Weighted_sums sums;
    Gathered_normals& gathered = s.gathered;
    gathered.size = 0;
    std::size_t size = 0;
    s.search.for_each_block([&](Index p, Face_mask in) {
      const Index first = m_mesh.block_offsets[p], block_size = m_mesh.block_offsets[p + 1] - first;
      const double* x = m_search.normal_coordinates(first, block_size, 0);
      const double* y = m_search.normal_coordinates(first, block_size, 1);
      const double* z = m_search.normal_coordinates(first, block_size, 2);
      if(in == all_faces_mask(block_size))
      {
        add_faces(n_f, weight, x, y, z, block_size, sums);
        size += block_size;
        return;
      }
      if(gathered.size + max_block_size > Gathered_normals::capacity)
      {
        add_faces(n_f, weight, gathered.x, gathered.y, gathered.z, gathered.size, sums);
        gathered.size = 0;
      }
      size += number_of_faces(in);
      for(; in; in &= in - 1)
      {
        const int i = lowest_face(in);
        gathered.x[gathered.size] = x[i];
        gathered.y[gathered.size] = y[i];
        gathered.z[gathered.size++] = z[i];
      }
    });
    add_faces(n_f, weight, gathered.x, gathered.y, gathered.z, gathered.size, sums);
    a = sums.total();
    return size;
  }

  // Adds w_g n_g n_g^T of n faces, given by the coordinates of their normals, to the sums: face i
  // to lane i mod lanes. The loop is compiled twice, for AVX and for SSE2, and picked as the
  // search's tests are (vector_instructions_begin.h); both add the same products in the same order.
  template <typename Weight>
  static void add_faces(const Eigen::Vector3d& n_f, const Weight& weight, const double* x, const double* y,
                        const double* z, std::size_t n, Weighted_sums& sums)
  {
#ifdef CGAL_DEVELOPABLE_APPROXIMATION_AVX_TARGET
    if(has_avx())
      return add_faces_avx(n_f, weight, x, y, z, n, sums);
#endif
    add_faces_in_lanes(n_f, weight, x, y, z, n, sums);
  }

#ifdef CGAL_DEVELOPABLE_APPROXIMATION_AVX_TARGET
  template <typename Weight>
  CGAL_DEVELOPABLE_APPROXIMATION_AVX_TARGET static void
  add_faces_avx(const Eigen::Vector3d& n_f, const Weight& weight, const double* x, const double* y, const double* z,
                std::size_t n, Weighted_sums& sums)
  {
    add_faces_in_lanes(n_f, weight, x, y, z, n, sums);
  }
#endif

  // One pass, with the weight inlined, so the compiler keeps the lanes in vector registers.
  template <typename Weight>
  CGAL_DEVELOPABLE_APPROXIMATION_ALWAYS_INLINE static void
  add_faces_in_lanes(const Eigen::Vector3d& n_f, const Weight& weight, const double* x, const double* y,
                     const double* z, std::size_t n, Weighted_sums& sums)
  {
    constexpr std::size_t lanes = Weighted_sums::lanes;
    double e[6][lanes];
    std::copy(&sums.entries[0][0], &sums.entries[0][0] + 6 * lanes, &e[0][0]);
    const double fx = n_f.x(), fy = n_f.y(), fz = n_f.z();
    auto add = [&](std::size_t i, std::size_t l) {
      // eq. 2: w_g = exp(-(angle(n_f, n_g) / (omega sigma))^2)
      const double w = weight((fx * x[i] + fy * y[i]) + fz * z[i]);
      const double wx = w * x[i], wy = w * y[i], wz = w * z[i];
      e[0][l] += wx * x[i];
      e[1][l] += wx * y[i];
      e[2][l] += wx * z[i];
      e[3][l] += wy * y[i];
      e[4][l] += wy * z[i];
      e[5][l] += wz * z[i];
    };
    std::size_t i = 0;
    for(; i + lanes <= n; i += lanes)
      for(std::size_t l = 0; l < lanes; ++l)
        add(i + l, l);
    for(std::size_t l = 0; i < n; ++i, ++l)
      add(i, l);
    std::copy(&e[0][0], &e[0][0] + 6 * lanes, &sums.entries[0][0]);
  }

  // The plane through the origin closest to the weighted normals is spanned by the two largest
  // eigenvectors of A_f; projecting n_f onto it removes the component along the smallest one, e.
  static Eigen::Vector3d project(const Eigen::Vector3d& n_f, const Eigen::Vector3d& e)
  {
    if(n_f.squaredNorm() == 0)
      return n_f;
    const Eigen::Vector3d projected = n_f - n_f.dot(e) * e;
    const double norm = projected.norm();
    // n_f carries weight 1 in A_f, so it is never the smallest eigenvector unless A_f is
    // isotropic; keep n_f then rather than normalising noise.
    return norm > 1e-12 ? Eigen::Vector3d(projected / norm) : n_f;
  }

  const Indexed_mesh& m_mesh;
  const Settings& m_settings;
  Neighborhood_search m_search;
  // Scratch lives as long as the run, so a thread allocates it once, not per iteration.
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

#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/vector_instructions_end.h>

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_GAUSS_IMAGE_THINNING_H
