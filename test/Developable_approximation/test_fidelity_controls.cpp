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
// - developable_approximation_quality_parameters(d) sets its cone angle and bound, and the
//   parameters chained after it override its own;
// - maximum_deviation_ratio: its first run is the default run, its bound is the ratio of that run's
//   largest deviation (or a smaller maximum_deviation), its second run starts from the first run's
//   result brought within the bound, the visitor sees both runs numbered on, a stop in the first
//   run gives that run's mesh; the preset without argument keeps within 0.37 x the default run's
//   deviation and does not depend on the number of threads;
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

// `result` brought within `bound` of `input`, vertex by vertex, as the test computes it.
std::vector<Vec> within(const std::vector<Vec>& input, std::vector<Vec> result, double bound)
{
  for(std::size_t v = 0; v < result.size(); ++v)
  {
    const Vec offset = result[v] - input[v];
    const double length = std::sqrt(offset.squaredNorm());
    if(length > bound)
      result[v] = input[v] + (bound / length) * offset;
  }
  return result;
}

void deviation_ratio_follows_the_mesh()
{
  section("maximum_deviation_ratio: a bound from the default run, and a second run from its result");
  const Mesh input = to_surface_mesh<K::Point_3>(in_frame(add_noise(make_blob(3), 0.03), 50, Vec(1, 2, 3)));
  const std::vector<Vec> input_points = points_of(input);
  Mesh default_run = input;
  const PMP::Developable_approximation_result d = PMP::developable_approximation(default_run);
  DA_CHECK_MSG(bool(d), describe(d));
  const double D = largest_vertex_deviation(input, default_run);
  DA_CHECK_GT(D, 0.);

  std::vector<PMP::Developable_approximation_iteration> seen;
  auto record = [&seen](const PMP::Developable_approximation_iteration& it) {
    seen.push_back(it);
    return true;
  };
  Mesh mesh = input;
  const PMP::Developable_approximation_result r = PMP::developable_approximation(
    mesh, CGAL::parameters::maximum_deviation_ratio(0.4).number_of_iterations(30).visitor(std::ref(record)));
  DA_CHECK_MSG(bool(r), describe(r));
  // The first run is the default run.
  DA_CHECK_EQ(r.reference_run_iterations, d.number_of_iterations);
  DA_CHECK_MSG(std::abs(r.reference_run_max_deviation / r.normalization_scale - D) <= 1e-9 * D,
               "first run's deviation " << r.reference_run_max_deviation / r.normalization_scale << ", default run's " << D);
  const double deviation = largest_vertex_deviation(input, mesh);
  DA_CHECK_MSG(deviation <= 0.4 * D * (1 + 1e-9), "deviation " << deviation << " > 0.4 x " << D);
  DA_CHECK_MSG(deviation > 0.9 * 0.4 * D, "the bound never acted: " << deviation << " for 0.4 x " << D);
  // Both runs' iterations, numbered on, the first run's marked.
  DA_CHECK_EQ(seen.size(), r.number_of_iterations);
  DA_CHECK_LE(r.number_of_iterations, r.reference_run_iterations + 30);
  for(std::size_t k = 0; k < seen.size(); ++k)
  {
    DA_CHECK_EQ(seen[k].iteration, k + 1);
    DA_CHECK_EQ(seen[k].in_reference_run, k < r.reference_run_iterations);
  }

  // The first run keeps the given neighbourhood, weight falloff and fairing (and the defaults of
  // the rest): its deviation is that of a default run with those three.
  Mesh shaped_default = input, shaped = input;
  PMP::developable_approximation(shaped_default, CGAL::parameters::neighborhood_radius(0.15).weight_falloff(1.5)
                                                   .fairing_weight(1e-4));
  const double shaped_D = largest_vertex_deviation(input, shaped_default);
  const PMP::Developable_approximation_result rs = PMP::developable_approximation(
    shaped, CGAL::parameters::maximum_deviation_ratio(0.4).neighborhood_radius(0.15).weight_falloff(1.5)
              .fairing_weight(1e-4).minimum_cone_angle(5).number_of_iterations(5));
  DA_CHECK_MSG(std::abs(rs.reference_run_max_deviation / rs.normalization_scale - shaped_D) <= 1e-9 * shaped_D &&
                 std::abs(shaped_D - D) > 1e-6 * D,
               "first run's deviation " << rs.reference_run_max_deviation / rs.normalization_scale
                                        << ", default run with the same neighbourhood " << shaped_D << ", without " << D);

  // With no iteration of its own, the result is the default run's brought within the bound.
  Mesh start = input;
  const PMP::Developable_approximation_result s0 = PMP::developable_approximation(
    start, CGAL::parameters::maximum_deviation_ratio(0.4).number_of_iterations(0));
  DA_CHECK_MSG(bool(s0), describe(s0));
  DA_CHECK_EQ(s0.number_of_iterations, d.number_of_iterations);
  DA_CHECK_LE(max_distance(points_of(start), within(input_points, points_of(default_run), 0.4 * D)), 1e-9 * D);

  // A smaller maximum_deviation wins.
  Mesh tighter = input;
  PMP::developable_approximation(
    tighter, CGAL::parameters::maximum_deviation_ratio(0.4).maximum_deviation(0.1 * D).number_of_iterations(10));
  DA_CHECK_LE(largest_vertex_deviation(input, tighter), 0.1 * D * (1 + 1e-9));

  // A stop in the first run: that run's mesh, as a default run of as many iterations.
  Mesh stopped = input, three = input;
  const PMP::Developable_approximation_result st = PMP::developable_approximation(
    stopped, CGAL::parameters::maximum_deviation_ratio(0.4).visitor(
               [](const PMP::Developable_approximation_iteration& it) { return it.iteration < 3; }));
  DA_CHECK_MSG(bool(st) && st.stopped_by_visitor && st.number_of_iterations == 3 && st.reference_run_iterations == 3,
               describe(st));
  PMP::developable_approximation(three, CGAL::parameters::number_of_iterations(3));
  DA_CHECK(bitwise_equal(points_of(stopped), points_of(three)));
}

