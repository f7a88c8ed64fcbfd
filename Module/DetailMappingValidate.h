// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Checks at the door: every filter runs these on its inputs and settings before any SMP
// loop, so that no array length, cell id or setting from the input is trusted later. Each
// returns an empty string when the input is sound, else a one-line reason for
// vtkErrorMacro (the filter then returns 0 with an empty output).
#ifndef DetailMappingValidate_h
#define DetailMappingValidate_h

#include "DetailMappingOutOfMemory.h" // For detailmapping::For
#include "vtkCellArray.h"             // For vtkCellArray
#include "vtkDataArray.h"             // For vtkDataArray
#include "vtkImageData.h"             // For vtkImageData
#include "vtkPointData.h"             // For vtkPointData
#include "vtkPolyData.h"              // For vtkPolyData

#include <atomic>
#include <cmath>
#include <sstream>
#include <string>

namespace detailmapping
{
// `array` (named `what` in the message) has at least `tuples` tuples of at least
// `components` components. A null array passes: whether it is required is the filter's
// business.
inline std::string CheckPointArray(
  vtkAbstractArray* array, vtkIdType tuples, int components, const char* what)
{
  if (!array)
  {
    return {};
  }
  std::ostringstream why;
  const char* name = array->GetName() ? array->GetName() : "(unnamed)";
  if (array->GetNumberOfComponents() < components)
  {
    why << "The " << what << " array \"" << name << "\" has " << array->GetNumberOfComponents()
        << " component(s); " << components << " are needed.";
  }
  else if (array->GetNumberOfTuples() < tuples)
  {
    why << "The " << what << " array \"" << name << "\" has " << array->GetNumberOfTuples()
        << " tuples for " << tuples << " points.";
  }
  return why.str();
}

// Every point array of `data` covers its `tuples` points (a filter that copies point data
// reads them all).
inline std::string CheckAllPointArrays(vtkPointData* data, vtkIdType tuples)
{
  for (int a = 0; data && a < data->GetNumberOfArrays(); ++a)
  {
    std::string why = CheckPointArray(data->GetAbstractArray(a), tuples, 1, "point");
    if (!why.empty())
    {
      return why;
    }
  }
  return {};
}

namespace detail
{
// Whether test(i) holds for some i in [begin, end), tested for every i on vtkSMPTools'
// threads.
template <typename Test>
bool AnyOf(vtkIdType begin, vtkIdType end, const Test& test)
{
  std::atomic<bool> any(false);
  detailmapping::For(begin, end,
    [&](vtkIdType first, vtkIdType last)
    {
      bool found = false;
      for (vtkIdType i = first; i < last; ++i)
      {
        found |= test(i);
      }
      if (found)
      {
        any = true;
      }
    });
  return any;
}

template <typename ArrayT>
std::string CheckCells(ArrayT* offsets, ArrayT* connectivity, vtkIdType numberOfPoints,
  vtkIdType minimumSize, const char* kind)
{
  const auto* o = offsets->GetPointer(0);
  const auto* c = connectivity->GetPointer(0);
  const vtkIdType numberOfOffsets = offsets->GetNumberOfValues();
  const vtkIdType size = connectivity->GetNumberOfValues();
  std::ostringstream why;
  if (numberOfOffsets == 0)
  {
    return size == 0 ? std::string() : std::string("The cell offsets are empty.");
  }
  if (o[0] != 0 || o[numberOfOffsets - 1] != size)
  {
    why << "The cell offsets do not span the connectivity (" << size << " ids).";
    return why.str();
  }
  // Passes with no early exit, threaded and vectorized; the slow search runs only on failure.
  if (AnyOf(1, numberOfOffsets,
        [o, minimumSize](vtkIdType i) { return o[i] - o[i - 1] < minimumSize; }))
  {
    for (vtkIdType i = 1; i < numberOfOffsets; ++i)
    {
      if (o[i] < o[i - 1])
      {
        why << "The cell offsets decrease at cell " << i - 1 << ".";
        return why.str();
      }
      if (o[i] - o[i - 1] < minimumSize)
      {
        why << "Cell " << i - 1 << " is a " << kind << " of " << o[i] - o[i - 1]
            << " point(s); it needs at least " << minimumSize << ".";
        return why.str();
      }
    }
  }
  const bool bad =
    AnyOf(0, size, [c, numberOfPoints](vtkIdType i) { return c[i] < 0 || c[i] >= numberOfPoints; });
  if (bad)
  {
    for (vtkIdType i = 0; i < size; ++i)
    {
      if (c[i] < 0 || c[i] >= numberOfPoints)
      {
        why << "A cell has point id " << c[i] << ", out of range for " << numberOfPoints
            << " points.";
        break;
      }
    }
  }
  return why.str();
}
}

// Every cell of `cells` has offsets in order, at least `minimumSize` points (a `kind`, for
// the message) and point ids in [0, numberOfPoints). vtkPolyData cannot build its cell map
// from a polygon or strip of fewer than 3 points, a line of fewer than 2 or an empty vertex
// cell, and VTK's filters that need that map (vtkPolyDataNormals) then read a null pointer.
inline std::string CheckCellIds(vtkCellArray* cells, vtkIdType numberOfPoints,
  vtkIdType minimumSize = 1, const char* kind = "cell")
{
  if (!cells)
  {
    return {};
  }
  return cells->IsStorage64Bit()
    ? detail::CheckCells(cells->GetOffsetsArray64(), cells->GetConnectivityArray64(),
        numberOfPoints, minimumSize, kind)
    : detail::CheckCells(cells->GetOffsetsArray32(), cells->GetConnectivityArray32(),
        numberOfPoints, minimumSize, kind);
}

// A mesh's point arrays cover its points, and (unless `cells` is false, for a filter that
// passes the cells through without reading them) its verts, lines, polys and strips name
// only its points and have enough of them.
inline std::string CheckPolyData(vtkPolyData* mesh, bool cells = true)
{
  if (!mesh)
  {
    return {};
  }
  const vtkIdType n = mesh->GetNumberOfPoints();
  std::string why = CheckAllPointArrays(mesh->GetPointData(), n);
  if (!cells)
  {
    return why;
  }
  why = why.empty() ? CheckCellIds(mesh->GetVerts(), n, 1, "vertex cell") : why;
  why = why.empty() ? CheckCellIds(mesh->GetLines(), n, 2, "line") : why;
  why = why.empty() ? CheckCellIds(mesh->GetPolys(), n, 3, "polygon") : why;
  why = why.empty() ? CheckCellIds(mesh->GetStrips(), n, 3, "strip") : why;
  return why;
}

// An image's point arrays (its scalars among them) cover its extent.
inline std::string CheckImage(vtkImageData* image)
{
  if (!image)
  {
    return {};
  }
  return CheckAllPointArrays(image->GetPointData(), image->GetNumberOfPoints());
}

// A setting named `name` is finite and in [low, high].
inline std::string CheckSetting(const char* name, double value, double low, double high)
{
  if (std::isfinite(value) && value >= low && value <= high)
  {
    return {};
  }
  std::ostringstream why;
  why << name << " is " << value << "; it must be finite and in [" << low << ", " << high << "].";
  return why.str();
}
}

#endif
