// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNormalMapBaker.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkGenericCell.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"
#include "vtkStaticCellLocator.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTangentFrames.h"
#include "vtkTriangleFilter.h"

#include "DetailMappingMemoryLimit.h"
#include "DetailMappingOutOfMemory.h"
#include "DetailMappingTangentSpace.h"
#include "DetailMappingTupleReader.h"
#include "DetailMappingValidate.h"
#include "DetailMappingWholeRequest.h"

#include <embree3/rtcore.h>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <memory>
#include <new>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkNormalMapBaker);

namespace
{
using detailmapping::TupleReader;

// v normalized, or `fallback` where v has no direction (zero length, or not finite): sums of
// opposite normals and degenerate high-poly normals must not put NaN into the maps.
glm::dvec3 NormalizeOr(const glm::dvec3& v, const glm::dvec3& fallback)
{
  const double length = glm::length(v);
  return length > 0.0 && std::isfinite(length) ? v / length : fallback;
}

// The largest map side, in texels: the limit of common GPU textures.
constexpr int MaxResolution = 16384;

// The largest MaxRayDistance: rays are single precision, and a distance near float's range
// overflows on the way (1e30 is finite as a double, infinite as a ray's float).
constexpr double MaxRayDistanceLimit = 1e15;

// The largest coordinate magnitude of a point of either mesh: Embree refuses (asserts on) a
// ray whose origin is beyond about 1.8e18 in float, and rays start at low-poly points, a
// fraction of the high-poly's size behind. Points beyond it are skipped as non-finite ones.
constexpr double MaxCoordinate = 1e15;

// Whether every coordinate of x is finite and at most MaxCoordinate in magnitude.
bool InRange(const glm::dvec3& x)
{
  return std::abs(x.x) <= MaxCoordinate && std::abs(x.y) <= MaxCoordinate &&
    std::abs(x.z) <= MaxCoordinate;
}

// A low-poly triangle whose texture-space edge determinant is not above this has no area
// to rasterize: just above the smallest normal double, so that only zero or denormal UV
// areas are skipped and the inverse edge matrix stays finite.
constexpr double MinUVDeterminant = 1e-300;

// A sample is inside a triangle when no barycentric weight is below minus this: samples on
// an edge two triangles share go to one of them despite rounding, leaving no cracks.
constexpr double InsideTolerance = 1e-12;

// A sample is strictly inside when every weight is above this; two triangles claiming a
// sample strictly inside both overlap in UV (a shared edge is no overlap).
constexpr double StrictInsideMargin = 1e-6;

// Each ray starts this fraction of max(high-poly size, MaxRayDistance) behind its sample,
// about one float ulp of that size (Embree works in float), so that a high-poly surface
// through the sample itself is hit at distance 0 both ways.
constexpr double RayStartOffset = 1e-7;

// The rows of texels are baked in blocks of 1 / BakeProgressSteps of the map, at least
// MinimumRowsPerBlock rows (enough to keep both threads busy), with progress and an abort
// check between blocks; baking counts for BakeProgressShare of the progress.
constexpr int BakeProgressSteps = 20;
constexpr vtkIdType MinimumRowsPerBlock = 8;
constexpr double BakeProgressShare = 0.95;

// Where a ray met the high-poly mesh: the triangle, the distance along the ray, and the
// barycentric weights of the triangle's second and third corners.
struct Hit
{
  vtkIdType Triangle = -1;
  double Distance = 0.0;
  double W1 = 0.0;
  double W2 = 0.0;
};

// The nearest hit of origin + t direction for 0 <= t <= range (direction is a unit vector).
class RayCaster
{
public:
  virtual ~RayCaster() = default;
  virtual bool Cast(
    const glm::dvec3& origin, const glm::dvec3& direction, double range, Hit& hit) const = 0;
};

class EmbreeCaster : public RayCaster
{
public:
  // The triangles of `mesh` (all cells must be triangles). `error` says why on failure.
  EmbreeCaster(vtkPolyData* mesh, std::string& error)
  {
    this->Device = rtcNewDevice(nullptr);
    if (!this->Device)
    {
      error = "Embree could not create a device (error " +
        std::to_string(static_cast<int>(rtcGetDeviceError(nullptr))) + ").";
      return;
    }
    this->Scene = rtcNewScene(this->Device);
    RTCGeometry geometry = rtcNewGeometry(this->Device, RTC_GEOMETRY_TYPE_TRIANGLE);
    const vtkIdType numPts = mesh->GetNumberOfPoints();
    auto* xyz = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0,
      RTC_FORMAT_FLOAT3, 3 * sizeof(float), static_cast<size_t>(numPts)));
    for (vtkIdType p = 0; p < numPts; ++p)
    {
      double x[3];
      mesh->GetPoint(p, x);
      for (int c = 0; c < 3; ++c)
      {
        xyz[3 * p + c] = static_cast<float>(x[c]);
      }
    }
    vtkCellArray* polys = mesh->GetPolys();
    auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX,
      0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), static_cast<size_t>(polys->GetNumberOfCells())));
    vtkIdType cell = 0;
    vtkIdType npts;
    const vtkIdType* ids;
    for (polys->InitTraversal(); polys->GetNextCell(npts, ids); ++cell)
    {
      for (int c = 0; c < 3; ++c)
      {
        indices[3 * cell + c] = static_cast<unsigned>(ids[c]);
      }
    }
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(this->Scene, geometry);
    rtcReleaseGeometry(geometry);
    rtcCommitScene(this->Scene);
    const RTCError status = rtcGetDeviceError(this->Device);
    if (status != RTC_ERROR_NONE)
    {
      error = "Embree could not build the high-poly scene (error " +
        std::to_string(static_cast<int>(status)) + ").";
    }
  }

  ~EmbreeCaster() override
  {
    if (this->Scene)
    {
      rtcReleaseScene(this->Scene);
    }
    if (this->Device)
    {
      rtcReleaseDevice(this->Device);
    }
  }

  bool Cast(
    const glm::dvec3& origin, const glm::dvec3& direction, double range, Hit& hit) const override
  {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit query;
    query.ray.org_x = static_cast<float>(origin.x);
    query.ray.org_y = static_cast<float>(origin.y);
    query.ray.org_z = static_cast<float>(origin.z);
    query.ray.dir_x = static_cast<float>(direction.x);
    query.ray.dir_y = static_cast<float>(direction.y);
    query.ray.dir_z = static_cast<float>(direction.z);
    query.ray.tnear = 0.0f;
    query.ray.tfar = static_cast<float>(range);
    query.ray.time = 0.0f;
    query.ray.mask = 0xFFFFFFFFu;
    query.ray.id = 0;
    query.ray.flags = 0;
    query.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    query.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(this->Scene, &context, &query);
    if (query.hit.geomID == RTC_INVALID_GEOMETRY_ID)
    {
      return false;
    }
    hit.Triangle = static_cast<vtkIdType>(query.hit.primID);
    hit.Distance = query.ray.tfar;
    hit.W1 = query.hit.u;
    hit.W2 = query.hit.v;
    return true;
  }

