// Properties:
// - the result depends on the mesh and its element order only, not on the mesh data structure nor
//   on the kernel: Surface_mesh and Polyhedron_3 read from the same OFF give bit-identical points
//   (closed and open meshes: on the border the two structures start the circulation around a
//   vertex at different halfedges, which must not matter), and so do Epick and
//   Simple_cartesian<double>;
// - the result does not depend on the number of threads (Sequential_tag, Parallel_tag, one
//   thread, 2 and 4 threads, all threads): the points are bit-identical.

#include "developable_test_meshes.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>

#include <boost/property_map/property_map.hpp>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#include <tbb/task_arena.h>
#endif

#include <fstream>
#include <map>
#include <thread>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CGAL::Polyhedron_3<K> Polyhedron;
typedef CGAL::Simple_cartesian<double> SC;
typedef CGAL::Surface_mesh<SC::Point_3> SC_mesh;
using namespace developable_test;

namespace {

auto parameters(int iterations)
{
  return CGAL::parameters::initial_cone_angle(45).convergence_threshold(0).number_of_iterations(iterations);
}

// Surface_mesh -> OFF (precision 17) -> Polyhedron_3: same vertex and face order.
Polyhedron to_polyhedron(const Mesh& mesh)
{
  std::stringstream off;
  CGAL::IO::write_OFF(off, mesh, CGAL::parameters::stream_precision(17));
  Polyhedron p;
  if(!CGAL::IO::read_OFF(off, p))
    std::cout << "  cannot read the OFF back into a Polyhedron_3\n";
  return p;
}

// Bit-identical points; the message gives the largest difference relative to the size.
void compare(const std::string& what, const std::vector<Vec>& a, const std::vector<Vec>& b)
{
  double size = 0;
  for(const Vec& p : a)
    size = (std::max)(size, (p - a.front()).norm());
  DA_CHECK_MSG(bitwise_equal(a, b), what << ": " << a.size() << " / " << b.size()
                                         << " points, max difference " << max_distance(a, b)
                                         << " (" << max_distance(a, b) / size << " of the size)");
}

void polyhedron_matches_surface_mesh(const std::string& name, const Mesh& input, int iterations)
{
  section("Polyhedron_3 and Surface_mesh: " + name);
  Mesh mesh = input;
  Polyhedron poly = to_polyhedron(input);
  DA_CHECK_EQ(num_vertices(poly), num_vertices(mesh));
  DA_CHECK_EQ(num_faces(poly), num_faces(mesh));
  const std::vector<Vec> before = points_of(poly);
  compare("inputs", before, points_of(mesh));

  const PMP::Developable_approximation_result r1 = PMP::developable_approximation(mesh, parameters(iterations));
  const PMP::Developable_approximation_result r2 = PMP::developable_approximation(poly, parameters(iterations));
  DA_CHECK_MSG(r1 && r2, describe(r1) << " / " << describe(r2));
  compare("outputs", points_of(mesh), points_of(poly));
  DA_CHECK_GT(max_distance(before, points_of(poly)), 0.);
  DA_CHECK_EQ(r1.max_displacement, r2.max_displacement);
}

void polyhedron_with_constraints()
{
  section("Polyhedron_3 and Surface_mesh with the border constrained (noisy cone, 40 iterations)");
  Mesh mesh = to_surface_mesh<K::Point_3>(add_noise(make_cone(Cone(), 48, 24), 0.015));
  Polyhedron poly = to_polyhedron(mesh);
  const std::vector<Vec> before = points_of(poly);

  Mesh::Property_map<Mesh::Vertex_index, bool> fixed =
    mesh.add_property_map<Mesh::Vertex_index, bool>("v:fixed", false).first;
  for(Mesh::Vertex_index v : vertices(mesh))
    fixed[v] = bool(CGAL::is_border(v, mesh));
  typedef boost::graph_traits<Polyhedron>::vertex_descriptor Poly_vertex;
  std::map<Poly_vertex, bool> fixed_poly;
  for(Poly_vertex v : vertices(poly))
    fixed_poly[v] = bool(CGAL::is_border(v, poly));

  const PMP::Developable_approximation_result r1 =
    PMP::developable_approximation(mesh, parameters(40).vertex_is_constrained_map(fixed));
  const PMP::Developable_approximation_result r2 = PMP::developable_approximation(
    poly, parameters(40).vertex_is_constrained_map(boost::make_assoc_property_map(fixed_poly)));
  DA_CHECK_MSG(r1 && r2, describe(r1) << " / " << describe(r2));
  const std::vector<Vec> after = points_of(poly);
  compare("outputs", points_of(mesh), after);
  bool border_kept = true;
  std::size_t i = 0;
  for(Poly_vertex v : vertices(poly))
  {
    if(fixed_poly[v])
      border_kept = border_kept && bitwise_equal({ before[i] }, { after[i] });
    ++i;
  }
  DA_CHECK(border_kept);
}

void simple_cartesian_matches_epick()
{
  section("Simple_cartesian<double> and Epick (noisy cylinder, 30 iterations)");
  const Soup soup = add_noise(make_cylinder(48, 24), 0.015);
  Mesh mesh = to_surface_mesh<K::Point_3>(soup);
  SC_mesh sc = to_surface_mesh<SC::Point_3>(soup);
  const PMP::Developable_approximation_result r1 = PMP::developable_approximation(mesh, parameters(30));
  const PMP::Developable_approximation_result r2 = PMP::developable_approximation(sc, parameters(30));
  DA_CHECK_MSG(r1 && r2, describe(r1) << " / " << describe(r2));
  compare("outputs", points_of(mesh), points_of(sc));
  DA_CHECK_GT(max_distance(soup.points, points_of(sc)), 0.);
  // ... and Simple_cartesian gets the same input checks.
  SC_mesh quad;
  quad.add_face(quad.add_vertex(SC::Point_3(0, 0, 0)), quad.add_vertex(SC::Point_3(1, 0, 0)),
                quad.add_vertex(SC::Point_3(1, 1, 0)), quad.add_vertex(SC::Point_3(0, 1, 0)));
  const PMP::Developable_approximation_result r3 = PMP::developable_approximation(quad);
  DA_CHECK_MSG(r3.status == PMP::Developable_approximation_status::NOT_TRIANGLE_MESH, describe(r3));
}

void thread_independence()
{
  section("thread independence (noisy blob, 2562 vertices, 20 iterations)");
#ifdef CGAL_LINKED_WITH_TBB
  std::cout << "  TBB: " << tbb::this_task_arena::max_concurrency() << " threads available\n";
#else
  std::cout << "  TBB not linked: only the sequential path is compared\n";
#endif
  const Mesh input = to_surface_mesh<K::Point_3>(add_noise(make_blob(4, 0.3), 0.01));

  Mesh sequential = input;
  DA_CHECK(bool(PMP::developable_approximation<CGAL::Sequential_tag>(sequential, parameters(20))));
  DA_CHECK_GT(max_distance(points_of(input), points_of(sequential)), 0.);

  Mesh by_default = input;
  DA_CHECK(bool(PMP::developable_approximation(by_default, parameters(20))));
  compare("default tag vs Sequential_tag", points_of(by_default), points_of(sequential));

#ifdef CGAL_LINKED_WITH_TBB
  Mesh parallel = input;
  DA_CHECK(bool(PMP::developable_approximation<CGAL::Parallel_tag>(parallel, parameters(20))));
  compare("Parallel_tag vs Sequential_tag", points_of(parallel), points_of(sequential));

  Mesh one_thread = input;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    DA_CHECK(bool(PMP::developable_approximation<CGAL::Parallel_tag>(one_thread, parameters(20))));
  }
  compare("Parallel_tag on 1 thread vs Sequential_tag", points_of(one_thread), points_of(sequential));

