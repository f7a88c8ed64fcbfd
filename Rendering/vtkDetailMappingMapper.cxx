// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDetailMappingMapper.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLCamera.h"
#include "vtkOpenGLHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLVertexBufferObject.h"
#include "vtkOpenGLVertexBufferObjectGroup.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"
#include "vtkShader.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include "vtkDetailMappingDecFS.h"
#include "vtkDetailMappingDecGS.h"
#include "vtkDetailMappingDecVS.h"
#include "vtkDetailMappingDisplaceVS.h"
#include "vtkDetailMappingFrameFS.h"
#include "vtkDetailMappingHeightNormalFS.h"
#include "vtkDetailMappingImplFS.h"
#include "vtkDetailMappingImplGS.h"
#include "vtkDetailMappingImplVS.h"
#include "vtkDetailMappingMapNormalFS.h"
#include "vtkDetailMappingNoOffsetFS.h"
#include "vtkDetailMappingParallaxFS.h"
#include "vtkDetailMappingRayMarchFS.h"
#include "vtkDetailMappingSelfShadowFS.h"
#include "vtkDetailMappingUniformFlowFS.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <regex>
#include <sstream>
#include <type_traits>
#include <vector>

vtkStandardNewMacro(vtkDetailMappingMapper);

namespace
{
const char* const TechniqueNames[] = { "None", "Bump", "NormalMap", "Parallax",
  "ParallaxOffsetLimited", "SteepParallax", "Relief", "ParallaxOcclusion" };
const char* const SpaceNames[] = { "Tangent", "Object", "World" };
const char* const ConventionNames[] = { "OpenGL", "DirectX" };

constexpr int MaximumRefinementSteps = 32;

bool UsesHeight(int technique)
{
  return technique == vtkDetailMappingMapper::BUMP || technique >= vtkDetailMappingMapper::PARALLAX;
}

bool Marches(int technique)
{
  return technique >= vtkDetailMappingMapper::STEEP_PARALLAX;
}

// A 3x3 matrix for glUniformMatrix3fv, which reads columns.
void ToColumnMajor(const double m[3][3], float out[9])
{
  for (int c = 0; c < 3; ++c)
  {
    for (int r = 0; r < 3; ++r)
    {
      out[c * 3 + r] = static_cast<float>(m[r][c]);
    }
  }
}
}

//------------------------------------------------------------------------------
vtkDetailMappingMapper::vtkDetailMappingMapper()
{
  this->SetTangentsArrayName("MikkTSpaceTangents");
  this->SetDPduArrayName("dPdu");
  this->SetDPdvArrayName("dPdv");
}

//------------------------------------------------------------------------------
vtkDetailMappingMapper::~vtkDetailMappingMapper()
{
  this->SetHeightMap(nullptr);
  this->SetNormalMap(nullptr);
  this->SetTangentsArrayName(nullptr);
  this->SetDPduArrayName(nullptr);
  this->SetDPdvArrayName(nullptr);
}

//------------------------------------------------------------------------------
const char* vtkDetailMappingMapper::GetTechniqueAsString(int technique)
{
  return technique >= NONE && technique < NUMBER_OF_TECHNIQUES ? TechniqueNames[technique]
                                                               : "Unknown";
}

//------------------------------------------------------------------------------
vtkCxxSetObjectMacro(vtkDetailMappingMapper, HeightMap, vtkImageData);
vtkCxxSetObjectMacro(vtkDetailMappingMapper, NormalMap, vtkImageData);

//------------------------------------------------------------------------------
void vtkDetailMappingMapper::WarnOnce(const std::string& text)
{
  if (this->Warned.insert(text).second)
  {
    vtkWarningMacro(<< text);
  }
}

//------------------------------------------------------------------------------
std::string vtkDetailMappingMapper::CheckMap(vtkImageData* image, bool heightMap) const
{
  const char* what = heightMap ? "height map" : "normal map";
  std::ostringstream problem;
  if (!image)
  {
    problem << "no " << what << " is set";
    return problem.str();
  }
  int dims[3];
  image->GetDimensions(dims);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars || dims[0] < 1 || dims[1] < 1 || dims[2] != 1)
  {
    problem << "the " << what << " is not a 2D image with scalars";
    return problem.str();
  }
  const int components = scalars->GetNumberOfComponents();
  if (heightMap && this->HeightComponent >= components)
  {
    problem << "the height map has " << components << " component"
            << (components == 1 ? "" : "s") << ", HeightComponent is " << this->HeightComponent;
  }
  else if (!heightMap && (components < 2 || components > 4))
  {
    problem << "the normal map has " << components << " components, it needs 2, 3 or 4";
  }
  else if (!heightMap && components == 2 && this->NormalSpace != TANGENT_SPACE)
  {
    problem << "a 2-component normal map must be in tangent space";
  }
  return problem.str();
}

//------------------------------------------------------------------------------
bool vtkDetailMappingMapper::IsContextFeatureSupported(vtkOpenGLRenderWindow* window, int feature)
{
  switch (feature)
  {
    case FLOAT_TEXTURES:
      return window->GetDefaultTextureInternalFormat(VTK_FLOAT, 1, false, true, false) != 0;
    case NORMALIZED_16_BIT_TEXTURES:
      return window->GetDefaultTextureInternalFormat(VTK_UNSIGNED_SHORT, 1, false, false, false) !=
        0;
    case VERTEX_TEXTURE_FETCH:
    {
      GLint units = 0;
      glGetIntegerv(GL_MAX_VERTEX_TEXTURE_IMAGE_UNITS, &units);
      return units > 0;
    }
    default:
      return false;
  }
}