private:
  RTCDevice Device = nullptr;
  RTCScene Scene = nullptr;
};

class LocatorCaster : public RayCaster
{
public:
  explicit LocatorCaster(vtkPolyData* mesh)
  {
    this->Locator->SetDataSet(mesh);
    this->Locator->BuildLocator();
  }

  bool Cast(
    const glm::dvec3& origin, const glm::dvec3& direction, double range, Hit& hit) const override
  {
    const glm::dvec3 end = origin + range * direction;
    double t, x[3], pcoords[3];
    int subId;
    vtkIdType cellId = -1;
    if (!this->Locator->IntersectWithLine(glm::value_ptr(origin), glm::value_ptr(end), 0.0, t, x,
          pcoords, subId, cellId, this->Cells.Local()) ||
      cellId < 0)
    {
      return false;
    }
    hit.Triangle = cellId;
    hit.Distance = t * range;
    hit.W1 = pcoords[0];
    hit.W2 = pcoords[1];
    return true;
  }

private:
  vtkNew<vtkStaticCellLocator> Locator;
  mutable vtkSMPThreadLocalObject<vtkGenericCell> Cells;
};

// A low-poly triangle ready for rasterization: corners' attributes and the inverse of its
// texture-space edge matrix.
struct LowTriangle
{
  glm::dvec3 P[3], N[3];
  glm::dvec4 T[3];
  glm::dvec2 UV0;
  glm::dmat2 ToBarycentric; // (w1, w2) = ToBarycentric * (uv - UV0)
  glm::dvec2 Min, Max;      // texture-space bounding box
};

// What a texel gathers from its samples.
struct Texel
{
  glm::dvec3 Normal{ 0.0 };
  glm::dvec3 LowNormal{ 0.0 };
  glm::dvec4 LowTangent{ 0.0 };
  double Height = 0.0;
  int Hits = 0;
  int Covered = 0;
  bool Contested = false;
};

// Bytes the bake keeps per texel besides struct Texel: the resolved normal, height,
// coverage and filled flag (Maps), the padding's second filled flag, and the output's
// Normals, Height and Coverage (float); with OutputTangentFrames also FrameNormals and
// FrameTangents (float).
constexpr vtkTypeInt64 MapBytesPerTexel = 24 + 8 + 4 + 1 + 1 + 12 + 4 + 4;
constexpr vtkTypeInt64 FrameBytesPerTexel = 12 + 16;

// Bytes per mesh element in the copies the bake makes: a low-poly point after
// vtkTangentFrames (double point, float normal, UV, 4-component tangent, and its work
// arrays, about twice that), a high-poly point (the float copy in Embree, a double copy
// when non-finite points are repaired, a float normal), a high-poly triangle (its three
// corners, Embree's index triple and its BVH, about 64 bytes a triangle).
constexpr vtkTypeInt64 LowPointBytes = 2 * (24 + 12 + 8 + 16);
constexpr vtkTypeInt64 HighPointBytes = 12 + 24 + 12;
constexpr vtkTypeInt64 HighTriangleBytes = 3 * sizeof(vtkIdType) + 12 + 64;

// The triangles a mesh's polygons and strips make (a polygon of n corners makes n - 2).
vtkTypeInt64 TriangleCount(vtkPolyData* mesh)
{
  vtkTypeInt64 count = 0;
  for (vtkCellArray* cells : { mesh->GetPolys(), mesh->GetStrips() })
  {
    count += std::max<vtkTypeInt64>(0,
      static_cast<vtkTypeInt64>(cells->GetNumberOfConnectivityIds()) -
        2 * static_cast<vtkTypeInt64>(cells->GetNumberOfCells()));
  }
  return count;
}

// The memory vtkNormalMapBaker::RequestData will need for `low` and `high` (see
// vtkNormalMapBaker::GetEstimatedMemory), in double: it cannot overflow.
double EstimateBakeMemory(vtkNormalMapBaker* self, vtkPolyData* low, vtkPolyData* high);

// The steps of vtkNormalMapBaker::RequestData, in order. Each one that can fail reports why
// (on `self`) and returns false or null.

