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

#include <CGAL/Polygon_mesh_processing/internal/Developable_common/face_shading.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <unordered_map>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Cut_pattern {

using Developable_common::face_shade;
using Developable_common::rgb_of_hsv;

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
