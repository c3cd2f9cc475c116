// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writes a cut pattern as an ASCII DXF file with dxflib (the DXF library of LibreCAD and QCAD),
// for cutting plotters, laser cutters and CAD programs. Six layers, each of its own colour:
//   CUT   each piece's cut line as one closed LWPOLYLINE (red);
//   FOLD  each score line of a tab or allowance as an open LWPOLYLINE, dashed (blue);
//   MOUNTAIN, VALLEY the folds inside the pieces, one open LWPOLYLINE per crease, dash-dot
//         (magenta) and dashed (cyan) as the papercraft conventions draw them;
//   LABEL each label as a TEXT centred on its position (green);
//   SHEET each sheet as a closed rectangle (grey), sheet k at x = k (sheet_width + sheet_gap).
// The header sets $INSUNITS and $MEASUREMENT from the pattern's unit, so that a program opening
// the file draws it at its real size.
//
// Why so:
// - DXF R2000 (AC1015), not R12: it is the newest version dxflib writes, the first with a
//   standard $INSUNITS and with LWPOLYLINE, one entity per outline with a "closed" flag (R12 only
//   has POLYLINE + VERTEX + SEQEND, three entity types per outline), and every CAD program and
//   cutter driver of the last twenty years reads it.
// - dxflib lays out the sections, tables, handles and entities; only the last step, turning group
//   codes and values into text, is ours (Dxf_text_writer): dxflib's own DL_WriterA prints
//   integers through the program's C++ locale, reals with 16 fixed decimals into a 256-byte buffer
//   (a value above 1e238 overflows it) and flushes the file after every number. Ours prints in
//   the classic locale the shortest decimals that read back as the same double, into memory.
// - The whole file is built in memory and committed at once (Developable_common/file_commit.h):
//   a reader never sees half a file, and a failure leaves none behind. Everything is validated
//   before the file is created, so invalid input creates no file either.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_DXF_WRITER_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_DXF_WRITER_H

#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/cut_pattern_data.h>
#include <CGAL/Polygon_mesh_processing/internal/Cut_pattern/dxf_text_writer.h>
#include <CGAL/Polygon_mesh_processing/internal/Developable_common/file_commit.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iomanip>
#include <limits>
#include <locale>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Cut_pattern {

namespace dxf_writer_impl {

// A piece of the output, in file coordinates, checked before anything is written.
struct Dxf_text
{
  double x, y, height, angle;
  std::string text;
};

inline bool is_finite_point(const Point_2d& p)
{
  return std::isfinite(p[0]) && std::isfinite(p[1]);
}

// DXF TEXT holds one line in the file's code page: escape every non-ASCII character as \U+XXXX
// (as AutoCAD does before R2007; four hex digits, so only the Basic Multilingual Plane) and
// refuse control characters and broken UTF-8.
inline bool dxf_text_string(const std::string& utf8, std::string& out)
{
  out.clear();
  for(std::size_t i = 0; i < utf8.size();)
  {
    const unsigned char c = static_cast<unsigned char>(utf8[i]);
    if(c < 0x80)
    {
      if(c < 0x20 || c == 0x7F)
        return false;
      out += static_cast<char>(c);
      ++i;
      continue;
    }
    std::size_t length = 0;
    if(c >= 0xC2 && c <= 0xDF)
      length = 2;
    else if(c >= 0xE0 && c <= 0xEF)
      length = 3;
    else
      return false; // a continuation byte, an overlong form or beyond the BMP
    if(i + length > utf8.size())
      return false;
    unsigned long code = c & (length == 2 ? 0x1Fu : 0x0Fu);
    for(std::size_t k = 1; k < length; ++k)
    {
      const unsigned char d = static_cast<unsigned char>(utf8[i + k]);
      if((d & 0xC0) != 0x80)
        return false;
      code = (code << 6) | (d & 0x3Fu);
    }
    if((length == 3 && code < 0x800) || (code >= 0xD800 && code <= 0xDFFF))
      return false;
    char escaped[16];
    std::snprintf(escaped, sizeof(escaped), "\\U+%04lX", code);
    out += escaped;
    i += length;
  }
  return true;
}

// The drawing in file coordinates, checked before anything is written: each piece moved onto its
// sheet, and the extent of everything.
struct Dxf_drawing
{
  int insunits = 0, measurement = 1; // $INSUNITS code, $MEASUREMENT (0 imperial, 1 metric)
  double millimetre = 1;             // in the file's unit: the fold dashes are a few mm long
  std::vector<Polyline_2d> cut_lines, fold_lines, mountain_folds, valley_folds, leaders;
  std::vector<Dxf_text> texts;
  double x_min = 0, y_min = 0, x_max = 0, y_max = 0;
  bool has_extent = false;

