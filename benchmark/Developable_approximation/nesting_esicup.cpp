// The ESICUP irregular strip-packing instances nested by nest_polygons(), each layout written as
// JSON and verified by the exact overlap test (internal/Polygon_nesting/exact_layout_check.h).
//
//   nesting_esicup [--evaluations N] [--cells-per-piece C] [--layouts DIR] [--sheets] [instance.json ...]
//
// Without instance files it reads ../shared/data/nesting/*.json (run it from the repository root
// or its build folder: ../../shared). Defaults: N = min(4000, 60000 / copies) layouts per
// instance (a deterministic budget), C = 100 cells across the median piece, DIR = nesting_layouts.
// Per instance it prints the number of copies, the density (total item area / (strip height x
// strip length)), the best-known density (the table of the instances' README), their difference,
// the layouts evaluated, the seconds, and whether the exact check passed. With --sheets it also
// nests each instance's copies on sheets as high as the strip and half as long as its best-known
// layout (which would fill two of them), a second table: sheets and density (the last sheet counts
// whole). The layouts go to DIR/<name>.json: {"name", "strip_height", "strip_length", "density",
// "placements": [{"item", "copy", "rotation", "x", "y", "shape": [[x, y], ...]}]}, the rotation in
// degrees, (x, y) the translation, the shape rotated then translated. Exit code 1 if a layout fails
// the exact check or an instance cannot be read or nested.

#include <CGAL/Polygon_mesh_processing/nest_polygons.h>
#include <CGAL/Polygon_mesh_processing/internal/Polygon_nesting/exact_layout_check.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace PMP = CGAL::Polygon_mesh_processing;
namespace pn = CGAL::Polygon_mesh_processing::internal::Polygon_nesting;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Polygon_2<K> Polygon;

