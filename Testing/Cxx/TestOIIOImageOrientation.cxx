// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Orientation and channel order, against files written by oiiotool (an independent writer):
// a 5x3 picture, transparent black but for its four corners, top-left (0.2, 0.4, 0.6),
// top-right red, bottom-left green and bottom-right blue, all opaque, and its centre,
// black with alpha 0.6. (Colour is kept apart from partial alpha: oiiotool takes colours
// as premultiplied and divides them by alpha when it writes a PNG.)
// VTK's row 0 is the bottom row of the picture.
// Also: MIP levels and subimages of files oiiotool made.
#include "DetailMappingTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOIIOImageReader.h"
#include "vtkPointData.h"

#include <cmath>

namespace
{
struct Corner
{
  int I, J; // VTK texel indices
  double Value[4];
};

const Corner Corners[] = {
  { 0, 2, { 0.2, 0.4, 0.6, 1 } }, // top-left of the picture
  { 4, 2, { 1, 0, 0, 1 } },       // top-right
  { 0, 0, { 0, 1, 0, 1 } },       // bottom-left
  { 4, 0, { 0, 0, 1, 1 } },       // bottom-right
  { 2, 1, { 0, 0, 0, 0.6 } },     // centre
  { 1, 1, { 0, 0, 0, 0 } },       // transparent black
};
}

int TestOIIOImageOrientation(int argc, char* argv[])
{
  dmtest::Checker check;
  const std::string temp = dmtest::Argument(argc, argv, "-T");
  struct File
  {
    const char* Name;
    int Type;
    int Channels;
    double Max;       // the integer range, or 1 for float
    double Tolerance; // in normalized units: oiiotool's own quantization of 0.2, 0.4, ...
  };
  const File files[] = {
    { "orient.png", VTK_UNSIGNED_CHAR, 4, 255.0, 1.0 / 255 },
    { "orient.tif", VTK_UNSIGNED_SHORT, 4, 65535.0, 1.0 / 65535 },
    { "orient.exr", VTK_FLOAT, 4, 1.0, 1e-3 }, // half precision
    { "orient.tga", VTK_UNSIGNED_CHAR, 4, 255.0, 1.0 / 255 },
    { "orient.ppm", VTK_UNSIGNED_CHAR, 3, 255.0, 1.0 / 255 },
  };
  for (const File& f : files)
  {
    const std::string path = temp + "/" + f.Name;
    vtkNew<vtkOIIOImageReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkImageData* image = reader->GetOutput();
    int dims[3];
    image->GetDimensions(dims);
    if (!check(dims[0] == 5 && dims[1] == 3 && dims[2] == 1, std::string(f.Name) + " is 5x3") ||
      !check(image->GetScalarType() == f.Type, std::string(f.Name) + " keeps its type") ||
      !check(image->GetNumberOfScalarComponents() == f.Channels,
        std::string(f.Name) + " keeps its channels"))
    {
      continue;
    }
    check(image->GetPointData()->GetScalars()->GetName() &&
        std::string(image->GetPointData()->GetScalars()->GetName()) == "ImageFile",
      "scalars are named ImageFile");
    for (const Corner& corner : Corners)
    {
      for (int c = 0; c < f.Channels; ++c)
      {
        const double got = image->GetScalarComponentAsDouble(corner.I, corner.J, 0, c) / f.Max;
        const double want = corner.Value[c];
        check(std::abs(got - want) <= f.Tolerance,
          std::string(f.Name) + ": texel (" + std::to_string(corner.I) + ", " +
            std::to_string(corner.J) + ") channel " + std::to_string(c) + " is " +
            std::to_string(want) + ", got " + std::to_string(got));
      }
    }
  }

  {
    vtkNew<vtkOIIOImageReader> reader;
    const std::string path = temp + "/orient-mip.tx";
    reader->SetFileName(path.c_str());
    reader->UpdateInformation();
    check(reader->GetNumberOfMipLevels() == 4, "8x8 texture has 4 MIP levels");
    reader->SetMipLevel(2);
    reader->Update();
    int dims[3];
    reader->GetOutput()->GetDimensions(dims);
    check(dims[0] == 2 && dims[1] == 2, "MIP level 2 is 2x2");
  }
  {
    vtkNew<vtkOIIOImageReader> reader;
    const std::string path = temp + "/orient-multi.tif";
    reader->SetFileName(path.c_str());
    reader->UpdateInformation();
    check(reader->GetNumberOfSubImages() == 2, "two subimages");
    reader->SetSubImage(1);
    reader->Update();
    int dims[3];
    reader->GetOutput()->GetDimensions(dims);
    check(dims[0] == 2 && dims[1] == 2 && reader->GetOutput()->GetNumberOfScalarComponents() == 1,
      "subimage 1 is 2x2 with 1 channel");
  }
  return check.Result();
}
