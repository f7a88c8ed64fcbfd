// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// A UV sphere with spherical texture coordinates and a constant height map: every point
// moves radially by exactly s (h - m), and the recomputed normals are the input normals,
// for every interpolation and wrap mode and for float and double points.
#include "DetailMappingTestUtilities.h"

#include "vtkHeightFieldSampler.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkTextureMapToSphere.h"
#include "vtkWarpByHeightMap.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

int TestWarpByHeightMapSphere(int, char*[])
{
  dmtest::Checker check;
  const double radius = 0.5, s = 0.3, m = 0.2;
  // An unsigned char map of 204 everywhere: h = 204 / 255 = 0.8, d = 0.3 (0.8 - 0.2) = 0.18.
  auto map = dmtest::MakeImage(8, 8, VTK_UNSIGNED_CHAR, [](int, int) { return 204; });
  const double h = 204.0 / 255.0;
  const double d = s * (h - m);

  for (const int precision : { vtkAlgorithm::SINGLE_PRECISION, vtkAlgorithm::DOUBLE_PRECISION })
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(radius);
    sphere->SetThetaResolution(48);
    sphere->SetPhiResolution(24);
    sphere->SetOutputPointsPrecision(precision);
    vtkNew<vtkTextureMapToSphere> uv;
    uv->SetInputConnection(sphere->GetOutputPort());
    uv->PreventSeamOff();
    uv->AutomaticSphereGenerationOff();
    uv->SetCenter(0, 0, 0);
    uv->Update();
    vtkPolyData* input = uv->GetPolyDataOutput();
    const vtkIdType n = input->GetNumberOfPoints();
    // Rounding: positions stored in float (or double), normals stored in float.
    const double eps =
      precision == vtkAlgorithm::SINGLE_PRECISION ? std::ldexp(1.0, -24) : std::ldexp(1.0, -52);
    const double radialTolerance = 4 * eps * (radius + d) + 2 * std::ldexp(1.0, -24) * d;
    const double normalTolerance = 4 * std::ldexp(1.0, -24);

    for (const int mode : { vtkHeightFieldSampler::NEAREST, vtkHeightFieldSampler::LINEAR,
           vtkHeightFieldSampler::CUBIC })
    {
      for (const int wrap : { vtkHeightFieldSampler::REPEAT, vtkHeightFieldSampler::CLAMP,
             vtkHeightFieldSampler::MIRROR })
      {
        vtkNew<vtkWarpByHeightMap> warp;
        vtkNew<dmtest::MessageCatcher> catcher;
        catcher->Watch(warp);
        warp->SetInputData(input);
        warp->SetHeightMapData(map);
        warp->SetHeightScale(s);
        warp->SetMidLevel(m);
        warp->SetInterpolation(mode);
        warp->SetWrap(wrap);
        warp->Update();
        vtkPolyData* out = warp->GetOutput();
        check(catcher->Errors.empty() && catcher->Warnings.empty(), "no messages");
        check(out->GetNumberOfPoints() == n, "every point is output");
        check(out->GetPoints()->GetDataType() == input->GetPoints()->GetDataType(),
          "points keep their precision");
        double worstRadial = 0.0, worstDirection = 0.0, worstNormal = 0.0;
        for (vtkIdType i = 0; i < n; ++i)
        {
          const glm::dvec3 p = dmtest::Tuple3(input->GetPoints()->GetData(), i);
          const glm::dvec3 q = dmtest::Tuple3(out->GetPoints()->GetData(), i);
          worstRadial = std::max(worstRadial, std::abs(glm::length(q) - (radius + d)));
          worstDirection = std::max(worstDirection, glm::length(glm::cross(q - p, p)) / radius);
          worstNormal = std::max(worstNormal,
            glm::length(dmtest::Tuple3(out->GetPointData()->GetNormals(), i) -
              dmtest::Tuple3(input->GetPointData()->GetNormals(), i)));
        }
        check(worstRadial <= radialTolerance, "every point moves by s (h - m) from the centre");
        check(worstDirection <= radialTolerance, "every point moves radially");
        check(worstNormal <= normalTolerance, "the normals of a constant displacement are N");
        if (worstRadial > radialTolerance || worstDirection > radialTolerance ||
          worstNormal > normalTolerance)
        {
          std::printf("mode %d wrap %d: radial %.3g direction %.3g normal %.3g (tolerance %.3g)\n",
            mode, wrap, worstRadial, worstDirection, worstNormal, radialTolerance);
        }
      }
    }
  }
  return check.Result();
}
