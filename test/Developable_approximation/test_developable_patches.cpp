// Properties of segment_developable_patches() and unfold_developable_patches(), against closed
// forms:
// - a cylinder opened by one user seam is one patch that unfolds to a rectangle of width n chords
//   and height h, with strains at rounding level; without the seam (an annulus) it needs more than
//   one patch, each within the bound;
// - a cone opened by one seam unfolds to a sector of angle n * 2 asin(sin(pi/n) sin(alpha))
//   (2 pi sin(alpha) in the limit);
// - a cube: its corners (defect pi/2) stay on seams, every piece is exact and the flat area is 6;
// - a sphere (not developable): every piece within the bound, and more pieces for a smaller bound;
// - two components, a non-manifold vertex: valid pieces, none spans two components;
// - user seams are seams of the result; unfolding the result gives the segmentation's reports;
// - bad input refused with a status, the output maps untouched; the same result with 1 or 2 threads.

#include "developable_test_meshes.h"

#include <CGAL/Polygon_mesh_processing/segment_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/unfold_developable_patches.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <limits>

using namespace developable_test;

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef Mesh::Face_index Face;
typedef Mesh::Edge_index Edge;
typedef Mesh::Halfedge_index Halfedge;

struct Pieces
{
  Mesh::Property_map<Face, std::size_t> patch;
  Mesh::Property_map<Edge, bool> seam;
  Mesh::Property_map<Halfedge, Kernel::Point_2> uv;
  PMP::Developable_patches_result segmentation, unfolding;
};

template <typename NP>
Pieces cut_and_unfold(Mesh& m, const NP& np)
{
  Pieces p;
  p.patch = m.add_property_map<Face, std::size_t>("f:patch", std::size_t(-1)).first;
  p.seam = m.add_property_map<Edge, bool>("e:seam", false).first;
  p.uv = m.add_property_map<Halfedge, Kernel::Point_2>("h:uv").first;
  p.segmentation = PMP::segment_developable_patches(m, p.patch, p.seam, np);
  p.unfolding = PMP::unfold_developable_patches(m, p.patch, p.uv, np.edge_is_constrained_map(p.seam));
  return p;
}

Pieces cut_and_unfold(Mesh& m) { return cut_and_unfold(m, PMP::parameters::maximum_edge_strain(0.005)); }

// The flat positions of the copies of vertex v (one per corner).
std::vector<Kernel::Point_2> copies_of(const Mesh& m, const Pieces& p, Mesh::Vertex_index v)
{
  std::vector<Kernel::Point_2> copies;
  for(Halfedge h : halfedges_around_target(v, m))
    if(!is_border(h, m))
      copies.push_back(p.uv[h]);
  return copies;
}

double farthest_copies(const std::vector<Kernel::Point_2>& copies)
{
  double d = 0;
  for(const auto& a : copies)
    for(const auto& b : copies)
      d = (std::max)(d, std::sqrt(CGAL::to_double(CGAL::squared_distance(a, b))));
  return d;
}

void check_every_piece_within(const Pieces& p, double bound)
{
  DA_CHECK(p.segmentation.ok());
  DA_CHECK(p.segmentation.all_within_strain_bound());
  DA_CHECK(p.unfolding.all_within_strain_bound());
  DA_CHECK_LE(p.segmentation.max_edge_strain, bound);
  for(const auto& r : p.segmentation.patches)
  {
    DA_CHECK(r.is_disk && r.outline_is_simple);
    DA_CHECK_EQ(r.number_of_flipped_faces, std::size_t(0));
  }
}

// Seam along the generator i = 0 of a grid made by make_grid(closed = true).
template <typename Soup_>
Mesh::Property_map<Edge, bool> seam_along_first_column(Mesh& m, const Soup_& s)
{
  auto user = m.add_property_map<Edge, bool>("e:user_seam", false).first;
  for(Edge e : edges(m))
  {
    const Vec a = s.points[std::size_t(source(halfedge(e, m), m))];
    const Vec b = s.points[std::size_t(target(halfedge(e, m), m))];
    const double ta = std::atan2(a[1], a[0]), tb = std::atan2(b[1], b[0]);
    if(std::abs(ta) < 1e-12 && std::abs(tb) < 1e-12)
      put(user, e, true);
  }
  return user;
}