// The settings and inputs a bake needs: a resolution in range, a positive ray distance,
// both meshes, texture coordinates on the low-poly.
bool CheckSettingsAndInputs(vtkNormalMapBaker* self, vtkPolyData* lowInput, vtkPolyData* highInput)
{
  const int w = self->GetResolution()[0];
  const int h = self->GetResolution()[1];
  if (w < 1 || h < 1 || w > MaxResolution || h > MaxResolution)
  {
    vtkErrorWithObjectMacro(self,
      "Resolution " << w << " x " << h << " is out of range: each side must be 1 to "
                    << MaxResolution << " texels.");
    return false;
  }
  const double range = self->GetMaxRayDistance();
  if (!(range > 0.0) || !(range <= MaxRayDistanceLimit))
  {
    vtkErrorWithObjectMacro(self,
      "MaxRayDistance must be positive, finite and at most "
        << MaxRayDistanceLimit << " (rays are single precision); it is " << range << ".");
    return false;
  }
  if (!lowInput || !highInput)
  {
    vtkErrorWithObjectMacro(
      self, "Both the low-poly mesh (port 0) and the high-poly mesh (port 1) are needed.");
    return false;
  }
  for (vtkPolyData* mesh : { lowInput, highInput })
  {
    const std::string why = detailmapping::CheckPolyData(mesh);
    if (!why.empty())
    {
      vtkErrorWithObjectMacro(self,
        "The " << (mesh == lowInput ? "low" : "high") << "-poly mesh is inconsistent: " << why);
      return false;
    }
  }
  vtkDataArray* inputUV = lowInput->GetPointData()->GetTCoords();
  if (!inputUV || inputUV->GetNumberOfComponents() < 2)
  {
    vtkErrorWithObjectMacro(self, "The low-poly mesh has no texture coordinates to bake into.");
    return false;
  }
  return true;
}

// An ErrorEvent's text without the place and the object (what vtkErrorMacro puts before
// it) into the std::string at `clientData`.
void KeepErrorText(vtkObject*, unsigned long, void* clientData, void* callData)
{
  std::string text = callData ? static_cast<const char*>(callData) : "";
  const size_t line = text.find('\n');
  const size_t colon = text.find(": ", line == std::string::npos ? 0 : line);
  if (colon != std::string::npos)
  {
    text.erase(0, colon + 2);
  }
  text.erase(text.find_last_not_of(" \n") + 1);
  *static_cast<std::string*>(clientData) = text;
}

// The low-poly as triangles with point normals and MikkTSpace tangents (computed with
// vtkTangentFrames where missing), or null.
vtkSmartPointer<vtkPolyData> LowPolyWithFrames(
  vtkNormalMapBaker* self, vtkPolyData* lowInput, const std::string& tangentsName)
{
  vtkSmartPointer<vtkPolyData> low;
  vtkDataArray* inputTangents = lowInput->GetPointData()->GetArray(tangentsName.c_str());
  if (!lowInput->GetPointData()->GetNormals() || !inputTangents ||
    inputTangents->GetNumberOfComponents() != 4)
  {
    vtkWarningWithObjectMacro(self,
      "The low-poly mesh has no point normals or no 4-component \""
        << tangentsName << "\" tangents: computing them with vtkTangentFrames.");
    vtkNew<vtkTangentFrames> frames;
    frames->SetInputData(lowInput);
    frames->SetTangentsArrayName(tangentsName.c_str());
    // Its error (out of memory, ...) becomes the baker's, the filter that users watch.
    std::string why = "no reason given.";
    vtkNew<vtkCallbackCommand> keep;
    keep->SetClientData(&why);
    keep->SetCallback(KeepErrorText);
    frames->AddObserver(vtkCommand::ErrorEvent, keep);
    if (!frames->GetExecutive()->Update())
    {
      vtkErrorWithObjectMacro(self, "vtkTangentFrames failed on the low-poly mesh: " << why);
      return nullptr;
    }
    low = frames->GetOutput();
  }
  else
  {
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputData(lowInput);
    triangles->PassVertsOff();
    triangles->PassLinesOff();
    triangles->Update();
    low = triangles->GetOutput();
  }
  if (!low->GetPointData()->GetTCoords() || !low->GetPointData()->GetNormals() ||
    !low->GetPointData()->GetArray(tangentsName.c_str()) || low->GetNumberOfPolys() == 0)
  {
    vtkErrorWithObjectMacro(self,
      "The low-poly mesh has no triangles with texture coordinates, normals and "
      "tangents to bake into.");
    return nullptr;
  }
  return low;
}

