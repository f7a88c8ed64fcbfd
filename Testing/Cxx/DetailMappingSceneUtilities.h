// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// The standard scene of the DetailMapping rendering tests: a procedural brick height field
// with its analytic gradient, the height and normal maps made from it, planes with analytic
// tangent frames (and the truly displaced plane), a sphere with analytic dP/du and dP/dv.
#ifndef DetailMappingSceneUtilities_h
#define DetailMappingSceneUtilities_h

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCubeSource.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTexturedSphereSource.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace dmscene
{
// Bricks of 1/2 x 1/4 in texture space, every other row shifted by half a brick, with
// mortar joints and smooth (C1) bevels: h = 1 on a brick's face, 0 in the joints.
struct Bricks
{
  double Mortar = 0.012; // half the joint width, in texture units
  double Bevel = 0.035;

  // h(u, v) and its gradient (dh/du, dh/dv).
  double Height(double u, double v, double gradient[2]) const
  {
    const double y = 4.0 * v;
    const double row = std::floor(y);
    const double x = 2.0 * u + 0.5 * (static_cast<long>(row) & 1);
    const double fx = x - std::floor(x);
    const double fy = y - row;
    // Distances to the nearest vertical and horizontal joint centre, in texture units.
    const double ex = 0.5 * std::min(fx, 1.0 - fx);
    const double ey = 0.25 * std::min(fy, 1.0 - fy);
    const bool vertical = ex < ey;
    const double e = vertical ? ex : ey;
    const double t = std::max(0.0, std::min(1.0, (e - this->Mortar) / this->Bevel));
    const double slope = 6.0 * t * (1.0 - t) / this->Bevel; // dh/de
    gradient[0] = vertical ? slope * (fx < 0.5 ? 1.0 : -1.0) : 0.0;
    gradient[1] = vertical ? 0.0 : slope * (fy < 0.5 ? 1.0 : -1.0);
    return t * t * (3.0 - 2.0 * t);
  }
  double Height(double u, double v) const
  {
    double gradient[2];
    return this->Height(u, v, gradient);
  }
};

// A size x size map whose texel (i, j), centred at (u, v) = ((i + 0.5) / size,
// (j + 0.5) / size), holds texel(u, v, values): floats, or bytes 0..255 from values 0..1.
template <typename Texel>
vtkSmartPointer<vtkImageData> Map(int size, int type, int components, const Texel& texel)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(size, size, 1);
  image->AllocateScalars(type, components);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  const bool bytes = type == VTK_UNSIGNED_CHAR;
  for (int j = 0; j < size; ++j)
  {
    for (int i = 0; i < size; ++i)
    {
      double values[4];
      texel((i + 0.5) / size, (j + 0.5) / size, values);
      for (int k = 0; k < components; ++k)
      {
        scalars->SetComponent(j * size + i, k, bytes ? std::round(255.0 * values[k]) : values[k]);
      }
    }
  }
  return image;
}

// A size x size float height map of the bricks.
inline vtkSmartPointer<vtkImageData> HeightMap(const Bricks& bricks, int size)
{
  return Map(
    size, VTK_FLOAT, 1, [&](double u, double v, double* h) { h[0] = bricks.Height(u, v); });
}

// The tangent-space normal map (8-bit, c = 0.5 n + 0.5, OpenGL green) of the surface
// displaced by scale * h on a mesh whose |dP/du| and |dP/dv| are lengthU and lengthV.
inline vtkSmartPointer<vtkImageData> NormalMap(
  const Bricks& bricks, int size, double scale, double lengthU, double lengthV)
{
  return Map(size, VTK_UNSIGNED_CHAR, 3,
    [&](double u, double v, double* c)
    {
      double g[2];
      bricks.Height(u, v, g);
      double n[3] = { -scale * g[0] / lengthU, -scale * g[1] / lengthV, 1.0 };
      vtkMath::Normalize(n);
      for (int k = 0; k < 3; ++k)
      {
        c[k] = 0.5 * n[k] + 0.5;
      }
    });
}

// A new float point array of `mesh`, with one tuple per point.
inline vtkSmartPointer<vtkFloatArray> AddPointArray(
  vtkPolyData* mesh, const char* name, int components)
{
  auto array = vtkSmartPointer<vtkFloatArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(mesh->GetNumberOfPoints());
  mesh->GetPointData()->AddArray(array);
  return array;
}

