// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Scans of 64-bit words: the lowest and highest set bit and the number of set bits, which the
// neighbourhood search (sets of faces as masks) and the nesting (rows of occupied cells) use.
// std::countr_zero, std::countl_zero and std::popcount are C++20; the package builds as C++17.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_BIT_OPERATIONS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_BIT_OPERATIONS_H

#include <cstdint>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_common {

typedef std::uint64_t Word;

// The index of the lowest set bit of `word`, which must not be 0.
inline int lowest_bit(Word word)
{
#if defined(__GNUC__) || defined(__clang__)
  return __builtin_ctzll(word);
#else
  int i = 0;
  while(!((word >> i) & 1))
    ++i;
  return i;
#endif
}

// The index of the highest set bit of `word`, which must not be 0.
inline int highest_bit(Word word)
{
#if defined(__GNUC__) || defined(__clang__)
  return 63 - __builtin_clzll(word);
#else
  int i = 63;
  while(!(word >> i))
    --i;
  return i;
#endif
}

inline int number_of_bits(Word word)
{
#if defined(__GNUC__) || defined(__clang__)
  return __builtin_popcountll(word);
#else
  int n = 0;
  for(; word; word &= word - 1)
    ++n;
  return n;
#endif
}

} // namespace Developable_common
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_BIT_OPERATIONS_H
