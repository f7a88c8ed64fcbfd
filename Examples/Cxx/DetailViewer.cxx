// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// DetailViewer: an interactive look at vtkDetailMappingMapper on a brick-mapped sphere.
//
//   DetailViewer <data folder>
//
// Keys: n / b   next / previous technique      1 .. 9  a technique by number
//       + / -   HeightScale up / down (x 1.25) s       self-shadowing on / off
//       the usual VTK trackball keys and mouse (r resets the camera, q quits).
// For tests and scripts: --keys "<characters>" types them before the first frame,
// --output <file.png> renders offscreen to a file, -V <baseline> -T <dir> compares.
//
// The data folder holds bricks-height.png and bricks-albedo.png (Testing/Data).
#include "ExampleOutput.h"
#include "vtkDetailMappingMapper.h"
#include "vtkHeightMapToNormalMap.h"
#include "vtkOIIOImageReader.h"
#include "vtkTangentFrames.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkTexture.h"
#include "vtkTexturedSphereSource.h"

#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

namespace
{
constexpr int Techniques[9] = { vtkDetailMappingMapper::NONE, vtkDetailMappingMapper::BUMP,
  vtkDetailMappingMapper::NORMAL_MAP, vtkDetailMappingMapper::PARALLAX,
  vtkDetailMappingMapper::PARALLAX_OFFSET_LIMITED, vtkDetailMappingMapper::STEEP_PARALLAX,
  vtkDetailMappingMapper::RELIEF, vtkDetailMappingMapper::PARALLAX_OCCLUSION,
  vtkDetailMappingMapper::TESSELLATION };
}

// The trackball camera, plus the viewer's keys.
class DetailViewerStyle : public vtkInteractorStyleTrackballCamera
{
public:
  static DetailViewerStyle* New();
  vtkTypeMacro(DetailViewerStyle, vtkInteractorStyleTrackballCamera);

  vtkDetailMappingMapper* Mapper = nullptr;
  vtkTextActor* Label = nullptr;
  int Current = 7;

  // Applies one key; true if it was one of the viewer's.
  bool Key(char key)
  {
    if (key == 'n' || key == 'b')
    {
      const int count = static_cast<int>(sizeof(Techniques) / sizeof(Techniques[0]));
      this->Current = (this->Current + (key == 'n' ? 1 : count - 1)) % count;
    }
    else if (key >= '1' && key <= '9')
    {
      this->Current = key - '1';
    }
    else if (key == '+' || key == '=' || key == '-')
    {
      const double factor = key == '-' ? 1.0 / 1.25 : 1.25;
      this->Mapper->SetHeightScale(this->Mapper->GetHeightScale() * factor);
    }
    else if (key == 's')
    {
      this->Mapper->SetSelfShadowing(!this->Mapper->GetSelfShadowing());
    }
    else
    {
      return false;
    }
    this->Mapper->SetTechnique(Techniques[this->Current]);
    this->UpdateLabel();
    return true;
  }

  void UpdateLabel()
  {
    char text[160];
    std::snprintf(text, sizeof(text), "%d %s   HeightScale %.4f%s\nkeys: n b 1-9 + - s",
      this->Current + 1, vtkDetailMappingMapper::GetTechniqueAsString(Techniques[this->Current]),
      this->Mapper->GetHeightScale(), this->Mapper->GetSelfShadowing() ? "   shadows" : "");
    this->Label->SetInput(text);
  }

  void OnChar() override
  {
    if (this->Key(this->Interactor->GetKeyCode()))
    {
      this->Interactor->Render();
      return;
    }
    this->Superclass::OnChar();
  }
};
vtkStandardNewMacro(DetailViewerStyle);

