// developable_approximation: the command-line program of the package.
//
//   developable_approximation [options] [INPUT [OUTPUT]]
//
// Reads any mesh format CGAL::IO::read_polygon_mesh() reads (OFF, OBJ, PLY, STL, TS), makes it
// piecewise developable with CGAL::Polygon_mesh_processing::developable_approximation(), and
// writes it with CGAL::IO::write_polygon_mesh(). Run with --help for the options.
//
// Only the package's public API is used: the program is also an example of it.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/developable_approximation.h>
#include <CGAL/Polygon_mesh_processing/angle_defects.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/surface_deviation.h>
#include <CGAL/Polygon_mesh_processing/segment_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/unfold_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/write_cut_pattern.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/IO/Color.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <boost/lexical_cast.hpp>
#include <boost/program_options.hpp>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <stdexcept>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace {

// The exit codes, as the help lists them.
const int exit_failure = 1; // the input cannot be read or is refused, or the output cannot be written
const int exit_usage = 2;   // a bad command line

// The extensions CGAL::IO::read_polygon_mesh() and write_polygon_mesh() know, in lower case
// (CGAL/boost/graph/IO/polygon_mesh_io.h: the same list for both).
const char* const mesh_formats[] = { "off", "obj", "ply", "stl", "ts",
#ifdef CGAL_USE_VTK
                                     "vtp",
#endif
};

// Every failure is one line on stderr that starts with the program's name.
int fail(const std::string& what, int exit_code = exit_failure)
{
  std::cerr << "developable_approximation: " << what << "\n";
  return exit_code;
}

std::string format_list()
{
  std::string list;
  for(const char* format : mesh_formats)
    list += (list.empty() ? "" : ", ") + std::string(format);
  return list;
}

std::string lower_case(std::string text)
{
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return text;
}

bool has_known_format(const fs::path& file)
{
  const std::string extension = lower_case(file.extension().string());
  if(extension.empty())
    return false;
  return std::find(std::begin(mesh_formats), std::end(mesh_formats), extension.substr(1)) != std::end(mesh_formats);
}

// `text` on one line: runs of white space (line breaks included) become one space, trimmed.
std::string one_line(const std::string& text)
{
  std::istringstream words(text);
  std::string line, word;
  while(words >> word)
    line += (line.empty() ? "" : " ") + word;
  return line;
}

// Calls `io`, a CGAL reader or writer, with std::cerr and std::cout captured: CGAL prints its
// reasons on std::cerr (and, being verbose, a few notes on std::cout), which would break the
// program's one-line messages. Returns what `io` returns; `printed` gets what it printed, for the
// caller to add to its message on failure.
template <typename IO>
bool call_capturing_output(IO io, std::string& printed)
{
  std::ostringstream captured;
  struct Restore
  {
    std::streambuf* saved_cerr;
    std::streambuf* saved_cout;
    ~Restore() // also if `io` throws
    {
      std::cerr.rdbuf(saved_cerr);
      std::cout.rdbuf(saved_cout);
    }
  } restore{ std::cerr.rdbuf(captured.rdbuf()), std::cout.rdbuf(captured.rdbuf()) };
  const bool ok = io();
  printed = captured.str();
  return ok;
}

// What a CGAL reader printed, on one line. Its "File doesn't exist." is left out: CGAL's readers
// say it of any stream that failed before they start (an OFF file with a bad header does), which
// is wrong here since the program has checked that the file exists and opens.
std::string reader_details(std::string printed)
{
  const std::string misleading = "File doesn't exist.";
  for(std::size_t at = printed.find(misleading); at != std::string::npos; at = printed.find(misleading))
    printed.erase(at, misleading.size());
  return one_line(printed);
}

std::string with_details(const std::string& message, const std::string& details)
{
  return details.empty() ? message : message + " (" + details + ")";
}

