// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A piece of the polygon nesting as every part of it sees it: its rings (outer boundary first, then
// its holes) as points of doubles, the rotations it may take, and the one expression that rotates
// and translates it. The raster masks, the placement and the reported layout all go through
// place(), so that the mask of a piece and the polygon that the caller gets back are computed from
// the same rounded coordinates (the masks' guard then only has to absorb a few units in the last
// place, see nesting_raster_mask.h).

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_POLYGON_NESTING_NESTING_PIECE_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_POLYGON_NESTING_NESTING_PIECE_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_common/flat_polygon.h>

#include <CGAL/number_type_config.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Polygon_nesting {

using Developable_common::Point_2d;
using Developable_common::Polyline_2d;
using Developable_common::signed_area;

// A counterclockwise rotation, in degrees as the caller gives it, with its cosine and sine.
struct Rotation
{
  double degrees = 0;
  double cosine = 1, sine = 0;
};

// Quarter turns get exact cosines and sines (std::cos(pi / 2) is 6e-17, not 0): a rectangle
// turned by 90 degrees then stays axis-parallel, and tiles its sheet without rounding.
inline Rotation make_rotation(double degrees)
{
  Rotation r;
  r.degrees = degrees;
  const double turns = degrees / 90;
  if(turns == std::floor(turns) && std::abs(turns) < 1e15)
  {
    const long long quarter = ((static_cast<long long>(turns) % 4) + 4) % 4;
    const double cosines[4] = { 1, 0, -1, 0 }, sines[4] = { 0, 1, 0, -1 };
    r.cosine = cosines[quarter];
    r.sine = sines[quarter];
  }
  else
  {
    r.cosine = std::cos(degrees * (CGAL_PI / 180));
    r.sine = std::sin(degrees * (CGAL_PI / 180));
  }
  return r;
}

// R(rotation) p + translation: the one expression of the nesting for a placed point.
inline Point_2d place(const Point_2d& p, const Rotation& rotation, const Point_2d& translation)
{
  return { { (rotation.cosine * p[0] - rotation.sine * p[1]) + translation[0],
             (rotation.sine * p[0] + rotation.cosine * p[1]) + translation[1] } };
}

inline Polyline_2d place(const Polyline_2d& ring, const Rotation& rotation, const Point_2d& translation)
{
  Polyline_2d placed;
  placed.reserve(ring.size());
  for(const Point_2d& p : ring)
    placed.push_back(place(p, rotation, translation));
  return placed;
}

// The box of a ring once rotated (the outer ring holds the piece).
inline void rotated_box(const Polyline_2d& ring, const Rotation& rotation, double& min_x, double& min_y,
                        double& max_x, double& max_y)
{
  min_x = min_y = std::numeric_limits<double>::infinity();
  max_x = max_y = -min_x;
  for(const Point_2d& p : ring)
  {
    const Point_2d r = place(p, rotation, Point_2d{ { 0, 0 } });
    min_x = (std::min)(min_x, r[0]);
    max_x = (std::max)(max_x, r[0]);
    min_y = (std::min)(min_y, r[1]);
    max_y = (std::max)(max_y, r[1]);
  }
}

// A piece: rings[0] is the outer boundary, the others its holes (any orientation); `rotations`
// the ones it may take, in the order that breaks ties between equally good placements.
struct Piece
{
  std::vector<Polyline_2d> rings;
  std::vector<Rotation> rotations;
};

// The area of the region: the outer ring's minus the holes'.
inline double piece_area(const Piece& piece)
{
  double area = 0;
  for(std::size_t r = 0; r < piece.rings.size(); ++r)
    area += (r == 0 ? 1 : -1) * std::abs(signed_area(piece.rings[r]));
  return area;
}

} // namespace Polygon_nesting
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_POLYGON_NESTING_NESTING_PIECE_H