// A window's RGB pixels, bottom row first.
using Pixels = std::vector<unsigned char>;
inline Pixels Grab(vtkRenderWindow* window)
{
  const int* size = window->GetSize();
  vtkNew<vtkUnsignedCharArray> pixels;
  window->GetPixelData(0, 0, size[0] - 1, size[1] - 1, 1, pixels);
  return Pixels(pixels->GetPointer(0), pixels->GetPointer(0) + 3 * size[0] * size[1]);
}

// PSNR (dB) of `image` against `truth` over the pixels where both show the object (are not
// black), or with `silhouettes` where either does: an outline that only one of them has then
// counts as the difference it is (only true displacement moves outlines).
inline double PSNR(const Pixels& truth, const Pixels& image, bool silhouettes = false)
{
  double sum = 0.0;
  long count = 0;
  for (size_t p = 0; p < truth.size(); p += 3)
  {
    const bool inTruth = truth[p] + truth[p + 1] + truth[p + 2] > 0;
    const bool inImage = image[p] + image[p + 1] + image[p + 2] > 0;
    if (silhouettes ? inTruth || inImage : inTruth && inImage)
    {
      for (int c = 0; c < 3; ++c)
      {
        const double d = static_cast<double>(truth[p + c]) - image[p + c];
        sum += d * d;
      }
      ++count;
    }
  }
  const double mse = sum / (3.0 * std::max(count, 1L));
  return 10.0 * std::log10(255.0 * 255.0 / std::max(mse, 1e-10));
}
inline double PSNRWithSilhouettes(const Pixels& truth, const Pixels& image)
{
  return PSNR(truth, image, true);
}

// The camera `distance` from the origin, `degrees` from the z axis towards -y, looking at the
// origin with a 30-degree view angle (y up when head-on, else z up).
inline void View(vtkRenderer* renderer, double degrees, double distance = 1.5)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  const double angle = vtkMath::RadiansFromDegrees(degrees);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(0.0, -distance * std::sin(angle), distance * std::cos(angle));
  camera->SetViewUp(0.0, degrees == 0.0 ? 1.0 : 0.0, degrees == 0.0 ? 0.0 : 1.0);
  camera->SetViewAngle(30.0);
  renderer->ResetCameraClippingRange(-1, 1, -1, 1, -1, 1);
}

// The lights of the fidelity scenes: a directional scene light from (-0.8, -0.4, 0.45) and a
// headlight of intensity 0.4.
inline void AddLights(vtkRenderer* renderer)
{
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->SetPositional(false);
  light->SetPosition(-0.8, -0.4, 0.45);
  light->SetFocalPoint(0.0, 0.0, 0.0);
  renderer->AddLight(light);
  vtkNew<vtkLight> headlight;
  headlight->SetLightTypeToHeadlight();
  headlight->SetIntensity(0.4);
  renderer->AddLight(headlight);
}

// One window for all the scenes of a test: each window is an X connection, and Xvfb has few.
inline vtkRenderWindow* SharedWindow()
{
  static vtkNew<vtkRenderWindow> window;
  return window;
}

