// Properties of refine_developable_patches(), each measured by code independent of the
// refinement (angles from CGAL::approximate_angle, distances from the points):
// - a low spherical cap, one patch, refines to |angle defect| <= kappa at every inner vertex
//   within the deviation bound d, the connectivity unchanged; with a bound too tight for that, the
//   bound still holds and the result says how many vertices stay above kappa;
// - the same cap cut into two patches: the vertices on the seam are not inner and keep their
//   curvature, and each patch reports its own largest defect;
// - a constrained vertex never moves (its exact point), and a vertex that starts beyond the bound
//   from its reference does not go farther;
// - a mesh that is already developable inside (a cylinder) is not touched, to the last bit;
// - the same points on a Polyhedron_3 as on a Surface_mesh (up to rounding: the elements come in
//   another order), and to the last bit with 1 or 2 threads;
// - bad input (empty mesh, quads, NaN point, NaN reference, parameters out of range, patch id out
//   of range): a status and a message, the mesh untouched.
// And of merge_developable_patches(), with every piece certified by flat_pieces_checker.h from the
// output maps of unfold_developable_patches() alone:
// - a cylinder cut into 8 strips, opened by a user seam, merges into one piece (an exact
//   rectangle); without the seam, into one piece too, opened along a ruling (the last merge glues
//   one run of the shared border and keeps the other a seam: an annulus is never a piece);
// - a bumpy blob (not developable) cut by segment_developable_patches(): fewer pieces, every one
//   within the strain bound, every inner defect within kappa, every vertex within d;
// - the same result with 1 or 2 threads; bad input refused, the mesh and maps untouched;
// - a cube: without sharp-edge seams its faces merge across its edges (folds) into fewer than 6
//   pieces; with sharp_edge_angle(30) (and no folds) its 12 edges are seams and its 6 faces the
//   pieces;
// - a target number of pieces: the merging stops there; without a deviation bound, the bound
//   doubles until the target is reached;
// - a plane cut into two along a staircase of mesh edges: the merging's seam smoothing halves the
//   largest turn of the seam at least, every vertex stays in the plane, within d, the border
//   fixed; as a user seam, nothing moves.

#include "developable_test_meshes.h"

#include "certified_pieces.h"

#include <CGAL/Polygon_mesh_processing/merge_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/refine_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/segment_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/unfold_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/Kernel/global_functions.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <array>
#include <limits>
#include <map>

using namespace developable_test;

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Face_index Face;
typedef Mesh::Vertex_index Vertex;

// A spherical cap of radius R over the square [-1, 1]^2 (n x n quads): z = sqrt(R^2 - x^2 - y^2).
Soup make_spherical_cap(std::size_t n, double R)
{
  return make_grid(n, n, false, [&](std::size_t i, std::size_t j) {
    const double x = -1 + 2 * double(i) / double(n), y = -1 + 2 * double(j) / double(n);
    return Vec{ x, y, std::sqrt(R * R - x * x - y * y) };
  });
}

// 2 pi minus the angle sum (CGAL::approximate_angle, in degrees) of every interior vertex whose
// faces all have the same id in `patch`; others are left out.
template <typename PatchMap>
std::vector<double> inner_defects(const Mesh& m, const PatchMap& patch)
{
  std::vector<double> out;
  for(Vertex v : vertices(m))
  {
    if(is_border(v, m))
      continue;
    double degrees = 0;
    bool one_patch = true;
    const std::size_t first = patch[face(halfedge(v, m), m)];
    for(auto h : halfedges_around_target(v, m))
    {
      one_patch = one_patch && patch[face(h, m)] == first;
      degrees += CGAL::approximate_angle(m.point(source(h, m)), m.point(v), m.point(target(next(h, m), m)));
    }
    if(one_patch)
      out.push_back(2 * pi - degrees * pi / 180);
  }
  return out;
}

double max_abs(const std::vector<double>& x)
{
  double m = 0;
  for(double y : x)
    m = (std::max)(m, std::abs(y));
  return m;
}

double sum_of_squares(const std::vector<double>& x)
{
  double s = 0;
  for(double y : x)
    s += y * y;
  return s;
}

