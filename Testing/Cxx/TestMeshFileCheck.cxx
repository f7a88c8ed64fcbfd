// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// CheckPLYFile and CheckOBJIndices (Module/DetailMappingMeshFileCheck.h), which detailmap
// and the fuzz target run before VTK 9.1's readers: one file a class of the files that
// crash those readers (found by FuzzMeshToWarp; its inputs are in Testing/Data/fuzz), each
// refused with its reason, and sound files, ASCII and binary, accepted. The crashing files
// never reach a reader here: the check is the only thing between them and a crash.
#include "DetailMappingMeshFileCheck.h"
#include "DetailMappingTestUtilities.h"

#include <cstdint>
#include <fstream>
#include <string>

#include <vtksys/SystemTools.hxx>

namespace
{
const std::string Header = "ply\n"
                           "format ascii 1.0\n"
                           "element vertex 4\n"
                           "property float x\n"
                           "property float y\n"
                           "property float z\n"
                           "element face 2\n"
                           "property list uchar int vertex_indices\n"
                           "end_header\n";
const std::string Body = "0 0 0\n"
                         "1 0 0\n"
                         "1 1 0\n"
                         "0 1 0\n"
                         "3 0 1 2\n"
                         "3 0 2 3\n";

// `text` with its first `from` replaced by `to` (`from` must be in it).
std::string Replace(std::string text, const std::string& from, const std::string& to)
{
  return text.replace(text.find(from), from.size(), to);
}

// The binary little-endian file of the same quad; `ids` are the second face's point ids,
// and `cut` bytes are cut off the end.
std::string BinaryPLY(const int32_t (&ids)[3], size_t cut)
{
  std::string file = Replace(Header, "ascii", "binary_little_endian");
  const float xyz[12] = { 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0 };
  file.append(reinterpret_cast<const char*>(xyz), sizeof(xyz));
  const int32_t first[3] = { 0, 1, 2 };
  for (const int32_t* face : { first, ids })
  {
    file.push_back(3);
    file.append(reinterpret_cast<const char*>(face), 3 * sizeof(int32_t));
  }
  return file.substr(0, file.size() - cut);
}

std::string Write(const std::string& path, const std::string& bytes)
{
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}
}

int TestMeshFileCheck(int argc, char* argv[])
{
  dmtest::Checker check;
  const std::string temp = dmtest::Argument(argc, argv, "-T") + "/TestMeshFileCheck";
  vtksys::SystemTools::MakeDirectory(temp);
  const std::string ply = temp + "/mesh.ply";

  check(detailmapping::CheckPLYFile(Write(ply, Header + Body)).empty(), "a sound ASCII PLY");
  const int32_t inRange[3] = { 0, 2, 3 };
  check(
    detailmapping::CheckPLYFile(Write(ply, BinaryPLY(inRange, 0))).empty(), "a sound binary PLY");
  check(detailmapping::CheckPLYFile(
          Write(ply, Replace(Header, "end_header", "comment a comment\nend_header") + Body))
          .empty(),
    "a PLY with a comment");

  struct Case
  {
    const char* What;
    std::string File;
    const char* Reason;
  };
  const int32_t outOfRange[3] = { 0, 2, 9 };
  const Case cases[] = {
    { "an empty header line", Replace(Header, "element face", "\nelement face") + Body,
      "PLY header line 7: an empty line" },
    { "a NUL in an element's name",
      Replace(Header, "vertex 4", std::string("ver\0tex 4", 9)) + Body,
      "PLY header line 3: a byte that is not printable text" },
    { "an unknown property type", Replace(Header, "float y", "flaot y") + Body,
      "PLY header line 5: a property needs a known type and a name, after an element" },
    { "a list the reader does not skip",
      Replace(Header, "element face", "property list uchar int extra\nelement face") +
        Replace(Body, "0 1 0\n", "0 1 0 1 7\n"),
      "the reader cannot skip the list property \"extra\" of an ASCII \"vertex\" element" },
    { "a list where the reader reads a number",
      Replace(Header, "float z", "list uchar float z") + Body,
      "vtkPLYReader reads \"z\" of \"vertex\" as a number" },
    { "a face without vertex_indices", Replace(Header, "vertex_indices", "vertex_ildices") + Body,
      "the PLY element \"face\" lacks vertex_indices" },
    { "a second face element",
      Replace(Header, "end_header", "element face 1\nproperty float v\nend_header") + Body + "0\n",
      "PLY header line 9: a second \"face\" element" },
    { "an element without properties",
      Replace(Header, "end_header", "element extra 1\nend_header") + Body,
      "PLY header line 10: the PLY element \"extra\" has no properties" },
    { "an unterminated last line", Header + Body.substr(0, Body.size() - 1),
      "the last line of the PLY body has no newline" },
    { "a short body line", Header + Replace(Body, "1 1 0", "1 1"),
      "a PLY body line has too few values: \"1 1\"" },
    { "\"vertex_index\" in the body", Header + Replace(Body, "3 0 1 2", "3 0 1 2 vertex_index"),
      "a PLY body line is too long or holds \"vertex_index\"" },
    { "a body line longer than vtkPLY's buffer",
      Header + Replace(Body, "3 0 1 2", "3 0 1 2" + std::string(5000, ' ')),
      "a PLY body line is too long or holds \"vertex_index\"" },
    { "a byte that is not text in the body", Header + Replace(Body, "1 0 0", "1 0 \xa6"),
      "a byte that is not printable text in the PLY body" },
    { "a point id past the points (ASCII)", Header + Replace(Body, "3 0 2 3", "3 0 2 9"),
      "a PLY face names point 9 of 4" },
    { "a point id past the points (binary)", BinaryPLY(outOfRange, 0),
      "a PLY face names point 9 of 4" },
    { "a binary body shorter than its header says", BinaryPLY(inRange, 2),
      "the PLY file ends before its last element" },
  };
  for (const Case& c : cases)
  {
    const std::string reason = detailmapping::CheckPLYFile(Write(ply, c.File));
    check(reason.find(c.Reason) != std::string::npos,
      std::string("CheckPLYFile refuses ") + c.What + ": \"" + c.Reason + "\" (got \"" + reason +
        "\")");
  }

  // OBJ: a corner naming a normal of a file without normals (vtkOBJReader reads normal 1 of
  // an empty array).
  const std::string obj = temp + "/mesh.obj";
  const std::string quad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\n";
  check(
    detailmapping::CheckOBJIndices(Write(obj, quad + "f 1/1 2/2 3/3\n")).empty(), "a sound OBJ");
  const std::string reason =
    detailmapping::CheckOBJIndices(Write(obj, quad + "f 1/1/1 2/2/1 3/3/1\n"));
  check(reason.find("OBJ line 7: \"1/1/1\" names normal 1 of 0") != std::string::npos,
    "CheckOBJIndices refuses a normal the file lacks (got \"" + reason + "\")");
  return check.Result();
}
