// developable_approximation: the command-line program of the package.
//
//   developable_approximation [options] [INPUT [OUTPUT]]
//
// Reads any mesh format CGAL::IO::read_polygon_mesh() reads (OFF, OBJ, PLY, STL, TS), or else
// reads the file as a polygon soup and repairs it; makes it piecewise developable with
// CGAL::Polygon_mesh_processing::developable_approximation(), optionally cuts the result into flat
// pieces and a cut pattern, and writes every output at the end, all or none. The results go to
// stdout (and, with --report, to a JSON file), progress and messages to stderr. Run with --help
// for the options.
//
// Only the package's public API is used: the program is also an example of it.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/developable_approximation.h>
#include <CGAL/Polygon_mesh_processing/angle_defects.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/surface_deviation.h>
#include <CGAL/Polygon_mesh_processing/merge_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/refine_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/segment_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/unfold_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/make_cut_pattern.h>
#include <CGAL/Polygon_mesh_processing/write_cut_pattern.h>
#include <CGAL/Polygon_mesh_processing/write_assembly_map.h>
#include <CGAL/Polygon_mesh_processing/write_developability_picture.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/IO/Color.h>
#include <CGAL/IO/OFF/File_scanner_OFF.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <boost/lexical_cast.hpp>
#include <boost/program_options.hpp>

#include <nlohmann/json.hpp>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <future>
#include <iostream>
#include <limits>
#include <memory>
#include <stdexcept>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace {

// The exit codes, as the help lists them.
const int exit_failure = 1; // the input cannot be read or is refused, or an output cannot be written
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
// program's one-line messages and its results on stdout. Returns what `io` returns; `printed` gets
// what it printed, for the caller to add to its message on failure.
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

// "1 vertex", "3 vertices".
std::string count(std::size_t n, const char* one, const char* many)
{
  return std::to_string(n) + " " + (n == 1 ? one : many);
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

// The file an output is written to before it is renamed to `output`: beside it, so that the rename
// does not copy, hidden, and with the same extension in lower case, which selects the format.
fs::path temporary_beside(const fs::path& output)
{
  static unsigned number = 0; // two temporaries made in the same clock tick still differ
  const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
  return output.parent_path() / ("." + output.stem().string() + ".partial-" + std::to_string(stamp) + "-" +
                                 std::to_string(++number) + lower_case(output.extension().string()));
}

// Why `output` cannot be written, or "". Checked before the run, which may take long. Whether the
// folder is writable is only known by trying, so this creates `temporary` and removes it. (The
// extensions are checked with the command line: see parse().)
std::string output_problem(const fs::path& output, const fs::path& temporary)
{
  std::error_code error;
  if(fs::is_directory(output, error))
    return output.string() + ": the output is a directory; give a file name";
  const fs::path folder = output.has_parent_path() ? output.parent_path() : fs::path(".");
  if(!fs::is_directory(folder, error))
    return output.string() + ": the folder " + folder.string() + " does not exist";
  if(!std::ofstream(temporary))
    return output.string() + ": the folder " + folder.string() + " is not writable";
  fs::remove(temporary, error);
  return "";
}

// The outputs of a run, none of which appears before all are written: each is written to a
// temporary file beside its target (temporary_beside()), and commit() renames them all at the end.
// Until then, and if a rename fails, every temporary is removed, and so is every output already
// renamed: a failed run leaves no output, not even the mesh.
class Outputs
{
public:
  struct File
  {
    fs::path target, temporary;
  };

  Outputs() = default;
  Outputs(const Outputs&) = delete;
  Outputs& operator=(const Outputs&) = delete;
  ~Outputs()
  {
    if(committed)
      return;
    std::error_code error;
    for(std::size_t i = 0; i < files.size(); ++i)
      fs::remove(i < renamed ? files[i].target : files[i].temporary, error);
  }

  // Returns the temporary file to write `target` to.
  fs::path add(const fs::path& target)
  {
    files.push_back({ target, temporary_beside(target) });
    return files.back().temporary;
  }
  const std::vector<File>& all() const { return files; }

  // Renames the temporaries to their targets. Returns why this failed, or "".
  std::string commit()
  {
    for(; renamed < files.size(); ++renamed)
    {
      std::error_code error;
      fs::rename(files[renamed].temporary, files[renamed].target, error);
      if(error)
        return "cannot write " + files[renamed].target.string() + " (renaming the written file failed: " +
               error.message() + "); no output written";
    }
    committed = true;
    return "";
  }

private:
  std::vector<File> files;
  std::size_t renamed = 0;
  bool committed = false;
};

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
         max_deviation = std::numeric_limits<double>::infinity(), deviation_ratio = 0;
  bool quality = false;
  int threads = 0;
  bool quiet = false;
  bool hausdorff = false; // measure the Hausdorff distance (else the summary gives its bound)
  std::string report;     // the JSON file of the results, if asked for
  bool method_given = false; // a parameter of the method, which all then get passed: see approximate()
  bool radius_in_edges_given = false;
  bool deviation_given = false;       // --max-deviation
  bool deviation_ratio_given = false; // --deviation-ratio, or --quality without --max-deviation
  double max_strain = 0.005;
  bool refine = false;             // make the pieces developable inside (--refine)
  bool merge = false;              // and merge them into fewer (--merge)
  double max_angle_defect = 5e-4;
  double sharp_edge_angle = 0;     // --seams-at-sharp-edges; 0: none
  double fold_angle = 30;          // creases sharper than this inside a piece are folds
  bool no_folds = false;           // cut them instead (--no-folds)
  long long target_pieces = 0;     // --target-pieces; 0: merge while the bounds allow
  std::string patches, pieces; // files of the flat pieces, if asked for
  std::string pattern, unit = "mm", sheet; // the cut pattern, if asked for
  std::string pdf_page = "sheet";          // its pages, if it is a PDF file
  std::string assembly_map; // the views of the pieces on the model, if asked for
  std::string picture;      // the input and the result shaded by angle defect (and the pieces), if asked for
  double allowance = 0, tab_width = 0, spacing = -1;
  double margin = -1, text_height = -1, tolerance = -1; // -1: the library's defaults
  double size = 0;                      // --size: the model's largest extent in the pattern; 0: true size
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
    ("deviation-ratio", po::value(&o.deviation_ratio), "a bound that follows the mesh: first run at the defaults, then run from its result, no vertex farther from its input position than this ratio times the first run's largest deviation (or --max-deviation if smaller) [maximum_deviation_ratio]")
    ("quality", po::bool_switch(&o.quality), "the quality preset, whose bound follows the mesh: --deviation-ratio 0.37 --start-angle 20 --min-angle 5 --lambda-pos 0 --lambda-input 10 --threshold 2e-4 --iterations 36 [developable_approximation_quality_parameters()]; with --max-deviation d, the preset with that fixed tolerance instead: --min-angle 5 --lambda-pos 0 --lambda-input 10 --threshold 1e-4 [developable_approximation_quality_parameters(d)]; the options given override it")
    ("patches", po::value(&o.patches), "cut the result into pieces that unfold within --max-strain; write them to this PLY file (patch id and colour per face) and the seams to its name with .polylines.txt [segment_developable_patches()]")
    ("pieces", po::value(&o.pieces), "cut as --patches; write the flat pieces to this OBJ file (one group per piece, flat positions as per-corner texture coordinates, in mesh units) [unfold_developable_patches()]")
    ("max-strain", documented_default(&o.max_strain, "0.005"), "largest edge-length strain |l_flat / l_3D - 1| of a piece [maximum_edge_strain]")
    ("seams-at-sharp-edges", po::value(&o.sharp_edge_angle), "with the pieces: cut along every edge whose faces' normals differ by more than this angle, degrees, e.g. 30 for a mechanical part [sharp_edge_angle]")
    ("fold-angle", documented_default(&o.fold_angle, "30"), "with the pieces: an edge inside a piece whose faces' normals differ by more than this angle, degrees, is a fold, reported mountain or valley and drawn in the pattern [fold_angle]")
    ("no-folds", po::bool_switch(&o.no_folds), "with the pieces: cut every edge sharper than --fold-angle instead of folding the piece there [allow_folds]")
    ("refine", po::bool_switch(&o.refine), "cut the result as --patches, then move its vertices so that every inner vertex of a piece has |angle defect| <= --max-angle-defect, none farther from its input position than --max-deviation (default: the flow's own largest deviation); OUTPUT and the pieces are the refined mesh [refine_developable_patches()]")
    ("merge", po::bool_switch(&o.merge), "refine as --refine, then merge neighbouring pieces while their union stays developable within the same bounds and flattens within --max-strain: few large pieces [merge_developable_patches()]")
    ("target-pieces", po::value(&o.target_pieces), "merge as --merge, and stop at this many pieces; without --max-deviation, the deviation bound starts at 1 % of the bounding-box diagonal and doubles (up to 16 times) until the target is reached [target_number_of_patches]")
    ("max-angle-defect", documented_default(&o.max_angle_defect, "0.0005"), "with --refine: the bound on the |angle defect| of the inner vertices of the pieces, radians [maximum_angle_defect]")
    ("pattern", po::value(&o.pattern), "cut as --patches; write the flat pieces as a cut pattern to this SVG, DXF or PDF file: numbered pieces, seam marks, nested on sheets [write_cut_pattern()]")
    ("pdf-page", po::value(&o.pdf_page), "with a .pdf --pattern, its pages: sheet (one per sheet, of its size; the default), a4 or letter (each sheet on overlapping tiles of that paper, with marks to tape them together) [pdf_page]")
    ("assembly-map", po::value(&o.assembly_map), "cut as --patches; write an assembly map to this SVG file: views of the result with every piece coloured and numbered as on the cut pattern [write_assembly_map()]")
    ("picture", po::value(&o.picture), "draw the input and the result side by side, shaded by the angle defect of their vertices, and the pieces if the run cuts any, to this SVG or PNG file [write_developability_picture()]")
    ("unit", documented_default(&o.unit, "mm"), "the unit of the mesh's coordinates, and of the lengths below: mm, cm, m or in [length_unit_in_millimeters]")
    ("sheet", po::value(&o.sheet), "sheet size WIDTHxHEIGHT, e.g. 600x400; default: one sheet that holds all pieces [sheet_width, sheet_height]")
    ("allowance", documented_default(&o.allowance, "0"), "seam allowance around each piece (sewing, gluing over) [seam_allowance]")
    ("tabs", po::bool_switch(&o.tabs), "glue tabs on one side of each seam (papercraft), --tab-width wide")
    ("tab-width", po::value(&o.tab_width), "width of the glue tabs; default: 1.5 % of the sheet's shorter side [glue_tab_width]")
    ("spacing", po::value(&o.spacing), "smallest distance between nested pieces; default: 0.5 % of the sheet's shorter side [piece_spacing]")
    ("tolerance", po::value(&o.tolerance), "how far the simplified cut lines may leave the pieces' outlines (each seam simplified once for both its pieces); 0: not simplified; default: 0.2 mm [cut_line_tolerance]")
    ("margin", po::value(&o.margin), "smallest distance between a piece and the sheet's edge; default: the spacing [sheet_margin]")
    ("text-height", po::value(&o.text_height), "smallest cap height of the pattern's texts; default: 2 mm [minimum_text_height]")
    ("size", po::value(&o.size), "scale the pattern so that the model's largest bounding-box side is this long, in --unit; the lengths above are then in the scaled model's --unit too; default: true size")
    ("hausdorff", po::bool_switch(&o.hausdorff), "measure the Hausdorff distance between input and result (error 1e-4 of the diagonal; on large meshes as long as a few iterations; implied by --merge); without it the summary gives its bound, the largest deviation of a vertex [surface_deviation()]")
    ("report", po::value(&o.report), "also write the results to this JSON file")
    ("threads", documented_default(&o.threads, "0"), "number of threads; 0: all")
    ("quiet,q", po::bool_switch(&o.quiet), "no progress line per iteration");
  return options;
}