void spherical_cap_refines_within_the_bounds()
{
  section("a low spherical cap (one patch) refines to |K| <= kappa within d");
  Mesh m = to_surface_mesh<Point>(make_spherical_cap(20, 2));
  const std::vector<Vec> before = points_of(m);
  const auto connectivity = faces_of(m);
  auto patch = m.add_property_map<Face, std::size_t>("f:patch", 0).first;
  const double height = 2 - std::sqrt(4. - 2.); // of the corners below the apex
  const double d = 0.4 * height, kappa = 5e-4;
  const double defect_before = max_abs(inner_defects(m, patch));
  std::cout << "  cap height " << height << ", largest inner defect " << defect_before << "\n";
  DA_CHECK_GT(defect_before, 5 * kappa); // a real test: far from developable at the start

  const PMP::Developable_refinement_result r =
    PMP::refine_developable_patches(m, patch, CGAL::parameters::maximum_deviation(d).maximum_angle_defect(kappa));
  std::cout << "  " << r.number_of_iterations << " steps, " << r.number_of_inner_vertices
            << " inner vertices, largest defect " << r.initial_max_inner_angle_defect << " -> "
            << r.max_inner_angle_defect << ", largest deviation " << r.max_deviation << "\n";
  DA_CHECK(bool(r));
  DA_CHECK(r.all_within_angle_defect_bound());
  DA_CHECK_EQ(r.number_of_inner_vertices, std::size_t(19 * 19));
  const double measured = max_abs(inner_defects(m, patch));
  DA_CHECK_LE(measured, kappa);
  DA_CHECK_LE(std::abs(measured - r.max_inner_angle_defect), 1e-9);
  DA_CHECK_EQ(r.max_inner_angle_defect_of_patch.size(), std::size_t(1));
  DA_CHECK_LE(max_distance(points_of(m), before), d * (1 + 1e-12));
  DA_CHECK_LE(std::abs(max_distance(points_of(m), before) - r.max_deviation), 1e-12);
  DA_CHECK(faces_of(m) == connectivity);
  for(const Vec& p : points_of(m))
    DA_CHECK(p.allFinite());

  section("the same cap with a tighter bound: the defects decrease, the bound holds");
  Mesh tight = to_surface_mesh<Point>(make_spherical_cap(20, 2));
  auto tight_patch = tight.add_property_map<Face, std::size_t>("f:patch", 0).first;
  const PMP::Developable_refinement_result t =
    PMP::refine_developable_patches(tight, tight_patch, CGAL::parameters::maximum_deviation(0.02 * height));
  std::cout << "  d = " << 0.02 * height << ": largest defect " << t.initial_max_inner_angle_defect << " -> "
            << t.max_inner_angle_defect << ", " << t.number_of_inner_vertices_above_bound << " above, "
            << t.number_of_vertices_at_deviation_bound << " at the bound\n";
  DA_CHECK(bool(t));
  DA_CHECK_LE(max_distance(points_of(tight), before), 0.02 * height * (1 + 1e-12));
  DA_CHECK_LT(t.max_inner_angle_defect, t.initial_max_inner_angle_defect);
  DA_CHECK_GT(t.number_of_inner_vertices_above_bound, std::size_t(0)); // the bound is too tight
  DA_CHECK_GT(t.number_of_vertices_at_deviation_bound, std::size_t(0));
  DA_CHECK(!t.all_within_angle_defect_bound());
}

void seams_keep_their_curvature()
{
  section("the cap cut in two patches: seam vertices are not inner");
  Mesh m = to_surface_mesh<Point>(make_spherical_cap(20, 2));
  auto patch = m.add_property_map<Face, std::size_t>("f:patch", 0).first;
  for(Face f : faces(m))
  {
    Vec c = Vec::Zero();
    for(Vertex v : vertices_around_face(halfedge(f, m), m))
      c += Vec(m.point(v).x(), m.point(v).y(), m.point(v).z());
    patch[f] = c.x() < 0 ? 0 : 1;
  }
  const PMP::Developable_refinement_result r =
    PMP::refine_developable_patches(m, patch, CGAL::parameters::maximum_deviation(0.1));
  std::cout << "  " << r.number_of_inner_vertices << " inner vertices, largest defect "
            << r.max_inner_angle_defect << " (patches " << r.max_inner_angle_defect_of_patch[0] << ", "
            << r.max_inner_angle_defect_of_patch[1] << ")\n";
  DA_CHECK(r.all_within_angle_defect_bound());
  DA_CHECK_EQ(r.number_of_inner_vertices, std::size_t(19 * 19 - 19)); // the column x = 0 is the seam
  DA_CHECK_EQ(r.max_inner_angle_defect_of_patch.size(), std::size_t(2));
  DA_CHECK_LE(max_abs(inner_defects(m, patch)), r.maximum_angle_defect);
}

