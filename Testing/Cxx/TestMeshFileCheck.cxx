// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// CheckPLYFile and CheckOBJIndices (Module/DetailMappingMeshFileCheck.h), which detailmap
// and the fuzz target run before VTK 9.1's readers: one file a class of the files that
// crash those readers (found by FuzzMeshToWarp; its inputs are in Testing/Data/fuzz), each
// refused with its reason, and sound files, ASCII and binary, accepted. The crashing files
// never reach a reader here: the check is the only thing between them and a crash (the OBJ
// reader's writes past its arrays do not even crash at once: they corrupt the heap).
#include "DetailMappingMeshFileCheck.h"
#include "DetailMappingTestUtilities.h"

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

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
  const std::string temp = dmtest::TemporaryDirectory(argc, argv, "TestMeshFileCheck");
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
  // Each of `cases`, written to `path`, refused by `checkFile` with its reason.
  const auto expectRefused = [&](std::string (*checkFile)(const std::string&), const char* name,
                               const std::string& path, const std::vector<Case>& cases)
  {
    for (const Case& c : cases)
    {
      const std::string reason = checkFile(Write(path, c.File));
      check(reason.find(c.Reason) != std::string::npos,
        std::string(name) + " refuses " + c.What + ": \"" + c.Reason + "\" (got \"" + reason +
          "\")");
    }
  };
  const int32_t outOfRange[3] = { 0, 2, 9 };
  const std::vector<Case> cases = {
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
  expectRefused(detailmapping::CheckPLYFile, "CheckPLYFile", ply, cases);

  // OBJ: indices that make vtkOBJReader read or write past its arrays. Its texture
  // coordinate array holds one tuple a "vt" line, and it writes the tuple a corner names.
  const std::string obj = temp + "/mesh.obj";
  const std::string quad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\n";
  for (const char* face : { "f 1/1 2/2 3/3\n", "f -4/-3 -3/-2 -2/-1\n", "f 1//1 2//1 3//1\n" })
  {
    const std::string reason =
      detailmapping::CheckOBJIndices(Write(obj, quad + "vn 0 0 1\n" + face));
    check(reason.empty(), std::string("a sound OBJ face ") + face + " (got \"" + reason + "\")");
  }
  const std::vector<Case> objCases = {
    { "a normal the file lacks", quad + "f 1/1/1 2/2/1 3/3/1\n",
      "OBJ line 8: \"1/1/1\" names normal 1 of 0" },
    // sscanf("%d/%d") reads "2/ 4" as vertex 2 with texture coordinate 4 (past the 3 "vt"
    // lines), then "4" as a vertex.
    { "a corner ending in /", quad + "f 1/1 2/ 4 3/3\n", "OBJ line 8: \"2/\" ends in \"/\"" },
    // A negative index counts back from the lines read so far: none before this face.
    { "a relative index before the lines it counts back from",
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1/-1 2/-1 3/-1\nvt 0 0\nvt 1 0\nvt 1 1\n",
      "OBJ line 4: \"1/-1\" names texture coordinate -1 of 0 before it" },
  };
  expectRefused(detailmapping::CheckOBJIndices, "CheckOBJIndices", obj, objCases);
  return check.Result();
}
