// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Meshes shared by the DetailMapping C++ tests and benchmarks.
#ifndef DetailMappingTestMeshes_h
#define DetailMappingTestMeshes_h

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTexturedSphereSource.h"

#include <functional>

namespace dmtest
{
// vtkTexturedSphereSource's sphere, copied (points, triangles, normals, texture coordinates).
inline vtkSmartPointer<vtkPolyData> TexturedSphere(int theta, int phi)
{
  vtkNew<vtkTexturedSphereSource> sphere;
  sphere->SetThetaResolution(theta);
  sphere->SetPhiResolution(phi);
  sphere->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->DeepCopy(sphere->GetOutput());
  return mesh;
}

// A surface: points, polygons, and (when given) point normals and texture coordinates.
inline vtkSmartPointer<vtkPolyData> SurfaceMesh(
  vtkPoints* points, vtkCellArray* polys, vtkDataArray* normals, vtkDataArray* tcoords)
{
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  mesh->GetPointData()->SetNormals(normals);
  mesh->GetPointData()->SetTCoords(tcoords);
  return mesh;
}

// A (nx+1) x (ny+1) grid over [0,1]^2 at height z(x, y), with float points, the analytic
// normals of that height field, and texture coordinates uv(x, y); each cell is two
// triangles.
inline vtkSmartPointer<vtkPolyData> Grid(int nx, int ny,
  const std::function<double(double, double)>& height,
  const std::function<void(double, double, double[2])>& uv)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  vtkNew<vtkFloatArray> tcoords;
  tcoords->SetName("UV");
  tcoords->SetNumberOfComponents(2);
  const double h = 1e-5;
  for (int j = 0; j <= ny; ++j)
  {
    for (int i = 0; i <= nx; ++i)
    {
      const double x = double(i) / nx;
      const double y = double(j) / ny;
      points->InsertNextPoint(x, y, height(x, y));
      double n[3] = { -(height(x + h, y) - height(x - h, y)) / (2 * h),
        -(height(x, y + h) - height(x, y - h)) / (2 * h), 1 };
      vtkMath::Normalize(n);
      normals->InsertNextTuple(n);
      double t[2];
      uv(x, y, t);
      tcoords->InsertNextTuple(t);
    }
  }
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(2 * nx * ny, 6 * nx * ny);
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      const vtkIdType a = j * (nx + 1) + i;
      const vtkIdType t1[3] = { a, a + 1, a + nx + 2 };
      const vtkIdType t2[3] = { a, a + nx + 2, a + nx + 1 };
      polys->InsertNextCell(3, t1);
      polys->InsertNextCell(3, t2);
    }
  }
  return SurfaceMesh(points, polys, normals, tcoords);
}
}

#endif
