// Tests of write_cut_pattern() to PDF: the files are read back by poppler's programs (Debian:
// poppler-utils), not by our writer: pdfinfo for the pages and their sizes, pdftotext for the
// text, pdftoppm for the ink. The pieces are those of segment_developable_patches() and
// unfold_developable_patches() on generated meshes.
//
// Checked: a page per sheet at the sheet's size in points; a 100 mm square piece is 100 mm of ink
// (rendered at 10 pixels per mm); a fold is drawn in its layer's colour, dashed, and the other
// fold layer stays empty; the text of each page is the labels of its pieces; tiles of A4 and
// Letter: the page count is the sheets times the tiles each tile label names, the windows (the
// page less its margins) cover the sheet with the overlap and no tile too many, a piece's ink
// stays inside the window (clipped: nothing in the margins but the marks), the same edge of the
// sheet is printed at the same height on two tiles of one row, the paper is turned when that takes
// fewer tiles; refusals (a page larger than PDF readers open, too many tiles, a pdf_page out of
// range, an unwritable folder) with their status and no file, and an existing file replaced.
//
// Built a second time with CGAL_DEVELOPABLE_APPROXIMATION_TEST_WITHOUT_CAIRO, as a build without
// cairo: a .pdf is then refused with FORMAT_UNAVAILABLE, a message naming the Debian package, and
// no file.
//
// Usage: test_pdf_cut_pattern PDFINFO PDFTOTEXT PDFTOPPM

#ifdef CGAL_DEVELOPABLE_APPROXIMATION_TEST_WITHOUT_CAIRO
#undef CGAL_DEVELOPABLE_APPROXIMATION_WITH_CAIRO
#endif

#include "developable_test_meshes.h"
#include "developable_test_files.h"

#include <CGAL/Polygon_mesh_processing/segment_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/unfold_developable_patches.h>
#include <CGAL/Polygon_mesh_processing/write_cut_pattern.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

using developable_test::file_exists;
using developable_test::file_contents;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
namespace PMP = CGAL::Polygon_mesh_processing;
using developable_test::section;
using developable_test::exit_code;

std::string pdfinfo, pdftotext, pdftoppm;

struct Pieces
{
  Mesh mesh;
  Mesh::Property_map<Mesh::Face_index, int> patch;
  Mesh::Property_map<Mesh::Edge_index, bool> seam;
  Mesh::Property_map<Mesh::Halfedge_index, Kernel::Point_2> uv;
};

Pieces cut(const developable_test::Soup& soup, double strain)
{
  Pieces p;
  p.mesh = developable_test::to_surface_mesh<Point>(soup);
  p.patch = p.mesh.add_property_map<Mesh::Face_index, int>("f:patch", 0).first;
  p.seam = p.mesh.add_property_map<Mesh::Edge_index, bool>("e:seam", false).first;
  p.uv = p.mesh.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
  PMP::segment_developable_patches(p.mesh, p.patch, p.seam, PMP::parameters::maximum_edge_strain(strain));
  PMP::unfold_developable_patches(p.mesh, p.patch, p.uv,
                                  PMP::parameters::maximum_edge_strain(strain).edge_is_constrained_map(p.seam));
  return p;
}

#ifdef CGAL_DEVELOPABLE_APPROXIMATION_WITH_CAIRO

const double points_per_mm = 72 / 25.4;

// The standard output of `command`, or "" if it fails.
std::string output_of(const std::string& command, const std::string& file)
{
  const std::string out = file + ".out";
  std::remove(out.c_str());
  if(std::system((command + " > " + out).c_str()) != 0)
    return "";
  return file_contents(out);
}

// The pages of `file` and the size of each, in points, as pdfinfo reads them.
struct Page_sizes
{
  std::size_t pages = 0;
  std::vector<std::pair<double, double> > sizes;
};

Page_sizes page_sizes(const std::string& file)
{
  Page_sizes r;
  const std::string info = output_of(pdfinfo + " -f 1 -l 100000 " + file, file);
  std::smatch m;
  if(std::regex_search(info, m, std::regex("Pages: +([0-9]+)")))
    r.pages = std::stoul(m[1]);
  const std::regex size("Page +[0-9]+ size: +([0-9.]+) x ([0-9.]+) pts");
  for(auto it = std::sregex_iterator(info.begin(), info.end(), size); it != std::sregex_iterator(); ++it)
    r.sizes.emplace_back(std::stod((*it)[1]), std::stod((*it)[2]));
  return r;
}

