// Properties of the measures, against closed forms:
// - angle_defects() / angle_defect_statistics(): pi/2 at every corner of a cube (triangulated or
//   made of quads); Gauss-Bonnet (signed defects add up to 4 pi) on a closed icosphere; 0 at the
//   interior vertices of an open cylinder, of a cone and of a plane, whose border vertices are left
//   out (counted exactly); 2 pi - n theta at the apex of an n-sided cone; the threshold moves the
//   developable fraction exactly across a known defect; non-manifold and isolated vertices are
//   left out and their map values untouched;
// - surface_deviation(): 0 for identical meshes; the offset of a translated plane; 0.1 from a
//   sphere scaled by 1.1 to the sphere, and the reference-to-mesh side between exact bounds; the
//   two one-sided distances not swapped (a small patch of a large plane); the diagonal of a unit
//   cube; the error bound followed; each mesh's vertex_point_map honoured; every bad input
//   refused with its own status, a message and zero figures; Polyhedron_3 and exact constructions
//   give the same; a pair on which an internal assertion of CGAL's Hausdorff code fails (with
//   CGAL's assertions on) is measured without assertions;
// - both: bad input (no face, a broken halfedge structure, a NaN coordinate, an invalid
//   threshold) refused with its status, the output map untouched.

// GCC 12 at -O2 warns that a default Sphere_3 "may be used uninitialized" in CGAL 5.5.1's
// Epic_converter, inlined into the distance queries of any AABB tree over Epeck points (CGAL's
// own bounded_error_Hausdorff_distance() alone gives it): a false positive in CGAL's headers.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include "developable_test_meshes.h"

#include <CGAL/Polygon_mesh_processing/angle_defects.h>
#include <CGAL/Polygon_mesh_processing/surface_deviation.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/helpers.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Exact_predicates_exact_constructions_kernel EK;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CGAL::Surface_mesh<EK::Point_3> Exact_mesh;
typedef CGAL::Polyhedron_3<K> Polyhedron;
typedef Mesh::Vertex_index Vertex;
using namespace developable_test;