void cylinder_opened_by_a_seam_unfolds_to_a_rectangle()
{
  section("cylinder opened by a seam: a rectangle of n chords by h");
  const std::size_t n = 48, rows = 12;
  const double radius = 1, height = 2;
  const Soup s = make_cylinder(n, rows, radius, height);
  Mesh m = to_surface_mesh<Kernel::Point_3>(s);
  const auto user = seam_along_first_column(m, s);
  Pieces p = cut_and_unfold(m, PMP::parameters::maximum_edge_strain(0.005).edge_is_constrained_map(user));
  check_every_piece_within(p, 0.005);
  DA_CHECK_EQ(p.segmentation.number_of_patches, std::size_t(1));
  DA_CHECK_LT(p.segmentation.max_edge_strain, 1e-12);
  const double width = double(n) * 2 * radius * std::sin(pi / double(n));
  // Vertex 0 is (r, 0, 0) and vertex rows * n is (r, 0, h): both on the seam, each cut in two
  // copies a rectangle's width apart (a straight bottom and top: the chords add up exactly).
  DA_CHECK_LT(std::abs(farthest_copies(copies_of(m, p, Mesh::Vertex_index(0))) - width), 1e-9);
  DA_CHECK_LT(std::abs(farthest_copies(copies_of(m, p, Mesh::Vertex_index(rows * n))) - width), 1e-9);
  DA_CHECK_LT(std::abs(p.segmentation.patches[0].unfolded_area - width * height), 1e-9);
  for(Edge e : edges(m))
    if(get(user, e))
      DA_CHECK(get(p.seam, e));
  DA_CHECK_LT(std::abs(p.segmentation.seam_length - height), 1e-12);

  section("cylinder without seam: more than one piece, each within the bound");
  Mesh annulus = to_surface_mesh<Kernel::Point_3>(s);
  Pieces q = cut_and_unfold(annulus);
  check_every_piece_within(q, 0.005);
  DA_CHECK_GT(q.segmentation.number_of_patches, std::size_t(1));
}

void cone_opened_by_a_seam_unfolds_to_a_sector()
{
  section("cone opened by a seam: a circular sector of angle n 2 asin(sin(pi/n) sin(alpha))");
  const Cone cone;
  const std::size_t n = 48, rows = 12;
  const Soup s = make_cone(cone, n, rows);
  Mesh m = to_surface_mesh<Kernel::Point_3>(s);
  const auto user = seam_along_first_column(m, s);
  Pieces p = cut_and_unfold(m, PMP::parameters::maximum_edge_strain(0.005).edge_is_constrained_map(user));
  check_every_piece_within(p, 0.005);
  DA_CHECK_EQ(p.segmentation.number_of_patches, std::size_t(1));
  DA_CHECK_LT(p.segmentation.max_edge_strain, 1e-12);
  // The seam's two copies: bottom (vertex 0) and top (vertex rows * n); the angle between the two
  // flat copies of the seam line is the sector's angle.
  const auto bottom = copies_of(m, p, Mesh::Vertex_index(0));
  const auto top = copies_of(m, p, Mesh::Vertex_index(rows * n));
  // Pair each bottom copy with the top copy of the same side: the nearer one.
  auto nearer = [&](const Kernel::Point_2& b) {
    return CGAL::squared_distance(b, top.front()) < CGAL::squared_distance(b, top.back()) ? top.front() : top.back();
  };
  double a0 = 0, a1 = 0;
  {
    const auto b = bottom.front(), t = nearer(b);
    a0 = std::atan2(CGAL::to_double(t.y() - b.y()), CGAL::to_double(t.x() - b.x()));
  }
  {
    const auto b = bottom.back(), t = nearer(b);
    a1 = std::atan2(CGAL::to_double(t.y() - b.y()), CGAL::to_double(t.x() - b.x()));
  }
  double angle = std::abs(a1 - a0);
  if(angle > pi)
    angle = 2 * pi - angle;
  const double alpha = cone.half_angle();
  const double discrete = double(n) * 2 * std::asin(std::sin(pi / double(n)) * std::sin(alpha));
  // Both directions point from the bottom to the apex; the sector (2.81 rad here) is below pi.
  DA_CHECK_LT(std::abs(angle - discrete), 1e-9);
  DA_CHECK_LT(std::abs(discrete - 2 * pi * std::sin(alpha)), 1e-2);
}

