// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// vtkWarpByHeightMap against what a VTK user would run for the same output, on a textured
// sphere of 4 million points (vtkTexturedSphereSource: float points, normals and texture
// coordinates, triangles) and a 1024 x 1024 float height map, at 1 and 2 threads:
// - texture mode with default settings (dP/du, dP/dv derived from the triangles, normals
//   recomputed) against vtkWarpScalar + vtkPolyDataNormals, and against sampling the map at
//   the texture coordinates first (vtkProbeFilter in texture space) + the same (goal >= 5x);
// - point-scalar mode with default settings (normals recomputed) against vtkWarpScalar +
//   vtkPolyDataNormals (goal >= 5x);
// - texture mode with dP/du and dP/dv given against vtkWarpScalar alone (goal >= 0.8x its
//   throughput; it moves twice the bytes), and point-scalar mode with the normals passed
//   through;
// - the memory-bound ones as a fraction of a STREAM triad measured in the same run.
// vtkPolyDataNormals runs with its defaults (what a user gets) and, as a stricter anchor,
// with splitting and consistency off (no point is split on this smooth surface either way).
// Every case runs in 3 fresh processes, once cold and 5 times warm in each (see
// BenchmarkUtilities.h); each run builds new filters and a fresh output, as a pipeline does.
// The block cache is off (vtkDetailMappingBlockCache's default).
//
//   BenchWarpByHeightMap [--cold <case> <threads>]
#include "BenchmarkUtilities.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkProbeFilter.h"
#include "vtkSMPTools.h"
#include "vtkTexturedSphereSource.h"
#include "vtkWarpByHeightMap.h"
#include "vtkWarpScalar.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace
{
constexpr int Resolution = 2000; // (2000 + 1)^2 points
constexpr int MapSize = 1024;
constexpr double Scale = 0.1;

double Pattern(double u, double v)
{
  return 0.5 + 0.3 * std::sin(20 * u) * std::cos(13 * v);
}

struct Inputs
{
  vtkSmartPointer<vtkPolyData> Mesh;       // points, normals, texture coordinates, scalars
  vtkSmartPointer<vtkPolyData> WithFrames; // the same with dPdu, dPdv
  vtkSmartPointer<vtkImageData> Map;       // the height map, texel centres at (i + 0.5) / W
  vtkSmartPointer<vtkImageData> ProbedMap; // the same texels spanning [0, 1]^2, for probing
};

Inputs Data;

void Setup()
{
  vtkNew<vtkTexturedSphereSource> sphere;
  sphere->SetThetaResolution(Resolution);
  sphere->SetPhiResolution(Resolution);
  sphere->Update();
  Data.Mesh = sphere->GetOutput();
  const vtkIdType n = Data.Mesh->GetNumberOfPoints();
  vtkDataArray* tcoords = Data.Mesh->GetPointData()->GetTCoords();
  vtkNew<vtkFloatArray> scalars;
  scalars->SetName("h");
  scalars->SetNumberOfTuples(n);
  // dP/du and dP/dv of the sphere, u = theta / 2 pi, v = 1 - phi / pi.
  vtkNew<vtkFloatArray> du, dv;
  du->SetName("dPdu");
  dv->SetName("dPdv");
  du->SetNumberOfComponents(3);
  dv->SetNumberOfComponents(3);
  du->SetNumberOfTuples(n);
  dv->SetNumberOfTuples(n);
  const double pi = 3.14159265358979323846;
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double u = tcoords->GetComponent(i, 0), v = tcoords->GetComponent(i, 1);
    scalars->SetValue(i, static_cast<float>(Pattern(u, v)));
    const double theta = 2 * pi * u, phi = pi * (1 - v), r = 0.5;
    du->SetTuple3(i, -2 * pi * r * std::sin(theta) * std::sin(phi),
      2 * pi * r * std::cos(theta) * std::sin(phi), 0.0);
    dv->SetTuple3(i, -pi * r * std::cos(theta) * std::cos(phi),
      -pi * r * std::sin(theta) * std::cos(phi), pi * r * std::sin(phi));
  }
  Data.Mesh->GetPointData()->SetScalars(scalars);
  Data.WithFrames = vtkSmartPointer<vtkPolyData>::New();
  Data.WithFrames->ShallowCopy(Data.Mesh);
  Data.WithFrames->GetPointData()->AddArray(du);
  Data.WithFrames->GetPointData()->AddArray(dv);

  Data.Map = vtkSmartPointer<vtkImageData>::New();
  Data.Map->SetDimensions(MapSize, MapSize, 1);
  Data.Map->AllocateScalars(VTK_FLOAT, 1);
  float* texels = static_cast<float*>(Data.Map->GetScalarPointer());
  for (int j = 0; j < MapSize; ++j)
  {
    for (int i = 0; i < MapSize; ++i)
    {
      texels[j * MapSize + i] =
        static_cast<float>(Pattern((i + 0.5) / MapSize, (j + 0.5) / MapSize));
    }
  }
  Data.ProbedMap = vtkSmartPointer<vtkImageData>::New();
  Data.ProbedMap->ShallowCopy(Data.Map);
  Data.ProbedMap->SetSpacing(1.0 / (MapSize - 1), 1.0 / (MapSize - 1), 1.0);
}

