// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// TexturedPlane: read a texture with vtkOIIOImageReader and show it on a plane.
//
//   TexturedPlane <texture>                      interactive window
//   TexturedPlane <texture> --output <file.png>  render offscreen to a file
//   TexturedPlane <texture> -V <baseline.png> -T <dir>   regression test
#include "ExampleOutput.h"
#include "vtkOIIOImageReader.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkTexture.h"

#include <cstring>
#include <iostream>
#include <string>

int main(int argc, char* argv[])
{
  if (argc < 2 || argv[1][0] == '-')
  {
    std::cerr << "usage: " << argv[0] << " <texture> [--output file.png] [-V baseline -T dir]\n";
    return EXIT_FAILURE;
  }
  std::string output;
  for (int i = 2; i + 1 < argc; ++i)
  {
    if (std::strcmp(argv[i], "--output") == 0)
    {
      output = argv[i + 1];
    }
  }

  vtkNew<vtkOIIOImageReader> reader;
  reader->SetFileName(argv[1]);
  reader->Update();
  if (reader->GetErrorCode() != 0)
  {
    return EXIT_FAILURE; // the reader has said why
  }
  int dims[3];
  reader->GetOutput()->GetDimensions(dims);

  // A plane with the picture's aspect ratio; vtkPlaneSource makes texture coordinates.
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-0.5 * dims[0] / dims[1], -0.5, 0.0);
  plane->SetPoint1(0.5 * dims[0] / dims[1], -0.5, 0.0);
  plane->SetPoint2(-0.5 * dims[0] / dims[1], 0.5, 0.0);

  vtkNew<vtkTexture> texture;
  texture->SetInputConnection(reader->GetOutputPort());
  texture->InterpolateOn();
  texture->MipmapOn();

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->SetTexture(texture);
  actor->GetProperty()->SetDiffuse(0.9);
  actor->GetProperty()->SetAmbient(0.1);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(0.12, 0.14, 0.18);
  renderer->GetActiveCamera()->SetPosition(0.0, -1.25, 1.7);
  renderer->GetActiveCamera()->SetFocalPoint(0.0, 0.0, 0.0);
  renderer->GetActiveCamera()->SetViewUp(0.0, 1.0, 0.0);
  renderer->ResetCameraClippingRange();

  vtkNew<vtkRenderWindow> window;
  window->SetSize(300, 300);
  window->AddRenderer(renderer);
  window->SetMultiSamples(0); // identical pictures on every OpenGL
  if (!output.empty())
  {
    window->SetOffScreenRendering(1);
  }
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  window->Render();

  return FinishExample(window, interactor, output, argc, argv);
}
