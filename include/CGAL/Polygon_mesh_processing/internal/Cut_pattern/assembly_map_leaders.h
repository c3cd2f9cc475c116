// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The numbers of the pieces too small, on every view, for their number to fit on them
// (assembly_map_labels.h): written beside the model, on the view that shows most of the piece,
// with a thin line from the number to the piece (to the sample of its largest visible part
// nearest to that part's centroid), as technical drawings call out small parts. The number goes
// on the white around the model: the nearest place, on rings 4 to 40 mm around the piece, tried
// first in the direction away from the view's centre, where its box lies on no face, inside the
// view, clear of the other numbers and lines, and where the line crosses no other number.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_ASSEMBLY_MAP_LEADERS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_ASSEMBLY_MAP_LEADERS_H

#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/assembly_map_labels.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/view_raster.h>

#include <CGAL/number_type_config.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Cut_pattern {

using Developable_common::View_raster;

// Whether the segment from (u0, v0) to (u1, v1) meets the box of `label` (sampled every 0.2 mm).
inline bool segment_meets_box(double u0, double v0, double u1, double v1, const Map_label& label)
{
  const double length = std::hypot(u1 - u0, v1 - v0);
  const int steps = (std::max)(1, int(length / 0.2));
  for(int k = 0; k <= steps; ++k)
  {
    const double t = double(k) / steps;
    if(std::abs(u0 + t * (u1 - u0) - label.u) < label.half_width &&
       std::abs(v0 + t * (v1 - v0) - label.v) < label.half_height)
      return true;
  }
  return false;
}

// Places `number`, of `patch`, beside the model of the view of `r`, joined to its anchor (see
// above), inside [left, right] x [top, bottom] and clear of `placed`, to which it is added.
// Returns false if there is no such place.
inline bool place_leader_label(const View_raster& r, const Piece_visibility& seen, std::size_t patch,
                               std::size_t number, double left, double top, double right, double bottom,
                               std::vector<Map_label>& placed)
{
  const std::size_t a = seen.anchor[patch];
  const double au = r.u_of(int(a % std::size_t(r.width))), av = r.v_of(int(a / std::size_t(r.width)));
  Map_label label = label_box(patch, number, smallest_label_font);
  label.leader = true;
  label.anchor_u = au;
  label.anchor_v = av;
  const double outward = std::atan2(av - 0.5 * (top + bottom), au - 0.5 * (left + right));
  const int directions = 32;
  for(double radius = 4; radius <= 40; radius += 1.5)
    for(int k = 0; k < directions; ++k)
    {
      // 0, +1, -1, +2, -2, ... steps from the outward direction.
      const int step = k % 2 == 0 ? k / 2 : -(k + 1) / 2;
      const double angle = outward + 2 * CGAL_PI * step / directions;
      label.u = au + radius * std::cos(angle);
      label.v = av + radius * std::sin(angle);
      if(label.u - label.half_width < left || label.u + label.half_width > right || label.v - label.half_height < top ||
         label.v + label.half_height > bottom)
        continue;
      if(std::any_of(placed.begin(), placed.end(), [&](const Map_label& other) { return boxes_overlap(label, other); }))
        continue;
      bool on_model = false;
      for(int y = r.row(label.v - label.half_height); y <= r.row(label.v + label.half_height) && !on_model; ++y)
        for(int x = r.column(label.u - label.half_width); x <= r.column(label.u + label.half_width) && !on_model; ++x)
          on_model = seen.piece[r.at(x, y)] != no_index;
      if(on_model)
        continue;
      // The line crosses no number, and no other line crosses this one's box.
      if(std::any_of(placed.begin(), placed.end(), [&](const Map_label& other) {
           return segment_meets_box(au, av, label.u, label.v, other) ||
                  (other.leader && segment_meets_box(other.anchor_u, other.anchor_v, other.u, other.v, label));
         }))
        continue;
      placed.push_back(label);
      return true;
    }
  return false;
}

} // namespace Cut_pattern
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_ASSEMBLY_MAP_LEADERS_H