// Throws if the extension of the file of `option` is none of `extensions` (lower case, with the
// dot), in any case: a bad command line.
void check_extension(const std::string& option, const std::string& file, std::vector<std::string> extensions)
{
  if(file.empty())
    return;
  if(std::find(extensions.begin(), extensions.end(), lower_case(fs::path(file).extension().string())) != extensions.end())
    return;
  std::string list;
  for(std::size_t i = 0; i < extensions.size(); ++i)
    list += (i == 0 ? "" : i + 1 == extensions.size() ? " or " : ", ") + extensions[i];
  throw std::invalid_argument(option + " " + file + ": the extension must be " + list);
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
  o.deviation_given = given(vm, "max-deviation");
  if(o.threads < 0)
    throw std::invalid_argument("--threads must be >= 0");
  if(!(o.max_strain > 0 && o.max_strain < 1))
    throw std::invalid_argument("--max-strain must be in (0, 1)");
  if(given(vm, "seams-at-sharp-edges") && !(o.sharp_edge_angle > 0 && o.sharp_edge_angle < 180))
    throw std::invalid_argument("--seams-at-sharp-edges must be in (0, 180) degrees");
  if(!(o.fold_angle > 0 && o.fold_angle < 180))
    throw std::invalid_argument("--fold-angle must be in (0, 180) degrees");
  if(given(vm, "target-pieces") && o.target_pieces < 1)
    throw std::invalid_argument("--target-pieces must be >= 1");
  if(o.target_pieces > 0)
    o.merge = true;
  if(o.merge) // the summary of the pieces states their distance to the input
    o.hausdorff = true;
  if(!(o.max_angle_defect > 0) || !std::isfinite(o.max_angle_defect))
    throw std::invalid_argument("--max-angle-defect must be > 0");
  if(o.unit != "mm" && o.unit != "cm" && o.unit != "m" && o.unit != "in")
    throw std::invalid_argument("--unit must be mm, cm, m or in");
  check_extension("--patches", o.patches, { ".ply" });
  check_extension("--pieces", o.pieces, { ".obj" });
  // The formats of this build; a known one it lacks says which library it was built without.
  std::vector<std::string> pattern_formats = { ".svg" };
  const std::string pattern_extension = lower_case(fs::path(o.pattern).extension().string());
#ifdef CGAL_DEVELOPABLE_APPROXIMATION_WITH_DXFLIB
  pattern_formats.push_back(".dxf");
#else
  if(pattern_extension == ".dxf")
    throw std::invalid_argument("--pattern " + o.pattern + ": this build writes no DXF (it was built without dxflib)");
#endif
#ifdef CGAL_DEVELOPABLE_APPROXIMATION_WITH_CAIRO
  pattern_formats.push_back(".pdf");
#else
  if(pattern_extension == ".pdf")
    throw std::invalid_argument("--pattern " + o.pattern + ": this build writes no PDF (it was built without cairo)");
#endif
  check_extension("--pattern", o.pattern, pattern_formats);
  if(given(vm, "pdf-page") && (o.pdf_page != "sheet" && o.pdf_page != "a4" && o.pdf_page != "letter"))
    throw std::invalid_argument("--pdf-page must be sheet, a4 or letter");
  if(given(vm, "pdf-page") && pattern_extension != ".pdf")
    throw std::invalid_argument("--pdf-page needs a --pattern file ending in .pdf");
  check_extension("--report", o.report, { ".json" });
  check_extension("--assembly-map", o.assembly_map, { ".svg" });
#ifdef CGAL_DEVELOPABLE_APPROXIMATION_WITH_CAIRO
  check_extension("--picture", o.picture, { ".svg", ".png" });
#else
  if(lower_case(fs::path(o.picture).extension().string()) == ".png")
    throw std::invalid_argument("--picture " + o.picture + ": this build writes no PNG (it was built without cairo)");
  check_extension("--picture", o.picture, { ".svg" });
#endif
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
  if(given(vm, "tolerance") && (!(o.tolerance >= 0) || !std::isfinite(o.tolerance)))
    throw std::invalid_argument("--tolerance must be >= 0");
  if(given(vm, "margin") && (!(o.margin >= 0) || !std::isfinite(o.margin)))
    throw std::invalid_argument("--margin must be >= 0");
  if(given(vm, "text-height") && (!(o.text_height > 0) || !std::isfinite(o.text_height)))
    throw std::invalid_argument("--text-height must be > 0");
  if(given(vm, "size") && (!(o.size > 0) || !std::isfinite(o.size)))
    throw std::invalid_argument("--size must be > 0");
  const char* const method_options[] = { "min-angle", "start-angle", "decay", "radius", "radius-edges",
                                         "sigma", "lambda-pos", "lambda-fair", "threshold", "lambda-input",
                                         "max-deviation", "deviation-ratio", "quality" };
  o.method_given = std::any_of(std::begin(method_options), std::end(method_options),
                               [&vm](const char* option) { return given(vm, option); });
  o.radius_in_edges_given = given(vm, "radius-edges");
  if(given(vm, "deviation-ratio") && (!(o.deviation_ratio > 0) || !std::isfinite(o.deviation_ratio)))
    throw std::invalid_argument("--deviation-ratio must be > 0");
  o.deviation_ratio_given = given(vm, "deviation-ratio");
  if(o.quality)
  {
    // The preset's values, unless given: developable_approximation_quality_parameters(), or with
    // --max-deviation developable_approximation_quality_parameters(d) (the Python tests compare the
    // points with the module's, whose presets are read from the library's).
    const bool follows_mesh = !given(vm, "max-deviation");
    const std::pair<const char*, double*> preset[] = { { "min-angle", &o.min_angle },
                                                        { "lambda-pos", &o.lambda_pos },
                                                        { "lambda-input", &o.lambda_input },
                                                        { "threshold", &o.threshold },
                                                        { "start-angle", &o.start_angle },
                                                        { "deviation-ratio", &o.deviation_ratio } };
    const double values[] = { 5, 0, 10, follows_mesh ? 2e-4 : 1e-4, 20, 0.37 };
    for(std::size_t i = 0; i < (follows_mesh ? 6 : 4); ++i)
      if(!given(vm, preset[i].first))
        *preset[i].second = values[i];
    if(follows_mesh)
    {
      o.deviation_ratio_given = true;
      if(!given(vm, "iterations"))
        o.iterations = 36;
    }
  }
}

