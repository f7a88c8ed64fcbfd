// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Checks of mesh files before VTK 9.1's readers see them: those readers trust what the
// file says, and fuzzing (Testing/Fuzz/FuzzMeshToWarp) found files that crash them. Each
// check returns an empty string when the file is sound, else a one-line reason.
//  - CheckPLYFile: vtkPLYReader, the header and (for ASCII files) the body. A property of an
//    unknown type ("property floa\xa7 x") leaves a property with no type, and
//    vtkPLY::find_element then reads unset memory (SIGSEGV), and so does a NUL byte in an
//    element's name. The header must be well formed printable text: the magic line, one
//    format line (version 1.0), elements with counts (one of them "vertex", with x, y and z),
//    properties of known types after an element, end_header, and no empty line (with one,
//    vtkPLY's header parser loses its place and a header line is read as the body: strtod
//    on a null pointer). A "face" element needs "vertex_indices" (or "vertex_index"),
//    without which the reader fills a list it never allocated (SIGSEGV). In an ASCII file,
//    a list property of "vertex" or "face" that the reader does not read (any list of a
//    vertex, a face's list other than its first "vertex_indices" and "texcoord") makes
//    vtkPLY::ascii_get_element index its type table with an unset type (SIGSEGV). An element
//    needs a property (vtkPLY::ply_close frees an unset pointer otherwise), a face's point
//    ids must name points, and "vertex" and "face" elements are one each.
//  - CheckOBJIndices: vtkOBJReader. A face corner "1/1/1" in a file with no "vn" line
//    makes it read normal 1 of an empty array (SIGSEGV), and one naming a texture
//    coordinate past the "vt" lines makes it write past its texture coordinate array (heap
//    corruption). Every index of a face, line or point element must name a vertex, texture
//    coordinate or normal the file has; a negative (relative) index one that the lines
//    before it define, as the reader counts them as it goes. A corner must not end in "/":
//    the reader parses corners with sscanf("%d/%d"), which skips the white space after the
//    "/" and takes the next corner's number for the texture coordinate or normal.
#ifndef DetailMappingMeshFileCheck_h
#define DetailMappingMeshFileCheck_h

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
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

// The longest line vtkPLY reads whole (into a 4096-byte buffer, with the newline and a
// space it adds): it reads a longer one as two. Its get_words also replaces the first
// "vertex_index" of every line with "vertex_indices", writing past the line's end.
constexpr size_t MaxPLYLine = 4093;

// A PLY property as the body checks see it: its value type and, for a list, the type of its
// length; whether it holds a face's point ids (the reader indexes the points with them).
struct PLYProperty
{
  std::string Type;
  std::string CountType; // empty for a scalar property
  bool Ids = false;
};

// A PLY element: its name, its number of instances and its properties.
struct PLYElement
{
  std::string Name;
  long long Count = 0;
  std::vector<PLYProperty> Properties;
};

// The size in bytes of a PLY type and whether it is a float ('f'), a signed ('i') or an
// unsigned ('u') integer; 0 for a name that is no type.
inline std::pair<int, char> PLYType(const std::string& type)
{
  static const std::map<std::string, std::pair<int, char>> types = { { "char", { 1, 'i' } },
    { "int8", { 1, 'i' } }, { "uchar", { 1, 'u' } }, { "uint8", { 1, 'u' } },
    { "short", { 2, 'i' } }, { "int16", { 2, 'i' } }, { "ushort", { 2, 'u' } },
    { "uint16", { 2, 'u' } }, { "int", { 4, 'i' } }, { "int32", { 4, 'i' } },
    { "uint", { 4, 'u' } }, { "uint32", { 4, 'u' } }, { "float", { 4, 'f' } },
    { "float32", { 4, 'f' } }, { "double", { 8, 'f' } }, { "float64", { 8, 'f' } } };
  const auto found = types.find(type);
  return found == types.end() ? std::pair<int, char>(0, 0) : found->second;
}

// The next item of a binary PLY body, of `type`, as vtkPLY takes it (an integer for the
// integer types, truncated towards zero for the float ones); false at the end of the file.
inline bool ReadPLYBinaryItem(
  std::istream& in, const std::string& type, bool bigEndian, long long& value)
{
  const std::pair<int, char> t = PLYType(type);
  unsigned char bytes[8] = {};
  if (!in.read(reinterpret_cast<char*>(bytes), t.first))
  {
    return false;
  }
  unsigned long long bits = 0;
  for (int b = 0; b < t.first; ++b)
  {
    bits |= static_cast<unsigned long long>(bytes[bigEndian ? t.first - 1 - b : b]) << (8 * b);
  }
  if (t.second == 'f')
  {
    double real;
    if (t.first == 4)
    {
      float single;
      const auto low = static_cast<uint32_t>(bits);
      std::memcpy(&single, &low, sizeof(single));
      real = single;
    }
    else
    {
      std::memcpy(&real, &bits, sizeof(real));
    }
    // Out of int's range (or NaN) is out of any point count's range.
    value = std::abs(real) < 2147483648.0 ? static_cast<long long>(real) : -1;
    return true;
  }
  const int unused = 64 - 8 * t.first;
  value = t.second == 'i' ? static_cast<long long>(bits << unused) >> unused
                          : static_cast<long long>(bits);
  return true;
}

