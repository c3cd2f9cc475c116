// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// An independent check of flat pieces: from a triangle mesh, its vertex points, a patch id per
// face, a seam flag per edge and a flat point per corner (halfedge h of a face: target(h) in the
// piece of face(h)) ALONE, it recomputes per patch
// - the strain |l_2D / l_3D - 1| of every side of every face (sides of zero 3D length skipped),
//   and whether the two faces of every inner edge put its two ends at the same flat points (a
//   piece that is not torn);
// - the orientation of every flat triangle, with CGAL's exact predicates: counterclockwise is
//   required for faces of positive 3D area (exactly: three points not collinear);
// - the outline, rebuilt from the boundary sides (across a mesh border, another patch or a seam),
//   chained by (vertex, flat point): a disk has exactly one loop that passes each such corner once,
//   faces connected through inner edges, and V - E + F = 1 in the flat piece; the loop must be a
//   simple polygon (CGAL::is_simple_2, exact predicates).
//
// Why independent: it includes nothing of the package, only BGL traversal and CGAL's kernel and
// polygon functions; it numbers vertices and faces itself and compares flat points exactly, so a
// bug in the package's measuring code cannot hide a bad piece from it.

#ifndef FLAT_PIECES_CHECKER_H
#define FLAT_PIECES_CHECKER_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <boost/functional/hash.hpp>
#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace flat_pieces_checker {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2 Point_2;
typedef K::Point_3 Point_3;

const std::size_t none = std::size_t(-1);

// What the checker found for one patch.
struct Piece_check
{
  long long patch_id = 0;
  std::size_t number_of_faces = 0;
  std::size_t number_of_zero_area_faces = 0;  // 3D points collinear: no orientation required
  double area = 0;                            // in 3D
  double unfolded_area = 0;                   // signed, of the flat triangles
  double max_edge_strain = 0;                 // over every side of every face (infinity if not finite)
  std::size_t number_of_torn_edges = 0;       // inner edges whose two faces disagree on a flat end
  double largest_tear = 0;                    // the largest distance between two such flat ends
  std::size_t number_of_clockwise_faces = 0;  // among faces of positive 3D area
  std::size_t number_of_collinear_faces = 0;  // flat triangle degenerate, among faces of positive area
  std::size_t number_of_non_finite_corners = 0; // a NaN or infinite flat or 3D coordinate
  std::size_t number_of_outline_sides = 0;
  std::size_t number_of_outline_loops = 0;    // closed loops of boundary sides
  bool outline_is_closed = false;             // every boundary side has a successor
  bool corners_on_outline_once = false;       // each (vertex, flat point) starts and ends one side at most
  bool faces_connected = false;               // through inner edges
  long euler_characteristic = 0;              // V - E + F of the flat piece
  bool is_disk = false;
  bool outline_is_simple = false;             // the single loop is a simple polygon

  bool has_positive_area_face() const { return number_of_zero_area_faces < number_of_faces; }
  std::size_t number_of_flipped_faces() const { return number_of_clockwise_faces + number_of_collinear_faces; }
  // A disk, not torn, no flipped or degenerate triangle, a simple outline, strains within `bound`.
  bool within(double bound) const
  {
    return is_disk && outline_is_simple && number_of_torn_edges == 0 && number_of_flipped_faces() == 0 &&
           number_of_non_finite_corners == 0 && max_edge_strain <= bound;
  }
};

// What the checker found for the whole mesh: one entry per patch id, in increasing id order.
struct Flat_pieces_check
{
  std::vector<Piece_check> pieces;
  std::size_t number_of_faces = 0;
  double max_edge_strain = 0;

