// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The vector instructions the per-face loops of the local step may use (see
// vector_instructions_begin.h): their intrinsics, and has_avx(), which says at run time whether
// the functions compiled for AVX may run.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_VECTOR_INSTRUCTIONS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_VECTOR_INSTRUCTIONS_H

#include <CGAL/FPU.h> // CGAL_HAS_SSE2

#ifdef CGAL_HAS_SSE2
#include <emmintrin.h>
#include <immintrin.h>
#endif

#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/vector_instructions_begin.h>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_approximation {

// Whether the functions marked CGAL_DEVELOPABLE_APPROXIMATION_AVX_TARGET may run here: true where
// the whole build is for AVX, the processor's answer where they are chosen at run time, false
// where there are none.
inline bool has_avx()
{
#if defined(CGAL_DEVELOPABLE_APPROXIMATION_AVX_AT_RUN_TIME)
  static const bool avx = __builtin_cpu_supports("avx");
  return avx;
#elif defined(CGAL_DEVELOPABLE_APPROXIMATION_AVX_TARGET)
  return true;
#else
  return false;
#endif
}

} // namespace Developable_approximation
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/vector_instructions_end.h>

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_VECTOR_INSTRUCTIONS_H
