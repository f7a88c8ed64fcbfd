// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDetailMappingMapper
 * @brief   poly-data mapper that renders meso-scale surface detail: bump, normal,
 *          parallax, steep-parallax, relief and parallax-occlusion mapping
 *
 * vtkDetailMappingMapper is a vtkOpenGLPolyDataMapper that injects detail mapping into
 * VTK's own shaders, so VTK's Phong and PBR lighting, scalar colouring, actor and albedo
 * textures (read where the parallax techniques move the surface) and picking keep working.
 * The techniques:
 *
 * - NONE: VTK's plain shading.
 * - BUMP: Blinn 1978, the normal from four finite-difference height lookups,
 *   N' = N + b_u T + b_v B.
 * - NORMAL_MAP: a normal map in tangent space (decoded in the MikkTSpace frame of
 *   Mikkelsen 2008, handedness honoured), object space or world space.
 * - PARALLAX: Kaneko et al. 2001, T_p = T + h v_xy / v_z.
 * - PARALLAX_OFFSET_LIMITED: Welsh 2004, p_adj = p + h v_xy.
 * - STEEP_PARALLAX: McGuire & McGuire 2005, a linear march through MaxSteps fixed layers.
 * - RELIEF: Policarpo et al. 2005, the same linear search, then RefinementSteps of binary
 *   search.
 * - PARALLAX_OCCLUSION: a linear march of MinSteps (head-on) to MaxSteps (grazing) steps,
 *   then the intersection of the ray with the segment between the bracketing samples
 *   (Tatarchuk 2006).
 * - TESSELLATION (VTK 9.4 and later, an OpenGL context with tessellation shaders): the
 *   triangles are drawn as patches and subdivided on the GPU, each edge into segments of
 *   about TessellationEdgeLength pixels, and every generated vertex is displaced as
 *   vtkWarpByHeightMap would displace it, so the outline moves too. The fragment stage shades
 *   with the normal map where one is set, else with the height map's finite differences (as
 *   BUMP), both decoded in the undisplaced surface's frame. Needs normals, dP/du and dP/dv.
 *   Elsewhere it falls back, with a warning, to PARALLAX_OCCLUSION with DepthCorrection.
 *
 * The parallax techniques shade with the normal map where one is set, else with the height
 * map's finite differences. The surface they imitate is the one vtkWarpByHeightMap builds:
 * d = HeightScale * (h - MidLevel) along the normal, in the mesh's units. Marches turn
 * heights into texture-space steps through the unnormalized dP/du and dP/dv point arrays
 * ("dPdu", "dPdv") where the mesh has them, else through screen-space derivatives. The
 * actor's scale applies to the heights as to the mesh (its mean scale where it is not
 * uniform).
 *
 * Inputs the techniques need: texture coordinates; 4-component MikkTSpace tangents (a point
 * array, "MikkTSpaceTangents" by default, as vtkTangentFrames writes it: xyz unit tangent,
 * w = +-1, bitangent = w cross(N, T)) for tangent-space work; a height map (the channel
 * HeightComponent, uploaded as 32-bit float; 8- and 16-bit integer maps are normalized to
 * [0, 1]) and/or a normal map (2, 3 or 4 channels, linear, c = 0.5 n + 0.5). Where the
 * OpenGL context lacks what that needs, the mapper says so and does what it still can (see
 * IsContextFeatureSupported()). Both maps are sampled with mipmaps and the Wrap mode
 * (repeat by default), and neither enters VTK's colour-texture path. Where an input is
 * missing or wrong the mapper warns once and renders the best technique still possible (see
 * GetRenderedTechnique()); without tangents it builds frames from screen-space derivatives.
 *
 * The detail enters VTK's shaders through the superclass's own hooks, each calling it: the
 * frame and the perturbed normal in ReplaceShaderNormal, the texture coordinates VTK's
 * textures read in ReplaceShaderTCoord, vertex displacement in ReplaceShaderPositionVC and
 * self-shadowing in ReplaceShaderLight, by substitution at VTK's //VTK:: tags.
 * GetAppliedSubstitutions() lists what the last build substituted; one that matches nothing
 * is an error, and the actor is then drawn with VTK's plain shaders. For TESSELLATION the
 * mapper also overrides UpdateShaders, to give the shader build the two tessellation stages
 * (made from the vertex shader VTK wrote, which runs in the evaluation stage), and
 * RenderPieceDraw, to draw the triangles as GL_PATCHES: VTK 9.7's poly-data mapper does
 * neither.
 */
