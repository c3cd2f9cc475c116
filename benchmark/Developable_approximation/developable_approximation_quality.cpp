// How close to the input the result is at a given developability: for each mesh, the authors'
// figures (their program, 100 iterations at omega_min 2.5 degrees, from
// ../shared/reference/quality.md) and this package's runs: the paper's setting (the same run),
// the defaults, the quality preset (developable_approximation_quality_parameters(): its bound
// follows the mesh) and the preset with a fixed tolerance of 1.2 % of the bounding-box diagonal
// (developable_approximation_quality_parameters(d)). Per run: Hausdorff distance (symmetric, % of
// the input's bounding-box diagonal), developable fraction (angle defect < 1e-3 rad), median
// |angle defect|, iterations (of both runs for the preset), seconds, cost (seconds over the default
// run's), and whether the run reaches at least the paper setting's fraction at no more than half
// its Hausdorff distance (and the authors' figures', where quality.md has them).
// Usage: developable_approximation_quality [--setting NAME=VALUE ...] [MESH ...]
//   A --setting adds a run with the preset changed (e.g. --setting maximum_deviation_ratio=0.35,iterations=50);
//   names: iterations, minimum_cone_angle, initial_cone_angle, input_position_weight,
//   position_weight, convergence_threshold, maximum_deviation_ratio. Meshes default to the set the
//   preset was developed on (the shared meshes, when ../shared is there, and CGAL's elephant, cow
//   and bull), then a held-out set it was not tuned on: ten of CGAL's demo meshes and the other
//   shared meshes.
#include "benchmark_support.h"

#include <cstdlib>
#include <map>

using namespace benchmark_support;