  void extend(double x, double y)
  {
    x_min = has_extent ? (std::min)(x_min, x) : x;
    x_max = has_extent ? (std::max)(x_max, x) : x;
    y_min = has_extent ? (std::min)(y_min, y) : y;
    y_max = has_extent ? (std::max)(y_max, y) : y;
    has_extent = true;
  }
  // Appends `line` moved by dx; false if a moved coordinate is not finite (then either the
  // coordinate was not, or the shift overflowed).
  bool add(const Polyline_2d& line, double dx, std::vector<Polyline_2d>& lines)
  {
    lines.emplace_back();
    for(const Point_2d& p : line)
    {
      const Point_2d q = { { p[0] + dx, p[1] } };
      if(!is_finite_point(q))
        return false;
      lines.back().push_back(q);
      extend(q[0], q[1]);
    }
    return true;
  }
};

inline double sheet_x(const Pattern& pattern, std::size_t k)
{
  return static_cast<double>(k) * (pattern.sheet_width + sheet_gap(pattern));
}

// The unit's codes; false if the unit is none of mm, cm, m, in.
inline bool set_unit(const std::string& unit, Dxf_drawing& drawing)
{
  if(unit == "mm")
    drawing.insunits = 4, drawing.millimetre = 1;
  else if(unit == "cm")
    drawing.insunits = 5, drawing.millimetre = 0.1;
  else if(unit == "m")
    drawing.insunits = 6, drawing.millimetre = 0.001;
  else if(unit == "in")
    drawing.insunits = 1, drawing.measurement = 0, drawing.millimetre = 1 / 25.4;
  else
    return false;
  return true;
}

// One piece on its sheet; returns "" or what is wrong with it.
inline std::string add_piece(const Pattern& pattern, std::size_t i, Dxf_drawing& drawing)
{
  const Pattern_piece& piece = pattern.pieces[i];
  const std::string name = "piece " + std::to_string(i) + " (patch " + std::to_string(piece.patch) + ")";
  if(piece.sheet >= pattern.number_of_sheets)
    return name + " is on sheet " + std::to_string(piece.sheet) + " of " + std::to_string(pattern.number_of_sheets);
  const double dx = sheet_x(pattern, piece.sheet);
  if(piece.cut_line.size() < 3)
    return name + " has a cut line of fewer than 3 vertices";
  if(!drawing.add(piece.cut_line, dx, drawing.cut_lines))
    return name + " has a cut line coordinate that is not finite";
  const std::pair<const std::vector<Polyline_2d>*, std::vector<Polyline_2d>*> kinds[] = {
    { &piece.fold_lines, &drawing.fold_lines },
    { &piece.mountain_folds, &drawing.mountain_folds },
    { &piece.valley_folds, &drawing.valley_folds },
    { &piece.leaders, &drawing.leaders }
  };
  for(const auto& kind : kinds)
    for(const Polyline_2d& fold : *kind.first)
    {
      if(fold.size() < 2)
        return name + " has a fold line of fewer than 2 vertices";
      if(!drawing.add(fold, dx, *kind.second))
        return name + " has a fold line coordinate that is not finite";
    }
  for(const Pattern_text& label : piece.labels)
  {
    if(label.text.empty())
      continue; // nothing to draw
    Dxf_text text;
    text.x = label.position[0] + dx;
    text.y = label.position[1];
    text.height = label.height;
    text.angle = label.angle;
    if(!(std::isfinite(text.x) && std::isfinite(text.y) && std::isfinite(text.angle) && std::isfinite(text.height) &&
         text.height > 0))
      return name + " has a label '" + label.text +
             "' whose position, angle or height is not finite (or the height not positive)";
    if(!dxf_text_string(label.text, text.text))
      return name + " has a label that is not one line of UTF-8 text in the Basic Multilingual Plane";
    drawing.extend(text.x, text.y);
    drawing.texts.push_back(text);
  }
  return "";
}

// Validates the pattern and computes the file coordinates; returns "" or what is wrong.
inline std::string prepare_drawing(const Pattern& pattern, Dxf_drawing& drawing)
{
  if(!set_unit(pattern.unit, drawing))
    return "the unit '" + pattern.unit + "' is none of mm, cm, m, in";
  const double w = pattern.sheet_width, h = pattern.sheet_height, gap = sheet_gap(pattern);
  if(pattern.number_of_sheets > 0 || !pattern.pieces.empty())
  {
    if(!(std::isfinite(w) && w > 0 && std::isfinite(h) && h > 0))
      return "the sheet size is not finite and positive";
    if(!(std::isfinite(gap) && gap >= 0))
      return "the sheet gap is not finite and nonnegative";
  }
  if(pattern.number_of_sheets > 0)
  {
    if(!std::isfinite(sheet_x(pattern, pattern.number_of_sheets - 1) + w))
      return "the sheets reach beyond the largest coordinate";
    drawing.extend(0, 0);
    drawing.extend(sheet_x(pattern, pattern.number_of_sheets - 1) + w, h);
  }
  for(std::size_t i = 0; i < pattern.pieces.size(); ++i)
  {
    const std::string problem = add_piece(pattern, i, drawing);
    if(!problem.empty())
      return problem;
  }
  return "";
}

// HEADER: the version's variables, the unit, and the extent (a viewer opens zoomed on it).
inline void write_header(DL_Dxf& dxf, Dxf_text_writer& dw, const Dxf_drawing& drawing)
{
  dxf.writeHeader(dw);
  dw.dxfString(9, "$INSUNITS");
  dw.dxfInt(70, drawing.insunits);
  dw.dxfString(9, "$MEASUREMENT");
  dw.dxfInt(70, drawing.measurement);
  if(drawing.has_extent)
  {
    dw.dxfString(9, "$EXTMIN");
    dw.coord(10, drawing.x_min, drawing.y_min);
    dw.dxfString(9, "$EXTMAX");
    dw.coord(10, drawing.x_max, drawing.y_max);
  }
  dw.sectionEnd();
}

// TABLES, in the order and with the entries DXF R2000 requires.
inline void write_tables(DL_Dxf& dxf, Dxf_text_writer& dw, double millimetre)
{
  dw.sectionTables();
  dxf.writeVPort(dw);
  double dashes[2] = { 4 * millimetre, -2 * millimetre }; // a dash, then a gap
  double dash_dot[4] = { 6 * millimetre, -2 * millimetre, 0., -2 * millimetre }; // a dash, a gap, a dot, a gap
  dw.tableLinetypes(5);
  dxf.writeLinetype(dw, DL_LinetypeData("BYBLOCK", "BYBLOCK", 0, 0, 0.0));
  dxf.writeLinetype(dw, DL_LinetypeData("BYLAYER", "BYLAYER", 0, 0, 0.0));
  dxf.writeLinetype(dw, DL_LinetypeData("CONTINUOUS", "Continuous", 0, 0, 0.0));
  dxf.writeLinetype(dw, DL_LinetypeData("DASHED", "Dashed __ __ __", 0, 2, 6 * millimetre, dashes));
  dxf.writeLinetype(dw, DL_LinetypeData("DASHDOT", "Dash dot __ . __ . __", 0, 4, 10 * millimetre, dash_dot));
  dw.tableEnd();

  struct Layer
  {
    const char* name;
    int colour;
    const char* linetype;
  };
  const Layer layers[] = { { "0", DL_Codes::white, "CONTINUOUS" },
                           { "CUT", DL_Codes::red, "CONTINUOUS" },
                           { "FOLD", DL_Codes::blue, "DASHED" },
                           { "MOUNTAIN", DL_Codes::magenta, "DASHDOT" },
                           { "VALLEY", DL_Codes::cyan, "DASHED" },
                           { "LABEL", DL_Codes::green, "CONTINUOUS" },
                           { "SHEET", DL_Codes::gray, "CONTINUOUS" } };
  dw.tableLayers(static_cast<int>(sizeof(layers) / sizeof(layers[0])));
  for(const Layer& layer : layers)
    dxf.writeLayer(dw, DL_LayerData(layer.name, 0), DL_Attributes("", layer.colour, -3, layer.linetype, 1.0));
  dw.tableEnd();

  // Fixed height 0: each TEXT's own height applies.
  dw.tableStyle(1);
  dxf.writeStyle(dw, DL_StyleData("Standard", 0, 0.0, 1.0, 0.0, 0, 2.5, "txt", ""));
  dw.tableEnd();
  dxf.writeView(dw);
  dxf.writeUcs(dw);
  dw.tableAppid(1);
  dxf.writeAppid(dw, "ACAD");
  dw.tableEnd();
  dxf.writeDimStyle(dw, 1, 1, 1, 1, 1);
  dxf.writeBlockRecord(dw);
  dw.tableEnd();
  dw.sectionEnd();
}

// BLOCKS: the model and paper spaces every R2000 file has.
inline void write_blocks(DL_Dxf& dxf, Dxf_text_writer& dw)
{
  dw.sectionBlocks();
  for(const char* block : { "*Model_Space", "*Paper_Space", "*Paper_Space0" })
  {
    dxf.writeBlock(dw, DL_BlockData(block, 0, 0.0, 0.0, 0.0));
    dxf.writeEndBlock(dw, block);
  }
  dw.sectionEnd();
}

// ENTITIES: colour, line type and line weight follow the layer.
inline void write_entities(DL_Dxf& dxf, Dxf_text_writer& dw, const Pattern& pattern, const Dxf_drawing& drawing)
{
  dw.sectionEntities();
  auto polyline = [&](const Polyline_2d& line, const char* layer, int flags) {
    dxf.writePolyline(dw, DL_PolylineData(static_cast<int>(line.size()), 0, 0, flags),
                      DL_Attributes(layer, DL_Codes::bylayer, -1, "BYLAYER", 1.0));
    for(const Point_2d& p : line)
      dxf.writeVertex(dw, DL_VertexData(p[0], p[1]));
    dxf.writePolylineEnd(dw);
  };
  const int closed = 1, continuous_linetype = 128; // LWPOLYLINE flags
  const double w = pattern.sheet_width, h = pattern.sheet_height;
  for(std::size_t k = 0; k < pattern.number_of_sheets; ++k)
  {
    const double x0 = sheet_x(pattern, k);
    polyline({ { { x0, 0 } }, { { x0 + w, 0 } }, { { x0 + w, h } }, { { x0, h } } }, "SHEET", closed);
  }
  for(const Polyline_2d& line : drawing.cut_lines)
    polyline(line, "CUT", closed);
  // The dash pattern runs on across the vertices of a fold line drawn in many short segments.
  for(const Polyline_2d& line : drawing.fold_lines)
    polyline(line, "FOLD", continuous_linetype);
  for(const Polyline_2d& line : drawing.mountain_folds)
    polyline(line, "MOUNTAIN", continuous_linetype);
  for(const Polyline_2d& line : drawing.valley_folds)
    polyline(line, "VALLEY", continuous_linetype);
  for(const Polyline_2d& line : drawing.leaders)
    polyline(line, "LABEL", 0);
  // Horizontal alignment 1 (centre) and vertical 2 (middle): the alignment point, which then
  // places the text, is the centre of the text. dxflib takes the angle in radians.
  for(const Dxf_text& text : drawing.texts)
    dxf.writeText(dw,
                  DL_TextData(text.x, text.y, 0, text.x, text.y, 0, text.height, 1.0, 0, 1, 2, text.text, "Standard",
                              text.angle),
                  DL_Attributes("LABEL", DL_Codes::bylayer, -1, "BYLAYER", 1.0));
  dw.sectionEnd();
}

} // namespace dxf_writer_impl

