// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// The MikkTSpace per-pixel frame, end to end. On a coarse smooth-shaded sphere (8 x 6,
// vtkTexturedSphereSource's UVs with the two halves mirrored onto the same texels), whose
// interpolated vertex normals and tangents vary strongly across each triangle, an analytic
// object-space normal field is encoded per texel with the mikktspace.h pixel-shader formula,
// written here independently in double precision (a 3x3 solve, not detailmapping::MikkTSpaceFrame).
// The mapper renders it as a tangent-space NormalMap and, as the reference, the same field as an
// object-space map. The shading normal of each pixel is read back from two renders with three
// coloured, orthogonal directional lights (R, G, B = max(0, n . L) along +-x, +-y, +-z), and the
// angle between the two recovered normals is reported (mean, 99th percentile, max).
// An orthonormal (Gram-Schmidt) per-pixel frame fails this test by degrees.
// The CPU helper is checked too: Decode(Encode(n)) == n, and Encode equals the solve.
#include "DetailMappingSceneUtilities.h"
#include "DetailMappingTangentSpace.h"
#include "DetailMappingTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDetailMappingMapper.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTangentFrames.h"
#include "vtkTexturedSphereSource.h"

#include <glm/glm.hpp>
#include <glm/gtc/matrix_inverse.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace
{
constexpr int MapSize = 512;
constexpr int WindowSize = 300;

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

// A tangent-space normal map of the analytic field for `mesh`: each texel takes the
// triangle that contains its centre (or, outside every triangle, the one it is least
// outside of, extrapolated), interpolates P, vN and vT there and encodes Analytic(P).
// objectSpace: store Analytic(P) itself. Float RGB, c = 0.5 n + 0.5.
vtkSmartPointer<vtkImageData> EncodeMap(vtkPolyData* mesh, bool objectSpace)
{
  vtkDataArray* uvs = mesh->GetPointData()->GetTCoords();
  vtkDataArray* normals = mesh->GetPointData()->GetNormals();
  vtkDataArray* tangents = mesh->GetPointData()->GetArray("MikkTSpaceTangents");
  struct Tri
  {
    glm::dvec3 P[3], N[3];
    glm::dvec4 T[3];
    glm::dvec2 UV0;
    glm::dmat2 ToBary;
  };
  std::vector<Tri> tris;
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
    glm::dvec2 uv[3];
    for (int k = 0; k < 3; ++k)
    {
      t.P[k] = dmtest::Tuple3(mesh->GetPoints()->GetData(), ids[k]);
      t.N[k] = dmtest::Tuple3(normals, ids[k]);
      double t4[4];
      tangents->GetTuple(ids[k], t4);
      t.T[k] = glm::dvec4(t4[0], t4[1], t4[2], t4[3]);
      uv[k] = glm::dvec2(uvs->GetComponent(ids[k], 0), uvs->GetComponent(ids[k], 1));
    }
    const glm::dmat2 e(uv[1] - uv[0], uv[2] - uv[0]);
    if (std::abs(glm::determinant(e)) < 1e-12)
    {
      continue;
    }
    t.UV0 = uv[0];
    t.ToBary = glm::inverse(e);
    tris.push_back(t);
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(MapSize, MapSize, 1);
  image->SetSpacing(1.0 / MapSize, 1.0 / MapSize, 1.0);
  image->SetOrigin(0.5 / MapSize, 0.5 / MapSize, 0.0);
  vtkNew<vtkFloatArray> colours;
  colours->SetName("Normals");
  colours->SetNumberOfComponents(3);
  colours->SetNumberOfTuples(MapSize * MapSize);
  for (int j = 0; j < MapSize; ++j)
  {
    for (int i = 0; i < MapSize; ++i)
    {
      const glm::dvec2 uv((i + 0.5) / MapSize, (j + 0.5) / MapSize);
      double best = -1e300;
      glm::dvec3 n(0, 0, 1);
      for (const Tri& t : tris)
      {
        const glm::dvec2 b = t.ToBary * (uv - t.UV0);
        const double w0 = 1.0 - b.x - b.y;
        const double inside = std::min({ w0, b.x, b.y });
        if (inside <= best)
        {
          continue;
        }
        best = inside;
        const glm::dvec3 p = w0 * t.P[0] + b.x * t.P[1] + b.y * t.P[2];
        const glm::dvec3 vN = w0 * t.N[0] + b.x * t.N[1] + b.y * t.N[2];
        const glm::dvec4 vT = w0 * t.T[0] + b.x * t.T[1] + b.y * t.T[2];
        n = objectSpace ? Analytic(p) : EncodeBySolve(vN, vT, Analytic(p));
      }
      const float c[3] = { static_cast<float>(0.5 * n.x + 0.5), static_cast<float>(0.5 * n.y + 0.5),
        static_cast<float>(0.5 * n.z + 0.5) };
      colours->SetTypedTuple(j * MapSize + i, c);
    }
  }
  image->GetPointData()->SetScalars(colours);
  return image;
}

// The view-space shading normal of every pixel (zero where the sphere is not), from two
// renders with lights +x, +y, +z (red, green, blue) and then -x, -y, -z.
std::vector<glm::dvec3> ShadingNormals(vtkDetailMappingMapper* mapper)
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
}

