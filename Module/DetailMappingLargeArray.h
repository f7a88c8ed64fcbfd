// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Uninitialized memory for large work and output arrays.
//
// Every block comes from malloc, as VTK's own arrays do, so that memory the process freed
// is reused for them as it is for VTK's arrays. On Linux, the whole 2 MiB pages inside a
// block of MappedBlockSize (2 MiB) or more are advised onto transparent huge pages:
// filling fresh memory costs a page fault per page, and in a virtual machine a 4 KiB fault
// can cost more than the work done on the page (4 to 17 us a fault on the machines where
// this was measured), while a 2 MiB page is one fault.
//
// An application that runs the filters again and again in one process (time steps, a
// parameter sweep) on a virtual machine where faults are expensive may keep freed large
// blocks for reuse instead: SetLargeBlockCacheLimit (vtkDetailMappingBlockCache::SetLimit
// from Python) sets how many bytes of them are kept, 0 (none) by default. While it is not
// 0, large blocks are mapped on their own instead (on a 2 MiB boundary, in whole 4 KiB
// pages, on huge pages) and kept when freed, up to the limit. The cache is process wide
// and invisible to the rest of the application: it holds that memory until the limit is
// lowered or ReleaseCachedLargeBlocks is called.
//
// Free blocks with FreeLarge, never with std::free; AdoptLarge makes one the memory of a
// new vtkDataArray.
#ifndef DetailMappingLargeArray_h
#define DetailMappingLargeArray_h

#include "DetailMappingCoreModule.h" // For export macro
#include "vtkAbstractArray.h"        // For VTK_DATA_ARRAY_USER_DEFINED
#include "vtkDataArray.h"            // For vtkDataArray
#include "vtkSmartPointer.h"         // For vtkSmartPointer
#include "vtkType.h"                 // For vtkIdType
#include "vtkTypeTraits.h"           // For vtkTypeTraits

#include <cstddef>
#include <memory>

namespace detailmapping
{
// Blocks from this size on are advised onto huge pages, or mapped on their own while the
// cache limit is not 0 (on Linux).
constexpr std::size_t MappedBlockSize = std::size_t(2) << 20;

// At least `bytes` of uninitialized memory (never a null block for 0 bytes), or null.
DETAILMAPPINGCORE_EXPORT void* AllocateLarge(std::size_t bytes);

// Frees a block from AllocateLarge or ReallocateLarge (null is ignored).
DETAILMAPPINGCORE_EXPORT void FreeLarge(void* block);

// A block of at least `bytes` that begins with the first `used` bytes of `block` (which it
// frees unless it is the block returned), or null, leaving `block` as it was.
DETAILMAPPINGCORE_EXPORT void* ReallocateLarge(void* block, std::size_t used, std::size_t bytes);

// Bytes of freed large blocks kept for reuse, at most (default 0: none are kept, and large
// blocks come from malloc). Beyond the limit the oldest are unmapped; lowering it unmaps
// the kept blocks beyond the new limit at once. No effect where blocks are not mapped (not
// Linux).
DETAILMAPPINGCORE_EXPORT void SetLargeBlockCacheLimit(std::size_t bytes);
DETAILMAPPINGCORE_EXPORT std::size_t GetLargeBlockCacheLimit();

// The bytes of freed large blocks now kept for reuse.
DETAILMAPPINGCORE_EXPORT std::size_t CachedLargeBytes();

// Returns the kept blocks to the system (the limit stays as it is).
DETAILMAPPINGCORE_EXPORT void ReleaseCachedLargeBlocks();

// For the tests of what runs out of memory: after `count` more blocks, AllocateLarge (and
// ReallocateLarge where it needs a new block) returns null, from every thread, until this is
// called again; a negative count (the default) refuses none. Returns how many blocks were
// asked for since the previous call.
DETAILMAPPINGCORE_EXPORT long long FailLargeAllocationsAfter(long long count);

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

// Makes `data` (from AllocateLarge, `values` values of the array's type) the memory of
// `array`, of `components` components, which frees it with FreeLarge. Allocates nothing
// (and so never throws).
DETAILMAPPINGCORE_EXPORT void AdoptLargeBlock(
  vtkDataArray* array, void* data, vtkIdType values, int components);

// A new array named `name` of `tuples` tuples of `components` values, whose memory is
// `data` (from AllocateLarge; the array frees it with FreeLarge). Where this throws
// std::bad_alloc, `data` is still the caller's.
template <typename ArrayT>
vtkSmartPointer<ArrayT> AdoptLarge(
  typename ArrayT::ValueType* data, vtkIdType tuples, int components, const char* name)
{
  auto array = vtkSmartPointer<ArrayT>::New();
  array->SetName(name);
  AdoptLargeBlock(array, data, tuples * components, components);
  return array;
}

// A new array of VTK type `dataType` (VTK_FLOAT, VTK_UNSIGNED_CHAR, ...), the concrete class
// VTK makes for it, named `name`, of `tuples` tuples of `components` values, whose memory
// comes from AllocateLarge (the array frees it with FreeLarge); null when out of memory or
// for a type that is not a numeric one.
DETAILMAPPINGCORE_EXPORT vtkSmartPointer<vtkDataArray> NewLargeDataArray(
  int dataType, const char* name, int components, vtkIdType tuples);

// The same, for an array class (vtkFloatArray, ...).
template <typename ArrayT>
vtkSmartPointer<ArrayT> NewLargeDataArray(const char* name, int components, vtkIdType tuples)
{
  return ArrayT::SafeDownCast(NewLargeDataArray(
    vtkTypeTraits<typename ArrayT::ValueType>::VTK_TYPE_ID, name, components, tuples));
}
}

#endif
