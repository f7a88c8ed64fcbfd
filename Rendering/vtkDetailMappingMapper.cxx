// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDetailMappingMapper.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkHardwareSelector.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkLightingMapPass.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLCamera.h"
#include "vtkOpenGLError.h" // For the OpenGL loader this VTK has (GLEW in 9.1, glad from 9.4)
#include "vtkOpenGLCellToVTKCellMap.h"
#include "vtkOpenGLHelper.h"
#include "vtkOpenGLIndexBufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkOpenGLVertexBufferObject.h"
#include "vtkOpenGLVertexBufferObjectGroup.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkShader.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTextureObject.h"
#include "vtkVersionMacros.h"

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
#include "vtkDetailMappingTessellationTCS.h"
#include "vtkDetailMappingTessellationTES.h"
#include "vtkDetailMappingTessellationVS.h"
#include "vtkDetailMappingUniformFlowFS.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

vtkStandardNewMacro(vtkDetailMappingMapper);

namespace
{
const char* const TechniqueNames[] = { "None", "Bump", "NormalMap", "Parallax",
  "ParallaxOffsetLimited", "SteepParallax", "Relief", "ParallaxOcclusion", "Tessellation" };
const char* const SpaceNames[] = { "Tangent", "Object", "World" };
const char* const ConventionNames[] = { "OpenGL", "DirectX" };

// A bound on each fragment's loop, so that no MaxSteps can make one draw outlast a GPU
// driver's watchdog; 16 times the default MaxSteps.
constexpr int MaximumStepsLimit = 512;

// Each binary-search step halves the bracket; after 32 the bracket is below a float's
// precision (24 bits) for any relief, so more steps cannot change a pixel.
constexpr int MaximumRefinementSteps = 32;

bool UsesHeight(int technique)
{
  return technique == vtkDetailMappingMapper::BUMP || technique >= vtkDetailMappingMapper::PARALLAX;
}

// The parallax techniques: they move the texture coordinates along the view ray.
bool Offsets(int technique)
{
  return technique >= vtkDetailMappingMapper::PARALLAX &&
    technique <= vtkDetailMappingMapper::PARALLAX_OCCLUSION;
}

bool Marches(int technique)
{
  return Offsets(technique) && technique >= vtkDetailMappingMapper::STEEP_PARALLAX;
}

// TESSELLATION's default segment length, in pixels.
constexpr double DefaultTessellationEdgeLength = 8.0;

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

// The tags the mapper adds to VTK's shader templates, each replaced by its own code once
// VTK's replacements around it are done.
const char* const DecTag = "//VTK::DetailMapping::Dec";
const char* const ImplTag = "//VTK::DetailMapping::Impl";
const char* const UniformFlowTag = "//VTK::DetailMapping::UniformFlow";
const char* const TCoordDecTag = "//VTK::DetailMapping::TCoord::Dec";
const char* const PassThroughDecTag = "//VTK::DetailMapping::PassThrough::Dec";
const char* const PassThroughImplTag = "//VTK::DetailMapping::PassThrough::Impl";

#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 4, 0)
// TESSELLATION's stages, made from the vertex shader VTK (and the ReplaceShader* overrides)
// wrote: its attributes pass through the vertex and control stages, and the evaluation
// stage is that vertex shader, run on the attributes interpolated across the patch. A
// geometry shader after it reads VTK's VSOutput names; else the fragment stage reads
// TESOutput ones (vtkOpenGLShaderCache renames its inputs so). VTK's cell ids
// (gl_PrimitiveID, for picking and cell colours) become the patch's, dmPatchID. Returns what
// is missing ("" on success).
std::string MakeTessellationStages(
  std::string& vs, std::string& tcs, std::string& tes, std::string& gs, std::string& fs)
{
  const bool geometry = !gs.empty();
  std::vector<std::pair<std::string, std::string>> attributes; // type, name
  static const std::regex declaration(R"(\s*in\s+(float|vec[234])\s+(\w+)\s*;\s*)");
  static const std::regex other(R"(\s*in\s+\w+\s+\w+.*)");
  std::istringstream lines(vs);
  std::ostringstream evaluation;
  std::string line;
  while (std::getline(lines, line))
  {
    std::smatch match;
    if (std::regex_match(line, match, declaration))
    {
      attributes.emplace_back(match[1], match[2]);
      evaluation << "in " << match[1] << " dmTC_" << match[2] << "[];\nDM_PRECISE " << match[1]
                 << " " << match[2] << ";\n";
    }
    else if (std::regex_match(line, other))
    {
      return "an attribute of VTK's vertex shader that cannot be interpolated: " + line;
    }
    else
    {
      evaluation << line << "\n";
    }
  }
  auto has = [&attributes](const char* name)
  {
    return std::any_of(attributes.begin(), attributes.end(),
      [name](const std::pair<std::string, std::string>& a) { return a.second == name; });
  };
  if (!has("vertexMC") || !has("normalMC"))
  {
    return "VTK's vertex shader has no vertexMC or normalMC attribute";
  }
  if (vs.find("gl_VertexID") != std::string::npos)
  {
    return "VTK's vertex shader reads gl_VertexID";
  }
  std::string passDec[2];
  std::string passImpl[2];
  std::string interpolate;
  for (const auto& a : attributes)
  {
    const std::string& t = a.first;
    const std::string& n = a.second;
    passDec[0] += "in " + t + " " + n + ";\nout " + t + " dmVS_" + n + ";\n";
    passImpl[0] += "dmVS_" + n + " = " + n + ";\n  ";
    passDec[1] += "in " + t + " dmVS_" + n + "[];\nout " + t + " dmTC_" + n + "[];\n";
    passImpl[1] += "dmTC_" + n + "[gl_InvocationID] = dmVS_" + n + "[gl_InvocationID];\n  ";
    interpolate += "\n  " + n + " = gl_TessCoord.x * dmTC_" + n + "[0] + gl_TessCoord.y * dmTC_" +
      n + "[1] + gl_TessCoord.z * dmTC_" + n + "[2];";
  }
  std::string source = evaluation.str();
  const std::string system = "//VTK::System::Dec";
  const std::size_t main = source.find("void main()");
  const std::size_t body = main == std::string::npos ? main : source.find('{', main);
  if (source.compare(0, system.size(), system) != 0 || body == std::string::npos)
  {
    return "VTK's vertex shader does not begin with " + system + " or has no main()";
  }
  source.insert(body + 1, "\n  dmPatchID = dmPatchOffset + gl_PrimitiveID;" + interpolate);
  source.insert(system.size(), std::string("\n") + vtkDetailMappingTessellationTES);
  // The stage after the evaluation reads the patch's id for VTK's primitive id.
  std::string& next = geometry ? gs : fs;
  if (next.compare(0, system.size(), system) != 0)
  {
    return "VTK's " + std::string(geometry ? "geometry" : "fragment") +
      " shader does not begin with " + system;
  }
  next.insert(system.size(), geometry ? "\nflat in int dmPatchID[];" : "\nflat in int dmPatchID;");
  vtkShaderProgram::Substitute(
    next, geometry ? "gl_PrimitiveIDIn" : "gl_PrimitiveID", geometry ? "dmPatchID[0]" : "dmPatchID");
  if (!geometry)
  {
    vtkShaderProgram::Substitute(source, "VSOut", "TESOut");
  }
  tes = source;
  vs = vtkDetailMappingTessellationVS;
  vtkShaderProgram::Substitute(vs, PassThroughDecTag, passDec[0]);
  vtkShaderProgram::Substitute(vs, PassThroughImplTag, passImpl[0]);
  tcs = vtkDetailMappingTessellationTCS;
  vtkShaderProgram::Substitute(tcs, PassThroughDecTag, passDec[1]);
  vtkShaderProgram::Substitute(tcs, PassThroughImplTag, passImpl[1]);
  return std::string();
}
#endif
}

