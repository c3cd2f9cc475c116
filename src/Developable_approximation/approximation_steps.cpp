// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The compiled library CGAL::Developable_approximation_library: the steps of
// developable_approximation() (the orders of the indexed mesh, the flow with the default solver),
// compiled once here with external linkage instead of inline in every user's translation unit.

#define CGAL_DEVELOPABLE_APPROXIMATION_BUILDING_LIBRARY

#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/compiled_steps.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/indexed_mesh_order.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_approximation/default_flow.h>
