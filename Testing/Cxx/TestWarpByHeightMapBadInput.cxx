// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Bad input to vtkWarpByHeightMap: each case gives a clear message, no crash, and no NaN
// in the output.
#include "DetailMappingTestUtilities.h"

#include "vtkAlgorithmOutput.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkWarpByHeightMap.h"

#include <cmath>
#include <limits>

namespace
{
// A small plane with points, normals and texture coordinates in [0, 1].
vtkSmartPointer<vtkPolyData> MakePlane()
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(8, 8);
  plane->SetOrigin(0, 0, 0);
  plane->SetPoint1(1, 0, 0);
  plane->SetPoint2(0, 1, 0);
  plane->Update();
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(plane->GetOutput());
  return copy;
}

vtkSmartPointer<vtkImageData> Ramp()
{
  return dmtest::MakeImage(16, 16, VTK_FLOAT, [](int i, int j) { return 0.01 * (i + 2 * j); });
}

// No NaN or infinity in the points or in the arrays the filter writes (input arrays that
// pass through are the input's business).
bool AllFinite(vtkPolyData* mesh)
{
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    if (!std::isfinite(p[0] + p[1] + p[2]))
    {
      return false;
    }
  }
  vtkPointData* pd = mesh->GetPointData();
  for (vtkDataArray* array : { pd->GetNormals(), pd->GetArray("MikkTSpaceTangents"), pd->GetArray("dPdu"),
         pd->GetArray("dPdv"), pd->GetArray("Height") })
  {
    for (vtkIdType v = 0; array && v < array->GetNumberOfValues(); ++v)
    {
      if (!std::isfinite(array->GetComponent(
            v / array->GetNumberOfComponents(), v % array->GetNumberOfComponents())))
      {
        return false;
      }
    }
  }
  return true;
}

struct Run
{
  vtkNew<vtkWarpByHeightMap> Warp;
  vtkNew<dmtest::MessageCatcher> Catcher;
  Run(vtkPolyData* mesh, vtkImageData* map)
  {
    this->Catcher->Watch(this->Warp);
    this->Warp->SetInputData(mesh);
    if (map)
    {
      this->Warp->SetHeightMapData(map);
    }
    this->Warp->OutputTangentFramesOn();
    this->Warp->OutputHeightOn();
  }
  vtkPolyData* Update()
  {
    this->Warp->Update();
    return this->Warp->GetOutput();
  }
};
}