void print_help(const po::options_description& visible)
{
  std::cout << "Usage: developable_approximation [options] [INPUT [OUTPUT]]\n\n"
               "Deforms a triangle mesh into a nearby piecewise developable surface by Gauss image\n"
               "thinning (Binninger et al., SGP 2021). Reads and writes the formats " << format_list() << ";\n"
               "a file that is no valid polygon mesh as it is (a non-manifold vertex or edge, faces\n"
               "oriented inconsistently) is read as a polygon soup and repaired, as stderr then says.\n"
               "Without INPUT, runs on CGAL's demo mesh meshes/elephant.off (CGAL::data_file_path()), taken as 1 m\n"
               "tall, and (unless --patches, --pieces or --pattern is given) also writes its pieces to\n"
               "elephant_pieces.obj and a cut pattern to elephant_pattern.svg (with --tabs, on 1 x 0.7 m sheets\n"
               "unless --unit or --sheet is given).\n"
               "Without OUTPUT, writes INPUT's name with _developable added, in the current folder.\n"
               "All outputs are written at the end, once everything is computed, and only if all can be:\n"
               "a failed run leaves no file.\n\n"
            << visible << "\n"
               "The results (the summary, and the files written) go to stdout, the progress lines and\n"
               "the messages to stderr.\n"
               "Exit status: 0 success; 1 the input cannot be read or is refused, or an output\n"
               "cannot be written; 2 a bad command line (unknown option, a value out of range, an\n"
               "output mesh of an unknown format, or a file of an option with the wrong extension).\n";
}

double bounding_box_diagonal(const Mesh& mesh)
{
  const CGAL::Bbox_3 box = PMP::bbox(mesh);
  return std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                   CGAL::square(box.zmax() - box.zmin()));
}

// Counts what orient_polygon_soup() does (its visitor is copied: the counts are kept outside).
struct Soup_orientation_counts
{
  std::size_t non_manifold_vertices = 0, non_manifold_edges = 0, duplicated_vertices = 0, reversed_polygons = 0;
};
struct Soup_orientation_visitor : PMP::Default_orientation_visitor
{
  Soup_orientation_counts* counts;
  explicit Soup_orientation_visitor(Soup_orientation_counts* c) : counts(c) {}
  void non_manifold_edge(std::size_t, std::size_t, std::size_t) { ++counts->non_manifold_edges; }
  void non_manifold_vertex(std::size_t, std::size_t) { ++counts->non_manifold_vertices; }
  void duplicated_vertex(std::size_t, std::size_t) { ++counts->duplicated_vertices; }
  void polygon_orientation_reversed(std::size_t) { ++counts->reversed_polygons; }
};

// Why CGAL's OFF readers refuse `input`, which they do not say (their scanner is not verbose): the
// file is scanned again as they scan it, with CGAL's OFF scanner verbose, up to where it fails.
// Returns "" if it does not.
std::string off_problem(const std::string& input)
{
  std::ifstream in(input, std::ios::binary);
  std::string where, printed;
  std::size_t vertices = 0;
  call_capturing_output([&] {
    CGAL::File_scanner_OFF scanner(in, true);
    if(in.fail())
    {
      where = "no OFF header (OFF, COFF, NOFF, ..., then the numbers of vertices, faces and edges)";
      return false;
    }
    vertices = scanner.size_of_vertices();
    for(std::size_t i = 0; i < vertices; ++i)
    {
      double x = 0, y = 0, z = 0, w = 0;
      scanner.scan_vertex(x, y, z, w);
      if(scanner.has_normals())
        scanner.scan_normal(x, y, z);
      if(scanner.has_vcolors())
      {
        unsigned char r = 0, g = 0, b = 0;
        scanner.scan_color(r, g, b);
      }
      if(scanner.has_textures())
        scanner.scan_texture(x, y);
      if(!in.good())
      {
        where = "vertex " + std::to_string(i) + " (of " + std::to_string(vertices) + "): missing, or not numbers";
        return false;
      }
    }
    const std::size_t faces = scanner.size_of_facets();
    for(std::size_t i = 0; i < faces; ++i)
    {
      const std::string face = "face " + std::to_string(i) + " (of " + std::to_string(faces) + ")";
      std::size_t n = std::size_t(-1);
      scanner.scan_facet(n, i);
      if((!in.eof() && !in.good()) || n == std::size_t(-1))
      {
        where = face + ": missing, or its number of vertices cannot be read";
        return false;
      }
      for(std::size_t j = 0; j < n; ++j)
      {
        std::size_t index = 0;
        scanner.scan_facet_vertex_index(index, j + 1, i);
        if(!in)
        {
          where = face + ": its vertex " + std::to_string(j + 1) + " of " + std::to_string(n) + " is missing or not a vertex index";
          return false;
        }
      }
      if(scanner.has_fcolors())
      {
        unsigned char r = 0, g = 0, b = 0;
        scanner.scan_color(r, g, b);
      }
    }
    return true;
  }, printed);
  // The scanner names an index out of range: "... facet 0: vertex index 7: is out of range."
  const std::string said = "vertex index ";
  const std::size_t at = printed.find(said);
  if(at != std::string::npos && printed.find("out of range", at) != std::string::npos)
  {
    const std::size_t begin = at + said.size();
    const std::size_t end = printed.find_first_not_of("0123456789", begin);
    where = where.substr(0, where.find(':')) + ": vertex index " + printed.substr(begin, end - begin) +
            " is out of range (the " + count(vertices, "vertex is", "vertices are") + " numbered from 0)";
  }
  return where.empty() ? "" : input + ": not a valid OFF file: " + where;
}

// Reads `input` into `mesh`. If CGAL::IO::read_polygon_mesh() refuses it, reads it as a polygon
// soup, repairs and orients it and makes it a mesh, as CGAL's own examples (and
// CGAL::Polygon_mesh_processing::IO::read_polygon_mesh()) do; `repair` then says what was done.
// Returns why the file cannot be read, or "".
std::string read_input(const std::string& input, Mesh& mesh, std::string& repair)
{
  std::string printed;
  if(call_capturing_output([&] { return CGAL::IO::read_polygon_mesh(input, mesh, CGAL::parameters::verbose(true)); },
                           printed))
    return "";
  const std::string mesh_details = reader_details(printed);
  mesh.clear();
  std::vector<K::Point_3> points;
  std::vector<std::vector<std::size_t> > polygons;
  if(!call_capturing_output([&] { return CGAL::IO::read_polygon_soup(input, points, polygons, CGAL::parameters::verbose(true)); },
                            printed))
  {
    const std::string off = lower_case(fs::path(input).extension().string()) == ".off" ? off_problem(input) : "";
    if(!off.empty())
      return off;
    const std::string soup_details = reader_details(printed);
    return with_details(input + ": neither a polygon mesh nor a polygon soup in the format of its extension",
                        soup_details.empty() ? mesh_details : soup_details);
  }
  const std::size_t read_points = points.size(), read_polygons = polygons.size();
  PMP::repair_polygon_soup(points, polygons);
  const std::size_t removed_points = read_points - points.size(), removed_polygons = read_polygons - polygons.size();
  Soup_orientation_counts counts;
  PMP::orient_polygon_soup(points, polygons, CGAL::parameters::visitor(Soup_orientation_visitor(&counts)));
  if(!PMP::is_polygon_soup_a_polygon_mesh(polygons))
    return input + ": not a polygon mesh, and its " + count(read_polygons, "polygon", "polygons") +
           " cannot be made one by repairing and orienting them as a polygon soup";
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);

  std::vector<std::string> done;
  if(removed_points > 0 || removed_polygons > 0)
    done.push_back(count(removed_points, "point", "points") + " and " + count(removed_polygons, "polygon", "polygons") +
                   " removed (duplicate, degenerate or unused)");
  if(counts.non_manifold_vertices > 0)
    done.push_back(count(counts.non_manifold_vertices, "non-manifold vertex", "non-manifold vertices") + " duplicated");
  if(counts.non_manifold_edges > 0)
    done.push_back(count(counts.non_manifold_edges, "non-manifold edge", "non-manifold edges") + " cut apart");
  if(counts.duplicated_vertices > 0 && counts.non_manifold_vertices + counts.non_manifold_edges > 0)
    done.back() += " (" + count(counts.duplicated_vertices, "vertex", "vertices") + " added)";
  if(counts.reversed_polygons > 0)
    done.push_back(count(counts.reversed_polygons, "polygon", "polygons") + " reversed to orient them consistently");
  std::string list;
  for(const std::string& part : done)
    list += (list.empty() ? "" : ", ") + part;
  repair = with_details(input + ", which is not a valid polygon mesh as written", mesh_details) +
           ": read it as a polygon soup of " + count(read_points, "point", "points") + " and " +
           count(read_polygons, "polygon", "polygons") + ", then " + (list.empty() ? "nothing to change" : list);
  return "";
}

