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
// - bad input refused with a status, the output maps untouched (a face index map that is not a
//   numbering of the faces too); a Surface_mesh with removed faces not yet collected is processed;
//   the same result with 1 or 2 threads.
// Every piece is certified by flat_pieces_checker.h, which recomputes strains, orientations and
// outlines from the output maps alone; the functions' reports are compared with its figures, and a
// test corrupts a correct unfolding in several ways to show that the checker catches each.

#include "developable_test_meshes.h"
#include "flat_pieces_checker.h"

#include <CGAL/Polygon_mesh_processing/segment_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/unfold_developable_patches.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <CGAL/boost/graph/Euler_operations.h>

#include <limits>

using namespace developable_test;
using flat_pieces_checker::Flat_pieces_check;
using flat_pieces_checker::Piece_check;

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

// The independent check of the pieces, from the output maps alone.
Flat_pieces_check check_pieces(const Mesh& m, const Pieces& p)
{
  return flat_pieces_checker::check_flat_pieces(m, p.patch, p.seam, p.uv);
}

// The largest differences seen between the functions' reports and the checker's figures.
struct Report_differences
{
  double max_edge_strain = 0;
  double unfolded_area = 0; // relative to max(1, |area|)
  std::size_t comparisons = 0;
};

Report_differences& report_differences()
{
  static Report_differences d;
  return d;
}

// The reports of `result` (a test of the reports, not the certificate) agree with the checker:
// the same pieces, the same verdicts, strains and areas equal to rounding.
void compare_reports_with_checker(const PMP::Developable_patches_result& result, const Flat_pieces_check& check,
                                  const char* which)
{
  DA_CHECK_MSG(result.number_of_patches == check.pieces.size(),
               which << ": " << result.number_of_patches << " patches reported, " << check.pieces.size() << " checked");
  bool same_verdicts = true;
  double strain_difference = 0, area_difference = 0;
  for(const Piece_check& c : check.pieces)
  {
    if(c.patch_id < 0 || std::size_t(c.patch_id) >= result.patches.size())
    {
      same_verdicts = false;
      continue;
    }
    const PMP::Developable_patch_report& r = result.patches[std::size_t(c.patch_id)];
    same_verdicts = same_verdicts && r.number_of_faces == c.number_of_faces && r.is_disk == c.is_disk &&
                    r.outline_is_simple == c.outline_is_simple &&
                    r.number_of_flipped_faces == c.number_of_flipped_faces() &&
                    r.within_strain_bound == c.within(result.maximum_edge_strain);
    strain_difference = (std::max)(strain_difference, std::abs(r.max_edge_strain - c.max_edge_strain));
    area_difference = (std::max)(area_difference, std::abs(r.unfolded_area - c.unfolded_area) /
                                                    (std::max)(1., std::abs(c.unfolded_area)));
  }
  DA_CHECK_MSG(same_verdicts, which << ": faces, disk, simple outline, flips and within-bound as the checker's");
  const double total_difference = std::abs(result.max_edge_strain - check.max_edge_strain);
  DA_CHECK_MSG(strain_difference <= 1e-12 && total_difference <= 1e-12,
               which << ": |reported - checked| max strain " << total_difference << " overall, " << strain_difference
                     << " per patch at most");
  DA_CHECK_MSG(area_difference <= 1e-12, which << ": relative |reported - checked| unfolded area " << area_difference);
  DA_CHECK_MSG(result.all_within_strain_bound() == check.within_strain_bound(result.maximum_edge_strain),
               which << ": all_within_strain_bound() is the checker's verdict");
  Report_differences& d = report_differences();
  d.max_edge_strain = (std::max)({ d.max_edge_strain, strain_difference, total_difference });
  d.unfolded_area = (std::max)(d.unfolded_area, area_difference);
  ++d.comparisons;
}

