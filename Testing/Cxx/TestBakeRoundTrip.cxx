// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// The normal-map pipeline (a bake in MikkTSpace frames, Mikkelsen 2008), end to end: a displaced
// sphere of 147,000 triangles is baked onto a 1,150-triangle sphere with vtkNormalMapBaker, and the
// low-poly sphere rendered by vtkDetailMappingMapper with the baked map must look like the
// high-poly one rendered by VTK (PSNR over the pixels both cover), far closer than the low-poly
// without the map. The three pictures go to the -T folder.
#include "DetailMappingSceneUtilities.h"
#include "DetailMappingTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDetailMappingMapper.h"
#include "vtkImageShiftScale.h"
#include "vtkLight.h"
#include "vtkNormalMapBaker.h"
#include "vtkOIIOImageWriter.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTangentFrames.h"
#include "vtkTexturedSphereSource.h"
#include "vtkTriangleFilter.h"
#include "vtkWarpByHeightMap.h"
#include "vtkWindowToImageFilter.h"

#include <cmath>
#include <cstdio>

namespace
{
constexpr int Size = 300;

// Renders `mapper` alone under a grazing directional light and the headlight; returns the
// RGB pixels and writes them to `file`.
dmscene::Pixels Render(vtkMapper* mapper, const std::string& file)
{
  vtkRenderWindow* window = dmscene::SharedWindow();
  window->SetSize(Size, Size);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0, 0, 0);
  renderer->AutomaticLightCreationOff();
  vtkNew<vtkLight> headlight, grazing;
  headlight->SetLightTypeToHeadlight();
  headlight->SetIntensity(0.35);
  grazing->SetLightTypeToSceneLight();
  grazing->SetPositional(false);
  grazing->SetPosition(-1.0, -0.7, 0.45);
  grazing->SetFocalPoint(0, 0, 0);
  grazing->SetIntensity(0.9);
  renderer->AddLight(headlight);
  renderer->AddLight(grazing);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.85, 0.8, 0.7);
  actor->GetProperty()->SetSpecular(0.2);
  actor->GetProperty()->SetSpecularPower(20);
  renderer->AddActor(actor);
  renderer->GetActiveCamera()->SetPosition(0.4, -2.1, 0.6);
  renderer->GetActiveCamera()->SetFocalPoint(0, 0, 0);
  renderer->GetActiveCamera()->SetViewUp(0, 0, 1);
  renderer->ResetCameraClippingRange();
  window->AddRenderer(renderer);
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  vtkNew<vtkOIIOImageWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(file.c_str());
  writer->Write();
  const dmscene::Pixels pixels = dmscene::Grab(window);
  window->RemoveRenderer(renderer);
  return pixels;
}
}
int TestBakeRoundTrip(int argc, char* argv[])
{
  dmtest::Checker check;
  const std::string temp = dmtest::Argument(argc, argv, "-T");
  const double pi = 3.14159265358979323846;

  // The high-poly: a UV sphere displaced by 0.03 * h, h a smooth bumpy field.
  auto heights = vtkSmartPointer<vtkImageData>::New();
  heights->SetDimensions(1024, 512, 1);
  heights->AllocateScalars(VTK_FLOAT, 1);
  for (int j = 0; j < 512; ++j)
  {
    for (int i = 0; i < 1024; ++i)
    {
      const double u = (i + 0.5) / 1024, v = (j + 0.5) / 512;
      heights->SetScalarComponentFromDouble(i, j, 0, 0,
        0.5 + 0.3 * std::sin(2 * pi * 8 * u) * std::sin(2 * pi * 5 * v) +
          0.2 * std::cos(2 * pi * 14 * u + 2 * pi * 3 * v));
    }
  }
  vtkNew<vtkTexturedSphereSource> fine;
  fine->SetThetaResolution(384);
  fine->SetPhiResolution(192);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(fine->GetOutputPort());
  vtkNew<vtkWarpByHeightMap> warp;
  warp->SetInputConnection(triangles->GetOutputPort());
  warp->SetHeightMapData(heights);
  warp->SetHeightScale(0.03);
  warp->SetMidLevel(0.5);
  warp->Update();

  // The low-poly: the same sphere, coarse, with MikkTSpace frames.
  vtkNew<vtkTexturedSphereSource> coarse;
  coarse->SetThetaResolution(32);
  coarse->SetPhiResolution(18);
  vtkNew<vtkTangentFrames> frames;
  frames->SetInputConnection(coarse->GetOutputPort());
  frames->Update();
  std::printf("high-poly %lld triangles, low-poly %lld triangles\n",
    static_cast<long long>(warp->GetOutput()->GetNumberOfPolys()),
    static_cast<long long>(frames->GetOutput()->GetNumberOfPolys()));

  vtkNew<vtkNormalMapBaker> baker;
  baker->SetLowPolyConnection(frames->GetOutputPort());
  baker->SetHighPolyConnection(warp->GetOutputPort());
  baker->SetResolution(1024, 512);
  baker->SetMaxRayDistance(0.05);
  baker->Update();
  std::printf("%lld of %d texels covered\n",
    static_cast<long long>(baker->GetNumberOfCoveredTexels()), 1024 * 512);
  // vtkTexturedSphereSource maps half of each pole cell of the UV square to no triangle.
  check(baker->GetNumberOfCoveredTexels() >= 0.995 * 1024 * 512, "the bake covers the map");
  vtkNew<vtkImageShiftScale> encode; // c = 0.5 n + 0.5, linear, in float
  encode->SetInputConnection(baker->GetOutputPort());
  encode->SetShift(1.0);
  encode->SetScale(0.5);
  encode->SetOutputScalarTypeToFloat();
  encode->Update();

  vtkNew<vtkPolyDataMapper> highMapper;
  highMapper->SetInputConnection(warp->GetOutputPort());
  vtkNew<vtkDetailMappingMapper> lowMapper;
  lowMapper->SetInputConnection(frames->GetOutputPort());
  lowMapper->SetNormalMap(encode->GetOutput());
  lowMapper->SetTechniqueToNormalMap();
  vtkNew<vtkPolyDataMapper> plainMapper;
  plainMapper->SetInputConnection(frames->GetOutputPort());

  const auto truth = Render(highMapper, temp + "/TestBakeRoundTrip-high.png");
  const auto baked = Render(lowMapper, temp + "/TestBakeRoundTrip-baked.png");
  const auto plain = Render(plainMapper, temp + "/TestBakeRoundTrip-plain.png");
  check(lowMapper->GetRenderedTechnique() == vtkDetailMappingMapper::NORMAL_MAP,
    "the low-poly rendered with the normal map");
  const double withMap = dmscene::PSNR(truth, baked), without = dmscene::PSNR(truth, plain);
  std::printf("PSNR against the high-poly: low-poly with the baked map %.2f dB, without %.2f dB\n",
    withMap, without);
  check(withMap > without + 5.0, "the baked map brings the low-poly 5 dB closer to the high-poly");
  // Measured here: 28.0 dB with the map, 21.3 without (llvmpipe). What remains is the
  // parallax the map cannot give (the relief is 0.03 on a radius of 0.5) and the faceted
  // silhouette of the 32 x 18 sphere.
  check(withMap > 26.0, "the low-poly with the baked map is above 26 dB");
  return check.Result();
}
