// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Private to vtkTangentFrames (not wrapped, not installed): what its stages share. The
 * stages, one header each, are the weld (vtkTangentFramesWeld.h), the triangle
 * classification (vtkTangentFramesClassify.h), the grouping of each vertex fan's corners
 * (vtkTangentFramesGrouping.h) and the frame per fan (vtkTangentFramesFans.h); the filter
 * runs them in that order. They follow MikkTSpace (M. S. Mikkelsen, "Simulation of
 * wrinkled surfaces revisited", MSc thesis, University of Copenhagen, 2008) as its
 * reference implementation computes it, decision for decision.
 */
#ifndef vtkTangentFramesCommon_h
#define vtkTangentFramesCommon_h

#include "DetailMappingLargeArray.h"
#include "DetailMappingOutOfMemory.h"
#include "DetailMappingTangentSpace.h"

#include "vtkArrayDispatch.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkFloatArray.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace detailmapping
{
namespace tangentframes
{
using Index = std::int32_t;

using detailmapping::LargeArray;
using detailmapping::NewLargeArray;

// Triangle flags, as MikkTSpace names them.
constexpr std::uint8_t Degenerate = 1;       // two corners at the same position
constexpr std::uint8_t GroupWithAny = 4;     // no usable texture mapping: joins any group
constexpr std::uint8_t OrientPreserving = 8; // positive texture area

// MikkTSpace's angular threshold is 180 degrees: cos(float(pi)) rounds to exactly -1.
constexpr float ThresholdCos = -1.0f;

//------------------------------------------------------------------------------
// Float arithmetic in the reference's order of operations, so that every decision it takes
// on a sign or an equality comes out the same here.
inline bool NotZero(float x)
{
  return std::fabs(x) > std::numeric_limits<float>::min();
}

inline float Dot(const glm::vec3& a, const glm::vec3& b)
{
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

inline glm::vec3 SafeNormalize(const glm::vec3& v)
{
  if (NotZero(v.x) || NotZero(v.y) || NotZero(v.z))
  {
    return v * (1.0f / std::sqrt(Dot(v, v)));
  }
  return v;
}

// acos(x) for x in [-1, 1] (NaN stays NaN), within 5e-7 rad of the exact value (std::acos on
// floats is within 2e-7): Abramowitz and Stegun's 4.4.46, in a fraction of std::acos's time.
// The frames move by as little, far below what matching the reference asks.
inline float Acos(float x)
{
  const float a = std::fabs(x);
  float p = -0.0012624911f;
  p = p * a + 0.0066700901f;
  p = p * a - 0.0170881256f;
  p = p * a + 0.0308918810f;
  p = p * a - 0.0501743046f;
  p = p * a + 0.0889789874f;
  p = p * a - 0.2145988016f;
  p = p * a + 1.5707963050f;
  const float r = std::sqrt(1.0f - a) * p;
  return x < 0 ? 3.14159265358979f - r : r;
}

inline bool SameFrame(const glm::vec4& a, const glm::vec4& b)
{
  return a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w;
}

inline bool Finite(const glm::vec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// A unit vector orthogonal to n, for corners whose frame is not finite: n's least axis made
// orthogonal to n. (Not Core's AnyPerpendicular, which crosses n with the x or y axis and
// so gives other vectors: the output would change.)
inline glm::vec3 AnyTangent(const glm::vec3& n)
{
  const float length = std::sqrt(Dot(n, n));
  if (!std::isfinite(length) || !NotZero(length))
  {
    return glm::vec3(1, 0, 0);
  }
  const glm::vec3 unit = n / length;
  const glm::vec3 a = glm::abs(unit);
  const glm::vec3 axis = a.x <= a.y && a.x <= a.z
    ? glm::vec3(1, 0, 0)
    : (a.y <= a.z ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 1));
  return glm::normalize(axis - Dot(axis, unit) * unit);
}

//------------------------------------------------------------------------------
// A read-only float view of a data array: the array's own memory when it already holds
// floats (no copy: the stages read it directly, which is the fast path), a converted copy
// of the first `components` components otherwise. The copy converts each value through
// double, as vtkDataArray::GetComponent does, so that every array type gives the floats it
// always gave.
class FloatView
{
public:
  FloatView(vtkDataArray* array, int components)
  {
    auto* floats = vtkFloatArray::SafeDownCast(array);
    if (floats)
    {
      this->Data = floats->GetPointer(0);
      this->Stride = floats->GetNumberOfComponents();
      return;
    }
    this->Copy.resize(static_cast<size_t>(array->GetNumberOfTuples()) * components);
    this->Stride = components;
    CopyWorker worker{ this->Copy.data(), components };
    if (!vtkArrayDispatch::Dispatch::Execute(array, worker))
    {
      worker(array); // an array type the dispatcher does not list
    }
    this->Data = this->Copy.data();
  }

  glm::vec3 Vec3(vtkIdType i) const
  {
    const float* p = this->Data + i * this->Stride;
    return glm::vec3(p[0], p[1], p[2]);
  }
  glm::vec2 Vec2(vtkIdType i) const
  {
    const float* p = this->Data + i * this->Stride;
    return glm::vec2(p[0], p[1]);
  }
  const float* Pointer(vtkIdType i) const { return this->Data + i * this->Stride; }

private:
  struct CopyWorker
  {
    float* Out;
    int Components;

    template <typename ArrayT>
    void operator()(ArrayT* array) const
    {
      const auto tuples = vtk::DataArrayTupleRange(array);
      float* out = this->Out;
      const int components = this->Components;
      detailmapping::For(0, tuples.size(),
        [&](vtkIdType begin, vtkIdType end)
        {
          for (vtkIdType i = begin; i < end; ++i)
          {
            const auto tuple = tuples[i];
            for (int c = 0; c < components; ++c)
            {
              out[i * components + c] = static_cast<float>(static_cast<double>(tuple[c]));
            }
          }
        });
    }
  };

  const float* Data = nullptr;
  int Stride = 0;
  std::vector<float> Copy;
};

//------------------------------------------------------------------------------
// The input of the stages: the triangle mesh's points with their float views.
struct MeshView
{
  vtkIdType NumberOfPoints = 0;
  vtkIdType NumberOfTriangles = 0;
  const FloatView* Points = nullptr;
  const FloatView* Normals = nullptr;
  const FloatView* TCoords = nullptr;
};
}
}

#endif