namespace {

const double sentinel = -12345; // a map value angle_defects() must not touch

Mesh mesh_of(const Soup& s) { return to_surface_mesh<K::Point_3>(s); }

Soup translated(Soup s, const Vec& t)
{
  for(Vec& p : s.points)
    p += t;
  return s;
}

Soup scaled(Soup s, double factor)
{
  for(Vec& p : s.points)
    p *= factor;
  return s;
}

// The signed defects of the interior vertices, the others holding `sentinel`.
Mesh::Property_map<Vertex, double> defect_map(Mesh& m, std::size_t& count)
{
  auto map = m.add_property_map<Vertex, double>("v:test_defect", sentinel).first;
  count = PMP::angle_defects(m, map).number_of_interior_vertices;
  return map;
}

// ------------------------------------------------------------------------------------------------
// Angle defects.

void cube_corners_have_defect_half_pi()
{
  section("angle defects: cube corners are pi/2, with triangles or quads");
  for(bool triangulated : { true, false })
  {
    Mesh cube = make_cube<K::Point_3>(1, triangulated);
    DA_CHECK_EQ(num_faces(cube), std::size_t(triangulated ? 12 : 6));
    std::size_t count = 0;
    const auto defects = defect_map(cube, count);
    DA_CHECK_EQ(count, std::size_t(8));
    double worst = 0;
    for(Vertex v : vertices(cube))
      worst = (std::max)(worst, std::abs(defects[v] - pi / 2)); // signed: +pi/2, convex
    DA_CHECK_MSG(worst < 1e-12, (triangulated ? "triangles" : "quads") << ": max |defect - pi/2| = " << worst);

    const PMP::Angle_defect_statistics s = PMP::angle_defect_statistics(cube);
    DA_CHECK_EQ(s.number_of_interior_vertices, std::size_t(8));
    DA_CHECK_EQ(s.number_of_developable_vertices, std::size_t(0));
    DA_CHECK_EQ(s.developable_fraction, 0.);
    DA_CHECK_MSG(std::abs(s.total - 4 * pi) < 1e-12, "total " << s.total << " vs 4 pi");
    DA_CHECK_MSG(std::abs(s.mean - pi / 2) < 1e-12 && std::abs(s.median - pi / 2) < 1e-12 &&
                   std::abs(s.percentile_90 - pi / 2) < 1e-12 && std::abs(s.max - pi / 2) < 1e-12,
                 s);
  }
}

void closed_icosphere_satisfies_gauss_bonnet()
{
  section("angle defects: closed icosphere, signed defects add up to 4 pi (Gauss-Bonnet)");
  for(int levels : { 1, 3 })
  {
    Mesh sphere = mesh_of(make_icosphere(levels));
    std::size_t count = 0;
    const auto defects = defect_map(sphere, count);
    DA_CHECK_EQ(count, num_vertices(sphere)); // closed: every vertex is interior
    double sum = 0, smallest = HUGE_VAL;
    for(Vertex v : vertices(sphere))
    {
      sum += defects[v];
      smallest = (std::min)(smallest, defects[v]);
    }
    DA_CHECK_MSG(std::abs(sum - 4 * pi) < 1e-9, levels << " levels: sum " << sum << ", 4 pi = " << 4 * pi);
    DA_CHECK_MSG(smallest > 0, "convex: smallest signed defect " << smallest);
    const PMP::Angle_defect_statistics s = PMP::angle_defect_statistics(sphere);
    DA_CHECK_MSG(std::abs(s.total - 4 * pi) < 1e-9, "statistics total " << s.total);
  }
}

void flat_interiors_and_excluded_borders()
{
  section("angle defects: cylinder, cones and plane are flat inside; borders left out");
  {
    const std::size_t around = 48, along = 24;
    Mesh cylinder = mesh_of(make_cylinder(around, along));
    std::size_t count = 0;
    const auto defects = defect_map(cylinder, count);
    DA_CHECK_EQ(count, around * (along - 1)); // the rows j = 0 and j = along are borders
    double worst = 0;
    std::size_t untouched = 0;
    for(Vertex v : vertices(cylinder))
    {
      if(is_border(v, cylinder))
        untouched += defects[v] == sentinel;
      else
        worst = (std::max)(worst, std::abs(defects[v]));
    }
    DA_CHECK_EQ(untouched, 2 * around);
    DA_CHECK_MSG(worst < 1e-12, "cylinder: max |interior defect| = " << worst);
    const PMP::Angle_defect_statistics s = PMP::angle_defect_statistics(cylinder);
    DA_CHECK_EQ(s.number_of_interior_vertices, around * (along - 1));
    DA_CHECK_EQ(s.developable_fraction, 1.);
  }
  {
    // The vertices of the truncated cone lie on its rulings, between planar strips.
    const std::size_t around = 48, along = 24;
    Mesh cone = mesh_of(make_cone(Cone(), around, along));
    std::size_t count = 0;
    const auto defects = defect_map(cone, count);
    DA_CHECK_EQ(count, around * (along - 1));
    double worst = 0;
    for(Vertex v : vertices(cone))
      if(!is_border(v, cone))
        worst = (std::max)(worst, std::abs(defects[v]));
    DA_CHECK_MSG(worst < 1e-12, "truncated cone: max |interior defect| = " << worst);
  }
  {
    const std::size_t n = 30;
    Mesh plane = mesh_of(make_plane(n));
    const PMP::Angle_defect_statistics s = PMP::angle_defect_statistics(plane);
    DA_CHECK_EQ(s.number_of_interior_vertices, (n - 1) * (n - 1));
    DA_CHECK_EQ(s.developable_fraction, 1.);
    DA_CHECK_MSG(s.max < 1e-12, s);
    // "below the threshold" is strict: with threshold 0 nothing is developable.
    const PMP::Angle_defect_statistics none =
      PMP::angle_defect_statistics(plane, CGAL::parameters::angle_defect_threshold(0));
    DA_CHECK_EQ(none.developable_fraction, 0.);
  }
}

void cone_apex_has_the_discrete_defect()
{
  section("angle defects: apex of an n-sided cone is 2 pi - n theta, the rings are flat");
  // theta, the angle of each apex face, is 2 asin(sin(alpha) sin(pi / n)) for the half-angle alpha
  // (half the chord over the slant length); as n grows, 2 pi - n theta tends to the smooth
  // cone's 2 pi (1 - sin(alpha)).
  const double radius = 1, height = 2;
  const double sin_alpha = radius / std::hypot(radius, height);
  double previous_gap = HUGE_VAL;
  for(std::size_t n : { std::size_t(5), std::size_t(16), std::size_t(64) })
  {
    const std::size_t rings = 6;
    Mesh cone = mesh_of(make_cone_with_apex(n, rings, radius, height));
    DA_CHECK_EQ(num_faces(cone), n * (2 * rings - 1));
    std::size_t count = 0;
    const auto defects = defect_map(cone, count);
    DA_CHECK_EQ(count, 1 + n * (rings - 1)); // the apex and the rings but the last
    const Vertex apex(0);
    const double expected = 2 * pi - 2 * double(n) * std::asin(sin_alpha * std::sin(pi / double(n)));
    DA_CHECK_MSG(std::abs(defects[apex] - expected) < 1e-12,
                 "n = " << n << ": apex " << defects[apex] << ", 2 pi - n theta = " << expected);
    double worst = 0;
    for(Vertex v : vertices(cone))
      if(v != apex && !is_border(v, cone))
        worst = (std::max)(worst, std::abs(defects[v]));
    DA_CHECK_MSG(worst < 1e-12, "n = " << n << ": max |ring defect| = " << worst);
    const double gap = std::abs(defects[apex] - 2 * pi * (1 - sin_alpha));
    DA_CHECK_MSG(gap < previous_gap, "n = " << n << ": |apex - 2 pi (1 - sin alpha)| = " << gap << " shrinks");
    previous_gap = gap;

    // The threshold moves the fraction across the apex, and only there.
    const double interior = double(1 + n * (rings - 1));
    const double below = PMP::angle_defect_statistics(cone, CGAL::parameters::angle_defect_threshold(0.999 * expected))
                           .developable_fraction;
    const double above = PMP::angle_defect_statistics(cone, CGAL::parameters::angle_defect_threshold(1.001 * expected))
                           .developable_fraction;
    const double by_default = PMP::angle_defect_statistics(cone).developable_fraction; // 1e-3
    DA_CHECK_MSG(below == (interior - 1) / interior && above == 1 && by_default == below,
                 "fractions: below the apex " << below << ", above " << above << ", default " << by_default);
  }
}

void non_manifold_and_isolated_vertices_are_left_out()
{
  section("angle defects: non-manifold and isolated vertices are left out");
  // Two fans sharing only their centre (a bowtie): the halfedge structure holds the non-manifold
  // centre (through the border), which is no interior vertex; neither are the rims. A closed
  // icosphere beside it has only interior vertices, and an isolated vertex is left out too.
  Mesh m = mesh_of(translated(make_icosphere(1), Vec(0, 0, 10)));
  const std::size_t sphere_vertices = num_vertices(m);
  const Vertex centre = add_bowtie(m);
  const Vertex isolated = m.add_vertex(K::Point_3(5, 5, 5));
  std::size_t count = 0;
  const auto defects = defect_map(m, count);
  DA_CHECK_EQ(count, sphere_vertices);
  bool bowtie_untouched = true;
  for(Vertex v : vertices(m))
    if(std::size_t(v) >= sphere_vertices)
      bowtie_untouched = bowtie_untouched && defects[v] == sentinel;
  DA_CHECK_MSG(bowtie_untouched && defects[centre] == sentinel && defects[isolated] == sentinel,
               "no value written for the bowtie: its centre and rims are on the border; nor for the isolated vertex");

  // Two tetrahedra (corner at the origin, legs 1 along the axes, the second mirrored) glued at the
  // origin: the origin would have two closed umbrellas, which CGAL::is_valid_polygon_mesh() does
  // not accept; the measures refuse that structure with INVALID_MESH, the map untouched.
  Mesh glued;
  std::vector<Vertex> v;
  for(double side : { 1., -1. })
    for(int i = 0; i < 4; ++i)
      v.push_back(glued.add_vertex(K::Point_3(side * (i == 1), side * (i == 2), side * (i == 3))));
  const int faces_of_tetrahedron[4][3] = { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 }, { 1, 2, 3 } };
  for(const auto& f : faces_of_tetrahedron)
  {
    glued.add_face(v[f[0]], v[f[1]], v[f[2]]);
    glued.add_face(v[4 + f[0]], v[4 + f[2]], v[4 + f[1]]); // mirrored: reversed
  }
  DA_CHECK_EQ(num_faces(glued), std::size_t(8));
  for(auto h : halfedges(glued))
    if(target(h, glued) == v[4])
      glued.set_target(h, v[0]);
  glued.remove_vertex(v[4]);
  auto glued_defects = glued.add_property_map<Vertex, double>("v:test_defect", sentinel).first;
  const PMP::Angle_defect_statistics refused = PMP::angle_defects(glued, glued_defects);
  bool glued_untouched = true;
  for(Vertex w : vertices(glued))
    glued_untouched = glued_untouched && glued_defects[w] == sentinel;
  DA_CHECK_MSG(refused.status == PMP::Angle_defect_status::INVALID_MESH && glued_untouched,
               PMP::to_string(refused.status) << ": " << refused.message);
}

