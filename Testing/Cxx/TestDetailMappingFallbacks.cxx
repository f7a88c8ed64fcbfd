// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// Missing and bad input to vtkDetailMappingMapper: each case warns once, names what is
// wrong, renders the best technique still possible (GetRenderedTechnique), and gives a lit
// image, never a black one. A shader that does not compile gives an error naming the
// technique, and VTK's shader log names it too. An OpenGL context without a feature the
// mapper needs is played by a mapper that reports it missing.
#include "DetailMappingSceneUtilities.h"
#include "DetailMappingTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDetailMappingMapper.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkShaderProperty.h"
#include "vtkStringOutputWindow.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVersionMacros.h"

#include <functional>
#include <set>

namespace
{
using Technique = vtkDetailMappingMapper::Techniques;
using Feature = vtkDetailMappingMapper::ContextFeatures;

// A mapper whose OpenGL context lacks the features in Missing.
class vtkFeatureLackingMapper : public vtkDetailMappingMapper
{
public:
  static vtkFeatureLackingMapper* New();
  vtkTypeMacro(vtkFeatureLackingMapper, vtkDetailMappingMapper);
  std::set<int> Missing;

protected:
  vtkFeatureLackingMapper() = default;
  bool IsContextFeatureSupported(vtkOpenGLRenderWindow* window, int feature) override
  {
    return !this->Missing.count(feature) &&
      this->Superclass::IsContextFeatureSupported(window, feature);
  }
};
vtkStandardNewMacro(vtkFeatureLackingMapper);

struct Scene
{
  vtkRenderWindow* Window = dmscene::SharedWindow();
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkActor> Actor;
  vtkNew<vtkFeatureLackingMapper> Mapper;
  vtkNew<dmtest::MessageCatcher> Messages;

  Scene(vtkPolyData* mesh, const std::set<int>& missing = {})
  {
    this->Mapper->Missing = missing;
    this->Window->SetSize(48, 48);
    this->Window->SetMultiSamples(0);
    this->Window->AddRenderer(this->Renderer);
    this->Renderer->AddActor(this->Actor);
    this->Actor->SetMapper(this->Mapper);
    this->Mapper->SetInputData(mesh);
    this->Messages->Watch(this->Mapper);
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(0.0, -1.2, 1.2);
    camera->SetViewUp(0.0, 0.0, 1.0);
    this->Renderer->ResetCamera();
  }
  ~Scene() { this->Window->RemoveRenderer(this->Renderer); }

  // The window's pixels.
  dmscene::Pixels Grab()
  {
    this->Window->Render();
    return dmscene::Grab(this->Window);
  }

  // The mean brightness (0..255) of the window's pixels.
  double Render()
  {
    const dmscene::Pixels pixels = this->Grab();
    double sum = 0.0;
    for (unsigned char value : pixels)
    {
      sum += value;
    }
    return sum / pixels.size();
  }
};
}

