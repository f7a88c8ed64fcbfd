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
#include "vtkVersion.h"

#include <vtksys/SystemTools.hxx>

#include <cmath>
#include <cstddef>
#include <map>
#include <sstream>
#include <stack>
#include <string>
#include <utility>
#include <vector>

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

// A texture's UV set: glTF's texCoord (VTK's loaders set 0 where the file leaves it out).
int SetOf(const vtkGLTFDocumentLoader::TextureInfo& info)
{
  return info.TexCoord > 0 ? info.TexCoord : 0;
}

std::string SetName(int set)
{
  return "TEXCOORD_" + std::to_string(set);
}

// The textures of a material other than its normal texture that VTK's importer may put on
// the property, with their names.
std::vector<std::pair<const char*, const vtkGLTFDocumentLoader::TextureInfo*>> OtherTextures(
  const vtkGLTFDocumentLoader::Material& material)
{
  std::vector<std::pair<const char*, const vtkGLTFDocumentLoader::TextureInfo*>> textures;
  for (const auto& texture : { std::make_pair("base colour",
                                 &material.PbrMetallicRoughness.BaseColorTexture),
         std::make_pair(
           "metallic-roughness", &material.PbrMetallicRoughness.MetallicRoughnessTexture),
         std::make_pair("occlusion", &material.OcclusionTexture),
         std::make_pair("emissive", &material.EmissiveTexture) })
  {
    if (texture.second->Index >= 0)
    {
      textures.push_back(texture);
    }
  }
  return textures;
}

// The (mesh, primitive) of each actor vtkGLTFImporter::ImportActors adds, in its order (the
// same in VTK 9.1 and 9.7): the default scene's root nodes go on a stack; each node taken
// from it adds an actor per primitive of its mesh, then pushes its children. (-1, -1): an
// actor that shows no primitive.
std::vector<std::pair<int, int>> ImportOrder(
  const vtkGLTFDocumentLoader::Model& model, vtkGLTFImporter* importer)
{
  std::vector<std::pair<int, int>> order;
  if (model.DefaultScene < 0 || model.DefaultScene >= static_cast<int>(model.Scenes.size()))
  {
    return order;
  }
  std::stack<int> nodes;
  for (int node : model.Scenes[model.DefaultScene].Nodes)
  {
    nodes.push(node);
  }
  while (!nodes.empty())
  {
    const int id = nodes.top();
    nodes.pop();
    if (id < 0 || id >= static_cast<int>(model.Nodes.size()))
    {
      continue;
    }
    const auto& node = model.Nodes[id];
    if (node.Mesh >= 0 && node.Mesh < static_cast<int>(model.Meshes.size()))
    {
      for (std::size_t p = 0; p < model.Meshes[node.Mesh].Primitives.size(); ++p)
      {
        order.emplace_back(node.Mesh, static_cast<int>(p));
      }
    }
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 7, 0)
    // VTK 9.7's importer can also add an actor for a skinned node's armature after the node's
    // primitives (vtkImporter::ImportArmature, off by default); 9.1 has no such option. Which
    // release between them added it was not verified.
    if (importer->GetImportArmature() && node.Skin >= 0 &&
      node.Skin < static_cast<int>(model.Skins.size()) && model.Skins[node.Skin].Skeleton >= 0)
    {
      order.emplace_back(-1, -1);
    }
#else
    (void)importer;
#endif
    for (int child : node.Children)
    {
      nodes.push(child);
    }
  }
  return order;
}

// The actors the importer added, in its order.
std::vector<vtkActor*> ImportedActors(vtkGLTFImporter* importer, std::size_t count)
{
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 7, 0)
  // VTK 9.7's vtkImporter keeps the list (GetImportedActors); 9.1's does not, and its
  // importer's actors are the last ones it added to its renderer. Which release between
  // them added the list was not verified.
  vtkActorCollection* collection = importer->GetImportedActors();
#else
  vtkActorCollection* collection =
    importer->GetRenderer() ? importer->GetRenderer()->GetActors() : nullptr;
#endif
  std::vector<vtkActor*> actors;
  vtkCollectionSimpleIterator it;
  if (collection)
  {
    collection->InitTraversal(it);
    while (vtkActor* actor = collection->GetNextActor(it))
    {
      actors.push_back(actor);
    }
  }
  if (actors.size() > count)
  {
    actors.erase(actors.begin(), actors.end() - static_cast<std::ptrdiff_t>(count));
  }
  return actors;
}

