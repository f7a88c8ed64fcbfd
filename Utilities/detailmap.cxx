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
//   detailmap render IN.gltf|IN.glb OUT.png [--size W H] [--vtk-shading]
//
// Meshes: .vtp, .vtk, .ply, .obj. Images: anything OpenImageIO reads and writes.
// Every subcommand has --help. Progress goes to stderr: a bar with a time estimate on a
// terminal, plain lines otherwise. Any bad input ends the program with a one-line message
// and exit status 1 (2 for a bad command line).
//
// This file is the dispatcher: each subcommand is in its own DetailMap<Name>.cxx, and they
// share DetailMapArguments (the command line), DetailMapProgress (progress, warnings and
// errors) and DetailMapIO (reading and writing meshes and images).
#include "DetailMapCommands.h"
#include "DetailMapFailure.h"
#include "DetailMapProgress.h"

#include "vtkLogger.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"

#include <cstdio>
#include <exception>
#include <new>
#include <string>
#include <vector>

namespace
{
using detailmap::Subcommand;

// Where VTK's messages from objects no Watch observes (readers, writers, executives) go:
// the first error is kept for the one line the program ends with, each warning is one
// line, and the executives' pipeline dumps ("returned failure for request: vtkInformation
// ...") are dropped, since the error of the algorithm that failed says why.
class OneLineOutputWindow : public vtkOutputWindow
{
public:
  static OneLineOutputWindow* New();
  vtkTypeMacro(OneLineOutputWindow, vtkOutputWindow);

  void DisplayText(const char* text) override { this->Warn(text); }
  void DisplayErrorText(const char* text) override
  {
    const std::string line = detailmap::MessageText(text);
    if (this->FirstError.empty() && line.find("returned failure for request") == std::string::npos)
    {
      this->FirstError = line;
    }
  }
  void DisplayWarningText(const char* text) override { this->Warn(text); }
  void DisplayGenericWarningText(const char* text) override { this->Warn(text); }
  void DisplayDebugText(const char*) override {}

  std::string FirstError;

private:
  void Warn(const char* text)
  {
    std::fprintf(stderr, "warning: %s\n", detailmap::MessageText(text).c_str());
  }
};
vtkStandardNewMacro(OneLineOutputWindow);

// "usage: detailmap A|B|... ... (detailmap COMMAND --help)", the tool's own usage line.
std::string TopLevelUsage(const std::vector<Subcommand>& commands)
{
  std::string names;
  for (const Subcommand& command : commands)
  {
    names += (names.empty() ? "" : "|") + command.Name;
  }
  return "usage: detailmap " + names + " ... (detailmap COMMAND --help)\n";
}

const Subcommand* Find(const std::vector<Subcommand>& commands, const std::string& name)
{
  for (const Subcommand& command : commands)
  {
    if (command.Name == name)
    {
      return &command;
    }
  }
  return nullptr;
}

// Parses the subcommand's arguments, then prints its usage for --help or runs it; a
// Failure becomes the one line "detailmap NAME: MESSAGE" on stderr and its exit status.
// Any other exception (std::bad_alloc, VTK readers' std::length_error, ...) and an error
// VTK reported where no Watch saw it also end in one line, with exit status 1.
int Run(const Subcommand& command, int argc, char* argv[], OneLineOutputWindow* window)
{
  const char* name = command.Name.c_str();
  auto fail = [&](const std::string& message)
  {
    std::fprintf(stderr, "detailmap %s: %s\n", name, message.c_str());
    return detailmap::BadInputStatus;
  };
  try
  {
    const detailmap::Arguments args(argc, argv, command.Options);
    if (args.Help)
    {
      std::fputs(command.Usage, stdout);
      return 0;
    }
    const int status = command.Run(args);
    return status == 0 && !window->FirstError.empty() ? fail(window->FirstError) : status;
  }
  catch (const detailmap::Failure& failure)
  {
    std::string message = failure.what();
    if (!window->FirstError.empty() && message.find(window->FirstError) == std::string::npos)
    {
      message += " (" + window->FirstError + ")";
    }
    std::fprintf(stderr, "detailmap %s: %s\n", name, message.c_str());
    return failure.Status;
  }
  catch (const std::bad_alloc&)
  {
    return fail("out of memory");
  }
  catch (const std::exception& exception)
  {
    return fail(std::string("internal error: ") + exception.what());
  }
  catch (...)
  {
    return fail("internal error: an unknown exception");
  }
}
}

int main(int argc, char* argv[])
{
  const std::vector<Subcommand> commands = { detailmap::HeightToNormalCommand(),
    detailmap::BakeCommand(), detailmap::TangentsCommand(), detailmap::DisplaceCommand(),
    detailmap::RenderCommand() };
  const std::string name = argc > 1 ? argv[1] : "";
  const Subcommand* command = Find(commands, name);
  if (!command)
  {
    const bool help = name == "--help" || name == "-h";
    std::fputs(TopLevelUsage(commands).c_str(), help ? stdout : stderr);
    return help ? 0 : detailmap::BadCommandLineStatus;
  }
  vtkNew<OneLineOutputWindow> window;
  vtkOutputWindow::SetInstance(window);
  // VTK's logger prints errors to stderr on its own (the executives' pipeline dumps
  // among them); the window above is the one way out.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  return Run(*command, argc - 2, argv + 2, window);
}
