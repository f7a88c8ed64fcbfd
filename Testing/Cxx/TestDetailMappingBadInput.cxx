// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Inconsistent input, one class at a time, through every filter that reads it: point arrays
// shorter than the points, cell ids past the end, images whose scalars do not cover their
// extent, non-finite settings, NaN and infinite points. Each inconsistency is an error
// (the filter returns 0 with an empty output); non-finite data values are a warning and
// never reach the output. Nothing crashes.
#include "DetailMappingTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkHeightMapToNormalMap.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkNormalMapBaker.h"
#include "vtkNormalMapToHeightMap.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSeamPreservingDecimation.h"
#include "vtkTangentFrames.h"
#include "vtkWarpByHeightMap.h"

#include <cmath>
#include <limits>
#include <string>

namespace
{
const double NaN = std::numeric_limits<double>::quiet_NaN();
const double Inf = std::numeric_limits<double>::infinity();

// An 8 x 8 plane (81 points) with normals, texture coordinates and MikkTSpace tangents.
vtkSmartPointer<vtkPolyData> Plane(double z = 0.0)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(8, 8);
  plane->SetOrigin(0, 0, z);
  plane->SetPoint1(1, 0, z);
  plane->SetPoint2(0, 1, z);
  vtkNew<vtkTangentFrames> frames;
  frames->SetInputConnection(plane->GetOutputPort());
  frames->Update();
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(frames->GetOutput());
  return copy;
}

// `array` (of `mesh`'s point data) with its last tuple cut off.
void Shorten(vtkPolyData* mesh, const char* name)
{
  vtkDataArray* array = mesh->GetPointData()->GetArray(name);
  array->SetNumberOfTuples(mesh->GetNumberOfPoints() - 1);
}

// `mesh` with one of its triangles naming point 1000.
void BreakCell(vtkPolyData* mesh)
{
  vtkIdType npts;
  const vtkIdType* ids;
  mesh->GetPolys()->GetCellAtId(3, npts, ids);
  vtkIdType broken[3] = { ids[0], 1000, ids[2] };
  mesh->GetPolys()->ReplaceCellAtId(3, 3, broken);
}

vtkSmartPointer<vtkImageData> Ramp()
{
  return dmtest::MakeImage(16, 16, VTK_FLOAT, [](int i, int j) { return 0.01 * (i + 2 * j); });
}

// An image of 16 x 16 texels with scalars of only 100 tuples.
vtkSmartPointer<vtkImageData> ShortImage(int components)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(16, 16, 1);
  vtkNew<vtkFloatArray> scalars;
  scalars->SetNumberOfComponents(components);
  scalars->SetNumberOfTuples(100);
  scalars->Fill(0.5);
  image->GetPointData()->SetScalars(scalars);
  return image;
}

bool Finite(vtkDataArray* array)
{
  for (vtkIdType v = 0; array && v < array->GetNumberOfValues(); ++v)
  {
    if (!std::isfinite(array->GetComponent(
          v / array->GetNumberOfComponents(), v % array->GetNumberOfComponents())))
    {
      return false;
    }
  }
  return true;
}

// Runs `filter` and checks that it reported an error mentioning `needle` and left its
// output (an image or a mesh) empty.
void ExpectError(
  dmtest::Checker& check, vtkAlgorithm* filter, const std::string& needle, const std::string& what)
{
  vtkNew<dmtest::MessageCatcher> catcher;
  catcher->Watch(filter);
  filter->Update();
  vtkDataSet* output = vtkDataSet::SafeDownCast(filter->GetOutputDataObject(0));
  const bool reported = catcher->ErrorMentions({ needle });
  check(reported, what + ": an error that mentions \"" + needle + "\"");
  if (!reported)
  {
    for (const auto& text : catcher->Errors)
    {
      std::cerr << "  error: " << text << "\n";
    }
  }
  check(output && output->GetNumberOfPoints() == 0, what + ": empty output");
}

