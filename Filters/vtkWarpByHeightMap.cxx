// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkWarpByHeightMap.h"

#include "DetailMappingGhostLevels.h"
#include "DetailMappingHeightField.h"
#include "DetailMappingLargeArray.h"
#include "DetailMappingOutOfMemory.h"
#include "DetailMappingTangentSpace.h"
#include "DetailMappingTupleReader.h"
#include "DetailMappingValidate.h"
#include "DetailMappingWholeRequest.h"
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
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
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

// The input's point normals, if they can be read (3 components, a tuple per point).
vtkDataArray* InputNormals(vtkPolyData* input)
{
  return ValidPointArray(input->GetPointData()->GetNormals(), 3, input->GetNumberOfPoints());
}

// The input's dP/du and dP/dv arrays (by name), each null unless it can be read.
std::pair<vtkDataArray*, vtkDataArray*> InputDerivatives(
  vtkPolyData* input, const char* dPduName, const char* dPdvName)
{
  vtkPointData* inPD = input->GetPointData();
  const vtkIdType numPts = input->GetNumberOfPoints();
  return { ValidPointArray(inPD->GetArray(dPduName), 3, numPts),
    ValidPointArray(inPD->GetArray(dPdvName), 3, numPts) };
}

// Sums, over the triangles (of polygons and strips) around a point, of area * (dP/du, h_u),
// area * (dP/dv, h_v) and the area (h_u, h_v are 0 without heights). Their quotients are
// the area-weighted averages of the triangles' derivatives; a point without a triangle of
// non-degenerate UVs has zero sums and zero averages.
struct DerivativeSums
{
  glm::dvec4 DU;
  glm::dvec4 DV;
  double Area;

  void Average(glm::dvec4& du, glm::dvec4& dv) const
  {
    du = this->DU;
    dv = this->DV;
    if (this->Area > 0.0)
    {
      du /= this->Area;
      dv /= this->Area;
    }
  }
};

using SumsArray = detailmapping::LargeArray<DerivativeSums>;

// Points are summed in blocks of 2^MinSumBlockBits to 2^MaxSumBlockBits (a block's sums, 72
// bytes a point, stay in the cache while the block is warped) ...
constexpr int MinSumBlockBits = 13;
constexpr int MaxSumBlockBits = 16;
// ... when the polygons that touch each block lie within a range of cells no longer than
// this many times the cells over all blocks together (as in meshes from sources and most
// files, whose cells follow their points); otherwise all points' sums are made first, each
// thread reading every cell for the triangles of its own points.
constexpr vtkIdType LocalSpanFactor = 3;

#if defined(__GNUC__)
#define DETAILMAPPING_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define DETAILMAPPING_ALWAYS_INLINE inline
#endif

// The polygons of a cell array, read from its storage: offsets and connectivity of IdT.
template <typename IdT>
struct PolygonView
{
  const IdT* Offsets = nullptr;
  const IdT* Connectivity = nullptr;
  vtkIdType NumberOfCells = 0;
};

// Adds the triangles that touch the points lo .. hi - 1 into sums[id - lo]: the fans of the
// polygons firstCell .. lastCell - 1, and then, with `strips`, every strip of the input.
// The value type of the points, texture coordinates and heights is ValueT (see TupleReader):
// float when all three are float arrays with 3, 2 and 1 components.
// The order of the additions to a point is that of its cells, whichever block it is in.
template <typename ValueT, typename IdT>
struct TriangleSums
{
  PolygonView<IdT> Polys;
  vtkCellArray* Strips = nullptr;
  TupleReader Points;
  TupleReader TCoords;
  TupleReader Heights;
  double Mid = 0.0;

  glm::dvec4 Vertex(vtkIdType id) const
  {
    double h = 0.0;
    if (this->Heights)
    {
      h = this->Heights.template Get<ValueT, 1>(id, 0);
      h = std::isfinite(h) ? h : this->Mid;
    }
    return glm::dvec4(this->Points.template Vec3<ValueT, 3>(id), h);
  }

