// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The colours of the package's pictures of meshes: a colour from hue, saturation and value, and
// the brightness of a face lit by a light from the viewer's upper left (the inside of an open
// surface, seen from behind, darker), so that the shape reads in an orthographic view.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_FACE_SHADING_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_FACE_SHADING_H

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_common {

// 0xRRGGBB of a hue, saturation and value in [0, 1].
inline std::uint32_t rgb_of_hsv(double h, double s, double v)
{
  const double sector = 6 * (h - std::floor(h));
  const int k = (std::min)(5, int(sector));
  const double f = sector - k;
  const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  const double rgb[6][3] = { { v, t, p }, { q, v, p }, { p, v, t }, { p, q, v }, { t, p, v }, { v, p, q } };
  auto byte = [](double c) { return std::uint32_t(std::lround(255 * (std::min)(1., (std::max)(0., c)))); };
  return (byte(rgb[k][0]) << 16) | (byte(rgb[k][1]) << 8) | byte(rgb[k][2]);
}

// The brightness of a face whose normal, in page coordinates (u right, v down, w away from the
// viewer), is `normal`: 0.5 to 1 facing the viewer, 0.375 to 0.75 seen from behind.
inline double face_shade(const Eigen::Vector3d& normal)
{
  const double length = normal.norm();
  if(!(length > 0))
    return 0.75;
  Eigen::Vector3d n = normal / length;
  const bool from_behind = n[2] > 0;
  if(from_behind)
    n = -n;
  const Eigen::Vector3d light = Eigen::Vector3d(-0.35, -0.45, -0.82).normalized();
  const double shade = 0.5 + 0.5 * (std::max)(0., n.dot(light));
  return from_behind ? 0.75 * shade : shade;
}

} // namespace Developable_common
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_FACE_SHADING_H
