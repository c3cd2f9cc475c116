// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Shared by the tests of the package: meshes generated in code (open cylinder, truncated cone,
// flat grid, icosphere, bumpy blob), deterministic noise and point comparisons; the check macros
// are in developable_test_checks.h.

#ifndef DEVELOPABLE_TEST_MESHES_H
#define DEVELOPABLE_TEST_MESHES_H

#include "developable_test_checks.h"

#include <CGAL/Polygon_mesh_processing/developable_approximation.h>
#include <CGAL/Polygon_mesh_processing/angle_defects.h>

#include <CGAL/Surface_mesh.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>


namespace developable_test {

namespace PMP = CGAL::Polygon_mesh_processing;
namespace DA = CGAL::Polygon_mesh_processing::internal::Developable_approximation;

typedef Eigen::Vector3d Vec;

const double pi = 3.14159265358979323846;

// ------------------------------------------------------------------------------------------------
// Meshes as triangle soups (indexed, consistently oriented), turned into any Surface_mesh.

struct Soup
{
  std::vector<Vec> points;
  std::vector<std::array<std::size_t, 3>> triangles;
};

// A grid of (columns x rows) quads over the vertices point(i, j), i in [0, columns) if `closed`
// (the column i = columns is column 0) else [0, columns], j in [0, rows]; each quad is split along
// the same diagonal.
template <typename PointFunction>
Soup make_grid(std::size_t columns, std::size_t rows, bool closed, const PointFunction& point)
{
  Soup s;
  const std::size_t nu = closed ? columns : columns + 1;
  for(std::size_t j = 0; j <= rows; ++j)
    for(std::size_t i = 0; i < nu; ++i)
      s.points.push_back(point(i, j));
  auto index = [&](std::size_t i, std::size_t j) { return j * nu + (i % nu); };
  for(std::size_t j = 0; j < rows; ++j)
    for(std::size_t i = 0; i < columns; ++i)
    {
      const std::size_t a = index(i, j), b = index(i + 1, j), c = index(i + 1, j + 1), d = index(i, j + 1);
      s.triangles.push_back({ a, b, c });
      s.triangles.push_back({ a, c, d });
    }
  return s;
}

// Open cylinder of axis z, z in [0, height]: every vertex at distance `radius` from the axis.
inline Soup make_cylinder(std::size_t around = 48, std::size_t along = 24, double radius = 1,
                          double height = 2)
{
  return make_grid(around, along, true, [&](std::size_t i, std::size_t j) {
    const double t = 2 * pi * double(i) / double(around);
    return Vec{ radius * std::cos(t), radius * std::sin(t), height * double(j) / double(along) };
  });
}

// Truncated open cone: apex (0, 0, apex_height), radius `radius` at z = 0, z in [0, top].
struct Cone
{
  double radius = 1;
  double apex_height = 2;
  double top = 1.4; // radius 0.3 at the top

