// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// What the fuzz targets share: sequential, quiet VTK, a reader of the fuzzer's bytes, a
// per-process scratch file for readers that need a file name, and the check that an
// output holds no NaN or Inf (the filters promise it). A target aborts (a finding) when a
// promise is broken; errors the filters report are no finding.
#ifndef FuzzCommon_h
#define FuzzCommon_h

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkObject.h"
#include "vtkOutputWindow.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <string>

#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace dmfuzz
{
// Once a process, before the first input:
//  - VTK's SMP loops run sequentially, so that an input covers the same code on every run
//    and a bounded run (-seed, -runs: scripts/test-fuzz.sh) is repeatable; with threads,
//    how many chunks and threads a loop uses, and so how often its per-chunk and
//    per-thread code runs, depends on the scheduling.
//  - Errors and warnings are expected on hostile input; printing them costs most of the
//    time. DETAILMAPPING_FUZZ_VERBOSE=1 in the environment keeps them, to see what an input
//    does.
inline void Setup()
{
  static const bool once = []()
  {
    if (!vtkSMPTools::SetBackend("Sequential"))
    {
      std::fprintf(stderr, "VTK's Sequential SMP backend is not available\n");
      std::abort();
    }
    if (!std::getenv("DETAILMAPPING_FUZZ_VERBOSE"))
    {
      vtkObject::GlobalWarningDisplayOff();
      vtkOutputWindow::GetInstance()->SetDisplayModeToNever();
    }
    return true;
  }();
  (void)once;
}

// Takes values from the fuzzer's bytes, front to back; past the end every value is 0.
class Bytes
{
public:
  Bytes(const uint8_t* data, size_t size)
    : Data(data)
    , Size(size)
  {
  }

  uint8_t Byte() { return this->Offset < this->Size ? this->Data[this->Offset++] : 0; }

  template <typename T>
  T Value()
  {
    unsigned char raw[sizeof(T)] = {};
    const size_t n = std::min(sizeof(T), this->Size - std::min(this->Offset, this->Size));
    if (n > 0)
    {
      std::memcpy(raw, this->Data + this->Offset, n);
    }
    this->Offset += n;
    T value;
    std::memcpy(&value, raw, sizeof(T));
    return value;
  }

  // A value in [0, count).
  int Pick(int count) { return this->Byte() % count; }

  // The bytes not yet taken.
  const uint8_t* Rest() const { return this->Data + std::min(this->Offset, this->Size); }
  size_t RestSize() const { return this->Size - std::min(this->Offset, this->Size); }

private:
  const uint8_t* Data;
  size_t Size;
  size_t Offset = 0;
};

// Writes `size` bytes to a scratch file of this process ending in `extension` (".png",
// ...) and returns its name: VTK's and OpenImageIO's readers take file names.
inline std::string ScratchFile(const uint8_t* data, size_t size, const char* extension)
{
  const char* dir = std::getenv("TMPDIR");
  const std::string name = std::string(dir && *dir ? dir : "/tmp") + "/detailmapping-fuzz-" +
    std::to_string(static_cast<long>(getpid())) + extension;
  std::ofstream out(name, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return name;
}

// Aborts when `array` holds a NaN or an infinite value (a null array passes).
inline void RequireFinite(vtkDataArray* array, const char* where)
{
  if (!array)
  {
    return;
  }
  const int c = array->GetNumberOfComponents();
  const vtkIdType values = array->GetNumberOfValues();
  for (vtkIdType v = 0; v < values; ++v)
  {
    if (!std::isfinite(array->GetComponent(v / c, static_cast<int>(v % c))))
    {
      std::fprintf(stderr, "%s: array \"%s\" holds a non-finite value at %lld\n", where,
        array->GetName() ? array->GetName() : "", static_cast<long long>(v));
      std::abort();
    }
  }
}

// The same for every array of `fields` that a filter computed: those named in `names`
// (arrays passed through from the input are the input's business).
inline void RequireFinite(
  vtkFieldData* fields, std::initializer_list<const char*> names, const char* where)
{
  for (const char* name : names)
  {
    RequireFinite(fields ? fields->GetArray(name) : nullptr, where);
  }
}
}

#endif
