// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// vtkDetailMappingGLTFScene on glTF files the test writes itself: two quads side by side,
// the right one mirrored in U, with one constant tangent-space normal map tilted 30 degrees
// towards the image's top (glTF: +Y up) and a base colour texture red in its top half,
// green in its bottom half (as the image is viewed). glTF's V runs down the image. Lit from
// above, both halves must shade the same (the mirrored half's handedness is right), brighter
// than lit from below (up is up), and red on top (the textures are not upside down). The
// same through a .glb; the normal texture's scale 0 must flatten the relief. A second UV
// set: TEXCOORD_1 as above, TEXCOORD_0 upside down (v0 = 1 - v1), both textures on
// texCoord 1: the same checks must pass, and the frames and coordinates must be those of
// TEXCOORD_1 (with TEXCOORD_0 the relief and the colour would be upside down); the normal
// texture alone on texCoord 1 must follow TEXCOORD_1 too, with a warning for the base
// colour. A material without a base colour texture (VTK 9.1's importer drops its normal
// texture: a warning). Bad input: a missing texture file, a normal texture whose UV set the primitive
// lacks (left as VTK rendered it), a primitive without normals.
#include "DetailMappingTestUtilities.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkCamera.h"
#include "vtkDetailMappingGLTFScene.h"
#include "vtkDataArray.h"
#include "vtkDetailMappingMapper.h"
#include "vtkGLTFImporter.h"
#include "vtkLight.h"
#include "vtkMapper.h"
#include "vtkNew.h"
#include "vtkOIIOImageWriter.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <vtksys/Base64.h>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

