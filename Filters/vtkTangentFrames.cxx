// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTangentFrames.h"

#include "DetailMappingLargeArray.h"
#include "DetailMappingTangentSpace.h"
#include "DetailMappingVectorized.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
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
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <new>
#include <string>
#include <type_traits>
#include <vector>

vtkStandardNewMacro(vtkTangentFrames);

namespace
{
using Index = std::int32_t;

// Triangle flags, as MikkTSpace names them.
constexpr std::uint8_t Degenerate = 1;       // two corners at the same position
constexpr std::uint8_t GroupWithAny = 4;     // no usable texture mapping: joins any group
constexpr std::uint8_t OrientPreserving = 8; // positive texture area

// MikkTSpace's angular threshold is 180 degrees: cos(float(pi)) rounds to exactly -1.
constexpr float ThresholdCos = -1.0f;

//------------------------------------------------------------------------------
// Float arithmetic in the reference's order of operations, so that every decision it takes
// on a sign or an equality comes out the same here.
bool NotZero(float x)
{
  return std::fabs(x) > std::numeric_limits<float>::min();
}

float Dot(const glm::vec3& a, const glm::vec3& b)
{
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

glm::vec3 SafeNormalize(const glm::vec3& v)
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

bool SameFrame(const glm::vec4& a, const glm::vec4& b)
{
  return a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w;
}

bool Finite(const glm::vec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// A unit vector orthogonal to n, for corners whose frame is not finite.
glm::vec3 AnyTangent(const glm::vec3& n)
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

// The per-triangle part of MikkTSpace, for a batch of triangles at once in vectorized
// loops: the unit tangent and bitangent directions (sign folded in), the flags for
// handedness, for a missing texture mapping and for two corners at the same position.
struct TriangleBatch
{
  static constexpr Index Triangles = 32;
  // Input: the corners' positions and texture coordinates.
  float X[3][Triangles], Y[3][Triangles], Z[3][Triangles];
  float U[3][Triangles], V[3][Triangles];
  // Output.
  float OsX[Triangles], OsY[Triangles], OsZ[Triangles];
  float OtX[Triangles], OtY[Triangles], OtZ[Triangles];
  std::int32_t Flags[Triangles];

  DETAILMAPPING_VECTORIZED void Compute(Index size)
  {
    for (Index i = 0; i < size; ++i)
    {
      const float t21x = U[1][i] - U[0][i];
      const float t21y = V[1][i] - V[0][i];
      const float t31x = U[2][i] - U[0][i];
      const float t31y = V[2][i] - V[0][i];
      const float d1x = X[1][i] - X[0][i];
      const float d1y = Y[1][i] - Y[0][i];
      const float d1z = Z[1][i] - Z[0][i];
      const float d2x = X[2][i] - X[0][i];
      const float d2y = Y[2][i] - Y[0][i];
      const float d2z = Z[2][i] - Z[0][i];
      const float osx = t31y * d1x - t21y * d2x;
      const float osy = t31y * d1y - t21y * d2y;
      const float osz = t31y * d1z - t21y * d2z;
      const float otx = -t31x * d1x + t21x * d2x;
      const float oty = -t31x * d1y + t21x * d2y;
      const float otz = -t31x * d1z + t21x * d2z;
      const float signedArea = t21x * t31y - t21y * t31x;
      const bool orientPreserving = signedArea > 0;
      const bool hasArea = NotZero(signedArea);
      const float absArea = std::fabs(signedArea);
      const float lengthOs = std::sqrt(osx * osx + osy * osy + osz * osz);
      const float lengthOt = std::sqrt(otx * otx + oty * oty + otz * otz);
      const float sign = orientPreserving ? 1.0f : -1.0f;
      const float scaleOs = hasArea & NotZero(lengthOs) ? sign / lengthOs : 0.0f;
      const float scaleOt = hasArea & NotZero(lengthOt) ? sign / lengthOt : 0.0f;
      OsX[i] = scaleOs * osx;
      OsY[i] = scaleOs * osy;
      OsZ[i] = scaleOs * osz;
      OtX[i] = scaleOt * otx;
      OtY[i] = scaleOt * oty;
      OtZ[i] = scaleOt * otz;
      const bool textured = hasArea & NotZero(lengthOs / absArea) & NotZero(lengthOt / absArea);
      auto same = [&](int a, int b)
      { return (X[a][i] == X[b][i]) & (Y[a][i] == Y[b][i]) & (Z[a][i] == Z[b][i]); };
      const bool degenerate = same(0, 1) | same(0, 2) | same(1, 2);
      Flags[i] = degenerate
        ? Degenerate
        : (orientPreserving ? OrientPreserving : 0) | (textured ? 0 : GroupWithAny);
    }
  }
};

// A triangle's unit tangent and bitangent directions.
struct Directions
{
  glm::vec3 Os;
  glm::vec3 Ot;
};

using detailmapping::LargeArray;
using detailmapping::NewLargeArray;

//------------------------------------------------------------------------------
// A read-only float view of a data array: the array's own memory when it already holds
// floats, a converted copy of the first `components` components otherwise.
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
    const vtkIdType n = array->GetNumberOfTuples();
    this->Copy.resize(static_cast<size_t>(n) * components);
    this->Stride = components;
    vtkSMPTools::For(0, n,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType i = begin; i < end; ++i)
        {
          for (int c = 0; c < components; ++c)
          {
            this->Copy[i * components + c] = static_cast<float>(array->GetComponent(i, c));
          }
        }
      });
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
  const float* Data = nullptr;
  int Stride = 0;
  std::vector<float> Copy;
};

//------------------------------------------------------------------------------
// Corner data of one vertex fan (the corners of all triangles at one welded vertex).
struct Slot
{
  Index Triangle;
  Index Point; // the corner's point id
  Index Prev;  // welded vertex before the corner
  Index Next;  // welded vertex after the corner
  int Corner;  // 0, 1 or 2
  std::uint8_t Flags;
  Index Left;   // fan slot across the edge (corner, next), -1 if none
  Index Right;  // fan slot across the edge (prev, corner)
  Index Group;  // -1 while unassigned
  glm::vec3 Os; // triangle tangent and bitangent projected onto the vertex's tangent plane
  glm::vec3 Ot;
  Index PreviousEdge; // where ProjectFan puts edge (prev, corner) when Right is -1
  float Angle;        // corner angle in the tangent plane
  glm::vec4 Frame;
};

struct EdgeEntry
{
  Index Other;
  Index Slot;
  bool Out; // the fan's vertex comes first along the triangle's winding
};

// Frames that differ at a point become separate output points ("classes").
struct PointClass
{
  glm::vec4 Frame;
  glm::vec3 Du;
  glm::vec3 Dv;
  float Weight;
};

struct ExtraPoint
{
  Index Point;
  Index Class;
  glm::vec4 Frame;
  glm::vec3 Du;
  glm::vec3 Dv;
};

struct SplitCorner
{
  vtkIdType Corner;
  Index Point;
  Index Class;
};

// Simple fans (see MikkTSpace::AddSimpleFan) of several vertices, finished together so
// that their arithmetic runs in vectorized loops over all their corners and the vertices'
// independent work overlaps.
constexpr Index SimpleFanSize = 16; // the largest fan that may be simple
struct FanBatch
{
  static constexpr Index Vertices = 16;
  static constexpr Index Corners = Vertices * SimpleFanSize;
  static constexpr Index Edges = Corners + Vertices; // each corner's next edge, then borders'
  Index Size = 0;                                    // vertices in the batch
  Index CornerCount = 0;
  // Per vertex.
  Index Vertex[Vertices];
  Index First[Vertices]; // its first corner in the batch
  Index Count[Vertices];
  float W[Vertices]; // the frame's w, before FlipHandedness
  glm::vec3 Normal[Vertices];
  float SX[Vertices]; // the angle-weighted sum of tangents, then the frame
  float SY[Vertices];
  float SZ[Vertices];
  // Per corner: its triangle, the edge before it, its tangent and bitangent, with its
  // vertex's normal; per edge: the edge, with the normal.
  Index Triangle[Corners];
  Index Previous[Corners];
  float TX[Corners], TY[Corners], TZ[Corners];
  float BX[Corners], BY[Corners], BZ[Corners];
  float EX[Edges], EY[Edges], EZ[Edges];
  float NX[Edges], NY[Edges], NZ[Edges];
  float PX[Corners], PY[Corners], PZ[Corners]; // the edge before each corner
  float Angle[Corners];
  float WX[Corners], WY[Corners], WZ[Corners]; // the tangent times the angle, or zero
  // AddSimpleFan's table of a fan's previous vertices, by a hash of their ids: the vertex
  // (-1 where there is none, as between fans) and its slot.
  static constexpr int MatchBits = 7;
  static constexpr Index MatchSize = Index(1) << MatchBits;
  Index MatchVertex[MatchSize];
  Index MatchSlot[MatchSize];

  FanBatch() { std::fill(this->MatchVertex, this->MatchVertex + MatchSize, -1); }

  // Where vertex goes in the match table (Fibonacci hashing).
  static Index MatchPlace(Index vertex)
  {
    return static_cast<Index>(
      (static_cast<std::uint32_t>(vertex) * 2654435769u) >> (32 - MatchBits));
  }

  // Sets vector i of the set (x, y, z).
  static void Put(float* x, float* y, float* z, Index i, const glm::vec3& value)
  {
    x[i] = value.x;
    y[i] = value.y;
    z[i] = value.z;
  }
};

