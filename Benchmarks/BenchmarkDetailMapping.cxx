// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Frame times of vtkDetailMappingMapper at 1024 x 768, offscreen, on the brick plane seen at
// 45 degrees: every technique against plain shading and against VTK's own PBR normal
// mapping (normalTex); then the claim of Tatarchuk 2006, a low-poly mesh with parallax-occlusion
// mapping against dense meshes with true displacement: frame time and PSNR against a
// 1024 x 1024-quad reference, and the dense mesh that matches POM's fidelity, with
// TESSELLATION's rows beside them; last, fidelity with the outline counted (Silhouettes).
#include "DetailMappingSceneUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDetailMappingMapper.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTexture.h"
#include "vtkWarpByHeightMap.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

namespace
{
constexpr int Width = 1024;
constexpr int Height = 768;
constexpr double HeightScale = 0.06;
constexpr int Frames = 10;

using dmscene::Pixels;
using dmscene::PSNR;

struct Bench
{
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkActor> Actor;

  Bench()
  {
    this->Window->SetSize(Width, Height);
    this->Window->SetOffScreenRendering(1);
    this->Window->SetMultiSamples(0);
    this->Window->AddRenderer(this->Renderer);
    this->Renderer->AddActor(this->Actor);
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->SetPositional(false);
    light->SetPosition(-0.8, -0.4, 0.45);
    light->SetFocalPoint(0.0, 0.0, 0.0);
    this->Renderer->AddLight(light);
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetFocalPoint(0.0, 0.0, 0.0);
    const double angle = 0.25 * vtkMath::Pi();
    camera->SetPosition(0.0, -1.1 * std::sin(angle), 1.1 * std::cos(angle));
    camera->SetViewUp(0.0, 0.0, 1.0);
    camera->SetViewAngle(30.0);
    this->Renderer->ResetCameraClippingRange(-1, 1, -1, 1, -1, 1);
    this->Actor->GetProperty()->SetColor(0.85, 0.6, 0.45);
  }

  // Milliseconds per frame, after one frame that builds shaders and buffers.
  double Time(vtkMapper* mapper)
  {
    this->Actor->SetMapper(mapper);
    this->Window->Render();
    this->Window->WaitForCompletion();
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < Frames; ++i)
    {
      this->Window->Render();
    }
    this->Window->WaitForCompletion();
    const std::chrono::duration<double, std::milli> elapsed =
      std::chrono::steady_clock::now() - start;
    return elapsed.count() / Frames;
  }

  Pixels Grab() { return dmscene::Grab(this->Window); }
};

