// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The neighbourhood N_f of eq. 1 (paper, section 3.1): the faces connected to f through faces that
// share a vertex (or an edge) with each other, whose barycentre is within r of f's and whose
// normal is within omega of n_f.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_NEIGHBORHOOD_SEARCH_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_NEIGHBORHOOD_SEARCH_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/face_geometry.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/indexed_mesh.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/parallel_loop.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/face_block_graph.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/vector_instructions.h>

#include <CGAL/number_type_config.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/vector_instructions_begin.h>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_approximation {

// The search works on the blocks of the indexed mesh (at most 64 faces, consecutive indices) and
// on sets of faces as one bit mask per block:
// - Testing. The first time the search meets a block, it decides eq. 1 for all its faces at once:
//   from the block's bounds when they lie inside or outside both limits (bounding sphere and
//   normal cone, with a margin), else face by face, two faces per vector instruction, into a mask.
// - Flooding. Within a block, the faces reached so far grow through the precomputed neighbour
//   masks of the Block_graph (a few word operations per face); the newly reached faces that have
//   neighbours in other blocks then pass on the faces they reach there.
// Every face is tested at most once per seed and no per-face mark is written. With the sums of
// Gauss_image_thinning, this made the neighbourhood collection 2.3x faster than stepping face by
// face (bunny, paper defaults, 2 threads: 0.037 against 0.086 s per iteration). The sets are the
// same: the tests compare them face by face with a plain breadth-first search.
class Neighborhood_search
{
public:
  // Which faces are in N_f: for each block looked at, in the order of the search, the mask of its
  // faces in N_f (possibly empty).
  struct Block_state
  {
    std::uint32_t mark = 0;   // the seed that last looked at the block
    Face_mask passing = 0;    // its faces that pass eq. 1
    Face_mask reached = 0;    // its faces in N_f found so far
    Face_mask pending = 0;    // reached faces whose neighbours are still to visit
  };

  // Per-thread state of the search. Blocks are marked with the seed's number, so nothing is
  // cleared between seeds.
  struct Scratch
  {
    explicit Scratch(const Indexed_mesh& m)
      : states(m.number_of_blocks()), touched(m.number_of_blocks()), worklist(m.faces.size() + 2)
    {}
    std::vector<Block_state> states;
    // The blocks looked at, in order: N_f is their reached faces. Sized for everything, so a
    // push need not check.
    std::vector<Index> touched;
    std::size_t number_of_touched = 0;
    // Blocks with pending faces; a block is pushed when its pending set becomes non-empty, which
    // adds a reached face, so there are at most as many pushes as faces (plus the seed's), and one
    // more slot for the branch-free push, which writes before it decides.
    std::vector<Index> worklist;
    std::uint32_t seed_mark = 0;

    void next_seed()
    {
      if(++seed_mark == 0) // wrapped around: forget all marks
      {
        for(Block_state& state : states)
          state.mark = 0;
        seed_mark = 1;
      }
      number_of_touched = 0;
    }

    // Calls visit(block, mask of its faces in N_f) for each block with faces in N_f, in the order
    // of the search.
    template <typename Visit>
    void for_each_block(const Visit& visit) const
    {
      for(std::size_t t = 0; t < number_of_touched; ++t)
        if(states[touched[t]].reached)
          visit(touched[t], states[touched[t]].reached);
    }
  };

  Neighborhood_search(const Indexed_mesh& mesh, double radius)
    : m_mesh(mesh), m_graph(mesh), m_radius(radius), m_bounds(mesh.number_of_blocks()),
      m_coordinates(6 * mesh.faces.size())
  {}

