// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// vtkDetailMappingMapper gives the same picture whichever way the same surface reaches it:
// with or without dP/du and dP/dv, with or without tangents (screen-space frames), moved by
// the actor or by its points; it honours the MikkTSpace handedness on mirrored UVs (the
// two halves of a mirrored plane light identically, and wrong handedness would not); it
// follows run-time changes without stale shaders; several actors share one mapper; back
// faces are lit; a mapper shallow-copied from another renders as that one does.
#include "DetailMappingSceneUtilities.h"
#include "DetailMappingTestUtilities.h"

#include "vtkActor.h"
#include "vtkAssemblyNode.h"
#include "vtkAssemblyPath.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkDetailMappingMapper.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

#include <functional>
#include <vector>

namespace
{
constexpr int Size = 96;
constexpr double HeightScale = 0.05;

using dmscene::Pixels;

struct Scene
{
  vtkRenderWindow* Window = dmscene::SharedWindow();
  vtkNew<vtkRenderer> Renderer;
  vtkNew<dmtest::MessageCatcher> Messages;

  Scene()
  {
    this->Window->SetSize(Size, Size);
    this->Window->SetMultiSamples(0);
    this->Window->AddRenderer(this->Renderer);
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->SetPositional(false);
    light->SetPosition(-0.6, 0.8, 0.5);
    light->SetFocalPoint(0.0, 0.0, 0.0);
    this->Renderer->AddLight(light);
    this->View(0.0, -1.1, 1.3);
  }
  ~Scene() { this->Window->RemoveRenderer(this->Renderer); }

  void View(double x, double y, double z)
  {
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetFocalPoint(0.0, 0.0, 0.0);
    camera->SetPosition(x, y, z);
    camera->SetViewUp(0.0, 0.0, 1.0);
    camera->SetViewAngle(40.0);
    this->Renderer->ResetCameraClippingRange(-1, 1, -1, 1, -1, 1);
  }

  vtkSmartPointer<vtkActor> Add(vtkDetailMappingMapper* mapper)
  {
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(0.9, 0.7, 0.5);
    this->Renderer->AddActor(actor);
    this->Messages->Watch(mapper);
    return actor;
  }

  Pixels Render()
  {
    this->Window->Render();
    return dmscene::Grab(this->Window);
  }
};

double Difference(const Pixels& a, const Pixels& b)
{
  double sum = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
  {
    sum += std::abs(a[i] - b[i]);
  }
  return sum / a.size();
}

double Mean(const Pixels& a)
{
  double sum = 0.0;
  for (unsigned char value : a)
  {
    sum += value;
  }
  return sum / a.size();
}

// Left against mirrored right half, per channel.
double MirrorDifference(const Pixels& a)
{
  double sum = 0.0;
  for (int y = 0; y < Size; ++y)
  {
    for (int x = 0; x < Size / 2; ++x)
    {
      for (int c = 0; c < 3; ++c)
      {
        sum += std::abs(a[3 * (y * Size + x) + c] - a[3 * (y * Size + Size - 1 - x) + c]);
      }
    }
  }
  return sum / (3.0 * Size * Size / 2);
}

vtkSmartPointer<vtkDetailMappingMapper> MakeMapper(vtkPolyData* mesh, vtkImageData* height,
  vtkImageData* normal, int technique, double scale = HeightScale)
{
  auto mapper = vtkSmartPointer<vtkDetailMappingMapper>::New();
  mapper->SetInputData(mesh);
  mapper->SetHeightMap(height);
  mapper->SetNormalMap(normal);
  mapper->SetTechnique(technique);
  mapper->SetHeightScale(scale);
  return mapper;
}

vtkSmartPointer<vtkPolyData> Without(vtkPolyData* mesh, const std::vector<const char*>& arrays)
{
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(mesh);
  for (const char* name : arrays)
  {
    copy->GetPointData()->RemoveArray(name);
  }
  return copy;
}

// A unit square whose right half (u = 2x) mirrors its left half (u = -2x): the halves have
// their own points, the left one tangent (-1, 0, 0, leftW).
vtkSmartPointer<vtkPolyData> MirroredPlane(double leftW)
{
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> quads;
  vtkNew<vtkFloatArray> tcoords;
  tcoords->SetNumberOfComponents(2);
  vtkNew<vtkFloatArray> normals;
  normals->SetNumberOfComponents(3);
  vtkNew<vtkFloatArray> tangents;
  tangents->SetName("MikkTSpaceTangents");
  tangents->SetNumberOfComponents(4);
  for (int half = 0; half < 2; ++half)
  {
    const double side = half == 0 ? -1.0 : 1.0;
    const vtkIdType first = points->GetNumberOfPoints();
    const double corners[4][2] = { { 0, 0 }, { 0.5, 0 }, { 0.5, 1 }, { 0, 1 } };
    for (const auto& corner : corners)
    {
      points->InsertNextPoint(side * corner[0], corner[1] - 0.5, 0.0);
      tcoords->InsertNextTuple2(2.0 * corner[0], corner[1]);
      normals->InsertNextTuple3(0.0, 0.0, 1.0);
      tangents->InsertNextTuple4(side, 0.0, 0.0, half == 0 ? leftW : 1.0);
    }
    // counter-clockwise seen from +z on both halves
    const vtkIdType quad[4] = { first, first + (half ? 1 : 3), first + 2, first + (half ? 3 : 1) };
    quads->InsertNextCell(4, quad);
  }
  mesh->SetPoints(points);
  mesh->SetPolys(quads);
  mesh->GetPointData()->SetTCoords(tcoords);
  mesh->GetPointData()->SetNormals(normals);
  mesh->GetPointData()->AddArray(tangents);
  return mesh;
}
}