  // Every piece within `bound`; with `excuse_zero_area_faces`, a piece made of zero-area faces
  // only (which the promise allows to fail) is not counted.
  bool within_strain_bound(double bound, bool excuse_zero_area_faces = false) const
  {
    for(const Piece_check& p : pieces)
      if(!p.within(bound) && !(excuse_zero_area_faces && !p.has_positive_area_face()))
        return false;
    return number_of_faces > 0;
  }
  const Piece_check* piece(long long patch_id) const
  {
    for(const Piece_check& p : pieces)
      if(p.patch_id == patch_id)
        return &p;
    return nullptr;
  }
  std::size_t number_of_torn_edges() const { return sum(&Piece_check::number_of_torn_edges); }
  std::size_t number_of_clockwise_faces() const { return sum(&Piece_check::number_of_clockwise_faces); }
  std::size_t number_of_collinear_faces() const { return sum(&Piece_check::number_of_collinear_faces); }
  std::size_t number_of_non_disks() const { return count([](const Piece_check& p) { return !p.is_disk; }); }
  std::size_t number_of_non_simple_outlines() const
  {
    return count([](const Piece_check& p) { return !p.outline_is_simple; });
  }
  // One line for the test output.
  std::string summary() const
  {
    std::ostringstream out;
    out << pieces.size() << " pieces, max strain " << max_edge_strain << ", " << number_of_torn_edges()
        << " torn edges, " << number_of_clockwise_faces() << " clockwise and " << number_of_collinear_faces()
        << " collinear triangles, " << number_of_non_disks() << " non-disks, " << number_of_non_simple_outlines()
        << " non-simple outlines";
    return out.str();
  }

private:
  std::size_t count(bool (*property)(const Piece_check&)) const
  {
    return std::size_t(std::count_if(pieces.begin(), pieces.end(), property));
  }
  std::size_t sum(std::size_t Piece_check::*field) const
  {
    std::size_t n = 0;
    for(const Piece_check& p : pieces)
      n += p.*field;
    return n;
  }
};

namespace detail {

// A corner of a flat piece: a vertex at a flat point (a vertex on a seam has several).
struct Corner
{
  std::size_t vertex;
  double x, y;
  bool operator<(const Corner& c) const
  {
    return vertex != c.vertex ? vertex < c.vertex : x != c.x ? x < c.x : y < c.y;
  }
  bool operator==(const Corner& c) const { return vertex == c.vertex && x == c.x && y == c.y; }
};

// One face read from the maps. Corner k is the target of the k-th halfedge of the face; side k
// goes from corner (k + 2) % 3 to corner k.
struct Flat_face
{
  long long patch = 0;
  std::array<std::size_t, 3> vertex{};
  std::array<Point_3, 3> point;
  std::array<Point_2, 3> uv;
  std::array<std::size_t, 3> across{ { none, none, none } };  // the face across side k, or none
  std::array<int, 3> across_side{ { -1, -1, -1 } };           // the side of that face
  std::array<bool, 3> cut{ { false, false, false } };         // side k is on a seam
};

inline int previous(int k) { return (k + 2) % 3; }

// (NaN, which has no order, is read as infinity: such a corner fails the piece anyway.)
inline Corner corner(const Flat_face& f, int k)
{
  auto ordered = [](double x) { return std::isnan(x) ? std::numeric_limits<double>::infinity() : x; };
  return Corner{ f.vertex[std::size_t(k)], ordered(f.uv[std::size_t(k)].x()), ordered(f.uv[std::size_t(k)].y()) };
}

inline double distance(const Point_2& a, const Point_2& b) { return std::sqrt(CGAL::squared_distance(a, b)); }
inline double distance(const Point_3& a, const Point_3& b) { return std::sqrt(CGAL::squared_distance(a, b)); }

inline bool is_finite(const Point_2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }
inline bool is_finite(const Point_3& p) { return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()); }

// Side k of face i lies inside its patch: another face of the same patch across it, not a seam.
inline bool is_inner_side(const std::vector<Flat_face>& faces, std::size_t i, int k)
{
  const Flat_face& f = faces[i];
  const std::size_t g = f.across[std::size_t(k)];
  return g != none && !f.cut[std::size_t(k)] && faces[g].patch == f.patch;
}

template <typename Descriptor>
std::size_t number_of(std::unordered_map<Descriptor, std::size_t, boost::hash<Descriptor> >& numbers, Descriptor d)
{
  return numbers.emplace(d, numbers.size()).first->second;
}

