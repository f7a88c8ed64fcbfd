// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
#include "DetailMappingLargeArray.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <mutex>
#include <unordered_map>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h> // For mmap, madvise
#define DETAILMAPPING_MAPPED_BLOCKS 1
#endif

namespace detailmapping
{
#if defined(DETAILMAPPING_MAPPED_BLOCKS)
namespace
{
constexpr std::size_t Huge = std::size_t(2) << 20;
constexpr std::size_t Mapped = std::size_t(256) << 10; // blocks from this size on are mapped

// The mapped blocks: the size of each, and those freed, oldest first.
struct BlockCache
{
  std::mutex Lock;
  std::unordered_map<void*, std::size_t> Sizes;
  std::vector<std::pair<void*, std::size_t>> Free;
  std::size_t Cached = 0;
};

// Never destroyed: arrays may free their blocks during static destruction.
BlockCache& Cache()
{
  static BlockCache* cache = new BlockCache;
  return *cache;
}

// `bytes` (a multiple of Huge) of fresh memory aligned to Huge, or null.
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
}

//------------------------------------------------------------------------------
void* AllocateLarge(std::size_t bytes)
{
  if (bytes < Mapped)
  {
    return std::malloc(bytes > 0 ? bytes : 1);
  }
  if (bytes > std::numeric_limits<std::size_t>::max() / 2)
  {
    return nullptr; // no such block can be mapped, and rounding it up would overflow
  }
  const std::size_t rounded = (bytes + Huge - 1) / Huge * Huge;
  BlockCache& cache = Cache();
  {
    // The smallest cached block that fits, if it is no more than twice the size.
    std::lock_guard<std::mutex> lock(cache.Lock);
    auto best = cache.Free.end();
    for (auto it = cache.Free.begin(); it != cache.Free.end(); ++it)
    {
      if (it->second >= rounded && it->second <= 2 * rounded &&
        (best == cache.Free.end() || it->second < best->second))
      {
        best = it;
      }
    }
    if (best != cache.Free.end())
    {
      void* block = best->first;
      cache.Cached -= best->second;
      cache.Free.erase(best);
      return block;
    }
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
  std::vector<std::pair<void*, std::size_t>> released;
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
    auto oldest = cache.Free.begin();
    while (cache.Cached > LargeBlockCacheLimit)
    {
      cache.Cached -= oldest->second;
      cache.Sizes.erase(oldest->first);
      released.push_back(*oldest++);
    }
    cache.Free.erase(cache.Free.begin(), oldest);
  }
  for (const auto& unmapped : released)
  {
    munmap(unmapped.first, unmapped.second);
  }
}

//------------------------------------------------------------------------------
void* ReallocateLarge(void* block, std::size_t used, std::size_t bytes)
{
  if (block)
  {
    BlockCache& cache = Cache();
    std::lock_guard<std::mutex> lock(cache.Lock);
    const auto it = cache.Sizes.find(block);
    if (it != cache.Sizes.end() ? bytes <= it->second : bytes <= used)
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
  std::vector<std::pair<void*, std::size_t>> released;
  {
    std::lock_guard<std::mutex> lock(cache.Lock);
    released.swap(cache.Free);
    for (const auto& block : released)
    {
      cache.Sizes.erase(block.first);
    }
    cache.Cached = 0;
  }
  for (const auto& block : released)
  {
    munmap(block.first, block.second);
  }
}

#else
// Elsewhere, every block comes from malloc.
void* AllocateLarge(std::size_t bytes)
{
  return std::malloc(bytes > 0 ? bytes : 1);
}

void FreeLarge(void* block)
{
  std::free(block);
}

void* ReallocateLarge(void* block, std::size_t used, std::size_t bytes)
{
  return bytes <= used && block ? block : std::realloc(block, bytes > 0 ? bytes : 1);
}

std::size_t CachedLargeBytes()
{
  return 0;
}

void ReleaseCachedLargeBlocks() {}
#endif
}
