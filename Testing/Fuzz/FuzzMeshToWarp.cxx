// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Fuzz target: a mesh file (OBJ, VTP or PLY) through VTK's reader, then vtkTangentFrames,
// then vtkWarpByHeightMap (on the frames' output, and on the mesh as read).
// Input: byte 0 picks the reader, byte 1 the filters' settings; the rest is the file.
// Exceptions from VTK's readers are caught as detailmap catches them; one from our
// filters is a finding.
#include "FuzzCommon.h"

#include "DetailMappingMeshFileCheck.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTangentFrames.h"
#include "vtkWarpByHeightMap.h"
#include "vtkXMLPolyDataReader.h"

#include <exception>

namespace
{
// A 4 x 4 float height map with a bump in the middle.
vtkImageData* HeightMap()
{
  static vtkSmartPointer<vtkImageData> map = []()
  {
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(4, 4, 1);
    image->AllocateScalars(VTK_FLOAT, 1);
    auto* heights = static_cast<float*>(image->GetScalarPointer());
    for (int p = 0; p < 16; ++p)
    {
      heights[p] = (p == 5 || p == 6 || p == 9 || p == 10) ? 1.0f : 0.0f;
    }
    return image;
  }();
  return map;
}

vtkSmartPointer<vtkAlgorithm> MakeReader(int which, const std::string& file)
{
  vtkSmartPointer<vtkAlgorithm> reader;
  switch (which)
  {
    case 0:
    {
      auto obj = vtkSmartPointer<vtkOBJReader>::New();
      obj->SetFileName(file.c_str());
      reader = obj;
      break;
    }
    case 1:
    {
      auto vtp = vtkSmartPointer<vtkXMLPolyDataReader>::New();
      vtp->SetFileName(file.c_str());
      reader = vtp;
      break;
    }
    default:
    {
      auto ply = vtkSmartPointer<vtkPLYReader>::New();
      ply->SetFileName(file.c_str());
      reader = ply;
      break;
    }
  }
  return reader;
}

void Warp(vtkPolyData* mesh, uint8_t settings, const char* where)
{
  vtkNew<vtkWarpByHeightMap> warp;
  warp->SetInputData(mesh);
  warp->SetHeightMapData(HeightMap());
  warp->SetHeightScale(0.1);
  warp->SetHeightSource(
    (settings & 0x01) ? vtkWarpByHeightMap::POINT_SCALARS : vtkWarpByHeightMap::TEXTURE);
  warp->SetInterpolation((settings >> 1) % 3);
  warp->SetWrap((settings >> 3) % 3);
  warp->SetRecomputeNormals((settings & 0x20) != 0);
  warp->SetOutputTangentFrames((settings & 0x40) != 0);
  warp->SetOutputHeight(true);
  warp->Update();
  dmfuzz::RequireFinite(warp->GetOutput()->GetPointData(),
    { "Normals", "MikkTSpaceTangents", "Tangents", "Height", "dPdu", "dPdv" }, where);
  dmfuzz::RequireFinite(
    warp->GetOutput()->GetPoints() ? warp->GetOutput()->GetPoints()->GetData() : nullptr, where);
}
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  dmfuzz::Setup();
  dmfuzz::Bytes bytes(data, size);
  static const char* const extensions[] = { ".obj", ".vtp", ".ply" };
  const int which = bytes.Pick(3);
  const uint8_t settings = bytes.Byte();
  const std::string file = dmfuzz::ScratchFile(bytes.Rest(), bytes.RestSize(), extensions[which]);

  // Refused as detailmap refuses them: VTK 9.1's PLY and OBJ readers trust the file.
  if ((which == 2 && !detailmapping::CheckPLYFile(file).empty()) ||
    (which == 0 && !detailmapping::CheckOBJIndices(file).empty()))
  {
    std::remove(file.c_str());
    return 0;
  }
  vtkSmartPointer<vtkAlgorithm> reader = MakeReader(which, file);
  try
  {
    reader->Update();
  }
  catch (const std::exception&)
  {
    std::remove(file.c_str());
    return 0; // VTK's readers throw on some files; detailmap reports that in one line
  }
  std::remove(file.c_str());
  vtkPolyData* mesh = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!mesh)
  {
    return 0;
  }

  vtkNew<vtkTangentFrames> frames;
  frames->SetInputData(mesh);
  frames->SetSplitVertices((settings & 0x80) == 0);
  frames->SetFlipHandedness((settings & 0x10) != 0);
  frames->SetOutputDerivatives((settings & 0x40) != 0);
  frames->SetGenerateVTKTangents((settings & 0x20) != 0);
  frames->Update();
  dmfuzz::RequireFinite(frames->GetOutput()->GetPointData(),
    { "MikkTSpaceTangents", "Tangents", "dPdu", "dPdv" }, "vtkTangentFrames");

  Warp(frames->GetOutput(), settings, "vtkWarpByHeightMap after vtkTangentFrames");
  Warp(mesh, settings, "vtkWarpByHeightMap");
  return 0;
}