// Why `input` cannot be read, or "" (the reader itself tells the rest).
std::string input_problem(const fs::path& input)
{
  std::error_code error;
  if(!fs::exists(input, error))
    return input.string() + ": no such file";
  if(fs::is_directory(input, error))
    return input.string() + ": is a directory, not a mesh file";
  if(!has_known_format(input))
    return input.string() + ": unknown mesh format (the extension must be one of " + format_list() + ")";
  if(!std::ifstream(input))
    return input.string() + ": cannot be opened for reading (permissions?)";
  return "";
}

// Why `output` cannot be written, or "". Checked before the run, which may take long. Whether the
// folder is writable is only known by trying, so this creates `temporary` and removes it.
std::string output_problem(const fs::path& output, const fs::path& temporary, const std::string& extension = "")
{
  std::error_code error;
  if(fs::is_directory(output, error))
    return output.string() + ": the output is a directory; give a file name";
  if(extension.empty() && !has_known_format(output))
    return output.string() + ": cannot write this format (the extension must be one of " + format_list() + ")";
  if(!extension.empty() && lower_case(output.extension().string()) != extension)
    return output.string() + ": the extension must be " + extension;
  const fs::path folder = output.has_parent_path() ? output.parent_path() : fs::path(".");
  if(!fs::is_directory(folder, error))
    return output.string() + ": the folder " + folder.string() + " does not exist";
  if(!std::ofstream(temporary))
    return output.string() + ": the folder " + folder.string() + " is not writable";
  fs::remove(temporary, error);
  return "";
}

// The file the result is written to before it is renamed to `output`, beside it so that the
// rename does not copy, and with the same extension, which selects the format: a failed or
// interrupted write never leaves a partial output file.
fs::path temporary_beside(const fs::path& output)
{
  const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
  return output.parent_path() / ("." + output.stem().string() + ".partial-" + std::to_string(stamp) +
                                 output.extension().string());
}

// An option whose default is that of developable_approximation()'s documentation, spelled as a
// user types it ("0.95", not 0.94999999999999996). `value` gets it too, for the runs in which the
// user sets some parameters but not this one.
template <typename T>
po::typed_value<T>* documented_default(T* value, const char* text)
{
  *value = boost::lexical_cast<T>(text);
  return po::value(value)->default_value(*value, text);
}

bool given(const po::variables_map& vm, const char* option)
{
  return vm.count(option) > 0 && !vm[option].defaulted();
}

// What the command line asks for.
struct Options
{
  long long iterations = 0;
  double min_angle = 0, start_angle = 0, decay = 0, radius = 0, radius_in_edges = 0, sigma = 0,
         lambda_pos = 0, lambda_fair = 0, threshold = 0, lambda_input = 0,
         max_deviation = std::numeric_limits<double>::infinity();
  bool quality = false;
  int threads = 0;
  bool quiet = false;
  bool method_given = false; // a parameter of the method, which all then get passed: see approximate()
  bool radius_in_edges_given = false;
  bool max_deviation_is_relative = false; // --quality without --max-deviation: 1.2 % of the diagonal
  double max_strain = 0.005;
  std::string patches, pieces; // files of the flat pieces, if asked for
  std::string pattern, unit = "mm", sheet; // the cut pattern, if asked for
  double allowance = 0, tab_width = 0, spacing = -1;
  bool tabs = false;
  double sheet_width = 0, sheet_height = 0;
  std::string input, output;
};