// ExpectError for vtkTangentFrames and for vtkWarpByHeightMap (on Ramp()) on `mesh`.
void ExpectFramesAndWarpError(
  dmtest::Checker& check, vtkPolyData* mesh, const std::string& needle, const std::string& what)
{
  vtkNew<vtkTangentFrames> frames;
  frames->SetInputData(mesh);
  ExpectError(check, frames, needle, "vtkTangentFrames, " + what);
  vtkNew<vtkWarpByHeightMap> warp;
  warp->SetInputData(mesh);
  warp->SetHeightMapData(Ramp());
  ExpectError(check, warp, needle, "vtkWarpByHeightMap, " + what);
}

vtkSmartPointer<vtkNormalMapBaker> Baker(vtkPolyData* low, vtkPolyData* high)
{
  auto baker = vtkSmartPointer<vtkNormalMapBaker>::New();
  baker->SetLowPolyData(low);
  baker->SetHighPolyData(high);
  baker->SetResolution(16, 16);
  baker->SetMaxRayDistance(0.5);
  return baker;
}
}

int TestDetailMappingBadInput(int, char*[])
{
  dmtest::Checker check;

  // Class 1: point arrays shorter than the points (an OBJ file with an unused vertex).
  for (const char* name : { "Normals", "TextureCoordinates", "MikkTSpaceTangents" })
  {
    const std::string what = std::string("short ") + name;
    {
      auto mesh = Plane();
      Shorten(mesh, name);
      vtkNew<vtkTangentFrames> frames;
      frames->SetInputData(mesh);
      ExpectError(check, frames, "tuples for 81 points", "vtkTangentFrames, " + what);
    }
    {
      auto mesh = Plane();
      Shorten(mesh, name);
      vtkNew<vtkWarpByHeightMap> warp;
      warp->SetInputData(mesh);
      warp->SetHeightMapData(Ramp());
      ExpectError(check, warp, "tuples for 81 points", "vtkWarpByHeightMap, " + what);
    }
    {
      auto mesh = Plane();
      Shorten(mesh, name);
      vtkNew<vtkSeamPreservingDecimation> decimate;
      decimate->SetInputData(mesh);
      decimate->SetTargetNumberOfTriangles(10);
      ExpectError(check, decimate, "tuples for 81 points", "vtkSeamPreservingDecimation, " + what);
    }
    {
      auto low = Plane();
      Shorten(low, name);
      auto baker = Baker(low, Plane(0.1));
      ExpectError(check, baker, "tuples for 81 points", "vtkNormalMapBaker low-poly, " + what);
    }
  }
  {
    auto high = Plane(0.1);
    Shorten(high, "Normals");
    auto baker = Baker(Plane(), high);
    ExpectError(check, baker, "high-poly", "vtkNormalMapBaker, short high-poly normals");
  }

  // Class 2: cell ids past the end.
  {
    auto mesh = Plane();
    BreakCell(mesh);
    ExpectFramesAndWarpError(check, mesh, "point id 1000", "cell id past the end");
    vtkNew<vtkSeamPreservingDecimation> decimate;
    decimate->SetInputData(mesh);
    ExpectError(
      check, decimate, "point id 1000", "vtkSeamPreservingDecimation, cell id past the end");
    auto lowBaker = Baker(mesh, Plane(0.1));
    ExpectError(check, lowBaker, "point id 1000", "vtkNormalMapBaker, low-poly cell id");
    auto highBaker = Baker(Plane(), mesh);
    ExpectError(check, highBaker, "point id 1000", "vtkNormalMapBaker, high-poly cell id");
  }
  {
    // A polygon of 2 points (fuzzing found it in a .vtp): vtkPolyData cannot build its cell
    // map, and vtkPolyDataNormals, which the warp runs without input normals, read a null
    // pointer.
    auto mesh = Plane();
    mesh->GetPointData()->SetNormals(nullptr);
    const vtkIdType pair[2] = { 0, 1 };
    mesh->GetPolys()->InsertNextCell(2, pair);
    ExpectFramesAndWarpError(check, mesh, "a polygon of 2 point(s)", "a 2-point polygon");
  }

  // Class 3: images whose scalars do not cover their extent.
  {
    vtkNew<vtkNormalMapToHeightMap> integrate;
    integrate->SetInputData(ShortImage(3));
    ExpectError(check, integrate, "100 tuples for 256 points", "vtkNormalMapToHeightMap, short");
    vtkNew<vtkHeightMapToNormalMap> differentiate;
    differentiate->SetInputData(ShortImage(1));
    ExpectError(
      check, differentiate, "100 tuples for 256 points", "vtkHeightMapToNormalMap, short");
    vtkNew<vtkWarpByHeightMap> warp;
    warp->SetInputData(Plane());
    warp->SetHeightMapData(ShortImage(1));
    ExpectError(check, warp, "100 tuples for 256 points", "vtkWarpByHeightMap, short map");
  }

  // Class 4: settings that are not finite, or too large for the arithmetic.
  for (double bad : { NaN, Inf, -Inf, 1e30 })
  {
    const std::string value = std::to_string(bad);
    vtkNew<vtkWarpByHeightMap> warp;
    warp->SetInputData(Plane());
    warp->SetHeightMapData(Ramp());
    warp->SetHeightScale(bad);
    ExpectError(check, warp, "HeightScale", "vtkWarpByHeightMap, HeightScale " + value);
    warp->SetHeightScale(1.0);
    warp->SetMidLevel(bad);
    ExpectError(check, warp, "MidLevel", "vtkWarpByHeightMap, MidLevel " + value);
    auto baker = Baker(Plane(), Plane(0.1));
    baker->SetMaxRayDistance(bad);
    ExpectError(check, baker, "MaxRayDistance", "vtkNormalMapBaker, MaxRayDistance " + value);
    if (!std::isfinite(bad))
    {
      vtkNew<vtkHeightMapToNormalMap> differentiate;
      differentiate->SetInputData(Ramp());
      differentiate->SetHeightScale(bad);
      ExpectError(check, differentiate, "HeightScale", "vtkHeightMapToNormalMap, " + value);
    }
  }

  // Class 5: NaN and infinite data values: skipped or repaired with one warning, and the
  // output is finite.
  {
    auto low = Plane();
    low->GetPoints()->SetPoint(40, NaN, 0.5, 0.0);
    auto high = Plane(0.1);
    high->GetPoints()->SetPoint(40, Inf, 0.5, 0.1);
    vtkNew<dmtest::MessageCatcher> catcher;
    auto baker = Baker(low, high);
    catcher->Watch(baker);
    baker->Update();
    vtkImageData* maps = baker->GetOutput();
    check(catcher->Errors.empty() &&
        catcher->WarningMentions({ "low-poly", "high-poly", "NaN or infinite" }),
      "vtkNormalMapBaker, NaN low-poly and Inf high-poly points: one warning");
    check(maps->GetNumberOfPoints() == 256 && Finite(maps->GetPointData()->GetScalars()) &&
        Finite(maps->GetPointData()->GetArray("Height")) && baker->GetNumberOfCoveredTexels() > 0,
      "vtkNormalMapBaker, NaN low-poly and Inf high-poly points: finite maps, texels covered");
  }
  for (double bad : { NaN, Inf, -Inf, 1e300 })
  {
    auto map = dmtest::MakeImage(
      16, 16, VTK_DOUBLE, [&](int i, int j) { return i == 3 && j == 5 ? bad : 0.01 * i; });
    vtkNew<dmtest::MessageCatcher> catcher;
    vtkNew<vtkHeightMapToNormalMap> differentiate;
    catcher->Watch(differentiate);
    differentiate->SetInputData(map);
    differentiate->SetOutputEncoding(vtkHeightMapToNormalMap::FLOAT);
    differentiate->Update();
    check(catcher->WarningMentions({ "1 NaN texel" }) &&
        Finite(differentiate->GetOutput()->GetPointData()->GetScalars()),
      "vtkHeightMapToNormalMap, a height of " + std::to_string(bad) +
        ": one warning, finite normals");
  }
  for (double bad : { NaN, Inf })
  {
    auto mesh = Plane();
    mesh->GetPoints()->SetPoint(40, 0.5, bad, 0.0);
    vtkNew<dmtest::MessageCatcher> catcher;
    vtkNew<vtkWarpByHeightMap> warp;
    catcher->Watch(warp);
    warp->SetInputData(mesh);
    warp->SetHeightMapData(Ramp());
    warp->OutputTangentFramesOn();
    warp->OutputHeightOn();
    warp->Update();
    vtkPolyData* out = warp->GetOutput();
    vtkPointData* pd = out->GetPointData();
    check(catcher->Errors.empty() && catcher->WarningMentions({ "1 point(s)", "NaN or infinite" }),
      "vtkWarpByHeightMap, a non-finite point: one warning");
    check(out->GetNumberOfPoints() == 81 && Finite(out->GetPoints()->GetData()) &&
        Finite(pd->GetNormals()) && Finite(pd->GetArray("MikkTSpaceTangents")) &&
        Finite(pd->GetArray("Height")),
      "vtkWarpByHeightMap, a non-finite point: finite output");
  }

  // Class 6: settings that leave nothing: a warning, not silence.
  for (vtkIdType target : { 0, -5 })
  {
    vtkNew<dmtest::MessageCatcher> catcher;
    vtkNew<vtkSeamPreservingDecimation> decimate;
    catcher->Watch(decimate);
    decimate->SetInputData(Plane());
    decimate->SetTargetNumberOfTriangles(target);
    decimate->Update();
    check(decimate->GetOutput()->GetNumberOfPolys() > 0 ||
        catcher->WarningMentions({ "no triangles left" }),
      "vtkSeamPreservingDecimation, TargetNumberOfTriangles " + std::to_string(target) +
        ": triangles, or a warning");
  }
  // Class 7: no size limits. The baker estimates its memory before allocating and refuses
  // a bake above MaximumMemory, with the estimate in the message.
  {
    auto baker = Baker(Plane(), Plane(0.1));
    check(baker->GetMaximumMemory() > 0, "vtkNormalMapBaker, MaximumMemory defaults to RAM");
    baker->SetMaximumMemory(1);
    ExpectError(check, baker, "above MaximumMemory (1)", "vtkNormalMapBaker, MaximumMemory 1");
    const vtkTypeInt64 small = baker->GetEstimatedMemory();
    check(small > 16 * 16 * 190 && small < (vtkTypeInt64(16) << 20),
      "vtkNormalMapBaker, a 16 x 16 bake is estimated at " + std::to_string(small) + " bytes");
    baker->SetResolution(16384, 16384);
    baker->SetSamplesPerTexel(4);
    baker->SetMaximumMemory(vtkTypeInt64(8) << 30);
    ExpectError(check, baker, "estimated", "vtkNormalMapBaker, a 16384^2 bake under 8 GiB");
    check(baker->GetEstimatedMemory() > (vtkTypeInt64(40) << 30),
      "vtkNormalMapBaker, a 16384^2 bake is estimated above 40 GiB");
    baker->SetResolution(16, 16);
    baker->SetSamplesPerTexel(1);
    baker->SetMaximumMemory(small);
    baker->Update();
    check(baker->GetOutput()->GetNumberOfPoints() == 16 * 16,
      "vtkNormalMapBaker, a bake of exactly MaximumMemory runs");
  }
  return check.Result();
}
