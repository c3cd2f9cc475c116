// Properties:
// - invalid meshes (empty, not triangles, non-finite) and out-of-range
//   parameters are refused with the right status and a message, and the mesh is left exactly as
//   it was (every point bit-identical, same numbers of elements); the result converts to false;
// - position_weight = 0 needs a constrained vertex in every connected component;
// - number_of_iterations(0) succeeds and changes nothing;
// - the visitor sees every iteration with the cone angle of eq. 3 and can stop the run.

#include "developable_test_meshes.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <limits>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index Vertex;
using namespace developable_test;
typedef PMP::Developable_approximation_status Status;

namespace {

const double nan = std::numeric_limits<double>::quiet_NaN();
const double inf = std::numeric_limits<double>::infinity();

Mesh small_cylinder() { return to_surface_mesh<K::Point_3>(add_noise(make_cylinder(24, 12), 0.015)); }

// Runs with `np` and checks that the run is refused with `expected` and leaves `mesh` untouched.
template <typename NP>
void expect_refused(const std::string& what, Mesh mesh, const NP& np, Status expected)
{
  const std::vector<Vec> before = points_of(mesh);
  const std::size_t nv = num_vertices(mesh), nf = num_faces(mesh), nh = num_halfedges(mesh);
  const PMP::Developable_approximation_result result = PMP::developable_approximation(mesh, np);
  const bool unchanged = bitwise_equal(before, points_of(mesh)) && num_vertices(mesh) == nv &&
                         num_faces(mesh) == nf && num_halfedges(mesh) == nh;
  DA_CHECK_MSG(result.status == expected && !result && !result.message.empty() && unchanged &&
                 result.number_of_iterations == 0,
               what << " -> " << describe(result) << (unchanged ? "" : "; THE MESH CHANGED")
                    << " (expected: " << PMP::to_string(expected) << ")");
}

void expect_refused(const std::string& what, const Mesh& mesh, Status expected)
{
  expect_refused(what, mesh, CGAL::parameters::number_of_iterations(5), expected);
}

template <typename NP>
void expect_accepted(const std::string& what, Mesh mesh, const NP& np)
{
  const PMP::Developable_approximation_result result = PMP::developable_approximation(mesh, np);
  DA_CHECK_MSG(bool(result) && result.message.empty(), what << " -> " << describe(result));
}

void invalid_meshes()
{
  section("invalid meshes");
  expect_refused("empty mesh", Mesh(), Status::EMPTY_MESH);
  {
    Mesh only_vertices;
    only_vertices.add_vertex(K::Point_3(0, 0, 0));
    only_vertices.add_vertex(K::Point_3(1, 0, 0));
    expect_refused("vertices without face", only_vertices, Status::EMPTY_MESH);
  }
  {
    expect_refused("quad mesh", make_quad_mesh<K::Point_3>(), Status::NOT_TRIANGLE_MESH);
    // A single quad among triangles.
    Mesh mixed = to_surface_mesh<K::Point_3>(make_plane(4));
    const Vertex a = mixed.add_vertex(K::Point_3(5, 5, 0)), b = mixed.add_vertex(K::Point_3(6, 5, 0)),
                 c = mixed.add_vertex(K::Point_3(6, 6, 0)), d = mixed.add_vertex(K::Point_3(5, 6, 0));
    mixed.add_face(a, b, c, d);
    expect_refused("triangles and one quad", mixed, Status::NOT_TRIANGLE_MESH);
    // The message says which face (the quad comes after the 2 * 4 * 4 triangles) and what to do.
    const PMP::Developable_approximation_result r = PMP::developable_approximation(mixed);
    DA_CHECK_MSG(r.message.find("1 face is not a triangle, the first at position 32 in faces(mesh), with 4 sides") == 0 &&
                   r.message.find("triangulate_faces") != std::string::npos,
                 r.message);
  }
  for(double bad : { nan, inf, -inf })
  {
    Mesh mesh = small_cylinder();
    const Vertex v(100);
    const K::Point_3 p = mesh.point(v);
    mesh.point(v) = K::Point_3(p.x(), bad, p.z());
    std::ostringstream what;
    what << "coordinate " << bad;
    expect_refused(what.str(), mesh, Status::NON_FINITE_COORDINATES);
    const PMP::Developable_approximation_result r = PMP::developable_approximation(mesh);
    DA_CHECK_MSG(r.message.find("vertex at position 100 ") != std::string::npos, r.message);
  }
  // Degenerate faces, isolated and non-manifold vertices are processed, not refused: test_hostile_input.
}

void invalid_parameters()
{
  section("invalid parameters");
  const Mesh mesh = small_cylinder();
  namespace np = CGAL::parameters;
  const Status invalid = Status::INVALID_PARAMETER;
  expect_refused("minimum_cone_angle(0)", mesh, np::minimum_cone_angle(0), invalid);
  expect_refused("minimum_cone_angle(-1)", mesh, np::minimum_cone_angle(-1), invalid);
  expect_refused("minimum_cone_angle(NaN)", mesh, np::minimum_cone_angle(nan), invalid);
  expect_refused("minimum_cone_angle(181)", mesh, np::minimum_cone_angle(181), invalid);
  expect_refused("initial_cone_angle(200)", mesh, np::initial_cone_angle(200), invalid);
  expect_refused("initial_cone_angle(0)", mesh, np::initial_cone_angle(0), invalid);
  expect_refused("minimum_cone_angle(30).initial_cone_angle(20)", mesh,
                 np::minimum_cone_angle(30).initial_cone_angle(20), invalid);
  expect_refused("cone_angle_decay(0)", mesh, np::cone_angle_decay(0), invalid);
  expect_refused("cone_angle_decay(1.5)", mesh, np::cone_angle_decay(1.5), invalid);
  expect_refused("neighborhood_radius(0)", mesh, np::neighborhood_radius(0), invalid);
  expect_refused("neighborhood_radius(inf)", mesh, np::neighborhood_radius(inf), invalid);
  expect_refused("neighborhood_radius_in_edge_lengths(0)", mesh, np::neighborhood_radius_in_edge_lengths(0), invalid);
  expect_refused("neighborhood_radius_in_edge_lengths(-2)", mesh, np::neighborhood_radius_in_edge_lengths(-2), invalid);
  expect_refused("neighborhood_radius_in_edge_lengths(NaN)", mesh, np::neighborhood_radius_in_edge_lengths(nan), invalid);
  expect_refused("weight_falloff(-1)", mesh, np::weight_falloff(-1), invalid);
  expect_refused("weight_falloff(0)", mesh, np::weight_falloff(0), invalid);
  expect_refused("position_weight(-1)", mesh, np::position_weight(-1), invalid);
  expect_refused("fairing_weight(NaN)", mesh, np::fairing_weight(nan), invalid);
  expect_refused("fairing_weight(-1e-9)", mesh, np::fairing_weight(-1e-9), invalid);
  expect_refused("convergence_threshold(-1)", mesh, np::convergence_threshold(-1), invalid);
  expect_refused("number_of_iterations(-3)", mesh, np::number_of_iterations(-3), invalid);
  expect_refused("valid first, invalid later in the chain", mesh,
                 np::minimum_cone_angle(5).number_of_iterations(3).weight_falloff(nan), invalid);

  section("parameters at the ends of their ranges are accepted");
  expect_accepted("minimum_cone_angle(180).initial_cone_angle(180)", mesh,
                  np::minimum_cone_angle(180).initial_cone_angle(180).number_of_iterations(2));
  expect_accepted("cone_angle_decay(1)", mesh, np::cone_angle_decay(1).number_of_iterations(2));
  expect_accepted("fairing_weight(0).convergence_threshold(0)", mesh,
                  np::fairing_weight(0).convergence_threshold(0).number_of_iterations(2));
}

void zero_position_weight()
{
  section("position_weight(0)");
  const Mesh mesh = small_cylinder();
  expect_refused("position_weight(0) without constrained vertex", mesh,
                 CGAL::parameters::position_weight(0).number_of_iterations(5), Status::INVALID_PARAMETER);

  Mesh constrained = mesh;
  Mesh::Property_map<Vertex, bool> fixed = constrained.add_property_map<Vertex, bool>("v:fixed", false).first;
  for(Vertex v : vertices(constrained))
    fixed[v] = bool(CGAL::is_border(v, constrained));
  const std::vector<Vec> before = points_of(constrained);
  const PMP::Developable_approximation_result result = PMP::developable_approximation(
    constrained, CGAL::parameters::position_weight(0).number_of_iterations(10).vertex_is_constrained_map(fixed));
  DA_CHECK_MSG(bool(result), "with the border constrained -> " << describe(result));
  const std::vector<Vec> after = points_of(constrained);
  bool all_finite = true, border_kept = true;
  for(Vertex v : vertices(constrained))
  {
    const Vec& p = after[std::size_t(v)];
    all_finite = all_finite && std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
    if(fixed[v])
      border_kept = border_kept && bitwise_equal({ p }, { before[std::size_t(v)] });
  }
  DA_CHECK(all_finite);
  DA_CHECK(border_kept);
  DA_CHECK_GT(max_distance(before, after), 1e-3);

  // Two components, one of them anchored: still refused, since the other is free.
  Soup two = add_noise(make_cylinder(24, 12), 0.015);
  const Soup other = make_plane(6);
  const std::size_t offset = two.points.size();
  for(const Vec& p : other.points)
    two.points.push_back(p + Vec{ 5, 0, 0 });
  for(const auto& t : other.triangles)
    two.triangles.push_back({ t[0] + offset, t[1] + offset, t[2] + offset });
  Mesh pair = to_surface_mesh<K::Point_3>(two);
  Mesh::Property_map<Vertex, bool> first_only = pair.add_property_map<Vertex, bool>("v:fixed", false).first;
  first_only[Vertex(0)] = true;
  expect_refused("position_weight(0), two components, one constrained vertex in the first", pair,
                 CGAL::parameters::position_weight(0).number_of_iterations(5).vertex_is_constrained_map(first_only),
                 Status::INVALID_PARAMETER);
  first_only[Vertex(std::uint32_t(offset + 3))] = true;
  expect_accepted("position_weight(0), two components, each with a constrained vertex", pair,
                  CGAL::parameters::position_weight(0).number_of_iterations(5).vertex_is_constrained_map(first_only));
}

void zero_iterations()
{
  section("number_of_iterations(0)");
  Mesh mesh = small_cylinder();
  const std::vector<Vec> before = points_of(mesh);
  const PMP::Developable_approximation_result result =
    PMP::developable_approximation(mesh, CGAL::parameters::number_of_iterations(0));
  DA_CHECK_MSG(bool(result) && result.number_of_iterations == 0 && !result.converged &&
                 !result.stopped_by_visitor,
               describe(result));
  // No iteration, so no point may change, not even by the rounding of a round trip through the
  // normalised frame.
  DA_CHECK_MSG(bitwise_equal(before, points_of(mesh)), "max difference " << max_distance(before, points_of(mesh)));
}

void visitor()
{
  section("visitor");
  const Mesh input = small_cylinder();

  // Stops after 3 iterations: the mesh is that of a 3-iteration run.
  Mesh stopped = input;
  std::vector<PMP::Developable_approximation_iteration> seen;
  const PMP::Developable_approximation_result result = PMP::developable_approximation(
    stopped, CGAL::parameters::convergence_threshold(0).number_of_iterations(50).visitor(
               [&seen](const PMP::Developable_approximation_iteration& it) {
                 seen.push_back(it);
                 return it.iteration < 3;
               }));
  DA_CHECK_MSG(bool(result) && result.number_of_iterations == 3 && result.stopped_by_visitor &&
                 !result.converged,
               describe(result));
  DA_CHECK_EQ(seen.size(), std::size_t(3));
  Mesh three = input;
  const PMP::Developable_approximation_result r3 = PMP::developable_approximation(
    three, CGAL::parameters::convergence_threshold(0).number_of_iterations(3));
  DA_CHECK_MSG(r3 && !r3.stopped_by_visitor && r3.number_of_iterations == 3, describe(r3));
  DA_CHECK(bitwise_equal(points_of(three), points_of(stopped)));
  DA_CHECK_GT(max_distance(points_of(input), points_of(stopped)), 0.);

  // The schedule of eq. 3 with the defaults: max(25 * 0.95^k, 2.5) for k = 0, 1, ...
  Mesh full = input;
  seen.clear();
  const PMP::Developable_approximation_result r100 = PMP::developable_approximation(
    full, CGAL::parameters::convergence_threshold(0).number_of_iterations(100).visitor(
            [&seen](const PMP::Developable_approximation_iteration& it) {
              seen.push_back(it);
              return true;
            }));
  DA_CHECK_MSG(r100 && r100.number_of_iterations == 100 && !r100.stopped_by_visitor && !r100.converged,
               describe(r100));
  DA_CHECK_EQ(seen.size(), std::size_t(100));
  bool numbered = true, schedule = true, non_increasing = true, sane = true;
  double worst = 0;
  for(std::size_t k = 0; k < seen.size(); ++k)
  {
    const double expected = (std::max)(25 * std::pow(0.95, double(k)), 2.5);
    worst = (std::max)(worst, std::abs(seen[k].cone_angle - expected));
    numbered = numbered && seen[k].iteration == k + 1;
    schedule = schedule && std::abs(seen[k].cone_angle - expected) < 1e-9;
    non_increasing = non_increasing && (k == 0 || seen[k].cone_angle <= seen[k - 1].cone_angle);
    sane = sane && seen[k].mean_neighborhood_size >= 1 && seen[k].max_displacement >= 0 &&
           seen[k].local_step_seconds >= 0 && seen[k].global_step_seconds >= 0;
  }
  DA_CHECK(numbered);
  DA_CHECK_MSG(schedule, "largest difference to max(25 * 0.95^k, 2.5): " << worst);
  DA_CHECK(non_increasing);
  DA_CHECK(sane);
  DA_CHECK_MSG(seen.front().cone_angle == 25 && seen.back().cone_angle == 2.5,
               "first " << seen.front().cone_angle << ", last " << seen.back().cone_angle);
  DA_CHECK_EQ(seen.back().max_displacement, r100.max_displacement);
  // The neighbourhoods shrink with the cone angle (measured: mean size 10.4 -> 5.7 faces).
  DA_CHECK_MSG(seen.front().mean_neighborhood_size > seen.back().mean_neighborhood_size,
               "mean neighbourhood size " << seen.front().mean_neighborhood_size << " -> "
                                          << seen.back().mean_neighborhood_size);

  // A visitor that stops at once: one iteration done.
  Mesh once = input;
  const PMP::Developable_approximation_result r1 = PMP::developable_approximation(
    once, CGAL::parameters::number_of_iterations(10).visitor(
            [](const PMP::Developable_approximation_iteration&) { return false; }));
  DA_CHECK_MSG(r1 && r1.number_of_iterations == 1 && r1.stopped_by_visitor, describe(r1));
}

} // namespace

int main()
{
  invalid_meshes();
  invalid_parameters();
  zero_position_weight();
  zero_iterations();
  visitor();
  return exit_code();
}