//------------------------------------------------------------------------------
// What the mapper keeps between renders, and what the shader build in progress decided.
class vtkDetailMappingMapper::vtkInternals
{
public:
  // What the next shaders and buffers hold, decided from the inputs at each render.
  struct RenderState
  {
    int Technique = NONE;
    bool Tangents = false;
    bool PointNormals = false; // VTK interpolates a normal varying (normalVCVSOutput)
    bool Derivatives = false;
    bool HeightMap = false;
    int NormalChannels = 0; // 0: no normal map
    bool SelfShadowing = false;
    bool DepthCorrection = false;
    bool VertexDisplacement = false;
    bool Tessellation = false; // the surfaces are drawn as patches (VertexDisplacement too)
    bool ClipToTextureBounds = false;
    double TessellationEdgeLength = DefaultTessellationEdgeLength;
    int MinSteps = 1;
    int MaxSteps = 1;
    int RefinementSteps = 0;
  };
  // A map uploaded to the GPU, and what it was uploaded from.
  struct MapTexture
  {
    vtkSmartPointer<vtkTextureObject> Texture;
    vtkImageData* Source = nullptr;
    vtkMTimeType SourceTime = 0;
    int SourceComponent = 0;
    int SourceWrap = vtkHeightFieldSampler::REPEAT;
    int Components = 0;
    double Range[2] = { 0.0, 1.0 };
    // h = Decode[0] + Decode[1] * texel: the texels of a 16-bit height map span its range.
    double Decode[2] = { 0.0, 1.0 };
  };

  vtkInternals(vtkDetailMappingMapper* self)
    : Self(self)
  {
  }

  void ResolveRenderState(vtkRenderer* ren, vtkActor* act);
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 4, 0)
  void UpdateTessellatedShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act);
#endif
  // Each returns what is wrong with the map ("" when it is usable).
  std::string CheckMap(vtkImageData* image, bool heightMap) const;
  std::string UploadMap(vtkRenderer* ren, vtkImageData* image, bool heightMap, MapTexture& map);
  void WarnOnce(const std::string& text);
  std::string BufferKey() const;
  std::string ShaderKey() const;
  std::string ShaderDefines() const;
  bool IsSurface(const vtkOpenGLHelper* helper) const
  {
    return helper == &this->Self->Primitives[PrimitiveTris] ||
      helper == &this->Self->Primitives[PrimitiveTriStrips];
  }

  // vtkShaderProgram::Substitute, recorded as "<concern>: <stage> <what>"; one that matches
  // nothing is an error.
  bool Substitute(const char* concern, const char* stage, std::string& source,
    const std::string& search, const std::string& replace, bool all = true,
    const std::string& what = std::string());
  // The same for one of our own tags, which is missing only where inserting it failed (and
  // said so): then it is skipped.
  bool SubstituteOwn(const char* concern, const char* stage, std::string& source,
    const std::string& tag, const std::string& replace)
  {
    if (source.find(tag) == std::string::npos && this->Failed->GetNumberOfValues() > 0)
    {
      return false;
    }
    return this->Substitute(concern, stage, source, tag, replace);
  }
  vtkDetailMappingMapper* Self;
  RenderState State;
  MapTexture HeightTexture;
  MapTexture NormalTexture;
  std::set<std::string> Warned;
  std::set<std::size_t> FailedShaders;
  std::string LastBufferKey;
  std::map<const vtkOpenGLHelper*, std::string> ShaderKeys;
  std::map<const vtkOpenGLHelper*, bool> Injected;
  const vtkOpenGLHelper* CurrentHelper = nullptr;
  std::size_t InjectedHash = 0;
  // TESSELLATION's limits of the context they were asked of: its largest level, and the
  // patches a draw may hold (0: all in one draw).
  const vtkOpenGLRenderWindow* TessellationLimitsContext = nullptr;
  int MaxTessellationLevel = 64;
  int PatchesPerDraw = 0;

  // The shader build in progress: whether the ReplaceShader* overrides add the detail,
  // whether VTK's template has a geometry shader, whether VTK's own textures read the
  // detail-mapped coordinates, and the substitutions made.
  bool Detail = false;
  bool Geometry = false;
  bool OverrideTCoord = false;
  vtkNew<vtkStringArray> Applied;
  vtkNew<vtkStringArray> Failed;
};

//------------------------------------------------------------------------------
bool vtkDetailMappingMapper::vtkInternals::Substitute(const char* concern, const char* stage,
  std::string& source, const std::string& search, const std::string& replace, bool all,
  const std::string& what)
{
  const std::string name =
    std::string(concern) + ": " + stage + " " + (what.empty() ? search : what);
  const bool applied = vtkShaderProgram::Substitute(source, search, replace, all);
  (applied ? this->Applied : this->Failed)->InsertNextValue(name);
  if (!applied)
  {
    vtkErrorWithObjectMacro(this->Self,
      << "shader substitution " << name << " matched nothing in the shader VTK " << VTK_VERSION
      << " generated (" << GetTechniqueAsString(this->State.Technique) << ")");
  }
  return applied;
}

//------------------------------------------------------------------------------
vtkDetailMappingMapper::vtkDetailMappingMapper()
  : Internals(new vtkInternals(this))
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
  delete this->Internals;
}

//------------------------------------------------------------------------------
int vtkDetailMappingMapper::GetMaximumStepsLimit()
{
  return MaximumStepsLimit;
}

//------------------------------------------------------------------------------
vtkStringArray* vtkDetailMappingMapper::GetAppliedSubstitutions()
{
  return this->Internals->Applied;
}

//------------------------------------------------------------------------------
vtkStringArray* vtkDetailMappingMapper::GetFailedSubstitutions()
{
  return this->Internals->Failed;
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
void vtkDetailMappingMapper::vtkInternals::WarnOnce(const std::string& text)
{
  if (this->Warned.insert(text).second)
  {
    vtkWarningWithObjectMacro(this->Self, << text);
  }
}

//------------------------------------------------------------------------------
std::string vtkDetailMappingMapper::vtkInternals::CheckMap(
  vtkImageData* image, bool heightMap) const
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
  if (heightMap && this->Self->HeightComponent >= components)
  {
    problem << "the height map has " << components << " component" << (components == 1 ? "" : "s")
            << ", HeightComponent is " << this->Self->HeightComponent;
  }
  else if (!heightMap && (components < 2 || components > 4))
  {
    problem << "the normal map has " << components << " components, it needs 2, 3 or 4";
  }
  else if (!heightMap && components == 2 && this->Self->NormalSpace != TANGENT_SPACE)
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
    case TESSELLATION_SHADERS:
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 4, 0)
      return vtkShader::IsTessellationShaderSupported();
#else
      return false; // vtkShader has no tessellation stages before VTK 9.4
#endif
    default:
      return false;
  }
}

