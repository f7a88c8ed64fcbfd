// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// The MikkTSpace per-pixel frame, end to end. On a coarse smooth-shaded sphere (8 x 6,
// vtkTexturedSphereSource's UVs with the two halves mirrored onto the same texels, the quads
// of one half split along the mirrored diagonal), whose interpolated vertex normals and
// tangents vary strongly across each triangle, an analytic object-space normal field is
// encoded per texel with the mikktspace.h pixel-shader formula, written here independently in
// double precision (a 3x3 solve, not detailmapping::MikkTSpaceFrame). The mapper renders it as
// a tangent-space NormalMap and, as a second reference, the same field as an object-space map.
// The shading normal of each pixel is read back from two renders with three coloured,
// orthogonal directional lights (R, G, B = max(0, n . L) along +-x, +-y, +-z) and compared
// with the analytic normal at the surface point a ray cast of the pixel's centre finds.
// The gates hold for the pixels whose trilinear texture footprint stays clear of chart borders
// (over 90% of them); a per-pixel table goes to <-T>/TestMikkTSpaceFrame.csv.
// An orthonormal (Gram-Schmidt) per-pixel frame fails this test by a factor of 2.5 or more.
// Bump is checked in the same frame: it shades like the normal map of its own normals.
// The CPU helper is checked too: Decode(Encode(n)) == n, and Encode equals the solve.
#include "DetailMappingSceneUtilities.h"
#include "DetailMappingTangentSpace.h"
#include "DetailMappingTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkDetailMappingMapper.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTangentFrames.h"
#include "vtkTexturedSphereSource.h"