void angle_defects_refuse_bad_input()
{
  section("angle defects: bad input refused with its status, the map untouched");
  typedef PMP::Angle_defect_status Status;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Mesh good = mesh_of(make_plane(6));
  Mesh with_nan = good, broken = good, empty;
  with_nan.point(Vertex(7)) = K::Point_3(nan, 0, 0);
  broken.set_next(*halfedges(broken).begin(), *halfedges(broken).begin());
  struct Case
  {
    std::string name;
    Mesh* mesh;
    double threshold;
    Status expected;
  };
  const std::vector<Case> cases = { { "no face", &empty, 1e-3, Status::EMPTY_MESH },
                                    { "broken halfedge structure", &broken, 1e-3, Status::INVALID_MESH },
                                    { "NaN coordinate", &with_nan, 1e-3, Status::NON_FINITE_COORDINATES },
                                    { "NaN threshold", &good, nan, Status::INVALID_PARAMETER },
                                    { "negative threshold", &good, -1, Status::INVALID_PARAMETER } };
  for(const Case& c : cases)
  {
    auto map = c.mesh->add_property_map<Vertex, double>("v:refused_defect", sentinel).first;
    const PMP::Angle_defect_statistics a =
      PMP::angle_defects(*c.mesh, map, CGAL::parameters::angle_defect_threshold(c.threshold));
    const PMP::Angle_defect_statistics s =
      PMP::angle_defect_statistics(*c.mesh, CGAL::parameters::angle_defect_threshold(c.threshold));
    bool untouched = true;
    for(Vertex v : vertices(*c.mesh))
      untouched = untouched && map[v] == sentinel;
    DA_CHECK_MSG(!a && !s && a.status == c.expected && s.status == c.expected && !a.message.empty() &&
                   a.message == s.message && untouched && a.number_of_interior_vertices == 0 && a.total == 0,
                 c.name << ": " << PMP::to_string(a.status) << ": " << a.message);
    c.mesh->remove_property_map(map);
  }
  const PMP::Angle_defect_statistics accepted = PMP::angle_defect_statistics(good, CGAL::parameters::angle_defect_threshold(0));
  DA_CHECK_MSG(bool(accepted) && accepted.message.empty() && accepted.number_of_developable_vertices == 0,
               "threshold 0 is valid: no vertex below it");
}

