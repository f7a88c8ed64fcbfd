// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Regression image: a sphere displaced by a procedural brick height map (bevelled bricks,
// recessed mortar, a little per-brick tilt), shaded with the recomputed normals.
#include "DetailMappingTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkLinearSubdivisionFilter.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTexturedSphereSource.h"
#include "vtkTriangleFilter.h"
#include "vtkWarpByHeightMap.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace
{
// Height of a running-bond brick wall at (u, v) in [0, 1)^2: 16 bricks around, 12 rows;
// 1 on a brick's face, 0 in the mortar, with a bevel of `bevel` brick heights.
double Brick(double u, double v)
{
  const double rows = 12, columns = 16, mortar = 0.06, bevel = 0.12;
  const double y = v * rows;
  const int row = static_cast<int>(std::floor(y));
  const double x = u * columns + (row % 2 ? 0.5 : 0.0);
  const int column = static_cast<int>(std::floor(x));
  const double fx = x - column, fy = y - row;
  // Distance to the brick's edge, in brick heights (bricks are twice as wide as tall).
  const double edge = std::min({ fx * 2, (1 - fx) * 2, fy, 1 - fy }) - mortar;
  if (edge <= 0)
  {
    return 0.0;
  }
  std::uint32_t hash = static_cast<std::uint32_t>(row * 73856093) ^
    static_cast<std::uint32_t>((column % 16 + 16) % 16 * 19349663);
  hash = hash * 1664525u + 1013904223u;
  const double tilt = ((hash >> 8) % 1000) / 1000.0 - 0.5;
  const double face = 0.85 + 0.1 * tilt * (fx - 0.5);
  return std::min(edge / bevel, 1.0) * face;
}
}

int TestWarpByHeightMapImage(int argc, char* argv[])
{
  const int mapWidth = 512, mapHeight = 256;
  auto map = dmtest::MakeImage(mapWidth, mapHeight, VTK_FLOAT,
    [&](int i, int j) { return Brick((i + 0.5) / mapWidth, (j + 0.5) / mapHeight); });

  vtkNew<vtkTexturedSphereSource> sphere;
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(192);
  sphere->SetPhiResolution(96);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkLinearSubdivisionFilter> subdivide;
  subdivide->SetInputConnection(triangles->GetOutputPort());
  subdivide->SetNumberOfSubdivisions(1);
  vtkNew<vtkWarpByHeightMap> warp;
  warp->SetInputConnection(subdivide->GetOutputPort());
  warp->SetHeightMapData(map);
  warp->SetHeightScale(0.04);
  warp->SetInterpolationToCubic();

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(warp->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.78, 0.45, 0.33);
  actor->GetProperty()->SetSpecular(0.2);
  actor->GetProperty()->SetSpecularPower(20);
  actor->RotateX(-20);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(0.1, 0.1, 0.12);
  renderer->GetActiveCamera()->SetPosition(0, -4.2, 1.2);
  renderer->GetActiveCamera()->SetFocalPoint(0, 0, 0);
  renderer->GetActiveCamera()->SetViewUp(0, 0, 1);
  renderer->ResetCameraClippingRange();
  vtkNew<vtkRenderWindow> window;
  window->SetSize(300, 300);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  window->Render();

  const int result = vtkRegressionTestImage(window);
  return result == vtkRegressionTester::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