namespace
{
constexpr int Width = 160;
constexpr int Height = 80;

struct Options
{
  double NormalScale = 1.0;
  bool Normals = true;
  int NormalTexCoord = 0;
  int ColorTexCoord = 0;
  bool ColorTexture = true;
  bool SecondUV = false; // TEXCOORD_1 as TEXCOORD_0 was, TEXCOORD_0 upside down
  std::string NormalImage = "normal.png";
};

template <typename T>
void Append(std::string& buffer, const std::vector<T>& values)
{
  buffer.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
}

// The geometry: positions, normals, UVs (glTF's: v = 0 at the top), uint16 indices, and
// with a second UV set, TEXCOORD_1 (the UVs; TEXCOORD_0 is then upside down).
std::string GeometryBuffer(const Options& options, std::vector<size_t>& offsets)
{
  const std::vector<float> positions = { -1, -0.5f, 0, 0, -0.5f, 0, 0, 0.5f, 0, -1, 0.5f, 0, //
    0, -0.5f, 0, 1, -0.5f, 0, 1, 0.5f, 0, 0, 0.5f, 0 };
  std::vector<float> normal;
  for (int i = 0; i < 8; ++i)
  {
    normal.insert(normal.end(), { 0, 0, 1 });
  }
  // Left quad: u = 0..1 left to right; right quad mirrored: u = 1..0.
  const std::vector<float> uvs = { 0, 1, 1, 1, 1, 0, 0, 0, 1, 1, 0, 1, 0, 0, 1, 0 };
  std::vector<float> upsideDown = uvs;
  for (size_t i = 1; i < upsideDown.size(); i += 2)
  {
    upsideDown[i] = 1.0f - upsideDown[i];
  }
  const std::vector<uint16_t> indices = { 0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7 };
  std::string buffer;
  offsets.push_back(buffer.size());
  Append(buffer, positions);
  offsets.push_back(buffer.size());
  if (options.Normals)
  {
    Append(buffer, normal);
  }
  offsets.push_back(buffer.size());
  Append(buffer, options.SecondUV ? upsideDown : uvs);
  offsets.push_back(buffer.size());
  Append(buffer, indices);
  offsets.push_back(buffer.size());
  if (options.SecondUV)
  {
    Append(buffer, uvs);
    offsets.push_back(buffer.size());
  }
  return buffer;
}

// The glTF JSON; `bufferUri` empty: the GLB's own binary chunk.
std::string Document(const Options& options, const std::string& bufferUri, size_t length,
  const std::vector<size_t>& offsets)
{
  std::ostringstream attributes;
  attributes << "\"POSITION\": 0, " << (options.Normals ? "\"NORMAL\": 1, " : "")
             << "\"TEXCOORD_0\": 2" << (options.SecondUV ? ", \"TEXCOORD_1\": 4" : "");
  std::ostringstream json;
  json << "{\"asset\": {\"version\": \"2.0\"}, \"scene\": 0, \"scenes\": [{\"nodes\": [0]}],\n"
       << "\"nodes\": [{\"mesh\": 0}],\n"
       << "\"meshes\": [{\"primitives\": [{\"attributes\": {" << attributes.str()
       << "}, \"indices\": 3, \"material\": 0}]}],\n"
       << "\"materials\": [{\"normalTexture\": {\"index\": 0, \"scale\": " << options.NormalScale
       << ", \"texCoord\": " << options.NormalTexCoord << "},\n"
       << "  \"pbrMetallicRoughness\": {"
       << (options.ColorTexture ? "\"baseColorTexture\": {\"index\": 1, \"texCoord\": " +
               std::to_string(options.ColorTexCoord) + "}, "
                                : std::string())
       << "\"metallicFactor\": 0.0, \"roughnessFactor\": 1.0}}],\n"
       << "\"textures\": [{\"source\": 0}, {\"source\": 1}],\n"
       << "\"images\": [{\"uri\": \"" << options.NormalImage << "\"}, {\"uri\": \"color.png\"}],\n"
       << "\"buffers\": [{\"byteLength\": " << length
       << (bufferUri.empty() ? "" : ", \"uri\": \"" + bufferUri + "\"") << "}],\n"
       << "\"bufferViews\": [";
  for (size_t v = 0; v + 1 < offsets.size(); ++v)
  {
    json << (v ? ", " : "") << "{\"buffer\": 0, \"byteOffset\": " << offsets[v]
         << ", \"byteLength\": " << offsets[v + 1] - offsets[v] << "}";
  }
  json << "],\n\"accessors\": [{\"bufferView\": 0, \"componentType\": 5126, \"count\": 8, "
          "\"type\": \"VEC3\", \"min\": [-1, -0.5, 0], \"max\": [1, 0.5, 0]}, "
       << "{\"bufferView\": 1, \"componentType\": 5126, \"count\": 8, \"type\": \"VEC3\"}, "
       << "{\"bufferView\": 2, \"componentType\": 5126, \"count\": 8, \"type\": \"VEC2\"}, "
       << "{\"bufferView\": 3, \"componentType\": 5123, \"count\": 12, \"type\": \"SCALAR\"}"
       << (options.SecondUV
              ? ", {\"bufferView\": 4, \"componentType\": 5126, \"count\": 8, \"type\": \"VEC2\"}"
              : "")
       << "]}\n";
  return json.str();
}

void WriteGLTF(const std::string& path, const Options& options)
{
  std::vector<size_t> offsets;
  const std::string buffer = GeometryBuffer(options, offsets);
  std::vector<unsigned char> encoded(buffer.size() * 2 + 8);
  const size_t n = vtksysBase64_Encode(
    reinterpret_cast<const unsigned char*>(buffer.data()), buffer.size(), encoded.data(), 0);
  const std::string uri = "data:application/octet-stream;base64," +
    std::string(reinterpret_cast<const char*>(encoded.data()), n);
  std::ofstream(path) << Document(options, uri, buffer.size(), offsets);
}

void WriteGLB(const std::string& path, const Options& options)
{
  std::vector<size_t> offsets;
  std::string bin = GeometryBuffer(options, offsets);
  std::string json = Document(options, "", bin.size(), offsets);
  json.append((4 - json.size() % 4) % 4, ' ');
  bin.append((4 - bin.size() % 4) % 4, '\0');
  const uint32_t header[3] = { 0x46546C67, 2,
    static_cast<uint32_t>(12 + 8 + json.size() + 8 + bin.size()) };
  const uint32_t jsonChunk[2] = { static_cast<uint32_t>(json.size()), 0x4E4F534A };
  const uint32_t binChunk[2] = { static_cast<uint32_t>(bin.size()), 0x004E4942 };
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(header), sizeof(header));
  out.write(reinterpret_cast<const char*>(jsonChunk), sizeof(jsonChunk));
  out << json;
  out.write(reinterpret_cast<const char*>(binChunk), sizeof(binChunk));
  out << bin;
}