// ------------------------------------------------------------------------------------------------
// Surface deviation.

// The figures of an invalid result are all 0.
bool all_zero(const PMP::Surface_deviation& d)
{
  return d.hausdorff_distance == 0 && d.reference_to_mesh == 0 && d.mesh_to_reference == 0 &&
         d.max_vertex_distance == 0 && d.reference_diagonal == 0 && d.error_bound == 0 &&
         d.hausdorff_percent() == 0 && d.max_vertex_distance_percent() == 0;
}

std::ostream& operator<<(std::ostream& out, const PMP::Surface_deviation& d)
{
  out.precision(12);
  return out << (d ? std::string("measured") : std::string(PMP::to_string(d.status)) + ": " + d.message) << "; hausdorff " << d.hausdorff_distance
             << ", reference->mesh " << d.reference_to_mesh << ", mesh->reference " << d.mesh_to_reference
             << ", max vertex " << d.max_vertex_distance << ", diagonal " << d.reference_diagonal << ", bound "
             << d.error_bound;
}

bool within(double value, double expected, double tolerance) { return std::abs(value - expected) <= tolerance; }

void identical_meshes_and_cube_diagonal()
{
  section("surface deviation: identical meshes give 0; unit cube diagonal sqrt(3)");
  const Mesh sphere = mesh_of(make_icosphere(2));
  const PMP::Surface_deviation d = PMP::surface_deviation(sphere, sphere);
  DA_CHECK_MSG(bool(d) && d.message.empty() && d.hausdorff_distance == 0 && d.reference_to_mesh == 0 &&
                 d.mesh_to_reference == 0 && d.max_vertex_distance == 0,
               d);

  const Mesh cube = make_cube<K::Point_3>(1);
  const PMP::Surface_deviation c = PMP::surface_deviation(cube, cube);
  DA_CHECK_MSG(bool(c) && within(c.reference_diagonal, std::sqrt(3.), 1e-15) && c.hausdorff_distance == 0, c);
  DA_CHECK_MSG(within(c.error_bound, 1e-4 * std::sqrt(3.), 1e-18), "default relative bound 1e-4: " << c.error_bound);
  // The diagonal is the reference's: a cube of side 2 compared with it does not change it.
  const PMP::Surface_deviation c2 = PMP::surface_deviation(cube, make_cube<K::Point_3>(2));
  DA_CHECK_MSG(bool(c2) && within(c2.reference_diagonal, std::sqrt(3.), 1e-15), c2);
  const PMP::Surface_deviation c3 = PMP::surface_deviation(make_cube<K::Point_3>(2), cube);
  DA_CHECK_MSG(bool(c3) && within(c3.reference_diagonal, 2 * std::sqrt(3.), 1e-15), c3);
}