#include <glm/glm.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_inverse.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace
{
constexpr int MapSize = 512;
constexpr int WindowSize = 300;
constexpr int ThetaResolution = 8;
constexpr int PhiResolution = 6;

// The analytic object-space normal field: the sphere's normal, tilted smoothly, and
// symmetric under the mirror y -> -y (n(x, -y, z) = (n.x, -n.y, n.z)(x, y, z)).
glm::dvec3 Analytic(const glm::dvec3& p)
{
  const glm::dvec3 r = glm::normalize(p);
  return glm::normalize(r +
    0.45 *
      glm::dvec3(
        std::cos(4.0 * p.y) * std::sin(3.0 * p.z), std::sin(5.0 * p.y), std::sin(6.0 * p.x)));
}

// The height map of the Bump check, in the mirrored chart's texture space, and its gradient.
constexpr double BumpScale = 0.3;
double Height(const glm::dvec2& uv)
{
  return 0.5 + 0.25 * std::sin(8.0 * glm::pi<double>() * uv.x) * std::sin(6.0 * glm::pi<double>() * uv.y);
}
glm::dvec2 HeightGradient(const glm::dvec2& uv)
{
  const double pi = glm::pi<double>();
  return 0.25 *
    glm::dvec2(8.0 * pi * std::cos(8.0 * pi * uv.x) * std::sin(6.0 * pi * uv.y),
      6.0 * pi * std::sin(8.0 * pi * uv.x) * std::cos(6.0 * pi * uv.y));
}

// The mikktspace.h pixel shader: n = normalize(t.x vT + t.y vB + t.z vN), vB = w cross(vN,
// vT), nothing normalized before the sum. Its inverse, solved in double precision.
glm::dvec3 EncodeBySolve(const glm::dvec3& vN, const glm::dvec4& vT4, const glm::dvec3& n)
{
  const glm::dvec3 vT(vT4);
  const double w = vT4.w < 0.0 ? -1.0 : 1.0;
  const glm::dvec3 vB = w * glm::cross(vN, vT);
  const glm::dmat3 m(vT, vB, vN); // columns
  return glm::normalize(glm::inverse(m) * n);
}

// The triangles of a mesh with their texture-space layout: each texel of a map takes the
// triangle that contains its centre (or, outside every triangle, the one it is least outside
// of, extrapolated) and interpolates P, vN and vT there.
struct Chart
{
  struct Tri
  {
    glm::dvec3 P[3], N[3];
    glm::dvec4 T[3];
    glm::dvec2 UV[3];
    glm::dmat2 ToBary;
  };
  std::vector<Tri> Tris;

  explicit Chart(vtkPolyData* mesh)
  {
    vtkDataArray* uvs = mesh->GetPointData()->GetTCoords();
    vtkDataArray* normals = mesh->GetPointData()->GetNormals();
    vtkDataArray* tangents = mesh->GetPointData()->GetArray("MikkTSpaceTangents");
    for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
    {
      vtkIdType npts;
      const vtkIdType* ids;
      mesh->GetCellPoints(c, npts, ids);
      if (npts != 3)
      {
        continue;
      }
      Tri t;
      for (int k = 0; k < 3; ++k)
      {
        t.P[k] = dmtest::Tuple3(mesh->GetPoints()->GetData(), ids[k]);
        t.N[k] = dmtest::Tuple3(normals, ids[k]);
        double t4[4];
        tangents->GetTuple(ids[k], t4);
        t.T[k] = glm::dvec4(t4[0], t4[1], t4[2], t4[3]);
        t.UV[k] = glm::dvec2(uvs->GetComponent(ids[k], 0), uvs->GetComponent(ids[k], 1));
      }
      const glm::dmat2 e(t.UV[1] - t.UV[0], t.UV[2] - t.UV[0]);
      if (std::abs(glm::determinant(e)) < 1e-12)
      {
        continue;
      }
      t.ToBary = glm::inverse(e);
      this->Tris.push_back(t);
    }
    this->FindBorders();
  }

  // The tangent-space normal (b_u, b_v, 1) of Bump mapping at uv in triangle k, for
  // displacements scale * (Height - 1/2): b is minus the displacement's gradient along the
  // orthonormal T and B of the interpolated normal and tangent, in mesh units (what the
  // mapper's height normal computes), normalized.
  glm::dvec3 BumpNormal(int k, const glm::dvec2& uv, double scale) const
  {
    const Tri& t = this->Tris[k];
    const glm::dvec3 bc = this->Bary(t, uv);
    const glm::dvec3 n = glm::normalize(bc.x * t.N[0] + bc.y * t.N[1] + bc.z * t.N[2]);
    const glm::dvec4 vT = bc.x * t.T[0] + bc.y * t.T[1] + bc.z * t.T[2];
    const glm::dvec3 tangent = glm::normalize(glm::dvec3(vT) - n * glm::dot(n, glm::dvec3(vT)));
    const glm::dvec3 bitangent = (vT.w < 0.0 ? -1.0 : 1.0) * glm::cross(n, tangent);
    glm::dvec3 dPdu(0.0), dPdv(0.0);
    detailmapping::TriangleDerivatives(t.P[0], t.P[1], t.P[2], t.UV[0], t.UV[1], t.UV[2], dPdu, dPdv);
    const glm::dmat2 uvToLateral(glm::dvec2(glm::dot(dPdu, tangent), glm::dot(dPdu, bitangent)),
      glm::dvec2(glm::dot(dPdv, tangent), glm::dot(dPdv, bitangent)));
    const glm::dvec2 b = -(glm::transpose(glm::inverse(uvToLateral)) * (scale * HeightGradient(uv)));
    return glm::normalize(glm::dvec3(b, 1.0));
  }

  // The chart borders: texture-space edges with triangles on one side only (the map's
  // edges, the seam, the poles, and the mirror lines where the halves fold onto each other).
  void FindBorders()
  {
    struct Edge
    {
      glm::dvec2 A, B;
      int Left, Right;
    };
    std::vector<Edge> edges;
    for (const Tri& t : this->Tris)
    {
      for (int k = 0; k < 3; ++k)
      {
        glm::dvec2 a = t.UV[k], b = t.UV[(k + 1) % 3];
        const glm::dvec2 c = t.UV[(k + 2) % 3];
        const bool swap = a.x > b.x || (a.x == b.x && a.y > b.y);
        if (swap)
        {
          std::swap(a, b);
        }
        const bool left = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x) > 0.0;
        auto same = [&](const Edge& e)
        { return glm::length(e.A - a) < 1e-9 && glm::length(e.B - b) < 1e-9; };
        auto found = std::find_if(edges.begin(), edges.end(), same);
        if (found == edges.end())
        {
          edges.push_back(Edge{ a, b, 0, 0 });
          found = edges.end() - 1;
        }
        ++(left ? found->Left : found->Right);
      }
    }
    for (const Edge& e : edges)
    {
      this->Edges.emplace_back(e.A, e.B);
      if (e.Left == 0 || e.Right == 0)
      {
        this->Borders.emplace_back(e.A, e.B);
      }
    }
  }

  using Segments = std::vector<std::pair<glm::dvec2, glm::dvec2>>;

  // The distance from uv to the nearest of the texture-space segments, in texels.
  static double Distance(const glm::dvec2& uv, const Segments& segments)
  {
    double nearest = 1e300;
    for (const auto& border : segments)
    {
      const glm::dvec2 d = border.second - border.first;
      const double t = glm::clamp(glm::dot(uv - border.first, d) / glm::dot(d, d), 0.0, 1.0);
      nearest = std::min(nearest, glm::length(uv - (border.first + t * d)));
    }
    return nearest * MapSize;
  }
  double BorderDistance(const glm::dvec2& uv) const { return Distance(uv, this->Borders); }
  Segments Borders; // chart borders
  Segments Edges;   // every triangle's edges

  // Barycentric coordinates of uv in triangle t.
  glm::dvec3 Bary(const Tri& t, const glm::dvec2& uv) const
  {
    const glm::dvec2 b = t.ToBary * (uv - t.UV[0]);
    return glm::dvec3(1.0 - b.x - b.y, b.x, b.y);
  }

  // The triangle whose texels hold uv.
  int Owner(const glm::dvec2& uv) const
  {
    double best = -1e300;
    int owner = -1;
    for (size_t k = 0; k < this->Tris.size(); ++k)
    {
      const glm::dvec3 b = this->Bary(this->Tris[k], uv);
      const double inside = std::min({ b.x, b.y, b.z });
      if (inside > best)
      {
        best = inside;
        owner = static_cast<int>(k);
      }
    }
    return owner;
  }

  // The texel value at uv from triangle k: Analytic(P) itself (objectSpace), or encoded in
  // the frame interpolated there.
  glm::dvec3 Texel(int k, const glm::dvec2& uv, bool objectSpace) const
  {
    const Tri& t = this->Tris[k];
    const glm::dvec3 b = this->Bary(t, uv);
    const glm::dvec3 p = b.x * t.P[0] + b.y * t.P[1] + b.z * t.P[2];
    const glm::dvec3 vN = b.x * t.N[0] + b.y * t.N[1] + b.z * t.N[2];
    const glm::dvec4 vT = b.x * t.T[0] + b.y * t.T[1] + b.z * t.T[2];
    return objectSpace ? Analytic(p) : EncodeBySolve(vN, vT, Analytic(p));
  }
};