// The certificate: the checker finds every piece a disk with a simple outline, no flipped or
// degenerate flat triangle, no torn edge, and strains within `bound`. Then the reports of both
// functions are compared with its figures.
Flat_pieces_check check_every_piece_within(const Mesh& m, const Pieces& p, double bound)
{
  DA_CHECK(bool(p.segmentation));
  DA_CHECK(bool(p.unfolding));
  const Flat_pieces_check check = check_pieces(m, p);
  DA_CHECK_EQ(check.number_of_faces, std::size_t(m.number_of_faces())); // num_faces() counts removed faces too
  DA_CHECK_MSG(check.within_strain_bound(bound), check.summary());
  DA_CHECK_LE(check.max_edge_strain, bound);
  compare_reports_with_checker(p.segmentation, check, "segmentation");
  compare_reports_with_checker(p.unfolding, check, "unfolding");
  return check;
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
  const Flat_pieces_check check = check_every_piece_within(m, p, 0.005);
  DA_CHECK_EQ(check.pieces.size(), std::size_t(1));
  DA_CHECK_EQ(p.segmentation.number_of_patches, std::size_t(1));
  DA_CHECK_LT(check.max_edge_strain, 1e-12);
  DA_CHECK_LT(p.segmentation.max_edge_strain, 1e-12);
  const double width = double(n) * 2 * radius * std::sin(pi / double(n));
  // Vertex 0 is (r, 0, 0) and vertex rows * n is (r, 0, h): both on the seam, each cut in two
  // copies a rectangle's width apart (a straight bottom and top: the chords add up exactly).
  DA_CHECK_LT(std::abs(farthest_copies(copies_of(m, p, Mesh::Vertex_index(0))) - width), 1e-9);
  DA_CHECK_LT(std::abs(farthest_copies(copies_of(m, p, Mesh::Vertex_index(rows * n))) - width), 1e-9);
  DA_CHECK_LT(std::abs(check.pieces[0].unfolded_area - width * height), 1e-9);
  DA_CHECK_LT(std::abs(p.segmentation.patches[0].unfolded_area - width * height), 1e-9);
  for(Edge e : edges(m))
    if(get(user, e))
      DA_CHECK(get(p.seam, e));
  DA_CHECK_LT(std::abs(p.segmentation.seam_length - height), 1e-12);

  section("cylinder without seam: more than one piece, each within the bound");
  Mesh annulus = to_surface_mesh<Kernel::Point_3>(s);
  Pieces q = cut_and_unfold(annulus);
  const Flat_pieces_check annulus_check = check_every_piece_within(annulus, q, 0.005);
  DA_CHECK_GT(annulus_check.pieces.size(), std::size_t(1));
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
  const Flat_pieces_check check = check_every_piece_within(m, p, 0.005);
  DA_CHECK_EQ(check.pieces.size(), std::size_t(1));
  DA_CHECK_EQ(p.segmentation.number_of_patches, std::size_t(1));
  DA_CHECK_LT(check.max_edge_strain, 1e-12);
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
  const Flat_pieces_check check = check_every_piece_within(m, p, 0.005);
  double area = 0, checked_area = 0;
  for(const auto& r : p.segmentation.patches)
  {
    area += r.unfolded_area;
    DA_CHECK(r.method == PMP::Patch_unfolding_method::ISOMETRIC);
  }
  for(const Piece_check& c : check.pieces)
    checked_area += c.unfolded_area;
  DA_CHECK_LT(std::abs(checked_area - 6), 1e-12);
  DA_CHECK_LT(std::abs(area - 6), 1e-12);
  DA_CHECK_LT(check.max_edge_strain, 1e-12);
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
    const Flat_pieces_check check = check_every_piece_within(m, p, bound);
    std::cout << "  bound " << bound << ": " << p.segmentation.number_of_patches << " pieces, max strain "
              << p.segmentation.max_edge_strain << " (checked: " << check.max_edge_strain << ")\n";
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
  check_every_piece_within(m, p, 0.005);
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
  const Flat_pieces_check bowtie_check = check_every_piece_within(bowtie, q, 0.005);
  DA_CHECK_GE(bowtie_check.pieces.size(), std::size_t(2));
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
    DA_CHECK(p.segmentation.status == PMP::Developable_patches_status::EMPTY_MESH);
    DA_CHECK(!p.unfolding);
  }
  {
    Mesh quads = make_quad_mesh<Kernel::Point_3>();
    Pieces p = cut_and_unfold(quads);
    DA_CHECK(p.segmentation.status == PMP::Developable_patches_status::NOT_TRIANGLE_MESH);
    DA_CHECK(untouched(quads, p));
  }
  {
    Mesh m = to_surface_mesh<Kernel::Point_3>(make_plane(4));
    m.point(Mesh::Vertex_index(3)) = Kernel::Point_3(std::numeric_limits<double>::quiet_NaN(), 0, 0);
    Pieces p = cut_and_unfold(m);
    DA_CHECK(p.segmentation.status == PMP::Developable_patches_status::NON_FINITE_COORDINATES);
    DA_CHECK(p.unfolding.status == PMP::Developable_patches_status::NON_FINITE_COORDINATES);
    DA_CHECK(untouched(m, p));
  }
  for(double bound : { 0., -1., 1., std::numeric_limits<double>::quiet_NaN() })
  {
    Mesh m = to_surface_mesh<Kernel::Point_3>(make_plane(4));
    Pieces p = cut_and_unfold(m, PMP::parameters::maximum_edge_strain(bound));
    DA_CHECK(p.segmentation.status == PMP::Developable_patches_status::INVALID_PARAMETER);
    DA_CHECK(untouched(m, p));
  }
  {
    Mesh m = to_surface_mesh<Kernel::Point_3>(make_plane(4));
    auto ids = m.add_property_map<Face, long>("f:bad", -1).first;
    auto uv = m.add_property_map<Halfedge, Kernel::Point_2>("h:uv", Kernel::Point_2(7, 7)).first;
    const auto r = PMP::unfold_developable_patches(m, ids, uv);
    DA_CHECK(r.status == PMP::Developable_patches_status::INVALID_PARAMETER);
    DA_CHECK(uv[*halfedges(m).begin()] == Kernel::Point_2(7, 7));
  }
  {
    Mesh m = to_surface_mesh<Kernel::Point_3>(make_plane(4));
    Halfedge h = *halfedges(m).begin();
    m.set_next(h, h); // a broken structure
    Pieces p = cut_and_unfold(m);
    DA_CHECK(p.segmentation.status == PMP::Developable_patches_status::INVALID_MESH);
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
    check_every_piece_within(m, p, 0.005);
    for(Face f : faces(m))
      ids[run].push_back(p.patch[f]);
    for(Halfedge h : halfedges(m))
      if(!is_border(h, m))
        us[run].push_back(CGAL::to_double(p.uv[h].x()));
  }
  DA_CHECK(ids[0] == ids[1]);
  DA_CHECK(us[0] == us[1]);
}


