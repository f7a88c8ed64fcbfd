// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// vtkSeamPreservingDecimation: a 160,000-triangle displaced UV sphere down to about 1,000
// triangles, with its seams still paired, its points and their data taken from the input,
// few UV folds, and a small deformation; and the bad inputs.
#include "DetailMappingTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkFeatureEdges.h"
#include "vtkGenericCell.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSeamPreservingDecimation.h"
#include "vtkStaticCellLocator.h"
#include "vtkTexturedSphereSource.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWarpByHeightMap.h"

#include <glm/glm.hpp>

#include <cmath>
#include <map>
#include <set>
#include <tuple>
#include <vector>

namespace
{
using Key = std::tuple<long long, long long, long long>;

Key Quantize(const double* x)
{
  return Key(std::llround(x[0] * 1e6), std::llround(x[1] * 1e6), std::llround(x[2] * 1e6));
}

// How many boundary edges lack a twin: another boundary edge between the same positions
// (the other side of a UV seam).
int UnpairedBoundaryEdges(vtkPolyData* mesh)
{
  vtkNew<vtkFeatureEdges> edges;
  edges->SetInputData(mesh);
  edges->BoundaryEdgesOn();
  edges->FeatureEdgesOff();
  edges->NonManifoldEdgesOff();
  edges->ManifoldEdgesOff();
  edges->ColoringOff();
  edges->Update();
  vtkPolyData* lines = edges->GetOutput();
  std::map<std::pair<Key, Key>, int> count;
  vtkIdType npts;
  const vtkIdType* ids;
  for (lines->GetLines()->InitTraversal(); lines->GetLines()->GetNextCell(npts, ids);)
  {
    Key a = Quantize(lines->GetPoint(ids[0])), b = Quantize(lines->GetPoint(ids[1]));
    if (b < a)
    {
      std::swap(a, b);
    }
    ++count[{ a, b }];
  }
  int unpaired = 0;
  for (const auto& edge : count)
  {
    unpaired += edge.second % 2;
  }
  return unpaired;
}
}