int TestDetailMappingConsistency(int, char*[])
{
  dmtest::Checker check;
  dmscene::Bricks bricks;
  auto height = dmscene::HeightMap(bricks, 128);
  auto normal = dmscene::NormalMap(bricks, 128, HeightScale, 1.0, 1.0);
  auto plane = dmscene::Plane(2);

  // The same frames, three ways.
  {
    Pixels images[3];
    const std::vector<std::vector<const char*>> removed = { {}, { "dPdu", "dPdv" },
      { "dPdu", "dPdv", "MikkTSpaceTangents" } };
    for (int i = 0; i < 3; ++i)
    {
      Scene scene;
      auto mesh = Without(plane, removed[i]);
      auto mapper = MakeMapper(mesh, height, nullptr, vtkDetailMappingMapper::RELIEF);
      scene.Add(mapper);
      images[i] = scene.Render();
      check(mapper->GetRenderedTechnique() == vtkDetailMappingMapper::RELIEF, "frames: Relief");
    }
    const double noDerivatives = Difference(images[0], images[1]);
    const double noTangents = Difference(images[0], images[2]);
    std::cout << "without dPdu/dPdv: " << noDerivatives << ", without tangents: " << noTangents
              << "\n";
    check(Mean(images[0]) > 15.0, "frames: lit");
    check(noDerivatives < 1.0, "frames: screen-space dP/du, dP/dv match the arrays");
    check(noTangents < 1.0, "frames: screen-space tangents match the arrays on a plane");
  }

  // The actor's transform (rotation, uniform scale 2, translation) against the same
  // transform applied to the points, normals, tangents and derivatives, and HeightScale.
  {
    vtkNew<vtkTransform> transform;
    transform->Translate(0.1, -0.05, 0.02);
    transform->RotateZ(35.0);
    transform->RotateX(-20.0);
    transform->Scale(0.6, 0.6, 0.6);
    // The third image forgets to scale HeightScale with the points: it must differ.
    Pixels images[3];
    for (int i = 0; i < 3; ++i)
    {
      Scene scene;
      vtkSmartPointer<vtkDetailMappingMapper> mapper;
      vtkNew<vtkTransformPolyDataFilter> moved;
      if (i == 0)
      {
        mapper = MakeMapper(plane, height, nullptr, vtkDetailMappingMapper::PARALLAX_OCCLUSION);
        scene.Add(mapper)->SetUserTransform(transform);
      }
      else
      {
        moved->SetInputData(plane);
        moved->SetTransform(transform);
        moved->Update();
        auto mesh = vtkSmartPointer<vtkPolyData>::New();
        mesh->DeepCopy(moved->GetOutput());
        // vtkTransformPolyDataFilter moves points and normals: move the frame arrays.
        for (const char* name : { "MikkTSpaceTangents", "dPdu", "dPdv" })
        {
          vtkDataArray* vectors = mesh->GetPointData()->GetArray(name);
          for (vtkIdType p = 0; p < vectors->GetNumberOfTuples(); ++p)
          {
            double v[4];
            vectors->GetTuple(p, v);
            double w[3];
            transform->TransformVector(v, w);
            if (vectors->GetNumberOfComponents() == 4)
            {
              vtkMath::Normalize(w);
            }
            vectors->SetComponent(p, 0, w[0]);
            vectors->SetComponent(p, 1, w[1]);
            vectors->SetComponent(p, 2, w[2]);
          }
        }
        mapper = MakeMapper(mesh, height, nullptr, vtkDetailMappingMapper::PARALLAX_OCCLUSION,
          (i == 1 ? 0.6 : 1.0) * HeightScale);
        scene.Add(mapper);
      }
      images[i] = scene.Render();
    }
    const double difference = Difference(images[0], images[1]);
    const double unscaled = Difference(images[0], images[2]);
    std::cout << "actor transform against moved points: " << difference
              << ", with HeightScale left unscaled: " << unscaled << "\n";
    check(Mean(images[0]) > 10.0, "transform: lit");
    check(difference < 1.0, "transform: the actor's transform acts like moving the points");
    check(unscaled > 4.0 * (difference + 0.1), "transform: the comparison sees the height");
  }

  // Mirrored UVs: from straight above, with a light in the symmetry plane, both halves must
  // light identically. With the left half's handedness wrong they must not (the check can
  // fail).
  {
    auto mirroredNormal = dmscene::NormalMap(bricks, 128, HeightScale, 0.5, 1.0);
    double mirror[2];
    for (int i = 0; i < 2; ++i)
    {
      Scene scene;
      scene.Renderer->RemoveAllLights();
      vtkNew<vtkLight> light;
      light->SetLightTypeToSceneLight();
      light->SetPositional(false);
      light->SetPosition(0.0, 1.0, 0.6);
      light->SetFocalPoint(0.0, 0.0, 0.0);
      scene.Renderer->AddLight(light);
      vtkCamera* camera = scene.Renderer->GetActiveCamera();
      camera->SetPosition(0.0, 0.0, 3.0);
      camera->SetViewUp(0.0, 1.0, 0.0);
      camera->ParallelProjectionOn();
      camera->SetParallelScale(0.5);
      scene.Renderer->ResetCameraClippingRange(-1, 1, -1, 1, -1, 1);
      auto mesh = MirroredPlane(i == 0 ? -1.0 : 1.0);
      auto mapper = MakeMapper(mesh, nullptr, mirroredNormal, vtkDetailMappingMapper::NORMAL_MAP);
      scene.Add(mapper);
      mirror[i] = MirrorDifference(scene.Render());
    }
    std::cout << "mirror difference: MikkTSpace handedness " << mirror[0] << ", ignored "
              << mirror[1] << "\n";
    check(mirror[0] < 1.0, "mirrored UVs: both halves light identically");
    check(mirror[1] > 4.0 * (mirror[0] + 0.5), "mirrored UVs: wrong handedness would show");
  }

  // Run-time changes: technique, property (flat, PBR with and without self-shadowing,
  // colour) and HeightScale, on one mapper; two actors sharing it.
  {
    Scene scene;
    auto mapper = MakeMapper(plane, height, normal, vtkDetailMappingMapper::NONE);
    vtkSmartPointer<vtkActor> actor = scene.Add(mapper);
    const Pixels none = scene.Render();
    mapper->SetTechniqueToParallaxOcclusion();
    const Pixels pom = scene.Render();
    check(Difference(none, pom) > 3.0, "run time: switching the technique changes the image");
    mapper->SetHeightScale(2.0 * HeightScale);
    const Pixels deeper = scene.Render();
    check(Difference(pom, deeper) > 1.0, "run time: HeightScale changes the image");
    actor->GetProperty()->SetInterpolationToFlat();
    const Pixels flat = scene.Render();
    check(Difference(deeper, flat) < 1e-9, "run time: flat interpolation keeps the detail");
    actor->GetProperty()->SetInterpolationToPBR();
    mapper->SelfShadowingOn();
    const Pixels pbr = scene.Render();
    mapper->SelfShadowingOff();
    const Pixels pbrUnshadowed = scene.Render();
    check(Difference(flat, pbr) > 3.0 && Difference(pbr, pbrUnshadowed) > 0.2 &&
        mapper->GetRenderedTechnique() == vtkDetailMappingMapper::PARALLAX_OCCLUSION,
      "run time: PBR, and self-shadowing under it, are followed");
    actor->GetProperty()->SetInterpolationToFlat();
    check(Difference(flat, scene.Render()) < 1e-9, "run time: back to flat interpolation");

    actor->GetProperty()->SetColor(0.3, 0.7, 0.9);
    const Pixels blue = scene.Render();
    check(Difference(flat, blue) > 3.0 &&
        mapper->GetRenderedTechnique() == vtkDetailMappingMapper::PARALLAX_OCCLUSION,
      "run time: a property change is followed");
    mapper->SetTechniqueToNone();
    mapper->SetHeightScale(HeightScale);
    actor->GetProperty()->SetColor(0.9, 0.7, 0.5);
    actor->GetProperty()->SetInterpolationToPhong();
    check(Difference(none, scene.Render()) < 1e-9, "run time: back to the first image");

    // A second actor beside the first, sharing the mapper: the first one's pixels stay.
    mapper->SetTechniqueToRelief();
    const Pixels one = scene.Render();
    vtkSmartPointer<vtkActor> second = scene.Add(mapper);
    second->SetPosition(5.0, 0.0, 0.0);
    const Pixels two = scene.Render();
    check(Difference(one, two) < 1e-9, "shared mapper: the first actor is unchanged");
    second->SetPosition(0.0, 0.0, 0.0);
    actor->SetPosition(5.0, 0.0, 0.0);
    check(Difference(one, scene.Render()) < 1e-9, "shared mapper: the second draws the same");
  }

  // Self-shadowing only darkens, and only where a light can be blocked: under a light at 25
  // degrees, joints beside the bricks go dark; under a light along the normal nothing does.
  // So under Phong and under PBR, where the same shadow scales each light's radiance: the
  // two darken the same pixels.
  {
    const char* names[2] = { "Phong", "PBR" };
    std::vector<bool> shadowMasks[2];
    for (int interpolation = 0; interpolation < 2; ++interpolation)
    {
      double darker[2];
      double brighter[2];
      const double elevations[2] = { 25.0, 90.0 };
      for (int e = 0; e < 2; ++e)
      {
        Pixels images[2];
        for (int shadowed = 0; shadowed < 2; ++shadowed)
        {
          Scene scene;
          scene.Renderer->RemoveAllLights();
          vtkNew<vtkLight> light;
          light->SetLightTypeToSceneLight();
          light->SetPositional(false);
          const double elevation = vtkMath::RadiansFromDegrees(elevations[e]);
          light->SetPosition(-std::cos(elevation), 0.0, std::sin(elevation));
          light->SetFocalPoint(0.0, 0.0, 0.0);
          scene.Renderer->AddLight(light);
          auto mapper =
            MakeMapper(plane, height, nullptr, vtkDetailMappingMapper::PARALLAX_OCCLUSION);
          mapper->SetSelfShadowing(shadowed == 1);
          vtkProperty* property = scene.Add(mapper)->GetProperty();
          if (interpolation == 1)
          {
            property->SetInterpolationToPBR();
            property->SetRoughness(0.4);
          }
          images[shadowed] = scene.Render();
          check(scene.Messages->Warnings.empty(),
            std::string(names[interpolation]) + " self-shadowing: no warning");
        }
        long dark = 0;
        long bright = 0;
        std::vector<bool> mask(images[0].size() / 3, false);
        for (size_t p = 0; p < images[0].size(); ++p)
        {
          const bool isDarker = images[1][p] + 10 < images[0][p];
          dark += isDarker;
          bright += images[1][p] > images[0][p] + 2;
          mask[p / 3] = mask[p / 3] || isDarker;
        }
        darker[e] = static_cast<double>(dark) / images[0].size();
        brighter[e] = static_cast<double>(bright) / images[0].size();
        if (e == 0)
        {
          shadowMasks[interpolation] = mask;
        }
      }
      std::cout << names[interpolation] << " self-shadowing: darker " << darker[0]
                << " at 25 degrees, " << darker[1] << " at 90; brighter " << brighter[0] << ", "
                << brighter[1] << "\n";
      const std::string name = names[interpolation];
      check(darker[0] > 0.015, name + " self-shadowing: shadows under a low light");
      check(darker[1] < 0.001, name + " self-shadowing: no shadows under a light along the normal");
      check(brighter[0] < 0.001 && brighter[1] < 0.001, name + " self-shadowing: never brightens");
    }
    long both = 0;
    long either = 0;
    for (size_t p = 0; p < shadowMasks[0].size(); ++p)
    {
      both += shadowMasks[0][p] && shadowMasks[1][p];
      either += shadowMasks[0][p] || shadowMasks[1][p];
    }
    const double overlap = static_cast<double>(both) / std::max(either, 1L);
    std::cout << "self-shadowing: Phong and PBR shadow masks overlap " << overlap << "\n";
    check(overlap > 0.7, "self-shadowing: Phong and PBR shadow the same pixels");
  }

  // The same normals, encoded five ways: tangent space (OpenGL green), tangent space with
  // DirectX green, two channels (z reconstructed), object space and world space (the same
  // as tangent space for this plane and an identity actor); and the same heights as float
  // and as 16-bit integers.
  {
    auto transcode = [&](int components, bool flipGreen)
    {
      vtkDataArray* source = normal->GetPointData()->GetScalars();
      return dmscene::Map(128, VTK_UNSIGNED_CHAR, components,
        [&](double u, double v, double* c)
        {
          const vtkIdType texel =
            static_cast<vtkIdType>(v * 128) * 128 + static_cast<vtkIdType>(u * 128);
          for (int k = 0; k < components; ++k)
          {
            c[k] = source->GetComponent(texel, k) / 255.0;
          }
          c[1] = flipGreen ? 1.0 - c[1] : c[1];
        });
    };
    auto render = [&](vtkImageData* map, vtkImageData* heights, int technique,
                    const std::function<void(vtkDetailMappingMapper*)>& configure)
    {
      Scene scene;
      auto mapper = MakeMapper(plane, heights, map, technique);
      configure(mapper);
      scene.Add(mapper);
      Pixels image = scene.Render();
      check(scene.Messages->Warnings.empty() && mapper->GetRenderedTechnique() == technique,
        "maps: rendered without fallback");
      return image;
    };
    auto nothing = [](vtkDetailMappingMapper*) {};
    const Pixels reference = render(normal, nullptr, vtkDetailMappingMapper::NORMAL_MAP, nothing);
    const double directX = Difference(reference,
      render(transcode(3, true), nullptr, vtkDetailMappingMapper::NORMAL_MAP,
        [](vtkDetailMappingMapper* m) { m->SetGreenConventionToDirectX(); }));
    const double directXAsOpenGL = Difference(
      reference, render(transcode(3, true), nullptr, vtkDetailMappingMapper::NORMAL_MAP, nothing));
    const double twoChannels = Difference(
      reference, render(transcode(2, false), nullptr, vtkDetailMappingMapper::NORMAL_MAP, nothing));
    const double objectSpace = Difference(reference,
      render(normal, nullptr, vtkDetailMappingMapper::NORMAL_MAP,
        [](vtkDetailMappingMapper* m) { m->SetNormalSpaceToObject(); }));
    const double worldSpace = Difference(reference,
      render(normal, nullptr, vtkDetailMappingMapper::NORMAL_MAP,
        [](vtkDetailMappingMapper* m) { m->SetNormalSpaceToWorld(); }));
    std::cout << "normal maps against tangent space: DirectX " << directX << " (read as OpenGL "
              << directXAsOpenGL << "), 2 channels " << twoChannels << ", object space "
              << objectSpace << ", world space " << worldSpace << "\n";
    check(directX < 0.5 && directXAsOpenGL > 2.0, "maps: the DirectX convention flips green");
    check(twoChannels < 1.0, "maps: a 2-channel map reconstructs z");
    check(objectSpace < 0.5 && worldSpace < 0.5, "maps: object and world space");

    auto ushortHeights = vtkSmartPointer<vtkImageData>::New();
    ushortHeights->SetDimensions(128, 128, 1);
    ushortHeights->AllocateScalars(VTK_UNSIGNED_SHORT, 1);
    vtkDataArray* heights = height->GetPointData()->GetScalars();
    for (vtkIdType i = 0; i < heights->GetNumberOfTuples(); ++i)
    {
      ushortHeights->GetPointData()->GetScalars()->SetComponent(
        i, 0, std::round(65535.0 * heights->GetComponent(i, 0)));
    }
    const double sixteenBits =
      Difference(render(nullptr, height, vtkDetailMappingMapper::RELIEF, nothing),
        render(nullptr, ushortHeights, vtkDetailMappingMapper::RELIEF, nothing));
    std::cout << "16-bit against float heights: " << sixteenBits << "\n";
    check(sixteenBits < 0.2, "maps: a 16-bit height map keeps its precision");
  }

  // Surface with edges (VTK adds a geometry shader): the detail survives and the edges show.
  {
    Scene scene;
    auto mapper = MakeMapper(plane, height, nullptr, vtkDetailMappingMapper::PARALLAX_OCCLUSION);
    auto actor = scene.Add(mapper);
    const Pixels plain = scene.Render();
    actor->GetProperty()->EdgeVisibilityOn();
    actor->GetProperty()->SetEdgeColor(0.0, 1.0, 0.0);
    const Pixels edges = scene.Render();
    mapper->SetTechniqueToNone();
    const Pixels edgesOnly = scene.Render();
    check(scene.Messages->Warnings.empty() && scene.Messages->Errors.empty(),
      "edges: no warning or error");
    check(Difference(plain, edges) > 0.5, "edges: drawn");
    check(Difference(edges, edgesOnly) > 3.0, "edges: the detail stays");
  }

  // Hardware picking renders through the detail shaders too, and finds the actor.
  {
    Scene scene;
    auto actor =
      scene.Add(MakeMapper(plane, height, nullptr, vtkDetailMappingMapper::PARALLAX_OCCLUSION));
    const Pixels before = scene.Render();
    vtkAssemblyPath* path = scene.Renderer->PickProp(Size / 2, Size / 2);
    check(
      path && path->GetFirstNode()->GetViewProp() == actor.Get(), "picking: the actor is found");
    check(!scene.Renderer->PickProp(1, Size - 2), "picking: nothing in the background");
    check(Difference(before, scene.Render()) < 1e-9 && scene.Messages->Warnings.empty() &&
        scene.Messages->Errors.empty(),
      "picking: rendering is unchanged after picking");
  }

  // ShallowCopy: a mapper that copies a configured one (every setting away from its default)
  // renders the same picture, and a copy from a plain VTK mapper keeps the detail settings.
  {
    Pixels images[2];
    for (int i = 0; i < 2; ++i)
    {
      Scene scene;
      auto configured = MakeMapper(plane, height, normal, vtkDetailMappingMapper::RELIEF, 0.08);
      configured->SetMidLevel(0.25);
      configured->SetMaxSteps(12);
      configured->SetRefinementSteps(3);
      configured->SelfShadowingOn();
      configured->SetGreenConvention(vtkDetailMappingMapper::DIRECTX);
      configured->SetWrapToMirror();
      configured->ClipToTextureBoundsOn();
      configured->DepthCorrectionOn();
      if (i == 0)
      {
        scene.Add(configured);
      }
      else
      {
        vtkNew<vtkDetailMappingMapper> copy;
        copy->ShallowCopy(configured);
        vtkNew<vtkPolyDataMapper> plain;
        copy->ShallowCopy(plain);
        copy->SetInputData(plane);
        check(copy->GetTechnique() == vtkDetailMappingMapper::RELIEF &&
            copy->GetHeightMap() == height.Get() && copy->GetNormalMap() == normal.Get() &&
            copy->GetSelfShadowing() && copy->GetClipToTextureBounds(),
          "shallow copy: a plain mapper's settings leave the detail settings alone");
        scene.Add(copy);
      }
      images[i] = scene.Render();
      check(scene.Messages->Warnings.empty() && scene.Messages->Errors.empty(),
        "shallow copy: no warning or error");
    }
    std::cout << "shallow copy: difference " << Difference(images[0], images[1]) << "\n";
    check(Difference(images[0], images[1]) < 1e-9, "shallow copy: the same picture");
  }

  // Back faces: seen from below, the relief is lit and is not plain shading.
  {
    Pixels images[2];
    for (int i = 0; i < 2; ++i)
    {
      Scene scene;
      scene.View(0.0, -1.1, -1.3);
      scene.Renderer->RemoveAllLights();
      vtkNew<vtkLight> light;
      light->SetLightTypeToSceneLight();
      light->SetPositional(false);
      light->SetPosition(-0.6, -0.8, -0.5);
      light->SetFocalPoint(0.0, 0.0, 0.0);
      scene.Renderer->AddLight(light);
      scene.Add(MakeMapper(plane, height, nullptr,
        i == 0 ? vtkDetailMappingMapper::NONE : vtkDetailMappingMapper::BUMP));
      images[i] = scene.Render();
    }
    std::cout << "back face: mean " << Mean(images[1]) << ", against None "
              << Difference(images[0], images[1]) << "\n";
    check(Mean(images[1]) > 20.0, "back faces: lit");
    check(Difference(images[0], images[1]) > 3.0, "back faces: the bump shows");
  }
  return check.Result();
}
