// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Self-shadowing darkens: under VTK's headlight and under a scene light, with Phong and with
// PBR lighting, the mean intensity of the middle of a relief seen obliquely is lower with
// SelfShadowing on than off (the relief rises between its joints and the light), and no
// pixel gets brighter. Bump mapping under the headlight (parallax techniques find the point
// the eye sees, which the headlight, beside the eye, lights); parallax-occlusion mapping and
// bump mapping under a grazing scene light.
#include "DetailMappingSceneUtilities.h"
#include "DetailMappingTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDetailMappingMapper.h"
#include "vtkLight.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStringArray.h"

#include <cmath>
#include <iostream>
#include <string>

namespace
{
constexpr int Size = 96;

// The mean intensity (0..255) of the middle half of the window, in each direction.
double RegionMean(const dmscene::Pixels& pixels)
{
  double sum = 0.0;
  long count = 0;
  for (int y = Size / 4; y < 3 * Size / 4; ++y)
  {
    for (int x = Size / 4; x < 3 * Size / 4; ++x)
    {
      for (int c = 0; c < 3; ++c)
      {
        sum += pixels[3 * (y * Size + x) + c];
        ++count;
      }
    }
  }
  return sum / count;
}
}

int TestDetailMappingSelfShadowing(int, char*[])
{
  dmtest::Checker check;
  dmscene::Bricks bricks;
  auto height = dmscene::HeightMap(bricks, 128);
  auto plane = dmscene::Plane(1);
  vtkRenderWindow* window = dmscene::SharedWindow();
  window->SetSize(Size, Size);
  window->SetMultiSamples(0);

  struct Case
  {
    bool Headlight;
    bool PBR;
    int Technique;
  };
  const Case cases[] = {
    { true, false, vtkDetailMappingMapper::BUMP },
    { true, true, vtkDetailMappingMapper::BUMP },
    { false, false, vtkDetailMappingMapper::BUMP },
    { false, true, vtkDetailMappingMapper::BUMP },
    { false, false, vtkDetailMappingMapper::PARALLAX_OCCLUSION },
    { false, true, vtkDetailMappingMapper::PARALLAX_OCCLUSION },
  };
  for (const Case& c : cases)
  {
    const std::string name = std::string(c.Headlight ? "headlight" : "scene light") +
      (c.PBR ? ", PBR, " : ", Phong, ") + vtkDetailMappingMapper::GetTechniqueAsString(c.Technique);
    double means[2];
    dmscene::Pixels images[2];
    for (int shadowed = 0; shadowed < 2; ++shadowed)
    {
      vtkNew<vtkRenderer> renderer;
      window->AddRenderer(renderer);
      // The camera 30 degrees above the plane; the scene light 20 degrees above it, from the
      // side.
      vtkCamera* camera = renderer->GetActiveCamera();
      const double elevation = vtkMath::RadiansFromDegrees(30.0);
      camera->SetFocalPoint(0.0, 0.0, 0.0);
      camera->SetPosition(0.0, -1.6 * std::cos(elevation), 1.6 * std::sin(elevation));
      camera->SetViewUp(0.0, 0.0, 1.0);
      camera->SetViewAngle(30.0);
      renderer->ResetCameraClippingRange(-1, 1, -1, 1, -1, 1);
      if (!c.Headlight)
      {
        vtkNew<vtkLight> light;
        light->SetLightTypeToSceneLight();
        light->SetPositional(false);
        const double grazing = vtkMath::RadiansFromDegrees(20.0);
        light->SetPosition(-std::cos(grazing), 0.0, std::sin(grazing));
        light->SetFocalPoint(0.0, 0.0, 0.0);
        renderer->AddLight(light);
      }
      vtkNew<vtkDetailMappingMapper> mapper;
      mapper->SetInputData(plane);
      mapper->SetTechnique(c.Technique);
      mapper->SetHeightMap(height);
      mapper->SetHeightScale(0.05);
      mapper->SetSelfShadowing(shadowed == 1);
      vtkNew<dmtest::MessageCatcher> messages;
      messages->Watch(mapper);
      vtkNew<vtkActor> actor;
      actor->SetMapper(mapper);
      actor->GetProperty()->SetColor(0.9, 0.8, 0.7);
      if (c.PBR)
      {
        actor->GetProperty()->SetInterpolationToPBR();
        actor->GetProperty()->SetRoughness(0.5);
      }
      renderer->AddActor(actor);
      window->Render();
      images[shadowed] = dmscene::Grab(window);
      means[shadowed] = RegionMean(images[shadowed]);
      check(messages->Errors.empty() && messages->Warnings.empty() &&
          mapper->GetFailedSubstitutions()->GetNumberOfValues() == 0 &&
          mapper->GetRenderedTechnique() == c.Technique,
        name + ": rendered without a warning or error");
      window->RemoveRenderer(renderer);
    }
    long brighter = 0;
    for (size_t p = 0; p < images[0].size(); ++p)
    {
      brighter += images[1][p] > images[0][p] + 2;
    }
    std::cout << name << ": region mean " << means[0] << " unshadowed, " << means[1]
              << " shadowed; " << brighter << " brighter channels\n";
    check(means[0] > 20.0, name + ": the region is lit");
    check(means[1] < 0.97 * means[0], name + ": self-shadowing darkens the region by 3 % or more");
    check(brighter == 0, name + ": self-shadowing brightens nothing");
  }
  return check.Result();
}
