// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Memory that runs out inside the filters, in both ways it can:
// - a large block refused (detailmapping::FailLargeAllocationsAfter), in the filters that
//   work in large blocks (vtkTangentFrames, vtkWarpByHeightMap, vtkHeightMapToNormalMap and
//   vtkNormalMapToHeightMap): each of a case's blocks in turn;
// - operator new throwing std::bad_alloc (replaced in this test driver, where it throws
//   only while a test arms it), in every filter and the reader: each allocation that this
//   project's code makes in a case's RequestData in turn (or an even sample of them, at
//   most MaxThrowRuns), on whichever thread of a vtkSMPTools loop it happens.
// Each run must then give an error about memory and an empty output, or else the output of
// the run without failures, bit for bit; no exception may leave Update(). No crash, and no
// use of a null block (the sanitizer lanes run this test too).
#include "DetailMappingLargeArray.h"
#include "DetailMappingOutOfMemory.h"
#include "DetailMappingTestMeshes.h"
#include "DetailMappingTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkHeightMapToNormalMap.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkNormalMapBaker.h"
#include "vtkNormalMapToHeightMap.h"
#include "vtkOIIOImageReader.h"
#include "vtkOIIOImageWriter.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSeamPreservingDecimation.h"
#include "vtkShrinkPolyData.h"
#include "vtkTangentFrames.h"
#include "vtkWarpByHeightMap.h"

#include <dlfcn.h>    // For dladdr
#include <execinfo.h> // For backtrace

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <iostream>
#include <new>
#include <string>

namespace
{
namespace dm = detailmapping;

// The replaced operator new's state: while Armed, it counts its calls from this project's
// code and throws std::bad_alloc on call number ThrowAt (from 0) of them, once, and sets
// Thrown. VTK's code never throws: neither in VTK's libraries, whose containers are not
// exception-safe (vtkFieldData::AllocateArrays, throwing, leaves the field data corrupt),
// nor in vtkSMPTools' dispatch (detailmapping::SMPDispatchDepth), where VTK's STDThread
// backend ends the program if an allocation throws; memory running out there is beyond what
// a filter can recover from.
std::atomic<bool> Armed(false);
std::atomic<long long> Calls(0);
std::atomic<long long> ThrowAt(-1);
std::atomic<bool> Thrown(false);
// The call stack of the allocation that threw, for the message of a failed check.
void* ThrownFrames[16];
int ThrownCount = 0;

// Whether an allocation whose call stack is `frames` (operator new's caller first) comes from
// this project's code: the first of its callers outside this test driver is in one of
// DetailMapping's libraries. (The driver holds copies of some templates the libraries use,
// and calls from the libraries may go to those; its own code never runs in a RequestData but
// for the observers of events, called from VTK.)
bool FromThisProject(void* const* frames, int count)
{
  Dl_info info;
  if (!dladdr(reinterpret_cast<void*>(&FromThisProject), &info))
  {
    return false;
  }
  const void* driver = info.dli_fbase;
  for (int f = 0; f < count; ++f)
  {
    if (!dladdr(frames[f], &info) || !info.dli_fname)
    {
      return false;
    }
    if (info.dli_fbase != driver)
    {
      return std::strstr(info.dli_fname, "libDetailMapping") != nullptr;
    }
  }
  return false;
}

// operator new for `bytes`, called from `caller`.
void* Allocate(std::size_t bytes, void* caller)
{
  if (Armed.load(std::memory_order_relaxed) && dm::SMPDispatchDepth() == 0)
  {
    void* frames[16];
    const int count = backtrace(frames, 16);
    const int first = static_cast<int>(std::find(frames, frames + count, caller) - frames);
    if (FromThisProject(frames + first, count - first) && Calls.fetch_add(1) == ThrowAt.load())
    {
      std::copy(frames, frames + count, ThrownFrames);
      ThrownCount = count;
      Thrown = true;
      throw std::bad_alloc();
    }
  }
  if (void* block = std::malloc(bytes > 0 ? bytes : 1))
  {
    return block;
  }
  throw std::bad_alloc();
}
}

// The whole test driver's operator new and delete (the nothrow forms call these), on malloc.
void* operator new(std::size_t bytes)
{
  return Allocate(bytes, __builtin_return_address(0));
}
void* operator new[](std::size_t bytes)
{
  return Allocate(bytes, __builtin_return_address(0));
}
void operator delete(void* block) noexcept
{
  std::free(block);
}
void operator delete[](void* block) noexcept
{
  std::free(block);
}
void operator delete(void* block, std::size_t) noexcept
{
  std::free(block);
}
void operator delete[](void* block, std::size_t) noexcept
{
  std::free(block);
}

