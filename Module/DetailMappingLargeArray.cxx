// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
#include "DetailMappingLargeArray.h"
#include "DetailMappingOutOfMemory.h"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <mutex>
#include <unordered_map>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <malloc.h>   // For malloc_usable_size
#include <sys/mman.h> // For mmap, madvise
#define DETAILMAPPING_MAPPED_BLOCKS 1
#endif

namespace detailmapping
{
namespace
{
// FailLargeAllocationsAfter's state: whether blocks are refused after a count, the blocks
// still granted (it goes below zero once they are spent), and the blocks asked for.
std::atomic<bool> Rationed{ false };
std::atomic<long long> Granted{ 0 };
std::atomic<long long> Requested{ 0 };

// Whether the next block may be handed out, counting it.
bool GrantBlock()
{
  Requested.fetch_add(1, std::memory_order_relaxed);
  return !Rationed.load(std::memory_order_relaxed) ||
    Granted.fetch_sub(1, std::memory_order_relaxed) > 0;
}
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkDataArray> NewLargeDataArray(
  int dataType, const char* name, int components, vtkIdType tuples)
{
  auto array = vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(dataType));
  const int size = vtkDataArray::GetDataTypeSize(dataType);
  if (!array || size <= 0 || components <= 0 || tuples < 0 ||
    tuples > std::numeric_limits<vtkIdType>::max() / components / size)
  {
    return nullptr;
  }
  array->SetName(name); // before the block, which nothing may then leak
  const vtkIdType values = tuples * components;
  void* data = AllocateLarge(static_cast<std::size_t>(values) * size);
  if (!data)
  {
    return nullptr;
  }
  AdoptLargeBlock(array, data, values, components);
  return array;
}

//------------------------------------------------------------------------------
void AdoptLargeBlock(vtkDataArray* array, void* data, vtkIdType values, int components)
{
  array->SetNumberOfComponents(components);
  array->SetVoidArray(data, values, 0, vtkAbstractArray::VTK_DATA_ARRAY_USER_DEFINED);
  array->SetArrayFreeFunction(FreeLarge);
}

//------------------------------------------------------------------------------
int& SMPDispatchDepth()
{
  thread_local int depth = 0;
  return depth;
}

//------------------------------------------------------------------------------
long long FailLargeAllocationsAfter(long long count)
{
  Granted = count;
  Rationed = count >= 0;
  return Requested.exchange(0);
}

#if defined(DETAILMAPPING_MAPPED_BLOCKS)
namespace
{
constexpr std::size_t Huge = std::size_t(2) << 20;
constexpr std::size_t Page = std::size_t(4) << 10;

using Block = std::pair<void*, std::size_t>;

// The mapped blocks: the size of each, those freed and kept (oldest first), and the limit.
struct BlockCache
{
  std::mutex Lock;
  std::unordered_map<void*, std::size_t> Sizes;
  std::vector<Block> Free;
  std::size_t Cached = 0;
  std::atomic<std::size_t> Limit{ 0 };

