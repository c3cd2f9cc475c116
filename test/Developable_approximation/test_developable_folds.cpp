// Folds: creases inside a piece, kept there and reported, not cut. Each fold is checked against a
// closed form computed from the generators of the surface, not from its mesh, and every piece is
// certified by flat_pieces_checker.h from the output maps of unfold_developable_patches() alone:
// - a cylinder over a cross-section that is a circular arc, then a line that turns up by 40
//   degrees (a valley): one piece; its folds are exactly the edges of the crease, each at the
//   angle between the two chords of the cross-section there, negative (valley); with
//   allow_folds(false) the crease is cut and the pieces are two;
// - a cone (half-angle 30 degrees) continued by a plane through its apex along a ruling, the
//   plane turned by 50 degrees about that ruling: the same, at the angle between the planes of the
//   two strips that meet at the ruling;
// - a cube: segment_developable_patches() with sharp_edge_angle(30) gives its 6 faces;
//   merge_developable_patches() with allow_folds(false) keeps them; with folds allowed it makes a
//   net: one piece of area 6 whose seams are a spanning tree of the 8 corners (its cuts round the
//   cones), the 5 other cube edges mountain folds of 90 degrees; without sharp edges,
//   allow_folds(false) cuts the 12 edges;
// - unfold_developable_patches() and merge_developable_patches() report the folds the
//   segmentation reports, and edge_fold_angle_map gets them;
// - a fold angle out of (0, 180): a status and a message, the mesh and maps untouched.

#include "developable_test_meshes.h"

#include "certified_pieces.h"

#include <CGAL/Polygon_mesh_processing/merge_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/segment_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/unfold_developable_patches.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cmath>
#include <functional>
#include <limits>

using namespace developable_test;

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Face_index Face;
typedef Mesh::Vertex_index Vertex;
typedef Mesh::Edge_index Edge;

double degrees(double radians) { return radians * 180 / pi; }

double angle_between(const Vec& a, const Vec& b) { return degrees(std::atan2(a.cross(b).norm(), a.dot(b))); }

Vec vec(const Point& p) { return Vec(p.x(), p.y(), p.z()); }

// A developable surface with one crease, its mesh, and per edge whether it lies on the crease.
struct Creased_surface
{
  Soup soup;
  std::function<bool(const Vec&, const Vec&)> on_crease; // the two end points of an edge
  double crease_angle = 0;                               // degrees, the closed form
  int sign = 0;                                          // -1 valley, +1 mountain, 0 not asserted
  std::size_t crease_edges = 0;
};

// Cylinder along y over the cross-section (x, z): a circular arc of radius 1 over 90 degrees, rising
// to the origin where its tangent is +x, then a line at 40 degrees above +x. Faces' normals point
// to +z, so the line turning up is a valley.
Creased_surface folded_cylinder()
{
  const std::size_t arc = 12, line = 8, rows = 10;
  const double h = (pi / 2) / double(arc), beta = 40 * pi / 180, step = 0.12;
  std::vector<Vec> section;
  for(std::size_t i = 0; i <= arc; ++i)
  {
    const double s = -double(arc - i) * h;
    section.push_back(Vec(std::sin(s), 0, std::cos(s) - 1));
  }
  for(std::size_t i = 1; i <= line; ++i)
    section.push_back(double(i) * step * Vec(std::cos(beta), 0, std::sin(beta)));
  Creased_surface c;
  c.soup = make_grid(arc + line, rows, false, [&](std::size_t i, std::size_t j) {
    return Vec(section[i].x(), 1.5 * double(j) / double(rows), section[i].z());
  });
  c.on_crease = [](const Vec& a, const Vec& b) { return std::abs(a.x()) < 1e-12 && std::abs(b.x()) < 1e-12; };
  c.crease_angle = angle_between(section[arc] - section[arc - 1], section[arc + 1] - section[arc]);
  c.sign = -1;
  c.crease_edges = rows;
  return c;
}

