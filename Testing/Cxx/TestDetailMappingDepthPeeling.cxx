// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Depth correction under depth peeling: a translucent plane with parallax-occlusion mapping
// and depth correction, and a translucent box whose top lies at half the relief's height.
// Over the bricks the relief is in front of the box top, in the joints behind it; the peels
// must sort the two as the opaque depths do, which they do only when they compare the
// corrected depth rather than the polygon's.
//
// Measured with flat colours (ambient only): the plane orange, the box blue, both at
// opacity 0.5, so that whichever is in front dominates a pixel's colour. Then the baseline:
// the same scene lit, under a grazing light and the headlight.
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

namespace
{
constexpr int Size = 300;
constexpr double HeightScale = 0.05;

struct Options
{
  bool Plane = true;
  bool Box = true;
  double Opacity = 0.5;
  bool Lit = false;
};

// The scene in a renderer with depth peeling.
vtkSmartPointer<vtkRenderer> MakeScene(vtkPolyData* plane, vtkImageData* height,
  const Options& options, dmtest::MessageCatcher* messages)
{
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetBackground(0.0, 0.0, 0.0);
  renderer->SetUseDepthPeeling(true);
  renderer->SetMaximumNumberOfPeels(8);
  renderer->SetOcclusionRatio(0.0);
  auto look = [&options](vtkProperty* property, double r, double g, double b)
  {
    property->SetColor(r, g, b);
    property->SetOpacity(options.Opacity);
    if (!options.Lit)
    {
      property->SetAmbient(1.0);
      property->SetDiffuse(0.0);
      property->SetSpecular(0.0);
    }
    else
    {
      property->SetSpecular(0.25);
      property->SetSpecularPower(25.0);
    }
  };

  vtkNew<vtkDetailMappingMapper> mapper;
  mapper->SetInputData(plane);
  mapper->SetTechniqueToParallaxOcclusion();
  mapper->SetHeightMap(height);
  mapper->SetHeightScale(HeightScale);
  mapper->DepthCorrectionOn();
  messages->Watch(mapper);
  vtkNew<vtkActor> planeActor;
  planeActor->SetMapper(mapper);
  look(planeActor->GetProperty(), 1.0, 0.5, 0.0);
  if (options.Plane)
  {
    renderer->AddActor(planeActor);
  }

  // Back faces culled: a pixel of the box shows one of its faces, the top or the front.
  vtkSmartPointer<vtkActor> boxActor = dmscene::CrossingBox(HeightScale);
  look(boxActor->GetProperty(), 0.0, 0.5, 1.0);
  boxActor->GetProperty()->BackfaceCullingOn();
  if (options.Box)
  {
    renderer->AddActor(boxActor);
  }

  if (options.Lit)
  {
    vtkNew<vtkLight> grazing;
    grazing->SetLightTypeToSceneLight();
    grazing->SetPositional(false);
    grazing->SetPosition(-1.0, -0.5, 0.3);
    grazing->SetFocalPoint(0.0, 0.0, 0.0);
    renderer->AddLight(grazing);
    vtkNew<vtkLight> headlight;
    headlight->SetLightTypeToHeadlight();
    headlight->SetIntensity(0.4);
    renderer->AddLight(headlight);
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(0.0, -1.1, 0.8);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetViewAngle(30.0);
  renderer->ResetCameraClippingRange(-1, 1, -1, 1, -1, 1);
  return renderer;
}

// The pixels of the scene rendered alone in `window`; `peeled`: whether it used depth
// peeling.
dmscene::Pixels Render(vtkRenderWindow* window, vtkPolyData* plane, vtkImageData* height,
  const Options& options, dmtest::MessageCatcher* messages, bool& peeled)
{
  vtkSmartPointer<vtkRenderer> renderer = MakeScene(plane, height, options, messages);
  window->AddRenderer(renderer);
  window->Render();
  peeled = renderer->GetLastRenderingUsedDepthPeeling();
  dmscene::Pixels pixels = dmscene::Grab(window);
  window->RemoveRenderer(renderer);
  return pixels;
}
}

int TestDetailMappingDepthPeeling(int argc, char* argv[])
{
  dmtest::Checker check;
  dmscene::Bricks bricks;
  auto height = dmscene::HeightMap(bricks, 256);
  auto plane = dmscene::Plane(1);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(Size, Size);
  window->SetMultiSamples(0);
  window->SetAlphaBitPlanes(1);
  vtkNew<dmtest::MessageCatcher> messages;

  // Which of the two is in front, from opaque renders; where the box is, from the box alone.
  bool peeled = false;
  Options opaque;
  opaque.Opacity = 1.0;
  const dmscene::Pixels depths = Render(window, plane, height, opaque, messages, peeled);
  Options boxAlone = opaque;
  boxAlone.Plane = false;
  const dmscene::Pixels box = Render(window, plane, height, boxAlone, messages, peeled);
  const dmscene::Pixels translucent = Render(window, plane, height, Options(), messages, peeled);
  check(peeled, "the translucent render used depth peeling");

  // Box in front: blue over orange (0.25, 0.25, 0.5); relief in front: (0.5, 0.25, 0.25).
  long footprint = 0;
  long reliefInFront = 0;
  long agree = 0;
  long agreeReliefInFront = 0;
  for (size_t p = 0; p < box.size(); p += 3)
  {
    if (box[p] + box[p + 1] + box[p + 2] == 0)
    {
      continue;
    }
    ++footprint;
    const bool boxInFront = depths[p + 2] > depths[p];
    const bool boxInFrontPeeled = translucent[p + 2] > translucent[p];
    reliefInFront += !boxInFront;
    agree += boxInFront == boxInFrontPeeled;
    agreeReliefInFront += !boxInFront && !boxInFrontPeeled;
  }
  const double agreement = static_cast<double>(agree) / std::max(footprint, 1L);
  const double reliefShare = static_cast<double>(reliefInFront) / std::max(footprint, 1L);
  const double reliefAgreement =
    static_cast<double>(agreeReliefInFront) / std::max(reliefInFront, 1L);
  std::cout << "box pixels " << footprint << ", relief in front of the box at " << reliefShare
            << " of them; the peels sort as the opaque depths at " << agreement
            << " (where the relief is in front: " << reliefAgreement << ")\n";
  check(footprint > 0.05 * Size * Size, "the box is in view");
  check(reliefShare > 0.2, "the relief rises in front of the box top over the bricks");
  check(agreement > 0.98, "the peels sort the box and the relief as the opaque depths do");
  check(reliefAgreement > 0.95, "the peels put the relief in front where it is in front");

  Options lit;
  lit.Opacity = 0.6;
  lit.Lit = true;
  vtkSmartPointer<vtkRenderer> renderer = MakeScene(plane, height, lit, messages);
  window->AddRenderer(renderer);
  window->Render();
  check(renderer->GetLastRenderingUsedDepthPeeling(), "the lit render used depth peeling");
  dmtest::CheckNoMessages(check, *messages);
  const int result = vtkRegressionTestImage(window);
  check(result != vtkRegressionTester::FAILED, "the image matches its baseline");
  return check.Result();
}
