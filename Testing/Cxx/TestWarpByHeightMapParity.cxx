// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Point-scalar mode against vtkWarpScalar: for the same scalars and normals the positions
// are identical (bit for bit), in float and in double, whether normals are recomputed or
// not. And for heights linear in (u, v) the recomputed normals are exact.
#include "DetailMappingTestUtilities.h"

#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkWarpByHeightMap.h"
#include "vtkWarpScalar.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

int TestWarpByHeightMapParity(int, char*[])
{
  dmtest::Checker check;
  for (const int precision : { vtkAlgorithm::SINGLE_PRECISION, vtkAlgorithm::DOUBLE_PRECISION })
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetThetaResolution(64);
    sphere->SetPhiResolution(33);
    sphere->SetOutputPointsPrecision(precision);
    sphere->Update();
    vtkNew<vtkPolyData> input;
    input->DeepCopy(sphere->GetOutput());
    const vtkIdType n = input->GetNumberOfPoints();
    vtkNew<vtkFloatArray> scalars;
    scalars->SetName("h");
    scalars->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      double p[3];
      input->GetPoint(i, p);
      scalars->SetValue(i, static_cast<float>(std::sin(7 * p[0]) * std::cos(5 * p[1]) + p[2]));
    }
    input->GetPointData()->SetScalars(scalars);

    vtkNew<vtkWarpScalar> reference;
    reference->SetInputData(input);
    reference->SetScaleFactor(0.37);
    reference->SetOutputPointsPrecision(precision);
    reference->Update();
    vtkPoints* expected = reference->GetOutput()->GetPoints();

    for (const bool recompute : { false, true })
    {
      vtkNew<vtkWarpByHeightMap> warp;
      vtkNew<dmtest::MessageCatcher> catcher;
      catcher->Watch(warp);
      warp->SetInputData(input);
      warp->SetHeightSourceToPointScalars();
      warp->SetHeightScale(0.37);
      warp->SetRecomputeNormals(recompute);
      warp->Update();
      vtkPoints* points = warp->GetOutput()->GetPoints();
      // vtkSphereSource has no texture coordinates: recomputing normals warns.
      check(catcher->Errors.empty() && catcher->Warnings.size() == (recompute ? 1u : 0u),
        "only the documented warning");
      check(points && points->GetNumberOfPoints() == n &&
          points->GetDataType() == expected->GetDataType(),
        "same number and type of points");
      double worst = 0.0;
      for (vtkIdType i = 0; points && i < n; ++i)
      {
        double a[3], b[3];
        points->GetPoint(i, a);
        expected->GetPoint(i, b);
        worst =
          std::max({ worst, std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2]) });
      }
      check(worst == 0.0, "positions identical to vtkWarpScalar's");
    }
  }

  // Heights linear in (u, v), h = a u + b v, on a plane with UV = xy: the triangles'
  // derivatives are exact, so the recomputed normals are (-s a, -s b, 1) normalized.
  {
    const double a = 0.8, b = -1.7, s = 0.4;
    vtkNew<vtkPlaneSource> plane;
    plane->SetResolution(20, 13);
    plane->SetOrigin(0, 0, 0);
    plane->SetPoint1(1, 0, 0);
    plane->SetPoint2(0, 1, 0);
    plane->Update();
    vtkNew<vtkPolyData> input;
    input->DeepCopy(plane->GetOutput());
    vtkDataArray* tcoords = input->GetPointData()->GetTCoords();
    vtkNew<vtkDoubleArray> heights;
    heights->SetNumberOfTuples(input->GetNumberOfPoints());
    for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
    {
      heights->SetValue(i, a * tcoords->GetComponent(i, 0) + b * tcoords->GetComponent(i, 1));
    }
    input->GetPointData()->SetScalars(heights);
    vtkNew<vtkWarpByHeightMap> warp;
    vtkNew<dmtest::MessageCatcher> catcher;
    catcher->Watch(warp);
    warp->SetInputData(input);
    warp->SetHeightSourceToPointScalars();
    warp->SetHeightScale(s);
    warp->Update();
    check(catcher->Errors.empty() && catcher->Warnings.empty(), "no messages");
    const glm::dvec3 exact = glm::normalize(glm::dvec3(-s * a, -s * b, 1.0));
    double worst = 0.0;
    vtkDataArray* normals = warp->GetOutput()->GetPointData()->GetNormals();
    for (vtkIdType i = 0; normals && i < normals->GetNumberOfTuples(); ++i)
    {
      double t[3];
      normals->GetTuple(i, t);
      worst = std::max(worst, glm::length(glm::dvec3(t[0], t[1], t[2]) - exact));
    }
    // Float points and texture coordinates (rounding 2^-24) and float normals.
    check(normals && worst < 1e-6, "point-scalar normals are exact for linear heights");
  }
  return check.Result();
}
