// From a mesh to something a person can make: the mesh made piecewise developable, cut into flat
// pieces within a strain bound, and written as cut patterns: an SVG with glue tabs for card
// (papercraft) and a DXF with a seam allowance for a laser or knife cutter, both nested on sheets.
// The cutter's pattern is made in memory first (make_cut_pattern()): a program that drives its
// own machine reads the placed cut lines there; here it measures their length.
// Usage: developable_cut_pattern_example [mesh [size_in_mm]]
//   (default: CGAL's demo mesh elephant.off, scaled to 300 mm)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/developable_approximation.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/make_cut_pattern.h>
#include <CGAL/Polygon_mesh_processing/segment_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/unfold_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/write_cut_pattern.h>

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
  const double size_in_mm = argc > 2 ? std::atof(argv[2]) : 300.;
  Mesh mesh;
  if(!PMP::IO::read_polygon_mesh(input, mesh) || !(size_in_mm > 0))
  {
    std::cerr << "Usage: developable_cut_pattern_example [mesh [size_in_mm]]; cannot read " << input << "\n";
    return EXIT_FAILURE;
  }
  // The model at its real size, in millimetres: its largest extent becomes size_in_mm.
  const CGAL::Bbox_3 box = PMP::bbox(mesh);
  const double scale = size_in_mm / (std::max)({ box.xmax() - box.xmin(), box.ymax() - box.ymin(), box.zmax() - box.zmin() });
  for(Mesh::Vertex_index v : vertices(mesh))
    mesh.point(v) = K::Point_3(scale * mesh.point(v).x(), scale * mesh.point(v).y(), scale * mesh.point(v).z());

  const PMP::Developable_approximation_result approximation = PMP::developable_approximation(mesh);
  if(!approximation)
  {
    std::cerr << "Approximation failed: " << approximation.message << "\n";
    return EXIT_FAILURE;
  }

  // Pieces that unfold with edges within 0.5 % of their length.
  auto patch = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:patch", 0).first;
  auto seam = mesh.add_property_map<Mesh::Edge_index, bool>("e:seam", false).first;
  auto uv = mesh.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv").first;
  const PMP::Developable_patches_result cut = PMP::segment_developable_patches(mesh, patch, seam);
  const PMP::Developable_patches_result flat =
    PMP::unfold_developable_patches(mesh, patch, uv, CGAL::parameters::edge_is_constrained_map(seam));
  if(!cut || !flat)
  {
    std::cerr << "Cutting failed: " << cut.message << flat.message << "\n";
    return EXIT_FAILURE;
  }
  std::cout << flat.number_of_patches << " pieces, largest edge strain " << 100 * flat.max_edge_strain << " %\n";

  // Papercraft: A4 sheets (millimetres, the mesh's unit), 5 mm glue tabs.
  PMP::Cut_pattern_result card = PMP::write_cut_pattern(
    "cut_pattern_tabs.svg", mesh, patch, uv,
    PMP::parameters::sheet_width(297).sheet_height(210).glue_tab_width(5).edge_is_constrained_map(seam));
  // A cutter: 600 x 400 mm sheets, 3 mm seam allowance, 2 mm between pieces; placed in memory,
  // then written.
  PMP::Cut_pattern placed;
  PMP::Cut_pattern_result cutter = PMP::make_cut_pattern(
    mesh, patch, uv, placed,
    PMP::parameters::sheet_width(600).sheet_height(400).seam_allowance(3).piece_spacing(2).edge_is_constrained_map(seam));
  if(cutter)
  {
    double cut_length = 0; // what the knife travels, sheet by sheet the same
    for(const PMP::Cut_pattern_piece& piece : placed.pieces)
      for(std::size_t i = 0; i < piece.cut_line.size(); ++i)
      {
        const auto& a = piece.cut_line[i];
        const auto& b = piece.cut_line[(i + 1) % piece.cut_line.size()];
        cut_length += std::hypot(b[0] - a[0], b[1] - a[1]);
      }
    std::cout << "Cut lines: " << cut_length / 1000 << " m\n";
    for(const PMP::Cut_pattern_piece& piece : placed.pieces)
      if(piece.number == 1)
        std::cout << "Piece 1 (the first to assemble) is patch " << piece.patch << ", on sheet " << piece.sheet + 1
                  << ", turned by " << piece.rotation * 180 / CGAL_PI << " degrees\n";
    cutter = PMP::write_cut_pattern("cut_pattern_allowance.dxf", placed);
  }
  for(const PMP::Cut_pattern_result* r : { &card, &cutter })
  {
    if(!*r)
    {
      std::cerr << "Writing a pattern failed: " << r->message << "\n";
      return EXIT_FAILURE;
    }
    std::cout << r->number_of_pieces << " pieces on " << r->number_of_sheets << " sheets of " << r->sheet_width << " x "
              << r->sheet_height << " " << r->unit << ", " << 100 * r->material_utilisation << " % of the material used, "
              << r->number_of_seam_marks << " seams marked, " << r->number_of_tabs << " glue tabs\n";
  }
  std::cout << "Wrote cut_pattern_tabs.svg and cut_pattern_allowance.dxf\n";
  return EXIT_SUCCESS;
}