// Reads every face of the mesh with its points, flat points, patch, neighbours and seams.
template <typename Mesh, typename VertexPointMap, typename PatchMap, typename SeamMap, typename UVMap>
std::vector<Flat_face> read_faces(const Mesh& mesh, const VertexPointMap& vpm, const PatchMap& patch,
                                  const SeamMap& seam, const UVMap& uv)
{
  typedef typename boost::graph_traits<Mesh>::face_descriptor face_descriptor;
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<Mesh>::halfedge_descriptor halfedge_descriptor;
  std::unordered_map<face_descriptor, std::size_t, boost::hash<face_descriptor> > face_number;
  std::unordered_map<vertex_descriptor, std::size_t, boost::hash<vertex_descriptor> > vertex_number;
  std::vector<std::array<halfedge_descriptor, 3> > halfedges_of;
  std::vector<Flat_face> flat_faces;
  for(face_descriptor fd : faces(mesh))
  {
    number_of(face_number, fd);
    Flat_face f;
    f.patch = static_cast<long long>(get(patch, fd));
    std::array<halfedge_descriptor, 3> hs;
    int k = 0;
    for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(fd, mesh), mesh))
    {
      if(k == 3)
        break; // not a triangle: read the first three corners
      const auto& p = get(vpm, target(h, mesh));
      const auto& q = get(uv, h);
      f.vertex[std::size_t(k)] = number_of(vertex_number, target(h, mesh));
      f.point[std::size_t(k)] = Point_3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
      f.uv[std::size_t(k)] = Point_2(CGAL::to_double(q.x()), CGAL::to_double(q.y()));
      f.cut[std::size_t(k)] = bool(get(seam, edge(h, mesh)));
      hs[std::size_t(k++)] = h;
    }
    flat_faces.push_back(f);
    halfedges_of.push_back(hs);
  }
  for(std::size_t i = 0; i < flat_faces.size(); ++i)
    for(int k = 0; k < 3; ++k)
    {
      const halfedge_descriptor o = opposite(halfedges_of[i][std::size_t(k)], mesh);
      if(is_border(o, mesh))
        continue;
      const std::size_t g = face_number.at(face(o, mesh));
      for(int j = 0; j < 3; ++j)
        if(halfedges_of[g][std::size_t(j)] == o)
        {
          flat_faces[i].across[std::size_t(k)] = g;
          flat_faces[i].across_side[std::size_t(k)] = j;
        }
    }
  return flat_faces;
}

// The faces of every patch, by increasing patch id.
inline std::map<long long, std::vector<std::size_t> > faces_by_patch(const std::vector<Flat_face>& faces)
{
  std::map<long long, std::vector<std::size_t> > patches;
  for(std::size_t i = 0; i < faces.size(); ++i)
    patches[faces[i].patch].push_back(i);
  return patches;
}

// The largest |l_2D / l_3D - 1| over every side of every face (infinity for a non-finite one).
inline void measure_strains(const std::vector<Flat_face>& faces, const std::vector<std::size_t>& piece, Piece_check& r)
{
  for(std::size_t i : piece)
    for(int k = 0; k < 3; ++k)
    {
      const Flat_face& f = faces[i];
      const double length_3d = distance(f.point[std::size_t(previous(k))], f.point[std::size_t(k)]);
      if(!(length_3d > 0))
        continue;
      double strain = std::abs(distance(f.uv[std::size_t(previous(k))], f.uv[std::size_t(k)]) / length_3d - 1);
      if(!std::isfinite(strain))
        strain = std::numeric_limits<double>::infinity();
      r.max_edge_strain = (std::max)(r.max_edge_strain, strain);
    }
}

