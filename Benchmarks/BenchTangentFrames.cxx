// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Times vtkTangentFrames (2 threads and 1), vtkPolyDataTangents and the MikkTSpace
// reference (npm `mikktspace` on node) on a 1-million-triangle mesh with UVs, and prints
// the ratios and vtkTangentFrames' peak memory.
//
//   BenchTangentFrames [triangles]
#include "MikkTSpaceReference.h"

#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataTangents.h"
#include "vtkSMPTools.h"
#include "vtkTangentFrames.h"
#include "vtkTimerLog.h"

#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace
{
// A wavy grid of about `triangles` triangles with float points, normals and UVs.
vtkSmartPointer<vtkPolyData> Mesh(vtkIdType triangles)
{
  const int n = static_cast<int>(std::ceil(std::sqrt(triangles / 2.0)));
  const int m = static_cast<int>((triangles + 2 * n - 1) / (2 * n));
  return dmtest::Grid(
    n, m, [](double x, double y) { return 0.05 * std::sin(12 * x) * std::cos(12 * y); },
    [](double x, double y, double t[2])
    {
      t[0] = 4 * x + 0.3 * y * y;
      t[1] = 4 * y;
    });
}

double PeakMiB()
{
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

double CpuSeconds()
{
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// Timings of several runs: the best and the median wall-clock seconds, and the best CPU
// seconds of all the process's threads (which a machine shared with other work inflates
// less).
struct Timing
{
  std::vector<double> Walls;
  double Cpu = 1e30;

  void Run(const std::function<void()>& f)
  {
    vtkNew<vtkTimerLog> timer;
    const double cpu = CpuSeconds();
    timer->StartTimer();
    f();
    timer->StopTimer();
    this->Walls.push_back(timer->GetElapsedTime());
    this->Cpu = std::min(this->Cpu, CpuSeconds() - cpu);
  }
  double Best() const { return *std::min_element(this->Walls.begin(), this->Walls.end()); }
  double Median() const
  {
    std::vector<double> sorted = this->Walls;
    std::sort(sorted.begin(), sorted.end());
    return sorted[sorted.size() / 2];
  }
};
}

int main(int argc, char* argv[])
{
  const vtkIdType triangles = argc > 1 ? std::atoll(argv[1]) : 1000000;
  auto mesh = Mesh(triangles);
  std::printf("mesh: %lld triangles, %lld points, %.1f MiB\n",
    static_cast<long long>(mesh->GetNumberOfPolys()),
    static_cast<long long>(mesh->GetNumberOfPoints()), mesh->GetActualMemorySize() / 1024.0);

  // Peak memory first, before any other filter has run.
  const double before = PeakMiB();
  {
    vtkNew<vtkTangentFrames> frames;
    frames->SetInputData(mesh);
    frames->Update();
    std::printf(
      "vtkTangentFrames: %lld output points; peak memory %.1f MiB above the %.1f MiB before "
      "it ran (output included)\n",
      static_cast<long long>(frames->GetOutput()->GetNumberOfPoints()), PeakMiB() - before, before);
  }

  // Times of vtkTangentFrames and vtkPolyDataTangents on `threads` threads, in turns, so
  // that both see the machine in the same state.
  auto time = [&mesh](int threads, int runs)
  {
    vtkSMPTools::Initialize(threads);
    Timing ours;
    Timing theirs;
    for (int r = 0; r < runs; ++r)
    {
      ours.Run(
        [&]
        {
          vtkNew<vtkTangentFrames> frames;
          frames->SetInputData(mesh);
          frames->Update();
        });
      theirs.Run(
        [&]
        {
          vtkNew<vtkPolyDataTangents> tangents;
          tangents->SetInputData(mesh);
          tangents->Update();
        });
    }
    return std::make_pair(ours, theirs);
  };
  const auto [ours2, vtk2] = time(2, 9);
  const auto [ours1, vtk1] = time(1, 5);

  const std::string base = std::string(DETAILMAPPING_BENCH_TEMP) + "/BenchTangentFrames";
  dmtest::WriteUnindexed(dmtest::Unindex(mesh), base + ".in");
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  const std::string inside = dmtest::RunNode(DETAILMAPPING_NODE,
    std::string(DETAILMAPPING_NODE_SCRIPTS) + "/mikktspace-reference.js",
    { base + ".in", base + ".out" });
  timer->StopTimer();
  const double spawn = timer->GetElapsedTime();
  const double reference = inside.empty() ? 0 : std::atof(inside.c_str()) / 1000;
  std::remove((base + ".in").c_str());
  std::remove((base + ".out").c_str());

  std::printf("backend %s; times are the best of 9 runs (2 threads) and 5 (1 thread), wall clock "
              "(best CPU time of all threads; median wall clock)\n",
    vtkSMPTools::GetBackend());
  std::printf(
    "vtkTangentFrames     2 threads %7.1f ms (%7.1f; %7.1f)   1 thread %7.1f ms (%7.1f; %7.1f)   "
    "scaling %.2fx\n",
    1e3 * ours2.Best(), 1e3 * ours2.Cpu, 1e3 * ours2.Median(), 1e3 * ours1.Best(), 1e3 * ours1.Cpu,
    1e3 * ours1.Median(), ours1.Best() / ours2.Best());
  std::printf(
    "vtkPolyDataTangents  2 threads %7.1f ms (%7.1f; %7.1f)   1 thread %7.1f ms (%7.1f; %7.1f)\n",
    1e3 * vtk2.Best(), 1e3 * vtk2.Cpu, 1e3 * vtk2.Median(), 1e3 * vtk1.Best(), 1e3 * vtk1.Cpu,
    1e3 * vtk1.Median());
  if (inside.empty())
  {
    std::printf("reference: node or Testing/node/node_modules missing (run scripts/setup.sh)\n");
  }
  else
  {
    std::printf(
      "reference (WebAssembly, 1 thread): generateTangents %.1f ms, whole node run %.1f ms\n",
      1e3 * reference, 1e3 * spawn);
  }
  std::printf(
    "ratio vtkTangentFrames / vtkPolyDataTangents: wall %.2f (2 threads), %.2f (1 thread); "
    "CPU %.2f (1 thread); median wall %.2f (2 threads); goal <= 2\n",
    ours2.Best() / vtk2.Best(), ours1.Best() / vtk1.Best(), ours1.Cpu / vtk1.Cpu,
    ours2.Median() / vtk2.Median());
  if (!inside.empty())
  {
    std::printf("speed-up over the reference (2 threads): %.1fx (generateTangents), %.1fx (node "
                "run); goal >= 20\n",
      reference / ours2.Best(), spawn / ours2.Best());
  }
  return EXIT_SUCCESS;
}
