// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The last step of writing a DXF file with dxflib (dxf_writer.h): group codes and values turned
// into text, ours instead of dxflib's DL_WriterA, which prints integers through the program's C++
// locale, reals with 16 fixed decimals into a 256-byte buffer and flushes the file after every
// number. Ours prints in the classic locale the shortest decimals that read back as the same
// double, into memory, and mends what dxflib leaves out ($HANDSEED, the owners of the objects).

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_DXF_TEXT_WRITER_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_DXF_TEXT_WRITER_H

// dxflib's constructors name their parameters after the members they set.
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wshadow"
#endif
#include <dl_dxf.h>
#include <dl_writer_ascii.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <locale>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Cut_pattern {
namespace dxf_writer_impl {

// A DL_WriterA that writes into a string instead of its own std::ofstream (left unopened: the
// empty file name opens nothing). DL_Dxf calls these virtual functions for every group it writes.
class Dxf_text_writer : public DL_WriterA
{
public:
  Dxf_text_writer() : DL_WriterA("", DL_Codes::AC1015)
  {
    m_number.imbue(std::locale::classic());
    m_reread.imbue(std::locale::classic());
  }

  void dxfReal(int gc, double value) const override { put(gc, real_to_text(value)); }
  void dxfInt(int gc, int value) const override { put(gc, std::to_string(value)); }
  void dxfHex(int gc, int value) const override
  {
    char text[32];
    std::snprintf(text, sizeof(text), "%X", static_cast<unsigned int>(value));
    dxfString(gc, std::string(text));
  }
  void dxfString(int gc, const char* value) const override { dxfString(gc, std::string(value)); }
  void dxfString(int gc, const std::string& value) const override
  {
    if((gc == 5 || gc == 105) && m_previous_string == "$HANDSEED")
      m_handseed_position = m_text.size() + group_code_text(gc).size();
    else if(gc == 5 || gc == 105) // a handle
      m_largest_handle = (std::max)(m_largest_handle, std::strtoul(value.c_str(), nullptr, 16));
    put(gc, value);
    m_previous_string = value;
  }

  // dxflib writes $HANDSEED as FFFF before it knows how many handles it will give out; DXF wants
  // it above every handle in the file, so raise it if the file needed more. And it writes the
  // objects without their owners, which readers repair (ezdxf's auditor: 13 fixes per file).
  std::string finished_text() const
  {
    std::string text = with_object_owners(m_text);
    const unsigned long seed = (std::max)(getNextHandle(), m_largest_handle + 1);
    if(m_handseed_position != std::string::npos && seed > 0xFFFF)
    {
      const std::size_t end = text.find('\n', m_handseed_position);
      char seed_text[32];
      std::snprintf(seed_text, sizeof(seed_text), "%lX", seed);
      text.replace(m_handseed_position, end - m_handseed_position, seed_text);
    }
    return text;
  }

private:
  // Gives every object of the OBJECTS section its owner (group 330, right after its handle): the
  // dictionary that lists it (group 350), wherever in the section that dictionary is.
  static std::string with_object_owners(const std::string& text)
  {
    const std::string start = "  0\nSECTION\n  2\nOBJECTS\n";
    const std::size_t begin = text.find(start);
    if(begin == std::string::npos)
      return text;
    const std::size_t end = text.find("  0\nENDSEC\n", begin);
    if(end == std::string::npos)
      return text;
    std::vector<std::pair<std::string, std::string> > groups; // (code, value), as written
    for(std::size_t at = begin + start.size(); at < end;)
    {
      const std::size_t code_end = text.find('\n', at), value_end = text.find('\n', code_end + 1);
      groups.emplace_back(text.substr(at, code_end - at), text.substr(code_end + 1, value_end - code_end - 1));
      at = value_end + 1;
    }
    std::vector<std::pair<std::string, std::string> > owner_of; // (object, dictionary)
    std::string current;
    for(std::size_t i = 0; i < groups.size(); ++i)
    {
      const int code = std::atoi(groups[i].first.c_str());
      if(code == 5 && i > 0 && std::atoi(groups[i - 1].first.c_str()) == 0)
        current = groups[i].second;
      else if(code == 350)
        owner_of.emplace_back(groups[i].second, current);
    }
    std::string objects;
    for(std::size_t i = 0; i < groups.size(); ++i)
    {
      objects += groups[i].first + '\n' + groups[i].second + '\n';
      if(std::atoi(groups[i].first.c_str()) != 5 || i == 0 || std::atoi(groups[i - 1].first.c_str()) != 0)
        continue;
      const bool has_owner = i + 1 < groups.size() && std::atoi(groups[i + 1].first.c_str()) == 330;
      for(const auto& o : owner_of)
        if(!has_owner && o.first == groups[i].second)
        {
          objects += group_code_text(330) + o.second + '\n';
          break;
        }
    }
    return text.substr(0, begin + start.size()) + objects + text.substr(end);
  }

  // Group codes right-aligned in three columns, as dxflib and AutoCAD write them.
  static std::string group_code_text(int gc)
  {
    return (gc < 10 ? "  " : (gc < 100 ? " " : "")) + std::to_string(gc) + "\n";
  }

  void put(int gc, const std::string& value) const
  {
    m_text += group_code_text(gc);
    m_text += value;
    m_text += '\n';
    m_previous_string.clear();
  }

  // The shortest of 15 or 17 significant digits that reads back as `value` (17 always does),
  // with a decimal point so that every reader takes it for a real.
  std::string real_to_text(double value) const
  {
    std::string text;
    for(int digits : {15, 17})
    {
      m_number.str(std::string());
      m_number << std::setprecision(digits) << value;
      text = m_number.str();
      m_reread.clear();
      m_reread.str(text);
      double reread = 0;
      m_reread >> reread;
      if(reread == value)
        break;
    }
    if(text.find_first_of(".e") == std::string::npos)
      text += ".0";
    return text;
  }

  mutable std::string m_text;
  mutable std::string m_previous_string; // to find the value of $HANDSEED
  mutable std::size_t m_handseed_position = std::string::npos;
  mutable unsigned long m_largest_handle = 0;
  mutable std::ostringstream m_number;
  mutable std::istringstream m_reread;
};

} // namespace dxf_writer_impl
} // namespace Cut_pattern
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_CUT_PATTERN_DXF_TEXT_WRITER_H