void constrained_and_reference()
{
  section("constrained vertices never move; a vertex beyond the bound does not go farther");
  const Soup cap = make_spherical_cap(16, 2);
  Mesh m = to_surface_mesh<Point>(cap);
  auto patch = m.add_property_map<Face, std::size_t>("f:patch", 0).first;
  auto fixed = m.add_property_map<Vertex, bool>("v:fixed", false).first;
  std::size_t k = 0;
  for(Vertex v : vertices(m))
    fixed[v] = (k++ % 7 == 3);
  // The reference: the cap raised by 0.05 at its first vertices, so they start beyond d = 0.02.
  auto reference = m.add_property_map<Vertex, Point>("v:reference").first;
  k = 0;
  for(Vertex v : vertices(m))
    reference[v] = m.point(v) + Kernel::Vector_3(0, 0, k++ < 10 ? 0.05 : 0.);
  const std::vector<Vec> before = points_of(m);
  const double squares_before = sum_of_squares(inner_defects(m, patch));
  const PMP::Developable_refinement_result r = PMP::refine_developable_patches(
    m, patch,
    CGAL::parameters::maximum_deviation(0.02).vertex_is_constrained_map(fixed).reference_point_map(reference));
  DA_CHECK(bool(r));
  std::cout << "  largest defect " << r.initial_max_inner_angle_defect << " -> " << r.max_inner_angle_defect
            << ", largest deviation " << r.max_deviation << "\n";
  const double squares_after = sum_of_squares(inner_defects(m, patch));
  std::cout << "  sum of squared inner defects " << squares_before << " -> " << squares_after << "\n";
  DA_CHECK_LT(squares_after, 0.5 * squares_before);
  const std::vector<Vec> after = points_of(m);
  k = 0;
  std::size_t moved = 0;
  for(Vertex v : vertices(m))
  {
    const std::size_t i = k++;
    if(fixed[v])
      DA_CHECK(std::memcmp(before[i].data(), after[i].data(), sizeof(Vec)) == 0);
    moved += !(before[i] == after[i]);
    const Vec ref(reference[v].x(), reference[v].y(), reference[v].z());
    const double allowed = (std::max)(0.02, (before[i] - ref).norm());
    DA_CHECK_LE((after[i] - ref).norm(), allowed * (1 + 1e-12));
  }
  DA_CHECK_GT(moved, std::size_t(100));
}

void developable_mesh_untouched()
{
  section("a cylinder is developable inside: nothing moves");
  Mesh m = to_surface_mesh<Point>(make_cylinder());
  auto patch = m.add_property_map<Face, std::size_t>("f:patch", 0).first;
  const std::vector<Vec> before = points_of(m);
  const PMP::Developable_refinement_result r = PMP::refine_developable_patches(m, patch);
  DA_CHECK(r.all_within_angle_defect_bound());
  DA_CHECK_EQ(r.number_of_iterations, std::size_t(0));
  DA_CHECK_GT(r.number_of_inner_vertices, std::size_t(0));
  DA_CHECK(bitwise_equal(points_of(m), before));
}

void same_points_on_polyhedron_and_threads()
{
  section("the same points on a Polyhedron_3, and with 1 or 2 threads");
  Mesh m = to_surface_mesh<Point>(make_spherical_cap(16, 2));
  typedef CGAL::Polyhedron_3<Kernel> Polyhedron;
  Polyhedron p;
  std::map<std::array<double, 3>, std::size_t> index_by_point;
  for(Vertex v : vertices(m))
    index_by_point[{ m.point(v).x(), m.point(v).y(), m.point(v).z() }] = v.idx();
  CGAL::copy_face_graph(m, p);
  std::vector<std::size_t> index_of;
  for(auto v : vertices(p))
    index_of.push_back(index_by_point[{ v->point().x(), v->point().y(), v->point().z() }]);
  m.add_property_map<Face, std::size_t>("f:patch", 0); // copied with the mesh below
  std::vector<Vec> runs[2];
  for(int run = 0; run < 2; ++run)
  {
#ifdef CGAL_LINKED_WITH_TBB
    tbb::global_control threads(tbb::global_control::max_allowed_parallelism, std::size_t(run + 1));
#endif
    Mesh copy = m;
    auto copy_patch = copy.add_property_map<Face, std::size_t>("f:patch", 0).first; // the copied map (CGAL 6: property_map() returns an optional)
    DA_CHECK(bool(PMP::refine_developable_patches(copy, copy_patch, CGAL::parameters::maximum_deviation(0.05))));
    runs[run] = points_of(copy);
  }
  DA_CHECK(bitwise_equal(runs[0], runs[1]));
  const PMP::Developable_refinement_result r = PMP::refine_developable_patches(
    p, CGAL::Constant_property_map<Polyhedron::Face_handle, std::size_t>(0),
    CGAL::parameters::maximum_deviation(0.05));
  DA_CHECK(bool(r));
  // In the order of the Surface_mesh's vertices (copy_face_graph() need not keep it).
  std::vector<Vec> on_polyhedron(num_vertices(m));
  std::size_t k = 0;
  for(auto v : vertices(p))
    on_polyhedron[index_of[k++]] = Vec(v->point().x(), v->point().y(), v->point().z());
  std::cout << "  Polyhedron_3 against Surface_mesh: largest difference " << max_distance(on_polyhedron, runs[0]) << "\n";
  // Its vertices and faces come in another order: the sums are added in another order.
  DA_CHECK_LE(max_distance(on_polyhedron, runs[0]), 1e-12);
}

