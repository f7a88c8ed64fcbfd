// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkWarpByHeightMap.h"

#include "DetailMappingHeightField.h"
#include "DetailMappingLargeArray.h"
#include "DetailMappingTangentSpace.h"
#include "DetailMappingTupleReader.h"
#include "DetailMappingValidate.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

vtkStandardNewMacro(vtkWarpByHeightMap);

namespace
{
using detailmapping::TupleReader;

// The displaced tangents count as parallel (or zero) where |P' x Q'|^2 <= this times
// |P'|^2 |Q'|^2, a sine of 1e-12: below it P' x Q' is mostly rounding error.
constexpr double ParallelTangentsSine2 = 1e-24;

// The name vtkTangentFrames gives its 3-component tangents (its VTKTangentsArrayName
// default, the name vtkPolyDataTangents uses).
constexpr const char* VTKTangentsArrayName = "Tangents";

// Progress is reported and abort checked this many times over the points, ...
constexpr vtkIdType ProgressSteps = 10;
// ... in blocks of at least this many points, so that small inputs run as one block and a
// block keeps both threads busy for longer than it takes to start them.
constexpr vtkIdType MinimumBlockSize = 65536;

// The point array if it has at least `components` components and a tuple for every point.
vtkDataArray* ValidPointArray(vtkDataArray* array, int components, vtkIdType numberOfPoints)
{
  return array && array->GetNumberOfComponents() >= components &&
      array->GetNumberOfTuples() >= numberOfPoints
    ? array
    : nullptr;
}

using Derivatives = detailmapping::LargeArray<glm::dvec4>;

// The area-weighted average, over the triangles (of polygons and strips) around each
// point, of the triangles' derivatives d/du and d/dv of (P, h); h is 0 without heights.
// Points without a triangle of non-degenerate UVs get zeros. False when out of memory.
// The points are split into one contiguous range per thread; each thread reads every
// cell but works only on the triangles that touch its range, and adds only to its points,
// so no two threads write the same point.
bool AverageTriangleDerivatives(vtkPolyData* input, const TupleReader& points,
  const TupleReader& tcoords, const TupleReader& heights, double midLevel, Derivatives& du,
  Derivatives& dv)
{
  const vtkIdType n = input->GetNumberOfPoints();
  du = detailmapping::NewLargeArray<glm::dvec4>(n);
  dv = detailmapping::NewLargeArray<glm::dvec4>(n);
  auto weights = detailmapping::NewLargeArray<double>(n);
  if (!du || !dv || !weights)
  {
    return false;
  }
  auto vertex = [&](vtkIdType id)
  {
    double h = 0.0;
    if (heights)
    {
      h = heights.Get(id, 0);
      h = std::isfinite(h) ? h : midLevel;
    }
    return glm::dvec4(points.Vec3(id), h);
  };
  const vtkIdType pieces = std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
  vtkSMPTools::For(0, pieces, 1,
    [&](vtkIdType firstPiece, vtkIdType lastPiece)
    {
      for (vtkIdType piece = firstPiece; piece < lastPiece; ++piece)
      {
        const vtkIdType lo = n * piece / pieces, hi = n * (piece + 1) / pieces;
        auto mine = [lo, hi](vtkIdType id) { return id >= lo && id < hi; };
        std::fill(du.get() + lo, du.get() + hi, glm::dvec4(0.0));
        std::fill(dv.get() + lo, dv.get() + hi, glm::dvec4(0.0));
        std::fill(weights.get() + lo, weights.get() + hi, 0.0);
        auto addTriangle = [&](vtkIdType a, vtkIdType b, vtkIdType c)
        {
          if (!mine(a) && !mine(b) && !mine(c))
          {
            return;
          }
          const glm::dvec4 p0 = vertex(a), p1 = vertex(b), p2 = vertex(c);
          glm::dvec4 dPdu, dPdv;
          if (!detailmapping::TriangleDerivatives(
                p0, p1, p2, tcoords.Vec2(a), tcoords.Vec2(b), tcoords.Vec2(c), dPdu, dPdv))
          {
            return;
          }
          const double area =
            0.5 * glm::length(glm::cross(glm::dvec3(p1 - p0), glm::dvec3(p2 - p0)));
          if (!(area > 0.0) || !std::isfinite(area + glm::dot(dPdu, dPdu) + glm::dot(dPdv, dPdv)))
          {
            return;
          }
          for (const vtkIdType id : { a, b, c })
          {
            if (mine(id))
            {
              du[id] += area * dPdu;
              dv[id] += area * dPdv;
              weights[id] += area;
            }
          }
        };
        vtkIdType size;
        const vtkIdType* ids;
        auto polys = vtk::TakeSmartPointer(input->GetPolys()->NewIterator());
        for (polys->GoToFirstCell(); !polys->IsDoneWithTraversal(); polys->GoToNextCell())
        {
          polys->GetCurrentCell(size, ids);
          for (vtkIdType k = 1; k + 1 < size; ++k)
          {
            addTriangle(ids[0], ids[k], ids[k + 1]);
          }
        }
        auto strips = vtk::TakeSmartPointer(input->GetStrips()->NewIterator());
        for (strips->GoToFirstCell(); !strips->IsDoneWithTraversal(); strips->GoToNextCell())
        {
          strips->GetCurrentCell(size, ids);
          for (vtkIdType k = 0; k + 2 < size; ++k)
          {
            addTriangle(ids[k], ids[k + 1], ids[k + 2]);
          }
        }
        for (vtkIdType id = lo; id < hi; ++id)
        {
          if (weights[id] > 0.0)
          {
            du[id] /= weights[id];
            dv[id] /= weights[id];
          }
        }
      }
    });
  return true;
}

// Everything the per-point work reads and writes.
struct WarpWork
{
  TupleReader Normals;
  TupleReader TCoords; // texture mode
  TupleReader Scalars; // point-scalar mode
  TupleReader DPdu;    // the input's dPdu/dPdv, if any
  TupleReader DPdv;
  const glm::dvec4* DU = nullptr; // or else the triangles' averages (w: h_u, h_v)
  const glm::dvec4* DV = nullptr;
  detailmapping::HeightField Field;
  bool Texture = true;
  double Scale = 1.0;
  double Mid = 0.0;
  bool Recompute = false;
  bool Frames = false;
  float* OutNormals = nullptr;
  float* OutTangents = nullptr;
  float* OutDPdu = nullptr;
  float* OutDPdv = nullptr;
  float* OutHeight = nullptr;
  std::atomic<vtkIdType> NonFiniteCoordinates{ 0 };
  std::atomic<vtkIdType> NonFiniteHeights{ 0 };

