// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// detailmap: DetailMapping's map-making tools from the command line.
//
//   detailmap height2normal IN OUT [--height-scale S] [--size W H] [--kernel K] [--directx]
//                          [--wrap repeat|clamp|mirror] [--bits 8|16|32]
//   detailmap bake --low LOW --high HIGH --out PREFIX [--size N] [--space tangent|object]
//                  [--max-distance D] [--padding P] [--samples K] [--engine embree|locator]
//   detailmap tangents IN OUT
//   detailmap displace IN HEIGHTMAP OUT [--height-scale S] [--mid-level M] [--subdivide N]
//
// Meshes: .vtp, .vtk, .ply, .obj. Images: anything OpenImageIO reads and writes.
// Every subcommand has --help. Progress goes to stderr: a bar with a time estimate on a
// terminal, plain lines otherwise. Any bad input ends the program with a one-line message
// and exit status 1 (2 for a bad command line).
#include "vtkHeightMapToNormalMap.h"
#include "vtkNormalMapBaker.h"
#include "vtkOIIOImageReader.h"
#include "vtkOIIOImageWriter.h"
#include "vtkTangentFrames.h"
#include "vtkWarpByHeightMap.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkImageData.h"
#include "vtkImageShiftScale.h"
#include "vtkLinearSubdivisionFilter.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkOBJWriter.h"
#include "vtkPLYReader.h"
#include "vtkPLYWriter.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataReader.h"
#include "vtkPolyDataWriter.h"
#include "vtkTimerLog.h"
#include "vtkTriangleFilter.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <vtksys/SystemTools.hxx>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

namespace
{
// A failure to report in one line, with exit status Status.
struct Failure : std::runtime_error
{
  Failure(const std::string& what, int status = 1)
    : std::runtime_error(what)
    , Status(status)
  {
  }
  int Status;
};

// The text of a VTK error or warning without its "ERROR: In <file>, line <n>" header
// and the "vtkClass (0x...): " prefix, on one line.
std::string MessageText(const char* message)
{
  std::string text = message ? message : "";
  const size_t newline = text.find('\n');
  if (text.compare(0, 6, "ERROR:") == 0 || text.compare(0, 8, "Warning:") == 0)
  {
    text = newline == std::string::npos ? text : text.substr(newline + 1);
  }
  const size_t prefix = text.find("): ");
  if (text.compare(0, 3, "vtk") == 0 && prefix != std::string::npos)
  {
    text = text.substr(prefix + 3);
  }
  for (char& c : text)
  {
    c = c == '\n' ? ' ' : c;
  }
  while (!text.empty() && (text.back() == ' ' || text.back() == '.'))
  {
    text.pop_back();
  }
  return text;
}

// Watches an algorithm: prints its progress, keeps its first error, prints its warnings.
class Watch
{
public:
  Watch(const std::string& task)
    : Task(task)
    , Terminal(isatty(fileno(stderr)) != 0)
  {
    this->Timer->StartTimer();
  }

  void On(vtkAlgorithm* algorithm)
  {
    vtkNew<vtkCallbackCommand> progress, error, warning;
    progress->SetCallback(&Watch::Progress);
    error->SetCallback(&Watch::Error);
    warning->SetCallback(&Watch::Warning);
    for (vtkCallbackCommand* command : { progress.Get(), error.Get(), warning.Get() })
    {
      command->SetClientData(this);
    }
    algorithm->AddObserver(vtkCommand::ProgressEvent, progress);
    algorithm->AddObserver(vtkCommand::ErrorEvent, error);
    algorithm->AddObserver(vtkCommand::WarningEvent, warning);
  }

  // Throws the first error seen, if any.
  void Check()
  {
    if (!this->FirstError.empty())
    {
      throw Failure(this->FirstError);
    }
  }

