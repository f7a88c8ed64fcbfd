// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkWarpByHeightMap
 * @brief   displace a surface along its normals by a height map, with exact normals
 *
 * vtkWarpByHeightMap is displacement mapping on the CPU: every point moves along its
 * normal N by d = HeightScale * (h - MidLevel), P' = P + d N, in the mesh's units (N is
 * used as given, as vtkWarpScalar does: VTK's normals are unit length). The height h
 * comes from one of two sources:
 * - Texture (the default): the height map on input port 1 (a 2D vtkImageData of unsigned
 *   char, unsigned short, float or double; HeightComponent picks the channel; integers are
 *   normalized to [0, 1]), sampled at the point's texture coordinates with the
 *   Interpolation and Wrap modes of vtkHeightFieldSampler. Texel (i, j) of a W x H map
 *   has its centre at ((i + 0.5) / W, (j + 0.5) / H); row 0 is v = 0.
 * - PointScalars: the active point scalars (or the array set with
 *   SetInputArrayToProcess(0, ...)), as vtkWarpScalar takes them.
 * The rendering side's vertex displacement uses the same (map, HeightScale, MidLevel).
 *
 * With RecomputeNormals on (the default) the output normals are those of the displaced
 * surface: with P_u, P_v the unnormalized dP/du, dP/dv (the input's "dPdu" and "dPdv"
 * point arrays, as vtkTangentFrames writes them, or else the area-weighted average of the
 * triangles' derivatives around each point), made tangent to N, the displaced tangents
 * are P_u + s h_u N and P_v + s h_v N (s = HeightScale), and N' is their normalized cross
 * product, oriented like N. This is exact for a flat base surface and, as usual, neglects
 * the change of N itself (heights small against the radius of curvature). The height
 * derivatives h_u, h_v come from the sampler in texture mode and, in point-scalar mode,
 * from the triangles' derivatives of the scalars (this needs texture coordinates; without
 * them the input normals pass through, with a warning). Where the tangents are degenerate
 * (UV poles, zero-area UVs) the input normal is kept.
 *
 * OutputTangentFrames (off by default, needs RecomputeNormals) also writes the displaced
 * frames, so that vtkTangentFrames need not run again: "dPdu" and "dPdv" (the displaced
 * tangents above) and a 4-component "MikkTSpaceTangents" (MikkTSpace convention: xyz unit, tangent
 * to N', w = +-1 with bitangent = w * cross(N', T)). No tangent array of the undisplaced
 * surface survives: the 3-component tangents VTK's own normal mapping reads (the input's
 * active TANGENTS, which vtkTangentFrames adds as "Tangents", and a 3-component array of
 * that name) are recomputed, under their names, as the xyz of the new 4-component tangents.
 * Without OutputTangentFrames all such input arrays pass through unchanged. OutputHeight writes the
 * sampled h as a point array "Height". All other point and cell arrays pass through; output points
 * keep the input's precision.
 *
 * Without input normals they are computed with vtkPolyDataNormals (with a warning).
 * The input's cells are checked (point ids in range, enough points) where the warp reads
 * them: to compute those normals or the triangles' derivatives. Where it does not (input
 * normals, and dP/du and dP/dv given in texture mode or RecomputeNormals off) they pass to
 * the output unread and unchecked, as in vtkWarpScalar.
 * NaN heights (in a float map or in the scalars) and points whose texture coordinates are
 * not finite get h = MidLevel, with a warning. Missing texture coordinates or height map
 * in texture mode, a bad map or HeightComponent, or missing scalars are errors, with an
 * empty output.
 *
 * In a distributed pipeline (an output of one piece of several) the filter asks its surface
 * input for one ghost level more than it was asked for, as vtkPPolyDataNormals does, so that
 * the recomputed (or computed) normals of the points on a piece's boundary are those of the
 * whole surface; the ghost cells and points pass to the output, marked in the input's
 * vtkGhostType arrays. The height map on port 1 is asked for whole, on every rank.
 *
 * The work runs over points with vtkSMPTools, with progress and abort checks between
 * blocks of points.
 *
 * @sa vtkWarpScalar vtkHeightFieldSampler
 */
#ifndef vtkWarpByHeightMap_h
#define vtkWarpByHeightMap_h

#include "DetailMappingFiltersModule.h" // For export macro
#include "vtkHeightFieldSampler.h"      // For the interpolation and wrap modes
#include "vtkPolyDataAlgorithm.h"

class vtkImageData;