// A MapSize x MapSize float map whose texel at uv holds texel(uv, values).
vtkSmartPointer<vtkImageData> FloatMap(
  int components, const std::function<void(const glm::dvec2&, float*)>& texel)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(MapSize, MapSize, 1);
  image->SetSpacing(1.0 / MapSize, 1.0 / MapSize, 1.0);
  image->SetOrigin(0.5 / MapSize, 0.5 / MapSize, 0.0);
  vtkNew<vtkFloatArray> values;
  values->SetName(components == 1 ? "Heights" : "Normals");
  values->SetNumberOfComponents(components);
  values->SetNumberOfTuples(MapSize * MapSize);
  for (int j = 0; j < MapSize; ++j)
  {
    for (int i = 0; i < MapSize; ++i)
    {
      texel(glm::dvec2((i + 0.5) / MapSize, (j + 0.5) / MapSize),
        values->GetPointer(components * (j * MapSize + i)));
    }
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

// A normal map, c = 0.5 n + 0.5, of the unit vectors normal(owner triangle, uv).
vtkSmartPointer<vtkImageData> NormalMapOf(
  const Chart& chart, const std::function<glm::dvec3(int, const glm::dvec2&)>& normal)
{
  return FloatMap(3,
    [&](const glm::dvec2& uv, float* c)
    {
      const glm::dvec3 n = normal(chart.Owner(uv), uv);
      for (int k = 0; k < 3; ++k)
      {
        c[k] = static_cast<float>(0.5 * n[k] + 0.5);
      }
    });
}

// vtkTexturedSphereSource splits every quad along the same diagonal, so mirroring u maps
// the quads of one half onto those of the other split along the OTHER diagonal: at the same
// (u, v) the two halves would interpolate P, vN and vT from different corners, and the
// texels they share could hold only one of the two fields. This splits the quads of the
// half u > 1/2 along the other diagonal, which makes the mesh mirror-symmetric (y -> -y,
// u -> 1 - u) triangle for triangle.
void MirrorTriangulation(vtkPolyData* sphere)
{
  vtkNew<vtkCellArray> polys;
  const vtkIdType column = PhiResolution + 1; // point (i, j) is i * column + j
  for (vtkIdType i = 0; i < ThetaResolution; ++i)
  {
    for (vtkIdType j = 0; j < PhiResolution; ++j)
    {
      const vtkIdType a = i * column + j, b = a + 1, c = a + column + 1, d = a + column;
      const bool mirror = 2 * i >= ThetaResolution;
      const vtkIdType first[3] = { a, b, mirror ? d : c };
      const vtkIdType second[3] = { mirror ? b : a, c, d };
      polys->InsertNextCell(3, first);
      polys->InsertNextCell(3, second);
    }
  }
  sphere->SetPolys(polys);
}

// The camera of ShadingNormals: world to clip coordinates, and world to view.
struct CameraMatrices
{
  glm::dmat4 WorldToClip{ 1.0 };
  glm::dmat4 WorldToView{ 1.0 };
};

glm::dmat4 ToGLM(vtkMatrix4x4* m)
{
  glm::dmat4 g;
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      g[c][r] = m->GetElement(r, c);
    }
  }
  return g;
}

