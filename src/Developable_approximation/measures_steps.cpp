// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The compiled library CGAL::Developable_approximation_library: the steps of
// write_developability_picture() (the panels drawn and the file written), compiled once here with
// external linkage instead of inline in every user's translation unit.

#define CGAL_DEVELOPABLE_APPROXIMATION_BUILDING_LIBRARY

#include <CGAL/Polygon_mesh_processing/internal/Developability_measures/picture_compiled_steps.h>
#include <CGAL/Polygon_mesh_processing/internal/Developability_measures/picture_steps.h>