void bad_input_refused()
{
  section("bad input: a status and a message, the mesh untouched");
  typedef PMP::Developable_patches_status Status;
  auto expect = [](const PMP::Developable_refinement_result& r, Status s, const char* what) {
    std::cout << "  " << what << ": " << to_string(r.status) << ": " << r.message << "\n";
    DA_CHECK_MSG(r.status == s && !r.message.empty(), what);
  };
  {
    Mesh empty;
    auto patch = empty.add_property_map<Face, std::size_t>("f:patch", 0).first;
    expect(PMP::refine_developable_patches(empty, patch), Status::EMPTY_MESH, "empty mesh");
  }
  {
    Mesh quads = make_quad_mesh<Point>();
    auto patch = quads.add_property_map<Face, std::size_t>("f:patch", 0).first;
    const std::vector<Vec> before = points_of(quads);
    expect(PMP::refine_developable_patches(quads, patch), Status::NOT_TRIANGLE_MESH, "quads");
    DA_CHECK(bitwise_equal(points_of(quads), before));
  }
  const Mesh cap = to_surface_mesh<Point>(make_spherical_cap(8, 4));
  const std::vector<Vec> before = points_of(cap);
  auto run = [&](auto&& edit, const auto& np, Status s, const char* what) {
    Mesh m = cap;
    auto patch = m.add_property_map<Face, std::size_t>("f:patch", 0).first;
    auto reference = m.add_property_map<Vertex, Point>("v:reference").first;
    for(Vertex v : vertices(m))
      reference[v] = m.point(v);
    edit(m, patch, reference);
    const std::vector<Vec> edited = points_of(m);
    expect(PMP::refine_developable_patches(m, patch, np.reference_point_map(reference)), s, what);
    const std::vector<Vec> after = points_of(m);
    DA_CHECK(after.size() == edited.size() &&
             std::memcmp(after.data(), edited.data(), after.size() * sizeof(Vec)) == 0);
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto nothing = [](Mesh&, auto&, auto&) {};
  run([&](Mesh& m, auto&, auto&) { m.point(*vertices(m).begin()) = Point(nan, 0, 0); },
      CGAL::parameters::developable_approximation_parameters(), Status::NON_FINITE_COORDINATES, "NaN point");
  run([&](Mesh& m, auto&, auto& reference) { reference[*vertices(m).begin()] = Point(0, nan, 0); },
      CGAL::parameters::developable_approximation_parameters(), Status::NON_FINITE_COORDINATES, "NaN reference");
  run(nothing, CGAL::parameters::maximum_angle_defect(0), Status::INVALID_PARAMETER, "maximum_angle_defect 0");
  run(nothing, CGAL::parameters::maximum_angle_defect(nan), Status::INVALID_PARAMETER, "maximum_angle_defect NaN");
  run(nothing, CGAL::parameters::maximum_deviation(-1), Status::INVALID_PARAMETER, "maximum_deviation -1");
  run(nothing, CGAL::parameters::maximum_deviation(std::numeric_limits<double>::infinity()),
      Status::INVALID_PARAMETER, "maximum_deviation infinite");
  run([&](Mesh& m, auto& patch, auto&) { patch[*faces(m).begin()] = std::size_t(-1); },
      CGAL::parameters::developable_approximation_parameters(), Status::INVALID_PARAMETER, "patch id out of range");
  run([&](Mesh& m, auto& patch, auto&) { patch[*faces(m).begin()] = num_faces(m); },
      CGAL::parameters::developable_approximation_parameters(), Status::INVALID_PARAMETER, "patch id = number of faces");
  (void)before;
}

typedef Mesh::Edge_index Edge;
typedef Mesh::Halfedge_index Halfedge;

Vec centroid(const Mesh& m, Face f)
{
  Vec c = Vec::Zero();
  for(Vertex v : vertices_around_face(halfedge(f, m), m))
    c += Vec(m.point(v).x(), m.point(v).y(), m.point(v).z()) / 3;
  return c;
}

void merged_cylinder_strips()
{
  section("a cylinder in 8 strips merges into one piece, opened along the user seam, or along a ruling without it");
  for(int with_seam = 1; with_seam >= 0; --with_seam)
  {
    const Soup cylinder = make_cylinder(48, 12);
    Mesh m = to_surface_mesh<Point>(cylinder);
    auto patch = m.add_property_map<Face, std::size_t>("f:patch", 0).first;
    auto seam = m.add_property_map<Edge, bool>("e:seam", false).first;
    auto user = m.add_property_map<Edge, bool>("e:user", false).first;
    for(Face f : faces(m))
    {
      const Vec c = centroid(m, f);
      patch[f] = std::size_t(std::floor((std::atan2(c.y(), c.x()) + pi) / (2 * pi) * 8)) % 8;
    }
    if(with_seam)
      for(Edge e : edges(m))
      {
        const Point& a = m.point(source(halfedge(e, m), m));
        const Point& b = m.point(target(halfedge(e, m), m));
        user[e] = std::abs(a.y()) < 1e-12 && std::abs(b.y()) < 1e-12 && a.x() > 0 && b.x() > 0;
      }
    const std::vector<Vec> before = points_of(m);
    const PMP::Developable_merging_result r =
      PMP::merge_developable_patches(m, patch, seam, CGAL::parameters::edge_is_constrained_map(user));
    std::cout << "  " << (with_seam ? "with" : "without") << " the user seam: " << r.initial_number_of_patches << " -> "
              << r.patches.number_of_patches << " pieces, " << r.number_of_merges << " merges\n";
    DA_CHECK(bool(r));
    DA_CHECK_EQ(r.initial_number_of_patches, std::size_t(8));
    // Without a user seam, the last merge meets its partner on both sides: glued along one run of
    // their shared border, the other stays a seam inside the piece, a ruling of the cylinder.
    DA_CHECK_EQ(r.patches.number_of_patches, std::size_t(1));
    std::size_t seams = 0;
    for(Edge e : edges(m))
      if(seam[e])
      {
        const Point& a = m.point(source(halfedge(e, m), m));
        const Point& b = m.point(target(halfedge(e, m), m));
        DA_CHECK(a.x() == b.x() && a.y() == b.y()); // along the axis
        ++seams;
      }
    DA_CHECK_GT(seams, std::size_t(0));
    DA_CHECK(r.patches.all_within_strain_bound());
    DA_CHECK(bitwise_equal(points_of(m), before)); // developable already: nothing moves
    for(Edge e : edges(m))
      if(user[e])
        DA_CHECK(seam[e]);
    DA_CHECK_EQ(certify_pieces(m, patch, seam, 0.005), r.patches.number_of_patches);
  }
}

void merged_blob()
{
  section("a bumpy blob: fewer pieces, each within the strain bound, inner defects within kappa, within d");
  Mesh m = to_surface_mesh<Point>(make_blob(3, 0.3));
  const Mesh input = m;
  auto patch = m.add_property_map<Face, std::size_t>("f:patch", 0).first;
  auto seam = m.add_property_map<Edge, bool>("e:seam", false).first;
  const PMP::Developable_patches_result cut = PMP::segment_developable_patches(m, patch, seam);
  const double d = 0.05, kappa = 5e-4;
  const PMP::Developable_merging_result r =
    PMP::merge_developable_patches(m, patch, seam, CGAL::parameters::maximum_deviation(d));
  std::cout << "  " << cut.number_of_patches << " -> " << r.patches.number_of_patches << " pieces (" << r.number_of_merges
            << " merges); largest inner defect " << r.refinement.initial_max_inner_angle_defect << " -> "
            << r.refinement.max_inner_angle_defect << ", " << r.refinement.number_of_inner_vertices_above_bound
            << " above kappa; largest deviation " << r.refinement.max_deviation << "\n";
  DA_CHECK(bool(r));
  DA_CHECK_EQ(r.initial_number_of_patches, cut.number_of_patches);
  DA_CHECK_LT(2 * r.patches.number_of_patches, cut.number_of_patches);
  DA_CHECK_EQ(r.patches.number_of_patches + r.number_of_merges, cut.number_of_patches);
  DA_CHECK(r.patches.all_within_strain_bound());
  DA_CHECK_EQ(certify_pieces(m, patch, seam, 0.005), r.patches.number_of_patches);
  DA_CHECK_LE(max_distance(points_of(m), points_of(input)), d * (1 + 1e-12));
  // Every merged piece is flat inside; the measure is independent of the package's.
  DA_CHECK_LE(max_abs(inner_defects(m, patch)), (std::max)(kappa, r.refinement.max_inner_angle_defect));
  DA_CHECK_LE(std::abs(max_abs(inner_defects(m, patch)) - r.refinement.max_inner_angle_defect), 1e-9);
  std::size_t patches_above = 0;
  for(double k : r.refinement.max_inner_angle_defect_of_patch)
    patches_above += k > kappa;
  std::cout << "  " << patches_above << " pieces keep an inner defect above kappa (their vertices held)\n";
  DA_CHECK_EQ(r.refinement.max_inner_angle_defect_of_patch.size(), r.patches.number_of_patches);
  // Seams are exactly the edges between two pieces.
  for(Edge e : edges(m))
    if(!is_border(e, m))
      DA_CHECK_EQ(bool(seam[e]), patch[face(halfedge(e, m), m)] != patch[face(opposite(halfedge(e, m), m), m)]);

  section("the same merged pieces with 1 or 2 threads");
  std::vector<Vec> runs[2];
  std::vector<std::size_t> ids[2];
  for(int run = 0; run < 2; ++run)
  {
#ifdef CGAL_LINKED_WITH_TBB
    tbb::global_control threads(tbb::global_control::max_allowed_parallelism, std::size_t(run + 1));
#endif
    Mesh copy = input;
    auto copy_patch = copy.add_property_map<Face, std::size_t>("f:patch", 0).first;
    auto copy_seam = copy.add_property_map<Edge, bool>("e:seam", false).first;
    PMP::segment_developable_patches(copy, copy_patch, copy_seam);
    DA_CHECK(bool(PMP::merge_developable_patches(copy, copy_patch, copy_seam, CGAL::parameters::maximum_deviation(d))));
    runs[run] = points_of(copy);
    for(Face f : faces(copy))
      ids[run].push_back(copy_patch[f]);
  }
  DA_CHECK(bitwise_equal(runs[0], runs[1]));
  DA_CHECK(ids[0] == ids[1]);
  DA_CHECK(bitwise_equal(runs[0], points_of(m)));
}

void target_number_of_pieces()
{
  section("a target number of pieces: the merging stops there; without d, d doubles until it is reached");
  const Mesh input = to_surface_mesh<Point>(make_blob(3, 0.3));
  auto merged = [&](const auto& np, Mesh& m) {
    auto patch = m.add_property_map<Face, std::size_t>("f:patch", 0).first;
    auto seam = m.add_property_map<Edge, bool>("e:seam", false).first;
    PMP::segment_developable_patches(m, patch, seam);
    const PMP::Developable_merging_result r = PMP::merge_developable_patches(m, patch, seam, np);
    DA_CHECK(bool(r) && r.patches.all_within_strain_bound());
    DA_CHECK_EQ(certify_pieces(m, patch, seam, 0.005), r.patches.number_of_patches);
    DA_CHECK_LE(max_distance(points_of(m), points_of(input)), r.refinement.maximum_deviation * (1 + 1e-12));
    return r;
  };
  const double d = 0.05;
  Mesh free_mesh = input;
  const PMP::Developable_merging_result free = merged(CGAL::parameters::maximum_deviation(d), free_mesh);
  const std::size_t between = (free.initial_number_of_patches + free.patches.number_of_patches) / 2;
  Mesh target_mesh = input;
  const PMP::Developable_merging_result stopped =
    merged(CGAL::parameters::maximum_deviation(d).target_number_of_patches(between), target_mesh);
  Mesh one_mesh = input;
  const PMP::Developable_merging_result one = merged(CGAL::parameters::maximum_deviation(d).target_number_of_patches(1), one_mesh);
  // Fewer than the bound d allows: reached by widening d.
  const std::size_t fewer = free.patches.number_of_patches - 1;
  Mesh widened_mesh = input;
  const PMP::Developable_merging_result widened = merged(CGAL::parameters::target_number_of_patches(fewer), widened_mesh);
  std::cout << "  d " << d << ": " << free.initial_number_of_patches << " -> " << free.patches.number_of_patches
            << "; target " << between << ": " << stopped.patches.number_of_patches << "; target 1: "
            << one.patches.number_of_patches << "; target " << fewer
            << " without d: " << widened.patches.number_of_patches << " pieces in " << widened.number_of_runs
            << " runs, d " << widened.refinement.maximum_deviation << "\n";
  DA_CHECK_GT(between, free.patches.number_of_patches);
  DA_CHECK_EQ(stopped.patches.number_of_patches, between);
  DA_CHECK_EQ(stopped.number_of_runs, std::size_t(1));
  DA_CHECK_EQ(one.patches.number_of_patches, free.patches.number_of_patches); // the bounds stop it first
  DA_CHECK_EQ(one.number_of_runs, std::size_t(1));
  DA_CHECK(bitwise_equal(points_of(one_mesh), points_of(free_mesh)));
  DA_CHECK_GT(widened.number_of_runs, std::size_t(1));
  DA_CHECK_GT(free.patches.number_of_patches, std::size_t(1));
  DA_CHECK_LE(widened.patches.number_of_patches, fewer);
  // d starts at 1 % of the bounding box diagonal and doubles each run.
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(input);
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin()));
  DA_CHECK_LE(std::abs(widened.refinement.maximum_deviation -
                       0.01 * diagonal * std::pow(2., double(widened.number_of_runs - 1))),
              1e-12 * diagonal);
}