// Cone of apex 0 and half-angle 30 degrees about z over 60 degrees around, continued along its
// ruling d0 by the plane through the apex whose direction leaves d0 turned by 50 degrees from the
// cone's; truncated to distances [1, 2] from the apex.
Creased_surface folded_cone()
{
  const std::size_t around = 12, flat = 8, rows = 6;
  const double alpha = 30 * pi / 180, span = 60 * pi / 180, gamma = 50 * pi / 180;
  std::vector<Vec> direction;
  for(std::size_t i = 0; i <= around; ++i)
  {
    const double phi = -span * double(around - i) / double(around);
    direction.push_back(Vec(std::sin(alpha) * std::cos(phi), std::sin(alpha) * std::sin(phi), std::cos(alpha)));
  }
  const Vec d0 = direction.back(), t(0, 1, 0);
  const Vec turned = std::cos(gamma) * t + std::sin(gamma) * d0.cross(t);
  const double step = std::sin(alpha) * span / double(around);
  for(std::size_t i = 1; i <= flat; ++i)
    direction.push_back(std::cos(double(i) * step) * d0 + std::sin(double(i) * step) * turned);
  Creased_surface c;
  c.soup = make_grid(around + flat, rows, false, [&](std::size_t i, std::size_t j) {
    return (1 + double(j) / double(rows)) * direction[i];
  });
  c.on_crease = [d0](const Vec& a, const Vec& b) {
    return a.normalized().cross(d0).norm() < 1e-12 && b.normalized().cross(d0).norm() < 1e-12;
  };
  c.crease_angle = angle_between(direction[around - 1].cross(d0), d0.cross(direction[around + 1]));
  c.crease_edges = rows;
  return c;
}

template <typename FoldMap>
std::size_t count_folds(const Mesh& m, const FoldMap& fold)
{
  std::size_t n = 0;
  for(Edge e : edges(m))
    n += fold[e] != 0;
  return n;
}

void crease_is_a_fold(const char* name, const Creased_surface& c)
{
  section(std::string(name) + ": one piece folded along its crease; cut there without folds");
  std::cout << "  crease at " << c.crease_angle << " degrees (closed form), " << c.crease_edges << " edges\n";
  DA_CHECK_GT(c.crease_angle, 30);
  for(int allowed = 1; allowed >= 0; --allowed)
  {
    Mesh m = to_surface_mesh<Point>(c.soup);
    auto patch = m.add_property_map<Face, std::size_t>("f:patch", 0).first;
    auto seam = m.add_property_map<Edge, bool>("e:seam", false).first;
    auto fold = m.add_property_map<Edge, double>("e:fold", -1.).first;
    const PMP::Developable_patches_result cut = PMP::segment_developable_patches(
      m, patch, seam, CGAL::parameters::allow_folds(allowed != 0).edge_fold_angle_map(fold));
    std::cout << "  folds " << (allowed ? "allowed" : "not allowed") << ": " << cut.number_of_patches << " pieces, "
              << cut.number_of_fold_edges << " fold edges (" << cut.number_of_mountain_fold_edges
              << " mountain), largest " << cut.max_fold_angle << " degrees\n";
    DA_CHECK(bool(cut) && cut.all_within_strain_bound());
    DA_CHECK_EQ(cut.number_of_patches, std::size_t(allowed ? 1 : 2));
    DA_CHECK_EQ(certify_pieces(m, patch, seam, 0.005), cut.number_of_patches);
    std::size_t on_crease = 0;
    for(Edge e : edges(m))
    {
      const bool crease = c.on_crease(vec(m.point(source(halfedge(e, m), m))), vec(m.point(target(halfedge(e, m), m))));
      on_crease += crease;
      if(allowed && crease)
      {
        DA_CHECK_LE(std::abs(std::abs(fold[e]) - c.crease_angle), 1e-7);
        if(c.sign != 0)
          DA_CHECK_EQ(fold[e] > 0 ? 1 : -1, c.sign);
        DA_CHECK(!seam[e]);
      }
      else
        DA_CHECK_EQ(fold[e], 0.);
      if(!allowed)
        DA_CHECK_EQ(bool(seam[e]), crease);
    }
    DA_CHECK_EQ(on_crease, c.crease_edges);
    DA_CHECK_EQ(cut.number_of_fold_edges, allowed ? c.crease_edges : std::size_t(0));
    DA_CHECK_EQ(count_folds(m, fold), cut.number_of_fold_edges);
    if(allowed)
    {
      if(c.sign != 0)
        DA_CHECK_EQ(cut.number_of_mountain_fold_edges, std::size_t(c.sign > 0 ? c.crease_edges : 0));
      else // one crease: all of one kind
        DA_CHECK(cut.number_of_mountain_fold_edges == 0 || cut.number_of_mountain_fold_edges == c.crease_edges);
      DA_CHECK_LE(std::abs(cut.max_fold_angle - c.crease_angle), 1e-7);
      DA_CHECK_EQ(cut.patches[0].number_of_fold_edges, c.crease_edges);
    }

    // The unfolding and the merging find the same folds.
    auto uv = m.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
    const PMP::Developable_patches_result flat =
      PMP::unfold_developable_patches(m, patch, uv, CGAL::parameters::edge_is_constrained_map(seam));
    DA_CHECK_EQ(flat.number_of_fold_edges, cut.number_of_fold_edges);
    auto merged_fold = m.add_property_map<Edge, double>("e:merged_fold", -1.).first;
    const PMP::Developable_merging_result merged = PMP::merge_developable_patches(
      m, patch, seam, CGAL::parameters::allow_folds(allowed != 0).edge_fold_angle_map(merged_fold));
    DA_CHECK(bool(merged));
    DA_CHECK_EQ(merged.patches.number_of_patches, cut.number_of_patches);
    DA_CHECK_EQ(merged.patches.number_of_fold_edges, cut.number_of_fold_edges);
    for(Edge e : edges(m))
      DA_CHECK_LE(std::abs(merged_fold[e] - fold[e]), 1e-9);
  }
}

