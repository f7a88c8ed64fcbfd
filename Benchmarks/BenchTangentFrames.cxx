// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// vtkTangentFrames against vtkPolyDataTangents and the MikkTSpace reference (npm
// `mikktspace` on node, WebAssembly, 1 thread) on a 1-million-triangle wavy grid with float
// points, normals and UVs, indexed (shared points) and unindexed (every corner its own
// point, as from an STL or a glTF without indices), at 1 and 2 threads (goal: at most 2x
// vtkPolyDataTangents' time in every one of the four). On the unindexed triangles it also times
// what a VTK user runs there for smooth tangents, as vtkTangentFrames gives: the coincident
// points merged by vtkStaticCleanPolyData, then vtkPolyDataTangents (which, alone, gives each
// triangle's corners that triangle's tangent). Every case runs once cold in a fresh
// process and 7 times warm (see BenchmarkUtilities.h); each run builds a new filter and a
// fresh output. The block cache is off (vtkDetailMappingBlockCache's default). Also prints
// vtkTangentFrames' peak memory, and where its time goes: the best time of each of its stages
// (weld, classify, fans, group, evaluate; see vtkTangentFramesFans.h), warm, at 1 and 2
// threads.
//
//   BenchTangentFrames [--cold <case> <threads> [runs]]
//   BenchTangentFrames --stages <indexed|unindexed> <threads> <runs>
#include "BenchmarkUtilities.h"
#include "DetailMappingTimerLog.h"
#include "MikkTSpaceReference.h"

#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataTangents.h"
#include "vtkSMPTools.h"
#include "vtkStaticCleanPolyData.h"
#include "vtkTangentFrames.h"
#include "vtkTimerLog.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace
{
constexpr vtkIdType Triangles = 1000000;

vtkSmartPointer<vtkPolyData> Indexed, Unindexed;

// A wavy grid of about `triangles` triangles with float points, normals and UVs, and the same
// triangles unindexed.
void Setup()
{
  const int n = static_cast<int>(std::ceil(std::sqrt(Triangles / 2.0)));
  const int m = static_cast<int>((Triangles + 2 * n - 1) / (2 * n));
  Indexed = dmtest::Grid(
    n, m, [](double x, double y) { return 0.05 * std::sin(12 * x) * std::cos(12 * y); },
    [](double x, double y, double t[2])
    {
      t[0] = 4 * x + 0.3 * y * y;
      t[1] = 4 * y;
    });
  Unindexed = dmtest::ToPolyData(dmtest::Unindex(Indexed));
}

template <typename Filter>
void Run(vtkPolyData* mesh)
{
  vtkNew<Filter> filter;
  filter->SetInputData(mesh);
  filter->Update();
}

// vtkStaticCleanPolyData (coincident points merged), then vtkPolyDataTangents.
void RunMergedTangents(vtkPolyData* mesh)
{
  vtkNew<vtkStaticCleanPolyData> merge;
  merge->SetInputData(mesh);
  vtkNew<vtkPolyDataTangents> tangents;
  tangents->SetInputConnection(merge->GetOutputPort());
  tangents->Update();
}

// In a child run (`--stages <indexed|unindexed> <threads> <runs>`): the filter on the mesh
// once, then `runs` times warm (as the --cold runs after their first) with vtkTimerLog's
// logging on; prints the best time of each of its stages (its "vtkTangentFrames: " events),
// in their order. True if this is such a run.
bool RunStagesChild(int argc, char* argv[])
{
  if (argc != 5 || std::strcmp(argv[1], "--stages") != 0)
  {
    return false;
  }
  vtkSMPTools::Initialize(std::atoi(argv[3]));
  Setup();
  vtkPolyData* mesh = std::strcmp(argv[2], "indexed") == 0 ? Indexed : Unindexed;
  std::vector<std::string> order;
  std::map<std::string, double> best;
  Run<vtkTangentFrames>(mesh);
  dmbench::KeepFreedMemory();
  vtkTimerLog::LoggingOn();
  for (int r = 0; r < std::max(1, std::atoi(argv[4])); ++r)
  {
    vtkTimerLog::ResetLog();
    Run<vtkTangentFrames>(mesh);
    std::map<std::string, double> started;
    for (const dmtest::TimerEvent& event : dmtest::TimerLogEvents("vtkTangentFrames: "))
    {
      const std::string& stage = event.Name;
      if (event.Type == vtkTimerLogEntry::START)
      {
        started[stage] = event.WallTime;
      }
      else if (event.Type == vtkTimerLogEntry::END && started.count(stage))
      {
        const double seconds = event.WallTime - started[stage];
        if (!best.count(stage))
        {
          order.push_back(stage);
          best[stage] = seconds;
        }
        best[stage] = std::min(best[stage], seconds);
      }
    }
  }
  for (size_t s = 0; s < order.size(); ++s)
  {
    std::printf(
      "%s %.1f ms%s", order[s].c_str(), 1e3 * best[order[s]], s + 1 < order.size() ? ", " : "\n");
  }
  return true;
}

// The stages' line of a child run on `mesh` at `threads`, or a note that it failed.
std::string Stages(const std::string& program, const char* mesh, int threads)
{
  const std::string command =
    "'" + program + "' --stages " + mesh + " " + std::to_string(threads) + " 7 2>/dev/null";
  std::string line = "(the stage run failed)";
  if (FILE* child = popen(command.c_str(), "r"))
  {
    char text[512] = { 0 };
    if (std::fgets(text, sizeof text, child))
    {
      line = text;
      line.erase(line.find_last_not_of('\n') + 1);
    }
    pclose(child);
  }
  return line;
}

std::vector<dmbench::Case> Cases()
{
  return {
    { "frames_indexed", [] { Run<vtkTangentFrames>(Indexed); } },
    { "vtk_indexed", [] { Run<vtkPolyDataTangents>(Indexed); } },
    { "frames_unindexed", [] { Run<vtkTangentFrames>(Unindexed); } },
    { "vtk_unindexed", [] { Run<vtkPolyDataTangents>(Unindexed); } },
    { "vtk_merged_unindexed", [] { RunMergedTangents(Unindexed); } },
  };
}
}

