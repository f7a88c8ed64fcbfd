// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkNormalMapBaker.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkGenericCell.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"
#include "vtkStaticCellLocator.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTangentFrames.h"
#include "vtkTriangleFilter.h"

#include "DetailMappingTangentSpace.h"

#include <embree3/rtcore.h>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkNormalMapBaker);

namespace
{
constexpr int MaxResolution = 16384;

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

glm::dvec3 PointVector(vtkDataArray* array, vtkIdType id)
{
  double v[3];
  array->GetTuple(id, v);
  return glm::dvec3(v[0], v[1], v[2]);
}
}

//------------------------------------------------------------------------------
vtkNormalMapBaker::vtkNormalMapBaker()
{
  this->SetNumberOfInputPorts(2);
  this->SetTangentsArrayName("MikkTSpaceTangents");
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
  return 1;
}

//------------------------------------------------------------------------------
int vtkNormalMapBaker::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* lowInput = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* highInput = vtkPolyData::GetData(inputVector[1]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  output->Initialize();
  this->NumberOfRays = this->NumberOfContestedTexels = this->NumberOfCoveredTexels = 0;

  const int w = this->Resolution[0];
  const int h = this->Resolution[1];
  if (w < 1 || h < 1 || w > MaxResolution || h > MaxResolution)
  {
    vtkErrorMacro("Resolution " << w << " x " << h << " is out of range: each side must be 1 to "
                                << MaxResolution << " texels.");
    return 1;
  }
  if (!(this->MaxRayDistance > 0.0) || !std::isfinite(this->MaxRayDistance))
  {
    vtkErrorMacro(
      "MaxRayDistance must be positive and finite; it is " << this->MaxRayDistance << ".");
    return 1;
  }
  if (!lowInput || !highInput)
  {
    vtkErrorMacro("Both the low-poly mesh (port 0) and the high-poly mesh (port 1) are needed.");
    return 1;
  }
  vtkDataArray* inputUV = lowInput->GetPointData()->GetTCoords();
  if (!inputUV || inputUV->GetNumberOfComponents() < 2)
  {
    vtkErrorMacro("The low-poly mesh has no texture coordinates to bake into.");
    return 1;
  }

  // The low-poly as triangles with normals and MikkTSpace tangents.
  vtkSmartPointer<vtkPolyData> low;
  const std::string tangentsName = this->TangentsArrayName ? this->TangentsArrayName : "";
  vtkDataArray* inputTangents = lowInput->GetPointData()->GetArray(tangentsName.c_str());
  if (!lowInput->GetPointData()->GetNormals() || !inputTangents ||
    inputTangents->GetNumberOfComponents() != 4)
  {
    vtkWarningMacro("The low-poly mesh has no point normals or no 4-component \""
      << tangentsName << "\" tangents: computing them with vtkTangentFrames.");
    vtkNew<vtkTangentFrames> frames;
    frames->SetInputData(lowInput);
    frames->SetTangentsArrayName(tangentsName.c_str());
    frames->Update();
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
  vtkDataArray* lowUV = low->GetPointData()->GetTCoords();
  vtkDataArray* lowNormals = low->GetPointData()->GetNormals();
  vtkDataArray* lowTangents = low->GetPointData()->GetArray(tangentsName.c_str());
  if (!lowUV || !lowNormals || !lowTangents || low->GetNumberOfPolys() == 0)
  {
    vtkErrorMacro("The low-poly mesh has no triangles with texture coordinates, normals and "
                  "tangents to bake into.");
    return 1;
  }

  // The high-poly as triangles with point normals (a mesh of triangles is used as it is:
  // copying a million of them costs more than casting a million rays).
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
  if (high->GetNumberOfPolys() == 0)
  {
    vtkErrorMacro("The high-poly mesh has no triangles to cast rays at.");
    return 1;
  }
  if (!high->GetPointData()->GetNormals())
  {
    vtkWarningMacro("The high-poly mesh has no point normals: computing smooth ones.");
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputData(high);
    normals->SplittingOff();
    normals->ComputePointNormalsOn();
    normals->Update();
    high = normals->GetOutput();
  }
  vtkDataArray* highNormals = high->GetPointData()->GetNormals();
  std::vector<vtkIdType> highCorners(3 * static_cast<size_t>(high->GetNumberOfPolys()));
  {
    vtkIdType cell = 0, npts;
    const vtkIdType* ids;
    vtkCellArray* polys = high->GetPolys();
    for (polys->InitTraversal(); polys->GetNextCell(npts, ids); ++cell)
    {
      std::copy(ids, ids + 3, highCorners.begin() + 3 * cell);
    }
  }

  std::unique_ptr<RayCaster> caster;
  if (this->RayEngine == EMBREE)
  {
    std::string error;
    auto embree = std::make_unique<EmbreeCaster>(high, error);
    if (!error.empty())
    {
      vtkErrorMacro(<< error);
      return 1;
    }
    caster = std::move(embree);
  }
  else
  {
    caster = std::make_unique<LocatorCaster>(high);
  }

  // Low-poly triangles, binned by the texel rows their texture-space box touches.
  std::vector<LowTriangle> triangles;
  std::vector<std::vector<int>> rows(h);
  {
    vtkIdType npts;
    const vtkIdType* ids;
    vtkCellArray* polys = low->GetPolys();
    for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
    {
      LowTriangle t;
      glm::dvec2 uv[3];
      bool finite = true;
      for (int c = 0; c < 3; ++c)
      {
        t.P[c] =
          glm::dvec3(low->GetPoint(ids[c])[0], low->GetPoint(ids[c])[1], low->GetPoint(ids[c])[2]);
        t.N[c] = PointVector(lowNormals, ids[c]);
        double tangent[4];
        lowTangents->GetTuple(ids[c], tangent);
        t.T[c] = glm::dvec4(tangent[0], tangent[1], tangent[2], tangent[3]);
        uv[c] = glm::dvec2(lowUV->GetComponent(ids[c], 0), lowUV->GetComponent(ids[c], 1));
        finite = finite && std::isfinite(uv[c].x) && std::isfinite(uv[c].y);
      }
      const glm::dmat2 edges(uv[1] - uv[0], uv[2] - uv[0]);
      const double det = glm::determinant(edges);
      if (!finite || !(std::abs(det) > 1e-300))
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
      triangles.push_back(t);
      for (int j = j0; j <= j1; ++j)
      {
        rows[j].push_back(static_cast<int>(triangles.size() - 1));
      }
    }
  }

  // Rasterize and cast, a row of texels at a time.
  const int k = this->SamplesPerTexel;
  const double range = this->MaxRayDistance;
  const double start = 1e-7 * std::max(high->GetLength(), range);
  const bool tangentSpace = this->NormalSpace == TANGENT_SPACE;
  std::vector<Texel> texels(static_cast<size_t>(w) * h);
  std::atomic<vtkIdType> rays(0);
  auto bakeRows = [&](vtkIdType rowBegin, vtkIdType rowEnd)
  {
    struct Claim
    {
      int Triangle = -1;
      double W1 = 0.0, W2 = 0.0;
      bool Strict = false;
    };
    std::vector<Claim> claims(static_cast<size_t>(w) * k * k);
    vtkIdType rowRays = 0;
    for (vtkIdType j = rowBegin; j < rowEnd; ++j)
    {
      std::fill(claims.begin(), claims.end(), Claim());
      Texel* rowTexels = texels.data() + static_cast<size_t>(j) * w;
      for (int index : rows[j])
      {
        const LowTriangle& t = triangles[index];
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
              const double eps = 1e-12;
              if (bary.x < -eps || bary.y < -eps || w0 < -eps)
              {
                continue;
              }
              Claim& claim = claims[(static_cast<size_t>(i) * k + b) * k + a];
              const bool strict = bary.x > 1e-6 && bary.y > 1e-6 && w0 > 1e-6;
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
      for (int i = 0; i < w; ++i)
      {
        Texel& texel = rowTexels[i];
        for (int s = 0; s < k * k; ++s)
        {
          const Claim& claim = claims[static_cast<size_t>(i) * k * k + s];
          if (claim.Triangle < 0)
          {
            continue;
          }
          const LowTriangle& t = triangles[claim.Triangle];
          const double w0 = 1.0 - claim.W1 - claim.W2;
          const glm::dvec3 p = w0 * t.P[0] + claim.W1 * t.P[1] + claim.W2 * t.P[2];
          const glm::dvec3 n = w0 * t.N[0] + claim.W1 * t.N[1] + claim.W2 * t.N[2];
          const glm::dvec4 tangent = w0 * t.T[0] + claim.W1 * t.T[1] + claim.W2 * t.T[2];
          if (!(glm::dot(n, n) > 0.0))
          {
            continue;
          }
          const detailmapping::Frame<double> frame = detailmapping::OrthonormalFrame(n, tangent);
          ++texel.Covered;
          texel.LowNormal += frame.Normal;
          texel.LowTangent += glm::dvec4(frame.Tangent, tangent.w < 0.0 ? -1.0 : 1.0);
          // Each ray starts a hair behind the sample, so that a high-poly surface through
          // the sample itself is found (at distance 0) by both.
          Hit out, in;
          const bool outward =
            caster->Cast(p - start * frame.Normal, frame.Normal, range + start, out);
          const bool inward =
            caster->Cast(p + start * frame.Normal, -frame.Normal, range + start, in);
          rowRays += 2;
          if (!outward && !inward)
          {
            continue;
          }
          out.Distance -= start;
          in.Distance -= start;
          const bool useOut = outward && (!inward || out.Distance <= in.Distance);
          const Hit& hit = useOut ? out : in;
          const vtkIdType* corner = highCorners.data() + 3 * hit.Triangle;
          const glm::dvec3 highNormal =
            glm::normalize((1.0 - hit.W1 - hit.W2) * PointVector(highNormals, corner[0]) +
              hit.W1 * PointVector(highNormals, corner[1]) +
              hit.W2 * PointVector(highNormals, corner[2]));
          texel.Normal += tangentSpace ? frame.ToTangent(highNormal) : highNormal;
          texel.Height += useOut ? hit.Distance : -hit.Distance;
          ++texel.Hits;
        }
      }
    }
    rays += rowRays;
  };
  const vtkIdType block = std::max<vtkIdType>(h / 20 + 1, 8);
  for (vtkIdType begin = 0; begin < h; begin += block)
  {
    const vtkIdType end = std::min<vtkIdType>(h, begin + block);
    vtkSMPTools::For(begin, end, 1, bakeRows);
    this->UpdateProgress(0.95 * end / h);
    if (this->GetAbortExecute())
    {
      return 1;
    }
  }
  this->NumberOfRays = rays;

  // The maps, then padding: texels without hits take the mean of their filled neighbours,
  // ring after ring.
  const size_t count = texels.size();
  std::vector<glm::dvec3> normals(count, glm::dvec3(0.0, 0.0, 1.0));
  std::vector<double> heights(count, 0.0);
  std::vector<float> coverage(count, 0.0f);
  std::vector<char> filled(count, 0);
  for (size_t t = 0; t < count; ++t)
  {
    const Texel& texel = texels[t];
    this->NumberOfContestedTexels += texel.Contested ? 1 : 0;
    if (texel.Hits > 0)
    {
      normals[t] = glm::normalize(texel.Normal);
      heights[t] = texel.Height / texel.Hits;
      coverage[t] = static_cast<float>(texel.Hits) / (k * k);
      filled[t] = 1;
      ++this->NumberOfCoveredTexels;
    }
    else if (!tangentSpace && texel.Covered > 0)
    {
      normals[t] = glm::normalize(texel.LowNormal);
    }
  }
  for (int ring = 0; ring < this->Padding; ++ring)
  {
    std::vector<char> next = filled;
    vtkSMPTools::For(0, h,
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
                  sum += normals[u];
                  heightSum += heights[u];
                  ++n;
                }
              }
            }
            if (n > 0)
            {
              normals[t] = glm::normalize(sum);
              heights[t] = heightSum / n;
              next[t] = 1;
            }
          }
        }
      });
    filled.swap(next);
  }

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
    normalArray->SetTypedTuple(id,
      std::array<float, 3>{ static_cast<float>(normals[t].x), static_cast<float>(normals[t].y),
        static_cast<float>(normals[t].z) }
        .data());
    heightArray->SetValue(id, static_cast<float>(heights[t]));
    coverageArray->SetValue(id, coverage[t]);
  }
  output->GetPointData()->SetScalars(normalArray);
  output->GetPointData()->AddArray(heightArray);
  output->GetPointData()->AddArray(coverageArray);
  if (this->OutputTangentFrames)
  {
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
  os << indent << "NormalSpace: " << (this->NormalSpace == TANGENT_SPACE ? "tangent" : "object") << "\n";
  os << indent << "MaxRayDistance: " << this->MaxRayDistance << "\n";
  os << indent << "SamplesPerTexel: " << this->SamplesPerTexel << "\n";
  os << indent << "Padding: " << this->Padding << "\n";
  os << indent << "RayEngine: " << (this->RayEngine == EMBREE ? "Embree" : "vtkStaticCellLocator")
     << "\n";
  os << indent << "OutputTangentFrames: " << this->OutputTangentFrames << "\n";
  os << indent << "TangentsArrayName: " << (this->TangentsArrayName ? this->TangentsArrayName : "")
     << "\n";
  os << indent << "NumberOfRays: " << this->NumberOfRays << "\n";
  os << indent << "NumberOfContestedTexels: " << this->NumberOfContestedTexels << "\n";
  os << indent << "NumberOfCoveredTexels: " << this->NumberOfCoveredTexels << "\n";
}
