// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// TechniqueGallery: every technique of vtkDetailMappingMapper side by side, a labelled
// viewport each, on the brick maps: a flat plane of 32 triangles, lit by a grazing
// directional light and the headlight, the brick colour texture on top.
//
//   TechniqueGallery <data folder>                       interactive window
//   TechniqueGallery <data folder> --output <file.png>   render offscreen to a file
//   TechniqueGallery <data folder> -V <baseline.png> -T <dir>   regression test
// --tile N sets the size of each viewport (default 256; 3 x 3 viewports). Tessellation needs
// VTK 9.4 or newer; before, its viewport shows its fallback, ParallaxOcclusion.
//
// The data folder holds bricks-height.png (16-bit) and bricks-albedo.png (Testing/Data).
#include "ExampleOutput.h"
#include "vtkDetailMappingMapper.h"
#include "vtkHeightMapToNormalMap.h"
#include "vtkOIIOImageReader.h"
#include "vtkTangentFrames.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkTexture.h"

#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

namespace
{
constexpr double HeightScale = 0.05; // world height of h = 1 on the unit plane
constexpr double MidLevel = 1.0;     // the brick faces stay in the plane; mortar sinks

// The camera, the grazing light and the headlight of one viewport.
void SetUpView(vtkRenderer* renderer)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.05, 0.0);
  camera->SetPosition(0.0, -1.05, 0.95); // about 48 degrees from the normal
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetViewAngle(36.0);
  renderer->ResetCameraClippingRange();
  renderer->SetBackground(0.12, 0.13, 0.17);
  renderer->AutomaticLightCreationOff();
  vtkNew<vtkLight> grazing;
  grazing->SetLightTypeToSceneLight();
  grazing->SetPositional(false);
  grazing->SetPosition(-1.0, -0.4, 0.35); // 18 degrees above the plane, from the left
  grazing->SetFocalPoint(0.0, 0.0, 0.0);
  grazing->SetIntensity(0.9);
  vtkNew<vtkLight> headlight;
  headlight->SetLightTypeToHeadlight();
  headlight->SetIntensity(0.35);
  renderer->AddLight(grazing);
  renderer->AddLight(headlight);
}
}

int main(int argc, char* argv[])
{
  if (argc < 2 || argv[1][0] == '-')
  {
    std::cerr << "usage: " << argv[0]
              << " <data folder> [--tile N] [--output file.png] [-V baseline -T dir]\n";
    return EXIT_FAILURE;
  }
  const std::string data = argv[1];
  std::string output;
  int tile = 256;
  for (int i = 2; i + 1 < argc; ++i)
  {
    if (std::strcmp(argv[i], "--output") == 0)
    {
      output = argv[i + 1];
    }
    else if (std::strcmp(argv[i], "--tile") == 0)
    {
      tile = std::max(32, std::atoi(argv[i + 1]));
    }
  }

  // The maps: heights at full precision, the normal map made from them, the colour.
  vtkNew<vtkOIIOImageReader> heights;
  heights->SetFileName((data + "/bricks-height.png").c_str());
  heights->Update();
  vtkNew<vtkOIIOImageReader> albedo;
  albedo->SetFileName((data + "/bricks-albedo.png").c_str());
  albedo->Update();
  if (heights->GetErrorCode() != 0 || albedo->GetErrorCode() != 0)
  {
    return EXIT_FAILURE; // the reader has said why
  }
  vtkNew<vtkHeightMapToNormalMap> normals;
  normals->SetInputConnection(heights->GetOutputPort());
  normals->SetHeightScale(HeightScale);
  normals->SetKernelToSobel();
  normals->SetOutputEncodingToUnsignedChar();
  normals->Update();
  vtkNew<vtkTexture> colour;
  colour->SetInputConnection(albedo->GetOutputPort());
  colour->InterpolateOn();
  colour->MipmapOn();
  colour->RepeatOn();

  // A unit plane of 4 x 4 quads, with MikkTSpace frames and dP/du, dP/dv.
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-0.5, -0.5, 0.0);
  plane->SetPoint1(0.5, -0.5, 0.0);
  plane->SetPoint2(-0.5, 0.5, 0.0);
  plane->SetResolution(4, 4); // 32 triangles: Tessellation divides each edge 64 times at most
  vtkNew<vtkTangentFrames> frames;
  frames->SetInputConnection(plane->GetOutputPort());
  frames->OutputDerivativesOn();
  frames->Update();

  vtkNew<vtkRenderWindow> window;
  window->SetSize(3 * tile, 3 * tile);
  window->SetMultiSamples(0);
  const int techniques[9] = { vtkDetailMappingMapper::NONE, vtkDetailMappingMapper::BUMP,
    vtkDetailMappingMapper::NORMAL_MAP, vtkDetailMappingMapper::PARALLAX,
    vtkDetailMappingMapper::PARALLAX_OFFSET_LIMITED, vtkDetailMappingMapper::STEEP_PARALLAX,
    vtkDetailMappingMapper::RELIEF, vtkDetailMappingMapper::PARALLAX_OCCLUSION,
    vtkDetailMappingMapper::TESSELLATION };
  for (int i = 0; i < 9; ++i)
  {
    vtkNew<vtkDetailMappingMapper> mapper;
    mapper->SetInputData(frames->GetOutput());
    mapper->SetTechnique(techniques[i]);
    mapper->SetHeightMap(heights->GetOutput());
    mapper->SetNormalMap(normals->GetOutput());
    mapper->SetHeightScale(HeightScale);
    mapper->SetMidLevel(MidLevel);
    mapper->SetMaxSteps(48);
    mapper->SetTessellationEdgeLength(2.0); // segments of 2 pixels resolve the bevels
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->SetTexture(colour);
    actor->GetProperty()->SetSpecular(0.15);
    actor->GetProperty()->SetSpecularPower(24.0);

    vtkNew<vtkTextActor> label;
    label->SetInput(vtkDetailMappingMapper::GetTechniqueAsString(techniques[i]));
    label->GetTextProperty()->SetColor(1.0, 1.0, 1.0);
    label->GetTextProperty()->ShadowOn();
    // The text fits a box along the tile's top: the longest name, ParallaxOffsetLimited,
    // fills its width on small tiles, the others its height.
    label->SetTextScaleModeToProp();
    label->SetPosition(0.04 * tile, 0.88 * tile);
    label->SetPosition2(0.92, 0.09);

    vtkNew<vtkRenderer> renderer;
    const int column = i % 3, row = 2 - i / 3;
    renderer->SetViewport(column / 3.0, row / 3.0, (column + 1) / 3.0, (row + 1) / 3.0);
    renderer->AddActor(actor);
    renderer->AddViewProp(label);
    SetUpView(renderer);
    window->AddRenderer(renderer);
  }
  if (!output.empty())
  {
    window->SetOffScreenRendering(1);
  }
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  window->Render();

  return FinishExample(window, interactor, output, argc, argv);
}
