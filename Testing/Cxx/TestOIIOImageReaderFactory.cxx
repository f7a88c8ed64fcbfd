// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// vtkOIIOImageReader as a vtkImageReader2: CanReadFile, GetFileExtensions, and
// vtkImageReader2Factory, which knows no OpenEXR reader until RegisterWithFactory().
#include "DetailMappingTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkImageReader2.h"
#include "vtkImageReader2Collection.h"
#include "vtkImageReader2Factory.h"
#include "vtkNew.h"
#include "vtkOIIOImageReader.h"
#include "vtkOIIOImageWriter.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include <fstream>
#include <sstream>
#include <vtksys/SystemTools.hxx>

namespace
{
// How many vtkOIIOImageReaders the factory holds.
int RegisteredOIIOReaders()
{
  vtkNew<vtkImageReader2Collection> readers;
  vtkImageReader2Factory::GetRegisteredReaders(readers);
  int count = 0;
  vtkCollectionSimpleIterator it;
  readers->InitTraversal(it);
  while (vtkImageReader2* reader = readers->GetNextImageReader2(it))
  {
    count += reader->IsA("vtkOIIOImageReader");
  }
  return count;
}

// Whether the space-separated `list` holds `word` as one of its words.
bool HasWord(const std::string& list, const std::string& word)
{
  std::istringstream words(list);
  std::string w;
  while (words >> w)
  {
    if (w == word)
    {
      return true;
    }
  }
  return false;
}

// A value for channel c of texel (i, j) that differs for every texel and channel and is
// exact in float.
double Value(int i, int j, int c)
{
  return 0.25 * i + 8.0 * j + 100.0 * c - 3.5;
}
}