// ------------------------------------------------------------------------------------------------
// The checker itself: it passes a correct unfolding and flags each kind of bad piece.

typedef Mesh::Property_map<Halfedge, Kernel::Point_2> UV_map;

// A copy of the flat points of `p`, to corrupt.
UV_map copy_of_uv(Mesh& m, const Pieces& p, const std::string& name)
{
  UV_map copy = m.add_property_map<Halfedge, Kernel::Point_2>(name).first;
  for(Halfedge h : halfedges(m))
    copy[h] = p.uv[h];
  return copy;
}

// Applies `transform` to the flat point of every corner: copies of one point stay copies of one point.
template <typename Transform>
void transform_uv(const Mesh& m, UV_map uv, const Transform& transform)
{
  for(Face f : faces(m))
    for(Halfedge h : halfedges_around_face(halfedge(f, m), m))
      uv[h] = transform(uv[h]);
}

// The piece of a one-patch corruption, or a failed check.
const Piece_check* only_piece(const Flat_pieces_check& c)
{
  DA_CHECK_EQ(c.pieces.size(), std::size_t(1));
  return c.pieces.size() == 1 ? &c.pieces[0] : nullptr;
}

// Corruptions of the cylinder opened by a seam (one rectangular piece).
void checker_flags_corrupted_cylinder()
{
  const std::size_t n = 48, rows = 12;
  const Soup s = make_cylinder(n, rows, 1, 2);
  Mesh m = to_surface_mesh<Kernel::Point_3>(s);
  const auto user = seam_along_first_column(m, s);
  Pieces p = cut_and_unfold(m, PMP::parameters::maximum_edge_strain(0.005).edge_is_constrained_map(user));
  UV_map bad = copy_of_uv(m, p, "h:corrupted");
  auto check_bad = [&]() { return flat_pieces_checker::check_flat_pieces(m, p.patch, p.seam, bad); };
  auto restore = [&]() {
    for(Halfedge h : halfedges(m))
      bad[h] = p.uv[h];
  };
  {
    const Flat_pieces_check c = check_bad();
    const Piece_check* r = only_piece(c);
    if(r == nullptr)
      return;
    DA_CHECK_MSG(c.within_strain_bound(0.005) && r->is_disk && r->outline_is_simple && r->number_of_outline_loops == 1,
                 "the correct unfolding passes: " << c.summary());
  }
  const Mesh::Vertex_index v(6 * n + 24), w(6 * n + 25); // inner vertices, joined by an edge
  const Halfedge vw = halfedge(v, w, m).first;           // from v to w, in a face
  {
    // Every corner of v moved away from w: the edge vw 1 % longer, the piece still glued.
    const Kernel::Point_2 a = bad[vw], q = bad[prev(vw, m)];
    const Kernel::Point_2 moved = a + 1.01 * (q - a);
    for(Halfedge h : halfedges_around_target(v, m))
      if(!is_border(h, m) && bad[h] == q)
        bad[h] = moved;
    const Flat_pieces_check c = check_bad();
    const Piece_check* r = only_piece(c);
    DA_CHECK_MSG(r && !c.within_strain_bound(0.005) && r->max_edge_strain > 0.0099 && r->max_edge_strain < 0.0101 &&
                   r->number_of_torn_edges == 0 && r->is_disk && r->outline_is_simple &&
                   r->number_of_flipped_faces() == 0,
                 "one vertex moved to stretch an edge by 1 %: flagged by the strain alone: " << c.summary());
  }
  {
    // One corner of an inner edge moved by 1e-6: the strain stays within, the piece tears.
    restore();
    bad[vw] = bad[vw] + Kernel::Vector_2(1e-6, 0);
    const Flat_pieces_check c = check_bad();
    const Piece_check* r = only_piece(c);
    DA_CHECK_MSG(r && !c.within_strain_bound(0.005) && r->number_of_torn_edges == 2 &&
                   std::abs(r->largest_tear - 1e-6) < 1e-12 && r->max_edge_strain < 0.005 && !r->is_disk,
                 "one corner moved by 1e-6: 2 torn edges, tear " << (r ? r->largest_tear : 0.)
                   << ", Euler characteristic " << (r ? r->euler_characteristic : 0) << ": " << c.summary());
  }
  {
    // The whole piece mirrored: every triangle clockwise, the lengths and the outline unchanged.
    restore();
    transform_uv(m, bad, [](const Kernel::Point_2& q) { return Kernel::Point_2(-q.x(), q.y()); });
    const Flat_pieces_check c = check_bad();
    const Piece_check* r = only_piece(c);
    DA_CHECK_MSG(r && !c.within_strain_bound(0.005) && r->number_of_clockwise_faces == r->number_of_faces &&
                   r->max_edge_strain < 1e-12 && r->is_disk && r->outline_is_simple,
                 "the piece mirrored: " << c.summary());
  }
  // A frame of the rectangle: s along its width (from one copy of vertex 0 to the other), t across.
  const std::vector<Kernel::Point_2> copies = copies_of(m, p, Mesh::Vertex_index(0));
  Kernel::Point_2 origin = copies.front(), far_end = origin;
  for(const Kernel::Point_2& q : copies)
    if(CGAL::squared_distance(origin, q) > CGAL::squared_distance(origin, far_end))
      far_end = q;
  const Kernel::Vector_2 u = (far_end - origin) / std::sqrt(CGAL::squared_distance(origin, far_end));
  const Kernel::Vector_2 across(-u.y(), u.x());
  const double width = std::sqrt(CGAL::squared_distance(origin, far_end));
  {
    // Folded in two along the middle generator: the folded half clockwise, lying on the other.
    restore();
    transform_uv(m, bad, [&](const Kernel::Point_2& q) {
      const double beyond = (q - origin) * u - width / 2;
      return beyond > 0 ? q - 2 * beyond * u : q;
    });
    const Flat_pieces_check c = check_bad();
    const Piece_check* r = only_piece(c);
    DA_CHECK_MSG(r && !c.within_strain_bound(0.005) && r->number_of_clockwise_faces == r->number_of_faces / 2 &&
                   !r->outline_is_simple && r->number_of_torn_edges == 0 && r->max_edge_strain < 1e-9,
                 "folded over itself: " << c.summary());
  }
  {
    // Wrapped round 1.25 times (orientation-preserving): its ends overlap, no triangle flips.
    restore();
    transform_uv(m, bad, [&](const Kernel::Point_2& q) {
      const double angle = 2 * pi * 1.25 * ((q - origin) * u) / width, radius = 3 - (q - origin) * across;
      return Kernel::Point_2(radius * std::cos(angle), radius * std::sin(angle));
    });
    const Flat_pieces_check c = check_bad();
    const Piece_check* r = only_piece(c);
    // Flagged under a bound above its strain too: by the outline alone.
    DA_CHECK_MSG(r && r->max_edge_strain < 1e3 && !c.within_strain_bound(1e3) && !r->outline_is_simple &&
                   r->number_of_flipped_faces() == 0 && r->number_of_torn_edges == 0 && r->is_disk,
                 "wrapped round so that its outline crosses itself (no flip, no tear): " << c.summary());
  }
  {
    // Without the seam map the seam is an inner edge whose two faces are a rectangle apart.
    const Flat_pieces_check c =
      flat_pieces_checker::check_flat_pieces(m, p.patch, CGAL::Constant_property_map<Edge, bool>(false), p.uv);
    const Piece_check* r = only_piece(c);
    DA_CHECK_MSG(r && !c.within_strain_bound(0.005) && r->number_of_torn_edges == rows && !r->is_disk,
                 "the seam forgotten: " << c.summary());
  }
  m.remove_property_map(bad);
}