  // The heights and normals (and frames) of up to Size consecutive points, computed a step
  // at a time over all of them, in arrays of one value per point: the steps without
  // branches are vectorized by the compiler, the others overlap the latencies of
  // consecutive points.
  // With n = N / |N|, the displaced tangents are a = P + s h_u n and b = Q + s h_v n, where
  // P and Q are dP/du and dP/dv made tangent to n, and the normal is a x b normalized. That
  // is computed here scaled by |N|^4, with P' = |N|^2 P and Q' = |N|^2 Q:
  //   |N|^4 (a x b) = P' x Q' + |N| s (h_v P' x N - h_u Q' x N),
  // which needs one square root before the final normalization and no division. Where
  // the tangents are (nearly) parallel or zero in the tangent plane,
  // |P' x Q'| <= 1e-12 |P'| |Q'| (see ParallelTangentsSine2), the normal is n; where N is
  // zero or not finite, it is N.
  struct FrameBatch
  {
    static constexpr int Size = detailmapping::HeightField::BatchSize;
    // Input: the normal N, dP/du, dP/dv and (h, h_u, h_v) of each point.
    double N[3][Size];
    double U[3][Size];
    double V[3][Size];
    double H[Size];
    double Hu[Size];
    double Hv[Size];
    // Output: |N|^2 and |N|, P' and Q', the handedness (where the tangents give the
    // normal, or else 1) and the unit normal, first as Handedness / sqrt(Radicand) * Normal.
    double NN[Size];
    double Length[Size];
    double P[3][Size];
    double Q[3][Size];
    double Handedness[Size];
    double Radicand[Size];
    double Normal[3][Size];
  };

  // (h, h_u, h_v) of the points first .. first + count - 1 into the batch: from the map at
  // the texture coordinates (Mode and WrapMode are the field's), or from the point scalars.
  // ValueT is float when every input array read is float or absent.
  template <bool Texture, detailmapping::Interpolation Mode, detailmapping::Wrap WrapMode,
    typename ValueT>
  void Heights(vtkIdType first, int count, FrameBatch& f, vtkIdType& badCoordinates,
    vtkIdType& badHeights) const
  {
    if constexpr (Texture)
    {
      // U[0] and U[1] hold the coordinates, and finite ones for the bad ones.
      bool bad[FrameBatch::Size];
      for (int k = 0; k < count; ++k)
      {
        const double u = this->TCoords.Get<ValueT>(first + k, 0);
        const double v = this->TCoords.Get<ValueT>(first + k, 1);
        bad[k] = !(std::isfinite(u) && std::isfinite(v));
        f.U[0][k] = bad[k] ? 0.0 : u;
        f.U[1][k] = bad[k] ? 0.0 : v;
      }
      this->Field.SampleWithDerivatives<Mode, WrapMode>(count, f.U[0], f.U[1], f.H, f.Hu, f.Hv);
      for (int k = 0; k < count; ++k)
      {
        if (bad[k])
        {
          ++badCoordinates;
          f.H[k] = this->Mid, f.Hu[k] = f.Hv[k] = 0.0;
        }
      }
      return;
    }
    for (int k = 0; k < count; ++k)
    {
      const vtkIdType id = first + k;
      f.H[k] = this->Scalars.Get<ValueT>(id, 0);
      if (!std::isfinite(f.H[k]))
      {
        ++badHeights;
        f.H[k] = this->Mid;
      }
      f.Hu[k] = this->DU ? this->DU[id].w : 0.0;
      f.Hv[k] = this->DU ? this->DV[id].w : 0.0;
    }
  }

