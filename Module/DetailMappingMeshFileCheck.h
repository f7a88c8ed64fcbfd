// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Checks of mesh files before VTK 9.1's readers see them: those readers trust what the
// file says, and fuzzing (Testing/Fuzz/FuzzMeshToWarp) found files that crash them. Each
// check returns an empty string when the file is sound, else a one-line reason.
//  - CheckPLYFile: vtkPLYReader, the header and (for ASCII files) the body. A property of an
//  unknown type ("property floa\xa7 x")
//    leaves a property with no type, and vtkPLY::find_element then reads unset memory
//    (SIGSEGV), and so does a NUL byte in an element's name. The header must be well
//    formed printable text: the magic line, one format line (version 1.0), elements with
//    counts (one of them "vertex", with x, y and z), properties of known types after an
//    element, end_header; a "face" element needs "vertex_indices" (or "vertex_index"),
//    without which the reader fills a list it never allocated (SIGSEGV).
//  - CheckOBJIndices: vtkOBJReader. A face corner "1/1/1" in a file with no "vn" line
//    makes it read normal 1 of an empty array (SIGSEGV). Every index of a face, line or
//    point element must name a vertex, texture coordinate or normal the file has.
#ifndef DetailMappingMeshFileCheck_h
#define DetailMappingMeshFileCheck_h

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace detailmapping
{
namespace detail
{
// True when `line` is printable ASCII (tabs and a carriage return allowed): vtkPLY's
// C parser cuts a word at a NUL and splits others with isspace on signed chars.
inline bool IsText(const std::string& line)
{
  return std::none_of(line.begin(), line.end(),
    [](char c)
    {
      const auto u = static_cast<unsigned char>(c);
      return (u < 0x20 && c != '\t' && c != '\r') || u >= 0x7f;
    });
}

// The body of an ASCII PLY file: one line per element instance with a word for every
// scalar property and, for a list, its length and that many words. vtkPLY's
// ascii_get_element reads past the words of a short line (strtod on a null pointer).
inline std::string CheckPLYASCIIBody(
  std::istream& in, const std::vector<std::pair<long long, std::vector<bool>>>& layout)
{
  std::string line;
  for (size_t e = 0; e < layout.size(); ++e)
  {
    for (long long i = 0; i < layout[e].first; ++i)
    {
      if (!std::getline(in, line))
      {
        return "the PLY file ends before element " + std::to_string(e) + "'s instance " +
          std::to_string(i);
      }
      if (!IsText(line))
      {
        return "a byte that is not printable text in the PLY body";
      }
      std::istringstream words(line);
      for (bool list : layout[e].second)
      {
        std::string word;
        long long length = 0;
        if (!(words >> word) || (list && (length = std::strtoll(word.c_str(), nullptr, 10)) < 0))
        {
          return "a PLY body line has too few values: \"" + line + "\"";
        }
        for (long long k = 0; k < length; ++k)
        {
          if (!(words >> word))
          {
            return "a PLY list is shorter than its length: \"" + line + "\"";
          }
        }
      }
    }
  }
  return {};
}
}

inline std::string CheckPLYFile(const std::string& fileName)
{
  // The longest header read: far more than any real file has.
  constexpr size_t MaxHeaderLines = 10000;
  static const std::set<std::string> types = { "char", "uchar", "short", "ushort", "int", "uint",
    "float", "double", "int8", "uint8", "int16", "uint16", "int32", "uint32", "float32",
    "float64" };
  static const std::set<std::string> formats = { "ascii", "binary_little_endian",
    "binary_big_endian" };
  std::ifstream in(fileName, std::ios::binary);
  if (!in)
  {
    return "cannot open the file";
  }
  std::string line;
  bool format = false, element = false, vertices = false;
  // The properties vtkPLYReader reads without checking that they exist, by element; each
  // one found is struck off.
  std::map<std::string, std::set<std::string>> properties;
  std::string current, formatName;
  // Each element's count and, per property, whether it is a list.
  std::vector<std::pair<long long, std::vector<bool>>> layout;
  for (size_t n = 0; n < MaxHeaderLines && std::getline(in, line); ++n)
  {
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string word; words >> word;)
    {
      w.push_back(word);
    }
    const std::string where = "PLY header line " + std::to_string(n + 1);
    if (!detail::IsText(line))
    {
      return where + ": a byte that is not printable text";
    }
    if (n == 0)
    {
      if (w.size() != 1 || w[0] != "ply")
      {
        return "the file does not start with \"ply\"";
      }
      continue;
    }
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info")
    {
      continue;
    }
    if (w[0] == "end_header")
    {
      if (!format || !vertices)
      {
        return !format ? "the PLY header has no format line"
                       : "the PLY header has no vertex element";
      }
      for (const auto& required : properties)
      {
        if (!required.second.empty())
        {
          return "the PLY element \"" + required.first + "\" lacks " + *required.second.begin();
        }
      }
      return formatName == "ascii" ? detail::CheckPLYASCIIBody(in, layout) : std::string();
    }
    if (w[0] == "format")
    {
      if (format || w.size() != 3 || !formats.count(w[1]) || w[2] != "1.0")
      {
        return where + ": a bad or repeated format line";
      }
      format = true;
      formatName = w[1];
    }
    else if (w[0] == "element")
    {
      char* end = nullptr;
      const long long count = w.size() == 3 ? std::strtoll(w[2].c_str(), &end, 10) : -1;
      if (w.size() != 3 || *end != '\0' || count < 0)
      {
        return where + ": an element needs a name and a count";
      }
      element = true;
      layout.push_back({ count, {} });
      current = w[1];
      vertices = vertices || current == "vertex";
      if (current == "vertex")
      {
        properties[current] = { "x", "y", "z" };
      }
      else if (current == "face")
      {
        properties[current] = { "vertex_indices" };
      }
    }
    else if (w[0] == "property")
    {
      const bool list = w.size() == 5 && w[1] == "list" && types.count(w[2]) && types.count(w[3]);
      const bool scalar = w.size() == 3 && types.count(w[1]);
      if (!element || !(list || scalar))
      {
        return where + ": a property needs a known type and a name, after an element";
      }
      layout.back().second.push_back(list);
      const std::string& name = w.back();
      auto found = properties.find(current);
      if (found != properties.end())
      {
        found->second.erase(name == "vertex_index" ? "vertex_indices" : name);
      }
    }
    else
    {
      return where + ": unknown keyword \"" + w[0] + "\"";
    }
  }
  return "the PLY header has no end_header";
}