// Runs the method on `mesh` as `o` says. Without a parameter of the method on the command line,
// none is passed, so that the library's own defaults apply; with one, all are, the others with
// the defaults of --help. The test cli_help_defaults_are_the_library_defaults compares the two, so
// that these cannot drift from the library's. (Passing exactly the given parameters would make a
// type of named parameters, and an instantiation of the function, per subset.)
PMP::Developable_approximation_result approximate(Mesh& mesh, const Options& o)
{
  // With --deviation-ratio, the first run's iterations (at most 100, the default) come first.
  std::size_t first_run = 0;
  auto progress = [&o, &first_run](const PMP::Developable_approximation_iteration& it) {
    if(it.in_reference_run)
      first_run = it.iteration;
    if(!o.quiet)
      std::fprintf(stderr, "%siteration %zu/%lld  cone %.2f deg  max displacement %.3e  "
                   "neighbourhood %.0f faces  local %.3f s  global %.3f s\n",
                   it.in_reference_run ? "first run at the defaults: " : "", it.iteration,
                   it.in_reference_run ? 100 : (long long)(first_run) + o.iterations, it.cone_angle,
                   it.max_displacement, it.mean_neighborhood_size, it.local_step_seconds, it.global_step_seconds);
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
                        .maximum_deviation(o.max_deviation);
  auto with_radius = [&o, &mesh](const auto& parameters) {
    return o.radius_in_edges_given
             ? PMP::developable_approximation(mesh, parameters.neighborhood_radius_in_edge_lengths(o.radius_in_edges))
             : PMP::developable_approximation(mesh, parameters.neighborhood_radius(o.radius));
  };
  return o.deviation_ratio_given ? with_radius(method.maximum_deviation_ratio(o.deviation_ratio)) : with_radius(method);
}


// printf into a std::string.
#if defined(__GNUC__)
__attribute__((format(printf, 1, 2)))
#endif
std::string format(const char* pattern, ...)
{
  va_list arguments, copy;
  va_start(arguments, pattern);
  va_copy(copy, arguments);
  const int length = std::vsnprintf(nullptr, 0, pattern, copy);
  va_end(copy);
  std::string text(length > 0 ? std::size_t(length) : 0, '\0');
  if(length > 0)
    std::vsnprintf(&text[0], text.size() + 1, pattern, arguments);
  va_end(arguments);
  return text;
}

fs::path seams_path(const std::string& patches) { return fs::path(patches).replace_extension(".polylines.txt"); }

// The result cut into flat pieces (for --patches, --pieces and --pattern). Not copyable: the
// property maps refer to `mesh`.
struct Pieces
{
  Mesh mesh; // the result, with the properties below
  Mesh::Property_map<Mesh::Face_index, int> patch;
  Mesh::Property_map<Mesh::Edge_index, bool> seam;
  Mesh::Property_map<Mesh::Edge_index, double> fold; // degrees: > 0 mountain, < 0 valley, 0 none
  Mesh::Property_map<Mesh::Halfedge_index, K::Point_2> uv;
  PMP::Developable_patches_result flat;
  bool refined = false; // --refine or --merge
  PMP::Developable_refinement_result refinement;
  bool merged = false; // --merge
  std::size_t patches_before_merging = 0;
  std::size_t merging_runs = 0;
  std::size_t target = 0; // --target-pieces
  double refinement_seconds = 0;
  std::size_t laid_flat_by_arap = 0;
  double seconds = 0, area = 0;

  Pieces() = default;
  Pieces(const Pieces&) = delete;
  Pieces& operator=(const Pieces&) = delete;
};

// Segments and unfolds `result` into `pieces`, refined (--refine) within `deviation_bound` of
// `input` (no bound if not finite: the function's default). Returns why this failed, or "".
std::string cut_into_pieces(const Mesh& result, const Mesh& input, double deviation_bound, const Options& o,
                            Pieces& pieces)
{
  const auto start = std::chrono::steady_clock::now();
  pieces.mesh = result;
  Mesh& mesh = pieces.mesh;
  pieces.patch = mesh.add_property_map<Mesh::Face_index, int>("f:patch", 0).first;
  pieces.seam = mesh.add_property_map<Mesh::Edge_index, bool>("e:seam", false).first;
  // The sharp edges become seams here; the merging may glue pieces along them into folds.
  const auto with_sharp_edges = [&](const auto& np, const auto& call) {
    return o.sharp_edge_angle > 0 ? call(np.sharp_edge_angle(o.sharp_edge_angle)) : call(np);
  };
  const auto folds = PMP::parameters::fold_angle(o.fold_angle).allow_folds(!o.no_folds);
  const PMP::Developable_patches_result cut =
    with_sharp_edges(folds.maximum_edge_strain(o.max_strain), [&](const auto& np) {
      return PMP::segment_developable_patches(mesh, pieces.patch, pieces.seam, np);
    });
  if(!cut)
    return "cannot cut the result into pieces: " + cut.message;
  if(o.merge)
  {
    const auto refinement_start = std::chrono::steady_clock::now();
    auto np = folds.maximum_angle_defect(o.max_angle_defect).maximum_edge_strain(o.max_strain)
                .reference_point_map(input.points());
    // A target without a deviation bound lets the merging widen the bound from its default.
    const bool bounded = std::isfinite(deviation_bound) && deviation_bound > 0 && !(o.target_pieces > 0 && !o.deviation_given);
    auto merge = [&](const auto& with) {
      return bounded ? PMP::merge_developable_patches(mesh, pieces.patch, pieces.seam, with.maximum_deviation(deviation_bound))
                     : PMP::merge_developable_patches(mesh, pieces.patch, pieces.seam, with);
    };
    const PMP::Developable_merging_result merged =
      o.target_pieces > 0
        ? with_sharp_edges(np.target_number_of_patches(std::size_t(o.target_pieces)), merge)
        : with_sharp_edges(np, merge);
    if(!merged)
      return "cannot merge the pieces: " + merged.message;
    pieces.refinement = merged.refinement;
    pieces.refined = pieces.merged = true;
    pieces.patches_before_merging = merged.initial_number_of_patches;
    pieces.merging_runs = merged.number_of_runs;
    pieces.target = std::size_t((std::max)(0LL, o.target_pieces));
    pieces.refinement_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - refinement_start).count();
  }
  else if(o.refine)
  {
    const auto refinement_start = std::chrono::steady_clock::now();
    // The vertices of `result` are those of `input` (the flow keeps the connectivity).
    auto np = PMP::parameters::maximum_angle_defect(o.max_angle_defect).reference_point_map(input.points());
    auto refine = [&](const auto& with) {
      return std::isfinite(deviation_bound) && deviation_bound > 0
               ? PMP::refine_developable_patches(mesh, pieces.patch, with.maximum_deviation(deviation_bound))
               : PMP::refine_developable_patches(mesh, pieces.patch, with);
    };
    pieces.refinement = with_sharp_edges(np, refine);
    if(!pieces.refinement)
      return "cannot refine the pieces: " + pieces.refinement.message;
    pieces.refined = true;
    pieces.refinement_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - refinement_start).count();
  }
  pieces.uv = mesh.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv").first;
  pieces.fold = mesh.add_property_map<Mesh::Edge_index, double>("e:fold", 0.).first;
  pieces.flat = PMP::unfold_developable_patches(mesh, pieces.patch, pieces.uv,
                                                PMP::parameters::maximum_edge_strain(o.max_strain)
                                                  .edge_is_constrained_map(pieces.seam)
                                                  .fold_angle(o.fold_angle)
                                                  .edge_fold_angle_map(pieces.fold));
  if(!pieces.flat)
    return "cannot lay the pieces flat: " + pieces.flat.message;
  for(const auto& r : pieces.flat.patches)
    pieces.laid_flat_by_arap += r.method == PMP::Patch_unfolding_method::ARAP;
  pieces.area = PMP::area(mesh);
  pieces.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return "";
}