// The view-space shading normal of every pixel (zero where the sphere is not), from two
// renders with lights +x, +y, +z (red, green, blue) and then -x, -y, -z.
std::vector<glm::dvec3> ShadingNormals(vtkDetailMappingMapper* mapper, CameraMatrices& matrices)
{
  vtkRenderWindow* window = dmscene::SharedWindow();
  window->SetSize(WindowSize, WindowSize);
  window->SetMultiSamples(0);
  dmscene::Pixels shots[2];
  for (int side = 0; side < 2; ++side)
  {
    vtkNew<vtkRenderer> renderer;
    renderer->AutomaticLightCreationOff();
    renderer->SetBackground(0, 0, 0);
    for (int axis = 0; axis < 3; ++axis)
    {
      vtkNew<vtkLight> light;
      light->SetLightTypeToCameraLight();
      light->PositionalOff();
      double position[3] = { 0, 0, 0 }, colour[3] = { 0, 0, 0 };
      position[axis] = side == 0 ? 1.0 : -1.0;
      colour[axis] = 1.0;
      light->SetPosition(position);
      light->SetFocalPoint(0, 0, 0);
      light->SetColor(colour);
      light->SetIntensity(1.0);
      renderer->AddLight(light);
    }
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetInterpolationToPhong();
    actor->GetProperty()->SetColor(1, 1, 1);
    actor->GetProperty()->SetAmbient(0.0);
    actor->GetProperty()->SetDiffuse(1.0);
    actor->GetProperty()->SetSpecular(0.0);
    renderer->AddActor(actor);
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetPosition(1.2, -2.6, 1.4);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 0, 1);
    renderer->ResetCamera();
    window->AddRenderer(renderer);
    window->Render();
    shots[side] = dmscene::Grab(window);
    matrices.WorldToClip = ToGLM(camera->GetCompositeProjectionTransformMatrix(1.0, -1.0, 1.0));
    matrices.WorldToView = ToGLM(camera->GetViewTransformMatrix());
    window->RemoveRenderer(renderer);
  }
  std::vector<glm::dvec3> normals(WindowSize * WindowSize, glm::dvec3(0.0));
  for (size_t p = 0; p < normals.size(); ++p)
  {
    glm::dvec3 n;
    for (int c = 0; c < 3; ++c)
    {
      n[c] = (static_cast<double>(shots[0][3 * p + c]) - shots[1][3 * p + c]) / 255.0;
    }
    // Only pixels that show the sphere with a whole normal (no silhouette blend).
    if (std::abs(glm::length(n) - 1.0) < 0.03)
    {
      normals[p] = glm::normalize(n);
    }
  }
  return normals;
}