int TestMikkTSpaceFrame(int, char*[])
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
  // texels (u' = 1 - u for u > 1/2), so that w = -1 on one half. The analytic field is
  // mirror-symmetric in y, so both halves need the same tangent-space texels.
  vtkNew<vtkTexturedSphereSource> sphere;
  sphere->SetThetaResolution(8);
  sphere->SetPhiResolution(6);
  sphere->SetRadius(1.0);
  sphere->Update();
  vtkNew<vtkPolyData> mirrored;
  mirrored->DeepCopy(sphere->GetOutput());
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
  referenceFrames->SetInputConnection(sphere->GetOutputPort());
  referenceFrames->Update();
  vtkNew<vtkPolyData> reference;
  reference->DeepCopy(referenceFrames->GetOutput());

  std::vector<glm::dvec3> rendered[2];
  for (int objectSpace = 0; objectSpace < 2; ++objectSpace)
  {
    vtkNew<vtkDetailMappingMapper> mapper;
    // The reference has the sphere's own, non-overlapping UVs (an object-space map cannot
    // share texels between the mirrored halves).
    mapper->SetInputData(objectSpace ? reference.GetPointer() : mesh);
    mapper->SetTechniqueToNormalMap();
    mapper->SetNormalMap(EncodeMap(objectSpace ? reference.GetPointer() : mesh, objectSpace != 0));
    mapper->SetWrapToClamp();
    if (objectSpace)
    {
      mapper->SetNormalSpaceToObject();
    }
    else
    {
      mapper->SetNormalSpaceToTangent();
    }
    rendered[objectSpace] = ShadingNormals(mapper);
    check(mapper->GetRenderedTechnique() == vtkDetailMappingMapper::NORMAL_MAP,
      "the mapper renders NormalMap");
  }

  std::vector<double> angles;
  for (size_t p = 0; p < rendered[0].size(); ++p)
  {
    const glm::dvec3 &a = rendered[0][p], &b = rendered[1][p];
    if (glm::dot(a, a) > 0.5 && glm::dot(b, b) > 0.5)
    {
      angles.push_back(glm::degrees(std::acos(std::min(1.0, glm::dot(a, b)))));
    }
  }
  check(angles.size() > 20000, "the sphere covers the window");
  if (angles.empty())
  {
    return check.Result();
  }
  std::sort(angles.begin(), angles.end());
  double mean = 0.0;
  for (double a : angles)
  {
    mean += a;
  }
  mean /= angles.size();
  const double p99 = angles[static_cast<size_t>(0.99 * (angles.size() - 1))];
  const double worst = angles.back();
  std::printf("tangent-space MikkTSpace map vs the analytic (object-space) normal, %zu pixels: "
              "mean %.3f deg, p99 %.3f deg, max %.3f deg\n",
    angles.size(), mean, p99, worst);
  // Measured here (llvmpipe): this frame 1.54 deg mean, 10.2 p99, 37.8 max; the old
  // orthonormal (Gram-Schmidt) frame 2.11 deg mean, 10.4 p99, 38.4 max. The residual is
  // still this test's own (texels along the chart borders and the mirror line, where
  // bilinear filtering mixes in texels outside the triangle); only the mean separates.
  check(mean < 1.8, "mean angle below 1.8 deg (the orthonormal frame gives 2.1)");
  return check.Result();
}