// Writes `mesh` to `file` (a temporary for the output `name`). Returns why this failed, or "".
std::string write_mesh(const fs::path& file, const Mesh& mesh, const std::string& name)
{
  std::string printed;
  if(!call_capturing_output([&] { return CGAL::IO::write_polygon_mesh(file.string(), mesh,
                                                                       CGAL::parameters::stream_precision(17).verbose(true)); },
                            printed))
    return with_details("cannot write " + name, one_line(printed));
  return "";
}

// --patches: the pieces' mesh with a patch id and a colour per face (PLY), and the seams as
// polylines. Returns why this failed, or "".
std::string write_patches(const fs::path& ply_file, const fs::path& polylines_file, Pieces& pieces, const Options& o)
{
  Mesh& mesh = pieces.mesh;
  auto color = mesh.add_property_map<Mesh::Face_index, CGAL::IO::Color>("f:color").first;
  for(Mesh::Face_index f : faces(mesh))
  {
    // A well-spread colour per id (golden-ratio hue steps).
    const double hue = std::fmod(0.618033988749895 * double(pieces.patch[f]), 1.) * 6;
    const int sector = int(hue);
    const double t = hue - sector;
    const unsigned char hi = 230, lo = 60, up = static_cast<unsigned char>(lo + (hi - lo) * t),
                        down = static_cast<unsigned char>(hi - (hi - lo) * t);
    const unsigned char rgb[6][3] = { { hi, up, lo }, { down, hi, lo }, { lo, hi, up },
                                      { lo, down, hi }, { up, lo, hi }, { hi, lo, down } };
    color[f] = CGAL::IO::Color(rgb[sector][0], rgb[sector][1], rgb[sector][2]);
  }
  std::ofstream ply(ply_file, std::ios::binary);
  if(!ply || !CGAL::IO::write_PLY(ply, mesh, CGAL::parameters::stream_precision(17)) || !ply.flush())
    return "cannot write " + o.patches;
  std::ofstream polylines(polylines_file);
  polylines.precision(17);
  for(Mesh::Edge_index e : edges(mesh))
    if(pieces.seam[e])
      polylines << "2 " << mesh.point(source(halfedge(e, mesh), mesh)) << " " << mesh.point(target(halfedge(e, mesh), mesh)) << "\n";
  if(!polylines.flush())
    return "cannot write " + seams_path(o.patches).string();
  return "";
}

// --pieces: the flat pieces as an OBJ file (a temporary for the output `name`), one group per
// piece, the flat positions as per-corner texture coordinates. Returns why this failed, or "".
std::string write_pieces(const fs::path& file, const Pieces& pieces, const std::string& name)
{
  const Mesh& mesh = pieces.mesh;
  std::ofstream obj(file);
  obj.precision(17);
  obj << "# " << pieces.flat.number_of_patches << " flat pieces: v = 3D position, vt = flat position (mesh units)\n";
  for(Mesh::Vertex_index v : vertices(mesh))
    obj << "v " << mesh.point(v) << "\n";
  std::vector<std::vector<Mesh::Face_index> > by_patch(pieces.flat.number_of_patches);
  for(Mesh::Face_index f : faces(mesh))
    by_patch[std::size_t(pieces.patch[f])].push_back(f);
  std::size_t corner = 0;
  for(std::size_t p = 0; p < by_patch.size(); ++p)
  {
    obj << "g piece_" << p << "\n";
    for(Mesh::Face_index f : by_patch[p])
    {
      for(Mesh::Halfedge_index h : halfedges_around_face(halfedge(f, mesh), mesh))
        obj << "vt " << pieces.uv[h].x() << " " << pieces.uv[h].y() << "\n";
      obj << "f";
      for(Mesh::Halfedge_index h : halfedges_around_face(halfedge(f, mesh), mesh))
        obj << " " << std::size_t(target(h, mesh)) + 1 << "/" << ++corner;
      obj << "\n";
    }
  }
  if(!obj.flush())
    return "cannot write " + name;
  return "";
}

// --pattern: the cut pattern of the pieces, placed (`placed`, for the report) and written to
// `file` (nesting the pieces on the sheets is part of it, and may fail: a piece larger than the sheet).
PMP::Cut_pattern_result write_pattern(const fs::path& file, const Pieces& pieces, const Options& o,
                                      PMP::Cut_pattern& placed)
{
  const double unit_in_mm = o.unit == "mm" ? 1. : o.unit == "cm" ? 10. : o.unit == "m" ? 1000. : 25.4;
  // --size: the pieces scaled (a copy: the other outputs keep the model's size), so that the
  // lengths, given in the scaled model's unit, apply as they are.
  const Mesh* mesh = &pieces.mesh;
  Mesh scaled;
  double factor = 1;
  if(o.size > 0)
  {
    scaled = pieces.mesh;
    const CGAL::Bbox_3 box = PMP::bbox(scaled);
    const double extent = (std::max)({ box.xmax() - box.xmin(), box.ymax() - box.ymin(), box.zmax() - box.zmin() });
    factor = o.size / extent;
    if(!(extent > 0) || !std::isfinite(factor))
      throw std::invalid_argument("--size: the model has no extent to scale");
    for(Mesh::Vertex_index v : scaled.vertices())
      scaled.point(v) = K::Point_3(factor * scaled.point(v).x(), factor * scaled.point(v).y(), factor * scaled.point(v).z());
    mesh = &scaled;
  }
  // The maps of the copy, found by name (add_property_map() finds an existing one, in CGAL 5 and 6).
  auto patch = pieces.patch;
  auto seam = pieces.seam;
  auto uv = pieces.uv;
  if(o.size > 0)
  {
    patch = scaled.add_property_map<Mesh::Face_index, int>("f:patch").first;
    seam = scaled.add_property_map<Mesh::Edge_index, bool>("e:seam").first;
    uv = scaled.add_property_map<Mesh::Halfedge_index, K::Point_2>("h:uv").first;
    for(Mesh::Halfedge_index h : scaled.halfedges())
      uv[h] = K::Point_2(factor * uv[h].x(), factor * uv[h].y());
  }
  double tab_width = 0;
  if(o.tabs)
    tab_width = o.tab_width > 0 ? o.tab_width
                : o.sheet_width > 0 ? 0.015 * (std::min)(o.sheet_width, o.sheet_height)
                                    : 0.01 * factor * std::sqrt(pieces.area);
  // The library's defaults where an option is not given: a parameter given as -1 is refused.
  const double spacing = o.spacing, margin = o.margin, text_height = o.text_height, tolerance = o.tolerance;
  auto np = PMP::parameters::length_unit_in_millimeters(unit_in_mm).sheet_width(o.sheet_width).sheet_height(o.sheet_height)
              .seam_allowance(o.allowance).glue_tab_width(tab_width).edge_is_constrained_map(seam)
              .fold_angle(o.fold_angle).maximum_edge_strain(o.max_strain);
  const PMP::Cut_pattern_pdf_page page = o.pdf_page == "a4"       ? PMP::Cut_pattern_pdf_page::A4
                                         : o.pdf_page == "letter" ? PMP::Cut_pattern_pdf_page::LETTER
                                                                  : PMP::Cut_pattern_pdf_page::SHEET;
  // The pattern made, then written: the report gives where each piece went.
  auto write = [&](const auto& parameters) {
    const PMP::Cut_pattern_result made = PMP::make_cut_pattern(*mesh, patch, uv, placed, parameters);
    return made ? PMP::write_cut_pattern(file.string(), placed, PMP::parameters::pdf_page(page)) : made;
  };
  auto with_tolerance = [&](const auto& parameters) {
    return tolerance >= 0 ? write(parameters.cut_line_tolerance(tolerance)) : write(parameters);
  };
  auto with_text = [&](const auto& parameters) {
    return text_height > 0 ? with_tolerance(parameters.minimum_text_height(text_height)) : with_tolerance(parameters);
  };
  auto with_margin = [&](const auto& parameters) {
    return margin >= 0 ? with_text(parameters.sheet_margin(margin)) : with_text(parameters);
  };
  return spacing >= 0 ? with_margin(np.piece_spacing(spacing)) : with_margin(np);
}

// What the run found: the summary on stdout and the report (--report) both say it.
struct Results
{
  std::string input;
  std::size_t vertices = 0, faces = 0;
  std::string repair; // what was repaired, if the input was read as a polygon soup
  double diagonal = 0, read_seconds = 0;
  PMP::Developable_approximation_result approximation;
  double deviation_bound = 0; // with --deviation-ratio: the bound it gave, in mesh units
  double seconds = 0;
  PMP::Angle_defect_statistics input_defects, output_defects;
  bool hausdorff = false; // measured (--hausdorff)
  PMP::Surface_deviation deviation;
  double hausdorff_seconds = 0;
  const Pieces* pieces = nullptr; // if cut into pieces
  double max_strain = 0;
  bool no_folds = false; // --no-folds
  bool has_pattern = false;
  PMP::Cut_pattern_result pattern;
  PMP::Cut_pattern placed_pattern; // every piece's placement
  double pattern_seconds = 0;
  bool has_assembly_map = false;
  PMP::Assembly_map_result assembly_map;
  double assembly_map_seconds = 0;
  bool has_picture = false;
  PMP::Developability_picture_result picture;
  double picture_seconds = 0;
  std::vector<fs::path> written;
};

