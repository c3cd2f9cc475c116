// Makes an open Polyhedron_3 piecewise developable while its border stays where it is: the border
// vertices are passed as constrained, so they keep their exact coordinates and the Poisson system
// is solved for the other vertices only. A visitor, passed by reference with std::ref so that the
// caller sees what it recorded, prints the progress and keeps the largest displacement seen.
// Usage: developable_approximation_constrained_polyhedron [mesh]  (default: CGAL's three_peaks.off)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Polygon_mesh_processing/developable_approximation.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <map>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Polyhedron_3<K> Polyhedron;
typedef boost::graph_traits<Polyhedron>::vertex_descriptor vertex_descriptor;
namespace PMP = CGAL::Polygon_mesh_processing;

// A visitor with state: named parameters are stored by value, so it is passed with std::ref.
struct Progress
{
  std::size_t iterations_seen = 0;
  double largest_displacement = 0;

  bool operator()(const PMP::Developable_approximation_iteration& it)
  {
    ++iterations_seen;
    largest_displacement = (std::max)(largest_displacement, it.max_displacement);
    if(it.iteration % 10 == 0)
      std::cout << "iteration " << it.iteration << ", cone angle " << it.cone_angle
                << " deg, max displacement " << it.max_displacement << "\n";
    return true; // false would stop the run here
  }
};

int main(int argc, char* argv[])
{
  const std::string input = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/three_peaks.off");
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

  Progress progress;
  const PMP::Developable_approximation_result result = PMP::developable_approximation(
    mesh, CGAL::parameters::minimum_cone_angle(5)
            .convergence_threshold(0) // run all iterations
            .number_of_iterations(60)
            .vertex_is_constrained_map(boost::make_assoc_property_map(on_border))
            .visitor(std::ref(progress)));
  if(!result)
  {
    std::cerr << "Failed (" << PMP::to_string(result.status) << "): " << result.message << "\n";
    return EXIT_FAILURE;
  }
  CGAL::IO::write_polygon_mesh("developable_constrained.off", mesh, CGAL::parameters::stream_precision(17));
  std::cout << progress.iterations_seen << " iterations; largest displacement "
            << progress.largest_displacement / result.normalization_scale
            << " (in the mesh's units); wrote developable_constrained.off\n";
  return progress.iterations_seen == result.number_of_iterations ? EXIT_SUCCESS : EXIT_FAILURE;
}
