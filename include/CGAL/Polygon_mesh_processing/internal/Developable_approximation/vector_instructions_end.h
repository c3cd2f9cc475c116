// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Undefines the macros of vector_instructions_begin.h (no include guard, as CGAL/enable_warnings.h).

#undef CGAL_DEVELOPABLE_APPROXIMATION_AVX_TARGET
#undef CGAL_DEVELOPABLE_APPROXIMATION_AVX_AT_RUN_TIME
#undef CGAL_DEVELOPABLE_APPROXIMATION_ALWAYS_INLINE