  // Ends the progress bar's line.
  ~Watch()
  {
    if (this->Terminal && this->Shown)
    {
      std::fprintf(stderr, "\n");
    }
  }

private:
  static void Progress(vtkObject* caller, unsigned long, void* clientData, void* callData)
  {
    auto* self = static_cast<Watch*>(clientData);
    const double done = *static_cast<double*>(callData);
    auto* algorithm = static_cast<vtkAlgorithm*>(caller);
    self->Timer->StopTimer();
    const double elapsed = self->Timer->GetElapsedTime();
    const std::string step = algorithm->GetClassName();
    if (step != self->LastStep)
    {
      self->LastStep = step;
      self->StepStart = elapsed;
      self->LastTenth = -1;
    }
    if (self->Terminal)
    {
      // The estimate is for the step in progress, from its own pace so far.
      const double spent = elapsed - self->StepStart;
      const double left = done > 0.01 ? spent * (1.0 - done) / done : -1.0;
      const int width = 30;
      const int filled = static_cast<int>(done * width + 0.5);
      const std::string estimate =
        left >= 0.0 ? "about " + std::to_string(static_cast<int>(left + 0.5)) + " s left" : "";
      std::fprintf(stderr, "\r%s: %-24s [%-*s] %3d%%  %-18s", self->Task.c_str(), step.c_str(),
        width, std::string(filled, '#').c_str(), static_cast<int>(100 * done + 0.5),
        estimate.c_str());
      std::fflush(stderr);
      self->Shown = true;
    }
    else
    {
      const int tenth = static_cast<int>(done * 10.0 + 1e-9);
      if (tenth > self->LastTenth)
      {
        std::fprintf(
          stderr, "%s: %s %d%% (%.1f s)\n", self->Task.c_str(), step.c_str(), 10 * tenth, elapsed);
        self->LastTenth = tenth;
      }
    }
  }

  static void Error(vtkObject*, unsigned long, void* clientData, void* callData)
  {
    auto* self = static_cast<Watch*>(clientData);
    if (self->FirstError.empty())
    {
      self->FirstError = MessageText(static_cast<const char*>(callData));
    }
  }

  static void Warning(vtkObject*, unsigned long, void* clientData, void* callData)
  {
    auto* self = static_cast<Watch*>(clientData);
    std::fprintf(stderr, "%swarning: %s\n", self->Terminal && self->Shown ? "\n" : "",
      MessageText(static_cast<const char*>(callData)).c_str());
  }

  std::string Task;
  bool Terminal;
  bool Shown = false;
  int LastTenth = -1;
  std::string LastStep;
  double StepStart = 0.0;
  std::string FirstError;
  vtkNew<vtkTimerLog> Timer;
};

// Command-line arguments: positional ones, and options with their values.
class Arguments
{
public:
  // `valued` maps each option to how many values it takes; `flags` take none.
  Arguments(int argc, char* argv[], const std::map<std::string, int>& valued)
  {
    for (int i = 0; i < argc; ++i)
    {
      const std::string arg = argv[i];
      if (arg == "--help" || arg == "-h")
      {
        this->Help = true;
      }
      else if (arg.compare(0, 2, "--") == 0)
      {
        auto option = valued.find(arg);
        if (option == valued.end())
        {
          throw Failure("unknown option " + arg, 2);
        }
        std::vector<std::string> values;
        for (int v = 0; v < option->second; ++v)
        {
          if (++i >= argc)
          {
            throw Failure(arg + " needs " + std::to_string(option->second) + " value(s)", 2);
          }
          values.emplace_back(argv[i]);
        }
        this->Options[arg] = values;
      }
      else
      {
        this->Positional.push_back(arg);
      }
    }
  }

  bool Has(const std::string& option) const { return this->Options.count(option) > 0; }

  std::string String(const std::string& option, const std::string& fallback, int index = 0) const
  {
    auto found = this->Options.find(option);
    return found == this->Options.end() ? fallback : found->second[index];
  }

  double Number(const std::string& option, double fallback, int index = 0) const
  {
    const std::string text = this->String(option, "", index);
    if (text.empty())
    {
      return fallback;
    }
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (!end || *end != '\0')
    {
      throw Failure(option + " takes a number, not \"" + text + "\"", 2);
    }
    return value;
  }

  int Integer(const std::string& option, int fallback, int index = 0) const
  {
    const double value = this->Number(option, fallback, index);
    if (value != static_cast<int>(value))
    {
      throw Failure(option + " takes a whole number", 2);
    }
    return static_cast<int>(value);
  }

  bool Help = false;
  std::vector<std::string> Positional;
  std::map<std::string, std::vector<std::string>> Options;
};

std::string Extension(const std::string& file)
{
  return vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameLastExtension(file));
}

void RequireFile(const std::string& file)
{
  if (!vtksys::SystemTools::FileExists(file, true))
  {
    throw Failure("no such file: " + file);
  }
}

vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& file, Watch& watch)
{
  RequireFile(file);
  const std::string ext = Extension(file);
  vtkSmartPointer<vtkAlgorithm> reader;
  if (ext == ".vtp")
  {
    auto r = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    r->SetFileName(file.c_str());
    reader = r;
  }
  else if (ext == ".vtk")
  {
    auto r = vtkSmartPointer<vtkPolyDataReader>::New();
    r->SetFileName(file.c_str());
    reader = r;
  }
  else if (ext == ".ply")
  {
    auto r = vtkSmartPointer<vtkPLYReader>::New();
    r->SetFileName(file.c_str());
    reader = r;
  }
  else if (ext == ".obj")
  {
    auto r = vtkSmartPointer<vtkOBJReader>::New();
    r->SetFileName(file.c_str());
    reader = r;
  }
  else
  {
    throw Failure("unknown mesh format " + ext + " (use .vtp, .vtk, .ply or .obj): " + file);
  }
  watch.On(reader);
  reader->Update();
  watch.Check();
  auto mesh = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!mesh || mesh->GetNumberOfPoints() == 0)
  {
    throw Failure("no mesh could be read from " + file);
  }
  return mesh;
}

template <typename Writer>
void WriteWith(vtkPolyData* mesh, const std::string& file, Watch& watch)
{
  vtkNew<Writer> writer;
  watch.On(writer);
  writer->SetInputData(mesh);
  writer->SetFileName(file.c_str());
  const int written = writer->Write();
  watch.Check();
  if (written != 1)
  {
    throw Failure("cannot write " + file);
  }
}

void WriteMesh(vtkPolyData* mesh, const std::string& file, Watch& watch)
{
  const std::string ext = Extension(file);
  if (ext == ".vtp")
  {
    WriteWith<vtkXMLPolyDataWriter>(mesh, file, watch);
  }
  else if (ext == ".vtk")
  {
    WriteWith<vtkPolyDataWriter>(mesh, file, watch);
  }
  else if (ext == ".ply")
  {
    WriteWith<vtkPLYWriter>(mesh, file, watch);
  }
  else if (ext == ".obj")
  {
    WriteWith<vtkOBJWriter>(mesh, file, watch);
  }
  else
  {
    throw Failure("unknown mesh format " + ext + " (use .vtp, .vtk, .ply or .obj): " + file);
  }
}

vtkSmartPointer<vtkImageData> ReadImage(const std::string& file, Watch& watch)
{
  RequireFile(file);
  vtkNew<vtkOIIOImageReader> reader;
  watch.On(reader);
  reader->SetFileName(file.c_str());
  reader->Update();
  watch.Check();
  return reader->GetOutput();
}

void WriteImage(vtkAlgorithmOutput* image, const std::string& file, int bits, Watch& watch)
{
  vtkNew<vtkOIIOImageWriter> writer;
  watch.On(writer);
  writer->SetInputConnection(image);
  writer->SetFileName(file.c_str());
  writer->SetBitDepth(bits);
  writer->Write();
  watch.Check();
}

int Choice(
  const std::string& option, const std::string& value, const std::map<std::string, int>& choices)
{
  auto found = choices.find(value);
  if (found == choices.end())
  {
    std::string known;
    for (const auto& choice : choices)
    {
      known += (known.empty() ? "" : ", ") + choice.first;
    }
    throw Failure(option + " is one of " + known + ", not \"" + value + "\"", 2);
  }
  return found->second;
}

const char* const Usage[] = {
  // height2normal
  "usage: detailmap height2normal IN OUT [--height-scale S] [--size W H] [--kernel central|sobel|scharr]\n"
  "                               [--directx] [--wrap repeat|clamp|mirror] [--bits 8|16|32]\n"
  "Turns the height map IN into the tangent-space normal map OUT: the normals of a W x H surface\n"
  "(default 1 x 1) displaced by S * h (default 1). --bits 8 or 16 encode 0.5 n + 0.5 (default 8),\n"
  "32 writes float normals. --directx stores -v in green.\n",
  // bake
  "usage: detailmap bake --low LOW --high HIGH --out PREFIX [--size N] [--space tangent|object]\n"
  "                      [--max-distance D] [--padding P] [--samples K] [--engine embree|locator]\n"
  "Bakes the high-poly mesh HIGH onto the UVs of the low-poly mesh LOW: PREFIX-normal.png\n"
  "(16-bit, 0.5 n + 0.5), PREFIX-height.exr (float, signed distance along the low-poly normal)\n"
  "and PREFIX-coverage.png. N x N texels (default 1024), rays up to D each way (default 1% of\n"
  "the low-poly's size), P texels of padding (default 4), K x K samples per texel (default 1).\n",
  // tangents
  "usage: detailmap tangents IN OUT\n"
  "Adds MikkTSpace tangent frames (the 4-component \"Tangents\" array) to the mesh IN.\n",
  // displace
  "usage: detailmap displace IN HEIGHTMAP OUT [--height-scale S] [--mid-level M] [--subdivide N]\n"
  "Subdivides the mesh IN N times (default 0) and moves each point by S * (h - M) along its\n"
  "normal (defaults 1 and 0), h sampled from HEIGHTMAP at its texture coordinates.\n",
};