int TestWarpByHeightMapBadInput(int, char*[])
{
  dmtest::Checker check;
  const double nan = std::numeric_limits<double>::quiet_NaN();

  {
    auto mesh = MakePlane();
    mesh->GetPointData()->SetTCoords(nullptr);
    Run run(mesh, Ramp());
    vtkPolyData* out = run.Update();
    check(run.Catcher->ErrorMentions({ "texture coordinates" }), "no texture coordinates: error");
    check(out->GetNumberOfPoints() == 0, "no texture coordinates: empty output");
  }
  {
    Run run(MakePlane(), nullptr);
    vtkPolyData* out = run.Update();
    check(run.Catcher->ErrorMentions({ "No height map", "port 1" }), "no height map: error");
    check(out->GetNumberOfPoints() == 0, "no height map: empty output");
  }
  {
    auto mesh = MakePlane();
    mesh->GetPointData()->SetNormals(nullptr);
    Run run(mesh, Ramp());
    vtkPolyData* out = run.Update();
    check(run.Catcher->Errors.empty() && run.Catcher->WarningMentions({ "no point normals" }),
      "no normals: a warning");
    check(out->GetNumberOfPoints() == mesh->GetNumberOfPoints() &&
        out->GetPointData()->GetNormals() && AllFinite(out),
      "no normals: computed, finite output with normals");
    // At (u, v) = (0.5, 0.5), away from the ramp's wrap: slopes 0.16 and 0.32 tilt +z to
    // n_z = 1 / sqrt(1 + 0.16^2 + 0.32^2).
    double n[3];
    out->GetPointData()->GetNormals()->GetTuple(4 * 9 + 4, n);
    check(std::abs(n[2] - 1.0 / std::sqrt(1 + 0.16 * 0.16 + 0.32 * 0.32)) < 1e-6,
      "no normals: the displaced normal of the computed base normal +z");
  }
  {
    vtkNew<vtkImageData> noComponents;
    noComponents->SetDimensions(4, 4, 1);
    Run run(MakePlane(), noComponents);
    vtkPolyData* out = run.Update();
    check(run.Catcher->ErrorMentions({ "no point scalars" }), "0-component map: error");
    check(out->GetNumberOfPoints() == 0, "0-component map: empty output");
  }
  {
    Run run(MakePlane(), Ramp());
    run.Warp->SetHeightComponent(1);
    vtkPolyData* out = run.Update();
    check(run.Catcher->ErrorMentions({ "HeightComponent 1", "out of range", "1 component" }),
      "HeightComponent out of range: error");
    check(out->GetNumberOfPoints() == 0, "HeightComponent out of range: empty output");
  }
  {
    auto mesh = MakePlane();
    Run run(mesh, dmtest::MakeImage(1, 1, VTK_UNSIGNED_SHORT, [](int, int) { return 65535; }));
    run.Warp->SetHeightScale(0.25);
    vtkPolyData* out = run.Update();
    bool constant = true;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      constant = constant && std::abs(out->GetPoint(i)[2] - 0.25) < 1e-7 &&
        std::abs(out->GetPointData()->GetNormals()->GetComponent(i, 2) - 1.0) < 1e-7;
    }
    check(run.Catcher->Errors.empty() && run.Catcher->Warnings.empty(), "1 x 1 map: no messages");
    check(out->GetNumberOfPoints() == mesh->GetNumberOfPoints() && constant && AllFinite(out),
      "1 x 1 map: a constant displacement with unchanged normals");
  }
  {
    auto map = dmtest::MakeImage(16, 16, VTK_FLOAT, [&](int i, int) { return i < 8 ? nan : 0.3; });
    Run run(MakePlane(), map);
    run.Warp->SetMidLevel(0.3);
    vtkPolyData* out = run.Update();
    check(
      run.Catcher->Errors.empty() && run.Catcher->WarningMentions({ "128 NaN texel", "MidLevel" }),
      "NaN heights: a warning that counts them");
    bool flat = true;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      flat = flat && std::abs(out->GetPoint(i)[2]) < 1e-7;
    }
    check(AllFinite(out) && flat, "NaN heights: treated as MidLevel, finite output");
  }
  {
    auto mesh = MakePlane();
    auto shifted = MakePlane();
    vtkDataArray* tc = shifted->GetPointData()->GetTCoords();
    for (vtkIdType i = 0; i < tc->GetNumberOfTuples(); ++i)
    {
      tc->SetComponent(i, 0, tc->GetComponent(i, 0) + 4096);
      tc->SetComponent(i, 1, tc->GetComponent(i, 1) - 8192);
    }
    Run reference(mesh, Ramp());
    Run run(shifted, Ramp());
    vtkPolyData* expected = reference.Update();
    vtkPolyData* out = run.Update();
    double worst = 0.0;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      worst = std::max(worst, std::abs(out->GetPoint(i)[2] - expected->GetPoint(i)[2]));
    }
    // The plane's coordinates k/8 stay exact in float after the shifts, and so do the
    // wrapped coordinates: the heights are the same to the bit.
    check(run.Catcher->Errors.empty() && run.Catcher->Warnings.empty() && AllFinite(out) &&
        worst == 0.0,
      "texture coordinates far outside [0, 1]: wrapped");
    tc->SetComponent(0, 0, nan);
    tc->SetComponent(1, 1, std::numeric_limits<double>::infinity());
    tc->Modified();
    run.Warp->Modified();
    out = run.Update();
    check(run.Catcher->WarningMentions({ "2 point(s)", "non-finite texture coordinates" }) &&
        AllFinite(out) && std::abs(out->GetPoint(0)[2]) < 1e-7,
      "non-finite texture coordinates: a warning, height MidLevel");
  }
  {
    // Integer points (and points that are not plain float or double arrays) come out double.
    auto mesh = MakePlane();
    vtkNew<vtkPoints> integers;
    integers->SetDataTypeToInt();
    integers->DeepCopy(mesh->GetPoints());
    mesh->SetPoints(integers);
    Run run(mesh, dmtest::MakeImage(1, 1, VTK_FLOAT, [](int, int) { return 0.5; }));
    vtkPolyData* out = run.Update();
    check(run.Catcher->Errors.empty() && out->GetPoints() &&
        out->GetPoints()->GetDataType() == VTK_DOUBLE && out->GetPoint(0)[2] == 0.5 &&
        AllFinite(out),
      "integer points: displaced as double");
  }
  {
    vtkNew<vtkPolyData> empty;
    Run run(empty, Ramp());
    vtkPolyData* out = run.Update();
    check(run.Catcher->Errors.empty() && out->GetNumberOfPoints() == 0, "empty mesh: empty output");
  }
  {
    vtkNew<vtkWarpByHeightMap> warp;
    vtkNew<dmtest::MessageCatcher> catcher;
    catcher->Watch(warp);
    catcher->Watch(warp->GetExecutive());
    warp->SetInputData(Ramp()); // an image, not a vtkPolyData
    warp->SetHeightMapData(Ramp());
    warp->Update();
    check(!catcher->Errors.empty() && catcher->ErrorMentions({ "vtkPolyData" }),
      "non-polydata input: rejected by the pipeline");
  }
  {
    auto mesh = MakePlane();
    Run run(mesh, nullptr);
    run.Warp->SetHeightSourceToPointScalars();
    vtkPolyData* out = run.Update();
    check(run.Catcher->ErrorMentions({ "no point scalars" }) && out->GetNumberOfPoints() == 0,
      "point-scalar mode without scalars: error");
    vtkNew<vtkFloatArray> heights;
    heights->SetNumberOfTuples(mesh->GetNumberOfPoints());
    heights->Fill(0.5);
    heights->SetValue(3, static_cast<float>(nan));
    mesh->GetPointData()->SetScalars(heights);
    run.Catcher->Clear();
    out = run.Update();
    check(run.Catcher->Errors.empty() &&
        run.Catcher->WarningMentions({ "1 point(s)", "non-finite heights" }) && AllFinite(out) &&
        out->GetPoint(3)[2] == 0.0 && out->GetPoint(4)[2] == 0.5f,
      "NaN point scalars: a warning, treated as MidLevel");
  }
  return check.Result();
}
