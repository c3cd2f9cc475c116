// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The order in which the faces of a view are drawn, farthest first, so that each covers what it
// hides: exact, where the painter's algorithm (sorting by a depth per face) is not. Two faces
// matter to each other only where their images on the page overlap; there, for faces that do not
// cross in space, one is in front of the other over the whole overlap, which one depth test at a
// point of the overlap (the centroid of the two triangles' intersection on the page, which is
// convex) tells. These "behind" relations form a graph; drawing along a topological order of it
// is correct for every pair. The graph may have cycles (three faces that overlap each other in a
// ring, as interlocking sticks): its strongly connected components are found (Tarjan), and the
// faces of each cycle are split by each other's planes (a binary space partition, drawn far side
// first), which orders their fragments exactly. A component is drawn as a whole at its place in
// the order of the components, which respects every relation with the faces outside it.
//
// Cost: one box-intersection pass over the faces' boxes on the page (CGAL::box_self_intersection_d)
// and a clip per pair of overlapping boxes; cycles are rare in meshes, so that nearly every face
// is drawn whole. Limits: faces that cross in space (a self-intersecting mesh) get one order,
// which is wrong on one side of their crossing line; and a cycle of more than 256 faces (which
// only such a mesh makes) is drawn by the depth of the faces' centroids, not split, so that the
// partition cannot blow up (it may have O(n^2) fragments).

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_DEPTH_ORDER_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_DEPTH_ORDER_H

#include <CGAL/Polygon_mesh_processing/internal/Developable_common/view_raster.h>

#include <CGAL/Bbox_2.h>
#include <CGAL/box_intersection_d.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_common {

// A face, or a fragment of one, on the page, with per side (from corner i to i + 1) the flags of
// the face's side it lies on (0 on a line along which the face was split).
struct Drawn_polygon
{
  Index face = 0;
  std::vector<Eigen::Vector3d> corners;
  std::vector<unsigned char> side;
  bool overlaps = true; // false: overlaps no other polygon on the page, so drawn at any place in the order
};

typedef std::vector<std::array<double, 2> > Polygon_on_page;

inline double twice_area(const Polygon_on_page& p)
{
  double a = 0;
  for(std::size_t i = 0; i < p.size(); ++i)
    a += p[i][0] * p[(i + 1) % p.size()][1] - p[(i + 1) % p.size()][0] * p[i][1];
  return a;
}

// The intersection of the images of two triangles on the page (Sutherland-Hodgman: `a` clipped by
// the three sides of `b`, both made counterclockwise).
inline Polygon_on_page overlap_on_page(const Page_triangle& a, const Page_triangle& b)
{
  Polygon_on_page out = { { { a[0][0], a[0][1] } }, { { a[1][0], a[1][1] } }, { { a[2][0], a[2][1] } } };
  Polygon_on_page clip = { { { b[0][0], b[0][1] } }, { { b[1][0], b[1][1] } }, { { b[2][0], b[2][1] } } };
  if(twice_area(out) < 0)
    std::swap(out[1], out[2]);
  if(twice_area(clip) < 0)
    std::swap(clip[1], clip[2]);
  for(int k = 0; k < 3 && !out.empty(); ++k)
  {
    const std::array<double, 2>& p = clip[std::size_t(k)];
    const std::array<double, 2>& q = clip[std::size_t(k + 1) % 3];
    auto inside = [&](const std::array<double, 2>& x) { return (q[0] - p[0]) * (x[1] - p[1]) - (q[1] - p[1]) * (x[0] - p[0]); };
    Polygon_on_page kept;
    for(std::size_t i = 0; i < out.size(); ++i)
    {
      const std::array<double, 2>& s = out[i];
      const std::array<double, 2>& e = out[(i + 1) % out.size()];
      const double ds = inside(s), de = inside(e);
      if(ds >= 0)
        kept.push_back(s);
      if((ds >= 0) != (de >= 0))
      {
        const double t = ds / (ds - de);
        kept.push_back({ { s[0] + t * (e[0] - s[0]), s[1] + t * (e[1] - s[1]) } });
      }
    }
    out.swap(kept);
  }
  return out;
}