  // Takes the oldest kept blocks out until at most `limit` bytes are kept; returns them
  // (to be unmapped outside the lock). Called with the lock held.
  std::vector<Block> TrimTo(std::size_t limit)
  {
    std::vector<Block> released;
    auto oldest = this->Free.begin();
    while (this->Cached > limit)
    {
      this->Cached -= oldest->second;
      this->Sizes.erase(oldest->first);
      released.push_back(*oldest++);
    }
    this->Free.erase(this->Free.begin(), oldest);
    return released;
  }
};

// Never destroyed: arrays may free their blocks during static destruction.
BlockCache& Cache()
{
  static BlockCache* cache = new BlockCache;
  return *cache;
}

void Unmap(const std::vector<Block>& blocks)
{
  for (const Block& block : blocks)
  {
    munmap(block.first, block.second);
  }
}

// `bytes` (a multiple of Page) of fresh memory aligned to Huge, or null.
void* Map(std::size_t bytes)
{
  void* mapped =
    mmap(nullptr, bytes + Huge, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (mapped == MAP_FAILED)
  {
    return nullptr;
  }
  const std::uintptr_t begin = reinterpret_cast<std::uintptr_t>(mapped);
  const std::uintptr_t aligned = (begin + Huge - 1) / Huge * Huge;
  if (aligned > begin)
  {
    munmap(mapped, aligned - begin);
  }
  munmap(reinterpret_cast<void*>(aligned + bytes), begin + Huge - aligned);
  void* block = reinterpret_cast<void*>(aligned);
#if defined(MADV_HUGEPAGE)
  madvise(block, bytes, MADV_HUGEPAGE);
#endif
  return block;
}

// The smallest kept block of at least `bytes` and at most twice that, out of the cache, or
// null.
void* Reuse(BlockCache& cache, std::size_t bytes)
{
  std::lock_guard<std::mutex> lock(cache.Lock);
  auto best = cache.Free.end();
  for (auto it = cache.Free.begin(); it != cache.Free.end(); ++it)
  {
    if (it->second >= bytes && it->second / 2 <= bytes &&
      (best == cache.Free.end() || it->second < best->second))
    {
      best = it;
    }
  }
  if (best == cache.Free.end())
  {
    return nullptr;
  }
  void* block = best->first;
  cache.Cached -= best->second;
  cache.Free.erase(best);
  return block;
}
}

//------------------------------------------------------------------------------
void* AllocateLarge(std::size_t bytes)
{
  if (!GrantBlock())
  {
    return nullptr;
  }
  if (bytes < MappedBlockSize)
  {
    return std::malloc(bytes > 0 ? bytes : 1);
  }
  if (bytes > std::numeric_limits<std::size_t>::max() / 2)
  {
    return nullptr; // no such block can be mapped, and rounding it up would overflow
  }
  const std::size_t rounded = (bytes + Page - 1) / Page * Page;
  BlockCache& cache = Cache();
  if (cache.Limit.load(std::memory_order_relaxed) == 0)
  {
    // From malloc, as VTK's arrays are, so that memory the process freed is reused alike.
    // Not over-aligned: glibc maps a block of its own at or above its threshold, which it
    // raises to the size of such a block when it is freed, so that a block of the same
    // size after it comes from the heap, and is reused, only if the request is no larger.
    void* block = std::malloc(bytes);
#if defined(MADV_HUGEPAGE)
    const std::uintptr_t begin = reinterpret_cast<std::uintptr_t>(block);
    const std::uintptr_t first = (begin + Huge - 1) / Huge * Huge;
    const std::uintptr_t last = (begin + bytes) / Huge * Huge;
    if (block && last > first)
    {
      madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
    }
#endif
    return block;
  }
  if (void* block = Reuse(cache, rounded))
  {
    return block;
  }
  void* block = Map(rounded);
  if (block)
  {
    std::lock_guard<std::mutex> lock(cache.Lock);
    cache.Sizes[block] = rounded;
  }
  return block;
}

//------------------------------------------------------------------------------
void FreeLarge(void* block)
{
  if (!block)
  {
    return;
  }
  BlockCache& cache = Cache();
  std::vector<Block> released;
  {
    std::unique_lock<std::mutex> lock(cache.Lock);
    const auto it = cache.Sizes.find(block);
    if (it == cache.Sizes.end())
    {
      lock.unlock();
      std::free(block); // a small block, from malloc
      return;
    }
    cache.Free.emplace_back(block, it->second);
    cache.Cached += it->second;
    released = cache.TrimTo(cache.Limit.load(std::memory_order_relaxed));
  }
  Unmap(released);
}

//------------------------------------------------------------------------------
void* ReallocateLarge(void* block, std::size_t used, std::size_t bytes)
{
  if (block)
  {
    BlockCache& cache = Cache();
    std::lock_guard<std::mutex> lock(cache.Lock);
    const auto it = cache.Sizes.find(block);
    if (bytes <= (it != cache.Sizes.end() ? it->second : malloc_usable_size(block)))
    {
      return block;
    }
  }
  void* moved = AllocateLarge(bytes);
  if (moved && block)
  {
    std::memcpy(moved, block, std::min(used, bytes));
    FreeLarge(block);
  }
  return moved;
}

//------------------------------------------------------------------------------
void SetLargeBlockCacheLimit(std::size_t bytes)
{
  BlockCache& cache = Cache();
  std::vector<Block> released;
  {
    std::lock_guard<std::mutex> lock(cache.Lock);
    cache.Limit = bytes;
    released = cache.TrimTo(bytes);
  }
  Unmap(released);
}

std::size_t GetLargeBlockCacheLimit()
{
  return Cache().Limit.load(std::memory_order_relaxed);
}

//------------------------------------------------------------------------------
std::size_t CachedLargeBytes()
{
  BlockCache& cache = Cache();
  std::lock_guard<std::mutex> lock(cache.Lock);
  return cache.Cached;
}

//------------------------------------------------------------------------------
void ReleaseCachedLargeBlocks()
{
  BlockCache& cache = Cache();
  std::vector<Block> released;
  {
    std::lock_guard<std::mutex> lock(cache.Lock);
    released = cache.TrimTo(0);
  }
  Unmap(released);
}

#else
// Elsewhere, every block comes from malloc and nothing is kept.
void* AllocateLarge(std::size_t bytes)
{
  return GrantBlock() ? std::malloc(bytes > 0 ? bytes : 1) : nullptr;
}

void FreeLarge(void* block)
{
  std::free(block);
}

void* ReallocateLarge(void* block, std::size_t used, std::size_t bytes)
{
  if (bytes <= used && block)
  {
    return block;
  }
  return GrantBlock() ? std::realloc(block, bytes > 0 ? bytes : 1) : nullptr;
}

namespace
{
std::atomic<std::size_t> Limit{ 0 };
}

void SetLargeBlockCacheLimit(std::size_t bytes)
{
  Limit = bytes;
}

std::size_t GetLargeBlockCacheLimit()
{
  return Limit;
}

std::size_t CachedLargeBytes()
{
  return 0;
}

void ReleaseCachedLargeBlocks() {}
#endif
}
