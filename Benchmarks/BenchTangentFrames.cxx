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

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>

namespace
{
// A wavy grid of about `triangles` triangles with float points, normals and UVs.
vtkSmartPointer<vtkPolyData> Mesh(vtkIdType triangles)
{
  const int n = static_cast<int>(std::ceil(std::sqrt(triangles / 2.0)));
  const int m = static_cast<int>((triangles + 2 * n - 1) / (2 * n));
  return dmtest::Grid(
    n, m, [](double x, double y) { return 0.05 * std::sin(12 * x) * std::cos(12 * y); },
    [](double x, double y, double t[2]) {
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

// The best of `runs` timings of `f`, in seconds.
template <typename F>
double Best(int runs, F f)
{
  double best = 1e30;
  for (int r = 0; r < runs; ++r)
  {
    vtkNew<vtkTimerLog> timer;
    timer->StartTimer();
    f();
    timer->StopTimer();
    best = std::min(best, timer->GetElapsedTime());
  }
  return best;
}
}

int main(int argc, char* argv[])
{
  const vtkIdType triangles = argc > 1 ? std::atoll(argv[1]) : 1000000;
  auto mesh = Mesh(triangles);
  std::printf("mesh: %lld triangles, %lld points, %.1f MiB\n",
    static_cast<long long>(mesh->GetNumberOfPolys()), static_cast<long long>(mesh->GetNumberOfPoints()),
    mesh->GetActualMemorySize() / 1024.0);

  // Peak memory first, before any other filter has run.
  const double before = PeakMiB();
  {
    vtkNew<vtkTangentFrames> frames;
    frames->SetInputData(mesh);
    frames->Update();
    std::printf("vtkTangentFrames: %lld output points; peak memory %.1f MiB above the %.1f MiB before "
                "it ran (output included)\n",
      static_cast<long long>(frames->GetOutput()->GetNumberOfPoints()), PeakMiB() - before, before);
  }

  // The best times of vtkTangentFrames and vtkPolyDataTangents on `threads` threads.
  auto time = [&mesh](int threads, int runs) {
    vtkSMPTools::Initialize(threads);
    const double ours = Best(runs, [&] {
      vtkNew<vtkTangentFrames> frames;
      frames->SetInputData(mesh);
      frames->Update();
    });
    const double theirs = Best(runs, [&] {
      vtkNew<vtkPolyDataTangents> tangents;
      tangents->SetInputData(mesh);
      tangents->Update();
    });
    return std::make_pair(ours, theirs);
  };
  const auto [ours2, vtk2] = time(2, 5);
  const auto [ours1, vtk1] = time(1, 3);

  const std::string base = std::string(DETAILMAPPING_BENCH_TEMP) + "/BenchTangentFrames";
  dmtest::WriteUnindexed(dmtest::Unindex(mesh), base + ".in");
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  const std::string inside = dmtest::RunNode(
    DETAILMAPPING_NODE, std::string(DETAILMAPPING_NODE_SCRIPTS) + "/mikktspace-reference.js", { base + ".in", base + ".out" });
  timer->StopTimer();
  const double spawn = timer->GetElapsedTime();
  const double reference = inside.empty() ? 0 : std::atof(inside.c_str()) / 1000;
  std::remove((base + ".in").c_str());
  std::remove((base + ".out").c_str());

  std::printf("backend %s\n", vtkSMPTools::GetBackend());
  std::printf("vtkTangentFrames     2 threads %8.1f ms   1 thread %8.1f ms   (scaling %.2fx)\n", 1e3 * ours2,
    1e3 * ours1, ours1 / ours2);
  std::printf("vtkPolyDataTangents  2 threads %8.1f ms   1 thread %8.1f ms\n", 1e3 * vtk2, 1e3 * vtk1);
  if (inside.empty())
  {
    std::printf("reference: node or Testing/node/node_modules missing (run scripts/setup.sh)\n");
  }
  else
  {
    std::printf("reference (WebAssembly): generateTangents %.1f ms, whole node run %.1f ms\n", 1e3 * reference,
      1e3 * spawn);
  }
  std::printf("ratio vtkTangentFrames / vtkPolyDataTangents: %.2f (2 threads), %.2f (1 thread); goal <= 2\n",
    ours2 / vtk2, ours1 / vtk1);
  if (!inside.empty())
  {
    std::printf("speed-up over the reference: %.1fx (generateTangents), %.1fx (node run); goal >= 20\n",
      reference / ours2, spawn / ours2);
  }
  return EXIT_SUCCESS;
}
