// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// detailmap's subcommands, one file each (DetailMap<Name>.cxx), as the dispatcher in
// detailmap.cxx runs them.
#ifndef DetailMapCommands_h
#define DetailMapCommands_h

#include "DetailMapArguments.h"

#include <map>
#include <string>

namespace detailmap
{
struct Subcommand
{
  // The word after "detailmap" that picks it, which also starts its progress lines.
  std::string Name;
  // Its --help text, which starts "usage: detailmap NAME".
  const char* Usage;
  // Its options and how many values each takes (see Arguments).
  std::map<std::string, int> Options;
  // Runs it on its parsed command line (without --help); returns the exit status.
  int (*Run)(const Arguments& args);
};

Subcommand HeightToNormalCommand();
Subcommand BakeCommand();
Subcommand TangentsCommand();
Subcommand DisplaceCommand();
Subcommand RenderCommand();
}

#endif
