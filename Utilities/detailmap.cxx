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

#include <cstdio>
#include <string>
#include <vector>

namespace
{
using detailmap::Subcommand;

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
int Run(const Subcommand& command, int argc, char* argv[])
{
  try
  {
    const detailmap::Arguments args(argc, argv, command.Options);
    if (args.Help)
    {
      std::fputs(command.Usage, stdout);
      return 0;
    }
    return command.Run(args);
  }
  catch (const detailmap::Failure& failure)
  {
    std::fprintf(stderr, "detailmap %s: %s\n", command.Name.c_str(), failure.what());
    return failure.Status;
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
  return Run(*command, argc - 2, argv + 2);
}
