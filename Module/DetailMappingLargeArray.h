// Uninitialized memory for large work and output arrays. On Linux, blocks of 2 MiB or more
// are aligned to 2 MiB and advised onto transparent huge pages: filling fresh memory costs a
// page fault per page, and in a virtual machine a 4 KiB fault can cost more than the work
// done on the page (about 17 us a fault where this was measured; a third of
// vtkTangentFrames' time). Blocks are released with std::free, so they can also be handed
// to a vtkDataArray with VTK_DATA_ARRAY_FREE.
#ifndef DetailMappingLargeArray_h
#define DetailMappingLargeArray_h

#include <cstddef>
#include <cstdlib>
#include <memory>

#if defined(__linux__)
#include <sys/mman.h> // For madvise
#endif

namespace detailmapping
{
// At least `bytes` of uninitialized memory (never a null block for 0 bytes), or null.
inline void* AllocateLarge(std::size_t bytes)
{
  bytes = bytes > 0 ? bytes : 1;
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::size_t Huge = std::size_t(2) << 20;
  if (bytes >= Huge)
  {
    const std::size_t rounded = (bytes + Huge - 1) / Huge * Huge;
    if (void* block = std::aligned_alloc(Huge, rounded))
    {
      madvise(block, rounded, MADV_HUGEPAGE);
      return block;
    }
  }
#endif
  return std::malloc(bytes);
}

struct FreeDeleter
{
  void operator()(void* block) const { std::free(block); }
};

// An uninitialized array of trivial T from AllocateLarge (null when out of memory).
template <typename T>
using LargeArray = std::unique_ptr<T[], FreeDeleter>;

template <typename T>
LargeArray<T> NewLargeArray(std::size_t n)
{
  return LargeArray<T>(static_cast<T*>(AllocateLarge(sizeof(T) * n)));
}
}

#endif