namespace
{
// A case: its name, and a new filter set up on its input for each run.
struct Case
{
  std::string Name;
  std::function<vtkSmartPointer<vtkAlgorithm>()> Make;
  bool LargeBlocks; // it works in large blocks
};

// Whether two arrays hold the same values, bit for bit.
bool SameArray(vtkDataArray* a, vtkDataArray* b)
{
  if (!a || !b)
  {
    return a == b;
  }
  const vtkIdType values = a->GetNumberOfValues();
  return a->GetDataType() == b->GetDataType() &&
    a->GetNumberOfComponents() == b->GetNumberOfComponents() && values == b->GetNumberOfValues() &&
    (values == 0 ||
      std::memcmp(a->GetVoidPointer(0), b->GetVoidPointer(0),
        static_cast<size_t>(values) * a->GetDataTypeSize()) == 0);
}

// The same points, cells and point arrays, bit for bit.
bool SameOutput(vtkDataSet* a, vtkDataSet* b)
{
  if (a->GetNumberOfPoints() != b->GetNumberOfPoints() ||
    a->GetNumberOfCells() != b->GetNumberOfCells() ||
    a->GetPointData()->GetNumberOfArrays() != b->GetPointData()->GetNumberOfArrays())
  {
    return false;
  }
  vtkPointSet* pa = vtkPointSet::SafeDownCast(a);
  vtkPointSet* pb = vtkPointSet::SafeDownCast(b);
  if (pa && a->GetNumberOfPoints() > 0 &&
    !(pb && SameArray(pa->GetPoints()->GetData(), pb->GetPoints()->GetData())))
  {
    return false;
  }
  // Array by array in order (the sources' normals and texture coordinates have no names).
  for (int i = 0; i < a->GetPointData()->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* x = a->GetPointData()->GetArray(i);
    vtkDataArray* y = b->GetPointData()->GetArray(i);
    const std::string nx = x && x->GetName() ? x->GetName() : "";
    const std::string ny = y && y->GetName() ? y->GetName() : "";
    if (!x || !y || nx != ny || !SameArray(x, y))
    {
      return false;
    }
  }
  return true;
}

// Each triangle with points of its own (copies of its corners' values).
vtkSmartPointer<vtkPolyData> Unindexed(vtkPolyData* mesh)
{
  vtkNew<vtkShrinkPolyData> shrink;
  shrink->SetShrinkFactor(1.0);
  shrink->SetInputData(mesh);
  shrink->Update();
  auto soup = vtkSmartPointer<vtkPolyData>::New();
  soup->DeepCopy(shrink->GetOutput());
  return soup;
}

// A filter whose RequestData arms operator new (when Throwing) while it runs.
bool Throwing = false;
template <typename FilterT>
class Watched : public FilterT
{
public:
  static vtkSmartPointer<Watched> Make()
  {
    auto* filter = new Watched;
    filter->InitializeObjectBase();
    return vtkSmartPointer<Watched>::Take(filter);
  }

protected:
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override
  {
    Armed = Throwing;
    const int result = FilterT::RequestData(request, inputVector, outputVector);
    Armed = false;
    return result;
  }
};

// At most this many runs a case with operator new throwing, spread evenly over its calls.
constexpr long long MaxThrowRuns = 400;

vtkSmartPointer<vtkImageData> Bumps()
{
  return dmtest::MakeImage(64, 32, VTK_FLOAT,
    [](int i, int j) { return 0.5 + 0.5 * std::sin(0.4 * i) * std::cos(0.3 * j); });
}

vtkSmartPointer<vtkAlgorithm> Frames(vtkPolyData* input)
{
  auto frames = Watched<vtkTangentFrames>::Make();
  frames->OutputDerivativesOn();
  frames->GenerateVTKTangentsOn();
  frames->SetInputData(input);
  return frames;
}

vtkSmartPointer<vtkAlgorithm> Warp(vtkPolyData* input, bool texture)
{
  auto warp = Watched<vtkWarpByHeightMap>::Make();
  warp->SetInputData(input);
  if (texture)
  {
    warp->SetHeightMapData(Bumps());
  }
  else
  {
    warp->SetHeightSourceToPointScalars();
  }
  warp->SetHeightScale(0.05);
  warp->OutputTangentFramesOn();
  warp->OutputHeightOn();
  return warp;
}

vtkSmartPointer<vtkAlgorithm> ToNormals(int encoding)
{
  auto normals = Watched<vtkHeightMapToNormalMap>::Make();
  normals->SetInputData(Bumps());
  normals->SetOutputEncoding(encoding);
  return normals;
}

vtkSmartPointer<vtkAlgorithm> Bake(vtkPolyData* low, vtkPolyData* high)
{
  auto baker = Watched<vtkNormalMapBaker>::Make();
  baker->SetLowPolyData(low);
  baker->SetHighPolyData(high);
  baker->SetResolution(32, 32);
  return baker;
}

vtkSmartPointer<vtkAlgorithm> Decimate(vtkPolyData* input)
{
  auto decimate = Watched<vtkSeamPreservingDecimation>::Make();
  decimate->SetInputData(input);
  decimate->SetTargetNumberOfTriangles(200);
  return decimate;
}

vtkSmartPointer<vtkAlgorithm> Read(const std::string& file)
{
  auto reader = Watched<vtkOIIOImageReader>::Make();
  reader->SetFileName(file.c_str());
  return reader;
}

vtkSmartPointer<vtkAlgorithm> ToHeights()
{
  vtkNew<vtkHeightMapToNormalMap> normals;
  normals->SetInputData(Bumps());
  normals->Update();
  auto heights = Watched<vtkNormalMapToHeightMap>::Make();
  heights->SetInputData(normals->GetOutput());
  return heights;
}

// How one run of a case went.
struct Outcome
{
  bool Escaped = false;  // std::bad_alloc left Update()
  bool Reported = false; // an error about memory
  bool Empty = false;    // an output without points or cells
  bool Same = false;     // no errors, and the output of the run without failures
  std::vector<std::string> Errors;
};

// A new filter of `c`, updated with operator new armed during its RequestData if
// `throwing`, and large blocks refused from the number `granted` on if that is not
// negative, against the output `expected` (if any); the filter in `keep`, the large blocks
// its update asked for in `blocks`.
Outcome Run(const Case& c, vtkDataSet* expected, bool throwing, long long granted,
  vtkSmartPointer<vtkAlgorithm>* keep = nullptr, long long* blocks = nullptr)
{
  vtkSmartPointer<vtkAlgorithm> filter = c.Make();
  vtkNew<dmtest::MessageCatcher> messages;
  messages->Watch(filter);
  Throwing = throwing;
  dm::FailLargeAllocationsAfter(granted);
  Outcome outcome;
  try
  {
    filter->Update();
  }
  catch (const std::bad_alloc&)
  {
    outcome.Escaped = true;
  }
  Armed = false;
  Throwing = false;
  const long long asked = dm::FailLargeAllocationsAfter(-1);
  if (blocks)
  {
    *blocks = asked;
  }
  vtkDataSet* out = vtkDataSet::SafeDownCast(filter->GetOutputDataObject(0));
  outcome.Reported = messages->ErrorMentions({ "Out of memory" });
  outcome.Empty = out && out->GetNumberOfPoints() == 0 && out->GetNumberOfCells() == 0;
  outcome.Same = messages->Errors.empty() && out && expected && SameOutput(out, expected);
  outcome.Errors = messages->Errors;
  if (keep)
  {
    *keep = filter;
  }
  return outcome;
}

// The run's outcome is one of the two allowed ones.
void CheckOutcome(dmtest::Checker& check, const Outcome& o, const std::string& which)
{
  check(!o.Escaped, which + ": no exception out of Update()");
  const bool allowed = (o.Reported && o.Empty) || (!o.Reported && o.Same);
  check(
    allowed, which + ": an error about memory and an empty output, or the output without failures");
  if (!allowed)
  {
    std::cerr << "  " << (o.Empty ? "empty output" : "an output") << "; errors:\n";
    for (const std::string& error : o.Errors)
    {
      std::cerr << "  " << error << "\n";
    }
    if (Thrown)
    {
      std::cerr << "  the allocation that threw:\n";
      backtrace_symbols_fd(ThrownFrames, ThrownCount, 2);
    }
    else
    {
      std::cerr << "  no allocation threw\n";
    }
  }
}
}

