// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Where the texts of a piece go so that each can be read: inside the piece's outline, clear of the
// fold lines, and apart from each other, each at least the minimum cap height. The outline and
// the lines are tested with CGAL's exact predicates (do_intersect(), bounded_side_2()).
//
// A text is a box (its cap height times the box model below) placed by candidates in order: first
// where it labels (a seam code along its seam, a fold's angle beside its fold, the number in the
// piece's middle), then moved inward along the seam's normal, then anywhere inside the piece,
// nearest to what it labels first. A text that left its place gets a leader, a line from the seam
// or fold to the text. A text that fits nowhere (the piece is too small for its marks) stays at
// its first place and is counted as crowded (so does one that would need a leader longer than 12 cap heights): it is never shrunk below the minimum, since a mark
// nobody can read is no mark.
//
// The box model: a cap height h of a sans-serif font (the writers set the font size to 1.4 h) has
// capitals and digits at most 1.0 h wide (DejaVu Sans: digits 0.89 h, A 0.96 h; only M and W are
// wider and codes rarely hold them) and 1.4 h tall with the degree sign; the box adds 0.1 h on
// each side.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_LABEL_LAYOUT_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_LABEL_LAYOUT_H

#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/cut_pattern_data.h>

#include <CGAL/Bbox_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Cut_pattern {

// The number of characters a reader sees (UTF-8 continuation bytes are not characters).
inline std::size_t visible_characters(const std::string& text)
{
  std::size_t count = 0;
  for(unsigned char c : text)
    count += (c & 0xC0) != 0x80;
  return count;
}

// How far a text may move from what it labels, in cap heights.
constexpr double maximum_leader_length = 12;

// The four corners of the box of `label`, counterclockwise.
inline std::array<Point_2d, 4> text_box(const Pattern_text& label)
{
  const double h = label.height;
  const double half_width = 0.5 * h * double(visible_characters(label.text)) + 0.1 * h;
  const double half_height = 0.7 * h + 0.1 * h;
  const Point_2d u = { { std::cos(label.angle), std::sin(label.angle) } };
  const Point_2d v = { { -u[1], u[0] } };
  const Point_2d& c = label.position;
  std::array<Point_2d, 4> corners;
  const double sx[4] = { -1, 1, 1, -1 }, sy[4] = { -1, -1, 1, 1 };
  for(int i = 0; i < 4; ++i)
    corners[i] = { { c[0] + sx[i] * half_width * u[0] + sy[i] * half_height * v[0],
                     c[1] + sx[i] * half_width * u[1] + sy[i] * half_height * v[1] } };
  return corners;
}

namespace label_layout_detail {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;

inline Kernel::Point_2 point(const Point_2d& p) { return Kernel::Point_2(p[0], p[1]); }

inline bool inside_convex(const std::array<Point_2d, 4>& box, const Point_2d& p)
{
  for(int i = 0; i < 4; ++i)
    if(CGAL::orientation(point(box[i]), point(box[(i + 1) % 4]), point(p)) == CGAL::RIGHT_TURN)
      return false;
  return true;
}

// Whether two boxes share a point (separating axis test on their four edge normals).
inline bool boxes_meet(const std::array<Point_2d, 4>& a, const std::array<Point_2d, 4>& b)
{
  for(const std::array<Point_2d, 4>* box : { &a, &b })
    for(int i = 0; i < 2; ++i)
    {
      const Point_2d& p = (*box)[i];
      const Point_2d& q = (*box)[i + 1];
      const Point_2d axis = { { p[1] - q[1], q[0] - p[0] } };
      double a0 = 1e300, a1 = -1e300, b0 = 1e300, b1 = -1e300;
      for(const Point_2d& c : a)
      {
        const double t = c[0] * axis[0] + c[1] * axis[1];
        a0 = (std::min)(a0, t);
        a1 = (std::max)(a1, t);
      }
      for(const Point_2d& c : b)
      {
        const double t = c[0] * axis[0] + c[1] * axis[1];
        b0 = (std::min)(b0, t);
        b1 = (std::max)(b1, t);
      }
      if(a1 < b0 || b1 < a0)
        return false;
    }
  return true;
}

} // namespace label_layout_detail

// The texts of one piece placed so far, and the lines they must keep off.
class Label_layout
{
public:
  // `outline`: the piece's outline, closed; `obstacles`: open polylines no text may cross (folds).
  Label_layout(const Polyline_2d& outline, const std::vector<Polyline_2d>& obstacles)
  {
    for(const Point_2d& p : outline)
      m_outline.push_back(label_layout_detail::point(p));
    for(std::size_t i = 0, n = outline.size(); i < n; ++i)
      m_segments.push_back(Segment(label_layout_detail::point(outline[i]), label_layout_detail::point(outline[(i + 1) % n])));
    for(const Polyline_2d& line : obstacles)
      for(std::size_t i = 0; i + 1 < line.size(); ++i)
        m_segments.push_back(Segment(label_layout_detail::point(line[i]), label_layout_detail::point(line[i + 1])));
    m_low = m_high = outline.empty() ? Point_2d{ { 0, 0 } } : outline.front();
    for(const Point_2d& p : outline)
      for(int c = 0; c < 2; ++c)
      {
        m_low[c] = (std::min)(m_low[c], p[c]);
        m_high[c] = (std::max)(m_high[c], p[c]);
      }
  }