// The words of the text of page `page` (from 1).
std::vector<std::string> words_of(const std::string& file, std::size_t page)
{
  const std::string range = " -f " + std::to_string(page) + " -l " + std::to_string(page);
  std::istringstream text(output_of(pdftotext + range + " " + file + " -", file));
  std::vector<std::string> words;
  for(std::string w; text >> w;)
    words.push_back(w);
  return words;
}

// A page rendered by pdftoppm at `dpi`, as RGB pixels.
struct Image
{
  std::size_t width = 0, height = 0;
  std::string rgb;
  int channel(std::size_t x, std::size_t y, int k) const
  {
    return int(static_cast<unsigned char>(rgb[3 * (y * width + x) + k]));
  }
  bool red(std::size_t x, std::size_t y) const // the CUT layer's colour, also antialiased
  {
    return channel(x, y, 0) > channel(x, y, 1) + 60 && std::abs(channel(x, y, 1) - channel(x, y, 2)) < 30;
  }
  // The MOUNTAIN layer's brown (160, 80, 0) and the VALLEY layer's green (0, 128, 64), at the
  // middle of their lines.
  bool brown(std::size_t x, std::size_t y) const
  {
    return channel(x, y, 0) > 120 && channel(x, y, 1) > 50 && channel(x, y, 1) < 130 && channel(x, y, 2) < 60;
  }
  bool green(std::size_t x, std::size_t y) const
  {
    return channel(x, y, 1) > channel(x, y, 0) + 50 && channel(x, y, 1) > channel(x, y, 2) + 30;
  }
  template <typename Colour>
  std::size_t count(Colour colour) const
  {
    std::size_t n = 0;
    for(std::size_t y = 0; y < height; ++y)
      for(std::size_t x = 0; x < width; ++x)
        n += (this->*colour)(x, y);
    return n;
  }
};

Image render(const std::string& file, std::size_t page, double dpi)
{
  Image image;
  const std::string stem = file + "-page" + std::to_string(page);
  const std::string command = pdftoppm + " -r " + std::to_string(dpi) + " -f " + std::to_string(page) + " -l " +
                              std::to_string(page) + " -singlefile " + file + " " + stem;
  if(std::system(command.c_str()) != 0)
    return image;
  std::istringstream ppm(file_contents(stem + ".ppm"));
  std::string magic;
  int depth = 0;
  ppm >> magic >> image.width >> image.height >> depth;
  ppm.get();
  image.rgb.resize(3 * image.width * image.height);
  ppm.read(&image.rgb[0], std::streamsize(image.rgb.size()));
  if(magic != "P6" || depth != 255 || !ppm)
    image = Image();
  std::remove((stem + ".ppm").c_str());
  return image;
}

// The box of the red pixels: x0, y0, x1, y1 (x1 < x0 if none).
std::array<long, 4> red_box(const Image& image)
{
  std::array<long, 4> box = { { long(image.width), long(image.height), -1, -1 } };
  for(std::size_t y = 0; y < image.height; ++y)
    for(std::size_t x = 0; x < image.width; ++x)
      if(image.red(x, y))
        box = { { (std::min)(box[0], long(x)), (std::min)(box[1], long(y)), (std::max)(box[2], long(x)),
                  (std::max)(box[3], long(y)) } };
  return box;
}

void test_a_page_per_sheet()
{
  section("a page per sheet, at the sheet's size");
  Pieces p = cut(developable_test::make_icosphere(3), 0.01);
  // The unit sphere as a ball 300 mm across, on 400 x 300 mm sheets.
  const PMP::Cut_pattern_result r = PMP::write_cut_pattern(
    "pdf_sphere.pdf", p.mesh, p.patch, p.uv,
    PMP::parameters::length_unit_in_millimeters(150).sheet_width(400. / 150).sheet_height(300. / 150).edge_is_constrained_map(p.seam));
  DA_CHECK_MSG(bool(r), "written: " + r.message);
  DA_CHECK_MSG(r.number_of_sheets >= 2 && r.number_of_pages == r.number_of_sheets,
               std::to_string(r.number_of_pieces) + " pieces on " + std::to_string(r.number_of_sheets) + " sheets, " +
                 std::to_string(r.number_of_pages) + " pages");
  const Page_sizes read = page_sizes("pdf_sphere.pdf");
  DA_CHECK_MSG(read.pages == r.number_of_sheets && read.sizes.size() == read.pages,
               "pdfinfo: " + std::to_string(read.pages) + " pages, " + std::to_string(read.sizes.size()) + " sizes");
  bool sized = !read.sizes.empty();
  for(const auto& s : read.sizes)
    sized = sized && std::abs(s.first - 400 * points_per_mm) < 0.01 && std::abs(s.second - 300 * points_per_mm) < 0.01;
  DA_CHECK_MSG(sized, "every page is 400 x 300 mm (" + std::to_string(400 * points_per_mm) + " x " +
                        std::to_string(300 * points_per_mm) + " pt)");
}

