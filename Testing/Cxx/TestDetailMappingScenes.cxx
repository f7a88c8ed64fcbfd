// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// vtkDetailMappingMapper inside the rest of VTK, in a 4 x 3 grid:
//   a sphere with parallax-occlusion mapping under an actor texture (the brick colours,
//   which must stay on the displaced bricks);  a sphere with normal mapping and scalar
//   colouring;  a sphere with bump mapping under two coloured lights;  a plane with POM and
//   PBR interpolation, the brick colours as albedoTex;
//   a plane with relief mapping under a positional light and a parallel camera;  a plane with
//   an object-space normal map, seen from below;  POM under a grazing light without and with
//   self-shadowing;
//   POM with depth correction and a box that crosses the relief (its top hides in the joints,
//   not under the bricks);  POM under PBR and a grazing light without and with
//   self-shadowing;  a PBR sphere with relief mapping and self-shadowing under a directional
//   and a positional light.
#include "DetailMappingSceneUtilities.h"
#include "DetailMappingTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDetailMappingMapper.h"
#include "vtkElevationFilter.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTexture.h"

namespace
{
constexpr int Tile = 100;
constexpr int Columns = 4;
constexpr int Rows = 3;
constexpr double HeightScale = 0.05;

vtkSmartPointer<vtkRenderer> AddView(vtkRenderWindow* window, int index)
{
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  const int column = index % Columns;
  const int row = Rows - 1 - index / Columns;
  renderer->SetViewport(static_cast<double>(column) / Columns, static_cast<double>(row) / Rows,
    static_cast<double>(column + 1) / Columns, static_cast<double>(row + 1) / Rows);
  renderer->SetBackground(0.1, 0.1, 0.15);
  window->AddRenderer(renderer);
  return renderer;
}

void AddLight(vtkRenderer* renderer, double x, double y, double z, double r, double g, double b,
  bool positional = false)
{
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->SetPositional(positional);
  light->SetConeAngle(180.0);
  light->SetPosition(x, y, z);
  light->SetFocalPoint(0.0, 0.0, 0.0);
  light->SetColor(r, g, b);
  renderer->AddLight(light);
}

void LookAt(vtkRenderer* renderer, double x, double y, double z)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(x, y, z);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetViewAngle(30.0);
  renderer->ResetCameraClippingRange(-1, 1, -1, 1, -1, 1);
}

// Brick red on the bricks, grey in the joints: the albedo that goes with the height map.
vtkSmartPointer<vtkImageData> Albedo(const dmscene::Bricks& bricks, int size)
{
  return dmscene::Map(size, VTK_UNSIGNED_CHAR, 3,
    [&](double u, double v, double* c)
    {
      const double h = bricks.Height(u, v);
      const double brick[3] = { 0.78, 0.35, 0.24 };
      const double mortar[3] = { 0.82, 0.82, 0.78 };
      for (int k = 0; k < 3; ++k)
      {
        c[k] = mortar[k] + h * (brick[k] - mortar[k]);
      }
    });
}
}

