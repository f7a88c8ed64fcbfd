// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
#include "DetailMapIO.h"

#include "DetailMapFailure.h"
#include "DetailMapProgress.h"
#include "DetailMappingMeshFileCheck.h"

#include "vtkOIIOImageReader.h"
#include "vtkOIIOImageWriter.h"

#include "vtkAlgorithm.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkOBJWriter.h"
#include "vtkPLYReader.h"
#include "vtkPLYWriter.h"
#include "vtkPolyData.h"
#include "vtkPolyDataReader.h"
#include "vtkPolyDataWriter.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <vtksys/SystemTools.hxx>

namespace detailmap
{
namespace
{
std::string Extension(const std::string& file)
{
  return vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameLastExtension(file));
}

void RequireFile(const std::string& file)
{
  if (!vtksys::SystemTools::FileExists(file, true))
  {
    throw Failure("no such file: " + file);
  }
}

Failure UnknownMeshFormat(const std::string& ext, const std::string& file)
{
  return Failure("unknown mesh format " + ext + " (use .vtp, .vtk, .ply or .obj): " + file);
}

template <typename Reader>
vtkSmartPointer<vtkAlgorithm> NewReader(const std::string& file)
{
  auto reader = vtkSmartPointer<Reader>::New();
  reader->SetFileName(file.c_str());
  return reader;
}

// The reader for the mesh format of `file`'s extension.
vtkSmartPointer<vtkAlgorithm> NewMeshReader(const std::string& file)
{
  const std::string ext = Extension(file);
  if (ext == ".vtp")
  {
    return NewReader<vtkXMLPolyDataReader>(file);
  }
  if (ext == ".vtk")
  {
    return NewReader<vtkPolyDataReader>(file);
  }
  // VTK 9.1's PLY and OBJ readers crash on some malformed files: those are refused first.
  if (ext == ".ply" || ext == ".obj")
  {
    const bool ply = ext == ".ply";
    const std::string why =
      ply ? detailmapping::CheckPLYFile(file) : detailmapping::CheckOBJIndices(file);
    if (!why.empty())
    {
      throw Failure("no mesh could be read from " + file + ": " + why);
    }
    return ply ? NewReader<vtkPLYReader>(file) : NewReader<vtkOBJReader>(file);
  }
  throw UnknownMeshFormat(ext, file);
}

template <typename Writer>
void WriteWith(vtkPolyData* mesh, const std::string& file, Watch& watch)
{
  vtkNew<Writer> writer;
  watch.On(writer);
  writer->SetInputData(mesh);
  writer->SetFileName(file.c_str());
  const int written = writer->Write();
  watch.Check();
  if (written != 1)
  {
    throw Failure("cannot write " + file);
  }
}

// Writes with a writer that already has its input.
void WriteWith(vtkOIIOImageWriter* writer, const std::string& file, int bits, Watch& watch)
{
  writer->SetFileName(file.c_str());
  writer->SetBitDepth(bits);
  writer->Write();
  watch.Check();
}
}

vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& file, Watch& watch)
{
  RequireFile(file);
  vtkSmartPointer<vtkAlgorithm> reader = NewMeshReader(file);
  watch.On(reader);
  watch.Update(reader);
  auto mesh = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!mesh || mesh->GetNumberOfPoints() == 0)
  {
    throw Failure("no mesh could be read from " + file);
  }
  return mesh;
}

void WriteMesh(vtkPolyData* mesh, const std::string& file, Watch& watch)
{
  const std::string ext = Extension(file);
  if (ext == ".vtp")
  {
    WriteWith<vtkXMLPolyDataWriter>(mesh, file, watch);
  }
  else if (ext == ".vtk")
  {
    WriteWith<vtkPolyDataWriter>(mesh, file, watch);
  }
  else if (ext == ".ply")
  {
    WriteWith<vtkPLYWriter>(mesh, file, watch);
  }
  else if (ext == ".obj")
  {
    WriteWith<vtkOBJWriter>(mesh, file, watch);
  }
  else
  {
    throw UnknownMeshFormat(ext, file);
  }
}

vtkSmartPointer<vtkImageData> ReadImage(const std::string& file, Watch& watch)
{
  RequireFile(file);
  vtkNew<vtkOIIOImageReader> reader;
  watch.On(reader);
  reader->SetFileName(file.c_str());
  watch.Update(reader);
  return reader->GetOutput();
}

void WriteImage(vtkAlgorithmOutput* image, const std::string& file, int bits, Watch& watch)
{
  vtkNew<vtkOIIOImageWriter> writer;
  watch.On(writer);
  writer->SetInputConnection(image);
  WriteWith(writer, file, bits, watch);
}

void WriteImage(vtkImageData* image, const std::string& file, int bits, Watch& watch)
{
  vtkNew<vtkOIIOImageWriter> writer;
  watch.On(writer);
  writer->SetInputData(image);
  WriteWith(writer, file, bits, watch);
}
}
