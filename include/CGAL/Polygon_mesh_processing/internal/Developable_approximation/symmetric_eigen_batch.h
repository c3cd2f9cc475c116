// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The eigenvector of the smallest eigenvalue of symmetric 3x3 matrices, several matrices at a
// time, by cyclic Jacobi rotations: what the fit of the local step needs for every face.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_SYMMETRIC_EIGEN_BATCH_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_SYMMETRIC_EIGEN_BATCH_H

#include <CGAL/FPU.h> // CGAL_HAS_SSE2

#include <Eigen/Core>

#ifdef CGAL_HAS_SSE2
#include <emmintrin.h>
#endif

#include <array>
#include <cmath>
#include <cstddef>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_approximation {

// Why Jacobi: Eigen's SelfAdjointEigenSolver (tridiagonalisation, then implicit QR steps) is
// the whole normal fit; its closed form (computeDirect) put target normals up to 1e-3 rad off on
// nearly planar neighbourhoods. Jacobi rotations are backward stable like QR, and each rotation
// is the same few operations for every matrix, so `width` matrices go through them side by side,
// two per SSE2 instruction. Measured (bunny_small and bunny, sequential CPU time, 2026-12-16):
// about 250 ns per matrix, against 415 ns with the scalar lanes below (which GCC does not
// vectorise under CGAL's -frounding-math) and 615 ns with Eigen's solver; the fit is 2.5x
// faster than with Eigen's, which is 3 % (bunny) to 10 % (bunny_small) of a whole run.
//
// Every matrix gets the same fixed number of sweeps (three rotations each); one that has not then
// converged continues alone. So a matrix's result depends on the matrix only, never on which
// others share its batch, and the fit does not depend on how threads split the faces.
class Symmetric_eigen_batch
{
public:
  static constexpr std::size_t width = 8;
  static constexpr int fixed_sweeps = 3;
  static constexpr int max_sweeps = 50;

  typedef std::array<double, 6> Matrix; // xx, xy, xz, yy, yz, zz

  // Matrix i of the batch; unset lanes hold the zero matrix (no rotation).
  void set(std::size_t i, const Matrix& a)
  {
    m_lanes.d[0][i] = a[0];
    m_lanes.d[1][i] = a[3];
    m_lanes.d[2][i] = a[5];
    m_lanes.o[2][i] = a[1]; // (0, 1)
    m_lanes.o[1][i] = a[2]; // (0, 2)
    m_lanes.o[0][i] = a[4]; // (1, 2)
  }

  void clear() { m_lanes.clear(); }

  // Diagonalises every matrix of the batch.
  void solve()
  {
    for(int s = 0; s < fixed_sweeps; ++s)
      m_lanes.sweep();
    for(std::size_t i = 0; i < width; ++i)
      if(!m_lanes.converged(i))
        finish_alone(i);
  }

  // The unit eigenvector of the smallest eigenvalue of matrix i (the first in index order if
  // several are equal).
  Eigen::Vector3d smallest_eigenvector(std::size_t i) const
  {
    int m = 0;
    if(m_lanes.d[1][i] < m_lanes.d[m][i])
      m = 1;
    if(m_lanes.d[2][i] < m_lanes.d[m][i])
      m = 2;
    return Eigen::Vector3d(m_lanes.v[0][m][i], m_lanes.v[1][m][i], m_lanes.v[2][m][i]);
  }

private:
#ifdef CGAL_HAS_SSE2
  // Two doubles, with the operations a rotation needs; each is IEEE-exact per lane, as in
  // scalar code.
  struct Pack
  {
    static constexpr std::size_t size = 2;
    __m128d x;
    explicit Pack(__m128d v) : x(v) {}
    explicit Pack(double v) : x(_mm_set1_pd(v)) {}
    static Pack load(const double* p) { return Pack(_mm_loadu_pd(p)); }
    void store(double* p) const { _mm_storeu_pd(p, x); }
    Pack operator+(Pack b) const { return Pack(_mm_add_pd(x, b.x)); }
    Pack operator-(Pack b) const { return Pack(_mm_sub_pd(x, b.x)); }
    Pack operator*(Pack b) const { return Pack(_mm_mul_pd(x, b.x)); }
    Pack operator/(Pack b) const { return Pack(_mm_div_pd(x, b.x)); }
    Pack sqrt() const { return Pack(_mm_sqrt_pd(x)); }
    Pack abs() const { return Pack(_mm_andnot_pd(_mm_set1_pd(-0.), x)); }
    Pack times_sign_of(Pack b) const { return Pack(_mm_xor_pd(x, _mm_and_pd(_mm_set1_pd(-0.), b.x))); }
    Pack one_if_zero() const
    {
      const __m128d zero = _mm_cmpeq_pd(x, _mm_setzero_pd());
      return Pack(_mm_or_pd(_mm_andnot_pd(zero, x), _mm_and_pd(zero, _mm_set1_pd(1.))));
    }
  };
#else
  struct Pack
  {
    static constexpr std::size_t size = 1;
    double x;
    explicit Pack(double v) : x(v) {}
    static Pack load(const double* p) { return Pack(*p); }
    void store(double* p) const { *p = x; }
    Pack operator+(Pack b) const { return Pack(x + b.x); }
    Pack operator-(Pack b) const { return Pack(x - b.x); }
    Pack operator*(Pack b) const { return Pack(x * b.x); }
    Pack operator/(Pack b) const { return Pack(x / b.x); }
    Pack sqrt() const { return Pack(std::sqrt(x)); }
    Pack abs() const { return Pack(std::abs(x)); }
    Pack times_sign_of(Pack b) const { return Pack(std::signbit(b.x) ? -x : x); }
    Pack one_if_zero() const { return Pack(x == 0 ? 1. : x); }
  };
#endif