int TestDetailMappingScenes(int argc, char* argv[])
{
  dmtest::Checker check;
  dmscene::Bricks bricks;
  auto height = dmscene::HeightMap(bricks, 256);
  auto normal = dmscene::NormalMap(bricks, 256, HeightScale, 1.0, 1.0);
  auto plane = dmscene::Plane(1);
  auto sphere = dmscene::Sphere(0.5, 48, 4.0, 2.0);
  vtkNew<vtkTexture> albedo;
  albedo->SetInputData(Albedo(bricks, 256));
  albedo->InterpolateOn();
  albedo->RepeatOn();
  albedo->MipmapOn();

  vtkNew<vtkRenderWindow> window;
  window->SetSize(Columns * Tile, Rows * Tile);
  window->SetMultiSamples(0);
  vtkNew<dmtest::MessageCatcher> messages;
  std::vector<vtkSmartPointer<vtkDetailMappingMapper>> mappers;
  auto add = [&](vtkRenderer* renderer, vtkPolyData* mesh, int technique, double scale)
  {
    auto mapper = vtkSmartPointer<vtkDetailMappingMapper>::New();
    mapper->SetInputData(mesh);
    mapper->SetTechnique(technique);
    mapper->SetHeightMap(height);
    mapper->SetHeightScale(scale);
    mapper->ScalarVisibilityOff();
    messages->Watch(mapper);
    mappers.push_back(mapper);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(0.85, 0.6, 0.45);
    actor->GetProperty()->SetSpecular(0.25);
    actor->GetProperty()->SetSpecularPower(25.0);
    renderer->AddActor(actor);
    return std::make_pair(mapper, vtkSmartPointer<vtkActor>(actor));
  };

  // Sphere, POM, actor texture.
  {
    auto renderer = AddView(window, 0);
    auto added = add(renderer, sphere, vtkDetailMappingMapper::PARALLAX_OCCLUSION, 0.03);
    added.second->SetTexture(albedo);
    added.second->GetProperty()->SetColor(1.0, 1.0, 1.0);
    AddLight(renderer, -1.0, -0.6, 0.4, 1.0, 1.0, 1.0);
    LookAt(renderer, 0.0, -2.2, 0.5);
  }
  // Sphere, normal map, scalar colouring.
  {
    auto renderer = AddView(window, 1);
    vtkNew<vtkElevationFilter> elevation;
    elevation->SetInputData(sphere);
    elevation->SetLowPoint(0.0, 0.0, -0.5);
    elevation->SetHighPoint(0.0, 0.0, 0.5);
    elevation->Update();
    auto added =
      add(renderer, elevation->GetPolyDataOutput(), vtkDetailMappingMapper::NORMAL_MAP, 0.03);
    added.first->SetNormalMap(normal);
    added.first->ScalarVisibilityOn();
    AddLight(renderer, -1.0, -0.6, 0.4, 1.0, 1.0, 1.0);
    LookAt(renderer, 0.0, -2.2, 0.5);
  }
  // Sphere, bump, two coloured lights.
  {
    auto renderer = AddView(window, 2);
    add(renderer, sphere, vtkDetailMappingMapper::BUMP, 0.03);
    AddLight(renderer, -1.0, -0.5, 0.3, 1.0, 0.6, 0.4);
    AddLight(renderer, 1.0, -0.5, 0.3, 0.4, 0.6, 1.0);
    LookAt(renderer, 0.0, -2.2, 0.5);
  }
  // Plane, POM, PBR with the brick colours as its base colour texture (albedoTex).
  {
    auto renderer = AddView(window, 3);
    auto added = add(renderer, plane, vtkDetailMappingMapper::PARALLAX_OCCLUSION, HeightScale);
    added.second->GetProperty()->SetInterpolationToPBR();
    added.second->GetProperty()->SetColor(1.0, 1.0, 1.0);
    vtkNew<vtkTexture> baseColor;
    baseColor->SetInputData(albedo->GetInput());
    baseColor->InterpolateOn();
    baseColor->RepeatOn();
    baseColor->MipmapOn();
    baseColor->UseSRGBColorSpaceOn(); // VTK 9.1 reads albedoTex only when it is sRGB
    added.second->GetProperty()->SetBaseColorTexture(baseColor);
    added.second->GetProperty()->SetMetallic(0.0);
    added.second->GetProperty()->SetRoughness(0.45);
    AddLight(renderer, -1.0, -0.5, 0.3, 1.0, 1.0, 1.0);
    LookAt(renderer, 0.0, -1.3, 0.9);
  }
  // Plane, relief, positional light, parallel camera.
  {
    auto renderer = AddView(window, 4);
    add(renderer, plane, vtkDetailMappingMapper::RELIEF, HeightScale);
    AddLight(renderer, -0.4, -0.3, 0.15, 1.0, 1.0, 0.9, true);
    LookAt(renderer, 0.0, -1.3, 0.9);
    renderer->GetActiveCamera()->ParallelProjectionOn();
    renderer->GetActiveCamera()->SetParallelScale(0.42);
  }
  // Plane, object-space normal map (for this plane the same as the tangent-space one),
  // seen from below.
  {
    auto renderer = AddView(window, 5);
    auto added = add(renderer, plane, vtkDetailMappingMapper::NORMAL_MAP, HeightScale);
    added.first->SetNormalMap(normal);
    added.first->SetNormalSpaceToObject();
    AddLight(renderer, -1.0, -0.5, -0.3, 1.0, 1.0, 1.0);
    LookAt(renderer, 0.0, -1.3, -0.9);
  }
  // POM under a grazing light, without and with self-shadowing.
  for (int shadowed = 0; shadowed < 2; ++shadowed)
  {
    auto renderer = AddView(window, 6 + shadowed);
    auto added = add(renderer, plane, vtkDetailMappingMapper::PARALLAX_OCCLUSION, HeightScale);
    added.first->SetSelfShadowing(shadowed == 1);
    AddLight(renderer, -0.6, 0.8, 0.45, 1.0, 1.0, 1.0);
    LookAt(renderer, 0.0, -1.3, 0.9);
  }
  // POM with depth correction, and a flat box whose top is at half the relief's height.
  {
    auto renderer = AddView(window, 8);
    auto added = add(renderer, plane, vtkDetailMappingMapper::PARALLAX_OCCLUSION, HeightScale);
    added.first->DepthCorrectionOn();
    vtkSmartPointer<vtkActor> boxActor = dmscene::CrossingBox(HeightScale);
    boxActor->GetProperty()->SetColor(0.3, 0.5, 0.9);
    renderer->AddActor(boxActor);
    AddLight(renderer, -1.0, -0.5, 0.3, 1.0, 1.0, 1.0);
    LookAt(renderer, 0.0, -1.3, 0.9);
  }
  // POM under PBR and a grazing light, without and with self-shadowing.
  for (int shadowed = 0; shadowed < 2; ++shadowed)
  {
    auto renderer = AddView(window, 9 + shadowed);
    auto added = add(renderer, plane, vtkDetailMappingMapper::PARALLAX_OCCLUSION, HeightScale);
    added.first->SetSelfShadowing(shadowed == 1);
    added.second->GetProperty()->SetInterpolationToPBR();
    added.second->GetProperty()->SetMetallic(0.0);
    added.second->GetProperty()->SetRoughness(0.45);
    AddLight(renderer, -1.0, 0.25, 0.3, 1.0, 1.0, 1.0);
    LookAt(renderer, 0.0, -1.3, 0.9);
  }
  // A PBR sphere, relief mapping and self-shadowing, a directional and a positional light.
  {
    auto renderer = AddView(window, 11);
    auto added = add(renderer, sphere, vtkDetailMappingMapper::RELIEF, 0.03);
    added.first->SelfShadowingOn();
    added.second->GetProperty()->SetInterpolationToPBR();
    added.second->GetProperty()->SetMetallic(0.0);
    added.second->GetProperty()->SetRoughness(0.45);
    AddLight(renderer, -1.0, -0.6, 0.4, 1.0, 0.75, 0.55);
    AddLight(renderer, 0.8, -0.9, 0.2, 0.55, 0.7, 1.0, true);
    LookAt(renderer, 0.0, -2.2, 0.5);
  }
  window->Render();

  for (auto& mapper : mappers)
  {
    check(mapper->GetRenderedTechnique() == mapper->GetTechnique(),
      std::string(vtkDetailMappingMapper::GetTechniqueAsString(mapper->GetTechnique())) +
        " rendered as itself");
  }
  dmtest::CheckNoMessages(check, *messages);
  const int image = vtkRegressionTestImage(window);
  check(image != vtkRegressionTester::FAILED, "the image matches its baseline");
  return check.Result();
}