struct Scratch
{
  std::vector<Slot> Slots;
  std::vector<EdgeEntry> Edges;
  std::vector<float> X; // vectors projected onto the tangent plane (ProjectFan)
  std::vector<float> Y;
  std::vector<float> Z;
  std::vector<float> NX; // the normal, for each of them
  std::vector<float> NY;
  std::vector<float> NZ;
  FanBatch Batch;
  std::vector<Index> SubMembers;
  std::vector<std::vector<Index>> SubGroups;
  std::vector<glm::vec3> SubFrames;
  std::vector<PointClass> Classes;
  std::vector<Index> GroupIds;
  std::vector<Index> GroupStart;
  std::vector<Index> ByGroup;
  std::vector<Index> ByPoint;
  std::vector<ExtraPoint> Extras;
  std::vector<SplitCorner> Splits;
};

//------------------------------------------------------------------------------
template <typename IdT>
class MikkTSpace
{
public:
  // Inputs.
  vtkIdType NumberOfPoints = 0;
  vtkIdType NumberOfTriangles = 0;
  const IdT* Connectivity = nullptr;
  const FloatView* Points = nullptr;
  const FloatView* Normals = nullptr;
  const FloatView* TCoords = nullptr;
  bool Split = true;
  bool Derivatives = false;
  float Handedness = 1.0f;
  vtkTangentFrames* Filter = nullptr;

  // Outputs: one frame (its xyz part too, and derivatives) per input point, and the points
  // to add.
  float* Tangents = nullptr;
  float* TangentsXYZ = nullptr;
  float* Du = nullptr;
  float* Dv = nullptr;
  std::vector<ExtraPoint> Extras;
  std::vector<SplitCorner> Splits;
  vtkIdType NonFinitePoints = 0;   // points with NaN or Inf in position, normal or tcoords
  vtkIdType TexturedTriangles = 0; // triangles with an area and a texture mapping

  bool Execute()
  {
    this->Weld();
    if (this->Welded)
    {
      // A point welded to another has no fan of its own, even when a triangle uses it.
      vtkSMPTools::For(0, this->NumberOfPoints,
        [this](vtkIdType begin, vtkIdType end)
        {
          for (vtkIdType p = begin; p < end; ++p)
          {
            this->WriteUnused(static_cast<Index>(p));
          }
        });
    }
    this->ClassifyTriangles();
    if (this->Filter->GetAbortExecute())
    {
      return false;
    }
    this->Filter->UpdateProgress(0.3);
    this->BuildFans();
    if (this->AnyGroupWithAny && !this->GroupInReferenceOrder())
    {
      return false;
    }
    this->Filter->UpdateProgress(0.5);
    if (this->Filter->GetAbortExecute())
    {
      return false;
    }
    this->EvaluateFans();
    this->Filter->UpdateProgress(0.8);
    return !this->Filter->GetAbortExecute();
  }

private:
  LargeArray<Index> Canonical;            // point -> welded representative point
  LargeArray<std::uint8_t> Flags;         // per triangle
  bool Welded = false;                    // some point's representative is another point
  LargeArray<Directions> Frames;          // per triangle
  vtkIdType ChunkSize = 0;                // triangles per chunk (ClassifyTriangles, BuildFans)
  std::vector<LargeArray<Index>> Cursors; // per chunk and vertex: corners, then places
  LargeArray<Index> FanOffsets;           // per representative point, into FanCorners
  LargeArray<Index> FanCorners;           // corner ids (3 * triangle + corner), by triangle
  bool AnyGroupWithAny = false;
  std::vector<std::uint8_t> HasAny; // per vertex: its fan has a GroupWithAny triangle
  std::vector<Index> Assigned;      // per fan slot: group, for the HasAny fans
  vtkSMPThreadLocal<Scratch> Scratches;

  Index PointOf(vtkIdType corner) const { return static_cast<Index>(this->Connectivity[corner]); }
  // The triangle and the corner (0, 1 or 2) of corner id c = 3 * triangle + corner, divided
  // as unsigned numbers, which takes fewer instructions than signed division.
  static void TriangleCorner(Index c, Index& triangle, int& corner)
  {
    const std::uint32_t id = static_cast<std::uint32_t>(c);
    triangle = static_cast<Index>(id / 3);
    corner = static_cast<int>(id - 3 * static_cast<std::uint32_t>(triangle));
  }
  Index Representative(Index point) const { return this->Welded ? this->Canonical[point] : point; }
  Index VertexOf(vtkIdType corner) const { return this->Representative(this->PointOf(corner)); }

  // Welds points with identical position, normal and texture coordinate (as floats, so
  // -0 and +0 are the same and NaN is like nothing). Which point of a class represents it
  // does not change any frame. Where points are mostly distinct (an indexed mesh), a
  // random-access table as large as the mesh would miss the cache on every point, so
  // WeldInBuckets puts them first into buckets by their hashes. Where most points repeat
  // others (unindexed triangles), most of the time goes to comparing keys, which WeldInTable
  // does with fewer reads.
  void Weld()
  {
    if (this->NumberOfPoints > this->NumberOfTriangles)
    {
      this->WeldInTable();
    }
    else
    {
      this->WeldInBuckets();
    }
  }