  // W matrices in structure-of-arrays form: the diagonal, the off-diagonal entries (o[r] is
  // a_pq for {p, q, r} = {0, 1, 2}) and the accumulated rotations (v[k][j] is coordinate k of
  // eigenvector j).
  template <std::size_t W>
  struct Lanes
  {
    double d[3][W];
    double o[3][W];
    double v[3][3][W];

    void clear()
    {
      for(int k = 0; k < 3; ++k)
        for(std::size_t i = 0; i < W; ++i)
        {
          d[k][i] = o[k][i] = 0;
          for(int j = 0; j < 3; ++j)
            v[k][j][i] = k == j ? 1. : 0.;
        }
    }

    void sweep()
    {
      rotate<0, 1>();
      rotate<0, 2>();
      rotate<1, 2>();
    }

    // Converged when the off-diagonal part is below rounding of the diagonal.
    bool converged(std::size_t i) const
    {
      const double off = o[0][i] * o[0][i] + o[1][i] * o[1][i] + o[2][i] * o[2][i];
      const double diagonal = d[0][i] * d[0][i] + d[1][i] * d[1][i] + d[2][i] * d[2][i];
      return !(off > 1e-36 * diagonal);
    }

    // The rotation in the (p, q) plane that zeroes a_pq (Golub and Van Loan, Algorithm 8.5.1:
    // t = tan of the angle, the smaller root, so the rotation is at most 45 degrees).
    template <int p, int q>
    void rotate()
    {
      constexpr int r = 3 - p - q;
      for(std::size_t i = 0; i < W; i += Pack::size)
      {
        const Pack a = Pack::load(&o[r][i]);
        const Pack dd = Pack::load(&d[q][i]) - Pack::load(&d[p][i]);
        // t = sign(dd) 2 a / (|dd| + sqrt(dd^2 + 4 a^2)); 0 when a = dd = 0.
        const Pack root = dd.abs() + (dd * dd + Pack(4.) * a * a).sqrt();
        const Pack t = (Pack(2.) * a).times_sign_of(dd) / root.one_if_zero();
        const Pack c = Pack(1.) / (Pack(1.) + t * t).sqrt();
        const Pack s = t * c;
        const Pack ta = t * a;
        (Pack::load(&d[p][i]) - ta).store(&d[p][i]);
        (Pack::load(&d[q][i]) + ta).store(&d[q][i]);
        Pack(0.).store(&o[r][i]);
        const Pack x = Pack::load(&o[q][i]), y = Pack::load(&o[p][i]); // a_rp, a_rq
        (c * x - s * y).store(&o[q][i]);
        (s * x + c * y).store(&o[p][i]);
        for(int k = 0; k < 3; ++k)
        {
          const Pack vp = Pack::load(&v[k][p][i]), vq = Pack::load(&v[k][q][i]);
          (c * vp - s * vq).store(&v[k][p][i]);
          (s * vp + c * vq).store(&v[k][q][i]);
        }
      }
    }
  };

  static_assert(width % Pack::size == 0, "a batch is whole packs");

  // Continues matrix i by itself (in lane 0 of a one-pack batch whose other lanes hold zeros).
  void finish_alone(std::size_t i)
  {
    Lanes<Pack::size> one;
    one.clear();
    for(int k = 0; k < 3; ++k)
    {
      one.d[k][0] = m_lanes.d[k][i];
      one.o[k][0] = m_lanes.o[k][i];
      for(int j = 0; j < 3; ++j)
        one.v[k][j][0] = m_lanes.v[k][j][i];
    }
    for(int s = fixed_sweeps; s < max_sweeps && !one.converged(0); ++s)
      one.sweep();
    for(int k = 0; k < 3; ++k)
    {
      m_lanes.d[k][i] = one.d[k][0];
      m_lanes.o[k][i] = one.o[k][0];
      for(int j = 0; j < 3; ++j)
        m_lanes.v[k][j][i] = one.v[k][j][0];
    }
  }

  Lanes<width> m_lanes;
};

} // namespace Developable_approximation
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_SYMMETRIC_EIGEN_BATCH_H