int HeightToNormal(int argc, char* argv[])
{
  Arguments args(argc, argv,
    { { "--height-scale", 1 }, { "--size", 2 }, { "--kernel", 1 }, { "--directx", 0 }, { "--wrap", 1 },
      { "--bits", 1 } });
  if (args.Help)
  {
    std::fputs(Usage[0], stdout);
    return 0;
  }
  if (args.Positional.size() != 2)
  {
    throw Failure("height2normal takes IN and OUT (see --help)", 2);
  }
  const int bits = args.Integer("--bits", 8);
  if (bits != 8 && bits != 16 && bits != 32)
  {
    throw Failure("--bits is 8, 16 or 32", 2);
  }
  Watch watch("height2normal");
  vtkNew<vtkHeightMapToNormalMap> filter;
  watch.On(filter);
  filter->SetInputData(ReadImage(args.Positional[0], watch));
  filter->SetHeightScale(args.Number("--height-scale", 1.0));
  filter->SetSurfaceSize(args.Number("--size", 1.0, 0), args.Number("--size", 1.0, 1));
  filter->SetKernel(Choice("--kernel", args.String("--kernel", "central"),
    { { "central", vtkHeightMapToNormalMap::CENTRAL_DIFFERENCE },
      { "sobel", vtkHeightMapToNormalMap::SOBEL },
      { "scharr", vtkHeightMapToNormalMap::SCHARR } }));
  filter->SetWrap(Choice("--wrap", args.String("--wrap", "repeat"),
    { { "repeat", vtkHeightFieldSampler::REPEAT }, { "clamp", vtkHeightFieldSampler::CLAMP },
      { "mirror", vtkHeightFieldSampler::MIRROR } }));
  if (args.Has("--directx"))
  {
    filter->SetGreenConventionToDirectX();
  }
  filter->SetOutputEncoding(bits == 8 ? vtkHeightMapToNormalMap::UNSIGNED_CHAR
      : bits == 16                    ? vtkHeightMapToNormalMap::UNSIGNED_SHORT
                                      : vtkHeightMapToNormalMap::FLOAT);
  filter->Update();
  watch.Check();
  WriteImage(filter->GetOutputPort(), args.Positional[1], bits == 32 ? 32 : 0, watch);
  return 0;
}

int Bake(int argc, char* argv[])
{
  Arguments args(argc, argv,
    { { "--low", 1 }, { "--high", 1 }, { "--out", 1 }, { "--size", 1 }, { "--space", 1 },
      { "--max-distance", 1 }, { "--padding", 1 }, { "--samples", 1 }, { "--engine", 1 } });
  if (args.Help)
  {
    std::fputs(Usage[1], stdout);
    return 0;
  }
  if (!args.Has("--low") || !args.Has("--high") || !args.Has("--out") || !args.Positional.empty())
  {
    throw Failure("bake takes --low LOW --high HIGH --out PREFIX (see --help)", 2);
  }
  Watch watch("bake");
  auto low = ReadMesh(args.String("--low", ""), watch);
  auto high = ReadMesh(args.String("--high", ""), watch);
  vtkNew<vtkNormalMapBaker> baker;
  watch.On(baker);
  baker->SetLowPolyData(low);
  baker->SetHighPolyData(high);
  const int size = args.Integer("--size", 1024);
  baker->SetResolution(size, size);
  baker->SetNormalSpace(Choice("--space", args.String("--space", "tangent"),
    { { "tangent", vtkNormalMapBaker::TANGENT_SPACE }, { "object", vtkNormalMapBaker::OBJECT_SPACE } }));
  baker->SetMaxRayDistance(args.Number("--max-distance", 0.01 * low->GetLength()));
  baker->SetPadding(args.Integer("--padding", 4));
  const int samples = args.Integer("--samples", 1);
  if (samples < 1 || samples > 16)
  {
    throw Failure("--samples is 1 to 16", 2);
  }
  baker->SetSamplesPerTexel(samples);
  baker->SetRayEngine(Choice("--engine", args.String("--engine", "embree"),
    { { "embree", vtkNormalMapBaker::EMBREE }, { "locator", vtkNormalMapBaker::CELL_LOCATOR } }));
  baker->Update();
  watch.Check();

  const std::string prefix = args.String("--out", "");
  vtkImageData* maps = baker->GetOutput();
  // Normals as 0.5 n + 0.5 in [0, 1], written as 16-bit integers.
  vtkNew<vtkImageShiftScale> encode;
  encode->SetInputData(maps);
  encode->SetShift(1.0);
  encode->SetScale(0.5);
  encode->SetOutputScalarTypeToFloat();
  WriteImage(encode->GetOutputPort(), prefix + "-normal.png", 16, watch);
  for (const char* name : { "Height", "Coverage" })
  {
    vtkNew<vtkImageData> single;
    single->SetExtent(maps->GetExtent());
    single->GetPointData()->SetScalars(maps->GetPointData()->GetArray(name));
    vtkNew<vtkOIIOImageWriter> writer;
    watch.On(writer);
    writer->SetInputData(single);
    const bool height = std::strcmp(name, "Height") == 0;
    const std::string file = prefix + (height ? "-height.exr" : "-coverage.png");
    writer->SetFileName(file.c_str());
    writer->SetBitDepth(height ? 32 : 8);
    writer->Write();
    watch.Check();
  }
  std::printf("%s-normal.png %s-height.exr %s-coverage.png: %lld rays, %lld of %d texels covered\n",
    prefix.c_str(), prefix.c_str(), prefix.c_str(),
    static_cast<long long>(baker->GetNumberOfRays()),
    static_cast<long long>(baker->GetNumberOfCoveredTexels()), size * size);
  return 0;
}

