// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// vtkTangentFrames' frame per fan (vtkTangentFramesFans.h): the fast path for simple fans
// (one group, batched over many vertices) must give the same bits as the general path,
// which every fan takes with SimpleFans off. Compared on meshes where most fans are simple:
// a wavy grid, its mirrored-UV version, the grid unindexed (welded again), a sphere; on
// each, the fast path must have finished at least 90 % of the fans, so that the comparison
// covers it (the unindexed grid's went the general path before welded fans could be
// simple).
#include "DetailMappingTestMeshes.h"
#include "DetailMappingTestUtilities.h"

#include "vtkTangentFramesFans.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSphereSource.h"
#include "vtkTangentFrames.h"
#include "vtkTextureMapToSphere.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace
{
using namespace detailmapping::tangentframes;

struct Output
{
  std::vector<float> Tangents, XYZ, Du, Dv;
  std::vector<ExtraPoint> Extras;
  std::vector<SplitCorner> Splits;
  vtkIdType SimpleFans = 0;
};

// Outputs not written stay NaN.
Output Run(vtkPolyData* mesh, bool simpleFans, bool derivatives)
{
  std::vector<vtkIdType> connectivity;
  auto cells = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* ids;
    cells->GetCurrentCell(size, ids);
    connectivity.insert(connectivity.end(), ids, ids + size);
  }
  const vtkIdType n = mesh->GetNumberOfPoints();
  const FloatView points(mesh->GetPoints()->GetData(), 3);
  const FloatView normals(mesh->GetPointData()->GetNormals(), 3);
  const FloatView tcoords(mesh->GetPointData()->GetTCoords(), 2);
  vtkNew<vtkTangentFrames> filter; // asked whether to abort, told the progress
  Output out;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  out.Tangents.assign(4 * n, nan);
  out.XYZ.assign(3 * n, nan);
  out.Du.assign(derivatives ? 3 * n : 0, nan);
  out.Dv.assign(derivatives ? 3 * n : 0, nan);
  MikkTSpace<vtkIdType> mikk;
  mikk.Mesh.NumberOfPoints = n;
  mikk.Mesh.NumberOfTriangles = static_cast<vtkIdType>(connectivity.size() / 3);
  mikk.Mesh.Points = &points;
  mikk.Mesh.Normals = &normals;
  mikk.Mesh.TCoords = &tcoords;
  mikk.Connectivity = connectivity.data();
  mikk.Filter = filter;
  mikk.Derivatives = derivatives;
  mikk.SimpleFans = simpleFans;
  mikk.Tangents = out.Tangents.data();
  mikk.VTKTangents = out.XYZ.data();
  mikk.Du = out.Du.data();
  mikk.Dv = out.Dv.data();
  mikk.Execute();
  out.Extras = mikk.Extras;
  out.Splits = mikk.Splits;
  out.SimpleFans = mikk.SimpleFanCount;
  return out;
}

bool SameBits(const std::vector<float>& a, const std::vector<float>& b)
{
  // Empty vectors may have null data, which memcmp must not be given.
  return a.size() == b.size() &&
    (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0);
}

// `vertices`: the mesh's welded vertices, of which the fast path must finish at least 90 %
// (else the comparison would prove little); `unused`: the points no triangle uses, which
// must have the frame (0, 0, 0, 1). With and without derivatives.
void Compare(dmtest::Checker& check, vtkPolyData* mesh, vtkIdType vertices, const std::string& name,
  const std::vector<vtkIdType>& unused = {})
{
  for (const bool derivatives : { true, false })
  {
    const std::string what = name + (derivatives ? "" : ", no derivatives");
    const Output fast = Run(mesh, true, derivatives);
    const Output general = Run(mesh, false, derivatives);
    check(fast.SimpleFans >= vertices * 9 / 10 && fast.SimpleFans <= vertices,
      what + ": the fast path finished most fans (" + std::to_string(fast.SimpleFans) + " of " +
        std::to_string(vertices) + ")");
    check(general.SimpleFans == 0, what + ": with SimpleFans off, the general path all");
    check(SameBits(fast.Tangents, general.Tangents), what + ": the same tangents");
    check(SameBits(fast.XYZ, general.XYZ), what + ": the same xyz tangents");
    check(SameBits(fast.Du, general.Du) && SameBits(fast.Dv, general.Dv),
      what + ": the same derivatives");
    bool sameExtras = fast.Extras.size() == general.Extras.size();
    for (size_t i = 0; sameExtras && i < fast.Extras.size(); ++i)
    {
      const ExtraPoint& a = fast.Extras[i];
      const ExtraPoint& b = general.Extras[i];
      sameExtras = a.Point == b.Point && a.Class == b.Class &&
        std::memcmp(&a.Frame, &b.Frame, sizeof a.Frame) == 0;
    }
    check(sameExtras, what + ": the same split points");
    bool unit = true;
    bool unusedFrames = true;
    for (vtkIdType p = 0; p < static_cast<vtkIdType>(fast.Tangents.size() / 4); ++p)
    {
      const float* t = &fast.Tangents[4 * p];
      if (std::find(unused.begin(), unused.end(), p) != unused.end())
      {
        unusedFrames = unusedFrames && t[0] == 0 && t[1] == 0 && t[2] == 0 && t[3] == 1;
        continue;
      }
      unit = unit && std::fabs(t[0] * t[0] + t[1] * t[1] + t[2] * t[2] - 1) < 1e-5f &&
        std::fabs(t[3]) == 1;
    }
    check(unit, what + ": unit tangents, w = +-1, on every used point");
    check(unusedFrames, what + ": (0, 0, 0, 1) on the unused points");
  }
}