// `high` (all triangles) with the triangles dropped that use a point whose coordinates are
// not finite or beyond MaxCoordinate or whose normal is not finite, and those points moved
// onto a sound one so that the bounds stay in range; `high` itself when there are none.
// `dropped` counts the triangles dropped.
vtkSmartPointer<vtkPolyData> DropNonFiniteTriangles(vtkPolyData* high, vtkIdType& dropped)
{
  const vtkIdType n = high->GetNumberOfPoints();
  vtkDataArray* normals = high->GetPointData()->GetNormals();
  std::vector<char> bad(static_cast<size_t>(n), 0);
  vtkIdType numberOfBad = 0;
  vtkIdType finitePoint = -1;
  for (vtkIdType p = 0; p < n; ++p)
  {
    double x[3], m[3] = { 0.0, 0.0, 0.0 };
    high->GetPoint(p, x);
    if (normals)
    {
      normals->GetTuple(p, m);
    }
    bool finite = InRange(glm::dvec3(x[0], x[1], x[2]));
    for (int c = 0; c < 3; ++c)
    {
      finite = finite && std::isfinite(m[c]);
    }
    bad[p] = !finite;
    numberOfBad += !finite;
    finitePoint = finitePoint < 0 && finite ? p : finitePoint;
  }
  if (numberOfBad == 0)
  {
    return high;
  }
  vtkNew<vtkPoints> points;
  points->DeepCopy(high->GetPoints());
  double fill[3] = { 0.0, 0.0, 0.0 };
  if (finitePoint >= 0)
  {
    high->GetPoint(finitePoint, fill);
  }
  vtkNew<vtkCellArray> polys;
  vtkCellArray* input = high->GetPolys();
  vtkIdType npts;
  const vtkIdType* ids;
  for (input->InitTraversal(); input->GetNextCell(npts, ids);)
  {
    const bool keep = !std::any_of(ids, ids + npts, [&](vtkIdType id) { return bad[id]; });
    if (keep)
    {
      polys->InsertNextCell(npts, ids);
    }
    dropped += !keep;
  }
  for (vtkIdType p = 0; p < n; ++p)
  {
    if (bad[p])
    {
      points->SetPoint(p, fill);
    }
  }
  auto repaired = vtkSmartPointer<vtkPolyData>::New();
  repaired->SetPoints(points);
  repaired->SetPolys(polys);
  repaired->GetPointData()->ShallowCopy(high->GetPointData());
  if (normals)
  {
    // The dropped points' normals are never read; they are made finite all the same.
    auto fixedNormals = vtk::TakeSmartPointer(normals->NewInstance());
    fixedNormals->DeepCopy(normals);
    for (vtkIdType p = 0; p < n; ++p)
    {
      if (bad[p])
      {
        fixedNormals->SetTuple3(p, 0.0, 0.0, 1.0);
      }
    }
    repaired->GetPointData()->SetNormals(fixedNormals);
  }
  return repaired;
}

// The high-poly as triangles with point normals (computed where missing), or null. A mesh
// of triangles is used as it is: copying a million of them costs more than casting a
// million rays.
vtkSmartPointer<vtkPolyData> HighPolyWithNormals(
  vtkNormalMapBaker* self, vtkPolyData* highInput, vtkIdType& dropped)
{
  vtkSmartPointer<vtkPolyData> high = highInput;
  if (highInput->GetNumberOfStrips() > 0 || highInput->GetNumberOfVerts() > 0 ||
    highInput->GetNumberOfLines() > 0 || highInput->GetPolys()->IsHomogeneous() != 3)
  {
    vtkNew<vtkTriangleFilter> highTriangles;
    highTriangles->SetInputData(highInput);
    highTriangles->PassVertsOff();
    highTriangles->PassLinesOff();
    highTriangles->Update();
    high = highTriangles->GetOutput();
  }
  high = DropNonFiniteTriangles(high, dropped);
  if (high->GetNumberOfPolys() == 0)
  {
    vtkErrorWithObjectMacro(self, "The high-poly mesh has no triangles to cast rays at.");
    return nullptr;
  }
  if (!high->GetPointData()->GetNormals())
  {
    vtkWarningWithObjectMacro(
      self, "The high-poly mesh has no point normals: computing smooth ones.");
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputData(high);
    normals->SplittingOff();
    normals->ComputePointNormalsOn();
    normals->Update();
    high = normals->GetOutput();
  }
  return high;
}

// The three point ids of every triangle of `mesh` (all its cells are triangles).
std::vector<vtkIdType> TriangleCorners(vtkPolyData* mesh)
{
  std::vector<vtkIdType> corners(3 * static_cast<size_t>(mesh->GetNumberOfPolys()));
  vtkIdType cell = 0, npts;
  const vtkIdType* ids;
  vtkCellArray* polys = mesh->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids); ++cell)
  {
    std::copy(ids, ids + 3, corners.begin() + 3 * cell);
  }
  return corners;
}

// The ray caster of the RayEngine setting on the high-poly triangles, or null.
std::unique_ptr<RayCaster> MakeRayCaster(vtkNormalMapBaker* self, vtkPolyData* high)
{
  if (self->GetRayEngine() != vtkNormalMapBaker::EMBREE)
  {
    return std::make_unique<LocatorCaster>(high);
  }
  std::string error;
  auto embree = std::make_unique<EmbreeCaster>(high, error);
  if (!error.empty())
  {
    vtkErrorWithObjectMacro(self, << error);
    return nullptr;
  }
  return embree;
}

// The low-poly triangles that cover texels of a map of h rows, and for each row of texels
// the triangles whose texture-space box touches it.
struct BinnedTriangles
{
  std::vector<LowTriangle> Triangles;
  std::vector<std::vector<int>> Rows;
  vtkIdType NonFinite = 0; // skipped: non-finite points, normals or tangents, far points
};