int TestOutOfMemory(int argc, char* argv[])
{
  dmtest::Checker check;
  // A small 8-bit image file, for the reader.
  const std::string file = dmtest::TemporaryDirectory(argc, argv, "OutOfMemory") + "/bumps.png";
  {
    vtkNew<vtkOIIOImageWriter> writer;
    writer->SetInputData(Bumps());
    writer->SetFileName(file.c_str());
    writer->SetBitDepth(8);
    check(writer->Write() == 1 && writer->GetErrorCode() == 0, "the image file for the reader");
  }
  const vtkSmartPointer<vtkPolyData> sphere = dmtest::TexturedSphere(48, 32);
  const vtkSmartPointer<vtkPolyData> soup = Unindexed(sphere);
  // A grid whose texture is mirrored at x = 0.5: the frames there split into new points.
  const vtkSmartPointer<vtkPolyData> mirrored = dmtest::Grid(
    16, 16, [](double x, double y) { return 0.05 * std::sin(6 * x) * std::cos(5 * y); },
    [](double x, double y, double uv[2])
    {
      uv[0] = std::abs(x - 0.5);
      uv[1] = y;
    });
  // The sphere with dP/du and dP/dv, for the warp that reads them.
  vtkSmartPointer<vtkPolyData> framed;
  {
    vtkSmartPointer<vtkAlgorithm> frames = Frames(sphere);
    frames->Update();
    framed = vtkPolyData::SafeDownCast(frames->GetOutputDataObject(0));
  }
  // The sphere with point scalars, for the point-scalar warp.
  auto scalars = vtkSmartPointer<vtkPolyData>::New();
  scalars->DeepCopy(sphere);
  {
    vtkNew<vtkFloatArray> heights;
    heights->SetName("Height");
    heights->SetNumberOfTuples(scalars->GetNumberOfPoints());
    for (vtkIdType i = 0; i < scalars->GetNumberOfPoints(); ++i)
    {
      heights->SetValue(i, static_cast<float>(std::sin(0.37 * static_cast<double>(i))));
    }
    scalars->GetPointData()->SetScalars(heights);
  }

  // A coarse and a finer sphere, for the baker; a finer sphere, for the decimation.
  const vtkSmartPointer<vtkPolyData> fine = dmtest::TexturedSphere(96, 64);

  const Case cases[] = {
    { "vtkTangentFrames, indexed", [&] { return Frames(sphere); }, true },
    { "vtkTangentFrames, unindexed", [&] { return Frames(soup); }, true },
    { "vtkTangentFrames, split points", [&] { return Frames(mirrored); }, true },
    { "vtkWarpByHeightMap, texture, defaults", [&] { return Warp(sphere, true); }, true },
    { "vtkWarpByHeightMap, texture, dPdu and dPdv given", [&] { return Warp(framed, true); },
      true },
    { "vtkWarpByHeightMap, texture, unindexed", [&] { return Warp(soup, true); }, true },
    { "vtkWarpByHeightMap, point scalars", [&] { return Warp(scalars, false); }, true },
    { "vtkHeightMapToNormalMap, float", [] { return ToNormals(vtkHeightMapToNormalMap::FLOAT); },
      true },
    { "vtkHeightMapToNormalMap, 8 bits",
      [] { return ToNormals(vtkHeightMapToNormalMap::UNSIGNED_CHAR); }, true },
    { "vtkNormalMapToHeightMap", [] { return ToHeights(); }, true },
    { "vtkNormalMapBaker", [&] { return Bake(sphere, fine); }, true },
    { "vtkOIIOImageReader", [&] { return Read(file); }, false },
    { "vtkSeamPreservingDecimation", [&] { return Decimate(fine); }, false },
  };
  for (const Case& c : cases)
  {
    // The run without failures: its output, how many large blocks its update asks for and
    // how many times its RequestData calls operator new.
    vtkSmartPointer<vtkAlgorithm> reference;
    long long blocks = 0;
    ThrowAt = -1;
    Calls = 0;
    {
      const Outcome o = Run(c, nullptr, true, -1, &reference, &blocks);
      check(!o.Escaped && o.Errors.empty(), c.Name + ": without failures, no error");
    }
    const long long calls = Calls;
    vtkDataSet* expected = vtkDataSet::SafeDownCast(reference->GetOutputDataObject(0));
    check(
      expected && expected->GetNumberOfPoints() > 0 && calls > 0 && (blocks > 0 || !c.LargeBlocks),
      c.Name + ": without failures, an output (" + std::to_string(blocks) + " large blocks, " +
        std::to_string(calls) + " calls of operator new)");

    // Each large block refused in turn.
    long long failed = 0;
    for (long long granted = 0; c.LargeBlocks && granted < blocks; ++granted)
    {
      const Outcome o = Run(c, expected, false, granted);
      failed += o.Reported;
      CheckOutcome(check, o,
        c.Name + ", block " + std::to_string(granted + 1) + " of " + std::to_string(blocks) +
          " refused");
    }
    check(!c.LargeBlocks || failed > 0, c.Name + ": refusing its first block gives an error");

    // operator new throwing at one call in turn.
    const long long runs = std::min(calls, MaxThrowRuns);
    long long thrown = 0;
    long long reported = 0;
    for (long long r = 0; r < runs; ++r)
    {
      ThrowAt = r * calls / runs;
      Calls = 0;
      Thrown = false;
      const Outcome o = Run(c, expected, true, -1);
      thrown += Thrown;
      reported += o.Reported;
      CheckOutcome(
        check, o, c.Name + ", operator new call " + std::to_string(ThrowAt + 1) + " throwing");
    }
    ThrowAt = -1;
    check(thrown > 0 && reported > 0, c.Name + ": operator new throwing gives an error");
    std::cout << c.Name << ": " << blocks << " large blocks, " << failed
              << " runs with one refused reported it; " << calls << " calls of operator new, "
              << thrown << " of " << runs << " runs with one throwing, " << reported
              << " reported it\n";
  }
  return check.Result();
}
