// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Benchmark of vtkNormalMapBaker: 1024 x 1024 texels baked from a 1-million-triangle
// high-poly (a displaced sphere) onto a 32 x 16 low-poly sphere. Reports seconds, rays per
// second and thread scaling for Embree, and the same figures for vtkStaticCellLocator (on
// a smaller map, since it is far slower).
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkNormalMapBaker.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkTangentFrames.h"
#include "vtkTexturedSphereSource.h"
#include "vtkTimerLog.h"
#include "vtkTriangleFilter.h"
#include "vtkWarpByHeightMap.h"

#include <cmath>
#include <cstdio>

namespace
{
vtkSmartPointer<vtkImageData> Bumps(int size)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(size, size, 1);
  image->AllocateScalars(VTK_FLOAT, 1);
  const double pi = 3.14159265358979323846;
  for (int j = 0; j < size; ++j)
  {
    for (int i = 0; i < size; ++i)
    {
      const double u = (i + 0.5) / size, v = (j + 0.5) / size;
      image->SetScalarComponentFromDouble(i, j, 0, 0,
        0.5 + 0.25 * std::sin(2 * pi * 12 * u) * std::sin(2 * pi * 6 * v) +
          0.1 * std::sin(2 * pi * 40 * u + 3 * v));
    }
  }
  return image;
}

struct Result
{
  double Seconds;
  double RaysPerSecond;
};

Result Bake(vtkPolyData* low, vtkPolyData* high, int size, int engine, int threads)
{
  vtkSMPTools::Initialize(threads);
  vtkNew<vtkNormalMapBaker> baker;
  baker->SetLowPolyData(low);
  baker->SetHighPolyData(high);
  baker->SetResolution(size, size);
  baker->SetMaxRayDistance(0.05);
  baker->SetRayEngine(engine);
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  baker->Update();
  timer->StopTimer();
  const double seconds = timer->GetElapsedTime();
  return { seconds, baker->GetNumberOfRays() / seconds };
}
}

int main()
{
  vtkNew<vtkTexturedSphereSource> fine;
  fine->SetThetaResolution(1000);
  fine->SetPhiResolution(501);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(fine->GetOutputPort());
  vtkNew<vtkWarpByHeightMap> warp;
  warp->SetInputConnection(triangles->GetOutputPort());
  warp->SetHeightMapData(Bumps(2048));
  warp->SetHeightScale(0.02);
  warp->Update();
  vtkPolyData* high = warp->GetOutput();

  vtkNew<vtkTexturedSphereSource> coarse;
  coarse->SetThetaResolution(32);
  coarse->SetPhiResolution(16);
  vtkNew<vtkTangentFrames> frames;
  frames->SetInputConnection(coarse->GetOutputPort());
  frames->Update();
  vtkPolyData* low = frames->GetOutput();
  std::printf("high-poly: %lld triangles; low-poly: %lld triangles\n",
    static_cast<long long>(high->GetNumberOfPolys()),
    static_cast<long long>(low->GetNumberOfPolys()));

  const Result e2 = Bake(low, high, 1024, vtkNormalMapBaker::EMBREE, 2);
  const Result e1 = Bake(low, high, 1024, vtkNormalMapBaker::EMBREE, 1);
  std::printf("Embree, 1024^2 texels (2 rays each): 2 threads %.2f s (%.2f M rays/s), "
              "1 thread %.2f s (%.2f M rays/s), scaling %.2fx\n",
    e2.Seconds, e2.RaysPerSecond / 1e6, e1.Seconds, e1.RaysPerSecond / 1e6,
    e1.Seconds / e2.Seconds);
  const Result l2 = Bake(low, high, 256, vtkNormalMapBaker::CELL_LOCATOR, 2);
  const Result l1 = Bake(low, high, 256, vtkNormalMapBaker::CELL_LOCATOR, 1);
  std::printf("vtkStaticCellLocator, 256^2 texels: 2 threads %.2f s (%.3f M rays/s), "
              "1 thread %.2f s (%.3f M rays/s), scaling %.2fx\n",
    l2.Seconds, l2.RaysPerSecond / 1e6, l1.Seconds, l1.RaysPerSecond / 1e6,
    l1.Seconds / l2.Seconds);
  std::printf("Embree casts %.1fx the rays per second of vtkStaticCellLocator (2 threads); "
              "goal for 1024^2 from 1M triangles: under 10 s\n",
    e2.RaysPerSecond / l2.RaysPerSecond);
  return 0;
}