BinnedTriangles BinLowTriangles(vtkPolyData* low, const std::string& tangentsName, int h)
{
  const TupleReader points(low->GetPoints()->GetData());
  const TupleReader uvs(low->GetPointData()->GetTCoords());
  const TupleReader normals(low->GetPointData()->GetNormals());
  const TupleReader tangents(low->GetPointData()->GetArray(tangentsName.c_str()));
  BinnedTriangles binned;
  binned.Rows.resize(h);
  vtkIdType npts;
  const vtkIdType* ids;
  vtkCellArray* polys = low->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
  {
    LowTriangle t;
    glm::dvec2 uv[3];
    bool finite = true;
    bool geometryFinite = true;
    for (int c = 0; c < 3; ++c)
    {
      t.P[c] = points.Vec3(ids[c]);
      t.N[c] = normals.Vec3(ids[c]);
      t.T[c] = tangents.Vec4(ids[c]);
      uv[c] = uvs.Vec2(ids[c]);
      finite = finite && std::isfinite(uv[c].x) && std::isfinite(uv[c].y);
      geometryFinite = geometryFinite && InRange(t.P[c]) &&
        std::isfinite(
          glm::dot(t.P[c], t.P[c]) + glm::dot(t.N[c], t.N[c]) + glm::dot(t.T[c], t.T[c]));
    }
    if (!geometryFinite)
    {
      ++binned.NonFinite;
      continue; // skipped: no ray can start from it
    }
    const glm::dmat2 edges(uv[1] - uv[0], uv[2] - uv[0]);
    const double det = glm::determinant(edges);
    if (!finite || !(std::abs(det) > MinUVDeterminant))
    {
      continue; // no texels: zero texture area
    }
    t.UV0 = uv[0];
    t.ToBarycentric = glm::inverse(edges);
    t.Min = glm::min(uv[0], glm::min(uv[1], uv[2]));
    t.Max = glm::max(uv[0], glm::max(uv[1], uv[2]));
    const int j0 = std::max(0, static_cast<int>(std::floor(t.Min.y * h)));
    const int j1 = std::min(h - 1, static_cast<int>(std::floor(t.Max.y * h)));
    if (j0 > j1 || t.Max.x < 0.0 || t.Min.x > 1.0)
    {
      continue; // outside the map
    }
    binned.Triangles.push_back(t);
    for (int j = j0; j <= j1; ++j)
    {
      binned.Rows[j].push_back(static_cast<int>(binned.Triangles.size() - 1));
    }
  }
  return binned;
}

// Rasterizes the low-poly in texture space and casts the rays, a row of texels at a time.
struct RowBaker
{
  // The triangle (and its barycentric weights) that a sample of a row falls in.
  struct Claim
  {
    int Triangle = -1;
    double W1 = 0.0, W2 = 0.0;
    bool Strict = false;
  };

  const BinnedTriangles& Binned;
  const RayCaster& Caster;
  const std::vector<vtkIdType>& HighCorners;
  TupleReader HighNormals;
  int W, H, K; // map size, samples per texel each way
  double Range, Start;
  bool TangentSpace;
  std::vector<Texel>& Texels;
  std::atomic<vtkIdType> Rays{ 0 };

  // Gives each of the K x K samples of the texels of row j to the last triangle that
  // covers it; marks texels that two triangles cover strictly inside.
  void ClaimSamples(vtkIdType j, std::vector<Claim>& claims, Texel* rowTexels) const
  {
    const int w = this->W, h = this->H, k = this->K;
    for (int index : this->Binned.Rows[j])
    {
      const LowTriangle& t = this->Binned.Triangles[index];
      const int i0 = std::max(0, static_cast<int>(std::floor(t.Min.x * w)));
      const int i1 = std::min(w - 1, static_cast<int>(std::floor(t.Max.x * w)));
      for (int i = i0; i <= i1; ++i)
      {
        for (int b = 0; b < k; ++b)
        {
          for (int a = 0; a < k; ++a)
          {
            const glm::dvec2 uv((i + (a + 0.5) / k) / w, (j + (b + 0.5) / k) / h);
            const glm::dvec2 bary = t.ToBarycentric * (uv - t.UV0);
            const double w0 = 1.0 - bary.x - bary.y;
            if (bary.x < -InsideTolerance || bary.y < -InsideTolerance || w0 < -InsideTolerance)
            {
              continue;
            }
            Claim& claim = claims[(static_cast<size_t>(i) * k + b) * k + a];
            const bool strict =
              bary.x > StrictInsideMargin && bary.y > StrictInsideMargin && w0 > StrictInsideMargin;
            if (claim.Triangle >= 0 && claim.Strict && strict)
            {
              rowTexels[i].Contested = true;
            }
            claim.Triangle = index;
            claim.W1 = bary.x;
            claim.W2 = bary.y;
            claim.Strict = strict;
          }
        }
      }
    }
  }

  // Casts both ways along the low-poly normal at every claimed sample of the row and
  // gathers the nearest hits into the row's texels. Returns the rays cast.
  vtkIdType CastSamples(const std::vector<Claim>& claims, Texel* rowTexels) const
  {
    const int k = this->K;
    vtkIdType rays = 0;
    for (int i = 0; i < this->W; ++i)
    {
      Texel& texel = rowTexels[i];
      for (int s = 0; s < k * k; ++s)
      {
        const Claim& claim = claims[static_cast<size_t>(i) * k * k + s];
        if (claim.Triangle < 0)
        {
          continue;
        }
        const LowTriangle& t = this->Binned.Triangles[claim.Triangle];
        const double w0 = 1.0 - claim.W1 - claim.W2;
        const glm::dvec3 p = w0 * t.P[0] + claim.W1 * t.P[1] + claim.W2 * t.P[2];
        const glm::dvec3 n = w0 * t.N[0] + claim.W1 * t.N[1] + claim.W2 * t.N[2];
        const glm::dvec4 tangent = w0 * t.T[0] + claim.W1 * t.T[1] + claim.W2 * t.T[2];
        if (!(glm::dot(n, n) > 0.0))
        {
          continue;
        }
        // The MikkTSpace frame of the interpolated, unnormalized vN and vT: the exact inverse
        // of the renderer's decoding (detailmapping::MikkTSpaceFrame).
        const detailmapping::MikkTSpaceFrame<double> frame(n, tangent);
        const glm::dvec3 rayDirection = glm::normalize(n);
        const double w = tangent.w < 0.0 ? -1.0 : 1.0;
        ++texel.Covered;
        texel.LowNormal += n;
        texel.LowTangent += glm::dvec4(frame.Tangent, w);
        // Each ray starts a hair behind the sample, so that a high-poly surface through
        // the sample itself is found (at distance 0) by both.
        const double start = this->Start, range = this->Range;
        Hit out, in;
        const bool outward =
          this->Caster.Cast(p - start * rayDirection, rayDirection, range + start, out);
        const bool inward =
          this->Caster.Cast(p + start * rayDirection, -rayDirection, range + start, in);
        rays += 2;
        if (!outward && !inward)
        {
          continue;
        }
        out.Distance -= start;
        in.Distance -= start;
        const bool useOut = outward && (!inward || out.Distance <= in.Distance);
        const Hit& hit = useOut ? out : in;
        const vtkIdType* corner = this->HighCorners.data() + 3 * hit.Triangle;
        const glm::dvec3 highNormal = NormalizeOr(
          (1.0 - hit.W1 - hit.W2) * this->HighNormals.Vec3(corner[0]) +
            hit.W1 * this->HighNormals.Vec3(corner[1]) + hit.W2 * this->HighNormals.Vec3(corner[2]),
          rayDirection);
        texel.Normal += this->TangentSpace ? frame.Encode(highNormal) : highNormal;
        texel.Height += useOut ? hit.Distance : -hit.Distance;
        ++texel.Hits;
      }
    }
    return rays;
  }

