// Makes a Surface_mesh piecewise developable with the default parameters of the paper, then with
// a larger minimum cone angle (fewer, larger developable pieces), and writes both results.
// Usage: developable_approximation_example [mesh]  (default: CGAL's demo mesh elephant.off)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/angle_defects.h>
#include <CGAL/Polygon_mesh_processing/developable_approximation.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>

#include <cstdlib>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace PMP = CGAL::Polygon_mesh_processing;

int main(int argc, char* argv[])
{
  const std::string input = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/elephant.off");
  Mesh mesh;
  if(!PMP::IO::read_polygon_mesh(input, mesh))
  {
    std::cerr << "Cannot read a polygon mesh from " << input << "\n";
    return EXIT_FAILURE;
  }
  Mesh coarse = mesh;
  std::cout << "input: developable fraction " << PMP::angle_defect_statistics(mesh).developable_fraction << "\n";

  // The paper's defaults: up to 100 iterations, cone angle from 25 down to 2.5 degrees, r = 0.1;
  // the run stops earlier once the largest displacement of an iteration is below 1e-3.
  PMP::Developable_approximation_result result = PMP::developable_approximation(mesh);
  if(!result)
  {
    std::cerr << "Failed (" << PMP::to_string(result.status) << "): " << result.message << "\n";
    return EXIT_FAILURE;
  }
  std::cout << result.number_of_iterations << " iterations, "
            << (result.converged ? "converged" : "not converged") << " at a cone angle of "
            << result.final_cone_angle << " degrees; developable fraction "
            << PMP::angle_defect_statistics(mesh).developable_fraction << "\n";
  CGAL::IO::write_polygon_mesh("developable_default.off", mesh, CGAL::parameters::stream_precision(17));

  // This package's parameters chain with CGAL's (a chain that starts with a CGAL parameter starts
  // from CGAL::parameters::developable_approximation_parameters()).
  result = PMP::developable_approximation(
    coarse, CGAL::parameters::minimum_cone_angle(10).convergence_threshold(0).number_of_iterations(50));
  if(!result)
  {
    std::cerr << "Failed (" << PMP::to_string(result.status) << "): " << result.message << "\n";
    return EXIT_FAILURE;
  }
  CGAL::IO::write_polygon_mesh("developable_coarse.off", coarse, CGAL::parameters::stream_precision(17));
  std::cout << "Wrote developable_default.off and developable_coarse.off\n";
  return EXIT_SUCCESS;
}