void cube_unfolds_exactly()
{
  section("cube: corners on seams, exact pieces of total area 6");
  Mesh m = make_cube<Kernel::Point_3>(1, true);
  Pieces p = cut_and_unfold(m);
  check_every_piece_within(p, 0.005);
  double area = 0;
  for(const auto& r : p.segmentation.patches)
  {
    area += r.unfolded_area;
    DA_CHECK(r.method == PMP::Patch_unfolding_method::ISOMETRIC);
  }
  DA_CHECK_LT(std::abs(area - 6), 1e-12);
  DA_CHECK_LT(p.segmentation.max_edge_strain, 1e-12);
  DA_CHECK_LE(p.segmentation.number_of_patches, std::size_t(12));
}

void sphere_pieces_shrink_with_the_bound()
{
  section("sphere: every piece within the bound, more pieces for a smaller bound");
  // Bounds above K / (2 pi) for the defect K = 4 pi / 642 of a vertex: below that no vertex can be
  // inside a piece and the pieces become nets of flat triangles (exact, but another regime).
  std::size_t previous = 0;
  for(double bound : { 0.02, 0.01, 0.005 })
  {
    Mesh m = to_surface_mesh<Kernel::Point_3>(make_icosphere(3));
    Pieces p = cut_and_unfold(m, PMP::parameters::maximum_edge_strain(bound));
    check_every_piece_within(p, bound);
    std::cout << "  bound " << bound << ": " << p.segmentation.number_of_patches << " pieces, max strain "
              << p.segmentation.max_edge_strain << "\n";
    DA_CHECK_GT(p.segmentation.number_of_patches, previous);
    previous = p.segmentation.number_of_patches;
    // Unfolding the segmentation's patches finds the layouts it measured.
    DA_CHECK_EQ(p.unfolding.number_of_patches, p.segmentation.number_of_patches);
    bool same = true;
    for(std::size_t i = 0; i < p.segmentation.patches.size(); ++i)
      same = same && p.segmentation.patches[i].max_edge_strain == p.unfolding.patches[i].max_edge_strain;
    DA_CHECK(same);
  }
}

void components_and_non_manifold_vertex()
{
  section("two components and a non-manifold vertex: valid pieces within one component each");
  Soup a = make_cylinder(16, 4), b = make_cone(Cone(), 16, 4);
  for(Vec& q : b.points)
    q[0] += 5;
  const std::size_t offset = a.points.size();
  a.points.insert(a.points.end(), b.points.begin(), b.points.end());
  for(auto t : b.triangles)
    a.triangles.push_back({ t[0] + offset, t[1] + offset, t[2] + offset });
  Mesh m = to_surface_mesh<Kernel::Point_3>(a);
  Pieces p = cut_and_unfold(m);
  check_every_piece_within(p, 0.005);
  std::vector<int> component_of_patch(p.segmentation.number_of_patches, -1);
  bool one_component_each = true;
  for(Face f : faces(m))
  {
    const int component = std::size_t(target(halfedge(f, m), m)) < offset ? 0 : 1;
    int& c = component_of_patch[p.patch[f]];
    if(c >= 0 && c != component)
      one_component_each = false;
    c = component;
  }
  DA_CHECK(one_component_each);

  // Two squares of two triangles that share one corner only (a bowtie).
  Mesh bowtie;
  std::vector<Mesh::Vertex_index> v;
  const double xy[7][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 }, { -1, 0 }, { -1, -1 }, { 0, -1 } };
  for(const auto& q : xy)
    v.push_back(bowtie.add_vertex(Kernel::Point_3(q[0], q[1], 0.)));
  bowtie.add_face(v[0], v[1], v[2]);
  bowtie.add_face(v[0], v[2], v[3]);
  bowtie.add_face(v[0], v[4], v[5]);
  bowtie.add_face(v[0], v[5], v[6]);
  DA_CHECK(CGAL::is_valid_polygon_mesh(bowtie));
  Pieces q = cut_and_unfold(bowtie);
  check_every_piece_within(q, 0.005);
  DA_CHECK_GE(q.segmentation.number_of_patches, std::size_t(2));
}

