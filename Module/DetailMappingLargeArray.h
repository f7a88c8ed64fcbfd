// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Uninitialized memory for large work and output arrays.
//
// On Linux, blocks of 256 KiB or more are mapped on their own, in whole 2 MiB pages that are
// aligned and advised onto transparent huge pages: filling fresh memory costs a page fault
// per page, and in a virtual machine a 4 KiB fault can cost more than the work done on the
// page (about 17 us a fault where this was measured). Such blocks are not returned to the
// system when freed: up to LargeBlockCacheLimit bytes of them are kept and handed out
// again, because memory the system has taken back costs as much to fault in again as fresh
// memory (on the virtual machine where this was measured, up to ten times more), while a
// filter that runs again (a time step, a changed parameter) asks for blocks of the same
// sizes. Smaller blocks come from malloc.
//
// Free blocks with FreeLarge, never with std::free; AdoptLarge makes one the memory of a
// new vtkDataArray.
#ifndef DetailMappingLargeArray_h
#define DetailMappingLargeArray_h

#include "DetailMappingCoreModule.h" // For export macro
#include "vtkAbstractArray.h"        // For VTK_DATA_ARRAY_USER_DEFINED
#include "vtkSmartPointer.h"         // For vtkSmartPointer
#include "vtkType.h"                 // For vtkIdType

#include <cstddef>
#include <memory>

namespace detailmapping
{
// Bytes of freed large blocks kept for reuse, at most; beyond them the oldest are unmapped.
constexpr std::size_t LargeBlockCacheLimit = std::size_t(256) << 20;

// At least `bytes` of uninitialized memory (never a null block for 0 bytes), or null.
DETAILMAPPINGCORE_EXPORT void* AllocateLarge(std::size_t bytes);

// Frees a block from AllocateLarge or ReallocateLarge (null is ignored).
DETAILMAPPINGCORE_EXPORT void FreeLarge(void* block);

// A block of at least `bytes` that begins with the first `used` bytes of `block` (which it
// frees unless it is the block returned), or null, leaving `block` as it was.
DETAILMAPPINGCORE_EXPORT void* ReallocateLarge(void* block, std::size_t used, std::size_t bytes);

// The bytes of freed large blocks now kept for reuse.
DETAILMAPPINGCORE_EXPORT std::size_t CachedLargeBytes();

// Returns the kept blocks to the system (an application done with the filters may call it).
DETAILMAPPINGCORE_EXPORT void ReleaseCachedLargeBlocks();

struct FreeLargeDeleter
{
  void operator()(void* block) const { FreeLarge(block); }
};

// An uninitialized array of trivial T from AllocateLarge (null when out of memory).
template <typename T>
using LargeArray = std::unique_ptr<T[], FreeLargeDeleter>;

template <typename T>
LargeArray<T> NewLargeArray(std::size_t n)
{
  return LargeArray<T>(static_cast<T*>(AllocateLarge(sizeof(T) * n)));
}

// A new array named `name` of `tuples` tuples of `components` values, whose memory is
// `data` (from AllocateLarge; the array frees it with FreeLarge).
template <typename ArrayT>
vtkSmartPointer<ArrayT> AdoptLarge(
  typename ArrayT::ValueType* data, vtkIdType tuples, int components, const char* name)
{
  auto array = vtkSmartPointer<ArrayT>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetArray(data, tuples * components, 0, ArrayT::VTK_DATA_ARRAY_USER_DEFINED);
  array->SetArrayFreeFunction(FreeLarge);
  return array;
}
}

#endif