// The options --help shows, bound to the members of `o`.
po::options_description visible_options(Options& o)
{
  po::options_description options("Options (in brackets: the named parameter of developable_approximation())",
                                  100, 50);
  options.add_options()
    ("help,h", "print this help and exit")
    ("iterations,n", documented_default(&o.iterations, "100"), "maximum number of iterations [number_of_iterations]")
    ("min-angle", documented_default(&o.min_angle, "2.5"), "minimum cone angle omega_min, degrees [minimum_cone_angle]")
    ("start-angle", documented_default(&o.start_angle, "25"), "initial cone angle omega_start, degrees [initial_cone_angle]")
    ("decay", documented_default(&o.decay, "0.95"), "cone angle decay factor per iteration [cone_angle_decay]")
    ("radius,r", documented_default(&o.radius, "0.1"), "neighbourhood radius r (mesh scaled to a unit-diameter sphere) [neighborhood_radius]")
    ("radius-edges", po::value(&o.radius_in_edges), "neighbourhood radius in mean edge lengths of the input, instead of --radius (faster on dense meshes) [neighborhood_radius_in_edge_lengths]")
    ("sigma", documented_default(&o.sigma, "2"), "weight falloff sigma [weight_falloff]")
    ("lambda-pos", documented_default(&o.lambda_pos, "0.001"), "position weight lambda_pos [position_weight]")
    ("lambda-fair", documented_default(&o.lambda_fair, "1e-5"), "fairing weight lambda_fair [fairing_weight]")
    ("threshold", documented_default(&o.threshold, "0.001"), "once the cone angle is at its minimum, stop when the max vertex displacement (normalised) is below this; 0: never [convergence_threshold]")
    ("lambda-input", documented_default(&o.lambda_input, "0"), "weight of a data term toward the input [input_position_weight]")
    ("max-deviation", po::value(&o.max_deviation), "no vertex farther than this from its input position, in the mesh's units; bounds the Hausdorff distance [maximum_deviation]")
    ("quality", po::bool_switch(&o.quality), "the quality preset: --min-angle 5 --lambda-pos 0 --lambda-input 10 --threshold 1e-4, and --max-deviation 1.2 % of the bounding-box diagonal unless given [developable_approximation_quality_parameters()]")
    ("patches", po::value(&o.patches), "cut the result into pieces that unfold within --max-strain; write them to this PLY file (patch id and colour per face) and the seams to its name with .polylines.txt [segment_developable_patches()]")
    ("pieces", po::value(&o.pieces), "cut as --patches; write the flat pieces to this OBJ file (one group per piece, flat positions as per-corner texture coordinates, in mesh units) [unfold_developable_patches()]")
    ("max-strain", documented_default(&o.max_strain, "0.005"), "largest edge-length strain |l_flat / l_3D - 1| of a piece [maximum_edge_strain]")
    ("pattern", po::value(&o.pattern), "cut as --patches; write the flat pieces as a cut pattern to this SVG or DXF file: numbered pieces, seam marks, nested on sheets [write_cut_pattern()]")
    ("unit", documented_default(&o.unit, "mm"), "the unit of the mesh's coordinates, and of the lengths below: mm, cm, m or in [length_unit_in_millimeters]")
    ("sheet", po::value(&o.sheet), "sheet size WIDTHxHEIGHT, e.g. 600x400; default: one sheet that holds all pieces [sheet_width, sheet_height]")
    ("allowance", documented_default(&o.allowance, "0"), "seam allowance around each piece (sewing, gluing over) [seam_allowance]")
    ("tabs", po::bool_switch(&o.tabs), "glue tabs on one side of each seam (papercraft), --tab-width wide")
    ("tab-width", po::value(&o.tab_width), "width of the glue tabs; default: 1.5 % of the sheet's shorter side [glue_tab_width]")
    ("spacing", po::value(&o.spacing), "smallest distance between nested pieces; default: 0.5 % of the sheet's shorter side [piece_spacing]")
    ("threads", documented_default(&o.threads, "0"), "number of threads; 0: all")
    ("quiet,q", po::bool_switch(&o.quiet), "no progress line per iteration");
  return options;
}

