// The compiled library CGAL::Developable_approximation_library computes what the header-only
// package computes, to the last bit: this program is built twice, header-only and linked to the
// library (CGAL_DEVELOPABLE_APPROXIMATION_USE_LIBRARY), and each build writes, in hexfloat, the
// points after developable_approximation() (the defaults, both quality presets, sequential and
// parallel, a Polyhedron_3 with its border fixed and a visitor that stops the run), the patch ids,
// seams and flat positions of the pieces, the cut patterns it writes (SVG, and DXF where
// dxflib is found) and the assembly map; CTest compares the two files. Each build also checks the
// results it writes, so that two equally wrong builds do not pass.
//
// Usage: test_compiled_library OUTPUT_FILE

#include "developable_test_meshes.h"
#include "developable_test_files.h"

#include <CGAL/Polygon_mesh_processing/segment_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/unfold_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/write_cut_pattern.h>
#include <CGAL/Polygon_mesh_processing/write_assembly_map.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>

#include <fstream>
#include <functional>
#include <map>
#include <iterator>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CGAL::Polyhedron_3<K> Polyhedron;
using namespace developable_test;

namespace {

using developable_test::file_contents;
template <typename Points>
void write_points(std::ostream& out, const std::string& name, const Points& points)
{
  out << name << "\n" << std::hexfloat;
  for(const auto& p : points)
    out << p.x() << " " << p.y() << " " << p.z() << "\n";
  out << std::defaultfloat;
}

void approximations(std::ostream& out)
{
  section("approximation");
  const Mesh blob = to_surface_mesh<K::Point_3>(make_blob(3));
  for(int run = 0; run < 4; ++run)
  {
    Mesh m = blob;
    const PMP::Developable_approximation_result r =
      run == 0   ? PMP::developable_approximation(m, CGAL::parameters::number_of_iterations(30))
      : run == 1 ? PMP::developable_approximation<CGAL::Sequential_tag>(m, CGAL::parameters::number_of_iterations(30))
      : run == 2 ? PMP::developable_approximation(m, CGAL::parameters::developable_approximation_quality_parameters(0.02))
                 : PMP::developable_approximation(m, CGAL::parameters::developable_approximation_quality_parameters());
    DA_CHECK_MSG(bool(r) && r.number_of_iterations > 0 && max_distance(points_of(blob), points_of(m)) > 1e-4,
                 "run " << run << ": " << describe(r));
    DA_CHECK_MSG((run == 3) == (r.reference_run_iterations > 0), "run " << run << ": " << describe(r));
    write_points(out, "blob, run " + std::to_string(run), points_of(m));
  }

  // A Polyhedron_3 with its border fixed, and a visitor (by reference) that stops after 7 iterations.
  Polyhedron poly;
  CGAL::copy_face_graph(to_surface_mesh<K::Point_3>(make_cylinder(24, 8)), poly);
  std::map<boost::graph_traits<Polyhedron>::vertex_descriptor, bool> fixed;
  for(auto v : vertices(poly))
    fixed[v] = bool(is_border(v, poly));
  std::size_t seen = 0;
  auto stop_after_seven = [&seen](const PMP::Developable_approximation_iteration& it) {
    ++seen;
    return it.iteration < 7;
  };
  const auto before = std::vector<K::Point_3>(poly.points_begin(), poly.points_end());
  const PMP::Developable_approximation_result r = PMP::developable_approximation(
    poly, CGAL::parameters::developable_approximation_parameters()
            .vertex_is_constrained_map(boost::make_assoc_property_map(fixed))
            .visitor(std::ref(stop_after_seven)));
  bool border_fixed = true;
  std::size_t i = 0;
  for(auto v : vertices(poly))
  {
    if(fixed[v] && v->point() != before[i])
      border_fixed = false;
    ++i;
  }
  DA_CHECK_MSG(bool(r) && r.stopped_by_visitor && r.number_of_iterations == 7 && seen == 7 && border_fixed,
               describe(r) << ", visitor called " << seen << " times");
  write_points(out, "cylinder as a Polyhedron_3, border fixed, stopped after 7 iterations",
               std::vector<K::Point_3>(poly.points_begin(), poly.points_end()));
}

void pieces_and_patterns(std::ostream& out)
{
  section("pieces and cut patterns");
  Mesh m = to_surface_mesh<K::Point_3>(make_blob(3));
  DA_CHECK(bool(PMP::developable_approximation(m)));
  auto patch = m.add_property_map<Mesh::Face_index, std::size_t>("f:patch", 0).first;
  auto seam = m.add_property_map<Mesh::Edge_index, bool>("e:seam", false).first;
  auto uv = m.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv").first;
  const PMP::Developable_patches_result cut = PMP::segment_developable_patches(m, patch, seam);
  const PMP::Developable_patches_result flat =
    PMP::unfold_developable_patches(m, patch, uv, CGAL::parameters::edge_is_constrained_map(seam));
  DA_CHECK_MSG(bool(cut) && bool(flat) && flat.number_of_patches > 1 && flat.all_within_strain_bound(),
               flat.number_of_patches << " pieces");
  out << "pieces " << flat.number_of_patches << "\n";
  for(auto f : faces(m))
    out << patch[f] << (f == *std::prev(faces(m).end()) ? "\n" : " ");
  for(auto e : edges(m))
    out << seam[e];
  out << "\n" << std::hexfloat;
  for(auto h : halfedges(m))
    if(!is_border(h, m))
      out << uv[h].x() << " " << uv[h].y() << "\n";
  out << std::defaultfloat;

  for(const char* file : { "compiled_library_pattern.svg", "compiled_library_pattern.dxf" })
  {
#ifndef CGAL_DEVELOPABLE_APPROXIMATION_WITH_DXFLIB
    if(std::string(file).find(".dxf") != std::string::npos)
      continue;
#endif
    const PMP::Cut_pattern_result written = PMP::write_cut_pattern(
      file, m, patch, uv, CGAL::parameters::glue_tab_width(0.02).edge_is_constrained_map(seam));
    DA_CHECK_MSG(bool(written) && written.number_of_pieces == flat.number_of_patches,
                 file << ": " << written.message);
    out << file << "\n" << file_contents(file);
  }
  const PMP::Assembly_map_result map =
    PMP::write_assembly_map("compiled_library_map.svg", m, patch, CGAL::parameters::edge_is_constrained_map(seam));
  DA_CHECK_MSG(bool(map) && map.number_of_pieces == flat.number_of_patches, "assembly map: " << map.message);
  out << "compiled_library_map.svg\n" << file_contents("compiled_library_map.svg");
}

} // namespace

int main(int argc, char* argv[])
{
  if(argc != 2)
  {
    std::cerr << "usage: test_compiled_library OUTPUT_FILE\n";
    return 2;
  }
#ifdef CGAL_DEVELOPABLE_APPROXIMATION_USE_LIBRARY
  std::cout << "linked to the compiled library\n";
#else
  std::cout << "header-only\n";
#endif
  std::ofstream out(argv[1], std::ios::binary);
  approximations(out);
  pieces_and_patterns(out);
  DA_CHECK(out.good());
  return exit_code();
}