// Fidelity with silhouettes: PSNR over the pixels either image covers (and, in brackets,
// over those both cover) against true displacement, 400 x 400, the camera 2.2 from the centre
// so that the outline shows: a 4 x 4-quad plane, raised bricks (MidLevel 0, repeating) and a
// carved tile (MidLevel 1, clamped, where ClipToTextureBounds applies), at 0, 45 and 70
// degrees; then a coarse sphere against vtkWarpByHeightMap's dense one.
void Silhouettes(Bench& bench, const dmscene::Bricks& bricks, vtkImageData* height)
{
  constexpr int Size = 400;
  bench.Window->SetSize(Size, Size);
  auto view = [&](double degrees, double distance)
  { dmscene::View(bench.Renderer, degrees, distance); };
  vtkNew<vtkDetailMappingMapper> plain;
  vtkNew<vtkDetailMappingMapper> mapper;
  mapper->SetHeightMap(height);
  mapper->SetHeightScale(HeightScale);
  struct Row
  {
    const char* Name;
    int Technique;
    double EdgeLength;
    bool Clip;
  };
  const Row rows[] = { { "Tessellation, 8 px", vtkDetailMappingMapper::TESSELLATION, 8.0, false },
    { "Tessellation, 2 px", vtkDetailMappingMapper::TESSELLATION, 2.0, false },
    { "ParallaxOcclusion", vtkDetailMappingMapper::PARALLAX_OCCLUSION, 8.0, false },
    { "ParallaxOcclusion, clipped", vtkDetailMappingMapper::PARALLAX_OCCLUSION, 8.0, true } };
  auto measure = [&](const Pixels& truth, const Row& row)
  {
    mapper->SetTechnique(row.Technique);
    mapper->SetTessellationEdgeLength(row.EdgeLength);
    mapper->SetClipToTextureBounds(row.Clip);
    bench.Actor->SetMapper(mapper);
    bench.Window->Render();
    const Pixels image = bench.Grab();
    std::printf(" %6.2f (%5.2f)", dmscene::PSNRWithSilhouettes(truth, image), PSNR(truth, image));
  };
  const struct
  {
    const char* Name;
    double MidLevel;
    int Wrap;
  } scenes[] = { { "raised bricks", 0.0, vtkHeightFieldSampler::REPEAT },
    { "carved tile", 1.0, vtkHeightFieldSampler::CLAMP } };
  auto coarse = dmscene::Plane(4);
  mapper->SetInputData(coarse);
  for (const auto& scene : scenes)
  {
    std::printf("\n%s, 4 x 4 quads, %d x %d: PSNR dB with silhouettes (interior)\n%-28s",
      scene.Name, Size, Size, "");
    for (double degrees : { 0.0, 45.0, 70.0 })
    {
      std::printf(" %11.0f deg", degrees);
    }
    std::printf("\n");
    mapper->SetMidLevel(scene.MidLevel);
    mapper->SetWrap(scene.Wrap);
    std::vector<Pixels> truths;
    for (double degrees : { 0.0, 45.0, 70.0 })
    {
      view(degrees, 2.2);
      plain->SetInputData(dmscene::Plane(256, &bricks, HeightScale, scene.MidLevel));
      bench.Actor->SetMapper(plain);
      bench.Window->Render();
      truths.push_back(bench.Grab());
    }
    for (const Row& row : rows)
    {
      std::printf("%-28s", row.Name);
      int a = 0;
      for (double degrees : { 0.0, 45.0, 70.0 })
      {
        view(degrees, 2.2);
        measure(truths[a++], row);
      }
      std::printf("\n");
    }
  }
  mapper->SetMidLevel(0.0);
  mapper->SetWrap(vtkHeightFieldSampler::REPEAT);

  // The sphere: 16 x 8 quads against vtkWarpByHeightMap's 512 x 256, seen from its equator.
  vtkNew<vtkWarpByHeightMap> warp;
  warp->SetInputData(dmscene::Sphere(0.4, 256, 4.0, 2.0));
  warp->SetHeightMapData(height);
  warp->SetHeightScale(HeightScale);
  warp->Update();
  view(90.0, 1.7);
  plain->SetInputConnection(warp->GetOutputPort());
  bench.Actor->SetMapper(plain);
  bench.Window->Render();
  const Pixels truth = bench.Grab();
  auto sphere = dmscene::Sphere(0.4, 8, 4.0, 2.0);
  mapper->SetInputData(sphere);
  std::printf("\nsphere, 16 x 8 quads against vtkWarpByHeightMap's 512 x 256: PSNR dB with "
              "silhouettes (interior)\n");
  for (const Row& row : rows)
  {
    if (!row.Clip)
    {
      std::printf("%-28s", row.Name);
      measure(truth, row);
      std::printf("\n");
    }
  }
}
}

