// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkHeightFieldSampler
 * @brief   sample a height map (vtkImageData) at texture coordinates, with derivatives
 *
 * vtkHeightFieldSampler takes one component of the point scalars of a 2D vtkImageData of
 * unsigned char, unsigned short, float or double, converts it once to float (integers are
 * normalized to [0, 1]: 0..255 and 0..65535 map to 0..1; floats are kept as they are) and
 * samples it at texture coordinates (u, v) with Nearest, Linear or Cubic (Catmull-Rom)
 * interpolation and Repeat, Clamp or Mirror wrapping. Texel (i, j) of a W x H map has its
 * centre at u = (i + 0.5) / W, v = (j + 0.5) / H; row 0 is the bottom row (v = 0). The
 * image's origin, spacing and extent do not matter: the map spans [0, 1]^2.
 *
 * Besides the height h it gives the derivatives h_u = dh/du and h_v = dh/dv; how each
 * interpolation defines them is described in DetailMappingHeightField.h. NaN texels (and
 * infinite ones, which count as NaN) are
 * replaced by NaNReplacement (default 0) when the image is loaded; their number is
 * reported by GetNumberOfNaNTexels().
 *
 * SetImage() validates the image and reports what is wrong with it through
 * vtkErrorMacro. Sampling settings may change after SetImage(). C++ hot loops use
 * GetField(), a plain struct with inline sampling and no virtual calls.
 */
#ifndef vtkHeightFieldSampler_h
#define vtkHeightFieldSampler_h

#include "DetailMappingCoreModule.h" // For export macro
#include "vtkObject.h"

#ifndef __VTK_WRAP__
#include "DetailMappingHeightField.h" // For detailmapping::HeightField
#endif

#include <vector> // For std::vector

class vtkImageData;

class DETAILMAPPINGCORE_EXPORT vtkHeightFieldSampler : public vtkObject
{
public:
  static vtkHeightFieldSampler* New();
  vtkTypeMacro(vtkHeightFieldSampler, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum InterpolationModes
  {
    NEAREST = 0,
    LINEAR = 1,
    CUBIC = 2
  };
  enum WrapModes
  {
    REPEAT = 0,
    CLAMP = 1,
    MIRROR = 2
  };

  ///@{
  /**
   * The interpolation: NEAREST, LINEAR (the default) or CUBIC (Catmull-Rom).
   */
  vtkSetClampMacro(Interpolation, int, NEAREST, CUBIC);
  vtkGetMacro(Interpolation, int);
  void SetInterpolationToNearest() { this->SetInterpolation(NEAREST); }
  void SetInterpolationToLinear() { this->SetInterpolation(LINEAR); }
  void SetInterpolationToCubic() { this->SetInterpolation(CUBIC); }
  ///@}

  ///@{
  /**
   * The wrap mode at the map's borders: REPEAT (the default), CLAMP or MIRROR.
   */
  vtkSetClampMacro(Wrap, int, REPEAT, MIRROR);
  vtkGetMacro(Wrap, int);
  void SetWrapToRepeat() { this->SetWrap(REPEAT); }
  void SetWrapToClamp() { this->SetWrap(CLAMP); }
  void SetWrapToMirror() { this->SetWrap(MIRROR); }
  ///@}

  ///@{
  /**
   * The component of the image's point scalars that holds the height (default 0).
   * Read by SetImage().
   */
  vtkSetMacro(Component, int);
  vtkGetMacro(Component, int);
  ///@}

  ///@{
  /**
   * The value NaN texels get when the image is loaded (default 0). Read by SetImage().
   */
  vtkSetMacro(NaNReplacement, double);
  vtkGetMacro(NaNReplacement, double);
  ///@}

  /**
   * Load Component of the image's point scalars. Returns true on success; on failure
   * (no image, not 2D, empty, no point scalars, Component out of range, an unsupported
   * scalar type) reports why through vtkErrorMacro and leaves the sampler empty. A filter
   * that samples passes itself as `reporter`, so the errors are its own ErrorEvents.
   */
  bool SetImage(vtkImageData* image, vtkObject* reporter = nullptr);

  ///@{
  /**
   * The size of the loaded map (0 x 0 when empty) and how many of its texels were NaN.
   */
  int GetWidth() { return this->Width; }
  int GetHeight() { return this->Height; }
  vtkIdType GetNumberOfNaNTexels() { return this->NumberOfNaNTexels; }
  ///@}

  /**
   * The height at (u, v); NaN when the sampler is empty or (u, v) is not finite.
   */
  double Sample(double u, double v);

  /**
   * The height and its derivatives at (u, v): result = (h, h_u, h_v); NaNs when the
   * sampler is empty or (u, v) is not finite.
   */
  void SampleWithDerivatives(double u, double v, double result[3]);

#ifndef __VTK_WRAP__
  /**
   * The loaded map with the current settings, for inline sampling in C++ loops. Valid
   * while this sampler lives and until the next SetImage().
   */
  detailmapping::HeightField GetField() const;
#endif

protected:
  vtkHeightFieldSampler() = default;
  ~vtkHeightFieldSampler() override = default;

  int Interpolation = LINEAR;
  int Wrap = REPEAT;
  int Component = 0;
  double NaNReplacement = 0.0;

  std::vector<float> Texels;
  int Width = 0;
  int Height = 0;
  vtkIdType NumberOfNaNTexels = 0;

private:
  vtkHeightFieldSampler(const vtkHeightFieldSampler&) = delete;
  void operator=(const vtkHeightFieldSampler&) = delete;
};

#endif