int main(int argc, char* argv[])
{
  if (RunStagesChild(argc, argv))
  {
    return EXIT_SUCCESS;
  }
  int status;
  dmbench::Parent parent;
  if (dmbench::Begin(argc, argv, Setup, Cases, status, parent))
  {
    return status;
  }
  Setup();
  std::printf("vtkTangentFrames benchmark: %lld triangles; indexed %lld points, unindexed %lld; "
              "SMP backend %s; load average %s\n",
    static_cast<long long>(Indexed->GetNumberOfPolys()),
    static_cast<long long>(Indexed->GetNumberOfPoints()),
    static_cast<long long>(Unindexed->GetNumberOfPoints()), vtkSMPTools::GetBackend(),
    parent.LoadBefore.c_str());

  // Peak memory first, before any other filter has run (the peak of building the meshes
  // reset first).
  const double before = dmbench::ResetPeakMiB();
  Run<vtkTangentFrames>(Indexed);
  std::printf("vtkTangentFrames (indexed): peak memory %.1f MiB above the %.1f MiB before it "
              "ran (output included)\n",
    dmbench::PeakMiB() - before, before);
  dmbench::PrintTimingLegend(7, true);

  const std::vector<dmbench::Case> cases = Cases();
  const char* labels[] = { "vtkTangentFrames, indexed", "vtkPolyDataTangents, indexed",
    "vtkTangentFrames, unindexed", "vtkPolyDataTangents, unindexed",
    "merged + vtkPolyDataTangents, unindexed" };
  double best2 = 0;
  for (const int threads : { 1, 2 })
  {
    const std::vector<dmbench::Timing> t = dmbench::TimeCases(parent.Program, cases, threads, 7);
    std::printf("\n%d thread(s); load average %s\n", threads, dmbench::LoadAverage().c_str());
    std::printf("  %-39s %9s %18s %9s\n", "", "cold", "warm (median)", "cpu");
    for (size_t c = 0; c < cases.size(); ++c)
    {
      std::printf("  %-39s %6.1f ms %7.1f (%7.1f) ms %6.1f ms\n", labels[c], 1e3 * t[c].Cold,
        1e3 * t[c].Best(), 1e3 * t[c].Median(), 1e3 * t[c].Cpu);
    }
    for (int c = 0; c < 4; c += 2)
    {
      std::printf("  ratio vtkTangentFrames / vtkPolyDataTangents, %-9s cold %.2f  warm %.2f  "
                  "(goal <= 2)\n",
        c == 0 ? "indexed:" : "unindexed:", t[c].Cold / t[c + 1].Cold,
        t[c].Best() / t[c + 1].Best());
    }
    std::printf("  ratio vtkTangentFrames / (vtkStaticCleanPolyData + vtkPolyDataTangents), "
                "unindexed: cold %.2f  warm %.2f\n",
      t[2].Cold / t[4].Cold, t[2].Best() / t[4].Best());
    for (const char* mesh : { "indexed", "unindexed" })
    {
      std::printf("  vtkTangentFrames' stages, %-9s %s (best of 7 warm runs)\n",
        (std::string(mesh) + ":").c_str(), Stages(parent.Program, mesh, threads).c_str());
    }
    best2 = t[0].Best();
  }

  const std::string base = std::string(DETAILMAPPING_BENCH_TEMP) + "/BenchTangentFrames";
  dmtest::WriteUnindexed(dmtest::Unindex(Indexed), base + ".in");
  const double start = dmbench::WallSeconds();
  const std::string inside = dmtest::RunNode(DETAILMAPPING_NODE,
    std::string(DETAILMAPPING_NODE_SCRIPTS) + "/mikktspace-reference.js",
    { base + ".in", base + ".out" });
  const double spawn = dmbench::WallSeconds() - start;
  const double reference = inside.empty() ? 0 : std::atof(inside.c_str()) / 1000;
  std::remove((base + ".in").c_str());
  std::remove((base + ".out").c_str());
  if (inside.empty())
  {
    std::printf("\nreference: node or Testing/node/node_modules missing (run scripts/setup.sh)\n");
  }
  else
  {
    std::printf("\nMikkTSpace reference (WebAssembly, 1 thread, a fresh node process): "
                "generateTangents %.1f ms, whole node run %.1f ms; vtkTangentFrames (indexed, 2 "
                "threads, warm) is %.1fx faster than generateTangents\n",
      1e3 * reference, 1e3 * spawn, reference / best2);
  }
  parent.PrintLoad();
  return EXIT_SUCCESS;
}