void checker_flags_corrupted_unfoldings()
{
  section("the checker: passes correct unfoldings, flags each corruption of them");
  checker_flags_corrupted_cylinder();
  {
    // A flat square: the corner vertex 4 = (1, -1) is in one triangle, mirrored across its other side.
    Mesh m = to_surface_mesh<Kernel::Point_3>(make_plane(4));
    Pieces p = cut_and_unfold(m);
    check_every_piece_within(m, p, 0.005);
    UV_map bad = copy_of_uv(m, p, "h:corrupted");
    std::vector<Halfedge> ear;
    for(Halfedge h : halfedges_around_target(Mesh::Vertex_index(4), m))
      if(!is_border(h, m))
        ear.push_back(h);
    DA_CHECK_EQ(ear.size(), std::size_t(1));
    const Kernel::Line_2 side(bad[prev(ear[0], m)], bad[next(ear[0], m)]);
    const Kernel::Point_2 b = bad[ear[0]];
    bad[ear[0]] = b + 2 * (side.projection(b) - b);
    const Flat_pieces_check c = flat_pieces_checker::check_flat_pieces(m, p.patch, p.seam, bad);
    DA_CHECK_MSG(!c.within_strain_bound(0.005) && c.number_of_clockwise_faces() == 1 && c.number_of_torn_edges() == 0 &&
                   c.max_edge_strain < 1e-9 && c.number_of_non_disks() == 0 && c.number_of_non_simple_outlines() == 0,
                 "one triangle mirrored: " << c.summary());
  }
  {
    // Two patches of a cube under one id: two disks glued nowhere, not one disk.
    Mesh m = make_cube<Kernel::Point_3>(1, true);
    Pieces p = cut_and_unfold(m);
    DA_CHECK_GE(p.segmentation.number_of_patches, std::size_t(2));
    auto merged = m.add_property_map<Face, std::size_t>("f:merged").first;
    for(Face f : faces(m))
      merged[f] = p.patch[f] == 1 ? 0 : p.patch[f];
    const Flat_pieces_check c = flat_pieces_checker::check_flat_pieces(m, merged, p.seam, p.uv);
    const Piece_check* r = c.piece(0);
    DA_CHECK_MSG(r && !c.within_strain_bound(0.005) && !r->is_disk && !r->faces_connected && r->max_edge_strain < 1e-12,
                 "two patches of a cube merged: " << (r ? r->number_of_outline_loops : 0)
                   << " outline loops, Euler characteristic " << (r ? r->euler_characteristic : 0) << ": "
                   << c.summary());
  }
}