int TestDetailMappingFallbacks(int, char*[])
{
  dmtest::Checker check;
  dmscene::Bricks bricks;
  auto height = dmscene::HeightMap(bricks, 64);
  auto normal = dmscene::NormalMap(bricks, 64, 0.05, 1.0, 1.0);
  auto plane = dmscene::Plane(1);

  // One case: a mesh, a configuration, the technique that must render, the words the
  // single warning must contain (none: no warning at all) and the features the OpenGL
  // context lacks.
  auto run = [&](const std::string& what, vtkPolyData* mesh,
               const std::function<void(vtkDetailMappingMapper*)>& configure, int expected,
               const std::vector<std::string>& words, const std::set<int>& missing = {})
  {
    Scene scene(mesh, missing);
    scene.Mapper->SetHeightMap(height);
    scene.Mapper->SetNormalMap(normal);
    scene.Mapper->SetHeightScale(0.05);
    configure(scene.Mapper);
    const double first = scene.Render();
    const double second = scene.Render();
    check(scene.Mapper->GetRenderedTechnique() == expected,
      what + ": renders " + vtkDetailMappingMapper::GetTechniqueAsString(expected) + ", got " +
        vtkDetailMappingMapper::GetTechniqueAsString(scene.Mapper->GetRenderedTechnique()));
    check(scene.Messages->Errors.empty(), what + ": no errors");
    if (words.empty())
    {
      check(scene.Messages->Warnings.empty(), what + ": no warning");
    }
    else
    {
      check(scene.Messages->Warnings.size() == 1,
        what + ": one warning over two renders, got " +
          std::to_string(scene.Messages->Warnings.size()));
      check(scene.Messages->WarningMentions(words), what + ": the warning says what is wrong");
    }
    for (const auto& text : scene.Messages->Warnings)
    {
      std::cout << what << ": " << text << "\n";
    }
    for (const auto& text : scene.Messages->Errors)
    {
      std::cout << what << ": error: " << text << "\n";
    }
    check(first > 20.0 && std::abs(first - second) < 1e-9,
      what + ": a lit image, the same twice (mean " + std::to_string(first) + ")");
  };

  auto without = [&](const char* array, bool tcoords)
  {
    auto mesh = vtkSmartPointer<vtkPolyData>::New();
    mesh->DeepCopy(plane);
    if (array)
    {
      mesh->GetPointData()->RemoveArray(array);
    }
    if (tcoords)
    {
      mesh->GetPointData()->SetTCoords(nullptr);
    }
    return mesh;
  };
  auto image = [](int components)
  {
    auto map = vtkSmartPointer<vtkImageData>::New();
    map->SetDimensions(8, 8, 1);
    map->AllocateScalars(VTK_UNSIGNED_CHAR, components);
    map->GetPointData()->GetScalars()->Fill(128);
    return map;
  };

  run("all inputs", plane, [](vtkDetailMappingMapper* m) { m->SetTechniqueToParallaxOcclusion(); },
    Technique::PARALLAX_OCCLUSION, {});
  run("no tangents", without("MikkTSpaceTangents", false),
    [](vtkDetailMappingMapper* m) { m->SetTechniqueToRelief(); }, Technique::RELIEF,
    { "Relief", "tangents", "MikkTSpaceTangents", "screen-space" });
  run("3-component tangents", plane,
    [](vtkDetailMappingMapper* m)
    {
      m->SetTechniqueToNormalMap();
      m->SetTangentsArrayName("dPdu");
    },
    Technique::NORMAL_MAP, { "NormalMap", "3 components" });
  run("object space needs no tangents", without("MikkTSpaceTangents", false),
    [](vtkDetailMappingMapper* m)
    {
      m->SetTechniqueToNormalMap();
      m->SetNormalSpaceToObject();
    },
    Technique::NORMAL_MAP, {});
  run("no texture coordinates", without(nullptr, true),
    [](vtkDetailMappingMapper* m) { m->SetTechniqueToBump(); }, Technique::NONE,
    { "Bump", "texture coordinates" });
  run("no height map, a normal map", plane,
    [](vtkDetailMappingMapper* m)
    {
      m->SetTechniqueToParallax();
      m->SetHeightMap(nullptr);
    },
    Technique::NORMAL_MAP, { "Parallax", "height map", "NormalMap" });
  run("no maps at all", plane,
    [](vtkDetailMappingMapper* m)
    {
      m->SetTechniqueToSteepParallax();
      m->SetHeightMap(nullptr);
      m->SetNormalMap(nullptr);
    },
    Technique::NONE, { "SteepParallax", "height map", "None" });
  run("no normal map", plane,
    [](vtkDetailMappingMapper* m)
    {
      m->SetTechniqueToNormalMap();
      m->SetNormalMap(nullptr);
    },
    Technique::BUMP, { "NormalMap", "normal map", "Bump" });
  run("HeightComponent past the height map's channels", plane,
    [&](vtkDetailMappingMapper* m)
    {
      m->SetTechniqueToBump();
      m->SetHeightMap(image(3));
      m->SetHeightComponent(3);
      m->SetNormalMap(nullptr);
    },
    Technique::NONE, { "Bump", "height map has 3 components, HeightComponent is 3", "None" });
  run("1-component normal map", plane,
    [&](vtkDetailMappingMapper* m)
    {
      m->SetTechniqueToNormalMap();
      m->SetNormalMap(image(1));
    },
    Technique::BUMP, { "NormalMap", "normal map has 1 components", "Bump" });
  run("2-component normal map", plane,
    [&](vtkDetailMappingMapper* m)
    {
      m->SetTechniqueToNormalMap();
      m->SetNormalMap(image(2));
    },
    Technique::NORMAL_MAP, {});
  run("HeightScale 0", plane,
    [](vtkDetailMappingMapper* m)
    {
      m->SetTechniqueToRelief();
      m->SetNormalMap(nullptr);
      m->SetHeightScale(0.0);
    },
    Technique::NONE, { "Relief", "HeightScale is 0" });
  run("negative HeightScale", plane,
    [](vtkDetailMappingMapper* m)
    {
      m->SetTechniqueToParallaxOcclusion();
      m->SetHeightScale(-0.05);
    },
    Technique::PARALLAX_OCCLUSION, { "HeightScale is negative" });
  run("MaxSteps < MinSteps", plane,
    [](vtkDetailMappingMapper* m)
    {
      m->SetTechniqueToParallaxOcclusion();
      m->SetMinSteps(16);
      m->SetMaxSteps(4);
    },
    Technique::PARALLAX_OCCLUSION, { "MaxSteps 4", "MinSteps 16" });
  run("absurd MaxSteps", plane,
    [](vtkDetailMappingMapper* m)
    {
      m->SetTechniqueToSteepParallax();
      m->SetMaxSteps(1000000);
    },
    Technique::STEEP_PARALLAX, { "MaxSteps 1000000", "clamped" });
  run("VertexDisplacement under Bump", plane,
    [](vtkDetailMappingMapper* m)
    {
      m->SetTechniqueToBump();
      m->VertexDisplacementOn();
    },
    Technique::BUMP, {});
  run("VertexDisplacement under a parallax technique", plane,
    [](vtkDetailMappingMapper* m)
    {
      m->SetTechniqueToRelief();
      m->VertexDisplacementOn();
    },
    Technique::RELIEF, { "VertexDisplacement", "Relief displaces the surface already", "off" });
  run("VertexDisplacement without dP/du", without("dPdu", false),
    [](vtkDetailMappingMapper* m) { m->VertexDisplacementOn(); }, Technique::NONE,
    { "VertexDisplacement", "dP/du", "off" });
  run("SelfShadowing without a height map", plane,
    [](vtkDetailMappingMapper* m)
    {
      m->SetTechniqueToNormalMap();
      m->SelfShadowingOn();
    },
    Technique::NORMAL_MAP, { "SelfShadowing needs a height map", "NormalMap" });

  run("DepthCorrection under VertexDisplacement", plane,
    [](vtkDetailMappingMapper* m)
    {
      m->SetTechniqueToNormalMap();
      m->VertexDisplacementOn();
      m->DepthCorrectionOn();
    },
    Technique::NORMAL_MAP, { "DepthCorrection", "displaced", "off" });
  // Tessellation: VTK >= 9.4 draws it; before, it falls back as a context without it does.
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 4, 0)
  run("Tessellation", plane, [](vtkDetailMappingMapper* m) { m->SetTechniqueToTessellation(); },
    Technique::TESSELLATION, {});