//------------------------------------------------------------------------------
std::string vtkDetailMappingMapper::UploadMap(
  vtkRenderer* ren, vtkImageData* image, bool heightMap, MapTexture& map)
{
  const std::string problem = this->CheckMap(image, heightMap);
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!problem.empty() || !window)
  {
    return problem;
  }
  const int component = heightMap ? this->HeightComponent : 0;
  if (map.Texture && map.Source == image && map.SourceTime == image->GetMTime() &&
    map.SourceComponent == component && map.SourceWrap == this->Wrap &&
    map.Texture->GetContext() == window && map.Texture->GetHandle())
  {
    return problem;
  }
  const std::string what = heightMap ? "height map" : "normal map";
  // The texels this context can hold: 32-bit floats, else 16-bit normalized integers, else
  // (a normal map only: a height map must keep more than 8 bits) 8-bit ones.
  int texelType = VTK_FLOAT;
  if (!this->IsContextFeatureSupported(window, FLOAT_TEXTURES))
  {
    if (this->IsContextFeatureSupported(window, NORMALIZED_16_BIT_TEXTURES))
    {
      texelType = VTK_UNSIGNED_SHORT;
    }
    else if (heightMap)
    {
      return "this OpenGL context has neither float nor 16-bit textures to keep the height "
             "map's precision";
    }
    else
    {
      texelType = VTK_UNSIGNED_CHAR;
    }
  }

  // Integer maps are normalized to [0, 1] as OpenGL would; the texels are floats first.
  int dims[3];
  image->GetDimensions(dims);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  const int components = scalars->GetNumberOfComponents();
  const int uploaded = heightMap ? 1 : (components == 2 ? 2 : 3);
  const int type = scalars->GetDataType();
  const bool real = type == VTK_FLOAT || type == VTK_DOUBLE;
  const double scale = real ? 1.0 : 1.0 / scalars->GetDataTypeMax();
  const vtkIdType count = scalars->GetNumberOfTuples();
  std::vector<float> texels(static_cast<size_t>(count) * uploaded);
  double range[2] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MIN };
  for (vtkIdType i = 0; i < count; ++i)
  {
    for (int c = 0; c < uploaded; ++c)
    {
      texels[i * uploaded + c] =
        static_cast<float>(scale * scalars->GetComponent(i, component + c));
    }
    range[0] = std::min(range[0], static_cast<double>(texels[i * uploaded]));
    range[1] = std::max(range[1], static_cast<double>(texels[i * uploaded]));
  }

  // Integer texels hold t = (h - Decode[0]) / Decode[1] in [0, 1]: a height map's spread
  // over its range, a normal map's c = 0.5 n + 0.5 as they are.
  double decode[2] = { 0.0, 1.0 };
  std::vector<unsigned short> wide;
  std::vector<unsigned char> narrow;
  void* data = texels.data();
  if (texelType != VTK_FLOAT)
  {
    const int bits = texelType == VTK_UNSIGNED_SHORT ? 16 : 8;
    if (real || 8 * scalars->GetDataTypeSize() > bits)
    {
      this->WarnOnce("this OpenGL context has no float" +
        std::string(bits == 8 ? " or 16-bit" : "") + " textures: the " + what + " goes up as " +
        std::to_string(bits) + "-bit integers");
    }
    if (heightMap && range[1] > range[0])
    {
      decode[0] = range[0];
      decode[1] = range[1] - range[0];
    }
    auto quantize = [&](auto& out)
    {
      using Texel = typename std::decay_t<decltype(out)>::value_type;
      const double maximum = std::numeric_limits<Texel>::max();
      out.resize(texels.size());
      for (size_t i = 0; i < texels.size(); ++i)
      {
        const double t = (texels[i] - decode[0]) / decode[1];
        out[i] = static_cast<Texel>(std::round(maximum * std::min(1.0, std::max(0.0, t))));
      }
      data = out.data();
    };
    if (bits == 16)
    {
      quantize(wide);
    }
    else
    {
      quantize(narrow);
    }
  }

  if (!map.Texture)
  {
    map.Texture = vtkSmartPointer<vtkTextureObject>::New();
  }
  map.Texture->SetContext(window);
  static const int wraps[] = { vtkTextureObject::Repeat, vtkTextureObject::ClampToEdge,
    vtkTextureObject::MirroredRepeat };
  map.Texture->SetWrapS(wraps[this->Wrap]);
  map.Texture->SetWrapT(wraps[this->Wrap]);
  map.Texture->SetMinificationFilter(vtkTextureObject::LinearMipmapLinear);
  map.Texture->SetMagnificationFilter(vtkTextureObject::Linear);
  if (!map.Texture->Create2DFromRaw(dims[0], dims[1], uploaded, texelType, data))
  {
    return "the " + what + " could not be uploaded to the GPU";
  }
  map.Texture->Activate();
  glGenerateMipmap(GL_TEXTURE_2D);
  map.Texture->Deactivate();
  map.Source = image;
  map.SourceTime = image->GetMTime();
  map.SourceComponent = component;
  map.SourceWrap = this->Wrap;
  map.Components = uploaded;
  map.Range[0] = range[0];
  map.Range[1] = range[1];
  map.Decode[0] = decode[0];
  map.Decode[1] = decode[1];
  return problem;
}