//------------------------------------------------------------------------------
std::string vtkDetailMappingMapper::vtkInternals::UploadMap(
  vtkRenderer* ren, vtkImageData* image, bool heightMap, MapTexture& map)
{
  const std::string problem = this->CheckMap(image, heightMap);
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!problem.empty() || !window)
  {
    return problem;
  }
  const int component = heightMap ? this->Self->HeightComponent : 0;
  if (map.Texture && map.Source == image && map.SourceTime == image->GetMTime() &&
    map.SourceComponent == component && map.SourceWrap == this->Self->Wrap &&
    map.Texture->GetContext() == window && map.Texture->GetHandle())
  {
    return problem;
  }
  const std::string what = heightMap ? "height map" : "normal map";
  // The texels this context can hold: 32-bit floats, else 16-bit normalized integers, else
  // (a normal map only: a height map must keep more than 8 bits) 8-bit ones.
  int texelType = VTK_FLOAT;
  if (!this->Self->IsContextFeatureSupported(window, FLOAT_TEXTURES))
  {
    if (this->Self->IsContextFeatureSupported(window, NORMALIZED_16_BIT_TEXTURES))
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
  map.Texture->SetWrapS(wraps[this->Self->Wrap]);
  map.Texture->SetWrapT(wraps[this->Self->Wrap]);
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
  map.SourceWrap = this->Self->Wrap;
  map.Components = uploaded;
  map.Range[0] = range[0];
  map.Range[1] = range[1];
  map.Decode[0] = decode[0];
  map.Decode[1] = decode[1];
  return problem;
}

