// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHeightFieldSampler.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

#include <cmath>
#include <limits>

vtkStandardNewMacro(vtkHeightFieldSampler);

//------------------------------------------------------------------------------
bool vtkHeightFieldSampler::SetImage(vtkImageData* image, vtkObject* reporter)
{
  reporter = reporter ? reporter : this;
  this->Texels.clear();
  this->Width = this->Height = 0;
  this->NumberOfNaNTexels = 0;
  this->Modified();
  if (!image)
  {
    vtkErrorWithObjectMacro(reporter, "No height map image.");
    return false;
  }
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] < 1 || dims[1] < 1 || dims[2] < 1)
  {
    vtkErrorWithObjectMacro(reporter,
      "The height map is empty (" << dims[0] << " x " << dims[1] << " x " << dims[2] << ").");
    return false;
  }
  if (dims[2] != 1)
  {
    vtkErrorWithObjectMacro(reporter,
      "The height map must be 2D; it is " << dims[0] << " x " << dims[1] << " x " << dims[2]
                                          << ".");
    return false;
  }
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars || scalars->GetNumberOfComponents() < 1)
  {
    vtkErrorWithObjectMacro(reporter, "The height map has no point scalars (0 components).");
    return false;
  }
  const int components = scalars->GetNumberOfComponents();
  if (this->Component < 0 || this->Component >= components)
  {
    vtkErrorWithObjectMacro(reporter,
      "HeightComponent " << this->Component << " is out of range: the height map has " << components
                         << " component(s).");
    return false;
  }
  const vtkIdType count = static_cast<vtkIdType>(dims[0]) * dims[1];
  if (scalars->GetNumberOfTuples() < count)
  {
    vtkErrorWithObjectMacro(reporter,
      "The height map's scalars have " << scalars->GetNumberOfTuples() << " tuples for " << count
                                       << " points.");
    return false;
  }
  double scale = 1.0;
  switch (scalars->GetDataType())
  {
    case VTK_UNSIGNED_CHAR:
      scale = 1.0 / 255.0;
      break;
    case VTK_UNSIGNED_SHORT:
      scale = 1.0 / 65535.0;
      break;
    case VTK_FLOAT:
    case VTK_DOUBLE:
      break;
    default:
      vtkErrorWithObjectMacro(reporter,
        "The height map's scalar type " << scalars->GetDataTypeAsString()
                                        << " is not supported: use unsigned char, "
                                           "unsigned short, float or double.");
      return false;
  }

  this->Texels.resize(static_cast<size_t>(count));
  const float replacement = static_cast<float>(this->NaNReplacement);
  vtkIdType nans = 0;
  for (vtkIdType t = 0; t < count; ++t)
  {
    const double value = scalars->GetComponent(t, this->Component) * scale;
    // Infinite heights (and doubles beyond float's range) count as NaN: no sample, slope or
    // normal can be finite next to them.
    if (!std::isfinite(static_cast<float>(value)))
    {
      ++nans;
      this->Texels[t] = replacement;
    }
    else
    {
      this->Texels[t] = static_cast<float>(value);
    }
  }
  this->Width = dims[0];
  this->Height = dims[1];
  this->NumberOfNaNTexels = nans;
  return true;
}

//------------------------------------------------------------------------------
detailmapping::HeightField vtkHeightFieldSampler::GetField() const
{
  detailmapping::HeightField field;
  field.Texels = this->Texels.empty() ? nullptr : this->Texels.data();
  field.Width = this->Width;
  field.Height = this->Height;
  field.Mode = static_cast<detailmapping::Interpolation>(this->Interpolation);
  field.WrapMode = static_cast<detailmapping::Wrap>(this->Wrap);
  return field;
}

//------------------------------------------------------------------------------
double vtkHeightFieldSampler::Sample(double u, double v)
{
  double result[3];
  this->SampleWithDerivatives(u, v, result);
  return result[0];
}

//------------------------------------------------------------------------------
void vtkHeightFieldSampler::SampleWithDerivatives(double u, double v, double result[3])
{
  if (this->Texels.empty() || !std::isfinite(u) || !std::isfinite(v))
  {
    result[0] = result[1] = result[2] = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  const glm::dvec3 s = this->GetField().SampleWithDerivatives(u, v);
  result[0] = s.x;
  result[1] = s.y;
  result[2] = s.z;
}

//------------------------------------------------------------------------------
void vtkHeightFieldSampler::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* const interpolations[] = { "Nearest", "Linear", "Cubic" };
  static const char* const wraps[] = { "Repeat", "Clamp", "Mirror" };
  os << indent << "Interpolation: " << interpolations[this->Interpolation] << "\n";
  os << indent << "Wrap: " << wraps[this->Wrap] << "\n";
  os << indent << "Component: " << this->Component << "\n";
  os << indent << "NaNReplacement: " << this->NaNReplacement << "\n";
  os << indent << "Map: " << this->Width << " x " << this->Height << ", " << this->NumberOfNaNTexels
     << " NaN texel(s)\n";
}
