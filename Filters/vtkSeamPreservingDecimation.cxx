// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSeamPreservingDecimation.h"

#include "DetailMappingGhostLevels.h"
#include "DetailMappingOutOfMemory.h"
#include "DetailMappingValidate.h"

#include "vtkCellArray.h"
#include "vtkCommunicator.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStaticPointLocator.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTriangleFilter.h"

#include <glm/glm.hpp>
#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkSeamPreservingDecimation);

namespace
{
// Points closer than this fraction of the mesh's extent are one position to the simplifier:
// the two sides of a seam often differ in the last bits (a sphere's seam at 0 and 2 pi),
// and this is far above that rounding and far below any feature of a mesh to simplify.
constexpr double SeamWeldTolerance = 1e-6;

// Triangles whose doubled area is not above this times the squared extent have no area:
// copies of one position (collapses around a pole), with area only from float rounding.
constexpr double DegenerateAreaFraction = 1e-12;

// The simplifier is asked again at most this many times, until the count it makes is
// within 1 / TargetToleranceDivisor (10 %) of the target.
constexpr int MaxSimplifyRetries = 8;
constexpr size_t TargetToleranceDivisor = 10;

// The input as triangles (polygons and strips triangulated; verts and lines dropped).
vtkSmartPointer<vtkPolyData> Triangulate(vtkPolyData* input)
{
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(input);
  triangles->PassVertsOff();
  triangles->PassLinesOff();
  triangles->Update();
  return triangles->GetOutput();
}

// Whether the mesh can be simplified: it has triangles, 32-bit indices suffice, and every
// point is finite (an error on `self` says why not).
bool CheckMesh(vtkSeamPreservingDecimation* self, vtkPolyData* mesh)
{
  const vtkIdType numPts = mesh->GetNumberOfPoints();
  if (mesh->GetNumberOfPolys() == 0)
  {
    vtkErrorWithObjectMacro(self, "The input has no triangles to simplify.");
    return false;
  }
  if (numPts >= static_cast<vtkIdType>(std::numeric_limits<unsigned>::max()))
  {
    vtkErrorWithObjectMacro(
      self, "The input has too many points (" << numPts << ") for 32-bit indices.");
    return false;
  }
  for (vtkIdType p = 0; p < numPts; ++p)
  {
    double x[3];
    mesh->GetPoint(p, x);
    if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
    {
      vtkErrorWithObjectMacro(self, "Point " << p << " is not finite.");
      return false;
    }
  }
  return true;
}

// The positions the simplifier sees (3 floats a point): meshoptimizer pairs the two sides of
// a seam by identical positions, so points within SeamWeldTolerance of each other are given
// one position here; the output keeps every point's own coordinates.
std::vector<float> WeldedPositions(vtkPolyData* mesh)
{
  const vtkIdType numPts = mesh->GetNumberOfPoints();
  std::vector<vtkIdType> merged(static_cast<size_t>(numPts));
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(mesh);
  locator->BuildLocator();
  locator->MergePoints(SeamWeldTolerance * mesh->GetLength(), merged.data());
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
  return positions;
}

// The three point ids of every triangle.
std::vector<unsigned> TriangleIndices(vtkPolyData* mesh)
{
  std::vector<unsigned> indices;
  indices.reserve(3 * static_cast<size_t>(mesh->GetNumberOfPolys()));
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
  return indices;
}

// meshoptimizer's simplifier on the welded mesh, asked for a number of triangles; those of
// no area are dropped. Collapses around a position that many points share (a pole, where
// every column of a UV sphere has its own copy) can leave triangles of copies of one
// position.
struct Simplifier
{
  const std::vector<unsigned>& Indices;
  const std::vector<float>& Positions;
  float MaxError;
  unsigned Options;
  double Tiny; // doubled areas up to this are none
  std::vector<unsigned> Buffer;

  glm::dvec3 Corner(unsigned i) const
  {
    return glm::dvec3(
      this->Positions[3 * i], this->Positions[3 * i + 1], this->Positions[3 * i + 2]);
  }

  // Asks for `ask` triangles; keeps those with area in `result`; returns their count.
  size_t operator()(size_t ask, std::vector<unsigned>& result, float& error)
  {
    this->Buffer.resize(this->Indices.size());
    const size_t count = meshopt_simplify(this->Buffer.data(), this->Indices.data(),
      this->Indices.size(), this->Positions.data(), this->Positions.size() / 3, 3 * sizeof(float),
      3 * ask, this->MaxError, this->Options, &error);
    result.clear();
    for (size_t t = 0; t + 2 < count; t += 3)
    {
      const glm::dvec3 p = this->Corner(this->Buffer[t]);
      if (glm::length(glm::cross(this->Corner(this->Buffer[t + 1]) - p,
            this->Corner(this->Buffer[t + 2]) - p)) > this->Tiny)
      {
        result.insert(result.end(), this->Buffer.begin() + t, this->Buffer.begin() + t + 3);
      }
    }
    return result.size() / 3;
  }
};

// The simplified triangles closest in count to `goal`. The count that comes out is not the
// count asked for (degenerate triangles are dropped, and the simplifier may stop early):
// bracket the goal by scaling the request, then bisect the request, keeping the closest
// result, until it is within 10 %. `relativeError` is the simplifier's error of the result.
std::vector<unsigned> SimplifyToTarget(vtkSeamPreservingDecimation* self, Simplifier& simplify,
  size_t goal, size_t numTris, float& relativeError)
{
  std::vector<unsigned> simplified, attempt;
  auto off = [goal](size_t n) { return n > goal ? n - goal : goal - n; };
  size_t made = simplify(goal, simplified, relativeError);
  size_t below = made < goal ? goal : 0, above = made > goal ? goal : 0;
  size_t ask = goal, got = made;
  for (int step = 0;
       step < MaxSimplifyRetries && off(made) * TargetToleranceDivisor > goal && got > 0; ++step)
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
    next = std::min(numTris, std::max<size_t>(1, next));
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
    self->UpdateProgress(0.1 + 0.1 * step);
  }
  return simplified;
}

