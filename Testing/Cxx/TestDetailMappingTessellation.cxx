// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// TESSELLATION against the surface vtkWarpByHeightMap makes: the brick relief on a plane of
// 4 x 4 quads and on a coarse sphere, tessellated on the GPU and displaced there.
//  - the regression image: the plane at 60 degrees and the sphere from its equator, outlines
//    displaced;
//  - fidelity: PSNR against the dense displaced plane over the pixels either image covers
//    (silhouettes count), above POM's at 45 degrees;
//  - no cracks: an irregular mesh (jittered points, triangles of many sizes) seen head-on
//    through a background colour at three window sizes, and the sphere with back faces
//    culled: no background pixel inside the surface's footprint;
//  - CPU and GPU agree: the depth of the tessellated plane against vtkWarpByHeightMap's
//    dense mesh drawn plainly, in mesh units;
//  - hardware picking reports the patch's cell; depth peeling draws the patches; PBR and
//    self-shadowing shade them;
//  - bad input: TessellationEdgeLength 0, negative and NaN are replaced with a warning; a
//    mesh without normals falls back; a HeightScale so large that triangles fold renders.
// Before VTK 9.4 (no tessellation shaders) the technique must fall back, once and with a
// warning, to ParallaxOcclusion with DepthCorrection; the image is then the alternative
// baseline (_1).
#include "DetailMappingSceneUtilities.h"
#include "DetailMappingTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDetailMappingMapper.h"
#include "vtkFloatArray.h"
#include "vtkHardwareSelector.h"
#include "vtkIdTypeArray.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSelection.h"
#include "vtkSelectionNode.h"
#include "vtkShrinkPolyData.h"
#include "vtkVersionMacros.h"
#include "vtkWarpByHeightMap.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace
{
constexpr double HeightScale = 0.06;
constexpr bool HasTessellation = VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 4, 0);

// Plane(resolution) with its interior points moved at random by up to `jitter` of a cell
// (their texture coordinates moved with them, so dP/du and dP/dv stay exact): triangles of
// many sizes and shapes share each edge.
vtkSmartPointer<vtkPolyData> IrregularPlane(int resolution, double jitter)
{
  auto plane = dmscene::Plane(resolution);
  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(7);
  vtkDataArray* tcoords = plane->GetPointData()->GetTCoords();
  const double cell = 1.0 / resolution;
  for (vtkIdType i = 0; i < plane->GetNumberOfPoints(); ++i)
  {
    double p[3];
    plane->GetPoint(i, p);
    const bool border = std::abs(std::abs(p[0]) - 0.5) < 1e-9 || std::abs(std::abs(p[1]) - 0.5) < 1e-9;
    double offset[2];
    for (double& o : offset)
    {
      random->Next();
      o = border ? 0.0 : jitter * cell * (2.0 * random->GetValue() - 1.0);
    }
    p[0] += offset[0];
    p[1] += offset[1];
    plane->GetPoints()->SetPoint(i, p);
    tcoords->SetTuple2(i, p[0] + 0.5, p[1] + 0.5);
  }
  return plane;
}

// The eye distance of each pixel (infinity where nothing was drawn), from the depth buffer.
std::vector<double> EyeDistance(vtkRenderWindow* window, vtkRenderer* renderer)
{
  const int* size = window->GetSize();
  vtkNew<vtkFloatArray> z;
  window->GetZbufferData(0, 0, size[0] - 1, size[1] - 1, z);
  double range[2];
  renderer->GetActiveCamera()->GetClippingRange(range);
  const double n = range[0];
  const double f = range[1];
  std::vector<double> distance(static_cast<size_t>(size[0]) * size[1]);
  for (size_t p = 0; p < distance.size(); ++p)
  {
    const double d = z->GetValue(static_cast<vtkIdType>(p));
    const double ndc = 2.0 * d - 1.0;
    distance[p] = d >= 1.0 ? std::numeric_limits<double>::infinity()
                           : 2.0 * f * n / ((f + n) - ndc * (f - n));
  }
  return distance;
}
}

