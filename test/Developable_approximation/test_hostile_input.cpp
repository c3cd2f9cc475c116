// A table of hostile inputs, built in code and read from CGAL's demo data, each with the status
// it must get. After every call:
// - if refused: the status is the expected one, the message says something, and the mesh is
//   exactly as it was (bit-identical points, same elements);
// - if a run fails midway (the solver fails or returns a NaN, the visitor throws): the mesh is
//   exactly as it was too;
// - if processed: every point is finite, the connectivity is unchanged, and the case's own
//   property holds (a plane stays planar, constrained vertices stay put, a translated or scaled
//   mesh gives the translated or scaled result, two copies of a component give the same result).

#include "developable_test_meshes.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <filesystem>
#include <functional>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index Vertex;
using namespace developable_test;
typedef PMP::Developable_approximation_status Status;
typedef PMP::Developable_approximation_result Result;
namespace np = CGAL::parameters;

namespace {

bool all_finite(const std::vector<Vec>& points)
{
  for(const Vec& p : points)
    if(!p.allFinite())
      return false;
  return true;
}

double size_of(const std::vector<Vec>& points)
{
  Eigen::AlignedBox3d box;
  for(const Vec& p : points)
    box.extend(p);
  return box.diagonal().norm();
}

Mesh translated(Mesh m, const Vec& t)
{
  for(auto v : vertices(m))
    m.point(v) = m.point(v) + K::Vector_3(t.x(), t.y(), t.z());
  return m;
}

Mesh scaled(Mesh m, double s)
{
  for(auto v : vertices(m))
    m.point(v) = CGAL::ORIGIN + s * (m.point(v) - CGAL::ORIGIN);
  return m;
}

Mesh with_point(Mesh m, std::size_t v, const K::Point_3& p)
{
  m.point(Vertex(Mesh::size_type(v))) = p;
  return m;
}

typedef std::function<Result(Mesh&)> Run;
typedef std::function<void(const Mesh& before, const Mesh& after)> Property;

Run defaults(int iterations = 30)
{
  return [iterations](Mesh& m) {
    return PMP::developable_approximation(m, np::convergence_threshold(0).number_of_iterations(iterations));
  };
}

// The result of the same run on `reference`, mapped by `to_case`, must match the case's result
// to `tolerance` of the mesh size.
Property matches(const Mesh& reference, const std::function<Vec(const Vec&)>& to_case, double tolerance)
{
  Mesh expected = reference;
  defaults()(expected);
  std::vector<Vec> mapped;
  for(const Vec& p : points_of(expected))
    mapped.push_back(to_case(p));
  return [mapped, tolerance](const Mesh&, const Mesh& after) {
    const std::vector<Vec> got = points_of(after);
    const double d = max_distance(got, mapped) / size_of(got);
    DA_CHECK_MSG(d < tolerance, "differs from the mapped reference result by " << d << " of the size");
  };
}

void check_case(const std::string& name, const Mesh& input, const Run& run, Status expected,
                const Property& property = Property())
{
  Mesh mesh = input;
  const std::vector<Vec> before = points_of(mesh);
  const auto connectivity = faces_of(mesh);
  const std::size_t nv = num_vertices(mesh), nh = num_halfedges(mesh), nf = num_faces(mesh);
  const Result result = run(mesh);
  const std::vector<Vec> after = points_of(mesh);
  const bool same_elements = num_vertices(mesh) == nv && num_halfedges(mesh) == nh && num_faces(mesh) == nf &&
                             faces_of(mesh) == connectivity;
  std::cout << "  " << name << ": " << describe(result) << "\n";
  if(expected != Status::SUCCESS)
  {
    DA_CHECK_MSG(result.status == expected && !result && !result.message.empty(),
                 name << ": expected " << PMP::to_string(expected));
    DA_CHECK_MSG(bitwise_equal(before, after) && same_elements, name << ": the mesh must be untouched");
    return;
  }
  DA_CHECK_MSG(bool(result), name << ": " << describe(result));
  DA_CHECK_MSG(all_finite(after), name << ": every point finite");
  DA_CHECK_MSG(same_elements, name << ": connectivity unchanged");
  if(property && result)
    property(input, mesh);
}

Mesh noisy_cylinder() { return to_surface_mesh<K::Point_3>(add_noise(make_cylinder(24, 12), 0.015)); }
Mesh grid(std::size_t n) { return to_surface_mesh<K::Point_3>(make_plane(n)); }

void generated_meshes()
{
  section("generated hostile meshes");
  const Mesh cylinder = noisy_cylinder();

  // Refused.
  check_case("empty mesh", Mesh(), defaults(), Status::EMPTY_MESH);
  check_case("quads", make_quad_mesh<K::Point_3>(), defaults(), Status::NOT_TRIANGLE_MESH);
  {
    // A halfedge whose next pointer skips a halfedge: the face cycle is broken.
    Mesh broken = grid(3);
    const Mesh::Halfedge_index h = halfedge(*faces(broken).begin(), broken);
    broken.set_next(h, next(next(h, broken), broken));
    check_case("broken halfedge cycle", broken, defaults(), Status::INVALID_MESH);
    // Isolated vertices are allowed, but not a halfedge that points to one: that vertex is not
    // isolated, its halfedge pointer is wrong.
    Mesh dangling = grid(3);
    const Vertex lone = dangling.add_vertex(K::Point_3(5, 5, 5));
    dangling.set_target(halfedge(*faces(dangling).begin(), dangling), lone);
    check_case("halfedge to a vertex without halfedge", dangling, defaults(), Status::INVALID_MESH);
  }
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  check_case("NaN coordinate", with_point(cylinder, 7, K::Point_3(0, nan, 0)), defaults(), Status::NON_FINITE_COORDINATES);
  check_case("infinite coordinate", with_point(cylinder, 7, K::Point_3(-inf, 0, 0)), defaults(), Status::NON_FINITE_COORDINATES);
  check_case("minimum_cone_angle above initial_cone_angle", cylinder,
             [](Mesh& m) { return PMP::developable_approximation(m, np::minimum_cone_angle(30).initial_cone_angle(20)); },
             Status::INVALID_PARAMETER);

  // Processed.
  check_case("zero iterations", cylinder, [](Mesh& m) { return PMP::developable_approximation(m, np::number_of_iterations(0)); },
             Status::SUCCESS, [](const Mesh& before, const Mesh& after) {
               DA_CHECK_MSG(bitwise_equal(points_of(before), points_of(after)), "zero iterations change nothing");
             });
  {
    Mesh one;
    one.add_face(one.add_vertex(K::Point_3(0, 0, 0)), one.add_vertex(K::Point_3(1, 0, 0)), one.add_vertex(K::Point_3(0, 1, 0)));
    check_case("single triangle", one, defaults(), Status::SUCCESS);
    // Meshes of zero area only: no mass anywhere, so only the mass floor keeps the system
    // definite, and the clamped cotangents of the collinear triangle are indefinite.
    Mesh line;
    line.add_face(line.add_vertex(K::Point_3(0, 0, 0)), line.add_vertex(K::Point_3(1, 0, 0)), line.add_vertex(K::Point_3(3, 0, 0)));
    check_case("single collinear triangle", line, defaults(), Status::SUCCESS);
    Mesh point;
    point.add_face(point.add_vertex(K::Point_3(1, 2, 3)), point.add_vertex(K::Point_3(1, 2, 3)), point.add_vertex(K::Point_3(1, 2, 3)));
    check_case("single triangle collapsed to a point", point, defaults(), Status::SUCCESS);
  }
  check_case("planar grid (every neighbourhood has zero spread)", grid(8), defaults(), Status::SUCCESS,
             [](const Mesh&, const Mesh& after) {
               double z = 0;
               for(const Vec& p : points_of(after))
                 z = (std::max)(z, std::abs(p.z()));
               DA_CHECK_MSG(z < 1e-12, "stays planar: |z| up to " << z);
             });
  // In the 8 x 8 grid, vertex 10 is (1, 1) and vertices 0, 1, 2 are (0, 0), (1, 0), (2, 0).
  check_case("collinear triangle", with_point(grid(8), 10, K::Point_3(0.5, 0, 0)), defaults(), Status::SUCCESS);
  check_case("two equal corners", with_point(grid(8), 10, K::Point_3(0, 0, 0)), defaults(), Status::SUCCESS);
  {
    Mesh collapsed = grid(8); // the three corners of one face at one point
    const auto f = *faces(collapsed).begin();
    const K::Point_3 p = collapsed.point(target(halfedge(f, collapsed), collapsed));
    for(auto v : vertices_around_face(halfedge(f, collapsed), collapsed))
      collapsed.point(v) = p;
    check_case("face collapsed to a point", collapsed, defaults(), Status::SUCCESS);
  }
  {
    Mesh needles = cylinder; // every tenth vertex pushed to within 1e-9 of a neighbour
    std::size_t k = 0;
    for(auto v : vertices(needles))
      if(k++ % 10 == 0)
      {
        const Vertex w = source(halfedge(v, needles), needles);
        needles.point(v) = needles.point(w) + 1e-9 * (needles.point(v) - needles.point(w));
      }
    check_case("needles and slivers", needles, defaults(), Status::SUCCESS);
  }
  {
    Mesh bowtie; // two fans sharing only their centre: a non-manifold vertex
    add_bowtie(bowtie);
    check_case("non-manifold vertex (two fans)", bowtie, defaults(), Status::SUCCESS);
  }
  {
    // Vertices of no face before, among and after the others, one of them huge: they keep their
    // exact points, and the others get exactly the result of the mesh without them (the
    // normalisation and every order ignore them).
    const Soup soup = add_noise(make_cylinder(24, 12), 0.015);
    const std::size_t n = soup.points.size();
    const std::vector<Vec> isolated = { Vec(1e300, -1e300, 0), Vec(0.1, 0.2, 0.3), Vec(-5e7, 2, 1), Vec(0, 0, 0) };
    const std::vector<std::size_t> insert_before = { 0, n / 2, n / 2, n }; // positions in the soup
    Soup with_isolated;
    std::vector<std::size_t> new_index(n);
    std::vector<std::size_t> isolated_index;
    for(std::size_t i = 0, k = 0; i <= n; ++i)
    {
      for(; k < isolated.size() && insert_before[k] == i; ++k)
      {
        isolated_index.push_back(with_isolated.points.size());
        with_isolated.points.push_back(isolated[k]);
      }
      if(i < n)
      {
        new_index[i] = with_isolated.points.size();
        with_isolated.points.push_back(soup.points[i]);
      }
    }
    for(const auto& t : soup.triangles)
      with_isolated.triangles.push_back({ new_index[t[0]], new_index[t[1]], new_index[t[2]] });
    Mesh reference = to_surface_mesh<K::Point_3>(soup);
    defaults()(reference);
    const std::vector<Vec> expected = points_of(reference);
    const Mesh mesh = to_surface_mesh<K::Point_3>(with_isolated);
    check_case("isolated vertices (one at 1e300)", mesh, defaults(), Status::SUCCESS,
               [&](const Mesh& before, const Mesh& after) {
                 const std::vector<Vec> a = points_of(before), b = points_of(after);
                 std::size_t different = 0;
                 for(std::size_t i = 0; i < n; ++i)
                   different += b[new_index[i]] != expected[i] ? 1 : 0;
                 DA_CHECK_MSG(different == 0, different << " vertices differ from the result without isolated vertices");
                 for(std::size_t i : isolated_index)
                   DA_CHECK_MSG(a[i] == b[i], "isolated vertex " << i << " moved");
               });
    check_case("isolated vertex with a NaN coordinate", with_point(mesh, isolated_index[1], K::Point_3(nan, 0, 0)),
               defaults(), Status::NON_FINITE_COORDINATES);
  }
  {
    // Removed but not collected elements (as editing leaves them): the garbage is skipped, and
    // the result is that of the collected mesh (collect_garbage() keeps the order of the rest).
    Mesh edited = grid(8);
    Mesh::Halfedge_index corner = *halfedges(edited).begin();
    for(Mesh::Halfedge_index h : halfedges(edited))
      if(is_border(h, edited))
        corner = opposite(h, edited);
    CGAL::Euler::remove_face(corner, edited);
    DA_CHECK(edited.has_garbage());
    Mesh collected = edited;
    collected.collect_garbage();
    defaults()(collected);
    const std::vector<Vec> expected = points_of(collected);
    check_case("Surface_mesh with removed elements not collected", edited, defaults(), Status::SUCCESS,
               [expected](const Mesh&, const Mesh& after) {
                 DA_CHECK_MSG(bitwise_equal(points_of(after), expected),
                              "differs from the collected mesh's result by " << max_distance(points_of(after), expected));
               });
  }
  check_case("open mesh (border)", cylinder, defaults(), Status::SUCCESS);
  {
    // Two copies of the cylinder, far apart: one normalisation for the whole mesh, and the same
    // result for both copies (up to the translation).
    Soup soup = add_noise(make_cylinder(24, 12), 0.015);
    const std::size_t n = soup.points.size(), m = soup.triangles.size();
    for(std::size_t i = 0; i < n; ++i)
      soup.points.push_back(soup.points[i] + Vec(10, 0, 0));
    for(std::size_t t = 0; t < m; ++t)
      soup.triangles.push_back({ soup.triangles[t][0] + n, soup.triangles[t][1] + n, soup.triangles[t][2] + n });
    const Mesh two = to_surface_mesh<K::Point_3>(soup);
    check_case("two components", two, defaults(), Status::SUCCESS, [n](const Mesh&, const Mesh& after) {
      const std::vector<Vec> p = points_of(after);
      double d = 0;
      for(std::size_t i = 0; i < n; ++i)
        d = (std::max)(d, (p[i + n] - Vec(10, 0, 0) - p[i]).norm());
      DA_CHECK_MSG(d < 1e-6, "the copies differ by " << d); // measured 8.8e-8 (rounding differs per copy)
    });
  }
  check_case("centred at 1e7", translated(cylinder, Vec(1e7, -1e7, 1e7)), defaults(), Status::SUCCESS,
             matches(cylinder, [](const Vec& p) { return Vec(p + Vec(1e7, -1e7, 1e7)); }, 1e-7)); // measured 9.3e-10
  check_case("1e-6 across", scaled(cylinder, 1e-6), defaults(), Status::SUCCESS,
             matches(cylinder, [](const Vec& p) { return Vec(1e-6 * p); }, 1e-8)); // measured 1.2e-10
  check_case("1e6 across", scaled(cylinder, 1e6), defaults(), Status::SUCCESS,
             matches(cylinder, [](const Vec& p) { return Vec(1e6 * p); }, 1e-8)); // measured 1.3e-10
  {
    Mesh m = cylinder;
    auto fixed = m.add_property_map<Vertex, bool>("v:fixed", true).first;
    check_case("every vertex constrained", m,
               [fixed](Mesh& x) { return PMP::developable_approximation(x, np::vertex_is_constrained_map(fixed)); },
               Status::SUCCESS, [](const Mesh& before, const Mesh& after) {
                 DA_CHECK_MSG(bitwise_equal(points_of(before), points_of(after)), "nothing moves");
               });
  }
  {
    Mesh m = cylinder;
    auto fixed = m.add_property_map<Vertex, bool>("v:fixed", true).first;
    fixed[Vertex(40)] = false;
    check_case("all vertices but one constrained", m,
               [fixed](Mesh& x) { return PMP::developable_approximation(x, np::vertex_is_constrained_map(fixed)); },
               Status::SUCCESS, [](const Mesh& before, const Mesh& after) {
                 const std::vector<Vec> a = points_of(before), b = points_of(after);
                 std::size_t moved = 0;
                 for(std::size_t i = 0; i < a.size(); ++i)
                   moved += (a[i] != b[i] && i != 40) ? 1 : 0;
                 DA_CHECK_EQ(moved, std::size_t(0));
               });
  }
}

// A model of SparseLinearAlgebraWithFactorTraits_d (Eigen's LDLT inside) whose solve number
// `fail_at` fails, or returns a NaN.
struct Failing_solver
{
  typedef CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<CGAL::Eigen_sparse_matrix<double>::EigenType>> Base;
  typedef Base::Matrix Matrix;
  typedef Base::Vector Vector;
  typedef Base::NT NT;

