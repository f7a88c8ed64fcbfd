// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// The one hand-written array view of the filters (private to the build: only .cxx files
// include it).
//
// Kept instead of VTK's ranges: vtk::DataArrayTupleRange on a plain vtkDataArray reads
// through virtual calls, and a vtkArrayDispatch over every array a filter reads (up to six
// in vtkWarpByHeightMap) would compile each loop for every combination of types. TupleReader
// reads float and double arrays through a raw pointer, converts any other array to double
// once, and lets a loop compiled for ValueT = float skip the type test where every array
// read is float (and, with the number of components given at compile time, vectorize).
#ifndef DetailMappingTupleReader_h
#define DetailMappingTupleReader_h

#include "vtkDataArray.h"    // For vtkDataArray
#include "vtkDoubleArray.h"  // For vtkDoubleArray
#include "vtkFloatArray.h"   // For vtkFloatArray
#include "vtkSmartPointer.h" // For vtkSmartPointer

#include <glm/glm.hpp>

#include <type_traits>

namespace detailmapping
{
/**
 * Reads the tuples of a float or double array without virtual calls; any other array is
 * converted to double once. Get<float>() and the like may be used on a float array only,
 * and read it without testing the type; Get<float, C>() only on a float array of exactly C
 * components, whose tuples it reads with a stride known to the compiler.
 */
class TupleReader
{
public:
  TupleReader() = default;
  explicit TupleReader(vtkDataArray* array)
  {
    if (!array)
    {
      return;
    }
    if (auto* floats = vtkFloatArray::SafeDownCast(array))
    {
      this->Floats = floats->GetPointer(0);
    }
    else if (auto* doubles = vtkDoubleArray::SafeDownCast(array))
    {
      this->Doubles = doubles->GetPointer(0);
    }
    else
    {
      this->Converted = vtkSmartPointer<vtkDoubleArray>::New();
      this->Converted->DeepCopy(array);
      this->Doubles = this->Converted->GetPointer(0);
    }
    this->Components = array->GetNumberOfComponents();
  }

  explicit operator bool() const { return this->Floats || this->Doubles; }

  // True for an empty reader or one of a float array (of exactly `components` components,
  // if that is given).
  bool EmptyOrFloat(int components = 0) const
  {
    return !this->Doubles && (!this->Floats || !components || this->Components == components);
  }

  template <typename ValueT = void, int Components = 0>
  double Get(vtkIdType tuple, int component) const
  {
    if constexpr (std::is_same<ValueT, float>::value)
    {
      return this->Floats[tuple * (Components ? Components : this->Components) + component];
    }
    const vtkIdType k = tuple * this->Components + component;
    return this->Floats ? this->Floats[k] : this->Doubles[k];
  }
  template <typename ValueT = void, int Components = 0>
  glm::dvec2 Vec2(vtkIdType tuple) const
  {
    return { this->Get<ValueT, Components>(tuple, 0), this->Get<ValueT, Components>(tuple, 1) };
  }
  template <typename ValueT = void, int Components = 0>
  glm::dvec3 Vec3(vtkIdType tuple) const
  {
    return { this->Get<ValueT, Components>(tuple, 0), this->Get<ValueT, Components>(tuple, 1),
      this->Get<ValueT, Components>(tuple, 2) };
  }
  template <typename ValueT = void>
  glm::dvec4 Vec4(vtkIdType tuple) const
  {
    return { this->Get<ValueT>(tuple, 0), this->Get<ValueT>(tuple, 1), this->Get<ValueT>(tuple, 2),
      this->Get<ValueT>(tuple, 3) };
  }

private:
  const float* Floats = nullptr;
  const double* Doubles = nullptr;
  int Components = 0;
  vtkSmartPointer<vtkDoubleArray> Converted;
};
}

#endif