  // Takes the iterate `g` and the cone angle for the searches that follow: copies the normals and
  // barycentres into arrays and bounds every block.
  template <typename ConcurrencyTag>
  void prepare(const Face_geometry& g, double cone_angle)
  {
    const double r = m_radius;
    const double margin = 1e-9;
    m_squared_radius = r * r;
    m_cos_cone_angle = std::cos(cone_angle);
    parallel_loop<ConcurrencyTag>(m_bounds.size(), 256, [&](std::size_t begin, std::size_t end) {
      for(std::size_t p = begin; p < end; ++p)
      {
        const Index first = m_mesh.block_offsets[p], last = m_mesh.block_offsets[p + 1];
        Block_bounds& b = m_bounds[p];
        Eigen::Vector3d center = Eigen::Vector3d::Zero(), axis = Eigen::Vector3d::Zero();
        bool degenerate = false;
        for(Index f = first; f != last; ++f)
        {
          const Eigen::Vector3d& n = g.samples[f].normal;
          const Eigen::Vector3d& c = g.samples[f].barycenter;
          for(int k = 0; k < 3; ++k)
          {
            m_coordinates[6 * first + k * (last - first) + (f - first)] = c[k];
            m_coordinates[6 * first + (3 + k) * (last - first) + (f - first)] = n[k];
          }
          center += c;
          axis += n;
          degenerate = degenerate || n.squaredNorm() == 0;
        }
        center /= double(last - first);
        const double axis_length = axis.norm();
        double rho = 0, cos_beta = 1;
        if(axis_length > 0)
          axis /= axis_length;
        for(Index f = first; f != last; ++f)
        {
          rho = (std::max)(rho, (g.samples[f].barycenter - center).norm());
          cos_beta = (std::min)(cos_beta, axis.dot(g.samples[f].normal));
        }
        if(axis_length == 0)
          cos_beta = -1;
        // With c and rho the centre and radius of a sphere around the barycentres, a and beta the
        // axis and half-angle of a cone around the normals, every face passes eq. 1 for the seed f
        // if |c - b_f| <= r - rho and angle(n_f, a) <= omega - beta (triangle inequalities), and
        // every face fails it if |c - b_f| > r + rho or angle(n_f, a) > omega + beta. The margin
        // of 1e-9 keeps these decisions equal to the face-by-face tests despite rounding.
        const double beta = std::acos((std::max)(-1., (std::min)(1., cos_beta))) + margin;
        const double inside = r * (1 - margin) - rho * (1 + margin);
        const double outside = r * (1 + margin) + rho * (1 + margin);
        b.center = center;
        b.axis = axis;
        b.inside_squared_distance = inside > 0 && !degenerate ? inside * inside : -1;
        b.outside_squared_distance = outside * outside;
        b.inside_cosine = beta < cone_angle && !degenerate ? std::cos(cone_angle - beta) + margin : 2;
        b.outside_cosine = cone_angle + beta < CGAL_PI ? std::cos(cone_angle + beta) - margin : -2;
      }
    });
  }

  // Finds N_f of `seed` (whose normal is not zero) into the scratch.
  void search(std::size_t seed, const Face_geometry& g, Scratch& s) const
  {
    const Eigen::Vector3d n_f = g.samples[seed].normal;
    const Eigen::Vector3d b_f = g.samples[seed].barycenter;
    s.next_seed();
    const std::uint32_t seed_mark = s.seed_mark;
    Block_state* states = s.states.data();
    Index* touched = s.touched.data();
    Index* worklist = s.worklist.data();
    std::size_t number_of_touched = 0, top = 0;

    auto look_at = [&](Index p) {
      Block_state& state = states[p];
      state.mark = seed_mark;
      state.reached = 0;
      state.pending = 0;
      touched[number_of_touched++] = p;
      const Block_bounds& b = m_bounds[p];
      const double d2 = (b.center - b_f).squaredNorm();
      const double c = n_f.dot(b.axis);
      const Index first = m_mesh.block_offsets[p], size = m_mesh.block_offsets[p + 1] - first;
      if(d2 <= b.inside_squared_distance && c >= b.inside_cosine)
        state.passing = all_faces_mask(size);
      else if(d2 > b.outside_squared_distance || c < b.outside_cosine)
        state.passing = 0;
      else
        state.passing = test_faces(first, size, n_f, b_f);
    };

    // The seed passes eq. 1 by definition (even if rounding says n_f . n_f < cos omega).
    const Index seed_block = m_mesh.block_of[seed];
    const Face_mask seed_bit = Face_mask(1) << (seed - m_mesh.block_offsets[seed_block]);
    look_at(seed_block);
    states[seed_block].passing |= seed_bit;
    states[seed_block].reached = states[seed_block].pending = seed_bit;
    worklist[top++] = seed_block;

    const Face_mask* inner = m_graph.inner.data();
    const Index* outer_offsets = m_graph.outer_offsets.data();
    const Block_graph::Neighbors_in_block* outer = m_graph.outer.data();
    while(top > 0)
    {
      const Index p = worklist[--top];
      Block_state& state = states[p];
      const Index first = m_mesh.block_offsets[p];
      const Face_mask pass = state.passing;
      const Face_mask expanded = state.reached & ~state.pending; // already passed their faces on
      Face_mask frontier = state.pending, in = state.reached;
      state.pending = 0;
      const Face_mask all = all_faces_mask(m_mesh.block_offsets[p + 1] - first);
      if(pass == all) // a connected block: all of it is reached
        in = all;
      else
        // Grow ring by ring: the neighbour masks of a ring are loaded independently of each
        // other, where growing face by face would wait for each load to choose the next face.
        while(frontier)
        {
          Face_mask ring = 0;
          for(; frontier; frontier &= frontier - 1)
            ring |= inner[first + lowest_face(frontier)];
          frontier = ring & pass & ~in;
          in |= frontier;
        }
      state.reached = in;
      // The faces reached in other blocks through the new faces.
      auto reach = [&](const Block_graph::Neighbors_in_block& next) {
        Block_state& there = states[next.block];
        if(there.mark != seed_mark)
          look_at(next.block);
        // Branch-free: whether faces are added is hard to predict.
        const Face_mask added = next.faces & there.passing & ~there.reached;
        worklist[top] = next.block;
        top += std::size_t((added != 0) & (there.pending == 0));
        there.reached |= added;
        there.pending |= added;
      };
      const Face_mask leaving = in & ~expanded & m_graph.has_outer[p];
      if(leaving == m_graph.has_outer[p])
        for(Index k = m_graph.block_outer_offsets[p]; k != m_graph.block_outer_offsets[p + 1]; ++k)
          reach(m_graph.block_outer[k]);
      else
        for(Face_mask faces = leaving; faces; faces &= faces - 1)
        {
          const Index f = first + lowest_face(faces);
          for(Index k = outer_offsets[f]; k != outer_offsets[f + 1]; ++k)
            reach(outer[k]);
        }
    }
    s.number_of_touched = number_of_touched;
  }