void translated_plane_is_at_the_offset()
{
  section("surface deviation: a plane translated along its normal is at the offset");
  const double delta = 0.05;
  const Soup plane = make_plane(10); // [-1, 1]^2: diagonal 2 sqrt(2)
  const Mesh reference = mesh_of(plane);
  const Mesh moved = mesh_of(translated(plane, Vec(0, 0, delta)));
  const PMP::Surface_deviation d = PMP::surface_deviation(reference, moved);
  DA_CHECK_MSG(bool(d) && within(d.reference_diagonal, 2 * std::sqrt(2.), 1e-15), d);
  DA_CHECK_MSG(within(d.reference_to_mesh, delta, d.error_bound) && within(d.mesh_to_reference, delta, d.error_bound) &&
                 within(d.hausdorff_distance, delta, d.error_bound),
               d);
  DA_CHECK_MSG(within(d.max_vertex_distance, delta, 1e-15), "max vertex distance " << d.max_vertex_distance);
  DA_CHECK_MSG(within(d.max_vertex_distance_percent(), 100 * delta / (2 * std::sqrt(2.)), 1e-12) &&
                 within(d.hausdorff_percent(), 100 * delta / (2 * std::sqrt(2.)), 100 * 1e-4),
               "percent " << d.hausdorff_percent() << ", " << d.max_vertex_distance_percent());
}

// The unit icosphere P against 1.1 P. From the mesh 1.1 P to P: a point 1.1 q (q on P, |q| <= 1)
// is at most 0.1 |q| from q, and a vertex 1.1 v is exactly 0.1 from v, its closest point (P is
// inscribed in the unit sphere, so v is the closest point of P to any point beyond it on the
// ray): mesh_to_reference = max_vertex_distance = 0.1. From P to the surface of 1.1 P: a point q
// inside the convex 1.1 P is at min over the faces G of (1.1 h_G - n_G . q) from its surface
// (h_G, n_G: the distance of G's plane to the centre, its unit normal). That is at most 0.1 h_F
// for q on face F (upper bound 0.1 max h_F), and evaluating it at the vertices, the centroids and
// the feet of the perpendiculars from the centre gives a lower bound. On this mesh the two agree
// to rounding: the exact value is known.
void scaled_sphere_bounds()
{
  section("surface deviation: unit icosphere against the icosphere scaled by 1.1");
  const Soup unit = make_icosphere(3);
  const Mesh reference = mesh_of(unit);
  const Mesh bigger = mesh_of(scaled(unit, 1.1));

  std::vector<Vec> normal;
  std::vector<double> offset;
  for(const auto& t : unit.triangles)
  {
    const Vec n = (unit.points[t[1]] - unit.points[t[0]]).cross(unit.points[t[2]] - unit.points[t[0]]).normalized();
    normal.push_back(n);
    offset.push_back(n.dot(unit.points[t[0]]));
  }
  auto depth = [&](const Vec& q) { // distance from q (inside 1.1 P) to the surface of 1.1 P
    double d = HUGE_VAL;
    for(std::size_t g = 0; g < normal.size(); ++g)
      d = (std::min)(d, 1.1 * offset[g] - normal[g].dot(q));
    return d;
  };
  double lower = 0, upper = 0;
  for(const Vec& p : unit.points)
    lower = (std::max)(lower, depth(p));
  for(std::size_t f = 0; f < unit.triangles.size(); ++f)
  {
    const auto& t = unit.triangles[f];
    const Vec a = unit.points[t[0]], b = unit.points[t[1]], c = unit.points[t[2]];
    lower = (std::max)(lower, depth((a + b + c) / 3));
    const Vec foot = offset[f] * normal[f]; // inside the face if its barycentric coordinates are >= 0
    const Vec n = (b - a).cross(c - a);
    if(n.dot((b - foot).cross(c - foot)) >= 0 && n.dot((c - foot).cross(a - foot)) >= 0 &&
       n.dot((a - foot).cross(b - foot)) >= 0)
      lower = (std::max)(lower, depth(foot));
    upper = (std::max)(upper, 0.1 * offset[f]);
  }
  std::cout << "  reference -> mesh exactly in [" << lower << ", " << upper << "]\n";

  for(double relative : { 1e-4, 1e-2 })
  {
    const PMP::Surface_deviation d = PMP::surface_deviation(
      reference, bigger, CGAL::parameters::relative_hausdorff_error_bound(relative));
    DA_CHECK_MSG(bool(d) && within(d.error_bound, relative * d.reference_diagonal, 1e-18), d);
    DA_CHECK_MSG(within(d.mesh_to_reference, 0.1, d.error_bound), "relative bound " << relative << ": " << d);
    DA_CHECK_MSG(within(d.max_vertex_distance, 0.1, 1e-14), "max vertex distance " << d.max_vertex_distance);
    DA_CHECK_MSG(d.reference_to_mesh >= lower - d.error_bound && d.reference_to_mesh <= upper + d.error_bound,
                 "reference -> mesh " << d.reference_to_mesh << " in [" << lower << ", " << upper << "] +- "
                                      << d.error_bound);
    DA_CHECK_MSG(d.hausdorff_distance == (std::max)(d.reference_to_mesh, d.mesh_to_reference), d);
    DA_CHECK_MSG(d.max_vertex_distance <= d.mesh_to_reference + d.error_bound, d);
  }
}