  // The rows rowBegin .. rowEnd - 1 (one thread's share).
  void operator()(vtkIdType rowBegin, vtkIdType rowEnd)
  {
    std::vector<Claim> claims(static_cast<size_t>(this->W) * this->K * this->K);
    vtkIdType rowRays = 0;
    for (vtkIdType j = rowBegin; j < rowEnd; ++j)
    {
      std::fill(claims.begin(), claims.end(), Claim());
      Texel* rowTexels = this->Texels.data() + static_cast<size_t>(j) * this->W;
      this->ClaimSamples(j, claims, rowTexels);
      rowRays += this->CastSamples(claims, rowTexels);
    }
    this->Rays += rowRays;
  }
};

double EstimateBakeMemory(vtkNormalMapBaker* self, vtkPolyData* low, vtkPolyData* high)
{
  const double texels = static_cast<double>(self->GetResolution()[0]) * self->GetResolution()[1];
  const double k = self->GetSamplesPerTexel();
  const double perTexel =
    sizeof(Texel) + MapBytesPerTexel + (self->GetOutputTangentFrames() ? FrameBytesPerTexel : 0);
  const double claims = static_cast<double>(vtkSMPTools::GetEstimatedNumberOfThreads()) *
    self->GetResolution()[0] * k * k * sizeof(RowBaker::Claim);
  const double lowTriangles = static_cast<double>(TriangleCount(low));
  const double lowBytes = lowTriangles * (sizeof(LowTriangle) + sizeof(int)) +
    static_cast<double>(low->GetNumberOfPoints()) * LowPointBytes;
  const double highBytes = static_cast<double>(TriangleCount(high)) * HighTriangleBytes +
    static_cast<double>(high->GetNumberOfPoints()) * HighPointBytes;
  return texels * perTexel + claims + lowBytes + highBytes;
}

// Bakes all rows with vtkSMPTools, in blocks with progress and abort checks between them.
// False when aborted.
bool BakeRowsInBlocks(vtkNormalMapBaker* self, RowBaker& baker)
{
  const vtkIdType h = baker.H;
  const vtkIdType block = std::max<vtkIdType>(h / BakeProgressSteps + 1, MinimumRowsPerBlock);
  for (vtkIdType begin = 0; begin < h; begin += block)
  {
    const vtkIdType end = std::min<vtkIdType>(h, begin + block);
    detailmapping::For(begin, end, 1, baker);
    self->UpdateProgress(BakeProgressShare * end / h);
    if (self->GetAbortExecute())
    {
      return false;
    }
  }
  return true;
}

// The maps, one value per texel, and which texels hold a bake.
struct Maps
{
  std::vector<glm::dvec3> Normals;
  std::vector<double> Heights;
  std::vector<float> Coverage;
  std::vector<char> Filled;
  vtkIdType Contested = 0;
  vtkIdType Covered = 0;
};

// The texels' mean normals and heights; texels without hits keep (0, 0, 1) (tangent space)
// or the low-poly normal (object space), height 0 and coverage 0.
Maps ResolveTexels(const std::vector<Texel>& texels, int k, bool tangentSpace)
{
  const size_t count = texels.size();
  Maps maps;
  maps.Normals.assign(count, glm::dvec3(0.0, 0.0, 1.0));
  maps.Heights.assign(count, 0.0);
  maps.Coverage.assign(count, 0.0f);
  maps.Filled.assign(count, 0);
  for (size_t t = 0; t < count; ++t)
  {
    const Texel& texel = texels[t];
    maps.Contested += texel.Contested ? 1 : 0;
    if (texel.Hits > 0)
    {
      maps.Normals[t] = NormalizeOr(texel.Normal, maps.Normals[t]);
      maps.Heights[t] = texel.Height / texel.Hits;
      maps.Coverage[t] = static_cast<float>(texel.Hits) / (k * k);
      maps.Filled[t] = 1;
      ++maps.Covered;
    }
    else if (!tangentSpace && texel.Covered > 0)
    {
      maps.Normals[t] = NormalizeOr(texel.LowNormal, maps.Normals[t]);
    }
  }
  return maps;
}