int main()
{
  dmscene::Bricks bricks;
  auto height = dmscene::HeightMap(bricks, 512);
  auto normal = dmscene::NormalMap(bricks, 512, HeightScale, 1.0, 1.0);
  auto plane = dmscene::Plane(16); // 512 triangles
  Bench bench;

  std::printf("%d x %d, %d frames each\n", Width, Height, Frames);
  std::printf("%-24s %10s %10s\n", "technique", "ms/frame", "x None");
  vtkNew<vtkDetailMappingMapper> mapper;
  mapper->SetInputData(plane);
  mapper->SetHeightMap(height);
  mapper->SetHeightScale(HeightScale);
  double none = 0.0;
  for (int t = vtkDetailMappingMapper::NONE; t <= vtkDetailMappingMapper::PARALLAX_OCCLUSION; ++t)
  {
    mapper->SetTechnique(t);
    mapper->SetNormalMap(t == vtkDetailMappingMapper::NORMAL_MAP ? normal.Get() : nullptr);
    const double ms = bench.Time(mapper);
    none = t == vtkDetailMappingMapper::NONE ? ms : none;
    std::printf(
      "%-24s %10.2f %10.2f\n", vtkDetailMappingMapper::GetTechniqueAsString(t), ms, ms / none);
  }

  // VTK's own normal mapping: PBR with the normal map as normalTex, 3-component tangents.
  {
    auto withTangents = vtkSmartPointer<vtkPolyData>::New();
    withTangents->DeepCopy(plane);
    auto tangents = dmscene::AddPointArray(withTangents, "VTKTangents", 3);
    tangents->Fill(0.0);
    tangents->FillComponent(0, 1.0);
    withTangents->GetPointData()->SetTangents(tangents);
    vtkNew<vtkPolyDataMapper> pbr;
    pbr->SetInputData(withTangents);
    vtkNew<vtkTexture> normalTexture;
    normalTexture->SetInputData(normal);
    normalTexture->InterpolateOn();
    normalTexture->MipmapOn();
    bench.Actor->GetProperty()->SetInterpolationToPBR();
    bench.Actor->GetProperty()->SetNormalTexture(normalTexture);
    const double ms = bench.Time(pbr);
    std::printf("%-24s %10.2f %10.2f\n", "VTK PBR normalTex", ms, ms / none);
    bench.Actor->GetProperty()->RemoveAllTextures();
    bench.Actor->GetProperty()->SetInterpolationToPhong();
  }

  // Low poly with POM against true displacement.
  vtkNew<vtkDetailMappingMapper> plain;
  auto reference = dmscene::Plane(1024, &bricks, HeightScale);
  plain->SetInputData(reference);
  bench.Time(plain);
  const Pixels truth = bench.Grab();
  mapper->SetTechniqueToParallaxOcclusion();
  mapper->SetNormalMap(nullptr);
  const double pomMs = bench.Time(mapper);
  const double pomPSNR = PSNR(truth, bench.Grab());
  std::printf("\n%-34s %10s %10s %8s\n", "mesh", "triangles", "ms/frame", "PSNR dB");
  std::printf("%-34s %10lld %10.2f %8.2f\n", "16 x 16 quads, ParallaxOcclusion",
    static_cast<long long>(plane->GetNumberOfCells() * 2), pomMs, pomPSNR);
  // TESSELLATION (VTK >= 9.4; before, the fallback): the 16 x 16 plane and a 4 x 4 one,
  // segments of the default 8 pixels and of 2.
  mapper->SetTechniqueToTessellation();
  for (int resolution : { 16, 4 })
  {
    auto coarse = dmscene::Plane(resolution);
    mapper->SetInputData(coarse);
    for (double edge : { 8.0, 2.0 })
    {
      mapper->SetTessellationEdgeLength(edge);
      const double ms = bench.Time(mapper);
      const double psnr = PSNR(truth, bench.Grab());
      char what[64];
      std::snprintf(what, sizeof(what), "%d x %d quads, %s %g px", resolution, resolution,
        vtkDetailMappingMapper::GetTechniqueAsString(mapper->GetRenderedTechnique()), edge);
      std::printf("%-34s %10lld %10.2f %8.2f\n", what,
        static_cast<long long>(2 * resolution * resolution), ms, psnr);
    }
  }
  mapper->SetInputData(plane);
  mapper->SetTessellationEdgeLength(8.0);
  for (int resolution : { 32, 64, 128, 256, 512 })
  {
    auto dense = dmscene::Plane(resolution, &bricks, HeightScale);
    plain->SetInputData(dense);
    const double ms = bench.Time(plain);
    const double psnr = PSNR(truth, bench.Grab());
    std::printf("%4d x %-4d quads, true displacement %10lld %10.2f %8.2f%s\n", resolution,
      resolution, static_cast<long long>(2 * resolution * resolution), ms, psnr,
      psnr >= pomPSNR ? "  (matches POM)" : "");
  }
  Silhouettes(bench, bricks, height);
  return 0;
}
