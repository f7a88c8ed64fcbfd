// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkNormalMapBaker
 * @brief   bake a high-poly mesh's normals and heights into maps for a low-poly mesh
 *
 * vtkNormalMapBaker makes the maps with which a simplified mesh looks like the detailed
 * one it came from: normal maps for normal mapping and height maps for bump (Blinn 1978),
 * parallax (Kaneko et al. 2001) and relief mapping (Policarpo et al. 2005), baked by casting
 * rays from the low-poly onto the high-poly, and encoded in MikkTSpace frames (Mikkelsen
 * 2008) so that other tools decode them exactly. Port 0 takes the low-poly
 * mesh: triangles (polygons and strips are triangulated) with 2-component texture
 * coordinates, point normals and 4-component MikkTSpace tangents from vtkTangentFrames
 * (computed, with a warning, when missing). Port 1 takes the high-poly mesh; its point
 * normals are used (computed, with a warning, when missing).
 *
 * The low-poly triangles are rasterized in texture space: every texel of the
 * Resolution[0] x Resolution[1] output has SamplesPerTexel x SamplesPerTexel stratified
 * samples, and each sample inside a triangle gets that triangle's interpolated position,
 * normal and tangent. From there a ray is cast both ways along the normal, at most
 * MaxRayDistance each way, and the nearest hit on the high-poly mesh gives
 *  - the high-poly's interpolated normal, encoded in the low-poly's MikkTSpace frame at
 *    the sample: the exact inverse of the standard per-pixel decoding
 *    n = normalize(t.x vT + t.y vB + t.z vN), vB = w cross(vN, vT), with the
 *    barycentrically interpolated, unnormalized vN and vT (detailmapping::MikkTSpaceFrame,
 *    which vtkDetailMappingMapper's GLSL mirrors), so that Blender, Substance, xNormal and
 *    glTF viewers decode the map exactly, and ours decodes theirs; or, with
 *    SetNormalSpaceToObject(), as it is (unchanged);
 *  - the signed distance from the low-poly surface to the hit along the normal.
 * The output's point data hold "Normals" (3-component float unit vectors, the active
 * scalars), "Height" (float, the mean signed distance over the texel's hits: with the
 * mapper's MidLevel 0 and HeightScale 1, or after rescaling, it displaces the low-poly onto
 * the high-poly) and "Coverage" (float, the fraction of the texel's samples whose ray hit).
 * Texels that no sample hit hold (0, 0, 1) (tangent space) or the low-poly normal (object
 * space), height 0 and coverage 0, except that Padding texels around every covered region
 * are filled from their neighbours, so that bilinear filtering and mipmaps don't bleed
 * background into the seams.
 *
 * Before it allocates anything, the baker estimates the memory the bake needs from the
 * resolution, the samples per texel, the outputs asked for and the meshes' sizes
 * (GetEstimatedMemory) and refuses a bake whose estimate exceeds MaximumMemory, with the
 * estimate in the error. An allocation that fails all the same is an error too, with an
 * empty output.
 *
 * Rays are cast with Embree (the default) or with VTK's vtkStaticCellLocator
 * (SetRayEngineToCellLocator, much slower, kept for comparison and for builds without
 * Embree). The work is threaded with vtkSMPTools over rows of texels, with progress
 * events and abort checks. Samples that two low-poly triangles both cover (overlapping
 * UVs) are baked from the last one and counted (GetNumberOfContestedTexels, with a warning).
 *
 * Asked for a piece of the maps (streaming, a distributed run), the baker asks for both
 * meshes whole, as one piece, bakes the whole maps and gives that piece of them: every rank
 * bakes all of it (the meshes come whole from readers and sources, not from filters that
 * partition them).
 */
#ifndef vtkNormalMapBaker_h
#define vtkNormalMapBaker_h

#include "DetailMappingFiltersModule.h" // For export macro
#include "vtkImageAlgorithm.h"

class vtkPolyData;

class DETAILMAPPINGFILTERS_EXPORT vtkNormalMapBaker : public vtkImageAlgorithm
{
public:
  static vtkNormalMapBaker* New();
  vtkTypeMacro(vtkNormalMapBaker, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum NormalSpaces
  {
    TANGENT_SPACE = 0,
    OBJECT_SPACE = 1
  };
  enum RayEngines
  {
    EMBREE = 0,
    CELL_LOCATOR = 1
  };

  ///@{
  /**
   * The low-poly mesh (port 0) and the high-poly mesh (port 1).
   */
  void SetLowPolyConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(0, output); }
  void SetHighPolyConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetLowPolyData(vtkDataObject* data) { this->SetInputData(0, data); }
  void SetHighPolyData(vtkDataObject* data) { this->SetInputData(1, data); }
  ///@}

  ///@{
  /**
   * The size of the maps in texels (default 512 x 512); 1 to 16384 each way.
   */
  vtkSetVector2Macro(Resolution, int);
  vtkGetVector2Macro(Resolution, int);
  ///@}

  ///@{
  /**
   * The space the normals are stored in: TANGENT_SPACE (the default) or OBJECT_SPACE.
   */
  vtkSetClampMacro(NormalSpace, int, TANGENT_SPACE, OBJECT_SPACE);
  vtkGetMacro(NormalSpace, int);
  void SetNormalSpaceToTangent() { this->SetNormalSpace(TANGENT_SPACE); }
  void SetNormalSpaceToObject() { this->SetNormalSpace(OBJECT_SPACE); }
  ///@}

  ///@{
  /**
   * How far each way along the low-poly normal a ray looks for the high-poly mesh, in the
   * meshes' units (default 0.1). Must be positive.
   */
  vtkSetMacro(MaxRayDistance, double);
  vtkGetMacro(MaxRayDistance, double);
  ///@}

  ///@{
  /**
   * Supersampling: SamplesPerTexel x SamplesPerTexel samples in each texel (default 1,
   * at most 16).
   */
  vtkSetClampMacro(SamplesPerTexel, int, 1, 16);
  vtkGetMacro(SamplesPerTexel, int);
  ///@}

  ///@{
  /**
   * How many texels around the covered regions are filled from their neighbours
   * (default 4).
   */
  vtkSetClampMacro(Padding, int, 0, 1024);
  vtkGetMacro(Padding, int);
  ///@}

  ///@{
  /**
   * The ray caster: EMBREE (the default) or CELL_LOCATOR (vtkStaticCellLocator).
   */
  vtkSetClampMacro(RayEngine, int, EMBREE, CELL_LOCATOR);
  vtkGetMacro(RayEngine, int);
  void SetRayEngineToEmbree() { this->SetRayEngine(EMBREE); }
  void SetRayEngineToCellLocator() { this->SetRayEngine(CELL_LOCATOR); }
  ///@}

  ///@{
  /**
   * Also output the low-poly frame each texel was baked in (default off): "FrameNormals"
   * (3 components, the interpolated, unnormalized vertex normal vN) and "FrameTangents"
   * (4 components, the interpolated, unnormalized tangent xyz vT and MikkTSpace w = +-1 in
   * the fourth), the mean over the texel's samples. They are NOT unit vectors:
   * detailmapping::MikkTSpaceFrame(FrameNormals, FrameTangents).Decode(t) decodes a
   * tangent-space bake on the CPU exactly as the renderer does (up to the averaging of
   * supersamples). Zero where no low-poly triangle covers the texel.
   */
  vtkSetMacro(OutputTangentFrames, bool);
  vtkGetMacro(OutputTangentFrames, bool);
  vtkBooleanMacro(OutputTangentFrames, bool);
  ///@}

  ///@{
  /**
   * The name of the low-poly's 4-component tangent array (default "MikkTSpaceTangents").
   */
  vtkSetStringMacro(TangentsArrayName);
  vtkGetStringMacro(TangentsArrayName);
  ///@}

  ///@{
  /**
   * The most memory, in bytes, a bake may need by the baker's estimate; a larger bake is
   * refused with an error that states the estimate. The default is the machine's physical
   * memory (vtksys::SystemInformation::GetHostMemoryTotal), read when the baker is made.
   * At least 1.
   */
  vtkSetClampMacro(MaximumMemory, vtkTypeInt64, 1, VTK_TYPE_INT64_MAX);
  vtkGetMacro(MaximumMemory, vtkTypeInt64);
  ///@}

  /**
   * The memory, in bytes, that the last bake (or refused bake) was estimated to need: the
   * texel buffers (per texel, about 190 bytes, and 28 more with OutputTangentFrames), each
   * thread's row of sample claims (32 bytes a sample), the low-poly triangles prepared for
   * rasterization, the copies of the meshes, and Embree's scene. 0 before the first bake or
   * when the settings or inputs were refused before the estimate.
   */
  vtkGetMacro(EstimatedMemory, vtkTypeInt64);

  ///@{
  /**
   * What the last bake did: rays cast, texels that overlapping UVs contest, texels with a
   * hit.
   */
  vtkGetMacro(NumberOfRays, vtkIdType);
  vtkGetMacro(NumberOfContestedTexels, vtkIdType);
  vtkGetMacro(NumberOfCoveredTexels, vtkIdType);
  ///@}

protected:
  vtkNormalMapBaker();
  ~vtkNormalMapBaker() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  // The bake itself, once the settings, the inputs and the memory estimate are accepted.
  int Bake(vtkPolyData* lowInput, vtkPolyData* highInput, vtkImageData* output);

  int Resolution[2] = { 512, 512 };
  int NormalSpace = TANGENT_SPACE;
  double MaxRayDistance = 0.1;
  int SamplesPerTexel = 1;
  int Padding = 4;
  int RayEngine = EMBREE;
  bool OutputTangentFrames = false;
  char* TangentsArrayName = nullptr;

  vtkTypeInt64 MaximumMemory = 0;
  vtkTypeInt64 EstimatedMemory = 0;

  vtkIdType NumberOfRays = 0;
  vtkIdType NumberOfContestedTexels = 0;
  vtkIdType NumberOfCoveredTexels = 0;

private:
  vtkNormalMapBaker(const vtkNormalMapBaker&) = delete;
  void operator=(const vtkNormalMapBaker&) = delete;
};

#endif