// ------------------------------------------------------------------------------------------------

void face_index_map_must_number_the_faces()
{
  section("a face index map that is not a numbering of the faces: refused, the output maps untouched");
  Mesh m = to_surface_mesh<Kernel::Point_3>(make_plane(4));
  const std::size_t nf = m.number_of_faces();
  typedef Mesh::Property_map<Face, std::size_t> Face_indices;
  const Face_indices duplicated = m.add_property_map<Face, std::size_t>("f:duplicated").first;
  const Face_indices too_large = m.add_property_map<Face, std::size_t>("f:too_large").first;
  const Face_indices reversed = m.add_property_map<Face, std::size_t>("f:reversed").first;
  std::size_t i = 0;
  for(Face f : faces(m))
  {
    duplicated[f] = i / 2; // in range, each index twice
    too_large[f] = i + 1;  // distinct, the last one is nf
    reversed[f] = nf - 1 - i;
    ++i;
  }
  const auto patch = m.add_property_map<Face, std::size_t>("f:sentinel_patch", std::size_t(-1)).first;
  const auto seam = m.add_property_map<Edge, bool>("e:sentinel_seam", true).first;
  const auto uv = m.add_property_map<Halfedge, Kernel::Point_2>("h:sentinel_uv", Kernel::Point_2(7, 7)).first;
  const auto one_patch = m.add_property_map<Face, std::size_t>("f:one_patch", 0).first;
  auto untouched = [&]() {
    for(Face f : faces(m))
      if(patch[f] != std::size_t(-1))
        return false;
    for(Edge e : edges(m))
      if(!seam[e])
        return false;
    for(Halfedge h : halfedges(m))
      if(uv[h] != Kernel::Point_2(7, 7))
        return false;
    return true;
  };
  for(const Face_indices& bad : { duplicated, too_large })
  {
    const auto segmentation = PMP::segment_developable_patches(m, patch, seam, PMP::parameters::face_index_map(bad));
    DA_CHECK_MSG(segmentation.status == PMP::Developable_patches_status::INVALID_PARAMETER &&
                   !segmentation.message.empty(),
                 "segment: " << PMP::to_string(segmentation.status) << ": " << segmentation.message);
    const auto unfolding = PMP::unfold_developable_patches(m, one_patch, uv, PMP::parameters::face_index_map(bad));
    DA_CHECK_MSG(unfolding.status == PMP::Developable_patches_status::INVALID_PARAMETER && !unfolding.message.empty(),
                 "unfold: " << PMP::to_string(unfolding.status) << ": " << unfolding.message);
    DA_CHECK(untouched());
  }
  // A numbering in another order is accepted, and its pieces pass the checker.
  Pieces p = cut_and_unfold(m, PMP::parameters::maximum_edge_strain(0.005).face_index_map(reversed));
  check_every_piece_within(m, p, 0.005);
}