  // The points are put into buckets by the top bits of their hashes (a counting sort over
  // contiguous chunks, so that each bucket lists its points in order), and each bucket is
  // welded in a small table of its own that stays in the cache.
  void WeldInBuckets()
  {
    const vtkIdType n = this->NumberOfPoints;
    int bucketBits = 0;
    while (bucketBits < 20 && (n >> bucketBits) > 2048)
    {
      ++bucketBits;
    }
    const vtkIdType buckets = vtkIdType(1) << bucketBits;
    auto bucketOf = [bucketBits](std::uint64_t entry)
    { return bucketBits ? static_cast<vtkIdType>(entry >> (64 - bucketBits)) : 0; };
    const vtkIdType chunks =
      std::max(1, std::min(2 * vtkSMPTools::GetEstimatedNumberOfThreads(), 16));
    const vtkIdType chunkSize = (n + chunks - 1) / chunks;

    // Each point's entry: the top 32 bits of its hash, then its id; Empty when its key is
    // not finite (then it is in a class of its own).
    constexpr std::uint64_t Empty = ~std::uint64_t(0);
    LargeArray<std::uint64_t> entries = NewLargeArray<std::uint64_t>(n);
    std::vector<Index> counts(static_cast<size_t>(chunks * buckets), 0);
    std::vector<vtkIdType> nonFinite(chunks, 0);
    vtkSMPTools::For(0, chunks, 1,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType k = begin; k < end; ++k)
        {
          Index* count = counts.data() + k * buckets;
          vtkIdType bad = 0;
          for (vtkIdType i = k * chunkSize; i < std::min(n, (k + 1) * chunkSize); ++i)
          {
            float key[8];
            bool finite, infinite;
            const std::uint64_t h = this->Hash(i, key, finite, infinite);
            bad += !finite || infinite;
            const std::uint64_t entry =
              (h & ~std::uint64_t(0xffffffffu)) | static_cast<std::uint32_t>(i);
            entries[i] = finite ? entry : Empty;
            count[bucketOf(entry)] += finite;
          }
          nonFinite[k] = bad;
        }
      });
    for (vtkIdType bad : nonFinite)
    {
      this->NonFinitePoints += bad;
    }

    // The buckets' starts, and where each chunk puts its points in them.
    std::vector<Index> bucketStart(buckets + 1);
    Index sum = 0;
    for (vtkIdType b = 0; b < buckets; ++b)
    {
      bucketStart[b] = sum;
      for (vtkIdType k = 0; k < chunks; ++k)
      {
        Index& count = counts[k * buckets + b];
        const Index c = count;
        count = sum;
        sum += c;
      }
    }
    bucketStart[buckets] = sum;
    LargeArray<std::uint64_t> sorted = NewLargeArray<std::uint64_t>(sum);
    vtkSMPTools::For(0, chunks, 1,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType k = begin; k < end; ++k)
        {
          Index* cursor = counts.data() + k * buckets;
          for (vtkIdType i = k * chunkSize; i < std::min(n, (k + 1) * chunkSize); ++i)
          {
            const std::uint64_t entry = entries[i];
            if (entry != Empty)
            {
              sorted[cursor[bucketOf(entry)]++] = entry;
            }
          }
        }
      });
    entries.reset();

    // Each bucket in a table twice its size. A point's entry, once it is in the table or
    // welded, is replaced by its class (the class's point, then its own id) when it was
    // welded, by Empty when not.
    vtkSMPThreadLocal<std::vector<std::uint64_t>> tables;
    vtkSMPThreadLocal<vtkIdType> welded(0);
    vtkSMPTools::For(0, buckets,
      [&](vtkIdType begin, vtkIdType end)
      {
        std::vector<std::uint64_t>& table = tables.Local();
        vtkIdType& merged = welded.Local();
        for (vtkIdType b = begin; b < end; ++b)
        {
          const Index first = bucketStart[b];
          const Index last = bucketStart[b + 1];
          size_t size = 16;
          while (size < 2 * static_cast<size_t>(last - first))
          {
            size *= 2;
          }
          const size_t mask = size - 1;
          table.assign(size, Empty);
          for (Index e = first; e < last; ++e)
          {
            const std::uint64_t entry = sorted[e];
            const std::uint64_t tag = entry >> 32;
            const Index i = static_cast<Index>(entry & 0xffffffffu);
            sorted[e] = Empty;
            for (size_t slot = static_cast<size_t>(tag) & mask;; slot = (slot + 1) & mask)
            {
              const std::uint64_t current = table[slot];
              if (current == Empty)
              {
                table[slot] = entry;
                break;
              }
              if ((current >> 32) == tag)
              {
                const Index other = static_cast<Index>(current & 0xffffffffu);
                if (this->SameKey(i, other))
                {
                  sorted[e] =
                    (static_cast<std::uint64_t>(other) << 32) | static_cast<std::uint32_t>(i);
                  ++merged;
                  break;
                }
              }
            }
          }
        }
      });
    for (vtkIdType merged : welded)
    {
      this->Welded = this->Welded || merged > 0;
    }
    if (!this->Welded)
    {
      return;
    }
    this->Canonical = NewLargeArray<Index>(n);
    vtkSMPTools::For(0, n,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType i = begin; i < end; ++i)
        {
          this->Canonical[i] = static_cast<Index>(i);
        }
      });
    vtkSMPTools::For(0, static_cast<vtkIdType>(sum),
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType e = begin; e < end; ++e)
        {
          if (sorted[e] != Empty)
          {
            this->Canonical[sorted[e] & 0xffffffffu] = static_cast<Index>(sorted[e] >> 32);
          }
        }
      });
  }

  // One concurrent hash table as large as twice the points, whose slots hold a point id
  // and 32 bits of its hash.
  void WeldInTable()
  {
    const vtkIdType n = this->NumberOfPoints;
    this->Canonical = NewLargeArray<Index>(n);
    size_t size = 1024;
    while (size < static_cast<size_t>(2 * n))
    {
      size *= 2;
    }
    const size_t mask = size - 1;
    constexpr std::uint64_t Empty = ~std::uint64_t(0);
    LargeArray<std::atomic<std::uint64_t>> table = NewLargeArray<std::atomic<std::uint64_t>>(size);
    vtkSMPTools::For(0, static_cast<vtkIdType>(size),
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType i = begin; i < end; ++i)
        {
          new (&table[i]) std::atomic<std::uint64_t>(Empty);
        }
      });
    constexpr vtkIdType Batch = 16; // hash a batch and prefetch its slots first: the table is large
    vtkSMPThreadLocal<vtkIdType> nonFinite(0);
    vtkSMPThreadLocal<vtkIdType> welded(0);
    vtkSMPTools::For(0, n,
      [&](vtkIdType begin, vtkIdType end)
      {
        vtkIdType& bad = nonFinite.Local();
        vtkIdType& merged = welded.Local();
        for (vtkIdType first = begin; first < end; first += Batch)
        {
          const vtkIdType size = std::min(Batch, end - first);
          float keys[Batch][8];
          std::uint64_t hashes[Batch];
          bool finite[Batch];
          for (vtkIdType b = 0; b < size; ++b)
          {
            bool infinite;
            hashes[b] = this->Hash(first + b, keys[b], finite[b], infinite);
            bad += !finite[b] || infinite;
#if defined(__GNUC__)
            __builtin_prefetch(&table[hashes[b] & mask]);
#endif
          }
          for (vtkIdType b = 0; b < size; ++b)
          {
            const vtkIdType i = first + b;
            const float* k = keys[b];
            const std::uint64_t h = hashes[b];
            this->Canonical[i] = static_cast<Index>(i);
            if (!finite[b])
            {
              continue; // its own class
            }
            const std::uint64_t tag = h >> 32;
            const std::uint64_t mine = (tag << 32) | static_cast<std::uint32_t>(i);
            for (size_t slot = static_cast<size_t>(h) & mask;; slot = (slot + 1) & mask)
            {
              std::uint64_t current = table[slot].load(std::memory_order_acquire);
              if (current == Empty && table[slot].compare_exchange_strong(current, mine))
              {
                break;
              }
              // The slot is taken (perhaps just now): is it this point's class?
              if ((current >> 32) == tag)
              {
                const Index other = static_cast<Index>(current & 0xffffffffu);
                float o[8];
                this->Key(other, o);
                if (std::equal(o, o + 8, k))
                {
                  this->Canonical[i] = other;
                  ++merged;
                  break;
                }
              }
            }
          }
        }
      });
    for (vtkIdType bad : nonFinite)
    {
      this->NonFinitePoints += bad;
    }
    for (vtkIdType merged : welded)
    {
      this->Welded = this->Welded || merged > 0;
    }
  }

  // The hash of point i's key, the key itself, and whether it has no NaN / has an Inf.
  std::uint64_t Hash(vtkIdType i, float key[8], bool& finite, bool& infinite) const
  {
    this->Key(i, key);
    finite = true;
    infinite = false;
    std::uint64_t h = 1469598103934665603ull; // FNV-1a
    for (int c = 0; c < 8; ++c)
    {
      finite &= !std::isnan(key[c]);
      infinite |= std::isinf(key[c]);
      std::uint32_t bits;
      std::memcpy(&bits, &key[c], sizeof bits);
      h = (h ^ bits) * 1099511628211ull;
    }
    return h ^ (h >> 31);
  }

  // Point i's weld key, with -0 made +0.
  void Key(vtkIdType i, float key[8]) const
  {
    std::memcpy(key, this->Points->Pointer(i), 3 * sizeof(float));
    std::memcpy(key + 3, this->Normals->Pointer(i), 3 * sizeof(float));
    std::memcpy(key + 6, this->TCoords->Pointer(i), 2 * sizeof(float));
    for (int c = 0; c < 8; ++c)
    {
      key[c] += 0.0f;
    }
  }

  bool SameKey(vtkIdType a, vtkIdType b) const
  {
    float ka[8];
    float kb[8];
    this->Key(a, ka);
    this->Key(b, kb);
    return std::equal(ka, ka + 8, kb);
  }

  // The triangles' flags and directions. Each thread also counts the corners at each welded
  // vertex in its chunk of triangles, for BuildFans.
  void ClassifyTriangles()
  {
    this->Flags = NewLargeArray<std::uint8_t>(this->NumberOfTriangles);
    this->Frames = NewLargeArray<Directions>(this->NumberOfTriangles);
    const vtkIdType chunks = std::max(1, std::min(vtkSMPTools::GetEstimatedNumberOfThreads(), 8));
    this->ChunkSize = (this->NumberOfTriangles + chunks - 1) / chunks;
    this->Cursors.resize(chunks);
    vtkSMPThreadLocal<vtkIdType> textured(0);
    vtkSMPThreadLocal<vtkIdType> degenerate(0);
    vtkSMPTools::For(0, chunks, 1,
      [&](vtkIdType firstChunk, vtkIdType lastChunk)
      {
        for (vtkIdType chunk = firstChunk; chunk < lastChunk; ++chunk)
        {
          this->ClassifyChunk(chunk, textured.Local(), degenerate.Local());
        }
      });
    vtkIdType degenerateTriangles = 0;
    for (vtkIdType count : degenerate)
    {
      degenerateTriangles += count;
    }
    for (vtkIdType count : textured)
    {
      this->TexturedTriangles += count;
    }
    this->AnyGroupWithAny = this->TexturedTriangles + degenerateTriangles < this->NumberOfTriangles;
  }

  // ClassifyTriangles on one chunk: `good` counts the textured triangles, `bad` the
  // degenerate ones.
  void ClassifyChunk(vtkIdType chunk, vtkIdType& good, vtkIdType& bad)
  {
    LargeArray<Index>& count = this->Cursors[chunk];
    count = NewLargeArray<Index>(this->NumberOfPoints);
    std::fill(count.get(), count.get() + this->NumberOfPoints, 0);
    const vtkIdType begin = chunk * this->ChunkSize;
    const vtkIdType end = std::min(this->NumberOfTriangles, begin + this->ChunkSize);
    TriangleBatch batch;
    for (vtkIdType first = begin; first < end; first += TriangleBatch::Triangles)
    {
      const Index size =
        static_cast<Index>(std::min<vtkIdType>(TriangleBatch::Triangles, end - first));
      for (Index i = 0; i < size; ++i)
      {
        const IdT* c = this->Connectivity + 3 * (first + i);
        for (int k = 0; k < 3; ++k)
        {
          ++count[this->Representative(static_cast<Index>(c[k]))];
          const float* p = this->Points->Pointer(c[k]);
          const float* uv = this->TCoords->Pointer(c[k]);
          batch.X[k][i] = p[0];
          batch.Y[k][i] = p[1];
          batch.Z[k][i] = p[2];
          batch.U[k][i] = uv[0];
          batch.V[k][i] = uv[1];
        }
      }
      batch.Compute(size);
      for (Index i = 0; i < size; ++i)
      {
        const std::uint8_t flags = static_cast<std::uint8_t>(batch.Flags[i]);
        this->Flags[first + i] = flags;
        this->Frames[first + i] = { glm::vec3(batch.OsX[i], batch.OsY[i], batch.OsZ[i]),
          glm::vec3(batch.OtX[i], batch.OtY[i], batch.OtZ[i]) };
        bad += flags == Degenerate;
        good += !(flags & (Degenerate | GroupWithAny));
      }
    }
  }

  // The corners at each welded vertex, in triangle order: a counting sort, in which each
  // thread has counted (ClassifyTriangles) and now places the corners of one contiguous
  // chunk of triangles. The counts become each chunk's first place at each vertex in a
  // prefix sum over blocks of vertices, which runs in parallel.
  void BuildFans()
  {
    const vtkIdType n = this->NumberOfPoints;
    const vtkIdType chunks = static_cast<vtkIdType>(this->Cursors.size());
    const vtkIdType blocks = std::max<vtkIdType>(1, std::min<vtkIdType>(64, n / 4096));
    const vtkIdType blockSize = (n + blocks - 1) / blocks;
    std::vector<Index> blockStart(blocks + 1, 0);
    vtkSMPTools::For(0, blocks, 1,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType b = begin; b < end; ++b)
        {
          Index sum = 0;
          for (vtkIdType k = 0; k < chunks; ++k)
          {
            const Index* count = this->Cursors[k].get();
            for (vtkIdType v = b * blockSize; v < std::min(n, (b + 1) * blockSize); ++v)
            {
              sum += count[v];
            }
          }
          blockStart[b + 1] = sum;
        }
      });
    for (vtkIdType b = 0; b < blocks; ++b)
    {
      blockStart[b + 1] += blockStart[b];
    }
    this->FanOffsets = NewLargeArray<Index>(n + 1);
    vtkSMPTools::For(0, blocks, 1,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType b = begin; b < end; ++b)
        {
          Index sum = blockStart[b];
          for (vtkIdType v = b * blockSize; v < std::min(n, (b + 1) * blockSize); ++v)
          {
            this->FanOffsets[v] = sum;
            for (vtkIdType k = 0; k < chunks; ++k)
            {
              Index& cursor = this->Cursors[k][v];
              const Index count = cursor;
              cursor = sum;
              sum += count;
            }
          }
        }
      });
    this->FanOffsets[n] = blockStart[blocks];
    this->FanCorners = NewLargeArray<Index>(3 * this->NumberOfTriangles);
    vtkSMPTools::For(0, chunks, 1,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType k = begin; k < end; ++k)
        {
          Index* cursor = this->Cursors[k].get();
          const vtkIdType first = 3 * k * this->ChunkSize;
          const vtkIdType last = 3 * std::min(this->NumberOfTriangles, (k + 1) * this->ChunkSize);
          for (vtkIdType c = first; c < last; ++c)
          {
            this->FanCorners[cursor[this->VertexOf(c)]++] = static_cast<Index>(c);
          }
        }
      });
    this->Cursors.clear();
  }

  // Loads the fan of welded vertex v; `groups` (optional) gives the slots' groups.
  void LoadFan(Index v, Scratch& s, const Index* groups) const
  {
    const Index begin = this->FanOffsets[v];
    const Index end = this->FanOffsets[v + 1];
    s.Slots.resize(end - begin);
    for (Index k = begin; k < end; ++k)
    {
      const Index c = this->FanCorners[k];
      Slot& slot = s.Slots[k - begin];
      TriangleCorner(c, slot.Triangle, slot.Corner);
      const vtkIdType base = 3 * static_cast<vtkIdType>(slot.Triangle);
      slot.Point = this->PointOf(c);
      slot.Next = this->VertexOf(base + (slot.Corner + 1) % 3);
      slot.Prev = this->VertexOf(base + (slot.Corner + 2) % 3);
      slot.Flags = this->Flags[slot.Triangle];
      slot.Left = -1;
      slot.Right = -1;
      slot.Group = groups ? groups[k - begin] : -1;
    }
  }

  // Pairs the fan's triangles across the edges at its vertex as the reference does: for
  // each edge, in triangle order, with the first later unpaired triangle that runs along
  // it the other way.
  static void BuildAdjacency(Scratch& s)
  {
    const Index count = static_cast<Index>(s.Slots.size());
    if (count <= 32)
    {
      // Edges around different vertices pair independently, so visiting the triangles in
      // order and pairing each free edge with the first later free opposite one is the same.
      for (Index a = 0; a < count; ++a)
      {
        Slot& sa = s.Slots[a];
        if (sa.Flags & Degenerate)
        {
          continue;
        }
        for (Index b = a + 1; b < count && (sa.Left < 0 || sa.Right < 0); ++b)
        {
          Slot& sb = s.Slots[b];
          if (sb.Flags & Degenerate)
          {
            continue;
          }
          if (sa.Left < 0 && sb.Right < 0 && sb.Prev == sa.Next)
          {
            sa.Left = b;
            sb.Right = a;
          }
          if (sa.Right < 0 && sb.Left < 0 && sb.Next == sa.Prev)
          {
            sa.Right = b;
            sb.Left = a;
          }
        }
      }
      return;
    }
    s.Edges.clear();
    for (Index k = 0; k < static_cast<Index>(s.Slots.size()); ++k)
    {
      if (!(s.Slots[k].Flags & Degenerate))
      {
        s.Edges.push_back({ s.Slots[k].Next, k, true });
        s.Edges.push_back({ s.Slots[k].Prev, k, false });
      }
    }
    std::sort(s.Edges.begin(), s.Edges.end(),
      [](const EdgeEntry& a, const EdgeEntry& b)
      { return a.Other < b.Other || (a.Other == b.Other && a.Slot < b.Slot); });
    auto free = [&s](const EdgeEntry& e)
    { return (e.Out ? s.Slots[e.Slot].Left : s.Slots[e.Slot].Right) < 0; };
    const size_t n = s.Edges.size();
    for (size_t a = 0; a < n; ++a)
    {
      const EdgeEntry& ea = s.Edges[a];
      if (!free(ea))
      {
        continue;
      }
      for (size_t b = a + 1; b < n && s.Edges[b].Other == ea.Other; ++b)
      {
        const EdgeEntry& eb = s.Edges[b];
        if (eb.Out != ea.Out && free(eb))
        {
          (ea.Out ? s.Slots[ea.Slot].Left : s.Slots[ea.Slot].Right) = eb.Slot;
          (eb.Out ? s.Slots[eb.Slot].Left : s.Slots[eb.Slot].Right) = ea.Slot;
          break;
        }
      }
    }
  }

  // Grows group `group` from slot `start` through neighbours of the same handedness, as
  // the reference's depth-first search does. Each slot has at most one neighbour on either
  // side, so the group is the run of them on either side of `start`. `flags` and `touched`
  // are the global triangle state when the fan may hold GroupWithAny triangles (whose
  // handedness the first group to reach them decides), null otherwise.
  static void Flood(
    Scratch& s, Index start, Index group, std::uint8_t* flags, std::uint8_t* touched)
  {
    auto claim = [&](Slot& slot)
    {
      slot.Group = group;
      if (touched)
      {
        touched[slot.Triangle] |= static_cast<std::uint8_t>(1 << slot.Corner);
      }
    };
    Slot& first = s.Slots[start];
    const bool orient = (flags ? flags[first.Triangle] : first.Flags) & OrientPreserving;
    auto joins = [&](Index k)
    {
      if (k < 0 || s.Slots[k].Group >= 0)
      {
        return false;
      }
      const Slot& slot = s.Slots[k];
      std::uint8_t f = slot.Flags;
      if (flags)
      {
        std::uint8_t& global = flags[slot.Triangle];
        if ((global & GroupWithAny) && touched[slot.Triangle] == 0)
        {
          global = static_cast<std::uint8_t>(
            (global & ~OrientPreserving) | (orient ? OrientPreserving : 0));
        }
        f = global;
      }
      return static_cast<bool>(f & OrientPreserving) == orient;
    };
    claim(first);
    for (Index k = first.Left; joins(k); k = s.Slots[k].Left)
    {
      claim(s.Slots[k]);
    }
    for (Index k = first.Right; joins(k); k = s.Slots[k].Right)
    {
      claim(s.Slots[k]);
    }
  }

  // Grouping when GroupWithAny triangles exist: their handedness depends on which group
  // reaches them first, so the fans that hold them are grouped one after the other in the
  // reference's order (triangle by triangle, corner by corner).
  bool GroupInReferenceOrder()
  {
    this->HasAny.assign(this->NumberOfPoints, 0);
    for (vtkIdType t = 0; t < this->NumberOfTriangles; ++t)
    {
      if ((this->Flags[t] & GroupWithAny) && !(this->Flags[t] & Degenerate))
      {
        for (int i = 0; i < 3; ++i)
        {
          this->HasAny[this->VertexOf(3 * t + i)] = 1;
        }
      }
    }
    this->Assigned.assign(3 * this->NumberOfTriangles, -1);
    std::vector<std::uint8_t> touched(this->NumberOfTriangles, 0);
    Scratch& s = this->Scratches.Local();
    Index groups = 0;
    for (vtkIdType t = 0; t < this->NumberOfTriangles; ++t)
    {
      if ((t & 0xffff) == 0 && this->Filter->GetAbortExecute())
      {
        return false;
      }
      if (this->Flags[t] & (Degenerate | GroupWithAny))
      {
        continue;
      }
      for (int i = 0; i < 3; ++i)
      {
        const Index v = this->VertexOf(3 * t + i);
        if (!this->HasAny[v])
        {
          continue;
        }
        const Index* begin = this->FanCorners.get() + this->FanOffsets[v];
        const Index* end = this->FanCorners.get() + this->FanOffsets[v + 1];
        const Index local = static_cast<Index>(std::lower_bound(begin, end, 3 * t + i) - begin);
        Index* groupsOfFan = this->Assigned.data() + this->FanOffsets[v];
        if (groupsOfFan[local] >= 0)
        {
          continue;
        }
        this->LoadFan(v, s, groupsOfFan);
        BuildAdjacency(s);
        Flood(s, local, groups++, this->Flags.get(), touched.data());
        for (size_t k = 0; k < s.Slots.size(); ++k)
        {
          groupsOfFan[k] = s.Slots[k].Group;
        }
      }
    }
    return true;
  }

  // The frame of each corner of the fan of welded vertex v.
  void FanFrames(Index v, Scratch& s) const
  {
    const bool given = this->AnyGroupWithAny && this->HasAny[v];
    this->LoadFan(v, s, given ? this->Assigned.data() + this->FanOffsets[v] : nullptr);
    const Index count = static_cast<Index>(s.Slots.size());
    Index groups = 0;
    if (given)
    {
      // Renumber the groups found in reference order 0, 1, ... within the fan.
      s.GroupIds.clear();
      for (Slot& slot : s.Slots)
      {
        slot.Flags = this->Flags[slot.Triangle]; // handedness decided while grouping
        if (slot.Group >= 0)
        {
          const Index global = slot.Group;
          const auto found = std::find(s.GroupIds.begin(), s.GroupIds.end(), global);
          slot.Group = static_cast<Index>(found - s.GroupIds.begin());
          if (found == s.GroupIds.end())
          {
            s.GroupIds.push_back(global);
          }
        }
      }
      groups = static_cast<Index>(s.GroupIds.size());
    }
    else
    {
      BuildAdjacency(s);
      for (Index k = 0; k < count; ++k)
      {
        if (!(s.Slots[k].Flags & (Degenerate | GroupWithAny)) && s.Slots[k].Group < 0)
        {
          Flood(s, k, groups++, nullptr, nullptr);
        }
      }
    }

    const glm::vec3 n = this->Normals->Vec3(v);
    this->ProjectFan(v, n, s);
    for (Slot& slot : s.Slots)
    {
      slot.Frame = glm::vec4(1, 0, 0, -1); // the reference's frame for corners no group reaches
      if (slot.Flags & (Degenerate | GroupWithAny))
      {
        continue;
      }
      // The previous edge is the next edge of the triangle across it, when there is one.
      const Index previous = slot.Right >= 0 ? 2 * count + slot.Right : slot.PreviousEdge;
      const glm::vec3 e1(s.X[previous], s.Y[previous], s.Z[previous]);
      const Index next = 2 * count + static_cast<Index>(&slot - s.Slots.data());
      const glm::vec3 e2(s.X[next], s.Y[next], s.Z[next]);
      slot.Angle = Acos(std::clamp(Dot(e1, e2), -1.0f, 1.0f));
    }

    // The members of each group, in fan order (a counting sort by group).
    s.GroupStart.assign(groups + 1, 0);
    for (const Slot& slot : s.Slots)
    {
      if (slot.Group >= 0)
      {
        ++s.GroupStart[slot.Group + 1];
      }
    }
    for (Index g = 0; g < groups; ++g)
    {
      s.GroupStart[g + 1] += s.GroupStart[g];
    }
    s.ByGroup.resize(s.GroupStart[groups]);
    for (Index k = 0; k < count; ++k)
    {
      if (s.Slots[k].Group >= 0)
      {
        s.ByGroup[s.GroupStart[s.Slots[k].Group]++] = k;
      }
    }
    for (Index g = groups; g > 0; --g)
    {
      s.GroupStart[g] = s.GroupStart[g - 1];
    }
    s.GroupStart[0] = 0;
    for (Index g = 0; g < groups; ++g)
    {
      const Index* first = s.ByGroup.data() + s.GroupStart[g];
      const Index* last = s.ByGroup.data() + s.GroupStart[g + 1];
      if (first == last)
      {
        continue;
      }
      const float w = (s.Slots[*first].Flags & OrientPreserving) ? 1.0f : -1.0f;
      if (AllCompatible(s, first, last))
      {
        const glm::vec3 os = Average(s, first, last);
        for (const Index* k = first; k != last; ++k)
        {
          s.Slots[*k].Frame = glm::vec4(os, w);
        }
        continue;
      }
      // Some tangents in the group point exactly opposite ways: each corner averages over
      // the members compatible with it (its "subgroup"), as the reference does.
      s.SubGroups.clear();
      s.SubFrames.clear();
      for (const Index* a = first; a != last; ++a)
      {
        const Slot& sa = s.Slots[*a];
        s.SubMembers.clear();
        for (const Index* b = first; b != last; ++b)
        {
          const Slot& sb = s.Slots[*b];
          if (((sa.Flags | sb.Flags) & GroupWithAny) || *a == *b ||
            (Dot(sa.Os, sb.Os) > ThresholdCos && Dot(sa.Ot, sb.Ot) > ThresholdCos))
          {
            s.SubMembers.push_back(*b);
          }
        }
        auto found = std::find(s.SubGroups.begin(), s.SubGroups.end(), s.SubMembers);
        if (found == s.SubGroups.end())
        {
          s.SubGroups.push_back(s.SubMembers);
          s.SubFrames.push_back(
            Average(s, s.SubMembers.data(), s.SubMembers.data() + s.SubMembers.size()));
          found = s.SubGroups.end() - 1;
        }
        s.Slots[*a].Frame = glm::vec4(s.SubFrames[found - s.SubGroups.begin()], w);
      }
    }

    // Degenerate triangles take the frame of the vertex's first corner in a good triangle.
    const Slot* firstGood = nullptr;
    for (const Slot& slot : s.Slots)
    {
      if (!(slot.Flags & Degenerate))
      {
        firstGood = &slot;
        break;
      }
    }
    for (Slot& slot : s.Slots)
    {
      if ((slot.Flags & Degenerate) && firstGood)
      {
        slot.Frame = firstGood->Frame;
      }
      if (!Finite(glm::vec3(slot.Frame)))
      {
        slot.Frame = glm::vec4(AnyTangent(n), slot.Frame.w);
      }
    }
  }

  // Projects the fan's vectors onto the tangent plane of normal n and normalizes them, all
  // in one loop that the compiler vectorizes: for slot k, its triangle's tangent (at k in
  // X, Y, Z), bitangent (count + k) and edge after the corner (2 count + k), then the edges
  // before the corners where no triangle shares them (slot.PreviousEdge). The slots'
  // tangents and bitangents are set from them.
  void ProjectFan(Index v, const glm::vec3& n, Scratch& s) const
  {
    const Index count = static_cast<Index>(s.Slots.size());
    Index size = 3 * count;
    for (const Slot& slot : s.Slots)
    {
      size += slot.Right < 0 && !(slot.Flags & (Degenerate | GroupWithAny));
    }
    s.X.resize(size);
    s.Y.resize(size);
    s.Z.resize(size);
    const glm::vec3 center = this->Points->Vec3(v);
    auto put = [&s](Index i, const glm::vec3& value)
    {
      s.X[i] = value.x;
      s.Y[i] = value.y;
      s.Z[i] = value.z;
    };
    Index extra = 3 * count;
    for (Index k = 0; k < count; ++k)
    {
      Slot& slot = s.Slots[k];
      const bool good = !(slot.Flags & (Degenerate | GroupWithAny));
      put(k, good ? this->Frames[slot.Triangle].Os : glm::vec3(0.0f));
      put(count + k, good ? this->Frames[slot.Triangle].Ot : glm::vec3(0.0f));
      const vtkIdType base = 3 * static_cast<vtkIdType>(slot.Triangle);
      put(2 * count + k,
        (slot.Flags & Degenerate)
          ? glm::vec3(0.0f)
          : this->Points->Vec3(this->PointOf(base + (slot.Corner + 1) % 3)) - center);
      if (good && slot.Right < 0)
      {
        slot.PreviousEdge = extra;
        put(extra++, this->Points->Vec3(this->PointOf(base + (slot.Corner + 2) % 3)) - center);
      }
    }
    s.NX.assign(size, n.x);
    s.NY.assign(size, n.y);
    s.NZ.assign(size, n.z);
    float* x = s.X.data();
    float* y = s.Y.data();
    float* z = s.Z.data();
    ProjectOntoPlane(s.NX.data(), s.NY.data(), s.NZ.data(), x, y, z, size);
    for (Index k = 0; k < count; ++k)
    {
      s.Slots[k].Os = glm::vec3(x[k], y[k], z[k]);
      s.Slots[k].Ot = glm::vec3(x[count + k], y[count + k], z[count + k]);
    }
  }

  // Projects the vectors (x[i], y[i], z[i]) onto the planes of normals (nx[i], ny[i], nz[i])
  // and normalizes them (MikkTSpace's ProjectNormalized, without branches, in a loop the
  // compiler vectorizes).
  DETAILMAPPING_VECTORIZED_INLINE static void ProjectOntoPlane(
    const float* nx, const float* ny, const float* nz, float* x, float* y, float* z, Index size)
  {
    for (Index i = 0; i < size; ++i)
    {
      const float d = nx[i] * x[i] + ny[i] * y[i] + nz[i] * z[i];
      const float px = x[i] - d * nx[i];
      const float py = y[i] - d * ny[i];
      const float pz = z[i] - d * nz[i];
      const bool notZero = NotZero(px) | NotZero(py) | NotZero(pz);
      const float scale = 1.0f / std::sqrt(px * px + py * py + pz * pz);
      x[i] = notZero ? px * scale : px;
      y[i] = notZero ? py * scale : py;
      z[i] = notZero ? pz * scale : pz;
    }
  }

  // True when no two tangents (nor bitangents) of the group's textured members can be
  // exactly opposite: all lie within 85 degrees of the first one's. Then every corner's
  // subgroup is the whole group.
  static bool AllCompatible(const Scratch& s, const Index* first, const Index* last)
  {
    const Slot* reference = nullptr;
    for (const Index* k = first; k != last; ++k)
    {
      const Slot& slot = s.Slots[*k];
      if (slot.Flags & GroupWithAny)
      {
        continue;
      }
      if (!reference)
      {
        reference = &slot;
      }
      if (!(Dot(slot.Os, reference->Os) > 0.1f && Dot(slot.Ot, reference->Ot) > 0.1f))
      {
        return false;
      }
    }
    return true;
  }

  // The angle-weighted average tangent of the members [first, last). A non-finite
  // contribution (from NaN or Inf in the input, where the reference would give NaN) is
  // left out.
  static glm::vec3 Average(const Scratch& s, const Index* first, const Index* last)
  {
    glm::vec3 os(0.0f);
    for (const Index* k = first; k != last; ++k)
    {
      const Slot& slot = s.Slots[*k];
      if (!(slot.Flags & GroupWithAny) && std::isfinite(slot.Angle) && Finite(slot.Os))
      {
        os = os + slot.Angle * slot.Os;
      }
    }
    return SafeNormalize(os);
  }

  // Splits the fan's corners by point and by frame, and writes the points' outputs.
  void WriteFan(Scratch& s) const
  {
    // The fan's slots by point (welded points share a fan), in fan order within a point.
    const Index count = static_cast<Index>(s.Slots.size());
    s.ByPoint.resize(count);
    bool onePoint = true;
    for (Index k = 0; k < count; ++k)
    {
      s.ByPoint[k] = k;
      onePoint = onePoint && s.Slots[k].Point == s.Slots[0].Point;
    }
    if (!onePoint)
    {
      std::sort(s.ByPoint.begin(), s.ByPoint.end(),
        [&s](Index a, Index b) {
          return s.Slots[a].Point < s.Slots[b].Point ||
            (s.Slots[a].Point == s.Slots[b].Point && a < b);
        });
    }
    for (Index first = 0, last = 0; first < count; first = last)
    {
      const Index p = s.Slots[s.ByPoint[first]].Point;
      while (last < count && s.Slots[s.ByPoint[last]].Point == p)
      {
        ++last;
      }
      s.Classes.clear();
      for (Index r = first; r < last; ++r)
      {
        const Slot& slot = s.Slots[s.ByPoint[r]];
        Index c = 0;
        while (
          c < static_cast<Index>(s.Classes.size()) && !SameFrame(s.Classes[c].Frame, slot.Frame))
        {
          ++c;
        }
        if (c == static_cast<Index>(s.Classes.size()))
        {
          s.Classes.push_back({ slot.Frame, glm::vec3(0.0f), glm::vec3(0.0f), 0.0f });
        }
        if (c > 0 && this->Split)
        {
          s.Splits.push_back({ 3 * static_cast<vtkIdType>(slot.Triangle) + slot.Corner, p, c });
        }
        if (this->Derivatives && !(slot.Flags & (Degenerate | GroupWithAny)))
        {
          this->AddDerivatives(slot.Triangle, slot.Angle, s.Classes[c]);
        }
      }
      for (Index c = 0; c < static_cast<Index>(s.Classes.size()) && (c == 0 || this->Split); ++c)
      {
        PointClass& pc = s.Classes[c];
        this->Finish(pc);
        if (c == 0)
        {
          this->WritePoint(p, pc);
        }
        else
        {
          s.Extras.push_back({ p, c, pc.Frame, pc.Du, pc.Dv });
        }
      }
    }
  }

  void AddDerivatives(Index triangle, float angle, PointClass& pc) const
  {
    const IdT* c = this->Connectivity + 3 * static_cast<vtkIdType>(triangle);
    glm::vec3 du, dv;
    if (detailmapping::TriangleDerivatives(this->Points->Vec3(c[0]), this->Points->Vec3(c[1]),
          this->Points->Vec3(c[2]), this->TCoords->Vec2(c[0]), this->TCoords->Vec2(c[1]),
          this->TCoords->Vec2(c[2]), du, dv) &&
      Finite(du) && Finite(dv) && std::isfinite(angle))
    {
      pc.Du += angle * du;
      pc.Dv += angle * dv;
      pc.Weight += angle;
    }
  }

  // A point class's final values: handedness applied, derivatives averaged.
  void Finish(PointClass& pc) const
  {
    pc.Frame.w *= this->Handedness;
    if (pc.Weight > 0)
    {
      pc.Du /= pc.Weight;
      pc.Dv /= pc.Weight;
    }
  }

  // The output of a point no triangle uses.
  void WriteUnused(Index p) const
  {
    PointClass pc = { glm::vec4(0, 0, 0, 1), glm::vec3(0.0f), glm::vec3(0.0f), 0.0f };
    this->Finish(pc);
    this->WritePoint(p, pc);
  }

  void WritePoint(Index p, const PointClass& pc) const
  {
    std::memcpy(this->Tangents + 4 * static_cast<vtkIdType>(p), &pc.Frame[0], 4 * sizeof(float));
    if (this->TangentsXYZ)
    {
      std::memcpy(
        this->TangentsXYZ + 3 * static_cast<vtkIdType>(p), &pc.Frame[0], 3 * sizeof(float));
    }
    if (this->Derivatives)
    {
      std::memcpy(this->Du + 3 * static_cast<vtkIdType>(p), &pc.Du[0], 3 * sizeof(float));
      std::memcpy(this->Dv + 3 * static_cast<vtkIdType>(p), &pc.Dv[0], 3 * sizeof(float));
    }
  }

  // The common case: the fan of welded vertex v is simple when all its corners belong to
  // point v itself, to triangles of one handedness that have an area and a texture mapping,
  // joined across their edges into one manifold fan (a cycle or a single chain), and no two
  // tangents are nearly opposite. Then the fan is one group and one point class, and the
  // frame is the angle-weighted average of its corners' tangents, as FanFrames would find.
  // Adds the fan to the batch if it may be simple (FinishBatch checks the tangents); returns
  // false, having added nothing, otherwise.
  bool AddSimpleFan(Index v, FanBatch& batch) const
  {
    const Index begin = this->FanOffsets[v];
    const Index count = this->FanOffsets[v + 1] - begin;
    if (count > SimpleFanSize)
    {
      return false;
    }
    Index triangles[SimpleFanSize];
    Index nextPoint[SimpleFanSize];
    Index prevPoint[SimpleFanSize];
    Index nextVertex[SimpleFanSize];
    Index prevVertex[SimpleFanSize];
    std::uint8_t orientation = 0;
    for (Index k = 0; k < count; ++k)
    {
      Index t;
      int corner;
      TriangleCorner(this->FanCorners[begin + k], t, corner);
      const IdT* ids = this->Connectivity + 3 * static_cast<vtkIdType>(t);
      const std::uint8_t flags = this->Flags[t];
      if (static_cast<Index>(ids[corner]) != v || (flags & (Degenerate | GroupWithAny)) ||
        (k > 0 && (flags & OrientPreserving) != orientation))
      {
        return false;
      }
      orientation = flags & OrientPreserving;
      triangles[k] = t;
      nextPoint[k] = static_cast<Index>(ids[corner == 2 ? 0 : corner + 1]);
      prevPoint[k] = static_cast<Index>(ids[corner == 0 ? 2 : corner - 1]);
      nextVertex[k] = this->Representative(nextPoint[k]);
      prevVertex[k] = this->Representative(prevPoint[k]);
    }

    // The slots across each corner's edges: left[k] across (v, next), right[k] across
    // (prev, v), -1 where none is. The fan is not simple where several are. Each corner's
    // next vertex is looked up in a table of the previous vertices; where two of these share
    // a place (the same vertex twice, or a collision of their hashes), every pair is compared
    // instead, over whole vectors of 4 with the ends padded with ids that match nothing.
    Index left[SimpleFanSize];
    Index several = 0;
    bool collided = false;
    for (Index b = 0; b < count; ++b)
    {
      const Index place = FanBatch::MatchPlace(prevVertex[b]);
      collided |= batch.MatchVertex[place] >= 0;
      batch.MatchVertex[place] = prevVertex[b];
      batch.MatchSlot[place] = b;
    }
    for (Index k = 0; k < count; ++k)
    {
      const Index place = FanBatch::MatchPlace(nextVertex[k]);
      left[k] = batch.MatchVertex[place] == nextVertex[k] ? batch.MatchSlot[place] : -1;
    }
    for (Index b = 0; b < count; ++b)
    {
      batch.MatchVertex[FanBatch::MatchPlace(prevVertex[b])] = -1;
    }
    if (collided)
    {
      const Index padded = (count + 3) & ~3;
      std::fill(prevVertex + count, prevVertex + padded, -1);
      for (Index k = 0; k < count; ++k)
      {
        Index matches = 0;
        Index at = 0;
        for (Index b = 0; b < padded; ++b)
        {
          const Index hit = prevVertex[b] == nextVertex[k];
          matches += hit;
          at += hit * b;
        }
        left[k] = matches == 1 ? at : -1;
        several += matches > 1;
      }
    }
    // right[b] at b + 1; borders (left -1) at 0. Filled whole: a fixed-length fill is cheaper.
    Index rightOf[SimpleFanSize + 1];
    std::fill(rightOf, rightOf + SimpleFanSize + 1, -1);
    for (Index k = 0; k < count; ++k)
    {
      Index& r = rightOf[left[k] + 1];
      several += left[k] >= 0 && r >= 0;
      r = k;
    }
    const Index* right = rightOf + 1;
    if (several)
    {
      return false;
    }
    // With one slot at most across each edge, left and right are one-to-one, so their walks
    // from slot 0 end back there (a cycle) or at a border. The fan is one group when they
    // reach all of it; each corner's edges are then nowhere else in the fan, so the reference
    // pairs its triangles the same way.
    Index reached = 1;
    Index walk = left[0];
    for (; walk > 0; walk = left[walk])
    {
      ++reached;
    }
    Index start = 0; // the chain's first slot (whose edge (prev, v) is a border), if any
    for (; walk < 0 && right[start] >= 0; start = right[start])
    {
      ++reached;
    }
    if (reached != count)
    {
      return false;
    }

    // The corners' tangents, bitangents and edges after them, the edge before the chain's
    // start (zero for a cycle), and the normal for each.
    const Index first = batch.CornerCount;
    const Index border = FanBatch::Corners + batch.Size;
    const glm::vec3 center = this->Points->Vec3(v);
    const glm::vec3 n = this->Normals->Vec3(v);
    for (Index k = 0; k < count; ++k)
    {
      const Index i = first + k;
      const Directions& frame = this->Frames[triangles[k]];
      const glm::vec3 edge = this->Points->Vec3(nextPoint[k]) - center;
      batch.Triangle[i] = triangles[k];
      batch.Previous[i] = right[k] >= 0 ? first + right[k] : border;
      FanBatch::Put(batch.TX, batch.TY, batch.TZ, i, frame.Os);
      FanBatch::Put(batch.BX, batch.BY, batch.BZ, i, frame.Ot);
      FanBatch::Put(batch.EX, batch.EY, batch.EZ, i, edge);
      FanBatch::Put(batch.NX, batch.NY, batch.NZ, i, n);
    }
    FanBatch::Put(batch.EX, batch.EY, batch.EZ, border,
      right[start] < 0 ? this->Points->Vec3(prevPoint[start]) - center : glm::vec3(0.0f));
    FanBatch::Put(batch.NX, batch.NY, batch.NZ, border, n);
    batch.Vertex[batch.Size] = v;
    batch.First[batch.Size] = first;
    batch.Count[batch.Size] = count;
    batch.W[batch.Size] = orientation ? 1.0f : -1.0f;
    batch.Normal[batch.Size] = n;
    ++batch.Size;
    batch.CornerCount += count;
    return true;
  }

  // Computes and writes the frames of the batch's fans, and empties it. Fans whose
  // tangents turn out nearly opposite go to FanFrames.
  DETAILMAPPING_VECTORIZED void FinishBatch(FanBatch& b, Scratch& s) const
  {
    const Index corners = b.CornerCount;
    // Tangents and edges projected onto the tangent planes, bitangents too but not
    // normalized.
    ProjectOntoPlane(b.NX, b.NY, b.NZ, b.TX, b.TY, b.TZ, corners);
    ProjectOntoPlane(b.NX, b.NY, b.NZ, b.EX, b.EY, b.EZ, corners);
    ProjectOntoPlane(b.NX + FanBatch::Corners, b.NY + FanBatch::Corners, b.NZ + FanBatch::Corners,
      b.EX + FanBatch::Corners, b.EY + FanBatch::Corners, b.EZ + FanBatch::Corners, b.Size);
    for (Index i = 0; i < corners; ++i)
    {
      const float d = b.NX[i] * b.BX[i] + b.NY[i] * b.BY[i] + b.NZ[i] * b.BZ[i];
      b.BX[i] -= d * b.NX[i];
      b.BY[i] -= d * b.NY[i];
      b.BZ[i] -= d * b.NZ[i];
    }
    // The corners' angles, between the edges before and after them.
    for (Index i = 0; i < corners; ++i)
    {
      b.PX[i] = b.EX[b.Previous[i]];
      b.PY[i] = b.EY[b.Previous[i]];
      b.PZ[i] = b.EZ[b.Previous[i]];
    }
    for (Index i = 0; i < corners; ++i)
    {
      const float d = b.PX[i] * b.EX[i] + b.PY[i] * b.EY[i] + b.PZ[i] * b.EZ[i];
      b.Angle[i] = Acos(std::min(std::max(d, -1.0f), 1.0f));
    }
    // The corners' angle-weighted tangents, zero for those the sums leave out (where the
    // angle or the tangent is not finite). A sum starts at +0 and so is never -0: adding +0
    // to it leaves it as it is.
    for (Index i = 0; i < corners; ++i)
    {
      const float a = b.Angle[i];
      const bool finite =
        std::isfinite(a) & std::isfinite(b.TX[i]) & std::isfinite(b.TY[i]) & std::isfinite(b.TZ[i]);
      b.WX[i] = finite ? a * b.TX[i] : 0.0f;
      b.WY[i] = finite ? a * b.TY[i] : 0.0f;
      b.WZ[i] = finite ? a * b.TZ[i] : 0.0f;
    }

    // Per fan: no two tangents (nor bitangents) nearly opposite, all within 84 degrees of
    // the first (cos > 0.1, for the bitangents without normalizing them); then the
    // angle-weighted sum of the tangents (derivatives too).
    std::uint32_t simple = 0;
    PointClass classes[FanBatch::Vertices];
    for (Index f = 0; f < b.Size; ++f)
    {
      const Index first = b.First[f];
      const Index last = first + b.Count[f];
      const float bb0 =
        b.BX[first] * b.BX[first] + b.BY[first] * b.BY[first] + b.BZ[first] * b.BZ[first];
      Index incompatible = 0;
      for (Index i = first; i < last; ++i)
      {
        const float dots = b.TX[i] * b.TX[first] + b.TY[i] * b.TY[first] + b.TZ[i] * b.TZ[first];
        const float dotb = b.BX[i] * b.BX[first] + b.BY[i] * b.BY[first] + b.BZ[i] * b.BZ[first];
        const float bb = b.BX[i] * b.BX[i] + b.BY[i] * b.BY[i] + b.BZ[i] * b.BZ[i];
        incompatible += !(dots > 0.1f && dotb > 0 && dotb * dotb > 0.01f * bb * bb0);
      }
      simple |= std::uint32_t(incompatible == 0) << f;
      float x = 0.0f;
      float y = 0.0f;
      float z = 0.0f;
      for (Index i = first; i < last; ++i)
      {
        x += b.WX[i];
        y += b.WY[i];
        z += b.WZ[i];
      }
      b.SX[f] = x;
      b.SY[f] = y;
      b.SZ[f] = z;
      PointClass& pc = classes[f];
      pc = { glm::vec4(0.0f), glm::vec3(0.0f), glm::vec3(0.0f), 0.0f };
      if (this->Derivatives)
      {
        for (Index i = first; i < last; ++i)
        {
          this->AddDerivatives(b.Triangle[i], b.Angle[i], pc);
        }
      }
    }
    // The frames: the sums normalized (SafeNormalize, without branches).
    for (Index f = 0; f < b.Size; ++f)
    {
      const float x = b.SX[f];
      const float y = b.SY[f];
      const float z = b.SZ[f];
      const bool notZero = NotZero(x) | NotZero(y) | NotZero(z);
      const float scale = 1.0f / std::sqrt(x * x + y * y + z * z);
      b.SX[f] = notZero ? x * scale : x;
      b.SY[f] = notZero ? y * scale : y;
      b.SZ[f] = notZero ? z * scale : z;
    }
    for (Index f = 0; f < b.Size; ++f)
    {
      if (!(simple & (std::uint32_t(1) << f)))
      {
        this->FanFrames(b.Vertex[f], s);
        this->WriteFan(s);
        continue;
      }
      PointClass& pc = classes[f];
      const glm::vec3 frame(b.SX[f], b.SY[f], b.SZ[f]);
      pc.Frame = glm::vec4(Finite(frame) ? frame : AnyTangent(b.Normal[f]), b.W[f]);
      this->Finish(pc);
      this->WritePoint(b.Vertex[f], pc);
    }
    b.Size = 0;
    b.CornerCount = 0;
  }

  void EvaluateFans()
  {
    vtkSMPTools::For(0, this->NumberOfPoints,
      [&](vtkIdType begin, vtkIdType end)
      {
        Scratch& s = this->Scratches.Local();
        for (vtkIdType v = begin; v < end; ++v)
        {
          if (this->FanOffsets[v] == this->FanOffsets[v + 1])
          {
            if (!this->Welded)
            {
              this->WriteUnused(static_cast<Index>(v)); // no triangle uses it
            }
            continue;
          }
          if (!this->AddSimpleFan(static_cast<Index>(v), s.Batch))
          {
            this->FanFrames(static_cast<Index>(v), s);
            this->WriteFan(s);
          }
          else if (s.Batch.Size == FanBatch::Vertices)
          {
            this->FinishBatch(s.Batch, s);
          }
        }
        this->FinishBatch(s.Batch, s);
      });
    for (Scratch& s : this->Scratches)
    {
      this->Extras.insert(this->Extras.end(), s.Extras.begin(), s.Extras.end());
      this->Splits.insert(this->Splits.end(), s.Splits.begin(), s.Splits.end());
    }
    std::sort(this->Extras.begin(), this->Extras.end(),
      [](const ExtraPoint& a, const ExtraPoint& b)
      { return a.Point < b.Point || (a.Point == b.Point && a.Class < b.Class); });
  }
};

