// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkHeightMapToNormalMap
 * @brief   convert a height map into a tangent-space normal map
 *
 * vtkHeightMapToNormalMap computes, for every texel of a height map, the unit normal of the
 * surface that the height map describes when it displaces a flat rectangle: the UV square
 * spans SurfaceSize[0] x SurfaceSize[1] world units, and h displaces it by
 * HeightScale * (h - MidLevel) along +z. (MidLevel moves the surface, not its normals, so
 * this filter has no MidLevel.) The normal of P(u, v) = (u Sw, v Sh, s h(u, v)) is
 *
 *   n = normalize(-s h_u / Sw, -s h_v / Sh, 1)
 *
 * in the tangent frame (T along +u, B along +v, N = +z): exactly the tangent-space normal
 * that vtkDetailMappingMapper decodes. The derivatives h_u, h_v come from the texels with
 * a CentralDifference, Sobel or Scharr kernel (Sobel and Scharr smooth across the
 * derivative direction), and the borders follow the Wrap mode (Repeat, Clamp or Mirror).
 *
 * Input: a 2D vtkImageData whose point scalars hold the height in component
 * HeightComponent, as unsigned char or unsigned short (normalized to [0, 1]) or float.
 * Output: an image of the same extent with 3-component point scalars named "Normals":
 * float unit normals by default, or encoded as c = 0.5 n + 0.5 in unsigned char or
 * unsigned short (SetOutputEncodingToUnsignedChar/UnsignedShort). The green channel holds
 * +v (OpenGL convention) unless GreenConventionToDirectX, which stores -v. Asked for a
 * piece of its output (streaming, a distributed run), the filter reads the whole map and
 * gives that piece of the whole map's normals.
 */
#ifndef vtkHeightMapToNormalMap_h
#define vtkHeightMapToNormalMap_h

#include "DetailMappingFiltersModule.h" // For export macro
#include "vtkHeightFieldSampler.h"      // For the wrap modes
#include "vtkImageAlgorithm.h"

class DETAILMAPPINGFILTERS_EXPORT vtkHeightMapToNormalMap : public vtkImageAlgorithm
{
public:
  static vtkHeightMapToNormalMap* New();
  vtkTypeMacro(vtkHeightMapToNormalMap, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Kernels
  {
    CENTRAL_DIFFERENCE = 0,
    SOBEL = 1,
    SCHARR = 2
  };
  enum GreenConventions
  {
    OPENGL = 0,
    DIRECTX = 1
  };
  enum OutputEncodings
  {
    FLOAT = 0,
    UNSIGNED_CHAR = 1,
    UNSIGNED_SHORT = 2
  };

  ///@{
  /**
   * World height of h = 1 (default 1). Negative values turn the relief inside out.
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
   * The component of the input scalars that holds the height (default 0).
   */
  vtkSetClampMacro(HeightComponent, int, 0, VTK_INT_MAX);
  vtkGetMacro(HeightComponent, int);
  ///@}

  ///@{
  /**
   * The derivative kernel (default CENTRAL_DIFFERENCE).
   */
  vtkSetClampMacro(Kernel, int, CENTRAL_DIFFERENCE, SCHARR);
  vtkGetMacro(Kernel, int);
  void SetKernelToCentralDifference() { this->SetKernel(CENTRAL_DIFFERENCE); }
  void SetKernelToSobel() { this->SetKernel(SOBEL); }
  void SetKernelToScharr() { this->SetKernel(SCHARR); }
  ///@}

  ///@{
  /**
   * What lies beyond the map's borders: vtkHeightFieldSampler::REPEAT (the default, for
   * tiling maps), CLAMP or MIRROR.
   */
  vtkSetClampMacro(Wrap, int, vtkHeightFieldSampler::REPEAT, vtkHeightFieldSampler::MIRROR);
  vtkGetMacro(Wrap, int);
  void SetWrapToRepeat() { this->SetWrap(vtkHeightFieldSampler::REPEAT); }
  void SetWrapToClamp() { this->SetWrap(vtkHeightFieldSampler::CLAMP); }
  void SetWrapToMirror() { this->SetWrap(vtkHeightFieldSampler::MIRROR); }
  ///@}

  ///@{
  /**
   * The green channel's direction: OPENGL (+v, the default) or DIRECTX (-v).
   */
  vtkSetClampMacro(GreenConvention, int, OPENGL, DIRECTX);
  vtkGetMacro(GreenConvention, int);
  void SetGreenConventionToOpenGL() { this->SetGreenConvention(OPENGL); }
  void SetGreenConventionToDirectX() { this->SetGreenConvention(DIRECTX); }
  ///@}

  ///@{
  /**
   * FLOAT unit normals (the default), or 0.5 n + 0.5 in UNSIGNED_CHAR or UNSIGNED_SHORT.
   */
  vtkSetClampMacro(OutputEncoding, int, FLOAT, UNSIGNED_SHORT);
  vtkGetMacro(OutputEncoding, int);
  void SetOutputEncodingToFloat() { this->SetOutputEncoding(FLOAT); }
  void SetOutputEncodingToUnsignedChar() { this->SetOutputEncoding(UNSIGNED_CHAR); }
  void SetOutputEncodingToUnsignedShort() { this->SetOutputEncoding(UNSIGNED_SHORT); }
  ///@}

protected:
  vtkHeightMapToNormalMap();
  ~vtkHeightMapToNormalMap() override = default;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  double HeightScale = 1.0;
  double SurfaceSize[2] = { 1.0, 1.0 };
  int HeightComponent = 0;
  int Kernel = CENTRAL_DIFFERENCE;
  int Wrap = vtkHeightFieldSampler::REPEAT;
  int GreenConvention = OPENGL;
  int OutputEncoding = FLOAT;

private:
  vtkHeightMapToNormalMap(const vtkHeightMapToNormalMap&) = delete;
  void operator=(const vtkHeightMapToNormalMap&) = delete;
};

#endif
