// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkDetailMappingBlockCache
 * @brief   opt-in reuse of the filters' large freed blocks (off by default)
 *
 * The filters of DetailMapping allocate their large work and output arrays (2 MiB and more)
 * from malloc, as VTK's arrays are, on transparent huge pages where Linux offers them
 * (see DetailMappingLargeArray.h), and free them as VTK's arrays are.
 *
 * SetLimit() instead maps each large block on its own and lets a process keep up to that
 * many bytes of freed blocks and hand them out again: an optimisation for repeated runs
 * (time steps, parameter sweeps) on virtual machines, where faulting in fresh memory can
 * cost more than the filter's work (4 to 17 us a 4 KiB page has been measured on machines
 * of the same kind). The default is 0: nothing is kept. The cache is one per process (per MPI rank), outside the host application's
 * view; what it keeps stays allocated until the limit is lowered or Release() is called.
 * It has no effect where blocks are not mapped (other systems than Linux).
 *
 * All methods are static; the class is never instantiated.
 */
#ifndef vtkDetailMappingBlockCache_h
#define vtkDetailMappingBlockCache_h

#include "DetailMappingCoreModule.h" // For export macro
#include "vtkObject.h"

class DETAILMAPPINGCORE_EXPORT vtkDetailMappingBlockCache : public vtkObject
{
public:
  vtkTypeMacro(vtkDetailMappingBlockCache, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The bytes of freed blocks kept for reuse, at most (default 0). Lowering the limit
   * frees the kept blocks beyond it at once.
   */
  static void SetLimit(vtkTypeUInt64 bytes);
  static vtkTypeUInt64 GetLimit();
  ///@}

  /**
   * The bytes of freed blocks kept now.
   */
  static vtkTypeUInt64 GetCachedBytes();

  /**
   * Gives the kept blocks back to the system (the limit stays).
   */
  static void Release();

protected:
  vtkDetailMappingBlockCache() = default;
  ~vtkDetailMappingBlockCache() override = default;

private:
  vtkDetailMappingBlockCache(const vtkDetailMappingBlockCache&) = delete;
  void operator=(const vtkDetailMappingBlockCache&) = delete;
};

#endif
