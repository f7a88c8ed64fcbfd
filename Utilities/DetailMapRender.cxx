// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// detailmap render: a glTF 2.0 asset rendered headless to an image, its normal-mapped actors
// switched to vtkDetailMappingMapper in MikkTSpace frames (vtkDetailMappingGLTFScene).
#include "DetailMapCommands.h"
#include "DetailMapFailure.h"
#include "DetailMapProgress.h"

#include "vtkDetailMappingGLTFScene.h"
#include "vtkOIIOImageWriter.h"

#include "vtkActorCollection.h"
#include "vtkGLTFImporter.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkWindowToImageFilter.h"

#include <vtksys/SystemTools.hxx>

#include <cstdio>

namespace detailmap
{
namespace
{
const char* const Usage =
  "usage: detailmap render IN OUT [--size W H] [--vtk-shading]\n"
  "Renders the glTF 2.0 asset IN (.gltf or .glb) offscreen to the image OUT, every actor with\n"
  "a normal texture drawn by vtkDetailMappingMapper in MikkTSpace frames. The file's camera\n"
  "and lights when it has them, else a front view lit from the upper left.\n"
  "  --size W H      image size (default 400 200)\n"
  "  --vtk-shading   keep VTK's own normal mapping, to compare\n";

int Run(const Arguments& args)
{
  args.RequirePositional(2, "render takes IN and OUT");
  const int width = args.IntegerInRange("--size", 400, 1, 16384);
  const int height = args.Has("--size") ? args.Integer("--size", 200, 1) : 200;
  if (height < 1 || height > 16384)
  {
    ThrowUsage("--size is 1 to 16384");
  }
  if (!vtksys::SystemTools::FileExists(args.Positional[0], true))
  {
    throw Failure(args.Positional[0] + ": no such file");
  }
  Watch imported("render");
  Watch watch("render");

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(width, height);
  vtkNew<vtkGLTFImporter> importer;
  imported.OnMessages(importer);
  importer->SetFileName(args.Positional[0].c_str());
  importer->SetRenderWindow(window);
  importer->Update();
  vtkRenderer* renderer = importer->GetRenderer();
  vtkNew<vtkDetailMappingGLTFScene> scene;
  watch.OnMessages(scene);
  if (!args.Has("--vtk-shading"))
  {
    scene->Apply(importer.Get());
    watch.Check(); // the file's problems, named
  }
  if (!renderer || renderer->GetActors()->GetNumberOfItems() == 0)
  {
    try
    {
      imported.Check();
    }
    catch (const Failure& failure)
    {
      throw Failure(args.Positional[0] + ": nothing was imported (" + failure.what() + ")");
    }
    throw Failure(args.Positional[0] + ": nothing was imported");
  }
  std::fprintf(stderr, "render: %d actor(s) drawn by vtkDetailMappingMapper\n",
    scene->GetNumberOfSwitchedActors());

  vtkDetailMappingGLTFScene::AddDefaultViewAndLight(importer, renderer);
  renderer->SetBackground(0.12, 0.14, 0.18);
  window->Render();

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  vtkNew<vtkOIIOImageWriter> writer;
  watch.On(writer);
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(args.Positional[1].c_str());
  writer->Write();
  watch.Check();
  if (writer->GetErrorCode() != 0)
  {
    throw Failure("could not write " + args.Positional[1]);
  }
  return 0;
}
}

Subcommand RenderCommand()
{
  return { "render", Usage, { { "--size", 2 }, { "--vtk-shading", 0 } }, Run };
}
}