#ifndef vtkDetailMappingMapper_h
#define vtkDetailMappingMapper_h

#include "DetailMappingRenderingModule.h" // For export macro
#include "vtkHeightFieldSampler.h"        // For the wrap modes
#include "vtkOpenGLPolyDataMapper.h"

class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkStringArray;

class DETAILMAPPINGRENDERING_EXPORT vtkDetailMappingMapper : public vtkOpenGLPolyDataMapper
{
public:
  static vtkDetailMappingMapper* New();
  vtkTypeMacro(vtkDetailMappingMapper, vtkOpenGLPolyDataMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Techniques
  {
    NONE = 0,
    BUMP,
    NORMAL_MAP,
    PARALLAX,
    PARALLAX_OFFSET_LIMITED,
    STEEP_PARALLAX,
    RELIEF,
    PARALLAX_OCCLUSION,
    TESSELLATION,
    NUMBER_OF_TECHNIQUES
  };

  enum NormalSpaces
  {
    TANGENT_SPACE = 0,
    OBJECT_SPACE,
    WORLD_SPACE
  };

  enum GreenConventions
  {
    OPENGL = 0, // green is +Y (bitangent)
    DIRECTX     // green is -Y
  };

  /**
   * What the mapper needs of the OpenGL context beyond what VTK itself needs (see
   * IsContextFeatureSupported()).
   */
  enum ContextFeatures
  {
    FLOAT_TEXTURES = 0,         // 32-bit float textures (R32F, RG32F, RGB32F)
    NORMALIZED_16_BIT_TEXTURES, // 16-bit normalized integer textures (R16, RG16, RGB16)
    VERTEX_TEXTURE_FETCH,       // texture lookups in the vertex shader
    TESSELLATION_SHADERS        // tessellation control and evaluation stages (VTK >= 9.4)
  };

  ///@{
  /**
   * The technique. Default NONE.
   */
  vtkSetClampMacro(Technique, int, NONE, TESSELLATION);
  vtkGetMacro(Technique, int);
  void SetTechniqueToNone() { this->SetTechnique(NONE); }
  void SetTechniqueToBump() { this->SetTechnique(BUMP); }
  void SetTechniqueToNormalMap() { this->SetTechnique(NORMAL_MAP); }
  void SetTechniqueToParallax() { this->SetTechnique(PARALLAX); }
  void SetTechniqueToParallaxOffsetLimited() { this->SetTechnique(PARALLAX_OFFSET_LIMITED); }
  void SetTechniqueToSteepParallax() { this->SetTechnique(STEEP_PARALLAX); }
  void SetTechniqueToRelief() { this->SetTechnique(RELIEF); }
  void SetTechniqueToParallaxOcclusion() { this->SetTechnique(PARALLAX_OCCLUSION); }
  void SetTechniqueToTessellation() { this->SetTechnique(TESSELLATION); }
  ///@}

  /**
   * The name of a technique ("None", "Bump", "NormalMap", "Parallax",
   * "ParallaxOffsetLimited", "SteepParallax", "Relief", "ParallaxOcclusion",
   * "Tessellation").
   */
  static const char* GetTechniqueAsString(int technique);

  /**
   * The technique the last render used, after the fallbacks for missing inputs.
   */
  vtkGetMacro(RenderedTechnique, int);

  ///@{
  /**
   * The height map: float, or 8-/16-bit integers read as [0, 1]; HeightComponent picks
   * the channel of a map with several.
   */
  virtual void SetHeightMap(vtkImageData* image);
  vtkGetObjectMacro(HeightMap, vtkImageData);
  ///@}

  ///@{
  /**
   * The channel of the height map that holds the heights (default 0), as in
   * vtkWarpByHeightMap.
   */
  vtkSetClampMacro(HeightComponent, int, 0, VTK_INT_MAX);
  vtkGetMacro(HeightComponent, int);
  ///@}

  ///@{
  /**
   * How the height and normal maps wrap outside [0, 1]: vtkHeightFieldSampler's REPEAT
   * (the default), CLAMP or MIRROR, as in vtkWarpByHeightMap.
   */
  vtkSetClampMacro(Wrap, int, vtkHeightFieldSampler::REPEAT, vtkHeightFieldSampler::MIRROR);
  vtkGetMacro(Wrap, int);
  void SetWrapToRepeat() { this->SetWrap(vtkHeightFieldSampler::REPEAT); }
  void SetWrapToClamp() { this->SetWrap(vtkHeightFieldSampler::CLAMP); }
  void SetWrapToMirror() { this->SetWrap(vtkHeightFieldSampler::MIRROR); }
  ///@}

  ///@{
  /**
   * The normal map: 2 (z reconstructed), 3 or 4 (alpha ignored) linear channels.
   */
  virtual void SetNormalMap(vtkImageData* image);
  vtkGetObjectMacro(NormalMap, vtkImageData);
  ///@}

  ///@{
  /**
   * The space the normal map's normals are in. Default TANGENT_SPACE.
   */
  vtkSetClampMacro(NormalSpace, int, TANGENT_SPACE, WORLD_SPACE);
  vtkGetMacro(NormalSpace, int);
  void SetNormalSpaceToTangent() { this->SetNormalSpace(TANGENT_SPACE); }
  void SetNormalSpaceToObject() { this->SetNormalSpace(OBJECT_SPACE); }
  void SetNormalSpaceToWorld() { this->SetNormalSpace(WORLD_SPACE); }
  ///@}

  ///@{
  /**
   * The green-channel convention of a tangent-space normal map. Default OPENGL.
   */
  vtkSetClampMacro(GreenConvention, int, OPENGL, DIRECTX);
  vtkGetMacro(GreenConvention, int);
  void SetGreenConventionToOpenGL() { this->SetGreenConvention(OPENGL); }
  void SetGreenConventionToDirectX() { this->SetGreenConvention(DIRECTX); }
  ///@}

  ///@{
  /**
   * The displacement d = HeightScale * (h - MidLevel) along the normal, in the mesh's units,
   * as in vtkWarpByHeightMap. Defaults 1 and 0.
   */
  vtkSetMacro(HeightScale, double);
  vtkGetMacro(HeightScale, double);
  vtkSetMacro(MidLevel, double);
  vtkGetMacro(MidLevel, double);
  ///@}

  ///@{
  /**
   * Steps of the ray marches. MinSteps and MaxSteps bound parallax-occlusion mapping's
   * view-dependent count; steep parallax and relief mapping march MaxSteps fixed layers;
   * relief mapping then refines with RefinementSteps binary-search steps. Defaults 8, 32, 6.
   * Out-of-range values are clamped at render time, with a warning.
   */
  vtkSetMacro(MinSteps, int);
  vtkGetMacro(MinSteps, int);
  vtkSetMacro(MaxSteps, int);
  vtkGetMacro(MaxSteps, int);
  vtkSetMacro(RefinementSteps, int);
  vtkGetMacro(RefinementSteps, int);
  ///@}

  ///@{
  /**
   * Soft self-shadowing: each light of VTK's Phong, Gouraud, flat or PBR lighting is
   * darkened where the relief rises between the visible point and the light (a march of
   * MinSteps to MaxSteps steps); under PBR the shadow scales the light's radiance, so its
   * diffuse and specular terms alike. Needs a height map. Default off.
   */
  vtkSetMacro(SelfShadowing, bool);
  vtkGetMacro(SelfShadowing, bool);
  vtkBooleanMacro(SelfShadowing, bool);
  ///@}

  ///@{
  /**
   * TESSELLATION's target length, in pixels, of the segments each triangle edge is divided
   * into on screen (default 8). An edge's level is its on-screen length over this, from 1 up
   * to the context's largest tessellation level; it depends on the edge's two end points
   * only, so the two triangles that share an edge divide it alike and the displaced surface
   * has no cracks. Triangles whose displaced extent lies wholly outside the view are not
   * subdivided. A value that is not a positive number is replaced at render time, with a
   * warning: 0 or less by 1, NaN by 8.
   */
  vtkSetMacro(TessellationEdgeLength, double);
  vtkGetMacro(TessellationEdgeLength, double);
  ///@}

  ///@{
  /**
   * For a texture that does not repeat (a terrain tile, a decal, a single quad): PARALLAX,
   * PARALLAX_OFFSET_LIMITED, STEEP_PARALLAX, RELIEF and PARALLAX_OCCLUSION discard a
   * fragment whose view ray leaves the [0, 1] x [0, 1] texture domain before it meets the
   * relief, so that the far edges of a displaced tile recede as real geometry would. It cannot
   * move the near edges outwards, nor the outline of a closed curved mesh: only TESSELLATION
   * (or vtkWarpByHeightMap) moves those. Default off.
   */
  vtkSetMacro(ClipToTextureBounds, bool);
  vtkGetMacro(ClipToTextureBounds, bool);
  vtkBooleanMacro(ClipToTextureBounds, bool);
  ///@}

  ///@{
  /**
   * Displacement in the vertex shader: each vertex moves by
   * HeightScale * (h - MidLevel) along its normal (a vertex texture fetch of the height
   * map), and its normal becomes the displaced surface's, from finite differences of the
   * height and the dP/du, dP/dv point arrays. Works alone (Technique NONE) or under BUMP or
   * NORMAL_MAP for the detail finer than the mesh: their normal is the whole relief's, so it
   * is decoded in the undisplaced surface's frame, not on top of the displaced normal. The
   * parallax techniques and TESSELLATION would displace twice and turn it off, and
   * DepthCorrection is off under it (the depth is the displaced surface's already). Needs
   * normals, dP/du, dP/dv and a height map. Default off.
   */
  vtkSetMacro(VertexDisplacement, bool);
  vtkGetMacro(VertexDisplacement, bool);
  vtkBooleanMacro(VertexDisplacement, bool);
  ///@}

  ///@{
  /**
   * Write gl_FragDepth at the visible point of the relief rather than at the polygon, so
   * that geometry crossing the relief is hidden where it should be, opaque or translucent
   * (depth peeling compares the corrected depth). Needs a height map. Default off.
   */
  vtkSetMacro(DepthCorrection, bool);
  vtkGetMacro(DepthCorrection, bool);
  vtkBooleanMacro(DepthCorrection, bool);
  ///@}

  /**
   * The most steps a march may take; larger MaxSteps are clamped to it.
   */
  static int GetMaximumStepsLimit();

  ///@{
  /**
   * The 4-component point array of MikkTSpace tangents. Default "MikkTSpaceTangents".
   */
  vtkSetStringMacro(TangentsArrayName);
  vtkGetStringMacro(TangentsArrayName);
  ///@}

  ///@{
  /**
   * The 3-component point arrays of unnormalized dP/du and dP/dv, used when present.
   * Defaults "dPdu" and "dPdv".
   */
  vtkSetStringMacro(DPduArrayName);
  vtkGetStringMacro(DPduArrayName);
  vtkSetStringMacro(DPdvArrayName);
  vtkGetStringMacro(DPdvArrayName);
  ///@}

  ///@{
  /**
   * The shader substitutions the last build of the surface's detail shaders made, one entry
   * each, "<concern>: <stage> <what>" (concern: Normal, TCoord, PositionVC or Light, the
   * vtkOpenGLPolyDataMapper::ReplaceShader* override that made it), and those of them that
   * matched nothing in VTK's shader text (each also reported with vtkErrorMacro). Empty until
   * a technique or VertexDisplacement has been rendered.
   */
  vtkStringArray* GetAppliedSubstitutions();
  vtkStringArray* GetFailedSubstitutions();
  ///@}

  /**
   * Copy the superclass's settings and, from another vtkDetailMappingMapper, every detail
   * setting above (the maps by reference), so that one mapper can serve as the template of
   * others, as a composite mapper's per-block mappers do.
   */
  void ShallowCopy(vtkAbstractMapper* mapper) override;

  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  vtkDetailMappingMapper();
  ~vtkDetailMappingMapper() override;

  void RenderPieceStart(vtkRenderer* ren, vtkActor* act) override;
  void RenderPieceFinish(vtkRenderer* ren, vtkActor* act) override;
  void BuildBufferObjects(vtkRenderer* ren, vtkActor* act) override;
  bool GetNeedToRebuildBufferObjects(vtkRenderer* ren, vtkActor* act) override;
  void UpdateShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override;
  bool GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override;
  void BuildShaders(
    std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act) override;
  void ReplaceShaderValues(
    std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act) override;
  void ReplaceShaderNormal(
    std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act) override;
  void ReplaceShaderTCoord(
    std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act) override;
  void ReplaceShaderPositionVC(
    std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act) override;
  void ReplaceShaderLight(
    std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act) override;
  void SetMapperShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override;
  void RenderPieceDraw(vtkRenderer* ren, vtkActor* act) override;

  /**
   * Whether the OpenGL context of `window` (current) supports `feature`, a
   * ContextFeatures. The mapper asks before it uploads its maps and before it displaces
   * vertices; where the answer is no it warns once and renders the best it still can. Without
   * FLOAT_TEXTURES the maps go up as 16-bit integers (the heights spread over their range);
   * without NORMALIZED_16_BIT_TEXTURES as well, the height map cannot keep its precision, so
   * the techniques that need it fall back (to NORMAL_MAP where a normal map is set, which
   * then goes up in 8 bits); without VERTEX_TEXTURE_FETCH, VertexDisplacement is off;
   * without TESSELLATION_SHADERS (always so before VTK 9.4), TESSELLATION falls back.
   */
  virtual bool IsContextFeatureSupported(vtkOpenGLRenderWindow* window, int feature);

  int Technique = NONE;
  int RenderedTechnique = NONE;
  vtkImageData* HeightMap = nullptr;
  vtkImageData* NormalMap = nullptr;
  int HeightComponent = 0;
  int Wrap = vtkHeightFieldSampler::REPEAT;
  int NormalSpace = TANGENT_SPACE;
  int GreenConvention = OPENGL;
  double HeightScale = 1.0;
  double MidLevel = 0.0;
  int MinSteps = 8;
  int MaxSteps = 32;
  int RefinementSteps = 6;
  bool SelfShadowing = false;
  bool DepthCorrection = false;
  bool VertexDisplacement = false;
  double TessellationEdgeLength = 8.0;
  bool ClipToTextureBounds = false;
  char* TangentsArrayName = nullptr;
  char* DPduArrayName = nullptr;
  char* DPdvArrayName = nullptr;

private:
  vtkDetailMappingMapper(const vtkDetailMappingMapper&) = delete;
  void operator=(const vtkDetailMappingMapper&) = delete;

  class vtkInternals;
  vtkInternals* Internals;
};

#endif