// Whether a point id read from the body names one of the `points` points the reader holds.
inline std::string CheckPLYPointId(long long id, long long points)
{
  return id >= 0 && id < points
    ? std::string()
    : "a PLY face names point " + std::to_string(id) + " of " + std::to_string(points);
}

// The body of an ASCII PLY file: one line per element instance with a word for every
// scalar property and, for a list, its length and that many words, each line ended by a
// newline; a face's point ids name points that a "vertex" element before it defines.
// vtkPLY's ascii_get_element reads past the words of a short line (strtod on a null
// pointer) and past the end of an unterminated last line (a double free), and the reader
// reads points at whatever ids a face gives (SIGSEGV).
inline std::string CheckPLYASCIIBody(std::istream& in, const std::vector<PLYElement>& layout)
{
  std::string line;
  long long points = 0;
  for (size_t e = 0; e < layout.size(); ++e)
  {
    for (long long i = 0; i < layout[e].Count; ++i)
    {
      if (!std::getline(in, line))
      {
        return "the PLY file ends before element " + std::to_string(e) + "'s instance " +
          std::to_string(i);
      }
      if (in.eof())
      {
        return "the last line of the PLY body has no newline";
      }
      if (!IsText(line))
      {
        return "a byte that is not printable text in the PLY body";
      }
      if (line.size() > MaxPLYLine || line.find("vertex_index") != std::string::npos)
      {
        return "a PLY body line is too long or holds \"vertex_index\"";
      }
      std::istringstream words(line);
      for (const PLYProperty& property : layout[e].Properties)
      {
        std::string word;
        long long length = 0;
        if (!(words >> word) ||
          (!property.CountType.empty() && (length = std::strtoll(word.c_str(), nullptr, 10)) < 0))
        {
          return "a PLY body line has too few values: \"" + line + "\"";
        }
        for (long long k = 0; k < length; ++k)
        {
          if (!(words >> word))
          {
            return "a PLY list is shorter than its length: \"" + line + "\"";
          }
          const std::string why = property.Ids
            ? CheckPLYPointId(PLYType(property.Type).second == 'f'
                  ? static_cast<long long>(std::strtod(word.c_str(), nullptr))
                  : std::strtoll(word.c_str(), nullptr, 10),
                points)
            : std::string();
          if (!why.empty())
          {
            return why;
          }
        }
      }
    }
    points = layout[e].Name == "vertex" ? layout[e].Count : points;
  }
  return {};
}

// The same for a binary body: every item there, every list length at least 0, and a face's
// point ids in range. vtkPLY's binary_get_element takes what fread leaves at the end of the
// file as values.
inline std::string CheckPLYBinaryBody(
  std::istream& in, const std::vector<PLYElement>& layout, bool bigEndian)
{
  long long points = 0;
  for (const PLYElement& element : layout)
  {
    for (long long i = 0; i < element.Count; ++i)
    {
      for (const PLYProperty& property : element.Properties)
      {
        long long length = 1, value = 0;
        if (!property.CountType.empty() &&
          (!ReadPLYBinaryItem(in, property.CountType, bigEndian, length) || length < 0))
        {
          return "a PLY list has a negative length or the file ends before it";
        }
        for (long long k = 0; k < length; ++k)
        {
          if (!ReadPLYBinaryItem(in, property.Type, bigEndian, value))
          {
            return "the PLY file ends before its last element";
          }
          const std::string why = property.Ids ? CheckPLYPointId(value, points) : std::string();
          if (!why.empty())
          {
            return why;
          }
        }
      }
    }
    points = element.Name == "vertex" ? element.Count : points;
  }
  return {};
}
}

