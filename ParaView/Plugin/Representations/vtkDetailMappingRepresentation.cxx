// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDetailMappingRepresentation.h"

#include "DetailMappingWholeRequest.h"
#include "vtkDetailMappingCompositeMapper.h"
#include "vtkDetailMappingMapper.h"
#include "vtkImageData.h"
#include "vtkOIIOImageReader.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPVRenderView.h"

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
  this->SetNumberOfInputPorts(3);
  this->HeightMap.Port = HEIGHT_MAP_PORT;
  this->NormalMap.Port = NORMAL_MAP_PORT;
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
void vtkDetailMappingRepresentation::SetMapFileName(Map& map, const char* name)
{
  const std::string value = name ? name : "";
  if (value != map.FileName)
  {
    map.FileName = value;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkDetailMappingRepresentation::SetHeightMapFileName(const char* name)
{
  this->SetMapFileName(this->HeightMap, name);
}

//------------------------------------------------------------------------------
void vtkDetailMappingRepresentation::SetNormalMapFileName(const char* name)
{
  this->SetMapFileName(this->NormalMap, name);
}

//------------------------------------------------------------------------------
int vtkDetailMappingRepresentation::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port != HEIGHT_MAP_PORT && port != NORMAL_MAP_PORT)
  {
    return this->Superclass::FillInputPortInformation(port, info);
  }
  // Any data object, so that a map of the wrong type is reported and left out (RequestData)
  // instead of failing the surface's pipeline.
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkDetailMappingRepresentation::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->Superclass::RequestUpdateExtent(request, inputVector, outputVector))
  {
    return 0;
  }
  detailmapping::RequestWhole(inputVector[HEIGHT_MAP_PORT]);
  detailmapping::RequestWhole(inputVector[NORMAL_MAP_PORT]);
  return 1;
}

//------------------------------------------------------------------------------
int vtkDetailMappingRepresentation::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  for (Map* map : { &this->HeightMap, &this->NormalMap })
  {
    map->FromPort->Initialize();
    vtkDataObject* input = vtkDataObject::GetData(inputVector[map->Port], 0);
    if (auto* image = vtkImageData::SafeDownCast(input))
    {
      map->FromPort->ShallowCopy(image);
    }
    else if (input)
    {
      vtkErrorMacro(<< (map->Port == HEIGHT_MAP_PORT ? "HeightMap" : "NormalMap") << " is a "
                    << input->GetClassName() << ", not an image: it is not used.");
    }
  }
  return this->Superclass::RequestData(request, inputVector, outputVector);
}

//------------------------------------------------------------------------------
vtkImageData* vtkDetailMappingRepresentation::ResolveMap(Map& map, vtkInformation* viewInfo)
{
  auto* image =
    vtkImageData::SafeDownCast(vtkPVView::GetDeliveredPiece(viewInfo, this, map.Port));
  if (image && image->GetNumberOfPoints() > 0)
  {
    return image;
  }
  if (map.FileName.empty())
  {
    return nullptr;
  }
  map.Reader->SetFileName(map.FileName.c_str());
  map.Reader->Update();
  image = map.Reader->GetOutput();
  return image->GetNumberOfPoints() > 0 ? image : nullptr;
}

//------------------------------------------------------------------------------
int vtkDetailMappingRepresentation::ProcessViewRequest(
  vtkInformationRequestKey* request_type, vtkInformation* inInfo, vtkInformation* outInfo)
{
  if (!this->Superclass::ProcessViewRequest(request_type, inInfo, outInfo))
  {
    return 0;
  }
  if (request_type == vtkPVView::REQUEST_UPDATE())
  {
    // Every rank holds the whole map (RequestUpdateExtent): the root's goes to the client,
    // each rendering rank keeps its own.
    for (Map* map : { &this->HeightMap, &this->NormalMap })
    {
      vtkPVView::SetPiece(inInfo, this, map->FromPort, 0, map->Port);
      vtkPVRenderView::SetDeliverToClientAndRenderingProcesses(
        inInfo, this, true, false, map->Port);
    }
  }
  else if (request_type == vtkPVView::REQUEST_RENDER())
  {
    vtkImageData* height = this->ResolveMap(this->HeightMap, inInfo);
    vtkImageData* normal = this->ResolveMap(this->NormalMap, inInfo);
    SetOnMappers(this->Mapper, this->LODMapper, &vtkDetailMappingMapper::SetHeightMap, height);
    SetOnMappers(this->Mapper, this->LODMapper, &vtkDetailMappingMapper::SetNormalMap, normal);
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkDetailMappingRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "HeightMapFileName: " << this->HeightMap.FileName << "\n";
  os << indent << "NormalMapFileName: " << this->NormalMap.FileName << "\n";
  os << indent << "DetailMapper:\n";
  this->GetDetailMapper()->PrintSelf(os, indent.GetNextIndent());
}
