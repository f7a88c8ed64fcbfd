// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Fuzz target: vtkNormalMapBaker on small meshes built from the fuzzer's bytes, with
// arrays that may be shorter than the points, point ids that may be out of range, and
// coordinates that may be NaN or infinite.
// Input, in order: the bake's settings (7 bytes: width, height, samples, padding, flags,
// and a 2-byte MaxRayDistance code), then the low-poly mesh, then the high-poly mesh; each
// mesh is a point count, a flag byte (which arrays it has, raw floats or small
// fixed-point numbers), the points, the arrays (each with its own tuple count) and the
// triangles.
#include "FuzzCommon.h"

#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkNormalMapBaker.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <limits>

namespace
{
constexpr int MaxPoints = 48;
constexpr int MaxTriangles = 64;

// A coordinate: raw float bytes, or a byte as a fixed-point number in [-4, 4).
float Coordinate(dmfuzz::Bytes& bytes, bool raw)
{
  return raw ? bytes.Value<float>() : bytes.Value<int8_t>() / 32.0f;
}

// A point array of `components` components with its own tuple count (at most points + 1,
// so it may be short or long).
vtkSmartPointer<vtkFloatArray> PointArray(
  dmfuzz::Bytes& bytes, const char* name, int components, int points, bool raw)
{
  auto array = vtkSmartPointer<vtkFloatArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  const int tuples = bytes.Pick(points + 2);
  array->SetNumberOfTuples(tuples);
  for (int v = 0; v < tuples * components; ++v)
  {
    array->SetValue(v, Coordinate(bytes, raw));
  }
  return array;
}

vtkSmartPointer<vtkPolyData> Mesh(dmfuzz::Bytes& bytes, bool low)
{
  const int points = bytes.Pick(MaxPoints + 1);
  const uint8_t flags = bytes.Byte();
  const bool raw = (flags & 0x01) != 0;
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> xyz;
  xyz->SetNumberOfPoints(points);
  for (int p = 0; p < points; ++p)
  {
    const float x = Coordinate(bytes, raw), y = Coordinate(bytes, raw), z = Coordinate(bytes, raw);
    xyz->SetPoint(p, x, y, z);
  }
  mesh->SetPoints(xyz);
  vtkPointData* pd = mesh->GetPointData();
  if (low && (flags & 0x02))
  {
    pd->SetTCoords(PointArray(bytes, "UV", 2, points, raw));
  }
  if (flags & 0x04)
  {
    pd->SetNormals(PointArray(bytes, "Normals", 3, points, raw));
  }
  if (low && (flags & 0x08))
  {
    pd->AddArray(PointArray(bytes, "MikkTSpaceTangents", 4, points, raw));
  }
  vtkNew<vtkCellArray> triangles;
  const int count = bytes.Pick(MaxTriangles + 1);
  for (int t = 0; t < count; ++t)
  {
    // Ids from -1 to points: mostly valid, sometimes not.
    vtkIdType ids[3];
    for (vtkIdType& id : ids)
    {
      id = static_cast<vtkIdType>(bytes.Pick(points + 2)) - 1;
    }
    triangles->InsertNextCell(3, ids);
  }
  mesh->SetPolys(triangles);
  return mesh;
}
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  dmfuzz::Setup();
  dmfuzz::Bytes bytes(data, size);
  vtkNew<vtkNormalMapBaker> baker;
  const int w = 1 + bytes.Pick(32), h = 1 + bytes.Pick(32);
  baker->SetResolution(w, h);
  baker->SetSamplesPerTexel(1 + bytes.Pick(3));
  baker->SetPadding(bytes.Pick(6));
  const uint8_t flags = bytes.Byte();
  baker->SetNormalSpace(flags & 0x01);
  baker->SetRayEngine((flags >> 1) & 0x01);
  baker->SetOutputTangentFrames((flags & 0x04) != 0);
  // MaxRayDistance: 1/64 to 1024 in steps, or a special value (0, -1, NaN, Inf, 1e30).
  const uint16_t range = bytes.Value<uint16_t>();
  const double special[] = { 0.0, -1.0, std::numeric_limits<double>::quiet_NaN(),
    std::numeric_limits<double>::infinity(), 1e30 };
  baker->SetMaxRayDistance((flags & 0x08) ? special[range % 5] : (1 + range % 65536) / 64.0);
  baker->SetLowPolyData(Mesh(bytes, true));
  baker->SetHighPolyData(Mesh(bytes, false));
  baker->Update();
  vtkPointData* maps = baker->GetOutput()->GetPointData();
  dmfuzz::RequireFinite(maps, { "Normals", "Height", "Coverage", "FrameNormals", "FrameTangents" },
    "vtkNormalMapBaker");
  return 0;
}