// Fills `o` from the command line. Throws on a bad one.
void parse(int argc, char* argv[], const po::options_description& visible, po::variables_map& vm, Options& o)
{
  po::options_description all;
  all.add(visible).add_options()("input", po::value(&o.input))("output", po::value(&o.output));
  po::positional_options_description positional;
  positional.add("input", 1).add("output", 1);
  po::store(po::command_line_parser(argc, argv).options(all).positional(positional).run(), vm);
  po::notify(vm);
  if(o.threads < 0)
    throw std::invalid_argument("--threads must be >= 0");
  if(!(o.max_strain > 0 && o.max_strain < 1))
    throw std::invalid_argument("--max-strain must be in (0, 1)");
  if(o.unit != "mm" && o.unit != "cm" && o.unit != "m" && o.unit != "in")
    throw std::invalid_argument("--unit must be mm, cm, m or in");
  if(!o.sheet.empty())
  {
    char separator = 0, extra = 0;
    std::istringstream in(o.sheet);
    if(!(in >> o.sheet_width >> separator >> o.sheet_height) || (separator != 'x' && separator != 'X') || (in >> extra) ||
       !(o.sheet_width > 0) || !(o.sheet_height > 0) || !std::isfinite(o.sheet_width) || !std::isfinite(o.sheet_height))
      throw std::invalid_argument("--sheet must be WIDTHxHEIGHT with both > 0, e.g. 600x400");
  }
  if(!(o.allowance >= 0) || !std::isfinite(o.allowance))
    throw std::invalid_argument("--allowance must be >= 0");
  if(given(vm, "tab-width"))
  {
    if(!(o.tab_width > 0) || !std::isfinite(o.tab_width))
      throw std::invalid_argument("--tab-width must be > 0");
    o.tabs = true;
  }
  if(o.tabs && o.allowance > 0)
    throw std::invalid_argument("--tabs and --allowance exclude each other");
  if(given(vm, "spacing") && (!(o.spacing >= 0) || !std::isfinite(o.spacing)))
    throw std::invalid_argument("--spacing must be >= 0");
  const char* const method_options[] = { "min-angle", "start-angle", "decay", "radius", "radius-edges",
                                         "sigma", "lambda-pos", "lambda-fair", "threshold", "lambda-input",
                                         "max-deviation", "quality" };
  o.method_given = std::any_of(std::begin(method_options), std::end(method_options),
                               [&vm](const char* option) { return given(vm, option); });
  o.radius_in_edges_given = given(vm, "radius-edges");
  if(o.quality)
  {
    // The preset's values, unless given (as developable_approximation_quality_parameters()).
    const std::pair<const char*, double*> preset[] = { { "min-angle", &o.min_angle }, { "lambda-pos", &o.lambda_pos },
                                                        { "lambda-input", &o.lambda_input }, { "threshold", &o.threshold } };
    const double values[] = { 5, 0, 10, 1e-4 };
    for(std::size_t i = 0; i < 4; ++i)
      if(!given(vm, preset[i].first))
        *preset[i].second = values[i];
    o.max_deviation_is_relative = !given(vm, "max-deviation");
  }
}

void print_help(const po::options_description& visible)
{
  std::cout << "Usage: developable_approximation [options] [INPUT [OUTPUT]]\n\n"
               "Deforms a triangle mesh into a nearby piecewise developable surface by Gauss image\n"
               "thinning (Binninger et al., SGP 2021). Reads and writes the formats " << format_list() << ".\n"
               "Without INPUT, runs on CGAL's demo mesh meshes/elephant.off (CGAL::data_file_path()), taken as 1 m\n"
               "tall, and (unless --patches, --pieces or --pattern is given) also writes its pieces to\n"
               "elephant_pieces.obj and a cut pattern to elephant_pattern.svg (with --tabs, on 1 x 0.7 m sheets\n"
               "unless --unit or --sheet is given).\n"
               "Without OUTPUT, writes INPUT's name with _developable added, in the current folder.\n\n"
            << visible << "\n"
               "Exit status: 0 success; 1 the input cannot be read or is refused, or the output\n"
               "cannot be written; 2 a bad command line (unknown option, or a value out of range).\n";
}