// The number of vertices of a primitive, from its POSITION accessor; -1 where it has none.
vtkIdType VertexCount(
  const vtkGLTFDocumentLoader::Model& model, const vtkGLTFDocumentLoader::Primitive& primitive)
{
  const auto position = primitive.AttributeIndices.find("POSITION");
  if (position == primitive.AttributeIndices.end() || position->second < 0 ||
    position->second >= static_cast<int>(model.Accessors.size()))
  {
    return -1;
  }
  return model.Accessors[position->second].Count;
}

// The number of points an actor's mapper draws; -1 where it has no poly data.
vtkIdType PointCount(vtkActor* actor)
{
  auto* mapper = vtkPolyDataMapper::SafeDownCast(actor->GetMapper());
  if (!mapper)
  {
    return -1;
  }
  mapper->Update();
  return mapper->GetInput() ? mapper->GetInput()->GetNumberOfPoints() : -1;
}

// Loads the buffers of a file whose metadata `loader` holds: the primitives' attributes (all
// of them, TEXCOORD_n included) land in Primitive::AttributeValues.
bool LoadData(vtkGLTFDocumentLoader* loader, const std::string& fileName)
{
  std::vector<char> glb;
  if (vtksys::SystemTools::GetFilenameLastExtension(fileName) == ".glb" &&
    !loader->LoadFileBuffer(fileName, glb))
  {
    return false;
  }
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 5, 0)
  // VTK 9.5 added these switches (its release notes); 9.1 always loads everything.
  loader->LoadImagesOff();
  loader->LoadAnimationOff();
  loader->LoadSkinMatrixOff();
#endif
  return loader->LoadModelData(glb);
}
}

