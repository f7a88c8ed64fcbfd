// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// vtkTangentFrames' weld (vtkTangentFramesWeld.h) on small point sets whose classes are
// known: which points weld, the -0/+0, NaN and Inf cases, the count of non-finite points,
// both ways of welding (a bucket per hash range, one concurrent table), and FloatView's
// conversion of non-float arrays.
#include "DetailMappingTestUtilities.h"

#include "vtkTangentFramesWeld.h"

#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"

#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace
{
using namespace detailmapping::tangentframes;

struct Points
{
  vtkNew<vtkFloatArray> Positions;
  vtkNew<vtkFloatArray> Normals;
  vtkNew<vtkFloatArray> TCoords;

  Points()
  {
    this->Positions->SetNumberOfComponents(3);
    this->Normals->SetNumberOfComponents(3);
    this->TCoords->SetNumberOfComponents(2);
  }
  void Add(float x, float y, float z, float nx, float ny, float nz, float u, float v)
  {
    const float p[3] = { x, y, z };
    const float n[3] = { nx, ny, nz };
    const float t[2] = { u, v };
    this->Positions->InsertNextTypedTuple(p);
    this->Normals->InsertNextTypedTuple(n);
    this->TCoords->InsertNextTypedTuple(t);
  }
};

enum class Way
{
  Buckets,
  Table,
  Execute
};

const char* Name(Way way)
{
  return way == Way::Buckets ? "WeldInBuckets" : (way == Way::Table ? "WeldInTable" : "Execute");
}

// Welds the points the given way; `triangles` only steers Execute's choice.
void RunWeld(Welder& weld, Points& points, Way way, vtkIdType triangles)
{
  const FloatView positions(points.Positions, 3);
  const FloatView normals(points.Normals, 3);
  const FloatView tcoords(points.TCoords, 2);
  MeshView mesh;
  mesh.NumberOfPoints = points.Positions->GetNumberOfTuples();
  mesh.NumberOfTriangles = triangles;
  mesh.Points = &positions;
  mesh.Normals = &normals;
  mesh.TCoords = &tcoords;
  switch (way)
  {
    case Way::Buckets:
      weld.WeldInBuckets(mesh);
      break;
    case Way::Table:
      weld.WeldInTable(mesh);
      break;
    case Way::Execute:
      weld.Execute(mesh);
      break;
  }
}

// Checks that the weld's classes are exactly `classes` (every point in one of them).
void CheckClasses(dmtest::Checker& check, const Welder& weld,
  const std::vector<std::vector<Index>>& classes, const std::string& what)
{
  std::set<Index> representatives;
  for (const auto& members : classes)
  {
    const Index r = weld.Representative(members[0]);
    check(r >= 0, what + ": a representative is a point id");
    bool inClass = false;
    for (Index p : members)
    {
      inClass = inClass || p == r;
      check(weld.Representative(p) == r,
        what + ": point " + std::to_string(p) + " welds with point " + std::to_string(members[0]));
    }
    check(inClass,
      what + ": the representative of the class of point " + std::to_string(members[0]) +
        " is in that class");
    check(representatives.insert(r).second,
      what + ": the class of point " + std::to_string(members[0]) + " is a class of its own");
  }
}

void TestSmallSet(dmtest::Checker& check)
{
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  Points points;
  points.Add(0, 0, 0, 0, 0, 1, 0, 0);     // 0
  points.Add(0, 0, 0, 0, 0, 1, 0, 0);     // 1: as 0
  points.Add(-0.0f, 0, 0, 0, 0, 1, 0, 0); // 2: as 0, -0 is +0
  points.Add(0, 0, 0, 0, 0, 1, 1, 0);     // 3: another texture coordinate (a UV seam)
  points.Add(0, 0, 0, 0, 1, 0, 0, 0);     // 4: another normal (a crease)
  points.Add(nan, 0, 0, 0, 0, 1, 0, 0);   // 5: NaN: alone
  points.Add(nan, 0, 0, 0, 0, 1, 0, 0);   // 6: NaN: alone, not with 5
  points.Add(inf, 0, 0, 0, 0, 1, 0, 0);   // 7: Inf equals Inf
  points.Add(inf, 0, 0, 0, 0, 1, 0, 0);   // 8: as 7
  points.Add(1, 0, 0, 0, 0, 1, 0, 0);     // 9: another position
  points.Add(0, 0, 0, 0, 0, 1, 1, -0.0f); // 10: as 3
  points.Add(0, 0, 0, 0, 0, 1, 0, nan);   // 11: NaN texture coordinate: alone
  points.Add(-inf, 0, 0, 0, 0, 1, 0, 0);  // 12: -Inf equals -Inf, not Inf
  points.Add(-inf, 0, 0, 0, 0, 1, 0, 0);  // 13: as 12
  points.Add(inf, 0, 0, 0, 0, 1, 0, -nan); // 14: Inf and -NaN: alone
  points.Add(inf, 0, 0, 0, 0, 1, 0, -nan); // 15: alone, not with 14
  const std::vector<std::vector<Index>> classes = { { 0, 1, 2 }, { 3, 10 }, { 4 }, { 5 }, { 6 },
    { 7, 8 }, { 9 }, { 11 }, { 12, 13 }, { 14 }, { 15 } };
  for (Way way : { Way::Buckets, Way::Table, Way::Execute })
  {
    for (vtkIdType triangles : { vtkIdType(1), vtkIdType(100) })
    {
      Welder weld;
      RunWeld(weld, points, way, triangles);
      const std::string what =
        std::string(Name(way)) + " (" + std::to_string(triangles) + " triangles)";
      check(weld.Welded, what + ": some points weld");
      check(weld.NonFinitePoints == 9,
        what + ": 9 points have NaN or Inf, counted " + std::to_string(weld.NonFinitePoints));
      CheckClasses(check, weld, classes, what);
    }
  }
}

void TestDistinct(dmtest::Checker& check)
{
  Points points;
  for (int i = 0; i < 50; ++i)
  {
    points.Add(static_cast<float>(i), 0, 0, 0, 0, 1, 0, 0);
  }
  for (Way way : { Way::Buckets, Way::Table })
  {
    Welder weld;
    RunWeld(weld, points, way, 0);
    bool identity = true;
    for (Index i = 0; i < 50; ++i)
    {
      identity = identity && weld.Representative(i) == i;
    }
    check(!weld.Welded, std::string(Name(way)) + ": distinct points do not weld");
    check(identity, std::string(Name(way)) + ": each distinct point represents itself");
    check(weld.NonFinitePoints == 0, std::string(Name(way)) + ": no point is non-finite");
  }
}

// Enough points for several buckets (WeldInBuckets puts at most 2048 in one) and for a
// threaded table: point i has the key of point i % 3001.
void TestLargeSet(dmtest::Checker& check)
{
  constexpr int Distinct = 3001;
  constexpr int Count = 20000;
  Points points;
  for (int i = 0; i < Count; ++i)
  {
    const int k = i % Distinct;
    points.Add(static_cast<float>(k % 61), static_cast<float>(k / 61), 0.5f, 0, 0, 1,
      0.25f * static_cast<float>(k % 7), 0);
  }
  for (Way way : { Way::Buckets, Way::Table })
  {
    Welder weld;
    RunWeld(weld, points, way, 0);
    bool same = true;
    std::set<Index> representatives;
    for (int i = 0; i < Count; ++i)
    {
      same = same && weld.Representative(i) == weld.Representative(i % Distinct);
      same = same && weld.Representative(i) % Distinct == i % Distinct;
      representatives.insert(weld.Representative(i));
    }
    check(weld.Welded, std::string(Name(way)) + ": repeated points weld");
    check(same, std::string(Name(way)) + ": each point welds with the points of its key");
    check(representatives.size() == static_cast<size_t>(Distinct),
      std::string(Name(way)) + ": " + std::to_string(Distinct) + " classes, found " +
        std::to_string(representatives.size()));
  }
}

// A FloatView of a non-float array is a converted copy, through double as GetComponent.
void TestFloatView(dmtest::Checker& check)
{
  vtkNew<vtkDoubleArray> doubles;
  doubles->SetNumberOfComponents(3);
  doubles->InsertNextTuple3(0.1, -2.5, 1e300);
  doubles->InsertNextTuple3(1.0 / 3.0, 0, -0.0);
  const FloatView view(doubles, 2);
  check(view.Pointer(0)[0] == static_cast<float>(0.1) && view.Pointer(0)[1] == -2.5f,
    "FloatView converts doubles to the nearest floats");
  check(view.Pointer(1)[0] == static_cast<float>(1.0 / 3.0) && view.Pointer(1)[1] == 0.0f,
    "FloatView keeps the first two of three components, in order");
  vtkNew<vtkIntArray> ints;
  ints->SetNumberOfComponents(3);
  ints->InsertNextTuple3(16777217, -3, 7);
  const FloatView intView(ints, 3);
  check(intView.Vec3(0) == glm::vec3(static_cast<float>(16777217.0), -3.0f, 7.0f),
    "FloatView converts ints through double");
  vtkNew<vtkFloatArray> floats;
  floats->SetNumberOfComponents(4);
  floats->InsertNextTuple4(1, 2, 3, 4);
  floats->InsertNextTuple4(5, 6, 7, 8);
  const FloatView floatView(floats, 3);
  check(floatView.Pointer(1) == floats->GetPointer(4),
    "FloatView reads a float array in place, with its own stride");
}
}

int TestTangentFramesWeld(int, char*[])
{
  dmtest::Checker check;
  TestSmallSet(check);
  TestDistinct(check);
  TestLargeSet(check);
  TestFloatView(check);
  return check.Result();
}
