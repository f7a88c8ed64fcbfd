// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Private to vtkTangentFrames: the welded triangle mesh, the triangle classification
 * (MikkTSpace's per-triangle tangent and bitangent directions and flags) and the corners
 * at each welded vertex (its fan).
 */
#ifndef vtkTangentFramesClassify_h
#define vtkTangentFramesClassify_h

#include "vtkTangentFramesCommon.h"
#include "vtkTangentFramesWeld.h"

#include "DetailMappingVectorized.h"

#include "vtkSMPThreadLocal.h"

#include <algorithm>
#include <atomic>
#include <new>

namespace detailmapping
{
namespace tangentframes
{
// The per-triangle part of MikkTSpace, for a batch of triangles at once in vectorized
// loops: the unit tangent and bitangent directions (sign folded in), the flags for
// handedness, for a missing texture mapping and for two corners at the same position.
struct TriangleBatch
{
  // Triangles per batch: a multiple of the vector width whose inputs and outputs (about
  // 3 KiB) stay in the L1 cache.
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

// The triangles (connectivity of type IdT, three ids each) of a welded mesh: Weld() welds
// its points, ClassifyTriangles() gives each triangle its flags and directions, and
// BuildFans() lists the corners at each welded vertex.
template <typename IdT>
class TriangleTable
{
public:
  // Inputs.
  MeshView Mesh;
  const IdT* Connectivity = nullptr;

  // Outputs.
  vtkIdType NonFinitePoints = 0;   // points with NaN or Inf in position, normal or tcoords
  vtkIdType TexturedTriangles = 0; // triangles with an area and a texture mapping

  // Each stage returns false where memory runs out.
  bool Weld()
  {
    if (!this->Welding.Execute(this->Mesh))
    {
      return false;
    }
    this->Welded = this->Welding.Welded;
    this->Canonical = this->Welding.Canonical.get();
    this->NonFinitePoints = this->Welding.NonFinitePoints;
    return true;
  }

  // The triangles' flags and directions. Each thread also counts the corners at each welded
  // vertex in its chunk of triangles, for BuildFans.
  bool ClassifyTriangles()
  {
    const vtkIdType triangles = this->Mesh.NumberOfTriangles;
    const vtkIdType n = this->Mesh.NumberOfPoints;
    const vtkIdType chunks =
      std::max(1, std::min(vtkSMPTools::GetEstimatedNumberOfThreads(), MaxClassifyChunks));
    this->Flags = NewLargeArray<std::uint8_t>(triangles);
    this->Frames = NewLargeArray<Directions>(triangles);
    this->Cursors.resize(chunks);
    bool allocated = this->Flags && this->Frames;
    for (LargeArray<Index>& count : this->Cursors)
    {
      count = NewLargeArray<Index>(n);
      allocated = allocated && count;
    }
    if (this->Welded)
    {
      this->Used = NewLargeArray<std::atomic<std::uint8_t>>(n);
      allocated = allocated && this->Used;
    }
    if (!allocated)
    {
      return false;
    }
    if (this->Welded)
    {
      detailmapping::For(0, n,
        [this](vtkIdType begin, vtkIdType end)
        {
          for (vtkIdType p = begin; p < end; ++p)
          {
            new (&this->Used[p]) std::atomic<std::uint8_t>(0);
          }
        });
    }
    this->ChunkSize = (triangles + chunks - 1) / chunks;
    vtkSMPThreadLocal<vtkIdType> textured(0);
    vtkSMPThreadLocal<vtkIdType> degenerate(0);
    detailmapping::For(0, chunks, 1,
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
    this->AnyGroupWithAny = this->TexturedTriangles + degenerateTriangles < triangles;
    return true;
  }

  // The corners at each welded vertex, in triangle order: a counting sort, in which each
  // thread has counted (ClassifyTriangles) and now places the corners of one contiguous
  // chunk of triangles. The counts become each chunk's first place at each vertex in a
  // prefix sum over blocks of vertices, which runs in parallel.
  bool BuildFans()
  {
    const vtkIdType n = this->Mesh.NumberOfPoints;
    const vtkIdType chunks = static_cast<vtkIdType>(this->Cursors.size());
    const vtkIdType blocks =
      std::max<vtkIdType>(1, std::min<vtkIdType>(MaxPrefixBlocks, n / MinPrefixBlock));
    const vtkIdType blockSize = (n + blocks - 1) / blocks;
    std::vector<Index> blockStart(blocks + 1, 0);
    detailmapping::For(0, blocks, 1,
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
    this->FanCorners = NewLargeArray<Index>(3 * this->Mesh.NumberOfTriangles);
    if (!this->FanOffsets || !this->FanCorners)
    {
      return false;
    }
    detailmapping::For(0, blocks, 1,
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
    detailmapping::For(0, chunks, 1,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType k = begin; k < end; ++k)
        {
          Index* cursor = this->Cursors[k].get();
          const vtkIdType first = 3 * k * this->ChunkSize;
          const vtkIdType last =
            3 * std::min(this->Mesh.NumberOfTriangles, (k + 1) * this->ChunkSize);
          for (vtkIdType c = first; c < last; ++c)
          {
            this->FanCorners[cursor[this->VertexOf(c)]++] = static_cast<Index>(c);
          }
        }
      });
    this->Cursors.clear();
    return true;
  }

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
  // Whether some triangle has a corner at the point: where no point is welded to another,
  // exactly where the point's fan has corners.
  bool IsUsed(Index point) const
  {
    return this->Welded ? this->Used[point].load(std::memory_order_relaxed) != 0
                        : this->FanOffsets[point] != this->FanOffsets[point + 1];
  }
  Index VertexOf(vtkIdType corner) const { return this->Representative(this->PointOf(corner)); }

  // The classification.
  std::uint8_t FlagsOf(vtkIdType triangle) const { return this->Flags[triangle]; }
  const Directions& DirectionsOf(vtkIdType triangle) const { return this->Frames[triangle]; }
  // The fans: the corner ids (3 * triangle + corner) at welded vertex v, in triangle order.
  const Index* FanBegin(Index v) const { return this->FanCorners.get() + this->FanOffsets[v]; }
  const Index* FanEnd(Index v) const { return this->FanCorners.get() + this->FanOffsets[v + 1]; }

protected:
  // Chunks of triangles that ClassifyTriangles counts corners in: one per thread, at most 8,
  // since each has a count per point that BuildFans sums.
  static constexpr int MaxClassifyChunks = 8;
  // BuildFans' prefix sum over blocks of at least 4096 vertices (less is not worth a task),
  // at most 64 blocks.
  static constexpr vtkIdType MaxPrefixBlocks = 64;
  static constexpr vtkIdType MinPrefixBlock = 4096;

  Welder Welding;
  bool Welded = false;                    // some point's representative is another point
  const Index* Canonical = nullptr;       // point -> welded representative point
  LargeArray<std::atomic<std::uint8_t>> Used; // per point, where Welded: see IsUsed
  LargeArray<std::uint8_t> Flags;         // per triangle
  LargeArray<Directions> Frames;          // per triangle
  bool AnyGroupWithAny = false;           // some triangle has neither area nor texture
  vtkIdType ChunkSize = 0;                // triangles per chunk (ClassifyTriangles, BuildFans)
  std::vector<LargeArray<Index>> Cursors; // per chunk and vertex: corners, then places
  LargeArray<Index> FanOffsets;           // per representative point, into FanCorners
  LargeArray<Index> FanCorners;           // corner ids (3 * triangle + corner), by triangle

  // ClassifyTriangles on one chunk, whose count per point is allocated: `good` counts the
  // textured triangles, `bad` the degenerate ones.
  void ClassifyChunk(vtkIdType chunk, vtkIdType& good, vtkIdType& bad)
  {
    LargeArray<Index>& count = this->Cursors[chunk];
    std::fill(count.get(), count.get() + this->Mesh.NumberOfPoints, 0);
    const vtkIdType begin = chunk * this->ChunkSize;
    const vtkIdType end = std::min(this->Mesh.NumberOfTriangles, begin + this->ChunkSize);
    const FloatView* points = this->Mesh.Points;
    const FloatView* tcoords = this->Mesh.TCoords;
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
          if (this->Welded)
          {
            this->Used[c[k]].store(1, std::memory_order_relaxed);
          }
          const float* p = points->Pointer(c[k]);
          const float* uv = tcoords->Pointer(c[k]);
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
};
}
}

#endif
