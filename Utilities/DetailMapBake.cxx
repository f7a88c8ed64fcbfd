// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// detailmap bake: a high-poly mesh's normals and heights baked into maps on a low-poly
// mesh's UVs by casting rays along the low-poly normals (P. Cignoni, C. Montani,
// C. Rocchini, R. Scopigno, "A general method for preserving attribute values on simplified
// meshes", IEEE Visualization 1998), through vtkNormalMapBaker.
#include "DetailMapCommands.h"
#include "DetailMapFailure.h"
#include "DetailMapIO.h"
#include "DetailMapProgress.h"

#include "vtkNormalMapBaker.h"

#include "vtkImageData.h"
#include "vtkImageShiftScale.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <cstdio>

namespace detailmap
{
namespace
{
const char* const Usage =
  "usage: detailmap bake --low LOW --high HIGH --out PREFIX [--size N] [--space tangent|object]\n"
  "                      [--max-distance D] [--padding P] [--samples K] [--engine embree|locator]\n"
  "Bakes the high-poly mesh HIGH onto the UVs of the low-poly mesh LOW: PREFIX-normal.png\n"
  "(16-bit, 0.5 n + 0.5), PREFIX-height.exr (float, signed distance along the low-poly normal)\n"
  "and PREFIX-coverage.png. N x N texels (default 1024), rays up to D each way (default 1% of\n"
  "the low-poly's size), P texels of padding (default 4), K x K samples per texel (default 1).\n";

// The default --size, a common map size.
constexpr int DefaultSize = 1024;
// The default --padding: 4 texels keep bilinear filtering and the first two mipmap levels
// (2 x 2 and 4 x 4 texel footprints) of a covered region clear of the background.
constexpr int DefaultPadding = 4;
// The default --samples: one ray per texel; more smooths edges at K x K the cost.
constexpr int DefaultSamples = 1;
// vtkNormalMapBaker's own limit on SamplesPerTexel; the tool refuses more, not clamps.
constexpr int MostSamples = 16;
// The range of --padding (vtkNormalMapBaker clamps it silently), and of the default
// --max-distance (the baker checks a given one: rays are single precision, so the distance
// stays far from float's range).
constexpr int MostPadding = 1024;
constexpr double LeastMaxDistance = 1e-30;
constexpr double MostMaxDistance = 1e15;
// The default --max-distance, as a fraction of the low-poly's bounding-box diagonal: far
// enough for a high-poly made from the low-poly, near enough not to hit the far side.
constexpr double DefaultMaxDistanceFraction = 0.01;

// vtkImageShiftScale computes (n + shift) * scale: with these, 0.5 n + 0.5, the usual
// normal-map encoding, which takes unit normals into [0, 1].
constexpr double EncodeShift = 1.0;
constexpr double EncodeScale = 0.5;

// The files bake writes, PREFIX followed by these, and the writer's bit depth for each:
// 16-bit normals (an 8-bit map bands in shading), float heights (signed, in mesh units)
// and 8-bit coverage.
struct Map
{
  const char* Array;
  const char* Suffix;
  int Bits;
};
const Map NormalMap = { "Normals", "-normal.png", 16 };
const Map HeightMap = { "Height", "-height.exr", 32 };
const Map CoverageMap = { "Coverage", "-coverage.png", 8 };

void RequireMeshes(const Arguments& args)
{
  if (!args.Has("--low") || !args.Has("--high") || !args.Has("--out") || !args.Positional.empty())
  {
    ThrowUsage("bake takes --low LOW --high HIGH --out PREFIX");
  }
}

// The baker's settings from the command line, in the order the original tool read them.
void Configure(vtkNormalMapBaker* baker, const Arguments& args, vtkPolyData* low, int size)
{
  baker->SetResolution(size, size);
  baker->SetNormalSpace(Choice("--space", args.String("--space", "tangent"),
    { { "tangent", vtkNormalMapBaker::TANGENT_SPACE },
      { "object", vtkNormalMapBaker::OBJECT_SPACE } }));
  const double fallback = DefaultMaxDistanceFraction * low->GetLength();
  if (!args.Has("--max-distance") && !(fallback >= LeastMaxDistance && fallback <= MostMaxDistance))
  {
    throw Failure("the low-poly mesh's size is " + std::to_string(low->GetLength()) +
      " (NaN or infinite points?): give --max-distance");
  }
  baker->SetMaxRayDistance(args.Number("--max-distance", fallback));
  baker->SetPadding(args.IntegerInRange("--padding", DefaultPadding, 0, MostPadding));
  baker->SetSamplesPerTexel(args.IntegerInRange("--samples", DefaultSamples, 1, MostSamples));
  baker->SetRayEngine(Choice("--engine", args.String("--engine", "embree"),
    { { "embree", vtkNormalMapBaker::EMBREE }, { "locator", vtkNormalMapBaker::CELL_LOCATOR } }));
}

std::string FileName(const std::string& prefix, const Map& map)
{
  return prefix + map.Suffix;
}

// The normals, encoded into [0, 1] and written as integers.
void WriteNormals(vtkImageData* maps, const std::string& prefix, Watch& watch)
{
  vtkNew<vtkImageShiftScale> encode;
  encode->SetInputData(maps);
  encode->SetShift(EncodeShift);
  encode->SetScale(EncodeScale);
  encode->SetOutputScalarTypeToFloat();
  WriteImage(encode->GetOutputPort(), FileName(prefix, NormalMap), NormalMap.Bits, watch);
}

// One of the maps' other arrays, as the scalars of an image of its own.
void WriteArray(vtkImageData* maps, const Map& map, const std::string& prefix, Watch& watch)
{
  vtkNew<vtkImageData> single;
  single->SetExtent(maps->GetExtent());
  single->GetPointData()->SetScalars(maps->GetPointData()->GetArray(map.Array));
  WriteImage(single, FileName(prefix, map), map.Bits, watch);
}

void Report(vtkNormalMapBaker* baker, const std::string& prefix, int size)
{
  std::printf("%s %s %s: %lld rays, %lld of %d texels covered\n",
    FileName(prefix, NormalMap).c_str(), FileName(prefix, HeightMap).c_str(),
    FileName(prefix, CoverageMap).c_str(), static_cast<long long>(baker->GetNumberOfRays()),
    static_cast<long long>(baker->GetNumberOfCoveredTexels()), size * size);
}

int Run(const Arguments& args)
{
  RequireMeshes(args);
  Watch watch("bake");
  auto low = ReadMesh(args.String("--low", ""), watch);
  auto high = ReadMesh(args.String("--high", ""), watch);
  vtkNew<vtkNormalMapBaker> baker;
  watch.On(baker);
  baker->SetLowPolyData(low);
  baker->SetHighPolyData(high);
  const int size = args.Integer("--size", DefaultSize);
  Configure(baker, args, low, size);
  watch.Update(baker);

  const std::string prefix = args.String("--out", "");
  vtkImageData* maps = baker->GetOutput();
  WriteNormals(maps, prefix, watch);
  for (const Map* map : { &HeightMap, &CoverageMap })
  {
    WriteArray(maps, *map, prefix, watch);
  }
  Report(baker, prefix, size);
  return 0;
}
}

Subcommand BakeCommand()
{
  return { "bake", Usage,
    { { "--low", 1 }, { "--high", 1 }, { "--out", 1 }, { "--size", 1 }, { "--space", 1 },
      { "--max-distance", 1 }, { "--padding", 1 }, { "--samples", 1 }, { "--engine", 1 } },
    Run };
}
}