// Writes `pattern` as a DXF file (AutoCAD 2000 / AC1015, see above) to `filename`.
// Returns false and sets `error` (a sentence naming the file) when the file cannot be written; then
// no file is left behind.
inline bool write_pattern_dxf(const Pattern& pattern, const std::string& filename, std::string& error)
{
  using namespace dxf_writer_impl;
  Dxf_drawing drawing;
  const std::string problem = prepare_drawing(pattern, drawing);
  if(!problem.empty())
  {
    error = "cannot write the DXF file '" + filename + "': " + problem;
    return false;
  }
  DL_Dxf dxf;
  if(dxf.getVersion() != DL_Codes::AC1015) // DL_Dxf writes the entities of its own version
  {
    error = "cannot write the DXF file '" + filename + "': dxflib does not default to DXF R2000";
    return false;
  }
  Dxf_text_writer dw;
  write_header(dxf, dw, drawing);
  write_tables(dxf, dw, drawing.millimetre);
  write_blocks(dxf, dw);
  write_entities(dxf, dw, pattern, drawing);
  dxf.writeObjects(dw);
  dxf.writeObjectsEnd(dw);
  dw.dxfEOF();
  return Developable_common::commit_file(filename, dw.finished_text(), error);
}

} // namespace Cut_pattern
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_DXF_WRITER_H