// The text of every page, in the order of the file's content (pdftotext -raw), is the labels of
// the pieces of its sheet, in the order of the pieces: every piece number and seam code, nothing
// lost. (Read in layout order, pdftotext splits text turned at other angles than quarter turns.)
// The pattern is made with the internal steps, to know the labels.
void test_labels_in_the_text()
{
  section("the text of each page is the labels of its pieces (pdftotext -raw)");
  namespace CP = PMP::internal::Cut_pattern;
  Pieces p = cut(developable_test::make_icosphere(3), 0.01);
  std::vector<CP::Flat_piece> pieces;
  PMP::Cut_pattern_result r;
  DA_CHECK(CP::extract_flat_pieces(p.mesh, p.patch, p.uv, p.seam, p.mesh.points(), Kernel(), 150., 30., pieces, r));
  CP::Pattern_options options;
  options.unit = "mm";
  options.sheet_width = 400;
  options.sheet_height = 300;
  options.piece_spacing = 2;
  CP::Pattern pattern;
  CP::Pdf_pages pages;
  std::string error;
  DA_CHECK(CP::assemble_pattern(pieces, options, pattern, r));
  DA_CHECK(CP::make_pdf_pages(400, 300, pattern.number_of_sheets, "mm", PMP::Cut_pattern_pdf_page::SHEET, pages, error));
  DA_CHECK_MSG(CP::write_pattern_pdf(pattern, pages, "pdf_labels.pdf", error), error);
  std::size_t labels = 0, matching = 0;
  for(std::size_t sheet = 0; sheet < pattern.number_of_sheets; ++sheet)
  {
    std::string expected, read;
    for(const CP::Pattern_piece& piece : pattern.pieces)
      if(piece.sheet == sheet)
        for(const CP::Pattern_text& label : piece.labels)
        {
          expected += label.text;
          ++labels;
        }
    const std::string page = std::to_string(sheet + 1);
    for(char c : output_of(pdftotext + " -raw -f " + page + " -l " + page + " pdf_labels.pdf -", "pdf_labels.pdf"))
      if(!std::isspace(static_cast<unsigned char>(c)) && c != '\f')
        read += c;
    matching += read == expected;
    if(read != expected)
      std::cout << "  page " << page << ": read \"" << read.substr(0, 200) << "\"\n  expected \"" << expected.substr(0, 200) << "\"\n";
  }
  DA_CHECK_MSG(matching == pattern.number_of_sheets && labels > 3 * pattern.pieces.size(),
               std::to_string(matching) + " of " + std::to_string(pattern.number_of_sheets) + " pages hold their " +
                 std::to_string(labels) + " labels");
}

void test_true_scale()
{
  section("true scale: a 100 mm square piece is 100 mm of ink");
  // The plane [-1, 1]^2 in units of 50 mm: one flat piece, 100 mm square, on a 150 mm sheet.
  Pieces p = cut(developable_test::make_plane(10), 0.01);
  const PMP::Cut_pattern_result r = PMP::write_cut_pattern(
    "pdf_square.pdf", p.mesh, p.patch, p.uv,
    PMP::parameters::length_unit_in_millimeters(50).sheet_width(3).sheet_height(3).edge_is_constrained_map(p.seam));
  DA_CHECK_MSG(bool(r) && r.number_of_pieces == 1 && r.number_of_pages == 1, "written: " + r.message);
  const Image image = render("pdf_square.pdf", 1, 254); // 10 pixels per mm
  DA_CHECK_EQ(image.width, std::size_t(1500));
  const std::array<long, 4> box = red_box(image);
  const double width_mm = double(box[2] - box[0] + 1) / 10, height_mm = double(box[3] - box[1] + 1) / 10;
  // The ink is the line's width (0.2 mm) wider than the square, a pixel either way for the edges.
  DA_CHECK_MSG(std::abs(width_mm - 100.2) <= 0.25 && std::abs(height_mm - 100.2) <= 0.25,
               "the cut line's ink is " + std::to_string(width_mm) + " x " + std::to_string(height_mm) + " mm");
}