// The largest turn (degrees) of the seams at the vertices inside them (two seam edges), in 3D.
template <typename PatchMap>
double largest_seam_turn(const Mesh& m, const PatchMap& patch)
{
  double largest = 0;
  for(Vertex v : vertices(m))
  {
    if(is_border(v, m))
      continue;
    std::vector<Vertex> ends;
    for(auto h : halfedges_around_target(v, m))
      if(patch[face(h, m)] != patch[face(opposite(h, m), m)])
        ends.push_back(source(h, m));
    if(ends.size() == 2)
      largest = (std::max)(largest, 180 - CGAL::approximate_angle(m.point(ends[0]), m.point(v), m.point(ends[1])));
  }
  return largest;
}

void smoothed_staircase_seam()
{
  section("a plane cut along a staircase: the seam is straightened, in the plane, within d; a user seam is not");
  for(int user_seam = 0; user_seam < 2; ++user_seam)
  {
    Mesh m = to_surface_mesh<Point>(make_plane(16));
    auto patch = m.add_property_map<Face, std::size_t>("f:patch", 0).first;
    auto seam = m.add_property_map<Edge, bool>("e:seam", false).first;
    auto user = m.add_property_map<Edge, bool>("e:user", false).first;
    for(Face f : faces(m))
    {
      const Vec c = centroid(m, f);
      patch[f] = c.x() + c.y() < 0.05 ? 0 : 1; // across the diagonals of the quads: a staircase
    }
    if(user_seam)
      for(Edge e : edges(m))
        user[e] = !is_border(e, m) && patch[face(halfedge(e, m), m)] != patch[face(opposite(halfedge(e, m), m), m)];
    const std::vector<Vec> before = points_of(m);
    const double turn_before = largest_seam_turn(m, patch);
    const double d = 0.2;
    const PMP::Developable_merging_result r = PMP::merge_developable_patches(
      m, patch, seam, CGAL::parameters::maximum_deviation(d).target_number_of_patches(2).edge_is_constrained_map(user));
    const double turn_after = largest_seam_turn(m, patch);
    std::cout << "  " << (user_seam ? "user seam" : "seam") << ": largest turn " << turn_before << " -> " << turn_after
              << " degrees, largest move " << max_distance(points_of(m), before) << "\n";
    DA_CHECK(bool(r));
    DA_CHECK_EQ(r.patches.number_of_patches, std::size_t(2));
    DA_CHECK_GE(turn_before, 89.);
    if(user_seam)
      DA_CHECK(bitwise_equal(points_of(m), before));
    else
      DA_CHECK_LT(turn_after, 0.5 * turn_before);
    DA_CHECK_LE(max_distance(points_of(m), before), d);
    for(Vertex v : vertices(m))
    {
      DA_CHECK_LE(std::abs(m.point(v).z()), 1e-12); // moved in the plane
      if(is_border(v, m))
        DA_CHECK(m.point(v) == Point(before[v].x(), before[v].y(), before[v].z()));
    }
    DA_CHECK_EQ(certify_pieces(m, patch, seam, 0.005), std::size_t(2));
  }
}

