// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Defines the macros by which the per-face loops of the local step pick their vector
// instructions; vector_instructions_end.h undefines them. A header that uses them includes this
// one after its own includes and the other one at its end, so that none stays defined in a user's
// translation unit (hence no include guard, as CGAL/disable_warnings.h).
//
// SSE2 where CGAL finds it, AVX where the processor has it. Always when the build enables AVX;
// else chosen at run time where the compiler can build one function for AVX (GCC and Clang on
// x86): CGAL_DEVELOPABLE_APPROXIMATION_AVX_TARGET marks that function and has_avx()
// (vector_instructions.h) decides at the call. A user who defines
// CGAL_DEVELOPABLE_APPROXIMATION_NO_AVX keeps SSE2 (the tests build both). No FMA: a fused
// multiply-add rounds once where the other paths round twice, so the paths would differ.

#include <CGAL/FPU.h> // CGAL_HAS_SSE2

#ifdef CGAL_HAS_SSE2
#if !defined(CGAL_DEVELOPABLE_APPROXIMATION_NO_AVX) && defined(__AVX__)
#define CGAL_DEVELOPABLE_APPROXIMATION_AVX_TARGET
#elif !defined(CGAL_DEVELOPABLE_APPROXIMATION_NO_AVX) && defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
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
