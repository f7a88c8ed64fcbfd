// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// detailmap height2normal: a height map to a tangent-space normal map, the normals of the
// surface the heights displace (J. F. Blinn, "Simulation of wrinkled surfaces", SIGGRAPH
// 1978), through vtkHeightMapToNormalMap.
#include "DetailMapCommands.h"
#include "DetailMapFailure.h"
#include "DetailMapIO.h"
#include "DetailMapProgress.h"

#include "vtkHeightMapToNormalMap.h"

#include "vtkImageData.h"
#include "vtkNew.h"

namespace detailmap
{
namespace
{
const char* const Usage =
  "usage: detailmap height2normal IN OUT [--height-scale S] [--size W H] [--kernel "
  "central|sobel|scharr]\n"
  "                               [--directx] [--wrap repeat|clamp|mirror] [--bits 8|16|32]\n"
  "Turns the height map IN into the tangent-space normal map OUT: the normals of a W x H surface\n"
  "(default 1 x 1) displaced by S * h (default 1). --bits 8 or 16 encode 0.5 n + 0.5 (default 8),\n"
  "32 writes float normals. --directx stores -v in green.\n";

// The default of each --size value: the UV square is a unit square.
constexpr double DefaultSurfaceSize = 1.0;
// The largest --height-scale (either sign), as vtkWarpByHeightMap's; --size is checked by
// vtkHeightMapToNormalMap.
constexpr double MostMagnitude = 1e15;
// --bits 8 and 16 encode 0.5 n + 0.5 in unsigned char and unsigned short; the default is
// 8, what most normal maps are.
constexpr int ByteBits = 8;
constexpr int ShortBits = 16;
constexpr int DefaultBits = ByteBits;
// --bits 32 writes float normals; for 8 and 16 the filter already makes unsigned char or
// unsigned short, and the writer keeps the image's own type (BitDepth 0).
constexpr int FloatBits = 32;
constexpr int OwnTypeBits = 0;

int ParseBits(const Arguments& args)
{
  const int bits = args.Integer("--bits", DefaultBits);
  if (bits != ByteBits && bits != ShortBits && bits != FloatBits)
  {
    throw Failure("--bits is 8, 16 or 32", BadCommandLineStatus);
  }
  return bits;
}

int OutputEncoding(int bits)
{
  return bits == ByteBits ? vtkHeightMapToNormalMap::UNSIGNED_CHAR
    : bits == ShortBits   ? vtkHeightMapToNormalMap::UNSIGNED_SHORT
                          : vtkHeightMapToNormalMap::FLOAT;
}

// The filter's settings from the command line, in the order the original tool read them.
void Configure(vtkHeightMapToNormalMap* filter, const Arguments& args, int bits)
{
  filter->SetHeightScale(
    args.NumberInRange("--height-scale", DefaultHeightScale, -MostMagnitude, MostMagnitude));
  // The second --size value is read first, as the tool always has (its one call took both
  // as arguments, which GCC evaluates right to left): "--size a b" reports "b".
  const double height = args.Number("--size", DefaultSurfaceSize, 1);
  const double width = args.Number("--size", DefaultSurfaceSize, 0);
  filter->SetSurfaceSize(width, height);
  filter->SetKernel(Choice("--kernel", args.String("--kernel", "central"),
    { { "central", vtkHeightMapToNormalMap::CENTRAL_DIFFERENCE },
      { "sobel", vtkHeightMapToNormalMap::SOBEL },
      { "scharr", vtkHeightMapToNormalMap::SCHARR } }));
  filter->SetWrap(Choice("--wrap", args.String("--wrap", "repeat"),
    { { "repeat", vtkHeightFieldSampler::REPEAT }, { "clamp", vtkHeightFieldSampler::CLAMP },
      { "mirror", vtkHeightFieldSampler::MIRROR } }));
  if (args.Has("--directx"))
  {
    filter->SetGreenConventionToDirectX();
  }
  filter->SetOutputEncoding(OutputEncoding(bits));
}

int Run(const Arguments& args)
{
  args.RequirePositional(2, "height2normal takes IN and OUT");
  const int bits = ParseBits(args);
  Watch watch("height2normal");
  vtkNew<vtkHeightMapToNormalMap> filter;
  watch.On(filter);
  filter->SetInputData(ReadImage(args.Positional[0], watch));
  Configure(filter, args, bits);
  watch.Update(filter);
  WriteImage(filter->GetOutputPort(), args.Positional[1],
    bits == FloatBits ? FloatBits : OwnTypeBits, watch);
  return 0;
}
}

Subcommand HeightToNormalCommand()
{
  return { "height2normal", Usage,
    { { "--height-scale", 1 }, { "--size", 2 }, { "--kernel", 1 }, { "--directx", 0 },
      { "--wrap", 1 }, { "--bits", 1 } },
    Run };
}
}
