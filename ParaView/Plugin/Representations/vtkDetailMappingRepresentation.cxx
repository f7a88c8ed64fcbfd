// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDetailMappingRepresentation.h"

#include "vtkDetailMappingCompositeMapper.h"
#include "vtkDetailMappingMapper.h"
#include "vtkImageData.h"
#include "vtkOIIOImageReader.h"
#include "vtkObjectFactory.h"
#include "vtkPVView.h"

vtkStandardNewMacro(vtkDetailMappingRepresentation);

namespace
{
// Calls a vtkDetailMappingMapper setter on the detail mappers of both mappers.
template <typename Setter, typename Value>
void SetOnMappers(vtkMapper* mapper, vtkMapper* lodMapper, Setter setter, Value value)
{
  for (vtkMapper* each : { mapper, lodMapper })
  {
    (vtkDetailMappingCompositeMapper::SafeDownCast(each)->GetDetailMapper()->*setter)(value);
  }
}
}

//------------------------------------------------------------------------------
vtkDetailMappingRepresentation::vtkDetailMappingRepresentation()
{
  // The superclass made vtkCompositePolyDataMapper2s; these render with detail mapping, and
  // SetupDefaults connects them as it connected those.
  this->Mapper->Delete();
  this->LODMapper->Delete();
  this->Mapper = vtkDetailMappingCompositeMapper::New();
  this->LODMapper = vtkDetailMappingCompositeMapper::New();
  this->SetupDefaults();
}

//------------------------------------------------------------------------------
vtkDetailMappingRepresentation::~vtkDetailMappingRepresentation() = default;

//------------------------------------------------------------------------------
vtkDetailMappingMapper* vtkDetailMappingRepresentation::GetDetailMapper()
{
  return vtkDetailMappingCompositeMapper::SafeDownCast(this->Mapper)->GetDetailMapper();
}

//------------------------------------------------------------------------------
int vtkDetailMappingRepresentation::GetRenderedTechnique()
{
  return vtkDetailMappingCompositeMapper::SafeDownCast(this->Mapper)->GetRenderedTechnique();
}

//------------------------------------------------------------------------------
#define vtkDetailMappingRepresentationSetter(name, type)                                   \
  void vtkDetailMappingRepresentation::Set##name(type value)                              \
  {                                                                                        \
    SetOnMappers(this->Mapper, this->LODMapper, &vtkDetailMappingMapper::Set##name, value); \
  }
vtkDetailMappingRepresentationSetter(Technique, int);
vtkDetailMappingRepresentationSetter(HeightScale, double);
vtkDetailMappingRepresentationSetter(MidLevel, double);
vtkDetailMappingRepresentationSetter(HeightComponent, int);
vtkDetailMappingRepresentationSetter(Wrap, int);
vtkDetailMappingRepresentationSetter(NormalSpace, int);
vtkDetailMappingRepresentationSetter(GreenConvention, int);
vtkDetailMappingRepresentationSetter(MinSteps, int);
vtkDetailMappingRepresentationSetter(MaxSteps, int);
vtkDetailMappingRepresentationSetter(RefinementSteps, int);
vtkDetailMappingRepresentationSetter(SelfShadowing, bool);
vtkDetailMappingRepresentationSetter(DepthCorrection, bool);
vtkDetailMappingRepresentationSetter(VertexDisplacement, bool);
vtkDetailMappingRepresentationSetter(ClipToTextureBounds, bool);
vtkDetailMappingRepresentationSetter(TessellationEdgeLength, double);
vtkDetailMappingRepresentationSetter(TangentsArrayName, const char*);
#undef vtkDetailMappingRepresentationSetter

//------------------------------------------------------------------------------
void vtkDetailMappingRepresentation::SetHeightMapFileName(const char* name)
{
  const std::string value = name ? name : "";
  if (value != this->HeightMapFileName)
  {
    this->HeightMapFileName = value;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkDetailMappingRepresentation::SetNormalMapFileName(const char* name)
{
  const std::string value = name ? name : "";
  if (value != this->NormalMapFileName)
  {
    this->NormalMapFileName = value;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkImageData* vtkDetailMappingRepresentation::ReadMap(
  vtkOIIOImageReader* reader, const std::string& fileName)
{
  if (fileName.empty())
  {
    return nullptr;
  }
  reader->SetFileName(fileName.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  return image->GetNumberOfPoints() > 0 ? image : nullptr;
}

//------------------------------------------------------------------------------
int vtkDetailMappingRepresentation::ProcessViewRequest(
  vtkInformationRequestKey* request_type, vtkInformation* inInfo, vtkInformation* outInfo)
{
  if (request_type == vtkPVView::REQUEST_RENDER())
  {
    vtkImageData* height = ReadMap(this->HeightMapReader, this->HeightMapFileName);
    vtkImageData* normal = ReadMap(this->NormalMapReader, this->NormalMapFileName);
    SetOnMappers(this->Mapper, this->LODMapper, &vtkDetailMappingMapper::SetHeightMap, height);
    SetOnMappers(this->Mapper, this->LODMapper, &vtkDetailMappingMapper::SetNormalMap, normal);
  }
  return this->Superclass::ProcessViewRequest(request_type, inInfo, outInfo);
}

//------------------------------------------------------------------------------
void vtkDetailMappingRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "HeightMapFileName: " << this->HeightMapFileName << "\n";
  os << indent << "NormalMapFileName: " << this->NormalMapFileName << "\n";
  os << indent << "DetailMapper:\n";
  this->GetDetailMapper()->PrintSelf(os, indent.GetNextIndent());
}
