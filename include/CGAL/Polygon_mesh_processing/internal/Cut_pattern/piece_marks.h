// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The marks a person assembles the pieces from: each piece's number in its middle, and on each
// seam a letter code, the same on the two pieces it joins, so that the edges that meet are found.
//
// A seam is marked once per run of outline sides shared with one neighbour, not once per mesh edge
// (a run has tens of edges). The two sides of a seam are paired through the mesh edges they come
// from: the first piece that meets a run gives it a new code, the other piece finds the code on
// its edges. Text is sized to what it labels (mark_placement.h bounds the sizes and places it).

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_PIECE_MARKS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_PIECE_MARKS_H

#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/cut_pattern_data.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/flat_pieces.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Cut_pattern {

// A run of consecutive outline sides of one piece along one neighbour: sides first, first+1, ...,
// first+count-1 (modulo the outline size), i.e. the polyline of outline vertices first .. first+count.
struct Seam_run
{
  std::size_t first = 0, count = 0;
  std::size_t neighbor = no_patch;
  std::size_t mark = 0; // the code shared by the two pieces of the seam
  double length = 0;
};

// "A", ..., "Z", "AA", "AB", ...
inline std::string seam_code(std::size_t mark)
{
  std::string code;
  for(std::size_t m = mark + 1; m > 0; m = (m - 1) / 26)
    code.insert(code.begin(), char('A' + (m - 1) % 26));
  return code;
}

inline double distance(const Point_2d& a, const Point_2d& b) { return std::hypot(b[0] - a[0], b[1] - a[1]); }

// The runs of every piece, with their codes. The two sides of a seam are the same mesh edges in
// two outlines (or twice in one, along a cut inside a piece), in opposite orders. A run ends where
// its neighbour changes, and also where the other side's sides stop following each other: where
// the other piece's outline turns into a slit or a cut of its own, and at the tip of a slit, where
// a side meets its own partner. Split so on both sides, every run has exactly one partner run of
// as many sides, and its code is written exactly twice.
inline std::vector<std::vector<Seam_run> > find_seam_runs(const std::vector<Flat_piece>& pieces,
                                                          std::size_t& number_of_marks)
{
  // The partner of every side: the other side on the same mesh edge.
  typedef std::pair<std::size_t, std::size_t> Side; // piece, side
  const Side none(no_patch, 0);
  std::unordered_map<std::size_t, std::vector<Side> > sides_of_edge;
  for(std::size_t k = 0; k < pieces.size(); ++k)
    for(std::size_t i = 0; i < pieces[k].outline.size(); ++i)
      if(pieces[k].side_neighbor[i] != no_patch)
        sides_of_edge[pieces[k].side_edge[i]].push_back({ k, i });
  const auto partner = [&](std::size_t k, std::size_t i) {
    if(pieces[k].side_neighbor[i] == no_patch)
      return none;
    const std::vector<Side>& sides = sides_of_edge[pieces[k].side_edge[i]];
    if(sides.size() != 2)
      return none;
    return sides[0] == Side(k, i) ? sides[1] : sides[0];
  };
  // Whether a run goes on from side i to side i + 1 of piece k.
  const auto continues = [&](std::size_t k, std::size_t i) {
    const std::size_t n = pieces[k].outline.size();
    const std::size_t next = (i + 1) % n;
    if(pieces[k].side_neighbor[i] != pieces[k].side_neighbor[next])
      return false;
    if(pieces[k].side_neighbor[i] == no_patch)
      return true;
    const Side a = partner(k, i), b = partner(k, next);
    if(a == none || b == none || a.first != b.first || a == Side(k, next))
      return false;
    const std::size_t m = pieces[a.first].outline.size();
    return b.second == (a.second + m - 1) % m;
  };

  std::vector<std::vector<Seam_run> > runs(pieces.size());
  std::unordered_map<std::size_t, std::size_t> mark_of_edge;
  number_of_marks = 0;
  for(std::size_t k = 0; k < pieces.size(); ++k)
  {
    const Flat_piece& piece = pieces[k];
    const std::size_t n = piece.outline.size();
    // Start after a break, so that no run wraps around the start (a piece surrounded by one
    // neighbour without a break is one run from side 0).
    std::size_t start = 0;
    for(std::size_t i = 0; i < n; ++i)
      if(!continues(k, (i + n - 1) % n))
      {
        start = i;
        break;
      }
    for(std::size_t done = 0; done < n;)
    {
      Seam_run run;
      run.first = (start + done) % n;
      run.neighbor = piece.side_neighbor[run.first];
      do
      {
        const std::size_t i = (start + done) % n;
        run.length += distance(piece.outline[i], piece.outline[(i + 1) % n]);
        ++run.count;
        ++done;
      } while(done < n && continues(k, (start + done + n - 1) % n));
      if(run.neighbor == no_patch)
        continue; // the border of the mesh: nothing joins there
      const auto found = mark_of_edge.find(piece.side_edge[run.first]);
      run.mark = found != mark_of_edge.end() ? found->second : number_of_marks++;
      for(std::size_t j = 0; j < run.count; ++j)
        mark_of_edge.emplace(piece.side_edge[(run.first + j) % n], run.mark);
      runs[k].push_back(run);
    }
  }
  return runs;
}