// A roof (two planes meeting at 77 degrees) is one piece with one fold line: drawn in the colour
// of its layer, as long as the fold (100 mm) less its gaps, and the other fold layer is empty.
void test_fold_layer()
{
  section("a fold is drawn on its layer, in its colour and dashed");
  Pieces p = cut(developable_test::make_grid(10, 10, false, [](std::size_t i, std::size_t j) {
                   const double x = -1 + 0.2 * double(i);
                   return developable_test::Vec{ x, -1 + 0.2 * double(j), 0.8 * std::abs(x) };
                 }),
                 0.01);
  const PMP::Cut_pattern_result r = PMP::write_cut_pattern(
    "pdf_roof.pdf", p.mesh, p.patch, p.uv,
    PMP::parameters::length_unit_in_millimeters(50).sheet_width(4).sheet_height(4).edge_is_constrained_map(p.seam));
  const std::size_t mountains = r.number_of_mountain_fold_lines, valleys = r.number_of_valley_fold_lines;
  DA_CHECK_MSG(bool(r) && r.number_of_pieces == 1 && mountains + valleys == 1,
               "written: " + std::to_string(mountains) + " mountain and " + std::to_string(valleys) + " valley fold lines " + r.message);
  const Image image = render("pdf_roof.pdf", 1, 254); // 10 pixels per mm
  const std::size_t brown = image.count(&Image::brown), green = image.count(&Image::green);
  const std::size_t drawn = mountains == 1 ? brown : green, other = mountains == 1 ? green : brown;
  // Along 100 mm, a line 0.25 mm (2.5 pixels) wide covers 2500 pixels, and up to 4500 with its
  // antialiased fringe when the nesting turns it off the axes; dash-dot (5, 1.5, 1, 1.5 mm) and
  // dashed (3, 1.5) cover 67 % of it: at most 3000.
  DA_CHECK_MSG(drawn > 1000 && drawn < 3000 && other == 0,
               std::to_string(drawn) + " pixels of the fold's colour, " + std::to_string(other) + " of the other fold layer's");
}