  Base base;
  std::shared_ptr<int> calls = std::make_shared<int>(0);
  int fail_at = 0;
  bool with_nan = false;

  bool factor(const Matrix& a, NT& d) { return base.factor(a, d); }
  bool linear_solver(const Vector& b, Vector& x)
  {
    if(++*calls != fail_at)
      return base.linear_solver(b, x);
    if(!with_nan)
      return false;
    const bool ok = base.linear_solver(b, x);
    x.set(0, std::numeric_limits<double>::quiet_NaN());
    return ok;
  }
};

// Strong guarantee: a failure in the middle of a run leaves the mesh exactly as it was (not the
// last good iterate), and so does an exception thrown by the visitor.
void failures_mid_run()
{
  section("failures in the middle of a run");
  const Mesh input = noisy_cylinder();
  for(bool with_nan : { false, true })
  {
    Failing_solver solver;
    solver.fail_at = 3 * 4 + 2; // the second coordinate of iteration 5
    solver.with_nan = with_nan;
    const std::shared_ptr<int> calls = solver.calls;
    check_case(with_nan ? "solver returns a NaN at iteration 5" : "solver fails at iteration 5", input,
               [solver](Mesh& m) {
                 return PMP::developable_approximation(m, np::convergence_threshold(0).number_of_iterations(10).sparse_linear_solver(solver));
               },
               Status::SOLVE_FAILED);
    // The NaN is found once the iteration's three solves are done.
    DA_CHECK_MSG(*calls == (with_nan ? 3 * 5 : 3 * 4 + 2), "the run went as far as the failing solve (" << *calls << " solves)");
  }
  Mesh mesh = input;
  bool thrown = false;
  try
  {
    PMP::developable_approximation(mesh, np::convergence_threshold(0).number_of_iterations(10).visitor(
                                           [](const PMP::Developable_approximation_iteration& it) -> bool {
                                             if(it.iteration == 4)
                                               throw std::runtime_error("stop");
                                             return true;
                                           }));
  }
  catch(const std::runtime_error&)
  {
    thrown = true;
  }
  DA_CHECK(thrown);
  DA_CHECK_MSG(bitwise_equal(points_of(input), points_of(mesh)), "an exception from the visitor leaves the mesh untouched");
}

// Cotangent weights of a face are kept when their quadratic form is positive semi-definite and
// lose their negative entries otherwise.
void face_weights_stay_positive_semidefinite()
{
  section("cotangent weights of a face: positive semi-definite forms");
  // Exact half cotangents of a triangle with angles 110, 40 and 30 degrees: kept as they are.
  const double d = pi / 180;
  std::array<double, 3> exact{ 0.5 / std::tan(110 * d), 0.5 / std::tan(40 * d), 0.5 / std::tan(30 * d) };
  const std::array<double, 3> kept = exact;
  DA::make_positive_semidefinite(exact);
  DA_CHECK(exact == kept);
  // The clamped weights of a collinear triangle (angles 180, 0, 0): indefinite, so the negative
  // one goes.
  std::array<double, 3> collinear{ -0.5 * 22.34, 0.5 * 22.34, 0.5 * 22.34 };
  DA::make_positive_semidefinite(collinear);
  DA_CHECK_MSG(collinear[0] == 0 && collinear[1] == 0.5 * 22.34 && collinear[2] == 0.5 * 22.34,
               collinear[0] << " " << collinear[1] << " " << collinear[2]);
  std::array<double, 3> undefined{ std::numeric_limits<double>::quiet_NaN(), 1., 1. };
  DA::make_positive_semidefinite(undefined);
  DA_CHECK(undefined[0] == 0 && undefined[1] == 1 && undefined[2] == 1);
}

// The shortest rotation maps n onto t, also when t is (nearly) -n, where Rodrigues' formula
// divides by almost 0 and the half turn takes over.
void opposite_target_normal()
{
  section("target normal opposite, or nearly, to the face normal");
  std::vector<std::pair<Vec, Vec> > pairs;
  for(const Vec& n : { Vec(0, 0, 1), Vec(1, 2, 3).normalized(), Vec(-1, 1e-9, 0).normalized() })
    for(double tilt : { 0., 1e-9, 1e-4, 1.4e-3, 1e-2, 1. })
      pairs.emplace_back(n, (-n + tilt * n.unitOrthogonal()).normalized());
  pairs.emplace_back(Vec(0, 0, 1), Vec(1, 0, 0));
  pairs.emplace_back(Vec(0, 0, 1), Vec(0, 0, 1));
  for(const auto& pair : pairs)
  {
    const Vec& n = pair.first;
    const Vec& t = pair.second;
    const Eigen::Matrix3d r = DA::shortest_rotation(n, t);
    DA_CHECK_MSG(r.allFinite() && (r * n - t).norm() < 1e-12 && std::abs(r.determinant() - 1) < 1e-12 &&
                   (r.transpose() * r - Eigen::Matrix3d::Identity()).norm() < 1e-12,
                 "n = " << n.transpose() << ", t = " << t.transpose() << ", R n = " << (r * n).transpose()
                        << ", det " << r.determinant());
  }
}

// CGAL's demo meshes with known defects, read the way a user would: as a polygon soup, oriented,
// then made a Surface_mesh (orient_polygon_soup() splits non-manifold vertices).
void demo_meshes()
{
  section("CGAL demo data");
  struct Demo
  {
    const char* file;
    Status expected;
  };
  for(const Demo& demo : { Demo{ "degtri_sliding.off", Status::SUCCESS }, Demo{ "cube_poly.off", Status::NOT_TRIANGLE_MESH },
                           Demo{ "mesh_with_border.off", Status::SUCCESS }, Demo{ "elephant-with-holes.off", Status::SUCCESS },
                           Demo{ "blobby_3cc.off", Status::SUCCESS }, Demo{ "fold.off", Status::SUCCESS } })
  {
    const std::string path = demo_mesh_path(demo.file);
    std::vector<K::Point_3> points;
    std::vector<std::vector<std::size_t>> polygons;
    DA_CHECK_MSG(CGAL::IO::read_polygon_soup(path, points, polygons), "reads " << demo.file);
    PMP::orient_polygon_soup(points, polygons);
    Mesh mesh;
    PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
    check_case(demo.file, mesh, defaults(), demo.expected);
  }
}

} // namespace

int main()
{
  generated_meshes();
  face_weights_stay_positive_semidefinite();
  opposite_target_normal();
  failures_mid_run();
  demo_meshes();
  return exit_code();
}