//------------------------------------------------------------------------------
void vtkDetailMappingMapper::vtkInternals::ResolveRenderState(vtkRenderer* ren, vtkActor* act)
{
  RenderState state;
  vtkPointData* pd = this->Self->CurrentInput->GetPointData();
  int technique = this->Self->Technique;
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
  const bool displace = this->Self->VertexDisplacement;
  if (technique != NONE || (displace && tcoords))
  {
    // Either map may serve a fallback, so both are checked (and uploaded when changed).
    heightProblem = this->UploadMap(ren, this->Self->HeightMap, true, this->HeightTexture);
    const std::string normalProblem =
      this->UploadMap(ren, this->Self->NormalMap, false, this->NormalTexture);
    height = heightProblem.empty();
    normal = normalProblem.empty();
    const bool relief = height && this->Self->HeightScale != 0.0;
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
    else if (technique >= PARALLAX && this->Self->NormalMap && !normal)
    {
      this->WarnOnce(name + ": " + normalProblem + ": shading with the height map's normals");
    }
    if (UsesHeight(technique) && this->Self->HeightScale < 0.0)
    {
      this->WarnOnce("HeightScale is negative: the relief is turned inside out, as "
                     "vtkWarpByHeightMap would displace it");
    }
  }

  vtkDataArray* dPdu = pd->GetArray(this->Self->DPduArrayName ? this->Self->DPduArrayName : "");
  vtkDataArray* dPdv = pd->GetArray(this->Self->DPdvArrayName ? this->Self->DPdvArrayName : "");
  state.Derivatives = (technique != NONE || displace) && dPdu && dPdv &&
    dPdu->GetNumberOfComponents() == 3 && dPdv->GetNumberOfComponents() == 3;
  bool depthFallback = false;
  if (technique == TESSELLATION)
  {
    std::string problem;
    auto* window = static_cast<vtkOpenGLRenderWindow*>(ren->GetRenderWindow());
    if (!this->Self->IsContextFeatureSupported(window, TESSELLATION_SHADERS))
    {
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 4, 0)
      problem = "this OpenGL context has no tessellation shaders";
#else
      problem = "VTK " VTK_VERSION " has no tessellation shaders (VTK 9.4 added them)";
#endif
    }
    else if (!pd->GetNormals())
    {
      problem = "the mesh has no normals";
    }
    else if (!state.Derivatives)
    {
      problem = "the mesh has no 3-component dP/du and dP/dv point arrays";
    }
    if (!problem.empty())
    {
      this->WarnOnce("Tessellation: " + problem +
        ": rendering with ParallaxOcclusion and DepthCorrection");
      technique = PARALLAX_OCCLUSION;
      depthFallback = true;
    }
    else
    {
      // Patches are drawn for surfaces; lines and points (a wireframe or points
      // representation, point picking) are displaced vertex by vertex.
      vtkHardwareSelector* selector = ren->GetSelector();
      state.Tessellation = act->GetProperty()->GetRepresentation() == VTK_SURFACE &&
        !(selector && selector->GetFieldAssociation() == vtkDataObject::FIELD_ASSOCIATION_POINTS);
      state.VertexDisplacement = true;
      double edge = this->Self->TessellationEdgeLength;
      if (!(edge > 0.0))
      {
        edge = std::isnan(edge) ? DefaultTessellationEdgeLength : 1.0;
        std::ostringstream text;
        text << "TessellationEdgeLength " << this->Self->TessellationEdgeLength
             << " is not a positive number of pixels: using " << edge;
        this->WarnOnce(text.str());
      }
      state.TessellationEdgeLength = edge;
    }
  }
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
    else if (!this->Self->IsContextFeatureSupported(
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
  state.ClipToTextureBounds = this->Self->ClipToTextureBounds && Offsets(technique);

  if (technique != NONE)
  {
    state.NormalChannels = technique != BUMP && normal ? this->NormalTexture.Components : 0;
    const bool needsTangents =
      !(technique == NORMAL_MAP && this->Self->NormalSpace != TANGENT_SPACE);
    const char* tangentsName = this->Self->TangentsArrayName ? this->Self->TangentsArrayName : "";
    vtkDataArray* tangents = pd->GetArray(tangentsName);
    state.Tangents = tangents && tangents->GetNumberOfComponents() == 4;
    state.PointNormals = pd->GetNormals() != nullptr;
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

  if (technique != NONE &&
    (this->Self->SelfShadowing || this->Self->DepthCorrection || depthFallback))
  {
    state.SelfShadowing = this->Self->SelfShadowing && state.HeightMap;
    state.DepthCorrection = (this->Self->DepthCorrection || depthFallback) && state.HeightMap &&
      !state.VertexDisplacement;
    if (this->Self->DepthCorrection && state.VertexDisplacement)
    {
      this->WarnOnce("DepthCorrection: the surface is displaced (VertexDisplacement or "
                     "Tessellation), so its depth is the relief's already: it is off");
    }
    if (!state.HeightMap)
    {
      this->WarnOnce(std::string(this->Self->SelfShadowing ? "SelfShadowing" : "DepthCorrection") +
        " needs a height map, and " + GetTechniqueAsString(technique) +
        " renders without one: it is off");
    }
  }

  if (Marches(technique) || state.SelfShadowing)
  {
    const int limit = MaximumStepsLimit;
    state.MinSteps = std::max(1, std::min(this->Self->MinSteps, limit));
    state.MaxSteps = std::max(1, std::min(this->Self->MaxSteps, limit));
    state.RefinementSteps =
      std::max(0, std::min(this->Self->RefinementSteps, MaximumRefinementSteps));
    if (state.MinSteps != this->Self->MinSteps || state.MaxSteps != this->Self->MaxSteps)
    {
      std::ostringstream text;
      text << "MinSteps " << this->Self->MinSteps << " and MaxSteps " << this->Self->MaxSteps
           << " are clamped to [1, " << limit << "]";
      this->WarnOnce(text.str());
    }
    if (state.MaxSteps < state.MinSteps)
    {
      std::ostringstream text;
      text << "MaxSteps " << this->Self->MaxSteps << " is less than MinSteps "
           << this->Self->MinSteps << ": marching " << state.MinSteps << " steps";
      this->WarnOnce(text.str());
      state.MaxSteps = state.MinSteps;
    }
    if (technique == RELIEF && state.RefinementSteps != this->Self->RefinementSteps)
    {
      std::ostringstream text;
      text << "RefinementSteps " << this->Self->RefinementSteps << " is clamped to [0, "
           << MaximumRefinementSteps << "]";
      this->WarnOnce(text.str());
    }
  }
  state.Technique = technique;
  this->State = state;
  this->Self->RenderedTechnique = technique;
}

//------------------------------------------------------------------------------
std::string vtkDetailMappingMapper::vtkInternals::BufferKey() const
{
  std::ostringstream key;
  key << (this->State.Technique != NONE || this->State.VertexDisplacement) << this->State.Tangents
      << this->State.Derivatives
      << (this->Self->TangentsArrayName ? this->Self->TangentsArrayName : "") << "|"
      << (this->Self->DPduArrayName ? this->Self->DPduArrayName : "") << "|"
      << (this->Self->DPdvArrayName ? this->Self->DPdvArrayName : "");
  return key.str();
}

//------------------------------------------------------------------------------
std::string vtkDetailMappingMapper::vtkInternals::ShaderKey() const
{
  std::ostringstream key;
  key << this->State.Technique << this->State.Tangents << this->State.Derivatives
      << this->State.HeightMap << this->State.NormalChannels << this->Self->NormalSpace
      << this->Self->GreenConvention << this->State.SelfShadowing << this->State.DepthCorrection
      << this->State.VertexDisplacement << this->State.Tessellation
      << this->State.ClipToTextureBounds;
  return key.str();
}

//------------------------------------------------------------------------------
std::string vtkDetailMappingMapper::vtkInternals::ShaderDefines() const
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
  // The MikkTSpace decoding takes the interpolated normal before VTK normalizes it.
  define(s.Tangents && s.PointNormals, "DM_INTERPOLATED_NORMAL");
  define(s.Derivatives, "DM_DERIVATIVES");
  define(s.HeightMap, "DM_HEIGHT_MAP");
  define(s.NormalChannels > 0, "DM_NORMAL_MAP");
  if (s.NormalChannels > 0)
  {
    defines << "#define DM_NORMAL_CHANNELS " << s.NormalChannels << "\n";
  }
  define(this->Self->GreenConvention == DIRECTX, "DM_NORMAL_DIRECTX");
  define(this->Self->NormalSpace == OBJECT_SPACE, "DM_NORMAL_OBJECT_SPACE");
  define(this->Self->NormalSpace == WORLD_SPACE, "DM_NORMAL_WORLD_SPACE");
  define(s.Technique == PARALLAX_OFFSET_LIMITED, "DM_OFFSET_LIMITED");
  define(s.Technique == PARALLAX_OCCLUSION, "DM_VIEW_DEPENDENT_STEPS");
  define(s.Technique == RELIEF, "DM_REFINE_BINARY");
  define(s.Technique == PARALLAX_OCCLUSION, "DM_REFINE_LINEAR");
  define(s.DepthCorrection, "DM_DEPTH_CORRECTION");
  define(s.VertexDisplacement, "DM_VERTEX_DISPLACEMENT");
  define(s.ClipToTextureBounds, "DM_CLIP_TO_TEXTURE_BOUNDS");
  return defines.str();
}

//------------------------------------------------------------------------------
void vtkDetailMappingMapper::RenderPieceStart(vtkRenderer* ren, vtkActor* act)
{
  vtkInternals& internals = *this->Internals;
  internals.ResolveRenderState(ren, act);
  this->Superclass::RenderPieceStart(ren, act);
  if (internals.State.HeightMap)
  {
    internals.HeightTexture.Texture->Activate();
  }
  if (internals.State.NormalChannels)
  {
    internals.NormalTexture.Texture->Activate();
  }
}

//------------------------------------------------------------------------------
void vtkDetailMappingMapper::RenderPieceFinish(vtkRenderer* ren, vtkActor* act)
{
  vtkInternals& internals = *this->Internals;
  if (internals.State.HeightMap)
  {
    internals.HeightTexture.Texture->Deactivate();
  }
  if (internals.State.NormalChannels)
  {
    internals.NormalTexture.Texture->Deactivate();
  }
  this->Superclass::RenderPieceFinish(ren, act);
}

//------------------------------------------------------------------------------
bool vtkDetailMappingMapper::GetNeedToRebuildBufferObjects(vtkRenderer* ren, vtkActor* act)
{
  return this->Superclass::GetNeedToRebuildBufferObjects(ren, act) ||
    this->Internals->LastBufferKey != this->Internals->BufferKey();
}

//------------------------------------------------------------------------------
void vtkDetailMappingMapper::BuildBufferObjects(vtkRenderer* ren, vtkActor* act)
{
  // Cached before the superclass builds (and uploads) every VBO; a null array removes one.
  // The texture coordinates go up under a name of the mapper's own: VTK uploads and declares
  // its "tcoord" only where it has textures of its own (9.1 and 9.7 alike; neither has a
  // public setter for ForceTextureCoordinates).
  vtkInternals& internals = *this->Internals;
  vtkPointData* pd = this->CurrentInput->GetPointData();
  const bool on = internals.State.Technique != NONE || internals.State.VertexDisplacement;
  this->VBOs->CacheDataArray("dmTCoordMC", on ? pd->GetTCoords() : nullptr, ren, VTK_FLOAT);
  this->VBOs->CacheDataArray("dmTangentMC",
    on && internals.State.Tangents ? pd->GetArray(this->TangentsArrayName) : nullptr, ren,
    VTK_FLOAT);
  const bool derivatives = on && internals.State.Derivatives;
  this->VBOs->CacheDataArray(
    "dPduMC", derivatives ? pd->GetArray(this->DPduArrayName) : nullptr, ren, VTK_FLOAT);
  this->VBOs->CacheDataArray(
    "dPdvMC", derivatives ? pd->GetArray(this->DPdvArrayName) : nullptr, ren, VTK_FLOAT);
  internals.LastBufferKey = internals.BufferKey();
  this->Superclass::BuildBufferObjects(ren, act);
}

//------------------------------------------------------------------------------
void vtkDetailMappingMapper::UpdateShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act)
{
  vtkInternals& internals = *this->Internals;
  internals.CurrentHelper = &cellBO;
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 4, 0)
  if (internals.State.Tessellation && internals.IsSurface(&cellBO))
  {
    internals.UpdateTessellatedShaders(cellBO, ren, act);
    internals.CurrentHelper = nullptr;
    return;
  }
#endif
  this->Superclass::UpdateShaders(cellBO, ren, act);
  internals.CurrentHelper = nullptr;
}