namespace {

struct Instance
{
  std::string name;
  double strip_height = 0;
  std::vector<Polygon> copies;
  std::vector<int> item_of_copy, copy_number;
  std::vector<double> orientations; // the items of these instances all allow the same ones
};

Instance read_instance(const std::string& file)
{
  std::ifstream in(file);
  if(!in)
    throw std::runtime_error("cannot read " + file);
  const nlohmann::json json = nlohmann::json::parse(in);
  Instance instance;
  instance.name = json.at("name").get<std::string>();
  instance.strip_height = json.at("strip_height").get<double>();
  for(const nlohmann::json& item : json.at("items"))
  {
    if(item.at("shape").at("type").get<std::string>() != "simple_polygon")
      throw std::runtime_error("shape type " + item.at("shape").at("type").get<std::string>() + " not supported");
    Polygon polygon;
    std::vector<std::array<double, 2> > points = item.at("shape").at("data").get<std::vector<std::array<double, 2> > >();
    if(points.size() > 1 && points.front() == points.back())
      points.pop_back(); // the closed point list repeats the first point
    for(const std::array<double, 2>& p : points)
      polygon.push_back(K::Point_2(p[0], p[1]));
    const std::vector<double> orientations = item.at("allowed_orientations").get<std::vector<double> >();
    if(instance.orientations.empty())
      instance.orientations = orientations;
    else if(orientations != instance.orientations)
      throw std::runtime_error("items with different orientations are not supported");
    for(int c = 0; c < item.at("demand").get<int>(); ++c)
    {
      instance.copies.push_back(polygon);
      instance.item_of_copy.push_back(item.at("id").get<int>());
      instance.copy_number.push_back(c);
    }
  }
  return instance;
}

const std::map<std::string, double> best_known = { { "shirts", 90.9 }, { "trousers", 92.6 }, { "jakobs1", 89.2 },
                                                   { "albano", 89.8 }, { "dagli", 90.2 },    { "fu", 92.4 },
                                                   { "mao", 86.9 },    { "marques", 92.0 } };

std::vector<std::vector<pn::Polyline_2d> > placed_rings(const Instance& instance, const PMP::Polygon_nesting_result& result)
{
  std::vector<std::vector<pn::Polyline_2d> > placed;
  for(std::size_t i = 0; i < instance.copies.size(); ++i)
    placed.push_back({ pn::ring_of(PMP::place_nested_polygon(instance.copies[i], result.rotation[i], result.translation[i])) });
  return placed;
}

void write_layout(const std::string& file, const Instance& instance, const PMP::Polygon_nesting_result& result,
                  const std::vector<std::vector<pn::Polyline_2d> >& placed)
{
  nlohmann::json json;
  json["name"] = instance.name;
  json["strip_height"] = instance.strip_height;
  json["strip_length"] = result.strip_length;
  json["density"] = result.density;
  nlohmann::json placements = nlohmann::json::array();
  for(std::size_t i = 0; i < placed.size(); ++i)
    placements.push_back({ { "item", instance.item_of_copy[i] }, { "copy", instance.copy_number[i] },
                           { "rotation", result.rotation[i] }, { "x", result.translation[i][0] },
                           { "y", result.translation[i][1] }, { "shape", placed[i].front() } });
  json["placements"] = placements;
  std::ofstream(file) << json.dump(1) << "\n";
}

// Nests the copies of `instance` in `options`' container at its orientations, within the budget
// (`evaluations` layouts, or by default 60 000 placements per instance, at most 4 000 layouts: a
// layout costs about the number of pieces times a placement, and this keeps each instance within a
// minute on the 2 shared cores it was measured on); `seconds` is the time it took.
PMP::Polygon_nesting_result timed_nesting(const Instance& instance, PMP::Polygon_nesting_options options,
                                          std::size_t evaluations, double cells_per_piece, double& seconds)
{
  options.allowed_rotations = instance.orientations;
  options.number_of_evaluations =
    evaluations > 0 ? evaluations : (std::min)(std::size_t(4000), std::size_t(60000) / instance.copies.size());
  options.cells_per_piece = cells_per_piece;
  const auto start = std::chrono::steady_clock::now();
  const PMP::Polygon_nesting_result result = PMP::nest_polygons(instance.copies, options);
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

} // namespace

int main(int argc, char** argv)
{
  std::size_t evaluations = 0; // 0: per instance, see below
  double cells_per_piece = 100; // against 80: +0.2 point of density on average (-0.8 to +1.0)
  bool sheets = false;
  std::string layouts = "nesting_layouts";
  std::vector<std::string> files;
  for(int a = 1; a < argc; ++a)
  {
    const std::string arg = argv[a];
    if(arg == "--evaluations" && a + 1 < argc)
      evaluations = std::size_t(std::atol(argv[++a]));
    else if(arg == "--cells-per-piece" && a + 1 < argc)
      cells_per_piece = std::atof(argv[++a]);
    else if(arg == "--layouts" && a + 1 < argc)
      layouts = argv[++a];
    else if(arg == "--sheets")
      sheets = true;
    else
      files.push_back(arg);
  }
  if(files.empty())
    for(const char* dir : { "../shared/data/nesting", "../../shared/data/nesting" })
      if(std::filesystem::is_directory(dir))
      {
        for(const auto& entry : std::filesystem::directory_iterator(dir))
          if(entry.path().extension() == ".json")
            files.push_back(entry.path().string());
        break;
      }
  std::sort(files.begin(), files.end());
  std::filesystem::create_directories(layouts);

  bool all_exact = true;
  std::printf("%-10s %6s %8s %10s %7s %7s %8s %s\n", "instance", "copies", "density", "best-known", "gap", "evals",
              "seconds", "exact check");
  std::vector<Instance> instances;
  for(const std::string& file : files)
  {
    Instance instance;
    try
    {
      instance = read_instance(file);
    }
    catch(const std::exception& e)
    {
      std::printf("%s: %s\n", file.c_str(), e.what());
      all_exact = false;
      continue;
    }
    double seconds = 0;
    const PMP::Polygon_nesting_result result =
      timed_nesting(instance, PMP::Polygon_nesting_options::strip(instance.strip_height), evaluations, cells_per_piece,
                    seconds);
    if(!result)
    {
      std::printf("%-10s refused: %s\n", instance.name.c_str(), PMP::to_string(result.status));
      all_exact = false;
      continue;
    }
    const std::vector<std::vector<pn::Polyline_2d> > placed = placed_rings(instance, result);
    const pn::Exact_layout_check check =
      pn::check_layout_exactly(placed, result.sheet, result.strip_length, instance.strip_height, 0);
    all_exact = all_exact && check.valid();
    write_layout(layouts + "/" + instance.name + ".json", instance, result, placed);
    const auto known = best_known.find(instance.name);
    const double best = known == best_known.end() ? 0 : known->second;
    std::printf("%-10s %6zu %7.1f%% %9.1f%% %+6.1f %7zu %8.2f %s\n", instance.name.c_str(), instance.copies.size(),
                100 * result.density, best, 100 * result.density - best, result.number_of_evaluations, seconds,
                check.valid() ? "passed" : ("FAILED: " + std::to_string(check.outside) + " outside, " +
                                            std::to_string(check.overlapping) + " overlapping").c_str());
    std::fflush(stdout);
    instances.push_back(instance);
  }

  if(sheets)
  {
    std::printf("\nSheets of strip height x half the best-known length (2 sheets at the best-known density):\n"
                "%-10s %6s %9s %7s %8s %8s %s\n", "instance", "copies", "sheet", "sheets", "density", "seconds",
                "exact check");
    for(const Instance& instance : instances)
    {
      const auto known = best_known.find(instance.name);
      if(known == best_known.end())
        continue;
      double total_area = 0;
      for(const Polygon& p : instance.copies)
        total_area += std::abs(CGAL::to_double(p.area()));
      const double height = instance.strip_height, width = total_area / (known->second / 100 * height) / 2;
      double seconds = 0;
      const PMP::Polygon_nesting_result result = timed_nesting(
        instance, PMP::Polygon_nesting_options::sheets(width, height), evaluations, cells_per_piece, seconds);
      if(!result)
      {
        std::printf("%-10s refused: %s\n", instance.name.c_str(), PMP::to_string(result.status));
        continue;
      }
      const pn::Exact_layout_check check =
        pn::check_layout_exactly(placed_rings(instance, result), result.sheet, width, height, 0);
      all_exact = all_exact && check.valid();
      const std::string sheet = std::to_string(int(std::round(width))) + "x" + std::to_string(int(std::round(height)));
      std::printf("%-10s %6zu %9s %7zu %7.1f%% %8.2f %s\n", instance.name.c_str(), instance.copies.size(), sheet.c_str(),
                  result.number_of_sheets, 100 * result.density, seconds, check.valid() ? "passed" : "FAILED");
    }
  }
  return all_exact ? 0 : 1;
}