  double half_angle() const { return std::atan2(radius, apex_height); }
  // Signed distance of p to the (infinite) cone surface, exact for points near the surface.
  double distance(const Vec& p) const
  {
    const double rho = std::hypot(p[0], p[1]);
    const double a = half_angle();
    return rho * std::cos(a) - (apex_height - p[2]) * std::sin(a);
  }
};

inline Soup make_cone(const Cone& cone, std::size_t around = 48, std::size_t along = 24)
{
  return make_grid(around, along, true, [&](std::size_t i, std::size_t j) {
    const double t = 2 * pi * double(i) / double(around);
    const double z = cone.top * double(j) / double(along);
    const double rho = cone.radius * (cone.apex_height - z) / cone.apex_height;
    return Vec{ rho * std::cos(t), rho * std::sin(t), z };
  });
}

// Flat grid in the plane z = 0, [-1, 1]^2.
inline Soup make_plane(std::size_t n = 30)
{
  return make_grid(n, n, false, [&](std::size_t i, std::size_t j) {
    return Vec{ -1 + 2 * double(i) / double(n), -1 + 2 * double(j) / double(n), 0. };
  });
}

// Unit sphere: icosahedron subdivided `levels` times (each triangle into four), projected onto
// the sphere. 12 + 30 (4^k - 1) vertices: 162, 642, 2562 for k = 2, 3, 4.
inline Soup make_icosphere(int levels = 3)
{
  Soup s;
  const double g = (1 + std::sqrt(5.)) / 2;
  const Vec base[12] = { { -1, g, 0 }, { 1, g, 0 },  { -1, -g, 0 }, { 1, -g, 0 },
                         { 0, -1, g }, { 0, 1, g },  { 0, -1, -g }, { 0, 1, -g },
                         { g, 0, -1 }, { g, 0, 1 },  { -g, 0, -1 }, { -g, 0, 1 } };
  for(const Vec& p : base)
    s.points.push_back(p.normalized());
  s.triangles = { { 0, 11, 5 }, { 0, 5, 1 },  { 0, 1, 7 },   { 0, 7, 10 }, { 0, 10, 11 },
                  { 1, 5, 9 },  { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 },
                  { 3, 9, 4 },  { 3, 4, 2 },  { 3, 2, 6 },   { 3, 6, 8 },  { 3, 8, 9 },
                  { 4, 9, 5 },  { 2, 4, 11 }, { 6, 2, 10 },  { 8, 6, 7 },  { 9, 8, 1 } };
  for(int level = 0; level < levels; ++level)
  {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> midpoints;
    auto midpoint = [&](std::size_t a, std::size_t b) {
      const std::pair<std::size_t, std::size_t> key((std::min)(a, b), (std::max)(a, b));
      auto it = midpoints.find(key);
      if(it != midpoints.end())
        return it->second;
      s.points.push_back((0.5 * (s.points[a] + s.points[b])).normalized());
      midpoints[key] = s.points.size() - 1;
      return s.points.size() - 1;
    };
    std::vector<std::array<std::size_t, 3>> finer;
    for(const auto& t : s.triangles)
    {
      const std::size_t ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
      finer.push_back({ t[0], ab, ca });
      finer.push_back({ t[1], bc, ab });
      finer.push_back({ t[2], ca, bc });
      finer.push_back({ ab, bc, ca });
    }
    s.triangles.swap(finer);
  }
  return s;
}

// A blob: the icosphere with six radial Gaussian bumps (height `bump`) toward +-x, +-y, +-z and
// a smaller one toward (1, 1, 1).
inline double blob_radius(const Vec& direction, double bump = 0.3)
{
  const Vec centers[7] = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 }, { 0, 0, -1 },
                           Vec(1, 1, 1).normalized() };
  double r = 1;
  for(int i = 0; i < 7; ++i)
  {
    const Vec d = direction - centers[i];
    r += (i < 6 ? bump : 0.5 * bump) * std::exp(-d.squaredNorm() / 0.15);
  }
  return r;
}

inline Soup make_blob(int levels = 4, double bump = 0.3)
{
  Soup s = make_icosphere(levels);
  for(Vec& p : s.points)
    p = blob_radius(p, bump) * p;
  return s;
}

// Area-weighted vertex normals of a soup.
inline std::vector<Vec> vertex_normals(const Soup& s)
{
  std::vector<Vec> n(s.points.size(), Vec{ 0, 0, 0 });
  for(const auto& t : s.triangles)
  {
    const Vec c = (s.points[t[1]] - s.points[t[0]]).cross(s.points[t[2]] - s.points[t[0]]);
    for(std::size_t v : t)
      n[v] = n[v] + c;
  }
  for(Vec& v : n)
    if(v.norm() > 0)
      v.normalize();
  return n;
}

// Displaces every vertex along its normal by amplitude * u, u uniform in [-1, 1], from a
// std::mt19937 with a fixed seed (whose output the standard fixes; the mapping to [-1, 1] is
// done here, so the noise is the same on every platform).
inline Soup add_noise(Soup s, double amplitude, std::uint32_t seed = 20210705u)
{
  std::mt19937 generator(seed);
  const std::vector<Vec> normals = vertex_normals(s);
  for(std::size_t v = 0; v < s.points.size(); ++v)
  {
    const double u = 2 * (double(generator()) / 4294967295.) - 1;
    s.points[v] = s.points[v] + (amplitude * u) * normals[v];
  }
  return s;
}