void cube_folds()
{
  section("a cube: its 6 faces without folds; folded along its edges (mountain, 90 degrees) with them");
  for(int allowed = 0; allowed < 2; ++allowed)
  {
    Mesh m = make_cube<Point>(1.);
    auto patch = m.add_property_map<Face, std::size_t>("f:patch", 0).first;
    auto seam = m.add_property_map<Edge, bool>("e:seam", false).first;
    auto fold = m.add_property_map<Edge, double>("e:fold", -1.).first;
    const PMP::Developable_patches_result cut =
      PMP::segment_developable_patches(m, patch, seam, CGAL::parameters::sharp_edge_angle(30));
    DA_CHECK_EQ(cut.number_of_patches, std::size_t(6));
    DA_CHECK_EQ(cut.number_of_fold_edges, std::size_t(0));
    const PMP::Developable_merging_result r = PMP::merge_developable_patches(
      m, patch, seam, CGAL::parameters::sharp_edge_angle(30).allow_folds(allowed != 0).edge_fold_angle_map(fold));
    std::cout << "  folds " << (allowed ? "allowed" : "not allowed") << ": " << r.patches.number_of_patches
              << " pieces, " << r.patches.number_of_fold_edges << " fold edges\n";
    DA_CHECK(bool(r) && r.patches.all_within_strain_bound());
    DA_CHECK_EQ(certify_pieces(m, patch, seam, 0.005), r.patches.number_of_patches);
    std::size_t cube_edges = 0, seams = 0, folds = 0;
    for(Edge e : edges(m))
    {
      const Vec a = vec(m.point(source(halfedge(e, m), m))), b = vec(m.point(target(halfedge(e, m), m)));
      const bool cube_edge = (a - b).cwiseAbs().maxCoeff() == (a - b).cwiseAbs().sum(); // axis-parallel
      cube_edges += cube_edge;
      seams += seam[e];
      folds += fold[e] != 0;
      if(!cube_edge)
        DA_CHECK(!seam[e] && fold[e] == 0); // the faces' diagonals: flat
      else if(!seam[e])
        DA_CHECK_LE(std::abs(fold[e] - 90), 1e-9); // convex: mountain
      else
        DA_CHECK_EQ(fold[e], 0.);
    }
    DA_CHECK_EQ(cube_edges, std::size_t(12));
    DA_CHECK_EQ(seams + folds, std::size_t(12));
    DA_CHECK_EQ(r.patches.number_of_fold_edges, folds);
    DA_CHECK_EQ(r.patches.number_of_mountain_fold_edges, folds);
    if(!allowed)
    {
      DA_CHECK_EQ(r.patches.number_of_patches, std::size_t(6));
      continue;
    }
    // A net: one piece; its seams a tree through the 8 corners (7 edges, connected, so that the
    // closed cube opens into a disk), the 5 other cube edges folds.
    DA_CHECK_EQ(r.patches.number_of_patches, std::size_t(1));
    DA_CHECK_EQ(seams, std::size_t(7));
    DA_CHECK_EQ(folds, std::size_t(5));
    std::vector<std::size_t> parent(num_vertices(m));
    for(std::size_t v = 0; v < parent.size(); ++v)
      parent[v] = v;
    const std::function<std::size_t(std::size_t)> root = [&](std::size_t v) { return parent[v] == v ? v : root(parent[v]); };
    std::size_t joined = 0;
    for(Edge e : edges(m))
      if(seam[e])
      {
        const std::size_t a = root(std::size_t(source(halfedge(e, m), m))), b = root(std::size_t(target(halfedge(e, m), m)));
        DA_CHECK(a != b); // no cycle
        parent[a] = b;
        ++joined;
      }
    DA_CHECK_EQ(joined, num_vertices(m) - 1); // 7 joins of 8 corners: a spanning tree
    DA_CHECK_LE(std::abs(r.patches.patches[0].area - 6.), 1e-9);
  }
  // Without sharp edges, allow_folds(false) cuts every crease above the fold angle.
  Mesh m = make_cube<Point>(1.);
  auto patch = m.add_property_map<Face, std::size_t>("f:patch", 0).first;
  auto seam = m.add_property_map<Edge, bool>("e:seam", false).first;
  const PMP::Developable_patches_result cut =
    PMP::segment_developable_patches(m, patch, seam, CGAL::parameters::allow_folds(false));
  DA_CHECK_EQ(cut.number_of_patches, std::size_t(6));
  // With folds at 100 degrees, a cube's edges are not folds.
  const PMP::Developable_patches_result blunt =
    PMP::segment_developable_patches(m, patch, seam, CGAL::parameters::fold_angle(100));
  DA_CHECK_EQ(blunt.number_of_fold_edges, std::size_t(0));
  DA_CHECK_EQ(blunt.fold_angle, 100.);
}