  // Fills the batch's input with the points first .. first + count - 1 (heights already in).
  template <typename ValueT>
  void GatherFrames(vtkIdType first, int count, FrameBatch& f) const
  {
    for (int k = 0; k < count; ++k)
    {
      const vtkIdType id = first + k;
      const glm::dvec3 pu = this->DPdu ? this->DPdu.Vec3<ValueT>(id) : glm::dvec3(this->DU[id]);
      const glm::dvec3 pv = this->DPdv ? this->DPdv.Vec3<ValueT>(id) : glm::dvec3(this->DV[id]);
      for (int i = 0; i < 3; ++i)
      {
        f.N[i][k] = this->Normals.Get<ValueT>(id, i);
        f.U[i][k] = pu[i];
        f.V[i][k] = pv[i];
      }
    }
  }

  // Loops without branches, so that they are vectorized (square roots too: this file is
  // compiled without errno for math functions).
  DETAILMAPPING_VECTORIZED void ComputeFrames(int count, FrameBatch& f) const
  {
    for (int k = 0; k < count; ++k)
    {
      f.NN[k] = f.N[0][k] * f.N[0][k] + f.N[1][k] * f.N[1][k] + f.N[2][k] * f.N[2][k];
      f.Length[k] = std::sqrt(f.NN[k]);
    }
    constexpr double huge = std::numeric_limits<double>::max();
    for (int k = 0; k < count; ++k)
    {
      const double nx = f.N[0][k], ny = f.N[1][k], nz = f.N[2][k];
      const double nn = f.NN[k];
      const double length = f.Length[k];
      const double un = f.U[0][k] * nx + f.U[1][k] * ny + f.U[2][k] * nz;
      const double vn = f.V[0][k] * nx + f.V[1][k] * ny + f.V[2][k] * nz;
      const double px = nn * f.U[0][k] - un * nx, py = nn * f.U[1][k] - un * ny,
                   pz = nn * f.U[2][k] - un * nz;
      const double qx = nn * f.V[0][k] - vn * nx, qy = nn * f.V[1][k] - vn * ny,
                   qz = nn * f.V[2][k] - vn * nz;
      // P' x Q' (along N), P' x N and Q' x N.
      const double ax = py * qz - qy * pz, ay = pz * qx - qz * px, az = px * qy - qx * py;
      const double bx = py * nz - ny * pz, by = pz * nx - nz * px, bz = px * ny - nx * py;
      const double dx = qy * nz - ny * qz, dy = qz * nx - nz * qx, dz = qx * ny - nx * qy;
      const double ls = length * this->Scale;
      const double hu = f.Hu[k], hv = f.Hv[k];
      const double cx = ax + ls * (hv * bx - hu * dx), cy = ay + ls * (hv * by - hu * dy),
                   cz = az + ls * (hv * bz - hu * dz);
      const double cc = cx * cx + cy * cy + cz * cz;
      const double pp = px * px + py * py + pz * pz;
      const double qq = qx * qx + qy * qy + qz * qz;
      const double aa = ax * ax + ay * ay + az * az;
      const bool valid = (nn > 0.0) & (nn <= huge);
      const bool tilted = valid & (aa > ParallelTangentsSine2 * pp * qq) & (cc <= huge);
      const double handedness = ax * nx + ay * ny + az * nz < 0.0 ? -1.0 : 1.0;
      f.Normal[0][k] = tilted ? cx : nx;
      f.Normal[1][k] = tilted ? cy : ny;
      f.Normal[2][k] = tilted ? cz : nz;
      f.Handedness[k] = tilted ? handedness : 1.0;
      f.Radicand[k] = tilted ? cc : (valid ? nn : 1.0);
      f.P[0][k] = px, f.P[1][k] = py, f.P[2][k] = pz;
      f.Q[0][k] = qx, f.Q[1][k] = qy, f.Q[2][k] = qz;
    }
    for (int k = 0; k < count; ++k)
    {
      const double scale = f.Handedness[k] / std::sqrt(f.Radicand[k]);
      for (int i = 0; i < 3; ++i)
      {
        f.Normal[i][k] *= scale;
      }
    }
  }

  // Writes the batch's normals (and frames) out.
  void ScatterFrames(vtkIdType first, int count, const FrameBatch& f) const
  {
    for (int k = 0; k < count; ++k)
    {
      float* on = this->OutNormals + 3 * (first + k);
      for (int i = 0; i < 3; ++i)
      {
        on[i] = static_cast<float>(f.Normal[i][k]);
      }
    }
    if (!this->Frames)
    {
      return;
    }
    for (int k = 0; k < count; ++k)
    {
      const vtkIdType id = first + k;
      const glm::dvec3 N(f.N[0][k], f.N[1][k], f.N[2][k]);
      const glm::dvec3 normal(f.Normal[0][k], f.Normal[1][k], f.Normal[2][k]);
      const double nn = f.NN[k];
      glm::dvec3 a(0.0), b(0.0);
      if (nn > 0.0 && std::isfinite(nn))
      {
        const double length = f.Length[k];
        a = glm::dvec3(f.P[0][k], f.P[1][k], f.P[2][k]) * (1.0 / nn) +
          (this->Scale * f.Hu[k] / length) * N;
        b = glm::dvec3(f.Q[0][k], f.Q[1][k], f.Q[2][k]) * (1.0 / nn) +
          (this->Scale * f.Hv[k] / length) * N;
      }
      const glm::dvec3 flat = a - glm::dot(a, normal) * normal;
      const double fl = glm::length(flat);
      const glm::dvec3 t =
        fl > 0.0 && std::isfinite(fl) ? flat / fl : detailmapping::AnyPerpendicular(normal);
      float* ot = this->OutTangents + 4 * id;
      float* ou = this->OutDPdu + 3 * id;
      float* ov = this->OutDPdv + 3 * id;
      for (int i = 0; i < 3; ++i)
      {
        ot[i] = static_cast<float>(t[i]);
        ou[i] = static_cast<float>(a[i]);
        ov[i] = static_cast<float>(b[i]);
      }
      ot[3] = static_cast<float>(f.Handedness[k]);
    }
  }