// Splits `polygon` by the plane n.x = c into its parts on the positive and negative sides; a side
// on the plane goes to both.
inline void split_by_plane(const Drawn_polygon& polygon, const Eigen::Vector3d& n, double c, double eps,
                           Drawn_polygon& positive, Drawn_polygon& negative)
{
  positive = Drawn_polygon();
  negative = Drawn_polygon();
  positive.face = negative.face = polygon.face;
  const std::size_t size = polygon.corners.size();
  std::vector<double> s(size);
  for(std::size_t i = 0; i < size; ++i)
  {
    s[i] = n.dot(polygon.corners[i]) - c;
    if(std::abs(s[i]) <= eps)
      s[i] = 0;
  }
  auto push = [](Drawn_polygon& p, const Eigen::Vector3d& x, unsigned char flag) {
    p.corners.push_back(x);
    p.side.push_back(flag);
  };
  for(std::size_t i = 0; i < size; ++i)
  {
    const std::size_t j = (i + 1) % size;
    const Eigen::Vector3d& a = polygon.corners[i];
    const unsigned char flag = polygon.side[i];
    // A vertex on the plane starts a side along side i in the part that side i goes into, and a
    // side along the cut in the other.
    if(s[i] > 0 || (s[i] == 0 && s[j] >= 0))
      push(positive, a, flag);
    else if(s[i] == 0)
      push(positive, a, 0);
    if(s[i] < 0 || (s[i] == 0 && s[j] <= 0))
      push(negative, a, flag);
    else if(s[i] == 0)
      push(negative, a, 0);
    if((s[i] > 0 && s[j] < 0) || (s[i] < 0 && s[j] > 0))
    {
      const Eigen::Vector3d x = a + (polygon.corners[j] - a) * (s[i] / (s[i] - s[j]));
      push(s[i] > 0 ? positive : negative, x, 0);    // leaves a's part along the cut
      push(s[i] > 0 ? negative : positive, x, flag); // enters the other along side i
    }
  }
  if(positive.corners.size() < 3)
    positive.corners.clear();
  if(negative.corners.size() < 3)
    negative.corners.clear();
}

// Appends the fragments of `polygons` to `out`, farthest first: a binary space partition by the
// faces' planes (`plane_of`: the normal and offset of each face's plane), traversed far side
// first. The viewer looks along +w from w = -infinity.
template <typename PlaneOf>
void append_back_to_front(std::vector<Drawn_polygon> polygons, const PlaneOf& plane_of, double eps,
                          std::vector<Drawn_polygon>& out, std::vector<char>& split)
{
  if(polygons.empty())
    return;
  if(polygons.size() == 1)
  {
    out.push_back(std::move(polygons.front()));
    return;
  }
  const std::pair<Eigen::Vector3d, double> plane = plane_of(polygons.front().face);
  const Eigen::Vector3d& n = plane.first;
  std::vector<Drawn_polygon> positive, negative, on_plane;
  on_plane.push_back(std::move(polygons.front()));
  for(std::size_t i = 1; i < polygons.size(); ++i)
  {
    Drawn_polygon pos, neg;
    split_by_plane(polygons[i], n, plane.second, eps, pos, neg);
    if(pos.corners.empty() && neg.corners.empty())
      continue; // degenerate
    const bool all_on = [&] {
      for(const Eigen::Vector3d& x : polygons[i].corners)
        if(std::abs(n.dot(x) - plane.second) > eps)
          return false;
      return true;
    }();
    if(all_on)
      on_plane.push_back(std::move(polygons[i]));
    else if(!pos.corners.empty() && !neg.corners.empty())
    {
      split[polygons[i].face] = 1;
      positive.push_back(std::move(pos));
      negative.push_back(std::move(neg));
    }
    else if(!pos.corners.empty())
      positive.push_back(std::move(polygons[i]));
    else
      negative.push_back(std::move(polygons[i]));
  }
  // The viewer is on the positive side where n points toward it (n_w < 0).
  std::vector<Drawn_polygon>& far = n[2] < 0 ? negative : positive;
  std::vector<Drawn_polygon>& near = n[2] < 0 ? positive : negative;
  append_back_to_front(std::move(far), plane_of, eps, out, split);
  for(Drawn_polygon& p : on_plane)
    out.push_back(std::move(p));
  append_back_to_front(std::move(near), plane_of, eps, out, split);
}

// The strongly connected components of a graph (Tarjan's algorithm, iterative: meshes give long
// paths), each a list of nodes, in reverse topological order (a component comes before those that
// reach it).
inline std::vector<std::vector<Index> > strong_components(const std::vector<std::vector<Index> >& next)
{
  const std::size_t n = next.size();
  std::vector<Index> number(n, no_index), low(n, 0);
  std::vector<char> on_stack(n, 0);
  std::vector<Index> stack;
  std::vector<std::pair<Index, std::size_t> > calls; // node, next edge to follow
  std::vector<std::vector<Index> > components;
  Index counter = 0;
  for(Index root = 0; root < n; ++root)
  {
    if(number[root] != no_index)
      continue;
    calls.push_back({ root, 0 });
    number[root] = low[root] = counter++;
    stack.push_back(root);
    on_stack[root] = 1;
    while(!calls.empty())
    {
      const Index v = calls.back().first;
      std::size_t& e = calls.back().second;
      if(e < next[v].size())
      {
        const Index w = next[v][e++];
        if(number[w] == no_index)
        {
          number[w] = low[w] = counter++;
          stack.push_back(w);
          on_stack[w] = 1;
          calls.push_back({ w, 0 });
        }
        else if(on_stack[w])
          low[v] = (std::min)(low[v], number[w]);
        continue;
      }
      calls.pop_back();
      if(!calls.empty())
        low[calls.back().first] = (std::min)(low[calls.back().first], low[v]);
      if(low[v] == number[v])
      {
        components.emplace_back();
        Index w;
        do
        {
          w = stack.back();
          stack.pop_back();
          on_stack[w] = 0;
          components.back().push_back(w);
        } while(w != v);
      }
    }
  }
  return components;
}

