// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// detailmap displace: displacement mapping on the CPU (R. L. Cook, "Shade trees",
// SIGGRAPH 1984): a mesh, optionally subdivided, with every point moved along its normal by
// a height map, through vtkWarpByHeightMap.
#include "DetailMapCommands.h"
#include "DetailMapIO.h"
#include "DetailMapProgress.h"

#include "vtkWarpByHeightMap.h"

#include "vtkImageData.h"
#include "vtkLinearSubdivisionFilter.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkTriangleFilter.h"

namespace detailmap
{
namespace
{
const char* const Usage =
  "usage: detailmap displace IN HEIGHTMAP OUT [--height-scale S] [--mid-level M] [--subdivide N]\n"
  "Subdivides the mesh IN N times (default 0) and moves each point by S * (h - M) along its\n"
  "normal (defaults 1 and 0), h sampled from HEIGHTMAP at its texture coordinates.\n";

// The default --mid-level: a height of 0 leaves a point where it is.
constexpr double DefaultMidLevel = 0.0;
// The largest --height-scale and --mid-level (either sign), as vtkWarpByHeightMap's.
constexpr double MostMagnitude = 1e15;
// --subdivide: none by default, and at most 8, a bound on the output's size: each
// subdivision makes four triangles of one, so 8 makes 65,536 of each input triangle.
constexpr int DefaultSubdivisions = 0;
constexpr int MostSubdivisions = 8;

// The mesh, triangulated and linearly subdivided `subdivisions` times.
vtkSmartPointer<vtkPolyData> Subdivide(vtkPolyData* mesh, int subdivisions, Watch& watch)
{
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(mesh);
  vtkNew<vtkLinearSubdivisionFilter> subdivide;
  watch.On(subdivide);
  subdivide->SetInputConnection(triangles->GetOutputPort());
  subdivide->SetNumberOfSubdivisions(subdivisions);
  watch.Update(subdivide);
  return subdivide->GetOutput();
}

int Run(const Arguments& args)
{
  args.RequirePositional(3, "displace takes IN, HEIGHTMAP and OUT");
  const int subdivisions =
    args.IntegerInRange("--subdivide", DefaultSubdivisions, 0, MostSubdivisions);
  Watch watch("displace");
  vtkSmartPointer<vtkPolyData> mesh = ReadMesh(args.Positional[0], watch);
  auto heights = ReadImage(args.Positional[1], watch);
  if (subdivisions > 0)
  {
    mesh = Subdivide(mesh, subdivisions, watch);
  }
  vtkNew<vtkWarpByHeightMap> warp;
  watch.On(warp);
  warp->SetInputData(mesh);
  warp->SetHeightMapData(heights);
  warp->SetHeightScale(
    args.NumberInRange("--height-scale", DefaultHeightScale, -MostMagnitude, MostMagnitude));
  warp->SetMidLevel(
    args.NumberInRange("--mid-level", DefaultMidLevel, -MostMagnitude, MostMagnitude));
  watch.Update(warp);
  WriteMesh(warp->GetOutput(), args.Positional[2], watch);
  return 0;
}
}

Subcommand DisplaceCommand()
{
  return { "displace", Usage,
    { { "--height-scale", 1 }, { "--mid-level", 1 }, { "--subdivide", 1 } }, Run };
}
}
