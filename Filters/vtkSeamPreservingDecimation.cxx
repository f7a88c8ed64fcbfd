// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSeamPreservingDecimation.h"

#include "vtkCellArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStaticPointLocator.h"
#include "vtkTriangleFilter.h"

#include <glm/glm.hpp>
#include <meshoptimizer.h>

#include <cmath>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkSeamPreservingDecimation);

//------------------------------------------------------------------------------
int vtkSeamPreservingDecimation::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->Error = 0.0;

  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(input);
  triangles->PassVertsOff();
  triangles->PassLinesOff();
  triangles->Update();
  vtkPolyData* mesh = triangles->GetOutput();
  const vtkIdType numPts = mesh->GetNumberOfPoints();
  const vtkIdType numTris = mesh->GetNumberOfPolys();
  if (numTris == 0)
  {
    vtkErrorMacro("The input has no triangles to simplify.");
    return 1;
  }
  if (numPts >= static_cast<vtkIdType>(std::numeric_limits<unsigned>::max()))
  {
    vtkErrorMacro("The input has too many points (" << numPts << ") for 32-bit indices.");
    return 1;
  }

  for (vtkIdType p = 0; p < numPts; ++p)
  {
    double x[3];
    mesh->GetPoint(p, x);
    if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
    {
      vtkErrorMacro("Point " << p << " is not finite.");
      return 1;
    }
  }
  // meshoptimizer pairs the two sides of a seam by identical positions. Sides that are
  // meant to coincide often differ in the last bits (a sphere's seam at 0 and 2 pi), so
  // points closer than 1e-6 of the mesh's extent are given one position here; the output
  // keeps every point's own coordinates.
  std::vector<vtkIdType> merged(static_cast<size_t>(numPts));
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(mesh);
  locator->BuildLocator();
  locator->MergePoints(1e-6 * mesh->GetLength(), merged.data());
  std::vector<float> positions(3 * static_cast<size_t>(numPts));
  for (vtkIdType p = 0; p < numPts; ++p)
  {
    double x[3];
    mesh->GetPoint(merged[p], x);
    for (int c = 0; c < 3; ++c)
    {
      positions[3 * p + c] = static_cast<float>(x[c]);
    }
  }
  std::vector<unsigned> indices;
  indices.reserve(3 * static_cast<size_t>(numTris));
  {
    vtkIdType npts;
    const vtkIdType* ids;
    vtkCellArray* polys = mesh->GetPolys();
    for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
    {
      for (int c = 0; c < 3; ++c)
      {
        indices.push_back(static_cast<unsigned>(ids[c]));
      }
    }
  }
  this->UpdateProgress(0.1);

  // Collapses around a position that many points share (a pole, where every column of a UV
  // sphere has its own copy) can leave triangles of copies of one position: those of no
  // area (relative to the mesh's extent) are dropped, and the simplifier is asked again for
  // more triangles when too many went that way.
  const double extent = mesh->GetLength();
  const double tiny = 1e-12 * extent * extent;
  auto corner = [&](unsigned i)
  { return glm::dvec3(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]); };
  const unsigned options =
    this->LockBorder ? static_cast<unsigned>(meshopt_SimplifyLockBorder) : 0u;
  const size_t goal = static_cast<size_t>(std::min(this->TargetNumberOfTriangles, numTris));
  std::vector<unsigned> buffer(indices.size());
  std::vector<unsigned> simplified, attempt;
  float relativeError = 0.0f;
  // Ask for `ask` triangles; keep those with area.
  auto simplify = [&](size_t ask, std::vector<unsigned>& result, float& error)
  {
    const size_t count = meshopt_simplify(buffer.data(), indices.data(), indices.size(),
      positions.data(), static_cast<size_t>(numPts), 3 * sizeof(float), 3 * ask,
      static_cast<float>(this->MaxError), options, &error);
    result.clear();
    for (size_t t = 0; t + 2 < count; t += 3)
    {
      const glm::dvec3 p = corner(buffer[t]);
      if (glm::length(glm::cross(corner(buffer[t + 1]) - p, corner(buffer[t + 2]) - p)) > tiny)
      {
        result.insert(result.end(), buffer.begin() + t, buffer.begin() + t + 3);
      }
    }
    return result.size() / 3;
  };
  // The count that comes out is not the count asked for (degenerate triangles are dropped,
  // and the simplifier may stop early): bracket the goal by scaling the request, then
  // bisect the request, keeping the closest result, until it is within 10 %.
  auto off = [goal](size_t n) { return n > goal ? n - goal : goal - n; };
  size_t made = simplify(goal, simplified, relativeError);
  size_t below = made < goal ? goal : 0, above = made > goal ? goal : 0;
  size_t ask = goal, got = made;
  for (int step = 0; step < 8 && off(made) * 10 > goal && got > 0; ++step)
  {
    size_t next;
    if (below && above)
    {
      next = (below + above) / 2;
    }
    else
    {
      next = static_cast<size_t>(static_cast<double>(ask) * goal / got + 0.5);
    }
    next = std::min(static_cast<size_t>(numTris), std::max<size_t>(1, next));
    if (next == ask)
    {
      break;
    }
    ask = next;
    float error = 0.0f;
    got = simplify(ask, attempt, error);
    (got < goal ? below : above) = ask;
    if (off(got) < off(made))
    {
      made = got;
      relativeError = error;
      simplified.swap(attempt);
    }
    this->UpdateProgress(0.1 + 0.1 * step);
  }
  this->Error = relativeError *
    meshopt_simplifyScale(positions.data(), static_cast<size_t>(numPts), 3 * sizeof(float));
  this->UpdateProgress(0.9);

  // Keep the points the triangles use, in their input order, with all their data.
  std::vector<vtkIdType> newId(static_cast<size_t>(numPts), -1);
  vtkNew<vtkIdList> keptPoints;
  for (unsigned index : simplified)
  {
    if (newId[index] < 0)
    {
      newId[index] = 0;
    }
  }
  for (vtkIdType p = 0; p < numPts; ++p)
  {
    if (newId[p] == 0)
    {
      newId[p] = keptPoints->InsertNextId(p);
    }
  }
  vtkNew<vtkPoints> points;
  points->SetDataType(mesh->GetPoints()->GetDataType());
  points->SetNumberOfPoints(keptPoints->GetNumberOfIds());
  mesh->GetPoints()->GetPoints(keptPoints, points);
  output->SetPoints(points);
  output->GetPointData()->CopyAllocate(mesh->GetPointData(), keptPoints->GetNumberOfIds());
  for (vtkIdType p = 0; p < keptPoints->GetNumberOfIds(); ++p)
  {
    output->GetPointData()->CopyData(mesh->GetPointData(), keptPoints->GetId(p), p);
  }
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(
    static_cast<vtkIdType>(simplified.size() / 3), static_cast<vtkIdType>(simplified.size()));
  for (size_t t = 0; t + 2 < simplified.size(); t += 3)
  {
    const vtkIdType ids[3] = { newId[simplified[t]], newId[simplified[t + 1]],
      newId[simplified[t + 2]] };
    polys->InsertNextCell(3, ids);
  }
  output->SetPolys(polys);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkSeamPreservingDecimation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetNumberOfTriangles: " << this->TargetNumberOfTriangles << "\n";
  os << indent << "MaxError: " << this->MaxError << "\n";
  os << indent << "LockBorder: " << this->LockBorder << "\n";
  os << indent << "Error: " << this->Error << "\n";
}