// The input's polys and strips as triangles, and the output's cell data: the verts' and
// lines', then the triangles'.
struct Surface
{
  vtkSmartPointer<vtkCellArray> Triangles;
  vtkSmartPointer<vtkCellData> CellData; // verts, lines, then triangles
};

Surface Triangulate(vtkPolyData* input)
{
  Surface surface;
  vtkCellArray* polys = input->GetPolys();
  const vtkIdType strips = input->GetNumberOfStrips();
  if (strips == 0 && (polys->GetNumberOfCells() == 0 || polys->IsHomogeneous() == 3))
  {
    surface.Triangles = polys;
    surface.CellData = input->GetCellData();
    return surface;
  }
  const vtkIdType before = input->GetNumberOfVerts() + input->GetNumberOfLines();
  const vtkIdType faces = polys->GetNumberOfCells() + strips;
  vtkNew<vtkPolyData> faceMesh;
  faceMesh->SetPoints(input->GetPoints());
  faceMesh->SetPolys(polys);
  faceMesh->SetStrips(input->GetStrips());
  faceMesh->GetCellData()->CopyAllocate(input->GetCellData(), faces);
  faceMesh->GetCellData()->CopyData(input->GetCellData(), 0, faces, before);
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputData(faceMesh);
  triangulate->PassVertsOff();
  triangulate->PassLinesOff();
  triangulate->Update();
  vtkPolyData* triangles = triangulate->GetOutput();
  surface.Triangles = triangles->GetPolys();
  surface.CellData = vtkSmartPointer<vtkCellData>::New();
  const vtkIdType count = triangles->GetNumberOfCells();
  surface.CellData->CopyAllocate(input->GetCellData(), before + count);
  surface.CellData->CopyData(input->GetCellData(), 0, before, 0);
  surface.CellData->CopyData(triangles->GetCellData(), before, count, 0);
  return surface;
}
}