//------------------------------------------------------------------------------
void vtkDetailMappingMapper::ResolveRenderState(vtkRenderer* ren)
{
  RenderState state;
  vtkPointData* pd = this->CurrentInput->GetPointData();
  int technique = this->Technique;
  const std::string name = GetTechniqueAsString(technique);
  vtkDataArray* tcoords = pd->GetTCoords();
  if (technique != NONE && (!tcoords || tcoords->GetNumberOfComponents() < 2))
  {
    this->WarnOnce(name + " needs texture coordinates and the mesh has none: rendering with None");
    technique = NONE;
  }

  bool height = false;
  bool normal = false;
  std::string heightProblem = "the mesh has no texture coordinates";
  const bool displace = this->VertexDisplacement;
  if (technique != NONE || (displace && tcoords))
  {
    // Either map may serve a fallback, so both are checked (and uploaded when changed).
    heightProblem = this->UploadMap(ren, this->HeightMap, true, this->HeightTexture);
    const std::string normalProblem =
      this->UploadMap(ren, this->NormalMap, false, this->NormalTexture);
    height = heightProblem.empty();
    normal = normalProblem.empty();
    const bool relief = height && this->HeightScale != 0.0;
    std::string problem;
    if (technique == NORMAL_MAP && !normal)
    {
      problem = normalProblem;
    }
    else if (UsesHeight(technique) && !height)
    {
      problem = heightProblem;
    }
    else if (UsesHeight(technique) && !relief)
    {
      problem = "HeightScale is 0, so the relief is flat";
    }
    if (!problem.empty())
    {
      const int fallback = technique != NORMAL_MAP && normal ? NORMAL_MAP
        : technique == NORMAL_MAP && relief                  ? BUMP
                                                             : NONE;
      this->WarnOnce(name + ": " + problem + ": rendering with " + GetTechniqueAsString(fallback));
      technique = fallback;
    }
    else if (technique >= PARALLAX && this->NormalMap && !normal)
    {
      this->WarnOnce(name + ": " + normalProblem + ": shading with the height map's normals");
    }
    if (UsesHeight(technique) && this->HeightScale < 0.0)
    {
      this->WarnOnce("HeightScale is negative: the relief is turned inside out, as "
                     "vtkWarpByHeightMap would displace it");
    }
  }

  vtkDataArray* dPdu = pd->GetArray(this->DPduArrayName ? this->DPduArrayName : "");
  vtkDataArray* dPdv = pd->GetArray(this->DPdvArrayName ? this->DPdvArrayName : "");
  state.Derivatives = (technique != NONE || displace) && dPdu && dPdv &&
    dPdu->GetNumberOfComponents() == 3 && dPdv->GetNumberOfComponents() == 3;
  if (displace)
  {
    std::string problem;
    if (technique >= PARALLAX)
    {
      problem = name + " displaces the surface already";
    }
    else if (!height)
    {
      problem = heightProblem;
    }
    else if (!this->IsContextFeatureSupported(
               static_cast<vtkOpenGLRenderWindow*>(ren->GetRenderWindow()), VERTEX_TEXTURE_FETCH))
    {
      problem = "this OpenGL context has no texture lookups in the vertex shader";
    }
    else if (!pd->GetNormals())
    {
      problem = "the mesh has no normals";
    }
    else if (!state.Derivatives)
    {
      problem = "the mesh has no 3-component dP/du and dP/dv point arrays";
    }
    if (problem.empty())
    {
      state.VertexDisplacement = true;
    }
    else
    {
      this->WarnOnce("VertexDisplacement: " + problem + ": it is off");
    }
  }
  state.HeightMap = UsesHeight(technique) || state.VertexDisplacement;

  if (technique != NONE)
  {
    state.NormalChannels = technique != BUMP && normal ? this->NormalTexture.Components : 0;
    const bool needsTangents = !(technique == NORMAL_MAP && this->NormalSpace != TANGENT_SPACE);
    const char* tangentsName = this->TangentsArrayName ? this->TangentsArrayName : "";
    vtkDataArray* tangents = pd->GetArray(tangentsName);
    state.Tangents = tangents && tangents->GetNumberOfComponents() == 4;
    if (needsTangents && !state.Tangents)
    {
      std::ostringstream text;
      text << name << " needs 4-component MikkTSpace tangents in the point array \"" << tangentsName
           << "\"; ";
      if (tangents)
      {
        text << "it has " << tangents->GetNumberOfComponents() << " components";
      }
      else
      {
        text << "the mesh has none";
      }
      text << ": computing per-triangle frames from screen-space derivatives instead "
              "(vtkTangentFrames makes smooth ones)";
      this->WarnOnce(text.str());
    }
  }

  if (technique != NONE && (this->SelfShadowing || this->DepthCorrection))
  {
    state.SelfShadowing = this->SelfShadowing && state.HeightMap;
    state.DepthCorrection = this->DepthCorrection && state.HeightMap;
    if (!state.HeightMap)
    {
      this->WarnOnce(std::string(this->SelfShadowing ? "SelfShadowing" : "DepthCorrection") +
        " needs a height map, and " + GetTechniqueAsString(technique) +
        " renders without one: it is off");
    }
  }

  if (Marches(technique) || state.SelfShadowing)
  {
    const int limit = GetMaximumStepsLimit();
    state.MinSteps = std::max(1, std::min(this->MinSteps, limit));
    state.MaxSteps = std::max(1, std::min(this->MaxSteps, limit));
    state.RefinementSteps = std::max(0, std::min(this->RefinementSteps, MaximumRefinementSteps));
    if (state.MinSteps != this->MinSteps || state.MaxSteps != this->MaxSteps)
    {
      std::ostringstream text;
      text << "MinSteps " << this->MinSteps << " and MaxSteps " << this->MaxSteps
           << " are clamped to [1, " << limit << "]";
      this->WarnOnce(text.str());
    }
    if (state.MaxSteps < state.MinSteps)
    {
      std::ostringstream text;
      text << "MaxSteps " << this->MaxSteps << " is less than MinSteps " << this->MinSteps
           << ": marching " << state.MinSteps << " steps";
      this->WarnOnce(text.str());
      state.MaxSteps = state.MinSteps;
    }
    if (technique == RELIEF && state.RefinementSteps != this->RefinementSteps)
    {
      std::ostringstream text;
      text << "RefinementSteps " << this->RefinementSteps << " is clamped to [0, "
           << MaximumRefinementSteps << "]";
      this->WarnOnce(text.str());
    }
  }
  state.Technique = technique;
  this->State = state;
  this->RenderedTechnique = technique;
}

