// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// What the surface filters whose result at a point depends on the triangles around it
// (vtkTangentFrames, vtkWarpByHeightMap) do in a distributed pipeline, as VTK's own
// vtkPPolyDataNormals does (VTK 9.1 to 9.7): ask the input for one ghost level more than the
// output was asked for, so that every point of the piece's own cells (and of the ghost
// levels asked for downstream) sees its whole fan; the ghost cells then pass to the output
// marked, in the input's vtkGhostType arrays, for the consumers that skip ghosts (ParaView's
// representations, the parallel writers). A run of one piece asks for what it was asked for,
// so a serial result never changes.
#ifndef DetailMappingGhostLevels_h
#define DetailMappingGhostLevels_h

#include "vtkInformation.h"                   // For vtkInformation
#include "vtkInformationVector.h"             // For vtkInformationVector
#include "vtkStreamingDemandDrivenPipeline.h" // For the update keys

namespace detailmapping
{
// In RequestUpdateExtent, after the executive copied the output's request to the inputs:
// one more ghost level for the first connection of `inputPort` when the output is one piece
// of several. Returns 1, RequestUpdateExtent's success.
inline int RequestOneMoreGhostLevel(
  vtkInformationVector* inputPort, vtkInformationVector* outputVector)
{
  using SDDP = vtkStreamingDemandDrivenPipeline;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkInformation* inInfo = inputPort ? inputPort->GetInformationObject(0) : nullptr;
  if (outInfo && inInfo && outInfo->Get(SDDP::UPDATE_NUMBER_OF_PIECES()) > 1)
  {
    inInfo->Set(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS(),
      outInfo->Get(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS()) + 1);
  }
  return 1;
}

// In RequestData: whether the output is one piece of several, where an empty piece is a rank
// that holds no part of the data, not a fault to warn of.
inline bool IsPieceOfSeveral(vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  return outInfo && outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()) > 1;
}
}

#endif
