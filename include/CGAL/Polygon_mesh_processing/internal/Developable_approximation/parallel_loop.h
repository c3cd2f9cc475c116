// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A loop over an index range that runs in parallel with TBB when the concurrency tag asks for it.
// Bodies write to disjoint elements only, so the result never depends on the number of threads.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_PARALLEL_LOOP_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_PARALLEL_LOOP_H

#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

#include <cstddef>
#include <type_traits>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_approximation {

template <typename ConcurrencyTag>
constexpr bool runs_in_parallel()
{
#ifdef CGAL_LINKED_WITH_TBB
  return std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value;
#else
  return false;
#endif
}

// Calls body(begin, end) on consecutive chunks of [0, n) of about `grain` indices.
template <typename ConcurrencyTag, typename Body>
void parallel_loop(std::size_t n, std::size_t grain, const Body& body)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(runs_in_parallel<ConcurrencyTag>())
  {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain),
                      [&](const tbb::blocked_range<std::size_t>& range) { body(range.begin(), range.end()); });
    return;
  }
#endif
  (void)grain;
  body(std::size_t(0), n);
}

} // namespace Developable_approximation
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_PARALLEL_LOOP_H
