// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The default solver of the Poisson system: Eigen's SimplicialLDLT, with METIS's nested-dissection
// ordering where CGAL's METIS support is enabled (CGAL::METIS_support, which defines
// CGAL_METIS_ENABLED), else Eigen's approximate minimum degree ordering.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_DEFAULT_SOLVER_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_DEFAULT_SOLVER_H

#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Eigen_sparse_matrix.h>

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#ifdef CGAL_METIS_ENABLED
#include <metis.h>
#endif

#include <mutex>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_approximation {

#ifdef CGAL_METIS_ENABLED
// Serialises the calls to METIS (see Fill_reducing_ordering::nested_dissection()).
inline std::mutex& developable_metis_mutex()
{
  static std::mutex mutex;
  return mutex;
}
#endif

// The fill-reducing ordering of the default solver. The system (L + lambda_fair L^T L + ...)
// couples each vertex with its two rings. On it, METIS's nested dissection leaves 28 to 35 % fewer
// non-zeros in the factor than minimum degree and factors about twice as fast (the manual's
// Implementation History, DevApproxHistorySolver, gives the figures of the benchmark
// developable_approximation_setup); the back-substitutions of every iteration read fewer entries
// too. Only the order of the eliminations changes: the solution is the same up to rounding. METIS is
// deterministic (its default seed), so results do not depend on the run or the thread count, nor
// on other runs at the same time (its calls are serialised). Minimum degree serves tiny systems
// and any METIS error.
template <typename StorageIndex>
class Fill_reducing_ordering
{
public:
  typedef Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, StorageIndex> PermutationType;

  // `a` is the whole symmetric matrix (SimplicialLDLT passes both triangles); the result is the
  // inverse permutation, as Eigen's orderings return it.
  template <typename MatrixType>
  void operator()(const MatrixType& a, PermutationType& inverse_permutation) const
  {
#ifdef CGAL_METIS_ENABLED
    static_assert(sizeof(idx_t) == sizeof(StorageIndex), "METIS's idx_t must match the matrix's indices");
    if(a.cols() >= 64 && nested_dissection(a, inverse_permutation))
      return;
#endif
    Eigen::AMDOrdering<StorageIndex>()(a, inverse_permutation);
  }

private:
#ifdef CGAL_METIS_ENABLED
  // The graph of `a` without its diagonal, in METIS's compressed rows (a column-major symmetric
  // matrix: its columns are its rows).
  template <typename MatrixType>
  static bool nested_dissection(const MatrixType& a, PermutationType& inverse_permutation)
  {
    const StorageIndex n = static_cast<StorageIndex>(a.cols());
    std::vector<idx_t> offsets(std::size_t(n) + 1, 0), neighbors;
    neighbors.reserve(std::size_t(a.nonZeros()));
    for(StorageIndex j = 0; j < n; ++j)
    {
      for(typename MatrixType::InnerIterator it(a, j); it; ++it)
        if(it.index() != j)
          neighbors.push_back(static_cast<idx_t>(it.index()));
      offsets[std::size_t(j) + 1] = static_cast<idx_t>(neighbors.size());
    }
    if(neighbors.empty())
      return false;
    idx_t options[METIS_NOPTIONS];
    METIS_SetDefaultOptions(options);
    options[METIS_OPTION_NUMBERING] = 0;
    idx_t vertices = n;
    std::vector<idx_t> permutation(std::size_t(n), 0), inverse(std::size_t(n), 0);
    {
      // METIS draws from one random generator for the whole process, seeded at each call: two
      // calls at once (runs in two threads) would share its draws, and so order differently.
      const std::lock_guard<std::mutex> lock(developable_metis_mutex());
      if(METIS_NodeND(&vertices, offsets.data(), neighbors.data(), nullptr, options, permutation.data(),
                      inverse.data()) != METIS_OK)
        return false;
    }
    // METIS: row i of the permuted matrix is row permutation[i] of `a`; Eigen's orderings return
    // that map (as Eigen's MetisOrdering does).
    inverse_permutation.resize(n);
    for(StorageIndex i = 0; i < n; ++i)
      inverse_permutation.indices()(i) = static_cast<StorageIndex>(permutation[std::size_t(i)]);
    return true;
  }
#endif
};

typedef CGAL::Eigen_sparse_matrix<double>::EigenType Default_solver_matrix;
typedef CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<
  Default_solver_matrix, Eigen::Lower, Fill_reducing_ordering<Default_solver_matrix::StorageIndex> > >
  Default_solver;

} // namespace Developable_approximation
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_DEFAULT_SOLVER_H
