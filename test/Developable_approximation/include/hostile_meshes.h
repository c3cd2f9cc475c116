// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Random hostile meshes for the fuzz tests: triangle soups made into meshes the way a user would
// (CGAL's soup repair and orientation), and generated meshes with noise, collapsed vertices,
// scales and offsets.

#ifndef DEVELOPABLE_TEST_HOSTILE_MESHES_H
#define DEVELOPABLE_TEST_HOSTILE_MESHES_H

#include "developable_test_meshes.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace developable_test {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Hostile_kernel;
typedef CGAL::Surface_mesh<Hostile_kernel::Point_3> Hostile_mesh;

struct Fuzzer
{
  std::mt19937_64 random;
  explicit Fuzzer(std::uint64_t seed) : random(seed) {}

  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(random); }
  std::size_t below(std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(random); }
  bool chance(double p) { return uniform(0, 1) < p; }

  // A random soup, repaired, oriented and made a mesh (possibly empty, possibly with borders,
  // non-manifold vertices split by the orientation, several components).
  Hostile_mesh soup_mesh()
  {
    std::vector<Hostile_kernel::Point_3> points;
    const std::size_t n = 3 + below(30);
    for(std::size_t i = 0; i < n; ++i)
      points.emplace_back(uniform(-1, 1), uniform(-1, 1), chance(0.3) ? 0. : uniform(-1, 1));
    std::vector<std::vector<std::size_t>> polygons;
    const std::size_t m = 1 + below(3 * n);
    for(std::size_t t = 0; t < m; ++t)
      polygons.push_back({ below(n), below(n), below(n) });
    PMP::repair_polygon_soup(points, polygons);
    PMP::orient_polygon_soup(points, polygons);
    Hostile_mesh mesh;
    if(PMP::is_polygon_soup_a_polygon_mesh(polygons))
      PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
    return mesh;
  }

  Hostile_mesh generated_mesh()
  {
    Soup soup;
    switch(below(3))
    {
      case 0: soup = make_plane(2 + below(6)); break;
      case 1: soup = make_cylinder(3 + below(12), 1 + below(6)); break;
      default: soup = make_icosphere(int(below(2)));
    }
    soup = add_noise(soup, uniform(0, 0.05), std::uint32_t(random()));
    Hostile_mesh mesh = to_surface_mesh<Hostile_kernel::Point_3>(soup);
    // Collapsed vertices: onto a neighbour, or onto the midpoint of an edge.
    const std::size_t collapsed = chance(0.5) ? below(4) : 0;
    for(std::size_t k = 0; k < collapsed; ++k)
    {
      const Hostile_mesh::Vertex_index v(Hostile_mesh::size_type(below(num_vertices(mesh))));
      const Hostile_mesh::Halfedge_index h = halfedge(v, mesh);
      const Hostile_kernel::Point_3 a = mesh.point(source(h, mesh)), b = mesh.point(target(next(h, mesh), mesh));
      mesh.point(v) = chance(0.5) ? a : CGAL::midpoint(a, b);
    }
    return mesh;
  }

  void transform(Hostile_mesh& mesh, double largest_exponent = 6)
  {
    const double scale = chance(0.2) ? std::pow(10., uniform(-largest_exponent, largest_exponent)) : 1.;
    const Hostile_kernel::Vector_3 offset = chance(0.2) ? Hostile_kernel::Vector_3(uniform(-1e7, 1e7), uniform(-1e7, 1e7), uniform(-1e7, 1e7))
                                           : Hostile_kernel::Vector_3(0, 0, 0);
    for(Hostile_mesh::Vertex_index v : vertices(mesh))
      mesh.point(v) = CGAL::ORIGIN + scale * (mesh.point(v) - CGAL::ORIGIN) + offset;
  }
};

} // namespace developable_test

#endif // DEVELOPABLE_TEST_HOSTILE_MESHES_H