void merge_refuses_bad_input()
{
  section("merge: bad input refused, the mesh and the maps untouched");
  typedef PMP::Developable_patches_status Status;
  const Mesh cap = to_surface_mesh<Point>(make_spherical_cap(8, 2));
  auto run = [&](auto&& edit, const auto& np, Status s, const char* what) {
    Mesh m = cap;
    auto patch = m.add_property_map<Face, std::size_t>("f:patch", 0).first;
    auto seam = m.add_property_map<Edge, bool>("e:seam", true).first;
    edit(m, patch);
    const std::vector<Vec> edited = points_of(m);
    std::vector<std::size_t> ids;
    for(Face f : faces(m))
      ids.push_back(patch[f]);
    const PMP::Developable_merging_result r = PMP::merge_developable_patches(m, patch, seam, np);
    std::cout << "  " << what << ": " << to_string(r.status) << ": " << r.message << "\n";
    DA_CHECK_MSG(r.status == s && !r.message.empty(), what);
    DA_CHECK(bitwise_equal(points_of(m), edited)); // bytes: a NaN point compares equal to itself
    std::size_t i = 0;
    for(Face f : faces(m))
      DA_CHECK_EQ(patch[f], ids[i++]);
    for(Edge e : edges(m))
      DA_CHECK(seam[e]);
  };
  auto nothing = [](Mesh&, auto&) {};
  run(nothing, CGAL::parameters::maximum_edge_strain(0), Status::INVALID_PARAMETER, "maximum_edge_strain 0");
  run(nothing, CGAL::parameters::maximum_edge_strain(1), Status::INVALID_PARAMETER, "maximum_edge_strain 1");
  run(nothing, CGAL::parameters::maximum_angle_defect(-1), Status::INVALID_PARAMETER, "maximum_angle_defect -1");
  run(nothing, CGAL::parameters::maximum_deviation(0), Status::INVALID_PARAMETER, "maximum_deviation 0");
  run(nothing, CGAL::parameters::fold_angle(0), Status::INVALID_PARAMETER, "fold_angle 0");
  run(nothing, CGAL::parameters::target_number_of_patches(0), Status::INVALID_PARAMETER, "target_number_of_patches 0");
  run(nothing, CGAL::parameters::target_number_of_patches(2.5), Status::INVALID_PARAMETER, "target_number_of_patches 2.5");
  run([](Mesh& m, auto& patch) { patch[*faces(m).begin()] = num_faces(m) + 3; },
      CGAL::parameters::developable_approximation_parameters(), Status::INVALID_PARAMETER, "patch id out of range");
  run([](Mesh& m, auto&) { m.point(*vertices(m).begin()) = Point(std::numeric_limits<double>::quiet_NaN(), 0, 0); },
      CGAL::parameters::developable_approximation_parameters(), Status::NON_FINITE_COORDINATES, "NaN point");
  {
    Mesh empty;
    auto patch = empty.add_property_map<Face, std::size_t>("f:patch", 0).first;
    auto seam = empty.add_property_map<Edge, bool>("e:seam", false).first;
    DA_CHECK(PMP::merge_developable_patches(empty, patch, seam).status == Status::EMPTY_MESH);
  }
}

