// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDetailMappingBlockCache.h"

#include "DetailMappingLargeArray.h"

#include <algorithm>
#include <limits>

//------------------------------------------------------------------------------
void vtkDetailMappingBlockCache::SetLimit(vtkTypeUInt64 bytes)
{
  detailmapping::SetLargeBlockCacheLimit(static_cast<std::size_t>(
    std::min<vtkTypeUInt64>(bytes, std::numeric_limits<std::size_t>::max())));
}

vtkTypeUInt64 vtkDetailMappingBlockCache::GetLimit()
{
  return detailmapping::GetLargeBlockCacheLimit();
}

vtkTypeUInt64 vtkDetailMappingBlockCache::GetCachedBytes()
{
  return detailmapping::CachedLargeBytes();
}

void vtkDetailMappingBlockCache::Release()
{
  detailmapping::ReleaseCachedLargeBlocks();
}

//------------------------------------------------------------------------------
void vtkDetailMappingBlockCache::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Limit: " << GetLimit() << "\n";
  os << indent << "CachedBytes: " << GetCachedBytes() << "\n";
}
