// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNormalMapToHeightMap.h"

#include "DetailMappingWholeRequest.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

#include "DetailMappingHeightField.h"
#include "DetailMappingImageOutput.h"
#include "DetailMappingMemoryLimit.h"
#include "DetailMappingOutOfMemory.h"
#include "DetailMappingValidate.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>
#include <vector>

vtkStandardNewMacro(vtkNormalMapToHeightMap);

//------------------------------------------------------------------------------
vtkNormalMapToHeightMap::vtkNormalMapToHeightMap()
  : MaximumMemory(detailmapping::PhysicalMemory())
{
}

namespace
{
// Normals are clamped to at least this n_z (about 89.4 degrees from +z), so that the slope
// -n_x / n_z they ask for stays finite (at most 100 height units per surface unit).
constexpr double MinNormalZ = 0.01;
// The integration's memory a texel: the slopes and the solver's six vectors in double, and
// the float output.
constexpr std::size_t BytesPerTexel = 8 * sizeof(double) + sizeof(float);

// The central difference along one axis of n texels, d[i] = (f[R(i)] - f[L(i)]) / 2 with
// R(i) and L(i) the wrapped neighbours, and its adjoint, gathered per texel: the texels
// whose right (left) neighbour is k are listed in Right (Left) from Begin[k] to Begin[k+1].
struct Difference
{
  std::vector<int> R, L;
  std::vector<int> RightBegin, Right, LeftBegin, Left;

  Difference(int n, const detailmapping::HeightField& wrap)
    : R(n)
    , L(n)
    , RightBegin(n + 1, 0)
    , LeftBegin(n + 1, 0)
  {
    for (int i = 0; i < n; ++i)
    {
      R[i] = wrap.WrapIndex(i + 1, n);
      L[i] = wrap.WrapIndex(i - 1, n);
      ++RightBegin[R[i] + 1];
      ++LeftBegin[L[i] + 1];
    }
    for (int k = 0; k < n; ++k)
    {
      RightBegin[k + 1] += RightBegin[k];
      LeftBegin[k + 1] += LeftBegin[k];
    }
    Right.resize(n);
    Left.resize(n);
    std::vector<int> r(RightBegin.begin(), RightBegin.end() - 1);
    std::vector<int> l(LeftBegin.begin(), LeftBegin.end() - 1);
    for (int i = 0; i < n; ++i)
    {
      Right[r[R[i]]++] = i;
      Left[l[L[i]]++] = i;
    }
  }

  // (D^T g)[k] for a sequence g accessed through `at`.
  template <typename At>
  double Adjoint(int k, At at) const
  {
    double sum = 0.0;
    for (int e = RightBegin[k]; e < RightBegin[k + 1]; ++e)
    {
      sum += at(Right[e]);
    }
    for (int e = LeftBegin[k]; e < LeftBegin[k + 1]; ++e)
    {
      sum -= at(Left[e]);
    }
    return 0.5 * sum;
  }
};

struct Poisson
{
  int W, H;
  Difference X, Y;

  // out = D^T (gx, gy)
  void ApplyAdjoint(
    const std::vector<double>& gx, const std::vector<double>& gy, std::vector<double>& out) const
  {
    detailmapping::For(0, H,
      [&](vtkIdType rowBegin, vtkIdType rowEnd)
      {
        for (vtkIdType j = rowBegin; j < rowEnd; ++j)
        {
          const size_t row = static_cast<size_t>(j) * W;
          for (int i = 0; i < W; ++i)
          {
            out[row + i] = X.Adjoint(i, [&](int c) { return gx[row + c]; }) +
              Y.Adjoint(
                static_cast<int>(j), [&](int r) { return gy[static_cast<size_t>(r) * W + i]; });
          }
        }
      });
  }

  // (gx, gy) = D h
  void Apply(const std::vector<double>& h, std::vector<double>& gx, std::vector<double>& gy) const
  {
    detailmapping::For(0, H,
      [&](vtkIdType rowBegin, vtkIdType rowEnd)
      {
        for (vtkIdType j = rowBegin; j < rowEnd; ++j)
        {
          const size_t row = static_cast<size_t>(j) * W;
          const size_t up = static_cast<size_t>(Y.R[j]) * W;
          const size_t down = static_cast<size_t>(Y.L[j]) * W;
          for (int i = 0; i < W; ++i)
          {
            gx[row + i] = 0.5 * (h[row + X.R[i]] - h[row + X.L[i]]);
            gy[row + i] = 0.5 * (h[up + i] - h[down + i]);
          }
        }
      });
  }
};

double Dot(const std::vector<double>& a, const std::vector<double>& b)
{
  double sum = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
  {
    sum += a[i] * b[i];
  }
  return sum;
}
}