// Tiles of `paper` (595 x 842 or 612 x 792 points) for one 400 x 400 mm sheet holding a 300 mm
// square: page count, tile labels, windows that cover the sheet, ink inside the windows.
void test_tiles(PMP::Cut_pattern_pdf_page paper, double short_side, double long_side, const std::string& file)
{
  section("tiles of " + file + ": labelled, covering the sheet, the ink clipped to the windows");
  Pieces p = cut(developable_test::make_plane(10), 0.01);
  const PMP::Cut_pattern_result r = PMP::write_cut_pattern(
    file, p.mesh, p.patch, p.uv,
    PMP::parameters::length_unit_in_millimeters(150).sheet_width(400. / 150).sheet_height(400. / 150).pdf_page(paper)
      .edge_is_constrained_map(p.seam));
  DA_CHECK_MSG(bool(r) && r.number_of_sheets == 1, "written: " + r.message);
  const Page_sizes read = page_sizes(file);
  DA_CHECK_MSG(read.pages == r.number_of_pages && read.pages > 1, "pdfinfo: " + std::to_string(read.pages) + " pages");
  bool paper_sized = !read.sizes.empty();
  for(const auto& s : read.sizes)
    paper_sized = paper_sized && std::abs((std::min)(s.first, s.second) - short_side) < 0.01 &&
                  std::abs((std::max)(s.first, s.second) - long_side) < 0.01 && s == read.sizes.front();
  DA_CHECK_MSG(paper_sized, "every page is " + std::to_string(short_side) + " x " + std::to_string(long_side) + " pt");
  // Each page names its tile; together they are every (row, column) once, in reading order.
  std::size_t rows = 0, columns = 0;
  std::set<std::pair<std::size_t, std::size_t> > seen;
  bool in_order = true;
  for(std::size_t page = 1; page <= read.pages; ++page)
  {
    std::string text;
    for(const std::string& w : words_of(file, page))
      text += w + " ";
    std::smatch m;
    if(!std::regex_search(text, m, std::regex("sheet 1 of 1, row ([0-9]+) of ([0-9]+), column ([0-9]+) of ([0-9]+)")))
      continue;
    const std::size_t row = std::stoul(m[1]), column = std::stoul(m[3]);
    rows = std::stoul(m[2]);
    columns = std::stoul(m[4]);
    in_order = in_order && page == (row - 1) * columns + column;
    seen.insert({ row, column });
  }
  DA_CHECK_MSG(seen.size() == read.pages && rows * columns == read.pages && in_order,
               "the tile labels name " + std::to_string(rows) + " rows x " + std::to_string(columns) + " columns, in order");
  // Windows: the page less 12 mm margins, overlapping by 10 mm, cover 400 mm, one fewer would not.
  const double window_w = read.sizes.front().first / points_per_mm - 24, window_h = read.sizes.front().second / points_per_mm - 24;
  auto covers = [](std::size_t n, double window) { return double(n) * (window - 10) + 10 >= 400 - 1e-9; };
  DA_CHECK_MSG(covers(columns, window_w) && covers(rows, window_h) && !covers(columns - 1, window_w) &&
                 !covers(rows - 1, window_h),
               "windows of " + std::to_string(window_w) + " x " + std::to_string(window_h) + " mm cover the sheet, no tile too many");
  // The cut line's ink, at 4 pixels per mm: inside the window (12 mm = 48 pixels of margin).
  bool clipped = true;
  std::size_t inked = 0;
  std::vector<long> top_edge;
  for(std::size_t page = 1; page <= read.pages; ++page)
  {
    const Image image = render(file, page, 101.6);
    const std::array<long, 4> box = red_box(image);
    if(box[2] < box[0])
      continue;
    ++inked;
    clipped = clipped && box[0] >= 47 && box[1] >= 47 && box[2] <= long(image.width) - 48 && box[3] <= long(image.height) - 48;
    if(page <= columns) // the first row: the square's top edge
    {
      long top = -1;
      for(std::size_t y = 0; y < image.height && top < 0; ++y)
        for(std::size_t x = std::size_t(box[0]); x <= std::size_t(box[2]) && top < 0; ++x)
          if(image.red(x, y) && x + 40 < image.width && image.red(x + 20, y) && image.red(x + 40, y))
            top = long(y);
      top_edge.push_back(top);
    }
  }
  DA_CHECK_MSG(inked >= 2, std::to_string(inked) + " tiles show part of the square");
  DA_CHECK_MSG(clipped, "no cut line is drawn in a margin");
  bool aligned = top_edge.size() >= 2;
  for(long y : top_edge)
    aligned = aligned && y >= 0 && std::abs(y - top_edge.front()) <= 1;
  DA_CHECK_MSG(aligned, "the square's top edge is at the same height on the " + std::to_string(top_edge.size()) +
                          " tiles of the first row that show it");
}

// A 500 x 180 mm sheet takes 3 portrait A4 tiles (windows of 186 x 273 mm) and 2 landscape ones
// (273 x 186 mm): the pages are landscape.
void test_tile_orientation()
{
  section("tiles in the orientation that needs fewer");
  Pieces p = cut(developable_test::make_plane(6), 0.01);
  const PMP::Cut_pattern_result r = PMP::write_cut_pattern(
    "pdf_landscape.pdf", p.mesh, p.patch, p.uv,
    PMP::parameters::length_unit_in_millimeters(50).sheet_width(10).sheet_height(3.6).pdf_page(PMP::Cut_pattern_pdf_page::A4));
  const Page_sizes read = page_sizes("pdf_landscape.pdf");
  DA_CHECK_MSG(bool(r) && r.number_of_pages == 2 && read.pages == 2 && read.sizes.size() == 2 &&
                 std::abs(read.sizes[0].first - 841.89) < 0.01 && std::abs(read.sizes[0].second - 595.276) < 0.01,
               std::to_string(read.pages) + " pages, the first " +
                 (read.sizes.empty() ? std::string("missing")
                                     : std::to_string(read.sizes[0].first) + " x " + std::to_string(read.sizes[0].second) + " pt"));
}