// The output: the points the triangles use, in their input order, with all their point
// data, and the triangles renumbered to them.
void KeepUsedPoints(vtkPolyData* mesh, const std::vector<unsigned>& simplified, vtkPolyData* output)
{
  const vtkIdType numPts = mesh->GetNumberOfPoints();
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
}

// The triangles the polygons and strips of `mesh` make.
vtkIdType CountTriangles(vtkPolyData* mesh)
{
  vtkIdType count = 0;
  for (vtkCellArray* cells : { mesh->GetPolys(), mesh->GetStrips() })
  {
    const vtkIdType numCells = cells->GetNumberOfCells();
    for (vtkIdType c = 0; c < numCells; ++c)
    {
      count += std::max<vtkIdType>(0, cells->GetCellSize(c) - 2);
    }
  }
  return count;
}

// A piece's share of `target`: in proportion to its triangles among all ranks' (every rank
// takes part in the sum, whatever its piece holds), or an equal share where no controller
// spans the pieces.
vtkIdType PieceTarget(vtkIdType target, vtkIdType localTriangles, int numberOfPieces)
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (!controller || controller->GetNumberOfProcesses() != numberOfPieces)
  {
    return std::max<vtkIdType>(1, target / numberOfPieces);
  }
  vtkIdType globalTriangles = 0;
  controller->AllReduce(&localTriangles, &globalTriangles, 1, vtkCommunicator::SUM_OP);
  if (globalTriangles <= 0)
  {
    return target;
  }
  return std::max<vtkIdType>(1,
    static_cast<vtkIdType>(std::llround(static_cast<double>(target) * localTriangles /
      static_cast<double>(globalTriangles))));
}
}

//------------------------------------------------------------------------------
int vtkSeamPreservingDecimation::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
try
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->Error = 0.0;
  // One piece of several (a distributed run): the piece's own cells, without the ghost cells
  // other ranks own, simplified to the piece's share of TargetNumberOfTriangles with its
  // open borders locked, so that the pieces still meet along the partition boundary.
  vtkIdType target = this->TargetNumberOfTriangles;
  unsigned options = this->LockBorder ? static_cast<unsigned>(meshopt_SimplifyLockBorder) : 0u;
  vtkNew<vtkPolyData> owned;
  if (detailmapping::IsPieceOfSeveral(outputVector))
  {
    if (input)
    {
      owned->ShallowCopy(input);
      owned->RemoveGhostCells();
    }
    const int numberOfPieces = outputVector->GetInformationObject(0)->Get(
      vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES());
    target = PieceTarget(target, CountTriangles(owned), numberOfPieces);
    options |= static_cast<unsigned>(meshopt_SimplifyLockBorder);
    if (owned->GetNumberOfCells() == 0)
    {
      return 1; // a rank that holds nothing
    }
    input = owned;
  }
  const std::string why = detailmapping::CheckPolyData(input);
  if (!why.empty())
  {
    vtkErrorMacro(<< why << " The output is empty.");
    return 0;
  }

  vtkSmartPointer<vtkPolyData> mesh = Triangulate(input);
  if (!CheckMesh(this, mesh))
  {
    return 0;
  }
  const std::vector<float> positions = WeldedPositions(mesh);
  const std::vector<unsigned> indices = TriangleIndices(mesh);
  this->UpdateProgress(0.1);

  const double extent = mesh->GetLength();
  Simplifier simplify{ indices, positions, static_cast<float>(this->MaxError), options,
    DegenerateAreaFraction * extent * extent, {} };
  const vtkIdType numTris = mesh->GetNumberOfPolys();
  float relativeError = 0.0f;
  const std::vector<unsigned> simplified = SimplifyToTarget(this, simplify,
    static_cast<size_t>(std::min(target, numTris)),
    static_cast<size_t>(numTris), relativeError);
  this->Error = relativeError *
    meshopt_simplifyScale(positions.data(), positions.size() / 3, 3 * sizeof(float));
  this->UpdateProgress(0.9);

  KeepUsedPoints(mesh, simplified, output);
  if (simplified.empty())
  {
    vtkWarningMacro("The simplified mesh has no triangles left (TargetNumberOfTriangles "
      << this->TargetNumberOfTriangles << ", MaxError " << this->MaxError << ").");
  }
  this->UpdateProgress(1.0);
  return 1;
}
catch (const std::bad_alloc&)
{
  return detailmapping::ReportOutOfMemory(this, outputVector);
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