// The point at arc length `s` along the run, and the direction of the side it lies on.
inline void point_along(const Polyline_2d& outline, const Seam_run& run, double s, Point_2d& point, Point_2d& direction)
{
  const std::size_t n = outline.size();
  for(std::size_t j = 0; j < run.count; ++j)
  {
    const Point_2d& a = outline[(run.first + j) % n];
    const Point_2d& b = outline[(run.first + j + 1) % n];
    const double l = distance(a, b);
    if(l > 0 && (s <= l || j + 1 == run.count))
    {
      const double t = (std::min)(1., s / l);
      point = { a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]) };
      direction = { (b[0] - a[0]) / l, (b[1] - a[1]) / l };
      return;
    }
    s -= l;
  }
  point = outline[run.first % n];
  direction = { 1, 0 };
}

// The point at arc length `s` along an open polyline, and the direction of its side there.
inline void point_on_polyline(const Polyline_2d& line, double s, Point_2d& point, Point_2d& direction)
{
  point = line.front();
  direction = { { 1, 0 } };
  for(std::size_t i = 0; i + 1 < line.size(); ++i)
  {
    const double l = distance(line[i], line[i + 1]);
    if(l > 0)
    {
      const double t = (std::min)(1., s / l);
      point = { { line[i][0] + t * (line[i + 1][0] - line[i][0]), line[i][1] + t * (line[i + 1][1] - line[i][1]) } };
      direction = { { (line[i + 1][0] - line[i][0]) / l, (line[i + 1][1] - line[i][1]) / l } };
      if(s <= l)
        return;
    }
    s -= l;
  }
}

inline double polyline_length(const Polyline_2d& line)
{
  double length = 0;
  for(std::size_t i = 0; i + 1 < line.size(); ++i)
    length += distance(line[i], line[i + 1]);
  return length;
}

// Text upright on the sheet: angles in (-pi/2, pi/2].
inline double upright(double angle)
{
  while(angle > CGAL_PI / 2)
    angle -= CGAL_PI;
  while(angle <= -CGAL_PI / 2)
    angle += CGAL_PI;
  return angle;
}

// The piece number, at the middle of the longest horizontal chord through the area centroid (the
// centroid itself may lie outside a bent piece), sized to the piece and to that chord.
inline Pattern_text piece_number_label(const Polyline_2d& outline, std::size_t number)
{
  const std::size_t n = outline.size();
  const double area = std::abs(signed_area(outline));
  double cx = 0, cy = 0, twice = 0;
  for(std::size_t i = 0; i < n; ++i)
  {
    const Point_2d& a = outline[i];
    const Point_2d& b = outline[(i + 1) % n];
    const double cross = a[0] * b[1] - a[1] * b[0];
    twice += cross;
    cx += (a[0] + b[0]) * cross;
    cy += (a[1] + b[1]) * cross;
  }
  if(twice != 0)
  {
    cx /= 3 * twice;
    cy /= 3 * twice;
  }
  std::vector<double> crossings;
  for(std::size_t i = 0; i < n; ++i)
  {
    const Point_2d& a = outline[i];
    const Point_2d& b = outline[(i + 1) % n];
    if((a[1] <= cy) != (b[1] <= cy))
      crossings.push_back(a[0] + (cy - a[1]) / (b[1] - a[1]) * (b[0] - a[0]));
  }
  std::sort(crossings.begin(), crossings.end());
  double best = -1, middle = cx;
  for(std::size_t i = 0; i + 1 < crossings.size(); i += 2)
    if(crossings[i + 1] - crossings[i] > best)
    {
      best = crossings[i + 1] - crossings[i];
      middle = (crossings[i] + crossings[i + 1]) / 2;
    }
  Pattern_text label;
  label.text = std::to_string(number);
  label.position = { middle, cy };
  label.height = 0.2 * std::sqrt(area);
  if(best > 0)
    label.height = (std::min)(label.height, best / (0.7 * double(label.text.size()) + 0.6));
  return label;
}

// `text` along a line of `length` through `point` in the unit `direction`, `offset` cap heights to
// its left: small beside the piece number, and short enough to stay along its line.
inline Pattern_text label_along(const std::string& text, const Point_2d& point, const Point_2d& direction,
                                double length, double piece_label_height, double offset)
{
  Pattern_text label;
  label.text = text;
  label.height = (std::min)(0.3 * piece_label_height, length / (0.7 * double(text.size()) + 1.5));
  const Point_2d left = { -direction[1], direction[0] };
  label.position = { point[0] + offset * label.height * left[0], point[1] + offset * label.height * left[1] };
  label.angle = upright(std::atan2(direction[1], direction[0]));
  return label;
}

// A seam code at the middle of its run, just inside the piece (left of a counterclockwise
// outline), along the run.
inline Pattern_text seam_mark_label(const Polyline_2d& outline, const Seam_run& run, double piece_label_height)
{
  Point_2d point, direction;
  point_along(outline, run, run.length / 2, point, direction);
  return label_along(seam_code(run.mark), point, direction, run.length, piece_label_height, 1.2);
}

} // namespace Cut_pattern
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_PIECE_MARKS_H