  DETAILMAPPING_ALWAYS_INLINE void AddTriangle(
    vtkIdType a, vtkIdType b, vtkIdType c, vtkIdType lo, vtkIdType hi, DerivativeSums* sums) const
  {
    const bool inA = a >= lo && a < hi, inB = b >= lo && b < hi, inC = c >= lo && c < hi;
    if (!(inA || inB || inC))
    {
      return;
    }
    const glm::dvec4 p0 = this->Vertex(a), p1 = this->Vertex(b), p2 = this->Vertex(c);
    const TupleReader& t = this->TCoords;
    glm::dvec4 dPdu, dPdv;
    if (!detailmapping::TriangleDerivatives(p0, p1, p2, t.template Vec2<ValueT, 2>(a),
          t.template Vec2<ValueT, 2>(b), t.template Vec2<ValueT, 2>(c), dPdu, dPdv))
    {
      return;
    }
    const double area = 0.5 * glm::length(glm::cross(glm::dvec3(p1 - p0), glm::dvec3(p2 - p0)));
    if (!(area > 0.0) || !std::isfinite(area + glm::dot(dPdu, dPdu) + glm::dot(dPdv, dPdv)))
    {
      return;
    }
    auto add = [&](bool in, vtkIdType id)
    {
      if (in)
      {
        DerivativeSums& s = sums[id - lo];
        s.DU += area * dPdu;
        s.DV += area * dPdv;
        s.Area += area;
      }
    };
    add(inA, a);
    add(inB, b);
    add(inC, c);
  }

  // Compiled for AVX2 as well: its loop does not vectorize (each triangle adds to its
  // corners), but its scalar double arithmetic, a division and a square root a triangle,
  // runs a fifth faster there than as plain SSE2 code.
  DETAILMAPPING_VECTORIZED void Sum(vtkIdType firstCell, vtkIdType lastCell, bool strips,
    vtkIdType lo, vtkIdType hi, DerivativeSums* sums) const
  {
    std::fill(sums, sums + (hi - lo), DerivativeSums{ glm::dvec4(0.0), glm::dvec4(0.0), 0.0 });
    const IdT* offsets = this->Polys.Offsets;
    const IdT* ids = this->Polys.Connectivity;
    for (vtkIdType cell = firstCell; cell < lastCell; ++cell)
    {
      const vtkIdType begin = offsets[cell], end = offsets[cell + 1];
      for (vtkIdType k = begin + 1; k + 1 < end; ++k)
      {
        this->AddTriangle(ids[begin], ids[k], ids[k + 1], lo, hi, sums);
      }
    }
    if (!strips || !this->Strips)
    {
      return;
    }
    vtkIdType size;
    const vtkIdType* strip;
    auto it = vtk::TakeSmartPointer(this->Strips->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      it->GetCurrentCell(size, strip);
      for (vtkIdType k = 0; k + 2 < size; ++k)
      {
        this->AddTriangle(strip[k], strip[k + 1], strip[k + 2], lo, hi, sums);
      }
    }
  }
};

// For each block of 2^blockBits points, the first and one past the last polygon with a
// corner in it (first >= last where none has).
template <typename IdT>
std::vector<std::pair<vtkIdType, vtkIdType>> CellSpans(
  const PolygonView<IdT>& polys, vtkIdType numberOfPoints, int blockBits)
{
  using Spans = std::vector<std::pair<vtkIdType, vtkIdType>>;
  const vtkIdType blocks = ((numberOfPoints - 1) >> blockBits) + 1;
  const Spans none(blocks, { std::numeric_limits<vtkIdType>::max(), 0 });
  vtkSMPThreadLocal<Spans> local(none);
  detailmapping::For(0, polys.NumberOfCells,
    [&](vtkIdType first, vtkIdType last)
    {
      Spans& spans = local.Local();
      for (vtkIdType cell = first; cell < last; ++cell)
      {
        for (vtkIdType k = polys.Offsets[cell]; k < polys.Offsets[cell + 1]; ++k)
        {
          auto& span = spans[static_cast<vtkIdType>(polys.Connectivity[k]) >> blockBits];
          span.first = std::min(span.first, cell);
          span.second = std::max(span.second, cell + 1);
        }
      }
    });
  Spans spans = none;
  for (const Spans& mine : local)
  {
    for (vtkIdType b = 0; b < blocks; ++b)
    {
      spans[b].first = std::min(spans[b].first, mine[b].first);
      spans[b].second = std::max(spans[b].second, mine[b].second);
    }
  }
  return spans;
}

