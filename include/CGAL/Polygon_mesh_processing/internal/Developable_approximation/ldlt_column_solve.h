// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Back-substitution with Eigen's SimplicialLDLT factorisation for several right-hand sides in one
// pass over the factor: the global step solves for x, y and z with the same matrix.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_LDLT_COLUMN_SOLVE_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_LDLT_COLUMN_SOLVE_H

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <array>
#include <type_traits>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_approximation {

// Eigen's solve() takes the columns of a right-hand side one after the other, so each column
// reads all of L twice (forward and backward); the sparse loads, not the flops, are its cost.
// This reads L once for C columns stored side by side. It performs Eigen's operations in
// Eigen's order (SimplicialCholeskyBase::_solve_impl and the sparse triangular solvers), so the
// solution is the same to the last bit.
//
// `b` and `x` are C arrays of the system's size; `work` is resized to C times it.
template <std::size_t C, typename MatrixType, int UpLo, typename Ordering>
bool solve_columns(const Eigen::SimplicialLDLT<MatrixType, UpLo, Ordering>& ldlt,
                   const std::array<const double*, C>& b, const std::array<double*, C>& x,
                   std::vector<double>& work)
{
  if(ldlt.info() != Eigen::Success)
    return false;
  typedef typename Eigen::SimplicialLDLT<MatrixType, UpLo, Ordering>::MatrixL::NestedExpression Factor;
  typedef typename std::decay<Factor>::type Factor_matrix;
  typedef typename Factor_matrix::StorageIndex Storage_index;
  const Factor_matrix& l = ldlt.matrixL().nestedExpression();
  const auto& d = ldlt.vectorD();
  const auto& p = ldlt.permutationP();
  const auto& p_inverse = ldlt.permutationPinv();
  const Eigen::Index n = l.rows();
  work.resize(std::size_t(n) * C);
  double* w = work.data();

  // Column j of L: rows[k], values[k] for k in [begin(j), end(j)), strictly below the diagonal
  // once a stored diagonal entry is skipped (the unit diagonal is implicit).
  const Storage_index* outer = l.outerIndexPtr();
  const Storage_index* counts = l.innerNonZeroPtr(); // null when compressed
  const Storage_index* rows = l.innerIndexPtr();
  const double* values = l.valuePtr();
  auto begin = [&](Eigen::Index j) {
    Storage_index k = outer[j];
    const Storage_index e = counts ? outer[j] + counts[j] : outer[j + 1];
    while(k != e && rows[k] <= j)
      ++k;
    return k;
  };
  auto end = [&](Eigen::Index j) { return counts ? outer[j] + counts[j] : outer[j + 1]; };

  // Row P(i) of P b is row i of b.
  for(Eigen::Index i = 0; i < n; ++i)
  {
    const Eigen::Index to = p.size() > 0 ? p.indices()[i] : i;
    for(std::size_t c = 0; c < C; ++c)
      w[C * to + c] = b[c][i];
  }
  // L y = P b, by columns.
  for(Eigen::Index j = 0; j < n; ++j)
  {
    double wj[C];
    for(std::size_t c = 0; c < C; ++c)
      wj[c] = w[C * j + c];
    for(Storage_index k = begin(j), e = end(j); k != e; ++k)
    {
      double* wi = w + C * std::size_t(rows[k]);
      const double v = values[k];
      for(std::size_t c = 0; c < C; ++c)
        wi[c] -= wj[c] * v;
    }
  }
  for(Eigen::Index j = 0; j < n; ++j)
  {
    const double inverse = 1. / d[j];
    for(std::size_t c = 0; c < C; ++c)
      w[C * j + c] = inverse * w[C * j + c];
  }
  // L^T z = y: row j of L^T is column j of L.
  for(Eigen::Index j = n - 1; j >= 0; --j)
  {
    double sum[C];
    for(std::size_t c = 0; c < C; ++c)
      sum[c] = w[C * j + c];
    for(Storage_index k = begin(j), e = end(j); k != e; ++k)
    {
      const double* wi = w + C * std::size_t(rows[k]);
      const double v = values[k];
      for(std::size_t c = 0; c < C; ++c)
        sum[c] -= v * wi[c];
    }
    for(std::size_t c = 0; c < C; ++c)
      w[C * j + c] = sum[c];
  }
  for(Eigen::Index i = 0; i < n; ++i)
  {
    const Eigen::Index to = p_inverse.size() > 0 ? p_inverse.indices()[i] : i;
    for(std::size_t c = 0; c < C; ++c)
      x[c][to] = w[C * i + c];
  }
  return true;
}

} // namespace Developable_approximation
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_LDLT_COLUMN_SOLVE_H