  // The points begin .. end - 1, with a loop compiled for each height source, normal mode,
  // sampling mode and, for all-float input, the value type.
  template <typename PointT>
  void Run(const PointT* in, PointT* out, vtkIdType begin, vtkIdType end)
  {
    const bool allFloat = this->Normals.EmptyOrFloat() && this->TCoords.EmptyOrFloat() &&
      this->Scalars.EmptyOrFloat() && this->DPdu.EmptyOrFloat() && this->DPdv.EmptyOrFloat();
    auto loop = [&](auto texture, auto recompute)
    {
      constexpr bool Texture = decltype(texture)::value;
      constexpr bool Recompute = decltype(recompute)::value;
      auto typed = [&](auto mode, auto wrap)
      {
        constexpr auto Mode = decltype(mode)::value;
        constexpr auto WrapMode = decltype(wrap)::value;
        allFloat ? this->Loop<Texture, Recompute, Mode, WrapMode, float>(in, out, begin, end)
                 : this->Loop<Texture, Recompute, Mode, WrapMode, void>(in, out, begin, end);
      };
      if constexpr (Texture)
      {
        this->Field.WithModes(typed);
      }
      else
      {
        typed(std::integral_constant<detailmapping::Interpolation,
                detailmapping::Interpolation::Linear>(),
          std::integral_constant<detailmapping::Wrap, detailmapping::Wrap::Repeat>());
      }
    };
    using True = std::true_type;
    using False = std::false_type;
    if (this->Texture)
    {
      this->Recompute ? loop(True(), True()) : loop(True(), False());
    }
    else
    {
      this->Recompute ? loop(False(), True()) : loop(False(), False());
    }
  }

