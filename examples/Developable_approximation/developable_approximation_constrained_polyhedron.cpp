// Makes an open Polyhedron_3 piecewise developable while its border stays where it is: the border
// vertices are passed as constrained, so they keep their exact coordinates and the Poisson system
// is solved for the other vertices only. A visitor prints the progress.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Polygon_mesh_processing/developable_approximation.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>

#include <boost/property_map/property_map.hpp>

#include <iostream>
#include <map>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Polyhedron_3<K> Polyhedron;
typedef boost::graph_traits<Polyhedron>::vertex_descriptor vertex_descriptor;
namespace PMP = CGAL::Polygon_mesh_processing;

int main(int argc, char* argv[])
{
  const std::string input = argc > 1 ? argv[1] : DEVELOPABLE_CONSTRAINED_EXAMPLE_MESH;
  Polyhedron mesh;
  if(!CGAL::IO::read_polygon_mesh(input, mesh) || !CGAL::is_triangle_mesh(mesh))
  {
    std::cerr << "Cannot read a triangle mesh from " << input << "\n";
    return EXIT_FAILURE;
  }

  std::map<vertex_descriptor, bool> on_border;
  std::size_t constrained = 0;
  for(vertex_descriptor v : vertices(mesh))
    if((on_border[v] = bool(CGAL::is_border(v, mesh))))
      ++constrained;
  std::cout << constrained << " of " << num_vertices(mesh) << " vertices are on the border and stay fixed\n";

  auto progress = [](const PMP::Developable_approximation_iteration& it) {
    if(it.iteration % 10 == 0)
      std::cout << "iteration " << it.iteration << ", cone angle " << it.cone_angle
                << " deg, max displacement " << it.max_displacement << "\n";
    return true; // false would stop the run here
  };

  const PMP::Developable_approximation_result result = PMP::developable_approximation(
    mesh, CGAL::parameters::minimum_cone_angle(5)
            .convergence_threshold(0) // run all iterations
            .number_of_iterations(60)
            .vertex_is_constrained_map(boost::make_assoc_property_map(on_border))
            .visitor(progress));
  if(!result)
  {
    std::cerr << "Failed (" << PMP::to_string(result.status) << "): " << result.message << "\n";
    return EXIT_FAILURE;
  }
  CGAL::IO::write_polygon_mesh("developable_constrained.off", mesh, CGAL::parameters::stream_precision(17));
  std::cout << result.number_of_iterations << " iterations; wrote developable_constrained.off\n";
  return EXIT_SUCCESS;
}
