// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// The plugin's check, when ParaView loads it, that the ParaView and VTK it runs in are the
// ones it was built against (their full versions): a plugin built against another ParaView
// may crash or misbehave in this one, and ParaView 5.11's plugin loader does not check. A
// ParaView whose libraries have other names (another major or minor version) does not get
// this far: loading fails there with the name of the library that is missing.
#ifndef DetailMappingBuildCheck_h
#define DetailMappingBuildCheck_h

#include "DetailMappingParaViewRepresentationsModule.h" // For export macro

#include <string> // For the versions and the message

namespace detailmapping
{
/**
 * The message for a plugin built against ParaView builtParaView with VTK builtVTK and loaded
 * into ParaView runningParaView with VTK runningVTK; empty where the versions are the same.
 */
DETAILMAPPINGPARAVIEWREPRESENTATIONS_EXPORT std::string BuildMismatch(
  const std::string& builtParaView, const std::string& builtVTK,
  const std::string& runningParaView, const std::string& runningVTK);
}

#endif
