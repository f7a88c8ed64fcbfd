// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// vtkNormalMapBaker: bakes of analytically displaced surfaces against their analytic normals
// and heights, tangent- against object-space bakes, both ray engines, padding and coverage
// around a UV island, and the bad inputs.
#include "DetailMappingTestUtilities.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkNormalMapBaker.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTangentFrames.h"
#include "vtkTexturedSphereSource.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"
#include "vtkTriangleFilter.h"
#include "vtkWarpByHeightMap.h"

#include "DetailMappingTangentSpace.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr double Scale = 0.03; // world height of h = 1

// The analytic height field and its derivatives, tileable on the UV square.
double Height(double u, double v)
{
  return 0.5 + 0.3 * std::sin(2 * Pi * 3 * u) * std::cos(2 * Pi * 2 * v);
}
glm::dvec2 HeightGradient(double u, double v)
{
  return glm::dvec2(0.3 * 2 * Pi * 3 * std::cos(2 * Pi * 3 * u) * std::cos(2 * Pi * 2 * v),
    -0.3 * 2 * Pi * 2 * std::sin(2 * Pi * 3 * u) * std::sin(2 * Pi * 2 * v));
}

vtkSmartPointer<vtkImageData> HeightMap(int size)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(size, size, 1);
  image->AllocateScalars(VTK_FLOAT, 1);
  for (int j = 0; j < size; ++j)
  {
    for (int i = 0; i < size; ++i)
    {
      image->SetScalarComponentFromDouble(i, j, 0, 0, Height((i + 0.5) / size, (j + 0.5) / size));
    }
  }
  return image;
}

// `surface` displaced by Scale * h along its normals, with recomputed normals.
vtkSmartPointer<vtkPolyData> Displace(vtkAlgorithmOutput* surface)
{
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(surface);
  vtkNew<vtkWarpByHeightMap> warp;
  warp->SetInputConnection(triangles->GetOutputPort());
  warp->SetHeightMapData(HeightMap(1024));
  warp->SetHeightScale(Scale);
  warp->Update();
  return warp->GetOutput();
}

vtkSmartPointer<vtkPolyData> WithFrames(vtkAlgorithmOutput* surface)
{
  vtkNew<vtkTangentFrames> frames;
  frames->SetInputConnection(surface);
  frames->Update();
  return frames->GetOutput();
}

glm::dvec3 Tuple3(vtkDataArray* a, vtkIdType t)
{
  return glm::dvec3(a->GetComponent(t, 0), a->GetComponent(t, 1), a->GetComponent(t, 2));
}

double Degrees(const glm::dvec3& a, const glm::dvec3& b)
{
  return std::acos(std::min(1.0, glm::dot(glm::normalize(a), glm::normalize(b)))) * 180.0 / Pi;
}

// Mean and 99th percentile of a set of angles.
std::pair<double, double> Statistics(std::vector<double> angles)
{
  if (angles.empty())
  {
    return { HUGE_VAL, HUGE_VAL };
  }
  double sum = 0.0;
  for (double a : angles)
  {
    sum += a;
  }
  std::sort(angles.begin(), angles.end());
  return { sum / angles.size(), angles[static_cast<size_t>(0.99 * (angles.size() - 1))] };
}

vtkSmartPointer<vtkImageData> Bake(vtkPolyData* low, vtkPolyData* high, int w, int h,
  const std::function<void(vtkNormalMapBaker*)>& configure = nullptr,
  dmtest::MessageCatcher* catcher = nullptr)
{
  vtkNew<vtkNormalMapBaker> baker;
  if (catcher)
  {
    catcher->Watch(baker);
  }
  baker->SetLowPolyData(low);
  baker->SetHighPolyData(high);
  baker->SetResolution(w, h);
  baker->SetMaxRayDistance(0.1);
  if (configure)
  {
    configure(baker);
  }
  baker->Update();
  return baker->GetOutput();
}
}