double percent_of(double length, double diagonal) { return diagonal > 0 ? 100 * length / diagonal : 0; }

// The largest distance of a vertex of the output mesh from its input position: the flow's, or the
// refinement's where it moved the vertices again (--refine).
double largest_deviation(const Results& r)
{
  const double flow = r.approximation.max_deviation_in_mesh_units();
  return r.pieces != nullptr && r.pieces->refined ? r.pieces->refinement.max_deviation : flow;
}

std::string defects_line(const char* label, const PMP::Angle_defect_statistics& s)
{
  if(!s)
    return format("  %s angle defects not measured: %s: %s\n", label, PMP::to_string(s.status), s.message.c_str());
  return format("  %s |angle defect| over %zu interior vertices: developable fraction %.1f%%, mean %.3g, median %.3g, "
                "90%% %.3g, max %.3g, total %.4g rad\n",
                label, s.number_of_interior_vertices, 100 * s.developable_fraction, s.mean, s.median, s.percentile_90,
                s.max, s.total);
}

// The summary, for stdout.
std::string summary_text(const Results& r)
{
  const PMP::Developable_approximation_result& a = r.approximation;
  const double deviation = largest_deviation(r);
  std::string text =
    format("Done: %zu iterations in %.2f s (%.4f s per iteration), %s, final cone angle %.2f deg, "
           "largest displacement of the last iteration %.3e (mesh units)\n",
           a.number_of_iterations, r.seconds, a.number_of_iterations ? r.seconds / double(a.number_of_iterations) : 0.,
           a.converged ? "converged" : "not converged (iteration limit)", a.final_cone_angle,
           a.max_displacement_in_mesh_units());
  if(a.reference_run_iterations > 0)
  {
    const double first = a.reference_run_max_deviation / a.normalization_scale;
    text += format("  bound from the mesh: a first run at the defaults (%zu of the iterations) moved a vertex by up to "
                   "%.3e (%.3f%% of the diagonal); the run from its result kept every vertex within %.3e (%.3f%%)\n",
                   a.reference_run_iterations, first, percent_of(first, r.diagonal), r.deviation_bound,
                   percent_of(r.deviation_bound, r.diagonal));
  }
  text += format("  largest deviation from the input %.3e (mesh units, %.3f%% of the bounding-box diagonal): the "
                 "Hausdorff distance to the input is at most this%s\n",
                 deviation, percent_of(deviation, r.diagonal), r.hausdorff ? "" : " (--hausdorff measures it)");
  if(r.hausdorff && r.deviation)
    text += format("  Hausdorff distance to the input %.4g (%.3f%% of the bounding-box diagonal, within %.2g), "
                   "measured in %.2f s\n",
                   r.deviation.hausdorff_distance, r.deviation.hausdorff_percent(), r.deviation.error_bound,
                   r.hausdorff_seconds);
  else if(r.hausdorff)
    text += format("  Hausdorff distance to the input not measured: %s: %s\n", PMP::to_string(r.deviation.status),
                   r.deviation.message.c_str());
  text += defects_line("input ", r.input_defects);
  text += defects_line("output", r.output_defects);
  if(r.pieces != nullptr && r.pieces->refined)
  {
    const PMP::Developable_refinement_result& f = r.pieces->refinement;
    if(r.pieces->merged)
    {
      const Pieces& p = *r.pieces;
      const bool missed = p.target > 0 && p.flat.number_of_patches > p.target;
      text += format("Merging: %zu pieces into %zu (%zu run%s)%s\n", p.patches_before_merging, p.flat.number_of_patches,
                     p.merging_runs, p.merging_runs == 1 ? "" : "s, the deviation bound doubled",
                     missed ? format("; the target of %zu pieces is not reached: the bounds allow no more merges",
                                     p.target).c_str()
                            : "");
    }
    text += format("Refinement: %zu inner vertices, largest |angle defect| %.3g -> %.3g (bound %.3g), %zu above the "
                   "bound; largest deviation from the input %.3e (bound %.3e, %zu vertices at it); %zu steps in %.2f s\n",
                   f.number_of_inner_vertices, f.initial_max_inner_angle_defect, f.max_inner_angle_defect,
                   f.maximum_angle_defect, f.number_of_inner_vertices_above_bound, f.max_deviation, f.maximum_deviation,
                   f.number_of_vertices_at_deviation_bound, f.number_of_iterations, r.pieces->refinement_seconds);
  }
  if(r.pieces != nullptr)
  {
    const Pieces& p = *r.pieces;
    text += format("Pieces: %zu (%zu laid flat by ARAP, the others exactly) in %.2f s; seam length %.4g "
                   "(%.3g x sqrt(area)); edge strain max %.3g, rms %.3g (bound %.3g); area within the bound %.1f%%\n",
                   p.flat.number_of_patches, p.laid_flat_by_arap, p.seconds, p.flat.seam_length,
                   p.flat.seam_length / std::sqrt(p.area), p.flat.max_edge_strain, p.flat.rms_edge_strain, r.max_strain,
                   100 * p.flat.area_share_within_strain_bound);
    text += format("Folds: %zu edges (%zu mountain, %zu valley), length %.4g, largest %.1f deg (fold angle %.3g deg%s)\n",
                   p.flat.number_of_fold_edges, p.flat.number_of_mountain_fold_edges,
                   p.flat.number_of_fold_edges - p.flat.number_of_mountain_fold_edges, p.flat.fold_length,
                   p.flat.max_fold_angle, p.flat.fold_angle, r.no_folds ? ", sharper creases cut" : "");
  }
  if(r.has_pattern)
  {
    const PMP::Cut_pattern_result& w = r.pattern;
    const std::string pages = w.number_of_pages > 0 ? format(" (%zu PDF page(s))", w.number_of_pages) : "";
    text += format("Pattern: %zu pieces on %zu sheet(s) of %.4g x %.4g %s%s (at least %zu by area), material used "
                   "%.1f%% (full sheets %.1f%%), %zu seam marks, %zu tabs, %zu mountain and %zu valley fold lines, "
                   "sides of a seam within %.3g %s of the same length, texts >= %.3g %s (%zu moved with a leader, %zu crowded), "
                   "in %.2f s\n",
                   w.number_of_pieces, w.number_of_sheets, w.sheet_width, w.sheet_height, w.unit.c_str(), pages.c_str(),
                   w.sheets_lower_bound, 100 * w.material_utilisation, 100 * w.full_sheet_utilisation,
                   w.number_of_seam_marks, w.number_of_tabs, w.number_of_mountain_fold_lines,
                   w.number_of_valley_fold_lines, w.longest_mate_mismatch, w.unit.c_str(), w.smallest_text_height,
                   w.unit.c_str(), w.number_of_leaders,
                   w.number_of_crowded_marks, r.pattern_seconds);
  }
  if(r.has_assembly_map)
  {
    const PMP::Assembly_map_result& m = r.assembly_map;
    text += format("Assembly map: %zu pieces on %zu views, %zu numbered, %zu seen but without room for their number, "
                   "%zu hidden on every view; page %.0f x %.0f mm, in %.2f s\n",
                   m.number_of_pieces, m.views.size(), m.number_of_labelled_pieces,
                   m.visible_pieces_without_label.size(), m.hidden_pieces.size(), m.page_width, m.page_height,
                   r.assembly_map_seconds);
  }
  if(r.has_picture)
  {
    const PMP::Developability_picture_result& p = r.picture;
    text += format("Picture: %zu panels, %.0f x %.0f mm", p.panels.size(), p.width, p.height);
    if(p.pixel_width > 0)
      text += format(" (%zu x %zu pixels)", p.pixel_width, p.pixel_height);
    text += format(", shaded by |angle defect| up to %.3g degrees, in %.2f s\n", p.colour_scale_maximum * 180 / CGAL_PI,
                   r.picture_seconds);
  }
  for(const fs::path& file : r.written)
    text += "Wrote " + fs::absolute(file).string() + "\n";
  return text;
}

// A JSON number, or null where the figure is not finite (JSON has no infinity).
nlohmann::ordered_json number(double x) { return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(); }

nlohmann::ordered_json defects_json(const PMP::Angle_defect_statistics& s)
{
  nlohmann::ordered_json json = { { "status", PMP::to_string(s.status) } };
  if(!s)
  {
    json["message"] = s.message;
    return json;
  }
  json["interior_vertices"] = s.number_of_interior_vertices;
  json["developable_vertices"] = s.number_of_developable_vertices;
  json["developable_fraction"] = number(s.developable_fraction);
  json["mean"] = number(s.mean);
  json["median"] = number(s.median);
  json["percentile_90"] = number(s.percentile_90);
  json["max"] = number(s.max);
  json["total"] = number(s.total);
  return json;
}