template <typename Point>
CGAL::Surface_mesh<Point> to_surface_mesh(const Soup& s)
{
  typedef CGAL::Surface_mesh<Point> Mesh;
  Mesh m;
  std::vector<typename Mesh::Vertex_index> v;
  for(const Vec& p : s.points)
    v.push_back(m.add_vertex(Point(p[0], p[1], p[2])));
  for(const auto& t : s.triangles)
    m.add_face(v[t[0]], v[t[1]], v[t[2]]);
  return m;
}

// A 2 x 2 grid of quads (not triangulated), slightly bent.
template <typename Point>
CGAL::Surface_mesh<Point> make_quad_mesh()
{
  typedef CGAL::Surface_mesh<Point> Mesh;
  Mesh quads;
  std::vector<typename Mesh::Vertex_index> v;
  for(int j = 0; j < 3; ++j)
    for(int i = 0; i < 3; ++i)
      v.push_back(quads.add_vertex(Point(i, j, 0.1 * i * j)));
  for(int j = 0; j < 2; ++j)
    for(int i = 0; i < 2; ++i)
      quads.add_face(v[3 * j + i], v[3 * j + i + 1], v[3 * (j + 1) + i + 1], v[3 * (j + 1) + i]);
  return quads;
}

// A closed cone (pyramid) over a regular n-gon: the apex (0, 0, height) is vertex 0, then `rings`
// rings of `around` vertices, ring k (1 <= k <= rings) of radius radius * k / rings at height
// height * (1 - k / rings); the last ring is the open border. Every face lies in one of the n
// planar sectors of the pyramid, so every ring vertex is on a straight edge between two planes.
inline Soup make_cone_with_apex(std::size_t around = 32, std::size_t rings = 6, double radius = 1,
                                double height = 2)
{
  Soup s;
  s.points.push_back(Vec{ 0, 0, height });
  for(std::size_t k = 1; k <= rings; ++k)
    for(std::size_t i = 0; i < around; ++i)
    {
      const double t = 2 * pi * double(i) / double(around);
      const double r = radius * double(k) / double(rings);
      s.points.push_back(Vec{ r * std::cos(t), r * std::sin(t), height * (1 - double(k) / double(rings)) });
    }
  auto index = [&](std::size_t k, std::size_t i) { return 1 + (k - 1) * around + (i % around); };
  for(std::size_t i = 0; i < around; ++i)
    s.triangles.push_back({ 0, index(1, i), index(1, i + 1) });
  for(std::size_t k = 1; k < rings; ++k)
    for(std::size_t i = 0; i < around; ++i)
    {
      const std::size_t a = index(k, i), b = index(k + 1, i), c = index(k + 1, i + 1), d = index(k, i + 1);
      s.triangles.push_back({ a, b, c });
      s.triangles.push_back({ a, c, d });
    }
  return s;
}

// The cube [0, size]^3, outward oriented: 6 quads, or 12 triangles (each quad split along one
// diagonal). Vertex x + 2y + 4z is the corner (x, y, z) * size.
// Adds to `m` a bowtie: two fans of three triangles sharing only their centre (a non-manifold
// vertex, which the halfedge structure holds through the border). Returns the centre.
template <typename Point>
typename CGAL::Surface_mesh<Point>::Vertex_index add_bowtie(CGAL::Surface_mesh<Point>& m)
{
  typedef typename CGAL::Surface_mesh<Point>::Vertex_index Vertex;
  const Vertex c = m.add_vertex(Point(0, 0, 0));
  for(double side : { -1., 1. })
  {
    std::vector<Vertex> rim;
    for(int k = 0; k < 4; ++k)
      rim.push_back(m.add_vertex(Point(side * (1 + 0.3 * k), 0.6 * (k - 1.5), 0.2 * side * k)));
    for(int k = 0; k + 1 < 4; ++k)
      side > 0 ? m.add_face(c, rim[k], rim[k + 1]) : m.add_face(c, rim[k + 1], rim[k]);
  }
  return c;
}