void directions_are_not_swapped()
{
  section("surface deviation: a small patch of a large plane (one-sided distances not swapped)");
  const Mesh large = mesh_of(make_plane(10));            // [-1, 1]^2
  const Mesh patch = mesh_of(scaled(make_plane(4), 0.1)); // [-0.1, 0.1]^2, in the same plane
  const double corner_gap = 0.9 * std::sqrt(2.);          // (1, 1) to (0.1, 0.1)
  const PMP::Surface_deviation d = PMP::surface_deviation(large, patch);
  DA_CHECK_MSG(bool(d) && within(d.reference_to_mesh, corner_gap, d.error_bound) &&
                 d.mesh_to_reference <= d.error_bound && d.max_vertex_distance < 1e-15 &&
                 within(d.hausdorff_distance, corner_gap, d.error_bound),
               "large reference, small mesh: " << d);
  const PMP::Surface_deviation e = PMP::surface_deviation(patch, large);
  DA_CHECK_MSG(bool(e) && e.reference_to_mesh <= e.error_bound &&
                 within(e.mesh_to_reference, corner_gap, e.error_bound) &&
                 within(e.max_vertex_distance, corner_gap, 1e-14) &&
                 within(e.reference_diagonal, 0.2 * std::sqrt(2.), 1e-15),
               "small reference, large mesh: " << e);
}

void vertex_point_maps_are_honoured()
{
  section("surface deviation: each mesh's vertex_point_map is read");
  const double delta = 0.02;
  Mesh reference = mesh_of(make_plane(8));
  Mesh mesh = reference;
  auto shifted = mesh.add_property_map<Vertex, K::Point_3>("v:shifted").first;
  for(Vertex v : vertices(mesh))
    shifted[v] = mesh.point(v) + K::Vector_3(0, 0, delta);
  auto reference_shifted = reference.add_property_map<Vertex, K::Point_3>("v:shifted").first;
  for(Vertex v : vertices(reference))
    reference_shifted[v] = reference.point(v) + K::Vector_3(0, 0, -delta);

  const PMP::Surface_deviation m = PMP::surface_deviation(reference, mesh, CGAL::parameters::default_values(),
                                                          CGAL::parameters::vertex_point_map(shifted));
  DA_CHECK_MSG(bool(m) && within(m.hausdorff_distance, delta, m.error_bound) &&
                 within(m.max_vertex_distance, delta, 1e-15),
               "mesh's map: " << m);
  const PMP::Surface_deviation r =
    PMP::surface_deviation(reference, mesh, CGAL::parameters::vertex_point_map(reference_shifted));
  DA_CHECK_MSG(bool(r) && within(r.hausdorff_distance, delta, r.error_bound) &&
                 within(r.max_vertex_distance, delta, 1e-15),
               "reference's map: " << r);
  const PMP::Surface_deviation both = PMP::surface_deviation(
    reference, mesh,
    CGAL::parameters::relative_hausdorff_error_bound(1e-3).vertex_point_map(reference_shifted).geom_traits(K()),
    CGAL::parameters::vertex_point_map(shifted).geom_traits(K()));
  DA_CHECK_MSG(bool(both) && within(both.hausdorff_distance, 2 * delta, both.error_bound) &&
                 within(both.max_vertex_distance, 2 * delta, 1e-15) &&
                 within(both.error_bound, 1e-3 * both.reference_diagonal, 1e-18),
               "both maps, relative bound 1e-3, geom_traits: " << both);
  // relative_hausdorff_error_bound is read from the reference's parameters only.
  const PMP::Surface_deviation ignored =
    PMP::surface_deviation(reference, mesh, CGAL::parameters::default_values(),
                           CGAL::parameters::relative_hausdorff_error_bound(-1));
  DA_CHECK_MSG(bool(ignored) && within(ignored.error_bound, 1e-4 * ignored.reference_diagonal, 1e-18), ignored);
}

