// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// The large-block allocator of DetailMappingLargeArray.h: no cache by default (every block
// comes from malloc and a freed one goes back to it); with a cache limit set (large blocks
// mapped on a 2 MiB boundary in whole 4 KiB pages), freed large blocks kept and handed out
// again to requests they fit (but not to ones less than half their size), the limit kept,
// lowered and released; reallocation that keeps the contents; a vtkFloatArray that frees
// its adopted block; vtkDetailMappingBlockCache, the wrapped limit; blocks refused for the
// tests of running out of memory.
#include "DetailMappingLargeArray.h"
#include "DetailMappingTestUtilities.h"
#include "vtkDetailMappingBlockCache.h"

#include "vtkFloatArray.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

int TestLargeArray(int, char*[])
{
  dmtest::Checker check;
  namespace dm = detailmapping;
  constexpr std::size_t MiB = std::size_t(1) << 20;

  // No cache by default.
  check(dm::GetLargeBlockCacheLimit() == 0 && vtkDetailMappingBlockCache::GetLimit() == 0,
    "the cache is off by default");

  // Small blocks and empty ones.
  void* empty = dm::AllocateLarge(0);
  check(empty != nullptr, "a block of 0 bytes is not null");
  void* small = dm::AllocateLarge(1000);
  check(small != nullptr, "a small block");
  std::memset(small, 7, 1000);
  dm::FreeLarge(small);
  dm::FreeLarge(empty);
  dm::FreeLarge(nullptr);
  check(dm::CachedLargeBytes() == 0, "small blocks are not cached");
#if defined(__linux__)
  check(dm::AllocateLarge(~std::size_t(0) - 100) == nullptr, "an impossible size gives null");
#endif

  // A large block: writable; without a cache, from malloc and freed to it.
  auto* large = static_cast<unsigned char*>(dm::AllocateLarge(3 * MiB));
  check(large != nullptr, "a 3 MiB block");
  std::memset(large, 1, 3 * MiB);
  dm::FreeLarge(large);
  check(dm::CachedLargeBytes() == 0, "without a cache limit nothing is kept");

  // Reallocation: in place while the block holds it, moved with its contents after.
  const std::size_t odd = 3 * MiB - 100;
  large = static_cast<unsigned char*>(dm::AllocateLarge(odd));
  for (std::size_t i = 0; i < odd; ++i)
  {
    large[i] = static_cast<unsigned char>(i * 31);
  }
  check(dm::ReallocateLarge(large, odd, odd - 1000) == large, "shrinking stays in place");
  auto* moved = static_cast<unsigned char*>(dm::ReallocateLarge(large, odd, 9 * MiB));
  check(moved != nullptr && moved != large, "growing beyond them moves the block");
  bool kept = moved != nullptr;
  for (std::size_t i = 0; kept && i < odd; ++i)
  {
    kept = moved[i] == static_cast<unsigned char>(i * 31);
  }
  check(kept, "the moved block keeps the contents");
  dm::FreeLarge(moved);

#if defined(__linux__)
  // With a limit: freed blocks kept (in whole pages, not rounded to 2 MiB) and handed out
  // again.
  vtkDetailMappingBlockCache::SetLimit(64 * MiB);
  check(dm::GetLargeBlockCacheLimit() == 64 * MiB, "the wrapped setter sets the limit");
  large = static_cast<unsigned char*>(dm::AllocateLarge(odd));
  check(reinterpret_cast<std::uintptr_t>(large) % (2 * MiB) == 0,
    "with a limit, a large block is mapped on a 2 MiB boundary");
  check(dm::ReallocateLarge(large, odd, 3 * MiB) == large,
    "growing within the mapped block's pages stays in place");
  dm::FreeLarge(large);
  check(dm::CachedLargeBytes() == 3 * MiB, "a freed 3 MiB block is kept as 3 MiB");
  void* again = dm::AllocateLarge(2 * MiB + MiB / 2);
  check(again == large, "a request the kept block fits gets it back");
  check(dm::CachedLargeBytes() == 0, "the block left the cache");
  dm::FreeLarge(again);
  void* big = dm::AllocateLarge(7 * MiB);
  check(big != large, "a request the kept block does not fit gets a new one");
  dm::FreeLarge(big);
  void* two = dm::AllocateLarge(2 * MiB);
  check(two == large, "a request gets the smallest kept block that fits");
  void* other = dm::AllocateLarge(2 * MiB);
  check(other != big, "a request for less than half a kept block does not get it");
  dm::FreeLarge(two);
  dm::FreeLarge(other);
  check(vtkDetailMappingBlockCache::GetCachedBytes() == 7 * MiB + 3 * MiB + 2 * MiB,
    "the wrapped class reports the kept bytes");
#endif

  // A data array frees the block it adopted with FreeLarge.
  {
    const vtkIdType values = vtkIdType(3 * MiB / sizeof(float));
    auto* data = static_cast<float*>(dm::AllocateLarge(values * sizeof(float)));
    std::fill(data, data + values, 0.5f);
    auto array = dm::AdoptLarge<vtkFloatArray>(data, values / 3, 3, "Adopted");
    check(array->GetNumberOfTuples() == values / 3 && array->GetValue(values - 1) == 0.5f &&
        std::string(array->GetName()) == "Adopted",
      "the adopting array holds the block's values, with its name");
    const std::size_t cached = dm::CachedLargeBytes();
    array->Initialize();
#if defined(__linux__)
    check(dm::CachedLargeBytes() == cached + 3 * MiB, "the array's block went to the cache");
#else
    check(dm::CachedLargeBytes() == cached, "nothing is cached");
#endif
  }

#if defined(__linux__)
  // The cache holds no more than its limit; the rest goes back to the system.
  std::vector<void*> blocks;
  for (std::size_t bytes = 0; bytes <= 96 * MiB; bytes += 8 * MiB)
  {
    blocks.push_back(dm::AllocateLarge(8 * MiB)); // never touched: they use no memory
  }
  for (void* block : blocks)
  {
    dm::FreeLarge(block);
  }
  check(dm::CachedLargeBytes() <= 64 * MiB, "the cache keeps to its limit");
  check(dm::CachedLargeBytes() + 8 * MiB > 64 * MiB, "the cache fills up to its limit");
  vtkDetailMappingBlockCache::SetLimit(16 * MiB);
  check(dm::CachedLargeBytes() <= 16 * MiB && dm::CachedLargeBytes() > 0,
    "lowering the limit frees the blocks beyond it");
#endif
  vtkDetailMappingBlockCache::Release();
  check(dm::CachedLargeBytes() == 0, "Release empties the cache");
  void* fresh = dm::AllocateLarge(8 * MiB);
  check(fresh != nullptr, "a block after the release");
  dm::FreeLarge(fresh);
  dm::SetLargeBlockCacheLimit(0);
  fresh = dm::AllocateLarge(8 * MiB);
  dm::FreeLarge(fresh);
  check(dm::CachedLargeBytes() == 0, "a limit of 0 turns the cache off again");

  // Refused blocks, for the tests of running out of memory: after the count, small and
  // large blocks alike, and reallocations that need a new block; counted, and refused no
  // more once the count is negative again.
  dm::FailLargeAllocationsAfter(2);
  void* first = dm::AllocateLarge(100);
  void* second = dm::AllocateLarge(3 * MiB);
  check(first && second, "blocks within the count are handed out");
  check(dm::AllocateLarge(100) == nullptr && dm::AllocateLarge(3 * MiB) == nullptr,
    "blocks beyond the count are refused");
  check(dm::ReallocateLarge(second, 3 * MiB, 9 * MiB) == nullptr,
    "a reallocation that needs a new block is refused");
  check(dm::FailLargeAllocationsAfter(-1) == 5, "every block asked for is counted");
  dm::FreeLarge(first);
  first = dm::AllocateLarge(100);
  check(first != nullptr && dm::FailLargeAllocationsAfter(-1) == 1,
    "with a negative count, none is refused");
  dm::FreeLarge(first);
  dm::FreeLarge(second);
  return check.Result();
}