  // Points are done in batches: the heights and positions of the batch, then its normals.
  template <bool Texture, bool Recompute, detailmapping::Interpolation Mode,
    detailmapping::Wrap WrapMode, typename ValueT, typename PointT>
  void Loop(const PointT* in, PointT* out, vtkIdType begin, vtkIdType end)
  {
    FrameBatch frames;
    vtkIdType badCoordinates = 0;
    vtkIdType badHeights = 0;
    for (vtkIdType first = begin; first < end; first += FrameBatch::Size)
    {
      const int count = static_cast<int>(std::min<vtkIdType>(end - first, FrameBatch::Size));
      this->Heights<Texture, Mode, WrapMode, ValueT>(
        first, count, frames, badCoordinates, badHeights);
      for (int k = 0; k < count; ++k)
      {
        const vtkIdType id = first + k;
        const glm::dvec3 N = this->Normals.Vec3<ValueT>(id);
        const double d = this->Scale * (frames.H[k] - this->Mid);
        for (int i = 0; i < 3; ++i)
        {
          out[3 * id + i] = static_cast<PointT>(in[3 * id + i] + d * N[i]);
        }
        if (this->OutHeight)
        {
          this->OutHeight[id] = static_cast<float>(frames.H[k]);
        }
      }
      if constexpr (Recompute)
      {
        this->GatherFrames<ValueT>(first, count, frames);
        this->ComputeFrames(count, frames);
        this->ScatterFrames(first, count, frames);
      }
    }
    this->NonFiniteCoordinates += badCoordinates;
    this->NonFiniteHeights += badHeights;
  }
};

// A new float or double array of n tuples whose memory comes from
// detailmapping::AllocateLarge(), or null when there is not enough memory.
template <typename ArrayT>
vtkSmartPointer<ArrayT> NewLargeDataArray(const char* name, int components, vtkIdType n)
{
  const vtkIdType values = n * components;
  auto* memory = detailmapping::NewLargeArray<typename ArrayT::ValueType>(values).release();
  if (!memory)
  {
    return nullptr;
  }
  return detailmapping::AdoptLarge<ArrayT>(memory, n, components, name);
}

// The steps of vtkWarpByHeightMap::RequestData, in order. Each one that can fail reports why
// (on `self`) and returns false.

// Texture mode: the height map on port 1, read through `sampler`, at the texture
// coordinates. Point-scalar mode: the scalars. Into `work`.
bool SetUpHeightSource(vtkWarpByHeightMap* self, vtkImageData* image, vtkDataArray* tcoords,
  vtkDataArray* scalars, vtkHeightFieldSampler* sampler, WarpWork& work)
{
  work.Texture = self->GetHeightSource() == vtkWarpByHeightMap::TEXTURE;
  work.Scale = self->GetHeightScale();
  work.Mid = self->GetMidLevel();
  if (!work.Texture)
  {
    if (!scalars)
    {
      vtkErrorWithObjectMacro(self,
        "Point-scalar mode: the input has no point scalars (one per point) to "
        "take the heights from.");
      return false;
    }
    return true;
  }
  if (!image)
  {
    vtkErrorWithObjectMacro(self,
      "No height map on input port 1: connect one with SetHeightMapConnection() or "
      "SetHeightMapData(), or use SetHeightSourceToPointScalars().");
    return false;
  }
  if (!tcoords)
  {
    vtkErrorWithObjectMacro(self,
      "The input has no texture coordinates (2 components, one per point) to "
      "sample the height map at.");
    return false;
  }
  sampler->SetComponent(self->GetHeightComponent());
  sampler->SetInterpolation(self->GetInterpolation());
  sampler->SetWrap(self->GetWrap());
  sampler->SetNaNReplacement(self->GetMidLevel());
  if (!sampler->SetImage(image, self))
  {
    return false;
  }
  if (sampler->GetNumberOfNaNTexels() > 0)
  {
    vtkWarningWithObjectMacro(self,
      "The height map has " << sampler->GetNumberOfNaNTexels()
                            << " NaN texel(s): they are treated as MidLevel ("
                            << self->GetMidLevel() << ").");
  }
  work.Field = sampler->GetField();
  return true;
}

// The input's point normals, or else normals computed with vtkPolyDataNormals (null, after
// an error, when there are no polygons to compute them from).
vtkSmartPointer<vtkDataArray> BaseNormals(vtkWarpByHeightMap* self, vtkPolyData* input)
{
  const vtkIdType numPts = input->GetNumberOfPoints();
  vtkSmartPointer<vtkDataArray> normals =
    ValidPointArray(input->GetPointData()->GetNormals(), 3, numPts);
  if (normals)
  {
    return normals;
  }
  vtkWarningWithObjectMacro(
    self, "The input has no point normals: computing them with vtkPolyDataNormals.");
  vtkNew<vtkPolyData> copy;
  copy->ShallowCopy(input);
  vtkNew<vtkPolyDataNormals> computer;
  computer->SetInputData(copy);
  computer->SplittingOff();
  computer->ConsistencyOff();
  computer->ComputeCellNormalsOff();
  computer->Update();
  normals = ValidPointArray(computer->GetOutput()->GetPointData()->GetNormals(), 3, numPts);
  if (!normals)
  {
    vtkErrorWithObjectMacro(
      self, "The input has no point normals and no polygons to compute them from.");
    return nullptr;
  }
  normals->SetName("Normals");
  return normals;
}

// Whether the displaced normals can be computed: RecomputeNormals, and texture coordinates
// in point-scalar mode (warnings where a setting cannot be honoured).
bool CanRecomputeNormals(vtkWarpByHeightMap* self, bool texture, vtkDataArray* tcoords)
{
  bool recompute = self->GetRecomputeNormals();
  if (recompute && !texture && !tcoords)
  {
    vtkWarningWithObjectMacro(self,
      "Point-scalar mode without texture coordinates: the normals of the displaced "
      "surface cannot be computed; the input normals pass through.");
    recompute = false;
  }
  if (self->GetOutputTangentFrames() && !recompute)
  {
    vtkWarningWithObjectMacro(self,
      "OutputTangentFrames needs RecomputeNormals (and, in point-scalar mode, "
      "texture coordinates): no tangent frames are written.");
  }
  return recompute;
}

// The input's points if they are a float or double array, or else a double copy: the
// points are worked on, and output, in that type.
vtkSmartPointer<vtkPoints> FloatOrDoublePoints(vtkPolyData* input)
{
  vtkSmartPointer<vtkPoints> points = input->GetPoints();
  if (vtkFloatArray::SafeDownCast(points->GetData()) ||
    vtkDoubleArray::SafeDownCast(points->GetData()))
  {
    return points;
  }
  vtkNew<vtkDoubleArray> converted;
  converted->DeepCopy(points->GetData());
  points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(converted);
  return points;
}

// What normal recomputation reads: the input's dP/du and dP/dv where it has both (texture
// mode), or else the triangles' averages (with h_u, h_v for point scalars) in du, dv.
bool SetUpDerivatives(vtkWarpByHeightMap* self, vtkPolyData* input, vtkPoints* inPoints,
  vtkDataArray* tcoords, vtkDataArray* scalars, const char* dPduName, const char* dPdvName,
  WarpWork& work, Derivatives& du, Derivatives& dv)
{
  const vtkIdType numPts = input->GetNumberOfPoints();
  vtkPointData* inPD = input->GetPointData();
  vtkDataArray* dPdu = ValidPointArray(inPD->GetArray(dPduName), 3, numPts);
  vtkDataArray* dPdv = ValidPointArray(inPD->GetArray(dPdvName), 3, numPts);
  if (dPdu && dPdv)
  {
    work.DPdu = TupleReader(dPdu);
    work.DPdv = TupleReader(dPdv);
  }
  if (dPdu && dPdv && work.Texture)
  {
    return true;
  }
  if (!AverageTriangleDerivatives(input, TupleReader(inPoints->GetData()), TupleReader(tcoords),
        TupleReader(scalars), self->GetMidLevel(), du, dv))
  {
    vtkErrorWithObjectMacro(self, "Out of memory for the tangents of " << numPts << " points.");
    return false;
  }
  work.DU = du.get();
  work.DV = dv.get();
  return true;
}

// The new arrays the warp writes.
struct WarpOutput
{
  vtkSmartPointer<vtkPoints> Points;
  vtkSmartPointer<vtkFloatArray> Normals, Tangents, DPdu, DPdv, Height;
};

// Allocates the output arrays (from detailmapping::AllocateLarge) and points `work` at them.
bool AllocateOutput(vtkWarpByHeightMap* self, vtkIdType numPts, int pointType,
  const char* normalsName, const char* tangentsName, const char* dPduName, const char* dPdvName,
  WarpWork& work, WarpOutput& out)
{
  vtkSmartPointer<vtkDataArray> points;
  if (pointType == VTK_FLOAT)
  {
    points = NewLargeDataArray<vtkFloatArray>("Points", 3, numPts);
  }
  else
  {
    points = NewLargeDataArray<vtkDoubleArray>("Points", 3, numPts);
  }
  if (work.Recompute)
  {
    out.Normals = NewLargeDataArray<vtkFloatArray>(normalsName, 3, numPts);
  }
  if (work.Frames)
  {
    out.Tangents = NewLargeDataArray<vtkFloatArray>(tangentsName, 4, numPts);
    out.DPdu = NewLargeDataArray<vtkFloatArray>(dPduName, 3, numPts);
    out.DPdv = NewLargeDataArray<vtkFloatArray>(dPdvName, 3, numPts);
  }
  if (self->GetOutputHeight())
  {
    out.Height = NewLargeDataArray<vtkFloatArray>("Height", 1, numPts);
  }
  if (!points || (work.Recompute && !out.Normals) ||
    (work.Frames && !(out.Tangents && out.DPdu && out.DPdv)) ||
    (self->GetOutputHeight() && !out.Height))
  {
    vtkErrorWithObjectMacro(self, "Out of memory for the output of " << numPts << " points.");
    return false;
  }
  out.Points = vtkSmartPointer<vtkPoints>::New();
  out.Points->SetData(points);
  work.OutNormals = out.Normals ? out.Normals->GetPointer(0) : nullptr;
  work.OutTangents = out.Tangents ? out.Tangents->GetPointer(0) : nullptr;
  work.OutDPdu = out.DPdu ? out.DPdu->GetPointer(0) : nullptr;
  work.OutDPdv = out.DPdv ? out.DPdv->GetPointer(0) : nullptr;
  work.OutHeight = out.Height ? out.Height->GetPointer(0) : nullptr;
  return true;
}

// Runs the work over all points with vtkSMPTools, in blocks between which progress is
// reported and abort is checked. False when aborted.
bool WarpInBlocks(
  vtkWarpByHeightMap* self, WarpWork& work, vtkPoints* inPoints, vtkPoints* outPoints)
{
  const vtkIdType numPts = inPoints->GetNumberOfPoints();
  const vtkIdType block = std::max<vtkIdType>(numPts / ProgressSteps + 1, MinimumBlockSize);
  for (vtkIdType begin = 0; begin < numPts; begin += block)
  {
    const vtkIdType end = std::min(numPts, begin + block);
    auto run = [&](auto* in, auto* out)
    {
      vtkSMPTools::For(
        begin, end, [&](vtkIdType first, vtkIdType last) { work.Run(in, out, first, last); });
    };
    if (inPoints->GetDataType() == VTK_FLOAT)
    {
      run(vtkFloatArray::SafeDownCast(inPoints->GetData())->GetPointer(0),
        vtkFloatArray::SafeDownCast(outPoints->GetData())->GetPointer(0));
    }
    else
    {
      run(vtkDoubleArray::SafeDownCast(inPoints->GetData())->GetPointer(0),
        vtkDoubleArray::SafeDownCast(outPoints->GetData())->GetPointer(0));
    }
    self->UpdateProgress(static_cast<double>(end) / numPts);
    if (self->GetAbortExecute())
    {
      return false;
    }
  }
  return true;
}

// Warnings for the points whose height was replaced by MidLevel.
void ReportNonFinite(vtkWarpByHeightMap* self, const WarpWork& work)
{
  if (work.NonFiniteCoordinates > 0)
  {
    vtkWarningWithObjectMacro(
      self, << work.NonFiniteCoordinates
            << " point(s) have non-finite texture coordinates: their height is MidLevel ("
            << self->GetMidLevel() << ").");
  }
  if (work.NonFiniteHeights > 0)
  {
    vtkWarningWithObjectMacro(self, << work.NonFiniteHeights
                                    << " point(s) have non-finite heights: they are "
                                       "treated as MidLevel ("
                                    << self->GetMidLevel() << ").");
  }
}

// Points the displacement left with a non-finite coordinate (NaN or infinite input
// points) are placed at the origin, and their computed normals, frames and heights given
// finite defaults, so that the output holds no NaN or infinity. Returns how many there were.
// A pass over the output that changes nothing where every point is finite.
vtkIdType RepairNonFinitePoints(const WarpOutput& out)
{
  vtkDataArray* points = out.Points->GetData();
  const vtkIdType n = points->GetNumberOfTuples();
  vtkIdType repaired = 0;
  auto scan = [&](auto* x)
  {
    for (vtkIdType p = 0; p < n; ++p)
    {
      if (std::isfinite(x[3 * p]) && std::isfinite(x[3 * p + 1]) && std::isfinite(x[3 * p + 2]))
      {
        continue;
      }
      ++repaired;
      x[3 * p] = x[3 * p + 1] = x[3 * p + 2] = 0;
      const double zero[4] = { 0.0, 0.0, 0.0, 1.0 };
      const double up[3] = { 0.0, 0.0, 1.0 };
      const double tangent[4] = { 1.0, 0.0, 0.0, 1.0 };
      if (out.Normals && p < out.Normals->GetNumberOfTuples())
      {
        out.Normals->SetTuple(p, up);
      }
      if (out.Tangents && p < out.Tangents->GetNumberOfTuples())
      {
        out.Tangents->SetTuple(p, tangent);
      }
      for (vtkFloatArray* array :
        { out.DPdu.GetPointer(), out.DPdv.GetPointer(), out.Height.GetPointer() })
      {
        if (array && p < array->GetNumberOfTuples())
        {
          array->SetTuple(p, zero);
        }
      }
    }
  };
  if (points->GetDataType() == VTK_FLOAT)
  {
    scan(static_cast<vtkFloatArray*>(points)->GetPointer(0));
  }
  else if (points->GetDataType() == VTK_DOUBLE)
  {
    scan(static_cast<vtkDoubleArray*>(points)->GetPointer(0));
  }
  return repaired;
}

// The output: the input's cells and data, the displaced points, and the new arrays.
void AssembleOutput(vtkPolyData* input, vtkDataArray* normals, const WarpWork& work,
  const WarpOutput& out, vtkPolyData* output)
{
  output->CopyStructure(input);
  output->SetPoints(out.Points);
  vtkPointData* outPD = output->GetPointData();
  outPD->CopyNormalsOff();
  outPD->PassData(input->GetPointData());
  outPD->SetNormals(work.Recompute ? out.Normals.GetPointer() : normals);
  if (work.Frames)
  {
    for (vtkFloatArray* array :
      { out.Tangents.GetPointer(), out.DPdu.GetPointer(), out.DPdv.GetPointer() })
    {
      outPD->RemoveArray(array->GetName());
      outPD->AddArray(array);
    }
    // No tangent array may describe the undisplaced surface: the 3-component tangents VTK's
    // own normal mapping reads (the active TANGENTS, and vtkTangentFrames' default name
    // "Tangents" should the attribute flag have been lost) are recomputed as the xyz of the
    // new 4-component tangents, under the same name.
    vtkDataArray* active = input->GetPointData()->GetTangents();
    std::vector<std::string> stale;
    if (active && active->GetName())
    {
      stale.emplace_back(active->GetName());
    }
    vtkDataArray* named = input->GetPointData()->GetArray(VTKTangentsArrayName);
    if (named && named != active && named->GetNumberOfComponents() == 3)
    {
      stale.emplace_back(VTKTangentsArrayName);
    }
    for (const std::string& name : stale)
    {
      if (name == out.Tangents->GetName() || name == out.DPdu->GetName() ||
        name == out.DPdv->GetName())
      {
        continue; // already replaced above
      }
      const vtkIdType numPts = out.Tangents->GetNumberOfTuples();
      vtkSmartPointer<vtkFloatArray> xyz =
        NewLargeDataArray<vtkFloatArray>(name.c_str(), 3, numPts);
      if (!xyz)
      {
        outPD->RemoveArray(name.c_str()); // out of memory: better none than a stale one
        continue;
      }
      const float* t4 = out.Tangents->GetPointer(0);
      float* t3 = xyz->GetPointer(0);
      vtkSMPTools::For(0, numPts,
        [&](vtkIdType first, vtkIdType last)
        {
          for (vtkIdType i = first; i < last; ++i)
          {
            t3[3 * i] = t4[4 * i];
            t3[3 * i + 1] = t4[4 * i + 1];
            t3[3 * i + 2] = t4[4 * i + 2];
          }
        });
      const bool wasActive = active && active->GetName() && name == active->GetName();
      outPD->RemoveArray(name.c_str());
      if (wasActive)
      {
        outPD->SetTangents(xyz);
      }
      else
      {
        outPD->AddArray(xyz);
      }
    }
  }
  if (out.Height)
  {
    outPD->RemoveArray("Height");
    outPD->AddArray(out.Height);
  }
  output->GetCellData()->PassData(input->GetCellData());
}
}

