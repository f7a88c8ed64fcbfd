// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDetailMappingGLTFScene.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkDetailMappingMapper.h"
#include "vtkFloatArray.h"
#include "vtkGLTFDocumentLoader.h"
#include "vtkGLTFImporter.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationDoubleVectorKey.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkTangentFrames.h"
#include "vtkTexture.h"

#include <vtksys/SystemTools.hxx>

#include <cmath>
#include <string>

vtkStandardNewMacro(vtkDetailMappingGLTFScene);

namespace
{
// The normal map with glTF's scale applied: normalize((2 c - 1) * (s, s, 1)), re-encoded
// as 0.5 n + 0.5 in a float image (8-bit texels are taken as c / 255).
vtkSmartPointer<vtkImageData> ScaledNormalMap(vtkImageData* image, double scale)
{
  vtkDataArray* in = image->GetPointData()->GetScalars();
  const double range =
    in->GetDataType() == VTK_FLOAT || in->GetDataType() == VTK_DOUBLE ? 1.0 : in->GetDataTypeMax();
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->CopyStructure(image);
  vtkNew<vtkFloatArray> texels;
  texels->SetNumberOfComponents(3);
  texels->SetNumberOfTuples(in->GetNumberOfTuples());
  texels->SetName(in->GetName() ? in->GetName() : "NormalMap");
  for (vtkIdType i = 0; i < in->GetNumberOfTuples(); ++i)
  {
    double t[3];
    for (int c = 0; c < 3; ++c)
    {
      t[c] = 2.0 * in->GetComponent(i, c) / range - 1.0;
    }
    t[0] *= scale;
    t[1] *= scale;
    const double length = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
    for (int c = 0; c < 3; ++c)
    {
      const double n = length > 0.0 ? t[c] / length : (c == 2 ? 1.0 : 0.0);
      texels->SetComponent(i, c, 0.5 * n + 0.5);
    }
  }
  out->GetPointData()->SetScalars(texels);
  return out;
}
}

//------------------------------------------------------------------------------
vtkDetailMappingGLTFScene::vtkDetailMappingGLTFScene() = default;
vtkDetailMappingGLTFScene::~vtkDetailMappingGLTFScene() = default;

//------------------------------------------------------------------------------
int vtkDetailMappingGLTFScene::Apply(vtkGLTFImporter* importer)
{
  this->NumberOfSwitchedActors = 0;
  if (!importer)
  {
    vtkErrorMacro("Apply: no importer.");
    return 0;
  }
  const char* fileName = importer->GetFileName();
  vtkNew<vtkGLTFDocumentLoader> loader;
  if (fileName && loader->LoadModelMetaDataFromFile(fileName))
  {
    auto model = loader->GetInternalModel();
    const std::string folder = vtksys::SystemTools::GetFilenamePath(fileName);
    for (const auto& image : model->Images)
    {
      if (!image.Uri.empty() && image.Uri.compare(0, 5, "data:") != 0)
      {
        const std::string path =
          vtksys::SystemTools::CollapseFullPath(image.Uri, folder.empty() ? "." : folder);
        if (!vtksys::SystemTools::FileExists(path, true))
        {
          vtkErrorMacro(<< fileName << ": the image file '" << image.Uri << "' (" << path
                        << ") is missing; VTK's importer then loads no part of the scene.");
        }
      }
    }
    for (std::size_t m = 0; m < model->Meshes.size(); ++m)
    {
      const auto& primitives = model->Meshes[m].Primitives;
      for (std::size_t p = 0; p < primitives.size(); ++p)
      {
        const int material = primitives[p].Material;
        if (material < 0 || material >= static_cast<int>(model->Materials.size()))
        {
          continue;
        }
        const auto& info = model->Materials[material].NormalTexture;
        if (info.Index < 0)
        {
          continue;
        }
        const std::string set = "TEXCOORD_" + std::to_string(info.TexCoord);
        if (!primitives[p].AttributeIndices.count(set))
        {
          vtkErrorMacro(<< fileName << ": mesh " << m << ", primitive " << p << ": material "
                        << material << "'s normal texture uses " << set
                        << ", which the primitive lacks; it is shown without its normal map.");
        }
        else if (info.TexCoord != 0)
        {
          vtkWarningMacro(<< fileName << ": mesh " << m << ", primitive " << p << ": material "
                          << material << "'s normal texture uses " << set
                          << "; VTK's importer reads one UV set (TEXCOORD_0) and drops the map.");
        }
      }
    }
  }
  else if (fileName)
  {
    vtkWarningMacro(<< "Could not read the glTF metadata of " << fileName
                    << "; switching the imported actors without checking the file.");
  }
  return this->Apply(importer->GetRenderer());
}

