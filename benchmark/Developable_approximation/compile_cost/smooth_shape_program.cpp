// The yardstick of compile_cost.sh: a program of the same kind as workshop_program.cpp around one
// call of CGAL's own smooth_shape() (a curvature flow, Eigen's sparse solver), read and write.
//
// Usage: smooth_shape_program INPUT.off OUTPUT.off
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/smooth_shape.h>

#include <cstdlib>
#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace PMP = CGAL::Polygon_mesh_processing;

int main(int argc, char* argv[])
{
  if(argc != 3)
  {
    std::cerr << "Usage: smooth_shape_program INPUT OUTPUT\n";
    return EXIT_FAILURE;
  }
  Mesh mesh;
  if(!PMP::IO::read_polygon_mesh(argv[1], mesh))
  {
    std::cerr << "cannot read " << argv[1] << "\n";
    return EXIT_FAILURE;
  }
  PMP::smooth_shape(mesh, 1e-4, CGAL::parameters::number_of_iterations(10));
  if(!CGAL::IO::write_polygon_mesh(argv[2], mesh, CGAL::parameters::stream_precision(17)))
  {
    std::cerr << "cannot write " << argv[2] << "\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
