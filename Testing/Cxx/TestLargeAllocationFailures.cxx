// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Memory that runs out inside the filters that work in large blocks (vtkTangentFrames,
// vtkWarpByHeightMap, vtkHeightMapToNormalMap and vtkNormalMapToHeightMap): for each case,
// every one of its large blocks in turn is refused
// (detailmapping::FailLargeAllocationsAfter), and each run must then give an error about
// memory and an empty output, or else the output of the run without refusals, bit for bit.
// No crash, and no use of a null block (the sanitizer lanes run this test too).
#include "DetailMappingLargeArray.h"
#include "DetailMappingTestMeshes.h"
#include "DetailMappingTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkHeightMapToNormalMap.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkNormalMapToHeightMap.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkShrinkPolyData.h"
#include "vtkTangentFrames.h"
#include "vtkWarpByHeightMap.h"

#include <cmath>
#include <cstring>
#include <functional>
#include <iostream>
#include <string>

namespace
{
namespace dm = detailmapping;

// A case: its name, and a new filter set up on its input for each run.
struct Case
{
  std::string Name;
  std::function<vtkSmartPointer<vtkAlgorithm>()> Make;
};

// Whether two arrays hold the same values, bit for bit.
bool SameArray(vtkDataArray* a, vtkDataArray* b)
{
  if (!a || !b)
  {
    return a == b;
  }
  const vtkIdType values = a->GetNumberOfValues();
  return a->GetDataType() == b->GetDataType() &&
    a->GetNumberOfComponents() == b->GetNumberOfComponents() && values == b->GetNumberOfValues() &&
    (values == 0 ||
      std::memcmp(a->GetVoidPointer(0), b->GetVoidPointer(0),
        static_cast<size_t>(values) * a->GetDataTypeSize()) == 0);
}

// The same points, cells and point arrays, bit for bit.
bool SameOutput(vtkDataSet* a, vtkDataSet* b)
{
  if (a->GetNumberOfPoints() != b->GetNumberOfPoints() ||
    a->GetNumberOfCells() != b->GetNumberOfCells() ||
    a->GetPointData()->GetNumberOfArrays() != b->GetPointData()->GetNumberOfArrays())
  {
    return false;
  }
  vtkPointSet* pa = vtkPointSet::SafeDownCast(a);
  vtkPointSet* pb = vtkPointSet::SafeDownCast(b);
  if (pa && a->GetNumberOfPoints() > 0 &&
    !(pb && SameArray(pa->GetPoints()->GetData(), pb->GetPoints()->GetData())))
  {
    return false;
  }
  for (int i = 0; i < a->GetPointData()->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* array = a->GetPointData()->GetArray(i);
    if (!array || !array->GetName() ||
      !SameArray(array, b->GetPointData()->GetArray(array->GetName())))
    {
      return false;
    }
  }
  return true;
}

// Each triangle with points of its own (copies of its corners' values).
vtkSmartPointer<vtkPolyData> Unindexed(vtkPolyData* mesh)
{
  vtkNew<vtkShrinkPolyData> shrink;
  shrink->SetShrinkFactor(1.0);
  shrink->SetInputData(mesh);
  shrink->Update();
  auto soup = vtkSmartPointer<vtkPolyData>::New();
  soup->DeepCopy(shrink->GetOutput());
  return soup;
}

vtkSmartPointer<vtkImageData> Bumps()
{
  return dmtest::MakeImage(64, 32, VTK_FLOAT,
    [](int i, int j) { return 0.5 + 0.5 * std::sin(0.4 * i) * std::cos(0.3 * j); });
}

vtkSmartPointer<vtkAlgorithm> Frames(vtkPolyData* input)
{
  auto frames = vtkSmartPointer<vtkTangentFrames>::New();
  frames->OutputDerivativesOn();
  frames->GenerateVTKTangentsOn();
  frames->SetInputData(input);
  return frames;
}

vtkSmartPointer<vtkAlgorithm> Warp(vtkPolyData* input, bool texture)
{
  auto warp = vtkSmartPointer<vtkWarpByHeightMap>::New();
  warp->SetInputData(input);
  if (texture)
  {
    warp->SetHeightMapData(Bumps());
  }
  else
  {
    warp->SetHeightSourceToPointScalars();
  }
  warp->SetHeightScale(0.05);
  warp->OutputTangentFramesOn();
  warp->OutputHeightOn();
  return warp;
}

vtkSmartPointer<vtkAlgorithm> ToNormals(int encoding)
{
  auto normals = vtkSmartPointer<vtkHeightMapToNormalMap>::New();
  normals->SetInputData(Bumps());
  normals->SetOutputEncoding(encoding);
  return normals;
}

vtkSmartPointer<vtkAlgorithm> ToHeights()
{
  vtkNew<vtkHeightMapToNormalMap> normals;
  normals->SetInputData(Bumps());
  normals->Update();
  auto heights = vtkSmartPointer<vtkNormalMapToHeightMap>::New();
  heights->SetInputData(normals->GetOutput());
  return heights;
}
}