inline std::string CheckPLYFile(const std::string& fileName)
{
  // The longest header read: far more than any real file has.
  constexpr size_t MaxHeaderLines = 10000;
  // The properties vtkPLYReader reads as numbers, of vertices and of faces; it reads a
  // face's "vertex_indices" and "texcoord" as lists.
  static const std::set<std::string> vertexScalars = { "x", "y", "z", "u", "v", "texture_u",
    "texture_v", "nx", "ny", "nz", "red", "green", "blue", "alpha", "diffuse_red", "diffuse_green",
    "diffuse_blue" };
  static const std::set<std::string> faceScalars = { "intensity", "red", "green", "blue", "alpha" };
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
  // The first list property that vtkPLYReader does not read, in a "vertex" or "face"
  // element (an error in an ASCII file only), and the face lists read so far.
  std::string unreadList;
  std::set<std::string> faceLists;
  // Each element's name, count and properties.
  std::vector<detail::PLYElement> layout;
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
    if (line.size() > detail::MaxPLYLine)
    {
      return where + ": too long";
    }
    if (n == 0)
    {
      if (w.size() != 1 || w[0] != "ply")
      {
        return "the file does not start with \"ply\"";
      }
      continue;
    }
    if (w.empty())
    {
      return where + ": an empty line";
    }
    if (w[0] == "comment" || w[0] == "obj_info")
    {
      continue;
    }
    if ((w[0] == "end_header" || w[0] == "element") && !layout.empty() &&
      layout.back().Properties.empty())
    {
      // vtkPLY::ply_close frees the property list it never allocated for such an element.
      return where + ": the PLY element \"" + layout.back().Name + "\" has no properties";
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
      if (formatName == "ascii" && !unreadList.empty())
      {
        return unreadList;
      }
      return formatName == "ascii"
        ? detail::CheckPLYASCIIBody(in, layout)
        : detail::CheckPLYBinaryBody(in, layout, formatName == "binary_big_endian");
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
      current = w[1];
      if ((current == "vertex" || current == "face") &&
        std::any_of(layout.begin(), layout.end(),
          [&](const detail::PLYElement& e) { return e.Name == current; }))
      {
        // The reader reads each; the checks of a face's properties hold for one.
        return where + ": a second \"" + current + "\" element";
      }
      layout.push_back({ current, count, {} });
      faceLists.clear();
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
      const bool list = w.size() == 5 && w[1] == "list" && detail::PLYType(w[2]).first &&
        detail::PLYType(w[3]).first;
      const bool scalar = w.size() == 3 && detail::PLYType(w[1]).first;
      if (!element || !(list || scalar))
      {
        return where + ": a property needs a known type and a name, after an element";
      }
      const std::string& name = w.back();
      const std::string propertyName = name == "vertex_index" ? "vertex_indices" : name;
      // The reader stores a property it reads in the shape it expects, whatever the file
      // says: a list where it expects a number overwrites its neighbours, and the reverse
      // frees a number as a pointer.
      const bool face = current == "face";
      const bool wantsList =
        face && (propertyName == "vertex_indices" || propertyName == "texcoord");
      const bool wantsScalar = (current == "vertex" && vertexScalars.count(propertyName)) ||
        (face && faceScalars.count(propertyName));
      if (list ? wantsScalar : wantsList)
      {
        return where + ": vtkPLYReader reads \"" + name + "\" of \"" + current + "\" as " +
          (list ? "a number" : "a list");
      }
      const bool read = list && wantsList && faceLists.insert(propertyName).second;
      if (list && !read && unreadList.empty() && (current == "vertex" || current == "face"))
      {
        unreadList = where + ": the reader cannot skip the list property \"" + name +
          "\" of an ASCII \"" + current + "\" element";
      }
      // The ids the reader reads: the first "vertex_indices" list of a face.
      const bool ids = read && propertyName == "vertex_indices";
      layout.back().Properties.push_back({ list ? w[3] : w[1], list ? w[2] : "", ids });
      auto found = properties.find(current);
      if (found != properties.end())
      {
        found->second.erase(propertyName);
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
  // First the counts of "v", "vt" and "vn" lines (an element may name one defined later)
  // and, for each "f", "l" and "p" line, those before it (what a negative index counts
  // back from); then every index of those lines against them.
  struct Element
  {
    std::string Line;
    size_t Number;
    long long Before[3];
  };
  long long counts[3] = { 0, 0, 0 };
  std::vector<Element> elements;
  std::string line;
  for (size_t n = 1; std::getline(in, line); ++n)
  {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "f" || keyword == "l" || keyword == "p")
    {
      elements.push_back({ line, n, { counts[0], counts[1], counts[2] } });
    }
    counts[0] += keyword == "v";
    counts[1] += keyword == "vt";
    counts[2] += keyword == "vn";
  }
  static const char* const kinds[3] = { "vertex", "texture coordinate", "normal" };
  for (const Element& element : elements)
  {
    const std::string where = "OBJ line " + std::to_string(element.Number) + ": \"";
    std::istringstream words(element.Line);
    std::string corner;
    words >> corner; // the keyword
    while (words >> corner)
    {
      if (corner.back() == '/')
      {
        return where + corner + "\" ends in \"/\"";
      }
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
        const long long count = index < 0 ? element.Before[kind] : counts[kind];
        if (field.empty() || *end != '\0' || index == 0 || index > count || -index > count)
        {
          return where + corner + "\" names " + kinds[kind] + " " + field + " of " +
            std::to_string(count) + (index < 0 ? " before it" : "");
        }
      }
    }
  }
  return {};
}
}

#endif