// The report (--report): the figures of the summary, in JSON (nlohmann's, Debian nlohmann-json3-dev).
// Lengths in mesh units (the sheet size in the pattern's unit), angles in degrees (the cone angle)
// or radians (the angle defects), fractions from 0 to 1. File names that are not valid UTF-8 get
// U+FFFD where they are not.
std::string summary_json(const Results& r)
{
  const PMP::Developable_approximation_result& a = r.approximation;
  nlohmann::ordered_json input = { { "file", fs::absolute(r.input).string() },
                           { "vertices", r.vertices },
                           { "faces", r.faces },
                           { "repaired_as_polygon_soup", !r.repair.empty() } };
  if(!r.repair.empty())
    input["repair"] = r.repair;
  input["bounding_box_diagonal"] = number(r.diagonal);
  input["reading_seconds"] = number(r.read_seconds);

  const nlohmann::ordered_json approximation = {
    { "iterations", a.number_of_iterations },
    { "seconds", number(r.seconds) },
    { "seconds_per_iteration", number(a.number_of_iterations ? r.seconds / double(a.number_of_iterations) : 0.) },
    { "converged", a.converged },
    { "final_cone_angle", number(a.final_cone_angle) },
    { "max_displacement_last_iteration", number(a.max_displacement_in_mesh_units()) },
    { "max_deviation", number(a.max_deviation_in_mesh_units()) },
    { "max_deviation_percent_of_diagonal", number(percent_of(a.max_deviation_in_mesh_units(), r.diagonal)) },
    { "reference_run_iterations", a.reference_run_iterations },
    { "reference_run_max_deviation", number(a.reference_run_max_deviation / a.normalization_scale) }
  };

  nlohmann::ordered_json hausdorff = { { "measured", r.hausdorff && bool(r.deviation) },
                               { "at_most", number(largest_deviation(r)) } };
  if(r.hausdorff && r.deviation)
  {
    hausdorff["distance"] = number(r.deviation.hausdorff_distance);
    hausdorff["percent_of_diagonal"] = number(r.deviation.hausdorff_percent());
    hausdorff["error_bound"] = number(r.deviation.error_bound);
    hausdorff["reference_to_mesh"] = number(r.deviation.reference_to_mesh);
    hausdorff["mesh_to_reference"] = number(r.deviation.mesh_to_reference);
    hausdorff["seconds"] = number(r.hausdorff_seconds);
  }
  else if(r.hausdorff)
  {
    hausdorff["status"] = PMP::to_string(r.deviation.status);
    hausdorff["message"] = r.deviation.message;
  }

  nlohmann::ordered_json report = { { "program", "developable_approximation" },
                            { "input", input },
                            { "approximation", approximation },
                            { "hausdorff_distance", hausdorff },
                            { "angle_defects",
                              { { "input", defects_json(r.input_defects) }, { "output", defects_json(r.output_defects) } } } };
  report["pieces"] = nullptr;
  if(r.pieces != nullptr)
  {
    const Pieces& p = *r.pieces;
    report["pieces"] = { { "number", p.flat.number_of_patches },
                         { "laid_flat_by_arap", p.laid_flat_by_arap },
                         { "seconds", number(p.seconds) },
                         { "seam_length", number(p.flat.seam_length) },
                         { "seam_length_per_sqrt_area", number(p.flat.seam_length / std::sqrt(p.area)) },
                         { "max_edge_strain", number(p.flat.max_edge_strain) },
                         { "rms_edge_strain", number(p.flat.rms_edge_strain) },
                         { "strain_bound", number(r.max_strain) },
                         { "area_share_within_bound", number(p.flat.area_share_within_strain_bound) },
                         { "folds",
                           { { "edges", p.flat.number_of_fold_edges },
                             { "mountain", p.flat.number_of_mountain_fold_edges },
                             { "valley", p.flat.number_of_fold_edges - p.flat.number_of_mountain_fold_edges },
                             { "length", number(p.flat.fold_length) },
                             { "max_angle", number(p.flat.max_fold_angle) },
                             { "fold_angle", number(p.flat.fold_angle) },
                             { "allowed", !r.no_folds } } } };
    report["pieces"]["refinement"] = nullptr;
    if(p.refined)
    {
      const PMP::Developable_refinement_result& f = p.refinement;
      report["pieces"]["refinement"] = { { "inner_vertices", f.number_of_inner_vertices },
                                         { "initial_max_inner_angle_defect", number(f.initial_max_inner_angle_defect) },
                                         { "max_inner_angle_defect", number(f.max_inner_angle_defect) },
                                         { "angle_defect_bound", number(f.maximum_angle_defect) },
                                         { "inner_vertices_above_bound", f.number_of_inner_vertices_above_bound },
                                         { "max_deviation", number(f.max_deviation) },
                                         { "deviation_bound", number(f.maximum_deviation) },
                                         { "vertices_at_deviation_bound", f.number_of_vertices_at_deviation_bound },
                                         { "steps", f.number_of_iterations },
                                         { "merged_from", p.merged ? nlohmann::ordered_json(p.patches_before_merging) : nlohmann::ordered_json() },
                                         { "merging_runs", p.merged ? nlohmann::ordered_json(p.merging_runs) : nlohmann::ordered_json() },
                                         { "seconds", number(p.refinement_seconds) } };
    }
  }
  report["pattern"] = nullptr;
  if(r.has_pattern)
  {
    const PMP::Cut_pattern_result& w = r.pattern;
    report["pattern"] = { { "pieces", w.number_of_pieces },
                          { "sheets", w.number_of_sheets },
                          { "sheet_width", number(w.sheet_width) },
                          { "sheet_height", number(w.sheet_height) },
                          { "unit", w.unit },
                          { "sheets_lower_bound", w.sheets_lower_bound },
                          { "material_utilisation", number(w.material_utilisation) },
                          { "full_sheet_utilisation", number(w.full_sheet_utilisation) },
                          { "longest_mate_mismatch", number(w.longest_mate_mismatch) },
                          { "smallest_text_height", number(w.smallest_text_height) },
                          { "leaders", w.number_of_leaders },
                          { "crowded_marks", w.number_of_crowded_marks },
                          { "seam_marks", w.number_of_seam_marks },
                          { "tabs", w.number_of_tabs },
                          { "mountain_fold_lines", w.number_of_mountain_fold_lines },
                          { "valley_fold_lines", w.number_of_valley_fold_lines },
                          { "seconds", number(r.pattern_seconds) } };
    // Per piece: its number, and where and how it was placed (sheet = R(rotation) flat + translation).
    nlohmann::ordered_json placed = nlohmann::ordered_json::array();
    for(std::size_t k = 0; k < r.placed_pattern.pieces.size() && k < w.pieces.size(); ++k)
    {
      const PMP::Cut_pattern_piece& piece = r.placed_pattern.pieces[k];
      const PMP::Cut_pattern_piece_report& figures = w.pieces[k];
      placed.push_back({ { "patch", piece.patch },
                         { "number", piece.number },
                         { "sheet", piece.sheet },
                         { "rotation_degrees", number(piece.rotation * 180 / CGAL_PI) },
                         { "translation", { number(piece.translation[0]), number(piece.translation[1]) } },
                         { "cut_area", number(figures.cut_area) },
                         { "flat_area", number(figures.flat_area) },
                         { "outline_vertices", figures.outline_vertices },
                         { "outline_turns", number(figures.outline_turns) },
                         { "tabs", figures.number_of_tabs },
                         { "crowded_marks", piece.number_of_crowded_marks } });
    }
    report["pattern"]["pieces"] = placed;
  }
  report["picture"] = nullptr;
  if(r.has_picture)
  {
    const PMP::Developability_picture_result& p = r.picture;
    nlohmann::ordered_json panels = nlohmann::ordered_json::array();
    for(const PMP::Developability_picture_panel& panel : p.panels)
      panels.push_back({ { "title", panel.title },
                         { "interior_vertices", panel.number_of_interior_vertices },
                         { "developable_vertices", panel.number_of_developable_vertices },
                         { "pieces", panel.number_of_pieces },
                         { "drawn_polygons", panel.number_of_drawn_polygons } });
    report["picture"] = { { "panels", panels },
                          { "colour_scale_maximum", number(p.colour_scale_maximum) },
                          { "width_mm", number(p.width) },
                          { "height_mm", number(p.height) },
                          { "pixel_width", p.pixel_width },
                          { "pixel_height", p.pixel_height },
                          { "seconds", number(r.picture_seconds) } };
  }
  nlohmann::ordered_json written = nlohmann::ordered_json::array();
  for(const fs::path& file : r.written)
    written.push_back(fs::absolute(file).string());
  report["written"] = written;
  return report.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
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
      if(o.picture.empty())
#ifdef CGAL_DEVELOPABLE_APPROXIMATION_WITH_CAIRO
        o.picture = "elephant_picture.png";
#else
        o.picture = "elephant_picture.svg";
#endif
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
      std::cerr << ", taken as " << (given(vm, "unit") ? "1 " + o.unit : std::string("1 m"))
                << " tall; writing its pieces, a cut pattern and a picture";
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

  // The outputs, each to be written to a temporary file first (see Outputs), in the order the
  // summary lists them.
  Outputs outputs;
  const fs::path mesh_file = outputs.add(o.output);
  fs::path ply_file, polylines_file, obj_file, pattern_file, assembly_map_file, picture_file, report_file;
  if(!o.patches.empty())
  {
    ply_file = outputs.add(o.patches);
    polylines_file = outputs.add(seams_path(o.patches));
  }
  if(!o.pieces.empty())
    obj_file = outputs.add(o.pieces);
  if(!o.pattern.empty())
    pattern_file = outputs.add(o.pattern);
  if(!o.assembly_map.empty())
    assembly_map_file = outputs.add(o.assembly_map);
  if(!o.picture.empty())
    picture_file = outputs.add(o.picture);
  if(!o.report.empty())
    report_file = outputs.add(o.report);
  for(std::size_t i = 0; i < outputs.all().size(); ++i)
    for(std::size_t j = 0; j < i; ++j)
      if(fs::absolute(outputs.all()[i].target).lexically_normal() == fs::absolute(outputs.all()[j].target).lexically_normal())
        return fail(outputs.all()[i].target.string() + " is given for two outputs (try --help)", exit_usage);

  // All paths are checked before the mesh is read: a bad output must not be found after the run.
  // An output mesh of an unknown format is a bad command line, like a file of an option with the
  // wrong extension (checked after the input, whose extension the default output name takes).
  std::string problem = input_problem(o.input);
  if(!problem.empty())
    return fail(problem);
  std::error_code error;
  if(!fs::is_directory(o.output, error) && !has_known_format(o.output))
    return fail(o.output + ": cannot write this format: the extension must be one of " + format_list() + " (try --help)",
                exit_usage);
  for(const Outputs::File& file : outputs.all())
    if(problem.empty())
      problem = output_problem(file.target, file.temporary);
  if(!problem.empty())
    return fail(problem);

  Results r;
  r.input = o.input;
  r.max_strain = o.max_strain;
  r.no_folds = o.no_folds;
  const auto read_start = std::chrono::steady_clock::now();
  Mesh mesh;
  problem = read_input(o.input, mesh, r.repair);
  if(!problem.empty())
    return fail(problem);
  if(!r.repair.empty())
    std::cerr << "Repaired " << r.repair << "\n";
  r.vertices = num_vertices(mesh);
  r.faces = num_faces(mesh);
  r.diagonal = bounding_box_diagonal(mesh);
  r.read_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - read_start).count();
  std::cerr << "Read " << o.input << ": " << r.vertices << " vertices, " << r.faces << " faces\n";

  // The angle defects of the input are measured on the other core while the flow runs, whose
  // sequential parts leave it idle (one thread only with --threads 1).
  const Mesh original = mesh;
  const std::launch policy = o.threads == 1 ? std::launch::deferred : std::launch::async;
  std::future<PMP::Angle_defect_statistics> input_defects =
    std::async(policy, [&original] { return PMP::angle_defect_statistics(original); });

  const auto start = std::chrono::steady_clock::now();
  r.approximation = approximate(mesh, o);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if(o.deviation_ratio_given)
    r.deviation_bound = (std::min)(o.deviation_ratio * r.approximation.reference_run_max_deviation /
                                     r.approximation.normalization_scale,
                                   o.max_deviation);
  if(!r.approximation)
    return r.approximation.status == PMP::Developable_approximation_status::INVALID_PARAMETER
             ? fail(r.approximation.message + " (try --help)", exit_usage)
             : fail(o.input + ": " + PMP::to_string(r.approximation.status) + ": " + r.approximation.message);
  Pieces pieces;
  if(!o.patches.empty() || !o.pieces.empty() || !o.pattern.empty() || !o.assembly_map.empty() || o.refine || o.merge)
  {
    // --refine keeps every vertex within the flow's bound, or else within the flow's own largest
    // deviation, so that the refined mesh is no farther from the input than the flow's result.
    const double bound = std::isfinite(o.max_deviation) && !o.deviation_ratio_given
                           ? o.max_deviation
                           : r.approximation.max_deviation_in_mesh_units();
    problem = cut_into_pieces(mesh, original, bound, o, pieces);
    if(!problem.empty())
      return fail(problem);
    r.pieces = &pieces;
    if(pieces.refined)
      for(Mesh::Vertex_index v : vertices(mesh))
        mesh.point(v) = pieces.mesh.point(v);
  }
  // And those of the result while the outputs are computed and written (`mesh` no longer changes).
  std::future<PMP::Angle_defect_statistics> output_defects =
    std::async(policy, [&mesh] { return PMP::angle_defect_statistics(mesh); });

  // Everything is computed first (the Hausdorff distance if asked for, the pieces, the pattern,
  // which fails if a piece is larger than the sheet), then each output is written to its temporary
  // file, and all are renamed at the end: a failure on the way leaves no output.
  if(o.hausdorff)
  {
    const auto hausdorff_start = std::chrono::steady_clock::now();
    r.hausdorff = true;
    r.deviation = PMP::surface_deviation(original, mesh);
    r.hausdorff_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - hausdorff_start).count();
  }
  if(!o.pattern.empty())
  {
    const auto pattern_start = std::chrono::steady_clock::now();
    r.pattern = write_pattern(pattern_file, pieces, o, r.placed_pattern);
    r.pattern_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - pattern_start).count();
    if(!r.pattern)
    {
      std::string message = r.pattern.message; // about the temporary file: name the target
      for(std::size_t at = message.find(pattern_file.string()); at != std::string::npos;
          at = message.find(pattern_file.string(), at + o.pattern.size()))
        message.replace(at, pattern_file.string().size(), o.pattern);
      return fail("cannot write the cut pattern " + o.pattern + ": " + message);
    }
    r.has_pattern = true;
  }
  if(!o.assembly_map.empty())
  {
    const auto map_start = std::chrono::steady_clock::now();
    r.assembly_map = PMP::write_assembly_map(assembly_map_file.string(), pieces.mesh, pieces.patch,
                                             PMP::parameters::edge_is_constrained_map(pieces.seam));
    r.assembly_map_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - map_start).count();
    if(!r.assembly_map)
    {
      std::string message = r.assembly_map.message; // about the temporary file: name the target
      for(std::size_t at = message.find(assembly_map_file.string()); at != std::string::npos;
          at = message.find(assembly_map_file.string(), at + o.assembly_map.size()))
        message.replace(at, assembly_map_file.string().size(), o.assembly_map);
      return fail("cannot write the assembly map " + o.assembly_map + ": " + message);
    }
    r.has_assembly_map = true;
  }
  if(!o.picture.empty())
  {
    const auto picture_start = std::chrono::steady_clock::now();
    r.picture = r.pieces != nullptr
                  ? PMP::write_developability_picture(picture_file.string(), original, pieces.mesh, PMP::parameters::default_values(),
                                                      PMP::parameters::developable_approximation_parameters()
                                                        .face_patch_map(pieces.patch)
                                                        .edge_is_constrained_map(pieces.seam)
                                                        .edge_fold_angle_map(pieces.fold))
                  : PMP::write_developability_picture(picture_file.string(), original, mesh);
    r.picture_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - picture_start).count();
    if(!r.picture)
    {
      std::string message = r.picture.message; // about the temporary file: name the target
      for(std::size_t at = message.find(picture_file.string()); at != std::string::npos;
          at = message.find(picture_file.string(), at + o.picture.size()))
        message.replace(at, picture_file.string().size(), o.picture);
      return fail("cannot write the picture " + o.picture + ": " + message);
    }
    r.has_picture = true;
  }
  problem = write_mesh(mesh_file, mesh, o.output);
  if(problem.empty() && !o.patches.empty())
    problem = write_patches(ply_file, polylines_file, pieces, o);
  if(problem.empty() && !o.pieces.empty())
    problem = write_pieces(obj_file, pieces, o.pieces);
  if(!problem.empty())
    return fail(problem);
  r.input_defects = input_defects.get();
  r.output_defects = output_defects.get();
  for(const Outputs::File& file : outputs.all())
    r.written.push_back(file.target);
  if(!o.report.empty())
  {
    std::ofstream json(report_file);
    json << summary_json(r);
    if(!json.flush())
      return fail("cannot write " + o.report);
  }
  problem = outputs.commit();
  if(!problem.empty())
    return fail(problem);
  std::cout << summary_text(r) << std::flush;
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