// Padding: `rings` times, every texel without a bake next to one with a bake takes the mean
// of its filled neighbours, so that filtering and mipmaps don't bleed background into seams.
void PadMaps(Maps& maps, int w, int h, int rings)
{
  std::vector<char>& filled = maps.Filled;
  for (int ring = 0; ring < rings; ++ring)
  {
    std::vector<char> next = filled;
    detailmapping::For(0, h,
      [&](vtkIdType rowBegin, vtkIdType rowEnd)
      {
        for (vtkIdType j = rowBegin; j < rowEnd; ++j)
        {
          for (int i = 0; i < w; ++i)
          {
            const size_t t = static_cast<size_t>(j) * w + i;
            if (filled[t])
            {
              continue;
            }
            glm::dvec3 sum(0.0);
            double heightSum = 0.0;
            int n = 0;
            for (int dj = -1; dj <= 1; ++dj)
            {
              for (int di = -1; di <= 1; ++di)
              {
                const int x = i + di, y = static_cast<int>(j) + dj;
                const size_t u = static_cast<size_t>(y) * w + x;
                if ((di || dj) && x >= 0 && x < w && y >= 0 && y < h && filled[u])
                {
                  sum += maps.Normals[u];
                  heightSum += maps.Heights[u];
                  ++n;
                }
              }
            }
            if (n > 0)
            {
              maps.Normals[t] = NormalizeOr(sum, maps.Normals[t]);
              maps.Heights[t] = heightSum / n;
              next[t] = 1;
            }
          }
        }
      });
    filled.swap(next);
  }
}

// The output image: a w x h map of texel centres with "Normals" (active scalars), "Height"
// and "Coverage".
void WriteMaps(const Maps& maps, int w, int h, vtkImageData* output)
{
  const size_t count = maps.Normals.size();
  output->SetExtent(0, w - 1, 0, h - 1, 0, 0);
  output->SetSpacing(1.0 / w, 1.0 / h, 1.0);
  output->SetOrigin(0.5 / w, 0.5 / h, 0.0);
  vtkNew<vtkFloatArray> normalArray, heightArray, coverageArray;
  normalArray->SetName("Normals");
  normalArray->SetNumberOfComponents(3);
  normalArray->SetNumberOfTuples(static_cast<vtkIdType>(count));
  heightArray->SetName("Height");
  heightArray->SetNumberOfTuples(static_cast<vtkIdType>(count));
  coverageArray->SetName("Coverage");
  coverageArray->SetNumberOfTuples(static_cast<vtkIdType>(count));
  for (size_t t = 0; t < count; ++t)
  {
    const vtkIdType id = static_cast<vtkIdType>(t);
    const glm::dvec3& n = maps.Normals[t];
    normalArray->SetTypedTuple(id,
      std::array<float, 3>{
        static_cast<float>(n.x), static_cast<float>(n.y), static_cast<float>(n.z) }
        .data());
    heightArray->SetValue(id, static_cast<float>(maps.Heights[t]));
    coverageArray->SetValue(id, maps.Coverage[t]);
  }
  output->GetPointData()->SetScalars(normalArray);
  output->GetPointData()->AddArray(heightArray);
  output->GetPointData()->AddArray(coverageArray);
}

// OutputTangentFrames: the mean over each texel's samples of the interpolated, unnormalized
// low-poly vN ("FrameNormals") and vT with w ("FrameTangents"), what
// detailmapping::MikkTSpaceFrame decodes the texel with.
void WriteFrames(const std::vector<Texel>& texels, vtkImageData* output)
{
  const size_t count = texels.size();
  vtkNew<vtkFloatArray> frameNormals, frameTangents;
  frameNormals->SetName("FrameNormals");
  frameNormals->SetNumberOfComponents(3);
  frameNormals->SetNumberOfTuples(static_cast<vtkIdType>(count));
  frameTangents->SetName("FrameTangents");
  frameTangents->SetNumberOfComponents(4);
  frameTangents->SetNumberOfTuples(static_cast<vtkIdType>(count));
  for (size_t t = 0; t < count; ++t)
  {
    const Texel& texel = texels[t];
    const double n = std::max(1, texel.Covered);
    const vtkIdType id = static_cast<vtkIdType>(t);
    for (int c = 0; c < 3; ++c)
    {
      frameNormals->SetComponent(id, c, texel.LowNormal[c] / n);
    }
    for (int c = 0; c < 4; ++c)
    {
      frameTangents->SetComponent(id, c, texel.LowTangent[c] / n);
    }
  }
  output->GetPointData()->AddArray(frameNormals);
  output->GetPointData()->AddArray(frameTangents);
}
}

//------------------------------------------------------------------------------
vtkNormalMapBaker::vtkNormalMapBaker()
{
  this->SetNumberOfInputPorts(2);
  this->SetTangentsArrayName("MikkTSpaceTangents");
  this->MaximumMemory = detailmapping::PhysicalMemory();
}

//------------------------------------------------------------------------------
vtkNormalMapBaker::~vtkNormalMapBaker()
{
  this->SetTangentsArrayName(nullptr);
}

//------------------------------------------------------------------------------
int vtkNormalMapBaker::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkNormalMapBaker::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const bool valid = this->Resolution[0] >= 1 && this->Resolution[1] >= 1 &&
    this->Resolution[0] <= MaxResolution && this->Resolution[1] <= MaxResolution;
  int extent[6] = { 0, valid ? this->Resolution[0] - 1 : -1, 0,
    valid ? this->Resolution[1] - 1 : -1, 0, 0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  const double spacing[3] = { 1.0 / std::max(1, this->Resolution[0]),
    1.0 / std::max(1, this->Resolution[1]), 1.0 };
  const double origin[3] = { 0.5 * spacing[0], 0.5 * spacing[1], 0.0 };
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 3);
  // Any piece of the maps can be asked for: RequestData crops the whole bake to it.
  outInfo->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkNormalMapBaker::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Both meshes whole, whatever piece of the maps is asked for: a texel's ray can meet the
  // high-poly anywhere, and any low-poly triangle can cover the piece's texels.
  detailmapping::RequestWhole(inputVector[0]);
  detailmapping::RequestWhole(inputVector[1]);
  return 1;
}