int TestSeamPreservingDecimation(int, char*[])
{
  dmtest::Checker check;
  const double pi = 3.14159265358979323846;
  auto heights = vtkSmartPointer<vtkImageData>::New();
  heights->SetDimensions(512, 512, 1);
  heights->AllocateScalars(VTK_FLOAT, 1);
  for (int j = 0; j < 512; ++j)
  {
    for (int i = 0; i < 512; ++i)
    {
      const double u = (i + 0.5) / 512, v = (j + 0.5) / 512;
      heights->SetScalarComponentFromDouble(
        i, j, 0, 0, 0.5 + 0.25 * std::sin(2 * pi * 6 * u) * std::sin(2 * pi * 3 * v));
    }
  }
  vtkNew<vtkTexturedSphereSource> sphere;
  sphere->SetThetaResolution(400);
  sphere->SetPhiResolution(200);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkWarpByHeightMap> warp;
  warp->SetInputConnection(triangles->GetOutputPort());
  warp->SetHeightMapData(heights);
  warp->SetHeightScale(0.05);
  warp->Update();
  vtkPolyData* dense = warp->GetOutput();
  check(UnpairedBoundaryEdges(dense) == 0, "the dense sphere's seams are paired");

  vtkNew<vtkSeamPreservingDecimation> decimate;
  decimate->SetInputData(dense);
  decimate->SetTargetNumberOfTriangles(1000);
  decimate->Update();
  vtkPolyData* coarse = decimate->GetOutput();
  const vtkIdType made = coarse->GetNumberOfPolys();
  std::cout << dense->GetNumberOfPolys() << " triangles down to " << made << ", deformation "
            << decimate->GetError() << std::endl;
  check(made >= 900 && made <= 1100, "about 1000 triangles");
  check(UnpairedBoundaryEdges(coarse) == 0, "every seam edge still has its twin: no tears");

  // Every output point is an input point, with its data.
  vtkNew<vtkStaticCellLocator> denseLocator;
  denseLocator->SetDataSet(dense);
  denseLocator->BuildLocator();
  std::map<Key, std::vector<vtkIdType>> densePoints;
  for (vtkIdType p = 0; p < dense->GetNumberOfPoints(); ++p)
  {
    densePoints[Quantize(dense->GetPoint(p))].push_back(p);
  }
  vtkDataArray* coarseUV = coarse->GetPointData()->GetTCoords();
  vtkDataArray* denseUV = dense->GetPointData()->GetTCoords();
  bool sameData = coarseUV && coarse->GetPointData()->GetNormals() &&
    coarse->GetPointData()->GetNumberOfArrays() == dense->GetPointData()->GetNumberOfArrays();
  for (vtkIdType p = 0; sameData && p < coarse->GetNumberOfPoints(); ++p)
  {
    bool found = false;
    for (vtkIdType q : densePoints[Quantize(coarse->GetPoint(p))])
    {
      found = found ||
        (coarseUV->GetComponent(p, 0) == denseUV->GetComponent(q, 0) &&
          coarseUV->GetComponent(p, 1) == denseUV->GetComponent(q, 1));
    }
    sameData = found;
  }
  check(sameData, "output points are input points with their texture coordinates");

  // UV folds: triangles whose texture-space area is not positive.
  int folds = 0;
  vtkIdType npts;
  const vtkIdType* ids;
  for (coarse->GetPolys()->InitTraversal(); coarse->GetPolys()->GetNextCell(npts, ids);)
  {
    glm::dvec2 t[3];
    for (int c = 0; c < 3; ++c)
    {
      t[c] = glm::dvec2(coarseUV->GetComponent(ids[c], 0), coarseUV->GetComponent(ids[c], 1));
    }
    const glm::dvec2 e1 = t[1] - t[0], e2 = t[2] - t[0];
    folds += e1.x * e2.y - e2.x * e1.y <= 0.0 ? 1 : 0;
  }
  std::cout << folds << " of " << made << " triangles fold over in UV space" << std::endl;
  check(folds * 100 <= made, "at most 1 % of the triangles fold over in UV space");

  // Deformation: the dense surface's distance to the coarse one, on every 16th point.
  vtkNew<vtkStaticCellLocator> coarseLocator;
  coarseLocator->SetDataSet(coarse);
  coarseLocator->BuildLocator();
  vtkNew<vtkGenericCell> cell;
  double worst = 0.0;
  for (vtkIdType p = 0; p < dense->GetNumberOfPoints(); p += 16)
  {
    double x[3], closest[3], dist2;
    dense->GetPoint(p, x);
    vtkIdType cellId;
    int subId;
    coarseLocator->FindClosestPoint(x, closest, cell, cellId, subId, dist2);
    worst = std::max(worst, std::sqrt(dist2));
  }
  std::cout << "largest distance of the dense surface to the coarse one: " << worst
            << " (radius 0.5, relief 0.05)" << std::endl;
  // 1,000 triangles over a unit-diameter sphere with a 0.05 relief: the relief itself is
  // the scale of what the coarse mesh may miss.
  check(worst < 0.05, "the coarse surface stays within the relief of the dense one");
  check(decimate->GetError() > 0.0 && decimate->GetError() < 0.05, "the reported deformation");
  // One piece of two, as a distributed run gives it: the cells at x < 0 and a ring of ghost
  // cells beyond. The piece simplifies its own cells only, to its share of the target (half:
  // no controller spans the pieces here), and the points on its border with the other piece
  // stay where they are.
  {
    vtkNew<vtkPolyData> piece;
    piece->SetPoints(dense->GetPoints());
    piece->GetPointData()->ShallowCopy(dense->GetPointData());
    vtkNew<vtkCellArray> polys;
    vtkNew<vtkUnsignedCharArray> ghosts;
    ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
    std::vector<char> owned(static_cast<size_t>(dense->GetNumberOfPoints()), 0);
    std::vector<char> ghosted(owned.size(), 0);
    vtkIdType npts;
    const vtkIdType* ids;
    for (dense->GetPolys()->InitTraversal(); dense->GetPolys()->GetNextCell(npts, ids);)
    {
      double x = 0.0;
      for (vtkIdType k = 0; k < npts; ++k)
      {
        x += dense->GetPoint(ids[k])[0] / npts;
      }
      if (x < 0.05)
      {
        polys->InsertNextCell(npts, ids);
        ghosts->InsertNextValue(x < 0.0 ? 0 : vtkDataSetAttributes::DUPLICATECELL);
        for (vtkIdType k = 0; k < npts; ++k)
        {
          (x < 0.0 ? owned : ghosted)[ids[k]] = 1;
        }
      }
    }
    piece->SetPolys(polys);
    piece->GetCellData()->AddArray(ghosts);
    vtkNew<vtkSeamPreservingDecimation> filter;
    filter->SetInputData(piece);
    filter->SetTargetNumberOfTriangles(1000);
    filter->UpdatePiece(0, 2, 0);
    vtkPolyData* half = filter->GetOutput();
    std::cout << "piece 0 of 2: " << half->GetNumberOfPolys() << " triangles" << std::endl;
    check(half->GetNumberOfPolys() >= 450 && half->GetNumberOfPolys() <= 550,
      "piece of two: half the target");
    std::set<std::tuple<double, double, double>> kept;
    bool ownPoints = true;
    for (vtkIdType p = 0; p < half->GetNumberOfPoints(); ++p)
    {
      const double* x = half->GetPoint(p);
      kept.emplace(x[0], x[1], x[2]);
      ownPoints = ownPoints && x[0] < 0.05;
    }
    check(ownPoints && !half->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName()),
      "piece of two: its own cells only, no ghosts");
    int moved = 0, border = 0;
    for (vtkIdType p = 0; p < dense->GetNumberOfPoints(); ++p)
    {
      // Not at the poles, where vtkTexturedSphereSource's copies of the pole point make
      // triangles of no area, which the filter drops (see the class comment) on either side.
      if (owned[p] && ghosted[p] && std::abs(dense->GetPoint(p)[2]) < 0.5)
      {
        ++border;
        const double* x = dense->GetPoint(p);
        moved += kept.count(std::make_tuple(x[0], x[1], x[2])) == 0;
      }
    }
    std::cout << "piece of two: " << moved << " of " << border << " border points gone" << std::endl;
    check(border > 100 && moved == 0, "piece of two: the border with the other piece is kept");
  }

  // Bad input.
  {
    vtkNew<vtkPolyData> lines;
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(0, 0, 0);
    points->InsertNextPoint(1, 0, 0);
    lines->SetPoints(points);
    vtkNew<vtkCellArray> cells;
    const vtkIdType line[2] = { 0, 1 };
    cells->InsertNextCell(2, line);
    lines->SetLines(cells);
    vtkNew<vtkPolyData> empty;
    for (vtkPolyData* bad : { lines.Get(), empty.Get() })
    {
      vtkNew<vtkSeamPreservingDecimation> filter;
      vtkNew<dmtest::MessageCatcher> catcher;
      catcher->Watch(filter);
      filter->SetInputData(bad);
      filter->Update();
      check(
        catcher->ErrorMentions({ "no triangles" }) && filter->GetOutput()->GetNumberOfPoints() == 0,
        "no triangles: an error and an empty output");
    }
    auto nan = vtkSmartPointer<vtkPolyData>::New();
    nan->DeepCopy(coarse);
    nan->GetPoints()->SetPoint(3, std::nan(""), 0, 0);
    vtkNew<vtkSeamPreservingDecimation> filter;
    vtkNew<dmtest::MessageCatcher> catcher;
    catcher->Watch(filter);
    filter->SetInputData(nan);
    filter->Update();
    check(catcher->ErrorMentions({ "not finite" }) && filter->GetOutput()->GetNumberOfPoints() == 0,
      "a NaN point: an error and an empty output");
  }
  return check.Result();
}