double bounding_box_diagonal(const Mesh& mesh)
{
  const CGAL::Bbox_3 box = PMP::bbox(mesh);
  return std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                   CGAL::square(box.zmax() - box.zmin()));
}

// Runs the method on `mesh` as `o` says. Without a parameter of the method on the command line,
// none is passed, so that the library's own defaults apply; with one, all are, the others with
// the defaults of --help. The test cli_help_defaults_are_the_library_defaults compares the two, so
// that these cannot drift from the library's. (Passing exactly the given parameters would make a
// type of named parameters, and an instantiation of the function, per subset.)
PMP::Developable_approximation_result approximate(Mesh& mesh, const Options& o)
{
  auto progress = [&o](const PMP::Developable_approximation_iteration& it) {
    if(!o.quiet)
      std::fprintf(stderr, "iteration %zu/%lld  cone %.2f deg  max displacement %.3e  "
                   "neighbourhood %.0f faces  local %.3f s  global %.3f s\n",
                   it.iteration, o.iterations, it.cone_angle, it.max_displacement,
                   it.mean_neighborhood_size, it.local_step_seconds, it.global_step_seconds);
    return true;
  };
  const auto common = CGAL::parameters::developable_approximation_parameters()
                        .number_of_iterations(o.iterations)
                        .visitor(progress);
  if(!o.method_given)
    return PMP::developable_approximation(mesh, common);
  const auto method = common.minimum_cone_angle(o.min_angle)
                        .initial_cone_angle(o.start_angle)
                        .cone_angle_decay(o.decay)
                        .weight_falloff(o.sigma)
                        .position_weight(o.lambda_pos)
                        .fairing_weight(o.lambda_fair)
                        .convergence_threshold(o.threshold)
                        .input_position_weight(o.lambda_input)
                        .maximum_deviation(o.max_deviation_is_relative ? 0.012 * bounding_box_diagonal(mesh) : o.max_deviation);
  return o.radius_in_edges_given
           ? PMP::developable_approximation(mesh, method.neighborhood_radius_in_edge_lengths(o.radius_in_edges))
           : PMP::developable_approximation(mesh, method.neighborhood_radius(o.radius));
}

void print_defects(const char* label, const Mesh& mesh)
{
  const PMP::Angle_defect_statistics s = PMP::angle_defect_statistics(mesh);
  std::fprintf(stderr, "  %s |angle defect| over %zu interior vertices: developable fraction %.1f%%, "
               "mean %.3g, median %.3g, 90%% %.3g, max %.3g, total %.4g rad\n",
               label, s.number_of_interior_vertices, 100 * s.developable_fraction, s.mean, s.median,
               s.percentile_90, s.max, s.total);
}

void print_summary(const PMP::Developable_approximation_result& result, double seconds,
                   const Mesh& input, const Mesh& output)
{
  std::fprintf(stderr, "Done: %zu iterations in %.2f s (%.4f s per iteration), %s, final cone angle %.2f deg, "
               "largest displacement of the last iteration %.3e, largest deviation from the input %.3e (mesh units)\n",
               result.number_of_iterations, seconds,
               result.number_of_iterations ? seconds / double(result.number_of_iterations) : 0.,
               result.converged ? "converged" : "not converged (iteration limit)", result.final_cone_angle,
               result.max_displacement_in_mesh_units(), result.max_deviation_in_mesh_units());
  print_defects("input ", input);
  print_defects("output", output);
  const PMP::Surface_deviation deviation = PMP::surface_deviation(input, output);
  if(deviation)
    std::fprintf(stderr, "  Hausdorff distance to the input %.4g (%.3f%% of the bounding-box diagonal)\n",
                 deviation.hausdorff_distance, deviation.hausdorff_percent());
}

fs::path seams_path(const std::string& patches) { return fs::path(patches).replace_extension(".polylines.txt"); }


