// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Every technique of vtkDetailMappingMapper side by side on the brick scene, in a 3 x 3 grid:
//   None            Bump                 NormalMap
//   Parallax        ParallaxOffsetLimited SteepParallax
//   Relief          ParallaxOcclusion    true displacement (a 256 x 256 displaced plane)
// A grazing directional light from the left and the headlight. Besides the baseline, each
// technique must render without fallback or warning, and must differ from plain shading.
#include "DetailMappingSceneUtilities.h"
#include "DetailMappingTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDetailMappingMapper.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>

namespace
{
constexpr int Tile = 130;
constexpr double HeightScale = 0.06;

void SetUpView(vtkRenderer* renderer, int index)
{
  const int column = index % 3;
  const int row = 2 - index / 3;
  renderer->SetViewport(column / 3.0, row / 3.0, (column + 1) / 3.0, (row + 1) / 3.0);
  renderer->SetBackground(0.1, 0.1, 0.15);
  vtkCamera* camera = renderer->GetActiveCamera();
  // 60 degrees from the normal, looking along +y at the middle of the plane.
  const double distance = 1.5;
  const double angle = vtkMath::RadiansFromDegrees(60.0);
  camera->SetFocalPoint(0.0, 0.05, 0.0);
  camera->SetPosition(0.0, 0.05 - distance * std::sin(angle), distance * std::cos(angle));
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetViewAngle(30.0);
  renderer->ResetCameraClippingRange();
  vtkNew<vtkLight> grazing;
  grazing->SetLightTypeToSceneLight();
  grazing->SetPositional(false);
  grazing->SetPosition(-1.0, -0.5, 0.3); // 15 degrees above the plane, from the front left
  grazing->SetFocalPoint(0.0, 0.0, 0.0);
  grazing->SetIntensity(1.0);
  renderer->AddLight(grazing);
  vtkNew<vtkLight> headlight;
  headlight->SetLightTypeToHeadlight();
  headlight->SetIntensity(0.4);
  renderer->AddLight(headlight);
}

// Mean absolute difference of two viewports' RGB, 0..255.
double Difference(vtkUnsignedCharArray* pixels, int width, int a, int b)
{
  double sum = 0.0;
  for (int y = 0; y < Tile; ++y)
  {
    for (int x = 0; x < Tile; ++x)
    {
      const int ya = (2 - a / 3) * Tile + y, xa = (a % 3) * Tile + x;
      const int yb = (2 - b / 3) * Tile + y, xb = (b % 3) * Tile + x;
      for (int c = 0; c < 3; ++c)
      {
        sum += std::abs(pixels->GetValue(3 * (ya * width + xa) + c) -
          pixels->GetValue(3 * (yb * width + xb) + c));
      }
    }
  }
  return sum / (3.0 * Tile * Tile);
}
}

int TestDetailMappingTechniques(int argc, char* argv[])
{
  dmtest::Checker check;
  dmscene::Bricks bricks;
  auto height = dmscene::HeightMap(bricks, 256);
  auto normal = dmscene::NormalMap(bricks, 256, HeightScale, 1.0, 1.0);
  auto plane = dmscene::Plane(1);
  auto displaced = dmscene::Plane(256, &bricks, HeightScale);

  vtkNew<vtkRenderWindow> window;
  window->SetSize(3 * Tile, 3 * Tile);
  window->SetMultiSamples(0);
  vtkNew<dmtest::MessageCatcher> messages;
  vtkSmartPointer<vtkDetailMappingMapper> mappers[9];
  for (int i = 0; i < 9; ++i)
  {
    mappers[i] = vtkSmartPointer<vtkDetailMappingMapper>::New();
    mappers[i]->SetInputData(i < 8 ? plane : displaced);
    mappers[i]->SetTechnique(i < 8 ? i : vtkDetailMappingMapper::NONE);
    mappers[i]->SetHeightMap(height);
    mappers[i]->SetNormalMap(i == vtkDetailMappingMapper::NORMAL_MAP ? normal.Get() : nullptr);
    mappers[i]->SetHeightScale(HeightScale);
    messages->Watch(mappers[i]);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mappers[i]);
    actor->GetProperty()->SetColor(0.8, 0.55, 0.4);
    actor->GetProperty()->SetSpecular(0.2);
    actor->GetProperty()->SetSpecularPower(20.0);
    vtkNew<vtkRenderer> renderer;
    renderer->AddActor(actor);
    SetUpView(renderer, i);
    window->AddRenderer(renderer);
  }
  window->Render();

  for (int i = 1; i < 8; ++i)
  {
    check(mappers[i]->GetRenderedTechnique() == i,
      std::string(vtkDetailMappingMapper::GetTechniqueAsString(i)) + " rendered as itself");
  }
  dmtest::CheckNoMessages(check, *messages);

  vtkNew<vtkUnsignedCharArray> pixels;
  window->GetPixelData(0, 0, 3 * Tile - 1, 3 * Tile - 1, 1, pixels);
  for (int i = 1; i < 9; ++i)
  {
    const double d = Difference(pixels, 3 * Tile, 0, i);
    std::cout << vtkDetailMappingMapper::GetTechniqueAsString(i < 8 ? i : 0)
              << (i < 8 ? "" : " (true displacement)") << " differs from None by " << d << "\n";
    check(d > 2.0, "viewport " + std::to_string(i) + " differs from plain shading");
  }
  std::cout << "Bump vs NormalMap: " << Difference(pixels, 3 * Tile, 1, 2) << "\n";
  std::cout << "Parallax vs NormalMap: " << Difference(pixels, 3 * Tile, 3, 2) << "\n";
  std::cout << "POM vs Relief: " << Difference(pixels, 3 * Tile, 7, 6) << "\n";
  std::cout << "POM vs truth: " << Difference(pixels, 3 * Tile, 7, 8) << "\n";
  std::cout << "NormalMap vs truth: " << Difference(pixels, 3 * Tile, 2, 8) << "\n";

  const int image = vtkRegressionTestImage(window);
  check(image != vtkRegressionTester::FAILED, "the image matches its baseline");
  return check.Result();
}
