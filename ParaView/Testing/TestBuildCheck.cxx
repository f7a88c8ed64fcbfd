// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
// The plugin's build check: silent in the ParaView it was built against, and, for a plugin
// built against another ParaView or VTK, a message that names both versions and says what to
// do.
#include "DetailMappingBuildCheck.h"

#include "vtkPVVersion.h"
#include "vtkSMProxyManager.h"
#include "vtkVersion.h"
#include "vtkVersionFull.h"

#include <iostream>

int main()
{
  int failures = 0;
  auto check = [&failures](bool ok, const char* what)
  {
    if (!ok)
    {
      std::cerr << "FAILED: " << what << "\n";
      ++failures;
    }
  };
  const std::string running = std::to_string(vtkSMProxyManager::GetVersionMajor()) + "." +
    std::to_string(vtkSMProxyManager::GetVersionMinor()) + "." +
    std::to_string(vtkSMProxyManager::GetVersionPatch());
  check(detailmapping::BuildMismatch(PARAVIEW_VERSION_FULL, VTK_VERSION_FULL, running,
          vtkVersion::GetVTKVersionFull())
          .empty(),
    "this ParaView is the one the plugin was built against");

  const std::string otherParaView =
    detailmapping::BuildMismatch("5.11.0", "9.2.20230111", "5.11.2", "9.2.20230111");
  std::cout << otherParaView << "\n";
  check(otherParaView.find("built against ParaView 5.11.0") != std::string::npos &&
      otherParaView.find("loaded into ParaView 5.11.2") != std::string::npos &&
      otherParaView.find("Rebuild") != std::string::npos,
    "another ParaView: both versions named, and the remedy");
  const std::string otherVTK =
    detailmapping::BuildMismatch("5.11.0", "9.2.20230111", "5.11.0", "9.2.20221001");
  check(otherVTK.find("(VTK 9.2.20230111)") != std::string::npos &&
      otherVTK.find("(VTK 9.2.20221001)") != std::string::npos,
    "the same ParaView with another VTK: both VTK versions named");
  return failures == 0 ? 0 : 1;
}