namespace {

// The authors' figures (quality.md): Hausdorff % and developable fraction.
struct Reference
{
  const char* name;
  double hausdorff_percent;
  double developable_fraction;
};
const Reference references[] = {
  { "bunny_small", 3.20, 0.460 }, { "bunny", 3.31, 0.717 }, { "drill", 2.63, 0.573 },
  { "fandisk", 0.936, 0.909 },    { "elephant", 3.03, 0.240 }, { "cow", 2.85, 0.268 },
  { "bull", 3.81, 0.204 },
};

const Reference* reference_of(const std::string& file)
{
  const std::string stem = std::filesystem::path(file).stem().string();
  for(const Reference& r : references)
    if(stem == r.name)
      return &r;
  return nullptr;
}

struct Configuration
{
  std::string name;
  impl::Settings settings;
  double maximum_deviation_percent = 0; // 0: no fixed bound
};

impl::Settings paper_setting()
{
  impl::Settings s; // the paper's parameters, run as the authors' program runs them
  s.convergence_threshold = 0;
  return s;
}

// The quality preset, read from the library's own pack so that the two cannot differ.
Configuration quality_preset()
{
  return { "quality preset (follows the mesh)",
           impl::settings_from_named_parameters(CGAL::parameters::developable_approximation_quality_parameters()), 0 };
}

// The preset with a fixed tolerance d = 1.2 % of the bounding-box diagonal (set per mesh).
Configuration fixed_quality_preset()
{
  return { "quality preset, fixed d = 1.2 %",
           impl::settings_from_named_parameters(CGAL::parameters::developable_approximation_quality_parameters(1.)),
           1.2 };
}

// As benchmark_support::run(), with the named parameter maximum_deviation_ratio when the settings
// give it (one call: its time counts both runs).
Run run_settings(Mesh& mesh, const impl::Settings& s)
{
  if(!s.maximum_deviation_ratio_given)
    return run<CGAL::Parallel_if_available_tag>(mesh, s);
  Run r;
  auto visitor = [&r](const PMP::Developable_approximation_iteration& it) {
    r.iterations.push_back(it);
    return true;
  };
  const auto start = std::chrono::steady_clock::now();
  r.result = PMP::developable_approximation(mesh, CGAL::parameters::developable_approximation_parameters()
                                                    .number_of_iterations(s.number_of_iterations)
                                                    .minimum_cone_angle(s.minimum_cone_angle)
                                                    .initial_cone_angle(s.initial_cone_angle)
                                                    .cone_angle_decay(s.cone_angle_decay)
                                                    .neighborhood_radius(s.neighborhood_radius)
                                                    .weight_falloff(s.weight_falloff)
                                                    .position_weight(s.position_weight)
                                                    .fairing_weight(s.fairing_weight)
                                                    .convergence_threshold(s.convergence_threshold)
                                                    .input_position_weight(s.input_position_weight)
                                                    .maximum_deviation(s.maximum_deviation)
                                                    .maximum_deviation_ratio(s.maximum_deviation_ratio)
                                                    .visitor(visitor));
  r.total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

bool apply_one(const std::string& assignment, Configuration& c)
{
  const std::size_t eq = assignment.find('=');
  if(eq == std::string::npos)
    return false;
  const std::string key = assignment.substr(0, eq);
  const double value = std::atof(assignment.c_str() + eq + 1);
  impl::Settings& s = c.settings;
  if(key == "iterations") s.number_of_iterations = static_cast<long long>(value);
  else if(key == "minimum_cone_angle") s.minimum_cone_angle = value;
  else if(key == "initial_cone_angle") s.initial_cone_angle = value;
  else if(key == "maximum_deviation_ratio") s.maximum_deviation_ratio = value;
  else if(key == "input_position_weight") s.input_position_weight = value;
  else if(key == "position_weight") s.position_weight = value;
  else if(key == "convergence_threshold") s.convergence_threshold = value;
  else return false;
  c.name += (c.name.empty() ? "" : " ") + assignment;
  return true;
}

// NAME=VALUE[,NAME=VALUE...]
bool apply(const std::string& assignments, Configuration& c)
{
  std::size_t begin = 0;
  for(std::size_t comma; (comma = assignments.find(',', begin)) != std::string::npos; begin = comma + 1)
    if(!apply_one(assignments.substr(begin, comma - begin), c))
      return false;
  return apply_one(assignments.substr(begin), c);
}

// The goal: at least the fraction of a run, at no more than half its Hausdorff distance.
const char* goal(double hausdorff, double fraction, double reference_hausdorff, double reference_fraction)
{
  return fraction >= reference_fraction && hausdorff <= 0.5 * reference_hausdorff ? "yes" : "no";
}

// A run's row: its figures, then the goal against the package's paper run (`paper`, none for the
// paper run itself) and against the authors' figures (`ref`, where known).
void print_row(const char* label, double hausdorff, double fraction, double median, std::size_t iterations,
               double seconds, double cost, const double* paper, const Reference* ref)
{
  std::printf("  %-40s %9.3f %8.3f %10.2e %5zu %8.2f", label, hausdorff, fraction, median, iterations, seconds);
  if(cost > 0)
    std::printf(" %6.2f", cost);
  else
    std::printf(" %6s", "");
  std::printf("  %-5s", paper ? goal(hausdorff, fraction, paper[0], paper[1]) : "");
  if(ref)
    std::printf(" %s", goal(hausdorff, fraction, ref->hausdorff_percent, ref->developable_fraction));
  std::printf("\n");
}

} // namespace

int main(int argc, char* argv[])
{
  std::vector<Configuration> configurations = { { "paper setting (100 it, threshold 0)", paper_setting(), 0 },
                                                { "defaults", impl::Settings(), 0 }, quality_preset(),
                                                fixed_quality_preset() };
  const std::size_t default_run = 1;
  std::vector<std::string> files;
  for(int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if(arg == "--setting" && i + 1 < argc)
    {
      Configuration c = quality_preset();
      c.name.clear();
      if(!apply(argv[++i], c))
      {
        std::fprintf(stderr, "unknown setting %s\n", argv[i]);
        return 2;
      }
      configurations.push_back(c);
    }
    else
      files.push_back(arg);
  }
  std::size_t number_tuned_on = files.size();
  if(files.empty())
  {
    const std::string dir = shared_mesh_directory();
    if(!dir.empty())
      for(const char* name : { "bunny_small.off", "bunny.off", "drill.off", "fandisk.off" })
        files.push_back(dir + "/" + name);
    for(const char* name : { "meshes/elephant.off", "meshes/cow.off", "meshes/bull.off" })
      files.push_back(CGAL::data_file_path(name));
    number_tuned_on = files.size();
    // Held out, never used to choose the preset's values: CGAL's organic, mechanical and knotted
    // shapes of 1,800 to 13,000 vertices, then the other shared meshes (coarse ones of 50 to 700
    // vertices, two of them developable already, and the 57,154-vertex bunny).
    for(const char* name : { "meshes/camel.off", "meshes/lion-head.off", "meshes/triceratops.off", "meshes/homer.off",
                             "meshes/mushroom.off", "meshes/femur.off", "meshes/knot1.off",
                             "meshes/mannequin-devil.off", "meshes/couplingdown.off", "meshes/rotor_small.off" })
      files.push_back(CGAL::data_file_path(name));
    if(!dir.empty())
      for(const char* name : { "boat.off", "coffee.off", "cone.off", "cylinder.off", "guitar.off", "nut.off",
                               "bunny_high.off" })
        files.push_back(dir + "/" + name);
  }

  std::printf("developable_approximation quality; goal: fraction >= the paper setting's at Hausdorff <= half its "
              "(column 'goal'; then against the authors' figures where known); cost: seconds / the default run's\n");
  for(std::size_t index = 0; index < files.size(); ++index)
  {
    const std::string& file = files[index];
    if(index == 0 && number_tuned_on > 0)
      std::printf("\n== meshes the preset was developed on ==\n");
    if(index == number_tuned_on && index < files.size())
      std::printf("\n== held-out meshes (not used to choose the preset) ==\n");
    Mesh input;
    if(!read(file, input))
      return 1;
    const Reference* ref = reference_of(file);
    const PMP::Angle_defect_statistics in = defects(input);
    std::printf("\n%s: %zu vertices, input fraction %.3f\n", std::filesystem::path(file).filename().c_str(),
                std::size_t(num_vertices(input)), in.developable_fraction);
    std::printf("  %-40s %9s %8s %10s %5s %8s %6s  %s\n", "run", "Hausdorff%", "fraction", "median|K|", "its",
                "seconds", "cost", "goal  authors'");
    if(ref)
      std::printf("  %-40s %9.3f %8.3f %10s %5d %8s\n", "authors' program", ref->hausdorff_percent,
                  ref->developable_fraction, "", 100, "");
    double paper[2] = { 0, 0 };
    bool has_paper = false;
    double default_seconds = 0;
    for(std::size_t i = 0; i < configurations.size(); ++i)
    {
      const Configuration& c = configurations[i];
      impl::Settings s = c.settings;
      if(c.maximum_deviation_percent > 0)
        s.maximum_deviation = 0.01 * c.maximum_deviation_percent * bbox_diagonal(input);
      Mesh output = input;
      const Run r = run_settings(output, s);
      if(!r.result)
      {
        std::printf("  %-40s failed: %s\n", c.name.c_str(), r.result.message.c_str());
        continue;
      }
      const PMP::Angle_defect_statistics out = defects(output);
      const double hausdorff = hausdorff_percent(input, output);
      if(i == default_run)
        default_seconds = r.total_seconds;
      print_row(c.name.c_str(), hausdorff, out.developable_fraction, out.median, r.result.number_of_iterations,
                r.total_seconds, default_seconds > 0 ? r.total_seconds / default_seconds : 0., has_paper ? paper : nullptr,
                ref);
      if(!has_paper)
      {
        paper[0] = hausdorff;
        paper[1] = out.developable_fraction;
        has_paper = true;
      }
    }
  }
  return 0;
}