//------------------------------------------------------------------------------
int vtkNormalMapToHeightMap::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkDataObject::SetPointDataActiveScalarInfo(outputVector->GetInformationObject(0), VTK_FLOAT, 1);
  // Any piece of the output can be asked for: RequestData crops its whole result to it.
  outputVector->GetInformationObject(0)->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkNormalMapToHeightMap::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // The whole map, whatever piece of the output is asked for: RequestData works on all of it
  // (its wrap and its size in texels), then crops the output to the piece.
  detailmapping::RequestWhole(inputVector[0]);
  return 1;
}

//------------------------------------------------------------------------------
int vtkNormalMapToHeightMap::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
try
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  output->Initialize();
  this->NumberOfIterations = 0;
  this->EstimatedMemory = 0;

  const std::string why = detailmapping::CheckImage(input);
  if (!why.empty())
  {
    vtkErrorMacro(<< why << " The output is empty.");
    return 0;
  }
  int dims[3] = { 0, 0, 0 };
  input->GetDimensions(dims);
  vtkDataArray* normals = input->GetPointData()->GetScalars();
  if (dims[0] < 1 || dims[1] < 1 || dims[2] != 1)
  {
    vtkErrorMacro("The normal map must be a non-empty 2D image; it is "
      << dims[0] << " x " << dims[1] << " x " << dims[2] << ".");
    return 0;
  }
  const int components = normals ? normals->GetNumberOfComponents() : 0;
  if (components != 2 && components != 3)
  {
    vtkErrorMacro(
      "The normal map needs 2 or 3 components (x, y[, z]); it has " << components << ".");
    return 0;
  }
  if (this->HeightScale == 0.0 || !std::isfinite(this->HeightScale) ||
    !(this->SurfaceSize[0] > 0.0) || !(this->SurfaceSize[1] > 0.0) ||
    !std::isfinite(this->SurfaceSize[0] * this->SurfaceSize[1]))
  {
    vtkErrorMacro("HeightScale must be finite and non-zero and SurfaceSize positive; they are "
      << this->HeightScale << " and " << this->SurfaceSize[0] << " x " << this->SurfaceSize[1]
      << ".");
    return 0;
  }
  const int w = dims[0];
  const int h = dims[1];
  const size_t count = static_cast<size_t>(w) * h;
  this->EstimatedMemory =
    static_cast<vtkTypeInt64>(count) * static_cast<vtkTypeInt64>(BytesPerTexel);
  if (this->EstimatedMemory > this->MaximumMemory)
  {
    vtkErrorMacro("Integrating this "
      << w << " x " << h << " normal map needs an estimated " << this->EstimatedMemory << " bytes ("
      << this->EstimatedMemory / (1 << 20) << " MiB), above MaximumMemory (" << this->MaximumMemory
      << "). Use a smaller map, or raise MaximumMemory.");
    return 0;
  }
  return this->Integrate(input, normals, w, h, output, outputVector);
}
catch (const std::bad_alloc&)
{
  return detailmapping::ReportOutOfMemory(this, outputVector);
}

