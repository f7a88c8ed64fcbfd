// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Fidelity against true displacement: the brick plane displaced on the CPU (256 x 256
// quads, analytic normals) is the truth; each technique renders the flat plane with the same
// height map, HeightScale and MidLevel. PSNR over the object's pixels at 0, 45 and 70
// degrees from the normal. The papers' ordering must hold at the oblique views: Relief
// (Policarpo et al. 2005) and POM (Tatarchuk 2006) closer to the truth than Parallax (Kaneko
// et al. 2001), which is closer than NormalMap; Relief and POM
// stay above a floor at 45 degrees; Bump and a normal map made from the same heights give
// nearly the same image. Also: DepthCorrection puts the depth buffer on the relief, vertex
// displacement of a dense mesh gives the truth, the normal map or Bump on top of it does not
// make it worse (silhouettes counted), ClipToTextureBounds makes a carved tile's far edge
// recede to the truth's, and POM follows the truth whatever the MidLevel and the UV
// density. Each image is written to the -T folder for inspection.
#include "DetailMappingSceneUtilities.h"
#include "DetailMappingTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDetailMappingMapper.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkWindowToImageFilter.h"

#include <cmath>
#include <cstdio>
#include <vector>

namespace
{
constexpr int Size = 160;
constexpr double HeightScale = 0.06;
constexpr double Background = 0.0;

using dmscene::Pixels;
using dmscene::PSNR;
}