void sharp_edge_seams_on_a_cube()
{
  section("a cube: merged across its edges (folds) without sharp-edge seams, its 6 faces with them");
  for(int sharp = 0; sharp < 2; ++sharp)
  {
    Mesh m = make_cube<Point>(1.);
    auto patch = m.add_property_map<Face, std::size_t>("f:patch", 0).first;
    auto seam = m.add_property_map<Edge, bool>("e:seam", false).first;
    const PMP::Developable_patches_result cut =
      sharp ? PMP::segment_developable_patches(m, patch, seam, CGAL::parameters::sharp_edge_angle(30))
            : PMP::segment_developable_patches(m, patch, seam);
    const PMP::Developable_merging_result r =
      sharp ? PMP::merge_developable_patches(m, patch, seam, CGAL::parameters::sharp_edge_angle(30).allow_folds(false))
            : PMP::merge_developable_patches(m, patch, seam);
    std::cout << "  " << (sharp ? "with" : "without") << " sharp-edge seams: " << cut.number_of_patches << " -> "
              << r.patches.number_of_patches << " pieces\n";
    DA_CHECK(bool(cut) && bool(r));
    DA_CHECK(r.patches.all_within_strain_bound());
    std::size_t sharp_edges = 0, seams = 0;
    for(Edge e : edges(m))
    {
      const Halfedge h = halfedge(e, m);
      const auto n0 = CGAL::Polygon_mesh_processing::compute_face_normal(face(h, m), m);
      const auto n1 = CGAL::Polygon_mesh_processing::compute_face_normal(face(opposite(h, m), m), m);
      const bool is_sharp = CGAL::approximate_angle(n0, n1) > 30;
      sharp_edges += is_sharp;
      seams += seam[e];
      if(sharp && is_sharp)
        DA_CHECK(seam[e]);
    }
    DA_CHECK_EQ(sharp_edges, std::size_t(12));
    if(sharp)
    {
      DA_CHECK_EQ(cut.number_of_patches, std::size_t(6));
      DA_CHECK_EQ(r.patches.number_of_patches, std::size_t(6));
      DA_CHECK_EQ(seams, std::size_t(12));
    }
    else
      DA_CHECK_LT(r.patches.number_of_patches, std::size_t(6)); // pieces folded along cube edges
    DA_CHECK_EQ(certify_pieces(m, patch, seam, 0.005), r.patches.number_of_patches);
  }
  Mesh m = make_cube<Point>(1.);
  auto patch = m.add_property_map<Face, std::size_t>("f:patch", 0).first;
  auto seam = m.add_property_map<Edge, bool>("e:seam", false).first;
  for(double angle : { 0., 180., -5. })
  {
    const PMP::Developable_patches_result cut =
      PMP::segment_developable_patches(m, patch, seam, CGAL::parameters::sharp_edge_angle(angle));
    std::cout << "  sharp_edge_angle " << angle << ": " << cut.message << "\n";
    DA_CHECK(cut.status == PMP::Developable_patches_status::INVALID_PARAMETER);
    const PMP::Developable_merging_result r =
      PMP::merge_developable_patches(m, patch, seam, CGAL::parameters::sharp_edge_angle(angle));
    DA_CHECK(r.status == PMP::Developable_patches_status::INVALID_PARAMETER);
  }
}

int main()
{
  spherical_cap_refines_within_the_bounds();
  seams_keep_their_curvature();
  constrained_and_reference();
  developable_mesh_untouched();
  same_points_on_polyhedron_and_threads();
  bad_input_refused();
  merged_cylinder_strips();
  merged_blob();
  merge_refuses_bad_input();
  target_number_of_pieces();
  smoothed_staircase_seam();
  sharp_edge_seams_on_a_cube();
  return exit_code();
}
