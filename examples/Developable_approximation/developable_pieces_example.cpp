// From a developable result to few large flat pieces: the mesh cut into patches that lie flat
// within a strain bound, the patches made developable inside (their inner vertices moved, within a
// distance of the input), merged while their unions stay developable and flat, laid flat, and an
// assembly map that shows where each piece goes.
// Usage: developable_pieces_example [mesh]  (default: CGAL's demo mesh elephant.off)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/developable_approximation.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/merge_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/refine_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/segment_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/unfold_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/write_assembly_map.h>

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
  const PMP::Developable_approximation_result flow = PMP::developable_approximation(mesh);
  if(!flow)
  {
    std::cerr << "Failed: " << flow.message << "\n";
    return EXIT_FAILURE;
  }
  const double deviation = flow.max_deviation_in_mesh_units();

  // Patches whose edges stay within 0.5 % of their length when laid flat.
  auto patch = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:patch", 0).first;
  auto seam = mesh.add_property_map<Mesh::Edge_index, bool>("e:seam", false).first;
  const PMP::Developable_patches_result cut =
    PMP::segment_developable_patches(mesh, patch, seam, CGAL::parameters::maximum_edge_strain(0.005));
  if(!cut)
  {
    std::cerr << "Cutting failed: " << cut.message << "\n";
    return EXIT_FAILURE;
  }
  std::cout << cut.number_of_patches << " patches within 0.5 % strain\n";

  // Either each patch made developable inside (its inner vertices moved, within the flow's own
  // deviation of the input: on a copy here)...
  Mesh refined_mesh = mesh;
  // The copy's own maps (add_property_map() finds them by name).
  auto refined_patch = refined_mesh.add_property_map<Mesh::Face_index, std::size_t>("f:patch").first;
  auto refined_seam = refined_mesh.add_property_map<Mesh::Edge_index, bool>("e:seam").first;
  const PMP::Developable_refinement_result refined = PMP::refine_developable_patches(
    refined_mesh, refined_patch,
    CGAL::parameters::maximum_deviation(deviation).reference_point_map(original.points()).edge_is_constrained_map(refined_seam));
  if(!refined)
  {
    std::cerr << "Refinement failed: " << refined.message << "\n";
    return EXIT_FAILURE;
  }
  std::cout << "refined: largest inner angle defect " << refined.initial_max_inner_angle_defect << " -> "
            << refined.max_inner_angle_defect << " rad\n";

  // ... or few large pieces: neighbours merged while their union, refined, stays developable and
  // flat (the merging refines as it goes).
  const PMP::Developable_merging_result merged = PMP::merge_developable_patches(
    mesh, patch, seam, CGAL::parameters::maximum_deviation(deviation).reference_point_map(original.points()));
  if(!merged)
  {
    std::cerr << "Merging failed: " << merged.message << "\n";
    return EXIT_FAILURE;
  }
  auto uv = mesh.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv").first;
  const PMP::Developable_patches_result flat =
    PMP::unfold_developable_patches(mesh, patch, uv, CGAL::parameters::edge_is_constrained_map(seam));
  if(!flat || !flat.all_within_strain_bound())
  {
    std::cerr << "Unfolding failed: " << flat.message << "\n";
    return EXIT_FAILURE;
  }
  std::cout << merged.initial_number_of_patches << " patches merged into " << flat.number_of_patches
            << " pieces, largest edge strain " << 100 * flat.max_edge_strain << " %\n";

  const PMP::Assembly_map_result map =
    PMP::write_assembly_map("pieces_assembly_map.svg", mesh, patch, CGAL::parameters::edge_is_constrained_map(seam));
  if(!map)
  {
    std::cerr << "The assembly map was not written: " << map.message << "\n";
    return EXIT_FAILURE;
  }
  std::cout << "Wrote pieces_assembly_map.svg (" << map.number_of_labelled_pieces << " of " << map.number_of_pieces
            << " pieces numbered)\n";
  return EXIT_SUCCESS;
}