void WriteTextures(const std::string& folder)
{
  // Tangent-space normal (0, sin 30, cos 30): tilted towards the top of the image.
  const double t[3] = { 0.0, 0.5, std::sqrt(0.75) };
  vtkNew<vtkImageData> normal;
  normal->SetDimensions(8, 8, 1);
  normal->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  vtkNew<vtkImageData> color;
  color->SetDimensions(8, 8, 1);
  color->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  for (int j = 0; j < 8; ++j)
  {
    for (int i = 0; i < 8; ++i)
    {
      auto* n = static_cast<unsigned char*>(normal->GetScalarPointer(i, j, 0));
      auto* c = static_cast<unsigned char*>(color->GetScalarPointer(i, j, 0));
      for (int k = 0; k < 3; ++k)
      {
        n[k] = static_cast<unsigned char>(std::lround(255.0 * (0.5 * t[k] + 0.5)));
      }
      // VTK's row 0 is the bottom of the picture: the top half is red.
      const bool top = j >= 4;
      c[0] = top ? 230 : 40;
      c[1] = top ? 40 : 230;
      c[2] = 40;
    }
  }
  for (auto item :
    { std::make_pair("normal.png", normal.Get()), std::make_pair("color.png", color.Get()) })
  {
    vtkNew<vtkOIIOImageWriter> writer;
    writer->SetInputData(item.second);
    writer->SetFileName((folder + "/" + item.first).c_str());
    writer->Write();
  }
}

// Mean of channel `c` (-1: R + G + B) over a window rectangle of pixels.
double Mean(const std::vector<unsigned char>& pixels, int x0, int x1, int y0, int y1, int c)
{
  double sum = 0.0;
  int count = 0;
  for (int y = y0; y < y1; ++y)
  {
    for (int x = x0; x < x1; ++x)
    {
      const unsigned char* p = &pixels[3 * (y * Width + x)];
      sum += c < 0 ? p[0] + p[1] + p[2] : p[c];
      ++count;
    }
  }
  return sum / count;
}

struct Shot
{
  std::vector<unsigned char> Pixels;
  double Left = 0.0;  // brightness of the left quad's middle
  double Right = 0.0; // of the right quad's
};

// Whether the first actor's mapper input has point normals.
bool FirstActorInputHasNormals(vtkRenderer* renderer)
{
  vtkActorCollection* actors = renderer->GetActors();
  actors->InitTraversal();
  vtkActor* actor = actors->GetNextActor();
  vtkPolyData* input =
    actor && actor->GetMapper() ? vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput()) : nullptr;
  return input && input->GetPointData()->GetNormals();
}

struct Imported
{
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkGLTFImporter> Importer;
  vtkNew<vtkDetailMappingGLTFScene> Scene;
  vtkNew<dmtest::MessageCatcher> Messages;
  vtkNew<dmtest::MessageCatcher> ImporterMessages;
  int Switched = -1;

  Imported(const std::string& path, bool apply = true)
  {
    this->Window->SetSize(Width, Height);
    this->Window->SetMultiSamples(0);
    this->Window->OffScreenRenderingOn();
    this->Messages->Watch(this->Scene);
    this->ImporterMessages->Watch(this->Importer);
    this->Importer->SetFileName(path.c_str());
    this->Importer->SetRenderWindow(this->Window);
    this->Importer->Update();
    if (apply)
    {
      this->Switched = this->Scene->Apply(this->Importer.Get());
    }
  }

  vtkRenderer* Renderer() { return this->Importer->GetRenderer(); }