//------------------------------------------------------------------------------
std::string vtkDetailMappingMapper::BufferKey() const
{
  std::ostringstream key;
  key << (this->State.Technique != NONE || this->State.VertexDisplacement) << this->State.Tangents
      << this->State.Derivatives << (this->TangentsArrayName ? this->TangentsArrayName : "") << "|"
      << (this->DPduArrayName ? this->DPduArrayName : "") << "|"
      << (this->DPdvArrayName ? this->DPdvArrayName : "");
  return key.str();
}

//------------------------------------------------------------------------------
std::string vtkDetailMappingMapper::ShaderKey() const
{
  std::ostringstream key;
  key << this->State.Technique << this->State.Tangents << this->State.Derivatives
      << this->State.HeightMap << this->State.NormalChannels << this->NormalSpace
      << this->GreenConvention << this->State.SelfShadowing << this->State.DepthCorrection
      << this->State.VertexDisplacement;
  return key.str();
}

//------------------------------------------------------------------------------
std::string vtkDetailMappingMapper::ShaderDefines(bool overrideTCoord) const
{
  const RenderState& s = this->State;
  std::ostringstream defines;
  defines << "// vtkDetailMappingMapper technique: " << GetTechniqueAsString(s.Technique) << "\n";
  auto define = [&defines](bool on, const char* name)
  {
    if (on)
    {
      defines << "#define " << name << "\n";
    }
  };
  define(s.Tangents, "DM_TANGENTS");
  define(s.Derivatives, "DM_DERIVATIVES");
  define(s.HeightMap, "DM_HEIGHT_MAP");
  define(s.NormalChannels > 0, "DM_NORMAL_MAP");
  if (s.NormalChannels > 0)
  {
    defines << "#define DM_NORMAL_CHANNELS " << s.NormalChannels << "\n";
  }
  define(this->GreenConvention == DIRECTX, "DM_NORMAL_DIRECTX");
  define(this->NormalSpace == OBJECT_SPACE, "DM_NORMAL_OBJECT_SPACE");
  define(this->NormalSpace == WORLD_SPACE, "DM_NORMAL_WORLD_SPACE");
  define(s.Technique == PARALLAX_OFFSET_LIMITED, "DM_OFFSET_LIMITED");
  define(s.Technique == PARALLAX_OCCLUSION, "DM_VIEW_DEPENDENT_STEPS");
  define(s.Technique == RELIEF, "DM_REFINE_BINARY");
  define(s.Technique == PARALLAX_OCCLUSION, "DM_REFINE_LINEAR");
  define(overrideTCoord, "DM_OVERRIDE_TCOORD");
  define(s.DepthCorrection, "DM_DEPTH_CORRECTION");
  define(s.VertexDisplacement, "DM_VERTEX_DISPLACEMENT");
  return defines.str();
}

//------------------------------------------------------------------------------
bool vtkDetailMappingMapper::IsSurface(const vtkOpenGLHelper* helper) const
{
  return helper == &this->Primitives[PrimitiveTris] ||
    helper == &this->Primitives[PrimitiveTriStrips];
}

//------------------------------------------------------------------------------
void vtkDetailMappingMapper::RenderPieceStart(vtkRenderer* ren, vtkActor* act)
{
  this->ResolveRenderState(ren);
  this->Superclass::RenderPieceStart(ren, act);
  if (this->State.HeightMap)
  {
    this->HeightTexture.Texture->Activate();
  }
  if (this->State.NormalChannels)
  {
    this->NormalTexture.Texture->Activate();
  }
}