  // Coordinate k (0, 1, 2 for x, y, z) of the normals of the iterate in the block that starts at
  // face `first` and has `size` faces, as `size` consecutive values.
  const double* normal_coordinates(Index first, Index size, int k) const
  {
    return m_coordinates.data() + 6 * first + (3 + k) * size;
  }

private:
  struct Block_bounds
  {
    Eigen::Vector3d center;
    Eigen::Vector3d axis;
    double inside_squared_distance;  // < 0: never inside
    double outside_squared_distance;
    double inside_cosine;  // > 1: never inside
    double outside_cosine; // < -1: never outside
  };

  // eq. 1 for each face of a block, branch-free (whether a face passes is hard to predict), two
  // faces per SSE2 instruction, four per AVX instruction (vector_instructions_begin.h). Measured
  // against each other (bunny_small and bunny, sequential CPU time, 2026-12-16): SSE2 makes the
  // whole run 1.06-1.24x faster than the plain C++ loop (test_remaining_faces() for every face),
  // which GCC 12 does not vectorise, even rewritten as a loop of flags and a loop of bits; AVX
  // makes it 1.10-1.13x faster than SSE2. A degenerate face (zero normal) fails the cone test for
  // omega < 90 degrees and is excluded explicitly for wider cones. Every path computes the same
  // sums in the same order, so the masks do not depend on the instructions used.
  Face_mask test_faces(Index first, Index size, const Eigen::Vector3d& n_f, const Eigen::Vector3d& b_f) const
  {
    const double* bx = m_coordinates.data() + 6 * first;
#ifdef CGAL_DEVELOPABLE_APPROXIMATION_AVX_TARGET
    Face_mask in = has_avx() ? test_faces_avx(bx, size, n_f, b_f) : test_faces_sse2(bx, size, n_f, b_f);
#else
    Face_mask in = test_faces_sse2(bx, size, n_f, b_f);
#endif
    if(m_cos_cone_angle <= 0) // a zero normal passes the cone test only then
    {
      const double *nx = bx + 3 * size, *ny = nx + size, *nz = ny + size;
      for(Index i = 0; i < size; ++i)
        if(nx[i] == 0 && ny[i] == 0 && nz[i] == 0)
          in &= ~(Face_mask(1) << i);
    }
    return in;
  }

  // Faces from i on, one at a time.
  Face_mask test_remaining_faces(const double* bx, Index i, Index size, const Eigen::Vector3d& n_f,
                                 const Eigen::Vector3d& b_f, Face_mask in) const
  {
    const double *by = bx + size, *bz = by + size, *nx = bz + size, *ny = nx + size, *nz = ny + size;
    for(; i < size; ++i)
    {
      const double dx = bx[i] - b_f.x(), dy = by[i] - b_f.y(), dz = bz[i] - b_f.z();
      const double d2 = (dx * dx + dy * dy) + dz * dz;
      const double dot = (n_f.x() * nx[i] + n_f.y() * ny[i]) + n_f.z() * nz[i];
      in |= Face_mask((d2 <= m_squared_radius) & (dot >= m_cos_cone_angle)) << i;
    }
    return in;
  }