// The pieces of the result: segment, unfold, print the summary, write the files asked for.
// Returns why writing failed, or "".
std::string cut_into_pieces(const Mesh& result_mesh, const Options& o)
{
  Mesh mesh = result_mesh;
  auto patch = mesh.add_property_map<Mesh::Face_index, int>("f:patch", 0).first;
  auto seam = mesh.add_property_map<Mesh::Edge_index, bool>("e:seam", false).first;
  const auto start = std::chrono::steady_clock::now();
  const PMP::Developable_patches_result cut =
    PMP::segment_developable_patches(mesh, patch, seam, PMP::parameters::maximum_edge_strain(o.max_strain));
  if(!cut)
    return "cannot cut the result into pieces: " + cut.message;
  auto uv = mesh.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv").first;
  const PMP::Developable_patches_result flat =
    PMP::unfold_developable_patches(mesh, patch, uv, PMP::parameters::maximum_edge_strain(o.max_strain).edge_is_constrained_map(seam));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::size_t arap = 0;
  for(const auto& r : flat.patches)
    arap += r.method == PMP::Patch_unfolding_method::ARAP;
  std::fprintf(stderr, "Pieces: %zu (%zu laid flat by ARAP, the others exactly) in %.2f s; seam length %.4g "
                       "(%.3g x sqrt(area)); edge strain max %.3g, rms %.3g (bound %.3g); area within the bound %.1f%%\n",
               flat.number_of_patches, arap, seconds, flat.seam_length, flat.seam_length / std::sqrt(PMP::area(mesh)),
               flat.max_edge_strain, flat.rms_edge_strain, o.max_strain, 100 * flat.area_share_within_strain_bound);

  if(!o.patches.empty())
  {
    auto color = mesh.add_property_map<Mesh::Face_index, CGAL::IO::Color>("f:color").first;
    for(Mesh::Face_index f : faces(mesh))
    {
      // A well-spread colour per id (golden-ratio hue steps).
      const double hue = std::fmod(0.618033988749895 * double(patch[f]), 1.) * 6;
      const int sector = int(hue);
      const double t = hue - sector;
      const unsigned char hi = 230, lo = 60, up = static_cast<unsigned char>(lo + (hi - lo) * t),
                          down = static_cast<unsigned char>(hi - (hi - lo) * t);
      const unsigned char rgb[6][3] = { { hi, up, lo }, { down, hi, lo }, { lo, hi, up },
                                        { lo, down, hi }, { up, lo, hi }, { hi, lo, down } };
      color[f] = CGAL::IO::Color(rgb[sector][0], rgb[sector][1], rgb[sector][2]);
    }
    std::ofstream ply(o.patches, std::ios::binary);
    if(!ply || !CGAL::IO::write_PLY(ply, mesh, CGAL::parameters::stream_precision(17)))
      return "cannot write " + o.patches;
    std::ofstream polylines(seams_path(o.patches));
    polylines.precision(17);
    for(Mesh::Edge_index e : edges(mesh))
      if(seam[e])
        polylines << "2 " << mesh.point(source(halfedge(e, mesh), mesh)) << " " << mesh.point(target(halfedge(e, mesh), mesh)) << "\n";
    if(!polylines)
      return "cannot write " + seams_path(o.patches).string();
    std::cerr << "Wrote " << fs::absolute(o.patches).string() << " and " << fs::absolute(seams_path(o.patches)).string() << "\n";
  }
  if(!o.pieces.empty())
  {
    std::ofstream obj(o.pieces);
    obj.precision(17);
    obj << "# " << flat.number_of_patches << " flat pieces: v = 3D position, vt = flat position (mesh units)\n";
    for(Mesh::Vertex_index v : vertices(mesh))
      obj << "v " << mesh.point(v) << "\n";
    std::vector<std::vector<Mesh::Face_index> > by_patch(flat.number_of_patches);
    for(Mesh::Face_index f : faces(mesh))
      by_patch[std::size_t(patch[f])].push_back(f);
    std::size_t corner = 0;
    for(std::size_t p = 0; p < by_patch.size(); ++p)
    {
      obj << "g piece_" << p << "\n";
      for(Mesh::Face_index f : by_patch[p])
      {
        for(Mesh::Halfedge_index h : halfedges_around_face(halfedge(f, mesh), mesh))
          obj << "vt " << uv[h].x() << " " << uv[h].y() << "\n";
        obj << "f";
        for(Mesh::Halfedge_index h : halfedges_around_face(halfedge(f, mesh), mesh))
          obj << " " << std::size_t(target(h, mesh)) + 1 << "/" << ++corner;
        obj << "\n";
      }
    }
    if(!obj)
      return "cannot write " + o.pieces;
    std::cerr << "Wrote " << fs::absolute(o.pieces).string() << "\n";
  }
  if(!o.pattern.empty())
  {
    const double unit_in_mm = o.unit == "mm" ? 1. : o.unit == "cm" ? 10. : o.unit == "m" ? 1000. : 25.4;
    double tab_width = 0;
    if(o.tabs)
      tab_width = o.tab_width > 0 ? o.tab_width
                  : o.sheet_width > 0 ? 0.015 * (std::min)(o.sheet_width, o.sheet_height)
                                      : 0.01 * std::sqrt(PMP::area(mesh));
    auto np = PMP::parameters::length_unit_in_millimeters(unit_in_mm).sheet_width(o.sheet_width).sheet_height(o.sheet_height)
                .seam_allowance(o.allowance).glue_tab_width(tab_width).edge_is_constrained_map(seam);
    const auto pattern_start = std::chrono::steady_clock::now();
    const PMP::Cut_pattern_result written = o.spacing >= 0 ? PMP::write_cut_pattern(o.pattern, mesh, patch, uv, np.piece_spacing(o.spacing))
                                                           : PMP::write_cut_pattern(o.pattern, mesh, patch, uv, np);
    if(!written)
      return "cannot write the cut pattern " + o.pattern + ": " + written.message;
    std::fprintf(stderr, "Pattern: %zu pieces on %zu sheet(s) of %.4g x %.4g %s, material used %.1f%%, %zu seam marks, %zu tabs, "
                         "in %.2f s\n",
                 written.number_of_pieces, written.number_of_sheets, written.sheet_width, written.sheet_height,
                 written.unit.c_str(), 100 * written.material_utilisation, written.number_of_seam_marks, written.number_of_tabs,
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - pattern_start).count());
    std::cerr << "Wrote " << fs::absolute(o.pattern).string() << "\n";
  }
  return "";
}

