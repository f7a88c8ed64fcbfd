// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Private to vtkTangentFrames: the weld, MikkTSpace's first step. Points with identical
 * position, normal and texture coordinate become one vertex.
 */
#ifndef vtkTangentFramesWeld_h
#define vtkTangentFramesWeld_h

#include "vtkTangentFramesCommon.h"

#include "vtkSMPThreadLocal.h"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <new>

namespace detailmapping
{
namespace tangentframes
{
// Welds points with identical position, normal and texture coordinate (as floats, so -0 and
// +0 are the same and NaN is like nothing: a point with a NaN stays alone). Which point of
// a class represents it does not change any frame (and WeldInTable, threaded, may pick
// another one from run to run). Where points are mostly distinct (an indexed mesh), a
// random-access table as large as the mesh would miss the cache on every point, so
// WeldInBuckets puts them first into buckets by their hashes. Where most points repeat
// others (unindexed triangles), most of the time goes to comparing keys, which WeldInTable
// does with fewer reads. Each returns false where memory runs out.
class Welder
{
public:
  // Outputs: point -> representative point (set only when Welded), whether some point's
  // representative is another point, and the points with NaN or Inf in their key.
  LargeArray<Index> Canonical;
  bool Welded = false;
  vtkIdType NonFinitePoints = 0;

  bool Execute(const MeshView& mesh)
  {
    return mesh.NumberOfPoints > mesh.NumberOfTriangles ? this->WeldInTable(mesh)
                                                        : this->WeldInBuckets(mesh);
  }

  Index Representative(Index point) const { return this->Welded ? this->Canonical[point] : point; }

  // The two ways, public for the tests (each must weld the same classes).

