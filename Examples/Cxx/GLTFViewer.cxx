// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// GLTFViewer: load a glTF 2.0 asset (.gltf or .glb) with vtkGLTFImporter, switch its
// normal-mapped actors to vtkDetailMappingMapper in MikkTSpace frames
// (vtkDetailMappingGLTFScene), and show it.
//
//   GLTFViewer <file.gltf|file.glb>                      interactive window
//   GLTFViewer <file.gltf|file.glb> --output <file.png>  render offscreen to a file
//   GLTFViewer <file.gltf|file.glb> -V <baseline.png> -T <dir>   regression test
//   --vtk-shading: keep VTK's own normalTex shading (to compare)
#include "ExampleOutput.h"
#include "vtkDetailMappingGLTFScene.h"

#include "vtkGLTFImporter.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"

#include <cstring>
#include <iostream>
#include <string>

int main(int argc, char* argv[])
{
  if (argc < 2 || argv[1][0] == '-')
  {
    std::cerr << "usage: " << argv[0]
              << " <file.gltf|file.glb> [--output file.png] [--vtk-shading] [-V baseline -T dir]\n";
    return EXIT_FAILURE;
  }
  std::string output;
  bool vtkShading = false;
  for (int i = 2; i < argc; ++i)
  {
    if (std::strcmp(argv[i], "--output") == 0 && i + 1 < argc)
    {
      output = argv[i + 1];
    }
    vtkShading = vtkShading || std::strcmp(argv[i], "--vtk-shading") == 0;
  }

  vtkNew<vtkRenderWindow> window;
  window->SetSize(400, 200);
  window->SetMultiSamples(0); // identical pictures on every OpenGL
  if (!output.empty())
  {
    window->SetOffScreenRendering(1);
  }
  vtkNew<vtkGLTFImporter> importer;
  importer->SetFileName(argv[1]);
  importer->SetRenderWindow(window);
  importer->Update();
  vtkRenderer* renderer = importer->GetRenderer();
  if (!renderer || renderer->GetActors()->GetNumberOfItems() == 0)
  {
    std::cerr << argv[1] << ": nothing was imported\n";
    return EXIT_FAILURE;
  }
  if (!vtkShading)
  {
    vtkNew<vtkDetailMappingGLTFScene> scene;
    std::cout << "switched " << scene->Apply(importer.Get())
              << " actor(s) to vtkDetailMappingMapper\n";
  }

  // The file's camera when it has one, else a front view; a light from the upper left
  // when it has none, so that the relief shows.
  vtkDetailMappingGLTFScene::AddDefaultViewAndLight(importer, renderer);
  renderer->SetBackground(0.12, 0.14, 0.18);

  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  window->Render();
  return FinishExample(window, interactor, output, argc, argv);
}