void quality_preset_follows_the_mesh()
{
  section("the quality preset without argument: within 0.37 x the default run's deviation, any thread count");
  const Mesh input = to_surface_mesh<K::Point_3>(in_frame(add_noise(make_cylinder(32, 16), 0.03), 0.01, Vec(1, 2, 3)));
  Mesh default_run = input;
  PMP::developable_approximation(default_run);
  const double D = largest_vertex_deviation(input, default_run);
  Mesh sequential = input, parallel = input;
  const PMP::Developable_approximation_result r = PMP::developable_approximation<CGAL::Sequential_tag>(
    sequential, CGAL::parameters::developable_approximation_quality_parameters());
  PMP::developable_approximation<CGAL::Parallel_if_available_tag>(
    parallel, CGAL::parameters::developable_approximation_quality_parameters());
  DA_CHECK_MSG(bool(r), describe(r));
  DA_CHECK(bitwise_equal(points_of(sequential), points_of(parallel)));
  DA_CHECK_LE(largest_vertex_deviation(input, sequential), 0.37 * D * (1 + 1e-9));
  DA_CHECK_LE(r.number_of_iterations, r.reference_run_iterations + 36);
  // More developable than the input, and than the default run brought within the same bound.
  const double input_total = PMP::angle_defect_statistics(input).total;
  const double preset_total = PMP::angle_defect_statistics(sequential).total;
  Mesh clipped = input;
  const std::vector<Vec> clipped_points = within(points_of(input), points_of(default_run), 0.37 * D);
  std::size_t i = 0;
  for(auto v : vertices(clipped))
    clipped.point(v) = K::Point_3(clipped_points[i][0], clipped_points[i][1], clipped_points[i][2]), ++i;
  DA_CHECK_MSG(preset_total < input_total, "total |angle defect| " << preset_total << ", input " << input_total);
  DA_CHECK_MSG(preset_total < PMP::angle_defect_statistics(clipped).total,
               "total |angle defect| " << preset_total << ", the default run clipped to the bound "
                                       << PMP::angle_defect_statistics(clipped).total);
}

void invalid_values_are_refused()
{
  section("invalid maximum_deviation, maximum_deviation_ratio and input_position_weight");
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
  expect_invalid("maximum_deviation_ratio(0)", CGAL::parameters::maximum_deviation_ratio(0));
  expect_invalid("maximum_deviation_ratio(-1)", CGAL::parameters::maximum_deviation_ratio(-1));
  expect_invalid("maximum_deviation_ratio(NaN)", CGAL::parameters::maximum_deviation_ratio(nan));
  expect_invalid("maximum_deviation_ratio(inf)",
                 CGAL::parameters::maximum_deviation_ratio(std::numeric_limits<double>::infinity()));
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
  deviation_ratio_follows_the_mesh();
  quality_preset_follows_the_mesh();
  invalid_values_are_refused();
  return exit_code();
}
