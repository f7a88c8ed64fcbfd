// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// vtkNormalMapToHeightMap: height -> normal -> height returns the heights up to a constant,
// for tiling (Repeat) and non-tiling (Clamp) maps, both green conventions, 2-component and
// 8-bit encoded normal maps; and the bad inputs.
#include "DetailMappingTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkHeightMapToNormalMap.h"
#include "vtkImageData.h"
#include "vtkImageExtractComponents.h"
#include "vtkNew.h"
#include "vtkNormalMapToHeightMap.h"
#include "vtkPointData.h"

#include <cmath>
#include <functional>

namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr int W = 128;
constexpr int H = 96;

vtkSmartPointer<vtkImageData> MakeHeightMap(const std::function<double(double, double)>& f)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(W, H, 1);
  image->AllocateScalars(VTK_FLOAT, 1);
  for (int j = 0; j < H; ++j)
  {
    for (int i = 0; i < W; ++i)
    {
      image->SetScalarComponentFromDouble(i, j, 0, 0, f((i + 0.5) / W, (j + 0.5) / H));
    }
  }
  return image;
}

// Largest difference of two height maps once each has its mean removed.
double DifferenceUpToConstant(vtkImageData* a, vtkImageData* b)
{
  vtkDataArray* x = a->GetPointData()->GetScalars();
  vtkDataArray* y = b->GetPointData()->GetScalars();
  if (!x || !y || x->GetNumberOfTuples() != y->GetNumberOfTuples())
  {
    return HUGE_VAL;
  }
  const vtkIdType n = x->GetNumberOfTuples();
  double mx = 0.0, my = 0.0;
  for (vtkIdType t = 0; t < n; ++t)
  {
    mx += x->GetComponent(t, 0) / n;
    my += y->GetComponent(t, 0) / n;
  }
  double worst = 0.0;
  for (vtkIdType t = 0; t < n; ++t)
  {
    worst = std::max(worst, std::abs((x->GetComponent(t, 0) - mx) - (y->GetComponent(t, 0) - my)));
  }
  return worst;
}

struct Settings
{
  int Wrap = vtkHeightFieldSampler::REPEAT;
  int Green = vtkHeightMapToNormalMap::OPENGL;
  int Encoding = vtkHeightMapToNormalMap::FLOAT;
  bool TwoComponents = false;
};

// heights -> normals -> heights with the same settings; also returns the inverse filter.
vtkSmartPointer<vtkImageData> RoundTrip(
  vtkImageData* heights, const Settings& s, vtkSmartPointer<vtkNormalMapToHeightMap>& inverse)
{
  vtkNew<vtkHeightMapToNormalMap> forward;
  forward->SetInputData(heights);
  forward->SetHeightScale(0.05);
  forward->SetSurfaceSize(2.0, 1.5);
  forward->SetWrap(s.Wrap);
  forward->SetGreenConvention(s.Green);
  forward->SetOutputEncoding(s.Encoding);
  vtkNew<vtkImageExtractComponents> xy;
  xy->SetInputConnection(forward->GetOutputPort());
  xy->SetComponents(0, 1);
  inverse = vtkSmartPointer<vtkNormalMapToHeightMap>::New();
  inverse->SetInputConnection(s.TwoComponents ? xy->GetOutputPort() : forward->GetOutputPort());
  inverse->SetHeightScale(0.05);
  inverse->SetSurfaceSize(2.0, 1.5);
  inverse->SetWrap(s.Wrap);
  inverse->SetGreenConvention(s.Green);
  inverse->Update();
  return inverse->GetOutput();
}
}

