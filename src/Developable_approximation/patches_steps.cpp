// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The compiled library CGAL::Developable_approximation_library: the steps of
// segment_developable_patches() and unfold_developable_patches() (the segmentation, the layouts),
// compiled once here with external linkage instead of inline in every user's translation unit.

#define CGAL_DEVELOPABLE_APPROXIMATION_BUILDING_LIBRARY

#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/compiled_steps.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_patches/patch_steps.h>