//------------------------------------------------------------------------------
int vtkDetailMappingGLTFScene::Apply(vtkRenderer* renderer)
{
  this->NumberOfSwitchedActors = 0;
  if (!renderer)
  {
    vtkErrorMacro("Apply: no renderer (did the importer run?).");
    return 0;
  }
  vtkActorCollection* actors = renderer->GetActors();
  if (actors->GetNumberOfItems() == 0)
  {
    vtkWarningMacro("Apply: the renderer has no actors (did the import fail?).");
    return 0;
  }
  int index = -1;
  vtkCollectionSimpleIterator it;
  actors->InitTraversal(it);
  while (vtkActor* actor = actors->GetNextActor(it))
  {
    ++index;
    vtkProperty* property = actor->GetProperty();
    vtkTexture* texture = property->GetTexture("normalTex");
    if (!texture || vtkDetailMappingMapper::SafeDownCast(actor->GetMapper()))
    {
      continue;
    }
    auto* mapper = vtkPolyDataMapper::SafeDownCast(actor->GetMapper());
    if (!mapper)
    {
      vtkErrorMacro(<< "Actor " << index << " has a normal texture but no vtkPolyDataMapper.");
      continue;
    }
    mapper->Update();
    vtkPolyData* input = mapper->GetInput();
    if (texture->GetInputAlgorithm())
    {
      texture->GetInputAlgorithm()->Update();
    }
    vtkImageData* image = texture->GetInput();
    vtkDataArray* texels = image ? image->GetPointData()->GetScalars() : nullptr;
    if (!texels || texels->GetNumberOfTuples() == 0 || texels->GetNumberOfComponents() < 3)
    {
      vtkErrorMacro(<< "Actor " << index
                    << ": its normal texture has no image with 3 or 4 components (was the "
                       "texture file missing?); the actor is left as it is.");
      continue;
    }
    vtkDataArray* tcoords = input ? input->GetPointData()->GetTCoords() : nullptr;
    if (!input || input->GetNumberOfPoints() == 0 || !tcoords ||
      tcoords->GetNumberOfComponents() < 2)
    {
      vtkErrorMacro(<< "Actor " << index
                    << ": the primitive has no texture coordinates for its normal texture; "
                       "the actor is left as it is.");
      continue;
    }

    // glTF's coordinates (top-left origin) to VTK's, with the importer's texture transform.
    double matrix[16] = { 1, 0, 0, 0, 0, -1, 0, 1, 0, 0, 1, 0, 0, 0, 0, 1 };
    vtkInformation* keys = actor->GetPropertyKeys();
    if (keys && keys->Has(vtkProp::GeneralTextureTransform()) &&
      keys->Length(vtkProp::GeneralTextureTransform()) == 16)
    {
      keys->Get(vtkProp::GeneralTextureTransform(), matrix);
      keys->Remove(vtkProp::GeneralTextureTransform());
    }
    vtkNew<vtkPolyData> surface;
    surface->ShallowCopy(input);
    vtkNew<vtkFloatArray> uv;
    uv->SetName(tcoords->GetName() ? tcoords->GetName() : "TEXCOORD_0");
    uv->SetNumberOfComponents(2);
    uv->SetNumberOfTuples(tcoords->GetNumberOfTuples());
    for (vtkIdType i = 0; i < tcoords->GetNumberOfTuples(); ++i)
    {
      const double u = tcoords->GetComponent(i, 0);
      const double v = tcoords->GetComponent(i, 1);
      uv->SetTypedComponent(i, 0, static_cast<float>(matrix[0] * u + matrix[1] * v + matrix[3]));
      uv->SetTypedComponent(i, 1, static_cast<float>(matrix[4] * u + matrix[5] * v + matrix[7]));
    }
    vtkPointData* pd = surface->GetPointData();
    pd->SetTCoords(uv);
    // Tangents of the file's coordinates (the importer's vtkPolyDataTangents) are stale now.
    if (vtkDataArray* old = pd->GetTangents())
    {
      pd->RemoveArray(old->GetName());
    }
    pd->SetTangents(nullptr);

    vtkSmartPointer<vtkPolyData> withNormals = surface.Get();
    if (!pd->GetNormals())
    {
      vtkWarningMacro(<< "Actor " << index
                      << ": the primitive has no normals; computing smooth ones.");
      vtkNew<vtkPolyDataNormals> normals;
      normals->SetInputData(surface);
      normals->SplittingOff();
      normals->ConsistencyOff();
      normals->ComputePointNormalsOn();
      normals->ComputeCellNormalsOff();
      normals->Update();
      withNormals = normals->GetOutput();
    }

    vtkNew<vtkTangentFrames> frames;
    frames->SetInputData(withNormals);
    frames->FlipHandednessOff(); // the coordinates are VTK's now (see the class description)
    frames->Update();

    const double scale = property->GetNormalScale();
    vtkSmartPointer<vtkImageData> normalMap = image;
    if (scale != 1.0)
    {
      normalMap = ScaledNormalMap(image, scale);
    }

    vtkNew<vtkDetailMappingMapper> detail;
    detail->SetInputData(frames->GetOutput());
    detail->SetTechniqueToNormalMap();
    detail->SetNormalSpaceToTangent();
    detail->SetGreenConventionToOpenGL(); // glTF: +Y up
    detail->SetNormalMap(normalMap);
    detail->SetScalarVisibility(mapper->GetScalarVisibility());
    detail->SetColorMode(mapper->GetColorMode());
    detail->SetScalarMode(mapper->GetScalarMode());
    detail->SetInterpolateScalarsBeforeMapping(mapper->GetInterpolateScalarsBeforeMapping());
    actor->SetMapper(detail);
    // The detail mapper does the normal mapping; VTK's own would do it again.
    property->RemoveTexture("normalTex");
    ++this->NumberOfSwitchedActors;
  }
  return this->NumberOfSwitchedActors;
}

//------------------------------------------------------------------------------
void vtkDetailMappingGLTFScene::AddDefaultViewAndLight(
  vtkGLTFImporter* importer, vtkRenderer* renderer)
{
  if (!importer || !renderer)
  {
    return;
  }
  if (importer->GetNumberOfCameras() == 0)
  {
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetPosition(0.0, 0.0, 1.0);
    camera->SetFocalPoint(0.0, 0.0, 0.0);
    camera->SetViewUp(0.0, 1.0, 0.0);
    renderer->ResetCamera();
    camera->Zoom(1.8);
  }
  if (renderer->GetLights()->GetNumberOfItems() == 0)
  {
    renderer->AutomaticLightCreationOff();
    vtkNew<vtkLight> light;
    light->SetLightTypeToCameraLight();
    light->PositionalOff();
    light->SetPosition(-0.5, 1.0, 1.0);
    light->SetFocalPoint(0.0, 0.0, 0.0);
    light->SetIntensity(3.0);
    renderer->AddLight(light);
  }
  renderer->ResetCameraClippingRange();
}

//------------------------------------------------------------------------------
void vtkDetailMappingGLTFScene::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfSwitchedActors: " << this->NumberOfSwitchedActors << "\n";
}
