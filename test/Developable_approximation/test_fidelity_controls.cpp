// Properties of the controls that steer the result:
// - the convergence test waits for the cone angle to reach minimum_cone_angle, so that
//   minimum_cone_angle changes the result at the default settings, and a converged run reports
//   that angle as its final one;
// - maximum_deviation (in the mesh's units) holds every vertex within the bound of its input
//   position, and so the symmetric Hausdorff distance too, on generated meshes in arbitrary
//   frames; the bound acts (without it, the vertices go farther), and the result reports the
//   largest deviation;
// - input_position_weight pulls the result toward the input: a larger weight, a smaller
//   deviation; with it, no constrained vertex is needed when position_weight is 0;
// - developable_approximation_quality_parameters() sets its cone angle and bound, and the
//   parameters chained after it override its own;
// - invalid values are refused and leave the mesh untouched.

#include "developable_test_meshes.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/distance.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
using namespace developable_test;
typedef PMP::Developable_approximation_status Status;

namespace {

// A soup moved to a frame far from the normalised one: scaled by `scale`, then offset.
Soup in_frame(Soup s, double scale, const Vec& offset)
{
  for(Vec& p : s.points)
    p = scale * p + offset;
  return s;
}

double largest_vertex_deviation(const Mesh& input, const Mesh& output)
{
  return max_distance(points_of(input), points_of(output));
}

void minimum_cone_angle_acts_at_defaults()
{
  section("minimum_cone_angle changes the result at the default settings");
  const Mesh input = to_surface_mesh<K::Point_3>(add_noise(make_blob(3), 0.02));
  std::vector<std::vector<Vec>> results;
  for(double minimum : { 2.5, 5., 10. })
  {
    Mesh mesh = input;
    const PMP::Developable_approximation_result r =
      PMP::developable_approximation(mesh, CGAL::parameters::minimum_cone_angle(minimum));
    DA_CHECK_MSG(bool(r), describe(r));
    // The test stops a run only once the schedule has reached the minimum.
    DA_CHECK_MSG(!r.converged || std::abs(r.final_cone_angle - minimum) < 1e-9,
                 "minimum " << minimum << ": " << describe(r) << ", final angle " << r.final_cone_angle);
    DA_CHECK_MSG(r.final_cone_angle <= minimum + 1e-9 || r.number_of_iterations == 100,
                 "minimum " << minimum << ": stopped at " << r.final_cone_angle << " degrees");
    results.push_back(points_of(mesh));
  }
  DA_CHECK_GT(max_distance(results[0], results[1]), 1e-6);
  DA_CHECK_GT(max_distance(results[1], results[2]), 1e-6);
}

void deviation_bound_holds()
{
  section("maximum_deviation bounds every vertex and the Hausdorff distance, in the mesh's units");
  struct Case
  {
    std::string name;
    Soup soup;
  };
  const Case cases[] = {
    { "noisy blob at scale 1000", in_frame(add_noise(make_blob(3), 0.03), 1000, Vec(5e4, -2e3, 7)) },
    { "noisy cylinder at scale 0.01", in_frame(add_noise(make_cylinder(32, 16), 0.03), 0.01, Vec(1, 2, 3)) },
    { "icosphere", make_icosphere(3) },
    { "noisy cone", add_noise(make_cone(Cone{}), 0.02) },
  };
  for(const Case& c : cases)
  {
    const Mesh input = to_surface_mesh<K::Point_3>(c.soup);
    Mesh free_run = input;
    PMP::developable_approximation(free_run, CGAL::parameters::convergence_threshold(0).number_of_iterations(40));
    const double unbounded = largest_vertex_deviation(input, free_run);
    const double bound = 0.4 * unbounded;

    Mesh mesh = input;
    const PMP::Developable_approximation_result r = PMP::developable_approximation(
      mesh, CGAL::parameters::convergence_threshold(0).number_of_iterations(40).maximum_deviation(bound));
    DA_CHECK_MSG(bool(r), c.name << ": " << describe(r));
    const double deviation = largest_vertex_deviation(input, mesh);
    DA_CHECK_MSG(deviation <= bound * (1 + 1e-9), c.name << ": vertex deviation " << deviation << " > bound " << bound);
    DA_CHECK_MSG(deviation > 0.9 * bound, c.name << ": the bound " << bound << " never acted (" << deviation << ")");
    DA_CHECK_MSG(std::abs(r.max_deviation_in_mesh_units() - deviation) <= 1e-9 * bound,
                 c.name << ": reported " << r.max_deviation_in_mesh_units() << ", measured " << deviation);
    const double hausdorff = PMP::bounded_error_symmetric_Hausdorff_distance<CGAL::Sequential_tag>(
      input, mesh, 1e-3 * bound);
    DA_CHECK_MSG(hausdorff <= bound * (1 + 2e-3), c.name << ": Hausdorff " << hausdorff << " > bound " << bound);
  }
}

void input_position_weight_pulls_toward_the_input()
{
  section("input_position_weight pulls the result toward the input");
  const Mesh input = to_surface_mesh<K::Point_3>(add_noise(make_blob(3), 0.03));
  double previous = std::numeric_limits<double>::infinity();
  for(double weight : { 0., 1., 10., 100. })
  {
    Mesh mesh = input;
    const PMP::Developable_approximation_result r = PMP::developable_approximation(
      mesh, CGAL::parameters::convergence_threshold(0).number_of_iterations(30).input_position_weight(weight));
    DA_CHECK_MSG(bool(r), describe(r));
    const double deviation = largest_vertex_deviation(input, mesh);
    DA_CHECK_MSG(deviation < previous, "weight " << weight << ": deviation " << deviation << ", before " << previous);
    previous = deviation;
  }
  // 0, the default, is the paper's flow: the same points as without the parameter.
  Mesh with_zero = input, without = input;
  PMP::developable_approximation(with_zero, CGAL::parameters::input_position_weight(0).number_of_iterations(5));
  PMP::developable_approximation(without, CGAL::parameters::number_of_iterations(5));
  DA_CHECK(bitwise_equal(points_of(with_zero), points_of(without)));
  // The data term toward the input alone makes the system definite: no constrained vertex needed.
  Mesh alone = input;
  const PMP::Developable_approximation_result r = PMP::developable_approximation(
    alone, CGAL::parameters::position_weight(0).input_position_weight(1).number_of_iterations(5));
  DA_CHECK_MSG(bool(r), describe(r));
}

void quality_preset()
{
  section("the quality preset: its bound holds, chained parameters override it");
  const Mesh input = to_surface_mesh<K::Point_3>(in_frame(add_noise(make_blob(3), 0.03), 50, Vec(1, 2, 3)));
  const double bound = 0.5; // the blob is about 130 across
  Mesh mesh = input;
  std::vector<double> angles;
  auto record = [&angles](const PMP::Developable_approximation_iteration& it) {
    angles.push_back(it.cone_angle);
    return true;
  };
  const PMP::Developable_approximation_result r = PMP::developable_approximation(
    mesh, CGAL::parameters::developable_approximation_quality_parameters(bound).number_of_iterations(60).visitor(record));
  DA_CHECK_MSG(bool(r), describe(r));
  DA_CHECK_LE(largest_vertex_deviation(input, mesh), bound * (1 + 1e-9));
  DA_CHECK_MSG(!angles.empty() && std::abs(angles.back() - 5) < 1e-9, "the preset's minimum cone angle is 5 degrees");
  DA_CHECK_LE(r.number_of_iterations, std::size_t(60));
  Mesh overridden = input;
  angles.clear();
  PMP::developable_approximation(
    overridden, CGAL::parameters::developable_approximation_quality_parameters(bound).minimum_cone_angle(10)
                  .convergence_threshold(0).number_of_iterations(40).visitor(record));
  DA_CHECK_MSG(angles.size() == 40 && std::abs(angles.back() - 10) < 1e-9,
               angles.size() << " iterations, last cone angle " << (angles.empty() ? 0. : angles.back()));
}

void invalid_values_are_refused()
{
  section("invalid maximum_deviation and input_position_weight");
  const Mesh input = to_surface_mesh<K::Point_3>(make_icosphere(2));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto expect_invalid = [&](const char* what, const auto& np) {
    Mesh mesh = input;
    const PMP::Developable_approximation_result r = PMP::developable_approximation(mesh, np);
    DA_CHECK_MSG(r.status == Status::INVALID_PARAMETER && !r.message.empty(), what << ": " << describe(r));
    DA_CHECK_MSG(bitwise_equal(points_of(mesh), points_of(input)), what << ": the mesh must be untouched");
  };
  expect_invalid("maximum_deviation(0)", CGAL::parameters::maximum_deviation(0));
  expect_invalid("maximum_deviation(-1)", CGAL::parameters::maximum_deviation(-1));
  expect_invalid("maximum_deviation(NaN)", CGAL::parameters::maximum_deviation(nan));
  expect_invalid("input_position_weight(-1)", CGAL::parameters::input_position_weight(-1));
  expect_invalid("input_position_weight(NaN)", CGAL::parameters::input_position_weight(nan));
  expect_invalid("input_position_weight(inf)",
                 CGAL::parameters::input_position_weight(std::numeric_limits<double>::infinity()));
  expect_invalid("both weights 0 without a constrained vertex",
                 CGAL::parameters::position_weight(0).input_position_weight(0));
}

} // namespace

int main()
{
  minimum_cone_angle_acts_at_defaults();
  deviation_bound_holds();
  input_position_weight_pulls_toward_the_input();
  quality_preset();
  invalid_values_are_refused();
  return exit_code();
}