int TestDetailMappingTessellation(int argc, char* argv[])
{
  dmtest::Checker check;
  dmscene::Bricks bricks;
  auto height = dmscene::HeightMap(bricks, 256);
  auto coarse = dmscene::Plane(4);
  auto sphere = dmscene::Sphere(0.4, 8, 4.0, 2.0);

  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  vtkNew<dmtest::MessageCatcher> messages;
  auto makeMapper = [&](vtkPolyData* mesh)
  {
    auto mapper = vtkSmartPointer<vtkDetailMappingMapper>::New();
    mapper->SetInputData(mesh);
    mapper->SetHeightMap(height);
    mapper->SetHeightScale(HeightScale);
    mapper->SetTechniqueToTessellation();
    messages->Watch(mapper);
    return mapper;
  };
  auto makeActor = [](vtkMapper* mapper)
  {
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(0.85, 0.6, 0.45);
    actor->GetProperty()->SetSpecular(0.2);
    actor->GetProperty()->SetSpecularPower(20.0);
    return actor;
  };

  // 1. The regression image: the plane at 60 degrees (left) and the sphere (right).
  window->SetSize(300, 150);
  auto planeMapper = makeMapper(coarse);
  auto sphereMapper = makeMapper(sphere);
  sphereMapper->SetHeightScale(0.08);
  vtkNew<vtkRenderer> left;
  left->SetViewport(0.0, 0.0, 0.5, 1.0);
  left->SetBackground(0.1, 0.1, 0.15);
  left->AddActor(makeActor(planeMapper));
  dmscene::View(left, 60.0, 2.4);
  vtkNew<vtkRenderer> right;
  right->SetViewport(0.5, 0.0, 1.0, 1.0);
  right->SetBackground(0.1, 0.1, 0.15);
  right->AddActor(makeActor(sphereMapper));
  dmscene::View(right, 90.0, 1.7);
  window->AddRenderer(left);
  window->AddRenderer(right);
  window->Render();
  const int expected =
    HasTessellation ? vtkDetailMappingMapper::TESSELLATION : vtkDetailMappingMapper::PARALLAX_OCCLUSION;
  check(planeMapper->GetRenderedTechnique() == expected &&
      sphereMapper->GetRenderedTechnique() == expected,
    HasTessellation ? "rendered as Tessellation" : "falls back to ParallaxOcclusion before VTK 9.4");
  if (HasTessellation)
  {
    dmtest::CheckNoMessages(check, *messages);
  }
  else
  {
    check(messages->WarningMentions({ "Tessellation", "ParallaxOcclusion and DepthCorrection" }),
      "the fallback is announced");
    window->Render();
    check(messages->Warnings.size() == 2, "once for each of the two mappers");
    for (const auto& text : messages->Warnings)
    {
      std::cout << "warning: " << text << "\n";
    }
  }
  messages->Clear();
  const int image = vtkRegressionTestImage(window);
  check(image != vtkRegressionTester::FAILED, "the image matches its baseline");
  window->RemoveRenderer(left);
  window->RemoveRenderer(right);
  if (!HasTessellation)
  {
    return check.Result();
  }

  // One renderer from here on, lit as the fidelity test is.
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  dmscene::AddLights(renderer);
  auto actor = makeActor(planeMapper);
  renderer->AddActor(actor);

  // 2. Fidelity at 45 degrees, silhouettes counted, against POM.
  {
    window->SetSize(160, 160);
    renderer->SetBackground(0.0, 0.0, 0.0);
    dmscene::View(renderer, 45.0);
    auto truth = dmscene::Plane(256, &bricks, HeightScale);
    auto render = [&](vtkPolyData* mesh, int technique)
    {
      planeMapper->SetInputData(mesh);
      planeMapper->SetTechnique(technique);
      window->Render();
      return dmscene::Grab(window);
    };
    const dmscene::Pixels reference = render(truth, vtkDetailMappingMapper::NONE);
    // Segments of 2 pixels resolve the bricks' bevels (about 5 pixels wide here); the
    // default 8 does not (about 25 dB, see Benchmarks/BenchmarkDetailMapping).
    planeMapper->SetTessellationEdgeLength(2.0);
    const double tessellated =
      dmscene::PSNRWithSilhouettes(reference, render(coarse, vtkDetailMappingMapper::TESSELLATION));
    const double pom = dmscene::PSNRWithSilhouettes(
      reference, render(coarse, vtkDetailMappingMapper::PARALLAX_OCCLUSION));
    planeMapper->SetTessellationEdgeLength(8.0);
    std::printf("PSNR with silhouettes at 45 degrees: Tessellation (2-pixel segments) %.2f dB, "
                "POM %.2f dB\n",
      tessellated, pom);
    check(tessellated > pom + 5.0, "Tessellation beats POM once silhouettes count");
    check(tessellated > 29.0, "Tessellation follows the displaced mesh");
    planeMapper->SetTechniqueToTessellation();
  }

  // 3. No cracks: magenta must not show through the surface.
  {
    renderer->SetBackground(1.0, 0.0, 1.0);
    actor->GetProperty()->BackfaceCullingOn();
    auto irregular = IrregularPlane(8, 0.35);
    auto magentaInside = [&](const std::vector<unsigned char>& footprint)
    {
      const dmscene::Pixels pixels = dmscene::Grab(window);
      long count = 0;
      for (size_t p = 0; p < footprint.size(); ++p)
      {
        count += footprint[p] && pixels[3 * p] == 255 && pixels[3 * p + 1] == 0 &&
          pixels[3 * p + 2] == 255;
      }
      return count;
    };
    // The pixels whose 5 x 5 neighbourhood the plain surface covers entirely.
    auto footprint = [&](vtkPolyData* mesh, vtkDetailMappingMapper* mapper)
    {
      mapper->SetInputData(mesh);
      mapper->SetTechniqueToNone();
      window->Render();
      const dmscene::Pixels plain = dmscene::Grab(window);
      const int* size = window->GetSize();
      std::vector<unsigned char> inside(static_cast<size_t>(size[0]) * size[1], 0);
      auto covered = [&](int x, int y)
      {
        const size_t p = 3 * (static_cast<size_t>(y) * size[0] + x);
        return !(plain[p] == 255 && plain[p + 1] == 0 && plain[p + 2] == 255);
      };
      for (int y = 2; y + 2 < size[1]; ++y)
      {
        for (int x = 2; x + 2 < size[0]; ++x)
        {
          bool all = true;
          for (int dy = -2; dy <= 2 && all; ++dy)
          {
            for (int dx = -2; dx <= 2 && all; ++dx)
            {
              all = covered(x + dx, y + dy);
            }
          }
          inside[static_cast<size_t>(y) * size[0] + x] = all;
        }
      }
      mapper->SetTechniqueToTessellation();
      return inside;
    };
    for (int size : { 97, 160, 331 })
    {
      window->SetSize(size, size);
      dmscene::View(renderer, 0.0);
      const auto inside = footprint(irregular, planeMapper);
      window->Render();
      const long cracks = magentaInside(inside);
      std::printf("cracks in the irregular plane at %d x %d: %ld pixels\n", size, size, cracks);
      check(cracks == 0, "no cracks in the irregular plane at " + std::to_string(size));
    }
    // The control: the same plane with its triangles shrunk apart shows the background.
    {
      vtkNew<vtkShrinkPolyData> shrink;
      shrink->SetInputData(irregular);
      shrink->SetShrinkFactor(0.97);
      shrink->Update();
      window->SetSize(160, 160);
      const auto inside = footprint(irregular, planeMapper);
      planeMapper->SetInputData(shrink->GetOutput());
      window->Render();
      const long gaps = magentaInside(inside);
      std::printf("the control, triangles shrunk by 3%%: %ld background pixels\n", gaps);
      check(gaps > 100, "the crack count sees gaps between triangles");
    }
    // The sphere, back faces culled: a crack would show the background.
    actor->SetMapper(sphereMapper);
    for (int size : { 120, 300 })
    {
      window->SetSize(size, size);
      dmscene::View(renderer, 20.0, 1.6);
      const auto inside = footprint(sphere, sphereMapper);
      window->Render();
      const long cracks = magentaInside(inside);
      std::printf("cracks in the sphere at %d x %d: %ld pixels\n", size, size, cracks);
      check(cracks == 0, "no cracks in the sphere at " + std::to_string(size));
    }
    actor->SetMapper(planeMapper);
    actor->GetProperty()->BackfaceCullingOff();
  }

  // 4. CPU-GPU agreement: depth against vtkWarpByHeightMap's dense plane, drawn plainly.
  {
    window->SetSize(200, 200);
    renderer->SetBackground(0.0, 0.0, 0.0);
    dmscene::View(renderer, 45.0);
    vtkNew<vtkWarpByHeightMap> warp;
    warp->SetInputData(dmscene::Plane(256));
    warp->SetHeightMapData(height);
    warp->SetHeightScale(HeightScale);
    warp->Update();
    planeMapper->SetInputData(warp->GetOutput());
    planeMapper->SetTechniqueToNone();
    window->Render();
    const std::vector<double> cpu = EyeDistance(window, renderer);
    planeMapper->SetInputData(coarse);
    planeMapper->SetTechniqueToTessellation();
    planeMapper->SetTessellationEdgeLength(2.0);
    window->Render();
    const std::vector<double> gpu = EyeDistance(window, renderer);
    planeMapper->SetTessellationEdgeLength(8.0);
    std::vector<double> differences;
    for (size_t p = 0; p < cpu.size(); ++p)
    {
      if (std::isfinite(cpu[p]) && std::isfinite(gpu[p]))
      {
        differences.push_back(std::abs(cpu[p] - gpu[p]));
      }
    }
    std::sort(differences.begin(), differences.end());
    double mean = 0.0;
    for (double d : differences)
    {
      mean += d;
    }
    mean /= std::max<size_t>(differences.size(), 1);
    const double median = differences.empty() ? 0.0 : differences[differences.size() / 2];
    const double maximum = differences.empty() ? 0.0 : differences.back();
    std::printf("depth of Tessellation against vtkWarpByHeightMap (mesh units, relief depth "
                "%.3g): mean %.3g, median %.3g, max %.3g over %zu pixels\n",
      HeightScale, mean, median, maximum, differences.size());
    check(differences.size() > 10000, "both cover the view");
    check(mean < 0.05 * HeightScale, "the mean depth difference is under 5% of the relief");
    check(median < 0.01 * HeightScale, "the median depth difference is under 1% of the relief");
  }

  // 5. Picking: hardware selection (vtkHardwareSelector, vtkHardwarePicker) sees the drawn,
  // displaced surface and reports the cell of the mesh each patch came from.
  {
    window->SetSize(200, 200);
    dmscene::View(renderer, 0.0);
    planeMapper->SetInputData(coarse);
    window->Render();
    // (0.1, 0.1, 0) lies in quad (2, 2) of the 4 x 4 plane, cell 10.
    renderer->SetWorldPoint(0.1, 0.1, 0.0, 1.0);
    renderer->WorldToDisplay();
    const double* display = renderer->GetDisplayPoint();
    vtkNew<vtkHardwareSelector> selector;
    selector->SetRenderer(renderer);
    selector->SetFieldAssociation(vtkDataObject::FIELD_ASSOCIATION_CELLS);
    const unsigned int x = static_cast<unsigned int>(display[0]);
    const unsigned int y = static_cast<unsigned int>(display[1]);
    selector->SetArea(x, y, x, y);
    vtkSmartPointer<vtkSelection> selection = vtkSmartPointer<vtkSelection>::Take(selector->Select());
    vtkSelectionNode* node = selection->GetNumberOfNodes() ? selection->GetNode(0) : nullptr;
    vtkIdTypeArray* ids = node ? vtkArrayDownCast<vtkIdTypeArray>(node->GetSelectionList()) : nullptr;
    const vtkIdType picked = ids && ids->GetNumberOfTuples() ? ids->GetValue(0) : -1;
    std::printf("hardware selection at (0.1, 0.1): cell %lld\n", static_cast<long long>(picked));
    check(picked == 10, "hardware selection picks the patch's cell");
    check(planeMapper->GetRenderedTechnique() == vtkDetailMappingMapper::TESSELLATION,
      "still Tessellation after the selection");
  }

  // 6. Depth peeling: a translucent tessellated plane.
  {
    renderer->SetUseDepthPeeling(1);
    window->SetAlphaBitPlanes(1);
    actor->GetProperty()->SetOpacity(0.6);
    dmscene::View(renderer, 45.0);
    messages->Clear();
    window->Render();
    check(renderer->GetLastRenderingUsedDepthPeeling() &&
        planeMapper->GetRenderedTechnique() == vtkDetailMappingMapper::TESSELLATION &&
        messages->Errors.empty(),
      "depth peeling draws the tessellated surface");
    actor->GetProperty()->SetOpacity(1.0);
    renderer->SetUseDepthPeeling(0);
  }

  // 7. PBR and self-shadowing shade the tessellated surface: the shadows darken it.
  {
    window->SetSize(160, 160);
    dmscene::View(renderer, 60.0);
    actor->GetProperty()->SetInterpolationToPBR();
    actor->GetProperty()->SetRoughness(0.6);
    auto brightness = [&]()
    {
      window->Render();
      const dmscene::Pixels pixels = dmscene::Grab(window);
      double sum = 0.0;
      for (unsigned char value : pixels)
      {
        sum += value;
      }
      return sum / pixels.size();
    };
    messages->Clear();
    const double lit = brightness();
    planeMapper->SelfShadowingOn();
    const double shadowed = brightness();
    planeMapper->SelfShadowingOff();
    actor->GetProperty()->SetInterpolationToPhong();
    std::printf("PBR mean brightness %.2f, with SelfShadowing %.2f\n", lit, shadowed);
    check(planeMapper->GetRenderedTechnique() == vtkDetailMappingMapper::TESSELLATION &&
        messages->Errors.empty() && messages->Warnings.empty() && lit > 20.0 &&
        shadowed < lit - 1.0,
      "PBR and self-shadowing on the tessellated surface");
  }

  // 8. Bad input.
  {
    window->SetSize(100, 100);
    dmscene::View(renderer, 45.0);
    messages->Clear();
    for (double edge : { 0.0, -3.0, std::nan("") })
    {
      planeMapper->SetTessellationEdgeLength(edge);
      window->Render();
      check(planeMapper->GetRenderedTechnique() == vtkDetailMappingMapper::TESSELLATION,
        "renders with a replaced edge length");
    }
    check(messages->WarningMentions({ "TessellationEdgeLength 0", "using 1" }) &&
        messages->WarningMentions({ "TessellationEdgeLength -3", "using 1" }) &&
        messages->WarningMentions({ "TessellationEdgeLength nan", "using 8" }),
      "edge lengths that are not positive are replaced, with a warning");
    planeMapper->SetTessellationEdgeLength(8.0);
    messages->Clear();
    // Triangles fold where the relief's slope times the scale exceeds 1: still a surface.
    planeMapper->SetHeightScale(2.0);
    window->Render();
    const dmscene::Pixels folded = dmscene::Grab(window);
    long lit = 0;
    for (size_t p = 0; p < folded.size(); p += 3)
    {
      lit += folded[p] + folded[p + 1] + folded[p + 2] > 0;
    }
    check(lit > 100 && messages->Errors.empty(), "a folding HeightScale renders");
    planeMapper->SetHeightScale(HeightScale);
    auto bare = dmscene::Plane(4);
    bare->GetPointData()->SetNormals(nullptr);
    planeMapper->SetInputData(bare);
    window->Render();
    check(planeMapper->GetRenderedTechnique() == vtkDetailMappingMapper::PARALLAX_OCCLUSION &&
        messages->WarningMentions({ "Tessellation", "no normals", "ParallaxOcclusion" }),
      "without normals: ParallaxOcclusion, with a warning");
  }
  return check.Result();
}