//------------------------------------------------------------------------------
int vtkNormalMapBaker::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
try
{
  vtkPolyData* lowInput = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* highInput = vtkPolyData::GetData(inputVector[1]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  output->Initialize();
  this->NumberOfRays = this->NumberOfContestedTexels = this->NumberOfCoveredTexels = 0;
  this->EstimatedMemory = 0;
  if (!CheckSettingsAndInputs(this, lowInput, highInput))
  {
    return 0;
  }
  const double estimate = EstimateBakeMemory(this, lowInput, highInput);
  this->EstimatedMemory = static_cast<vtkTypeInt64>(std::min(estimate, 9e18));
  if (estimate > static_cast<double>(this->MaximumMemory))
  {
    vtkErrorMacro("The bake needs an estimated "
      << this->EstimatedMemory << " bytes (" << this->EstimatedMemory / (1 << 20)
      << " MiB), above MaximumMemory (" << this->MaximumMemory
      << "): lower the Resolution or the "
         "SamplesPerTexel, or raise MaximumMemory.");
    return 0;
  }
  const int baked = this->Bake(lowInput, highInput, output);
  if (baked)
  {
    detailmapping::CropToRequest(outputVector);
  }
  return baked;
}
catch (const std::bad_alloc&)
{
  return detailmapping::ReportOutOfMemory(this, outputVector);
}

//------------------------------------------------------------------------------
int vtkNormalMapBaker::Bake(vtkPolyData* lowInput, vtkPolyData* highInput, vtkImageData* output)
{
  const int w = this->Resolution[0];
  const int h = this->Resolution[1];

  const std::string tangentsName = this->TangentsArrayName ? this->TangentsArrayName : "";
  vtkSmartPointer<vtkPolyData> low = LowPolyWithFrames(this, lowInput, tangentsName);
  if (!low)
  {
    return 0;
  }
  vtkIdType droppedHigh = 0;
  vtkSmartPointer<vtkPolyData> high = HighPolyWithNormals(this, highInput, droppedHigh);
  if (!high)
  {
    return 0;
  }
  const std::vector<vtkIdType> highCorners = TriangleCorners(high);
  const std::unique_ptr<RayCaster> caster = MakeRayCaster(this, high);
  if (!caster)
  {
    return 0;
  }
  const BinnedTriangles binned = BinLowTriangles(low, tangentsName, h);
  if (binned.NonFinite + droppedHigh > 0)
  {
    vtkWarningMacro("Skipped " << binned.NonFinite << " low-poly and " << droppedHigh
                               << " high-poly triangle(s) with NaN or infinite points, normals "
                                  "or tangents, or points beyond "
                               << MaxCoordinate << ".");
  }

  std::vector<Texel> texels(static_cast<size_t>(w) * h);
  RowBaker baker{ binned, *caster, highCorners, TupleReader(high->GetPointData()->GetNormals()), w,
    h, this->SamplesPerTexel, this->MaxRayDistance,
    RayStartOffset * std::max(high->GetLength(), this->MaxRayDistance),
    this->NormalSpace == TANGENT_SPACE, texels };
  if (!BakeRowsInBlocks(this, baker))
  {
    output->Initialize();
    return this->AbortExecute ? 1 : 0;
  }
  this->NumberOfRays = baker.Rays;

  Maps maps = ResolveTexels(texels, this->SamplesPerTexel, this->NormalSpace == TANGENT_SPACE);
  this->NumberOfContestedTexels = maps.Contested;
  this->NumberOfCoveredTexels = maps.Covered;
  PadMaps(maps, w, h, this->Padding);
  WriteMaps(maps, w, h, output);
  if (this->OutputTangentFrames)
  {
    WriteFrames(texels, output);
  }

  if (this->NumberOfContestedTexels > 0)
  {
    vtkWarningMacro(
      << this->NumberOfContestedTexels
      << " texel(s) are covered by more than one low-poly triangle (overlapping UVs); "
         "each holds the bake of the last triangle.");
  }
  if (this->NumberOfCoveredTexels == 0)
  {
    vtkWarningMacro("No ray met the high-poly mesh within MaxRayDistance ("
      << this->MaxRayDistance << "): Coverage is empty.");
  }
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkNormalMapBaker::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Resolution: " << this->Resolution[0] << " x " << this->Resolution[1] << "\n";
  os << indent << "NormalSpace: " << (this->NormalSpace == TANGENT_SPACE ? "tangent" : "object")
     << "\n";
  os << indent << "MaxRayDistance: " << this->MaxRayDistance << "\n";
  os << indent << "SamplesPerTexel: " << this->SamplesPerTexel << "\n";
  os << indent << "Padding: " << this->Padding << "\n";
  os << indent << "RayEngine: " << (this->RayEngine == EMBREE ? "Embree" : "vtkStaticCellLocator")
     << "\n";
  os << indent << "OutputTangentFrames: " << this->OutputTangentFrames << "\n";
  os << indent << "TangentsArrayName: " << (this->TangentsArrayName ? this->TangentsArrayName : "")
     << "\n";
  os << indent << "MaximumMemory: " << this->MaximumMemory << "\n";
  os << indent << "EstimatedMemory: " << this->EstimatedMemory << "\n";
  os << indent << "NumberOfRays: " << this->NumberOfRays << "\n";
  os << indent << "NumberOfContestedTexels: " << this->NumberOfContestedTexels << "\n";
  os << indent << "NumberOfCoveredTexels: " << this->NumberOfCoveredTexels << "\n";
}