//------------------------------------------------------------------------------
void vtkDetailMappingMapper::RenderPieceFinish(vtkRenderer* ren, vtkActor* act)
{
  if (this->State.HeightMap)
  {
    this->HeightTexture.Texture->Deactivate();
  }
  if (this->State.NormalChannels)
  {
    this->NormalTexture.Texture->Deactivate();
  }
  this->Superclass::RenderPieceFinish(ren, act);
}

//------------------------------------------------------------------------------
bool vtkDetailMappingMapper::GetNeedToRebuildBufferObjects(vtkRenderer* ren, vtkActor* act)
{
  return this->Superclass::GetNeedToRebuildBufferObjects(ren, act) ||
    this->LastBufferKey != this->BufferKey();
}

//------------------------------------------------------------------------------
void vtkDetailMappingMapper::BuildBufferObjects(vtkRenderer* ren, vtkActor* act)
{
  // Cached before the superclass builds (and uploads) every VBO; a null array removes one.
  vtkPointData* pd = this->CurrentInput->GetPointData();
  const bool on = this->State.Technique != NONE || this->State.VertexDisplacement;
  this->VBOs->CacheDataArray("dmTCoordMC", on ? pd->GetTCoords() : nullptr, ren, VTK_FLOAT);
  this->VBOs->CacheDataArray("dmTangentMC",
    on && this->State.Tangents ? pd->GetArray(this->TangentsArrayName) : nullptr, ren, VTK_FLOAT);
  const bool derivatives = on && this->State.Derivatives;
  this->VBOs->CacheDataArray(
    "dPduMC", derivatives ? pd->GetArray(this->DPduArrayName) : nullptr, ren, VTK_FLOAT);
  this->VBOs->CacheDataArray(
    "dPdvMC", derivatives ? pd->GetArray(this->DPdvArrayName) : nullptr, ren, VTK_FLOAT);
  this->LastBufferKey = this->BufferKey();
  this->Superclass::BuildBufferObjects(ren, act);
}

//------------------------------------------------------------------------------
void vtkDetailMappingMapper::UpdateShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act)
{
  this->CurrentHelper = &cellBO;
  this->Superclass::UpdateShaders(cellBO, ren, act);
  this->CurrentHelper = nullptr;
}

//------------------------------------------------------------------------------
void vtkDetailMappingMapper::BuildShaders(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act)
{
  this->Superclass::BuildShaders(shaders, ren, act);
  if (!this->Injected[this->CurrentHelper])
  {
    return;
  }
  // VTK 9.1 dereferences a null program when shaders fail to build, so they are readied
  // here first (the shader cache keeps the program for the superclass). On failure VTK has
  // logged the source, which begins with the technique's name; the actor is then drawn
  // with VTK's plain shaders, and these sources are not tried again.
  auto* window = static_cast<vtkOpenGLRenderWindow*>(ren->GetRenderWindow());
  if (window->GetShaderCache()->ReadyShaderProgram(shaders))
  {
    return;
  }
  this->FailedShaders.insert(this->InjectedHash);
  this->Injected[this->CurrentHelper] = false;
  const std::string text = std::string("the shaders for technique ") +
    GetTechniqueAsString(this->State.Technique) +
    " did not compile (VTK's shader log above shows their source, which begins with "
    "\"// vtkDetailMappingMapper technique: " +
    GetTechniqueAsString(this->State.Technique) + "\"): rendering with None";
  if (this->Warned.insert(text).second)
  {
    vtkErrorMacro(<< text);
  }
  this->Superclass::BuildShaders(shaders, ren, act);
}

//------------------------------------------------------------------------------
bool vtkDetailMappingMapper::GetNeedToRebuildShaders(
  vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act)
{
  bool rebuild = this->Superclass::GetNeedToRebuildShaders(cellBO, ren, act);
  const std::string key = this->ShaderKey();
  std::string& last = this->ShaderKeys[&cellBO];
  if (last != key)
  {
    last = key;
    rebuild = true;
  }
  return rebuild;
}