#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 4, 0)
//------------------------------------------------------------------------------
// vtkOpenGLPolyDataMapper::UpdateShaders (VTK 9.7) with the two tessellation stages in the
// shader map: VTK's own gives BuildShaders a vertex, a geometry and a fragment shader only.
// The rest is VTK's sequence: rebuild when needed, ready the program, set the uniforms.
void vtkDetailMappingMapper::vtkInternals::UpdateTessellatedShaders(
  vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act)
{
  vtkDetailMappingMapper* self = this->Self;
  auto* window = static_cast<vtkOpenGLRenderWindow*>(ren->GetRenderWindow());
  cellBO.VAO->Bind();
  self->LastBoundBO = &cellBO;
  if (self->GetNeedToRebuildShaders(cellBO, ren, act))
  {
    vtkNew<vtkShader> stages[5];
    const vtkShader::Type types[5] = { vtkShader::Vertex, vtkShader::TessControl,
      vtkShader::TessEvaluation, vtkShader::Geometry, vtkShader::Fragment };
    std::map<vtkShader::Type, vtkShader*> shaders;
    for (int i = 0; i < 5; ++i)
    {
      stages[i]->SetType(types[i]);
      shaders[types[i]] = stages[i];
    }
    self->BuildShaders(shaders, ren, act);
    vtkShaderProgram* program = window->GetShaderCache()->ReadyShaderProgram(shaders);
    if (!program)
    {
      vtkErrorWithObjectMacro(self, << "Could not set shader program");
      return;
    }
    if (program != cellBO.Program || program->GetMTime() > cellBO.AttributeUpdateTime)
    {
      cellBO.Program = program;
      cellBO.VAO->ReleaseGraphicsResources();
    }
    cellBO.ShaderSourceTime.Modified();
  }
  else
  {
    window->GetShaderCache()->ReadyShaderProgram(cellBO.Program);
    if (cellBO.Program->GetMTime() > cellBO.AttributeUpdateTime)
    {
      cellBO.VAO->ReleaseGraphicsResources();
    }
  }
  self->SetCustomUniforms(cellBO, act);
  self->SetMapperShaderParameters(cellBO, ren, act);
  self->SetPropertyShaderParameters(cellBO, ren, act);
  self->SetCameraShaderParameters(cellBO, ren, act);
  self->SetLightingShaderParameters(cellBO, ren, act);
  self->InvokeEvent(vtkCommand::UpdateShaderEvent, cellBO.Program);
}
#endif

//------------------------------------------------------------------------------
void vtkDetailMappingMapper::RenderPieceDraw(vtkRenderer* ren, vtkActor* act)
{
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 4, 0)
  // VTK's RenderPieceDraw (9.7) draws triangles only as GL_TRIANGLES. With TESSELLATION the
  // superclass draws the rest (points, lines, vertices, selections) and the triangles go
  // here as patches of 3 vertices, with the cell-id offsets VTK gives them.
  if (this->Internals->State.Tessellation)
  {
    const int surfaces[2] = { PrimitiveTris, PrimitiveTriStrips };
    size_t counts[2];
    for (int i = 0; i < 2; ++i)
    {
      counts[i] = this->Primitives[surfaces[i]].IBO->IndexCount;
      this->Primitives[surfaces[i]].IBO->IndexCount = 0;
    }
    this->Superclass::RenderPieceDraw(ren, act);
    const int vertices = this->VBOs->GetNumberOfTuples("vertexMC");
    for (int i = 0; i < 2; ++i)
    {
      vtkOpenGLHelper& helper = this->Primitives[surfaces[i]];
      helper.IBO->IndexCount = counts[i];
      if (counts[i] == 0)
      {
        continue;
      }
      this->DrawingVertices = false;
      this->DrawingSelection = false;
      this->PrimitiveIDOffset = this->CellCellMap->GetPrimitiveOffsets()[surfaces[i]];
      this->UpdateShaders(helper, ren, act);
      // The program has no tessellation stages where their build failed (and said so).
      vtkShader* evaluation = helper.Program ? helper.Program->GetTessEvaluationShader() : nullptr;
      const bool patches = evaluation && !evaluation->GetSource().empty();
      if (patches)
      {
        glPatchParameteri(GL_PATCH_VERTICES, 3);
      }
      helper.IBO->Bind();
      const size_t chunk = patches && this->Internals->PatchesPerDraw > 0
        ? 3 * static_cast<size_t>(this->Internals->PatchesPerDraw)
        : counts[i];
      for (size_t first = 0; first < counts[i]; first += chunk)
      {
        if (patches)
        {
          helper.Program->SetUniformi("dmPatchOffset", static_cast<int>(first / 3));
        }
        glDrawRangeElements(patches ? GL_PATCHES : GL_TRIANGLES, 0,
          static_cast<GLuint>(vertices - 1), static_cast<GLsizei>(std::min(chunk, counts[i] - first)),
          GL_UNSIGNED_INT, reinterpret_cast<const void*>(first * sizeof(GLuint)));
      }
      helper.IBO->Release();
    }
    return;
  }
#endif
  this->Superclass::RenderPieceDraw(ren, act);
}

//------------------------------------------------------------------------------
void vtkDetailMappingMapper::BuildShaders(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act)
{
  vtkInternals& internals = *this->Internals;
  this->Superclass::BuildShaders(shaders, ren, act);
  if (!internals.Injected[internals.CurrentHelper])
  {
    return;
  }
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 4, 0)
  // Only UpdateTessellatedShaders gives the tessellation stages (find: the map must not gain
  // null entries, which the shader cache would read).
  auto control = shaders.find(vtkShader::TessControl);
  auto evaluation = shaders.find(vtkShader::TessEvaluation);
  if (control != shaders.end() && evaluation != shaders.end())
  {
    std::string vs = shaders[vtkShader::Vertex]->GetSource();
    std::string gs = shaders[vtkShader::Geometry]->GetSource();
    std::string fs = shaders[vtkShader::Fragment]->GetSource();
    std::string tcs;
    std::string tes;
    const std::string problem = MakeTessellationStages(vs, tcs, tes, gs, fs);
    if (problem.empty())
    {
      shaders[vtkShader::Vertex]->SetSource(vs);
      control->second->SetSource(tcs);
      evaluation->second->SetSource(tes);
      shaders[vtkShader::Geometry]->SetSource(gs);
      shaders[vtkShader::Fragment]->SetSource(fs);
    }
    else
    {
      internals.WarnOnce("Tessellation: " + problem + ": the vertices are displaced, not the "
                         "tessellated surface");
    }
  }
#endif
  // The detail shaders are compiled here first (the shader cache keeps the program for the
  // superclass), so that where they fail the actor is drawn with VTK's plain shaders and
  // these sources are not tried again. VTK has logged the source, which begins with the
  // technique's name.
#if VTK_VERSION_NUMBER < VTK_VERSION_CHECK(9, 3, 0)
  // Also a workaround: VTK 9.1's UpdateShaders dereferences the null program that a compile
  // error leaves, and so does 9.2's (ParaView 5.11's VTK 9.2.20230111 library has no
  // "Could not set shader program" message). VTK 9.7's checks it ("if (newShader)", then
  // that message); which release between 9.2 and 9.7 added the check was not verified.
#endif
  auto* window = static_cast<vtkOpenGLRenderWindow*>(ren->GetRenderWindow());
  if (window->GetShaderCache()->ReadyShaderProgram(shaders))
  {
    return;
  }
  internals.FailedShaders.insert(internals.InjectedHash);
  internals.Injected[internals.CurrentHelper] = false;
  for (auto& stage : shaders)
  {
    stage.second->SetSource(""); // the superclass writes the stages it uses again
  }
  const std::string text = std::string("the shaders for technique ") +
    GetTechniqueAsString(internals.State.Technique) +
    " did not compile (VTK's shader log above shows their source, which begins with "
    "\"// vtkDetailMappingMapper technique: " +
    GetTechniqueAsString(internals.State.Technique) + "\"): rendering with None";
  if (internals.Warned.insert(text).second)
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
  const std::string key = this->Internals->ShaderKey();
  std::string& last = this->Internals->ShaderKeys[&cellBO];
  if (last != key)
  {
    last = key;
    rebuild = true;
  }
  return rebuild;
}

