// Times vtkTangentFrames (2 threads and 1), vtkPolyDataTangents and the MikkTSpace
// reference (npm `mikktspace` on node) on a 1-million-triangle mesh with UVs, and prints
// the ratios and vtkTangentFrames' peak memory.
//
//   BenchTangentFrames [triangles]
#include "MikkTSpaceReference.h"

#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataTangents.h"
#include "vtkSMPTools.h"
#include "vtkTangentFrames.h"
#include "vtkTimerLog.h"
#include "vtkTypeInt64Array.h"

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace
{
// A wavy n x m grid of quads, two triangles each, with float points, normals and UVs.
vtkSmartPointer<vtkPolyData> Mesh(vtkIdType triangles)
{
  const vtkIdType n = static_cast<vtkIdType>(std::ceil(std::sqrt(triangles / 2.0)));
  const vtkIdType m = (triangles + 2 * n - 1) / (2 * n);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints((n + 1) * (m + 1));
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples((n + 1) * (m + 1));
  vtkNew<vtkFloatArray> tcoords;
  tcoords->SetName("UV");
  tcoords->SetNumberOfComponents(2);
  tcoords->SetNumberOfTuples((n + 1) * (m + 1));
  for (vtkIdType j = 0; j <= m; ++j)
  {
    for (vtkIdType i = 0; i <= n; ++i)
    {
      const double x = double(i) / n, y = double(j) / m;
      const double a = 0.05, k = 12;
      const vtkIdType p = j * (n + 1) + i;
      points->SetPoint(p, x, y, a * std::sin(k * x) * std::cos(k * y));
      double normal[3] = { -a * k * std::cos(k * x) * std::cos(k * y), a * k * std::sin(k * x) * std::sin(k * y), 1 };
      const double length = std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + 1);
      normals->SetTuple3(p, normal[0] / length, normal[1] / length, 1 / length);
      tcoords->SetTuple2(p, 4 * x + 0.3 * y * y, 4 * y);
    }
  }
  vtkNew<vtkTypeInt64Array> offsets;
  vtkNew<vtkTypeInt64Array> connectivity;
  offsets->SetNumberOfValues(2 * n * m + 1);
  connectivity->SetNumberOfValues(6 * n * m);
  for (vtkIdType t = 0; t <= 2 * n * m; ++t)
  {
    offsets->SetValue(t, 3 * t);
  }
  for (vtkIdType j = 0; j < m; ++j)
  {
    for (vtkIdType i = 0; i < n; ++i)
    {
      const vtkIdType a = j * (n + 1) + i, q = 6 * (j * n + i);
      const vtkIdType ids[6] = { a, a + 1, a + n + 2, a, a + n + 2, a + n + 1 };
      for (int c = 0; c < 6; ++c)
      {
        connectivity->SetValue(q + c, ids[c]);
      }
    }
  }
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, connectivity);
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  mesh->GetPointData()->SetNormals(normals);
  mesh->GetPointData()->SetTCoords(tcoords);
  return mesh;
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

  vtkSMPTools::Initialize(2);
  const double ours2 = Best(5, [&] {
    vtkNew<vtkTangentFrames> frames;
    frames->SetInputData(mesh);
    frames->Update();
  });
  const double vtk2 = Best(5, [&] {
    vtkNew<vtkPolyDataTangents> tangents;
    tangents->SetInputData(mesh);
    tangents->Update();
  });
  vtkSMPTools::Initialize(1);
  const double ours1 = Best(3, [&] {
    vtkNew<vtkTangentFrames> frames;
    frames->SetInputData(mesh);
    frames->Update();
  });
  const double vtk1 = Best(3, [&] {
    vtkNew<vtkPolyDataTangents> tangents;
    tangents->SetInputData(mesh);
    tangents->Update();
  });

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
