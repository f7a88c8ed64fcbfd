// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Which window system the tests render through, and proof that it renders: prints the
// render window's class and the OpenGL vendor, version and renderer strings, checks that a
// lit red sphere on a blue background comes back from the framebuffer, and, given
// -WINDOW <class> (the EGL lane passes vtkEGLRenderWindow), that the window is of that class.
#include "DetailMappingSceneUtilities.h"
#include "DetailMappingTestUtilities.h"

#include "vtkActor.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"

#include <iostream>
#include <sstream>
#include <string>

int TestRenderWindowSystem(int argc, char* argv[])
{
  dmtest::Checker check;
  const std::string expected = dmtest::Argument(argc, argv, "-WINDOW");

  vtkRenderWindow* window = dmscene::SharedWindow();
  constexpr int size = 64;
  window->SetSize(size, size);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.0, 0.0, 1.0);
  window->AddRenderer(renderer);
  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(1.0, 0.0, 0.0);
  renderer->AddActor(actor);
  window->Render();

  std::cout << "Render window: " << window->GetClassName();
  if (window->GetNumberOfDevices() > 0) // EGL devices
  {
    std::cout << ", device " << window->GetDeviceIndex() << " of " << window->GetNumberOfDevices();
  }
  std::cout << std::endl;
  auto* openGLWindow = vtkOpenGLRenderWindow::SafeDownCast(window);
  check(openGLWindow != nullptr, "the render window is an OpenGL one");
  if (openGLWindow)
  {
    std::istringstream capabilities(openGLWindow->ReportCapabilities());
    std::string line;
    bool renderer_named = false;
    while (std::getline(capabilities, line))
    {
      if (line.rfind("OpenGL vendor", 0) == 0 || line.rfind("OpenGL version", 0) == 0 ||
        line.rfind("OpenGL renderer", 0) == 0)
      {
        std::cout << line << std::endl;
        renderer_named = renderer_named || line.rfind("OpenGL renderer string:  ", 0) == 0;
      }
    }
    check(renderer_named, "the context reports its OpenGL renderer string");
  }
  if (!expected.empty())
  {
    check(expected == window->GetClassName(),
      "the render window is a " + expected + ", not a " + window->GetClassName());
  }

  const dmscene::Pixels pixels = dmscene::Grab(window);
  auto at = [&](int x, int y) { return &pixels[3 * (y * size + x)]; };
  const unsigned char* centre = at(size / 2, size / 2);
  const unsigned char* corner = at(1, 1);
  check(centre[0] > 100 && centre[1] < 30 && centre[2] < 30, "the sphere's centre is red");
  check(corner[0] < 30 && corner[1] < 30 && corner[2] > 200, "the background is blue");
  window->RemoveRenderer(renderer);
  return check.Result();
}