// The size of the largest cycle split by planes: a partition of n faces may have O(n^2) fragments.
constexpr std::size_t largest_split_cycle = 256;

// The faces `faces` of `triangles`, with the side flags `flags` of every face, as polygons in
// drawing order (see above). `split` gets, per face of `triangles`, whether it was split.
inline std::vector<Drawn_polygon> back_to_front(const std::vector<Page_triangle>& triangles, const std::vector<Index>& faces,
                                              const std::vector<std::array<unsigned char, 3> >& flags,
                                              std::vector<char>& split)
{
  typedef CGAL::Box_intersection_d::Box_with_info_d<double, 2, std::size_t> Box;
  const std::size_t n = faces.size();
  split.assign(triangles.size(), 0);
  std::vector<Box> boxes;
  boxes.reserve(n);
  double extent = 0;
  for(std::size_t i = 0; i < n; ++i)
  {
    const Page_triangle& t = triangles[faces[i]];
    const CGAL::Bbox_2 b((std::min)({ t[0][0], t[1][0], t[2][0] }), (std::min)({ t[0][1], t[1][1], t[2][1] }),
                         (std::max)({ t[0][0], t[1][0], t[2][0] }), (std::max)({ t[0][1], t[1][1], t[2][1] }));
    boxes.emplace_back(b, i);
    for(const Eigen::Vector3d& p : t)
      extent = (std::max)(extent, p.cwiseAbs().maxCoeff());
  }
  const double eps = 1e-9 * (std::max)(extent, 1.);

  // in_front[i] lists the faces drawn after i (in front of it where they overlap).
  std::vector<std::vector<Index> > in_front(n);
  auto relate = [&](const Box& a, const Box& b) {
    const std::size_t i = a.info(), j = b.info();
    const Page_triangle& s = triangles[faces[i]];
    const Page_triangle& t = triangles[faces[j]];
    const Polygon_on_page overlap = overlap_on_page(s, t);
    if(overlap.size() < 3)
      return;
    const double area = 0.5 * std::abs(twice_area(overlap));
    const double smaller = 0.5 * (std::min)(std::abs(page_det(s)), std::abs(page_det(t)));
    // Faces that share a side or a corner touch on the page without overlapping: only rounding area.
    if(!(area > 1e-6 * smaller) || !(area > 1e-12 * extent * extent))
      return;
    double u = 0, v = 0;
    for(const auto& p : overlap)
    {
      u += p[0];
      v += p[1];
    }
    u /= double(overlap.size());
    v /= double(overlap.size());
    double ws = 0, wt = 0;
    if(!depth_on_plane(s, u, v, ws) || !depth_on_plane(t, u, v, wt) || std::abs(ws - wt) <= eps)
      return;
    if(ws > wt)
      in_front[i].push_back(Index(j));
    else
      in_front[j].push_back(Index(i));
  };
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), relate);

  std::vector<char> related(n, 0);
  for(std::size_t i = 0; i < n; ++i)
    for(Index j : in_front[i])
      related[i] = related[j] = 1;
  // Tarjan lists the components that are drawn last first.
  std::vector<std::vector<Index> > components = strong_components(in_front);
  std::reverse(components.begin(), components.end());
  auto plane_of = [&](Index f) {
    const Page_triangle& t = triangles[f];
    Eigen::Vector3d normal = (t[1] - t[0]).cross(t[2] - t[0]);
    if(normal.norm() > 0)
      normal.normalize();
    return std::make_pair(normal, normal.dot(t[0]));
  };
  auto polygon_of = [&](Index f) {
    Drawn_polygon p;
    p.face = f;
    p.corners.assign(triangles[f].begin(), triangles[f].end());
    p.side.assign(flags[f].begin(), flags[f].end());
    return p;
  };
  std::vector<Drawn_polygon> order;
  order.reserve(n);
  for(const std::vector<Index>& component : components)
  {
    if(component.size() == 1)
    {
      order.push_back(polygon_of(faces[component.front()]));
      order.back().overlaps = related[component.front()] != 0;
      continue;
    }
    std::vector<Drawn_polygon> cycle;
    for(Index i : component)
      cycle.push_back(polygon_of(faces[i]));
    if(component.size() <= largest_split_cycle)
    {
      append_back_to_front(std::move(cycle), plane_of, eps, order, split);
      continue;
    }
    // A huge cycle (a mesh that crosses itself): by centroid depth, farthest first.
    auto depth = [](const Drawn_polygon& p) { return p.corners[0][2] + p.corners[1][2] + p.corners[2][2]; };
    std::sort(cycle.begin(), cycle.end(), [&](const Drawn_polygon& a, const Drawn_polygon& b) { return depth(a) > depth(b); });
    for(Drawn_polygon& p : cycle)
      order.push_back(std::move(p));
  }
  return order;
}

} // namespace Developable_common
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_COMMON_DEPTH_ORDER_H