// What Apply(vtkGLTFImporter*) learned of the primitives of the importer's actors.
struct vtkDetailMappingGLTFScene::UVSets
{
  struct Need
  {
    int Set = 0;          // the normal texture's TEXCOORD_<Set>
    bool Missing = false; // the primitive lacks it: the actor is left as it is
    bool FromFile = false; // the importer's active coordinates may be another set
    vtkSmartPointer<vtkDataArray> Coordinates; // the set, read from the file
  };
  std::map<vtkActor*, Need> Actors;
};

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
  if (!fileName || !loader->LoadModelMetaDataFromFile(fileName))
  {
    if (fileName)
    {
      vtkWarningMacro(<< "Could not read the glTF metadata of " << fileName
                      << "; switching the imported actors without checking the file.");
    }
    return this->Switch(importer->GetRenderer(), nullptr);
  }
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

  // What each primitive with a normal texture needs, by (mesh, primitive).
  std::map<std::pair<int, int>, UVSets::Need> needs;
  bool fromFile = false;
  for (std::size_t m = 0; m < model->Meshes.size(); ++m)
  {
    const auto& primitives = model->Meshes[m].Primitives;
    for (std::size_t p = 0; p < primitives.size(); ++p)
    {
      const int material = primitives[p].Material;
      if (material < 0 || material >= static_cast<int>(model->Materials.size()) ||
        model->Materials[material].NormalTexture.Index < 0)
      {
        continue;
      }
      const auto& info = model->Materials[material];
      UVSets::Need need;
      need.Set = SetOf(info.NormalTexture);
      const std::string set = SetName(need.Set);
      std::ostringstream where;
      where << fileName << ": mesh " << m << ", primitive " << p << ": material " << material
            << "'s normal texture uses " << set;
      if (!primitives[p].AttributeIndices.count(set))
      {
        vtkErrorMacro(<< where.str()
                      << ", which the primitive lacks; the actor is left as VTK rendered it.");
        need.Missing = true;
      }
      else
      {
        std::string others;
        need.FromFile = need.Set != 0;
        for (const auto& texture : OtherTextures(info))
        {
          const int other = SetOf(*texture.second);
          need.FromFile = need.FromFile || other != 0;
          if (other != need.Set)
          {
            others += std::string(others.empty() ? "" : ", ") + "the " + texture.first +
              " texture " + SetName(other);
          }
        }
        if (!others.empty())
        {
          vtkWarningMacro(<< where.str() << ", " << others
                          << "; vtkDetailMappingMapper reads all of an actor's textures with "
                             "one UV set, so these are read with "
                          << set << " too.");
        }
        fromFile = fromFile || need.FromFile;
      }
      needs[{ static_cast<int>(m), static_cast<int>(p) }] = need;
    }
  }

  // The importer's actors, matched to their primitives.
  const std::vector<std::pair<int, int>> order = ImportOrder(*model, importer);
  const std::vector<vtkActor*> actors = ImportedActors(importer, order.size());
  bool matched = actors.size() == order.size();
  for (std::size_t i = 0; matched && i < order.size(); ++i)
  {
    matched = order[i].first < 0 ||
      VertexCount(*model, model->Meshes[order[i].first].Primitives[order[i].second]) ==
        PointCount(actors[i]);
  }
  if (!matched)
  {
    if (needs.empty())
    {
      return this->Switch(importer->GetRenderer(), nullptr);
    }
    vtkErrorMacro(<< fileName << ": the importer's " << actors.size()
                  << " actors do not match the file's " << order.size()
                  << " primitives in the default scene, so their normal textures' UV sets are "
                     "unknown; no actor is switched.");
    return 0;
  }

  const bool loaded = fromFile && LoadData(loader, fileName);
  if (fromFile && !loaded)
  {
    vtkErrorMacro(<< fileName << ": could not load the file's buffers; the actors whose "
                                 "textures use a UV set other than TEXCOORD_0 are left as "
                                 "VTK rendered them.");
  }
  for (auto& item : needs)
  {
    UVSets::Need& need = item.second;
    if (!need.FromFile)
    {
      continue;
    }
    const auto& primitive = model->Meshes[item.first.first].Primitives[item.first.second];
    const auto found = primitive.AttributeValues.find(SetName(need.Set));
    vtkDataArray* uv = found != primitive.AttributeValues.end() ? found->second.Get() : nullptr;
    if (uv && uv->GetNumberOfComponents() == 2 &&
      uv->GetNumberOfTuples() == VertexCount(*model, primitive))
    {
      need.Coordinates = uv;
      continue;
    }
    need.Missing = true;
    if (loaded)
    {
      vtkErrorMacro(<< fileName << ": mesh " << item.first.first << ", primitive "
                    << item.first.second << ": its " << SetName(need.Set)
                    << " could not be read as one 2-component coordinate per vertex; the "
                       "actor is left as VTK rendered it.");
    }
  }
  UVSets sets;
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    const auto need = needs.find(order[i]);
    if (need == needs.end())
    {
      continue;
    }
    sets.Actors[actors[i]] = need->second;
    if (!need->second.Missing && !actors[i]->GetProperty()->GetTexture("normalTex"))
    {
      vtkWarningMacro(<< fileName << ": mesh " << order[i].first << ", primitive "
                      << order[i].second
                      << ": VTK's importer gave its actor no normal texture (VTK 9.1 sets one "
                         "only where the material has a base colour texture); it is shown "
                         "without its normal map.");
    }
  }
  return this->Switch(importer->GetRenderer(), &sets);
}

//------------------------------------------------------------------------------
int vtkDetailMappingGLTFScene::Apply(vtkRenderer* renderer)
{
  return this->Switch(renderer, nullptr);
}

//------------------------------------------------------------------------------
int vtkDetailMappingGLTFScene::Switch(vtkRenderer* renderer, const UVSets* sets)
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
    const UVSets::Need* need = nullptr;
    if (sets)
    {
      const auto found = sets->Actors.find(actor);
      need = found != sets->Actors.end() ? &found->second : nullptr;
    }
    if (need && need->Missing)
    {
      continue; // Apply(vtkGLTFImporter*) said why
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
    vtkDataArray* tcoords = need && need->Coordinates ? need->Coordinates.Get()
      : input ? input->GetPointData()->GetTCoords()
              : nullptr;
    if (!input || input->GetNumberOfPoints() == 0 || !tcoords ||
      tcoords->GetNumberOfComponents() < 2 ||
      tcoords->GetNumberOfTuples() != input->GetNumberOfPoints())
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
    uv->SetName(need ? SetName(need->Set).c_str()
                     : tcoords->GetName() ? tcoords->GetName() : "TEXCOORD_0");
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