  // Whether `label` lies inside the outline, off the obstacles and the texts placed. A box that no
  // line crosses and that holds no end of one is inside or outside as a whole: its centre decides.
  bool fits(const Pattern_text& label) const
  {
    namespace d = label_layout_detail;
    const std::array<Point_2d, 4> box = text_box(label);
    Point_2d low = box[0], high = box[0];
    for(const Point_2d& corner : box)
      for(int c = 0; c < 2; ++c)
      {
        low[c] = (std::min)(low[c], corner[c]);
        high[c] = (std::max)(high[c], corner[c]);
      }
    const CGAL::Bbox_2 bounds(low[0], low[1], high[0], high[1]);
    std::array<Segment, 4> sides;
    for(int i = 0; i < 4; ++i)
      sides[i] = Segment(d::point(box[i]), d::point(box[(i + 1) % 4]));
    for(const Segment& s : m_segments)
    {
      if(!CGAL::do_overlap(bounds, s.bbox()))
        continue;
      if(d::inside_convex(box, { { s.source().x(), s.source().y() } }))
        return false;
      for(const Segment& side : sides)
        if(CGAL::do_intersect(side, s))
          return false;
    }
    if(!inside(label.position))
      return false;
    for(const std::array<Point_2d, 4>& other : m_boxes)
      if(d::boxes_meet(box, other))
        return false;
    return true;
  }

  // Places `label` at the first of `candidates` where it fits (its position is set) and returns
  // its index; else, with `search_inside`, anywhere inside the piece nearest to `anchor`, level
  // or at the label's angle, and returns the number of candidates; else returns -1 and, with
  // `keep_crowded`, keeps the label at its position all the same.
  int place(Pattern_text& label, const std::vector<Point_2d>& candidates, const Point_2d& anchor,
            bool search_inside = true, bool keep_crowded = true)
  {
    Pattern_text trial = label;
    for(std::size_t k = 0; k < candidates.size(); ++k)
    {
      trial.position = candidates[k];
      if(fits(trial))
        return keep(label, trial, int(k));
    }
    if(search_inside)
      for(double angle : { label.angle, 0. })
      {
        trial.angle = angle;
        for(const Point_2d& p : inner_points(anchor, label.height))
        {
          trial.position = p;
          if(fits(trial))
            return keep(label, trial, int(candidates.size()));
        }
      }
    if(keep_crowded)
      m_boxes.push_back(text_box(label));
    return -1;
  }

private:
  int keep(Pattern_text& label, const Pattern_text& placed, int where)
  {
    label = placed;
    m_boxes.push_back(text_box(label));
    return where;
  }

  // Points of a grid of step h/2 inside the outline, nearest to `anchor` first, within
  // `maximum_leader_length` cap heights of it (a longer leader crosses the piece and says less
  // than a crowded text on its line). The grid of a step is kept: most texts of a piece have the
  // same height.
  std::vector<Point_2d> inner_points(const Point_2d& anchor, double h)
  {
    const double step = (std::max)(h / 2, (std::max)(m_high[0] - m_low[0], m_high[1] - m_low[1]) / 80);
    if(step != m_grid_step)
    {
      m_grid_step = step;
      m_grid.clear();
      for(double x = m_low[0] + step / 2; x < m_high[0]; x += step)
        for(double y = m_low[1] + step / 2; y < m_high[1]; y += step)
          if(inside(Point_2d{ { x, y } }))
            m_grid.push_back({ { x, y } });
    }
    std::vector<std::pair<double, std::size_t> > order;
    for(std::size_t i = 0; i < m_grid.size(); ++i)
    {
      const double d = std::hypot(m_grid[i][0] - anchor[0], m_grid[i][1] - anchor[1]);
      if(d <= maximum_leader_length * h)
        order.push_back({ d, i });
    }
    const std::size_t kept = (std::min)(order.size(), std::size_t(4000));
    std::partial_sort(order.begin(), order.begin() + kept, order.end());
    std::vector<Point_2d> nearest;
    for(std::size_t i = 0; i < kept; ++i)
      nearest.push_back(m_grid[order[i].second]);
    return nearest;
  }

  typedef label_layout_detail::Kernel::Segment_2 Segment;

  bool inside(const Point_2d& p) const
  {
    return CGAL::bounded_side_2(m_outline.begin(), m_outline.end(), label_layout_detail::point(p)) ==
           CGAL::ON_BOUNDED_SIDE;
  }

  std::vector<label_layout_detail::Kernel::Point_2> m_outline;
  std::vector<Segment> m_segments;
  std::vector<std::array<Point_2d, 4> > m_boxes;
  Point_2d m_low, m_high;
  double m_grid_step = 0;
  std::vector<Point_2d> m_grid;
};

// The leader from `from` (a point of the seam or fold) to the nearest corner or edge middle of the
// box of `label`: a short line that says which line the moved text labels.
inline Polyline_2d leader_line(const Point_2d& from, const Pattern_text& label)
{
  const std::array<Point_2d, 4> box = text_box(label);
  Point_2d best = label.position;
  double nearest = 1e300;
  for(int i = 0; i < 4; ++i)
    for(const Point_2d& p : { box[i], Point_2d{ { (box[i][0] + box[(i + 1) % 4][0]) / 2,
                                                  (box[i][1] + box[(i + 1) % 4][1]) / 2 } } })
    {
      const double d = std::hypot(p[0] - from[0], p[1] - from[1]);
      if(d < nearest)
      {
        nearest = d;
        best = p;
      }
    }
  return Polyline_2d{ from, best };
}

} // namespace Cut_pattern
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_LABEL_LAYOUT_H
