// How developable a mesh is, and how far its developable approximation moved: the angle defect of
// every interior vertex (written to a property map), their statistics before and after
// developable_approximation(), and the Hausdorff distances between the result and the input.
// Usage: developable_measures_example [mesh]  (default: CGAL's demo mesh elephant.off)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/angle_defects.h>
#include <CGAL/Polygon_mesh_processing/developable_approximation.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/surface_deviation.h>

#include <algorithm>
#include <cmath>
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
  const Mesh original = mesh;
  const PMP::Angle_defect_statistics before = PMP::angle_defect_statistics(mesh);
  if(!before)
  {
    std::cerr << "Cannot measure " << input << ": " << before.message << "\n";
    return EXIT_FAILURE;
  }
  const PMP::Developable_approximation_result result = PMP::developable_approximation(mesh);
  if(!result)
  {
    std::cerr << "Failed (" << PMP::to_string(result.status) << "): " << result.message << "\n";
    return EXIT_FAILURE;
  }

  // The defect of every interior vertex, in a property map of the mesh; a vertex counts as
  // developable below 0.01 radian here.
  auto defect = mesh.add_property_map<Mesh::Vertex_index, double>("v:angle_defect", 0.).first;
  const PMP::Angle_defect_statistics after =
    PMP::angle_defects(mesh, defect, CGAL::parameters::angle_defect_threshold(0.01));
  double largest = 0;
  for(Mesh::Vertex_index v : vertices(mesh))
    largest = (std::max)(largest, std::abs(defect[v]));
  std::cout << "developable vertices (|defect| < 0.01 rad): " << 100 * PMP::angle_defect_statistics(
                 original, CGAL::parameters::angle_defect_threshold(0.01)).developable_fraction
            << " % before, " << 100 * after.developable_fraction << " % after; median |defect| " << before.median
            << " -> " << after.median << " rad (the curvature gathers on the creases: largest " << largest << " rad)\n";

  // How far the result is from the input (and back), as a share of the input's diagonal.
  const PMP::Surface_deviation deviation = PMP::surface_deviation(original, mesh);
  if(!deviation)
  {
    std::cerr << "Cannot measure the distance: " << deviation.message << "\n";
    return EXIT_FAILURE;
  }
  std::cout << "Hausdorff distance " << deviation.hausdorff_distance << " ("
            << 100 * deviation.hausdorff_distance / deviation.reference_diagonal << " % of the diagonal), "
            << "largest vertex displacement " << result.max_deviation_in_mesh_units() << "\n";
  return EXIT_SUCCESS;
}