void test_refusals()
{
  section("refusals: a status, and no file");
  Pieces p = cut(developable_test::make_plane(6), 0.01);
  auto refused = [&](const std::string& file, const PMP::Cut_pattern_result& r, PMP::Cut_pattern_status status,
                     const std::string& what) {
    DA_CHECK_MSG(r.status == status && !r.message.empty() && !file_exists(file) && !file_exists(file + ".part"),
                 what + ": \"" + r.message + "\"");
  };
  std::remove("pdf_refused.pdf");
  // 6 m sheets: larger than the 5080 mm page of PDF readers, refused before the mesh is read (an
  // empty mesh would be EMPTY_MESH); on A4, 1e6 m: too many tiles.
  Mesh empty;
  refused("pdf_refused.pdf",
          PMP::write_cut_pattern("pdf_refused.pdf", empty, empty.add_property_map<Mesh::Face_index, int>("f:patch", 0).first,
                                 empty.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first,
                                 PMP::parameters::length_unit_in_millimeters(1000).sheet_width(6).sheet_height(6)),
          PMP::Cut_pattern_status::INVALID_PARAMETER, "a sheet larger than a PDF page can be, before the mesh is read");
  refused("pdf_refused.pdf",
          PMP::write_cut_pattern("pdf_refused.pdf", p.mesh, p.patch, p.uv,
                                 PMP::parameters::length_unit_in_millimeters(1000).sheet_width(1e3).sheet_height(1e3).pdf_page(PMP::Cut_pattern_pdf_page::A4)),
          PMP::Cut_pattern_status::INVALID_PARAMETER, "a sheet that takes too many tiles");
  refused("pdf_refused.pdf",
          PMP::write_cut_pattern("pdf_refused.pdf", p.mesh, p.patch, p.uv, PMP::parameters::pdf_page(PMP::Cut_pattern_pdf_page(7))),
          PMP::Cut_pattern_status::INVALID_PARAMETER, "a pdf_page out of range");
  refused("no_such_folder/pdf_refused.pdf", PMP::write_cut_pattern("no_such_folder/pdf_refused.pdf", p.mesh, p.patch, p.uv),
          PMP::Cut_pattern_status::WRITE_FAILED, "an unwritable path");
  {
    std::ofstream old("pdf_replaced.pdf");
    old << "an older file, not a pattern\n";
  }
  const PMP::Cut_pattern_result r = PMP::write_cut_pattern("pdf_replaced.pdf", p.mesh, p.patch, p.uv,
                                                           PMP::parameters::pdf_page(PMP::Cut_pattern_pdf_page::LETTER));
  DA_CHECK_MSG(bool(r) && file_contents("pdf_replaced.pdf").compare(0, 5, "%PDF-") == 0 && !file_exists("pdf_replaced.pdf.part"),
               "an existing file is replaced by the PDF: " + r.message);
}

#else // as a build without cairo

void test_without_cairo()
{
  section("without cairo: PDF is refused, FORMAT_UNAVAILABLE, no file");
  Pieces p = cut(developable_test::make_plane(6), 0.01);
  std::remove("pdf_unavailable.pdf");
  const PMP::Cut_pattern_result r = PMP::write_cut_pattern("pdf_unavailable.pdf", p.mesh, p.patch, p.uv);
  DA_CHECK_MSG(r.status == PMP::Cut_pattern_status::FORMAT_UNAVAILABLE && r.message.find("libcairo2-dev") != std::string::npos &&
                 !file_exists("pdf_unavailable.pdf") && !file_exists("pdf_unavailable.pdf.part"),
               "\"" + r.message + "\"");
}

#endif // CGAL_DEVELOPABLE_APPROXIMATION_WITH_CAIRO

} // namespace

int main(int argc, char* argv[])
{
  if(argc != 4)
  {
    std::cerr << "usage: test_pdf_cut_pattern PDFINFO PDFTOTEXT PDFTOPPM\n";
    return 2;
  }
  pdfinfo = argv[1];
  pdftotext = argv[2];
  pdftoppm = argv[3];
#ifdef CGAL_DEVELOPABLE_APPROXIMATION_WITH_CAIRO
  section("poppler's programs (Debian: poppler-utils)");
  bool found = true;
  for(const std::string& tool : { pdfinfo, pdftotext, pdftoppm })
    found = found && std::system((tool + " -v > pdf_tool_version.txt 2>&1").c_str()) == 0;
  DA_CHECK_MSG(found, pdfinfo + ", " + pdftotext + ", " + pdftoppm + " run (install poppler-utils)");
  if(!found)
    return exit_code();
  test_a_page_per_sheet();
  test_labels_in_the_text();
  test_true_scale();
  test_fold_layer();
  test_tiles(PMP::Cut_pattern_pdf_page::A4, 595.276, 841.89, "pdf_tiles_a4.pdf");
  test_tiles(PMP::Cut_pattern_pdf_page::LETTER, 612, 792, "pdf_tiles_letter.pdf");
  test_tile_orientation();
  test_refusals();
#else
  test_without_cairo();
#endif
  return exit_code();
}
