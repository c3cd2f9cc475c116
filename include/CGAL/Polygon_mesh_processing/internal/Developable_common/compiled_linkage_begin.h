// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The linkage of the package's compiled steps (the functions that the compiled library
// CGAL::Developable_approximation_library holds): inline in a header-only translation unit, and
// external in the library's own sources, which define CGAL_DEVELOPABLE_APPROXIMATION_BUILDING_LIBRARY.
// A header that defines such steps includes this after its own includes and
// compiled_linkage_end.h at its end, so that the macro does not stay defined in a user's
// translation unit (hence no include guard, as CGAL/disable_warnings.h).

#ifdef CGAL_DEVELOPABLE_APPROXIMATION_BUILDING_LIBRARY
#define CGAL_DEVELOPABLE_APPROXIMATION_COMPILED_STEP
#else
#define CGAL_DEVELOPABLE_APPROXIMATION_COMPILED_STEP inline
#endif