// The areas, and the orientation of every flat triangle with exact predicates.
inline void measure_orientations(const std::vector<Flat_face>& faces, const std::vector<std::size_t>& piece,
                                 Piece_check& r)
{
  for(std::size_t i : piece)
  {
    const Flat_face& f = faces[i];
    r.area += std::sqrt(CGAL::squared_area(f.point[0], f.point[1], f.point[2]));
    std::size_t non_finite = 0;
    for(std::size_t k = 0; k < 3; ++k)
      non_finite += !is_finite(f.uv[k]) || !is_finite(f.point[k]);
    r.number_of_non_finite_corners += non_finite;
    if(non_finite > 0)
      continue;
    r.unfolded_area += CGAL::area(f.uv[0], f.uv[1], f.uv[2]);
    if(CGAL::collinear(f.point[0], f.point[1], f.point[2]))
    {
      ++r.number_of_zero_area_faces;
      continue;
    }
    const CGAL::Orientation o = CGAL::orientation(f.uv[0], f.uv[1], f.uv[2]);
    if(o == CGAL::CLOCKWISE)
      ++r.number_of_clockwise_faces;
    else if(o == CGAL::COLLINEAR)
      ++r.number_of_collinear_faces;
  }
}

// Every inner edge: the two faces put each of its ends at the same flat point (exactly).
inline void find_tears(const std::vector<Flat_face>& faces, const std::vector<std::size_t>& piece, Piece_check& r)
{
  for(std::size_t i : piece)
    for(int k = 0; k < 3; ++k)
    {
      const std::size_t g = faces[i].across[std::size_t(k)];
      if(!is_inner_side(faces, i, k) || g < i)
        continue; // each inner edge once
      const Flat_face& f = faces[i];
      const int j = faces[i].across_side[std::size_t(k)];
      // Side k of f runs from corner k-1 to corner k; side j of g runs back.
      const Point_2& f_start = f.uv[std::size_t(previous(k))];
      const Point_2& f_end = f.uv[std::size_t(k)];
      const Point_2& g_start = faces[g].uv[std::size_t(previous(j))];
      const Point_2& g_end = faces[g].uv[std::size_t(j)];
      if(f_start == g_end && f_end == g_start)
        continue;
      ++r.number_of_torn_edges;
      const double gap = (std::max)(distance(f_start, g_end), distance(f_end, g_start));
      r.largest_tear = std::isnan(gap) ? std::numeric_limits<double>::infinity() : (std::max)(r.largest_tear, gap);
    }
}

// Whether the faces of the piece are connected through its inner edges.
inline bool faces_connected(const std::vector<Flat_face>& faces, const std::vector<std::size_t>& piece)
{
  std::set<std::size_t> reached{ piece.front() };
  std::vector<std::size_t> stack{ piece.front() };
  while(!stack.empty())
  {
    const std::size_t i = stack.back();
    stack.pop_back();
    for(int k = 0; k < 3; ++k)
      if(is_inner_side(faces, i, k) && reached.insert(faces[i].across[std::size_t(k)]).second)
        stack.push_back(faces[i].across[std::size_t(k)]);
  }
  return reached.size() == piece.size();
}

// V - E + F of the flat piece: V its distinct corners, E its distinct pairs of corners joined by a side.
inline long euler_characteristic(const std::vector<Flat_face>& faces, const std::vector<std::size_t>& piece)
{
  std::set<Corner> corners;
  std::set<std::pair<Corner, Corner> > sides;
  for(std::size_t i : piece)
    for(int k = 0; k < 3; ++k)
    {
      const Corner a = corner(faces[i], previous(k)), b = corner(faces[i], k);
      corners.insert(b);
      sides.insert(b < a ? std::make_pair(b, a) : std::make_pair(a, b));
    }
  return long(corners.size()) - long(sides.size()) + long(piece.size());
}

