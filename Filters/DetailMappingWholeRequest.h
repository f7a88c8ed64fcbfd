// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// The request an input needs when the filter works on all of it in a distributed run or a
// streamed one: its whole data, as one piece without ghost levels, on every rank (an image's
// whole extent: a surface's texture coordinates can point anywhere in a map, and the image
// filters differentiate or integrate the whole map; both meshes of a bake). The pipeline
// would otherwise ask each rank for the output's piece. And, for a filter whose output is an
// image, the crop of its result to the piece that was asked for.
#ifndef DetailMappingWholeRequest_h
#define DetailMappingWholeRequest_h

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkStreamingDemandDrivenPipeline.h"

namespace detailmapping
{
// Asks the first connection of `port` (if any) for all of its data.
inline void RequestWhole(vtkInformationVector* port)
{
  vtkInformation* info = port->GetInformationObject(0);
  if (!info)
  {
    return;
  }
  using SDDP = vtkStreamingDemandDrivenPipeline;
  info->Set(SDDP::UPDATE_PIECE_NUMBER(), 0);
  info->Set(SDDP::UPDATE_NUMBER_OF_PIECES(), 1);
  info->Set(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  if (info->Has(SDDP::WHOLE_EXTENT()))
  {
    info->Set(SDDP::UPDATE_EXTENT(), info->Get(SDDP::WHOLE_EXTENT()), 6);
  }
}

// Crops the image output of `outputVector` to the extent asked of it, where that is less
// than what RequestData made.
inline void CropToRequest(vtkInformationVector* outputVector)
{
  vtkInformation* info = outputVector->GetInformationObject(0);
  vtkImageData* image = vtkImageData::GetData(info);
  using SDDP = vtkStreamingDemandDrivenPipeline;
  if (image && info->Has(SDDP::UPDATE_EXTENT()))
  {
    image->Crop(info->Get(SDDP::UPDATE_EXTENT()));
  }
}
}

#endif
