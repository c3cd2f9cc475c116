// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The pieces of a segmentation laid flat by unfold_developable_patches() and certified by the
// independent checker (flat_pieces_checker.h) from the output maps alone.

#ifndef DEVELOPABLE_TEST_CERTIFIED_PIECES_H
#define DEVELOPABLE_TEST_CERTIFIED_PIECES_H

#include "developable_test_checks.h"
#include "flat_pieces_checker.h"

#include <CGAL/Polygon_mesh_processing/unfold_developable_patches.h>

#include <CGAL/Surface_mesh.h>

#include <iostream>

namespace developable_test {

// Lays the patches of `m` flat and certifies them within the strain bound `epsilon`; returns the
// number of pieces.
template <typename Point, typename PatchMap, typename SeamMap>
std::size_t certify_pieces(CGAL::Surface_mesh<Point>& m, const PatchMap& patch, const SeamMap& seam, double epsilon)
{
  typedef typename CGAL::Kernel_traits<Point>::Kernel Kernel;
  auto uv = m.template add_property_map<typename CGAL::Surface_mesh<Point>::Halfedge_index, typename Kernel::Point_2>(
               "h:uv_check").first;
  const CGAL::Polygon_mesh_processing::Developable_patches_result flat = CGAL::Polygon_mesh_processing::unfold_developable_patches(
    m, patch, uv, CGAL::parameters::maximum_edge_strain(epsilon).edge_is_constrained_map(seam));
  DA_CHECK(bool(flat));
  const flat_pieces_checker::Flat_pieces_check check = flat_pieces_checker::check_flat_pieces(m, patch, seam, uv);
  std::cout << "  checker: " << check.summary() << "\n";
  DA_CHECK_MSG(check.within_strain_bound(epsilon), check.summary());
  m.remove_property_map(uv);
  return check.pieces.size();
}

} // namespace developable_test

#endif // DEVELOPABLE_TEST_CERTIFIED_PIECES_H