int TestDetailMappingFidelity(int argc, char* argv[])
{
  dmtest::Checker check;
  dmscene::Bricks bricks;
  auto height = dmscene::HeightMap(bricks, 256);
  auto normal = dmscene::NormalMap(bricks, 256, HeightScale, 1.0, 1.0);
  auto plane = dmscene::Plane(1);
  auto truth = dmscene::Plane(256, &bricks, HeightScale);

  vtkNew<vtkRenderWindow> window;
  window->SetSize(Size, Size);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(Background, Background, Background);
  window->AddRenderer(renderer);
  dmscene::AddLights(renderer);
  vtkNew<vtkDetailMappingMapper> mapper;
  mapper->SetHeightMap(height);
  mapper->SetHeightScale(HeightScale);
  vtkNew<dmtest::MessageCatcher> messages;
  messages->Watch(mapper);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.85, 0.6, 0.45);
  actor->GetProperty()->SetSpecular(0.2);
  actor->GetProperty()->SetSpecularPower(20.0);
  renderer->AddActor(actor);

  const std::string temp = dmtest::Argument(argc, argv, "-T");
  auto render = [&](vtkPolyData* mesh, int technique, vtkImageData* normalMap,
                  const std::string& name = std::string())
  {
    mapper->SetInputData(mesh);
    mapper->SetTechnique(technique);
    mapper->SetNormalMap(normalMap);
    window->Render();
    if (!name.empty() && !temp.empty())
    {
      vtkNew<vtkWindowToImageFilter> grab;
      grab->SetInput(window);
      vtkNew<vtkPNGWriter> writer;
      writer->SetInputConnection(grab->GetOutputPort());
      writer->SetFileName((temp + "/TestDetailMappingFidelity-" + name + ".png").c_str());
      writer->Write();
    }
    return dmscene::Grab(window);
  };

  auto view = [&](double degrees, double distance = 1.5)
  { dmscene::View(renderer, degrees, distance); };

  const int techniques[] = { vtkDetailMappingMapper::NONE, vtkDetailMappingMapper::BUMP,
    vtkDetailMappingMapper::NORMAL_MAP, vtkDetailMappingMapper::PARALLAX,
    vtkDetailMappingMapper::PARALLAX_OFFSET_LIMITED, vtkDetailMappingMapper::STEEP_PARALLAX,
    vtkDetailMappingMapper::RELIEF, vtkDetailMappingMapper::PARALLAX_OCCLUSION };
  std::printf("PSNR (dB) against true displacement\n%-22s %8s %8s %8s\n", "technique", "0 deg",
    "45 deg", "70 deg");
  double psnr[8][3];
  double bumpAgainstNormalMap[3];
  const double angles[3] = { 0.0, 45.0, 70.0 };
  for (int a = 0; a < 3; ++a)
  {
    view(angles[a]);
    const std::string degrees = std::to_string(static_cast<int>(angles[a]));
    const Pixels reference =
      render(truth, vtkDetailMappingMapper::NONE, nullptr, degrees + "-Displacement");
    Pixels bump;
    for (int t = 0; t < 8; ++t)
    {
      const int technique = techniques[t];
      const Pixels image = render(plane, technique,
        technique == vtkDetailMappingMapper::NORMAL_MAP ? normal.Get() : nullptr,
        degrees + "-" + vtkDetailMappingMapper::GetTechniqueAsString(technique));
      check(mapper->GetRenderedTechnique() == technique, "rendered as asked");
      psnr[t][a] = PSNR(reference, image);
      if (technique == vtkDetailMappingMapper::BUMP)
      {
        bump = image;
      }
      if (technique == vtkDetailMappingMapper::NORMAL_MAP)
      {
        bumpAgainstNormalMap[a] = PSNR(bump, image);
      }
    }
  }
  for (int t = 0; t < 8; ++t)
  {
    std::printf("%-22s %8.2f %8.2f %8.2f\n",
      vtkDetailMappingMapper::GetTechniqueAsString(techniques[t]), psnr[t][0], psnr[t][1],
      psnr[t][2]);
  }
  std::printf("%-22s %8.2f %8.2f %8.2f\n", "Bump vs NormalMap", bumpAgainstNormalMap[0],
    bumpAgainstNormalMap[1], bumpAgainstNormalMap[2]);
  check(messages->Warnings.empty() && messages->Errors.empty(), "no warnings");

  enum
  {
    Plain = 0,
    Bump,
    NormalMap,
    Parallax,
    OffsetLimited,
    Steep,
    Relief,
    Occlusion
  };
  for (int a = 1; a < 3; ++a)
  {
    const std::string at = " at " + std::to_string(static_cast<int>(angles[a])) + " degrees";
    check(psnr[Relief][a] > psnr[Parallax][a], "Relief beats Parallax" + at);
    check(psnr[Occlusion][a] > psnr[Parallax][a], "POM beats Parallax" + at);
    check(psnr[Parallax][a] > psnr[NormalMap][a], "Parallax beats NormalMap" + at);
  }
  // Depth correction at 45 degrees: the depth buffer of POM against the truth's, over the
  // pixels both cover, without and with DepthCorrection.
  {
    auto depth = [&](vtkPolyData* mesh, int technique)
    {
      render(mesh, technique, nullptr);
      vtkNew<vtkFloatArray> z;
      window->GetZbufferData(0, 0, Size - 1, Size - 1, z);
      return std::vector<float>(z->GetPointer(0), z->GetPointer(0) + Size * Size);
    };
    view(45.0);
    const std::vector<float> reference = depth(truth, vtkDetailMappingMapper::NONE);
    double error[2];
    for (int corrected = 0; corrected < 2; ++corrected)
    {
      mapper->SetDepthCorrection(corrected == 1);
      const std::vector<float> z = depth(plane, vtkDetailMappingMapper::PARALLAX_OCCLUSION);
      double sum = 0.0;
      long count = 0;
      for (size_t p = 0; p < z.size(); ++p)
      {
        if (z[p] < 1.0f && reference[p] < 1.0f)
        {
          sum += std::abs(z[p] - reference[p]);
          ++count;
        }
      }
      error[corrected] = sum / std::max(count, 1L);
    }
    mapper->DepthCorrectionOff();
    std::printf("mean depth error of POM at 45 degrees: %.3g, with DepthCorrection %.3g\n",
      error[0], error[1]);
    check(error[1] < 0.25 * error[0], "DepthCorrection puts the depth on the relief");
  }
  // Vertex displacement of a mesh as fine as the truth's gives the truth, up to the
  // bilinear sampling of the map (the truth's heights and normals are analytic).
  {
    auto dense = dmscene::Plane(256);
    mapper->VertexDisplacementOn();
    for (int a = 0; a < 3; ++a)
    {
      view(angles[a]);
      const Pixels reference = render(truth, vtkDetailMappingMapper::NONE, nullptr);
      const double displaced = PSNR(reference,
        render(dense, vtkDetailMappingMapper::NONE, nullptr,
          std::to_string(static_cast<int>(angles[a])) + "-VertexDisplacement"));
      std::printf("VertexDisplacement on 256 x 256 quads at %d degrees: %.2f dB\n",
        static_cast<int>(angles[a]), displaced);
      check(displaced > 28.0, "VertexDisplacement matches the displaced mesh");
    }
    mapper->VertexDisplacementOff();
  }
  // Vertex displacement with the detail on top, silhouettes counted (a 200 x 200 plane at
  // 45 degrees): the normal map and Bump hold the whole relief's normal, decoded in the
  // undisplaced frame, so they must score at least as well as the displacement alone (decoded
  // on top of the displaced normal they counted the slope twice: 17 dB against 29).
  {
    auto dense = dmscene::Plane(200);
    view(45.0);
    const Pixels reference = render(truth, vtkDetailMappingMapper::NONE, nullptr);
    mapper->VertexDisplacementOn();
    const double alone =
      dmscene::PSNRWithSilhouettes(reference, render(dense, vtkDetailMappingMapper::NONE, nullptr));
    const double normalMapped = dmscene::PSNRWithSilhouettes(reference,
      render(dense, vtkDetailMappingMapper::NORMAL_MAP, normal, "45-VertexDisplacementNormalMap"));
    const double bumped =
      dmscene::PSNRWithSilhouettes(reference, render(dense, vtkDetailMappingMapper::BUMP, nullptr));
    mapper->VertexDisplacementOff();
    std::printf("VertexDisplacement on 200 x 200 quads at 45 degrees, silhouettes counted: "
                "alone %.2f dB, with NormalMap %.2f dB, with Bump %.2f dB\n",
      alone, normalMapped, bumped);
    check(normalMapped >= alone && bumped >= alone,
      "the detail on top of vertex displacement does not make it worse");
  }
  // ClipToTextureBounds: a tile carved below its polygon (MidLevel 1) seen at 60 degrees
  // from 2.5 away, POM with and without clipping against the truth. Only with clipping does
  // the far edge recede towards the truth's (the topmost covered row of the picture).
  {
    auto tile = dmscene::Plane(1);
    auto carved = dmscene::Plane(256, &bricks, HeightScale, 1.0);
    mapper->SetMidLevel(1.0);
    mapper->SetWrap(vtkHeightFieldSampler::CLAMP);
    auto topRow = [](const Pixels& pixels)
    {
      for (int y = Size - 1; y >= 0; --y)
      {
        for (int x = 0; x < Size; ++x)
        {
          const size_t p = 3 * (static_cast<size_t>(y) * Size + x);
          if (pixels[p] + pixels[p + 1] + pixels[p + 2] > 0)
          {
            return y;
          }
        }
      }
      return -1;
    };
    double psnr[2][2];
    int top[2][3];
    const double clipAngles[2] = { 45.0, 60.0 };
    for (int a = 0; a < 2; ++a)
    {
      view(clipAngles[a], 2.5);
      const Pixels reference = render(carved, vtkDetailMappingMapper::NONE, nullptr,
        std::to_string(static_cast<int>(clipAngles[a])) + "-CarvedDisplacement");
      top[a][2] = topRow(reference);
      for (int clip = 0; clip < 2; ++clip)
      {
        mapper->SetClipToTextureBounds(clip == 1);
        const Pixels image = render(tile, vtkDetailMappingMapper::PARALLAX_OCCLUSION, nullptr,
          std::to_string(static_cast<int>(clipAngles[a])) + (clip ? "-Clipped" : "-Unclipped"));
        psnr[a][clip] = dmscene::PSNRWithSilhouettes(reference, image);
        top[a][clip] = topRow(image);
      }
      std::printf("POM on a carved tile at %d degrees, silhouettes counted: %.2f dB, clipped "
                  "%.2f dB; far edge at row %d, clipped %d, truth %d\n",
        static_cast<int>(clipAngles[a]), psnr[a][0], psnr[a][1], top[a][0], top[a][1],
        top[a][2]);
    }
    mapper->ClipToTextureBoundsOff();
    mapper->SetWrap(vtkHeightFieldSampler::REPEAT);
    mapper->SetMidLevel(0.0);
    check(top[1][1] < top[1][0], "the far edge recedes with clipping");
    check(std::abs(top[1][1] - top[1][2]) < std::abs(top[1][0] - top[1][2]),
      "the clipped far edge is nearer the truth's");
    check(psnr[0][1] > psnr[0][0] && psnr[1][1] > psnr[1][0],
      "clipping brings the carved tile closer to the truth");
  }
  // The same inputs describe the same surface whatever the MidLevel and the UV density:
  // POM at 45 degrees against the truth with MidLevel 0.5 and with the texture twice as
  // dense along x, with the dP/du, dP/dv arrays and with screen-space derivatives.
  {
    view(45.0);
    const struct
    {
      const char* What;
      double MidLevel;
      double RepeatU;
      bool Derivatives;
      bool Wrong; // a control: dP/du that lies about the UV density must fail
    } cases[] = { { "MidLevel 0.5", 0.5, 1.0, true, false },
      { "UVs twice as dense along x", 0.0, 2.0, true, false },
      { "UVs twice as dense, screen-space derivatives", 0.0, 2.0, false, false },
      { "UVs twice as dense, dP/du left at (1, 0, 0)", 0.0, 2.0, true, true } };
    for (const auto& c : cases)
    {
      auto flat = dmscene::Plane(1, nullptr, 0.0, 0.0, c.RepeatU);
      if (!c.Derivatives)
      {
        flat->GetPointData()->RemoveArray("dPdu");
        flat->GetPointData()->RemoveArray("dPdv");
      }
      if (c.Wrong)
      {
        flat->GetPointData()->GetArray("dPdu")->FillComponent(0, 1.0);
      }
      mapper->SetMidLevel(c.MidLevel);
      const Pixels reference =
        render(dmscene::Plane(256, &bricks, HeightScale, c.MidLevel, c.RepeatU),
          vtkDetailMappingMapper::NONE, nullptr);
      const double pom =
        PSNR(reference, render(flat, vtkDetailMappingMapper::PARALLAX_OCCLUSION, nullptr));
      const double normalMapped =
        PSNR(reference, render(flat, vtkDetailMappingMapper::BUMP, nullptr));
      std::printf("%s: POM %.2f dB, Bump %.2f dB\n", c.What, pom, normalMapped);
      check((pom > 28.0 && pom > normalMapped + 5.0) != c.Wrong,
        std::string(c.Wrong ? "POM misses the truth: " : "POM follows the truth: ") + c.What);
    }
    mapper->SetMidLevel(0.0);
  }
  check(psnr[Relief][1] > 30.0 && psnr[Occlusion][1] > 30.0, "Relief and POM above 30 dB at 45");
  for (int a = 0; a < 3; ++a)
  {
    check(bumpAgainstNormalMap[a] > 35.0, "Bump and NormalMap agree");
  }
  return check.Result();
}