//------------------------------------------------------------------------------
void vtkDetailMappingMapper::ReplaceShaderValues(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act)
{
  bool& injected = this->Injected[this->CurrentHelper];
  injected = false;
  const bool wanted = (this->State.Technique != NONE || this->State.VertexDisplacement) &&
    this->IsSurface(this->CurrentHelper);
  std::string vs = shaders[vtkShader::Vertex]->GetSource();
  std::string fs = shaders[vtkShader::Fragment]->GetSource();
  if (wanted)
  {
    // Our own tags go into the templates first: VTK consumes some of its tags (flat
    // shading replaces //VTK::Normal::Impl), and the detail must be in place after VTK's
    // normal and before its lighting.
    vtkShaderProgram::Substitute(
      vs, "//VTK::Normal::Dec", "//VTK::DetailMapping::Dec\n//VTK::Normal::Dec", false);
    vtkShaderProgram::Substitute(
      vs, "//VTK::Normal::Impl", "//VTK::Normal::Impl\n  //VTK::DetailMapping::Impl", false);
    vtkShaderProgram::Substitute(
      fs, "//VTK::Normal::Dec", "//VTK::DetailMapping::Dec\n//VTK::Normal::Dec", false);
    vtkShaderProgram::Substitute(fs, "//VTK::UniformFlow::Impl",
      "//VTK::UniformFlow::Impl\n  //VTK::DetailMapping::UniformFlow", false);
    // Depth peeling (vtkDualDepthPeelingPass) compares gl_FragDepth with its peels in
    // //VTK::DepthPeeling::PreColor, before VTK's normal: with depth correction it must
    // compare the corrected depth, so it moves after the detail.
    std::string afterDetail = "//VTK::Light::Impl";
    if (this->State.DepthCorrection)
    {
      vtkShaderProgram::Substitute(fs, "//VTK::DepthPeeling::PreColor", "", false);
      afterDetail = "//VTK::DepthPeeling::PreColor\n  " + afterDetail;
    }
    vtkShaderProgram::Substitute(
      fs, "//VTK::Light::Impl", "//VTK::DetailMapping::Impl\n  " + afterDetail, false);
    shaders[vtkShader::Vertex]->SetSource(vs);
    shaders[vtkShader::Fragment]->SetSource(fs);
  }
  this->Superclass::ReplaceShaderValues(shaders, ren, act);
  if (!wanted)
  {
    return;
  }
  vs = shaders[vtkShader::Vertex]->GetSource();
  fs = shaders[vtkShader::Fragment]->GetSource();
  // A geometry shader (VTK's surface with edges) must pass the detail varyings on: after
  // the copy of each emitted vertex's position, with the same index.
  vtkShader* geometry = shaders[vtkShader::Geometry];
  std::string gs = geometry ? geometry->GetSource() : std::string();
  const std::regex positionCopy(R"(vertexVCGSOutput = vertexVCVSOutput\[([^\]]+)\];)");
  std::smatch copy;
  const bool passable = gs.empty() ||
    (gs.find("//VTK::Normal::Dec") != std::string::npos &&
      std::regex_search(gs, copy, positionCopy));
  const bool lit = (fs.find("vec3 normalVCVSOutput") != std::string::npos ||
                     fs.find("vec3 normalVCGSOutput") != std::string::npos) &&
    fs.find("vec4 vertexVC") != std::string::npos;
  bool tagged = true;
  for (const char* tag : { "//VTK::DetailMapping::Dec", "//VTK::DetailMapping::Impl" })
  {
    tagged = tagged && vs.find(tag) != std::string::npos && fs.find(tag) != std::string::npos;
  }
  tagged = tagged && fs.find("//VTK::DetailMapping::UniformFlow") != std::string::npos;
  // VTK's vertex normal and the positions it projects, which vertex displacement replaces.
  const std::regex projected(R"((MC[VD]CMatrix \* )vertexMC\b)");
  const bool displaceable =
    vs.find("normalVCVSOutput = normalMatrix * normalMC;") != std::string::npos &&
    std::regex_search(vs, projected);
  if (!passable || !lit || !tagged || (this->State.VertexDisplacement && !displaceable))
  {
    this->WarnOnce(std::string(GetTechniqueAsString(this->State.Technique)) +
      ": this actor's shaders have no lit surface normal to perturb (lighting off, or "
      "a representation without one): rendering it without detail");
    return;
  }

  // Parallax moves the texture coordinates VTK's own textures are read at: the varying
  // becomes a variable that is set here. Colour coordinates of scalars interpolated
  // before mapping are left alone.
  const int technique = this->State.Technique;
  const std::string varying = "in vec2 tcoordVCVSOutput;";
  const std::string varyingAfterGS = "in vec2 tcoordVCGSOutput;";
  if (!gs.empty())
  {
    vtkShaderProgram::Substitute(fs, varyingAfterGS, varying, false);
  }
  const bool overrideTCoord = technique != NONE && fs.find(varying) != std::string::npos &&
    !(this->InterpolateScalarsBeforeMapping && this->ColorCoordinates);
  if (overrideTCoord)
  {
    vtkShaderProgram::Substitute(fs, varying,
      "vec2 tcoordVCVSOutput; // vtkDetailMappingMapper: the detail-mapped coordinates", false);
  }

  const std::string defines = this->ShaderDefines(overrideTCoord);
  vtkShaderProgram::Substitute(vs, "//VTK::DetailMapping::Dec", defines + vtkDetailMappingDecVS);
  vtkShaderProgram::Substitute(vs, "//VTK::DetailMapping::Impl",
    std::string(vtkDetailMappingImplVS) +
      (this->State.VertexDisplacement ? vtkDetailMappingDisplaceVS : ""));
  if (this->State.VertexDisplacement)
  {
    vs = std::regex_replace(vs, projected, "$1dmVertexMC");
  }

  // The fragment stage: nothing to do for vertex displacement alone.
  if (technique != NONE)
  {
    const char* offset = technique == PARALLAX || technique == PARALLAX_OFFSET_LIMITED
      ? vtkDetailMappingParallaxFS
      : Marches(technique) ? vtkDetailMappingRayMarchFS
                           : vtkDetailMappingNoOffsetFS;
    const char* normal =
      this->State.NormalChannels ? vtkDetailMappingMapNormalFS : vtkDetailMappingHeightNormalFS;
    vtkShaderProgram::Substitute(fs, "//VTK::DetailMapping::Dec",
      defines + vtkDetailMappingDecFS + vtkDetailMappingFrameFS + offset + normal +
        (this->State.SelfShadowing ? vtkDetailMappingSelfShadowFS : ""));
    if (this->State.SelfShadowing && !this->AddSelfShadowing(fs))
    {
      this->WarnOnce("SelfShadowing found no light terms in this actor's lighting code: it "
                     "is drawn without self-shadowing");
    }
    vtkShaderProgram::Substitute(fs, "//VTK::DetailMapping::UniformFlow",
      std::string(vtkDetailMappingUniformFlowFS) +
        (overrideTCoord ? "  tcoordVCVSOutput = dmTCoordVSOutput;\n" : ""));
    vtkShaderProgram::Substitute(fs, "//VTK::DetailMapping::Impl", vtkDetailMappingImplFS);
  }

  if (!gs.empty())
  {
    const std::string index = "#define DM_GS_VERTEX " + copy.str(1) + "\n";
    gs.insert(copy.position(0) + copy.length(0), std::string("\n") + vtkDetailMappingImplGS);
    vtkShaderProgram::Substitute(
      gs, "//VTK::Normal::Dec", "//VTK::Normal::Dec\n" + defines + index + vtkDetailMappingDecGS);
    // Downstream of a geometry shader the fragment stage reads its outputs.
    vtkShaderProgram::Substitute(fs, "VSOutput", "GSOutput", true);
  }

  this->InjectedHash = std::hash<std::string>()(vs + gs + fs);
  if (this->FailedShaders.count(this->InjectedHash))
  {
    return;
  }
  shaders[vtkShader::Vertex]->SetSource(vs);
  shaders[vtkShader::Fragment]->SetSource(fs);
  if (geometry)
  {
    geometry->SetSource(gs);
  }
  injected = true;
}