// Everything the per-point work reads and writes.
struct WarpWork
{
  TupleReader Normals;
  TupleReader TCoords; // texture mode
  TupleReader Scalars; // point-scalar mode
  TupleReader DPdu;    // the input's dPdu/dPdv, if any
  TupleReader DPdv;
  // Or else the triangles' averages (with h_u, h_v in w), from sums that SumTriangles
  // makes for a range of points.
  bool Derived = false;
  std::function<void(vtkIdType firstCell, vtkIdType lastCell, bool strips, vtkIdType lo,
    vtkIdType hi, DerivativeSums* sums)>
    SumTriangles;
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
  std::atomic<vtkIdType> NonFinitePoints{ 0 }; // output points, for RepairNonFinitePoints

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
  // ValueT is float when every input array read is absent or float with its natural number
  // of components (3, 2 for texture coordinates, 1 for scalars).
  template <bool Texture, detailmapping::Interpolation Mode, detailmapping::Wrap WrapMode,
    typename ValueT>
  DETAILMAPPING_VECTORIZED_INLINE void Heights(vtkIdType first, int count, FrameBatch& f,
    const DerivativeSums* sums, vtkIdType base, vtkIdType& badCoordinates,
    vtkIdType& badHeights) const
  {
    if constexpr (Texture)
    {
      // U[0] and U[1] hold the coordinates, and finite ones for the bad ones.
      bool bad[FrameBatch::Size];
      for (int k = 0; k < count; ++k)
      {
        const double u = this->TCoords.Get<ValueT, 2>(first + k, 0);
        const double v = this->TCoords.Get<ValueT, 2>(first + k, 1);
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
      f.H[k] = this->Scalars.Get<ValueT, 1>(id, 0);
      if (!std::isfinite(f.H[k]))
      {
        ++badHeights;
        f.H[k] = this->Mid;
      }
      f.Hu[k] = f.Hv[k] = 0.0;
      if (sums)
      {
        glm::dvec4 du, dv;
        sums[id - base].Average(du, dv);
        f.Hu[k] = du.w;
        f.Hv[k] = dv.w;
      }
    }
  }

  // Fills the batch's input with the points first .. first + count - 1 (heights already in),
  // dP/du and dP/dv from the input or else from `sums` (of the points from `base` on).
  template <typename ValueT>
  DETAILMAPPING_VECTORIZED_INLINE void GatherFrames(
    vtkIdType first, int count, FrameBatch& f, const DerivativeSums* sums, vtkIdType base) const
  {
    for (int k = 0; k < count; ++k)
    {
      for (int i = 0; i < 3; ++i)
      {
        f.N[i][k] = this->Normals.Get<ValueT, 3>(first + k, i);
      }
    }
    if (this->DPdu)
    {
      for (int k = 0; k < count; ++k)
      {
        for (int i = 0; i < 3; ++i)
        {
          f.U[i][k] = this->DPdu.Get<ValueT, 3>(first + k, i);
          f.V[i][k] = this->DPdv.Get<ValueT, 3>(first + k, i);
        }
      }
      return;
    }
    for (int k = 0; k < count; ++k)
    {
      glm::dvec4 du, dv;
      sums[first + k - base].Average(du, dv);
      for (int i = 0; i < 3; ++i)
      {
        f.U[i][k] = du[i];
        f.V[i][k] = dv[i];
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
  DETAILMAPPING_VECTORIZED_INLINE void ScatterFrames(
    vtkIdType first, int count, const FrameBatch& f) const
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
      // Derivatives beyond float's range (finite coordinates near it) are written as zero,
      // as a point's without UV area are; the tangent keeps their direction.
      const double most = std::numeric_limits<float>::max();
      const bool fit = glm::all(glm::lessThanEqual(glm::abs(a), glm::dvec3(most))) &&
        glm::all(glm::lessThanEqual(glm::abs(b), glm::dvec3(most)));
      float* ot = this->OutTangents + 4 * id;
      float* ou = this->OutDPdu + 3 * id;
      float* ov = this->OutDPdv + 3 * id;
      for (int i = 0; i < 3; ++i)
      {
        ot[i] = static_cast<float>(t[i]);
        ou[i] = fit ? static_cast<float>(a[i]) : 0.0f;
        ov[i] = fit ? static_cast<float>(b[i]) : 0.0f;
      }
      ot[3] = static_cast<float>(f.Handedness[k]);
    }
  }

  // The points begin .. end - 1, with a loop compiled for each height source, normal mode,
  // sampling mode and, for float input of natural components, the value type.
  template <typename PointT>
  void Run(const PointT* in, PointT* out, vtkIdType begin, vtkIdType end,
    const DerivativeSums* sums, vtkIdType base)
  {
    const bool allFloat = this->Normals.EmptyOrFloat(3) && this->TCoords.EmptyOrFloat(2) &&
      this->Scalars.EmptyOrFloat(1) && this->DPdu.EmptyOrFloat(3) && this->DPdv.EmptyOrFloat(3);
    auto loop = [&](auto texture, auto recompute)
    {
      constexpr bool Texture = decltype(texture)::value;
      constexpr bool Recompute = decltype(recompute)::value;
      auto typed = [&](auto mode, auto wrap)
      {
        constexpr auto Mode = decltype(mode)::value;
        constexpr auto WrapMode = decltype(wrap)::value;
        allFloat
          ? this->Loop<Texture, Recompute, Mode, WrapMode, float>(in, out, begin, end, sums, base)
          : this->Loop<Texture, Recompute, Mode, WrapMode, void>(in, out, begin, end, sums, base);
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
  DETAILMAPPING_VECTORIZED void Loop(const PointT* in, PointT* out, vtkIdType begin, vtkIdType end,
    const DerivativeSums* sums, vtkIdType base)
  {
    FrameBatch frames;
    vtkIdType badCoordinates = 0;
    vtkIdType badHeights = 0;
    vtkIdType badPoints = 0;
    for (vtkIdType first = begin; first < end; first += FrameBatch::Size)
    {
      const int count = static_cast<int>(std::min<vtkIdType>(end - first, FrameBatch::Size));
      this->Heights<Texture, Mode, WrapMode, ValueT>(
        first, count, frames, sums, base, badCoordinates, badHeights);
      for (int k = 0; k < count; ++k)
      {
        const vtkIdType id = first + k;
        const glm::dvec3 N = this->Normals.Vec3<ValueT, 3>(id);
        const double d = this->Scale * (frames.H[k] - this->Mid);
        PointT* o = out + 3 * id;
        for (int i = 0; i < 3; ++i)
        {
          o[i] = static_cast<PointT>(in[3 * id + i] + d * N[i]);
        }
        badPoints += !(std::isfinite(o[0]) & std::isfinite(o[1]) & std::isfinite(o[2]));
        if (this->OutHeight)
        {
          this->OutHeight[id] = static_cast<float>(frames.H[k]);
        }
      }
      if constexpr (Recompute)
      {
        this->GatherFrames<ValueT>(first, count, frames, sums, base);
        this->ComputeFrames(count, frames);
        this->ScatterFrames(first, count, frames);
      }
    }
    this->NonFiniteCoordinates += badCoordinates;
    this->NonFiniteHeights += badHeights;
    this->NonFinitePoints += badPoints;
  }
};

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
  vtkSmartPointer<vtkDataArray> normals = InputNormals(input);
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

// Whether the warp reads the input's cells: to compute the base normals (the input has
// none) or the triangles' derivatives (recomputed normals without both dP/du and dP/dv
// given in texture mode). Otherwise they pass to the output unread, as in vtkWarpScalar,
// and are not checked.
bool ReadsCells(
  vtkWarpByHeightMap* self, vtkPolyData* input, const char* dPduName, const char* dPdvName)
{
  const auto given = InputDerivatives(input, dPduName, dPdvName);
  const bool givenFrames =
    self->GetHeightSource() == vtkWarpByHeightMap::TEXTURE && given.first && given.second;
  return !InputNormals(input) || (self->GetRecomputeNormals() && !givenFrames);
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

// How the triangles' sums reach the warp: made per block of points as the warp goes (Block
// and the polygons each block needs, in Spans), or else made for all points first (All).
struct DerivativePlan
{
  vtkIdType Block = 0;
  std::vector<std::pair<vtkIdType, vtkIdType>> Spans;
  SumsArray All;
};

// What normal recomputation reads: the input's dP/du and dP/dv where it has both (texture
// mode), or else the triangles' averages (with h_u, h_v for point scalars), planned in
// `plan`.
bool SetUpDerivatives(vtkWarpByHeightMap* self, vtkPolyData* input, vtkPoints* inPoints,
  vtkDataArray* tcoords, vtkDataArray* scalars, const char* dPduName, const char* dPdvName,
  WarpWork& work, DerivativePlan& plan)
{
  const vtkIdType numPts = input->GetNumberOfPoints();
  const auto [dPdu, dPdv] = InputDerivatives(input, dPduName, dPdvName);
  if (dPdu && dPdv)
  {
    work.DPdu = TupleReader(dPdu);
    work.DPdv = TupleReader(dPdv);
  }
  if (dPdu && dPdv && work.Texture)
  {
    return true;
  }
  work.Derived = true;
  vtkCellArray* polys = input->GetPolys();
  const vtkIdType numCells = polys->GetNumberOfCells();
  const TupleReader points(inPoints->GetData()), uv(tcoords), heights(scalars);
  const bool allFloat = points.EmptyOrFloat(3) && uv.EmptyOrFloat(2) && heights.EmptyOrFloat(1);
  const bool local = input->GetNumberOfStrips() == 0 && numCells > 0;
  int blockBits = MinSumBlockBits;
  while (blockBits < MaxSumBlockBits && (numPts >> (blockBits + 4)) > 0)
  {
    ++blockBits; // up to a sixteenth of the points
  }
  plan.Block = vtkIdType(1) << blockBits;
  auto setUp = [&](auto value, auto* offsets, auto* connectivity)
  {
    using ValueT = decltype(value);
    using IdT = std::remove_pointer_t<decltype(offsets)>;
    TriangleSums<ValueT, IdT> sums;
    sums.Polys = { offsets, connectivity, numCells };
    sums.Strips = input->GetStrips();
    sums.Points = points;
    sums.TCoords = uv;
    sums.Heights = heights;
    sums.Mid = self->GetMidLevel();
    work.SumTriangles = [sums](vtkIdType firstCell, vtkIdType lastCell, bool strips, vtkIdType lo,
                          vtkIdType hi, DerivativeSums* out)
    { sums.Sum(firstCell, lastCell, strips, lo, hi, out); };
    if (local)
    {
      plan.Spans = CellSpans(sums.Polys, numPts, blockBits);
    }
  };
  auto withIds = [&](auto value)
  {
    if (polys->IsStorage64Bit())
    {
      setUp(value, polys->GetOffsetsArray64()->GetPointer(0),
        polys->GetConnectivityArray64()->GetPointer(0));
    }
    else
    {
      setUp(value, polys->GetOffsetsArray32()->GetPointer(0),
        polys->GetConnectivityArray32()->GetPointer(0));
    }
  };
  allFloat ? withIds(float()) : withIds(double());
  vtkIdType span = 0;
  for (const auto& s : plan.Spans)
  {
    span += std::max<vtkIdType>(0, s.second - s.first);
  }
  if (local && span <= LocalSpanFactor * numCells)
  {
    return true;
  }
  // Cells out of the points' order (or strips): all points' sums first, in one contiguous
  // range of points per thread; each thread reads every cell but adds only to its points.
  plan.Spans.clear();
  plan.All = detailmapping::NewLargeArray<DerivativeSums>(numPts);
  if (!plan.All)
  {
    vtkErrorWithObjectMacro(self, "Out of memory for the tangents of " << numPts << " points.");
    return false;
  }
  const vtkIdType pieces = std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
  detailmapping::For(0, pieces, 1,
    [&](vtkIdType firstPiece, vtkIdType lastPiece)
    {
      for (vtkIdType piece = firstPiece; piece < lastPiece; ++piece)
      {
        const vtkIdType lo = numPts * piece / pieces, hi = numPts * (piece + 1) / pieces;
        work.SumTriangles(0, numCells, true, lo, hi, plan.All.get() + lo);
      }
    });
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
    points = detailmapping::NewLargeDataArray<vtkFloatArray>("Points", 3, numPts);
  }
  else
  {
    points = detailmapping::NewLargeDataArray<vtkDoubleArray>("Points", 3, numPts);
  }
  if (work.Recompute)
  {
    out.Normals = detailmapping::NewLargeDataArray<vtkFloatArray>(normalsName, 3, numPts);
  }
  if (work.Frames)
  {
    out.Tangents = detailmapping::NewLargeDataArray<vtkFloatArray>(tangentsName, 4, numPts);
    out.DPdu = detailmapping::NewLargeDataArray<vtkFloatArray>(dPduName, 3, numPts);
    out.DPdv = detailmapping::NewLargeDataArray<vtkFloatArray>(dPdvName, 3, numPts);
  }
  if (self->GetOutputHeight())
  {
    out.Height = detailmapping::NewLargeDataArray<vtkFloatArray>("Height", 1, numPts);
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
// reported and abort is checked; where the plan has spans, each block of plan.Block
// points first sums its triangles' derivatives. False when aborted.
bool WarpInBlocks(vtkWarpByHeightMap* self, WarpWork& work, const DerivativePlan& plan,
  vtkPoints* inPoints, vtkPoints* outPoints)
{
  const vtkIdType numPts = inPoints->GetNumberOfPoints();
  const bool local = work.Derived && !plan.Spans.empty();
  // Progress blocks: whole blocks of plan.Block points in local mode.
  const vtkIdType unit = local ? plan.Block : 1;
  const vtkIdType units = (numPts + unit - 1) / unit;
  const vtkIdType step =
    std::max<vtkIdType>(units / ProgressSteps + 1, local ? 1 : MinimumBlockSize);
  vtkSMPThreadLocal<std::vector<DerivativeSums>> buffers;
  for (vtkIdType begin = 0; begin < units; begin += step)
  {
    const vtkIdType end = std::min(units, begin + step);
    auto run = [&](auto* in, auto* out)
    {
      if (!local)
      {
        detailmapping::For(begin, end,
          [&](vtkIdType first, vtkIdType last)
          { work.Run(in, out, first, last, plan.All.get(), 0); });
        return;
      }
      detailmapping::For(begin, end, 1,
        [&](vtkIdType firstBlock, vtkIdType lastBlock)
        {
          std::vector<DerivativeSums>& sums = buffers.Local();
          sums.resize(plan.Block);
          for (vtkIdType b = firstBlock; b < lastBlock; ++b)
          {
            const vtkIdType lo = b * plan.Block, hi = std::min(numPts, lo + plan.Block);
            work.SumTriangles(
              plan.Spans[b].first, plan.Spans[b].second, false, lo, hi, sums.data());
            work.Run(in, out, lo, hi, sums.data(), lo);
          }
        });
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
    self->UpdateProgress(static_cast<double>(end) / units);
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
// Run only where the warp counted some (WarpWork::NonFinitePoints).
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

// The output: the input's cells and data, the displaced points, and the new arrays. False
// when out of memory (reported; the output is empty then).
bool AssembleOutput(vtkWarpByHeightMap* self, vtkPolyData* input, vtkDataArray* normals,
  const WarpWork& work, const WarpOutput& out, vtkPolyData* output)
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
        detailmapping::NewLargeDataArray<vtkFloatArray>(name.c_str(), 3, numPts);
      if (!xyz)
      {
        vtkErrorWithObjectMacro(self,
          "Out of memory for the tangents \"" << name << "\" of " << numPts
                                              << " points. The output is empty.");
        output->Initialize();
        return false;
      }
      const float* t4 = out.Tangents->GetPointer(0);
      float* t3 = xyz->GetPointer(0);
      detailmapping::For(0, numPts,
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
  return true;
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
int vtkWarpByHeightMap::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->Superclass::RequestUpdateExtent(request, inputVector, outputVector))
  {
    return 0;
  }
  // The surface's piece with one ghost level more; the height map whole, since the piece's
  // texture coordinates can point anywhere in it.
  detailmapping::RequestWhole(inputVector[1]);
  return detailmapping::RequestOneMoreGhostLevel(inputVector[0], outputVector);
}

//------------------------------------------------------------------------------
int vtkWarpByHeightMap::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
try
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkImageData* image = vtkImageData::GetData(inputVector[1]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  const vtkIdType numPts = input->GetNumberOfPoints();
  const char* dPduName = this->DPduArrayName ? this->DPduArrayName : "";
  const char* dPdvName = this->DPdvArrayName ? this->DPdvArrayName : "";
  std::string why =
    detailmapping::CheckPolyData(input, ReadsCells(this, input, dPduName, dPdvName));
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
  DerivativePlan plan;
  if (recompute &&
    !SetUpDerivatives(this, input, inPoints, tcoords, scalars, dPduName, dPdvName, work, plan))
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
  if (!WarpInBlocks(this, work, plan, inPoints, out.Points))
  {
    return 1; // aborted
  }
  ReportNonFinite(this, work);
  if (const vtkIdType repaired = work.NonFinitePoints > 0 ? RepairNonFinitePoints(out) : 0)
  {
    vtkWarningMacro(<< repaired
                    << " point(s) have NaN or infinite coordinates: they are placed at the "
                       "origin.");
  }
  return AssembleOutput(this, input, normals, work, out, output) ? 1 : 0;
}
catch (const std::bad_alloc&)
{
  return detailmapping::ReportOutOfMemory(this, outputVector);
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
