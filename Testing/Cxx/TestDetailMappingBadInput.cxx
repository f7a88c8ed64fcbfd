// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Inconsistent input, one class at a time, through every filter that reads it: point arrays
// shorter than the points, cell ids past the end, images whose scalars do not cover their
// extent, non-finite settings, NaN and infinite points, and the finite values whose
// arithmetic overflows that fuzzing found (points too far for Embree, derivatives beyond
// float, heights beyond float). Each inconsistency is an error (the filter returns 0 with
// an empty output); non-finite data values are a warning and never reach the output.
// Nothing crashes.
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
#include <vector>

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
    // Where the warp reads no cell (input normals, and dP/du and dP/dv given in texture mode
    // or normals not recomputed), the cells pass through unread and unchecked, as in
    // vtkWarpScalar: no error, and the same points as from the sound mesh.
    auto framed = [](bool broken)
    {
      auto mesh = Plane();
      for (const char* name : { "dPdu", "dPdv" })
      {
        vtkNew<vtkFloatArray> d;
        d->SetName(name);
        d->SetNumberOfComponents(3);
        d->SetNumberOfTuples(mesh->GetNumberOfPoints());
        for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
        {
          d->SetTuple3(p, name[3] == 'u', name[3] == 'v', 0.0);
        }
        mesh->GetPointData()->AddArray(d);
      }
      if (broken)
      {
        BreakCell(mesh);
      }
      return mesh;
    };
    for (const bool recompute : { true, false })
    {
      const std::string what = std::string("vtkWarpByHeightMap, cell id past the end, ") +
        (recompute ? "dPdu and dPdv given" : "normals not recomputed");
      vtkPolyData* outputs[2];
      vtkNew<vtkWarpByHeightMap> warps[2];
      vtkNew<dmtest::MessageCatcher> catcher;
      for (int broken = 0; broken < 2; ++broken)
      {
        catcher->Watch(warps[broken]);
        warps[broken]->SetInputData(framed(broken));
        warps[broken]->SetHeightMapData(Ramp());
        warps[broken]->SetRecomputeNormals(recompute);
        warps[broken]->Update();
        outputs[broken] = warps[broken]->GetOutput();
      }
      vtkDataArray* a = outputs[0]->GetPoints()->GetData();
      vtkDataArray* b = outputs[1]->GetPoints()->GetData();
      bool same =
        a->GetNumberOfTuples() == 81 && b->GetNumberOfTuples() == 81 && a->GetRange(2)[1] > 0.0;
      for (vtkIdType v = 0; same && v < 3 * 81; ++v)
      {
        same = a->GetComponent(v / 3, v % 3) == b->GetComponent(v / 3, v % 3);
      }
      check(catcher->Errors.empty() && same, what + ": no error, the same warped points");
      check(outputs[1]->GetPolys() ==
          vtkPolyData::SafeDownCast(warps[1]->GetInputDataObject(0, 0))->GetPolys(),
        what + ": the cells passed through");
    }
    // Point-scalar mode derives the height's derivatives from the triangles: checked.
    auto mesh = framed(true);
    vtkNew<vtkFloatArray> heights;
    heights->SetName("h");
    heights->SetNumberOfTuples(mesh->GetNumberOfPoints());
    heights->Fill(0.5);
    mesh->GetPointData()->SetScalars(heights);
    vtkNew<vtkWarpByHeightMap> warp;
    warp->SetInputData(mesh);
    warp->SetHeightSourceToPointScalars();
    ExpectError(
      check, warp, "point id 1000", "vtkWarpByHeightMap, point scalars, cell id past the end");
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
  // The baker, with point 40 of the low-poly and of the high-poly plane moved to `low` and
  // `high`: one warning that mentions `needles`, no error, and finite maps.
  const auto expectSkipped = [&](const glm::dvec3& low, const glm::dvec3& high,
                               const std::vector<std::string>& needles, const std::string& what)
  {
    auto lowPlane = Plane();
    lowPlane->GetPoints()->SetPoint(40, low.x, low.y, low.z);
    auto highPlane = Plane(0.1);
    highPlane->GetPoints()->SetPoint(40, high.x, high.y, high.z);
    vtkNew<dmtest::MessageCatcher> catcher;
    auto baker = Baker(lowPlane, highPlane);
    catcher->Watch(baker);
    baker->Update();
    vtkImageData* maps = baker->GetOutput();
    check(catcher->Errors.empty() && catcher->WarningMentions(needles),
      "vtkNormalMapBaker, " + what + ": one warning");
    check(maps->GetNumberOfPoints() == 256 && Finite(maps->GetPointData()->GetScalars()) &&
        Finite(maps->GetPointData()->GetArray("Height")) && baker->GetNumberOfCoveredTexels() > 0,
      "vtkNormalMapBaker, " + what + ": finite maps, texels covered");
  };
  expectSkipped({ NaN, 0.5, 0.0 }, { Inf, 0.5, 0.1 },
    { "low-poly", "high-poly", "NaN or infinite" }, "NaN low-poly and Inf high-poly points");
  // Finite points too far for Embree (FuzzBaker's regress-far-coordinates): a ray from or
  // towards a point beyond 1e15 is invalid as a float ray, and Embree asserts. They are
  // skipped like non-finite points, in the same warning.
  expectSkipped({ 0.5, 0.5, 1e30 }, { 0.5, 0.5, 1e30 },
    { "Skipped 6 low-poly and 6 high-poly triangle(s)", "or points beyond 1e+15" },
    "low-poly and high-poly points at 1e30");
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

  // Finite coordinates whose derivatives overflow float (FuzzMeshToWarp's
  // regress-obj-overflowing-derivatives): a plane 3e38 wide (float's largest is 3.4e38)
  // whose texture coordinates span 1, so that each triangle's dP/du fits in float but a
  // point's weighted sum of them does not (vtkTangentFrames), and the same plane with
  // texture coordinates spanning 0.5, so that dP/du is 6e38 (vtkWarpByHeightMap, which sums
  // in double). Such derivatives are written as zero, as a point's without UV area are, and
  // the tangents keep their direction.
  {
    vtkNew<vtkPlaneSource> source;
    source->SetResolution(4, 4);
    source->SetOrigin(0, 0, 0);
    source->SetPoint1(3e38, 0, 0);
    source->SetPoint2(0, 3e38, 0);
    source->Update();
    vtkNew<vtkPolyData> halved;
    halved->DeepCopy(source->GetOutput());
    vtkDataArray* uv = halved->GetPointData()->GetTCoords();
    for (vtkIdType p = 0; p < uv->GetNumberOfTuples(); ++p)
    {
      uv->SetTuple2(p, 0.5 * uv->GetComponent(p, 0), 0.5 * uv->GetComponent(p, 1));
    }
    // Zero derivatives everywhere, finite frames and no message: the input is sound, only
    // float cannot hold its derivatives. `alongX`: the tangents must be along +x.
    const auto expectZeroDerivatives =
      [&](vtkAlgorithm* filter, vtkPolyData* out, bool alongX, const std::string& what)
    {
      vtkNew<dmtest::MessageCatcher> catcher;
      catcher->Watch(filter);
      filter->Update();
      vtkPointData* pd = out->GetPointData();
      vtkDataArray* t = pd->GetArray("MikkTSpaceTangents");
      vtkDataArray* du = pd->GetArray("dPdu");
      vtkDataArray* dv = pd->GetArray("dPdv");
      check(catcher->Errors.empty() && catcher->Warnings.empty(), what + ": no message");
      check(out->GetNumberOfPoints() == 25 && Finite(out->GetPoints()->GetData()) && t &&
          Finite(t) && du && Finite(du) && dv && Finite(dv) && Finite(pd->GetNormals()),
        what + ": finite output");
      check(du && dv && du->GetNumberOfTuples() == 25 && dv->GetNumberOfTuples() == 25 &&
          du->GetMaxNorm() == 0.0 && dv->GetMaxNorm() == 0.0,
        what + ": dPdu and dPdv are zero");
      if (alongX)
      {
        bool along = t != nullptr;
        for (vtkIdType p = 0; along && p < t->GetNumberOfTuples(); ++p)
        {
          along = std::abs(t->GetComponent(p, 0) - 1.0) < 1e-6;
        }
        check(along, what + ": the tangents are along +x");
      }
    };
    vtkNew<vtkTangentFrames> frames;
    frames->SetInputConnection(source->GetOutputPort());
    frames->OutputDerivativesOn();
    expectZeroDerivatives(
      frames, frames->GetOutput(), false, "vtkTangentFrames, dP/du of 3e38 a triangle");
    vtkNew<vtkWarpByHeightMap> warp;
    warp->SetInputData(halved);
    warp->SetHeightMapData(Ramp());
    warp->OutputTangentFramesOn();
    expectZeroDerivatives(warp, warp->GetOutput(), true, "vtkWarpByHeightMap, dP/du of 6e38");
  }
  // Normals whose heights exceed float's range (FuzzImageToNormalMap's
  // regress-height-overflow): slopes of 0.58 / HeightScale integrate to about 1e40 with a
  // HeightScale of 1e-40. An error, not Inf heights; 1e-30 still fits.
  {
    auto slanted = vtkSmartPointer<vtkImageData>::New();
    slanted->SetDimensions(16, 16, 1);
    slanted->AllocateScalars(VTK_FLOAT, 3);
    vtkDataArray* normals = slanted->GetPointData()->GetScalars();
    for (vtkIdType p = 0; p < 256; ++p)
    {
      normals->SetTuple3(p, -0.5, 0.0, std::sqrt(0.75));
    }
    vtkNew<vtkNormalMapToHeightMap> integrate;
    integrate->SetInputData(slanted);
    integrate->SetWrapToClamp(); // a constant slope that repeats integrates to a flat map
    integrate->SetHeightScale(1e-40);
    ExpectError(check, integrate, "The heights exceed float's range (HeightScale 1e-40",
      "vtkNormalMapToHeightMap, HeightScale 1e-40");
    vtkNew<dmtest::MessageCatcher> catcher;
    catcher->Watch(integrate);
    integrate->SetHeightScale(1e-30);
    integrate->Update();
    check(catcher->Errors.empty() && integrate->GetOutput()->GetNumberOfPoints() == 256 &&
        Finite(integrate->GetOutput()->GetPointData()->GetScalars()),
      "vtkNormalMapToHeightMap, HeightScale 1e-30: finite heights, no error");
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