//------------------------------------------------------------------------------
// The detail enters VTK's shaders through the ReplaceShader* overrides below, one concern
// each, while the superclass runs them: the frame and the perturbed normal
// (ReplaceShaderNormal), the texture coordinates VTK's own textures read
// (ReplaceShaderTCoord), vertex displacement and the geometry shader's pass-through
// (ReplaceShaderPositionVC), and self-shadowing (ReplaceShaderLight). Here it is decided
// whether they do, and afterwards whether VTK's shaders had what the detail needs; where they
// did not, or where these sources failed to compile before, VTK's plain shaders are built
// instead.
void vtkDetailMappingMapper::ReplaceShaderValues(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act)
{
  vtkInternals& internals = *this->Internals;
  bool& injected = internals.Injected[internals.CurrentHelper];
  injected = false;
  internals.Detail = (internals.State.Technique != NONE || internals.State.VertexDisplacement) &&
    internals.IsSurface(internals.CurrentHelper);
  if (!internals.Detail)
  {
    this->Superclass::ReplaceShaderValues(shaders, ren, act);
    return;
  }
  vtkShader* geometry = shaders[vtkShader::Geometry];
  const std::string templates[3] = { shaders[vtkShader::Vertex]->GetSource(),
    geometry ? geometry->GetSource() : std::string(), shaders[vtkShader::Fragment]->GetSource() };
  internals.Geometry = !templates[1].empty();
  internals.OverrideTCoord = false;
  internals.Applied->Reset();
  internals.Failed->Reset();
  this->Superclass::ReplaceShaderValues(shaders, ren, act);

  const std::string vs = shaders[vtkShader::Vertex]->GetSource();
  const std::string gs = geometry ? geometry->GetSource() : std::string();
  const std::string fs = shaders[vtkShader::Fragment]->GetSource();
  // VTK lit the surface: a normal and a view-coordinate position in the fragment shader.
  // (VTK's shader cache renames the fragment stage's VSOutput varyings GSOutput where a
  // geometry shader feeds it; either name is VTK's.)
  const bool lit = (fs.find("vec3 normalVCVSOutput") != std::string::npos ||
                     fs.find("vec3 normalVCGSOutput") != std::string::npos) &&
    fs.find("vec4 vertexVC") != std::string::npos;
  // VTK passes a vertex normal on, which vertex displacement replaces.
  const bool displaceable = !internals.State.VertexDisplacement ||
    vs.find("normalVCVSOutput = normalMatrix * normalMC;") != std::string::npos;
  // A substitution that matched nothing has reported its error already.
  const bool substituted = internals.Failed->GetNumberOfValues() == 0;
  bool usable = substituted && lit && displaceable;
  if (substituted && !usable)
  {
    internals.WarnOnce(std::string(GetTechniqueAsString(internals.State.Technique)) +
      ": this actor's shaders have no lit surface normal to perturb (lighting off, or "
      "a representation without one): rendering it without detail");
  }
  if (usable)
  {
    internals.InjectedHash = std::hash<std::string>()(vs + gs + fs);
    usable = !internals.FailedShaders.count(internals.InjectedHash);
  }
  if (!usable)
  {
    // VTK's plain shaders, from the same templates.
    internals.Detail = false;
    shaders[vtkShader::Vertex]->SetSource(templates[0]);
    if (geometry)
    {
      geometry->SetSource(templates[1]);
    }
    shaders[vtkShader::Fragment]->SetSource(templates[2]);
    this->Superclass::ReplaceShaderValues(shaders, ren, act);
    return;
  }
  injected = true;
  internals.Detail = false;
}

//------------------------------------------------------------------------------
void vtkDetailMappingMapper::ReplaceShaderNormal(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act)
{
  vtkInternals& internals = *this->Internals;
  if (!internals.Detail)
  {
    this->Superclass::ReplaceShaderNormal(shaders, ren, act);
    return;
  }
  const char* concern = "Normal";
  std::string vs = shaders[vtkShader::Vertex]->GetSource();
  std::string gs = internals.Geometry ? shaders[vtkShader::Geometry]->GetSource() : "";
  std::string fs = shaders[vtkShader::Fragment]->GetSource();
  // Our tags go beside VTK's before VTK replaces them: the declarations before VTK's normal
  // declarations, the vertex stage's work after VTK's vertex normal, the derivatives after
  // VTK's uniform-flow code, and the detail after VTK's normal and before its lighting.
  const std::string dec = std::string(DecTag) + "\n//VTK::Normal::Dec";
  internals.Substitute(concern, "VS", vs, "//VTK::Normal::Dec", dec, false);
  internals.Substitute(concern, "VS", vs, "//VTK::Normal::Impl",
    std::string("//VTK::Normal::Impl\n  ") + ImplTag, false);
  internals.Substitute(concern, "FS", fs, "//VTK::Normal::Dec", dec, false);
  internals.Substitute(concern, "FS", fs, "//VTK::UniformFlow::Impl",
    std::string("//VTK::UniformFlow::Impl\n  ") + UniformFlowTag, false);
  std::string afterDetail = "//VTK::Light::Impl";
  if (internals.State.DepthCorrection)
  {
    // Depth peeling (vtkDualDepthPeelingPass) compares gl_FragDepth with its peels in
    // //VTK::DepthPeeling::PreColor, before VTK's normal: with depth correction it must
    // compare the corrected depth, so that tag moves after the detail.
    internals.Substitute(concern, "FS", fs, "//VTK::DepthPeeling::PreColor", "", false);
    afterDetail = "//VTK::DepthPeeling::PreColor\n  " + afterDetail;
  }
  internals.Substitute(
    concern, "FS", fs, "//VTK::Light::Impl", std::string(ImplTag) + "\n  " + afterDetail, false);
  if (internals.Geometry)
  {
    internals.Substitute(
      concern, "GS", gs, "//VTK::Normal::Dec", std::string("//VTK::Normal::Dec\n") + DecTag, false);
  }
  shaders[vtkShader::Vertex]->SetSource(vs);
  shaders[vtkShader::Fragment]->SetSource(fs);
  if (internals.Geometry)
  {
    shaders[vtkShader::Geometry]->SetSource(gs);
  }

  this->Superclass::ReplaceShaderNormal(shaders, ren, act);

  vs = shaders[vtkShader::Vertex]->GetSource();
  fs = shaders[vtkShader::Fragment]->GetSource();
  const vtkInternals::RenderState& s = internals.State;
  const std::string defines = internals.ShaderDefines();
  internals.SubstituteOwn(concern, "VS", vs, DecTag, defines + vtkDetailMappingDecVS);
  internals.SubstituteOwn(concern, "VS", vs, ImplTag,
    std::string(vtkDetailMappingImplVS) + (s.VertexDisplacement ? vtkDetailMappingDisplaceVS : ""));
  if (s.Technique != NONE)
  {
    const char* offset = s.Technique == PARALLAX || s.Technique == PARALLAX_OFFSET_LIMITED
      ? vtkDetailMappingParallaxFS
      : Marches(s.Technique) ? vtkDetailMappingRayMarchFS
                             : vtkDetailMappingNoOffsetFS;
    const char* normal =
      s.NormalChannels ? vtkDetailMappingMapNormalFS : vtkDetailMappingHeightNormalFS;
    // The interpolated normal exists only where VTK passes a normal varying on (not with
    // flat interpolation, where VTK derives the normal per fragment).
    std::string fsDefines = defines;
    const std::string interpolated = "#define DM_INTERPOLATED_NORMAL\n";
    if (fs.find("in vec3 normalVCVSOutput;") == std::string::npos &&
      fsDefines.find(interpolated) != std::string::npos)
    {
      fsDefines.erase(fsDefines.find(interpolated), interpolated.size());
    }
    internals.SubstituteOwn(concern, "FS", fs, DecTag,
      fsDefines + vtkDetailMappingDecFS + vtkDetailMappingFrameFS + offset + normal +
        (s.SelfShadowing ? vtkDetailMappingSelfShadowFS : ""));
    internals.SubstituteOwn(concern, "FS", fs, UniformFlowTag, vtkDetailMappingUniformFlowFS);
    internals.SubstituteOwn(concern, "FS", fs, ImplTag, vtkDetailMappingImplFS);
  }
  else
  {
    // Vertex displacement alone: nothing for the fragment stage to do.
    for (const char* tag : { DecTag, UniformFlowTag, ImplTag })
    {
      internals.SubstituteOwn(concern, "FS", fs, tag, "");
    }
  }
  if (internals.Geometry)
  {
    // A geometry shader (VTK's surface with edges) passes the varyings on; DM_GS_VERTEX is
    // the vertex being emitted, "i" in VTK's template as in VTK's own copies.
    gs = shaders[vtkShader::Geometry]->GetSource();
    internals.SubstituteOwn(
      concern, "GS", gs, DecTag, defines + "#define DM_GS_VERTEX i\n" + vtkDetailMappingDecGS);
    shaders[vtkShader::Geometry]->SetSource(gs);
  }
  shaders[vtkShader::Vertex]->SetSource(vs);
  shaders[vtkShader::Fragment]->SetSource(fs);
}