// Writes `mesh` to `temporary`, then renames it to `output` (see temporary_beside()). Returns why
// this failed, or "".
std::string write_via(const fs::path& temporary, const Mesh& mesh, const std::string& output)
{
  std::string printed;
  std::error_code error;
  if(!call_capturing_output([&] { return CGAL::IO::write_polygon_mesh(temporary.string(), mesh,
                                                                       CGAL::parameters::stream_precision(17).verbose(true)); },
                            printed))
  {
    fs::remove(temporary, error);
    return with_details("cannot write " + output, one_line(printed));
  }
  fs::rename(temporary, output, error);
  if(!error)
    return "";
  const std::string reason = error.message();
  fs::remove(temporary, error);
  return "cannot write " + output + " (renaming the written file failed: " + reason + ")";
}

int run(int argc, char* argv[])
{
  Options o;
  const po::options_description visible = visible_options(o);
  po::variables_map vm;
  try
  {
    parse(argc, argv, visible, vm, o);
  }
  catch(const std::exception& e)
  {
    return fail(std::string(e.what()) + " (try --help)", exit_usage);
  }
  if(vm.count("help"))
  {
    print_help(visible);
    return 0;
  }
  if(o.input.empty())
  {
    // The demonstration: CGAL's elephant (1 unit tall, clearly not developable), taken as a 1 m
    // sculpture, made developable, cut into pieces, and written as a papercraft pattern on
    // 1 x 0.7 m sheets with glue tabs, unless the command line says otherwise.
    o.input = CGAL::data_file_path("meshes/elephant.off");
    std::cerr << "No input given: using the default mesh " << o.input;
    if(o.patches.empty() && o.pieces.empty() && o.pattern.empty())
    {
      o.pieces = "elephant_pieces.obj";
      o.pattern = "elephant_pattern.svg";
      if(!given(vm, "unit"))
      {
        o.unit = "m";
        if(o.sheet.empty())
        {
          o.sheet_width = 1;
          o.sheet_height = 0.7;
        }
      }
      if(!o.tabs && !(o.allowance > 0))
        o.tabs = true;
      std::cerr << ", taken as " << (given(vm, "unit") ? "1 " + o.unit : std::string("1 m")) << " tall; writing its pieces and a cut pattern";
    }
    std::cerr << "\n";
  }
  if(o.output.empty())
  {
    const fs::path in(o.input);
    o.output = in.stem().string() + "_developable" + in.extension().string();
  }
#ifdef CGAL_LINKED_WITH_TBB
  std::unique_ptr<tbb::global_control> thread_limit;
  if(o.threads > 0)
    thread_limit.reset(new tbb::global_control(tbb::global_control::max_allowed_parallelism, o.threads));
#endif

  // Both paths are checked before the mesh is read: a bad output must not be found after the run.
  const fs::path temporary = temporary_beside(o.output);
  std::string problem = input_problem(o.input);
  if(problem.empty())
    problem = output_problem(o.output, temporary);
  if(problem.empty() && !o.patches.empty())
    problem = output_problem(o.patches, temporary_beside(o.patches), ".ply");
  if(problem.empty() && !o.pieces.empty())
    problem = output_problem(o.pieces, temporary_beside(o.pieces), ".obj");
  if(problem.empty() && !o.pattern.empty())
  {
    const std::string extension = lower_case(fs::path(o.pattern).extension().string());
    problem = output_problem(o.pattern, temporary_beside(o.pattern), extension == ".dxf" ? ".dxf" : ".svg");
  }
  if(!problem.empty())
    return fail(problem);

  Mesh mesh;
  std::string printed;
  if(!call_capturing_output([&] { return CGAL::IO::read_polygon_mesh(o.input, mesh, CGAL::parameters::verbose(true)); },
                            printed))
    return fail(with_details(o.input + ": not a polygon mesh in the format of its extension", reader_details(printed)));
  std::cerr << "Read " << o.input << ": " << num_vertices(mesh) << " vertices, " << num_faces(mesh) << " faces\n";
  const Mesh original = mesh;

  const auto start = std::chrono::steady_clock::now();
  const PMP::Developable_approximation_result result = approximate(mesh, o);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if(!result)
    return result.status == PMP::Developable_approximation_status::INVALID_PARAMETER
             ? fail(result.message + " (try --help)", exit_usage)
             : fail(o.input + ": " + PMP::to_string(result.status) + ": " + result.message);
  print_summary(result, seconds, original, mesh);

  problem = write_via(temporary, mesh, o.output);
  if(!problem.empty())
    return fail(problem);
  std::cerr << "Wrote " << fs::absolute(o.output).string() << "\n";
  if(!o.patches.empty() || !o.pieces.empty() || !o.pattern.empty())
  {
    problem = cut_into_pieces(mesh, o);
    if(!problem.empty())
      return fail(problem);
  }
  return 0;
}

} // namespace

int main(int argc, char* argv[])
{
  // An exception (out of memory, a file system error) still ends in one line.
  try
  {
    return run(argc, argv);
  }
  catch(const std::exception& e)
  {
    return fail(e.what());
  }
}
