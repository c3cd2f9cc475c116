// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Undefines the macro of compiled_linkage_begin.h (no include guard, as CGAL/enable_warnings.h).

#undef CGAL_DEVELOPABLE_APPROXIMATION_COMPILED_STEP