// The mesh's polygons with each corner's point id replaced by newId(id), corner by corner.
vtkSmartPointer<vtkCellArray> MapPolys(
  vtkPolyData* mesh, const std::function<vtkIdType(vtkIdType)>& newId)
{
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  auto cells = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* ids;
    cells->GetCurrentCell(size, ids);
    polys->InsertNextCell(static_cast<int>(size));
    for (vtkIdType k = 0; k < size; ++k)
    {
      polys->InsertCellPoint(newId(ids[k]));
    }
  }
  return polys;
}

// The mesh with two points that no triangle uses: first a copy of the mesh's point 0, which
// the weld, going in id order, takes as the representative of point 0's class (a point
// without corners whose class has a fan), then the mesh's points (their ids one higher),
// then a point of its own. The two in `unused`.
vtkSmartPointer<vtkPolyData> WithUnusedPoints(vtkPolyData* mesh, std::vector<vtkIdType>& unused)
{
  const vtkIdType n = mesh->GetNumberOfPoints();
  vtkNew<vtkIdList> sources; // of each new point
  sources->InsertNextId(0);
  for (vtkIdType p = 0; p < n; ++p)
  {
    sources->InsertNextId(p);
  }
  sources->InsertNextId(0);
  vtkNew<vtkPoints> points;
  points->SetDataType(mesh->GetPoints()->GetDataType());
  mesh->GetPoints()->GetPoints(sources, points);
  points->SetPoint(n + 1, 7, 8, 9);
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(points);
  out->GetPointData()->CopyAllocate(mesh->GetPointData(), n + 2);
  for (vtkIdType p = 0; p < n + 2; ++p)
  {
    out->GetPointData()->CopyData(mesh->GetPointData(), sources->GetId(p), p);
  }
  out->SetPolys(MapPolys(mesh, [](vtkIdType id) { return id + 1; }));
  unused = { 0, n + 1 };
  return out;
}

vtkSmartPointer<vtkPolyData> Unindexed(vtkPolyData* mesh)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  out->GetPointData()->CopyAllocate(mesh->GetPointData());
  out->SetPolys(MapPolys(mesh,
    [&](vtkIdType id)
    {
      const vtkIdType p = points->InsertNextPoint(mesh->GetPoint(id));
      out->GetPointData()->CopyData(mesh->GetPointData(), id, p);
      return p;
    }));
  out->SetPoints(points);
  return out;
}
}

int TestTangentFramesFans(int, char*[])
{
  dmtest::Checker check;
  auto height = [](double x, double y) { return 0.1 * std::sin(5 * x) * std::cos(4 * y); };
  auto grid = dmtest::Grid(40, 30, height,
    [](double x, double y, double t[2])
    {
      t[0] = 2 * x + 0.2 * y * y;
      t[1] = y;
    });
  const vtkIdType gridVertices = grid->GetNumberOfPoints();
  Compare(check, grid, gridVertices, "wavy grid");
  Compare(check, Unindexed(grid), gridVertices, "wavy grid, unindexed");
  std::vector<vtkIdType> unused;
  Compare(check, WithUnusedPoints(Unindexed(grid), unused), gridVertices,
    "wavy grid, unindexed, two points unused", unused);
  Compare(
    check, WithUnusedPoints(grid, unused), gridVertices, "wavy grid, two points unused", unused);
  auto mirrored = dmtest::Grid(40, 30, height,
    [](double x, double y, double t[2])
    {
      t[0] = 2 * std::fabs(x - 0.5);
      t[1] = y;
    });
  Compare(check, mirrored, mirrored->GetNumberOfPoints(), "mirrored grid");

  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(32);
  vtkNew<vtkTextureMapToSphere> map;
  map->SetInputConnection(sphere->GetOutputPort());
  map->PreventSeamOff();
  map->Update();
  vtkPolyData* textured = vtkPolyData::SafeDownCast(map->GetOutput());
  Compare(check, textured, textured->GetNumberOfPoints(), "sphere");
  return check.Result();
}