//------------------------------------------------------------------------------
int vtkNormalMapToHeightMap::Integrate(vtkImageData* input, vtkDataArray* normals, int w, int h,
  vtkImageData* output, vtkInformationVector* outputVector)
{
  const int components = normals->GetNumberOfComponents();
  const size_t count = static_cast<size_t>(w) * h;

  // The slopes the normals ask for, as central differences in texels:
  // h_u = -(n_x / n_z) Sw / s per UV unit, so d_i h = h_u / W.
  double range = 0.0;
  if (normals->GetDataType() == VTK_UNSIGNED_CHAR)
  {
    range = 255.0;
  }
  else if (normals->GetDataType() == VTK_UNSIGNED_SHORT)
  {
    range = 65535.0;
  }
  const double green = this->GreenConvention == vtkHeightMapToNormalMap::DIRECTX ? -1.0 : 1.0;
  const double fx = this->SurfaceSize[0] / (this->HeightScale * w);
  const double fy = green * this->SurfaceSize[1] / (this->HeightScale * h);
  std::vector<double> gx(count), gy(count);
  vtkIdType steep = 0, invalid = 0;
  for (size_t t = 0; t < count; ++t)
  {
    double n[3] = { 0.0, 0.0, 0.0 };
    for (int c = 0; c < components; ++c)
    {
      n[c] = normals->GetComponent(static_cast<vtkIdType>(t), c);
      n[c] = range > 0.0 ? 2.0 * n[c] / range - 1.0 : n[c];
    }
    if (!std::isfinite(n[0]) || !std::isfinite(n[1]) || !std::isfinite(n[2]))
    {
      ++invalid;
      n[0] = n[1] = 0.0, n[2] = 1.0;
    }
    if (components == 2)
    {
      n[2] = std::sqrt(std::max(0.0, 1.0 - n[0] * n[0] - n[1] * n[1]));
    }
    if (n[2] < MinNormalZ)
    {
      ++steep;
      n[2] = MinNormalZ;
    }
    gx[t] = -n[0] / n[2] * fx;
    gy[t] = -n[1] / n[2] * fy;
  }
  if (steep > 0 || invalid > 0)
  {
    vtkWarningMacro(<< steep
                    << " normal(s) point 90 degrees or more away from +z (clamped to n_z = "
                    << MinNormalZ << ") and " << invalid << " are not finite (read as +z).");
  }

  // Least squares: D^T D x = D^T g, by conjugate gradients from x = 0 (which keeps x
  // orthogonal to the constants, the null space).
  detailmapping::HeightField wrap;
  wrap.WrapMode = static_cast<detailmapping::Wrap>(this->Wrap);
  const Poisson poisson{ w, h, Difference(w, wrap), Difference(h, wrap) };
  std::vector<double> x(count, 0.0), r(count), p, ap(count), dx(count), dy(count);
  poisson.ApplyAdjoint(gx, gy, r);
  p = r;
  double rr = Dot(r, r);
  const double start = rr;
  const double stop = this->Tolerance * this->Tolerance * start;
  int iteration = 0;
  while (iteration < this->MaxIterations && rr > stop && rr > 0.0)
  {
    poisson.Apply(p, dx, dy);
    poisson.ApplyAdjoint(dx, dy, ap);
    const double pap = Dot(p, ap);
    if (!(pap > 0.0))
    {
      break;
    }
    const double alpha = rr / pap;
    for (size_t t = 0; t < count; ++t)
    {
      x[t] += alpha * p[t];
      r[t] -= alpha * ap[t];
    }
    const double next = Dot(r, r);
    const double beta = next / rr;
    rr = next;
    for (size_t t = 0; t < count; ++t)
    {
      p[t] = r[t] + beta * p[t];
    }
    ++iteration;
    if (iteration % 64 == 0)
    {
      // Progress: how much of the residual's way (in orders of magnitude) has been done.
      const double done = stop > 0.0 ? std::log(start / rr) / std::log(start / stop) : 0.0;
      this->UpdateProgress(std::min(0.99, std::max(0.0, done)));
      if (this->GetAbortExecute())
      {
        return 1;
      }
    }
  }
  this->NumberOfIterations = iteration;
  if (rr > stop && rr > 0.0)
  {
    vtkWarningMacro("The solve stopped after "
      << iteration << " iterations, with the residual " << std::sqrt(rr / start)
      << " of its start (Tolerance " << this->Tolerance << ").");
  }

  // Heights beyond float's range (a HeightScale tiny for these slopes, or normals near
  // float's range) are an error, not Inf in the map.
  const double lowest = *std::min_element(x.begin(), x.end());
  const double most = std::numeric_limits<float>::max();
  if (!std::all_of(x.begin(), x.end(), [&](double v) { return std::abs(v - lowest) <= most; }))
  {
    vtkErrorMacro("The heights exceed float's range (HeightScale "
      << this->HeightScale << " is too small for these normals?). The output is empty.");
    return 0;
  }
  vtkFloatArray* heights = vtkFloatArray::SafeDownCast(
    detailmapping::NewOutputScalars(this, input, output, VTK_FLOAT, "Height", 1));
  if (!heights)
  {
    return 0;
  }
  for (size_t t = 0; t < count; ++t)
  {
    heights->SetValue(static_cast<vtkIdType>(t), static_cast<float>(x[t] - lowest));
  }
  detailmapping::CropToRequest(outputVector);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkNormalMapToHeightMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "HeightScale: " << this->HeightScale << "\n";
  os << indent << "SurfaceSize: " << this->SurfaceSize[0] << " " << this->SurfaceSize[1] << "\n";
  os << indent << "Wrap: " << this->Wrap << "\n";
  os << indent << "GreenConvention: " << this->GreenConvention << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "MaxIterations: " << this->MaxIterations << "\n";
  os << indent << "NumberOfIterations: " << this->NumberOfIterations << "\n";
  os << indent << "MaximumMemory: " << this->MaximumMemory << "\n";
  os << indent << "EstimatedMemory: " << this->EstimatedMemory << "\n";
}
