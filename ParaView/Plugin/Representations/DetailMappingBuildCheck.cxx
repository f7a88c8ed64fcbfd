// SPDX-FileCopyrightText: Copyright (c) 2026 the DetailMapping authors
// SPDX-License-Identifier: BSD-3-Clause
#include "DetailMappingBuildCheck.h"

#include "vtkPVVersion.h"
#include "vtkSMProxyManager.h"
#include "vtkSetGet.h"
#include "vtkVersion.h"
#include "vtkVersionFull.h"

namespace detailmapping
{
std::string BuildMismatch(const std::string& builtParaView, const std::string& builtVTK,
  const std::string& runningParaView, const std::string& runningVTK)
{
  if (builtParaView == runningParaView && builtVTK == runningVTK)
  {
    return std::string();
  }
  return "The DetailMapping plugin was built against ParaView " + builtParaView + " (VTK " +
    builtVTK + ") and is loaded into ParaView " + runningParaView + " (VTK " + runningVTK +
    "): its filters and representation may crash or misbehave here. Rebuild it against this "
    "ParaView (cmake -S ParaView -DParaView_DIR=<this ParaView's lib/cmake/paraview-X.Y>).";
}
}

namespace
{
// Runs when the plugin's libraries are loaded: the compile-time versions against the ones
// the libraries already in the process report.
struct vtkBuildCheck
{
  vtkBuildCheck()
  {
    const std::string running = std::to_string(vtkSMProxyManager::GetVersionMajor()) + "." +
      std::to_string(vtkSMProxyManager::GetVersionMinor()) + "." +
      std::to_string(vtkSMProxyManager::GetVersionPatch());
    const std::string message = detailmapping::BuildMismatch(
      PARAVIEW_VERSION_FULL, VTK_VERSION_FULL, running, vtkVersion::GetVTKVersionFull());
    if (!message.empty())
    {
      vtkErrorWithObjectMacro(nullptr, << message);
    }
  }
} BuildCheck;
}