class DETAILMAPPINGFILTERS_EXPORT vtkWarpByHeightMap : public vtkPolyDataAlgorithm
{
public:
  static vtkWarpByHeightMap* New();
  vtkTypeMacro(vtkWarpByHeightMap, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum HeightSources
  {
    TEXTURE = 0,
    POINT_SCALARS = 1
  };

  ///@{
  /**
   * The height map, on input port 1.
   */
  void SetHeightMapConnection(vtkAlgorithmOutput* output);
  void SetHeightMapData(vtkImageData* image);
  ///@}

  ///@{
  /**
   * Where h comes from: the height map on port 1 (TEXTURE, the default) or the point
   * scalars (POINT_SCALARS).
   */
  vtkSetClampMacro(HeightSource, int, TEXTURE, POINT_SCALARS);
  vtkGetMacro(HeightSource, int);
  void SetHeightSourceToTexture() { this->SetHeightSource(TEXTURE); }
  void SetHeightSourceToPointScalars() { this->SetHeightSource(POINT_SCALARS); }
  ///@}

  ///@{
  /**
   * The component of the height map that holds h (default 0).
   */
  vtkSetMacro(HeightComponent, int);
  vtkGetMacro(HeightComponent, int);
  ///@}

  ///@{
  /**
   * d = HeightScale * (h - MidLevel). Defaults: HeightScale 1, MidLevel 0.
   */
  vtkSetMacro(HeightScale, double);
  vtkGetMacro(HeightScale, double);
  vtkSetMacro(MidLevel, double);
  vtkGetMacro(MidLevel, double);
  ///@}

  ///@{
  /**
   * How the map is sampled: vtkHeightFieldSampler::NEAREST, LINEAR (the default) or CUBIC.
   */
  vtkSetClampMacro(
    Interpolation, int, vtkHeightFieldSampler::NEAREST, vtkHeightFieldSampler::CUBIC);
  vtkGetMacro(Interpolation, int);
  void SetInterpolationToNearest() { this->SetInterpolation(vtkHeightFieldSampler::NEAREST); }
  void SetInterpolationToLinear() { this->SetInterpolation(vtkHeightFieldSampler::LINEAR); }
  void SetInterpolationToCubic() { this->SetInterpolation(vtkHeightFieldSampler::CUBIC); }
  ///@}

  ///@{
  /**
   * The wrap mode of the map: vtkHeightFieldSampler::REPEAT (the default), CLAMP or MIRROR.
   */
  vtkSetClampMacro(Wrap, int, vtkHeightFieldSampler::REPEAT, vtkHeightFieldSampler::MIRROR);
  vtkGetMacro(Wrap, int);
  void SetWrapToRepeat() { this->SetWrap(vtkHeightFieldSampler::REPEAT); }
  void SetWrapToClamp() { this->SetWrap(vtkHeightFieldSampler::CLAMP); }
  void SetWrapToMirror() { this->SetWrap(vtkHeightFieldSampler::MIRROR); }
  ///@}

  ///@{
  /**
   * Output the normals of the displaced surface (default on); off passes the input
   * normals through.
   */
  vtkSetMacro(RecomputeNormals, bool);
  vtkGetMacro(RecomputeNormals, bool);
  vtkBooleanMacro(RecomputeNormals, bool);
  ///@}

  ///@{
  /**
   * Output the displaced tangent frames (default off): the 4-component MikkTSpace tangents
   * and dP/du, dP/dv, named TangentsArrayName, DPduArrayName and DPdvArrayName. Needs
   * RecomputeNormals.
   */
  vtkSetMacro(OutputTangentFrames, bool);
  vtkGetMacro(OutputTangentFrames, bool);
  vtkBooleanMacro(OutputTangentFrames, bool);
  ///@}

  ///@{
  /**
   * The names of the 4-component MikkTSpace tangent array written with OutputTangentFrames
   * (default "MikkTSpaceTangents") and of the dP/du and dP/dv point arrays read from the
   * input and written with OutputTangentFrames (defaults "dPdu" and "dPdv"): the names
   * vtkTangentFrames writes and vtkDetailMappingMapper reads.
   */
  vtkSetStringMacro(TangentsArrayName);
  vtkGetStringMacro(TangentsArrayName);
  vtkSetStringMacro(DPduArrayName);
  vtkGetStringMacro(DPduArrayName);
  vtkSetStringMacro(DPdvArrayName);
  vtkGetStringMacro(DPdvArrayName);
  ///@}

  ///@{
  /**
   * Output the height h of every point as a point array "Height" (default off).
   */
  vtkSetMacro(OutputHeight, bool);
  vtkGetMacro(OutputHeight, bool);
  vtkBooleanMacro(OutputHeight, bool);
  ///@}

protected:
  vtkWarpByHeightMap();
  ~vtkWarpByHeightMap() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int HeightSource = TEXTURE;
  int HeightComponent = 0;
  double HeightScale = 1.0;
  double MidLevel = 0.0;
  int Interpolation = vtkHeightFieldSampler::LINEAR;
  int Wrap = vtkHeightFieldSampler::REPEAT;
  bool RecomputeNormals = true;
  bool OutputTangentFrames = false;
  bool OutputHeight = false;
  char* TangentsArrayName = nullptr;
  char* DPduArrayName = nullptr;
  char* DPdvArrayName = nullptr;

private:
  vtkWarpByHeightMap(const vtkWarpByHeightMap&) = delete;
  void operator=(const vtkWarpByHeightMap&) = delete;
};

#endif
