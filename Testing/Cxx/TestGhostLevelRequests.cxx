// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// The pipeline requests of vtkTangentFrames and vtkWarpByHeightMap in a distributed run
// (DetailMappingGhostLevels.h): asked for a piece of several with g ghost levels, each asks its
// surface input for g + 1, so that a chain of them asks for one more a filter; asked for one
// piece, each asks for what it was asked for (a serial run is unchanged). An empty piece of
// several is no fault (no warning); an empty serial input still warns. vtkWarpByHeightMap asks
// for its height map whole. ParaView.Distributed (lane 4) checks the arrays of a run on 2 MPI
// ranks against the serial run.
#include "DetailMappingTestUtilities.h"

#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkRTAnalyticSource.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTangentFrames.h"
#include "vtkTexturedSphereSource.h"
#include "vtkTriangleFilter.h"
#include "vtkWarpByHeightMap.h"

#include <algorithm>
#include <string>

namespace
{
// The ghost levels `filter` asks of its surface input when its output is asked for piece
// `piece` of `pieces` with `ghosts` ghost levels. (Modified: the executive passes a request
// of one piece upstream only when the filter runs, and a request of more ghost levels than
// the output has does not make a one-piece output run again.)
int AskedGhostLevels(vtkAlgorithm* filter, int piece, int pieces, int ghosts)
{
  filter->Modified();
  filter->UpdatePiece(piece, pieces, ghosts);
  return filter->GetInputInformation(0, 0)->Get(
    vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS());
}
}

int TestGhostLevelRequests(int, char*[])
{
  dmtest::Checker check;
  vtkNew<vtkTexturedSphereSource> sphere; // normals and texture coordinates
  sphere->SetThetaResolution(16);
  sphere->SetPhiResolution(8);
  // A filter that asks for no ghost levels of its own: what the executive passes on.
  vtkNew<vtkTriangleFilter> plain;
  plain->SetInputConnection(sphere->GetOutputPort());
  const int serialGhosts = AskedGhostLevels(plain, 0, 1, 1);

  vtkNew<vtkTangentFrames> frames;
  frames->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkWarpByHeightMap> warp;
  warp->SetInputConnection(sphere->GetOutputPort());
  warp->SetHeightMapData(
    dmtest::MakeImage(8, 8, VTK_FLOAT, [](int i, int j) { return 0.01 * (i + j); }));
  for (vtkAlgorithm* filter :
    { static_cast<vtkAlgorithm*>(frames), static_cast<vtkAlgorithm*>(warp) })
  {
    const std::string name = filter->GetClassName();
    check(AskedGhostLevels(filter, 0, 2, 0) == 1, name + ": piece 0 of 2 asks for 1 ghost level");
    check(AskedGhostLevels(filter, 2, 3, 2) == 3, name + ": piece 2 of 3, 2 levels, asks for 3");
    check(AskedGhostLevels(filter, 0, 1, 0) == 0, name + ": one piece asks for no ghost level");
    check(AskedGhostLevels(filter, 0, 1, 1) == serialGhosts,
      name + ": one piece asks for what a plain filter asks for");
  }

  // The height map on port 1, from a source that makes the extent asked of it: asked for
  // whole, as one piece, whatever piece of the surface is asked for.
  {
    vtkNew<vtkRTAnalyticSource> heights;
    heights->SetWholeExtent(0, 15, 0, 15, 0, 0);
    vtkNew<vtkWarpByHeightMap> mapped;
    mapped->SetInputConnection(sphere->GetOutputPort());
    mapped->SetInputConnection(1, heights->GetOutputPort());
    mapped->SetHeightScale(0.001);
    mapped->UpdatePiece(1, 2, 0);
    vtkInformation* map = mapped->GetInputInformation(1, 0);
    using SDDP = vtkStreamingDemandDrivenPipeline;
    const int* asked = map->Get(SDDP::UPDATE_EXTENT());
    const int whole[6] = { 0, 15, 0, 15, 0, 0 };
    check(asked && std::equal(whole, whole + 6, asked) &&
        map->Get(SDDP::UPDATE_NUMBER_OF_PIECES()) == 1 &&
        heights->GetOutput()->GetNumberOfPoints() == 16 * 16,
      "the height map is asked for whole by a piece of the surface");
  }

  // A chain: each fan-dependent filter adds its level.
  warp->SetInputConnection(frames->GetOutputPort());
  check(AskedGhostLevels(warp, 1, 2, 0) == 1, "warp after frames: the warp asks for 1");
  check(frames->GetInputInformation(0, 0)->Get(
          vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS()) == 2,
    "warp after frames: the frames ask for 2");
  check(warp->GetOutput()->GetNumberOfPoints() > 0, "the chain's output has points");

  // An empty piece: a rank that holds nothing.
  vtkNew<vtkPolyData> empty;
  frames->SetInputData(empty);
  vtkNew<dmtest::MessageCatcher> messages;
  messages->Watch(frames);
  frames->UpdatePiece(1, 2, 0);
  check(frames->GetOutput()->GetNumberOfPoints() == 0, "an empty piece gives an empty output");
  dmtest::CheckNoMessages(check, *messages);
  frames->Modified();
  frames->Update();
  check(messages->WarningMentions({ "empty" }), "an empty serial input still warns");
  return check.Result();
}