void bad_input_is_refused()
{
  section("surface deviation: bad input is refused with a message, no crash");
  const double nan = std::numeric_limits<double>::quiet_NaN(), infinity = std::numeric_limits<double>::infinity();
  const Mesh good = mesh_of(make_plane(6));
  const Mesh empty;
  const Mesh quads = make_quad_mesh<K::Point_3>();
  Mesh with_nan = good, with_infinity = good, with_isolated_nan = good, huge = good, point = good;
  with_nan.point(Vertex(7)) = K::Point_3(nan, 0, 0);
  with_infinity.point(Vertex(3)) = K::Point_3(0, 0, infinity);
  with_isolated_nan.add_vertex(K::Point_3(0, nan, 0));
  for(Vertex v : vertices(huge))
    huge.point(v) = K::Point_3(1e160 * huge.point(v).x(), huge.point(v).y(), 0);
  for(Vertex v : vertices(point))
    point.point(v) = K::Point_3(1, 2, 3);
  Mesh broken = good; // a halfedge whose next is itself: walks around its face would not end
  broken.set_next(*halfedges(broken).begin(), *halfedges(broken).begin());

  typedef PMP::Surface_deviation_status Status;
  struct Case
  {
    std::string name;
    const Mesh* reference;
    const Mesh* mesh;
    Status expected;
  };
  const std::vector<Case> cases = {
    { "empty reference", &empty, &good, Status::EMPTY_MESH },
    { "empty mesh", &good, &empty, Status::EMPTY_MESH },
    { "quad reference", &quads, &good, Status::NOT_TRIANGLE_MESH },
    { "quad mesh", &good, &quads, Status::NOT_TRIANGLE_MESH },
    { "NaN in the reference", &with_nan, &good, Status::NON_FINITE_COORDINATES },
    { "NaN in the mesh", &good, &with_nan, Status::NON_FINITE_COORDINATES },
    { "infinity in the mesh", &good, &with_infinity, Status::NON_FINITE_COORDINATES },
    { "NaN at an isolated vertex", &good, &with_isolated_nan, Status::NON_FINITE_COORDINATES },
    { "coordinates of 1e160", &huge, &good, Status::COORDINATES_TOO_LARGE },
    { "reference collapsed to a point", &point, &good, Status::DEGENERATE_REFERENCE },
    { "broken halfedge structure", &broken, &good, Status::INVALID_MESH },
    { "broken mesh", &good, &broken, Status::INVALID_MESH },
  };
  for(const Case& c : cases)
  {
    const PMP::Surface_deviation d = PMP::surface_deviation(*c.reference, *c.mesh);
    DA_CHECK_MSG(!d && d.status == c.expected && !d.message.empty() && all_zero(d),
                 c.name << ": " << PMP::to_string(d.status) << ": " << d.message);
  }
  // 1e308 is finite, but not once multiplied by the diagonal.
  for(double relative : { 0., -1., nan, infinity, 1e308 })
  {
    const PMP::Surface_deviation d =
      PMP::surface_deviation(good, good, CGAL::parameters::relative_hausdorff_error_bound(relative));
    DA_CHECK_MSG(!d && d.status == PMP::Surface_deviation_status::INVALID_PARAMETER &&
                   d.message.find("relative_hausdorff_error_bound") != std::string::npos && all_zero(d),
                 "relative_hausdorff_error_bound " << relative << ": " << d.message);
  }

  // Accepted: isolated vertices (ignored), degenerate faces.
  Mesh with_isolated = good;
  with_isolated.add_vertex(K::Point_3(50, 50, 50));
  const PMP::Surface_deviation i = PMP::surface_deviation(with_isolated, with_isolated);
  const PMP::Surface_deviation j = PMP::surface_deviation(good, with_isolated);
  DA_CHECK_MSG(bool(i) && i.hausdorff_distance == 0 && within(i.reference_diagonal, 2 * std::sqrt(2.), 1e-15) &&
                 bool(j) && j.max_vertex_distance == 0,
               "isolated vertex ignored: " << i << " / " << j);
  Mesh collapsed = good; // a vertex moved onto its neighbour: degenerate faces around it
  const Vertex moved(8);
  collapsed.point(moved) = collapsed.point(source(halfedge(moved, collapsed), collapsed));
  const PMP::Surface_deviation k = PMP::surface_deviation(good, collapsed);
  const PMP::Surface_deviation l = PMP::surface_deviation(collapsed, good);
  DA_CHECK_MSG(bool(k) && bool(l) && std::isfinite(k.hausdorff_distance) && std::isfinite(l.hausdorff_distance) &&
                 k.hausdorff_distance <= 2. / 6 + k.error_bound &&
                 within(k.hausdorff_distance, l.hausdorff_distance, 2 * k.error_bound),
               "degenerate faces: " << k << " / " << l);
}