//------------------------------------------------------------------------------
bool vtkDetailMappingMapper::AddSelfShadowing(std::string& fs) const
{
  // Each light's diffuse term in VTK 9.1's Phong lighting code: the headlight alone
  // ("df = max(0.0,normalVCVSOutput.z)"), directional lights ("dot(normalVCVSOutput,
  // -lightDirectionVC<i>)") and positional ones ("attenuation*dot(normalVCVSOutput,
  // -vertLightDirectionVC)"). Each is scaled by the light's self-shadowing.
  const std::regex headlight(R"(df = max\(0\.0, ?normalVCVSOutput\.z\);)");
  const std::regex light(
    R"(df = max\(0\.0, ?(attenuation ?\* ?)?dot\(normalVCVSOutput, ?-(\w+)\)\);)");
  // In its PBR lighting code, each light's radiance ("radiance = lightColor<i>", times the
  // attenuation for positional lights), which scales both its diffuse and its specular
  // term. L, the unit vector to light i, is set just before; the headlight alone sets no L,
  // for there L = V.
  const std::regex radiance(R"(radiance = (lightColor\d+))");
  const std::string before = fs;
  fs = std::regex_replace(
    fs, headlight, "df = dmSelfShadow(vec3(0.0, 0.0, 1.0)) * max(0.0, normalVCVSOutput.z);");
  fs = std::regex_replace(
    fs, light, "df = dmSelfShadow(-$2) * max(0.0, $1dot(normalVCVSOutput, -$2));");
  const bool pbrHeadlight = !std::regex_search(fs, std::regex(R"(\bL = )"));
  fs = std::regex_replace(
    fs, radiance, std::string("radiance = dmSelfShadow(") + (pbrHeadlight ? "V" : "L") + ") * $1");
  return fs != before;
}

