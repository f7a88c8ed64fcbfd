// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHeightMapToNormalMap.h"

#include "DetailMappingImageOutput.h"
#include "DetailMappingOutOfMemory.h"
#include "DetailMappingValidate.h"
#include "DetailMappingWholeRequest.h"

#include "vtkDataArray.h"
#include "vtkHeightFieldSampler.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkHeightMapToNormalMap);

namespace
{
// Cross-direction smoothing weights (w[-1], w[0], w[1]) of each kernel; the derivative
// direction always uses the central difference (t[+1] - t[-1]) / 2.
void KernelWeights(int kernel, double w[3])
{
  switch (kernel)
  {
    case vtkHeightMapToNormalMap::SOBEL:
      w[0] = 0.25, w[1] = 0.5, w[2] = 0.25;
      break;
    case vtkHeightMapToNormalMap::SCHARR:
      w[0] = 3.0 / 16.0, w[1] = 10.0 / 16.0, w[2] = 3.0 / 16.0;
      break;
    default:
      w[0] = 0.0, w[1] = 1.0, w[2] = 0.0;
  }
}

template <typename T>
void Store(T* out, const glm::dvec3& n, double range)
{
  for (int c = 0; c < 3; ++c)
  {
    out[c] = static_cast<T>(std::floor((0.5 * n[c] + 0.5) * range + 0.5));
  }
}

template <>
void Store(float* out, const glm::dvec3& n, double)
{
  for (int c = 0; c < 3; ++c)
  {
    out[c] = static_cast<float>(n[c]);
  }
}

int ScalarTypeOf(int encoding)
{
  switch (encoding)
  {
    case vtkHeightMapToNormalMap::UNSIGNED_CHAR:
      return VTK_UNSIGNED_CHAR;
    case vtkHeightMapToNormalMap::UNSIGNED_SHORT:
      return VTK_UNSIGNED_SHORT;
    default:
      return VTK_FLOAT;
  }
}
}

//------------------------------------------------------------------------------
vtkHeightMapToNormalMap::vtkHeightMapToNormalMap() = default;

//------------------------------------------------------------------------------
int vtkHeightMapToNormalMap::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkDataObject::SetPointDataActiveScalarInfo(
    outputVector->GetInformationObject(0), ScalarTypeOf(this->OutputEncoding), 3);
  // Any piece of the output can be asked for: RequestData crops its whole result to it.
  outputVector->GetInformationObject(0)->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkHeightMapToNormalMap::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // The whole map, whatever piece of the output is asked for: RequestData works on all of it
  // (its wrap and its size in texels), then crops the output to the piece.
  detailmapping::RequestWhole(inputVector[0]);
  return 1;
}

//------------------------------------------------------------------------------
int vtkHeightMapToNormalMap::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
try
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  output->Initialize();
  const std::string why = detailmapping::CheckImage(input);
  if (!why.empty())
  {
    vtkErrorMacro(<< why << " The output is empty.");
    return 0;
  }
  if (!(this->SurfaceSize[0] > 0.0) || !(this->SurfaceSize[1] > 0.0) ||
    !std::isfinite(this->SurfaceSize[0] * this->SurfaceSize[1]) ||
    !std::isfinite(this->HeightScale))
  {
    vtkErrorMacro("SurfaceSize must be positive and finite and HeightScale finite; they are "
      << this->SurfaceSize[0] << " x " << this->SurfaceSize[1] << " and " << this->HeightScale
      << ".");
    return 0;
  }

  vtkNew<vtkHeightFieldSampler> sampler;
  sampler->SetComponent(this->HeightComponent);
  sampler->SetWrap(this->Wrap);
  if (!sampler->SetImage(input, this))
  {
    return 0;
  }
  if (sampler->GetNumberOfNaNTexels() > 0)
  {
    vtkWarningMacro("The height map has " << sampler->GetNumberOfNaNTexels()
                                          << " NaN texel(s); they are read as 0.");
  }
  const detailmapping::HeightField field = sampler->GetField();
  const int w = field.Width;
  const int h = field.Height;

  const vtkSmartPointer<vtkDataArray> normals = detailmapping::NewOutputScalars(
    this, input, output, ScalarTypeOf(this->OutputEncoding), "Normals", 3);
  if (!normals)
  {
    return 0;
  }

  double weights[3];
  KernelWeights(this->Kernel, weights);
  // n = normalize(-s h_u / Sw, -s h_v / Sh, 1), with h_u = W d/di and h_v = H d/dj.
  const double sx = -this->HeightScale * w / this->SurfaceSize[0];
  const double sy =
    -this->HeightScale * h / this->SurfaceSize[1] * (this->GreenConvention == DIRECTX ? -1.0 : 1.0);
  const double range = this->OutputEncoding == UNSIGNED_CHAR ? 255.0 : 65535.0;
  void* base = normals->GetVoidPointer(0);
  const int encoding = this->OutputEncoding;

  auto convert = [&](vtkIdType rowBegin, vtkIdType rowEnd)
  {
    for (vtkIdType j = rowBegin; j < rowEnd; ++j)
    {
      const int row = static_cast<int>(j);
      const int rows[3] = { field.WrapIndex(row - 1, h), row, field.WrapIndex(row + 1, h) };
      for (int i = 0; i < w; ++i)
      {
        const int cols[3] = { field.WrapIndex(i - 1, w), i, field.WrapIndex(i + 1, w) };
        double gx = 0.0;
        double gy = 0.0;
        for (int k = 0; k < 3; ++k)
        {
          gx += weights[k] * (field.Texel(cols[2], rows[k]) - field.Texel(cols[0], rows[k]));
          gy += weights[k] * (field.Texel(cols[k], rows[2]) - field.Texel(cols[k], rows[0]));
        }
        const glm::dvec3 n = glm::normalize(glm::dvec3(0.5 * sx * gx, 0.5 * sy * gy, 1.0));
        const vtkIdType t = j * w + i;
        switch (encoding)
        {
          case UNSIGNED_CHAR:
            Store(static_cast<unsigned char*>(base) + 3 * t, n, range);
            break;
          case UNSIGNED_SHORT:
            Store(static_cast<unsigned short*>(base) + 3 * t, n, range);
            break;
          default:
            Store(static_cast<float*>(base) + 3 * t, n, range);
        }
      }
    }
  };
  // Blocks of rows, so that progress is reported and an abort is seen between them.
  const vtkIdType block = std::max<vtkIdType>(h / 10 + 1, 64);
  for (vtkIdType begin = 0; begin < h; begin += block)
  {
    const vtkIdType end = std::min<vtkIdType>(h, begin + block);
    detailmapping::For(begin, end, convert);
    this->UpdateProgress(static_cast<double>(end) / h);
    if (this->GetAbortExecute())
    {
      output->Initialize();
      return 1;
    }
  }
  detailmapping::CropToRequest(outputVector);
  this->UpdateProgress(1.0);
  return 1;
}
catch (const std::bad_alloc&)
{
  return detailmapping::ReportOutOfMemory(this, outputVector);
}

//------------------------------------------------------------------------------
void vtkHeightMapToNormalMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "HeightScale: " << this->HeightScale << "\n";
  os << indent << "SurfaceSize: " << this->SurfaceSize[0] << " " << this->SurfaceSize[1] << "\n";
  os << indent << "HeightComponent: " << this->HeightComponent << "\n";
  os << indent << "Kernel: " << this->Kernel << "\n";
  os << indent << "Wrap: " << this->Wrap << "\n";
  os << indent << "GreenConvention: " << this->GreenConvention << "\n";
  os << indent << "OutputEncoding: " << this->OutputEncoding << "\n";
}
