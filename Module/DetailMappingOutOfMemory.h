// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Memory that runs out as std::bad_alloc (from operator new: a std::vector, a thread-local
// scratch, a VTK object), anywhere in a filter's RequestData:
// - detailmapping::For is vtkSMPTools::For for every loop of this project. A std::bad_alloc
//   thrown in any of its threads stops the ranges not yet started and is thrown again from
//   the call, on the calling thread, whatever vtkSMPTools' backend: TBB passes it on by
//   itself, but VTK's STDThread backend logs and drops it, leaving that range undone (an
//   output silently incomplete), and OpenMP's ends the program.
// - Each RequestData is a function-try-block whose handler returns ReportOutOfMemory: an
//   error, empty outputs and 0, in place of an exception out of Update().
// Large blocks (DetailMappingLargeArray.h) are null when refused, and checked where they
// are taken.
#ifndef DetailMappingOutOfMemory_h
#define DetailMappingOutOfMemory_h

#include "DetailMappingCoreModule.h" // For export macro
#include "vtkAlgorithm.h"            // For vtkAlgorithm
#include "vtkDataObject.h"           // For vtkDataObject
#include "vtkInformationVector.h"    // For vtkInformationVector
#include "vtkSMPTools.h"             // For vtkSMPTools

#include <atomic>
#include <new>
#include <utility>

namespace detailmapping
{
// How deep the calling thread is in vtkSMPTools' own code, that of detailmapping::For
// outside its functor (for tests: VTK's STDThread backend allocates there, and ends the
// program where that throws, so TestOutOfMemory fails no allocation made there).
DETAILMAPPINGCORE_EXPORT int& SMPDispatchDepth();

// vtkSMPTools::For(first, last, grain, functor), passing std::bad_alloc on (see above).
template <typename Functor>
void For(vtkIdType first, vtkIdType last, vtkIdType grain, Functor&& functor)
{
  std::atomic<bool> outOfMemory(false);
  ++SMPDispatchDepth();
  vtkSMPTools::For(first, last, grain,
    [&](vtkIdType begin, vtkIdType end)
    {
      if (outOfMemory.load(std::memory_order_relaxed))
      {
        return;
      }
      const int depth = std::exchange(SMPDispatchDepth(), 0);
      try
      {
        functor(begin, end);
      }
      catch (const std::bad_alloc&)
      {
        outOfMemory = true;
      }
      SMPDispatchDepth() = depth;
    });
  --SMPDispatchDepth();
  if (outOfMemory)
  {
    throw std::bad_alloc();
  }
}

// The same with vtkSMPTools' own grain.
template <typename Functor>
void For(vtkIdType first, vtkIdType last, Functor&& functor)
{
  For(first, last, 0, std::forward<Functor>(functor));
}

// RequestData's answer to std::bad_alloc: the error on `self`, every output emptied, 0.
inline int ReportOutOfMemory(vtkAlgorithm* self, vtkInformationVector* outputVector)
{
  for (int port = 0; outputVector && port < outputVector->GetNumberOfInformationObjects(); ++port)
  {
    if (vtkDataObject* output = vtkDataObject::GetData(outputVector, port))
    {
      output->Initialize();
    }
  }
  vtkErrorWithObjectMacro(self, "Out of memory. The output is empty.");
  return 0;
}
}

#endif
