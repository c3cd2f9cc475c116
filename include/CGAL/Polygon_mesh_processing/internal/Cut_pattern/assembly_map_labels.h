// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Where each piece's number goes on a view: read from the view's z-buffer (Developable_common/view_raster.h),
// which says which piece is seen at each sample. A piece may be seen in several parts (an arm in
// front of it); its number goes on the largest, as near as it fits to that part's centroid (the
// visible centroid), and only if the part is large enough to hold it at the smallest readable
// size (3.2 mm, about 9 pt). The number is sized to the part (up to 9 mm) and must lie mostly
// (70 % of its box) on the piece, inside the view and clear of the numbers already placed:
// pieces are placed smallest first, since a large piece has more room to move its number in.
//
// The candidates are the part's samples, nearest to its centroid first; a sample is tried only if
// it is far enough from the part's border for half the number's height (a chamfer distance
// transform, computed once per view), so that few boxes are tested.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_ASSEMBLY_MAP_LABELS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_ASSEMBLY_MAP_LABELS_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_common/view_raster.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Cut_pattern {

using Developable_common::Index;
using Developable_common::no_index;
using Developable_common::View_raster;

struct Map_label
{
  std::size_t patch = 0;
  std::size_t number = 0; // the piece's number (assembly_order.h), the text written
  double u = 0, v = 0;   // the centre of the text on the page, mm
  double font_size = 0;  // mm
  double half_width = 0, half_height = 0; // of the box the text takes, with its white outline
  bool leader = false;   // placed beside the model, with a line to the piece (assembly_map_leaders.h)
  double anchor_u = 0, anchor_v = 0; // where that line ends on the piece
};

constexpr double smallest_label_font = 3.2, largest_label_font = 9;

// The box of `number`, of the piece `patch`, at font size `font` (sans-serif digits are about
// 0.6 em wide, their height 0.72 em; the white outline adds 0.15 em around).
inline Map_label label_box(std::size_t patch, std::size_t number, double font)
{
  Map_label label;
  label.patch = patch;
  label.number = number;
  label.font_size = font;
  label.half_width = 0.5 * (0.6 * font * double(std::to_string(number).size()) + 0.3 * font);
  label.half_height = 0.5 * (0.72 * font + 0.3 * font);
  return label;
}

inline bool boxes_overlap(const Map_label& a, const Map_label& b)
{
  return std::abs(a.u - b.u) < a.half_width + b.half_width && std::abs(a.v - b.v) < a.half_height + b.half_height;
}

// What the view shows of each piece.
struct Piece_visibility
{
  std::vector<Index> piece;           // per sample, the patch id seen there, or no_index
  std::vector<std::size_t> samples;   // per patch id: the number of samples that see it
  std::vector<std::size_t> largest;   // per patch id: the number of samples of its largest part
  std::vector<std::size_t> anchor;    // per patch id seen: the sample of its largest part nearest to that part's centroid
};

