// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// detailmap tangents: MikkTSpace tangent frames (M. S. Mikkelsen, "Simulation of wrinkled
// surfaces revisited", MSc thesis, University of Copenhagen, 2008) added to a mesh, through
// vtkTangentFrames.
#include "DetailMapCommands.h"
#include "DetailMapIO.h"
#include "DetailMapProgress.h"

#include "vtkTangentFrames.h"

#include "vtkNew.h"
#include "vtkPolyData.h"

namespace detailmap
{
namespace
{
const char* const Usage =
  "usage: detailmap tangents IN OUT\n"
  "Adds MikkTSpace tangent frames (the 4-component \"MikkTSpaceTangents\" array) to the mesh IN.\n";

int Run(const Arguments& args)
{
  args.RequirePositional(2, "tangents takes IN and OUT");
  Watch watch("tangents");
  auto mesh = ReadMesh(args.Positional[0], watch);
  vtkNew<vtkTangentFrames> frames;
  watch.On(frames);
  frames->SetInputData(mesh);
  watch.Update(frames);
  WriteMesh(frames->GetOutput(), args.Positional[1], watch);
  return 0;
}
}

Subcommand TangentsCommand()
{
  return { "tangents", Usage, {}, Run };
}
}