//------------------------------------------------------------------------------
vtkWarpByHeightMap::vtkWarpByHeightMap()
{
  this->SetNumberOfInputPorts(2);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
  this->SetTangentsArrayName("MikkTSpaceTangents");
  this->SetDPduArrayName("dPdu");
  this->SetDPdvArrayName("dPdv");
}

vtkWarpByHeightMap::~vtkWarpByHeightMap()
{
  this->SetTangentsArrayName(nullptr);
  this->SetDPduArrayName(nullptr);
  this->SetDPdvArrayName(nullptr);
}

//------------------------------------------------------------------------------
void vtkWarpByHeightMap::SetHeightMapConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

//------------------------------------------------------------------------------
void vtkWarpByHeightMap::SetHeightMapData(vtkImageData* image)
{
  this->SetInputData(1, image);
}

//------------------------------------------------------------------------------
int vtkWarpByHeightMap::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkWarpByHeightMap::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkImageData* image = vtkImageData::GetData(inputVector[1]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  const vtkIdType numPts = input->GetNumberOfPoints();
  std::string why = detailmapping::CheckPolyData(input);
  for (const std::string& more : { detailmapping::CheckImage(image),
         detailmapping::CheckSetting("HeightScale", this->HeightScale, -1e15, 1e15),
         detailmapping::CheckSetting("MidLevel", this->MidLevel, -1e15, 1e15) })
  {
    why = why.empty() ? more : why;
  }
  if (!why.empty())
  {
    vtkErrorMacro(<< why << " The output is empty.");
    output->Initialize();
    return 0;
  }
  if (numPts == 0)
  {
    output->ShallowCopy(input);
    return 1;
  }
  vtkPointData* inPD = input->GetPointData();
  vtkDataArray* tcoords = ValidPointArray(inPD->GetTCoords(), 2, numPts);
  vtkDataArray* scalars = this->HeightSource == TEXTURE
    ? nullptr
    : ValidPointArray(this->GetInputArrayToProcess(0, inputVector), 1, numPts);

  WarpWork work;
  vtkNew<vtkHeightFieldSampler> sampler;
  if (!SetUpHeightSource(this, image, tcoords, scalars, sampler, work))
  {
    return 0;
  }
  vtkSmartPointer<vtkDataArray> normals = BaseNormals(this, input);
  if (!normals)
  {
    return 0;
  }
  const bool recompute = CanRecomputeNormals(this, work.Texture, tcoords);
  vtkSmartPointer<vtkPoints> inPoints = FloatOrDoublePoints(input);
  const char* tangentsName = this->TangentsArrayName ? this->TangentsArrayName : "";
  const char* dPduName = this->DPduArrayName ? this->DPduArrayName : "";
  const char* dPdvName = this->DPdvArrayName ? this->DPdvArrayName : "";
  Derivatives du, dv;
  if (recompute &&
    !SetUpDerivatives(this, input, inPoints, tcoords, scalars, dPduName, dPdvName, work, du, dv))
  {
    return 0;
  }

  work.Normals = TupleReader(normals);
  work.TCoords = TupleReader(tcoords);
  work.Scalars = TupleReader(scalars);
  work.Recompute = recompute;
  work.Frames = recompute && this->OutputTangentFrames;
  WarpOutput out;
  if (!AllocateOutput(this, numPts, inPoints->GetDataType(),
        normals->GetName() ? normals->GetName() : "Normals", tangentsName, dPduName, dPdvName, work,
        out))
  {
    return 0;
  }
  if (!WarpInBlocks(this, work, inPoints, out.Points))
  {
    return 1; // aborted
  }
  ReportNonFinite(this, work);
  if (const vtkIdType repaired = RepairNonFinitePoints(out))
  {
    vtkWarningMacro(<< repaired
                    << " point(s) have NaN or infinite coordinates: they are placed at the "
                       "origin.");
  }
  AssembleOutput(input, normals, work, out, output);
  return 1;
}