void removed_faces_not_collected()
{
  section("a Surface_mesh with removed faces not yet collected: processed, every piece passes the checker");
  {
    // A flat square with two holes (two inner quads) and a notch in one corner.
    const std::size_t n = 8;
    Mesh m = to_surface_mesh<Kernel::Point_3>(make_plane(n));
    const std::vector<Face> removed = { Face(2 * (3 * n + 3)), Face(2 * (3 * n + 3) + 1), Face(2 * (5 * n + 6)),
                                        Face(2 * (5 * n + 6) + 1), Face(0) };
    for(Face f : removed)
      CGAL::Euler::remove_face(halfedge(f, m), m);
    DA_CHECK(m.has_garbage() && m.number_of_removed_faces() == removed.size());
    DA_CHECK(CGAL::is_valid_polygon_mesh(m));
    Pieces p = cut_and_unfold(m);
    const Flat_pieces_check check = check_every_piece_within(m, p, 0.005);
    DA_CHECK_GT(check.pieces.size(), std::size_t(1)); // a square with holes is not a disk

    // With a face index map: a numbering of the faces that remain is taken; the mesh's own
    // indices, which keep the gaps of the removed faces, are refused (not read out of range).
    auto compact = m.add_property_map<Face, std::size_t>("f:compact").first;
    std::size_t i = 0;
    for(Face f : faces(m))
      compact[f] = i++;
    Pieces q = cut_and_unfold(m, PMP::parameters::maximum_edge_strain(0.005).face_index_map(compact));
    check_every_piece_within(m, q, 0.005);
    auto patch = m.add_property_map<Face, std::size_t>("f:patch_of_own_indices", std::size_t(-1)).first;
    auto seam = m.add_property_map<Edge, bool>("e:seam_of_own_indices", false).first;
    const auto own = PMP::segment_developable_patches(m, patch, seam, PMP::parameters::face_index_map(get(CGAL::face_index, m)));
    DA_CHECK_MSG(own.status == PMP::Developable_patches_status::INVALID_PARAMETER,
                 "the mesh's own face indices, with gaps: " << PMP::to_string(own.status) << ": " << own.message);
  }
  {
    // A sphere with every 7th face removed.
    Mesh m = to_surface_mesh<Kernel::Point_3>(make_icosphere(2));
    std::vector<Face> removed;
    for(Face f : faces(m))
      if(std::size_t(f) % 7 == 3)
        removed.push_back(f);
    for(Face f : removed)
      CGAL::Euler::remove_face(halfedge(f, m), m);
    DA_CHECK(m.has_garbage() && m.number_of_removed_faces() == removed.size());
    DA_CHECK(CGAL::is_valid_polygon_mesh(m));
    Pieces p = cut_and_unfold(m);
    check_every_piece_within(m, p, 0.005);
  }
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
  checker_flags_corrupted_unfoldings();
  face_index_map_must_number_the_faces();
  removed_faces_not_collected();
  const Report_differences& d = report_differences();
  std::cout << "Reports against the checker, " << d.comparisons
            << " results: largest |reported - checked| max edge strain " << d.max_edge_strain << ", relative unfolded area " << d.unfolded_area << "\n";
  return exit_code();
}
