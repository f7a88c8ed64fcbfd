// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// vtkNormalMapBaker on a 1-million-triangle high-poly (a displaced textured sphere) and a
// 32 x 16 low-poly sphere, written to OBJ and read back, at 1 and 2 threads:
// - Embree at 1024 x 1024 texels against vtkStaticCellLocator (at 256 x 256: it is far
//   slower), in rays per second;
// - Embree against Blender's Cycles bake (Debian's `blender`, 3.4, CPU) of the same two OBJ
//   files at the same size, 1 sample a texel each (Cycles: 1 sample; ours: SamplesPerTexel
//   1), the same ray reach (ours: MaxRayDistance d both ways from the low-poly; Cycles: a
//   cage extruded by d and rays of 2d), no margin or padding, tangent space, MikkTSpace
//   (goal: at least as fast). Blender is timed around its bake operator alone (scene sync,
//   BVH build, bake), first and second bake in one Blender process per thread count (cold
//   and warm), by Testing/Blender/bake_pair.py; ours includes vtkTangentFrames on the low-poly.
// Every vtkNormalMapBaker case runs in 3 fresh processes, once cold and 3 times warm in
// each (see BenchmarkUtilities.h).
//
//   BenchNormalMapBaker [--cold <case> <threads>]
#include "BenchmarkUtilities.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkNormalMapBaker.h"
#include "vtkOBJReader.h"
#include "vtkOBJWriter.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkTangentFrames.h"
#include "vtkTexturedSphereSource.h"
#include "vtkTriangleFilter.h"
#include "vtkWarpByHeightMap.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
constexpr int EmbreeSize = 1024;
constexpr int LocatorSize = 256;
constexpr double Reach = 0.05;
const std::string Base = std::string(DETAILMAPPING_BENCH_TEMP) + "/BenchNormalMapBaker";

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

// The pair, written as Base-low.obj and Base-high.obj.
void WritePair()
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
  vtkNew<vtkOBJWriter> high;
  high->SetInputConnection(warp->GetOutputPort());
  high->SetFileName((Base + "-high.obj").c_str());
  high->Write();
  vtkNew<vtkTexturedSphereSource> coarse;
  coarse->SetThetaResolution(32);
  coarse->SetPhiResolution(16);
  vtkNew<vtkTriangleFilter> coarseTriangles;
  coarseTriangles->SetInputConnection(coarse->GetOutputPort());
  vtkNew<vtkOBJWriter> low;
  low->SetInputConnection(coarseTriangles->GetOutputPort());
  low->SetFileName((Base + "-low.obj").c_str());
  low->Write();
}

vtkSmartPointer<vtkPolyData> Low, High;

vtkSmartPointer<vtkPolyData> Read(const std::string& path)
{
  vtkNew<vtkOBJReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}

void Setup()
{
  Low = Read(Base + "-low.obj");
  High = Read(Base + "-high.obj");
}

// Frames on the low-poly, then the bake; the rays cast.
vtkIdType Bake(int size, int engine)
{
  vtkNew<vtkTangentFrames> frames;
  frames->SetInputData(Low);
  vtkNew<vtkNormalMapBaker> baker;
  baker->SetLowPolyConnection(frames->GetOutputPort());
  baker->SetHighPolyData(High);
  baker->SetResolution(size, size);
  baker->SetMaxRayDistance(Reach);
  baker->SetPadding(0);
  baker->SetRayEngine(engine);
  baker->Update();
  return baker->GetNumberOfRays();
}

std::vector<dmbench::Case> Cases()
{
  return {
    { "embree", [] { Bake(EmbreeSize, vtkNormalMapBaker::EMBREE); } },
    { "locator", [] { Bake(LocatorSize, vtkNormalMapBaker::CELL_LOCATOR); } },
  };
}