inline std::string CheckOBJIndices(const std::string& fileName)
{
  std::ifstream in(fileName, std::ios::binary);
  if (!in)
  {
    return "cannot open the file";
  }
  // First the counts of "v", "vt" and "vn" lines (an element may name one defined later),
  // then every index of the "f", "l" and "p" lines against them.
  long long counts[3] = { 0, 0, 0 };
  std::vector<std::string> elements;
  std::vector<size_t> lineNumbers;
  std::string line;
  for (size_t n = 1; std::getline(in, line); ++n)
  {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    counts[0] += keyword == "v";
    counts[1] += keyword == "vt";
    counts[2] += keyword == "vn";
    if (keyword == "f" || keyword == "l" || keyword == "p")
    {
      elements.push_back(line);
      lineNumbers.push_back(n);
    }
  }
  static const char* const kinds[3] = { "vertex", "texture coordinate", "normal" };
  for (size_t e = 0; e < elements.size(); ++e)
  {
    std::istringstream words(elements[e]);
    std::string corner;
    words >> corner; // the keyword
    while (words >> corner)
    {
      // v, v/vt, v//vn or v/vt/vn; an empty field names nothing.
      size_t begin = 0;
      for (int kind = 0; kind < 3 && begin <= corner.size(); ++kind)
      {
        const size_t slash = std::min(corner.find('/', begin), corner.size());
        const std::string field = corner.substr(begin, slash - begin);
        begin = slash + 1;
        if (field.empty() && kind > 0)
        {
          continue;
        }
        char* end = nullptr;
        const long long index = std::strtoll(field.c_str(), &end, 10);
        if (field.empty() || *end != '\0' || index == 0 || index > counts[kind] ||
          -index > counts[kind])
        {
          return "OBJ line " + std::to_string(lineNumbers[e]) + ": \"" + corner + "\" names " +
            kinds[kind] + " " + field + " of " + std::to_string(counts[kind]);
        }
      }
    }
  }
  return {};
}
}

#endif