//------------------------------------------------------------------------------
void vtkDetailMappingMapper::SetMapperShaderParameters(
  vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act)
{
  this->Superclass::SetMapperShaderParameters(cellBO, ren, act);
  if (this->IsSurface(&cellBO))
  {
    this->RenderedTechnique = this->Injected[&cellBO] ? this->State.Technique : NONE;
  }
  if (!this->Injected[&cellBO])
  {
    return;
  }
  vtkShaderProgram* program = cellBO.Program;
  const RenderState& s = this->State;

  // Model to view for vectors, its inverse transpose for normals, and world to view.
  vtkCamera* camera = ren->GetActiveCamera();
  vtkMatrix4x4* view = camera->GetModelViewTransformMatrix();
  vtkMatrix4x4* model = act->GetMatrix();
  double wcvc[3][3];
  double mcvc[3][3];
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      wcvc[r][c] = view->GetElement(r, c);
      mcvc[r][c] = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        mcvc[r][c] += view->GetElement(r, k) * model->GetElement(k, c);
      }
    }
  }
  double inverse[3][3];
  double normals[3][3];
  vtkMath::Invert3x3(mcvc, inverse);
  vtkMath::Transpose3x3(inverse, normals);
  float uniform[9];
  ToColumnMajor(mcvc, uniform);
  program->SetUniformMatrix3x3("dmMCVCVectorMatrix", uniform);
  ToColumnMajor(normals, uniform);
  program->SetUniformMatrix3x3("dmMCVCNormalMatrix", uniform);
  ToColumnMajor(wcvc, uniform);
  program->SetUniformMatrix3x3("dmWCVCMatrix", uniform);
  program->SetUniformi("dmCameraParallel", camera->GetParallelProjection());

  if (s.HeightMap)
  {
    vtkTextureObject* height = this->HeightTexture.Texture;
    program->SetUniformi("dmHeightTex", height->GetTextureUnit());
    const float texel[2] = { 1.0f / height->GetWidth(), 1.0f / height->GetHeight() };
    program->SetUniform2f("dmHeightTexelSize", texel);
    // Heights are in the mesh's units: the actor's scale (its mean, exact when uniform)
    // applies to them as to the mesh.
    double actor[3][3];
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        actor[r][c] = model->GetElement(r, c);
      }
    }
    const double actorScale = std::cbrt(std::abs(vtkMath::Determinant3x3(actor)));
    program->SetUniformf("dmHeightScale", static_cast<float>(this->HeightScale * actorScale));
    program->SetUniformf("dmMidLevel", static_cast<float>(this->MidLevel));
    const float range[2] = { static_cast<float>(this->HeightTexture.Range[0]),
      static_cast<float>(this->HeightTexture.Range[1]) };
    program->SetUniform2f("dmHeightRange", range);
    const float decode[2] = { static_cast<float>(this->HeightTexture.Decode[0]),
      static_cast<float>(this->HeightTexture.Decode[1]) };
    program->SetUniform2f("dmHeightDecode", decode);
  }
  if (s.VertexDisplacement)
  {
    // Vertex positions reach the shader in VTK's shifted and scaled VBO coordinates.
    program->SetUniformf("dmVertexHeightScale", static_cast<float>(this->HeightScale));
    float scale[3] = { 1.0f, 1.0f, 1.0f };
    vtkOpenGLVertexBufferObject* positions = this->VBOs->GetVBO("vertexMC");
    if (positions && positions->GetCoordShiftAndScaleEnabled())
    {
      for (int i = 0; i < 3; ++i)
      {
        scale[i] = static_cast<float>(positions->GetScale()[i]);
      }
    }
    program->SetUniform3f("dmVBOScale", scale);
  }
  if (s.NormalChannels)
  {
    program->SetUniformi("dmNormalTex", this->NormalTexture.Texture->GetTextureUnit());
  }
  if (s.DepthCorrection)
  {
    vtkMatrix4x4* wcvcKey;
    vtkMatrix3x3* normalKey;
    vtkMatrix4x4* vcdc;
    vtkMatrix4x4* wcdc;
    static_cast<vtkOpenGLCamera*>(camera)->GetKeyMatrices(ren, wcvcKey, normalKey, vcdc, wcdc);
    program->SetUniformMatrix("dmVCDCMatrix", vcdc);
  }
  if (Marches(s.Technique) || s.SelfShadowing)
  {
    program->SetUniformi("dmMinSteps", s.MinSteps);
    program->SetUniformi("dmMaxSteps", s.MaxSteps);
    program->SetUniformi("dmRefinementSteps", s.RefinementSteps);
  }
}

//------------------------------------------------------------------------------
void vtkDetailMappingMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  for (MapTexture* map : { &this->HeightTexture, &this->NormalTexture })
  {
    if (map->Texture)
    {
      map->Texture->ReleaseGraphicsResources(window);
    }
    map->Source = nullptr;
  }
  this->ShaderKeys.clear();
  this->Injected.clear();
  this->Superclass::ReleaseGraphicsResources(window);
}

//------------------------------------------------------------------------------
void vtkDetailMappingMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Technique: " << GetTechniqueAsString(this->Technique) << "\n";
  os << indent << "RenderedTechnique: " << GetTechniqueAsString(this->RenderedTechnique) << "\n";
  os << indent << "HeightMap: " << this->HeightMap << "\n";
  os << indent << "NormalMap: " << this->NormalMap << "\n";
  os << indent << "NormalSpace: " << SpaceNames[this->NormalSpace] << "\n";
  os << indent << "GreenConvention: " << ConventionNames[this->GreenConvention] << "\n";
  os << indent << "HeightScale: " << this->HeightScale << "\n";
  os << indent << "MidLevel: " << this->MidLevel << "\n";
  os << indent << "HeightComponent: " << this->HeightComponent << "\n";
  static const char* const wraps[] = { "Repeat", "Clamp", "Mirror" };
  os << indent << "Wrap: " << wraps[this->Wrap] << "\n";
  os << indent << "MinSteps: " << this->MinSteps << "\n";
  os << indent << "MaxSteps: " << this->MaxSteps << "\n";
  os << indent << "RefinementSteps: " << this->RefinementSteps << "\n";
  os << indent << "SelfShadowing: " << this->SelfShadowing << "\n";
  os << indent << "DepthCorrection: " << this->DepthCorrection << "\n";
  os << indent << "VertexDisplacement: " << this->VertexDisplacement << "\n";
  os << indent
     << "TangentsArrayName: " << (this->TangentsArrayName ? this->TangentsArrayName : "(none)")
     << "\n";
  os << indent << "DPduArrayName: " << (this->DPduArrayName ? this->DPduArrayName : "(none)")
     << "\n";
  os << indent << "DPdvArrayName: " << (this->DPdvArrayName ? this->DPdvArrayName : "(none)")
     << "\n";
}