void other_mesh_types_and_kernels()
{
  section("surface deviation: Polyhedron_3 and exact constructions give the same figures");
  const Soup unit = make_icosphere(1);
  const Soup moved = translated(scaled(unit, 0.97), Vec(0.013, 0.007, -0.011));
  const Mesh reference = mesh_of(unit);
  const Mesh mesh = mesh_of(moved);
  const PMP::Surface_deviation e = PMP::surface_deviation(reference, mesh);

  Polyhedron poly_reference, poly_mesh;
  CGAL::copy_face_graph(reference, poly_reference);
  CGAL::copy_face_graph(mesh, poly_mesh);
  const PMP::Surface_deviation p = PMP::surface_deviation(poly_reference, poly_mesh);
  const PMP::Surface_deviation mixed = PMP::surface_deviation(poly_reference, mesh);
  const Exact_mesh exact_reference = to_surface_mesh<EK::Point_3>(unit);
  const Exact_mesh exact_mesh = to_surface_mesh<EK::Point_3>(moved);
  const PMP::Surface_deviation x = PMP::surface_deviation(exact_reference, exact_mesh);

  for(const PMP::Surface_deviation* other : { &p, &mixed, &x })
    DA_CHECK_MSG(bool(e) && bool(*other) && within(other->reference_to_mesh, e.reference_to_mesh, 2 * e.error_bound) &&
                   within(other->mesh_to_reference, e.mesh_to_reference, 2 * e.error_bound) &&
                   within(other->max_vertex_distance, e.max_vertex_distance, 1e-14) &&
                   within(other->reference_diagonal, e.reference_diagonal, 1e-15),
                 "Epick Surface_mesh: " << e << "\n            other: " << *other);
  const PMP::Surface_deviation refused = PMP::surface_deviation(Exact_mesh(), exact_mesh);
  DA_CHECK_MSG(!refused && all_zero(refused), refused.message);
}

// With this pair, CGAL 5.5's and 6.0's bounded_error_Hausdorff_distance() fail an internal
// assertion when their assertions are on; surface_deviation() lets CGAL's failure be CGAL's (it
// throws CGAL::Assertion_exception then). Without assertions, as here in Release, the pair is
// measured within the bound of the exact-constructions result.
void cgal_assertion_is_cgals()
{
  section("surface deviation: a pair on which CGAL's debug assertion fails, measured without assertions");
  const Soup unit = make_icosphere(1);
  const Soup moved = translated(scaled(unit, 1.05), Vec(0.01, -0.02, 0.03));
  const PMP::Surface_deviation x =
    PMP::surface_deviation(to_surface_mesh<EK::Point_3>(unit), to_surface_mesh<EK::Point_3>(moved));
  DA_CHECK_MSG(bool(x), x);
#ifdef CGAL_NO_ASSERTIONS
  const PMP::Surface_deviation d = PMP::surface_deviation(mesh_of(unit), mesh_of(moved));
  DA_CHECK_MSG(bool(d) && within(d.reference_to_mesh, x.reference_to_mesh, 2 * x.error_bound) &&
                 within(d.mesh_to_reference, x.mesh_to_reference, 2 * x.error_bound),
               "no assertions: measured " << d);
#else
  bool measured_or_cgal_failure = false;
  try
  {
    measured_or_cgal_failure = bool(PMP::surface_deviation(mesh_of(unit), mesh_of(moved)));
  }
  catch(const CGAL::Assertion_exception&)
  {
    measured_or_cgal_failure = true;
  }
  DA_CHECK(measured_or_cgal_failure);
#endif
}

} // namespace

int main()
{
  std::cout.precision(17);
  cube_corners_have_defect_half_pi();
  closed_icosphere_satisfies_gauss_bonnet();
  flat_interiors_and_excluded_borders();
  cone_apex_has_the_discrete_defect();
  non_manifold_and_isolated_vertices_are_left_out();
  angle_defects_refuse_bad_input();

  identical_meshes_and_cube_diagonal();
  translated_plane_is_at_the_offset();
  scaled_sphere_bounds();
  directions_are_not_swapped();
  vertex_point_maps_are_honoured();
  bad_input_is_refused();
  other_mesh_types_and_kernels();
  cgal_assertion_is_cgals();
  return exit_code();
}