  // One directional light from (0, ly, 1), an orthographic view of the two quads.
  Shot Render(double ly, const std::string& png = "")
  {
    vtkRenderer* renderer = this->Renderer();
    renderer->SetBackground(0, 0, 0);
    renderer->AutomaticLightCreationOff();
    renderer->RemoveAllLights();
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->PositionalOff();
    light->SetPosition(0.0, ly, 1.0);
    light->SetFocalPoint(0.0, 0.0, 0.0);
    light->SetIntensity(3.0);
    renderer->AddLight(light);
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->ParallelProjectionOn();
    camera->SetPosition(0.0, 0.0, 5.0);
    camera->SetFocalPoint(0.0, 0.0, 0.0);
    camera->SetViewUp(0.0, 1.0, 0.0);
    camera->SetParallelScale(0.5);
    renderer->ResetCameraClippingRange();
    this->Window->Render();
    Shot shot;
    vtkNew<vtkUnsignedCharArray> pixels;
    this->Window->GetPixelData(0, 0, Width - 1, Height - 1, 1, pixels);
    shot.Pixels.assign(pixels->GetPointer(0), pixels->GetPointer(0) + 3 * Width * Height);
    shot.Left = Mean(shot.Pixels, 10, 70, 10, 70, -1);
    shot.Right = Mean(shot.Pixels, 90, 150, 10, 70, -1);
    if (!png.empty())
    {
      vtkNew<vtkWindowToImageFilter> grab;
      grab->SetInput(this->Window);
      vtkNew<vtkPNGWriter> writer;
      writer->SetInputConnection(grab->GetOutputPort());
      writer->SetFileName(png.c_str());
      writer->Write();
    }
    return shot;
  }
};

// The checks every good file must pass: halves alike, up is up, red on top.
void CheckScene(dmtest::Checker& check, const std::string& what, Imported& scene,
  const std::string& png, bool flat = false)
{
  const Shot above = scene.Render(1.0, png);
  const Shot below = scene.Render(-1.0);
  std::cout << what << ": lit from above left " << above.Left << " right " << above.Right
            << "; from below left " << below.Left << " right " << below.Right << "\n";
  const double difference = std::abs(above.Left - above.Right) / std::max(above.Left, 1.0);
  check(above.Left > 30.0, what + ": the quads are lit");
  check(difference < 0.03,
    what + ": both halves shade the same lit from above (relative difference " +
      std::to_string(difference) + ")");
  check(std::abs(below.Left - below.Right) / std::max(below.Left, 1.0) < 0.03,
    what + ": both halves shade the same lit from below");
  if (flat)
  {
    check(std::abs(above.Left - below.Left) / above.Left < 0.03,
      what + ": scale 0 flattens the map (above and below alike)");
  }
  else
  {
    check(above.Left > 1.5 * below.Left && above.Right > 1.5 * below.Right,
      what + ": up is up (brighter lit from above than from below)");
  }
  // Red on top, green at the bottom, in both halves.
  for (int x0 : { 10, 90 })
  {
    const double topRed = Mean(above.Pixels, x0, x0 + 60, 50, 75, 0);
    const double topGreen = Mean(above.Pixels, x0, x0 + 60, 50, 75, 1);
    const double bottomRed = Mean(above.Pixels, x0, x0 + 60, 5, 30, 0);
    const double bottomGreen = Mean(above.Pixels, x0, x0 + 60, 5, 30, 1);
    check(topRed > 2.0 * topGreen && bottomGreen > 2.0 * bottomRed,
      what + ": the base colour texture is upright (red on top)");
  }
}

// The first actor's surface after Apply: its texture coordinates and MikkTSpace bitangents
// B = w cross(N, T) must be those of TEXCOORD_1 in VTK's orientation (v up): u = 1 - |x|,
// v = y + 0.5, B = +y. With TEXCOORD_0 of the two-set files, v = 0.5 - y and B = -y.
void CheckFrames(dmtest::Checker& check, const std::string& what, Imported& scene)
{
  vtkActor* actor = vtkActor::SafeDownCast(scene.Renderer()->GetActors()->GetItemAsObject(0));
  auto* mapper = actor ? vtkDetailMappingMapper::SafeDownCast(actor->GetMapper()) : nullptr;
  vtkPolyData* surface = mapper ? mapper->GetInput() : nullptr;
  vtkPointData* pd = surface ? surface->GetPointData() : nullptr;
  vtkDataArray* uv = pd ? pd->GetTCoords() : nullptr;
  vtkDataArray* normals = pd ? pd->GetNormals() : nullptr;
  vtkDataArray* tangents = pd ? pd->GetArray(mapper->GetTangentsArrayName()) : nullptr;
  if (!check(uv && normals && tangents && tangents->GetNumberOfComponents() == 4,
        what + ": the detail mapper's surface has coordinates, normals and MikkTSpace tangents"))
  {
    return;
  }
  double uvError = 0.0;
  double minUp = 1.0;
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    double x[3];
    surface->GetPoint(i, x);
    uvError = std::max({ uvError, std::abs(uv->GetComponent(i, 0) - (1.0 - std::abs(x[0]))),
      std::abs(uv->GetComponent(i, 1) - (x[1] + 0.5)) });
    double t[4];
    tangents->GetTuple(i, t);
    const glm::dvec3 b =
      t[3] * glm::cross(dmtest::Tuple3(normals, i), glm::dvec3(t[0], t[1], t[2]));
    minUp = std::min(minUp, glm::dot(glm::normalize(b), glm::dvec3(0.0, 1.0, 0.0)));
  }
  std::cout << what << ": " << surface->GetNumberOfPoints()
            << " points, largest texture-coordinate error " << uvError
            << ", smallest bitangent . (0, 1, 0) " << minUp << "\n";
  check(uvError < 1e-6, what + ": the texture coordinates are TEXCOORD_1's, flipped to VTK's");
  check(minUp > 0.999, what + ": every bitangent points up (the frames follow TEXCOORD_1)");
}
}