#endif
  run("Tessellation without tessellation shaders", plane,
    [](vtkDetailMappingMapper* m) { m->SetTechniqueToTessellation(); },
    Technique::PARALLAX_OCCLUSION,
    { "Tessellation", "no tessellation shaders", "ParallaxOcclusion and DepthCorrection" },
    { Feature::TESSELLATION_SHADERS });
  run("Tessellation without dP/du", without("dPdu", false),
    [](vtkDetailMappingMapper* m) { m->SetTechniqueToTessellation(); },
    Technique::PARALLAX_OCCLUSION,
    { "Tessellation", VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 4, 0) ? "dP/du" : "no tessellation",
      "ParallaxOcclusion" });
  run("Tessellation without texture coordinates", without(nullptr, true),
    [](vtkDetailMappingMapper* m) { m->SetTechniqueToTessellation(); }, Technique::NONE,
    { "Tessellation needs texture coordinates" });
  run("Tessellation without a height map", plane,
    [](vtkDetailMappingMapper* m)
    {
      m->SetTechniqueToTessellation();
      m->SetHeightMap(nullptr);
    },
    Technique::NORMAL_MAP, { "Tessellation", "no height map", "NormalMap" });

  // An OpenGL context without float textures, then without 16-bit ones too, then without
  // vertex texture fetch.
  run("no float textures", plane, [](vtkDetailMappingMapper* m) { m->SetTechniqueToRelief(); },
    Technique::RELIEF, { "no float textures", "height map", "16-bit" },
    { Feature::FLOAT_TEXTURES });
  run("no float or 16-bit textures", plane,
    [](vtkDetailMappingMapper* m) { m->SetTechniqueToParallax(); }, Technique::NORMAL_MAP,
    { "Parallax", "neither float nor 16-bit textures", "height map", "NormalMap" },
    { Feature::FLOAT_TEXTURES, Feature::NORMALIZED_16_BIT_TEXTURES });
  run("no float or 16-bit textures, no normal map", plane,
    [](vtkDetailMappingMapper* m)
    {
      m->SetTechniqueToBump();
      m->SetNormalMap(nullptr);
    },
    Technique::NONE, { "Bump", "neither float nor 16-bit textures", "None" },
    { Feature::FLOAT_TEXTURES, Feature::NORMALIZED_16_BIT_TEXTURES });
  run("no vertex texture fetch", plane,
    [](vtkDetailMappingMapper* m)
    {
      m->SetTechniqueToBump();
      m->VertexDisplacementOn();
    },
    Technique::BUMP, { "VertexDisplacement", "texture lookups in the vertex shader", "off" },
    { Feature::VERTEX_TEXTURE_FETCH });

  // The maps a context without float textures holds in 16 bits, and in 8 bits without
  // 16-bit textures either, render as the float ones (the heights spread over their range:
  // here a relief of heights 0.25 to 0.75); an 8-bit height map would not.
  {
    auto narrowHeight = vtkSmartPointer<vtkImageData>::New();
    narrowHeight->DeepCopy(height);
    vtkDataArray* heights = narrowHeight->GetPointData()->GetScalars();
    for (vtkIdType i = 0; i < heights->GetNumberOfTuples(); ++i)
    {
      heights->SetComponent(i, 0, 0.25 + 0.5 * heights->GetComponent(i, 0));
    }
    auto bytes = vtkSmartPointer<vtkImageData>::New();
    bytes->SetDimensions(narrowHeight->GetDimensions());
    bytes->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    for (vtkIdType i = 0; i < heights->GetNumberOfTuples(); ++i)
    {
      bytes->GetPointData()->GetScalars()->SetComponent(
        i, 0, std::round(255.0 * heights->GetComponent(i, 0)));
    }
    auto render = [&](vtkImageData* heightMap, vtkImageData* normalMap, int technique,
                    const std::set<int>& missing)
    {
      Scene scene(plane, missing);
      scene.Mapper->SetTechnique(technique);
      scene.Mapper->SetHeightMap(heightMap);
      scene.Mapper->SetNormalMap(normalMap);
      scene.Mapper->SetHeightScale(0.2);
      scene.Mapper->SetMidLevel(0.5);
      const dmscene::Pixels pixels = scene.Grab();
      check(scene.Mapper->GetRenderedTechnique() == technique, "map precision: no fallback");
      return pixels;
    };
    auto difference = [](const dmscene::Pixels& a, const dmscene::Pixels& b)
    {
      double sum = 0.0;
      for (size_t i = 0; i < a.size(); ++i)
      {
        sum += std::abs(a[i] - b[i]);
      }
      return sum / a.size();
    };
    const int relief = Technique::RELIEF;
    const dmscene::Pixels floats = render(narrowHeight, nullptr, relief, {});
    const double sixteen =
      difference(floats, render(narrowHeight, nullptr, relief, { Feature::FLOAT_TEXTURES }));
    const double eight = difference(floats, render(bytes, nullptr, relief, {}));
    const int normalMap = Technique::NORMAL_MAP;
    const dmscene::Pixels floatNormals = render(nullptr, normal, normalMap, {});
    const double eightNormals = difference(floatNormals,
      render(nullptr, normal, normalMap,
        { Feature::FLOAT_TEXTURES, Feature::NORMALIZED_16_BIT_TEXTURES }));
    std::cout << "against float maps: 16-bit heights " << sixteen << ", 8-bit heights " << eight
              << ", 8-bit normals " << eightNormals << "\n";
    check(sixteen < 0.25 * eight, "map precision: 16-bit heights keep the float image");
    check(eightNormals < 0.5, "map precision: an 8-bit normal map in 8 bits");
  }

  // An unlit actor has no normal to perturb: warned, drawn in its colour.
  {
    Scene scene(plane);
    scene.Mapper->SetTechniqueToBump();
    scene.Mapper->SetHeightMap(height);
    scene.Actor->GetProperty()->LightingOff();
    const double mean = scene.Render();
    scene.Render();
    check(scene.Messages->Warnings.size() == 1 &&
        scene.Messages->WarningMentions({ "Bump", "no lit surface normal" }),
      "unlit actor: one warning");
    check(mean > 20.0, "unlit actor: drawn");
  }

  // A detail shader that fails to compile (here because a user replacement clashes with
  // one of its names): an error that names the technique and holds VTK's shader log,
  // plain shading, no crash.
  {
    vtkNew<vtkStringOutputWindow> log;
    vtkSmartPointer<vtkOutputWindow> previous = vtkOutputWindow::GetInstance();
    vtkOutputWindow::SetInstance(log);
    Scene scene(plane);
    scene.Mapper->SetTechniqueToRelief();
    scene.Mapper->SetHeightMap(height);
    scene.Actor->GetShaderProperty()->AddFragmentShaderReplacement(
      "//VTK::Normal::Dec", true, "//VTK::Normal::Dec\n#define dmBuildFrame 1\n", false);
    const double mean = scene.Render();
    scene.Render();
    vtkOutputWindow::SetInstance(previous);
    check(scene.Messages->Errors.size() == 1 &&
        scene.Messages->ErrorMentions({ "technique Relief", "did not compile" }),
      "compile error: one error naming the technique");
    const std::string text = log->GetOutput();
    check(text.find("// vtkDetailMappingMapper technique: Relief") != std::string::npos &&
        text.find("error") != std::string::npos,
      "compile error: VTK's shader log shows the source with the technique's name");
    check(scene.Mapper->GetRenderedTechnique() == Technique::NONE, "compile error: renders None");
    check(mean > 20.0, "compile error: still drawn");
  }
  return check.Result();
}
