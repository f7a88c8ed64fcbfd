// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// vtkWarpByHeightMap against vtkWarpScalar on a 4-million-point plane, in one run:
// - texture mode with normal recomputation (dPdu/dPdv given, as from vtkTangentFrames,
//   and derived from the triangles) against vtkWarpScalar (goal: >= 1.5x its throughput);
// - point-scalar mode against vtkWarpScalar (goal: >= 3x);
// - 1 against 2 threads (vtkSMPTools::Initialize);
// - the fraction of memory bandwidth reached, against a STREAM-style triad measured here.
// Times are the best of 9 rounds that run every filter once (each run allocates its
// output, as in a pipeline).
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkWarpByHeightMap.h"
#include "vtkWarpScalar.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <functional>
#include <vector>

namespace
{
// The best wall-clock time and the best processor time (user + system, all threads) of
// `repeats` runs. Processor time does not count the time other processes take the cores
// away, so on a loaded machine it is the steadier measure of the work done.
struct Times
{
  double Wall = 1e30;
  double Processor = 1e30;
};

Times BestTimes(const std::function<void()>& run, int repeats = 7)
{
  Times best;
  for (int r = 0; r < repeats; ++r)
  {
    const std::clock_t clock = std::clock();
    const auto start = std::chrono::steady_clock::now();
    run();
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
    best.Wall = std::min(best.Wall, elapsed.count());
    best.Processor =
      std::min(best.Processor, static_cast<double>(std::clock() - clock) / CLOCKS_PER_SEC);
  }
  return best;
}

// The best times of each filter over `repeats` rounds that run every filter once, so that
// a varying load on the machine affects them alike.
std::vector<Times> BestTimesRoundRobin(const std::vector<vtkAlgorithm*>& filters, int repeats = 9)
{
  std::vector<Times> best(filters.size());
  for (int r = 0; r < repeats; ++r)
  {
    for (size_t f = 0; f < filters.size(); ++f)
    {
      const Times t = BestTimes(
        [&]
        {
          filters[f]->Modified();
          filters[f]->Update();
        },
        1);
      best[f].Wall = std::min(best[f].Wall, t.Wall);
      best[f].Processor = std::min(best[f].Processor, t.Processor);
    }
  }
  return best;
}

// STREAM triad a = b + s c over doubles, threaded like the filters: bytes moved per
// second, counting 24 bytes an element as STREAM does.
double TriadBandwidth()
{
  const vtkIdType n = 40 * 1000 * 1000;
  std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
  const double seconds = BestTimes(
    [&]
    {
      vtkSMPTools::For(0, n,
        [&](vtkIdType begin, vtkIdType end)
        {
          for (vtkIdType i = begin; i < end; ++i)
          {
            a[i] = b[i] + 3.0 * c[i];
          }
        });
    }).Wall;
  return 24.0 * n / seconds;
}

vtkSmartPointer<vtkFloatArray> Vectors(const char* name, vtkIdType n, float x, float y, float z)
{
  auto array = vtkSmartPointer<vtkFloatArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(n);
  float* p = array->GetPointer(0);
  for (vtkIdType i = 0; i < n; ++i)
  {
    p[3 * i] = x, p[3 * i + 1] = y, p[3 * i + 2] = z;
  }
  return array;
}
}

