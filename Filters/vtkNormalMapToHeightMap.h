// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkNormalMapToHeightMap
 * @brief   integrate a tangent-space normal map back into a height map
 *
 * vtkNormalMapToHeightMap is the inverse of vtkHeightMapToNormalMap. Each tangent-space
 * normal n gives the height's slopes, h_u = -(n_x / n_z) Sw / s and h_v = -(n_y / n_z) Sh / s
 * (s = HeightScale, Sw x Sh = SurfaceSize, the same meaning as in vtkHeightMapToNormalMap),
 * and the filter finds the heights whose central differences best match those slopes in
 * the least-squares sense (a Poisson problem), by conjugate gradients. Borders follow the
 * Wrap mode, as in vtkHeightMapToNormalMap; with Repeat the map tiles.
 *
 * Heights are determined up to a constant: the output is shifted so that its smallest
 * value is 0. Normal maps that are not integrable (hand-painted, or baked from geometry
 * that is not a height field) give the closest height field there is.
 *
 * Input: a 2D vtkImageData with 2 or 3 component point scalars: float normals, or
 * unsigned char or unsigned short encoded as c = 0.5 n + 0.5. With 2 components, n_z is
 * reconstructed as sqrt(1 - n_x^2 - n_y^2). The green channel holds +v (OpenGL) unless
 * GreenConventionToDirectX. Normals with n_z <= 0.01 are clamped to that (with a warning).
 * Output: a float image of the same extent, 1 component named "Height".
 *
 * The integration is global: asked for a piece of its output (streaming, a distributed run),
 * the filter reads the whole normal map, integrates it, and gives that piece of the result.
 * It needs about 68 bytes a texel (GetEstimatedMemory) and refuses a map whose estimate
 * exceeds MaximumMemory, with the estimate in the error.
 */
#ifndef vtkNormalMapToHeightMap_h
#define vtkNormalMapToHeightMap_h

#include "DetailMappingFiltersModule.h" // For export macro
#include "vtkHeightMapToNormalMap.h"    // For the conventions and wrap modes
#include "vtkImageAlgorithm.h"

class vtkDataArray;

class DETAILMAPPINGFILTERS_EXPORT vtkNormalMapToHeightMap : public vtkImageAlgorithm
{
public:
  static vtkNormalMapToHeightMap* New();
  vtkTypeMacro(vtkNormalMapToHeightMap, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * World height of h = 1 (default 1); must not be 0.
   */
  vtkSetMacro(HeightScale, double);
  vtkGetMacro(HeightScale, double);
  ///@}

  ///@{
  /**
   * World size of the UV square (default 1 x 1). Both must be positive.
   */
  vtkSetVector2Macro(SurfaceSize, double);
  vtkGetVector2Macro(SurfaceSize, double);
  ///@}

  ///@{
  /**
   * What lies beyond the map's borders: vtkHeightFieldSampler::REPEAT (the default),
   * CLAMP or MIRROR.
   */
  vtkSetClampMacro(Wrap, int, vtkHeightFieldSampler::REPEAT, vtkHeightFieldSampler::MIRROR);
  vtkGetMacro(Wrap, int);
  void SetWrapToRepeat() { this->SetWrap(vtkHeightFieldSampler::REPEAT); }
  void SetWrapToClamp() { this->SetWrap(vtkHeightFieldSampler::CLAMP); }
  void SetWrapToMirror() { this->SetWrap(vtkHeightFieldSampler::MIRROR); }
  ///@}

  ///@{
  /**
   * The green channel's direction: vtkHeightMapToNormalMap::OPENGL (+v, the default) or
   * DIRECTX (-v).
   */
  vtkSetClampMacro(
    GreenConvention, int, vtkHeightMapToNormalMap::OPENGL, vtkHeightMapToNormalMap::DIRECTX);
  vtkGetMacro(GreenConvention, int);
  void SetGreenConventionToOpenGL() { this->SetGreenConvention(vtkHeightMapToNormalMap::OPENGL); }
  void SetGreenConventionToDirectX() { this->SetGreenConvention(vtkHeightMapToNormalMap::DIRECTX); }
  ///@}

  ///@{
  /**
   * The solver stops when the residual of the normal equations has shrunk by Tolerance
   * (default 1e-8) or after MaxIterations (default 20000) conjugate-gradient steps.
   */
  vtkSetClampMacro(Tolerance, double, 0.0, 1.0);
  vtkGetMacro(Tolerance, double);
  vtkSetClampMacro(MaxIterations, int, 1, VTK_INT_MAX);
  vtkGetMacro(MaxIterations, int);
  ///@}

  /**
   * Iterations the last solve took.
   */
  vtkGetMacro(NumberOfIterations, int);

  ///@{
  /**
   * The most memory, in bytes, the integration may need by the filter's estimate; a larger
   * map is refused with an error that states the estimate. The default is the machine's
   * physical memory (vtksys::SystemInformation::GetHostMemoryTotal), read when the filter is
   * made. At least 1.
   */
  vtkSetClampMacro(MaximumMemory, vtkTypeInt64, 1, VTK_TYPE_INT64_MAX);
  vtkGetMacro(MaximumMemory, vtkTypeInt64);
  ///@}

  /**
   * The memory, in bytes, that the last integration (or refused one) was estimated to need:
   * 8 doubles a texel for the slopes and the solver, and the float output. 0 before the first
   * one or when the input was refused before the estimate.
   */
  vtkGetMacro(EstimatedMemory, vtkTypeInt64);

protected:
  vtkNormalMapToHeightMap();
  ~vtkNormalMapToHeightMap() override = default;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  double HeightScale = 1.0;
  double SurfaceSize[2] = { 1.0, 1.0 };
  int Wrap = vtkHeightFieldSampler::REPEAT;
  int GreenConvention = vtkHeightMapToNormalMap::OPENGL;
  double Tolerance = 1e-8;
  int MaxIterations = 20000;
  int NumberOfIterations = 0;
  vtkTypeInt64 MaximumMemory = 0;
  vtkTypeInt64 EstimatedMemory = 0;

private:
  // RequestData's work once the input is checked and the estimate allowed: the w x h map of
  // `normals` integrated into `output`.
  int Integrate(vtkImageData* input, vtkDataArray* normals, int w, int h, vtkImageData* output,
    vtkInformationVector* outputVector);

  vtkNormalMapToHeightMap(const vtkNormalMapToHeightMap&) = delete;
  void operator=(const vtkNormalMapToHeightMap&) = delete;
};

#endif
