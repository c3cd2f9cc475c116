// Property: noise on a developable surface (an open cylinder, a truncated cone) is removed.
// The flow lowers the angle defects of the interior vertices by orders of magnitude, and the result
// stays close to the clean analytic surface: the cylinder keeps its axis and radius, the cone stays
// a cone of revolution about its axis with straight generators.

#include "developable_test_meshes.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
using namespace developable_test;

namespace {

const double noise = 0.015; // 1.5% of the (base) radius 1

// Least-squares fit rho = a + b z of the distance rho to the z axis; returns a, b and the largest
// and mean residual |rho - (a + b z)|.
struct Generator_fit
{
  double a = 0, b = 0, max_residual = 0, mean_residual = 0;
};

Generator_fit fit_generator(const std::vector<Vec>& points)
{
  double n = 0, sz = 0, szz = 0, sr = 0, srz = 0;
  for(const Vec& p : points)
  {
    const double rho = std::hypot(p[0], p[1]);
    n += 1; sz += p[2]; szz += p[2] * p[2]; sr += rho; srz += rho * p[2];
  }
  Generator_fit fit;
  fit.b = (n * srz - sz * sr) / (n * szz - sz * sz);
  fit.a = (sr - fit.b * sz) / n;
  for(const Vec& p : points)
  {
    const double e = std::abs(std::hypot(p[0], p[1]) - fit.a - fit.b * p[2]);
    fit.max_residual = (std::max)(fit.max_residual, e);
    fit.mean_residual += e / n;
  }
  return fit;
}

template <typename NP>
PMP::Developable_approximation_result run(Mesh& mesh, const NP& np)
{
  const PMP::Developable_approximation_result result = PMP::developable_approximation(mesh, np);
  DA_CHECK_MSG(bool(result), describe(result));
  return result;
}

// The parameters for noisy input: a wide initial cone angle, as the documentation advises, and
// the full schedule (no convergence test).
auto noisy_parameters()
{
  return CGAL::parameters::initial_cone_angle(45).convergence_threshold(0).number_of_iterations(100);
}

void noisy_cylinder()
{
  section("noisy cylinder: 48 x 24 grid, radius 1, height 2, noise +-0.015 along the normals");
  Mesh mesh = to_surface_mesh<K::Point_3>(add_noise(make_cylinder(48, 24), noise));
  const PMP::Angle_defect_statistics before = defect_statistics(mesh);
  const PMP::Developable_approximation_result result = run(mesh, noisy_parameters());
  DA_CHECK_EQ(result.number_of_iterations, std::size_t(100));
  const PMP::Angle_defect_statistics after = defect_statistics(mesh);
  std::cout << "  |angle defect| before: " << before << "\n  |angle defect| after:  " << after << "\n";

  // Measured: mean 0.0356 -> 1.06e-4 (x337), median 0.0290 -> 7.7e-5 (x374), max 0.226 -> 6.8e-4.
  DA_CHECK_GE(before.mean / after.mean, 30.);
  DA_CHECK_GE(before.median / after.median, 30.);
  DA_CHECK_LT(after.max, 0.01);

  // Distance to the clean cylinder: measured max 0.0102, mean 0.0045 (the input: 0.015, 0.0075).
  double max_distance = 0, mean_distance = 0;
  const std::vector<Vec> points = points_of(mesh);
  for(const Vec& p : points)
  {
    const double d = std::abs(std::hypot(p[0], p[1]) - 1);
    max_distance = (std::max)(max_distance, d);
    mean_distance += d / double(points.size());
  }
  DA_CHECK_LT(max_distance, 3 * noise);
  DA_CHECK_LT(mean_distance, noise / 2);
  // The height is kept: z stays in [0, 2] up to the noise (measured [-0.019, 2.019]).
  double z_min = HUGE_VAL, z_max = -HUGE_VAL;
  for(const Vec& p : points)
  {
    z_min = (std::min)(z_min, p[2]);
    z_max = (std::max)(z_max, p[2]);
  }
  DA_CHECK_MSG(z_min > -3 * noise && z_max < 2 + 3 * noise, "z in [" << z_min << ", " << z_max << "]");
}

void noisy_cone()
{
  section("noisy truncated cone: 48 x 24 grid, radius 1 -> 0.3, apex (0, 0, 2), noise +-0.015");
  const Cone cone; // rho = 1 - z / 2, z in [0, 1.4]
  Mesh mesh = to_surface_mesh<K::Point_3>(add_noise(make_cone(cone, 48, 24), noise));
  const PMP::Angle_defect_statistics before = defect_statistics(mesh);
  const Generator_fit fit_before = fit_generator(points_of(mesh));
  run(mesh, noisy_parameters());
  const PMP::Angle_defect_statistics after = defect_statistics(mesh);
  std::cout << "  |angle defect| before: " << before << "\n  |angle defect| after:  " << after << "\n";

  // Measured: mean 0.0594 -> 2.4e-4 (x243), median 0.0443 -> 1.8e-4 (x250), max 0.54 -> 0.003.
  DA_CHECK_GE(before.mean / after.mean, 30.);
  DA_CHECK_GE(before.median / after.median, 30.);
  DA_CHECK_LT(after.max, 0.03);

  // The result is still a cone of revolution about the z axis: rho is an affine function of z.
  // Measured residual max 0.0168, mean 0.0039 (input: 0.0170, 0.0084).
  const std::vector<Vec> points = points_of(mesh);
  const Generator_fit fit = fit_generator(points);
  std::cout << "  generator fit rho = a + b z: before a = " << fit_before.a << ", b = " << fit_before.b
            << "; after a = " << fit.a << ", b = " << fit.b << "\n";
  DA_CHECK_LT(fit.max_residual, 2 * noise);
  DA_CHECK_LT(fit.mean_residual, noise / 2);

  // ... close to the input cone. The great-circle fit of the local step (a plane through the
  // origin) slightly misfits the Gauss image of a cone, a small circle, and tilts the normals
  // toward the axis: the cone opens (a clean cone does too, to b = -0.61). Measured b = -0.70
  // (input -0.50), largest distance to the input cone 0.121.
  DA_CHECK_MSG(fit.b < -0.35 && fit.b > -0.9, "b = " << fit.b);
  double max_distance = 0;
  for(const Vec& p : points)
    max_distance = (std::max)(max_distance, std::abs(cone.distance(p)));
  DA_CHECK_LT(max_distance, 0.2);
}

} // namespace

int main()
{
  noisy_cylinder();
  noisy_cone();
  return exit_code();
}
