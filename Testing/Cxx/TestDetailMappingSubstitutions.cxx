// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Every shader substitution vtkDetailMappingMapper makes applies, for every technique under
// the lightings and representations VTK writes different shaders for: each configuration
// lists the substitutions of the last build (GetAppliedSubstitutions), none may have matched
// nothing (GetFailedSubstitutions), each concern's own must be among them, and the mapper
// reports no error. A template that lacks one of VTK's tags (a user replacement removes it)
// makes the mapper fail loudly: an error naming the substitution, and plain shading.
#include "DetailMappingSceneUtilities.h"
#include "DetailMappingTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDetailMappingMapper.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkShaderProperty.h"
#include "vtkStringArray.h"
#include "vtkTexture.h"

#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace
{
using Mapper = vtkDetailMappingMapper;

bool Has(vtkStringArray* list, const std::string& entry)
{
  return list->LookupValue(entry) >= 0;
}

bool HasPrefix(vtkStringArray* list, const std::string& prefix)
{
  for (vtkIdType i = 0; i < list->GetNumberOfValues(); ++i)
  {
    if (list->GetValue(i).compare(0, prefix.size(), prefix) == 0)
    {
      return true;
    }
  }
  return false;
}
}

int TestDetailMappingSubstitutions(int, char*[])
{
  dmtest::Checker check;
  dmscene::Bricks bricks;
  auto height = dmscene::HeightMap(bricks, 64);
  auto normal = dmscene::NormalMap(bricks, 64, 0.05, 1.0, 1.0);
  auto plane = dmscene::Plane(4);
  vtkNew<vtkTexture> colour;
  colour->SetInputData(dmscene::Map(16, VTK_UNSIGNED_CHAR, 3,
    [](double u, double v, double* c)
    {
      c[0] = u;
      c[1] = v;
      c[2] = 0.5;
    }));

  enum Lighting
  {
    HEADLIGHT,
    DIRECTIONAL,
    POSITIONAL
  };
  const char* const lightingNames[] = { "headlight", "directional", "positional" };

  struct Configuration
  {
    int Technique;
    int Lighting;
    bool PBR;
    bool SelfShadowing;
    bool DepthCorrection;
    bool VertexDisplacement;
    bool Edges;
    bool Texture;
  };
  std::vector<Configuration> configurations;
  for (int technique = Mapper::BUMP; technique <= Mapper::PARALLAX_OCCLUSION; ++technique)
  {
    for (int lighting = HEADLIGHT; lighting <= POSITIONAL; ++lighting)
    {
      for (int pbr = 0; pbr < 2; ++pbr)
      {
        const bool height = technique != Mapper::NORMAL_MAP;
        configurations.push_back(
          { technique, lighting, pbr == 1, height, height && pbr == 0, false, false, pbr == 0 });
      }
    }
    configurations.push_back(
      { technique, DIRECTIONAL, false, technique != Mapper::NORMAL_MAP, false, false, true, true });
  }
  configurations.push_back({ Mapper::NONE, HEADLIGHT, false, false, false, true, false, false });
  configurations.push_back({ Mapper::BUMP, DIRECTIONAL, false, true, false, true, true, false });
  configurations.push_back(
    { Mapper::NORMAL_MAP, HEADLIGHT, true, false, false, true, false, true });

  vtkRenderWindow* window = dmscene::SharedWindow();
  window->SetSize(48, 48);
  window->SetMultiSamples(0);
  for (const Configuration& c : configurations)
  {
    vtkNew<vtkRenderer> renderer;
    window->AddRenderer(renderer);
    if (c.Lighting != HEADLIGHT)
    {
      vtkNew<vtkLight> light;
      light->SetLightTypeToSceneLight();
      light->SetPositional(c.Lighting == POSITIONAL);
      light->SetConeAngle(180.0);
      light->SetPosition(-0.6, 0.8, 0.5);
      light->SetFocalPoint(0.0, 0.0, 0.0);
      renderer->AddLight(light);
      vtkNew<vtkLight> second;
      second->DeepCopy(light);
      second->SetPosition(0.6, 0.2, 0.8);
      renderer->AddLight(second);
    }
    vtkNew<Mapper> mapper;
    mapper->SetInputData(plane);
    mapper->SetTechnique(c.Technique);
    mapper->SetHeightMap(height);
    mapper->SetNormalMap(normal);
    mapper->SetHeightScale(0.05);
    mapper->SetSelfShadowing(c.SelfShadowing);
    mapper->SetDepthCorrection(c.DepthCorrection);
    mapper->SetVertexDisplacement(c.VertexDisplacement);
    vtkNew<dmtest::MessageCatcher> messages;
    messages->Watch(mapper);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    if (c.PBR)
    {
      actor->GetProperty()->SetInterpolationToPBR();
    }
    actor->GetProperty()->SetEdgeVisibility(c.Edges);
    if (c.Texture)
    {
      actor->SetTexture(colour);
    }
    renderer->AddActor(actor);
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetPosition(0.0, -1.1, 1.3);
    camera->SetViewUp(0.0, 0.0, 1.0);
    renderer->ResetCamera();
    window->Render();

    std::string name = std::string(Mapper::GetTechniqueAsString(c.Technique)) + ", " +
      lightingNames[c.Lighting] + (c.PBR ? ", PBR" : ", Phong") +
      (c.SelfShadowing ? ", self-shadowing" : "") +
      (c.DepthCorrection ? ", depth correction" : "") +
      (c.VertexDisplacement ? ", vertex displacement" : "") + (c.Edges ? ", edges" : "") +
      (c.Texture ? ", texture" : "");
    vtkStringArray* applied = mapper->GetAppliedSubstitutions();
    vtkStringArray* failed = mapper->GetFailedSubstitutions();
    std::cout << name << ": " << applied->GetNumberOfValues() << " substitutions\n";
    for (vtkIdType i = 0; i < applied->GetNumberOfValues(); ++i)
    {
      std::cout << "  " << applied->GetValue(i) << "\n";
    }
    for (vtkIdType i = 0; i < failed->GetNumberOfValues(); ++i)
    {
      std::cout << "  FAILED " << failed->GetValue(i) << "\n";
    }
    check(failed->GetNumberOfValues() == 0, name + ": every substitution applied");
    check(messages->Errors.empty() && messages->Warnings.empty(), name + ": no error or warning");
    check(mapper->GetRenderedTechnique() == c.Technique, name + ": rendered as configured");

    // Each concern's own substitutions.
    check(Has(applied, "Normal: VS //VTK::Normal::Impl") &&
        Has(applied, "Normal: VS //VTK::DetailMapping::Dec") &&
        Has(applied, "Normal: VS //VTK::DetailMapping::Impl") &&
        Has(applied, "Normal: FS //VTK::Light::Impl") &&
        Has(applied, "Normal: FS //VTK::DetailMapping::Impl"),
      name + ": the frame and normal (ReplaceShaderNormal)");
    if (c.Technique != Mapper::NONE)
    {
      check(Has(applied, "TCoord: FS //VTK::TCoord::Dec") &&
          Has(applied, "TCoord: FS //VTK::DetailMapping::TCoord::Dec"),
        name + ": the texture coordinates (ReplaceShaderTCoord)");
    }
    check(Has(applied, "PositionVC: VS //VTK::PositionVC::Impl") == c.VertexDisplacement,
      name + ": vertex displacement (ReplaceShaderPositionVC) exactly when on");
    check(Has(applied, "PositionVC: GS //VTK::PositionVC::Impl") == c.Edges &&
        Has(applied, "Normal: GS //VTK::DetailMapping::Dec") == c.Edges,
      name + ": the geometry shader's pass-through exactly with edges");
    check(Has(applied, "Normal: FS //VTK::DepthPeeling::PreColor") == c.DepthCorrection,
      name + ": depth peeling's tag moves exactly with depth correction");
    const bool shadowed = HasPrefix(applied, "Light: FS ");
    check(shadowed == c.SelfShadowing, name + ": self-shadowing (ReplaceShaderLight) when on");
    if (c.SelfShadowing && !c.PBR && c.Lighting == DIRECTIONAL)
    {
      check(Has(applied, "Light: FS df = max(0.0, dot(normalVCVSOutput, -lightDirectionVC1));"),
        name + ": the second light is shadowed too");
    }
    if (c.SelfShadowing && c.PBR && c.Lighting != HEADLIGHT)
    {
      check(Has(applied, "Light: FS radiance = lightColor1"), name + ": the second light too");
    }
    window->RemoveRenderer(renderer);
  }

  // A template without one of VTK's tags the mapper needs: loud, and VTK's plain shading.
  {
    vtkNew<vtkRenderer> renderer;
    window->AddRenderer(renderer);
    vtkNew<Mapper> mapper;
    mapper->SetInputData(plane);
    mapper->SetTechniqueToParallaxOcclusion();
    mapper->SetHeightMap(height);
    mapper->SetHeightScale(0.05);
    vtkNew<dmtest::MessageCatcher> messages;
    messages->Watch(mapper);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetShaderProperty()->AddFragmentShaderReplacement(
      "//VTK::UniformFlow::Impl", true, "", false);
    renderer->AddActor(actor);
    renderer->ResetCamera();
    window->Render();
    vtkStringArray* failed = mapper->GetFailedSubstitutions();
    check(failed->GetNumberOfValues() == 1 &&
        failed->GetValue(0) == "Normal: FS //VTK::UniformFlow::Impl",
      "missing tag: the substitution is listed as failed");
    check(messages->ErrorMentions({ "//VTK::UniformFlow::Impl", "matched nothing" }),
      "missing tag: an error names it");
    for (const auto& text : messages->Errors)
    {
      std::cout << "missing tag: error: " << text << "\n";
    }
    check(mapper->GetRenderedTechnique() == Mapper::NONE,
      std::string("missing tag: plain shading, got ") +
        Mapper::GetTechniqueAsString(mapper->GetRenderedTechnique()));
    window->RemoveRenderer(renderer);
  }
  return check.Result();
}