int TestNormalMapToHeightMap(int, char*[])
{
  dmtest::Checker check;
  // A tiling field and a non-tiling one (a slope, a parabola and a bump).
  auto tiling = MakeHeightMap(
    [](double u, double v)
    {
      return 0.5 + 0.3 * std::sin(2 * Pi * 2 * u) * std::cos(2 * Pi * 3 * v) +
        0.1 * std::cos(2 * Pi * u);
    });
  auto open = MakeHeightMap(
    [](double u, double v)
    {
      return 0.2 * v + 0.4 * (u - 0.3) * (u - 0.3) +
        0.3 * std::exp(-30 * ((u - 0.6) * (u - 0.6) + (v - 0.4) * (v - 0.4)));
    });

  struct Case
  {
    const char* Name;
    vtkImageData* Heights;
    Settings S;
    double Bound;
  };
  Settings repeat, clamp, directx, two, eight;
  clamp.Wrap = vtkHeightFieldSampler::CLAMP;
  directx.Green = vtkHeightMapToNormalMap::DIRECTX;
  two.TwoComponents = true;
  eight.Encoding = vtkHeightMapToNormalMap::UNSIGNED_CHAR;
  // Float normals invert exactly but for the solver's tolerance (1e-8 of the residual) and
  // the components the central difference cannot see (the checkerboards of a tiling map,
  // about 1e-6 of these smooth fields): 1e-5 of their range of about 1. An 8-bit normal
  // map's components are off by up to 1/255, so each slope by up to
  // (1/255) * Sw / (s W) = 1.2e-3 height units per texel; errors that add up like a random
  // walk along a row of 128 texels stay under 1.2e-3 * sqrt(128) = 1.4e-2.
  const Case cases[] = { { "repeat", tiling, repeat, 1e-5 }, { "clamp", open, clamp, 1e-5 },
    { "DirectX", tiling, directx, 1e-5 }, { "two components", tiling, two, 1e-5 },
    { "8-bit", tiling, eight, 1.4e-2 } };
  for (const Case& c : cases)
  {
    vtkSmartPointer<vtkNormalMapToHeightMap> inverse;
    vtkImageData* back = RoundTrip(c.Heights, c.S, inverse);
    vtkDataArray* scalars = back->GetPointData()->GetScalars();
    if (!check(scalars && scalars->GetDataType() == VTK_FLOAT &&
            scalars->GetNumberOfComponents() == 1 && std::string(scalars->GetName()) == "Height",
          std::string(c.Name) + ": a float \"Height\" image"))
    {
      continue;
    }
    const double error = DifferenceUpToConstant(c.Heights, back);
    std::cout << c.Name << ": " << inverse->GetNumberOfIterations()
              << " iterations, largest height error up to a constant " << error << std::endl;
    check(error < c.Bound, std::string(c.Name) + ": heights come back up to a constant");
    check(scalars->GetRange()[0] == 0.0, std::string(c.Name) + ": the lowest height is 0");
    check(inverse->GetNumberOfIterations() > 0 &&
        inverse->GetNumberOfIterations() < inverse->GetMaxIterations(),
      std::string(c.Name) + ": the solver converged");
  }

  // Bad input.
  {
    auto one = vtkSmartPointer<vtkImageData>::New();
    one->SetDimensions(4, 4, 1);
    one->AllocateScalars(VTK_FLOAT, 1);
    auto threeD = vtkSmartPointer<vtkImageData>::New();
    threeD->SetDimensions(4, 4, 3);
    threeD->AllocateScalars(VTK_FLOAT, 3);
    auto normals = vtkSmartPointer<vtkImageData>::New();
    normals->SetDimensions(4, 4, 1);
    normals->AllocateScalars(VTK_FLOAT, 3);
    normals->GetPointData()->GetScalars()->Fill(0.5);
    struct Bad
    {
      vtkImageData* Image;
      double Scale, Size;
      std::string Needle;
    };
    const Bad bads[] = { { one, 1, 1, "2 or 3 components" }, { threeD, 1, 1, "2D" },
      { normals, 0, 1, "HeightScale" }, { normals, 1, -2, "SurfaceSize" } };
    for (const Bad& bad : bads)
    {
      vtkNew<vtkNormalMapToHeightMap> inverse;
      vtkNew<dmtest::MessageCatcher> catcher;
      catcher->Watch(inverse);
      inverse->SetInputData(bad.Image);
      inverse->SetHeightScale(bad.Scale);
      inverse->SetSurfaceSize(bad.Size, 1.0);
      inverse->Update();
      check(catcher->ErrorMentions({ bad.Needle }), "an error that mentions " + bad.Needle);
      check(inverse->GetOutput()->GetNumberOfPoints() == 0, "empty output for " + bad.Needle);
    }
    // Normals at or below the horizon, and NaNs: a warning, finite heights.
    normals->SetScalarComponentFromDouble(1, 1, 0, 2, -0.5);
    normals->SetScalarComponentFromDouble(2, 2, 0, 0, std::nan(""));
    vtkNew<vtkNormalMapToHeightMap> inverse;
    vtkNew<dmtest::MessageCatcher> catcher;
    catcher->Watch(inverse);
    inverse->SetInputData(normals);
    inverse->Update();
    vtkDataArray* out = inverse->GetOutput()->GetPointData()->GetScalars();
    bool finite = out && out->GetNumberOfTuples() == 16;
    for (vtkIdType t = 0; finite && t < 16; ++t)
    {
      finite = std::isfinite(out->GetComponent(t, 0));
    }
    check(
      finite && catcher->WarningMentions({ "clamped" }), "bad normals: a warning, finite heights");
  }

  // The memory limit: by default the machine's memory; a 4 x 4 map needs 68 bytes a texel
  // (8 doubles and the float output); one byte less than that is refused, stating it.
  {
    auto normals = vtkSmartPointer<vtkImageData>::New();
    normals->SetDimensions(4, 4, 1);
    normals->AllocateScalars(VTK_FLOAT, 3);
    normals->GetPointData()->GetScalars()->Fill(0.0);
    normals->GetPointData()->GetScalars()->FillComponent(2, 1.0);
    vtkNew<vtkNormalMapToHeightMap> inverse;
    check(
      inverse->GetMaximumMemory() > (vtkTypeInt64(1) << 26) && inverse->GetEstimatedMemory() == 0,
      "MaximumMemory defaults to the machine's memory; no estimate yet");
    vtkNew<dmtest::MessageCatcher> catcher;
    catcher->Watch(inverse);
    inverse->SetInputData(normals);
    inverse->SetMaximumMemory(16 * 68 - 1);
    inverse->Update();
    check(catcher->ErrorMentions({ "1088 bytes", "MaximumMemory (1087)" }) &&
        inverse->GetEstimatedMemory() == 16 * 68 && inverse->GetOutput()->GetNumberOfPoints() == 0,
      "a map above MaximumMemory: an error stating the estimate, an empty output");
    catcher->Clear();
    inverse->SetMaximumMemory(16 * 68);
    inverse->Update();
    check(catcher->Errors.empty() && inverse->GetOutput()->GetNumberOfPoints() == 16,
      "a map at MaximumMemory is integrated");
  }
  return check.Result();
}
