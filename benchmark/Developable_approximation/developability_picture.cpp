// Pictures: write_developability_picture() of each mesh beside its result after
// developable_approximation() at its defaults, with the pieces (cut at a strain bound of 0.5 %),
// as SVG and, in a build with cairo, PNG. Per mesh and format: the time to draw and write the
// picture, also in iterations of the flow (what a picture costs beside the run it shows), the size
// of the file, and the polygons drawn per panel against the faces (the hidden faces are not drawn).
// Usage: developability_picture [--out FOLDER] [MESH ...]
//   Meshes default to bunny and bunny_high of ../shared/data (when there) and CGAL's elephant and
//   fandisk. The pictures are written to FOLDER (default: the current folder), to be looked at.
#include "benchmark_support.h"

#include <CGAL/Polygon_mesh_processing/segment_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/write_developability_picture.h>

#include <chrono>
#include <cstring>
#include <filesystem>

using namespace benchmark_support;

int main(int argc, char* argv[])
{
  std::filesystem::path folder = ".";
  std::vector<char*> files_argv{ argv[0] };
  for(int i = 1; i < argc; ++i)
  {
    if(std::strcmp(argv[i], "--out") == 0 && i + 1 < argc)
      folder = argv[++i];
    else
      files_argv.push_back(argv[i]);
  }
  std::vector<std::string> files = input_meshes(int(files_argv.size()), files_argv.data(), { "bunny.off", "bunny_high.off" });
  if(files_argv.size() == 1)
  {
    files.push_back(CGAL::data_file_path("meshes/elephant.off"));
    files.push_back(CGAL::data_file_path("meshes/fandisk.off"));
  }
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  std::vector<std::string> formats = { ".svg" };
#ifdef CGAL_DEVELOPABLE_APPROXIMATION_WITH_CAIRO
  formats.push_back(".png");
#endif
  std::printf("Pictures of the input, the result at the defaults and its pieces, written to %s\n",
              std::filesystem::absolute(folder).string().c_str());
  std::printf("  %-16s %7s %7s %6s %8s %8s %9s %22s\n", "", "faces", "pieces", "format", "seconds", "in it.", "size kB",
              "drawn (input/result/pieces)");
  for(const std::string& file : files)
  {
    Mesh mesh;
    if(!read(file, mesh))
      continue;
    const Mesh input = mesh;
    const auto start = std::chrono::steady_clock::now();
    const PMP::Developable_approximation_result flow = PMP::developable_approximation(mesh);
    const double per_iteration = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() /
                                 double((std::max)(std::size_t(1), flow.number_of_iterations));
    auto patch = mesh.add_property_map<Mesh::Face_index, int>("f:patch", 0).first;
    auto seam = mesh.add_property_map<Mesh::Edge_index, bool>("e:seam", false).first;
    const PMP::Developable_patches_result pieces = PMP::segment_developable_patches(mesh, patch, seam);
    const std::string name = std::filesystem::path(file).stem().string();
    for(const std::string& format : formats)
    {
      const std::string out = (folder / (name + "_picture" + format)).string();
      const auto draw_start = std::chrono::steady_clock::now();
      const PMP::Developability_picture_result picture = PMP::write_developability_picture(
        out, input, mesh, PMP::parameters::default_values(),
        PMP::parameters::developable_approximation_parameters().face_patch_map(patch).edge_is_constrained_map(seam));
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - draw_start).count();
      if(!picture)
      {
        std::printf("  %-16s %s: %s\n", name.c_str(), format.c_str(), picture.message.c_str());
        continue;
      }
      std::string drawn;
      for(const PMP::Developability_picture_panel& panel : picture.panels)
        drawn += (drawn.empty() ? "" : "/") + std::to_string(panel.number_of_drawn_polygons);
      std::printf("  %-16s %7zu %7zu %6s %8.3f %8.1f %9.0f %22s\n", name.c_str(), std::size_t(num_faces(mesh)),
                  pieces.number_of_patches, format.c_str(), seconds, seconds / per_iteration,
                  double(std::filesystem::file_size(out)) / 1000, drawn.c_str());
    }
  }
  return 0;
}
