// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Private to the filters that refuse work above their MaximumMemory: its default.
#ifndef DetailMappingMemoryLimit_h
#define DetailMappingMemoryLimit_h

#include "vtkType.h"

#include <vtksys/SystemInformation.hxx>

namespace detailmapping
{
// The machine's physical memory in bytes, or the largest vtkTypeInt64 where vtksys cannot
// tell (then nothing is refused).
inline vtkTypeInt64 PhysicalMemory()
{
  vtksys::SystemInformation system;
  const long long kib = system.GetHostMemoryTotal(); // in KiB; 0 when unknown
  return kib > 0 ? static_cast<vtkTypeInt64>(kib) * 1024 : VTK_TYPE_INT64_MAX;
}
}

#endif
