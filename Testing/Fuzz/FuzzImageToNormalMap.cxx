// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Fuzz target: an image file through vtkOIIOImageReader, then vtkHeightMapToNormalMap and
// vtkNormalMapToHeightMap on what it read.
// Input: byte 0 picks the file's extension (OpenImageIO tries the other formats when the
// one the extension names fails), byte 1 the filters' settings, bytes 2-5 a float
// HeightScale; the rest is the file.
#include "FuzzCommon.h"

#include "vtkHeightMapToNormalMap.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkNormalMapToHeightMap.h"
#include "vtkOIIOImageReader.h"
#include "vtkPointData.h"

namespace
{
const char* const Extensions[] = { ".png", ".exr", ".tif", ".tga", ".hdr", ".pnm", ".jpg", ".bmp",
  ".dds", ".psd", ".gif", ".sgi" };
constexpr int NumberOfExtensions = sizeof(Extensions) / sizeof(Extensions[0]);

// Small enough that a hostile header cannot make a run slow: 1 Mi float pixels.
constexpr vtkTypeInt64 FuzzMaximumImageBytes = 4 << 20;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  dmfuzz::Setup();
  dmfuzz::Bytes bytes(data, size);
  const int format = bytes.Pick(NumberOfExtensions);
  const uint8_t settings = bytes.Byte();
  const float heightScale = bytes.Value<float>();
  const std::string file = dmfuzz::ScratchFile(bytes.Rest(), bytes.RestSize(), Extensions[format]);

  vtkNew<vtkOIIOImageReader> reader;
  reader->SetFileName(file.c_str());
  reader->SetMaximumImageBytes(FuzzMaximumImageBytes);
  reader->SetConvertSRGBToLinear((settings & 0x80) != 0);
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  std::remove(file.c_str());
  if (image->GetNumberOfPoints() == 0)
  {
    return 0;
  }

  vtkNew<vtkHeightMapToNormalMap> toNormals;
  toNormals->SetInputData(image);
  toNormals->SetHeightScale(heightScale);
  toNormals->SetKernel(settings % 3);
  toNormals->SetWrap((settings / 3) % 3);
  toNormals->SetGreenConvention((settings / 9) % 2);
  toNormals->SetOutputEncoding((settings / 18) % 3);
  toNormals->SetHeightComponent((settings / 54) % 2);
  toNormals->Update();
  dmfuzz::RequireFinite(
    toNormals->GetOutput()->GetPointData()->GetScalars(), "vtkHeightMapToNormalMap");

  vtkNew<vtkNormalMapToHeightMap> toHeights;
  toHeights->SetInputData(image);
  toHeights->SetHeightScale(heightScale);
  toHeights->SetWrap((settings / 3) % 3);
  toHeights->SetMaxIterations(20);
  toHeights->Update();
  dmfuzz::RequireFinite(
    toHeights->GetOutput()->GetPointData()->GetScalars(), "vtkNormalMapToHeightMap");
  return 0;
}