  Mesh arena = input;
  tbb::task_arena two(2);
  two.execute([&] {
    DA_CHECK(bool(PMP::developable_approximation<CGAL::Parallel_tag>(arena, parameters(20))));
  });
  compare("Parallel_tag in a 2-thread arena vs Sequential_tag", points_of(arena), points_of(sequential));

  // More threads than this machine's cores: more, smaller chunks of faces per thread.
  Mesh four = input;
  tbb::task_arena arena_of_four(4);
  arena_of_four.execute([&] {
    DA_CHECK(bool(PMP::developable_approximation<CGAL::Parallel_tag>(four, parameters(20))));
  });
  compare("Parallel_tag in a 4-thread arena vs Sequential_tag", points_of(four), points_of(sequential));
#endif

  // Runs at the same time, in threads of the program's (as a server or a Python program runs
  // them): each as alone. Their orderings call METIS, whose random generator is the process's.
  std::vector<Mesh> concurrent(4, input);
  std::vector<std::thread> threads;
  std::vector<char> succeeded(concurrent.size(), 0);
  for(std::size_t i = 0; i < concurrent.size(); ++i)
    threads.emplace_back([&, i] { succeeded[i] = bool(PMP::developable_approximation(concurrent[i], parameters(20))); });
  for(std::thread& t : threads)
    t.join();
  for(std::size_t i = 0; i < concurrent.size(); ++i)
  {
    DA_CHECK(succeeded[i]);
    compare("run " + std::to_string(i) + " of 4 at the same time vs alone", points_of(concurrent[i]), points_of(sequential));
  }
}

} // namespace

int main()
{
  polyhedron_matches_surface_mesh("noisy blob (closed), 642 vertices, 30 iterations",
                                  to_surface_mesh<K::Point_3>(add_noise(make_blob(3, 0.3), 0.01)), 30);
  polyhedron_matches_surface_mesh("noisy cone (open), 1200 vertices, 30 iterations",
                                  to_surface_mesh<K::Point_3>(add_noise(make_cone(Cone(), 48, 24), 0.015)), 30);
  Mesh mesh;
  DA_CHECK(CGAL::IO::read_polygon_mesh(demo_mesh_path("elephant.off"), mesh));
  polyhedron_matches_surface_mesh("CGAL's elephant.off (" + std::to_string(num_vertices(mesh)) +
                                    " vertices), 20 iterations", mesh, 20);
  polyhedron_with_constraints();
  simple_cartesian_matches_epick();
  thread_independence();
  return exit_code();
}