  // The points are put into buckets by the top bits of their hashes (a counting sort over
  // contiguous chunks, so that each bucket lists its points in order), and each bucket is
  // welded in a small table of its own that stays in the cache.
  bool WeldInBuckets(const MeshView& mesh)
  {
    this->Mesh = mesh;
    const vtkIdType n = mesh.NumberOfPoints;
    int bucketBits = 0;
    while (bucketBits < MaxBucketBits && (n >> bucketBits) > PointsPerBucket)
    {
      ++bucketBits;
    }
    const vtkIdType buckets = vtkIdType(1) << bucketBits;
    auto bucketOf = [bucketBits](std::uint64_t entry)
    { return bucketBits ? static_cast<vtkIdType>(entry >> (64 - bucketBits)) : 0; };
    const vtkIdType chunks =
      std::max(1, std::min(2 * vtkSMPTools::GetEstimatedNumberOfThreads(), MaxBucketChunks));
    const vtkIdType chunkSize = (n + chunks - 1) / chunks;

    // Each point's entry: the top 32 bits of its hash, then its id; Empty when its key has
    // a NaN (then it is in a class of its own).
    LargeArray<std::uint64_t> entries = NewLargeArray<std::uint64_t>(n);
    if (!entries)
    {
      return false;
    }
    std::vector<Index> counts(static_cast<size_t>(chunks * buckets), 0);
    std::vector<vtkIdType> nonFinite(chunks, 0);
    detailmapping::For(0, chunks, 1,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType k = begin; k < end; ++k)
        {
          Index* count = counts.data() + k * buckets;
          vtkIdType bad = 0;
          for (vtkIdType i = k * chunkSize; i < std::min(n, (k + 1) * chunkSize); ++i)
          {
            float key[KeySize];
            bool finite, nan;
            const std::uint64_t h = this->Hash(i, key, finite, nan);
            bad += !finite;
            const std::uint64_t entry = (h & ~LowBits) | static_cast<std::uint32_t>(i);
            entries[i] = nan ? Empty : entry;
            count[bucketOf(entry)] += !nan;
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
    if (!sorted)
    {
      return false;
    }
    detailmapping::For(0, chunks, 1,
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
    detailmapping::For(0, buckets,
      [&](vtkIdType begin, vtkIdType end)
      {
        std::vector<std::uint64_t>& table = tables.Local();
        vtkIdType& merged = welded.Local();
        for (vtkIdType b = begin; b < end; ++b)
        {
          const Index first = bucketStart[b];
          const Index last = bucketStart[b + 1];
          size_t size = MinBucketTable;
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
            const Index i = static_cast<Index>(entry & LowBits);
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
                const Index other = static_cast<Index>(current & LowBits);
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
      return true;
    }
    this->Canonical = NewLargeArray<Index>(n);
    if (!this->Canonical)
    {
      return false;
    }
    detailmapping::For(0, n,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType i = begin; i < end; ++i)
        {
          this->Canonical[i] = static_cast<Index>(i);
        }
      });
    detailmapping::For(0, static_cast<vtkIdType>(sum),
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType e = begin; e < end; ++e)
        {
          if (sorted[e] != Empty)
          {
            this->Canonical[sorted[e] & LowBits] = static_cast<Index>(sorted[e] >> 32);
          }
        }
      });
    return true;
  }

  // One concurrent hash table whose slots hold a point id and 32 bits of its hash: first one
  // for a quarter of the points as distinct keys (unindexed triangles have about a sixth),
  // at most half full, which is a quarter of the memory to fault in and to miss the cache
  // on; where more keys than that are distinct, one for all of them.
  bool WeldInTable(const MeshView& mesh)
  {
    this->Mesh = mesh;
    const vtkIdType n = mesh.NumberOfPoints;
    const TableWeld first = this->TryWeldInTable(n, 2 * (n / ExpectedDistinctShare));
    if (first == TableWeld::Full)
    {
      return this->TryWeldInTable(n, 2 * n) == TableWeld::Done; // never full: half at most
    }
    return first == TableWeld::Done;
  }

private:
  enum class TableWeld
  {
    Done,
    Full, // given up: more than half of the slots filled
    OutOfMemory
  };

  // WeldInTable in a table of at least `slots` slots.
  TableWeld TryWeldInTable(vtkIdType n, vtkIdType slots)
  {
    this->Canonical = NewLargeArray<Index>(n);
    const vtkIdType threads = std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
    size_t size = MinTable;
    while (size < static_cast<size_t>(std::max(slots, 64 * threads * PrefetchBatch)))
    {
      size *= 2;
    }
    const size_t mask = size - 1;
    // The filled slots, counted in steps of about `flush` per thread: the table is never more
    // than half full, plus what the threads have not counted yet (at most an eighth, plus a
    // batch each, a 64th), so that a free slot is always found.
    const vtkIdType flush = std::min<vtkIdType>(1024, size / (8 * threads));
    const vtkIdType limit = static_cast<vtkIdType>(size / 2);
    std::atomic<vtkIdType> filled(0);
    std::atomic<bool> overflow(false);
    LargeArray<std::atomic<std::uint64_t>> table = NewLargeArray<std::atomic<std::uint64_t>>(size);
    if (!this->Canonical || !table)
    {
      return TableWeld::OutOfMemory;
    }
    detailmapping::For(0, static_cast<vtkIdType>(size),
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType i = begin; i < end; ++i)
        {
          new (&table[i]) std::atomic<std::uint64_t>(Empty);
        }
      });
    vtkSMPThreadLocal<vtkIdType> nonFinite(0);
    vtkSMPThreadLocal<vtkIdType> welded(0);
    detailmapping::For(0, n,
      [&](vtkIdType begin, vtkIdType end)
      {
        vtkIdType& bad = nonFinite.Local();
        vtkIdType& merged = welded.Local();
        vtkIdType inserted = 0;
        for (vtkIdType first = begin; first < end; first += PrefetchBatch)
        {
          if (inserted >= flush)
          {
            if (filled.fetch_add(inserted) + inserted > limit)
            {
              overflow = true;
            }
            inserted = 0;
          }
          if (overflow.load(std::memory_order_relaxed))
          {
            return;
          }
          const vtkIdType size = std::min(PrefetchBatch, end - first);
          float keys[PrefetchBatch][KeySize];
          std::uint64_t hashes[PrefetchBatch];
          bool nan[PrefetchBatch];
          for (vtkIdType b = 0; b < size; ++b)
          {
            bool finite;
            hashes[b] = this->Hash(first + b, keys[b], finite, nan[b]);
            bad += !finite;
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
            if (nan[b])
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
                ++inserted;
                break;
              }
              // The slot is taken (perhaps just now): is it this point's class?
              if ((current >> 32) == tag)
              {
                const Index other = static_cast<Index>(current & LowBits);
                float o[KeySize];
                this->Key(other, o);
                if (std::equal(o, o + KeySize, k))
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
    if (overflow)
    {
      return TableWeld::Full;
    }
    for (vtkIdType bad : nonFinite)
    {
      this->NonFinitePoints += bad;
    }
    for (vtkIdType merged : welded)
    {
      this->Welded = this->Welded || merged > 0;
    }
    return TableWeld::Done;
  }

  // A key: position, normal, texture coordinate.
  static constexpr int KeySize = 8;
  // An empty table slot or bucket entry (no point id reaches 2^32 - 1).
  static constexpr std::uint64_t Empty = ~std::uint64_t(0);
  // The point id's half of an entry; the hash's 32 bits are the other half.
  static constexpr std::uint64_t LowBits = 0xffffffffu;
  // FNV-1a's 64-bit offset basis and prime: a fast hash that mixes every byte of the key.
  static constexpr std::uint64_t FnvOffsetBasis = 1469598103934665603ull;
  static constexpr std::uint64_t FnvPrime = 1099511628211ull;
  // A float's sign bit, and the bits of +infinity.
  static constexpr std::uint32_t SignBit = 0x80000000u;
  static constexpr std::uint32_t InfinityBits = 0x7f800000u;
  // Points per bucket at most (while buckets may still double): a table of twice that many
  // 8-byte slots, 32 KiB, stays in the L1 or L2 cache.
  static constexpr vtkIdType PointsPerBucket = 2048;
  // At most 2^20 buckets, so that the per-chunk bucket counts stay small beside the mesh.
  static constexpr int MaxBucketBits = 20;
  // Chunks of the counting sort: twice the threads for balance, at most 16 since each
  // chunk has a count per bucket.
  static constexpr int MaxBucketChunks = 16;
  // WeldInTable's first table is for at most 1 / ExpectedDistinctShare of the points as
  // distinct keys.
  static constexpr vtkIdType ExpectedDistinctShare = 4;
  // The smallest table of a bucket, and of WeldInTable: powers of two, small enough to
  // clear in no time.
  static constexpr size_t MinBucketTable = 16;
  static constexpr size_t MinTable = 1024;
  // Points hashed ahead of their table lookups, so that the slots' cache misses (the table
  // is large) overlap: enough that a batch's first lookup comes after its slot has arrived
  // from memory (16 made the weld of 3M unindexed points 20 % slower; 128 was no faster).
  static constexpr vtkIdType PrefetchBatch = 64;

  MeshView Mesh;

  // The hash of point i's key, the key itself, whether all its values are finite and
  // whether one is NaN. Told from the largest of the values' bit patterns without the sign,
  // which order as the magnitudes do, NaN's above infinity's: integer work on the bits the
  // hash reads anyway, in place of a floating-point test per value.
  std::uint64_t Hash(vtkIdType i, float key[KeySize], bool& finite, bool& nan) const
  {
    this->Key(i, key);
    std::uint64_t h = FnvOffsetBasis;
    std::uint32_t largest = 0;
    for (int c = 0; c < KeySize; ++c)
    {
      std::uint32_t bits;
      std::memcpy(&bits, &key[c], sizeof bits);
      largest = std::max(largest, bits & ~SignBit);
      h = (h ^ bits) * FnvPrime;
    }
    finite = largest < InfinityBits;
    nan = largest > InfinityBits;
    return h ^ (h >> 31);
  }

  // Point i's weld key, with -0 made +0. Each value goes from its array into the key once:
  // a copy of the arrays' values made +0 afterwards is read back in wider loads than the
  // copy's stores, which the processor cannot forward from them; that stall was 40 % of the
  // weld of unindexed triangles.
  void Key(vtkIdType i, float key[KeySize]) const
  {
    const float* p = this->Mesh.Points->Pointer(i);
    const float* n = this->Mesh.Normals->Pointer(i);
    const float* t = this->Mesh.TCoords->Pointer(i);
    key[0] = p[0] + 0.0f;
    key[1] = p[1] + 0.0f;
    key[2] = p[2] + 0.0f;
    key[3] = n[0] + 0.0f;
    key[4] = n[1] + 0.0f;
    key[5] = n[2] + 0.0f;
    key[6] = t[0] + 0.0f;
    key[7] = t[1] + 0.0f;
  }

  bool SameKey(vtkIdType a, vtkIdType b) const
  {
    float ka[KeySize];
    float kb[KeySize];
    this->Key(a, ka);
    this->Key(b, kb);
    return std::equal(ka, ka + KeySize, kb);
  }
};
}
}

#endif