  Face_mask test_faces_sse2(const double* bx, Index size, const Eigen::Vector3d& n_f, const Eigen::Vector3d& b_f) const
  {
    Face_mask in = 0;
    Index i = 0;
#ifdef CGAL_HAS_SSE2
    const double *by = bx + size, *bz = by + size, *nx = bz + size, *ny = nx + size, *nz = ny + size;
    const __m128d fx = _mm_set1_pd(b_f.x()), fy = _mm_set1_pd(b_f.y()), fz = _mm_set1_pd(b_f.z());
    const __m128d gx = _mm_set1_pd(n_f.x()), gy = _mm_set1_pd(n_f.y()), gz = _mm_set1_pd(n_f.z());
    const __m128d r2 = _mm_set1_pd(m_squared_radius), cosine = _mm_set1_pd(m_cos_cone_angle);
    for(; i + 2 <= size; i += 2)
    {
      const __m128d dx = _mm_sub_pd(_mm_loadu_pd(bx + i), fx);
      const __m128d dy = _mm_sub_pd(_mm_loadu_pd(by + i), fy);
      const __m128d dz = _mm_sub_pd(_mm_loadu_pd(bz + i), fz);
      const __m128d d2 = _mm_add_pd(_mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy)), _mm_mul_pd(dz, dz));
      const __m128d dot = _mm_add_pd(_mm_add_pd(_mm_mul_pd(gx, _mm_loadu_pd(nx + i)), _mm_mul_pd(gy, _mm_loadu_pd(ny + i))),
                                     _mm_mul_pd(gz, _mm_loadu_pd(nz + i)));
      const __m128d pass = _mm_and_pd(_mm_cmple_pd(d2, r2), _mm_cmpge_pd(dot, cosine));
      in |= Face_mask(_mm_movemask_pd(pass)) << i;
    }
#endif
    return test_remaining_faces(bx, i, size, n_f, b_f, in);
  }

#ifdef CGAL_DEVELOPABLE_APPROXIMATION_AVX_TARGET
  // Without FMA (which would round differently from the other paths): AVX only.
  CGAL_DEVELOPABLE_APPROXIMATION_AVX_TARGET
  Face_mask test_faces_avx(const double* bx, Index size, const Eigen::Vector3d& n_f, const Eigen::Vector3d& b_f) const
  {
    const double *by = bx + size, *bz = by + size, *nx = bz + size, *ny = nx + size, *nz = ny + size;
    const __m256d fx = _mm256_set1_pd(b_f.x()), fy = _mm256_set1_pd(b_f.y()), fz = _mm256_set1_pd(b_f.z());
    const __m256d gx = _mm256_set1_pd(n_f.x()), gy = _mm256_set1_pd(n_f.y()), gz = _mm256_set1_pd(n_f.z());
    const __m256d r2 = _mm256_set1_pd(m_squared_radius), cosine = _mm256_set1_pd(m_cos_cone_angle);
    Face_mask in = 0;
    Index i = 0;
    for(; i + 4 <= size; i += 4)
    {
      const __m256d dx = _mm256_sub_pd(_mm256_loadu_pd(bx + i), fx);
      const __m256d dy = _mm256_sub_pd(_mm256_loadu_pd(by + i), fy);
      const __m256d dz = _mm256_sub_pd(_mm256_loadu_pd(bz + i), fz);
      const __m256d d2 =
        _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)), _mm256_mul_pd(dz, dz));
      const __m256d dot = _mm256_add_pd(
        _mm256_add_pd(_mm256_mul_pd(gx, _mm256_loadu_pd(nx + i)), _mm256_mul_pd(gy, _mm256_loadu_pd(ny + i))),
        _mm256_mul_pd(gz, _mm256_loadu_pd(nz + i)));
      const __m256d pass = _mm256_and_pd(_mm256_cmp_pd(d2, r2, _CMP_LE_OQ), _mm256_cmp_pd(dot, cosine, _CMP_GE_OQ));
      in |= Face_mask(_mm256_movemask_pd(pass)) << i;
    }
    return test_remaining_faces(bx, i, size, n_f, b_f, in);
  }
#endif

  const Indexed_mesh& m_mesh;
  Block_graph m_graph;
  double m_radius;
  double m_squared_radius = 0;
  double m_cos_cone_angle = 1;
  std::vector<Block_bounds> m_bounds;  // of the current iterate
  // Per block starting at face `first` with `size` faces: barycentre x, y, z, then normal x, y,
  // z, each as `size` consecutive values from 6 * first on.
  std::vector<double> m_coordinates;
};

} // namespace Developable_approximation
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/vector_instructions_end.h>

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_NEIGHBORHOOD_SEARCH_H