//------------------------------------------------------------------------------
void vtkDetailMappingMapper::ReplaceShaderTCoord(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act)
{
  vtkInternals& internals = *this->Internals;
  if (!internals.Detail || internals.State.Technique == NONE)
  {
    this->Superclass::ReplaceShaderTCoord(shaders, ren, act);
    return;
  }
  const char* concern = "TCoord";
  std::string fs = shaders[vtkShader::Fragment]->GetSource();
  internals.Substitute(concern, "FS", fs, "//VTK::TCoord::Dec",
    std::string("//VTK::TCoord::Dec\n") + TCoordDecTag, false);
  shaders[vtkShader::Fragment]->SetSource(fs);

  this->Superclass::ReplaceShaderTCoord(shaders, ren, act);

  // Where VTK reads textures of its own (it declares its texture coordinates only then),
  // they are read where the parallax techniques moved the surface: past VTK's declaration,
  // its name stands for a variable the detail sets (before the uniform-flow code, to the
  // mesh's coordinates; then to the detail-mapped ones). Colour coordinates of scalars
  // interpolated before mapping are left alone.
  fs = shaders[vtkShader::Fragment]->GetSource();
  internals.OverrideTCoord = (fs.find("in vec2 tcoordVCVSOutput;") != std::string::npos ||
                               fs.find("in vec2 tcoordVCGSOutput;") != std::string::npos) &&
    !(this->InterpolateScalarsBeforeMapping && this->ColorCoordinates);
  internals.SubstituteOwn(concern, "FS", fs, TCoordDecTag,
    internals.OverrideTCoord
      ? "// vtkDetailMappingMapper: VTK's textures read the detail-mapped coordinates\n"
        "vec2 dmTCoordVC;\n"
        "#define tcoordVCVSOutput dmTCoordVC\n"
        "#define tcoordVCGSOutput dmTCoordVC\n"
        "#define DM_OVERRIDE_TCOORD\n"
      : "");
  shaders[vtkShader::Fragment]->SetSource(fs);
}

//------------------------------------------------------------------------------
void vtkDetailMappingMapper::ReplaceShaderPositionVC(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act)
{
  vtkInternals& internals = *this->Internals;
  if (!internals.Detail || (!internals.State.VertexDisplacement && !internals.Geometry))
  {
    this->Superclass::ReplaceShaderPositionVC(shaders, ren, act);
    return;
  }
  const char* concern = "PositionVC";
  if (internals.State.VertexDisplacement)
  {
    // VTK's positions (view and clip coordinates) are projected from the displaced vertex.
    std::string vs = shaders[vtkShader::Vertex]->GetSource();
    internals.Substitute(concern, "VS", vs, "//VTK::PositionVC::Impl",
      "#define vertexMC dmVertexMC // vtkDetailMappingMapper: the displaced vertex\n"
      "  //VTK::PositionVC::Impl\n"
      "  #undef vertexMC\n",
      false);
    shaders[vtkShader::Vertex]->SetSource(vs);
  }
  if (internals.Geometry)
  {
    // The geometry shader copies the detail varyings of each vertex it emits, beside
    // VTK's copy of its position.
    std::string gs = shaders[vtkShader::Geometry]->GetSource();
    internals.Substitute(concern, "GS", gs, "//VTK::PositionVC::Impl",
      std::string("//VTK::PositionVC::Impl\n") + vtkDetailMappingImplGS, false);
    shaders[vtkShader::Geometry]->SetSource(gs);
  }
  this->Superclass::ReplaceShaderPositionVC(shaders, ren, act);
}

//------------------------------------------------------------------------------
void vtkDetailMappingMapper::ReplaceShaderLight(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act)
{
  this->Superclass::ReplaceShaderLight(shaders, ren, act);
  vtkInternals& internals = *this->Internals;
  if (!internals.Detail || !internals.State.SelfShadowing)
  {
    return;
  }
  // Self-shadowing scales each light's term in the lighting code VTK just wrote, with the
  // light complexity and count VTK wrote it for. No light (or a lighting-map pass, which
  // writes no light terms): nothing to shadow.
  const auto& info = this->PrimitiveInfo[this->LastBoundBO];
  const int count = info.LastLightCount;
  int complexity = static_cast<int>(info.LastLightComplexity);
  const bool pbr = act->GetProperty()->GetInterpolation() == VTK_PBR;
  if (!pbr && count == 0)
  {
    complexity = 0;
  }
  vtkInformation* keys = act->GetPropertyKeys();
  if (complexity == 0 ||
    (keys &&
      (keys->Has(vtkLightingMapPass::RENDER_NORMALS()) ||
        keys->Has(vtkLightingMapPass::RENDER_LUMINANCE()))))
  {
    return;
  }
  const char* concern = "Light";
  std::string fs = shaders[vtkShader::Fragment]->GetSource();
  if (pbr)
  {
    // Each light's radiance, which scales its diffuse and its specular term alike; L, the
    // unit vector to light i, is set just before, except for the headlight, where L = V.
    // The same text in VTK 9.1 and 9.7 ("radiance = lightColor<i>;", or in 9.1
    // "radiance = lightColor<i> * attenuation;" for positional lights).
    const std::string toLight = complexity == 1 ? "V" : "L";
    for (int i = 0; i < count; ++i)
    {
      const std::string light = "lightColor" + std::to_string(i);
      internals.Substitute(concern, "FS", fs, "radiance = " + light,
        "radiance = dmSelfShadow(" + toLight + ") * " + light, false);
    }
  }
  else if (complexity == 1)
  {
    // The headlight's diffuse term, the one line of VTK's Phong code whose text changed.
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 2, 0)
    // Written for VTK 9.7 (read in its source); VTK 9.2 has it too (ParaView 5.11's
    // VTK 9.2.20230111 library holds "float df = max(0.000001, normalVCVSOutput.z);"), so
    // the line changed between 9.1 and 9.2. Where this is wrong the substitution reports
    // the error.
    const std::string headlight = "df = max(0.000001, normalVCVSOutput.z);";
    const std::string shadowed =
      "df = dmSelfShadow(vec3(0.0, 0.0, 1.0)) * max(0.000001, normalVCVSOutput.z);";
#else
    // VTK 9.1.
    const std::string headlight = "df = max(0.0,normalVCVSOutput.z);";
    const std::string shadowed =
      "df = dmSelfShadow(vec3(0.0, 0.0, 1.0)) * max(0.0, normalVCVSOutput.z);";
#endif
    internals.Substitute(concern, "FS", fs, headlight, shadowed, false);
  }
  else if (complexity == 2)
  {
    // Each directional light's diffuse term, the same in VTK 9.1 and 9.7.
    for (int i = 0; i < count; ++i)
    {
      const std::string direction = "lightDirectionVC" + std::to_string(i);
      internals.Substitute(concern, "FS", fs,
        "df = max(0.0, dot(normalVCVSOutput, -" + direction + "));",
        "df = dmSelfShadow(-" + direction + ") * max(0.0, dot(normalVCVSOutput, -" + direction +
          "));",
        false);
    }
  }
  else
  {
    // The positional lights' diffuse term, one per light, the same in VTK 9.1 and 9.7.
    internals.Substitute(concern, "FS", fs,
      "df = max(0.0,attenuation*dot(normalVCVSOutput, -vertLightDirectionVC));",
      "df = dmSelfShadow(-vertLightDirectionVC) * "
      "max(0.0, attenuation*dot(normalVCVSOutput, -vertLightDirectionVC));");
  }
  shaders[vtkShader::Fragment]->SetSource(fs);
}

