// Properties:
// - a developable input is (nearly) a fixed point: a flat grid stays exactly flat and barely moves
//   in its plane; a clean cylinder barely moves and stays developable;
// - a doubly curved input becomes piecewise developable: on a sphere and on a bumpy blob, the
//   curvature (angle defect) concentrates on few vertices, so the median |angle defect| drops by a
//   large factor, while the surface stays near the input.

#include "developable_test_meshes.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
using namespace developable_test;

namespace {

auto full_flow(int iterations = 100)
{
  return CGAL::parameters::convergence_threshold(0).number_of_iterations(iterations);
}

void flat_grid()
{
  section("flat grid: 30 x 30 quads over [-1, 1]^2 in z = 0, 100 iterations");
  Mesh mesh = to_surface_mesh<K::Point_3>(make_plane(30));
  const std::vector<Vec> input = points_of(mesh);
  const PMP::Developable_approximation_result result = PMP::developable_approximation(mesh, full_flow());
  DA_CHECK_MSG(bool(result), describe(result));
  const std::vector<Vec> output = points_of(mesh);
  double max_z = 0, max_in_plane = 0;
  for(std::size_t i = 0; i < output.size(); ++i)
  {
    max_z = (std::max)(max_z, std::abs(output[i][2]));
    max_in_plane = (std::max)(max_in_plane, std::hypot(output[i][0] - input[i][0], output[i][1] - input[i][1]));
  }
  // Measured: z exactly 0; in-plane motion 6.7e-5 (the fairing term moves the border).
  DA_CHECK_LE(max_z, 1e-9);
  DA_CHECK_LT(max_in_plane, 1e-3);
  DA_CHECK_LT(defect_statistics(mesh).max, 1e-9);
}

void clean_cylinder()
{
  section("clean cylinder: 48 x 24 grid, radius 1, height 2, 100 iterations");
  Mesh mesh = to_surface_mesh<K::Point_3>(make_cylinder(48, 24));
  const std::vector<Vec> input = points_of(mesh);
  const PMP::Developable_approximation_result result = PMP::developable_approximation(mesh, full_flow());
  DA_CHECK_MSG(bool(result), describe(result));
  const std::vector<Vec> output = points_of(mesh);
  double max_radial = 0;
  for(const Vec& p : output)
    max_radial = (std::max)(max_radial, std::abs(std::hypot(p[0], p[1]) - 1));
  // Measured: displacement 1.3e-4, distance to the cylinder 1.1e-5, largest defect 6.6e-6.
  DA_CHECK_LT(max_distance(input, output), 1e-3);
  DA_CHECK_LT(max_radial, 1e-4);
  DA_CHECK_LT(defect_statistics(mesh).max, 1e-4);

  // With the default convergence test the run stops early (measured: after 1 iteration).
  Mesh again = to_surface_mesh<K::Point_3>(make_cylinder(48, 24));
  const PMP::Developable_approximation_result early = PMP::developable_approximation(again);
  DA_CHECK_MSG(early && early.converged && early.number_of_iterations < 100 &&
                 early.max_displacement < 1e-3,
               describe(early));
}

// Checks that 100 iterations of the full flow divide the median |angle defect| by at least
// `min_median_ratio`, make at least `min_flat_fraction` of the vertices nearly flat, and keep the
// surface within `tolerance` of the input surface r = radius(direction).
template <typename Radius>
void curved(const std::string& name, const Soup& soup, const Radius& radius, double min_median_ratio,
            double min_flat_fraction, double tolerance)
{
  section(name);
  Mesh mesh = to_surface_mesh<K::Point_3>(soup);
  const PMP::Angle_defect_statistics before = defect_statistics(mesh);
  const PMP::Developable_approximation_result result = PMP::developable_approximation(mesh, full_flow());
  DA_CHECK_MSG(bool(result), describe(result));
  const PMP::Angle_defect_statistics after = defect_statistics(mesh);
  std::cout << "  |angle defect| before: " << before << "\n  |angle defect| after:  " << after << "\n";
  DA_CHECK_GE(before.median / after.median, min_median_ratio);

  // Most vertices become (nearly) flat: the fraction of vertices whose |defect| is below a tenth
  // of the input's median.
  const auto flat = CGAL::parameters::angle_defect_threshold(0.1 * before.median);
  const double flat_before = PMP::angle_defect_statistics(to_surface_mesh<K::Point_3>(soup), flat).developable_fraction;
  const double flat_after = PMP::angle_defect_statistics(mesh, flat).developable_fraction;
  std::cout << "  fraction of vertices with |defect| < median_before / 10: " << flat_before << " -> "
            << flat_after << "\n";
  DA_CHECK_GE(flat_after, min_flat_fraction);

  double max_deviation = 0;
  for(const Vec& p : points_of(mesh))
    max_deviation = (std::max)(max_deviation, std::abs(p.norm() - radius(p.normalized())));
  DA_CHECK_LT(max_deviation, tolerance);
}

} // namespace

int main()
{
  flat_grid();
  clean_cylinder();
  // Measured, 100 iterations: sphere median 0.00472 -> 4.4e-5 (x107), flat fraction 0 -> 0.72,
  // deviation 0.048; blob median 0.00188 -> 9.3e-5 (x20), flat fraction 0.052 -> 0.57,
  // deviation 0.049. (With the earlier shared-edge neighbourhood search: x146, 0.64, 0.051 and
  // x14.9, 0.54, 0.041.)
  curved("unit sphere: icosahedron subdivided 4 times (2562 vertices)", make_icosphere(4),
         [](const Vec&) { return 1.; }, 20., 0.4, 0.15);
  curved("bumpy blob: the sphere with 7 radial bumps of height 0.3 or 0.15 (2562 vertices)", make_blob(4, 0.3),
         [](const Vec& d) { return blob_radius(d, 0.3); }, 4., 0.3, 0.15);
  return exit_code();
}