void bad_fold_angle_refused()
{
  section("a fold angle out of (0, 180): refused, the mesh and the maps untouched");
  for(double angle : { 0., 180., -5., std::numeric_limits<double>::quiet_NaN() })
  {
    Mesh m = make_cube<Point>(1.);
    const std::vector<Vec> before = points_of(m);
    auto patch = m.add_property_map<Face, std::size_t>("f:patch", 7).first;
    auto seam = m.add_property_map<Edge, bool>("e:seam", true).first;
    auto fold = m.add_property_map<Edge, double>("e:fold", -1.).first;
    auto uv = m.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv", Kernel::Point_2(3, 4)).first;
    const auto np = CGAL::parameters::fold_angle(angle).edge_fold_angle_map(fold);
    const PMP::Developable_patches_result cut = PMP::segment_developable_patches(m, patch, seam, np);
    std::cout << "  fold_angle " << angle << ": " << cut.message << "\n";
    DA_CHECK(cut.status == PMP::Developable_patches_status::INVALID_PARAMETER && !cut.message.empty());
    for(Face f : faces(m))
      patch[f] = 0;
    DA_CHECK(PMP::unfold_developable_patches(m, patch, uv, np).status == PMP::Developable_patches_status::INVALID_PARAMETER);
    DA_CHECK(PMP::merge_developable_patches(m, patch, seam, np).status == PMP::Developable_patches_status::INVALID_PARAMETER);
    DA_CHECK(bitwise_equal(points_of(m), before));
    for(Edge e : edges(m))
      DA_CHECK(seam[e] && fold[e] == -1.);
    for(auto h : halfedges(m))
      DA_CHECK(uv[h] == Kernel::Point_2(3, 4));
  }
}

int main()
{
  crease_is_a_fold("a folded cylinder", folded_cylinder());
  crease_is_a_fold("a folded cone", folded_cone());
  cube_folds();
  bad_fold_angle_refused();
  return exit_code();
}