//------------------------------------------------------------------------------
void vtkDetailMappingMapper::SetMapperShaderParameters(
  vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act)
{
  this->Superclass::SetMapperShaderParameters(cellBO, ren, act);
  vtkInternals& internals = *this->Internals;
  if (internals.IsSurface(&cellBO))
  {
    this->RenderedTechnique = internals.Injected[&cellBO] ? internals.State.Technique : NONE;
  }
  if (!internals.Injected[&cellBO])
  {
    return;
  }
  vtkShaderProgram* program = cellBO.Program;
  const vtkInternals::RenderState& s = internals.State;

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
  program->SetUniformf(
    "dmNormalScale", static_cast<float>(std::cbrt(std::abs(vtkMath::Determinant3x3(normals)))));
  ToColumnMajor(wcvc, uniform);
  program->SetUniformMatrix3x3("dmWCVCMatrix", uniform);
  program->SetUniformi("dmCameraParallel", camera->GetParallelProjection());

  if (s.HeightMap)
  {
    vtkTextureObject* height = internals.HeightTexture.Texture;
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
    const float range[2] = { static_cast<float>(internals.HeightTexture.Range[0]),
      static_cast<float>(internals.HeightTexture.Range[1]) };
    program->SetUniform2f("dmHeightRange", range);
    const float decode[2] = { static_cast<float>(internals.HeightTexture.Decode[0]),
      static_cast<float>(internals.HeightTexture.Decode[1]) };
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
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 4, 0)
  if (s.Tessellation)
  {
    int size[2];
    int origin[2];
    ren->GetTiledSizeAndOrigin(&size[0], &size[1], &origin[0], &origin[1]);
    const float viewport[2] = { static_cast<float>(size[0]), static_cast<float>(size[1]) };
    program->SetUniform2f("dmViewportSize", viewport);
    program->SetUniformf("dmTessellationEdgeLength", static_cast<float>(s.TessellationEdgeLength));
    // The context's limits, asked once per context.
    auto* window = static_cast<vtkOpenGLRenderWindow*>(ren->GetRenderWindow());
    if (internals.TessellationLimitsContext != window)
    {
      internals.TessellationLimitsContext = window;
      GLint level = 64; // the least OpenGL allows
      glGetIntegerv(GL_MAX_TESS_GEN_LEVEL, &level);
      internals.MaxTessellationLevel = level;
      // A workaround for Mesa's software rasterizers (seen with llvmpipe, Mesa 22.3.6): a
      // draw whose patches generate more than about 80,000 triangles loses some of them (20
      // patches at level 64 drew whole, 24 did not). There the patches go in draws of at
      // most 40,000 triangles' worth at the largest level, half what was seen to work.
      const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
      const bool software =
        renderer && (std::strstr(renderer, "llvmpipe") || std::strstr(renderer, "softpipe"));
      internals.PatchesPerDraw = software ? std::max(1, 40000 / ((level + 1) * (level + 1))) : 0;
    }
    program->SetUniformf(
      "dmMaxTessellationLevel", static_cast<float>(internals.MaxTessellationLevel));
    const double* range = internals.HeightTexture.Range;
    const double bound = std::abs(this->HeightScale) *
      std::max(std::abs(range[0] - this->MidLevel), std::abs(range[1] - this->MidLevel));
    program->SetUniformf("dmDisplacementBound", static_cast<float>(bound));
  }
#endif
  if (s.NormalChannels)
  {
    program->SetUniformi("dmNormalTex", internals.NormalTexture.Texture->GetTextureUnit());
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
  vtkInternals& internals = *this->Internals;
  for (vtkInternals::MapTexture* map : { &internals.HeightTexture, &internals.NormalTexture })
  {
    if (map->Texture)
    {
      map->Texture->ReleaseGraphicsResources(window);
    }
    map->Source = nullptr;
  }
  internals.ShaderKeys.clear();
  internals.Injected.clear();
  internals.TessellationLimitsContext = nullptr;
  this->Superclass::ReleaseGraphicsResources(window);
}

//------------------------------------------------------------------------------
void vtkDetailMappingMapper::ShallowCopy(vtkAbstractMapper* mapper)
{
  this->Superclass::ShallowCopy(mapper);
  auto* other = vtkDetailMappingMapper::SafeDownCast(mapper);
  if (!other)
  {
    return;
  }
  this->SetTechnique(other->Technique);
  this->SetHeightMap(other->HeightMap);
  this->SetNormalMap(other->NormalMap);
  this->SetHeightComponent(other->HeightComponent);
  this->SetWrap(other->Wrap);
  this->SetNormalSpace(other->NormalSpace);
  this->SetGreenConvention(other->GreenConvention);
  this->SetHeightScale(other->HeightScale);
  this->SetMidLevel(other->MidLevel);
  this->SetMinSteps(other->MinSteps);
  this->SetMaxSteps(other->MaxSteps);
  this->SetRefinementSteps(other->RefinementSteps);
  this->SetSelfShadowing(other->SelfShadowing);
  this->SetDepthCorrection(other->DepthCorrection);
  this->SetVertexDisplacement(other->VertexDisplacement);
  this->SetTessellationEdgeLength(other->TessellationEdgeLength);
  this->SetClipToTextureBounds(other->ClipToTextureBounds);
  this->SetTangentsArrayName(other->TangentsArrayName);
  this->SetDPduArrayName(other->DPduArrayName);
  this->SetDPdvArrayName(other->DPdvArrayName);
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
  os << indent << "TessellationEdgeLength: " << this->TessellationEdgeLength << "\n";
  os << indent << "ClipToTextureBounds: " << this->ClipToTextureBounds << "\n";
  os << indent
     << "TangentsArrayName: " << (this->TangentsArrayName ? this->TangentsArrayName : "(none)")
     << "\n";
  os << indent << "DPduArrayName: " << (this->DPduArrayName ? this->DPduArrayName : "(none)")
     << "\n";
  os << indent << "DPdvArrayName: " << (this->DPdvArrayName ? this->DPdvArrayName : "(none)")
     << "\n";
}