int Tangents(int argc, char* argv[])
{
  Arguments args(argc, argv, {});
  if (args.Help)
  {
    std::fputs(Usage[2], stdout);
    return 0;
  }
  if (args.Positional.size() != 2)
  {
    throw Failure("tangents takes IN and OUT (see --help)", 2);
  }
  Watch watch("tangents");
  auto mesh = ReadMesh(args.Positional[0], watch);
  vtkNew<vtkTangentFrames> frames;
  watch.On(frames);
  frames->SetInputData(mesh);
  frames->Update();
  watch.Check();
  WriteMesh(frames->GetOutput(), args.Positional[1], watch);
  return 0;
}

int Displace(int argc, char* argv[])
{
  Arguments args(argc, argv, { { "--height-scale", 1 }, { "--mid-level", 1 }, { "--subdivide", 1 } });
  if (args.Help)
  {
    std::fputs(Usage[3], stdout);
    return 0;
  }
  if (args.Positional.size() != 3)
  {
    throw Failure("displace takes IN, HEIGHTMAP and OUT (see --help)", 2);
  }
  const int subdivisions = args.Integer("--subdivide", 0);
  if (subdivisions < 0 || subdivisions > 8)
  {
    throw Failure("--subdivide is 0 to 8", 2);
  }
  Watch watch("displace");
  vtkSmartPointer<vtkPolyData> mesh = ReadMesh(args.Positional[0], watch);
  auto heights = ReadImage(args.Positional[1], watch);
  if (subdivisions > 0)
  {
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputData(mesh);
    vtkNew<vtkLinearSubdivisionFilter> subdivide;
    watch.On(subdivide);
    subdivide->SetInputConnection(triangles->GetOutputPort());
    subdivide->SetNumberOfSubdivisions(subdivisions);
    subdivide->Update();
    watch.Check();
    mesh = subdivide->GetOutput();
  }
  vtkNew<vtkWarpByHeightMap> warp;
  watch.On(warp);
  warp->SetInputData(mesh);
  warp->SetHeightMapData(heights);
  warp->SetHeightScale(args.Number("--height-scale", 1.0));
  warp->SetMidLevel(args.Number("--mid-level", 0.0));
  warp->Update();
  watch.Check();
  WriteMesh(warp->GetOutput(), args.Positional[2], watch);
  return 0;
}
}

int main(int argc, char* argv[])
{
  const std::map<std::string, int (*)(int, char*[])> commands = { { "height2normal",
                                                                    HeightToNormal },
    { "bake", Bake }, { "tangents", Tangents }, { "displace", Displace } };
  const std::string command = argc > 1 ? argv[1] : "";
  auto found = commands.find(command);
  if (found == commands.end())
  {
    const bool help = command == "--help" || command == "-h";
    std::fprintf(help ? stdout : stderr,
      "usage: detailmap height2normal|bake|tangents|displace ... (detailmap COMMAND --help)\n");
    return help ? 0 : 2;
  }
  try
  {
    return found->second(argc - 2, argv + 2);
  }
  catch (const Failure& failure)
  {
    std::fprintf(stderr, "detailmap %s: %s\n", command.c_str(), failure.what());
    return failure.Status;
  }
}