// A unit square in the xy plane centred at the origin, UVs 0..repeatU along x and 0..1
// along y, with normals, MikkTSpace tangents (1, 0, 0, 1) and dP/du = (1 / repeatU, 0, 0),
// dP/dv = (0, 1, 0). With `displacement` > 0 the points are moved by
// displacement * (h - midLevel) along z, with the displaced surface's analytic normals and
// no tangents: the ground truth.
inline vtkSmartPointer<vtkPolyData> Plane(int resolution, const Bricks* bricks = nullptr,
  double displacement = 0.0, double midLevel = 0.0, double repeatU = 1.0)
{
  vtkNew<vtkPlaneSource> source;
  source->SetOrigin(-0.5, -0.5, 0.0);
  source->SetPoint1(0.5, -0.5, 0.0);
  source->SetPoint2(-0.5, 0.5, 0.0);
  source->SetResolution(resolution, resolution);
  source->Update();
  auto plane = vtkSmartPointer<vtkPolyData>::New();
  plane->DeepCopy(source->GetOutput());
  const vtkIdType n = plane->GetNumberOfPoints();
  vtkNew<vtkFloatArray> normals;
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(n);
  vtkDataArray* tcoords = plane->GetPointData()->GetTCoords();
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double u = repeatU * tcoords->GetComponent(i, 0);
    const double v = tcoords->GetComponent(i, 1);
    tcoords->SetTuple2(i, u, v);
    if (bricks && displacement != 0.0)
    {
      double g[2];
      const double h = bricks->Height(u, v, g);
      double p[3];
      plane->GetPoint(i, p);
      p[2] += displacement * (h - midLevel);
      plane->GetPoints()->SetPoint(i, p);
      double normal[3] = { -displacement * repeatU * g[0], -displacement * g[1], 1.0 };
      vtkMath::Normalize(normal);
      normals->SetTuple(i, normal);
    }
    else
    {
      normals->SetTuple3(i, 0.0, 0.0, 1.0);
    }
  }
  plane->GetPointData()->SetNormals(normals);
  if (bricks && displacement != 0.0)
  {
    return plane;
  }
  auto tangents = AddPointArray(plane, "MikkTSpaceTangents", 4);
  auto dPdu = AddPointArray(plane, "dPdu", 3);
  auto dPdv = AddPointArray(plane, "dPdv", 3);
  for (vtkIdType i = 0; i < n; ++i)
  {
    tangents->SetTuple4(i, 1.0, 0.0, 0.0, 1.0);
    dPdu->SetTuple3(i, 1.0 / repeatU, 0.0, 0.0);
    dPdv->SetTuple3(i, 0.0, 1.0, 0.0);
  }
  return plane;
}

// vtkTexturedSphereSource's sphere (u = longitude / 2 pi, v = latitude from the south
// pole / pi, the texture repeated repeatU x repeatV times) with analytic tangents
// (4-component, w = 1) and unnormalized dP/du, dP/dv.
inline vtkSmartPointer<vtkPolyData> Sphere(
  double radius, int resolution, double repeatU = 1.0, double repeatV = 1.0)
{
  vtkNew<vtkTexturedSphereSource> source;
  source->SetRadius(radius);
  source->SetThetaResolution(2 * resolution);
  source->SetPhiResolution(resolution);
  source->Update();
  auto sphere = vtkSmartPointer<vtkPolyData>::New();
  sphere->DeepCopy(source->GetOutput());
  const vtkIdType n = sphere->GetNumberOfPoints();
  auto tangents = AddPointArray(sphere, "MikkTSpaceTangents", 4);
  auto dPdu = AddPointArray(sphere, "dPdu", 3);
  auto dPdv = AddPointArray(sphere, "dPdv", 3);
  vtkDataArray* tcoords = sphere->GetPointData()->GetTCoords();
  for (vtkIdType i = 0; i < n; ++i)
  {
    // P = r (sin(phi) cos(theta), sin(phi) sin(theta), cos(phi)), theta = 2 pi u,
    // phi = pi (1 - v).
    const double* uv = tcoords->GetTuple2(i);
    const double theta = 2.0 * vtkMath::Pi() * uv[0];
    const double phi = vtkMath::Pi() * (1.0 - uv[1]);
    const double su = 2.0 * vtkMath::Pi() * radius * std::sin(phi);
    const double sv = vtkMath::Pi() * radius;
    double du[3] = { -su * std::sin(theta) / repeatU, su * std::cos(theta) / repeatU, 0.0 };
    double dv[3] = { -sv * std::cos(phi) * std::cos(theta) / repeatV,
      -sv * std::cos(phi) * std::sin(theta) / repeatV, sv * std::sin(phi) / repeatV };
    dPdu->SetTuple(i, du);
    dPdv->SetTuple(i, dv);
    double t[3] = { -std::sin(theta), std::cos(theta), 0.0 };
    tangents->SetTuple4(i, t[0], t[1], t[2], 1.0);
    tcoords->SetTuple2(i, repeatU * uv[0], repeatV * uv[1]);
  }
  return sphere;
}

// A box over the middle of Plane() (|x|, |y| <= 0.25) from z = -0.1 up to half the height
// of a relief HeightScale deep: its top is above the joints and below the bricks' faces.
inline vtkSmartPointer<vtkActor> CrossingBox(double heightScale)
{
  vtkNew<vtkCubeSource> box;
  box->SetBounds(-0.25, 0.25, -0.25, 0.25, -0.1, 0.5 * heightScale);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(box->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}
}

#endif