//------------------------------------------------------------------------------
void vtkWarpByHeightMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* const interpolations[] = { "Nearest", "Linear", "Cubic" };
  static const char* const wraps[] = { "Repeat", "Clamp", "Mirror" };
  os << indent << "HeightSource: " << (this->HeightSource == TEXTURE ? "Texture" : "PointScalars")
     << "\n";
  os << indent << "HeightComponent: " << this->HeightComponent << "\n";
  os << indent << "HeightScale: " << this->HeightScale << "\n";
  os << indent << "MidLevel: " << this->MidLevel << "\n";
  os << indent << "Interpolation: " << interpolations[this->Interpolation] << "\n";
  os << indent << "Wrap: " << wraps[this->Wrap] << "\n";
  os << indent << "RecomputeNormals: " << (this->RecomputeNormals ? "On" : "Off") << "\n";
  os << indent << "OutputTangentFrames: " << (this->OutputTangentFrames ? "On" : "Off") << "\n";
  os << indent << "OutputHeight: " << (this->OutputHeight ? "On" : "Off") << "\n";
  os << indent
     << "TangentsArrayName: " << (this->TangentsArrayName ? this->TangentsArrayName : "(none)")
     << "\n";
  os << indent << "DPduArrayName: " << (this->DPduArrayName ? this->DPduArrayName : "(none)")
     << "\n";
  os << indent << "DPdvArrayName: " << (this->DPdvArrayName ? this->DPdvArrayName : "(none)")
     << "\n";
}
