// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Whether two simple polygons share a point, decided by CGAL's predicates alone (exact with an
// exact-predicates kernel): an edge of one crosses or touches an edge of the other, or one lies
// inside the other. The tests check nested pieces and placed texts with it, independently of the
// package's own tests.

#ifndef DEVELOPABLE_TEST_POLYGONS_MEET_H
#define DEVELOPABLE_TEST_POLYGONS_MEET_H

#include <CGAL/Polygon_2.h>

namespace developable_test {

template <typename K>
bool polygons_meet(const CGAL::Polygon_2<K>& a, const CGAL::Polygon_2<K>& b)
{
  if(!CGAL::do_overlap(a.bbox(), b.bbox()))
    return false;
  for(auto e = a.edges_begin(); e != a.edges_end(); ++e)
    for(auto f = b.edges_begin(); f != b.edges_end(); ++f)
      if(CGAL::do_intersect(*e, *f))
        return true;
  return a.bounded_side(b[0]) != CGAL::ON_UNBOUNDED_SIDE || b.bounded_side(a[0]) != CGAL::ON_UNBOUNDED_SIDE;
}

} // namespace developable_test

#endif // DEVELOPABLE_TEST_POLYGONS_MEET_H