int TestOIIOImageReaderFactory(int argc, char* argv[])
{
  dmtest::Checker check;
  const std::string temp = dmtest::TemporaryDirectory(argc, argv, "TestOIIOImageReaderFactory");

  // A 3-channel float OpenEXR file, W != H, so that a transposed or flipped read shows.
  const int w = 7, h = 5, channels = 3;
  const std::string exr = temp + "/values.exr";
  {
    vtkNew<vtkImageData> image;
    image->SetDimensions(w, h, 1);
    image->AllocateScalars(VTK_FLOAT, channels);
    vtkDataArray* scalars = image->GetPointData()->GetScalars();
    for (int j = 0; j < h; ++j)
    {
      for (int i = 0; i < w; ++i)
      {
        for (int c = 0; c < channels; ++c)
        {
          scalars->SetComponent(j * w + i, c, Value(i, j, c));
        }
      }
    }
    vtkNew<vtkOIIOImageWriter> writer;
    writer->SetInputData(image);
    writer->SetFileName(exr.c_str());
    writer->Write();
    check(writer->GetErrorCode() == 0 && vtksys::SystemTools::FileExists(exr), "wrote " + exr);
  }
  const std::string text = temp + "/not-an-image.txt";
  {
    std::ofstream out(text);
    out << "This is a text file, not an image.\n";
  }
  const std::string missing = temp + "/missing.exr";
  vtksys::SystemTools::RemoveFile(missing);

  // The reader on its own.
  vtkNew<vtkOIIOImageReader> reader;
  check(reader->IsA("vtkImageReader2"), "vtkOIIOImageReader is a vtkImageReader2");
  check(reader->CanReadFile(exr.c_str()) == 3, "CanReadFile is 3 on the OpenEXR file");
  check(reader->CanReadFile(text.c_str()) == 0, "CanReadFile is 0 on a text file");
  check(reader->CanReadFile(missing.c_str()) == 0, "CanReadFile is 0 on a missing file");
  check(reader->CanReadFile(temp.c_str()) == 0, "CanReadFile is 0 on a directory");
  check(reader->CanReadFile(nullptr) == 0 && reader->CanReadFile("") == 0,
    "CanReadFile is 0 without a file name");
  const std::string extensions = reader->GetFileExtensions() ? reader->GetFileExtensions() : "";
  check(HasWord(extensions, ".exr"), "GetFileExtensions holds .exr: " + extensions);
  check(HasWord(extensions, ".png"), "GetFileExtensions holds .png");
  check(HasWord(extensions, ".tif") && HasWord(extensions, ".jpg"),
    "GetFileExtensions holds .tif and .jpg");
  check(extensions.find("..") == std::string::npos && extensions.find(':') == std::string::npos &&
      extensions.find(',') == std::string::npos && extensions.find(';') == std::string::npos,
    "GetFileExtensions is dotted extensions separated by spaces");
  check(vtkImageReader2Factory::CheckExtensionIsInExtensions("exr", extensions.c_str()),
    "vtkImageReader2Factory finds exr in GetFileExtensions");
  check(reader->GetDescriptiveName() && *reader->GetDescriptiveName(), "a descriptive name");

  // Before registration VTK 9.1's factory has no reader for OpenEXR.
  check(RegisteredOIIOReaders() == 0, "no vtkOIIOImageReader is registered at first");
  {
    vtkSmartPointer<vtkImageReader2> none;
    none.TakeReference(vtkImageReader2Factory::CreateImageReader2(exr.c_str()));
    check(!none, "before registration the factory has no reader for .exr");
  }

  vtkOIIOImageReader::RegisterWithFactory();
  vtkOIIOImageReader::RegisterWithFactory();
  check(RegisteredOIIOReaders() == 1, "RegisterWithFactory registers one reader, once");

  vtkSmartPointer<vtkImageReader2> found;
  found.TakeReference(vtkImageReader2Factory::CreateImageReader2(exr.c_str()));
  check(found && found->IsA("vtkOIIOImageReader"),
    "after registration the factory returns a vtkOIIOImageReader for .exr");
  if (found)
  {
    vtkNew<dmtest::MessageCatcher> catcher;
    catcher->Watch(found);
    found->SetFileName(exr.c_str());
    check(std::string(found->GetFileName()) == exr, "vtkImageReader2's FileName is the file");
    found->UpdateInformation();
    const int* extent = found->GetDataExtent();
    check(extent[0] == 0 && extent[1] == w - 1 && extent[2] == 0 && extent[3] == h - 1 &&
        extent[4] == 0 && extent[5] == 0,
      "DataExtent after UpdateInformation");
    check(found->GetDataScalarType() == VTK_FLOAT && found->GetNumberOfScalarComponents() == 3,
      "DataScalarType and NumberOfScalarComponents after UpdateInformation");
    found->Update();
    vtkImageData* output = found->GetOutput();
    int dims[3];
    output->GetDimensions(dims);
    check(dims[0] == w && dims[1] == h && dims[2] == 1, "the image is 7 x 5");
    vtkDataArray* scalars = output->GetPointData()->GetScalars();
    check(scalars && scalars->GetDataType() == VTK_FLOAT &&
        scalars->GetNumberOfComponents() == channels,
      "3 float channels");
    if (scalars && scalars->GetNumberOfTuples() == w * h && scalars->GetNumberOfComponents() == 3)
    {
      int wrong = 0;
      for (int j = 0; j < h; ++j)
      {
        for (int i = 0; i < w; ++i)
        {
          for (int c = 0; c < channels; ++c)
          {
            wrong += scalars->GetComponent(j * w + i, c) != Value(i, j, c);
          }
        }
      }
      check(wrong == 0, "every value comes back exactly, the right way up");
    }
    dmtest::CheckNoMessages(check, *catcher);
  }
  {
    vtkSmartPointer<vtkImageReader2> byExtension;
    byExtension.TakeReference(vtkImageReader2Factory::CreateImageReader2FromExtension(".exr"));
    check(byExtension && byExtension->IsA("vtkOIIOImageReader"),
      "CreateImageReader2FromExtension(\".exr\") gives a vtkOIIOImageReader");
  }
  {
    vtkSmartPointer<vtkImageReader2> none;
    none.TakeReference(vtkImageReader2Factory::CreateImageReader2(text.c_str()));
    check(!none, "the factory still has no reader for a text file");
    none.TakeReference(vtkImageReader2Factory::CreateImageReader2(missing.c_str()));
    check(!none, "the factory has no reader for a missing file");
  }
  return check.Result();
}
