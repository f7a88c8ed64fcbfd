// Uninitialized memory for large work and output arrays. On Linux, the whole 2 MiB pages
// inside blocks of 4 MiB or more are advised onto transparent huge pages: filling fresh
// memory costs a page fault per page, and in a virtual machine a 4 KiB fault can cost more
// than the work done on the page (about 17 us a fault where this was measured; a third of
// vtkTangentFrames' time). The blocks come from malloc itself, not aligned to huge pages,
// so that, once freed, they can stay in the heap and serve the next run without a single
// page fault: blocks aligned to 2 MiB each left up to 2 MiB unused in the heap, which then
// grew and was trimmed back on every run. Blocks are released with std::free, so they can also be
// handed to a vtkDataArray with VTK_DATA_ARRAY_FREE.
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
  void* block = std::malloc(bytes);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::size_t Huge = std::size_t(2) << 20;
  if (block && bytes >= 2 * Huge)
  {
    const std::size_t start = reinterpret_cast<std::size_t>(block);
    const std::size_t begin = (start + Huge - 1) / Huge * Huge;
    const std::size_t end = (start + bytes) / Huge * Huge;
    madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
  }
#endif
  return block;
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