// The numbers of the pieces seen on the view of `r`, placed as described above, inside the page
// rectangle [left, right] x [top, bottom]; `patch_of` gives each face's patch id, `numbers` each
// patch id's number.
inline std::vector<Map_label> place_labels(const View_raster& r, const std::vector<Index>& patch_of,
                                           const std::vector<std::size_t>& numbers, double left, double top,
                                           double right, double bottom, Piece_visibility& seen)
{
  const std::size_t size = r.face.size(), number_of_patches = numbers.size();
  seen.piece.assign(size, no_index);
  std::vector<Index>& piece = seen.piece;
  for(std::size_t i = 0; i < size; ++i)
    if(r.face[i] != no_index)
      piece[i] = patch_of[r.face[i]];

  // The parts: 4-connected samples of one piece.
  std::vector<Index> part(size, no_index);
  std::vector<std::size_t> part_size;
  std::vector<Index> part_piece;
  std::vector<double> part_u, part_v; // the sums of the samples' positions
  std::vector<std::size_t> queue;
  for(std::size_t start = 0; start < size; ++start)
  {
    if(piece[start] == no_index || part[start] != no_index)
      continue;
    const Index id = Index(part_size.size());
    part_size.push_back(0);
    part_piece.push_back(piece[start]);
    part_u.push_back(0);
    part_v.push_back(0);
    queue.assign(1, start);
    part[start] = id;
    while(!queue.empty())
    {
      const std::size_t i = queue.back();
      queue.pop_back();
      ++part_size.back();
      const int x = int(i % std::size_t(r.width)), y = int(i / std::size_t(r.width));
      part_u.back() += r.u_of(x);
      part_v.back() += r.v_of(y);
      const int dx[4] = { 1, -1, 0, 0 }, dy[4] = { 0, 0, 1, -1 };
      for(int k = 0; k < 4; ++k)
      {
        const int nx = x + dx[k], ny = y + dy[k];
        if(nx < 0 || ny < 0 || nx >= r.width || ny >= r.height)
          continue;
        const std::size_t j = r.at(nx, ny);
        if(part[j] == no_index && piece[j] == piece[start])
        {
          part[j] = id;
          queue.push_back(j);
        }
      }
    }
  }
  seen.samples.assign(number_of_patches, 0);
  seen.largest.assign(number_of_patches, 0);
  std::vector<Index> largest_part(number_of_patches, no_index);
  for(Index p = 0; p < part_size.size(); ++p)
  {
    seen.samples[part_piece[p]] += part_size[p];
    if(part_size[p] > seen.largest[part_piece[p]])
    {
      seen.largest[part_piece[p]] = part_size[p];
      largest_part[part_piece[p]] = p;
    }
  }
  // The anchors: the sample of each largest part nearest to its centroid (on the part, which its
  // centroid may not be).
  seen.anchor.assign(number_of_patches, 0);
  std::vector<double> nearest(number_of_patches, std::numeric_limits<double>::infinity());
  for(std::size_t i = 0; i < size; ++i)
  {
    if(part[i] == no_index || largest_part[part_piece[part[i]]] != part[i])
      continue;
    const Index p = part[i];
    const double du = r.u_of(int(i % std::size_t(r.width))) - part_u[p] / double(part_size[p]);
    const double dv = r.v_of(int(i / std::size_t(r.width))) - part_v[p] / double(part_size[p]);
    if(du * du + dv * dv < nearest[part_piece[p]])
    {
      nearest[part_piece[p]] = du * du + dv * dv;
      seen.anchor[part_piece[p]] = i;
    }
  }

  // Chamfer (3-4) distance to the nearest sample of another piece or of the background, in
  // thirds of a sample.
  const int far = (std::numeric_limits<int>::max)() / 2;
  std::vector<int> clearance(size, far);
  for(int y = 0; y < r.height; ++y)
    for(int x = 0; x < r.width; ++x)
    {
      const std::size_t i = r.at(x, y);
      if(piece[i] == no_index || x == 0 || y == 0 || x + 1 == r.width || y + 1 == r.height ||
         piece[r.at(x - 1, y)] != piece[i] || piece[r.at(x + 1, y)] != piece[i] || piece[r.at(x, y - 1)] != piece[i] ||
         piece[r.at(x, y + 1)] != piece[i])
        clearance[i] = 0;
    }
  auto relax = [&](int x, int y, int nx, int ny, int weight) {
    if(nx >= 0 && ny >= 0 && nx < r.width && ny < r.height)
      clearance[r.at(x, y)] = (std::min)(clearance[r.at(x, y)], clearance[r.at(nx, ny)] + weight);
  };
  for(int y = 0; y < r.height; ++y)
    for(int x = 0; x < r.width; ++x)
    {
      relax(x, y, x - 1, y, 3);
      relax(x, y, x, y - 1, 3);
      relax(x, y, x - 1, y - 1, 4);
      relax(x, y, x + 1, y - 1, 4);
    }
  for(int y = r.height - 1; y >= 0; --y)
    for(int x = r.width - 1; x >= 0; --x)
    {
      relax(x, y, x + 1, y, 3);
      relax(x, y, x, y + 1, 3);
      relax(x, y, x + 1, y + 1, 4);
      relax(x, y, x - 1, y + 1, 4);
    }

  // The samples of each largest part, for the pieces large enough for a number.
  const double sample_area = r.pixel * r.pixel;
  std::vector<std::vector<std::size_t> > samples_of(number_of_patches);
  std::vector<std::size_t> candidates;
  for(std::size_t p = 0; p < number_of_patches; ++p)
  {
    const Map_label smallest = label_box(p, numbers[p], smallest_label_font);
    if(largest_part[p] != no_index &&
       double(seen.largest[p]) * sample_area >= 2 * smallest.half_width * smallest.half_height)
      candidates.push_back(p);
  }
  for(std::size_t i = 0; i < size; ++i)
    if(part[i] != no_index && largest_part[part_piece[part[i]]] == part[i] &&
       std::binary_search(candidates.begin(), candidates.end(), std::size_t(part_piece[part[i]])))
      samples_of[part_piece[part[i]]].push_back(i);
  std::sort(candidates.begin(), candidates.end(),
            [&](std::size_t a, std::size_t b) { return seen.largest[a] < seen.largest[b] || (seen.largest[a] == seen.largest[b] && a < b); });

  std::vector<Map_label> placed;
  for(std::size_t p : candidates)
  {
    std::vector<std::size_t>& samples = samples_of[p];
    double cu = 0, cv = 0;
    for(std::size_t i : samples)
    {
      cu += r.u_of(int(i % std::size_t(r.width)));
      cv += r.v_of(int(i / std::size_t(r.width)));
    }
    cu /= double(samples.size());
    cv /= double(samples.size());
    auto distance2 = [&](std::size_t i) {
      const double du = r.u_of(int(i % std::size_t(r.width))) - cu, dv = r.v_of(int(i / std::size_t(r.width))) - cv;
      return du * du + dv * dv;
    };
    std::sort(samples.begin(), samples.end(), [&](std::size_t a, std::size_t b) { return distance2(a) < distance2(b); });
    const double area = double(samples.size()) * sample_area;
    const double sized = (std::min)(largest_label_font, (std::max)(smallest_label_font, 0.3 * std::sqrt(area)));
    for(double font : { sized, smallest_label_font })
    {
      Map_label label = label_box(p, numbers[p], font);
      const int needed = int(3 * label.half_height / r.pixel);
      bool found = false;
      for(std::size_t i : samples)
      {
        if(clearance[i] < needed)
          continue;
        label.u = r.u_of(int(i % std::size_t(r.width)));
        label.v = r.v_of(int(i / std::size_t(r.width)));
        if(label.u - label.half_width < left || label.u + label.half_width > right || label.v - label.half_height < top ||
           label.v + label.half_height > bottom)
          continue;
        if(std::any_of(placed.begin(), placed.end(), [&](const Map_label& other) { return boxes_overlap(label, other); }))
          continue;
        // The share of the box on the piece, sampled every other sample.
        std::size_t on = 0, all = 0;
        for(int y = r.row(label.v - label.half_height); y <= r.row(label.v + label.half_height); y += 2)
          for(int x = r.column(label.u - label.half_width); x <= r.column(label.u + label.half_width); x += 2, ++all)
            on += piece[r.at(x, y)] == Index(p);
        if(double(on) >= 0.7 * double(all))
        {
          found = true;
          break;
        }
      }
      if(found)
      {
        placed.push_back(label);
        break;
      }
      if(font == smallest_label_font)
        break;
    }
  }
  return placed;
}

} // namespace Cut_pattern
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_ASSEMBLY_MAP_LABELS_H