int main()
{
  const int side = 2000; // 4,000,000 points
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(side - 1, side - 1);
  plane->Update();
  vtkNew<vtkPolyData> mesh;
  mesh->ShallowCopy(plane->GetOutput());
  const vtkIdType n = mesh->GetNumberOfPoints();
  vtkDataArray* tcoords = mesh->GetPointData()->GetTCoords();
  vtkNew<vtkFloatArray> scalars;
  scalars->SetName("h");
  scalars->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double u = tcoords->GetComponent(i, 0), v = tcoords->GetComponent(i, 1);
    scalars->SetValue(i, static_cast<float>(0.5 + 0.3 * std::sin(20 * u) * std::cos(13 * v)));
  }
  mesh->GetPointData()->SetScalars(scalars);
  vtkNew<vtkPolyData> withFrames;
  withFrames->ShallowCopy(mesh);
  withFrames->GetPointData()->AddArray(Vectors("dPdu", n, 1, 0, 0));
  withFrames->GetPointData()->AddArray(Vectors("dPdv", n, 0, 1, 0));

  const int mapSize = 1024;
  vtkNew<vtkImageData> map;
  map->SetDimensions(mapSize, mapSize, 1);
  map->AllocateScalars(VTK_FLOAT, 1);
  float* texels = static_cast<float*>(map->GetScalarPointer());
  for (int j = 0; j < mapSize; ++j)
  {
    for (int i = 0; i < mapSize; ++i)
    {
      const double u = (i + 0.5) / mapSize, v = (j + 0.5) / mapSize;
      texels[j * mapSize + i] = static_cast<float>(0.5 + 0.3 * std::sin(20 * u) * std::cos(13 * v));
    }
  }

  vtkNew<vtkWarpScalar> warpScalar;
  warpScalar->SetInputData(mesh);
  warpScalar->SetScaleFactor(0.1);
  vtkNew<vtkWarpByHeightMap> texture;
  texture->SetInputData(withFrames);
  texture->SetHeightMapData(map);
  texture->SetHeightScale(0.1);
  vtkNew<vtkWarpByHeightMap> derived;
  derived->SetInputData(mesh);
  derived->SetHeightMapData(map);
  derived->SetHeightScale(0.1);
  vtkNew<vtkWarpByHeightMap> pointScalars;
  pointScalars->SetInputData(mesh);
  pointScalars->SetHeightSourceToPointScalars();
  pointScalars->RecomputeNormalsOff();
  pointScalars->SetHeightScale(0.1);

  std::printf("vtkWarpByHeightMap benchmark: %lld points, %d x %d float map, SMP backend %s\n",
    static_cast<long long>(n), mapSize, mapSize, vtkSMPTools::GetBackend());
  // Bytes each filter must move per point (float arrays): read P, N (+ scalar or
  // texture coordinates + dPdu + dPdv), write P (+ N).
  const double scalarBytes = 12 + 12 + 4 + 12;
  const double textureBytes = 12 + 12 + 8 + 12 + 12 + 12 + 12;
  double ratioTexture = 0, ratioScalars = 0;
  for (const int threads : { 1, 2 })
  {
    vtkSMPTools::Initialize(threads);
    const double bandwidth = TriadBandwidth();
    const std::vector<Times> t =
      BestTimesRoundRobin({ warpScalar, texture, derived, pointScalars });
    std::printf("\n%d thread(s) (vtkSMPTools estimates %d); STREAM triad %.1f GB/s\n", threads,
      vtkSMPTools::GetEstimatedNumberOfThreads(), bandwidth * 1e-9);
    std::printf("  %-58s %8s %12s %8s\n", "", "wall", "throughput", "cpu");
    auto row = [&](const char* name, const Times& times, double bytes)
    {
      std::printf("  %-58s %5.1f ms %6.1f Mpt/s %5.1f ms", name, times.Wall * 1e3,
        n / times.Wall * 1e-6, times.Processor * 1e3);
      if (bytes > 0)
      {
        std::printf("  %4.1f%% of triad bandwidth", 100.0 * bytes * n / times.Wall / bandwidth);
      }
      std::printf("\n");
    };
    row("vtkWarpScalar (point scalars and normals)", t[0], scalarBytes);
    row("texture, Linear, recompute normals, dPdu/dPdv given", t[1], textureBytes);
    row("texture, Linear, recompute normals, dPdu/dPdv from triangles", t[2], 0);
    row("point scalars, normals passed through", t[3], scalarBytes);
    std::printf("  throughput vs vtkWarpScalar (wall; cpu): texture %.2fx; %.2fx (goal 1.5x), "
                "derived %.2fx; %.2fx, point scalars %.2fx; %.2fx (goal 3x)\n",
      t[0].Wall / t[1].Wall, t[0].Processor / t[1].Processor, t[0].Wall / t[2].Wall,
      t[0].Processor / t[2].Processor, t[0].Wall / t[3].Wall, t[0].Processor / t[3].Processor);
    ratioTexture = t[0].Wall / t[1].Wall;
    ratioScalars = t[0].Wall / t[3].Wall;
  }
  std::printf("\nat 2 threads: texture %.2fx, point scalars %.2fx vtkWarpScalar's throughput\n",
    ratioTexture, ratioScalars);
  return 0;
}