int main(int argc, char* argv[])
{
  if (argc < 2 || argv[1][0] == '-')
  {
    std::cerr << "usage: " << argv[0]
              << " <data folder> [--keys chars] [--output file.png] [-V baseline -T dir]\n";
    return EXIT_FAILURE;
  }
  const std::string data = argv[1];
  std::string output, keys;
  for (int i = 2; i + 1 < argc; ++i)
  {
    if (std::strcmp(argv[i], "--output") == 0)
    {
      output = argv[i + 1];
    }
    else if (std::strcmp(argv[i], "--keys") == 0)
    {
      keys = argv[i + 1];
    }
  }

  vtkNew<vtkOIIOImageReader> heights, albedo;
  heights->SetFileName((data + "/bricks-height.png").c_str());
  albedo->SetFileName((data + "/bricks-albedo.png").c_str());
  heights->Update();
  albedo->Update();
  if (heights->GetErrorCode() != 0 || albedo->GetErrorCode() != 0)
  {
    return EXIT_FAILURE; // the reader has said why
  }
  // The sphere: radius 0.5, the bricks repeated 4 x 2 times round it.
  const double heightScale = 0.015;
  vtkNew<vtkTexturedSphereSource> sphere;
  sphere->SetThetaResolution(64);
  sphere->SetPhiResolution(32);
  sphere->Update();
  vtkDataArray* uv = sphere->GetOutput()->GetPointData()->GetTCoords();
  for (vtkIdType p = 0; p < uv->GetNumberOfTuples(); ++p)
  {
    uv->SetComponent(p, 0, 4.0 * uv->GetComponent(p, 0));
    uv->SetComponent(p, 1, 2.0 * uv->GetComponent(p, 1));
  }
  vtkNew<vtkTangentFrames> frames;
  frames->SetInputData(sphere->GetOutput());
  frames->OutputDerivativesOn();
  frames->Update();
  // The normal map of the same surface: one brick tile spans a quarter of the equator.
  const double tile = 3.14159265358979323846 * 2.0 * 0.5 / 4.0;
  vtkNew<vtkHeightMapToNormalMap> normals;
  normals->SetInputConnection(heights->GetOutputPort());
  normals->SetHeightScale(heightScale);
  normals->SetSurfaceSize(tile, tile);
  normals->SetKernelToSobel();
  normals->Update();

  vtkNew<vtkDetailMappingMapper> mapper;
  mapper->SetInputData(frames->GetOutput());
  mapper->SetHeightMap(heights->GetOutput());
  mapper->SetNormalMap(normals->GetOutput());
  mapper->SetHeightScale(heightScale);
  mapper->SetMidLevel(1.0);
  mapper->SetMaxSteps(48);
  vtkNew<vtkTexture> colour;
  colour->SetInputConnection(albedo->GetOutputPort());
  colour->InterpolateOn();
  colour->MipmapOn();
  colour->RepeatOn();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->SetTexture(colour);
  actor->RotateX(-70.0); // poles away from the camera
  actor->GetProperty()->SetSpecular(0.15);
  actor->GetProperty()->SetSpecularPower(24.0);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(0.12, 0.13, 0.17);
  renderer->AutomaticLightCreationOff();
  vtkNew<vtkLight> grazing, headlight;
  grazing->SetLightTypeToSceneLight();
  grazing->SetPositional(false);
  grazing->SetPosition(-1.0, 0.5, 0.6);
  grazing->SetFocalPoint(0.0, 0.0, 0.0);
  grazing->SetIntensity(0.9);
  headlight->SetLightTypeToHeadlight();
  headlight->SetIntensity(0.35);
  renderer->AddLight(grazing);
  renderer->AddLight(headlight);
  renderer->GetActiveCamera()->SetPosition(0.0, 0.0, 2.2);
  renderer->GetActiveCamera()->SetFocalPoint(0.0, 0.0, 0.0);
  renderer->ResetCameraClippingRange();
  vtkNew<vtkTextActor> label;
  label->GetTextProperty()->SetFontSize(14);
  label->GetTextProperty()->ShadowOn();
  label->SetPosition(8, 8);
  renderer->AddViewProp(label);

  vtkNew<vtkRenderWindow> window;
  window->SetSize(400, 400);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  if (!output.empty())
  {
    window->SetOffScreenRendering(1);
  }
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  vtkNew<DetailViewerStyle> style;
  style->Mapper = mapper;
  style->Label = label;
  interactor->SetInteractorStyle(style);
  mapper->SetTechnique(Techniques[style->Current]);
  style->UpdateLabel();
  for (char key : keys)
  {
    style->Key(key);
  }
  window->Render();

  return FinishExample(window, interactor, output, argc, argv);
}
