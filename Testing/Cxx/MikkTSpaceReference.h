// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Runs the MikkTSpace reference (Testing/node/mikktspace-reference.js, on node) on a
// mesh's triangles, for the tangent tests and the benchmark. Also reads the Stanford bunny
// that Testing/node/bunny-mesh.js writes.
#ifndef MikkTSpaceReference_h
#define MikkTSpaceReference_h

#include "DetailMappingTestMeshes.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace dmtest
{
// The corners of a mesh's triangles (its polys, which must be triangles), unindexed.
struct UnindexedTriangles
{
  std::int32_t Count = 0;
  std::vector<float> Positions; // 9 per triangle
  std::vector<float> Normals;   // 9 per triangle
  std::vector<float> UVs;       // 6 per triangle
};

inline UnindexedTriangles Unindex(vtkPolyData* mesh)
{
  UnindexedTriangles u;
  vtkDataArray* normals = mesh->GetPointData()->GetNormals();
  vtkDataArray* tcoords = mesh->GetPointData()->GetTCoords();
  vtkCellArray* polys = mesh->GetPolys();
  u.Count = static_cast<std::int32_t>(polys->GetNumberOfCells());
  u.Positions.reserve(9 * u.Count);
  u.Normals.reserve(9 * u.Count);
  u.UVs.reserve(6 * u.Count);
  vtkNew<vtkIdList> ids;
  for (vtkIdType cell = 0; cell < u.Count; ++cell)
  {
    polys->GetCellAtId(cell, ids);
    for (vtkIdType k = 0; k < 3; ++k)
    {
      const vtkIdType p = ids->GetId(k);
      for (int c = 0; c < 3; ++c)
      {
        u.Positions.push_back(static_cast<float>(mesh->GetPoints()->GetData()->GetComponent(p, c)));
        u.Normals.push_back(static_cast<float>(normals->GetComponent(p, c)));
      }
      u.UVs.push_back(static_cast<float>(tcoords->GetComponent(p, 0)));
      u.UVs.push_back(static_cast<float>(tcoords->GetComponent(p, 1)));
    }
  }
  return u;
}

// The same triangles as a vtkPolyData whose every corner is its own point.
inline vtkSmartPointer<vtkPolyData> ToPolyData(const UnindexedTriangles& u)
{
  const vtkIdType corners = 3 * static_cast<vtkIdType>(u.Count);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(corners);
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(corners);
  vtkNew<vtkFloatArray> tcoords;
  tcoords->SetName("TCoords");
  tcoords->SetNumberOfComponents(2);
  tcoords->SetNumberOfTuples(corners);
  vtkNew<vtkCellArray> polys;
  for (vtkIdType c = 0; c < corners; ++c)
  {
    points->SetPoint(c, &u.Positions[3 * c]);
    normals->SetTypedTuple(c, &u.Normals[3 * c]);
    tcoords->SetTypedTuple(c, &u.UVs[2 * c]);
  }
  for (vtkIdType t = 0; t < u.Count; ++t)
  {
    const vtkIdType ids[3] = { 3 * t, 3 * t + 1, 3 * t + 2 };
    polys->InsertNextCell(3, ids);
  }
  return SurfaceMesh(points, polys, normals, tcoords);
}

inline bool WriteUnindexed(const UnindexedTriangles& u, const std::string& path)
{
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(&u.Count), sizeof u.Count);
  for (const std::vector<float>* v : { &u.Positions, &u.Normals, &u.UVs })
  {
    out.write(reinterpret_cast<const char*>(v->data()), v->size() * sizeof(float));
  }
  return static_cast<bool>(out);
}

// Runs `node script args...`; returns its first line of output, or "" when it failed.
inline std::string RunNode(
  const std::string& node, const std::string& script, const std::vector<std::string>& args)
{
  std::string command = "\"" + node + "\" \"" + script + "\"";
  for (const std::string& arg : args)
  {
    command += " \"" + arg + "\"";
  }
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe)
  {
    return std::string();
  }
  std::string line;
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, pipe))
  {
    line += buffer;
  }
  const int status = pclose(pipe);
  if (status != 0)
  {
    return std::string();
  }
  return line.empty() ? std::string("0") : line.substr(0, line.find('\n'));
}

// 4 floats per corner, or empty when the reference failed or the file is unreadable.
inline std::vector<float> ReadReferenceTangents(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::int32_t count = 0;
  in.read(reinterpret_cast<char*>(&count), sizeof count);
  std::vector<float> tangents(in ? count : 0);
  in.read(reinterpret_cast<char*>(tangents.data()), tangents.size() * sizeof(float));
  return in ? tangents : std::vector<float>();
}

// The bunny as Testing/node/bunny-mesh.js writes it (points and triangles only).
inline vtkSmartPointer<vtkPolyData> ReadBunny(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::int32_t header[2] = { 0, 0 };
  in.read(reinterpret_cast<char*>(header), sizeof header);
  std::vector<float> positions(in ? 3 * static_cast<size_t>(header[0]) : 0);
  std::vector<std::int32_t> cells(in ? 3 * static_cast<size_t>(header[1]) : 0);
  in.read(reinterpret_cast<char*>(positions.data()), positions.size() * sizeof(float));
  in.read(reinterpret_cast<char*>(cells.data()), cells.size() * sizeof(std::int32_t));
  if (!in || positions.empty())
  {
    return nullptr;
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(header[0]);
  for (vtkIdType p = 0; p < header[0]; ++p)
  {
    points->SetPoint(p, &positions[3 * p]);
  }
  vtkNew<vtkCellArray> polys;
  for (vtkIdType t = 0; t < header[1]; ++t)
  {
    const vtkIdType ids[3] = { cells[3 * t], cells[3 * t + 1], cells[3 * t + 2] };
    polys->InsertNextCell(3, ids);
  }
  return SurfaceMesh(points, polys, nullptr, nullptr);
}
}

#endif