// Blender's bake of the pair on `threads`, twice in one process: the seconds of the first
// and of the second bake (0 where it failed).
std::pair<double, double> BlenderBake(int threads)
{
  const std::string command = std::string("'") + DETAILMAPPING_BLENDER +
    "' -b --factory-startup --python '" + DETAILMAPPING_BLENDER_SCRIPT + "' -- '" +
    DETAILMAPPING_BENCH_TEMP + "' " + std::to_string(EmbreeSize) + " --pair '" + Base +
    "-low.obj' '" + Base + "-high.obj' --distance " + std::to_string(Reach) + " --threads " +
    std::to_string(threads) + " " + std::to_string(threads) + " 2>&1";
  FILE* blender = popen(command.c_str(), "r");
  std::vector<double> seconds;
  char line[4096];
  while (blender && std::fgets(line, sizeof line, blender))
  {
    int t;
    double s;
    if (std::sscanf(line, "bake_seconds %d %lf", &t, &s) == 2)
    {
      seconds.push_back(s);
    }
  }
  if (blender)
  {
    pclose(blender);
  }
  return seconds.size() == 2 ? std::make_pair(seconds[0], seconds[1]) : std::make_pair(0.0, 0.0);
}
}

int main(int argc, char* argv[])
{
  int status;
  dmbench::Parent parent;
  if (dmbench::Begin(argc, argv, Setup, Cases, status, parent))
  {
    return status;
  }
  WritePair();
  Setup();
  std::printf("vtkNormalMapBaker benchmark: high-poly %lld triangles, low-poly %lld triangles "
              "(%s-{low,high}.obj); SMP backend %s; load average %s\n",
    static_cast<long long>(High->GetNumberOfPolys()),
    static_cast<long long>(Low->GetNumberOfPolys()), Base.c_str(), vtkSMPTools::GetBackend(),
    parent.LoadBefore.c_str());
  dmbench::PrintTimingLegend(3, false);
  vtkSMPTools::Initialize(1);
  const double embreeRays = static_cast<double>(Bake(EmbreeSize, vtkNormalMapBaker::EMBREE));
  const double locatorRays =
    static_cast<double>(Bake(LocatorSize, vtkNormalMapBaker::CELL_LOCATOR));
  const std::vector<dmbench::Case> cases = Cases();
  for (const int threads : { 1, 2 })
  {
    const std::vector<dmbench::Timing> t = dmbench::TimeCases(parent.Program, cases, threads, 3);
    const auto blender = BlenderBake(threads);
    std::printf("\n%d thread(s); load average %s\n", threads, dmbench::LoadAverage().c_str());
    std::printf("  %-44s %9s %18s %14s\n", "", "cold", "warm (median)", "M rays/s warm");
    std::printf("  %-44s %6.2f s  %7.2f (%7.2f) s  %10.2f\n", "Embree, 1024^2 texels", t[0].Cold,
      t[0].Best(), t[0].Median(), embreeRays / t[0].Best() * 1e-6);
    std::printf("  %-44s %6.2f s  %7.2f (%7.2f) s  %10.3f\n", "vtkStaticCellLocator, 256^2 texels",
      t[1].Cold, t[1].Best(), t[1].Median(), locatorRays / t[1].Best() * 1e-6);
    std::printf("  %-44s %6.2f s  %7.2f s (second bake)\n",
      "Blender 3.4 Cycles bake, 1024^2 texels", blender.first, blender.second);
    std::printf("  Embree casts %.1fx the rays per second of vtkStaticCellLocator (warm)\n",
      (embreeRays / t[0].Best()) / (locatorRays / t[1].Best()));
    if (blender.first > 0)
    {
      std::printf("  Embree vs Blender's Cycles bake of the same job (Blender time / ours): cold "
                  "%.2fx, warm %.2fx (goal >= 1)\n",
        blender.first / t[0].Cold, blender.second / t[0].Best());
    }
    else
    {
      std::printf("  Blender's bake failed or blender is not installed\n");
    }
  }
  parent.PrintLoad();
  return EXIT_SUCCESS;
}