template <typename Point>
CGAL::Surface_mesh<Point> make_cube(double size = 1, bool triangulated = true)
{
  typedef CGAL::Surface_mesh<Point> Mesh;
  Mesh cube;
  std::vector<typename Mesh::Vertex_index> v;
  for(int i = 0; i < 8; ++i)
    v.push_back(cube.add_vertex(Point(size * (i & 1), size * ((i >> 1) & 1), size * ((i >> 2) & 1))));
  const int quads[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 },
                            { 2, 6, 7, 3 }, { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
  for(const auto& q : quads)
  {
    if(triangulated)
    {
      cube.add_face(v[q[0]], v[q[1]], v[q[2]]);
      cube.add_face(v[q[0]], v[q[2]], v[q[3]]);
    }
    else
      cube.add_face(v[q[0]], v[q[1]], v[q[2]], v[q[3]]);
  }
  return cube;
}

// ------------------------------------------------------------------------------------------------
// Measurements on meshes.

template <typename Mesh>
std::vector<Vec> points_of(const Mesh& m)
{
  std::vector<Vec> out;
  for(auto v : vertices(m))
  {
    const auto& p = get(CGAL::vertex_point, m, v);
    out.push_back(Vec{ CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()) });
  }
  return out;
}

// The vertex indices of every face, in the order of faces(m): equal before and after a call
// exactly when the connectivity is unchanged (Surface_mesh indices).
template <typename Mesh>
std::vector<std::array<std::size_t, 3>> faces_of(const Mesh& m)
{
  std::vector<std::array<std::size_t, 3>> out;
  for(auto f : faces(m))
  {
    std::array<std::size_t, 3> t{ 0, 0, 0 };
    int k = 0;
    for(auto v : vertices_around_face(halfedge(f, m), m))
      if(k < 3)
        t[std::size_t(k++)] = v.idx();
    out.push_back(t);
  }
  return out;
}

// True if the two lists have the same size and bit-identical coordinates.
inline bool bitwise_equal(const std::vector<Vec>& a, const std::vector<Vec>& b)
{
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec)) == 0);
}

inline double max_distance(const std::vector<Vec>& a, const std::vector<Vec>& b)
{
  if(a.size() != b.size())
    return HUGE_VAL;
  double d = 0;
  for(std::size_t i = 0; i < a.size(); ++i)
    d = (std::max)(d, (a[i] - b[i]).norm());
  return d;
}

template <typename Mesh>
PMP::Angle_defect_statistics defect_statistics(const Mesh& m)
{
  return PMP::angle_defect_statistics(m);
}

// A shorthand for the reports.
inline std::ostream& operator<<(std::ostream& out, const PMP::Angle_defect_statistics& s)
{
  return out << "mean " << s.mean << " median " << s.median << " p90 " << s.percentile_90
             << " max " << s.max << " (" << s.number_of_interior_vertices << " vertices)";
}

// The path of one of CGAL's demo meshes (Debian package libcgal-demo, unpacked by the build and
// found through CGAL::data_file_path()). A missing file fails the test: the set-up installs them.
inline std::string demo_mesh_path(const std::string& name)
{
  const std::string path = CGAL::data_file_path("meshes/" + name);
  DA_CHECK_MSG(std::ifstream(path).good(), "CGAL's demo mesh " << path << " exists (set CGAL_DATA_DIR to CGAL's data folder)");
  return path;
}

inline std::string describe(const PMP::Developable_approximation_result& r)
{
  std::ostringstream out;
  out << PMP::to_string(r.status) << ", " << r.number_of_iterations << " iterations"
      << (r.converged ? ", converged" : "") << (r.stopped_by_visitor ? ", stopped by visitor" : "")
      << ", last displacement " << r.max_displacement;
  if(!r.message.empty())
    out << ", message: " << r.message;
  return out.str();
}

} // namespace developable_test

#endif // DEVELOPABLE_TEST_MESHES_H
