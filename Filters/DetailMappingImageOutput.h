// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Private to the image filters: their output image, shaped as the input, with new scalars
// from detailmapping::AllocateLarge, or an error where memory runs out.
#ifndef DetailMappingImageOutput_h
#define DetailMappingImageOutput_h

#include "DetailMappingLargeArray.h"

#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

namespace detailmapping
{
// Gives `output` the extent, origin and spacing of `input` and new scalars of `dataType`
// named `name`, `components` values a texel, and returns them; null where memory runs out
// (reported on `self`, the output emptied).
inline vtkSmartPointer<vtkDataArray> NewOutputScalars(vtkAlgorithm* self, vtkImageData* input,
  vtkImageData* output, int dataType, const char* name, int components)
{
  output->SetExtent(input->GetExtent());
  output->SetOrigin(input->GetOrigin());
  output->SetSpacing(input->GetSpacing());
  vtkSmartPointer<vtkDataArray> scalars =
    NewLargeDataArray(dataType, name, components, output->GetNumberOfPoints());
  if (!scalars)
  {
    vtkErrorWithObjectMacro(self,
      "Out of memory for the " << name << " of " << output->GetNumberOfPoints()
                               << " texels. The output is empty.");
    output->Initialize();
    return nullptr;
  }
  output->GetPointData()->SetScalars(scalars);
  return scalars;
}
}

#endif