int TestDetailMappingGLTFScene(int argc, char* argv[])
{
  dmtest::Checker check;
  const std::string temp = dmtest::Argument(argc, argv, "-T");
  const std::string folder = (temp.empty() ? std::string(".") : temp) + "/gltf";
  vtksys::SystemTools::MakeDirectory(folder);
  WriteTextures(folder);

  // VTK's own shading of the file, for the record: its tangents ignore the mirrored
  // half's handedness.
  {
    WriteGLTF(folder + "/quads.gltf", Options());
    Imported vtkOwn(folder + "/quads.gltf", false);
    const Shot above = vtkOwn.Render(1.0, folder + "/quads-vtk.png");
    std::cout << "VTK's own normalTex shading, lit from above: left " << above.Left << " right "
              << above.Right << "\n";
  }

  {
    Imported scene(folder + "/quads.gltf");
    check(scene.Switched == 1, "the .gltf: one actor switched");
    vtkActor* actor = vtkActor::SafeDownCast(scene.Renderer()->GetActors()->GetItemAsObject(0));
    check(actor && vtkDetailMappingMapper::SafeDownCast(actor->GetMapper()),
      "the actor renders with vtkDetailMappingMapper");
    check(actor && !actor->GetProperty()->GetTexture("normalTex") &&
        actor->GetProperty()->GetTexture("albedoTex"),
      "normalTex is removed from the property, the base colour texture kept");
    dmtest::CheckNoMessages(check, *scene.Messages);
    CheckScene(check, ".gltf", scene, folder + "/quads.png");
    scene.Scene->Apply(scene.Renderer());
    check(scene.Scene->GetNumberOfSwitchedActors() == 0, "a second Apply switches nothing");
  }

  {
    WriteGLB(folder + "/quads.glb", Options());
    Imported scene(folder + "/quads.glb");
    check(scene.Switched == 1, "the .glb: one actor switched");
    dmtest::CheckNoMessages(check, *scene.Messages);
    CheckScene(check, ".glb", scene, folder + "/quads-glb.png");
  }

  {
    Options flat;
    flat.NormalScale = 0.0;
    WriteGLTF(folder + "/flat.gltf", flat);
    Imported scene(folder + "/flat.gltf");
    check(scene.Switched == 1, "scale 0: one actor switched");
    CheckScene(check, "normal scale 0", scene, "", true);
  }

  // A second UV set: TEXCOORD_1 the good one, TEXCOORD_0 upside down.
  for (const char* extension : { ".gltf", ".glb" })
  {
    Options two;
    two.SecondUV = true;
    two.NormalTexCoord = 1;
    two.ColorTexCoord = 1;
    const std::string path = folder + "/uv-both1" + extension;
    (std::string(extension) == ".glb" ? WriteGLB : WriteGLTF)(path, two);
    Imported scene(path);
    const std::string what = std::string("both textures on TEXCOORD_1 (") + extension + ")";
    check(scene.Switched == 1, what + ": one actor switched");
    dmtest::CheckNoMessages(check, *scene.Messages);
    CheckFrames(check, what, scene);
    CheckScene(check, what, scene, folder + "/uv-both1" + extension + ".png");
  }
  {
    Options mixed;
    mixed.SecondUV = true;
    mixed.NormalTexCoord = 1;
    WriteGLTF(folder + "/uv-normal1.gltf", mixed);
    Imported scene(folder + "/uv-normal1.gltf");
    const std::string what = "the normal texture alone on TEXCOORD_1";
    check(scene.Switched == 1, what + ": one actor switched");
    check(scene.Messages->WarningMentions({ "base colour", "TEXCOORD_0", "TEXCOORD_1" }),
      what + ": a warning says the base colour texture (TEXCOORD_0) is read with TEXCOORD_1");
    check(scene.Messages->Errors.empty(), what + ": no errors");
    CheckFrames(check, what, scene);
    const Shot above = scene.Render(1.0);
    const Shot below = scene.Render(-1.0);
    std::cout << what << ": lit from above left " << above.Left << " right " << above.Right
              << "; from below left " << below.Left << " right " << below.Right << "\n";
    check(above.Left > 1.5 * below.Left && above.Right > 1.5 * below.Right,
      what + ": up is up (the normal map follows TEXCOORD_1)");
  }

  // Bad input.
  {
    Options missing;
    missing.NormalImage = "nothere.png";
    WriteGLTF(folder + "/missing.gltf", missing);
    Imported scene(folder + "/missing.gltf");
    check(scene.Switched == 0, "missing texture: nothing switched");
    check(scene.Messages->ErrorMentions({ "nothere.png", "missing" }),
      "missing texture: an error names the file");
    scene.Window->Render(); // no crash
  }
  {
    Options uv;
    uv.NormalTexCoord = 1;
    WriteGLTF(folder + "/uv1.gltf", uv);
    Imported scene(folder + "/uv1.gltf");
    check(scene.Messages->ErrorMentions({ "TEXCOORD_1", "lacks" }),
      "a normal texture's missing UV set: an error names it");
    vtkActor* actor = vtkActor::SafeDownCast(scene.Renderer()->GetActors()->GetItemAsObject(0));
    check(scene.Switched == 0 && actor && !vtkDetailMappingMapper::SafeDownCast(actor->GetMapper()) &&
        actor->GetProperty()->GetTexture("normalTex"),
      "a normal texture's missing UV set: the actor is left as VTK rendered it");
    scene.Render(1.0);
  }
  {
    Options plain;
    plain.ColorTexture = false;
    WriteGLTF(folder + "/nocolor.gltf", plain);
    Imported scene(folder + "/nocolor.gltf");
    // VTK 9.1's importer drops the normal texture of a material without a base colour
    // texture; 9.7's keeps it.
    const bool dropped = scene.Switched == 0;
    std::cout << "no base colour texture: VTK's importer " << (dropped ? "dropped" : "kept")
              << " the normal texture\n";
    check(dropped ? scene.Messages->WarningMentions({ "no normal texture", "base colour" })
                  : scene.Switched == 1 && scene.Messages->Warnings.empty(),
      "no base colour texture: switched, or a warning says the importer dropped the map");
    check(scene.Messages->Errors.empty(), "no base colour texture: no errors");
  }
  {
    Options bare;
    bare.Normals = false;
    WriteGLTF(folder + "/nonormals.gltf", bare);
    Imported scene(folder + "/nonormals.gltf", false);
    // VTK 9.7's importer (and maybe some releases before it) already computes normals, with
    // vtkPolyDataNormals, for a primitive whose normal map needs tangents; VTK 9.1's leaves
    // the primitive without, and then Apply computes them and says so.
    const bool importerComputed = FirstActorInputHasNormals(scene.Renderer());
    scene.Switched = scene.Scene->Apply(scene.Importer.Get());
    check(scene.Switched == 1, "no normals: one actor switched");
    check(importerComputed || scene.Messages->WarningMentions({ "no normals" }),
      "no normals: a warning says so, unless VTK's importer computed them");
    check(scene.Messages->Errors.empty(), "no normals: no errors");
    CheckScene(check, "no normals", scene, folder + "/nonormals.png");
  }
  {
    vtkNew<vtkDetailMappingGLTFScene> scene;
    vtkNew<dmtest::MessageCatcher> messages;
    messages->Watch(scene);
    check(scene->Apply(static_cast<vtkRenderer*>(nullptr)) == 0 && !messages->Errors.empty(),
      "no renderer: an error");
  }
  return check.Result();
}
