// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The fills of an assembly map: a hue per piece (golden-ratio steps of the patch id, so that
// consecutive ids differ most, with three saturations in turn), lit by the face's normal so that
// the shape reads (a light from the viewer's upper left; the inside of an open surface, seen from
// behind, darker). A fill is never shared by two pieces anywhere on the page: a shade that two
// pieces would share after rounding to 8 bits is moved to the nearest free one (at most a few
// steps of 1/255), so that a reader, or a program, can tell the pieces apart by colour.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_ASSEMBLY_MAP_COLOURS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_ASSEMBLY_MAP_COLOURS_H

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <unordered_map>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Cut_pattern {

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

class Piece_colours
{
public:
  // The fill of a face of piece `patch` at brightness `shade`.
  std::uint32_t fill(std::size_t patch, double shade)
  {
    const double hue = 0.1 + 0.618033988749895 * double(patch);
    const double saturation = patch % 3 == 0 ? 0.55 : patch % 3 == 1 ? 0.38 : 0.7;
    const std::uint32_t wanted = rgb_of_hsv(hue, saturation, shade);
    // The nearest shade, in steps of one unit of each channel darker, then lighter, that no other
    // piece has.
    for(int step = 0; step < 512; ++step)
    {
      const int delta = step % 2 == 0 ? -(step / 2) : (step + 1) / 2;
      std::uint32_t c = 0;
      bool valid = true;
      for(int channel = 0; channel < 3; ++channel)
      {
        const int value = int((wanted >> (8 * channel)) & 0xff) + delta;
        valid = valid && value >= 0 && value <= 255;
        c |= std::uint32_t((std::min)(255, (std::max)(0, value))) << (8 * channel);
      }
      if(!valid)
        continue;
      const auto found = owner.find(c);
      if(found == owner.end())
      {
        owner.emplace(c, patch);
        return c;
      }
      if(found->second == patch)
        return c;
    }
    // All those are taken (hundreds of pieces of one hue): the next free colour of all 2^24.
    for(std::uint32_t k = 1; k < (1u << 24); ++k)
    {
      const std::uint32_t c = (wanted + k) & 0xffffff;
      const auto found = owner.find(c);
      if(found == owner.end() || found->second == patch)
      {
        owner.emplace(c, patch);
        return c;
      }
    }
    return wanted; // more than 2^24 fills: cannot be told apart in any case
  }

private:
  std::unordered_map<std::uint32_t, std::size_t> owner;
};

} // namespace Cut_pattern
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_ASSEMBLY_MAP_COLOURS_H