// The boundary sides (across a border, another patch or a seam) chained into loops: side s is
// followed by the side that starts at the corner where s ends. Fills the outline fields of `r` and
// returns the flat points of the loop if there is exactly one.
inline std::vector<Point_2> chain_outline(const std::vector<Flat_face>& faces, const std::vector<std::size_t>& piece,
                                          Piece_check& r)
{
  std::vector<std::pair<Corner, Corner> > sides;
  std::vector<Point_2> starts;
  for(std::size_t i : piece)
    for(int k = 0; k < 3; ++k)
      if(!is_inner_side(faces, i, k))
      {
        sides.emplace_back(corner(faces[i], previous(k)), corner(faces[i], k));
        starts.push_back(faces[i].uv[std::size_t(previous(k))]);
      }
  r.number_of_outline_sides = sides.size();
  std::map<Corner, std::size_t> side_starting_at;
  std::set<Corner> ends;
  r.corners_on_outline_once = true;
  for(std::size_t s = 0; s < sides.size(); ++s)
  {
    r.corners_on_outline_once = side_starting_at.emplace(sides[s].first, s).second && r.corners_on_outline_once;
    r.corners_on_outline_once = ends.insert(sides[s].second).second && r.corners_on_outline_once;
  }
  r.outline_is_closed = true;
  std::vector<char> visited(sides.size(), 0);
  std::vector<Point_2> loop;
  for(std::size_t first = 0; first < sides.size(); ++first)
  {
    if(visited[first])
      continue;
    loop.clear();
    std::size_t s = first;
    while(s != none && !visited[s])
    {
      visited[s] = 1;
      loop.push_back(starts[s]);
      const auto next = side_starting_at.find(sides[s].second);
      s = next == side_starting_at.end() ? none : next->second;
    }
    if(s == first)
      ++r.number_of_outline_loops;
    else
      r.outline_is_closed = false;
  }
  if(!(r.outline_is_closed && r.number_of_outline_loops == 1))
    loop.clear();
  return loop;
}

// The simplicity of the loop, by CGAL's sweep with exact predicates.
inline bool is_simple_loop(const std::vector<Point_2>& loop)
{
  if(loop.size() < 3 || !std::all_of(loop.begin(), loop.end(), [](const Point_2& p) { return is_finite(p); }))
    return false;
  return CGAL::is_simple_2(loop.begin(), loop.end(), K());
}

inline Piece_check check_piece(const std::vector<Flat_face>& faces, long long patch_id,
                               const std::vector<std::size_t>& piece)
{
  Piece_check r;
  r.patch_id = patch_id;
  r.number_of_faces = piece.size();
  measure_strains(faces, piece, r);
  measure_orientations(faces, piece, r);
  find_tears(faces, piece, r);
  r.faces_connected = faces_connected(faces, piece);
  r.euler_characteristic = euler_characteristic(faces, piece);
  const std::vector<Point_2> loop = chain_outline(faces, piece, r);
  r.is_disk = r.outline_is_closed && r.number_of_outline_loops == 1 && r.corners_on_outline_once &&
              r.faces_connected && r.euler_characteristic == 1;
  r.outline_is_simple = !loop.empty() && is_simple_loop(loop);
  return r;
}

} // namespace detail

// Checks every flat piece of `mesh`: `patch` gives the patch id of every face, `seam` whether an
// edge is cut (needed inside a patch only: edges between patches and borders are cut anyway),
// `uv` the flat point of target(h) in the piece of face(h) for every halfedge h of a face.
template <typename Mesh, typename VertexPointMap, typename PatchMap, typename SeamMap, typename UVMap>
Flat_pieces_check check_flat_pieces(const Mesh& mesh, const VertexPointMap& vpm, const PatchMap& patch,
                                    const SeamMap& seam, const UVMap& uv)
{
  const std::vector<detail::Flat_face> faces = detail::read_faces(mesh, vpm, patch, seam, uv);
  Flat_pieces_check result;
  result.number_of_faces = faces.size();
  for(const auto& piece : detail::faces_by_patch(faces))
  {
    result.pieces.push_back(detail::check_piece(faces, piece.first, piece.second));
    result.max_edge_strain = (std::max)(result.max_edge_strain, result.pieces.back().max_edge_strain);
  }
  return result;
}

template <typename Mesh, typename PatchMap, typename SeamMap, typename UVMap>
Flat_pieces_check check_flat_pieces(const Mesh& mesh, const PatchMap& patch, const SeamMap& seam, const UVMap& uv)
{
  return check_flat_pieces(mesh, get(CGAL::vertex_point, mesh), patch, seam, uv);
}

} // namespace flat_pieces_checker

#endif // FLAT_PIECES_CHECKER_H