// What a pixel shows: the triangle of `chart` its centre's view ray meets first (-1: none)
// and the texture coordinates there.
struct PixelHit
{
  int Tri = -1;
  glm::dvec2 UV;
  glm::dvec3 P;
};
std::vector<PixelHit> CastPixels(const Chart& chart, const glm::dmat4& worldToClip)
{
  const glm::dmat4 clipToWorld = glm::inverse(worldToClip);
  std::vector<PixelHit> hits(WindowSize * WindowSize);
  for (int y = 0; y < WindowSize; ++y)
  {
    for (int x = 0; x < WindowSize; ++x)
    {
      const glm::dvec2 ndc(2.0 * (x + 0.5) / WindowSize - 1.0, 2.0 * (y + 0.5) / WindowSize - 1.0);
      glm::dvec4 a = clipToWorld * glm::dvec4(ndc, -1.0, 1.0);
      glm::dvec4 b = clipToWorld * glm::dvec4(ndc, 1.0, 1.0);
      const glm::dvec3 origin = glm::dvec3(a) / a.w;
      const glm::dvec3 dir = glm::dvec3(b) / b.w - origin;
      double nearest = 1e300;
      PixelHit& hit = hits[y * WindowSize + x];
      for (size_t k = 0; k < chart.Tris.size(); ++k)
      {
        const Chart::Tri& t = chart.Tris[k];
        const glm::dvec3 e1 = t.P[1] - t.P[0], e2 = t.P[2] - t.P[0];
        const glm::dvec3 q = glm::cross(dir, e2);
        const double det = glm::dot(e1, q);
        if (std::abs(det) < 1e-14)
        {
          continue;
        }
        const glm::dvec3 s = origin - t.P[0];
        const double u = glm::dot(s, q) / det;
        const glm::dvec3 r = glm::cross(s, e1);
        const double v = glm::dot(dir, r) / det;
        const double d = glm::dot(e2, r) / det;
        if (u < 0.0 || v < 0.0 || u + v > 1.0 || d <= 0.0 || d >= nearest)
        {
          continue;
        }
        nearest = d;
        hit.Tri = static_cast<int>(k);
        hit.UV = (1.0 - u - v) * t.UV[0] + u * t.UV[1] + v * t.UV[2];
        hit.P = (1.0 - u - v) * t.P[0] + u * t.P[1] + v * t.P[2];
      }
    }
  }
  return hits;
}

struct AngleStats
{
  double Mean = 0.0, P99 = 0.0, P999 = 0.0, Max = 0.0;
};
AngleStats Summarize(std::vector<double> angles)
{
  AngleStats stats;
  std::sort(angles.begin(), angles.end());
  for (double a : angles)
  {
    stats.Mean += a;
  }
  stats.Mean /= angles.size();
  stats.P99 = angles[static_cast<size_t>(0.99 * (angles.size() - 1))];
  stats.P999 = angles[static_cast<size_t>(0.999 * (angles.size() - 1))];
  stats.Max = angles.back();
  return stats;
}
}