//------------------------------------------------------------------------------
vtkTangentFrames::vtkTangentFrames()
{
  this->SetTangentsArrayName("MikkTSpaceTangents");
  this->SetVTKTangentsArrayName("Tangents");
}

vtkTangentFrames::~vtkTangentFrames()
{
  this->SetTangentsArrayName(nullptr);
  this->SetVTKTangentsArrayName(nullptr);
}

//------------------------------------------------------------------------------
int vtkTangentFrames::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  const std::string name = this->TangentsArrayName ? this->TangentsArrayName : "MikkTSpaceTangents";

  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  if (numberOfPoints == 0)
  {
    vtkWarningMacro("The input mesh is empty: the output is empty too.");
    return 1;
  }
  vtkDataArray* tcoords = input->GetPointData()->GetTCoords();
  if (!tcoords || tcoords->GetNumberOfComponents() < 2)
  {
    vtkErrorMacro("The input has no 2-component point texture coordinates: tangent frames "
                  "need them. The output is empty.");
    return 1;
  }
  if (tcoords->GetNumberOfComponents() > 2)
  {
    vtkWarningMacro("The texture coordinates have " << tcoords->GetNumberOfComponents()
                                                    << " components: using the first two.");
  }
  if (input->GetNumberOfPolys() + input->GetNumberOfStrips() == 0)
  {
    vtkWarningMacro("The input has no polygons or strips: nothing to compute tangent frames "
                    "on. It passes through unchanged.");
    output->ShallowCopy(input);
    return 1;
  }
  if (numberOfPoints >= std::numeric_limits<Index>::max() / 2)
  {
    vtkErrorMacro("The input has too many points (" << numberOfPoints << ").");
    return 1;
  }

  const Surface surface = Triangulate(input);
  const vtkIdType numberOfTriangles = surface.Triangles->GetNumberOfCells();
  if (3 * numberOfTriangles >= std::numeric_limits<Index>::max())
  {
    vtkErrorMacro("The input has too many triangles (" << numberOfTriangles << ").");
    return 1;
  }
  this->UpdateProgress(0.1);

  vtkSmartPointer<vtkDataArray> normals = input->GetPointData()->GetNormals();
  if (!normals)
  {
    vtkWarningMacro("The input has no point normals: computing smooth ones.");
    vtkNew<vtkPolyData> triangles;
    triangles->SetPoints(input->GetPoints());
    triangles->SetPolys(surface.Triangles);
    vtkNew<vtkPolyDataNormals> smooth;
    smooth->SetInputData(triangles);
    smooth->SplittingOff();
    smooth->ConsistencyOff();
    smooth->AutoOrientNormalsOff();
    smooth->ComputePointNormalsOn();
    smooth->ComputeCellNormalsOff();
    smooth->Update();
    normals = smooth->GetOutput()->GetPointData()->GetNormals();
  }
  this->UpdateProgress(0.2);

  const FloatView points(input->GetPoints()->GetData(), 3);
  const FloatView normalView(normals, 3);
  const FloatView tcoordView(tcoords, 2);
  const bool split = this->SplitVertices;
  const bool derivatives = this->OutputDerivatives;

  auto allocate = [numberOfPoints](int components)
  { return NewLargeArray<float>(static_cast<size_t>(components) * numberOfPoints).release(); };
  float* tangents = allocate(4);
  float* xyz = this->GenerateVTKTangents ? allocate(3) : nullptr;
  float* du = derivatives ? allocate(3) : nullptr;
  float* dv = derivatives ? allocate(3) : nullptr;
  const float handedness = this->FlipHandedness ? -1.0f : 1.0f;

  std::vector<ExtraPoint> extras;
  std::vector<SplitCorner> splits;
  vtkIdType nonFinite = 0;
  vtkIdType textured = 0;
  auto run = [&](auto* connectivity)
  {
    using IdT = std::remove_const_t<std::remove_pointer_t<decltype(connectivity)>>;
    MikkTSpace<IdT> mikk;
    mikk.NumberOfPoints = numberOfPoints;
    mikk.NumberOfTriangles = numberOfTriangles;
    mikk.Connectivity = connectivity;
    mikk.Points = &points;
    mikk.Normals = &normalView;
    mikk.TCoords = &tcoordView;
    mikk.Split = split;
    mikk.Derivatives = derivatives;
    mikk.Handedness = handedness;
    mikk.Filter = this;
    mikk.Tangents = tangents;
    mikk.TangentsXYZ = xyz;
    mikk.Du = du;
    mikk.Dv = dv;
    const bool done = mikk.Execute();
    extras = std::move(mikk.Extras);
    splits = std::move(mikk.Splits);
    nonFinite = mikk.NonFinitePoints;
    textured = mikk.TexturedTriangles;
    return done;
  };
  const bool done = surface.Triangles->IsStorage64Bit()
    ? run(surface.Triangles->GetConnectivityArray64()->GetPointer(0))
    : run(surface.Triangles->GetConnectivityArray32()->GetPointer(0));
  if (!done)
  {
    detailmapping::FreeLarge(tangents);
    detailmapping::FreeLarge(xyz);
    detailmapping::FreeLarge(du);
    detailmapping::FreeLarge(dv);
    return 1;
  }
  if (nonFinite > 0)
  {
    vtkWarningMacro(<< nonFinite
                    << " points have NaN or infinite coordinates, normals or texture "
                       "coordinates: the frames around them are arbitrary unit tangents.");
  }
  if (textured == 0)
  {
    vtkWarningMacro("No triangle has both an area and a texture mapping (all are degenerate or "
                    "have collinear texture coordinates): every frame is the default one.");
  }

  // Output points: the input's, then one per extra frame.
  const vtkIdType extra = static_cast<vtkIdType>(extras.size());
  const vtkIdType total = numberOfPoints + extra;
  auto grow = [&](float*& data, int components, auto member)
  {
    if (!data)
    {
      return;
    }
    data = static_cast<float*>(detailmapping::ReallocateLarge(
      data, sizeof(float) * components * numberOfPoints, sizeof(float) * components * total));
    for (vtkIdType e = 0; e < extra; ++e)
    {
      const float* value = &(extras[e].*member)[0];
      std::memcpy(data + components * (numberOfPoints + e), value, components * sizeof(float));
    }
  };
  grow(tangents, 4, &ExtraPoint::Frame);
  grow(xyz, 3, &ExtraPoint::Frame);
  grow(du, 3, &ExtraPoint::Du);
  grow(dv, 3, &ExtraPoint::Dv);

  // Arrays this filter writes replace the input's of the same names.
  const std::string xyzName =
    this->VTKTangentsArrayName ? this->VTKTangentsArrayName : "Tangents";
  vtkNew<vtkPointData> source;
  source->ShallowCopy(input->GetPointData());
  for (const std::string& replaced : { name, xyzName, std::string("dPdu"), std::string("dPdv") })
  {
    source->RemoveArray(replaced.c_str());
  }
  if (normals != input->GetPointData()->GetNormals())
  {
    source->SetNormals(normals);
  }

  output->SetVerts(input->GetVerts());
  output->SetLines(input->GetLines());
  output->GetCellData()->ShallowCopy(surface.CellData);
  if (extra == 0)
  {
    output->SetPoints(input->GetPoints());
    output->GetPointData()->ShallowCopy(source);
    output->SetPolys(surface.Triangles);
  }
  else
  {
    vtkNew<vtkIdList> from;
    vtkNew<vtkIdList> to;
    from->SetNumberOfIds(extra);
    to->SetNumberOfIds(extra);
    for (vtkIdType e = 0; e < extra; ++e)
    {
      from->SetId(e, extras[e].Point);
      to->SetId(e, numberOfPoints + e);
    }
    vtkNew<vtkPoints> newPoints;
    newPoints->SetDataType(input->GetPoints()->GetDataType());
    newPoints->SetNumberOfPoints(total);
    newPoints->GetData()->InsertTuples(0, numberOfPoints, 0, input->GetPoints()->GetData());
    newPoints->GetData()->InsertTuples(to, from, input->GetPoints()->GetData());
    output->SetPoints(newPoints);
    vtkPointData* outPD = output->GetPointData();
    outPD->CopyAllocate(source, total);
    outPD->CopyData(source, 0, numberOfPoints, 0);
    outPD->CopyData(source, from, to);

    // The corners of split points move to the new points.
    auto lookup = [&](const SplitCorner& c)
    {
      const auto it = std::lower_bound(extras.begin(), extras.end(), c,
        [](const ExtraPoint& e, const SplitCorner& k)
        { return e.Point < k.Point || (e.Point == k.Point && e.Class < k.Class); });
      return numberOfPoints + (it - extras.begin());
    };
    vtkNew<vtkCellArray> polys;
    polys->DeepCopy(surface.Triangles);
    auto remap = [&](auto* connectivity)
    {
      vtkSMPTools::For(0, static_cast<vtkIdType>(splits.size()),
        [&](vtkIdType begin, vtkIdType end)
        {
          for (vtkIdType i = begin; i < end; ++i)
          {
            connectivity[splits[i].Corner] = lookup(splits[i]);
          }
        });
    };
    if (polys->IsStorage64Bit())
    {
      remap(polys->GetConnectivityArray64()->GetPointer(0));
    }
    else
    {
      remap(polys->GetConnectivityArray32()->GetPointer(0));
    }
    output->SetPolys(polys);
  }

  vtkPointData* outPD = output->GetPointData();
  auto tangentArray = detailmapping::AdoptLarge<vtkFloatArray>(tangents, total, 4, name.c_str());
  outPD->AddArray(tangentArray);
  if (xyz)
  {
    outPD->SetTangents(detailmapping::AdoptLarge<vtkFloatArray>(xyz, total, 3, xyzName.c_str()));
  }
  if (derivatives)
  {
    outPD->AddArray(detailmapping::AdoptLarge<vtkFloatArray>(du, total, 3, "dPdu"));
    outPD->AddArray(detailmapping::AdoptLarge<vtkFloatArray>(dv, total, 3, "dPdv"));
  }
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkTangentFrames::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent
     << "TangentsArrayName: " << (this->TangentsArrayName ? this->TangentsArrayName : "(none)")
     << "\n";
  os << indent << "SplitVertices: " << this->SplitVertices << "\n";
  os << indent << "GenerateVTKTangents: " << this->GenerateVTKTangents << "\n";
  os << indent << "VTKTangentsArrayName: "
     << (this->VTKTangentsArrayName ? this->VTKTangentsArrayName : "(none)") << "\n";
  os << indent << "FlipHandedness: " << this->FlipHandedness << "\n";
  os << indent << "OutputDerivatives: " << this->OutputDerivatives << "\n";
}
