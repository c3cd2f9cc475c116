// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Which vector instructions the per-face loops of the local step may use: SSE2 where CGAL finds
// it, AVX where the processor has it. Always when the build enables AVX; else chosen at run time
// where the compiler can build one function for AVX (GCC and Clang on x86), by
// CGAL_DEVELOPABLE_APPROXIMATION_AVX_TARGET on that function and has_avx() at the call
// (true where the build enables AVX).
// Defining CGAL_DEVELOPABLE_APPROXIMATION_NO_AVX keeps SSE2 (the tests build both). No FMA: a
// fused multiply-add rounds once where the other paths round twice, so the paths would differ.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_VECTOR_INSTRUCTIONS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_VECTOR_INSTRUCTIONS_H

#include <CGAL/FPU.h> // CGAL_HAS_SSE2

#ifdef CGAL_HAS_SSE2
#include <emmintrin.h>
#if !defined(CGAL_DEVELOPABLE_APPROXIMATION_NO_AVX) && defined(__AVX__)
#include <immintrin.h>
#define CGAL_DEVELOPABLE_APPROXIMATION_AVX_TARGET
#elif !defined(CGAL_DEVELOPABLE_APPROXIMATION_NO_AVX) && defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#include <immintrin.h>
#define CGAL_DEVELOPABLE_APPROXIMATION_AVX_TARGET __attribute__((target("avx")))
#define CGAL_DEVELOPABLE_APPROXIMATION_AVX_AT_RUN_TIME
#endif
#endif

// A function that the AVX function calls must be inlined into it to be compiled for AVX.
#if defined(__GNUC__)
#define CGAL_DEVELOPABLE_APPROXIMATION_ALWAYS_INLINE inline __attribute__((always_inline))
#elif defined(_MSC_VER)
#define CGAL_DEVELOPABLE_APPROXIMATION_ALWAYS_INLINE __forceinline
#else
#define CGAL_DEVELOPABLE_APPROXIMATION_ALWAYS_INLINE inline
#endif

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_approximation {

#ifdef CGAL_DEVELOPABLE_APPROXIMATION_AVX_TARGET
// Whether the functions marked CGAL_DEVELOPABLE_APPROXIMATION_AVX_TARGET may run here.
inline bool has_avx()
{
#ifdef CGAL_DEVELOPABLE_APPROXIMATION_AVX_AT_RUN_TIME
  static const bool avx = __builtin_cpu_supports("avx");
  return avx;
#else
  return true; // the whole build is for AVX
#endif
}
#endif

} // namespace Developable_approximation
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_VECTOR_INSTRUCTIONS_H