void bad_input_is_refused_and_maps_untouched()
{
  section("bad input: a status, the output maps untouched");
  auto untouched = [](const Mesh& m, const Pieces& p) {
    for(Face f : faces(m))
      if(p.patch[f] != std::size_t(-1))
        return false;
    return true;
  };
  {
    Mesh empty;
    Pieces p = cut_and_unfold(empty);
    DA_CHECK(p.segmentation.status == PMP::Developable_approximation_status::EMPTY_MESH);
    DA_CHECK(!p.unfolding.ok());
  }
  {
    Mesh quads = make_quad_mesh<Kernel::Point_3>();
    Pieces p = cut_and_unfold(quads);
    DA_CHECK(p.segmentation.status == PMP::Developable_approximation_status::NOT_TRIANGLE_MESH);
    DA_CHECK(untouched(quads, p));
  }
  {
    Mesh m = to_surface_mesh<Kernel::Point_3>(make_plane(4));
    m.point(Mesh::Vertex_index(3)) = Kernel::Point_3(std::numeric_limits<double>::quiet_NaN(), 0, 0);
    Pieces p = cut_and_unfold(m);
    DA_CHECK(p.segmentation.status == PMP::Developable_approximation_status::NON_FINITE_COORDINATES);
    DA_CHECK(p.unfolding.status == PMP::Developable_approximation_status::NON_FINITE_COORDINATES);
    DA_CHECK(untouched(m, p));
  }
  for(double bound : { 0., -1., 1., std::numeric_limits<double>::quiet_NaN() })
  {
    Mesh m = to_surface_mesh<Kernel::Point_3>(make_plane(4));
    Pieces p = cut_and_unfold(m, PMP::parameters::maximum_edge_strain(bound));
    DA_CHECK(p.segmentation.status == PMP::Developable_approximation_status::INVALID_PARAMETER);
    DA_CHECK(untouched(m, p));
  }
  {
    Mesh m = to_surface_mesh<Kernel::Point_3>(make_plane(4));
    auto ids = m.add_property_map<Face, long>("f:bad", -1).first;
    auto uv = m.add_property_map<Halfedge, Kernel::Point_2>("h:uv", Kernel::Point_2(7, 7)).first;
    const auto r = PMP::unfold_developable_patches(m, ids, uv);
    DA_CHECK(r.status == PMP::Developable_approximation_status::INVALID_PARAMETER);
    DA_CHECK(uv[*halfedges(m).begin()] == Kernel::Point_2(7, 7));
  }
  {
    Mesh m = to_surface_mesh<Kernel::Point_3>(make_plane(4));
    Halfedge h = *halfedges(m).begin();
    m.set_next(h, h); // a broken structure
    Pieces p = cut_and_unfold(m);
    DA_CHECK(p.segmentation.status == PMP::Developable_approximation_status::INVALID_MESH);
    DA_CHECK(untouched(m, p));
  }
}

void same_result_for_any_number_of_threads()
{
  section("the same pieces with 1 or 2 threads, and from one run to the next");
  std::vector<std::size_t> ids[2];
  std::vector<double> us[2];
  for(int run = 0; run < 2; ++run)
  {
#ifdef CGAL_LINKED_WITH_TBB
    tbb::global_control threads(tbb::global_control::max_allowed_parallelism, std::size_t(run + 1));
#endif
    Mesh m = to_surface_mesh<Kernel::Point_3>(add_noise(make_icosphere(3), 0.01));
    Pieces p = cut_and_unfold(m);
    for(Face f : faces(m))
      ids[run].push_back(p.patch[f]);
    for(Halfedge h : halfedges(m))
      if(!is_border(h, m))
        us[run].push_back(CGAL::to_double(p.uv[h].x()));
  }
  DA_CHECK(ids[0] == ids[1]);
  DA_CHECK(us[0] == us[1]);
}

int main()
{
  cylinder_opened_by_a_seam_unfolds_to_a_rectangle();
  cone_opened_by_a_seam_unfolds_to_a_sector();
  cube_unfolds_exactly();
  sphere_pieces_shrink_with_the_bound();
  components_and_non_manifold_vertex();
  bad_input_is_refused_and_maps_untouched();
  same_result_for_any_number_of_threads();
  return exit_code();
}