// vtkWarpScalar on `mesh` (its scalars along its normals), then, if `normals` (1: defaults,
// 2: splitting and consistency off), vtkPolyDataNormals.
void WarpScalarChain(vtkPolyData* mesh, int normals)
{
  vtkNew<vtkWarpScalar> warp;
  warp->SetInputData(mesh);
  warp->SetScaleFactor(Scale);
  if (normals == 0)
  {
    warp->Update();
    return;
  }
  vtkNew<vtkPolyDataNormals> recompute;
  recompute->SetInputConnection(warp->GetOutputPort());
  if (normals == 2)
  {
    recompute->SplittingOff();
    recompute->ConsistencyOff();
  }
  recompute->Update();
}

// What a user would do for texture mode with VTK alone: the map probed at the texture
// coordinates (a copy of the mesh placed in texture space), the heights put on the mesh as
// its scalars, then the chain above.
void ProbeChain()
{
  vtkPolyData* mesh = Data.Mesh;
  const vtkIdType n = mesh->GetNumberOfPoints();
  vtkDataArray* tcoords = mesh->GetPointData()->GetTCoords();
  vtkNew<vtkPoints> uvPoints;
  uvPoints->SetDataTypeToFloat();
  uvPoints->SetNumberOfPoints(n);
  vtkSMPTools::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        uvPoints->SetPoint(i, tcoords->GetComponent(i, 0), tcoords->GetComponent(i, 1), 0.0);
      }
    });
  vtkNew<vtkPolyData> uv;
  uv->SetPoints(uvPoints);
  vtkNew<vtkProbeFilter> probe;
  probe->SetInputData(uv);
  probe->SetSourceData(Data.ProbedMap);
  probe->Update();
  vtkNew<vtkPolyData> heights;
  heights->ShallowCopy(mesh);
  heights->GetPointData()->SetScalars(probe->GetOutput()->GetPointData()->GetArray(
    Data.Map->GetPointData()->GetScalars()->GetName()));
  WarpScalarChain(heights, 1);
}

void Warp(bool texture, bool given, bool recompute)
{
  vtkNew<vtkWarpByHeightMap> warp;
  warp->SetInputData(given ? Data.WithFrames : Data.Mesh);
  warp->SetHeightScale(Scale);
  if (texture)
  {
    warp->SetHeightMapData(Data.Map);
  }
  else
  {
    warp->SetHeightSourceToPointScalars();
  }
  warp->SetRecomputeNormals(recompute);
  warp->Update();
}

std::vector<dmbench::Case> Cases()
{
  return {
    { "warpscalar", [] { WarpScalarChain(Data.Mesh, 0); } },
    { "warpscalar_normals", [] { WarpScalarChain(Data.Mesh, 1); } },
    { "warpscalar_normals_fast", [] { WarpScalarChain(Data.Mesh, 2); } },
    { "probe_warpscalar_normals", ProbeChain },
    { "texture_derived", [] { Warp(true, false, true); } },
    { "texture_given", [] { Warp(true, true, true); } },
    { "scalars_recompute", [] { Warp(false, false, true); } },
    { "scalars_pass", [] { Warp(false, false, false); } },
  };
}

enum
{
  WarpScalar,
  WarpScalarNormals,
  WarpScalarNormalsFast,
  ProbeWarpScalarNormals,
  TextureDerived,
  TextureGiven,
  ScalarsRecompute,
  ScalarsPass
};
}

