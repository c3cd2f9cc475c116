// What a workshop user writes to go from a scanned part to a cutting file: the whole chain of the
// package in one translation unit (approximation, pieces, cut pattern as DXF). The benchmark
// compile_cost.sh measures how long it takes to compile and how much memory the compiler needs,
// beside smooth_shape_program.cpp, a program of the same size around CGAL's smooth_shape().
//
// Usage: workshop_program INPUT.off SIZE_MM OUTPUT.dxf
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/angle_defects.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/developable_approximation.h>
#include <CGAL/Polygon_mesh_processing/segment_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/unfold_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/write_cut_pattern.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace PMP = CGAL::Polygon_mesh_processing;

int main(int argc, char* argv[])
{
  if(argc != 4)
  {
    std::cerr << "Usage: workshop_program INPUT SIZE_MM OUTPUT.dxf\n";
    return EXIT_FAILURE;
  }
  Mesh mesh;
  const double size = std::atof(argv[2]);
  if(!PMP::IO::read_polygon_mesh(argv[1], mesh) || !(size > 0))
  {
    std::cerr << "cannot read " << argv[1] << "\n";
    return EXIT_FAILURE;
  }

  // The part at its real size, in millimetres.
  const CGAL::Bbox_3 box = PMP::bbox(mesh);
  const double scale = size / (std::max)({ box.xmax() - box.xmin(), box.ymax() - box.ymin(), box.zmax() - box.zmin() });
  for(Mesh::Vertex_index v : vertices(mesh))
    mesh.point(v) = K::Point_3(scale * mesh.point(v).x(), scale * mesh.point(v).y(), scale * mesh.point(v).z());

  // Developable within 1 mm of the scan.
  const auto before = PMP::angle_defect_statistics(mesh);
  const auto approximation =
    PMP::developable_approximation(mesh, CGAL::parameters::developable_approximation_quality_parameters(1.));
  if(!approximation)
  {
    std::cerr << "approximation: " << approximation.message << "\n";
    return EXIT_FAILURE;
  }
  const auto after = PMP::angle_defect_statistics(mesh);
  std::cout << "developable fraction " << before.developable_fraction << " -> " << after.developable_fraction
            << " in " << approximation.number_of_iterations << " iterations\n";

  // Pieces within 0.5 % strain, laid flat.
  auto patch = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:patch", 0).first;
  auto seam = mesh.add_property_map<Mesh::Edge_index, bool>("e:seam", false).first;
  auto uv = mesh.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv").first;
  const auto cut = PMP::segment_developable_patches(mesh, patch, seam);
  const auto flat = PMP::unfold_developable_patches(mesh, patch, uv, CGAL::parameters::edge_is_constrained_map(seam));
  if(!cut || !flat)
  {
    std::cerr << "pieces: " << cut.message << flat.message << "\n";
    return EXIT_FAILURE;
  }
  std::cout << flat.number_of_patches << " pieces, largest edge strain " << flat.max_edge_strain << "\n";

  // The cutting file: 1000 x 600 mm sheets, 3 mm seam allowance, 2 mm between pieces.
  const auto pattern = PMP::write_cut_pattern(
    argv[3], mesh, patch, uv,
    PMP::parameters::sheet_width(1000).sheet_height(600).seam_allowance(3).piece_spacing(2).edge_is_constrained_map(seam));
  if(!pattern)
  {
    std::cerr << "pattern: " << pattern.message << "\n";
    return EXIT_FAILURE;
  }
  std::cout << pattern.number_of_pieces << " pieces on " << pattern.number_of_sheets << " sheets, "
            << 100 * pattern.material_utilisation << " % of the material used\n";
  return EXIT_SUCCESS;
}