int TestNormalMapBaker(int, char*[])
{
  dmtest::Checker check;

  // A unit plane: the 2-triangle low-poly and a 256 x 256 displaced high-poly. The frame
  // is the identity, so tangent-space normals are the analytic (-s h_u, -s h_v, 1).
  vtkNew<vtkPlaneSource> fine, coarse;
  fine->SetOrigin(0, 0, 0);
  fine->SetPoint1(1, 0, 0);
  fine->SetPoint2(0, 1, 0);
  fine->SetResolution(256, 256);
  coarse->SetOrigin(0, 0, 0);
  coarse->SetPoint1(1, 0, 0);
  coarse->SetPoint2(0, 1, 0);
  auto highPlane = Displace(fine->GetOutputPort());
  auto lowPlane = WithFrames(coarse->GetOutputPort());
  {
    const int n = 128;
    auto bake = Bake(lowPlane, highPlane, n, n);
    vtkDataArray* normals = bake->GetPointData()->GetArray("Normals");
    vtkDataArray* heights = bake->GetPointData()->GetArray("Height");
    vtkDataArray* coverage = bake->GetPointData()->GetArray("Coverage");
    if (check(normals && heights && coverage && bake->GetNumberOfPoints() == n * n,
          "plane: Normals, Height and Coverage at 128 x 128"))
    {
      std::vector<double> angles;
      double heightError = 0.0;
      bool covered = true;
      for (int j = 0; j < n; ++j)
      {
        for (int i = 0; i < n; ++i)
        {
          const vtkIdType t = j * n + i;
          const double u = (i + 0.5) / n, v = (j + 0.5) / n;
          const glm::dvec2 g = HeightGradient(u, v);
          angles.push_back(
            Degrees(Tuple3(normals, t), glm::dvec3(-Scale * g.x, -Scale * g.y, 1.0)));
          heightError =
            std::max(heightError, std::abs(heights->GetComponent(t, 0) - Scale * Height(u, v)));
          covered = covered && coverage->GetComponent(t, 0) == 1.0;
        }
      }
      const auto stats = Statistics(angles);
      std::cout << "plane: normals off the analytic ones by " << stats.first << " deg (mean), "
                << stats.second << " deg (99th percentile); height error at most " << heightError
                << std::endl;
      check(stats.first < 1.0 && stats.second < 5.0, "plane: within 1 deg mean, 5 deg p99");
      // The high-poly is the surface linearly interpolated on 1/256 texels: its height is
      // off by at most |h''| d^2 / 8 = 0.3 (2 pi 3)^2 (1/256)^2 / 8 * s = 6.1e-5.
      check(heightError < 6.1e-5 * 1.01 + 1e-6, "plane: Height is the analytic displacement");
      check(covered, "plane: every texel is covered");

      // Object space on a plane is tangent space; the cell locator bakes the same.
      auto object =
        Bake(lowPlane, highPlane, n, n, [](vtkNormalMapBaker* b) { b->SetNormalSpaceToObject(); });
      auto locator = Bake(
        lowPlane, highPlane, n, n, [](vtkNormalMapBaker* b) { b->SetRayEngineToCellLocator(); });
      double objectDiff = 0.0, locatorDiff = 0.0, locatorHeight = 0.0;
      for (vtkIdType t = 0; t < n * n; ++t)
      {
        objectDiff = std::max(objectDiff,
          glm::length(Tuple3(normals, t) - Tuple3(object->GetPointData()->GetArray("Normals"), t)));
        locatorDiff = std::max(locatorDiff,
          glm::length(
            Tuple3(normals, t) - Tuple3(locator->GetPointData()->GetArray("Normals"), t)));
        locatorHeight = std::max(locatorHeight,
          std::abs(heights->GetComponent(t, 0) -
            locator->GetPointData()->GetArray("Height")->GetComponent(t, 0)));
      }
      std::cout << "plane: Embree vs vtkStaticCellLocator: normals " << locatorDiff << ", heights "
                << locatorHeight << std::endl;
      check(objectDiff < 1e-6, "plane: object space equals tangent space");
      // Embree casts in float: hits agree to float precision of the 0.1-long rays.
      check(locatorDiff < 1e-4 && locatorHeight < 1e-6, "plane: both ray engines bake the same");
    }
  }

  // A sphere: the analytic normals of r(u, v) = (R + s h) dir(u, v), tangent and object
  // bakes decoding to the same normals.
  {
    vtkNew<vtkTexturedSphereSource> fineSphere, coarseSphere;
    fineSphere->SetThetaResolution(384);
    fineSphere->SetPhiResolution(192);
    coarseSphere->SetThetaResolution(24);
    coarseSphere->SetPhiResolution(12);
    auto high = Displace(fineSphere->GetOutputPort());
    auto low = WithFrames(coarseSphere->GetOutputPort());
    const int w = 256, h = 128;
    auto tangent = Bake(low, high, w, h, [](vtkNormalMapBaker* b) { b->OutputTangentFramesOn(); });
    auto object = Bake(low, high, w, h, [](vtkNormalMapBaker* b) { b->SetNormalSpaceToObject(); });
    vtkDataArray* tn = tangent->GetPointData()->GetArray("Normals");
    vtkDataArray* on = object->GetPointData()->GetArray("Normals");
    vtkDataArray* fn = tangent->GetPointData()->GetArray("FrameNormals");
    vtkDataArray* ft = tangent->GetPointData()->GetArray("FrameTangents");
    vtkDataArray* coverage = tangent->GetPointData()->GetArray("Coverage");
    if (check(tn && on && fn && ft && coverage, "sphere: the maps and the frames"))
    {
      const double radius = fineSphere->GetRadius();
      auto surface = [&](double u, double v)
      {
        const double theta = 2 * Pi * u, phi = Pi * (1.0 - v);
        return (radius + Scale * Height(u, v)) *
          glm::dvec3(
            std::cos(theta) * std::sin(phi), std::sin(theta) * std::sin(phi), std::cos(phi));
      };
      std::vector<double> analytic, decoded;
      for (int j = 0; j < h; ++j)
      {
        for (int i = 0; i < w; ++i)
        {
          const vtkIdType t = j * w + i;
          const double u = (i + 0.5) / w, v = (j + 0.5) / h;
          if (coverage->GetComponent(t, 0) < 1.0 || std::abs(v - 0.5) > 0.4)
          {
            continue; // the poles: the parametrization is singular there
          }
          const double d = 1e-6;
          const glm::dvec3 pu = (surface(u + d, v) - surface(u - d, v)) / (2 * d);
          const glm::dvec3 pv = (surface(u, v + d) - surface(u, v - d)) / (2 * d);
          const glm::dvec3 truth = glm::normalize(glm::cross(pu, pv));
          analytic.push_back(Degrees(Tuple3(on, t), truth));
          double tangent4[4];
          ft->GetTuple(t, tangent4);
          const detailmapping::MikkTSpaceFrame<double> frame(
            Tuple3(fn, t), glm::dvec4(tangent4[0], tangent4[1], tangent4[2], tangent4[3]));
          decoded.push_back(Degrees(frame.Decode(Tuple3(tn, t)), Tuple3(on, t)));
        }
      }
      const auto a = Statistics(analytic), b = Statistics(decoded);
      std::cout << "sphere: " << analytic.size()
                << " texels; object-space normals off the analytic " << a.first << " deg (mean), "
                << a.second << " deg (p99); tangent-space decoded vs "
                << "object space: " << b.first << " deg (mean), " << b.second << " deg (p99)"
                << std::endl;
      check(a.first < 1.0 && a.second < 5.0, "sphere: within 1 deg mean, 5 deg p99 of analytic");
      check(b.second < 0.01, "sphere: tangent- and object-space bakes decode to the same normals");
    }
  }

  // A UV island: the low-poly quad maps to [0.25, 0.75]^2 of a 64 x 64 map. Coverage is 1
  // inside, 0 outside; Padding 3 fills exactly three rings around the island.
  {
    auto island = vtkSmartPointer<vtkPolyData>::New();
    island->DeepCopy(lowPlane);
    vtkDataArray* uv = island->GetPointData()->GetTCoords();
    for (vtkIdType p = 0; p < uv->GetNumberOfTuples(); ++p)
    {
      uv->SetComponent(p, 0, 0.25 + 0.5 * uv->GetComponent(p, 0));
      uv->SetComponent(p, 1, 0.25 + 0.5 * uv->GetComponent(p, 1));
    }
    auto bake = Bake(island, highPlane, 64, 64, [](vtkNormalMapBaker* b) { b->SetPadding(3); });
    vtkDataArray* normals = bake->GetPointData()->GetArray("Normals");
    vtkDataArray* coverage = bake->GetPointData()->GetArray("Coverage");
    bool coverageRight = true, paddingRight = true;
    for (int j = 0; j < 64; ++j)
    {
      for (int i = 0; i < 64; ++i)
      {
        const vtkIdType t = j * 64 + i;
        const bool inside = i >= 16 && i < 48 && j >= 16 && j < 48;
        const int ring = std::max(std::max(16 - i, i - 47), std::max(16 - j, j - 47));
        coverageRight = coverageRight && coverage->GetComponent(t, 0) == (inside ? 1.0 : 0.0);
        const bool flat = Tuple3(normals, t) == glm::dvec3(0.0, 0.0, 1.0);
        if (!inside)
        {
          paddingRight = paddingRight && (ring <= 3 ? !flat : flat);
        }
      }
    }
    check(coverageRight, "island: coverage is 1 on the island and 0 around it");
    check(paddingRight, "island: three rings of padding, then the flat default");
  }

  // A low-poly lying on the high-poly: every ray hits at distance 0.
  {
    auto bake = Bake(lowPlane, lowPlane, 32, 32);
    vtkDataArray* heights = bake->GetPointData()->GetArray("Height");
    vtkDataArray* coverage = bake->GetPointData()->GetArray("Coverage");
    check(coverage && coverage->GetRange()[0] == 1.0 && std::abs(heights->GetRange()[0]) < 1e-9 &&
        std::abs(heights->GetRange()[1]) < 1e-9,
      "coincident meshes: every texel covered, at height 0");
  }

  // Bad input: clear messages, empty outputs where nothing can be baked.
  {
    struct Bad
    {
      const char* What;
      std::function<void(vtkNormalMapBaker*)> Configure;
      std::string Needle;
    };
    const Bad bads[] = {
      { "resolution 0", [](vtkNormalMapBaker* b) { b->SetResolution(0, 64); }, "Resolution" },
      { "resolution 16385", [](vtkNormalMapBaker* b) { b->SetResolution(64, 16385); },
        "Resolution" },
      { "MaxRayDistance 0", [](vtkNormalMapBaker* b) { b->SetMaxRayDistance(0.0); },
        "MaxRayDistance" },
      { "MaxRayDistance -1", [](vtkNormalMapBaker* b) { b->SetMaxRayDistance(-1.0); },
        "MaxRayDistance" },
    };
    for (const Bad& bad : bads)
    {
      vtkNew<dmtest::MessageCatcher> catcher;
      auto bake = Bake(lowPlane, highPlane, 32, 32, bad.Configure, catcher);
      check(catcher->ErrorMentions({ bad.Needle }) && bake->GetNumberOfPoints() == 0,
        std::string(bad.What) + ": an error and an empty output");
    }
    {
      auto noUV = vtkSmartPointer<vtkPolyData>::New();
      noUV->DeepCopy(lowPlane);
      noUV->GetPointData()->SetTCoords(nullptr);
      vtkNew<dmtest::MessageCatcher> catcher;
      auto bake = Bake(noUV, highPlane, 32, 32, nullptr, catcher);
      check(catcher->ErrorMentions({ "texture coordinates" }) && bake->GetNumberOfPoints() == 0,
        "no UVs: an error and an empty output");
    }
    {
      vtkNew<vtkTriangleFilter> bare;
      bare->SetInputConnection(coarse->GetOutputPort());
      bare->Update();
      vtkNew<dmtest::MessageCatcher> catcher;
      auto bake = Bake(bare->GetOutput(), highPlane, 32, 32, nullptr, catcher);
      check(catcher->WarningMentions({ "vtkTangentFrames" }) &&
          bake->GetNumberOfPoints() == 32 * 32 &&
          bake->GetPointData()->GetArray("Coverage")->GetRange()[0] == 1.0,
        "no tangents: computed, with a warning, and baked");
    }
    {
      // Two copies of the quad, 2 apart, with the same UVs: every texel is contested but the
      // 32 on the quads' diagonal, whose samples lie on the edge both triangles of a quad share
      // (edge samples are not counted: they are claimed by neighbours in any mesh).
      vtkNew<vtkTransform> shift;
      shift->Translate(2, 0, 0);
      vtkNew<vtkTransformPolyDataFilter> moved;
      moved->SetInputData(lowPlane);
      moved->SetTransform(shift);
      vtkNew<vtkAppendPolyData> both;
      both->AddInputData(lowPlane);
      both->AddInputConnection(moved->GetOutputPort());
      both->Update();
      vtkNew<dmtest::MessageCatcher> catcher;
      auto bake = Bake(both->GetOutput(), highPlane, 32, 32, nullptr, catcher);
      check(catcher->WarningMentions({ "992 texel(s)", "overlapping" }) &&
          bake->GetNumberOfPoints() == 32 * 32,
        "overlapping UVs: baked, with a warning that counts the contested texels");
    }
    {
      // A non-manifold high-poly: a fin on one edge of the plane's first triangle.
      auto fin = vtkSmartPointer<vtkPolyData>::New();
      fin->DeepCopy(highPlane);
      vtkIdType npts;
      const vtkIdType* ids;
      fin->GetPolys()->GetCellAtId(0, npts, ids);
      const double* a = fin->GetPoint(ids[0]);
      const vtkIdType top = fin->GetPoints()->InsertNextPoint(a[0], a[1], a[2] + 0.05);
      const vtkIdType finIds[3] = { ids[0], ids[1], top };
      fin->GetPolys()->InsertNextCell(3, finIds);
      fin->GetPointData()->Initialize(); // normals are recomputed
      vtkNew<dmtest::MessageCatcher> catcher;
      auto bake = Bake(lowPlane, fin, 32, 32, nullptr, catcher);
      vtkDataArray* coverage = bake->GetPointData()->GetArray("Coverage");
      check(coverage && coverage->GetRange()[0] == 1.0 && catcher->Errors.empty(),
        "a non-manifold high-poly bakes");
    }
    // A piece of the maps (a streamed or distributed request): both meshes are asked for
    // whole, as one piece, and the piece is that piece of the whole bake, texel for texel.
    {
      auto whole = Bake(lowPlane, highPlane, 64, 64);
      vtkNew<vtkNormalMapBaker> baker;
      baker->SetLowPolyData(lowPlane);
      baker->SetHighPolyData(highPlane);
      baker->SetResolution(64, 64);
      baker->SetMaxRayDistance(0.1);
      const int piece[6] = { 0, 63, 16, 47, 0, 0 };
      baker->UpdateExtent(piece);
      vtkImageData* part = baker->GetOutput();
      bool same = std::equal(piece, piece + 6, part->GetExtent());
      for (int port = 0; port < 2; ++port)
      {
        same = same &&
          baker->GetInputInformation(port, 0)->Get(
            vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()) == 1;
      }
      double worst = 0.0;
      for (const char* name : { "Normals", "Height", "Coverage" })
      {
        const double difference = dmtest::LargestPieceDifference(whole, part, name);
        same = same && difference >= 0.0;
        worst = std::max(worst, difference);
      }
      check(same && worst == 0.0, "a piece of the maps: whole meshes, that piece of the bake");
    }
    {
      auto far = vtkSmartPointer<vtkPolyData>::New();
      far->DeepCopy(highPlane);
      vtkNew<vtkTransform> up;
      up->Translate(0, 0, 10);
      vtkNew<vtkTransformPolyDataFilter> moved;
      moved->SetInputData(far);
      moved->SetTransform(up);
      moved->Update();
      vtkNew<dmtest::MessageCatcher> catcher;
      auto bake = Bake(lowPlane, moved->GetOutput(), 32, 32, nullptr, catcher);
      vtkDataArray* coverage = bake->GetPointData()->GetArray("Coverage");
      check(catcher->WarningMentions({ "Coverage is empty" }) && coverage &&
          coverage->GetRange()[1] == 0.0,
        "a high-poly out of reach: empty coverage and a warning");
    }
  }
  return check.Result();
}