int TestMikkTSpaceFrame(int argc, char* argv[])
{
  dmtest::Checker check;

  // The CPU helper: decoding undoes encoding, and encoding is the exact inverse.
  {
    std::mt19937 random(14);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    double worstRoundTrip = 0.0, worstSolve = 0.0;
    for (int k = 0; k < 10000; ++k)
    {
      const glm::dvec3 vN(uniform(random), uniform(random), 1.5 + uniform(random));
      const glm::dvec4 vT(
        1.2 + uniform(random), uniform(random), uniform(random), k % 2 ? 1.0 : -1.0);
      const glm::dvec3 n =
        glm::normalize(glm::dvec3(uniform(random), uniform(random), 1.0 + uniform(random)));
      const detailmapping::MikkTSpaceFrame<double> frame(vN, vT);
      const glm::dvec3 t = frame.Encode(n);
      worstRoundTrip = std::max(worstRoundTrip, glm::length(frame.Decode(t) - n));
      worstSolve = std::max(worstSolve, glm::length(t - EncodeBySolve(vN, vT, n)));
    }
    std::printf("CPU frame: max |Decode(Encode(n)) - n| = %.3g, max |Encode - solve| = %.3g\n",
      worstRoundTrip, worstSolve);
    check(worstRoundTrip < 1e-12, "Decode(Encode(n)) == n up to rounding");
    check(worstSolve < 1e-12, "Encode is the exact inverse of the mikktspace.h decoding");
  }

  // The mesh: coarse, smooth-shaded, the halves y > 0 and y < 0 mirrored in u onto the same
  // texels (u' = 1 - u for u > 1/2), so that w = -1 on one half. The analytic field and,
  // after MirrorTriangulation, the mesh are mirror-symmetric in y, so both halves need the
  // same tangent-space texels. (With the source's own triangulation they do not: texels held
  // the field of whichever half's triangle covered them, and the other half's pixels read it
  // 31.7 deg wrong at worst, 30 texels from any border; that, not filtering at the borders,
  // was the 38 deg residual this test had.)
  vtkNew<vtkTexturedSphereSource> sphere;
  sphere->SetThetaResolution(ThetaResolution);
  sphere->SetPhiResolution(PhiResolution);
  sphere->SetRadius(1.0);
  sphere->Update();
  vtkNew<vtkPolyData> symmetric;
  symmetric->DeepCopy(sphere->GetOutput());
  MirrorTriangulation(symmetric);
  vtkNew<vtkPolyData> mirrored;
  mirrored->DeepCopy(symmetric);
  vtkDataArray* tcoords = mirrored->GetPointData()->GetTCoords();
  for (vtkIdType i = 0; i < tcoords->GetNumberOfTuples(); ++i)
  {
    const double u = tcoords->GetComponent(i, 0);
    tcoords->SetComponent(i, 0, u <= 0.5 ? u : 1.0 - u);
  }
  vtkNew<vtkTangentFrames> frames;
  frames->SetInputData(mirrored);
  frames->Update();
  vtkPolyData* mesh = frames->GetOutput();
  check(mesh->GetPointData()->GetArray("MikkTSpaceTangents") != nullptr, "the mesh has frames");
  if (!mesh->GetPointData()->GetArray("MikkTSpaceTangents"))
  {
    return check.Result();
  }

  vtkNew<vtkTangentFrames> referenceFrames;
  referenceFrames->SetInputData(symmetric);
  referenceFrames->Update();
  vtkNew<vtkPolyData> reference;
  reference->DeepCopy(referenceFrames->GetOutput());

  // Chart 0 is the tangent-space map's (mirrored), chart 1 the object-space reference's.
  const Chart charts[2] = { Chart(mesh), Chart(reference) };
  std::vector<glm::dvec3> rendered[2];
  CameraMatrices camera;
  for (int objectSpace = 0; objectSpace < 2; ++objectSpace)
  {
    vtkNew<vtkDetailMappingMapper> mapper;
    // The reference has the sphere's own, non-overlapping UVs (an object-space map cannot
    // share texels between the mirrored halves).
    mapper->SetInputData(objectSpace ? reference.GetPointer() : mesh);
    mapper->SetTechniqueToNormalMap();
    mapper->SetNormalMap(NormalMapOf(charts[objectSpace],
      [&](int k, const glm::dvec2& uv) { return charts[objectSpace].Texel(k, uv, objectSpace); }));
    mapper->SetWrapToClamp();
    if (objectSpace)
    {
      mapper->SetNormalSpaceToObject();
    }
    else
    {
      mapper->SetNormalSpaceToTangent();
    }
    rendered[objectSpace] = ShadingNormals(mapper, camera);
    check(mapper->GetRenderedTechnique() == vtkDetailMappingMapper::NORMAL_MAP,
      "the mapper renders NormalMap");
  }

  // Each pixel's surface point, from a ray cast of its centre, gives the analytic normal and
  // where the maps were sampled. A pixel is compared only where the sampled texels all hold
  // its own chart's field: its trilinear footprint (2x2 texels of the two mip levels around
  // the GPU's level of detail, LOD = log2 of the texels per pixel) stays clear of every
  // chart border, in both maps. Across a border the map holds extrapolated or clamped
  // texels, or those of another part of the surface, which no frame can decode right.
  const std::vector<PixelHit> hits[2] = { CastPixels(charts[0], camera.WorldToClip),
    CastPixels(charts[1], camera.WorldToClip) };
  auto footprintClear = [&](int m, int x, int y, const Chart::Segments& borders)
  {
    const PixelHit& hit = hits[m][y * WindowSize + x];
    double texelsPerPixel = 0.0;
    for (const int step : { -1, 1 })
    {
      for (const glm::ivec2 offset : { glm::ivec2(step, 0), glm::ivec2(0, step) })
      {
        const glm::ivec2 q = glm::ivec2(x, y) + offset;
        if (q.x < 0 || q.y < 0 || q.x >= WindowSize || q.y >= WindowSize)
        {
          return false;
        }
        const PixelHit& next = hits[m][q.y * WindowSize + q.x];
        if (next.Tri >= 0 && next.Tri == hit.Tri)
        {
          texelsPerPixel = std::max(texelsPerPixel, glm::length(next.UV - hit.UV) * MapSize);
        }
      }
    }
    const double lod = texelsPerPixel > 0.0 ? std::log2(texelsPerPixel) : 0.0;
    const double coarsest = std::exp2(std::max(0.0, std::ceil(lod))); // its texel, in texels
    return Chart::Distance(hit.UV, borders) > 1.5 * std::sqrt(2.0) * coarsest;
  };

  const glm::dmat3 worldToView(camera.WorldToView);
  std::vector<double> angles[3], meaningful[3]; // tangent vs analytic, object vs analytic, both
  std::vector<bool> edgeClearPixels(WindowSize * WindowSize, false);
  const std::string temp = dmtest::Argument(argc, argv, "-T");
  FILE* table = temp.empty() ? nullptr : std::fopen((temp + "/TestMikkTSpaceFrame.csv").c_str(), "w");
  if (table)
  {
    std::fprintf(table, "x,y,triangle,u,v,u_reference,v_reference,border_texels,"
                        "border_texels_reference,clear,tangent_deg,object_deg\n");
  }
  for (int y = 0; y < WindowSize; ++y)
  {
    for (int x = 0; x < WindowSize; ++x)
    {
      const size_t p = y * WindowSize + x;
      const glm::dvec3 &a = rendered[0][p], &b = rendered[1][p];
      const PixelHit &hit = hits[0][p], &hitReference = hits[1][p];
      if (!(glm::dot(a, a) > 0.5 && glm::dot(b, b) > 0.5) || hit.Tri < 0 || hitReference.Tri < 0)
      {
        continue;
      }
      const glm::dvec3 truth = glm::normalize(worldToView * Analytic(hit.P));
      const double angle[3] = { glm::degrees(std::acos(std::min(1.0, glm::dot(a, truth)))),
        glm::degrees(std::acos(std::min(1.0, glm::dot(b, truth)))),
        glm::degrees(std::acos(std::min(1.0, glm::dot(a, b)))) };
      const bool clear =
        footprintClear(0, x, y, charts[0].Borders) && footprintClear(1, x, y, charts[1].Borders);
      edgeClearPixels[p] = footprintClear(0, x, y, charts[0].Edges);
      for (int k = 0; k < 3; ++k)
      {
        angles[k].push_back(angle[k]);
        if (clear)
        {
          meaningful[k].push_back(angle[k]);
        }
      }
      if (table)
      {
        std::fprintf(table, "%d,%d,%d,%.5f,%.5f,%.5f,%.5f,%.2f,%.2f,%d,%.4f,%.4f\n", x, y, hit.Tri,
          hit.UV.x, hit.UV.y, hitReference.UV.x, hitReference.UV.y,
          charts[0].BorderDistance(hit.UV), charts[1].BorderDistance(hitReference.UV), clear,
          angle[0], angle[1]);
      }
    }
  }
  if (table)
  {
    std::fclose(table);
  }
  check(angles[0].size() > 20000, "the sphere covers the window");
  check(meaningful[0].size() > 0.9 * angles[0].size(),
    "over 90% of the sphere's pixels sample their own chart only");
  if (meaningful[0].empty())
  {
    return check.Result();
  }
  const char* const names[3] = { "tangent-space map vs analytic",
    "object-space map vs analytic", "tangent-space vs object-space map" };
  AngleStats all[3], clear[3];
  for (int k = 0; k < 3; ++k)
  {
    all[k] = Summarize(angles[k]);
    clear[k] = Summarize(meaningful[k]);
    std::printf("%-34s all %zu pixels: mean %.3f, p99 %.3f, max %.3f deg; "
                "%zu clear of chart borders: mean %.3f, p99 %.3f, p99.9 %.3f, max %.3f deg\n",
      names[k], angles[k].size(), all[k].Mean, all[k].P99, all[k].Max, meaningful[k].size(),
      clear[k].Mean, clear[k].P99, clear[k].P999, clear[k].Max);
  }
  // Measured here (llvmpipe), tangent-space map vs analytic over the pixels clear of chart
  // borders: the MikkTSpace frame 0.086 deg mean, 0.163 p99, 0.427 max (the object-space map
  // gives the same: 8-bit read-back); the old orthonormal (Gram-Schmidt) frame 1.005 mean,
  // 2.344 p99, 2.534 max. Of the excluded pixels (6%) one exceeds 0.7 deg: 7.9 deg with either
  // frame, a lone pixel on a triangle edge near the pole, 10 texels from the fold at u = 0,
  // whose footprint (LOD 2.2, 13 texels) reaches past that fold.
  check(clear[0].Mean < 0.15, "mean angle below 0.15 deg");
  check(clear[0].P99 < 0.3, "99th percentile below 0.3 deg");
  check(clear[0].Max < 1.0, "largest angle below 1.0 deg");
  // The object-space path, the same bounds: the reference is sound.
  check(clear[1].Max < 1.0, "object-space map: largest angle below 1.0 deg");

  // Bump decodes its tangent-space normal (b_u, b_v, 1) like a normal map, in the MikkTSpace
  // frame: on this mesh it shades like the normal map that holds those normals. Only pixels
  // whose footprint is clear of every triangle edge count: b depends on the flat triangle's
  // dP/du and dP/dv, so it jumps across each edge, which the normal map's filtering blurs
  // (7 deg at worst near the poles, where the triangles differ most).
  {
    const Chart& chart = charts[0];
    vtkSmartPointer<vtkImageData> heights =
      FloatMap(1, [](const glm::dvec2& uv, float* h) { h[0] = static_cast<float>(Height(uv)); });
    vtkSmartPointer<vtkImageData> slopes = NormalMapOf(
      chart, [&](int k, const glm::dvec2& uv) { return chart.BumpNormal(k, uv, BumpScale); });
    std::vector<glm::dvec3> shaded[2];
    for (int technique = 0; technique < 2; ++technique)
    {
      vtkNew<vtkDetailMappingMapper> mapper;
      mapper->SetInputData(mesh);
      mapper->SetWrapToClamp();
      if (technique == 0)
      {
        mapper->SetTechniqueToBump();
        mapper->SetHeightMap(heights);
        mapper->SetHeightScale(BumpScale);
        mapper->SetMidLevel(0.5);
      }
      else
      {
        mapper->SetTechniqueToNormalMap();
        mapper->SetNormalMap(slopes);
      }
      shaded[technique] = ShadingNormals(mapper, camera);
      check(mapper->GetRenderedTechnique() ==
          (technique == 0 ? vtkDetailMappingMapper::BUMP : vtkDetailMappingMapper::NORMAL_MAP),
        "the mapper renders Bump, then NormalMap");
    }
    std::vector<double> bumpAngles;
    for (size_t p = 0; p < edgeClearPixels.size(); ++p)
    {
      const glm::dvec3 &a = shaded[0][p], &b = shaded[1][p];
      if (edgeClearPixels[p] && glm::dot(a, a) > 0.5 && glm::dot(b, b) > 0.5)
      {
        bumpAngles.push_back(glm::degrees(std::acos(std::min(1.0, glm::dot(a, b)))));
      }
    }
    check(bumpAngles.size() > 0.4 * angles[0].size(),
      "over 40% of the sphere's pixels are clear of triangle edges");
    if (bumpAngles.empty())
    {
      return check.Result();
    }
    const AngleStats bump = Summarize(bumpAngles);
    std::printf("Bump vs NormalMap of its normals, %zu pixels clear of triangle edges: mean %.3f, "
                "p99 %.3f, p99.9 %.3f, max %.3f deg\n",
      bumpAngles.size(), bump.Mean, bump.P99, bump.P999, bump.Max);
    // Measured here (llvmpipe): 0.006 deg mean, 0.220 p99, 0.317 max; Bump in the old
    // orthonormal frame, N + b_u T + b_v B, 0.777 mean, 1.681 p99, 1.880 max.
    check(bump.Mean < 0.15, "Bump vs NormalMap: mean angle below 0.15 deg");
    check(bump.P99 < 0.4, "Bump vs NormalMap: 99th percentile below 0.4 deg");
    check(bump.Max < 1.0, "Bump vs NormalMap: largest angle below 1.0 deg");
  }
  return check.Result();
}