int TestLargeAllocationFailures(int, char*[])
{
  dmtest::Checker check;
  const vtkSmartPointer<vtkPolyData> sphere = dmtest::TexturedSphere(48, 32);
  const vtkSmartPointer<vtkPolyData> soup = Unindexed(sphere);
  // A grid whose texture is mirrored at x = 0.5: the frames there split into new points.
  const vtkSmartPointer<vtkPolyData> mirrored = dmtest::Grid(
    16, 16, [](double x, double y) { return 0.05 * std::sin(6 * x) * std::cos(5 * y); },
    [](double x, double y, double uv[2])
    {
      uv[0] = std::abs(x - 0.5);
      uv[1] = y;
    });
  // The sphere with dP/du and dP/dv, for the warp that reads them.
  vtkSmartPointer<vtkPolyData> framed;
  {
    vtkSmartPointer<vtkAlgorithm> frames = Frames(sphere);
    frames->Update();
    framed = vtkPolyData::SafeDownCast(frames->GetOutputDataObject(0));
  }
  // The sphere with point scalars, for the point-scalar warp.
  auto scalars = vtkSmartPointer<vtkPolyData>::New();
  scalars->DeepCopy(sphere);
  {
    vtkNew<vtkFloatArray> heights;
    heights->SetName("Height");
    heights->SetNumberOfTuples(scalars->GetNumberOfPoints());
    for (vtkIdType i = 0; i < scalars->GetNumberOfPoints(); ++i)
    {
      heights->SetValue(i, static_cast<float>(std::sin(0.37 * static_cast<double>(i))));
    }
    scalars->GetPointData()->SetScalars(heights);
  }

  const Case cases[] = {
    { "vtkTangentFrames, indexed", [&] { return Frames(sphere); } },
    { "vtkTangentFrames, unindexed", [&] { return Frames(soup); } },
    { "vtkTangentFrames, split points", [&] { return Frames(mirrored); } },
    { "vtkWarpByHeightMap, texture, defaults", [&] { return Warp(sphere, true); } },
    { "vtkWarpByHeightMap, texture, dPdu and dPdv given", [&] { return Warp(framed, true); } },
    { "vtkWarpByHeightMap, texture, unindexed", [&] { return Warp(soup, true); } },
    { "vtkWarpByHeightMap, point scalars", [&] { return Warp(scalars, false); } },
    { "vtkHeightMapToNormalMap, float", [] { return ToNormals(vtkHeightMapToNormalMap::FLOAT); } },
    { "vtkHeightMapToNormalMap, 8 bits",
      [] { return ToNormals(vtkHeightMapToNormalMap::UNSIGNED_CHAR); } },
    { "vtkNormalMapToHeightMap", [] { return ToHeights(); } },
  };
  for (const Case& c : cases)
  {
    // The run without refusals, and how many large blocks its update asks for.
    vtkSmartPointer<vtkAlgorithm> reference = c.Make();
    vtkNew<dmtest::MessageCatcher> referenceMessages;
    referenceMessages->Watch(reference);
    dm::FailLargeAllocationsAfter(-1);
    reference->Update();
    const long long blocks = dm::FailLargeAllocationsAfter(-1);
    dmtest::CheckNoMessages(check, *referenceMessages);
    vtkDataSet* expected = vtkDataSet::SafeDownCast(reference->GetOutputDataObject(0));
    check(expected && expected->GetNumberOfPoints() > 0 && blocks > 0,
      c.Name + ": without refusals, an output from large blocks (" + std::to_string(blocks) + ")");

    long long failed = 0;
    for (long long granted = 0; granted < blocks; ++granted)
    {
      vtkSmartPointer<vtkAlgorithm> filter = c.Make();
      vtkNew<dmtest::MessageCatcher> messages;
      messages->Watch(filter);
      dm::FailLargeAllocationsAfter(granted);
      filter->Update();
      dm::FailLargeAllocationsAfter(-1);
      vtkDataSet* out = vtkDataSet::SafeDownCast(filter->GetOutputDataObject(0));
      const bool reported = messages->ErrorMentions({ "Out of memory" });
      failed += reported;
      const std::string which = c.Name + ", block " + std::to_string(granted + 1) + " of " +
        std::to_string(blocks) + " refused";
      if (reported)
      {
        check(out && out->GetNumberOfPoints() == 0 && out->GetNumberOfCells() == 0,
          which + ": an error about memory and an empty output");
      }
      else
      {
        check(messages->Errors.empty() && out && SameOutput(out, expected),
          which + ": no error, and the output without refusals");
        for (const std::string& error : messages->Errors)
          std::cerr << "DBG " << error << "\n";
        std::cerr << "DBG " << out->GetNumberOfPoints() << "\n";
      }
    }
    check(failed > 0, c.Name + ": refusing its first block gives an error");
    std::cout << c.Name << ": " << blocks << " large blocks; " << failed
              << " runs with one refused reported it\n";
  }
  return check.Result();
}