int main(int argc, char* argv[])
{
  int status;
  dmbench::Parent parent;
  if (dmbench::Begin(argc, argv, Setup, Cases, status, parent))
  {
    return status;
  }
  Setup();
  const vtkIdType n = Data.Mesh->GetNumberOfPoints();
  std::printf("vtkWarpByHeightMap benchmark: textured sphere, %lld points, %lld triangles; "
              "%d x %d float map; SMP backend %s; load average %s\n",
    static_cast<long long>(n), static_cast<long long>(Data.Mesh->GetNumberOfPolys()), MapSize,
    MapSize, vtkSMPTools::GetBackend(), parent.LoadBefore.c_str());
  dmbench::PrintTimingLegend(5, true);
  // Bytes each memory-bound case must move per point (float arrays): read P, N (+ scalar,
  // or texture coordinates + dP/du + dP/dv), write P (+ N).
  const double scalarBytes = 12 + 12 + 4 + 12;
  const double textureBytes = 12 + 12 + 8 + 12 + 12 + 12 + 12;
  const char* labels[] = { "vtkWarpScalar", "vtkWarpScalar + vtkPolyDataNormals",
    "vtkWarpScalar + vtkPolyDataNormals (no split, no consistency)",
    "vtkProbeFilter (texture space) + vtkWarpScalar + vtkPolyDataNormals",
    "texture, default (dPdu/dPdv from triangles, recompute normals)",
    "texture, dPdu/dPdv given, recompute normals", "point scalars, default (recompute normals)",
    "point scalars, normals passed through" };
  const double bytes[] = { scalarBytes, 0, 0, 0, 0, textureBytes, 0, scalarBytes };
  const std::vector<dmbench::Case> cases = Cases();
  for (const int threads : { 1, 2 })
  {
    vtkSMPTools::Initialize(threads);
    const double triad = dmbench::TriadBytesPerSecond();
    const std::vector<dmbench::Timing> t = dmbench::TimeCases(parent.Program, cases, threads, 5);
    std::printf("\n%d thread(s); STREAM triad %.1f GB/s; load average %s\n", threads, triad * 1e-9,
      dmbench::LoadAverage().c_str());
    std::printf("  %-68s %9s %18s %8s %s\n", "", "cold", "warm (median)", "cpu", "warm % of triad");
    for (size_t c = 0; c < cases.size(); ++c)
    {
      std::printf("  %-68s %6.1f ms %7.1f (%7.1f) ms %6.1f ms", labels[c], 1e3 * t[c].Cold,
        1e3 * t[c].Best(), 1e3 * t[c].Median(), 1e3 * t[c].Cpu);
      if (bytes[c] > 0)
      {
        std::printf("  %4.1f%%", 100.0 * bytes[c] * n / t[c].Best() / triad);
      }
      std::printf("\n");
    }
    auto ratio = [&](const char* what, int ours, int anchor, const char* goal)
    {
      std::printf("  %-66s cold %5.2fx  warm %5.2fx  %s\n", what, t[anchor].Cold / t[ours].Cold,
        t[anchor].Best() / t[ours].Best(), goal);
    };
    std::printf("  speed-ups (anchor time / ours):\n");
    ratio("texture default vs vtkWarpScalar + vtkPolyDataNormals", TextureDerived,
      WarpScalarNormals, "(goal >= 5x)");
    ratio("texture default vs the same, no split, no consistency", TextureDerived,
      WarpScalarNormalsFast, "");
    ratio(
      "texture default vs vtkProbeFilter + that chain", TextureDerived, ProbeWarpScalarNormals, "");
    ratio("point scalars default vs vtkWarpScalar + vtkPolyDataNormals", ScalarsRecompute,
      WarpScalarNormals, "(goal >= 5x)");
    ratio("point scalars default vs the same, no split, no consistency", ScalarsRecompute,
      WarpScalarNormalsFast, "");
    ratio("texture, dPdu/dPdv given vs vtkWarpScalar (throughput)", TextureGiven, WarpScalar,
      "(goal >= 0.8x)");
    ratio("point scalars, normals passed vs vtkWarpScalar", ScalarsPass, WarpScalar, "");
    ratio("texture default vs vtkWarpScalar alone", TextureDerived, WarpScalar, "");
  }
  parent.PrintLoad();
  return EXIT_SUCCESS;
}
